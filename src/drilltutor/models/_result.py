"""Results of a run: the recorded series, limit-cycle statistics and the energies."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .. import validate
from ..operating import Gains, OperatingPoint, as_gains
from ..parameters import NormalizedParameters, as_normalized
from ._equilibrium import Equilibrium

__all__ = [
    "DIVERGENCE_BOUND",
    "LimitCycleStats",
    "SimulationResult",
    "limit_cycle_stats",
    "stick_intervals_from_events",
    "energy_norm",
    "physical_energy",
]

#: A run is marked diverged at the first step where ``|z1 - z1_inf|`` or ``|z2 - z2_inf|``
#: exceeds this bound times the state's scale ``max(1, |z_inf|, |z(0) - z_inf|)`` (or is
#: not finite); the bit speed of the paper's examples stays below 100.
DIVERGENCE_BOUND = 1e6


@dataclass(frozen=True)
class LimitCycleStats:
    """Statistics of ``z1`` and of the energy over the final window of a run.

    ``period``/``frequency`` are ``None`` when no oscillation is detected (fewer than two
    upward crossings of the mid level, with hysteresis); a decaying oscillation still has
    a period, ``sustained`` tells a limit cycle (amplitude not decaying over the window)
    from a convergent run; ``energy_*`` are ``None`` when no equilibrium exists (``ki = 0``).

    Attributes
    ----------
    window_start, window_end : float
        The final window [s].
    period, frequency : float or None
        Period [s] and frequency [Hz] of the oscillation of ``z1``.
    n_cycles : int
        Number of full cycles counted in the window.
    z1_min, z1_max, z1_peak_to_peak : float
        Extremes and range of ``z1`` [rad/s].
    max_dev : float
        ``max |z1 - Omega0|`` [rad/s].
    energy_max, energy_min : float or None
        Extremes of ``||X - X_inf||_H^2``.
    stuck_fraction : float
        Fraction of the window's time with the bit stuck.
    sustained : bool
        Peak-to-peak of the window's second half ``>= 0.9`` times the first half's.
    """

    window_start: float
    window_end: float
    period: float | None
    frequency: float | None
    n_cycles: int
    z1_min: float
    z1_max: float
    z1_peak_to_peak: float
    max_dev: float  # max |z1 - Omega0|
    energy_max: float | None
    energy_min: float | None
    stuck_fraction: float
    sustained: bool  # peak-to-peak of the window's second half >= 0.9 x first half's

    def as_dict(self) -> dict[str, float | int | None]:
        """Plain dictionary (JSON serialisable).

        Returns
        -------
        dict
            Field name -> value.
        """
        return dict(self.__dict__)


@dataclass(frozen=True, eq=False)
class SimulationResult:
    """One run of the closed loop.

    Attributes
    ----------
    t, z1, z2, phi_t0
        Recorded times and the series ``z1 = phi_t(1, t)``, ``z2`` and ``phi_t(0, t)``.
    energy
        ``||X(t) - X_inf||_H^2`` (``None`` if ``ki = 0``).
    friction
        The nonlinear friction actually applied (``T_nl(z1)`` while slipping, the
        set-valued selection while stuck, ``T0`` for the linearised loop).
    stuck
        Whether the bit is stuck at each recorded time (first-order scheme: ``|z1|`` below
        one explicit-Euler friction kick, ``dt alpha2 T_sb mu_sb``).
    stick_intervals
        ``(k, 2)`` array of ``[start, end]`` of stick phases (located within a step).
    x, profile_times, chi_profiles
        Saved Riemann profiles, ``chi_profiles.shape == (n_p, cells + 1, 2)``.
    omega0, kp, ki
        The operating point (``omega0`` in rad/s).
    cells, dt, scheme, linear
        Finite-volume cells, time step [s], scheme name and whether the friction was
        linearised.
    params, eq
        The normalised parameters and the equilibrium (``None`` if ``ki = 0``).
    diverged, diverged_at
        Whether the run left the bound :data:`DIVERGENCE_BOUND` (relative to the state's
        scale) on ``|z1 - z1_inf|``, ``|z2 - z2_inf|``, and
        the time of the step at which it did (``None`` otherwise);
        the series are NaN after that time.
    """

    t: NDArray[np.float64]
    z1: NDArray[np.float64]
    z2: NDArray[np.float64]
    phi_t0: NDArray[np.float64]
    energy: NDArray[np.float64] | None
    friction: NDArray[np.float64]
    stuck: NDArray[np.bool_]
    stick_intervals: NDArray[np.float64]
    x: NDArray[np.float64]
    profile_times: NDArray[np.float64]
    chi_profiles: NDArray[np.float64]
    omega0: float
    kp: float
    ki: float
    cells: int
    dt: float
    scheme: str
    linear: bool
    params: NormalizedParameters = field(repr=False)
    eq: Equilibrium | None = field(repr=False, default=None)
    diverged: bool = False
    diverged_at: float | None = None

    @property
    def point(self) -> OperatingPoint:
        """The operating point of the run."""
        return OperatingPoint(self.omega0, self.kp, self.ki)

    def profiles(self) -> tuple[NDArray, NDArray, NDArray]:
        """``(x, times, chi)`` with ``chi.shape == (n_t, n_x, 2)``.

        Returns
        -------
        tuple
            For animations and :func:`drilltutor.legendre.verify.lemma_residual_along`.
        """
        return self.x, self.profile_times, self.chi_profiles

    def phi_profiles(self) -> tuple[NDArray, NDArray, NDArray, NDArray]:
        """``(x, times, phi_t, phi_x)`` from the saved Riemann profiles.

        Returns
        -------
        tuple
            Nodes, times and the two fields, each ``(n_t, n_x)``.
        """
        c = self.params.c
        ch = self.chi_profiles
        return (
            self.x,
            self.profile_times,
            0.5 * (ch[..., 0] + ch[..., 1]),
            (ch[..., 0] - ch[..., 1]) / (2.0 * c),
        )

    def limit_cycle_stats(self, window: float = 1.0 / 3.0) -> LimitCycleStats:
        """Limit-cycle statistics over the last ``window`` of the run.

        Parameters
        ----------
        window
            Fraction of the run, in ``(0, 1]``.

        Returns
        -------
        LimitCycleStats
            See :func:`limit_cycle_stats`.
        """
        return limit_cycle_stats(self, window)


def _upward_crossings(t: NDArray, y: NDArray, level: float, band: float) -> NDArray:
    crossings = []
    armed = False
    below = y < level - band
    for i in range(1, y.size):
        if below[i - 1] or below[i]:
            armed = True
        if armed and y[i - 1] < level <= y[i]:
            frac = (level - y[i - 1]) / (y[i] - y[i - 1])
            crossings.append(t[i - 1] + frac * (t[i] - t[i - 1]))
            armed = False
    return np.asarray(crossings)


def _finite_part(result) -> NDArray[np.bool_]:
    """Records before a divergence (all of them for a run that stayed bounded)."""
    if getattr(result, "diverged", False):
        return np.isfinite(result.z1)
    return np.ones(result.t.shape, dtype=bool)


def limit_cycle_stats(result: SimulationResult, window: float = 1.0 / 3.0) -> LimitCycleStats:
    """Period, extremes of ``z1`` and of the energy, stuck fraction over the last ``window``.

    The period is the mean spacing of upward crossings of the mid level
    ``(max z1 + min z1) / 2`` (a crossing counts only after ``z1`` went below the level by
    a quarter of the peak-to-peak range, so small ripples are ignored).  For a diverged run
    the window is taken from the records before the divergence.

    Parameters
    ----------
    result
        A run (anything with ``t``, ``z1``, ``stuck``, ``stick_intervals``, ``energy``,
        ``omega0``).
    window
        Fraction of the run, in ``(0, 1]``.

    Returns
    -------
    LimitCycleStats
        The statistics.
    """
    window = validate.in_range("window", window, 0.0, 1.0, lo_open=True)
    keep = _finite_part(result)
    t = result.t[keep]
    t0 = t[-1] - window * (t[-1] - t[0])
    sel = t >= t0
    ts, z = t[sel], result.z1[keep][sel]
    zmin, zmax = float(z.min()), float(z.max())
    ptp = zmax - zmin
    period = None
    n_cycles = 0
    half = ts >= 0.5 * (ts[0] + ts[-1])
    ptp1, ptp2 = np.ptp(z[~half]) if np.any(~half) else 0.0, np.ptp(z[half])
    small = 1e-6 * max(1.0, abs(result.omega0))
    sustained = bool(ptp > small and ptp2 >= 0.9 * ptp1)
    if ptp > small:
        cr = _upward_crossings(ts, z, 0.5 * (zmax + zmin), 0.25 * ptp)
        if cr.size >= 2:
            n_cycles = int(cr.size - 1)
            period = float((cr[-1] - cr[0]) / n_cycles)
    if result.stick_intervals.size:
        a = np.clip(result.stick_intervals[:, 0], t0, t[-1])
        b = np.clip(result.stick_intervals[:, 1], t0, t[-1])
        stuck_fraction = float(np.sum(b - a) / (t[-1] - t0)) if t[-1] > t0 else 0.0
    else:
        stuck_fraction = float(np.mean(result.stuck[keep][sel]))
    e = None if result.energy is None else result.energy[keep][sel]
    return LimitCycleStats(
        window_start=float(t0),
        window_end=float(t[-1]),
        period=period,
        frequency=None if period is None else 1.0 / period,
        n_cycles=n_cycles,
        z1_min=zmin,
        z1_max=zmax,
        z1_peak_to_peak=ptp,
        max_dev=float(np.max(np.abs(z - result.omega0))),
        energy_max=None if e is None else float(e.max()),
        energy_min=None if e is None else float(e.min()),
        stuck_fraction=stuck_fraction,
        sustained=sustained,
    )


def stick_intervals_from_events(
    events: list[tuple[float, str]], t_end: float
) -> NDArray[np.float64]:
    """Stick phases from a time-ordered list of ``(time, "stick" | "slip" | "reverse")``.

    Parameters
    ----------
    events
        The switching events of a run.
    t_end
        End of the run (closes an interval still open).

    Returns
    -------
    numpy.ndarray
        ``(n, 2)`` array of ``[stick, slip]`` instants.
    """
    out = []
    start = None
    for te, kind in events:
        if kind == "stick" and start is None:
            start = te
        elif kind == "slip" and start is not None:
            out.append((start, te))
            start = None
    if start is not None:
        out.append((start, t_end))
    return np.asarray(out, dtype=float).reshape(-1, 2)


def _deviation(eq: Equilibrium, x: ArrayLike, chi: ArrayLike, z: ArrayLike):
    x = np.asarray(x, dtype=float)
    d = np.asarray(chi, dtype=float) - eq.chi(x)
    return x, d, np.asarray(z, dtype=float)


def energy_norm(
    eq: Equilibrium,
    x: ArrayLike,
    chi: ArrayLike,
    z: ArrayLike,
    *,
    params: NormalizedParameters | None = None,
) -> float:
    """``||X - X_inf||_H^2``, the norm of the paper's Theorem 1, for one state.

    Parameters
    ----------
    eq
        The equilibrium.
    x, chi, z
        Nodes, Riemann profiles ``(n_x, 2)`` and ``(z1, z2)``.
    params
        Normalised parameters (unused: the norm is written in Riemann coordinates).

    Returns
    -------
    float
        ``z1~^2 + z2~^2 + (1/2) int (chi1~^2 + chi2~^2) dx`` (trapezoid rule).
    """
    from scipy.integrate import trapezoid

    x, d, z = _deviation(eq, x, chi, z)
    field_part = 0.5 * trapezoid(d[:, 0] ** 2 + d[:, 1] ** 2, x)
    return float((z[0] - eq.z1) ** 2 + (z[1] - eq.z2) ** 2 + field_part)


def physical_energy(
    gains: Gains | OperatingPoint | None,
    eq: Equilibrium,
    x: ArrayLike,
    chi: ArrayLike,
    z: ArrayLike,
    *,
    params: NormalizedParameters | None = None,
) -> float:
    """Mechanical energy of the deviation, for the balance identity of the linear loop.

    ``E = (1/2) int (phi_t~^2 + c^2 phi_x~^2) + c^2 z1~^2 / (2 alpha1) + c^2 ki z2~^2 / 2``
    satisfies ``dE/dt = -gamma_t int phi_t~^2 - c^2 (g + kp) phi_t~(0)^2
    - (c^2 alpha2 c_b / alpha1) z1~^2`` along the paper's Eq. (10).

    Parameters
    ----------
    gains
        PI gains (``Gains`` or a point; ``None``: the paper's); only ``ki`` enters ``E``.
    eq
        The equilibrium.
    x, chi, z
        Nodes, Riemann profiles ``(n_x, 2)`` and ``(z1, z2)``.
    params
        Normalised parameters.

    Returns
    -------
    float
        ``E``.
    """
    from scipy.integrate import trapezoid

    p = as_normalized(params)
    ki = as_gains(gains).ki
    x, d, z = _deviation(eq, x, chi, z)
    field_part = 0.25 * trapezoid(d[:, 0] ** 2 + d[:, 1] ** 2, x)
    c2 = p.c**2
    return float(
        field_part + c2 * (z[0] - eq.z1) ** 2 / (2 * p.alpha1) + c2 * ki * (z[1] - eq.z2) ** 2 / 2
    )
