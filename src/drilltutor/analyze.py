"""Analyse a drill string (a :class:`~drilltutor.rig.Rig`) at a list of set points.

:func:`analyze` calls the library's engines, one job per set point plus one for what does not
depend on the set point, through :func:`drilltutor.parallel.map_jobs` (serially, on a process
pool or on a ``dask.distributed`` cluster: the same numbers either way).  Nothing here
re-implements an engine: every number comes from the function named in the table below.

JSON keys of :meth:`Analysis.as_json` (stable; ``null`` stands for NaN or infinity):

==============================  ==========================================================
key                             meaning (the library function that computes it)
==============================  ==========================================================
``rig``                         the rig (:meth:`drilltutor.rig.Rig.as_dict`)
``options``                     the analysis options (:class:`AnalyzeOptions`)
``normalized``                  Table III values (:meth:`NormalizedParameters.as_dict`)
``kp``, ``ki``                  normalised gains; ``kp_si`` [N m s/rad], ``ki_si`` [N m/rad]
``mu_max``                      neutral-chain decay bound, the paper's Eq. (23) (``mu_max``)
``kp_delay_bound``              largest delay-robust ``kp`` (``kp_delay_bound``)
``delay_robust``                ``kp`` below it (``delay_robust``)
``spectrum.stable``             exact verdict of the paper's linear loop, Eq. (10)
                                (``spectral_verdict``, friction slope 0); as
                                ``drilltutor spectrum``
``spectrum.decay_rate``         ``-max(Re s)`` of that loop
``spectrum.rightmost``          ``[re, im]`` of the rightmost roots (``count`` of them)
``spectrum.chain_abscissa``     asymptote ``-mu_max - gamma_t / 2`` of the neutral chain
``theorem1.verdict``            Theorem 1 at ``mu = 0`` (``theorem1.stability``); as
                                ``drilltutor stability``
``theorem1.decay_rate``         certified rate, Corollary 1 (``theorem1.decay_rate``,
                                ``cap="mu_max"``); as ``drilltutor decay-rate --cap mu_max``;
                                ``certified`` and the bisection ``bracket``
``critical.omega0_critical``    ``Omega0*`` [rad/s] (``hopf.critical_omega0``); as
                                ``drilltutor hopf``; also ``frequency_hz``, ``status``,
                                ``bracket`` (unstable, stable speeds)
``set_points[i].omega0``        the set point [rad/s]
``set_points[i].equilibrium``   ``T0`` [N m], ``phi_x1``, ``slope``, ``z2``
                                (``models.equilibrium``)
``set_points[i].linearised``    verdict of the loop linearised at the set point (friction
                                slope ``T_nl'(Omega0)``): ``stable``, ``rightmost``,
                                ``decay_rate``, ``friction_slope``
``set_points[i].bound``         certified stick-slip bound on ``||X - X_inf||_H``:
                                ``bound_H``, ``verdict``, ``method`` (``sharp.best_bound``,
                                or ``sharp.bound_stick`` with ``bound="stick"``); as
                                ``drilltutor bound --best``
``set_points[i].attractor``     simulated attractor from ``ic`` (``models.simulate``,
                                ``limit_cycle_stats``, ``practical.attractor``):
                                ``frequency_hz``, ``period_s``, ``amplitude`` (peak to
                                peak of the bit speed, rad/s), ``z1_min``, ``z1_max``,
                                ``stuck_fraction``, ``sustained``, ``max_H``, ``t_end``
``set_points[i].bound_holds``   simulated ``max_H <= bound_H`` (``null`` without a bound)
``seconds``                     wall time of the analysis
==============================  ==========================================================
"""

from __future__ import annotations

import math
import time
from concurrent.futures import Executor
from dataclasses import asdict, dataclass, field
from typing import Any

import numpy as np

from . import validate
from .errors import ParameterError, ParameterTypeError
from .operating import Gains
from .parallel import map_jobs
from .rig import Rig, load_rig

__all__ = ["AnalyzeOptions", "RigSummary", "SetPointResult", "Analysis", "analyze",
           "parse_grid", "BOUNDS"]

#: Choices of :attr:`AnalyzeOptions.bound`.
BOUNDS: tuple[str, ...] = ("best", "stick", "none")
_ICS = ("rest", "perturbed", "equilibrium")


@dataclass(frozen=True)
class AnalyzeOptions:
    """Settings of :func:`analyze`.

    Parameters
    ----------
    N : int
        Legendre order of Theorem 1, Corollary 1 and the bound (0..12; the paper's 5).
    bound : str
        ``"best"`` (``sharp.best_bound``, the tightest verified bound, tens of seconds per
        set point), ``"stick"`` (``sharp.bound_stick``: one rigorous Theorem 2 solve) or
        ``"none"``.
    cells : int
        Finite-volume cells of the simulation (``>= 10``).
    t_end : float or None
        Simulated horizon [s]; ``None``: 40 periods of the rightmost linear mode, within
        [100, 4000] s (a deep string's cycle is slow).
    ic : str
        Initial condition of the simulation: ``"rest"`` (start-up, the default),
        ``"perturbed"`` or ``"equilibrium"``.
    count : int
        Number of rightmost roots reported (1..20).
    decay_tol : float
        Bisection tolerance of the certified decay rate.
    """

    N: int = 5
    bound: str = "best"
    cells: int = 40
    t_end: float | None = None
    ic: str = "rest"
    count: int = 3
    decay_tol: float = 1e-4

    def __post_init__(self) -> None:
        validate.integer("N", self.N, 0, 12)
        validate.choice("bound", self.bound, BOUNDS)
        validate.integer("cells", self.cells, 10, 2000)
        if self.t_end is not None:
            object.__setattr__(self, "t_end", validate.in_range("t_end", self.t_end, 1.0,
                                                                 1e5))
        validate.choice("ic", self.ic, _ICS)
        validate.integer("count", self.count, 1, 20)
        validate.in_range("decay_tol", self.decay_tol, 1e-9, 1e-1)


@dataclass(frozen=True)
class RigSummary:
    """What does not depend on the set point: the linear loop and the critical speed.

    Parameters
    ----------
    mu_max, kp_delay_bound : float
        The paper's Eq. (23) and the delay-robust gain bound of its Section IV-C.
    delay_robust : bool
        ``kp < kp_delay_bound`` (Hale's condition).
    spectrum : dict
        ``stable``, ``decay_rate``, ``rightmost`` (list of ``[re, im]``), ``chain_abscissa``.
    theorem1 : dict
        ``verdict`` (``mu = 0``), ``decay_rate`` (certified), ``certified``, ``bracket``.
    critical : dict
        ``omega0_critical``, ``frequency_hz``, ``status``, ``bracket``.
    """

    mu_max: float
    kp_delay_bound: float
    delay_robust: bool
    spectrum: dict[str, Any]
    theorem1: dict[str, Any]
    critical: dict[str, Any]


@dataclass(frozen=True)
class SetPointResult:
    """The analysis at one set point.

    Parameters
    ----------
    omega0 : float
        The set point [rad/s].
    equilibrium, linearised, bound, attractor : dict
        See the module's key table.
    bound_holds : bool or None
        Simulated ``max_H <= bound_H`` (``None`` without a finite bound).
    trace_t, trace_z1 : tuple of float
        The simulated bit speed over the final third (at most 1500 samples), for figures.
    """

    omega0: float
    equilibrium: dict[str, float]
    linearised: dict[str, Any]
    bound: dict[str, Any]
    attractor: dict[str, Any]
    bound_holds: bool | None
    trace_t: tuple[float, ...] = field(default=(), repr=False)
    trace_z1: tuple[float, ...] = field(default=(), repr=False)

    def as_json(self) -> dict[str, Any]:
        """The JSON keys of one set point (the traces left out).

        Returns
        -------
        dict
        """
        return {"omega0": self.omega0, "equilibrium": dict(self.equilibrium),
                "linearised": dict(self.linearised), "bound": dict(self.bound),
                "attractor": dict(self.attractor), "bound_holds": self.bound_holds}


@dataclass(frozen=True)
class Analysis:
    """Result of :func:`analyze`.

    Parameters
    ----------
    rig : Rig
        The analysed string.
    options : AnalyzeOptions
        The settings used.
    summary : RigSummary
        The set-point-independent part.
    set_points : tuple of SetPointResult
        One per set point, in the order asked.
    seconds : float
        Wall time.
    """

    rig: Rig
    options: AnalyzeOptions
    summary: RigSummary
    set_points: tuple[SetPointResult, ...]
    seconds: float = field(default=0.0, compare=False)

    def as_json(self) -> dict[str, Any]:
        """Plain JSON-serialisable dictionary with the documented keys (module docstring).

        Returns
        -------
        dict
        """
        s, r = self.summary, self.rig
        out = {"rig": r.as_dict(), "options": asdict(self.options),
               "normalized": r.params.as_dict(), "kp": r.point.kp, "ki": r.point.ki,
               "kp_si": r.kp_si, "ki_si": r.ki_si, "mu_max": s.mu_max,
               "kp_delay_bound": s.kp_delay_bound, "delay_robust": s.delay_robust,
               "spectrum": dict(s.spectrum), "theorem1": dict(s.theorem1),
               "critical": dict(s.critical),
               "set_points": [p.as_json() for p in self.set_points],
               "seconds": self.seconds}
        return _clean(out)


def _clean(obj: Any) -> Any:
    """NaN and infinities to ``None``, numpy scalars and tuples to plain types."""
    if isinstance(obj, dict):
        return {str(k): _clean(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [_clean(v) for v in obj]
    if isinstance(obj, (bool, np.bool_)):
        return bool(obj)
    if isinstance(obj, (int, np.integer)):
        return int(obj)
    if isinstance(obj, (float, np.floating)):
        return float(obj) if math.isfinite(obj) else None
    return obj


def _pair(z: complex) -> list[float]:
    return [float(z.real), float(z.imag)]


def _rightmost(p, verdict, count: int) -> list[list[float]]:
    """The ``count`` rightmost roots of a verdict (upper half plane), the rightmost first:
    those located by the verdict, completed by a Newton search in a box."""
    from .spectrum import rightmost_roots

    roots = [complex(z) for z in verdict.roots if z.imag >= -1e-12]
    if len(roots) < count:
        box = rightmost_roots(Gains(verdict.kp, verdict.ki), params=p, im_max=60.0,
                              friction_slope=verdict.friction_slope)
        roots += [complex(z) for z in box.roots if z.imag >= -1e-12]
    out: list[complex] = []
    for z in sorted(roots, key=lambda w: -w.real):
        if all(abs(z - w) > 1e-7 * max(1.0, abs(z)) for w in out):
            out.append(z)
    return [_pair(z) for z in out[:count]]


def _verdict(p, kp: float, ki: float, slope: float = 0.0):
    from .spectrum import spectral_verdict

    return spectral_verdict(Gains(kp, ki), params=p, friction_slope=slope)


def _summary(rig: Rig, opts: AnalyzeOptions) -> RigSummary:
    from .hopf import critical_omega0
    from .parameters import delay_robust, kp_delay_bound, mu_max
    from .theorem1 import decay_rate, stability

    p, (kp, ki) = rig.params, rig.point.gains
    v = _verdict(p, kp, ki)
    cert = stability(opts.N, Gains(kp, ki), params=p)
    rate = decay_rate(opts.N, Gains(kp, ki), tol=opts.decay_tol, cap="mu_max", params=p)
    crit = critical_omega0(Gains(kp, ki), params=p)
    return RigSummary(
        mu_max=mu_max(Gains(kp=kp), params=p), kp_delay_bound=kp_delay_bound(params=p),
        delay_robust=bool(delay_robust(Gains(kp=kp), params=p)),
        spectrum={"stable": v.stable, "decay_rate": v.decay_rate,
                  "rightmost": _rightmost(p, v, opts.count), "chain_abscissa": v.chain},
        theorem1={"verdict": cert.verdict, "decay_rate": rate.mu, "certified": rate.certified,
                  "bracket": list(rate.bracket)},
        critical={"omega0_critical": crit.omega0_critical, "frequency_hz": crit.frequency_hz,
                  "status": crit.status, "bracket": list(crit.bracket)})


def _bound(rig: Rig, omega0: float, opts: AnalyzeOptions) -> dict[str, Any]:
    from . import sharp

    point = rig.point.replace(omega0=omega0)
    if opts.bound == "none":
        return {"bound_H": math.inf, "verdict": "not computed", "method": "none"}
    if opts.bound == "stick":
        r = sharp.bound_stick(opts.N, point, params=rig.params)
        return {"bound_H": r.bound_H, "verdict": r.verdict, "method": r.method}
    b = sharp.best_bound(opts.N, point, params=rig.params)
    return {"bound_H": b.bound_H, "verdict": b.verdict, "method": b.method}


def _horizon(opts: AnalyzeOptions, freq_hz: float) -> float:
    if opts.t_end is not None:
        return opts.t_end
    if not (math.isfinite(freq_hz) and freq_hz > 0):
        return 100.0
    return float(min(4000.0, max(100.0, 40.0 / freq_hz)))


def _simulate(rig: Rig, omega0: float, opts: AnalyzeOptions, freq_hz: float):
    from .models import Filippov, TorsionalModel, simulate
    from .practical import attractor

    t_end = _horizon(opts, freq_hz)
    run = simulate(rig.point.replace(omega0=omega0), ic=opts.ic,
                   model=TorsionalModel(rig.params), scheme=Filippov(opts.cells), t_end=t_end)
    st = run.limit_cycle_stats()
    att = attractor(run) if not run.diverged else {"max_H": math.inf, "max_z1": math.inf}
    sel = run.t >= st.window_start
    step = max(1, int(np.count_nonzero(sel)) // 1500)
    trace = (tuple(float(x) for x in run.t[sel][::step]),
             tuple(float(x) for x in run.z1[sel][::step]))
    return {"frequency_hz": st.frequency, "period_s": st.period,
            "amplitude": st.z1_peak_to_peak, "z1_min": st.z1_min, "z1_max": st.z1_max,
            "stuck_fraction": st.stuck_fraction, "sustained": st.sustained,
            "max_H": att["max_H"], "max_dev": att["max_z1"], "diverged": bool(run.diverged),
            "t_end": t_end, "ic": opts.ic, "cells": opts.cells}, trace


def _set_point(rig: Rig, omega0: float, opts: AnalyzeOptions) -> SetPointResult:
    from .hopf import friction_slope
    from .models import equilibrium

    p, (kp, ki) = rig.params, rig.point.gains
    eq = equilibrium(rig.point.replace(omega0=omega0), params=p)
    slope = friction_slope(omega0, friction=p.friction)
    v = _verdict(p, kp, ki, slope)
    lin = _verdict(p, kp, ki) if v.stable else v
    freq = abs(lin.rightmost.imag) / (2 * math.pi)
    bound = _bound(rig, omega0, opts)
    att, (tt, zz) = _simulate(rig, omega0, opts, freq)
    holds = (None if not math.isfinite(bound["bound_H"]) else
             bool(att["max_H"] <= bound["bound_H"]))
    return SetPointResult(
        omega0=omega0,
        equilibrium={"T0": eq.T0, "phi_x1": eq.phi_x1, "slope": eq.slope, "z2": eq.z2},
        linearised={"stable": v.stable, "decay_rate": v.decay_rate,
                    "rightmost": _rightmost(p, v, opts.count), "friction_slope": slope},
        bound=bound, attractor=att, bound_holds=holds, trace_t=tt, trace_z1=zz)


def _job(job: tuple) -> RigSummary | SetPointResult:
    """One job of :func:`analyze` (module level: picklable for a pool or dask)."""
    kind, rig, omega0, opts = job
    if kind == "summary":
        return _summary(rig, opts)
    return _set_point(rig, omega0, opts)


def parse_grid(spec: str) -> tuple[float, ...]:
    """Set points from ``"A:B:n"`` (``n`` speeds from ``A`` to ``B``) or ``"A,B,..."``.

    Parameters
    ----------
    spec : str
        ``"2:12:3"`` gives ``(2, 7, 12)``; ``"5"`` gives ``(5,)``; ``"2,5"`` gives ``(2, 5)``.

    Returns
    -------
    tuple of float
        Speeds in [0.01, 100] rad/s.
    """
    if not isinstance(spec, str):
        raise ParameterTypeError(f"omega0 must be text like 2:12:3, got "
                                          f"{type(spec).__name__}")
    try:
        if ":" in spec:
            a, b, n = spec.split(":")
            count = int(n)
            values = [float(a), float(b)]
        else:
            values, count = [float(x) for x in spec.split(",")], None
    except ValueError:
        raise ParameterError(f"omega0 must be A:B:n (n speeds from A to B rad/s) or "
                                      f"a comma list, got {spec!r}") from None
    for x in values:
        validate.in_range("omega0", x, 0.01, 100.0)
    if count is None:
        return tuple(values)
    count = validate.integer("omega0 count n", count, 1, 200)
    if count == 1:
        return (values[0],)
    if not values[0] < values[1]:
        raise ParameterError(f"omega0 A:B:n needs A < B, got {spec!r}")
    return tuple(float(x) for x in np.linspace(values[0], values[1], count))


#: Solves estimated for one summary (the decay-rate bisection and the mu = 0 check) and one
#: set point's bound (``"stick"``: the optimal tau0 search; ``"best"``: stick and nested).
_SUMMARY_SOLVES, _BOUND_SOLVES = 31, {"best": 60, "stick": 28, "none": 0}


def check_work(rig: Rig, n_points: int, opts: AnalyzeOptions, limits=None) -> None:
    """Refuse, before any work, an analysis whose estimate exceeds the limits.

    The estimate is the sum of its parts: the summary's Theorem 1 solves and critical speed,
    and per set point the bound's Theorem 2 solves and the simulator's own estimate of its
    run (at the longest default horizon, 4000 s, unless ``t_end`` is given).

    Parameters
    ----------
    rig : Rig
        The drill string.
    n_points : int
        Set points.
    opts : AnalyzeOptions
        The settings.
    limits : drilltutor.limits.Limits or None
        The limits (default the package's).
    """
    from .hopf import HOPF_SECONDS
    from .limits import check
    from .lmi import lmi_estimate
    from .models import Filippov, SaveAt, TorsionalModel
    from .models._simulate import estimate

    m1, t1 = lmi_estimate(2 * opts.N + 6)
    m2, t2 = lmi_estimate(2 * opts.N + 8)
    t_end = 4000.0 if opts.t_end is None else opts.t_end
    m_sim, t_sim = estimate(TorsionalModel(rig.params), Filippov(opts.cells), t_end,
                            SaveAt(), 1)
    seconds = (_SUMMARY_SOLVES * t1 + HOPF_SECONDS
               + n_points * (_BOUND_SOLVES[opts.bound] * t2 + t_sim))
    check(f"analyze {rig.name} ({n_points} set points, N = {opts.N}, bound = {opts.bound})",
          memory_bytes=max(m1, m2, m_sim), seconds=seconds, limits=limits,
          hint="use fewer set points, a lower N, --bound stick or none, or a shorter t_end")


def analyze(rig: Rig | str, omega0s=None, *, executor: Executor | None = None,
            options: AnalyzeOptions | None = None, progress: bool = False) -> Analysis:
    """Analyse a drill string at each set point with the library's engines.

    Parameters
    ----------
    rig : Rig or str
        A :class:`~drilltutor.rig.Rig`, a rig file's path or a shipped rig's name.
    omega0s : sequence of float or None
        Set points [rad/s], each in [0.01, 100]; ``None``: the rig's default grid.
    executor : concurrent.futures.Executor or None
        Run the jobs (one per set point plus one) on a process pool or a dask client's
        ``get_executor()``; the results equal a serial run's.
    options : AnalyzeOptions or None
        Settings (default :class:`AnalyzeOptions` ``()``).
    progress : bool
        Show a tqdm bar (on stderr).

    Returns
    -------
    Analysis
        ``as_json()`` gives the documented keys.
    """
    t0 = time.perf_counter()
    rig = load_rig(rig)
    opts = AnalyzeOptions() if options is None else options
    if not isinstance(opts, AnalyzeOptions):
        raise ParameterTypeError("options must be an AnalyzeOptions")
    speeds = rig.set_points() if omega0s is None else tuple(omega0s)
    if not 1 <= len(speeds) <= 200:
        raise ParameterError(f"give 1 to 200 set points, got {len(speeds)}")
    speeds = tuple(validate.in_range("omega0", w, 0.01, 100.0) for w in speeds)
    check_work(rig, len(speeds), opts)
    jobs = [("summary", rig, None, opts)] + [("point", rig, w, opts) for w in speeds]
    out = map_jobs(_job, jobs, executor=executor, progress=progress,
                   desc=f"analyze {rig.name}")
    return Analysis(rig=rig, options=opts, summary=out[0], set_points=tuple(out[1:]),
                    seconds=time.perf_counter() - t0)
