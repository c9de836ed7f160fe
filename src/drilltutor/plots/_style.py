"""The one style of the book's figures.

Figures are 7 in wide, drawn at 110 dpi with 12.5-14.5 pt text, so that in the 672 px column
of a 1280 px screen the text in a figure reads at least at the body text's 16 px (the phone
rendering of :mod:`._phone` does the same at 390 px); ``layout="constrained"`` keeps titles,
labels and outside legends on the canvas.  :func:`styled` wraps every public plot function:
the figure is built inside the style and its text sizes are enforced afterwards (tick labels
are created lazily, at draw time, outside any ``rc_context``).
"""

from __future__ import annotations

import functools
from collections.abc import Callable, Sequence
from typing import Any, TypeVar

from matplotlib.figure import Figure

WIDTH = 7.0  # [in]
DPI = 110
SIZES = {"tick": 12.5, "label": 13.5, "title": 14.5, "legend": 12.5}
STYLE = {
    "font.size": 12.5,
    "axes.titlesize": SIZES["title"],
    "axes.labelsize": SIZES["label"],
    "xtick.labelsize": SIZES["tick"],
    "ytick.labelsize": SIZES["tick"],
    "legend.fontsize": SIZES["legend"],
    "legend.frameon": False,
    "lines.linewidth": 1.8,
    "axes.grid": True,
    "grid.alpha": 0.3,
    "figure.dpi": DPI,
    "savefig.dpi": DPI,
    "image.cmap": "viridis",
}

F = TypeVar("F", bound=Callable[..., Any])


def new_figure(height: float = 4.2, width: float = WIDTH) -> Figure:
    """A constrained-layout Figure of the book's width."""
    return Figure(figsize=(width, height), dpi=DPI, layout="constrained")


def legend_outside(fig: Figure, axes: Sequence[Any] | None = None, *, ncols: int | None = None,
                   where: str = "lower center") -> None:
    """One legend for the figure, outside the data (below the axes by default).

    Handles are collected from ``axes`` (default: all) and deduplicated by label.
    """
    handles, labels = [], []
    for ax in axes if axes is not None else fig.axes:
        for h, lab in zip(*ax.get_legend_handles_labels(), strict=True):
            if lab and not lab.startswith("_") and lab not in labels:
                handles.append(h)
                labels.append(lab)
        if ax.get_legend() is not None:
            ax.get_legend().remove()
    if handles:
        n = ncols or min(len(labels), 2 if max(len(x) for x in labels) > 22 else 3)
        fig.legend(handles, labels, loc=f"outside {where}", ncols=n, markerscale=2.0)


def enforce_sizes(fig: Figure) -> Figure:
    """Every text of the figure at the book's size (at least, for titles)."""
    for ax in fig.axes:
        ax.tick_params(labelsize=SIZES["tick"])
        ax.xaxis.label.set_fontsize(SIZES["label"])
        ax.yaxis.label.set_fontsize(SIZES["label"])
        ax.title.set_fontsize(SIZES["title"])
        if ax.get_legend() is not None:
            for t in ax.get_legend().get_texts():
                t.set_fontsize(SIZES["legend"])
        for t in ax.texts:
            t.set_fontsize(max(t.get_fontsize(), SIZES["tick"]))
    for leg in fig.legends:
        for t in leg.get_texts():
            t.set_fontsize(SIZES["legend"])
    if fig._suptitle is not None:
        fig._suptitle.set_fontsize(SIZES["title"])
    return fig


def styled(fn: F) -> F:
    """Build the figure inside the book's style, then enforce its text sizes."""
    @functools.wraps(fn)
    def wrapper(*args: Any, **kwargs: Any):
        import matplotlib as mpl

        with mpl.rc_context(STYLE):
            fig = fn(*args, **kwargs)
        return enforce_sizes(fig) if isinstance(fig, Figure) else fig

    return wrapper  # type: ignore[return-value]
