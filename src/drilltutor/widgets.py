"""Interactive figures for the book's chapters (ipywidgets), with a static fallback.

A rendered page has no kernel, so :func:`interactive_figure` first displays the figure for
the controls' default values as an ordinary image output (it stays in the stored notebook
and in the HTML), then the controls.  With a live kernel, moving a control redraws that same
display in place.
"""

from __future__ import annotations

import io
from collections.abc import Callable, Mapping
from typing import Any

import ipywidgets as widgets
import numpy as np
from IPython.display import Image, display
from matplotlib.figure import Figure

__all__ = ["interactive_figure", "figure_png"]


def figure_png(fig: Figure, dpi: int = 100) -> bytes:
    """Render a Figure to PNG bytes (refusing figures whose data contain NaN)."""
    if not isinstance(fig, Figure):
        raise TypeError(f"plot function must return a matplotlib Figure, got {type(fig).__name__}")
    for ax in fig.axes:
        for line in ax.get_lines():
            if not np.all(np.isfinite(np.asarray(line.get_ydata(), dtype=float))):
                raise ValueError(f"line {line.get_label()!r} contains non-finite values")
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=dpi, bbox_inches="tight")
    return buf.getvalue()


def interactive_figure(
    plot_fn: Callable[..., Figure],
    controls: Mapping[str, widgets.ValueWidget],
    *,
    columns: int = 3,
    continuous_update: bool = False,
) -> None:
    """Display ``plot_fn(**defaults)`` as a static image, then controls that redraw it.

    Parameters
    ----------
    plot_fn
        Called with one keyword argument per control; must return a Figure.
    controls
        Mapping from keyword name to an ipywidgets value widget (slider, dropdown, ...).
    columns
        Controls per row.
    continuous_update
        Redraw while a slider is dragged (default: only on release).

    Both the image and the controls are displayed; nothing is returned, so a cell that
    ends with this call shows each exactly once.
    """
    if not callable(plot_fn):
        raise TypeError("plot_fn must be callable")
    if not controls:
        raise ValueError("controls must name at least one widget")
    for name, w in controls.items():
        if not hasattr(w, "value"):
            raise TypeError(f"control {name!r} has no value")
        if hasattr(w, "continuous_update"):
            w.continuous_update = continuous_update

    def values() -> dict[str, Any]:
        return {name: w.value for name, w in controls.items()}

    handle = display(Image(figure_png(plot_fn(**values()))), display_id=True)
    status = widgets.HTML("")

    def redraw(_change: Any = None) -> None:
        try:
            png = figure_png(plot_fn(**values()))
        except (ValueError, TypeError) as exc:  # bad combination of slider values
            status.value = f"<span style='color:#b00'>{exc}</span>"
            return
        status.value = ""
        handle.update(Image(png))

    for w in controls.values():
        w.observe(redraw, names="value")
    items = list(controls.values())
    rows = [widgets.HBox(items[i : i + columns]) for i in range(0, len(items), columns)]
    box = widgets.VBox([*rows, status])
    display(box)
