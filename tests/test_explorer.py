"""The explorer: one definition, a live and a kernel-free rendering; inline numbers."""

from __future__ import annotations

import json
import threading
import time

import numpy as np
import pytest

from drilltutor import DrilltutorError, inline
from drilltutor.explorer import Choice, Explorer, Slider, plot_layout

CALLS: list[dict] = []


def _compute(a, kind):
    CALLS.append({"a": a, "kind": kind})
    x = np.linspace(0.0, 1.0, 11)
    y = np.sin(a * x) if kind == "sin" else np.cos(a * x)
    y[3] = np.nan  # a gap, never a NaN in the page
    return {"data": [{"x": x, "y": y}], "title": f"a = {a:.3g}",
            "summary": f"max {np.nanmax(y):.3f}"}


def _explorer(compute=_compute):
    return Explorer([Slider("a", "a", 0.1, 5.0, (0.5, 1.0, 2.0), 1.0),
                     Choice("kind", "kind", ("sin", "cos"))],
                    compute, [{"type": "scatter", "mode": "lines", "name": "y"}],
                    plot_layout("x", "y"))


@pytest.mark.parametrize("kw", [
    {"lo": 1.0, "hi": 1.0}, {"lo": 0.0, "hi": 1.0, "log": True}, {"grid": (7.0,)},
    {"default": -1.0}, {"grid": ()}, {"lo": float("nan")},
])
def test_slider_refuses_bad_ranges(kw):
    base = {"name": "a", "label": "a", "lo": 0.1, "hi": 5.0, "grid": (1.0,), "default": 1.0}
    with pytest.raises(DrilltutorError):
        Slider(**{**base, **kw})


def test_choice_and_explorer_refusals():
    with pytest.raises(DrilltutorError):
        Choice("k", "k", ())
    with pytest.raises(DrilltutorError):
        Choice("k", "k", ("a",), default="b")
    with pytest.raises(DrilltutorError):
        Explorer([], _compute, [], {})
    ex = _explorer()
    with pytest.raises(DrilltutorError):
        ex.respond(b=1.0)
    with pytest.raises(DrilltutorError):
        ex.respond(kind="tan")


def test_respond_clips_caches_and_cleans():
    ex = _explorer()
    CALLS.clear()
    r = ex.respond(a=9.0)  # beyond the range: clipped to hi
    assert r.values["a"] == 5.0 and not r.cached and r.seconds >= 0
    assert r.frame["data"][0]["y"][3] is None  # NaN became a gap
    assert r.frame["summary"].startswith("max")
    again = ex.respond(a=5.0 + 1e-12)  # float noise of a slider hits the cache
    assert again.cached and len(CALLS) == 1


def test_static_rendering_is_the_grid_and_seeds_the_cache():
    ex = _explorer()
    CALLS.clear()
    kf = ex.static()
    assert len(kf.frames) == 6 == ex.grid_size() == len(CALLS)
    html = kf._repr_html_()
    assert "cdn" not in html.lower() and "http" not in html.split("<script>")[-1]
    spec = kf.spec()
    assert any(f.get("summary") for f in spec["frames"].values())
    assert ex.respond(a=2.0, kind="cos").cached
    bundle = ex._repr_mimebundle_()
    assert {"text/html", "application/vnd.plotly.v1+json"} <= set(bundle)
    assert "application/vnd.jupyter.widget-view+json" not in bundle  # no kernel here
    json.dumps(bundle["application/vnd.plotly.v1+json"], allow_nan=False)


def test_live_view_drops_superseded_requests():
    pytest.importorskip("ipywidgets")
    pytest.importorskip("plotly")
    from drilltutor.explorer import _LiveView

    gate = threading.Event()
    seen = []

    def slow(a, kind):
        seen.append(a)
        if len(seen) > 1:  # the default is computed at start; later answers wait for the gate
            gate.wait(10)
        return _compute(a, kind)

    view = _LiveView(_explorer(slow))
    slider = view.inputs["a"]
    for v in (1.5, 2.5, 3.5, 4.5):  # a drag: four moves while the first one computes
        slider.value = v
    gate.set()
    deadline = time.monotonic() + 20
    while (view._running or view._pending) and time.monotonic() < deadline:
        time.sleep(0.02)
    assert not view._running
    assert seen[1] == 1.5 and seen[-1] == pytest.approx(4.5)
    assert len(seen) <= 3  # the default, the first move, the last one: the middle ones dropped
    assert view.answers == 1 and "#1" in view.status.value
    assert view.fig.layout.title.text == "a = 4.5"


def test_inline_expressions_and_check(tmp_path):
    md = "x is {eval}`f'{x:.2f}'`, again {eval}`f'{x:.2f}'`, and {eval}`n`."
    assert inline.expressions(md) == ["f'{x:.2f}'", "n"]
    ok = {"status": "ok", "data": {"text/plain": "'1.50'"}, "metadata": {}}
    assert inline.shown(ok) == "1.50"
    cell = {"cell_type": "markdown", "source": md, "metadata": {"user_expressions": [
        {"expression": "f'{x:.2f}'", "result": ok},
        {"expression": "n", "result": {"status": "ok", "data": {"text/plain": "3"}}}]}}
    nb = tmp_path / "c.ipynb"
    nb.write_text(json.dumps({"cells": [cell]}))
    assert "All 2 numbers" in inline.check(nb, {"x": 1.5, "n": 3})
    with pytest.raises(inline.StaleNumbersError, match="stored '1.50', this run '1.60'"):
        inline.check(nb, {"x": 1.6, "n": 3})
    cell["metadata"]["user_expressions"].pop()
    nb.write_text(json.dumps({"cells": [cell]}))
    with pytest.raises(inline.StaleNumbersError, match="not stored"):
        inline.check(nb, {"x": 1.5, "n": 3})
