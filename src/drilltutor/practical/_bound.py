"""Theorem 2: the practical-stability bound ``X_bound`` at one operating point, and curves."""

from __future__ import annotations

import math
from collections.abc import Sequence
from concurrent.futures import Executor
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from numpy.typing import NDArray

from .. import validate
from ..errors import ParameterError, ParameterTypeError
from ..limits import Limits, check
from ..lmi import Certificate as _Certificate
from ..lmi import check_size, lmi_estimate, order
from ..operating import OperatingPoint, as_point
from ..parallel import map_jobs
from ..parameters import NormalizedParameters, delay_robust, mu_max
from ._lmi import BACKENDS, _bound_from_eps, _Evaluator
from ._matrices import build_practical
from ._options import PAPER, BoundOptions
from ._regions import sector_regions

__all__ = ["PracticalBound", "practical_bound", "BoundCurve", "bound_curve",
           "BOUND_CURVE_PARAMETERS"]

BOUND_CURVE_PARAMETERS: tuple[str, ...] = ("ki", "kp", "omega0", "N", "tau0")


@dataclass(frozen=True)
class PracticalBound(_Certificate):
    """Result of :func:`practical_bound` (a :class:`drilltutor.lmi.Certificate`).

    ``X_bound = sqrt(V_max / eps)`` with the ``eps`` chosen by ``which_eps``, recomputed
    from the verified matrices; ``x_bound_z1 = sqrt(V_max / eps_P)`` bounds ``|z1~|`` and
    ``x_bound_H = sqrt(V_max / eps_1)`` bounds ``||X~||_H``.  ``inf`` when not feasible.
    ``stick_gap`` (:func:`drilltutor.practical.stick_gap`) ``<= 0`` means the certificate's
    inequality also holds at every stuck state; ``nan`` when not feasible.
    ``delay_robust`` is ``False`` above the small-delay bound (the paper's Section IV-C):
    the bound then holds for the delay-free model only.  ``variables`` holds the
    :class:`drilltutor.practical.PracticalVariables` of the certificate.

    Attributes
    ----------
    verdict, margins, variables, certifies, status, solve_time
        As :class:`drilltutor.lmi.Certificate`.
    X_bound, x_bound_z1, x_bound_H : float
        The bounds above (``inf`` when not feasible).
    tau0 : float
        The decay multiplier of the certificate (NaN when none).
    eps_P, eps_1 : float
        The certified ``eps_P`` (step 4) and ``eps_1`` (the paper's Eq. (17)).
    taus : tuple of float
        The S-procedure multipliers.
    v_max : float
        The fixed level ``V_max`` of step 4.
    N, kp, ki, omega0
        Legendre order and the operating point (``omega0`` in rad/s).
    form, which_eps, sectors, tau0_search : str
        The :class:`drilltutor.practical.BoundOptions` used.
    t_min, t_max : float
        Sector bounds of Lemma 3 [N m].
    n_solves : int
        Number of LMI solves of the ``tau0`` search (trials, unit rescalings and the
        phase-2 certification together).
    stick_gap, delay_robust
        As above.
    tau0_trace : tuple of (float, float)
        ``(tau0, X_bound)`` of every solve of the search.
    """

    X_bound: float = math.inf
    x_bound_z1: float = math.inf
    x_bound_H: float = math.inf
    tau0: float = math.nan
    eps_P: float = -math.inf
    eps_1: float = -math.inf
    taus: tuple[float, ...] = ()
    v_max: float = 1e4
    N: int = 0
    kp: float = 0.0
    ki: float = 0.0
    omega0: float = 0.0
    form: str = ""
    which_eps: str = ""
    sectors: str = ""
    tau0_search: str = ""
    t_min: float = 0.0
    t_max: float = 0.0
    n_solves: int = 0
    stick_gap: float = math.nan
    delay_robust: bool = True
    tau0_trace: tuple[tuple[float, float], ...] = field(default=(), repr=False)

    @property
    def point(self) -> OperatingPoint:
        """The operating point of the bound."""
        return OperatingPoint(omega0=self.omega0, kp=self.kp, ki=self.ki)

    def as_dict(self) -> dict[str, Any]:
        """JSON-friendly dictionary (matrices and the tau0 trace omitted)."""
        skip = ("tau0_trace", "variables", "solve_time")
        out = {k: getattr(self, k) for k in self.__dataclass_fields__ if k not in skip}
        out["margins"] = dict(self.margins)
        out["taus"] = list(self.taus)
        return out


def _search_paper(ev: _Evaluator, tau_max: float, opts: BoundOptions):
    """Steps 1-3: ``tau0 = 2 mu_max shrink^k``, k = 1, 2, ... until the LMI is feasible."""
    trace, best = [], None
    for k in range(1, opts.max_steps + 1):
        res = ev(tau_max * opts.shrink**k)
        trace.append((res["tau0"], res["X"]))
        if res["verdict"] == "feasible":
            return res, trace
        best = res if best is None else best
    return best, trace


#: Geometric descent factor of the optimal search's sweep below its points near 2 mu_max.
_DESCENT = 1.0 / 3.0
#: Fraction of 2 mu_max solved first (a bound exists there in every case seen): its answer
#: fixes the state unit of the search's solves.
_ANCHOR = 1e-2
#: Smallest fraction of 2 mu_max the sweep tries.
_FLOOR = 1e-3
#: Tolerance of the optimal search on ``ln tau0`` (0.5 %).
_XTOL = 5e-3
#: Tolerance of the optimal search on ``ln X_bound`` (0.2 %).
_FTOL = 2e-3
#: Refinement steps of the optimal search at most (the loop terminates).
_MAX_REFINE = 24
#: Phase-2 certifications tried at most (best trial first).
_MAX_CERTIFY = 3


def _usable(res: dict[str, Any], margin: float) -> bool:
    """A trial the search may move on: an accurate answer with a bound whose re-checked
    margins are violated by no more than rounding (it is certified later, in phase 2)."""
    m = res["margins"]
    return (res["status"] == "optimal" and math.isfinite(res["X_raw"]) and bool(m)
            and min(m.values()) > -margin)


def _sweep(tau_max: float, n_grid: int) -> list[float]:
    """Downward trial fractions: ``n_grid`` points ``1 - geomspace(5e-3, 0.5)`` near
    ``2 mu_max`` (where the optimum sits for N >= 2), then a geometric descent by
    :data:`_DESCENT` down to :data:`_FLOOR`."""
    fr = list(1.0 - np.geomspace(5e-3, 0.5, n_grid))
    while fr[-1] * _DESCENT >= _FLOOR * 0.999:
        fr.append(fr[-1] * _DESCENT)
    return [tau_max * f for f in fr]


def _refine(g, a: float, b: float, c: float, fa: float, fb: float, fc: float,
            xtol: float, ftol: float) -> None:
    """Safeguarded bisection / parabolic / golden minimisation of ``g`` (on ``ln tau0``)
    from a bracket ``a < b < c`` with ``fb <= fa``, ``fb <= fc`` (``inf`` allowed at the
    ends, where the solver gave no usable answer).

    The side next to an infeasible end is bisected first (it locates the feasibility
    edge, next to which the optimum usually sits); then a parabola through three finite
    values when its vertex falls well inside, the last parabolic step shrank the bracket
    and both ends rise alike (not a cliff), a golden step otherwise.  Stops when the
    bracket is narrower than ``xtol`` or its finite ends are within ``ftol`` of ``fb``
    (``ln X``: a relative tolerance on the bound), after :data:`_MAX_REFINE` steps at most."""
    gold = 0.381966
    last_width = math.inf
    for _ in range(_MAX_REFINE):
        width = c - a
        if width <= xtol:
            return
        if not math.isfinite(fc) and c - b > xtol:
            x = 0.5 * (b + c)
        elif not math.isfinite(fa) and b - a > xtol:
            x = 0.5 * (a + b)
        else:
            ends = [f - fb for f in (fa, fc) if math.isfinite(f)]
            if ends and max(ends) <= ftol:
                return
            x = math.nan
            rises = sorted((fa - fb, fc - fb))
            if all(math.isfinite(v) for v in (fa, fb, fc)) and width < 0.75 * last_width \
                    and rises[1] <= 4.0 * rises[0]:  # a parabola, not a cliff
                num = (b - a) ** 2 * (fb - fc) - (b - c) ** 2 * (fb - fa)
                den = (b - a) * (fb - fc) - (b - c) * (fb - fa)
                if den != 0:
                    x = b - 0.5 * num / den
                if not (a + 0.05 * width < x < c - 0.05 * width) or abs(x - b) < 0.25 * xtol:
                    x = math.nan
            if math.isnan(x):
                right = (c - b) if math.isfinite(fc) else 0.0  # the edge side is located
                x = b + gold * (c - b) if right >= b - a else b - gold * (b - a)
            last_width = width
        fx = g(x)
        if fx < fb:
            if x > b:
                a, fa = b, fb
            else:
                c, fc = b, fb
            b, fb = x, fx
        elif x > b:
            c, fc = x, fx
        else:
            a, fa = x, fx


def _search_optimal(ev: _Evaluator, tau_max: float, opts: BoundOptions, xtol: float = _XTOL):
    """Minimise the solver's ``X_bound(tau0)`` over ``(0, 2 mu_max)``, then certify.

    A first solve at :data:`_ANCHOR` fixes the state unit (other units are tried there, and
    at later trials until one answers); a downward sweep (:func:`_sweep`) stops at the
    first bracket of the minimum; a
    safeguarded parabolic / bisection / golden search (:func:`_refine`) narrows it on
    ``ln tau0`` to :data:`_XTOL`.  The trials are phase-1 solves (maximise ``eps``), read
    only as the solver's answer; the best ones are then certified by a phase-2 solve
    (:meth:`_Evaluator.certify`: the largest common margin at nearly the same ``eps``) and
    decided on their numpy re-check.  An answer that fails it is never called feasible.
    """
    trace: list[tuple[float, float]] = []
    cache: dict[float, dict[str, Any]] = {}

    def run(t: float) -> dict[str, Any]:
        if t not in cache:
            cache[t] = ev(t, search=True)
            trace.append((t, cache[t]["X"]))
        return cache[t]

    def g(u: float) -> float:
        r = run(tau_max * math.exp(u))
        return math.log(r["X_raw"]) if _usable(r, opts.margin) else math.inf

    anchor = ev(tau_max * _ANCHOR, search=True, follow=False)  # other units until one answers
    cache[tau_max * _ANCHOR] = anchor
    trace.append((tau_max * _ANCHOR, anchor["X"]))
    if _usable(anchor, opts.margin):
        # the bound falls like tau0^(-1/2) away from the edge: the unit of the sweep's top
        ev.x_unit = max(anchor["X_raw"] * math.sqrt(_ANCHOR), 1.0)
    pts: list[tuple[float, float]] = []  # (u, g), descending u
    for t in _sweep(tau_max, opts.n_grid):
        u = math.log(t / tau_max)
        pts.append((u, g(u)))
        finite = [i for i, (_, v) in enumerate(pts) if math.isfinite(v)]
        if finite and pts[-1][1] > min(pts[i][1] for i in finite):
            break  # the values rise again below the best: bracketed
    vals = [v for _, v in pts]
    i = int(np.argmin(vals))
    if math.isfinite(vals[i]) and i + 1 < len(pts):
        # best at the top of the sweep: the bracket reaches 2 mu_max (1 - 1e-5), whose
        # value is not solved for (it is treated as no answer: the edge is bisected)
        c, fc = (math.log1p(-1e-5), math.inf) if i == 0 else pts[i - 1]
        a, fa = pts[i + 1]
        b, fb = pts[i]
        _refine(g, a, b, c, fa, fb, fc, xtol, _FTOL)
    trials = sorted((r for r in cache.values() if _usable(r, opts.margin)),
                    key=lambda r: r["X_raw"])
    for r in trials[:_MAX_CERTIFY]:
        ok = ev.certify(r)
        if ok["verdict"] == "feasible":
            return ok, trace
    feasible = [r for r in cache.values() if r["verdict"] == "feasible"]
    if feasible:
        return min(feasible, key=lambda r: r["X"]), trace
    return min(cache.values(), key=lambda r: r["X"]), trace


def _certifies(opts: BoundOptions) -> str:
    what = "|z1~|" if opts.which_eps == "printed" else "||X~||_H"
    proof = ("a proof for the true (set-valued) dynamics" if opts.form == "rigorous"
             and opts.sectors != "paper" else "the paper's procedure, not a proof"
             if opts.form == "printed" else "valid while the bit slips")
    return (f"ultimate bound X_bound on {what} (Theorem 2, {opts.form} form, "
            f"{opts.sectors} sectors): {proof}")


def practical_bound(N: int = 5, point: OperatingPoint | None = None, *,
                    options: BoundOptions = PAPER,
                    params: NormalizedParameters | None = None,
                    limits: Limits | None = None, backend: str = "clarabel") -> PracticalBound:
    """``X_bound`` of Theorem 2 by the paper's five-step procedure or a better search.

    Parameters
    ----------
    N
        Projection order ``>= 0``.
    point
        The operating point (``Omega0``, ``kp``, ``ki``); ``None``: the paper's.
    options
        :class:`BoundOptions`; the presets are :data:`PAPER` (default: the paper's
        procedure) and :data:`STICK_VALID` (the bound valid for the true dynamics).
    params
        Normalised parameters (``None``: the paper's).
    limits
        Resource limits; the LMI is refused beyond them.
    backend
        ``"clarabel"`` (the LMI's conic data built once, Clarabel called directly) or
        ``"cvxpy"`` (the reference path); every answer is re-checked with numpy either way.

    Returns
    -------
    PracticalBound
        ``verdict`` is ``"feasible"`` only when the solver reports ``optimal`` *and* every
        numpy-recomputed margin holds.
    """
    from ._stick import stick_gap

    pt = as_point(point)
    if not isinstance(options, BoundOptions):
        raise ParameterTypeError("options must be a BoundOptions (e.g. PAPER)")
    opts = options
    N = order(N)
    check_size(f"Theorem 2 LMI (N = {N})", 2 * (N + 1) + 6, 1, limits)  # before building
    pm = build_practical(N, pt, params=params, t_min=opts.t_min, t_max=opts.t_max,
                         torque_unit=opts.torque_unit)
    n_reg = len(sector_regions(pm, opts.sectors, opts.breakpoints))
    if n_reg > 1:
        check_size(f"Theorem 2 LMI (N = {N}, {n_reg} regions)", pm.n_bar, n_reg, limits)
    tau_max = 2.0 * mu_max(pt, params=pm.m.params)
    ev = _Evaluator(pm, opts, backend=validate.choice("backend", backend, BACKENDS))
    if opts.tau0 is not None:
        best = ev(opts.tau0)
        trace = [(opts.tau0, best["X"])]
    elif not (tau_max > 0 and math.isfinite(tau_max)):
        raise ParameterError(f"2 mu_max = {tau_max} is not a positive finite tau0 range; "
                             f"give tau0")
    elif opts.tau0_search == "paper":
        best, trace = _search_paper(ev, tau_max, opts)
    else:
        best, trace = _search_optimal(ev, tau_max, opts)
    ok = best["verdict"] == "feasible"
    cert = best["cert"]
    gap = stick_gap(pm, cert, form=opts.form, sectors=opts.sectors)["gap"] if ok else math.nan
    v = opts.v_max
    return PracticalBound(
        verdict=best["verdict"], margins=dict(best["margins"]), variables=cert,
        certifies=_certifies(opts), status=best["status"], solve_time=math.nan,
        X_bound=best["X"],
        x_bound_z1=_bound_from_eps(v, best["eps_P"]) if ok else math.inf,
        x_bound_H=_bound_from_eps(v, best["eps_1"]) if ok else math.inf,
        tau0=float(best["tau0"]), eps_P=float(best["eps_P"]), eps_1=float(best["eps_1"]),
        taus=cert.taus if cert is not None else (), v_max=v, N=pm.m.N, kp=pm.m.kp,
        ki=pm.m.ki, omega0=pm.omega0, form=opts.form, which_eps=opts.which_eps,
        sectors=opts.sectors, tau0_search=opts.search, t_min=pm.t_min, t_max=pm.t_max,
        n_solves=ev.solves, stick_gap=gap,
        delay_robust=bool(delay_robust(pt, params=pm.m.params)),
        tau0_trace=tuple(trace),
    )


@dataclass(frozen=True)
class BoundCurve:
    """``X_bound`` along one parameter (``inf`` where not feasible).

    Attributes
    ----------
    parameter : str
        The swept parameter (one of :data:`BOUND_CURVE_PARAMETERS`).
    values : tuple of float
        Its values.
    bounds : tuple of PracticalBound
        One bound per value.
    """

    parameter: str
    values: tuple[float, ...]
    bounds: tuple[PracticalBound, ...]

    @property
    def x_bound(self) -> NDArray[np.float64]:
        """``X_bound`` per value."""
        return np.array([b.X_bound for b in self.bounds])

    @property
    def verdicts(self) -> tuple[str, ...]:
        """Verdict per value."""
        return tuple(b.verdict for b in self.bounds)

    @property
    def tau0(self) -> NDArray[np.float64]:
        """``tau0`` of each bound."""
        return np.array([b.tau0 for b in self.bounds])


def _search_solves(o: BoundOptions) -> int:
    """Solves one bound's ``tau0`` search is estimated to take: 1 at a fixed ``tau0``; the
    optimal search's grid and its bounded Brent (at most ``n_grid + 2 + 20``); the paper's
    search stops at its first feasible ``tau0``: 40 is an estimate of it, not a bound
    (``max_steps`` bounds it)."""
    if o.tau0 is not None:
        return 1
    if o.tau0_search == "optimal":
        return o.n_grid + 22
    return min(o.max_steps, 40)


def _bound_job(job: tuple) -> PracticalBound:
    """Top-level (picklable) worker of :func:`bound_curve`."""
    N, point, options, params, limits = job
    return practical_bound(N, point, options=options, params=params, limits=limits)


def bound_curve(N: int = 5, point: OperatingPoint | None = None, *, parameter: str,
                values: Sequence[float], options: BoundOptions = PAPER,
                params: NormalizedParameters | None = None, executor: Executor | None = None,
                progress: bool = True, limits: Limits | None = None) -> BoundCurve:
    """``X_bound`` as a function of ``parameter`` in ``{"ki", "kp", "omega0", "N", "tau0"}``.

    The paper's Fig. 11a is ``bound_curve(5, parameter="ki", values=...)``, Fig. 11b
    ``parameter="kp"``, Fig. 9 ``parameter="omega0"`` with
    ``options=PAPER.replace(tau0=0.0153)``, Fig. 8 ``parameter="N"`` (per ``tau0``).

    Parameters
    ----------
    N, point
        As in :func:`practical_bound`; the swept one is replaced per value.
    parameter
        The swept quantity.
    values
        Its values (non-empty).
    options, params, limits
        As in :func:`practical_bound`.
    executor
        ``None`` (serial) or any ``concurrent.futures.Executor`` (see
        :func:`drilltutor.parallel.map_jobs`; with a process pool use the spawn context).
    progress
        Show a tqdm bar.

    Returns
    -------
    BoundCurve
        In the order of ``values``.
    """
    validate.choice("parameter", parameter, BOUND_CURVE_PARAMETERS)
    vals = list(values)
    if not vals:
        raise ParameterError("values must not be empty")
    pt = as_point(point)
    if not isinstance(options, BoundOptions):
        raise ParameterTypeError(f"options must be a BoundOptions, got {type(options).__name__}")
    jobs = []
    for v in vals:
        n, p, o = N, pt, options
        if parameter == "N":
            n = order(v)
        elif parameter == "tau0":
            o = options.replace(tau0=v)
        else:
            p = pt.replace(**{parameter: v})
        jobs.append((order(n), p, o, params, limits))
    # the whole curve, before its first solve: each value's search x one LMI's estimate
    seconds = sum(_search_solves(o) * lmi_estimate(2 * (n + 1) + 6)[1] for n, _, o, _, _ in jobs)
    memory = max(lmi_estimate(2 * (n + 1) + 6)[0] for n, _, _, _, _ in jobs)
    check(f"bound_curve ({parameter}: {len(jobs)} values)", memory_bytes=memory,
          seconds=seconds, limits=limits,
          hint="use fewer values or a lower N (or pass larger drilltutor.limits.Limits)")
    for n, p, o, _, _ in jobs:  # validate in the caller's process: bad input fails fast
        build_practical(n, p, params=params, t_min=o.t_min, t_max=o.t_max)
    out = map_jobs(_bound_job, jobs, executor=executor, progress=progress, desc=parameter)
    return BoundCurve(parameter=parameter, values=tuple(float(v) for v in vals),
                      bounds=tuple(out))
