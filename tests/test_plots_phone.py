"""The phone rendering of a book figure: narrower, panels stacked, text readable at 390 px,
the caller's figure untouched, and carried in the PNG output's metadata."""

import base64
import io

import pytest
from matplotlib.ticker import FuncFormatter
from PIL import Image

from drilltutor.plots import _style
from drilltutor.plots._phone import (
    PHONE_KEY,
    PHONE_WIDTH,
    desktop_png,
    figure_png_bundle,
    phone_png,
)

PHONE_COLUMN_PX = 342  # the article column of a 390 px wide screen
DESKTOP_COLUMN_PX = 672  # the article column of a 1280 px wide screen
BODY_PX = 16.0


def _two_panels():
    fig = _style.new_figure(3.5)
    left, right = fig.subplots(1, 2)
    for ax, name in ((left, "first panel"), (right, "second panel")):
        ax.plot([0, 1, 2], [0, 1, 4], label=f"{name} line")
        ax.set_xlabel("time t [s]")
        ax.set_ylabel("speed [rad/s]")
        ax.set_title(f"Bit speed, {name}")
    _style.legend_outside(fig)
    return _style.enforce_sizes(fig)


def _info(png: bytes):
    im = Image.open(io.BytesIO(png))
    return im.size, im.text


def test_phone_png_stacks_panels_and_leaves_the_figure_alone():
    fig = _two_panels()
    before = (fig.get_size_inches().tolist(), [ax.get_position().bounds for ax in fig.axes],
              fig.axes[0].get_title())
    (w, h), text = _info(phone_png(fig))
    assert text["drilltutor-layout"] == "phone"
    assert w < 1.3 * PHONE_WIDTH * _style.DPI  # about the phone width (tight bbox)
    assert h > w  # two panels one above the other
    after = (fig.get_size_inches().tolist(), [ax.get_position().bounds for ax in fig.axes],
             fig.axes[0].get_title())
    assert after == before


@pytest.mark.parametrize("render,column", [(desktop_png, DESKTOP_COLUMN_PX),
                                           (phone_png, PHONE_COLUMN_PX)])
def test_text_reads_at_body_size_in_its_column(render, column):
    (w, _), text = _info(render(_two_panels()))
    shown = min(column, w)
    assert float(text["drilltutor-font-px"]) * shown / w >= BODY_PX


def test_the_desktop_text_would_be_too_small_on_a_phone():
    # the reason for a second rendering: the desktop PNG shrunk into the phone column
    (w, _), text = _info(desktop_png(_two_panels()))
    assert float(text["drilltutor-font-px"]) * PHONE_COLUMN_PX / w < 0.6 * BODY_PX


def test_bundle_carries_both_renderings():
    data, meta = figure_png_bundle(_two_panels())
    desk, phone = base64.b64decode(data), base64.b64decode(meta[PHONE_KEY])
    assert _info(desk)[1]["drilltutor-layout"] == "desktop"
    assert _info(phone)[1]["drilltutor-layout"] == "phone"


def test_an_unpicklable_figure_still_displays():
    fig = _two_panels()
    fig.axes[0].xaxis.set_major_formatter(FuncFormatter(lambda v, _: f"{v:g}"))
    data, meta = figure_png_bundle(fig)
    assert _info(base64.b64decode(data))[1]["drilltutor-layout"] == "desktop"
    assert meta == {}


def test_every_library_figure_pickles_for_its_phone_rendering():
    from test_plots_style import _figures

    for name, make in _figures().items():
        (w, _), text = _info(phone_png(make()))
        assert text["drilltutor-layout"] == "phone", name
        seen = float(text["drilltutor-font-px"]) * min(PHONE_COLUMN_PX, w) / w
        assert seen >= BODY_PX, (name, w, text["drilltutor-smallest-text"])


@pytest.mark.parametrize("which", ["title", "ylabel"])
def test_a_wrapped_text_fits_its_place(which):
    from drilltutor.plots._phone import _length, _wrap_drawn

    fig = _style.new_figure(2.7, width=PHONE_WIDTH)
    ax = fig.subplots()
    ax.plot([0, 1], [0, 1])
    long = r"Shifted Legendre polynomials of the pipe, $k \leq 5$, at the paper's point"
    text = ax.set_title(long) if which == "title" else ax.set_ylabel(long)
    fig.draw_without_rendering()
    box = ax.get_window_extent()
    avail = 1.05 * (box.width if which == "title" else box.height)
    assert _length(text) > avail  # too long before
    _wrap_drawn(text, avail)
    assert "\n" in text.get_text() and _length(text) <= avail
    assert text.get_text().replace("\n", " ") == long  # only broken between words


def test_a_png_carries_its_text_chunks_after_the_header():
    size, info = _info(desktop_png(_two_panels()))
    assert info["drilltutor-layout"] == "desktop"
    assert float(info["drilltutor-font-px"]) == pytest.approx(12.5 * _style.DPI / 72, rel=1e-3)
    assert info["drilltutor-smallest-text"]  # a tick label: only there once the figure is drawn
