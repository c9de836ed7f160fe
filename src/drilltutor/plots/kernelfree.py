"""Kernel-free interactive figures: Plotly traces precomputed over a grid of control values.

A :class:`KernelFreeFigure` holds a Plotly figure (traces and layout as plain dictionaries),
its controls (sliders over a finite list of values, or a select) and one *frame* per
combination of control values: the ``x``/``y`` arrays of the traces that change.  Its HTML
repr is self-contained markup plus a small script that, on every move, hands the frame to
``Plotly.react`` -- no kernel, no network; the book serves plotly.js itself
(``tools/vendor.sh``; ``book/_ext`` adds it to the pages that hold such a figure).

Numbers are stored with 4 significant digits and non-finite values as ``null`` (a gap in
the curve, the face's policy :func:`drilltutor.validate.finite_or_nan`).
"""

from __future__ import annotations

import html
import itertools
import json
import uuid
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from ..errors import ParameterError
from ..validate import finite_or_nan

__all__ = ["Control", "KernelFreeFigure", "build", "compact"]

#: Marker class the Sphinx extension looks for to load plotly.js on a page.
CSS_CLASS = "dt-kernelfree"


@dataclass(frozen=True)
class Control:
    """One control: ``name`` (key), ``label`` (shown, may hold ``\\(..\\)`` math), the finite
    list of ``values``, the index of the default value, ``kind`` ``"slider"`` or ``"select"``,
    the format ``fmt`` used to show a numeric value and, for a slider, ``play_fps`` > 0 to add
    a play/pause button that steps through the values (an animation).

    Attributes
    ----------
    name : str
        Key of the control in the frame function's keyword arguments.
    label : str
        Text shown beside the control.
    values : tuple
        The finite list of values the control can take.
    default : int
        Index of the value shown first.
    kind : str
        ``"slider"`` or ``"select"``.
    fmt : str
        Format of a numeric value.
    play_fps : float
        Frames per second of the play button (0: no button).
    """

    name: str
    label: str
    values: tuple[Any, ...]
    default: int = 0
    kind: str = "slider"
    fmt: str = "{:g}"
    play_fps: float = 0.0

    def __post_init__(self) -> None:
        if not self.values:
            raise ParameterError(f"control {self.name!r} needs at least one value")
        if not 0 <= self.default < len(self.values):
            raise ParameterError(f"control {self.name!r}: default index out of range")
        if self.kind not in ("slider", "select"):
            raise ParameterError(f"control {self.name!r}: kind must be 'slider' or 'select'")

    def shown(self) -> list[str]:
        return [v if isinstance(v, str) else self.fmt.format(v) for v in self.values]


def compact(values: Any) -> list[float | None]:
    """A 1-D array as a JSON list: 4 significant digits, non-finite -> ``None`` (gap).

    Parameters
    ----------
    values : array_like
        Values to store in the page.

    Returns
    -------
    list
        Floats rounded to 4 significant digits, ``None`` where a value is not finite.
    """
    arr = finite_or_nan(np.ravel(values))
    return [None if np.isnan(v) else float(f"{v:.4g}") for v in arr]


@dataclass(frozen=True)
class KernelFreeFigure:
    """A Plotly figure with controls whose every state is precomputed (see module doc).

    Attributes
    ----------
    traces : tuple of dict
        Base Plotly traces.
    layout : dict
        Plotly layout.
    controls : tuple of Control
        The controls, in the order of the frame keys.
    frames : dict
        ``{"i,j,...": {"data": [...], "title": str}}`` for every combination of control indices.
    caption, alt : str
        Caption and alternative text of the figure.
    ident : str
        HTML id of the figure.
    """

    traces: tuple[dict[str, Any], ...]
    layout: dict[str, Any]
    controls: tuple[Control, ...]
    frames: dict[str, dict[str, Any]]
    caption: str = ""
    alt: str = ""
    ident: str = field(default_factory=lambda: "dtkf-" + uuid.uuid4().hex[:10])

    def default_key(self) -> str:
        return ",".join(str(c.default) for c in self.controls)

    def spec(self) -> dict[str, Any]:
        """The JSON the page script reads; equal arrays are stored once (page weight)."""
        arrays: list[list[Any]] = []
        index: dict[str, int] = {}

        def share(v: Any) -> Any:
            if not isinstance(v, list) or len(v) < 8:
                return v
            key = json.dumps(v, separators=(",", ":"))
            if key not in index:
                index[key] = len(arrays)
                arrays.append(v)
            return index[key]

        def shared(d: dict[str, Any] | None) -> dict[str, Any] | None:
            return None if d is None else {k: share(v) if k in ("x", "y") else v
                                           for k, v in d.items()}

        traces = [shared(t) for t in self.traces]
        frames = {k: {"data": [shared(d) for d in f["data"]], "title": f["title"],
                      **({"summary": f["summary"]} if f.get("summary") else {})}
                  for k, f in self.frames.items()}
        return {
            "traces": traces,
            "layout": self.layout,
            "controls": [
                {"name": c.name, "label": c.label, "shown": c.shown(), "default": c.default,
                 "kind": c.kind}
                for c in self.controls
            ],
            "frames": frames,
            "arrays": arrays,
        }

    def _controls_html(self) -> str:
        out = []
        for k, c in enumerate(self.controls):
            cid = f"{self.ident}-c{k}"
            label = f'<label for="{cid}">{c.label}</label>'
            if len(c.values) == 1:  # one precomputed value: a fixed value, never an inert control
                out.append(f'<div class="dt-kf-control dt-kf-fixed"><span>{c.label}</span>'
                           f'<input type="hidden" id="{cid}" data-k="{k}" value="0">'
                           f'<output>{html.escape(c.shown()[0])}</output></div>')
                continue
            if c.kind == "slider":
                widget = (f'<input type="range" id="{cid}" data-k="{k}" min="0" '
                          f'max="{len(c.values) - 1}" step="1" value="{c.default}">'
                          f'<output for="{cid}">{html.escape(c.shown()[c.default])}</output>')
                if c.play_fps > 0:
                    widget += (f'<button type="button" class="dt-kf-play" data-for="{cid}" '
                               f'data-fps="{c.play_fps:g}" aria-label="play">&#9654; play</button>')
            else:
                opts = "".join(
                    f'<option value="{j}"{" selected" if j == c.default else ""}>'
                    f"{html.escape(s)}</option>" for j, s in enumerate(c.shown()))
                widget = f'<select id="{cid}" data-k="{k}">{opts}</select>'
            out.append(f'<div class="dt-kf-control">{label}{widget}</div>')
        return "".join(out)

    def _repr_html_(self) -> str:
        data = json.dumps(self.spec(), separators=(",", ":"), allow_nan=False)
        data = data.replace("</", "<\\/")  # never close the script element early
        alt = html.escape(self.alt or self.caption or "interactive figure", quote=True)
        cap = f'<p class="dt-kf-caption">{self.caption}</p>' if self.caption else ""
        return (
            f'<div class="{CSS_CLASS}" id="{self.ident}">'
            f'<div class="dt-kf-controls">{self._controls_html()}</div>'
            f'<div class="dt-kf-plot" role="img" aria-label="{alt}"></div>'
            f'<p class="dt-kf-summary" aria-live="polite"></p>{cap}'
            f'<p class="dt-kf-note">Kernel-free: every position of the controls was computed '
            f"when the notebook ran.</p>"
            f'<script type="application/json" class="dt-kf-data">{data}</script>'
            f"<script>{_SCRIPT.replace('__ID__', self.ident)}</script></div>"
        )

    def _repr_mimebundle_(self, include=None, exclude=None):
        return {"text/html": self._repr_html_(), "text/plain": repr(self)}

    def __repr__(self) -> str:
        names = ", ".join(f"{c.name} ({len(c.values)})" for c in self.controls)
        return f"<KernelFreeFigure: {len(self.frames)} precomputed states over {names}>"


def build(
    controls: Sequence[Control],
    frame_fn: Callable[..., Mapping[str, Any]],
    traces: Sequence[Mapping[str, Any]],
    layout: Mapping[str, Any],
    *,
    caption: str = "",
    alt: str = "",
    max_frames: int = 400,
) -> KernelFreeFigure:
    """Evaluate ``frame_fn(**values)`` on every combination of the controls' values.

    ``frame_fn`` returns ``{"data": [{"x": ..., "y": ...} or None per trace], "title": str}``
    (``None``: the trace keeps its base data).  ``max_frames`` bounds the page weight.

    Parameters
    ----------
    controls : sequence of Control
        The controls; their value lists span the precomputed grid.
    frame_fn : callable
        ``frame_fn(**values)`` for one combination of control values.
    traces : sequence of mapping
        Base Plotly traces.
    layout : mapping
        Plotly layout.
    caption, alt : str
        Caption and alternative text.
    max_frames : int
        Largest number of precomputed states.

    Returns
    -------
    KernelFreeFigure
    """
    n = int(np.prod([len(c.values) for c in controls]))
    if n > max_frames:
        raise ParameterError(f"the grid has {n} states; at most max_frames = {max_frames}")
    frames: dict[str, dict[str, Any]] = {}
    for idx in itertools.product(*(range(len(c.values)) for c in controls)):
        values = {c.name: c.values[i] for c, i in zip(controls, idx, strict=True)}
        fr = frame_fn(**values)
        data = []
        for d in fr.get("data", []):
            if d is None:
                data.append(None)
            else:
                data.append({k: compact(v) for k, v in d.items()})
        frames[",".join(map(str, idx))] = {"data": data, "title": fr.get("title", ""),
                                           "summary": fr.get("summary", "")}
    return KernelFreeFigure(tuple(dict(t) for t in traces), dict(layout), tuple(controls),
                            frames, caption, alt)


# The page script: wires the controls to Plotly.react.  Plain ES5, no framework.
_SCRIPT = r"""
(function () {
  var root = document.getElementById("__ID__");
  if (!root || root.dataset.ready) { return; }
  var spec = JSON.parse(root.querySelector(".dt-kf-data").textContent);
  var plot = root.querySelector(".dt-kf-plot");
  var inputs = root.querySelectorAll("input[data-k], select[data-k]");
  function key() {
    var k = [];
    for (var i = 0; i < inputs.length; i++) { k.push(inputs[i].value); }
    return k.join(",");
  }
  function val(k, v) {  // x and y may name an array stored once in spec.arrays
    return (k === "x" || k === "y") && typeof v === "number" ? spec.arrays[v] : v;
  }
  function traces(frame) {
    return spec.traces.map(function (t, i) {
      var d = frame.data[i], out = {};
      for (var p in t) { out[p] = val(p, t[p]); }
      if (d) { for (var q in d) { out[q] = val(q, d[q]); } }
      return out;
    });
  }
  function draw() {
    var frame = spec.frames[key()];
    if (!frame) { return; }
    var layout = JSON.parse(JSON.stringify(spec.layout));
    layout.title = {text: frame.title, font: {size: 17}};
    var t0 = performance.now();
    window.Plotly.react(plot, traces(frame), layout,
                        {responsive: true, displaylogo: false, displayModeBar: false});
    root.dataset.lastDrawMs = (performance.now() - t0).toFixed(1);
    var summary = root.querySelector(".dt-kf-summary");
    if (summary) { summary.innerHTML = frame.summary || ""; }
    root.dataset.state = key();
    for (var i = 0; i < inputs.length; i++) {
      var out = inputs[i].parentNode.querySelector("output");
      var c = spec.controls[+inputs[i].dataset.k];
      if (out) { out.textContent = c.shown[+inputs[i].value]; }
    }
  }
  function player(btn) {  // steps its slider through the values, like an animation
    var input = document.getElementById(btn.dataset.for), timer = null;
    btn.addEventListener("click", function () {
      if (timer) { clearInterval(timer); timer = null; btn.innerHTML = "&#9654; play"; return; }
      btn.innerHTML = "&#10074;&#10074; pause";
      timer = setInterval(function () {
        input.value = (+input.value + 1) % (+input.max + 1);
        draw();
      }, 1000 / +btn.dataset.fps);
    });
  }
  function start() {
    root.dataset.ready = "1";
    for (var i = 0; i < inputs.length; i++) {
      inputs[i].addEventListener("input", draw);
      inputs[i].addEventListener("change", draw);
    }
    var buttons = root.querySelectorAll(".dt-kf-play");
    for (var j = 0; j < buttons.length; j++) { player(buttons[j]); }
    draw();
  }
  function go() {
    if (window.Plotly) { start(); return; }
    // no network is ever asked for: outside the book (whose pages serve plotly.js) say so
    plot.textContent = "This precomputed figure is drawn by the book's pages; in Jupyter, "
      + "run the cell: its explorer answers live.";
  }
  if (document.readyState === "loading") {
    document.addEventListener("DOMContentLoaded", go);
  } else { go(); }
})();
"""
