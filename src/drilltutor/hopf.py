"""Where the equilibrium of the nonlinear loop loses stability: the critical speed.

Linearised about its equilibrium (Lemma 1) at the reference speed ``Omega0 > 0``, the
nonlinear loop of the paper's Eq. (25) is Eq. (10) with the bottom damping ``c_b`` replaced
by ``c_b + T_nl'(Omega0)``, where, from the friction law of Eq. (2),

    T_nl'(Omega0) = -T_sb (mu_sb - mu_cb) gamma_b exp(-gamma_b Omega0)   (< 0: Stribeck).

The negative slope feeds energy in at low speed; it fades exponentially as ``Omega0`` grows,
so the equilibrium is unstable below a critical speed ``Omega0*`` and stable above it.  At
``Omega0*`` the rightmost pair of roots of the exact characteristic function
(:func:`drilltutor.spectrum.characteristic_function`, ``friction_slope = T_nl'``) crosses the
imaginary axis at ``s = +- i omega*`` (a Hopf crossing).  :func:`critical_omega0` finds it
from :func:`drilltutor.spectrum.spectral_verdict` -- a verdict proved over the whole right
half plane -- by a scan from high speed down, then bisection on the verdict.

Above ``Omega0*`` the equilibrium attracts small perturbations, but a large one (or a start
from rest) can still end on the stick-slip cycle: :func:`basin` maps, by batched
simulation, which initial perturbation amplitudes return to the equilibrium.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from concurrent.futures import Executor
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from . import validate as _v
from .errors import ParameterError
from .friction import FrictionLaw
from .limits import Limits, check_sweep
from .operating import Gains, OperatingPoint, as_gains
from .parallel import map_jobs
from .parameters import FrictionParameters, NormalizedParameters, as_normalized
from .spectrum import spectral_verdict

__all__ = [
    "friction_slope",
    "CriticalSpeed",
    "critical_omega0",
    "CriticalMap",
    "critical_map",
    "Basin",
    "basin",
]


def friction_slope(omega0: float, *, friction: FrictionParameters | None = None) -> float:
    """Slope ``T_nl'(Omega0)`` of the nonlinear friction of the paper's Eq. (2), ``Omega0 > 0``.

    Parameters
    ----------
    omega0
        Reference speed [rad/s], ``> 0`` (``T_nl`` is not differentiable at 0).
    friction
        Friction parameters (``None``: the paper's Table I).

    Returns
    -------
    float
        ``-T_sb (mu_sb - mu_cb) gamma_b exp(-gamma_b Omega0)`` [N m s / rad].
    """
    om = _v.positive("omega0", omega0)
    return float(FrictionLaw(FrictionParameters() if friction is None else friction).dT_nl(om))


@dataclass(frozen=True)
class CriticalSpeed:
    """Result of :func:`critical_omega0`.

    ``omega0_critical`` [rad/s] lies in ``bracket = (unstable, stable)`` (width ``<= xtol``
    relative); ``frequency_hz`` is ``|Im s| / (2 pi)`` of the rightmost root just below it
    (``crossing``); ``status`` is ``"crossing"``, ``"stable at every speed"`` (then
    ``omega0_critical = 0``) or ``"unstable at every speed"`` (``nan``).  ``scan`` holds the
    speeds tried on the way down with their verdicts.

    Attributes
    ----------
    kp, ki : float
        The PI gains.
    omega0_critical, frequency_hz, bracket, crossing, status, scan
        As above.
    slope_critical : float
        Friction slope ``T_nl'(Omega0)`` at ``omega0_critical`` [N m s / rad].
    """

    kp: float
    ki: float
    omega0_critical: float
    frequency_hz: float
    bracket: tuple[float, float]
    crossing: complex
    slope_critical: float
    status: str
    scan: tuple[tuple[float, bool], ...]

    @property
    def angular_frequency(self) -> float:
        """``omega* = 2 pi frequency_hz`` [rad/s]."""
        return 2 * math.pi * self.frequency_hz

    def as_dict(self) -> dict:
        """Plain dictionary (JSON serialisable)."""
        return {"kp": self.kp, "ki": self.ki, "omega0_critical": self.omega0_critical,
                "frequency_hz": self.frequency_hz, "angular_frequency": self.angular_frequency,
                "bracket": list(self.bracket), "slope_critical": self.slope_critical,
                "crossing": [self.crossing.real, self.crossing.imag], "status": self.status,
                "scan": [list(s) for s in self.scan]}


def _stable_at(p: NormalizedParameters, kp: float, ki: float, omega0: float) -> bool:
    slope = friction_slope(omega0, friction=p.friction)
    return spectral_verdict(Gains(kp, ki), params=p, friction_slope=slope, locate=False).stable


def critical_omega0(
    gains: Gains | OperatingPoint | None = None,
    *,
    params: NormalizedParameters | None = None,
    omega_max: float = 60.0,
    xtol: float = 1e-6,
) -> CriticalSpeed:
    """Critical reference speed ``Omega0*``: the equilibrium is stable above it.

    Parameters
    ----------
    gains
        PI gains of the paper's Eq. (9) (``kp >= 0``, ``ki != 0``): :class:`~drilltutor.Gains`
        or an :class:`~drilltutor.OperatingPoint` (its gains); ``None``: the paper's.
    params
        Normalised parameters (``None``: the paper's Table III).
    omega_max
        Highest speed of the scan [rad/s] (doubled, at most 8 times, while still unstable).
    xtol
        Relative width of the final bracket.

    Returns
    -------
    CriticalSpeed
    """
    p = as_normalized(params)
    gains = as_gains(gains)
    kp, ki = gains
    hi = _v.positive("omega_max", omega_max)
    xtol = _v.in_range("xtol", xtol, 1e-12, 0.1)
    nan = math.nan
    limit = spectral_verdict(gains, params=p, locate=False)  # Omega0 -> infinity: slope -> 0
    if not limit.stable:
        return CriticalSpeed(kp, ki, nan, nan, (nan, nan), complex(nan, nan), 0.0,
                             "unstable at every speed", ())
    scan: list[tuple[float, bool]] = []
    for _ in range(8):
        scan.append((hi, _stable_at(p, kp, ki, hi)))
        if scan[-1][1]:
            break
        hi *= 2
    else:
        return CriticalSpeed(kp, ki, nan, nan, (nan, nan), complex(nan, nan), 0.0,
                             "unstable at every speed", tuple(scan))
    lo = None
    for om in np.geomspace(hi, 0.05, 25)[1:]:
        ok = _stable_at(p, kp, ki, float(om))
        scan.append((float(om), ok))
        if not ok:
            lo = float(om)
            break
        hi = float(om)
    if lo is None:
        return CriticalSpeed(kp, ki, 0.0, nan, (0.0, hi), complex(nan, nan), 0.0,
                             "stable at every speed", tuple(scan))
    for _ in range(200):  # bisection on the proved verdict
        if hi - lo <= xtol * hi:
            break
        mid = 0.5 * (lo + hi)
        lo, hi = (lo, mid) if _stable_at(p, kp, ki, mid) else (mid, hi)
    below = spectral_verdict(gains, params=p,
                             friction_slope=friction_slope(lo, friction=p.friction))
    cross = complex(below.rightmost.real, abs(below.rightmost.imag))
    return CriticalSpeed(kp, ki, 0.5 * (lo + hi), cross.imag / (2 * math.pi), (lo, hi), cross,
                         friction_slope(0.5 * (lo + hi), friction=p.friction), "crossing",
                         tuple(scan))


@dataclass(frozen=True)
class CriticalMap:
    """``omega0_critical[i, j]`` and ``frequency_hz[i, j]`` at ``kps[i]``, ``kis[j]``.

    Attributes
    ----------
    kps, kis : numpy.ndarray
        The grid of gains.
    omega0_critical, frequency_hz : numpy.ndarray
        Critical speed [rad/s] and oscillation frequency [Hz] per cell.
    status : numpy.ndarray of str
        :attr:`CriticalSpeed.status` per cell.
    """

    kps: NDArray[np.float64]
    kis: NDArray[np.float64]
    omega0_critical: NDArray[np.float64]
    frequency_hz: NDArray[np.float64]
    status: NDArray[np.str_]


#: Estimated CPU time of one :func:`critical_omega0` [s] (0.36-1.05 s measured on the
#: paper's string at four gain pairs): the per-cell estimate of :func:`critical_map`.
HOPF_SECONDS = 1.0


def _critical_job(job: tuple) -> tuple[float, float, str]:
    """One cell of :func:`critical_map` (module level: picklable for a process pool)."""
    params, kp, ki = job
    r = critical_omega0(Gains(kp, ki), params=params)
    return r.omega0_critical, r.frequency_hz, r.status


def critical_map(
    kps: Sequence[float],
    kis: Sequence[float],
    *,
    params: NormalizedParameters | None = None,
    executor: Executor | None = None,
    progress: bool = True,
    limits: Limits | None = None,
) -> CriticalMap:
    """:func:`critical_omega0` over the ``kp x ki`` grid, via :func:`drilltutor.parallel.map_jobs`.

    Parameters
    ----------
    kps, kis
        1-D arrays of gains (``kp >= 0``, ``ki != 0``).
    params
        Normalised parameters.
    executor
        ``None`` (serial) or any ``concurrent.futures.Executor``.
    progress
        Show a progress bar.
    limits
        The work limits the whole map is checked against before its first cell
        (:data:`HOPF_SECONDS` per cell; default :data:`drilltutor.limits.DEFAULT_LIMITS`).

    Returns
    -------
    CriticalMap
    """
    p = as_normalized(params)
    kp_arr = _v.real_array("kps", kps).ravel()
    ki_arr = _v.real_array("kis", kis).ravel()
    if kp_arr.size == 0 or ki_arr.size == 0 or kp_arr.size * ki_arr.size > 10_000:
        raise ParameterError("kps x kis must have between 1 and 10000 cells")
    check_sweep(f"critical_map ({kp_arr.size} x {ki_arr.size} cells)",
                kp_arr.size * ki_arr.size, seconds_each=HOPF_SECONDS, limits=limits,
                hint="use fewer gains (or pass larger drilltutor.limits.Limits)")
    jobs = [(p, float(a), float(b)) for a in kp_arr for b in ki_arr]
    out = map_jobs(_critical_job, jobs, executor=executor, progress=progress, desc="Omega0*")
    shape = (kp_arr.size, ki_arr.size)
    return CriticalMap(kp_arr, ki_arr, np.array([o[0] for o in out]).reshape(shape),
                       np.array([o[1] for o in out]).reshape(shape),
                       np.array([o[2] for o in out]).reshape(shape))


@dataclass(frozen=True)
class Basin:
    """Result of :func:`basin`: fate of the perturbed equilibrium over ``(Omega0, amplitude)``.

    ``converged[i, j]``: the run from the equilibrium perturbed by ``amplitudes[j]`` at
    ``omega0s[i]`` returns to it: no stick phase in the last quarter of the run, and max
    ``|z1 - Omega0|`` there below ``tol`` or below half its value over the third quarter
    (still decaying); ``final_deviation[i, j]`` is that maximum.  ``boundary[i]`` is the
    smallest amplitude that does not converge (``nan`` if all converge), ``from_rest[i]``
    whether the run from rest converges.  ``initial_norm[i, j]`` is ``||X(0) - X_inf||_H``
    of each perturbation (to draw the basin next to a certified bound on that norm);
    ``omega0_critical`` is :func:`critical_omega0`'s.

    Attributes
    ----------
    kp, ki : float
        The PI gains.
    omega0s, amplitudes : numpy.ndarray
        Reference speeds [rad/s] and perturbation amplitudes of the grid.
    converged, final_deviation, initial_norm, boundary, from_rest, omega0_critical
        As above.
    t_end : float
        Horizon of each run [s].
    cells : int
        Finite-volume cells of the simulator.
    """

    kp: float
    ki: float
    omega0s: NDArray[np.float64]
    amplitudes: NDArray[np.float64]
    converged: NDArray[np.bool_]
    final_deviation: NDArray[np.float64]
    initial_norm: NDArray[np.float64]
    boundary: NDArray[np.float64]
    from_rest: NDArray[np.bool_]
    omega0_critical: float
    t_end: float
    cells: int


def _simulate_runs(p, omega0, kp, ki, ic, amplitude, t_end, cells):
    """The one call into the simulator: one vectorised run of the whole batch.

    Returns, per run, ``(max |z1 - Omega0|`` and the stuck fraction over the last quarter,
    max ``|z1 - Omega0|`` over the first quarter, ``||X(0) - X_inf||_H``, max
    ``|z1 - Omega0|`` over the third quarter)``.
    """
    from .models import Filippov, Perturbed, SaveAt, TorsionalModel, simulate

    oms = np.atleast_1d(np.asarray(omega0, dtype=float))
    amps = np.broadcast_to(np.asarray(amplitude, dtype=float), oms.shape)
    points = [OperatingPoint(float(w), kp, ki) for w in oms]
    ics = [Perturbed(float(a)) if ic == "perturbed" else ic for a in amps]
    runs = simulate(points, ic=ics, model=TorsionalModel(p), scheme=Filippov(cells),
                    t_end=t_end, save=SaveAt(every=5))
    out = []
    for r in runs:
        n = max(1, r.t.size // 4)
        dev = np.abs(r.z1 - r.omega0)
        e0 = math.sqrt(float(r.energy[0])) if r.energy is not None else math.nan
        out.append((float(np.max(dev[-n:])), float(np.mean(r.stuck[-n:])),
                    float(np.max(dev[:n])), e0, float(np.max(dev[-2 * n:-n]))))
    return out


def basin(
    gains: Gains | OperatingPoint | None,
    omega0s: Sequence[float],
    amplitudes: Sequence[float],
    *,
    params: NormalizedParameters | None = None,
    t_end: float = 80.0,
    cells: int = 40,
    tol: float = 0.05,
) -> Basin:
    """Basin of the equilibrium in ``(Omega0, perturbation amplitude)`` by batched simulation.

    Parameters
    ----------
    gains
        PI gains: :class:`~drilltutor.Gains` or an :class:`~drilltutor.OperatingPoint` (its
        gains; its ``omega0`` is ignored, the speeds are ``omega0s``); ``None``: the paper's.
    omega0s, amplitudes
        Reference speeds [rad/s] (``> 0``) and amplitudes ``A`` of the perturbed initial
        condition of the paper's Fig. 7 (``phi^0 = (1 + A sin x) int phi_x^inf``).
    params
        Normalised parameters.
    t_end, cells
        Length of each run [s] and grid of the simulator.
    tol
        Returned when max ``|z1 - Omega0|`` over the last quarter is below ``tol`` (or
        still halving, see :class:`Basin`).

    Returns
    -------
    Basin
    """
    p = as_normalized(params)
    kp, ki = as_gains(gains)
    om = _v.real_array("omega0s", omega0s).ravel()
    amp = _v.real_array("amplitudes", amplitudes).ravel()
    if om.size == 0 or amp.size == 0 or om.size * amp.size > 2000 or np.any(om <= 0):
        raise ParameterError("omega0s (> 0) x amplitudes must have between 1 and 2000 cells")
    t_end = _v.in_range("t_end", t_end, 1.0, 1000.0)
    cells = _v.integer("cells", cells, 16, 400)
    tol = _v.positive("tol", tol)
    O, A = np.meshgrid(om, amp, indexing="ij")
    runs = _simulate_runs(p, O.ravel(), kp, ki, "perturbed", A.ravel(), t_end, cells)
    dev = np.array([r[0] for r in runs]).reshape(O.shape)
    stuck = np.array([r[1] for r in runs]).reshape(O.shape)
    norm0 = np.array([r[3] for r in runs]).reshape(O.shape)
    prev = np.array([r[4] for r in runs]).reshape(O.shape)
    conv = ((dev < tol) | (dev < 0.5 * prev)) & (stuck == 0)
    boundary = np.array([amp[~row].min() if (~row).any() else np.nan for row in conv])
    rest = _simulate_runs(p, om, kp, ki, "rest", 0.0, t_end, cells)
    from_rest = np.array([(r[0] < tol or r[0] < 0.5 * r[4]) and r[1] == 0 for r in rest])
    crit = critical_omega0(Gains(kp, ki), params=p).omega0_critical
    return Basin(kp, ki, om, amp, conv, dev, norm0, boundary, from_rest, crit, t_end, cells)
