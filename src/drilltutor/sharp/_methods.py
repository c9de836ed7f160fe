"""The certified stick-slip bounds, one function per method, and the tightest of them.

Every method returns a :class:`MethodResult` whose ``bound_H`` is finite only when the
solver reported ``optimal`` *and* every numpy-recomputed margin is positive (verdict
``"feasible"``); otherwise the verdict is ``"infeasible"`` or ``"inconclusive"`` and the
bound is ``inf``.  All bounds are on ``||X - X_inf||_H`` and valid for the set-valued
(stick-slip) dynamics.

Methods (:data:`METHODS`)
-------------------------
``"stick"``
    Today's rigorous Theorem 2 (:func:`drilltutor.practical.practical_bound` with
    ``form="rigorous"``, ``which_eps="eps1"``, ``sectors="stick"``, optimal ``tau0``).
``"piecewise"``
    The same with the friction law split over speed intervals (chord and tangent per
    interval, the stuck mode with its torque balance): ``sectors="piecewise"``.
``"modes"``
    Three friction modes (forward slip with the sign and tangent facts of the decreasing,
    convex law; backward slip; stuck with the torque balance) and an optimised level set:
    ``V_max`` is a decision variable and the ball radius is minimised directly
    (:mod:`drilltutor.sharp._modes`).
``"shifted"``
    ``"modes"`` plus a free linear term ``2 p^T Z`` in ``V`` (the level set's centre moves
    off the equilibrium, towards the stick-slip cycle).
``"lure"``
    ``"shifted"`` plus the Lur'e-Postnikov term ``2 lambda int_0^{z1~} (T_nl - T0)``.
``"slope"``
    ``"shifted"`` plus the slope restriction of the friction law (``T - s theta``
    monotone, the stick jump included) through a first-order Zames-Falb filter: virtual
    states ``psi`` (low-pass of ``z1~``) in the quadratic part of ``V`` and ``eta``
    (low-pass of the convex potential) with weight ``kappa`` (:mod:`drilltutor.sharp._slope`).
``"nested"``
    A ``"shifted"`` certificate ``V1`` first; then a second functional ``V2`` that only has
    to decrease inside ``{V1 <= V1_max}`` (S-procedure on ``V1_max - V1 >= 0``), so its decay
    multiplier may exceed ``2 mu_max``; the ball uses both level sets
    (:mod:`drilltutor.sharp._nested`).
"""

from __future__ import annotations

import math
import time
from concurrent.futures import Executor
from dataclasses import dataclass, field, replace
from typing import Any

from .. import validate
from ..operating import OperatingPoint, as_point
from ..parameters import NormalizedParameters
from ._assumptions import SHAPE_METHODS, check_friction_shape, friction_shape_violation
from ._modes import ModeOptions, radius_from_certificate, solve_modes, verify_modes
from ._nested import NestedOptions, radius_nested, solve_nested, verify_nested
from ._slope import SlopeOptions, radius_slope, solve_slope, verify_slope

__all__ = ["METHODS", "MethodResult", "BestBound", "bound_stick", "bound_piecewise",
           "bound_modes", "bound_shifted", "bound_lure", "bound_slope", "bound_nested",
           "run_method", "best_bound", "TAU0_FRACTIONS", "BEST_METHODS"]

METHODS: tuple[str, ...] = ("stick", "piecewise", "modes", "shifted", "lure", "slope",
                             "nested")

#: Fractions of ``2 mu_max`` (the paper's Eq. (23)) tried for ``tau0`` by the mode methods.
TAU0_FRACTIONS: tuple[float, ...] = (0.97, 0.99)

#: Smaller fractions tried in turn when none of the first ones gives a verified certificate.
FALLBACK_FRACTIONS: tuple[float, ...] = (0.95, 0.9, 0.8, 0.5, 0.25)

_MODE_OPTIONS = {
    "modes": ModeOptions(shift=False, lure=False),
    "shifted": ModeOptions(shift=True, lure=False),
    "lure": ModeOptions(shift=True, lure=True),
    "slope": SlopeOptions(),
}

#: Solve, verify and radius functions of each options type (mode and slope certificates).
_SOLVERS = {ModeOptions: (solve_modes, verify_modes, radius_from_certificate),
            SlopeOptions: (solve_slope, verify_slope, radius_slope)}


@dataclass(frozen=True)
class MethodResult:
    """One verified (or rejected) certificate.

    Attributes
    ----------
    method
        Name in :data:`METHODS`.
    bound_H
        Certified bound on ``||X~||_H`` on the attractor (``inf`` unless feasible).
    verdict
        ``"feasible"``, ``"infeasible"`` or ``"inconclusive"``.
    margins
        Eigenvalue margins recomputed with numpy (positive: the condition holds).
    tau0
        The decay multiplier of the level-set S-procedure.
    seconds
        Wall time of the method.
    N, point
        Legendre order and operating point of the run.
    status
        The solver's status string (or why no solve was attempted).
    certificate
        The numeric decision variables (for re-verification and the trajectory checks).
    """

    method: str
    bound_H: float
    verdict: str
    margins: dict[str, float]
    tau0: float
    seconds: float
    N: int
    point: OperatingPoint
    status: str = ""
    certificate: Any = field(default=None, repr=False, compare=False)

    @property
    def min_margin(self) -> float:
        """Smallest recomputed margin (``nan`` when there is no certificate)."""
        return min(self.margins.values()) if self.margins else math.nan

    def as_dict(self) -> dict[str, Any]:
        """JSON-friendly dictionary (certificate omitted)."""
        return {"method": self.method, "bound_H": self.bound_H, "verdict": self.verdict,
                "margins": dict(self.margins), "tau0": self.tau0, "seconds": self.seconds,
                "N": self.N, **self.point.as_dict(), "status": self.status}


@dataclass(frozen=True)
class BestBound:
    """The tightest verified bound of :func:`best_bound`.

    Attributes
    ----------
    bound_H, verdict, method
        The winning bound on ``||X~||_H``, its verdict and its method (``"none"`` when no
        certificate could be verified: then ``bound_H`` is ``inf`` and ``verdict`` the best
        verdict met).
    margins, tau0, seconds
        The winner's recomputed margins and ``tau0``; total wall time.
    N, point
        Legendre order and operating point.
    tried
        Every method's :class:`MethodResult`.
    """

    bound_H: float
    verdict: str
    method: str
    margins: dict[str, float]
    N: int
    point: OperatingPoint
    tau0: float
    seconds: float
    tried: tuple[MethodResult, ...] = field(repr=False, default=())

    def as_dict(self) -> dict[str, Any]:
        """Keys ``bound_H``, ``verdict``, ``method``, ``margins`` plus the point and timing."""
        return {"bound_H": self.bound_H, "verdict": self.verdict, "method": self.method,
                "margins": dict(self.margins), "N": self.N, **self.point.as_dict(),
                "tau0": self.tau0, "seconds": self.seconds,
                "tried": {r.method: {"bound_H": r.bound_H, "verdict": r.verdict}
                          for r in self.tried}}


def _check(N: int, point: OperatingPoint | None, params,
           executor=None) -> tuple[int, OperatingPoint]:
    from ..parallel import check_executor

    check_executor(executor)
    N = validate.integer("N", N, lo=0, hi=12)
    point = as_point(point)
    validate.positive("omega0", point.omega0)
    if point.ki == 0:
        from ..errors import ParameterError

        raise ParameterError("ki must be != 0 (the equilibrium of Lemma 1 needs it), got 0")
    if params is not None and not isinstance(params, NormalizedParameters):
        from ..errors import ParameterTypeError

        raise ParameterTypeError("params must be NormalizedParameters or None")
    return N, point


#: ``tau0 / (2 mu_max)`` of the single solve of the quick ``"stick"`` run in :func:`best_bound`.
QUICK_FRACTION = 0.99


def _practical(method: str, N: int, point: OperatingPoint, params,
               quick: bool = False) -> MethodResult:
    from ..practical import STICK_VALID, practical_bound

    t = time.perf_counter()
    opts = STICK_VALID.replace(sectors="stick" if method == "stick" else "piecewise")
    b = None
    if quick:  # one solve near the end of the tau0 range, where the optimum sits
        from ..parameters import mu_max, normalize

        tau = QUICK_FRACTION * 2.0 * mu_max(point, params=normalize() if params is None else params)
        b = practical_bound(N, point, options=opts.replace(tau0=tau), params=params)
    if b is None or b.verdict != "feasible":
        b = practical_bound(N, point, options=opts.replace(tau0_search="optimal"), params=params)
    ok = b.verdict == "feasible" and all(v > 0 for v in b.margins.values())
    return MethodResult(method=method, bound_H=b.x_bound_H if ok else math.inf,
                        verdict=b.verdict if ok or b.verdict != "feasible" else "inconclusive",
                        margins=dict(b.margins), tau0=b.tau0,
                        seconds=time.perf_counter() - t, N=N, point=point, status=b.status)


def bound_stick(N: int = 5, point: OperatingPoint | None = None, *,
                params: NormalizedParameters | None = None) -> MethodResult:
    """Method ``"stick"``: the rigorous Theorem 2 with the stick-valid sector set.

    Parameters
    ----------
    N
        Legendre order (0..12).
    point
        Operating point (default: the paper's).
    params
        Normalised parameters (default: the paper's Table III).

    Returns
    -------
    MethodResult
    """
    N, point = _check(N, point, params)
    return _practical("stick", N, point, params)


def bound_piecewise(N: int = 5, point: OperatingPoint | None = None, *,
                    params: NormalizedParameters | None = None) -> MethodResult:
    """Method ``"piecewise"``: Theorem 2 with sectors split over speed intervals.

    Slow: about 35 s at ``N = 5``.

    Parameters
    ----------
    N, point, params
        Legendre order (0..12), operating point and normalised parameters, as
        :func:`bound_stick`.

    Returns
    -------
    MethodResult
    """
    N, point = _check(N, point, params)
    return _practical("piecewise", N, point, params)


def _mode_job(job: tuple) -> dict[str, Any]:
    """One ``tau0`` of a mode method (top level: picklable for process pools)."""
    from ..practical import build_practical

    params, point, N, tau0, opts = job
    pm = build_practical(N, point, params=params)
    solve, verify, radius = _SOLVERS[type(opts)]
    status, cert = solve(pm, tau0, opts)
    return _decided(status, cert, tau0, lambda c: verify(pm, c, opts), lambda c: radius(pm, c))


def _decided(status: str, cert, tau0: float, verify, radius) -> dict[str, Any]:
    """One solve's verdict: feasible, with its radius as the bound, only when the solver
    said optimal, every numpy margin ``verify(cert)`` is positive and ``radius(cert)`` is
    finite."""
    if cert is None:
        verdict = "infeasible" if status == "infeasible" else "inconclusive"
        return {"status": status, "verdict": verdict, "bound": math.inf, "margins": {},
                "cert": None, "tau0": tau0}
    margins = verify(cert)
    rho = radius(cert)["rho"]
    ok = status == "optimal" and all(v > 0 for v in margins.values()) and math.isfinite(rho)
    return {"status": status, "verdict": "feasible" if ok else "inconclusive",
            "bound": rho if ok else math.inf, "margins": margins, "cert": cert, "tau0": tau0}


def _modes(method: str, N: int, point: OperatingPoint, params, executor,
           fractions: tuple[float, ...]) -> MethodResult:
    from ..parallel import map_jobs
    from ..parameters import mu_max, normalize

    t = time.perf_counter()
    p = normalize() if params is None else params
    tau_max = 2.0 * mu_max(point, params=p)
    if not (math.isfinite(tau_max) and tau_max > 0):
        return MethodResult(method, math.inf, "inconclusive", {}, math.nan,
                            time.perf_counter() - t, N, point, "no decay-rate range")
    opts = _MODE_OPTIONS[method]
    jobs = [(params, point, N, f * tau_max, opts) for f in fractions]
    res = map_jobs(_mode_job, jobs, executor=executor, progress=False)
    for f in FALLBACK_FRACTIONS:  # low N certifies a smaller decay rate (Table IV)
        if any(r["verdict"] == "feasible" for r in res):
            break
        res.append(_mode_job((params, point, N, f * tau_max, opts)))
    feas = [r for r in res if r["verdict"] == "feasible"]
    best = min(feas, key=lambda r: r["bound"]) if feas else (
        next((r for r in res if r["verdict"] == "inconclusive"), res[0]))
    return MethodResult(method=method, bound_H=best["bound"], verdict=best["verdict"],
                        margins=best["margins"], tau0=best["tau0"],
                        seconds=time.perf_counter() - t, N=N, point=point,
                        status=best["status"], certificate=best["cert"])


def bound_modes(N: int = 5, point: OperatingPoint | None = None, *,
                params: NormalizedParameters | None = None, executor: Executor | None = None,
                fractions: tuple[float, ...] = TAU0_FRACTIONS) -> MethodResult:
    """Method ``"modes"``: three friction modes and an optimised level set.

    Parameters
    ----------
    N, point, params
        As :func:`bound_stick`.
    executor
        Optional executor for the ``tau0`` values (:func:`drilltutor.parallel.map_jobs`).
    fractions
        ``tau0`` values tried, as fractions of ``2 mu_max`` (the paper's Eq. (23)).

    Returns
    -------
    MethodResult
        The best verified ``tau0``.
    """
    return _checked_modes("modes", N, point, params, executor, fractions)


def _friction_of(params):
    from ..parameters import normalize

    return (normalize() if params is None else params).friction


def _checked_modes(method: str, N, point, params, executor, fractions) -> MethodResult:
    """Validate the shared arguments of the ``tau0``-swept methods, then run ``method``."""
    N, point = _check(N, point, params, executor)
    check_friction_shape(method, _friction_of(params))
    return _modes(method, N, point, params, executor, _fractions(fractions))


def bound_shifted(N: int = 5, point: OperatingPoint | None = None, *,
                  params: NormalizedParameters | None = None, executor: Executor | None = None,
                  fractions: tuple[float, ...] = TAU0_FRACTIONS) -> MethodResult:
    """Method ``"shifted"``: ``"modes"`` with the level set's centre optimised.

    Parameters
    ----------
    N, point, params, executor, fractions
        As :func:`bound_modes`.

    Returns
    -------
    MethodResult
        The best verified ``tau0`` with the optimised centre.
    """
    return _checked_modes("shifted", N, point, params, executor, fractions)


def bound_lure(N: int = 5, point: OperatingPoint | None = None, *,
               params: NormalizedParameters | None = None, executor: Executor | None = None,
               fractions: tuple[float, ...] = TAU0_FRACTIONS) -> MethodResult:
    """Method ``"lure"``: ``"shifted"`` plus the Lur'e-Postnikov friction potential in ``V``.

    Parameters
    ----------
    N, point, params, executor, fractions
        As :func:`bound_shifted` (and so as :func:`bound_modes`).

    Returns
    -------
    MethodResult
        The best verified ``tau0`` with the friction potential.
    """
    return _checked_modes("lure", N, point, params, executor, fractions)


def bound_slope(N: int = 5, point: OperatingPoint | None = None, *,
                params: NormalizedParameters | None = None, executor: Executor | None = None,
                fractions: tuple[float, ...] = TAU0_FRACTIONS) -> MethodResult:
    """Method ``"slope"``: ``"shifted"`` plus a Zames-Falb filter on the friction's slope.

    Parameters
    ----------
    N, point, params, executor, fractions
        As :func:`bound_shifted`.

    Returns
    -------
    MethodResult
        The best verified ``tau0``; the certificate is a
        :class:`drilltutor.sharp.SlopeCertificate`.
    """
    return _checked_modes("slope", N, point, params, executor, fractions)


def _nested_job(job: tuple) -> dict[str, Any]:
    """Step 2 of ``"nested"`` at one rate factor (top level: picklable for process pools)."""
    from ..practical import build_practical

    params, point, N, tau2, first, opts = job
    pm = build_practical(N, point, params=params)
    status, cert = solve_nested(pm, first, tau2, opts)
    return _decided(status, cert, tau2, lambda c: verify_nested(pm, c, opts),
                    lambda c: radius_nested(pm, c))


def bound_nested(N: int = 5, point: OperatingPoint | None = None, *,
                 params: NormalizedParameters | None = None, executor: Executor | None = None,
                 fractions: tuple[float, ...] = TAU0_FRACTIONS,
                 options: NestedOptions | None = None) -> MethodResult:
    """Method ``"nested"``: a faster-decaying second functional inside ``"shifted"``'s set.

    Parameters
    ----------
    N, point, params, executor, fractions
        As :func:`bound_shifted` (``fractions`` are those of step 1).
    options
        :class:`drilltutor.sharp.NestedOptions` (the step-2 rates; default the class's).

    Returns
    -------
    MethodResult
        ``tau0`` is the step-2 rate; the certificate is a
        :class:`drilltutor.sharp.NestedCertificate`; when step 1 fails, its result; when
        step 2 fails or is not tighter, step 1's (verified) result and certificate.
    """
    from ..parallel import map_jobs
    from ..parameters import mu_max, normalize

    N, point = _check(N, point, params, executor)
    validate.instance("options", options, NestedOptions)
    check_friction_shape("nested", _friction_of(params))
    t = time.perf_counter()
    first = _modes("shifted", N, point, params, executor, _fractions(fractions))
    if first.verdict != "feasible":
        return MethodResult("nested", math.inf, first.verdict, first.margins, first.tau0,
                            time.perf_counter() - t, N, point, "step 1: " + first.status)
    opts = NestedOptions() if options is None else options
    tau_max = 2.0 * mu_max(point, params=normalize() if params is None else params)
    jobs = [(params, point, N, f * tau_max, first.certificate, opts)
            for f in opts.rate_factors]
    res = map_jobs(_nested_job, jobs, executor=executor, progress=False)
    feas = [r for r in res if r["verdict"] == "feasible"]
    best = min(feas, key=lambda r: r["bound"]) if feas else None
    if best is None or best["bound"] >= first.bound_H:
        # step 1 alone is a verified bound too: report it when step 2 does not improve it
        return replace(first, method="nested", seconds=time.perf_counter() - t,
                       status="step 2 not verified or not tighter; step 1 bound")
    return MethodResult(method="nested", bound_H=best["bound"], verdict="feasible",
                        margins=best["margins"], tau0=best["tau0"],
                        seconds=time.perf_counter() - t, N=N, point=point,
                        status=best["status"], certificate=best["cert"])


def _fractions(fractions) -> tuple[float, ...]:
    if isinstance(fractions, (str, bytes)) or not hasattr(fractions, "__iter__"):
        from ..errors import ParameterTypeError

        raise ParameterTypeError("fractions must be a sequence of numbers in (0, 1), got "
                                 f"{type(fractions).__name__}")
    fractions = list(fractions)
    if len(fractions) > 64:
        from ..errors import ParameterError

        raise ParameterError(f"fractions must hold at most 64 values, got {len(fractions)}")
    out = tuple(validate.in_range("fractions", f, 0.0, 1.0, lo_open=True, hi_open=True)
                for f in fractions)
    if not out:
        from ..errors import ParameterError

        raise ParameterError("fractions must hold at least one value in (0, 1)")
    return out


_RUNNERS = {"stick": bound_stick, "piecewise": bound_piecewise, "modes": bound_modes,
            "shifted": bound_shifted, "lure": bound_lure, "slope": bound_slope,
            "nested": bound_nested}


def run_method(N: int, point: OperatingPoint | None, method: str, *,
               params: NormalizedParameters | None = None, executor: Executor | None = None,
               fractions: tuple[float, ...] = TAU0_FRACTIONS) -> MethodResult:
    """Run one method of :data:`METHODS` by name.

    Parameters
    ----------
    N, point
        As :func:`bound_modes` (``point=None``: the paper's).
    method
        Name in :data:`METHODS`.
    params, executor, fractions
        As :func:`bound_modes` (``executor`` and ``fractions`` are ignored by ``"stick"``
        and ``"piecewise"``, which search ``tau0`` themselves).

    Returns
    -------
    MethodResult
    """
    validate.choice("method", method, METHODS)
    fractions = validate.real_tuple("fractions", fractions, 0.0, 1.0, lo_open=True,
                                    max_len=100, allow_empty=False)
    from ..parallel import check_executor

    check_executor(executor)
    if method in ("stick", "piecewise"):
        return _RUNNERS[method](N, point, params=params)
    return _RUNNERS[method](N, point, params=params, executor=executor, fractions=fractions)


#: Methods tried by :func:`best_bound` (fast ones; ``"piecewise"`` never beat ``"stick"``
#: on the paper's data and takes ~35 s at N = 5, ``"lure"`` never beat ``"shifted"``, and
#: ``"slope"`` is within 0.02% of ``"shifted"`` at N = 3, 5, 7 for about twice the time;
#: ``"nested"`` starts from ``"shifted"`` and falls back to it when its step 2 fails, so
#: ``"shifted"`` itself is not run twice).
BEST_METHODS: tuple[str, ...] = ("stick", "nested")

#: The single ``tau0`` fraction :func:`best_bound` gives the mode methods (time budget).
BEST_FRACTIONS: tuple[float, ...] = (0.98,)


#: The single step-2 rate (times ``2 mu_max``) :func:`best_bound` gives ``"nested"``: the
#: best of (8, 11, 15) at N = 5, 7 on the paper's data, one solve instead of three.
BEST_NESTED = NestedOptions(rate_factors=(11.0,))


def _best_run(method: str, N: int, point: OperatingPoint, params, executor) -> MethodResult:
    """One method of :func:`best_bound` with its reduced (time-budget) settings."""
    if method == "stick":
        return _practical(method, N, point, params, quick=True)
    if method == "nested":
        return bound_nested(N, point, params=params, executor=executor,
                            fractions=BEST_FRACTIONS, options=BEST_NESTED)
    return run_method(N, point, method, params=params, executor=executor, fractions=BEST_FRACTIONS)


def best_bound(N: int, point: OperatingPoint | None = None, *,
               params: NormalizedParameters | None = None,
               executor: Executor | None = None) -> BestBound:
    """The tightest verified bound on ``||X - X_inf||_H`` the library can certify.

    Parameters
    ----------
    N
        Legendre order (0..12).
    point
        Operating point (default: the paper's ``Omega0 = 5``, ``kp = 1e-3``, ``ki = 10``).
    params
        Normalised parameters (default: the paper's Table III).
    executor
        Optional executor for the ``tau0`` values of the mode methods.

    Returns
    -------
    BestBound
        ``as_dict()`` has ``"bound_H"``, ``"verdict"``, ``"method"``, ``"margins"``.  A
        friction law outside the assumptions of the mode methods (not decreasing from
        ``mu_sb`` to ``mu_cb``) leaves only ``"stick"`` to try.
    """
    N, point = _check(N, point, params, executor)
    t = time.perf_counter()
    # outside the friction-shape assumptions of the mode methods only "stick" applies
    shape_ok = friction_shape_violation(_friction_of(params)) is None
    methods = [m for m in BEST_METHODS if shape_ok or m not in SHAPE_METHODS]
    tried = tuple(_best_run(m, N, point, params, executor) for m in methods)
    feas = [r for r in tried if r.verdict == "feasible"]
    if feas:
        win = min(feas, key=lambda r: r.bound_H)
        return BestBound(win.bound_H, "feasible", win.method, dict(win.margins), N, point,
                         win.tau0, time.perf_counter() - t, tried)
    verdict = "inconclusive" if any(r.verdict == "inconclusive" for r in tried) else (
        "infeasible")
    return BestBound(math.inf, verdict, "none", {}, N, point, math.nan,
                     time.perf_counter() - t, tried)
