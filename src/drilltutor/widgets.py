"""Interactive figures of the book's chapters.

Two kinds:

* **Kernel-free** (:func:`explore_friction`, :func:`explore_lumped`, :func:`explore_legendre`,
  :func:`explore_bound_gains`): Plotly figures whose every slider position is computed when
  the notebook runs (:mod:`drilltutor.plots.kernelfree`); they work in the static book.
* **Live** (:func:`interactive_figure`): ipywidgets controls that redraw a matplotlib figure
  with a kernel.  The page shows the figure at the default values, the controls and the note
  "runs live in Jupyter"; the book's script disables the controls where no kernel runs.
"""

from __future__ import annotations

import io
from collections.abc import Callable, Mapping, Sequence
from typing import TYPE_CHECKING, Any

import numpy as np

from .errors import ParameterError, ParameterTypeError
from .explorer import Choice as Choice
from .explorer import Explorer as Explorer
from .explorer import Response as Response
from .explorer import Slider as Slider
from .explorer import plot_layout as plot_layout
from .plots.kernelfree import Control, KernelFreeFigure, build

if TYPE_CHECKING:  # heavy imports stay out of `import drilltutor.widgets`
    import ipywidgets
    from matplotlib.figure import Figure

    from .practical import BoundCurve

__all__ = [
    "Explorer",
    "Slider",
    "Choice",
    "Response",
    "plot_layout",
    "interactive_figure",
    "figure_png",
    "explore_friction",
    "explore_lumped",
    "explore_legendre",
    "explore_bound_gains",
    "LIVE_NOTE",
    "KernelFreeFigure",
]

#: The one-line note under every live-only widget.
LIVE_NOTE = "Controls run live in Jupyter; this page shows the figure at the default values."
_FONT = {"size": 16}  # the body text size of the book: read at 1280 and 390 px alike
_LEGEND_BELOW = {"orientation": "h", "x": 0.0, "xanchor": "left", "y": -0.3,
                 "yanchor": "top"}


def _layout(xtitle: str, ytitle: str, **extra: Any) -> dict[str, Any]:
    base = {
        "font": _FONT, "height": 490, "margin": {"l": 70, "r": 20, "t": 50, "b": 150},
        "xaxis": {"title": {"text": xtitle}, "zeroline": False},
        "yaxis": {"title": {"text": ytitle}, "zeroline": False},
        "legend": _LEGEND_BELOW, "showlegend": True, "template": None,
        "plot_bgcolor": "white",
    }
    base.update(extra)
    return base


def _grid(values: Sequence[float], default: float, name: str) -> tuple[tuple[float, ...], int]:
    vals = tuple(float(v) for v in values)
    if not vals or not all(np.isfinite(vals)):
        raise ParameterError(f"{name} must be a non-empty list of finite numbers")
    k = int(np.argmin(np.abs(np.asarray(vals) - default)))
    return vals, k


# ----------------------------------------------------------------------------- friction
def explore_friction(
    *,
    mu_sb: Sequence[float] = (0.5, 0.6, 0.7, 0.8, 0.9, 1.0, 1.1, 1.2),
    gamma_b: Sequence[float] = (0.3, 0.5, 0.7, 0.9, 1.1, 1.3, 1.5),
    theta_max: float = 20.0,
) -> KernelFreeFigure:
    """The friction law (the paper's Eq. (2)) over a grid of ``mu_sb`` and ``gamma_b``.

    Parameters
    ----------
    mu_sb, gamma_b
        Slider values (the printed ``mu_sb = 0.8``, ``gamma_b = 0.9`` are the defaults).
    theta_max
        Half-width of the bit-speed axis [rad/s].

    Returns
    -------
    KernelFreeFigure
        Torque against bit speed; the printed law dashed, the stick segment at 0.
    """
    from .friction import T_nl
    from .parameters import FrictionParameters
    from .validate import positive

    theta_max = positive("theta_max", theta_max)
    printed = FrictionParameters()
    mus, mu0 = _grid(mu_sb, printed.mu_sb, "mu_sb")
    gammas, g0 = _grid(gamma_b, printed.gamma_b, "gamma_b")
    th = np.linspace(-theta_max, theta_max, 241)
    th = th[th != 0.0]
    # one trace with a NaN at 0 draws both branches without the false vertical jump
    x = np.concatenate([th[th < 0], [np.nan], th[th > 0]])

    def curve(fp):
        y = T_nl(np.nan_to_num(x), fp) / 1e3
        return np.where(np.isnan(x), np.nan, y)

    def frame(mu_sb, gamma_b):
        fp = FrictionParameters(mu_sb=mu_sb, gamma_b=gamma_b)
        b = fp.T_sb * fp.mu_sb / 1e3
        return {"data": [{"y": curve(fp)}, None, {"y": [-b, b]}],
                "title": f"μ<sub>sb</sub> = {mu_sb:g}, γ<sub>b</sub> = {gamma_b:g} s/rad"}

    traces = [
        {"x": _xs(x), "type": "scatter", "mode": "lines", "name": "T<sub>nl</sub>(θ), chosen law",
         "line": {"color": "#1f77b4", "width": 3}},
        {"x": _xs(x), "y": _xs(curve(printed)), "type": "scatter", "mode": "lines",
         "name": "printed law (Table I)", "line": {"color": "#777", "dash": "dash"}},
        {"x": [0, 0], "type": "scatter", "mode": "lines",
         "name": "stick: |T| ≤ T<sub>sb</sub> μ<sub>sb</sub>",
         "line": {"color": "#d62728", "width": 4}},
    ]
    layout = _layout("bit speed θ [rad/s]", "torque T<sub>nl</sub> [kN m]")
    return build(
        [Control("mu_sb", "static coefficient μ<sub>sb</sub>", mus, mu0),
         Control("gamma_b", "decrease rate γ<sub>b</sub> [s/rad]", gammas, g0)],
        frame, traces, layout,
        alt="Friction torque against bit speed for the chosen static coefficient and decrease "
            "rate, with the printed law dashed and the stick segment at zero speed",
    )


def _xs(v: Any) -> list[float | None]:
    from .plots.kernelfree import compact

    return compact(v)


# ----------------------------------------------------------------------------- lumped
def _lumped_job(job: tuple[float, float, float, float]) -> tuple[np.ndarray, ...]:
    """One lumped run (top level so a process pool can pickle it)."""
    from .lumped import simulate_lumped
    from .operating import OperatingPoint

    omega0, kp, ki, t_end = job
    r = simulate_lumped(OperatingPoint(omega0, kp, ki), t_end=t_end, n_out=601, rtol=1e-7)
    return r.t, r.z1, r.omega_r


def explore_lumped(
    *,
    omega0: Sequence[float] = (2.0, 5.0, 10.0, 15.0, 20.0),
    kp: Sequence[float] = (0.5e-3, 1e-3, 2e-3, 3e-3),
    ki: float = 10.0,
    t_end: float = 60.0,
    executor: Any = None,
) -> KernelFreeFigure:
    """Response of the lumped model under the PI over a grid of ``Omega0`` and ``kp``.

    Parameters
    ----------
    omega0
        Desired speeds [rad/s] (slider).
    kp
        Normalised proportional gains (slider); mapped to physical gains as in chapter 2.
    ki
        Normalised integral gain (fixed).
    t_end
        Simulated time [s] from rest.
    executor
        Optional ``concurrent.futures`` executor (:func:`drilltutor.parallel.map_jobs`).

    Returns
    -------
    KernelFreeFigure
        Bit and rotary-table speeds against time.
    """
    from .parallel import map_jobs
    from .validate import finite, positive

    oms, o0 = _grid(omega0, 5.0, "omega0")
    kps, k0 = _grid(kp, 1e-3, "kp")
    ki = finite("ki", ki)
    t_end = positive("t_end", t_end)
    if len(oms) * len(kps) > 60:
        raise ParameterError("omega0 x kp may hold at most 60 runs (page weight)")
    jobs = [(o, k, ki, t_end) for o in oms for k in kps]
    runs = dict(zip(jobs, map_jobs(_lumped_job, jobs, executor=executor, progress=False),
                    strict=True))
    t_ref = runs[jobs[0]][0]
    y_max = max(float(np.nanmax(np.abs(r[1]))) for r in runs.values())

    def frame(omega0, kp):
        t, z1, om_r = runs[(omega0, kp, ki, t_end)]
        return {"data": [{"x": t, "y": z1}, {"x": t, "y": om_r}, {"x": [0, t_end],
                                                                    "y": [omega0, omega0]}],
                "title": f"Ω<sub>0</sub> = {omega0:g} rad/s, k<sub>p</sub> = {kp:.2g}, "
                         f"k<sub>i</sub> = {ki:g}"}

    traces = [
        {"type": "scatter", "mode": "lines", "name": "bit speed",
         "line": {"color": "#d62728", "width": 2}},
        {"type": "scatter", "mode": "lines", "name": "rotary-table speed",
         "line": {"color": "#1f77b4", "width": 1.5}},
        {"type": "scatter", "mode": "lines", "name": "Ω<sub>0</sub> (desired)",
         "line": {"color": "black", "dash": "dot"}},
    ]
    layout = _layout("time t [s]", "angular speed [rad/s]",
                     yaxis={"title": {"text": "angular speed [rad/s]"},
                            "range": [-1.0, 1.05 * y_max], "zeroline": False},
                     xaxis={"title": {"text": "time t [s]"}, "range": [0, float(t_ref[-1])]})
    return build(
        [Control("omega0", "desired speed Ω<sub>0</sub> [rad/s]", oms, o0),
         Control("kp", "proportional gain k<sub>p</sub>", kps, k0, fmt="{:.2g}")],
        frame, traces, layout,
        alt="Bit and rotary-table speed of the lumped model against time from rest, for the "
            "chosen desired speed and proportional gain",
    )


# ----------------------------------------------------------------------------- Legendre
def explore_legendre(
    *,
    names: Sequence[str] | None = None,
    N: Sequence[int] = tuple(range(21)),
    default: tuple[str, int] = ("step", 5),
) -> KernelFreeFigure:
    """Legendre projection of a test function and its Bessel gap, over ``f`` and ``N``.

    Parameters
    ----------
    names
        Test functions (keys of ``drilltutor.legendre.verify.TEST_FUNCTIONS``; default all).
    N
        Projection orders (slider).
    default
        Function and order shown first.

    Returns
    -------
    KernelFreeFigure
        Left: ``f`` and ``sum_k (2k+1) X_k L_k``; right: the gap of the Bessel inequality.
    """
    from .legendre import shifted_legendre_all
    from .legendre.verify import TEST_FUNCTIONS, bessel_gaps, legendre_coefficients_numeric

    names = tuple(names or TEST_FUNCTIONS)
    for n in names:
        if n not in TEST_FUNCTIONS:
            raise ParameterError(f"names must be among {sorted(TEST_FUNCTIONS)}, got {n!r}")
    orders = tuple(int(n) for n in N)
    if not orders or min(orders) < 0 or max(orders) > 40:
        raise ParameterError("N must be orders between 0 and 40")
    xs = np.linspace(0.0, 1.0, 161)
    n_max = max(orders)
    L = shifted_legendre_all(n_max, xs)
    data = {}
    for name in names:
        f = TEST_FUNCTIONS[name]
        X, norm2 = legendre_coefficients_numeric(f, n_max)
        gaps = bessel_gaps(f, n_max)
        floor = 1e-15 * max(norm2, 1e-300)
        data[name] = (f(xs), X, np.maximum(gaps, floor))

    def frame(name, N):
        fx, X, gaps = data[name]
        k = np.arange(N + 1)
        proj = ((2 * k + 1) * X[: N + 1]) @ L[: N + 1]
        return {"data": [{"y": fx}, {"y": proj}, {"y": gaps}, {"x": [N], "y": [gaps[N]]}],
                "title": f"{name}: projection of order N = {N}, gap {gaps[N]:.3g}"}

    ns = list(range(n_max + 1))
    traces = [
        {"x": _xs(xs), "type": "scatter", "mode": "lines", "name": "f",
         "line": {"color": "black", "width": 2}},
        {"x": _xs(xs), "type": "scatter", "mode": "lines", "name": "projection",
         "line": {"color": "#1f77b4", "width": 2}},
        {"x": ns, "type": "scatter", "mode": "lines+markers", "name": "Bessel gap",
         "xaxis": "x2", "yaxis": "y2", "line": {"color": "#2ca02c"}, "marker": {"size": 5}},
        {"type": "scatter", "mode": "markers", "name": "chosen N", "xaxis": "x2",
         "yaxis": "y2", "marker": {"color": "#d62728", "size": 12}},
    ]
    # stacked, not side by side: both panels keep the full width on a phone
    layout = _layout("normalised position x [-]", "f(x) and its projection [-]",
                     height=660, margin={"l": 70, "r": 20, "t": 50, "b": 120},
                     xaxis={"title": {"text": "normalised position x [-]"}, "anchor": "y"},
                     yaxis={"title": {"text": "f(x), projection [-]"}, "domain": [0.6, 1.0]},
                     xaxis2={"title": {"text": "order N [-]"}, "anchor": "y2"},
                     yaxis2={"title": {"text": "Bessel gap [-]"}, "type": "log",
                             "anchor": "x2", "domain": [0.0, 0.4], "dtick": 1,
                             "exponentformat": "power"},
                     legend={**_LEGEND_BELOW, "y": -0.17})
    n0, k0 = default
    i0 = names.index(n0) if n0 in names else 0
    j0 = int(np.argmin(np.abs(np.asarray(orders) - k0)))
    return build(
        [Control("name", "test function f", names, i0, kind="select"),
         Control("N", "order N", orders, j0, fmt="{:d}")],
        frame, traces, layout,
        alt="Left: a test function and its Legendre projection of the chosen order; right: "
            "the gap of the Bessel inequality against the order, log scale",
    )


# ----------------------------------------------------------------------------- bound vs gains
def explore_bound_gains(
    curves: Mapping[float, BoundCurve],
    *,
    key: str = "kp",
    default: float | None = None,
) -> KernelFreeFigure:
    """Theorem 2's bound along one gain, one precomputed curve per value of another.

    Parameters
    ----------
    curves
        ``{value: BoundCurve}``, e.g. ``{kp: practical.bound_curve(5, OperatingPoint(kp=kp),
                                                                   parameter="ki", values=kis)}``;
        the heavy LMI work happens there, not here.
    key
        What the mapping's keys are (the slider): ``"kp"``, ``"ki"``, ``"omega0"``, ``"N"``.
    default
        Key shown first (default: the one nearest the paper's point).

    Returns
    -------
    KernelFreeFigure
        ``X_bound`` against the curves' parameter (log axis); points not certified are
        marked on the axis floor, never drawn as a value.
    """
    if not curves:
        raise ParameterError("curves must hold at least one BoundCurve")
    keys = tuple(sorted(float(k) for k in curves))
    by_key = {float(k): c for k, c in curves.items()}
    params = {c.parameter for c in by_key.values()}
    if len(params) != 1:
        raise ParameterError(f"every curve must run along the same parameter, got {sorted(params)}")
    param = params.pop()
    paper = {"kp": 1e-3, "ki": 10.0, "omega0": 5.0, "N": 5.0}
    _, k0 = _grid(keys, paper.get(key, keys[0]) if default is None else default, key)
    finite_all = np.concatenate([np.asarray(c.x_bound, dtype=float) for c in by_key.values()])
    finite_all = finite_all[np.isfinite(finite_all)]
    lo = float(finite_all.min()) if finite_all.size else 1.0
    hi = float(finite_all.max()) if finite_all.size else 10.0

    def frame(**chosen):
        value = chosen[key]
        c = by_key[value]
        x = np.asarray(c.values, dtype=float)
        y = np.asarray(c.x_bound, dtype=float)
        bad = ~np.isfinite(y)
        return {"data": [{"x": x, "y": y}, {"x": x[bad], "y": np.full(bad.sum(), lo / 1.5)}],
                "title": f"{_NAMES.get(key, key)} = {value:.3g}: "
                         f"{int((~bad).sum())} of {x.size} points certified"}

    traces = [
        {"type": "scatter", "mode": "lines+markers", "name": "X<sub>bound</sub> (Theorem 2)",
         "line": {"color": "#1f77b4", "width": 2}, "marker": {"size": 7}},
        {"type": "scatter", "mode": "markers", "name": "not certified",
         "marker": {"symbol": "x", "color": "#d62728", "size": 10}},
    ]
    layout = _layout(_AXES.get(param, param), "bound X<sub>bound</sub> [rad/s]",
                     yaxis={"title": {"text": "bound X<sub>bound</sub> [rad/s]"}, "type": "log",
                            "range": [np.log10(lo / 2), np.log10(hi * 1.5)]})
    return build([Control(key, _HTML_NAMES.get(key, key), keys, k0, fmt="{:.3g}")], frame,
                 traces, layout,
                 alt=f"Theorem 2's bound against {param} for the chosen {key}, log scale, "
                     "uncertified points marked")


_NAMES = {"kp": "k<sub>p</sub>", "ki": "k<sub>i</sub>", "omega0": "Ω<sub>0</sub>", "N": "N",
          "tau0": "τ<sub>0</sub>"}
_HTML_NAMES = {"kp": "proportional gain k<sub>p</sub>", "ki": "integral gain k<sub>i</sub>",
               "omega0": "desired speed Ω<sub>0</sub> [rad/s]", "N": "order N"}
_AXES = {"kp": "proportional gain k<sub>p</sub> (normalised)",
         "ki": "integral gain k<sub>i</sub> (normalised)",
         "omega0": "desired speed Ω<sub>0</sub> [rad/s]", "N": "order N [-]",
         "tau0": "LMI parameter τ<sub>0</sub> [-]"}


# ----------------------------------------------------------------------------- live widgets
def figure_png(fig: Figure, dpi: int = 110) -> bytes:
    """Render a Figure to PNG bytes under the face's one non-finite policy.

    A missing value is a gap (:func:`drilltutor.validate.finite_or_nan`), as in every plot of
    the library; only a line with no finite value at all is refused, since it would show an
    empty axis as if it were a result.

    Parameters
    ----------
    fig : matplotlib.figure.Figure
        The figure to render.
    dpi : int
        Resolution.

    Returns
    -------
    bytes
        The PNG image.
    """
    from matplotlib.figure import Figure

    if not isinstance(fig, Figure):
        raise ParameterTypeError(
            f"plot function must return a matplotlib Figure, got {type(fig).__name__}")
    for ax in fig.axes:
        for line in ax.get_lines():
            y = np.asarray(line.get_ydata(), dtype=float)
            if y.size and not np.any(np.isfinite(y)):
                raise ParameterError(f"line {line.get_label()!r} has no finite value to draw")
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=dpi, bbox_inches="tight")
    return buf.getvalue()


def interactive_figure(
    plot_fn: Callable[..., Figure],
    controls: Mapping[str, ipywidgets.ValueWidget],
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

    While a redraw runs the controls are disabled and a "computing..." line shows, so a slow
    control (seconds) is visibly busy rather than dead.
    The image, the controls and the note :data:`LIVE_NOTE` are displayed; nothing is
    returned.  In the static book the controls carry the class ``dt-live-only`` and are
    disabled by the book's script (no control there pretends to work).
    """
    import ipywidgets as widgets
    from IPython.display import HTML, Image, display

    if not callable(plot_fn):
        raise ParameterTypeError("plot_fn must be callable")
    if not controls:
        raise ParameterError("controls must name at least one widget")
    for name, w in controls.items():
        if not hasattr(w, "value"):
            raise ParameterTypeError(f"control {name!r} has no value")
        if hasattr(w, "continuous_update"):
            w.continuous_update = continuous_update

    def values() -> dict[str, Any]:
        return {name: w.value for name, w in controls.items()}

    handle = display(Image(figure_png(plot_fn(**values()))), display_id=True)
    status = widgets.HTML("")

    def redraw(_change: Any = None) -> None:
        status.value = "<span class='dt-busy'>computing...</span>"
        for w in controls.values():
            w.disabled = True
        try:
            png = figure_png(plot_fn(**values()))
        except (ValueError, TypeError) as exc:  # bad combination of slider values
            status.value = f"<span style='color:#b00'>{exc}</span>"
            return
        finally:
            for w in controls.values():
                w.disabled = False
        status.value = ""
        handle.update(Image(png))

    for w in controls.values():
        w.observe(redraw, names="value")
    items = list(controls.values())
    rows = [widgets.HBox(items[i : i + columns]) for i in range(0, len(items), columns)]
    # the note is an ordinary output: it shows even where the widget state was not saved
    display(HTML(f"<p class='dt-live-note'>{LIVE_NOTE}</p>"))
    box = widgets.VBox([*rows, status])
    box.add_class("dt-live-only")
    display(box)
