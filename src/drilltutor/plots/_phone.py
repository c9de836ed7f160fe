"""PNG renderings of a book figure for the 1280 px column and for a 390 px phone.

A figure drawn 7 in wide is shrunk to about 342 px on a phone, so its 12.5 pt text reads at
about 8 px.  No single image serves both widths, so every figure the book shows is rendered
twice: as drawn (:func:`desktop_png`) and re-laid out for a phone (:func:`phone_png`): a copy
3.4 in wide, panels stacked in one column, the legend in one or two columns below, titles
wrapped, fewer ticks.  Text keeps its size in points, so on the phone it reads at the size
of the body text.  The book's Sphinx extension puts the phone image next to the desktop one
and a CSS media query shows one of them.

Each PNG carries text chunks: ``drilltutor-layout`` (``"desktop"`` or ``"phone"``),
``drilltutor-font-px`` (the smallest text of the figure in image pixels), so the browser test
can compute the size at which a reader sees the text, and ``drilltutor-smallest-text`` (that
text, to find it).
"""

from __future__ import annotations

import base64
import io
import pickle

from matplotlib.figure import Figure
from matplotlib.text import Text
from matplotlib.ticker import AutoLocator, MaxNLocator

from ._style import DPI, enforce_sizes

__all__ = ["PHONE_WIDTH", "PHONE_KEY", "desktop_png", "phone_png", "figure_png_bundle"]

PHONE_WIDTH = 3.4  # [in]: 12.5 pt text reads at 16.9 px in the 342 px phone column
PANEL_HEIGHT = 2.7  # [in] per stacked panel on the phone
LEGEND_ROW = 0.3  # [in] per legend row below the panels
#: Output-metadata key under which a PNG output carries its phone rendering (base64).
PHONE_KEY = "drilltutor-phone"


def _smallest_text(fig: Figure) -> tuple[float, str]:
    """Size in image pixels and content of the smallest visible, non-empty text."""
    texts = [(t.get_fontsize(), t.get_text().strip()) for t in fig.findobj(Text)
             if t.get_visible() and t.get_text().strip()]
    size, text = min(texts, default=(0.0, ""))
    return size * DPI / 72.0, text


def _png(fig: Figure, layout: str) -> bytes:
    fig.draw_without_rendering()  # tick labels exist only once drawn
    px, text = _smallest_text(fig)
    meta = {"drilltutor-layout": layout, "drilltutor-font-px": f"{px:.2f}",
            "drilltutor-smallest-text": text[:60].encode("latin-1", "replace").decode("latin-1")}
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=DPI, bbox_inches="tight", metadata=meta)
    return buf.getvalue()


_UNPICKLABLE = (pickle.PicklingError, AttributeError, TypeError)


def _copy(fig: Figure) -> Figure:
    """A deep copy (by pickling): the caller's figure stays as drawn."""
    return pickle.loads(pickle.dumps(fig))


def _desktop(fig: Figure) -> bytes:
    """Lay ``fig`` out for the column, in place, and render it."""
    # a legend or label added in a notebook after the plot function gets the book's size,
    # and a legend made wider than the figure there gets fewer columns
    enforce_sizes(fig)
    if any(_legend_overflow(fig, leg) > 1.0 for leg in fig.legends):
        _relegend(fig)
    if fig._suptitle is not None:
        _wrap_to(fig._suptitle, fig, 0.95 * fig.bbox.width)
    return _png(fig, "desktop")


def desktop_png(fig: Figure) -> bytes:
    """The figure as drawn (the book's 7 in width, the book's text sizes), as PNG bytes.

    Parameters
    ----------
    fig
        A figure of :mod:`drilltutor.plots` (laid out on a copy; an unpicklable one is laid
        out itself).

    Returns
    -------
    bytes
        PNG at the book's dpi, tagged ``drilltutor-layout = desktop``.
    """
    try:
        fig = _copy(fig)
    except _UNPICKLABLE:
        pass
    return _desktop(fig)


def _main_axes(fig: Figure) -> list:
    """Axes placed by a grid spec, colour bars excluded, in reading order."""
    axes = [ax for ax in fig.axes
            if ax.get_subplotspec() is not None and not hasattr(ax, "_colorbar")]
    return sorted(axes, key=lambda ax: (ax.get_subplotspec().rowspan.start,
                                        ax.get_subplotspec().colspan.start))


def _stack(fig: Figure, axes: list) -> int:
    """Put the panels in one column (reading order); return the number of rows."""
    spans = {(a.get_subplotspec().rowspan.start, a.get_subplotspec().colspan.start)
             for a in axes}
    n = len(spans)
    if n <= 1 or len({c for _, c in spans}) == 1:
        return max(n, 1)
    grid = fig.add_gridspec(n, 1)
    order = sorted(spans)
    for ax in axes:
        ss = ax.get_subplotspec()
        ax.set_subplotspec(grid[order.index((ss.rowspan.start, ss.colspan.start)), 0])
    return n


def _legend_overflow(fig: Figure, leg) -> float:
    """Width of a legend over the width it may take (``<= 1``: it fits)."""
    fig.draw_without_rendering()
    return leg.get_window_extent().width / (0.92 * fig.bbox.width)


def _fit_legend(fig: Figure, handles: list, labels: list[str], size: float | None,
                most: int):
    """A legend below the panels in the most columns (up to ``most``) that fit, else one
    column of wrapped labels."""
    def make(ncols: int, texts: list[str]):
        # the handles are the old legend's proxies, already at its marker scale
        return fig.legend(handles, texts, loc="outside lower center", ncols=ncols,
                          fontsize=size, frameon=False)

    for ncols in range(min(most, len(labels)), 0, -1):
        leg = make(ncols, labels)
        over = _legend_overflow(fig, leg)
        if over <= 1.0:
            return leg, ncols
        leg.remove()
    limit = max(8, int(max(len(s) for s in labels) / over * 0.9))
    return make(1, [_broken(s, limit) for s in labels]), 1


def _relegend(fig: Figure, most: int | None = None) -> int:
    """Figure legends again, below the panels (:func:`_fit_legend`), in at most ``most``
    columns (``None``: as many as they had); return the text rows."""
    rows = 0
    for old in list(fig.legends):
        handles, labels = old.legend_handles, [t.get_text() for t in old.get_texts()]
        size = old.get_texts()[0].get_fontsize() if labels else None
        cols = most or getattr(old, "_ncols", 1)
        old.remove()
        if labels:
            leg, ncols = _fit_legend(fig, handles, labels, size, cols)
            lines = [t.get_text().count("\n") + 1 for t in leg.get_texts()]
            rows += -(-sum(lines) // ncols)
    return rows


def _words(s: str) -> list[str]:
    """Words of a label, a ``$...$`` math span kept as one word (mathtext cannot break)."""
    words: list[str] = []
    for w in s.split(" "):
        if words and words[-1].count("$") % 2 == 1:
            words[-1] += " " + w
        else:
            words.append(w)
    return words


def _broken(s: str, limit: int) -> str:
    """``s`` broken between words into lines of about ``limit`` characters."""
    lines, line = [], ""
    for w in _words(s):
        if line and len(line) + 1 + len(w) > limit:
            lines.append(line)
            line = w
        else:
            line = f"{line} {w}" if line else w
    return "\n".join([*lines, line])


def _wrap_to(text: Text, fig: Figure, avail: float) -> None:
    """Break ``text`` into lines until it fits ``avail`` display pixels (between words)."""
    s = text.get_text()
    if not s.strip():
        return
    fig.draw_without_rendering()
    width = text.get_window_extent().width
    if width > avail:
        longest = max(len(line) for line in s.split("\n"))
        text.set_text(_broken(s.replace("\n", " "), max(8, int(longest * avail / width * 0.95))))


def _fewer_ticks(ax) -> None:
    for axis in (ax.xaxis, ax.yaxis):
        if isinstance(axis.get_major_locator(), AutoLocator):
            axis.set_major_locator(MaxNLocator(nbins=4, steps=[1, 2, 2.5, 5, 10]))


def phone_png(fig: Figure) -> bytes:
    """The figure re-laid out for a 390 px phone, as PNG bytes; ``fig`` is not changed.

    Parameters
    ----------
    fig
        A figure of :mod:`drilltutor.plots` (constrained layout).

    Returns
    -------
    bytes
        PNG 3.4 in wide at the book's dpi, tagged ``drilltutor-layout = phone``.
    """
    return _phone(_copy(fig))


def _phone(phone: Figure) -> bytes:
    """Lay ``phone`` (a copy) out for a phone, in place, and render it."""
    enforce_sizes(phone)
    axes = _main_axes(phone)
    rows = _stack(phone, axes)
    phone.set_size_inches(PHONE_WIDTH, rows * PANEL_HEIGHT + 0.3)
    legend_rows = _relegend(phone, most=2)
    phone.set_size_inches(PHONE_WIDTH, rows * PANEL_HEIGHT + legend_rows * LEGEND_ROW + 0.3)
    phone.draw_without_rendering()
    for ax in axes:
        _fewer_ticks(ax)
        # a title or x label is centred on its axes: wider than them, it leaves the figure
        width = ax.get_window_extent().width
        _wrap_to(ax.title, phone, 1.05 * width)
        _wrap_to(ax.xaxis.label, phone, 1.05 * width)
        _wrap_to(ax.yaxis.label, phone, 1.05 * ax.get_window_extent().height)
    if phone._suptitle is not None:
        _wrap_to(phone._suptitle, phone, 0.95 * phone.bbox.width)
    return _png(phone, "phone")


def figure_png_bundle(fig: Figure) -> tuple[str, dict[str, str]]:
    """IPython's PNG output of a figure: the desktop PNG, with the phone PNG in its metadata.

    Jupyter shows the desktop image; the book's Sphinx extension reads the metadata and adds
    the phone image.

    Parameters
    ----------
    fig
        The figure to display.

    Returns
    -------
    tuple
        ``(base64 desktop PNG, {PHONE_KEY: base64 phone PNG})``.
    """
    def b64(png: bytes) -> str:
        return base64.b64encode(png).decode("ascii")

    try:
        blob = pickle.dumps(fig)  # once: both renderings start from a copy of it
    except _UNPICKLABLE:
        # a figure holding an unpicklable artist still displays; the book's browser test
        # then reports its phone text as too small
        return b64(_desktop(fig)), {}
    return b64(_desktop(pickle.loads(blob))), {PHONE_KEY: b64(_phone(pickle.loads(blob)))}
