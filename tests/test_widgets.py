"""Interactive figures: the kernel-free explorers and the live-widget helper."""

import json
import re

import ipywidgets as w
import numpy as np
import pytest
from matplotlib.figure import Figure

from drilltutor import widgets
from drilltutor.plots.kernelfree import Control, build, compact
from drilltutor.widgets import LIVE_NOTE, figure_png, interactive_figure


def _fig(a=1.0, b=0.0):
    fig = Figure()
    fig.add_subplot().plot([0, 1, 2], [b, a, 1.0])
    return fig


def _spec(kf):
    """The page's JSON with shared arrays resolved (as the page script does)."""
    html = kf._repr_html_()
    m = re.search(r'<script type="application/json" class="dt-kf-data">(.*?)</script>', html,
                  re.S)
    spec = json.loads(m.group(1).replace("<\\/", "</"))

    def res(d):
        if d is None:
            return None
        return {k: spec["arrays"][v] if k in ("x", "y") and isinstance(v, int) else v
                for k, v in d.items()}

    spec["traces"] = [res(t) for t in spec["traces"]]
    for f in spec["frames"].values():
        f["data"] = [res(d) for d in f["data"]]
    return html, spec


def test_png_and_nan_guard():
    assert figure_png(_fig()).startswith(b"\x89PNG")
    # the face's policy: a missing value is a gap, as in every plot of the library
    assert figure_png(_fig(np.nan)).startswith(b"\x89PNG")
    fig = Figure()
    fig.add_subplot().plot([0, 1], [np.nan, np.inf])
    with pytest.raises(ValueError, match="no finite value"):
        figure_png(fig)
    with pytest.raises(TypeError, match="Figure"):
        figure_png("not a figure")


def test_interactive_figure_redraws_and_says_it_runs_live(monkeypatch):
    shown = []

    class Handle:
        def update(self, obj):
            shown.append(("update", obj))

    def fake_display(obj, display_id=False):
        shown.append(("display", obj))
        return Handle() if display_id else None

    monkeypatch.setattr("IPython.display.display", fake_display)
    slider = w.FloatSlider(value=1.0, min=0, max=2)
    calls = []

    def plot(a):
        calls.append((a, slider.disabled))
        return _fig(a)

    interactive_figure(plot, {"a": slider})
    slider.value = 1.5
    assert calls == [(1.0, False), (1.5, True)]  # busy (disabled) while it redraws
    assert [kind for kind, _ in shown] == ["display", "display", "display", "update"]
    assert LIVE_NOTE in shown[1][1].data
    assert "dt-live-only" in shown[2][1]._dom_classes
    assert not slider.disabled  # disabled while redrawing, re-enabled after


def test_interactive_figure_rejects_bad_controls():
    with pytest.raises(ValueError):
        interactive_figure(_fig, {})
    with pytest.raises(TypeError):
        interactive_figure(42, {"a": w.FloatSlider()})


def test_compact_keeps_gaps_and_four_digits():
    assert compact([1.23456, np.inf, np.nan, -2]) == [1.235, None, None, -2.0]


def test_build_precomputes_every_state_and_bounds_the_grid():
    c = [Control("a", "a", (1.0, 2.0), 1), Control("b", "b", ("x", "y", "z"), kind="select")]
    kf = build(c, lambda a, b: {"data": [{"y": [a, len(b)]}], "title": f"{a}{b}"},
               [{"type": "scatter"}], {})
    html, spec = _spec(kf)
    assert set(spec["frames"]) == {f"{i},{j}" for i in range(2) for j in range(3)}
    assert spec["frames"]["1,2"]["data"][0]["y"] == [2.0, 1.0]
    assert kf.default_key() == "1,0"
    assert html.count('type="range"') == 1 and html.count("<select") == 1
    with pytest.raises(ValueError, match="max_frames"):
        build(c, lambda a, b: {}, [], {}, max_frames=5)
    with pytest.raises(ValueError):
        Control("a", "a", ())


def test_explore_friction_changes_with_mu_sb():
    kf = widgets.explore_friction()
    html, spec = _spec(kf)
    names = [c["name"] for c in spec["controls"]]
    assert names == ["mu_sb", "gamma_b"]
    d = spec["controls"][0]["default"]
    assert spec["controls"][0]["shown"][d] == "0.8"  # the printed law first
    g = spec["controls"][1]["default"]
    a = spec["frames"][f"{d},{g}"]["data"]
    b = spec["frames"][f"{d + 2},{g}"]["data"]
    assert a[2]["y"] != b[2]["y"]  # stick segment follows T_sb mu_sb
    assert a[0]["y"] != b[0]["y"]
    assert len(html) < 120_000  # equal arrays (x, the printed law) stored once
    assert "eq:" not in html and "tab:" not in html


def test_explore_legendre_projection_converges():
    kf = widgets.explore_legendre(names=("exp", "step"), N=(0, 2, 6))
    _, spec = _spec(kf)
    gaps = [spec["frames"][f"0,{j}"]["data"][3]["y"][0] for j in range(3)]
    assert gaps[0] > gaps[1] > gaps[2] >= 0
    with pytest.raises(ValueError):
        widgets.explore_legendre(names=("nope",))


def test_explore_lumped_small_grid():
    kf = widgets.explore_lumped(omega0=(5.0, 10.0), kp=(1e-3,), t_end=5.0)
    _, spec = _spec(kf)
    z_a = spec["frames"]["0,0"]["data"][0]["y"]
    z_b = spec["frames"]["1,0"]["data"][0]["y"]
    assert z_a != z_b and all(v is None or np.isfinite(v) for v in z_a)
    with pytest.raises(ValueError):
        widgets.explore_lumped(t_end=-1.0)


class _Bound:
    def __init__(self, x):
        self.X_bound = x


class _Curve:
    parameter = "ki"

    def __init__(self, values, xb):
        self.values = tuple(values)
        self.bounds = tuple(_Bound(x) for x in xb)

    @property
    def x_bound(self):
        return np.array([b.X_bound for b in self.bounds])


def test_explore_bound_gains_marks_uncertified_points():
    curves = {1e-3: _Curve([1, 5, 10], [20.0, 25.0, np.inf]),
              2e-3: _Curve([1, 5, 10], [30.0, np.inf, np.inf])}
    kf = widgets.explore_bound_gains(curves)
    _, spec = _spec(kf)
    assert spec["controls"][0]["default"] == 0
    f0, f1 = spec["frames"]["0"], spec["frames"]["1"]
    assert f0["data"][0]["y"] == [20.0, 25.0, None]  # gap, never a number
    assert f0["data"][1]["x"] == [10.0] and f1["data"][1]["x"] == [5.0, 10.0]
    assert "2 of 3" in f0["title"]
    with pytest.raises(ValueError):
        widgets.explore_bound_gains({})
