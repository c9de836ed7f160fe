"""One explorer, two renderings: live with a kernel, precomputed in the static book.

An :class:`Explorer` is one definition -- controls with a range and a grid, a ``compute``
function that calls the library, and a Plotly figure (base traces and a layout) -- that
renders

* **with a kernel** (Jupyter): ipywidgets controls over the controls' *whole* range that call
  ``compute`` live and redraw a Plotly figure inside an ipywidgets ``Output`` (drawn by
  JupyterLab's own, offline, Plotly renderer; Plotly's ``FigureWidget`` draws empty axes with
  plotly 7.2 and anywidget 0.11 in JupyterLab 4, even on its own).  The work runs on one background
  thread per explorer; a control moved while an answer is being computed only replaces the
  *pending* request, so a drag never queues a backlog (superseded requests are dropped), the
  status line says ``computing…`` while it works, and answers already computed (the whole
  grid, and every position visited) come from a cache;
* **in the static book**: the precomputed grid, kernel-free
  (:class:`drilltutor.plots.kernelfree.KernelFreeFigure`), with no inert control.

``compute(**values)`` returns a *frame*: ``{"data": [one dict per trace, or None to keep
it], "title": str, "summary": str}`` -- the same frame for both renderings.  The summary is a
short HTML line under the figure (a verdict, the numbers of that state).

The displayed object's MIME bundle holds both renderings: the widget view (preferred by
Jupyter), the default state as a Plotly figure (drawn by JupyterLab's own Plotly renderer,
offline, when the widget cannot be restored), and the kernel-free HTML (the book's Sphinx
configuration prefers it, so the static page never shows a control that does nothing).

**When the grid is computed.**  Only the run that stores the static book needs the whole grid:
``tools/execute.py`` starts its kernel with the environment variable :data:`STATIC_GRID_ENV`
(``DRILLTUTOR_STATIC_GRID=1``), read in one place (:func:`static_grid_wanted`).  Any other run
(a reader's kernel in Jupyter, nbval, the JupyterLab test) computes the default state only
when the explorer is displayed; every other state is computed when a control reaches it, and
cached.  Its ``text/html`` is then a one-line note instead of the kernel-free figure.
"""

from __future__ import annotations

import itertools
import os
import threading
import time
from collections import OrderedDict
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from .errors import DrilltutorError, ParameterError, ParameterTypeError
from .plots.kernelfree import Control, KernelFreeFigure, compact

__all__ = ["Slider", "Choice", "Explorer", "Response", "plot_layout", "STATUS_CLASS",
           "STATIC_GRID_ENV", "static_grid_wanted", "TRACE_STYLES", "line_trace",
           "log_axis"]

#: The one switch of the static grid: ``tools/execute.py`` sets it to ``"1"`` in the kernel it
#: starts to store the book's notebooks; unset (every other run), an explorer computes its
#: default state only and the rest on demand.
STATIC_GRID_ENV = "DRILLTUTOR_STATIC_GRID"


def static_grid_wanted() -> bool:
    """Whether a displayed explorer computes its whole static grid (see the module doc).

    Returns
    -------
    bool
        True when the environment variable :data:`STATIC_GRID_ENV` is ``"1"``.
    """
    return os.environ.get(STATIC_GRID_ENV, "") == "1"

#: CSS classes of the live explorer (the JupyterLab browser test looks for them).
BOX_CLASS = "dt-explorer"
CONTROL_CLASS = "dt-explorer-control"
STATUS_CLASS = "dt-explorer-status"
OFFLINE_CLASS = "dt-explorer-note"  # the text/html of a kernel run (no static grid)
_FONT = {"size": 16}  # the body text size of the book: read at 1280 and 390 px alike
_LEGEND_BELOW = {"orientation": "h", "x": 0.0, "xanchor": "left", "y": -0.3, "yanchor": "top"}


def plot_layout(xtitle: str, ytitle: str, **extra: Any) -> dict[str, Any]:
    """The book's Plotly layout: body-size text, white background, legend below the axes.

    Parameters
    ----------
    xtitle, ytitle : str
        Axis titles (HTML such as ``Ω<sub>0</sub>`` is allowed).
    **extra
        Layout entries that replace the defaults (``yaxis={"type": "log"}``, ``height=...``).

    Returns
    -------
    dict
        A Plotly layout.
    """
    base: dict[str, Any] = {
        "font": _FONT, "height": 490, "margin": {"l": 70, "r": 20, "t": 50, "b": 150},
        "xaxis": {"title": {"text": xtitle}, "zeroline": False},
        "yaxis": {"title": {"text": ytitle}, "zeroline": False},
        "legend": _LEGEND_BELOW, "showlegend": True, "template": None,
        "plot_bgcolor": "white",
    }
    base.update(**extra)
    return base


def log_axis(title: str, **extra: Any) -> dict[str, Any]:
    """A logarithmic Plotly axis labelled at powers of ten only, in the body text size.

    Plotly labels the minor ticks of a log axis (2, 5 between decades) in a smaller font than
    the body text; one label per decade keeps every label readable on a phone.

    Parameters
    ----------
    title : str
        Axis title (HTML allowed).
    **extra
        Axis entries that replace the defaults (``range``, ``anchor``...).

    Returns
    -------
    dict
        A Plotly axis.
    """
    axis: dict[str, Any] = {"title": {"text": title}, "type": "log", "dtick": 1,
                            "tickfont": dict(_FONT),
                            "minor": {"ticks": "outside", "ticklen": 4, "showgrid": False}}
    axis.update(**extra)
    return axis


#: The line styles the explorers share (one look for the same quantity in every chapter).
TRACE_STYLES: dict[str, dict[str, Any]] = {
    "bit": {"color": "#d62728", "width": 2},          # the bit speed
    "table": {"color": "#1f77b4", "width": 1.5},      # the table speed, a trajectory
    "set point": {"color": "black", "dash": "dot"},   # the desired speed, a reference level
    "stuck": {"color": "#555", "width": 6},           # the stuck phases of the bit
}


def line_trace(name: str, style: str, *, width: float | None = None,
               **extra: Any) -> dict[str, Any]:
    """A Plotly line trace in one of the shared :data:`TRACE_STYLES`.

    Parameters
    ----------
    name : str
        Legend entry (HTML such as ``Ω<sub>0</sub>`` is allowed).
    style : str
        A key of :data:`TRACE_STYLES`.
    width : float or None
        Line width replacing the style's.
    **extra
        Further trace entries (``xaxis="x2"``).

    Returns
    -------
    dict
        ``{"type": "scatter", "mode": "lines", "name": ..., "line": {...}, ...}``.
    """
    if style not in TRACE_STYLES:
        raise ParameterError(f"style must be one of {sorted(TRACE_STYLES)}, got {style!r}")
    line = dict(TRACE_STYLES[style])
    if width is not None:
        line["width"] = _finite("width", width)
    trace: dict[str, Any] = {"type": "scatter", "mode": "lines", "name": name, "line": line}
    trace.update(**extra)
    return trace


def _finite(name: str, v: Any) -> float:
    try:
        x = float(v)
    except (TypeError, ValueError):
        raise ParameterTypeError(f"{name} must be a number, got {type(v).__name__}") from None
    if not np.isfinite(x):
        raise ParameterError(f"{name} must be finite, got {v!r}")
    return x


@dataclass(frozen=True)
class Slider:
    """A numeric control: its whole range ``[lo, hi]`` (live) and its ``grid`` (static).

    Attributes
    ----------
    name : str
        Keyword of ``compute`` it feeds.
    label : str
        Text beside it (HTML such as ``k<sub>p</sub>`` is allowed).
    lo, hi : float
        The range a live slider covers; ``lo < hi`` (``lo > 0`` on a log scale).
    grid : tuple of float
        Values precomputed for the static book (within the range).
    default : float
        Value shown first (within the range; the nearest grid value in the static book).
    log : bool
        Logarithmic scale (gains spanning decades).
    step : float or None
        Step of a linear slider (default: 1/200 of the range; 1 for an integer slider).
    integer : bool
        Whole values only (an order ``N``, a number of cells).
    fmt : str
        Format of a shown value.
    """

    name: str
    label: str
    lo: float
    hi: float
    grid: tuple[float, ...]
    default: float
    log: bool = False
    step: float | None = None
    integer: bool = False
    fmt: str = "{:.3g}"

    def __post_init__(self) -> None:
        lo = _finite(f"{self.name}: lo", self.lo)
        hi = _finite(f"{self.name}: hi", self.hi)
        if not lo < hi:
            raise ParameterError(f"{self.name}: lo must be below hi, got [{lo:g}, {hi:g}]")
        if self.log and lo <= 0:
            raise ParameterError(f"{self.name}: a log slider needs lo > 0, got {lo:g}")
        grid = tuple(_finite(f"{self.name}: grid", g) for g in self.grid)
        if not grid:
            raise ParameterError(f"{self.name}: grid must hold at least one value")
        if self.integer:
            grid = tuple(float(round(g)) for g in grid)
        for g in (*grid, _finite(f"{self.name}: default", self.default)):
            if not lo <= g <= hi:
                raise ParameterError(f"{self.name}: {g:g} lies outside [{lo:g}, {hi:g}]")
        object.__setattr__(self, "lo", lo)
        object.__setattr__(self, "hi", hi)
        object.__setattr__(self, "grid", grid)
        object.__setattr__(self, "default", float(self.default))

    def value(self, v: Any) -> float | int:
        """``v`` clipped to the range (whole for an integer slider; on a step of a linear
        slider with its own ``step``, the values its live widget reaches)."""
        x = min(max(_finite(self.name, v), self.lo), self.hi)
        if self.integer:
            return int(round(x))
        if self.step and not self.log:
            x = min(round(self.lo + round((x - self.lo) / self.step) * self.step, 12), self.hi)
        return x

    def kernel_free(self) -> Control:
        """The static control: the grid, starting at the value nearest the default."""
        vals = tuple(int(g) if self.integer else g for g in self.grid)
        k = int(np.argmin(np.abs(np.asarray(self.grid) - self.default)))
        return Control(self.name, self.label, vals, k, fmt="{:d}" if self.integer else self.fmt)

    def widget(self) -> Any:
        """The live ipywidgets slider over the whole range."""
        import ipywidgets as w

        common = {"continuous_update": True, "readout": True,
                  "layout": w.Layout(width="auto", flex="1 1 auto")}
        if self.integer:
            return w.IntSlider(value=int(round(self.default)), min=int(self.lo),
                               max=int(self.hi), step=int(self.step or 1), **common)
        if self.log:
            return w.FloatLogSlider(value=self.default, base=10, min=np.log10(self.lo),
                                    max=np.log10(self.hi), step=0.01, readout_format=".3g",
                                    **common)
        step = self.step or (self.hi - self.lo) / 200
        return w.FloatSlider(value=self.default, min=self.lo, max=self.hi, step=step,
                             readout_format=".3g", **common)


@dataclass(frozen=True)
class Choice:
    """A control over a finite set of options (a scheme, a method, a test function).

    Attributes
    ----------
    name : str
        Keyword of ``compute`` it feeds.
    label : str
        Text beside it.
    options : tuple
        The values (every one is precomputed for the static book).
    default : object
        Option shown first.
    labels : tuple of str or None
        Text shown for each option (default: the option itself).
    """

    name: str
    label: str
    options: tuple[Any, ...]
    default: Any = None
    labels: tuple[str, ...] | None = None

    def __post_init__(self) -> None:
        opts = tuple(self.options)
        if not opts:
            raise ParameterError(f"{self.name}: options must hold at least one value")
        default = opts[0] if self.default is None else self.default
        if default not in opts:
            raise ParameterError(f"{self.name}: default {default!r} is not among {list(opts)}")
        if self.labels is not None and len(self.labels) != len(opts):
            raise ParameterError(f"{self.name}: labels must have one entry per option")
        object.__setattr__(self, "options", opts)
        object.__setattr__(self, "default", default)

    @property
    def grid(self) -> tuple[Any, ...]:
        return self.options

    def shown(self) -> tuple[str, ...]:
        return self.labels or tuple(str(o) for o in self.options)

    def value(self, v: Any) -> Any:
        """``v`` if it is an option (``ParameterError`` otherwise)."""
        if v not in self.options:
            raise ParameterError(f"{self.name} must be one of {list(self.options)}, got {v!r}")
        return v

    def kernel_free(self) -> Control:
        """The static select over every option."""
        return Control(self.name, self.label, self.shown(), self.options.index(self.default),
                       kind="select")

    def widget(self) -> Any:
        """The live dropdown."""
        import ipywidgets as w

        # a dropdown shows plain text, never raw markup such as <sub>
        shown = [_plain(t) for t in self.shown()]
        return w.Dropdown(options=list(zip(shown, self.options, strict=True)),
                          value=self.default, layout=w.Layout(width="auto"))


@dataclass(frozen=True)
class Response:
    """One answer of an explorer.

    Attributes
    ----------
    values : dict
        The control values it answers.
    frame : dict
        ``{"data": [...], "title": str, "summary": str}``.
    seconds : float
        Wall time of the computation (0 for a cached answer).
    cached : bool
        Whether it came from the cache.
    """

    values: dict[str, Any]
    frame: dict[str, Any]
    seconds: float
    cached: bool


def _clean(frame: Mapping[str, Any]) -> dict[str, Any]:
    """A frame with its arrays as lists under the one non-finite policy (gaps)."""
    if not isinstance(frame, Mapping) or "data" not in frame:
        raise ParameterTypeError("compute must return a mapping with a 'data' list")
    data = []
    for d in frame["data"]:
        if d is None:
            data.append(None)
            continue
        data.append({k: (compact(v) if k in ("x", "y") else v) for k, v in d.items()})
    return {"data": data, "title": str(frame.get("title", "")),
            "summary": str(frame.get("summary", ""))}


@dataclass
class Explorer:
    """Controls, a compute function and a figure, rendered live or precomputed.

    Parameters
    ----------
    controls : sequence of Slider or Choice
        The controls, in display order; their names are ``compute``'s keywords.
    compute : callable
        ``compute(**values)`` -> frame (see the module docstring); it calls the library.
    traces : sequence of dict
        Base Plotly traces (styles; a frame fills their ``x``/``y``).
    layout : dict
        Plotly layout (:func:`plot_layout`).
    caption, alt : str
        Caption (shown under the static figure) and alternative text.
    cache_size : int
        Answers kept (the grid is always kept).
    max_frames : int
        Largest grid (page weight of the static rendering).
    """

    controls: Sequence[Slider | Choice]
    compute: Callable[..., Mapping[str, Any]]
    traces: Sequence[Mapping[str, Any]]
    layout: Mapping[str, Any]
    caption: str = ""
    alt: str = ""
    cache_size: int = 256
    max_frames: int = 200
    _cache: OrderedDict = field(default_factory=OrderedDict, init=False, repr=False)
    _grid_keys: set = field(default_factory=set, init=False, repr=False)
    _static: KernelFreeFigure | None = field(default=None, init=False, repr=False)
    _lock: threading.Lock = field(default_factory=threading.Lock, init=False, repr=False)

    def __post_init__(self) -> None:
        self.controls = tuple(self.controls)
        if not self.controls:
            raise ParameterError("controls must hold at least one Slider or Choice")
        for c in self.controls:
            if not isinstance(c, Slider | Choice):
                raise ParameterTypeError(
                    f"controls must be Slider or Choice, got {type(c).__name__}")
        names = [c.name for c in self.controls]
        if len(set(names)) != len(names):
            raise ParameterError(f"control names must be distinct, got {names}")
        if not callable(self.compute):
            raise ParameterTypeError("compute must be callable")
        self.traces = tuple(dict(t) for t in self.traces)
        self.layout = dict(self.layout)
        n = int(np.prod([len(c.grid) for c in self.controls]))
        if n > self.max_frames:
            raise ParameterError(f"the grid has {n} states; at most max_frames = {self.max_frames}")

    # ------------------------------------------------------------------ answers
    def defaults(self) -> dict[str, Any]:
        """The default value of every control."""
        return {c.name: c.value(c.default) for c in self.controls}

    def _key(self, values: Mapping[str, Any]) -> tuple:
        # 6 significant digits: a slider's float noise must not defeat the cache
        return tuple(float(f"{values[c.name]:.6g}") if isinstance(c, Slider) else values[c.name]
                     for c in self.controls)

    def respond(self, **values: Any) -> Response:
        """The frame for ``values`` (missing controls at their defaults), cached.

        Parameters
        ----------
        **values
            Control values by name.

        Returns
        -------
        Response
        """
        unknown = set(values) - {c.name for c in self.controls}
        if unknown:
            raise ParameterError(f"unknown control(s) {sorted(unknown)}; "
                                 f"the controls are {[c.name for c in self.controls]}")
        full = self.defaults()
        full.update({c.name: c.value(values[c.name]) for c in self.controls if c.name in values})
        key = self._key(full)
        with self._lock:
            hit = self._cache.get(key)
            if hit is not None:
                self._cache.move_to_end(key)
                return Response(full, hit, 0.0, True)
        t0 = time.perf_counter()
        frame = _clean(self.compute(**full))
        dt = time.perf_counter() - t0
        with self._lock:
            self._cache[key] = frame
            while len(self._cache) > self.cache_size + len(self._grid_keys):
                old = next(k for k in self._cache if k not in self._grid_keys)
                del self._cache[old]
        return Response(full, frame, dt, False)

    # ------------------------------------------------------------------ static
    def static(self) -> KernelFreeFigure:
        """The kernel-free rendering: every grid state computed once (and cached)."""
        if self._static is not None:
            return self._static
        frames: dict[str, dict[str, Any]] = {}
        for idx in itertools.product(*(range(len(c.grid)) for c in self.controls)):
            values = {c.name: c.value(c.grid[i]) for c, i in zip(self.controls, idx, strict=True)}
            r = self.respond(**values)
            self._grid_keys.add(self._key(r.values))
            frames[",".join(map(str, idx))] = r.frame
        self._static = KernelFreeFigure(
            tuple(dict(t) for t in self.traces), dict(self.layout),
            tuple(c.kernel_free() for c in self.controls), frames, self.caption, self.alt)
        return self._static

    def plotly_figure(self, frame: Mapping[str, Any] | None = None) -> dict[str, Any]:
        """A state as a Plotly figure dictionary (``data`` and ``layout``).

        Parameters
        ----------
        frame : dict or None
            A frame of :meth:`respond` (``None``: the default state's).

        Returns
        -------
        dict
            ``{"data": [...], "layout": {...}}``: the base traces filled by the frame.
        """
        frame = self.respond().frame if frame is None else frame
        data = []
        for k, t in enumerate(self.traces):
            d = dict(t)
            if k < len(frame["data"]) and frame["data"][k]:
                d.update(frame["data"][k])
            data.append(d)
        layout = dict(self.layout)
        layout["title"] = {"text": frame["title"], "font": {"size": 17}}
        return {"data": data, "layout": layout}

    # ------------------------------------------------------------------ live
    def live(self) -> Any:
        """The live rendering: an ipywidgets box of controls, the figure and a status."""
        return _LiveView(self).box

    def _repr_mimebundle_(self, include: Any = None, exclude: Any = None) -> dict[str, Any]:
        if static_grid_wanted():
            html = self.static()._repr_html_()
        else:  # a kernel run: the grid is computed on demand, not for a page nobody builds
            html = (f"<p class='{OFFLINE_CLASS}'>An explorer over "
                    f"{', '.join(c.name for c in self.controls)}: it runs live with a kernel; "
                    "the static book stores its precomputed states.</p>")
        bundle: dict[str, Any] = {
            "text/html": html,
            "text/plain": repr(self),
            "application/vnd.plotly.v1+json": self.plotly_figure(),
        }
        if _kernel_running():
            bundle.update(self.live()._repr_mimebundle_())
            bundle["text/plain"] = repr(self)
        return bundle

    def __repr__(self) -> str:
        names = ", ".join(c.name for c in self.controls)
        return f"<Explorer over {names}: live with a kernel, {self.grid_size()} precomputed states>"

    def grid_size(self) -> int:
        """Number of precomputed states of the static rendering."""
        return int(np.prod([len(c.grid) for c in self.controls]))


def _kernel_running() -> bool:
    try:
        from IPython import get_ipython
    except ImportError:  # pragma: no cover - IPython is a dependency of ipywidgets
        return False
    ip = get_ipython()
    return ip is not None and getattr(ip, "kernel", None) is not None


class _LiveView:
    """The widgets of one live explorer and the one worker thread that feeds them."""

    def __init__(self, explorer: Explorer) -> None:
        import ipywidgets as w

        self.ex = explorer
        self.inputs = {c.name: c.widget() for c in explorer.controls}
        rows = []
        for c in explorer.controls:
            label = w.HTML(f"<span>{c.label}</span>", layout=w.Layout(width="16em"))
            row = w.HBox([label, self.inputs[c.name]], layout=w.Layout(width="100%"))
            row.add_class(CONTROL_CLASS)
            rows.append(row)
        first = explorer.respond()
        self.out = w.Output(layout=w.Layout(width="100%"))
        self.figure: dict[str, Any] = {}
        self._show(first.frame)
        self.summary = w.HTML(first.frame["summary"])
        self.status = w.HTML("ready: move a control (the library answers live)")
        self.status.add_class(STATUS_CLASS)
        self.box = w.VBox([*rows, self.out, self.summary, self.status])
        self.box.add_class(BOX_CLASS)
        self.answers = 0
        self._cond = threading.Condition()
        self._pending: dict[str, Any] | None = None
        self._running = False
        for inp in self.inputs.values():
            inp.observe(self._moved, names="value")

    def _moved(self, _change: Any = None) -> None:
        values = {name: inp.value for name, inp in self.inputs.items()}
        with self._cond:
            self._pending = values  # replaces (drops) any request not yet started
            if self._running:
                return
            self._running = True
        threading.Thread(target=self._work, daemon=True, name="drilltutor-explorer").start()

    def _work(self) -> None:
        while True:
            with self._cond:
                values, self._pending = self._pending, None
                if values is None:
                    self._running = False
                    return
            self.status.value = "<span class='dt-busy'>computing…</span>"
            try:
                r = self.ex.respond(**values)
            except (DrilltutorError, ValueError, TypeError, ArithmeticError) as exc:
                self.status.value = f"<span style='color:#b00'>{_one_line(exc)}</span>"
                continue
            with self._cond:
                superseded = self._pending is not None
            if superseded:  # a newer position is waiting: do not draw this one
                continue
            self._draw(r)

    def _show(self, frame: Mapping[str, Any]) -> None:
        """Draw a frame: the Output's one display is replaced (a widget state change, safe
        from the worker thread; JupyterLab's Plotly renderer draws it)."""
        self.figure = self.ex.plotly_figure(frame)
        self.out.outputs = ({"output_type": "display_data", "metadata": {},
                             "data": {"application/vnd.plotly.v1+json": self.figure,
                                      "text/plain": frame.get("title", "")}},)

    def _draw(self, r: Response) -> None:
        frame = r.frame
        self._show(frame)
        self.summary.value = frame["summary"]
        self.answers += 1
        how = "from the cache" if r.cached else f"in {r.seconds:.2f} s"
        self.status.value = f"answered {how} (#{self.answers})"


_SUB = str.maketrans("0123456789aehijklmnoprstuvx", "₀₁₂₃₄₅₆₇₈₉ₐₑₕᵢⱼₖₗₘₙₒₚᵣₛₜᵤᵥₓ")
_SUP = str.maketrans("0123456789-+", "⁰¹²³⁴⁵⁶⁷⁸⁹⁻⁺")


def _plain(label: str) -> str:
    """An HTML label as plain text: ``<sub>``/``<sup>`` as Unicode where every character has
    a sub/superscript form, any other tag dropped, entities decoded."""
    import html
    import re

    def script(m: re.Match, table: dict) -> str:
        inner = m.group(1)
        out = inner.translate(table)
        return out if all(a != b or not a.strip() for a, b in zip(inner, out, strict=True)) \
            else inner

    label = re.sub(r"<sub>(.*?)</sub>", lambda m: script(m, _SUB), label)
    label = re.sub(r"<sup>(.*?)</sup>", lambda m: script(m, _SUP), label)
    return html.unescape(re.sub(r"<[^>]+>", "", label))


def _one_line(exc: BaseException) -> str:
    import html

    return html.escape(str(exc).splitlines()[0] if str(exc) else type(exc).__name__)
