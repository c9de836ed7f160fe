"""The explorer: one definition, a live and a kernel-free rendering; inline numbers."""

from __future__ import annotations

import json
import threading
import time

import numpy as np
import pytest

from drilltutor import DrilltutorError, inline
from drilltutor.explorer import (
    STATIC_GRID_ENV,
    Choice,
    Explorer,
    Slider,
    plot_layout,
    static_grid_wanted,
)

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


def test_static_rendering_is_the_grid_and_seeds_the_cache(monkeypatch):
    monkeypatch.setenv(STATIC_GRID_ENV, "1")  # as tools/execute.py runs the book's kernels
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
    assert bundle["text/html"] == html  # the grid, stored
    json.dumps(bundle["application/vnd.plotly.v1+json"], allow_nan=False)


def test_a_kernel_run_computes_the_default_only_then_on_demand(monkeypatch):
    monkeypatch.delenv(STATIC_GRID_ENV, raising=False)  # Jupyter, nbval, the JupyterLab test
    assert not static_grid_wanted()
    ex = _explorer()
    CALLS.clear()
    bundle = ex._repr_mimebundle_()
    assert CALLS == [{"a": 1.0, "kind": "sin"}]  # the default state, nothing else
    assert "dt-kernelfree" not in bundle["text/html"] and "explorer over a, kind" \
        in bundle["text/html"].lower()
    assert bundle["application/vnd.plotly.v1+json"]["layout"]["title"]["text"] == "a = 1"
    assert not ex.respond(a=2.0, kind="cos").cached and len(CALLS) == 2  # on demand
    assert ex.respond(a=2.0, kind="cos").cached and len(CALLS) == 2      # then cached
    monkeypatch.setenv(STATIC_GRID_ENV, "0")
    assert not static_grid_wanted()  # only "1" switches it on


def test_tools_execute_stores_the_grid(tmp_path):
    """The storing run (tools/execute.py) switches the grid on in the kernel it starts."""
    import importlib.util
    from pathlib import Path

    import nbformat

    root = Path(__file__).resolve().parents[1]
    spec = importlib.util.spec_from_file_location("dt_execute", root / "tools" / "execute.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    assert mod.kernel_env()[STATIC_GRID_ENV] == "1"
    nb = nbformat.v4.new_notebook()
    nb.cells = [nbformat.v4.new_code_cell(
        "import os\n"
        "from drilltutor.explorer import Choice, Explorer, Slider, plot_layout\n"
        "calls = []\n"
        "def f(a, kind):\n"
        "    calls.append(a)\n"
        "    return {'data': [{'x': [0, 1], 'y': [0, a]}], 'title': str(a)}\n"
        "ex = Explorer([Slider('a', 'a', 0.1, 5.0, (0.5, 1.0, 2.0), 1.0),\n"
        "               Choice('kind', 'kind', ('sin', 'cos'))], f, [{'type': 'scatter'}],\n"
        "              plot_layout('x', 'y'))\n"
        "ex"), nbformat.v4.new_code_cell("len(calls)")]
    path = tmp_path / "t.ipynb"
    nbformat.write(nb, path)
    mod.execute(path, timeout=120)
    out = nbformat.read(path, as_version=4)
    html = out.cells[0].outputs[0]["data"]["text/html"]
    assert "dt-kernelfree" in html  # the kernel-free figure with its grid
    assert out.cells[1].outputs[0]["data"]["text/plain"] == "6"  # every grid state, once


def test_live_view_drops_superseded_requests():
    pytest.importorskip("ipywidgets")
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
    assert view.figure["layout"]["title"]["text"] == "a = 4.5"
    (shown,) = view.out.outputs  # the one figure the Output shows, as Plotly's MIME bundle
    assert shown["data"]["application/vnd.plotly.v1+json"] == view.figure
    json.dumps(shown, allow_nan=False)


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


def test_shared_styles_and_log_axes():
    import plotly.graph_objects as go

    from drilltutor.explorer import TRACE_STYLES, line_trace, log_axis
    from drilltutor.explorers import available

    t = line_trace("bit", "bit", width=1.5, xaxis="x2")
    assert t["line"] == {**TRACE_STYLES["bit"], "width": 1.5} and t["xaxis"] == "x2"
    assert line_trace("b", "bit")["line"] is not TRACE_STYLES["bit"]  # a copy, never shared
    with pytest.raises(DrilltutorError):
        line_trace("b", "nope")
    go.Layout(xaxis=log_axis("ω"))  # Plotly accepts it
    for name, factory in available().items():  # every log axis: no small minor labels
        layout = factory().layout
        for key, ax in layout.items():
            if key.startswith(("xaxis", "yaxis")) and ax.get("type") == "log":
                assert ax.get("dtick") == 1 or ax.get("tickvals"), (name, key)
                assert ax.get("tickfont", layout["font"])["size"] >= 16, (name, key)


def test_dropdown_labels_are_plain_text():
    pytest.importorskip("ipywidgets")
    from drilltutor.explorer import _plain

    assert _plain("k<sub>p</sub> &amp; Ω<sub>0</sub>") == "kₚ & Ω₀"
    assert _plain("lumped H<sub>LPM</sub>") == "lumped HLPM"  # no subscript capitals: dropped
    c = Choice("m", "model", ("a", "b"), labels=("H<sub>DPM</sub>", "x<sup>2</sup>"))
    assert [o[0] for o in c.widget().options] == ["HDPM", "x²"]


def test_a_stepped_slider_answers_on_its_steps():
    s = Slider("h", "delay", 0.0, 0.1, (0.0, 0.02), 0.0, step=0.02)
    assert s.value(0.0007) == 0.0 and s.value(0.031) == 0.04 and s.value(0.3) == 0.1
    assert Slider("a", "a", 0.1, 5.0, (1.0,), 1.0).value(1.2345) == 1.2345  # no step: as is
