"""The static-then-interactive figure helper."""

import ipywidgets as w
import numpy as np
import pytest
from matplotlib.figure import Figure

from drilltutor.widgets import figure_png, interactive_figure


def _fig(a=1.0):
    fig = Figure()
    fig.add_subplot().plot([0, 1], [0, a])
    return fig


def test_png_and_nan_guard():
    assert figure_png(_fig()).startswith(b"\x89PNG")
    with pytest.raises(ValueError, match="non-finite"):
        figure_png(_fig(np.nan))
    with pytest.raises(TypeError, match="Figure"):
        figure_png("not a figure")


def test_interactive_figure_redraws(monkeypatch):
    shown = []

    class Handle:
        def update(self, obj):
            shown.append(("update", obj))

    def fake_display(obj, display_id=False):
        shown.append(("display", obj))
        return Handle() if display_id else None

    monkeypatch.setattr("drilltutor.widgets.display", fake_display)
    slider = w.FloatSlider(value=1.0, min=0, max=2)
    calls = []

    def plot(a):
        calls.append(a)
        return _fig(a)

    interactive_figure(plot, {"a": slider})
    slider.value = 1.5
    assert calls == [1.0, 1.5]
    assert [kind for kind, _ in shown] == ["display", "display", "update"]


def test_interactive_figure_rejects_bad_controls():
    with pytest.raises(ValueError):
        interactive_figure(_fig, {})
    with pytest.raises(TypeError):
        interactive_figure(42, {"a": w.FloatSlider()})
