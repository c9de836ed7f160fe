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
import struct
import zlib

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


def _text_chunk(key: str, value: str) -> bytes:
    """A PNG ``tEXt`` chunk (Latin-1 keyword and text, as PIL writes them)."""
    data = key.encode("latin-1") + b"\0" + value.encode("latin-1", "replace")
    return (struct.pack(">I", len(data)) + b"tEXt" + data
            + struct.pack(">I", zlib.crc32(b"tEXt" + data) & 0xFFFFFFFF))


_IHDR_END = 8 + 4 + 4 + 13 + 4  # signature, then the IHDR chunk (length, type, data, CRC)


def _png(fig: Figure, layout: str) -> bytes:
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=DPI, bbox_inches="tight")
    # the saving drew the figure, so its tick labels exist: the smallest text is measured
    # now and its chunks put after the header, instead of a draw of their own before it
    px, text = _smallest_text(fig)
    meta = {"drilltutor-layout": layout, "drilltutor-font-px": f"{px:.2f}",
            "drilltutor-smallest-text": text[:60]}
    png = buf.getvalue()
    chunks = b"".join(_text_chunk(k, v) for k, v in meta.items())
    return png[:_IHDR_END] + chunks + png[_IHDR_END:]


_UNPICKLABLE = (pickle.PicklingError, AttributeError, TypeError)


def _copy(fig: Figure) -> Figure:
    """A deep copy (by pickling): the caller's figure stays as drawn."""
    return pickle.loads(pickle.dumps(fig))


def _desktop(fig: Figure) -> bytes:
    """Lay ``fig`` out for the column, in place, and render it."""
    # a legend or label added in a notebook after the plot function gets the book's size,
    # and a legend made wider than the figure there gets fewer columns
    enforce_sizes(fig)
    if fig.legends or fig._suptitle is not None:
        fig.draw_without_rendering()  # one draw measures the legends and the title
        if fig._suptitle is not None:
            _wrap_drawn(fig._suptitle, 0.95 * fig.bbox.width)
        if any(_legend_overflow(fig, leg) > 1.0 for leg in fig.legends):
            _relegend(fig)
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
    """Width of a legend over the width it may take (``<= 1``: it fits).

    A legend's size does not depend on where it is placed, so it is measured with the
    figure's renderer without drawing the figure."""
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


def _length(text: Text) -> float:
    """Display pixels a text takes along its direction (a y label reads upwards)."""
    box = text.get_window_extent()
    return box.height if abs(text.get_rotation() % 180.0 - 90.0) < 45.0 else box.width


def _wrap_drawn(text: Text, avail: float) -> None:
    """Break ``text`` (of a drawn figure) between words until it fits ``avail`` display
    pixels along its direction, or its lines are 8 characters long."""
    s = text.get_text()
    if not s.strip():
        return
    length = _length(text)  # a text's extent is laid out again from its string: no draw
    if length <= avail:
        return
    flat = s.replace("\n", " ")
    limit = max(8, int(max(len(line) for line in s.split("\n")) * avail / length * 0.95))
    while True:  # the limit falls by at least one character a turn: at most its length
        text.set_text(_broken(flat, limit))
        if limit <= 8 or _length(text) <= avail:
            return
        limit = max(8, int(0.9 * limit))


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
    for ax in axes:
        _fewer_ticks(ax)
    # one draw measures every title and label against its axes: wrapping one of them
    # changes the height of the axes, not their width
    phone.draw_without_rendering()
    for ax in axes:
        box = ax.get_window_extent()
        # a title or x label is centred on its axes: wider than them, it leaves the figure
        _wrap_drawn(ax.title, 1.05 * box.width)
        _wrap_drawn(ax.xaxis.label, 1.05 * box.width)
        _wrap_drawn(ax.yaxis.label, 1.05 * box.height)
    if phone._suptitle is not None:
        _wrap_drawn(phone._suptitle, 0.95 * phone.bbox.width)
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
