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
from ..limits import Limits
from ..lmi import Certificate as _Certificate
from ..lmi import check_size, order
from ..operating import OperatingPoint, as_point
from ..parallel import map_jobs
from ..parameters import NormalizedParameters, delay_robust, mu_max
from ._lmi import _bound_from_eps, _Evaluator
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
        Number of LMI solves of the ``tau0`` search.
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


def _search_optimal(ev: _Evaluator, tau_max: float, opts: BoundOptions, xatol: float = 1e-3):
    """Coarse geometric grid over ``(0, 2 mu_max)`` then bounded Brent around the best."""
    from scipy.optimize import minimize_scalar

    trace: list[tuple[float, float]] = []
    cache: dict[float, dict[str, Any]] = {}

    def run(t: float) -> dict[str, Any]:
        if t not in cache:
            cache[t] = ev(t)
            trace.append((t, cache[t]["X"]))
        return cache[t]

    grid = tau_max * (1.0 - np.geomspace(1.0, 1e-3, opts.n_grid))  # dense near 2 mu_max
    grid = np.concatenate([tau_max * np.array([1e-2, 0.3]), grid[1:]])
    grid = np.unique(grid[(grid > 0) & (grid < tau_max)])
    results = [run(float(t)) for t in grid]
    feas = [i for i, r in enumerate(results) if r["verdict"] == "feasible"]
    if not feas:
        return min(results, key=lambda r: r["X"]), trace
    i = min(feas, key=lambda j: results[j]["X"])
    lo = float(grid[i - 1]) if i > 0 else 0.5 * float(grid[0])
    hi = float(grid[i + 1]) if i + 1 < len(grid) else 0.5 * (float(grid[i]) + tau_max)
    penalty = 10.0 * results[i]["X"]

    def objective(t: float) -> float:
        x = run(float(t))["X"]
        return x if math.isfinite(x) else penalty

    minimize_scalar(objective, bounds=(lo, hi), method="bounded",
                    options={"xatol": xatol * tau_max, "maxiter": 20})
    feasible = [r for r in cache.values() if r["verdict"] == "feasible"]
    return min(feasible, key=lambda r: r["X"]), trace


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
                    limits: Limits | None = None) -> PracticalBound:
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
    ev = _Evaluator(pm, opts)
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
        n_solves=len(trace), stick_gap=gap,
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
    jobs = []
    for v in vals:
        n, p, o = N, pt, options
        if parameter == "N":
            n = validate.integer("N", v, lo=0)
        elif parameter == "tau0":
            o = options.replace(tau0=v)
        else:
            p = pt.replace(**{parameter: v})
        # validate in the caller's process, so bad input fails fast and clearly
        build_practical(n, p, params=params, t_min=o.t_min, t_max=o.t_max)
        jobs.append((n, p, o, params, limits))
    out = map_jobs(_bound_job, jobs, executor=executor, progress=progress, desc=parameter)
    return BoundCurve(parameter=parameter, values=tuple(float(v) for v in vals),
                      bounds=tuple(out))
