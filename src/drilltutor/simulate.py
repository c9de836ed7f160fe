"""Simulation of the distributed closed loop eq:problemNonLin / eq:problemLin.

Model (normalised, ``x in [0, 1]``, ``c = c_tilde_t``)::

    phi_tt = c^2 phi_xx - gamma_t phi_t,
    phi_x(0, t) = (g + kp) phi_t(0, t) - kp Omega0 + ki z2,     z2' = phi_t(0, t) - Omega0,
    phi_t(1, t) = z1,     z1' = -alpha1 phi_x(1, t) - alpha2 (c_b z1 + T_nl(z1)).

For eq:problemLin, ``T_nl(z1)`` is replaced by ``T0 = T_nl(Omega0)`` (eq:torqueLin).

Scheme ``"filippov"`` (default, second order)
    Riemann coordinates ``chi1 = phi_t + c phi_x`` (travels toward ``x = 0``, enters at
    ``x = 1``) and ``chi2 = phi_t - c phi_x`` (enters at ``x = 0``) obey eq:chi_t.  With
    ``dx = c dt`` the transport is exact on the grid; the damping ``-gamma_t / 2 (chi1 +
    chi2)`` is integrated along both characteristics with the implicit trapezoid rule (a
    closed-form 2x2 solve per node).  At ``x = 0`` the top condition, the characteristic
    and the trapezoid rule for ``z2`` form a linear 3x3 system solved exactly.  At ``x = 1``
    ``phi_t(1) = z1`` gives ``chi1(1) = 2 z1 - chi2(1)`` and
    ``z1' = (alpha1 / c)(chi2(1) - z1) - alpha2 (c_b z1 + T_nl(z1))``: an ODE driven by the
    incoming wave ``w(t) = chi2(1, t)`` (linear in time over a step), integrated with
    Heun's method.  The friction is set-valued at ``z1 = 0`` (Filippov): while stuck,
    ``z1 = 0`` and the rock supplies the torque ``D = (alpha1 / (c alpha2)) chi2(1)`` as
    long as ``|D| <= T_sb mu_sb``; stick and break-away instants are located inside the
    step (root of the Hermite interpolant, linear ``w``), not chattered.

Scheme ``"paper"`` (first order, the footnote of the simulation section)
    Explicit Euler + upwind on the Riemann coordinates (CFL ``c dt / dx <= 1``), explicit
    Euler on ``z1, z2``, and the single-valued ``sign(0) = 0`` friction (no stick phase).

Initial data that violate the boundary conditions (``"rest"``, ``"energy"``): interior
node values are used as given; the two *outgoing* boundary values at ``t = 0``
(``chi2(0, 0)`` and ``chi1(1, 0)``) are replaced by those the boundary conditions give.
The mismatch then travels into the pipe as a jump along a characteristic (the weak
solution).  ``"perturbed"`` and ``"equilibrium"`` satisfy both boundary conditions.

Energy: ``||X - X_inf||_H^2 = z1~^2 + z2~^2 + c^2 ||phi_x~||^2 + ||phi_t~||^2``
``= z1~^2 + z2~^2 + (1/2) int (chi1~^2 + chi2~^2) dx`` (trapezoid rule on the nodes).
"""

from __future__ import annotations

import math
import numbers
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from typing import Literal

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .friction import T_nl as _T_nl
from .parameters import NormalizedParameters, as_normalized, check_finite, check_gains

__all__ = [
    "SCHEMES",
    "IC_KINDS",
    "Equilibrium",
    "equilibrium",
    "InitialCondition",
    "ic_rest",
    "ic_equilibrium",
    "ic_perturbed",
    "ic_energy",
    "ic_from_angle",
    "initial_condition",
    "grid",
    "time_step",
    "LimitCycleStats",
    "SimulationResult",
    "simulate",
    "simulate_batch",
    "limit_cycle_stats",
    "stick_intervals_from_events",
    "energy_norm",
    "physical_energy",
    "SweepResult",
    "sweep_omega0",
    "AxialResult",
    "axial_steady_speed",
    "simulate_axial",
]

Scheme = Literal["filippov", "paper"]
SCHEMES: tuple[str, ...] = ("filippov", "paper")
IC_KINDS: tuple[str, ...] = ("rest", "equilibrium", "perturbed", "energy")


# --------------------------------------------------------------------------- parameters
def _check_cells(cells: int) -> int:
    if isinstance(cells, bool) or not isinstance(cells, numbers.Integral):
        raise TypeError(f"cells must be an integer >= 2, got {cells!r}")
    if cells < 2:
        raise ValueError(f"cells must be >= 2, got {cells}")
    return int(cells)


def _check_t_end(t_end: float) -> float:
    t_end = check_finite("t_end", t_end)
    if t_end <= 0:
        raise ValueError(f"t_end must be > 0, got {t_end}")
    return t_end


def grid(cells: int) -> NDArray[np.float64]:
    """Nodes ``x_j = j / cells``, ``j = 0..cells``."""
    cells = _check_cells(cells)
    return np.linspace(0.0, 1.0, cells + 1)


def time_step(params: NormalizedParameters | None, cells: int) -> float:
    """The step of the ``"filippov"`` scheme: ``dt = dx / c = 1 / (c cells)``."""
    return 1.0 / (as_normalized(params).c * _check_cells(cells))


# --------------------------------------------------------------------------- equilibrium
@dataclass(frozen=True)
class Equilibrium:
    """The equilibrium ``X_inf`` of lem:equilibirum.

    ``phi_x^inf(x) = slope (x - 1) + phi_x1`` with ``slope = gamma_t Omega0 / c^2`` and
    ``phi_x1 = -alpha2 (c_b Omega0 + T0) / alpha1`` (the printed
    ``-c_b Omega0 / (alpha1 I_B) - alpha2 T0 / alpha1`` since ``alpha2 = 1 / I_B``);
    ``phi_t^inf = z1^inf = Omega0``; ``z2^inf = (phi_x^inf(0) - g Omega0) / ki``.
    """

    omega0: float
    T0: float
    c: float
    slope: float
    phi_x1: float
    z1: float
    z2: float

    def phi_x(self, x: ArrayLike) -> NDArray[np.float64]:
        """``phi_x^inf(x)``."""
        return self.slope * (np.asarray(x, dtype=float) - 1.0) + self.phi_x1

    def phi(self, x: ArrayLike) -> NDArray[np.float64]:
        """``int_0^x phi_x^inf(s) ds``."""
        x = np.asarray(x, dtype=float)
        return self.slope * (0.5 * x**2 - x) + self.phi_x1 * x

    def chi(self, x: ArrayLike) -> NDArray[np.float64]:
        """Riemann coordinates of ``X_inf``, shape ``x.shape + (2,)``."""
        px = self.phi_x(x)
        return np.stack([self.omega0 + self.c * px, self.omega0 - self.c * px], axis=-1)


def equilibrium(
    params: NormalizedParameters | None = None, omega0: float = 5.0, ki: float = 10.0
) -> Equilibrium:
    """``X_inf`` of lem:equilibirum (needs ``ki != 0``; independent of ``kp``).

    ``T0 = T_nl(Omega0)`` (eq:torqueLin); the same point is an equilibrium of
    eq:problemNonLin for ``Omega0 != 0``.
    """
    p = as_normalized(params)
    omega0 = check_finite("omega0", omega0)
    _, ki = check_gains(0.0, ki, need_equilibrium=True)
    T0 = float(_T_nl(omega0, p.friction))
    c = p.c
    slope = p.gamma_t * omega0 / c**2
    phi_x1 = -p.alpha2 * (p.c_b * omega0 + T0) / p.alpha1
    phi_x0 = phi_x1 - slope
    return Equilibrium(
        omega0=omega0,
        T0=T0,
        c=c,
        slope=slope,
        phi_x1=phi_x1,
        z1=omega0,
        z2=(phi_x0 - p.g * omega0) / ki,
    )


# --------------------------------------------------------------------------- initial data
Profile = Callable[[NDArray[np.float64]], ArrayLike] | ArrayLike


@dataclass(frozen=True, eq=False)
class InitialCondition:
    """Initial data ``(phi_x(x, 0), phi_t(x, 0), Z(0))``.

    ``phi_x`` is the derivative of ``phi^0``; ``phi_t`` is ``phi^1``.  Each profile is a
    callable of the grid ``x`` or an array with one value per node (``cells + 1``).
    ``z = (z1(0), z2(0))``.
    """

    phi_x: Profile
    phi_t: Profile
    z: tuple[float, float]
    name: str = "custom"

    def on_grid(self, x: NDArray[np.float64]) -> tuple[NDArray, NDArray, NDArray]:
        """Evaluate on the nodes; validates shapes and finiteness."""
        out = []
        for label, prof in (("phi_x", self.phi_x), ("phi_t", self.phi_t)):
            v = prof(x) if callable(prof) else prof
            v = np.asarray(v, dtype=float)
            if v.ndim == 0:
                v = np.full(x.shape, float(v))
            if v.shape != x.shape:
                raise ValueError(
                    f"initial condition {label} must have one value per node, shape "
                    f"{x.shape}, got {v.shape}"
                )
            if not np.all(np.isfinite(v)):
                raise ValueError(f"initial condition {label} must be finite")
            out.append(v)
        z = np.asarray(self.z, dtype=float)
        if z.shape != (2,):
            raise ValueError(f"initial condition z must be (z1, z2), shape (2,), got {z.shape}")
        if not np.all(np.isfinite(z)):
            raise ValueError("initial condition z must be finite")
        return out[0], out[1], z


def ic_rest() -> InitialCondition:
    """All zero: ``phi^0 = 0``, ``phi^1 = 0``, ``Z(0) = 0`` (fig:highOmega0)."""
    return InitialCondition(phi_x=0.0, phi_t=0.0, z=(0.0, 0.0), name="rest")


def ic_equilibrium(
    params: NormalizedParameters | None = None, omega0: float = 5.0, ki: float = 10.0
) -> InitialCondition:
    """Start exactly at ``X_inf``."""
    eq = equilibrium(params, omega0, ki)
    return InitialCondition(phi_x=eq.phi_x, phi_t=eq.omega0, z=(eq.z1, eq.z2), name="equilibrium")


def ic_perturbed(
    params: NormalizedParameters | None = None,
    omega0: float = 5.0,
    ki: float = 10.0,
    amplitude: float = 0.1,
) -> InitialCondition:
    """fig:bassinSimu / fig:smallOmega0: ``phi^0 = (1 + A sin x) int_0^x phi_x^inf``.

    ``phi^1 = Omega0``, ``Z(0) = Z_inf``; ``phi_x(x, 0) = A cos(x) Phi(x) + (1 + A sin x)
    phi_x^inf(x)`` with ``Phi = int_0^x phi_x^inf``.  Meets both boundary conditions.
    """
    amplitude = check_finite("amplitude", amplitude)
    eq = equilibrium(params, omega0, ki)

    def phi_x(x):
        return amplitude * np.cos(x) * eq.phi(x) + (1.0 + amplitude * np.sin(x)) * eq.phi_x(x)

    return InitialCondition(phi_x=phi_x, phi_t=eq.omega0, z=(eq.z1, eq.z2), name="perturbed")


def ic_energy(
    params: NormalizedParameters | None = None, omega0: float = 5.0, ki: float = 10.0
) -> InitialCondition:
    """fig:energyLin: ``phi^0 = 4 (int_0^x phi_x^inf + 0.1 cos 2x)``, ``phi^1 = 2 Omega0``,
    ``Z(0) = 2 Z_inf`` (violates the top boundary condition)."""
    eq = equilibrium(params, omega0, ki)

    def phi_x(x):
        return 4.0 * (eq.phi_x(x) - 0.2 * np.sin(2.0 * np.asarray(x, dtype=float)))

    return InitialCondition(
        phi_x=phi_x, phi_t=2.0 * eq.omega0, z=(2.0 * eq.z1, 2.0 * eq.z2), name="energy"
    )


def ic_from_angle(
    x: ArrayLike, phi0: ArrayLike, phi1: ArrayLike, z: tuple[float, float]
) -> InitialCondition:
    """Initial data from sampled ``phi^0`` (differentiated with second-order differences)."""
    x = np.asarray(x, dtype=float)
    phi0 = np.asarray(phi0, dtype=float)
    if x.ndim != 1 or phi0.shape != x.shape or x.size < 3:
        raise ValueError("phi0 must be sampled on a 1-D grid x with >= 3 nodes")
    return InitialCondition(
        phi_x=np.gradient(phi0, x, edge_order=2), phi_t=phi1, z=tuple(z), name="custom"
    )


def initial_condition(
    kind: str,
    params: NormalizedParameters | None = None,
    omega0: float = 5.0,
    ki: float = 10.0,
    amplitude: float = 0.1,
) -> InitialCondition:
    """One of :data:`IC_KINDS` by name."""
    if kind == "rest":
        return ic_rest()
    if kind == "equilibrium":
        return ic_equilibrium(params, omega0, ki)
    if kind == "perturbed":
        return ic_perturbed(params, omega0, ki, amplitude)
    if kind == "energy":
        return ic_energy(params, omega0, ki)
    raise ValueError(f"ic must be one of {IC_KINDS} or an InitialCondition, got {kind!r}")


# --------------------------------------------------------------------------- results
@dataclass(frozen=True)
class LimitCycleStats:
    """Statistics of ``z1`` and of the energy over the final window of a run.

    ``period``/``frequency`` are ``None`` when no oscillation is detected (fewer than two
    upward crossings of the mid level, with hysteresis); a decaying oscillation still has
    a period, ``sustained`` tells a limit cycle (amplitude not decaying over the window)
    from a convergent run; ``energy_*`` are ``None`` when no equilibrium exists (``ki = 0``).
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
        """Plain dictionary (JSON serialisable)."""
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
        The value of the nonlinear friction actually applied (``T_nl(z1)`` while
        slipping, the set-valued selection while stuck, ``T0`` for eq:problemLin).
    stuck
        Whether the bit is stuck at each recorded time (paper scheme: ``|z1|`` below one
        explicit-Euler friction kick, ``dt alpha2 T_sb mu_sb``).
    stick_intervals
        ``(k, 2)`` array of ``[start, end]`` of stick phases (located within a step).
    x, profile_times, chi_profiles
        Saved Riemann profiles, ``chi_profiles.shape == (n_p, cells + 1, 2)``.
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

    def profiles(self) -> tuple[NDArray, NDArray, NDArray]:
        """``(x, times, chi)`` with ``chi.shape == (n_t, n_x, 2)`` (for animations and
        :func:`drilltutor.legendre.verify.lemma_residual_along`)."""
        return self.x, self.profile_times, self.chi_profiles

    def phi_profiles(self) -> tuple[NDArray, NDArray, NDArray, NDArray]:
        """``(x, times, phi_t, phi_x)`` from the saved Riemann profiles."""
        c = self.params.c
        ch = self.chi_profiles
        return (
            self.x,
            self.profile_times,
            0.5 * (ch[..., 0] + ch[..., 1]),
            (ch[..., 0] - ch[..., 1]) / (2.0 * c),
        )

    def limit_cycle_stats(self, window: float = 1.0 / 3.0) -> LimitCycleStats:
        """See :func:`limit_cycle_stats`."""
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


def limit_cycle_stats(result: SimulationResult, window: float = 1.0 / 3.0) -> LimitCycleStats:
    """Period, extremes of ``z1`` and of the energy, stuck fraction over the last ``window``.

    The period is the mean spacing of upward crossings of the mid level
    ``(max z1 + min z1) / 2`` (a crossing counts only after ``z1`` went below the level by
    a quarter of the peak-to-peak range, so small ripples are ignored).
    """
    window = check_finite("window", window)
    if not 0 < window <= 1:
        raise ValueError(f"window must be in (0, 1], got {window}")
    t = result.t
    t0 = t[-1] - window * (t[-1] - t[0])
    sel = t >= t0
    ts, z = t[sel], result.z1[sel]
    zmin, zmax = float(z.min()), float(z.max())
    ptp = zmax - zmin
    period = None
    n_cycles = 0
    half = ts >= 0.5 * (ts[0] + ts[-1])
    ptp1, ptp2 = np.ptp(z[~half]) if np.any(~half) else 0.0, np.ptp(z[half])
    sustained = bool(ptp > 1e-6 * max(1.0, abs(result.omega0)) and ptp2 >= 0.9 * ptp1)
    if ptp > 1e-6 * max(1.0, abs(result.omega0)):
        cr = _upward_crossings(ts, z, 0.5 * (zmax + zmin), 0.25 * ptp)
        if cr.size >= 2:
            n_cycles = int(cr.size - 1)
            period = float((cr[-1] - cr[0]) / n_cycles)
    if result.stick_intervals.size:
        a = np.clip(result.stick_intervals[:, 0], t0, t[-1])
        b = np.clip(result.stick_intervals[:, 1], t0, t[-1])
        stuck_fraction = float(np.sum(b - a) / (t[-1] - t0)) if t[-1] > t0 else 0.0
    else:
        stuck_fraction = float(np.mean(result.stuck[sel]))
    e = None if result.energy is None else result.energy[sel]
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


def energy_norm(
    params: NormalizedParameters | None,
    eq: Equilibrium,
    x: ArrayLike,
    chi: ArrayLike,
    z: ArrayLike,
) -> float:
    """``||X - X_inf||_H^2`` for one state (``chi`` of shape ``(n_x, 2)``, trapezoid rule)."""
    from scipy.integrate import trapezoid

    x = np.asarray(x, dtype=float)
    d = np.asarray(chi, dtype=float) - eq.chi(x)
    z = np.asarray(z, dtype=float)
    field_part = 0.5 * trapezoid(d[:, 0] ** 2 + d[:, 1] ** 2, x)
    return float((z[0] - eq.z1) ** 2 + (z[1] - eq.z2) ** 2 + field_part)


def physical_energy(
    params: NormalizedParameters | None,
    eq: Equilibrium,
    ki: float,
    x: ArrayLike,
    chi: ArrayLike,
    z: ArrayLike,
) -> float:
    """Mechanical energy of the deviation, for the balance identity of eq:problemLin.

    ``E = (1/2) int (phi_t~^2 + c^2 phi_x~^2) + c^2 z1~^2 / (2 alpha1) + c^2 ki z2~^2 / 2``
    satisfies ``dE/dt = -gamma_t int phi_t~^2 - c^2 (g + kp) phi_t~(0)^2
    - (c^2 alpha2 c_b / alpha1) z1~^2`` along eq:problemLin.
    """
    from scipy.integrate import trapezoid

    p = as_normalized(params)
    x = np.asarray(x, dtype=float)
    d = np.asarray(chi, dtype=float) - eq.chi(x)
    z = np.asarray(z, dtype=float)
    field_part = 0.25 * trapezoid(d[:, 0] ** 2 + d[:, 1] ** 2, x)
    c2 = p.c**2
    return float(
        field_part + c2 * (z[0] - eq.z1) ** 2 / (2 * p.alpha1) + c2 * ki * (z[1] - eq.z2) ** 2 / 2
    )


# --------------------------------------------------------------------------- the engine
@dataclass(frozen=True)
class _Bit:
    """Constants of the bit equation ``z1' = A1c (w - z1) - a2cb z1 - alpha2 F``."""

    A1c: float
    a2cb: float
    a2: float
    T_sb: float
    mu_cb: float
    dmu: float
    gb: float
    bound: float  # T_sb mu_sb
    Kd: float  # driving torque per unit chi2(1) while stuck: alpha1 / (c alpha2)
    lam: float  # bound on |df/dz1| (sets the sub-step count)


def _bit(p: NormalizedParameters) -> _Bit:
    fp = p.friction
    return _Bit(
        A1c=p.alpha1 / p.c,
        a2cb=p.alpha2 * p.c_b,
        a2=p.alpha2,
        T_sb=fp.T_sb,
        mu_cb=fp.mu_cb,
        dmu=fp.mu_sb - fp.mu_cb,
        gb=fp.gamma_b,
        bound=fp.T_sb * fp.mu_sb,
        Kd=p.alpha1 / (p.c * p.alpha2),
        lam=p.alpha1 / p.c
        + p.alpha2 * p.c_b
        + p.alpha2 * fp.T_sb * abs(fp.mu_sb - fp.mu_cb) * fp.gamma_b,
    )


def _tmag(b: _Bit, s, z, exp):
    """``|T_nl|`` on branch ``s``, smooth across 0: ``T_sb (mu_cb + dmu e^(-gb s z))``."""
    return b.T_sb * (b.mu_cb + b.dmu * exp(-b.gb * s * z))


def _slope(b: _Bit, z, w, s, exp):
    """Bit acceleration on slip branch ``s`` (works on floats and arrays)."""
    return b.A1c * (w - z) - b.a2cb * z - b.a2 * s * _tmag(b, s, z, exp)


def _hermite_root(za: float, fa: float, zb: float, fb: float, h: float) -> float:
    """First root in (0, 1] of the cubic Hermite interpolant (sign change assumed)."""

    def H(s):
        h00 = 2 * s**3 - 3 * s**2 + 1
        h10 = s**3 - 2 * s**2 + s
        h01 = -2 * s**3 + 3 * s**2
        h11 = s**3 - s**2
        return h00 * za + h10 * h * fa + h01 * zb + h11 * h * fb

    # scan for the first sign change (the cubic may wiggle), then bisect
    ss = np.linspace(0.0, 1.0, 17)
    vals = H(ss)
    sa = np.sign(za)
    idx = np.nonzero(np.sign(vals[1:]) != sa)[0]
    i = int(idx[0]) if idx.size else 15
    lo, hi = ss[i], ss[i + 1]
    for _ in range(50):
        mid = 0.5 * (lo + hi)
        if np.sign(H(mid)) == sa:
            lo = mid
        else:
            hi = mid
    return 0.5 * (lo + hi)


def _bit_event_step(
    b: _Bit, z0: float, mode: int, w0: float, w1: float, dt: float, nsub: int
) -> tuple[float, int, float, float, list[tuple[float, str]]]:
    """Scalar step of the bit with stick/slip events located inside ``[0, dt]``.

    ``w`` is linear from ``w0`` to ``w1``.  Returns ``(z1, mode, F, slope, events)`` at
    the end of the step, ``F`` the applied nonlinear friction and ``slope = z1'``.
    """
    exp = math.exp

    def w(t):
        return w0 + (w1 - w0) * (t / dt)

    t, z, m = 0.0, float(z0), int(mode)
    events: list[tuple[float, str]] = []
    hsub = dt / nsub
    for _ in range(64):
        if m == 0:
            D1 = b.Kd * w1
            Dt = b.Kd * w(t)
            if abs(D1) <= b.bound:
                return 0.0, 0, D1, 0.0, events
            side = 1 if D1 > 0 else -1
            # linear D crosses side * bound in (t, dt]
            frac = (side * b.bound - Dt) / (D1 - Dt) if D1 != Dt else 0.0
            t = t + min(max(frac, 0.0), 1.0) * (dt - t)
            events.append((t, "slip"))
            m, z = side, 0.0
            if t >= dt:
                return 0.0, m, m * b.bound, 0.0, events
            continue
        # slip on branch m from t to dt in sub-steps
        crossed = False
        while t < dt * (1 - 1e-13):
            h = min(hsub, dt - t)
            wa, wb = w(t), w(t + h)
            fa = _slope(b, z, wa, m, exp)
            zp = z + h * fa
            fp = _slope(b, zp, wb, m, exp)
            zn = z + 0.5 * h * (fa + fp)
            if m * zn > 0:
                t, z = t + h, zn
                continue
            if z == 0.0:
                # degenerate break-away that immediately reverses: stay stuck
                m, z = 0, 0.0
                events.append((t, "stick"))
                crossed = True
                break
            fb = _slope(b, zn, wb, m, exp)
            s = _hermite_root(z, fa, zn, fb, h)
            t = t + s * h
            z = 0.0
            D = b.Kd * w(t)
            if abs(D) <= b.bound:
                m = 0
                events.append((t, "stick"))
            else:
                m = 1 if D > 0 else -1
                events.append((t, "reverse"))
            crossed = True
            break
        if not crossed:
            return z, m, m * _tmag(b, m, z, exp), _slope(b, z, w1, m, exp), events
    raise RuntimeError("too many stick/slip events within one step")  # pragma: no cover


@dataclass
class _Batch:
    omega0: NDArray
    kp: NDArray
    ki: NDArray
    eqs: list[Equilibrium | None]
    U0: NDArray  # (B, 2, n+1)
    z0: NDArray  # (B, 2)


def _prepare(
    p: NormalizedParameters,
    x: NDArray,
    omega0: NDArray,
    kp: NDArray,
    ki: NDArray,
    ics: list[InitialCondition],
) -> _Batch:
    B = omega0.size
    n1 = x.size
    U0 = np.empty((B, 2, n1))
    z0 = np.empty((B, 2))
    eqs: list[Equilibrium | None] = []
    for i in range(B):
        eqs.append(equilibrium(p, omega0[i], ki[i]) if ki[i] != 0 else None)
        px, pt, z = ics[i].on_grid(x)
        U0[i, 0] = pt + p.c * px
        U0[i, 1] = pt - p.c * px
        z0[i] = z
    return _Batch(omega0=omega0, kp=kp, ki=ki, eqs=eqs, U0=U0, z0=z0)


def _top_outgoing(p, chi1_0, z2, kp, ki, omega0):
    """chi2(0) from the top condition phi_x(0) = (g + kp) phi_t(0) - kp Omega0 + ki z2."""
    cG = p.c * (p.g + kp)
    return ((1.0 - cG) * chi1_0 + 2.0 * p.c * (kp * omega0 - ki * z2)) / (1.0 + cG)


def _run(
    p: NormalizedParameters,
    batch: _Batch,
    *,
    cells: int,
    t_end: float,
    dt: float,
    scheme: str,
    linear: bool,
    record_every: int,
    profile_every: int | None,
) -> list[SimulationResult]:
    n = cells
    x = np.linspace(0.0, 1.0, n + 1)
    B = batch.omega0.size
    c = p.c
    bit = _bit(p)
    om, kp, ki = batch.omega0, batch.kp, batch.ki
    T0 = np.array([float(_T_nl(o, p.friction)) for o in om])
    n_steps = int(math.ceil(t_end / dt - 1e-9))
    filippov = scheme == "filippov"
    nonlin_fil = filippov and not linear

    U = batch.U0.copy()
    V = np.empty_like(U)
    z1 = batch.z0[:, 0].copy()
    z2 = batch.z0[:, 1].copy()
    # project the outgoing boundary values onto the boundary conditions
    U[:, 1, 0] = _top_outgoing(p, U[:, 0, 0], z2, kp, ki, om)
    U[:, 0, n] = 2.0 * z1 - U[:, 1, n]

    # energy bookkeeping: ||X - X_inf||_H^2 = z~^2 + (1/2) int |chi~|^2 (trapezoid)
    has_eq = np.array([e is not None for e in batch.eqs])
    Uinf = np.zeros_like(U)
    zinf = np.zeros((B, 2))
    for i, e in enumerate(batch.eqs):
        if e is not None:
            Uinf[i] = e.chi(x).T
            zinf[i] = (e.z1, e.z2)
    wq = np.full(n + 1, 1.0 / n)
    wq[0] = wq[-1] = 0.5 / n
    wflat = 0.5 * np.concatenate([wq, wq])

    # mode: +1/-1 slipping on that branch, 0 stuck (filippov, nonlinear only)
    mode = np.zeros(B, dtype=np.int64)
    Fapp = np.zeros(B)
    slope = np.zeros(B)
    events: list[list[tuple[float, str]]] = [[] for _ in range(B)]
    if linear:
        Fapp[:] = T0
        slope[:] = bit.A1c * (U[:, 1, n] - z1) - bit.a2cb * z1 - bit.a2 * T0
    elif filippov:
        for i in range(B):
            if z1[i] != 0.0:
                mode[i] = 1 if z1[i] > 0 else -1
            else:
                D = bit.Kd * U[i, 1, n]
                mode[i] = 0 if abs(D) <= bit.bound else (1 if D > 0 else -1)
            if mode[i] == 0:
                Fapp[i] = bit.Kd * U[i, 1, n]
                events[i].append((0.0, "stick"))
            else:
                Fapp[i] = mode[i] * _tmag(bit, mode[i], z1[i], math.exp)
                slope[i] = _slope(bit, z1[i], U[i, 1, n], mode[i], math.exp)
    else:
        Fapp[:] = _T_nl(z1, p.friction)
    chatter = dt * bit.a2 * bit.bound

    # implicit trapezoid constants
    a = 0.25 * p.gamma_t * dt
    kap = a / (1.0 + 2.0 * a)
    cG = c * (p.g + kp)
    # top: (1 + a) X + a Y = r1 ; -(1 - cG) X + (1 + cG) Y + 2 c ki Z = 2 c kp Om ;
    #      -dt/4 X - dt/4 Y + Z = z2 + dt/2 phi_t0 - dt Om
    M = np.zeros((B, 3, 3))
    M[:, 0, 0] = 1.0 + a
    M[:, 0, 1] = a
    M[:, 1, 0] = -(1.0 - cG)
    M[:, 1, 1] = 1.0 + cG
    M[:, 1, 2] = 2.0 * c * ki
    M[:, 2, 0] = -0.25 * dt
    M[:, 2, 1] = -0.25 * dt
    M[:, 2, 2] = 1.0
    Mi = np.linalg.inv(M)
    kcon = (Mi[:, :, 1] * (2.0 * c * kp * om)[:, None]).T.copy()  # (3, B)
    m_r1 = Mi[:, :, 0].T.copy()  # (3, B)
    m_r3 = Mi[:, :, 2].T.copy()
    nsub = max(1, int(math.ceil(dt * bit.lam / 0.5)))
    nu = c * dt * n  # CFL number (paper scheme)
    g2 = 0.5 * p.gamma_t * dt
    single = B == 1 and filippov

    def views(X):
        Y = X[0] if single else X
        c1, c2 = Y[..., 0, :], Y[..., 1, :]
        flat = Y.reshape(-1) if single else Y.reshape(B, -1)
        return (
            c1,
            c2,
            c1[..., 1:],
            c2[..., :-1],
            c1[..., :-1],
            c2[..., 1:],
            c1[..., 1:-1],
            c2[..., 1:-1],
            flat,
        )

    bufs = (U, V)
    vs = (views(U), views(V))
    sbuf = np.empty_like(vs[0][0])
    s_r, s_l = sbuf[..., 1:], sbuf[..., :-1]
    Sbuf = np.empty_like(vs[0][6])
    Uinf_flat = Uinf[0].reshape(-1) if single else Uinf.reshape(B, -1)
    wk = np.empty_like(vs[0][8])

    # records
    L_t: list[float] = []
    L_v: list = []  # per record: (z1, z2, phi_t0, energy, F, stuck)
    prof_t: list[float] = []
    prof: list[NDArray] = []

    cap = n_steps // record_every + 2
    R = np.empty((6, cap, B))  # z1, z2, phi_t0, energy, F, stuck (batch path)
    Rt = np.empty(cap)
    nrec = [0]
    wkb = np.empty((B, 2 * (n + 1)))
    Uinf_b = Uinf.reshape(B, -1)

    def record_batch(t, X):
        j = nrec[0]
        np.subtract(X.reshape(B, -1), Uinf_b, out=wkb)
        np.multiply(wkb, wkb, out=wkb)
        np.matmul(wkb, wflat, out=R[3, j])
        R[3, j] += (z1 - zinf[:, 0]) ** 2 + (z2 - zinf[:, 1]) ** 2
        if nonlin_fil:
            R[5, j] = mode == 0
        elif scheme == "paper" and not linear:
            R[5, j] = np.abs(z1) <= chatter
        else:
            R[5, j] = 0.0
        Rt[j] = t
        R[0, j] = z1
        R[1, j] = z2
        np.add(X[:, 0, 0], X[:, 1, 0], out=R[2, j])
        R[2, j] *= 0.5
        R[4, j] = Fapp
        nrec[0] = j + 1

    def save_profile(t, X):
        prof_t.append(t)
        prof.append(X.transpose(0, 2, 1).copy())

    record_batch(0.0, U)
    L_t.append(0.0)
    L_v.append((0.0,) * 6)  # replaced by the batch record of t = 0
    if profile_every is not None:
        save_profile(0.0, U)

    exp = np.exp
    smf = mode.astype(float)
    stuck_arr = mode == 0
    cur = 0
    t = 0.0
    if single:
        z1f, z2f, sf, mf, Ff = (
            float(z1[0]),
            float(z2[0]),
            float(slope[0]),
            int(mode[0]),
            float(Fapp[0]),
        )
        m00, m10, m20 = (float(v) for v in m_r1[:, 0])
        m02, m12, m22 = (float(v) for v in m_r3[:, 0])
        k0, k1, k2 = (float(v) for v in kcon[:, 0])
        omf, T0f, zi1f, zi2f = float(om[0]), float(T0[0]), float(zinf[0, 0]), float(zinf[0, 1])
        A1c, a2cb, a2, Kd, bound = bit.A1c, bit.a2cb, bit.a2, bit.Kd, bit.bound
        Tsb, mucb, dmu, gb = bit.T_sb, bit.mu_cb, bit.dmu, bit.gb
        mexp = math.exp
        ev0 = events[0]
        hdt, a2x, hs = 0.5 * dt, 2.0 * a, dt / nsub
        for k in range(1, n_steps + 1):
            c1, c2, c1r, c2l, _, _, _, _, _ = vs[cur]
            n1, n2, n1r, n2l, n1l, n2r, n1i, n2i, nflat = vs[1 - cur]
            # interior: implicit trapezoid along characteristics (exact transport)
            np.add(c1, c2, out=sbuf)
            sbuf *= a
            np.subtract(c1r, s_r, out=n1l)
            np.subtract(c2l, s_l, out=n2r)
            np.add(n1i, n2i, out=Sbuf)
            Sbuf *= kap
            n1i -= Sbuf
            n2i -= Sbuf
            # top boundary: exact 3x3 solve
            r1 = n1.item(0)
            r3 = z2f + 0.5 * hdt * (c1.item(0) + c2.item(0)) - dt * omf
            n1[0] = m00 * r1 + m02 * r3 + k0
            n2[0] = m10 * r1 + m12 * r3 + k1
            z2f = m20 * r1 + m22 * r3 + k2
            # bottom boundary: bit ODE driven by the incoming wave (Heun)
            w0 = c2.item(n)
            q = n2.item(n)
            zpred = z1f + dt * sf
            w1 = q - a2x * zpred
            if linear:
                ln = A1c * (w1 - zpred) - a2cb * zpred - a2 * T0f
                z1f = z1f + hdt * (sf + ln)
                wf = q - a2x * z1f
                sf = A1c * (wf - z1f) - a2cb * z1f - a2 * T0f
            elif mf == 0:
                D1 = Kd * w1
                if abs(D1) <= bound:
                    Ff = D1
                else:
                    z1f, mf, Ff, sf, ev = _bit_event_step(bit, 0.0, 0, w0, w1, dt, nsub)
                    ev0.extend((t + te, kind) for te, kind in ev)
                wf = q - a2x * z1f
            else:
                zc, fa = z1f, sf
                for isub in range(nsub):
                    if isub:
                        wa = w0 + (w1 - w0) * (isub / nsub)
                        fa = (
                            A1c * (wa - zc)
                            - a2cb * zc
                            - a2 * mf * Tsb * (mucb + dmu * mexp(-gb * mf * zc))
                        )
                    wb = w0 + (w1 - w0) * ((isub + 1) / nsub)
                    zp = zc + hs * fa
                    fp = (
                        A1c * (wb - zp)
                        - a2cb * zp
                        - a2 * mf * Tsb * (mucb + dmu * mexp(-gb * mf * zp))
                    )
                    zc = zc + 0.5 * hs * (fa + fp)
                if mf * zc > 0:
                    z1f = zc
                    Ff = mf * Tsb * (mucb + dmu * mexp(-gb * mf * zc))
                    sf = A1c * (w1 - zc) - a2cb * zc - a2 * Ff
                else:
                    z1f, mf, Ff, sf, ev = _bit_event_step(bit, z1f, mf, w0, w1, dt, nsub)
                    ev0.extend((t + te, kind) for te, kind in ev)
                wf = q - a2x * z1f
            n2[n] = wf
            n1[n] = 2.0 * z1f - wf
            cur = 1 - cur
            t = k * dt
            if k % record_every == 0 or k == n_steps:
                np.subtract(nflat, Uinf_flat, out=wk)
                np.multiply(wk, wk, out=wk)
                L_t.append(t)
                L_v.append(
                    (
                        z1f,
                        z2f,
                        0.5 * (n1.item(0) + n2.item(0)),
                        float(wk @ wflat) + (z1f - zi1f) ** 2 + (z2f - zi2f) ** 2,
                        Ff,
                        mf == 0 and not linear,
                    )
                )
            if profile_every is not None and (k % profile_every == 0 or k == n_steps):
                save_profile(t, bufs[cur])
            if not math.isfinite(z1f):
                raise FloatingPointError(f"simulation diverged at t = {t:.4g}")
        z1[0], z2[0] = z1f, z2f
        U = bufs[cur]
    else:
        for k in range(1, n_steps + 1):
            c1, c2, c1r, c2l, c1l, c2r, _, _, _ = vs[cur]
            n1, n2, n1r, n2l, n1l, n2r, n1i, n2i, _ = vs[1 - cur]
            if filippov:
                np.add(c1, c2, out=sbuf)
                sbuf *= a
                np.subtract(c1r, s_r, out=n1l)
                np.subtract(c2l, s_l, out=n2r)
                np.add(n1i, n2i, out=Sbuf)
                Sbuf *= kap
                n1i -= Sbuf
                n2i -= Sbuf
                r1 = n1[:, 0]
                r3 = z2 + (0.25 * dt) * (c1[:, 0] + c2[:, 0]) - dt * om
                sol = m_r1 * r1
                sol += m_r3 * r3
                sol += kcon
                n1[:, 0] = sol[0]
                n2[:, 0] = sol[1]
                z2 = sol[2]
                w0 = c2[:, n]
                q = n2[:, n].copy()
                zpred = z1 + dt * slope
                w1 = q - (2.0 * a) * zpred
                if linear:
                    ln = bit.A1c * (w1 - zpred) - bit.a2cb * zpred - bit.a2 * T0
                    z1 = z1 + 0.5 * dt * (slope + ln)
                    wf = q - 2.0 * a * z1
                    slope = bit.A1c * (wf - z1) - bit.a2cb * z1 - bit.a2 * T0
                else:
                    sm = smf
                    zc = z1
                    hsb = dt / nsub
                    fa = slope
                    for isub in range(nsub):
                        if isub:
                            wa = w0 + (w1 - w0) * (isub / nsub)
                            fa = _slope(bit, zc, wa, sm, exp)
                        wb = w0 + (w1 - w0) * ((isub + 1) / nsub)
                        zp = zc + hsb * fa
                        fp = _slope(bit, zp, wb, sm, exp)
                        zc = zc + 0.5 * hsb * (fa + fp)
                    stuck_now = stuck_arr
                    D1 = bit.Kd * w1
                    flag = np.where(stuck_now, np.abs(D1) > bit.bound, sm * zc <= 0)
                    z1n = np.where(stuck_now, 0.0, zc)
                    Fs = sm * _tmag(bit, sm, z1n, exp)
                    Fn = np.where(stuck_now, D1, Fs)
                    sl = bit.A1c * (w1 - z1n) - bit.a2cb * z1n - bit.a2 * Fs
                    sl[stuck_now] = 0.0
                    if flag.any():
                        for i in np.nonzero(flag)[0]:
                            zi, mi, Fi, si, ev = _bit_event_step(
                                bit, z1[i], int(mode[i]), w0[i], w1[i], dt, nsub
                            )
                            z1n[i], mode[i], Fn[i], sl[i] = zi, mi, Fi, si
                            smf[i], stuck_arr[i] = float(mi), mi == 0
                            events[i].extend((t + te, kind) for te, kind in ev)
                    z1 = z1n
                    Fapp = Fn
                    slope = sl
                    wf = q - 2.0 * a * z1
                n2[:, n] = wf
                n1[:, n] = 2.0 * z1 - wf
            else:
                # paper scheme: explicit Euler + upwind, sign(0) = 0
                np.add(c1, c2, out=sbuf)
                sbuf *= g2
                n1l[...] = c1l + nu * (c1r - c1l) - s_l
                n2r[...] = c2r - nu * (c2r - c2l) - s_r
                z2 = z2 + dt * (0.5 * (c1[:, 0] + c2[:, 0]) - om)
                n2[:, 0] = ((1.0 - cG) * n1[:, 0] + 2.0 * c * (kp * om - ki * z2)) / (1.0 + cG)
                if linear:
                    F = T0
                else:
                    F = (
                        bit.T_sb
                        * (bit.mu_cb + bit.dmu * np.exp(-bit.gb * np.abs(z1)))
                        * np.sign(z1)
                    )
                z1 = z1 + dt * (bit.A1c * (c2[:, n] - z1) - bit.a2cb * z1 - bit.a2 * F)
                if linear:
                    Fapp = T0
                else:
                    Fapp = (
                        bit.T_sb
                        * (bit.mu_cb + bit.dmu * np.exp(-bit.gb * np.abs(z1)))
                        * np.sign(z1)
                    )
                n1[:, n] = 2.0 * z1 - n2[:, n]
            cur = 1 - cur
            t = k * dt
            if k % record_every == 0 or k == n_steps:
                record_batch(t, bufs[cur])
            if profile_every is not None and (k % profile_every == 0 or k == n_steps):
                save_profile(t, bufs[cur])
            if (k % 64 == 0 or k == n_steps) and not np.all(np.isfinite(z1)):
                raise FloatingPointError(
                    f"simulation diverged at t = {t:.4g} (non-finite state); reduce dt"
                )
        U = bufs[cur]

    if profile_every is None:
        save_profile(t, U)
    prof_arr = np.stack(prof, axis=1)  # (B, n_p, n+1, 2)
    prof_times = np.asarray(prof_t)
    if single:
        rec_t = np.asarray(L_t)
        rec = np.empty((6, rec_t.size, 1))
        rec[:, :, 0] = np.asarray(L_v, dtype=float).T
        # the initial record went through record_batch
        rec[:, 0, 0] = R[:, 0, 0]
        rec_t[0] = Rt[0]
    else:
        rec_t = Rt[: nrec[0]]
        rec = R[:, : nrec[0]]
    results = []
    for i in range(B):
        results.append(
            SimulationResult(
                t=rec_t.copy(),
                z1=rec[0, :, i].copy(),
                z2=rec[1, :, i].copy(),
                phi_t0=rec[2, :, i].copy(),
                energy=rec[3, :, i].copy() if has_eq[i] else None,
                friction=rec[4, :, i].copy(),
                stuck=rec[5, :, i].astype(bool),
                stick_intervals=stick_intervals_from_events(events[i], t),
                x=x,
                profile_times=prof_times,
                chi_profiles=prof_arr[i],
                omega0=float(om[i]),
                kp=float(kp[i]),
                ki=float(ki[i]),
                cells=n,
                dt=dt,
                scheme=scheme,
                linear=linear,
                params=p,
                eq=batch.eqs[i],
            )
        )
    return results


def stick_intervals_from_events(
    events: list[tuple[float, str]], t_end: float
) -> NDArray[np.float64]:
    """``(n, 2)`` array of ``[stick, slip]`` instants from a time-ordered event list
    (an interval still open at the end closes at ``t_end``)."""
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


def _resolve_dt(p: NormalizedParameters, cells: int, scheme: str, dt: float | None) -> float:
    dx_c = 1.0 / (p.c * cells)
    if scheme == "filippov":
        if dt is not None:
            dt = check_finite("dt", dt)
            if not math.isclose(dt, dx_c, rel_tol=1e-9):
                raise ValueError(
                    f"dt is fixed by the grid for scheme='filippov' (dt = dx / c = {dx_c:.6g}); "
                    "change cells instead"
                )
        return dx_c
    if dt is None:
        return 0.5 * dx_c
    dt = check_finite("dt", dt)
    if dt <= 0:
        raise ValueError(f"dt must be > 0, got {dt}")
    if dt > dx_c * (1 + 1e-12):
        raise ValueError(
            f"dt = {dt:.6g} breaks the CFL condition c dt / dx <= 1 of the paper scheme: "
            f"dt must be <= dx / c = {dx_c:.6g} for cells = {cells}"
        )
    return dt


def _check_options(scheme, record_every, profile_every):
    if scheme not in SCHEMES:
        raise ValueError(f"scheme must be one of {SCHEMES}, got {scheme!r}")
    for name, v in (("record_every", record_every), ("profile_every", profile_every)):
        if v is None and name == "profile_every":
            continue
        if isinstance(v, bool) or not isinstance(v, numbers.Integral) or v < 1:
            raise ValueError(f"{name} must be an integer >= 1, got {v!r}")


def _ic_list(ic, p, om, ki, amp) -> list[InitialCondition]:
    B = om.size
    if isinstance(ic, InitialCondition):
        return [ic] * B
    if isinstance(ic, str):
        if ic not in IC_KINDS:
            raise ValueError(f"ic must be one of {IC_KINDS} or an InitialCondition, got {ic!r}")
        if ic != "rest":
            for k in ki:
                check_gains(0.0, float(k), need_equilibrium=True)
        return [initial_condition(ic, p, om[i], ki[i], amp[i]) for i in range(B)]
    if isinstance(ic, Sequence) and all(isinstance(v, InitialCondition) for v in ic):
        if len(ic) != B:
            raise ValueError(
                f"ic sequence must have one entry per batch member ({B}), got {len(ic)}"
            )
        return list(ic)
    raise TypeError("ic must be a name, an InitialCondition or a sequence of them")


def simulate_batch(
    params: NormalizedParameters | None = None,
    *,
    omega0: ArrayLike = 5.0,
    kp: ArrayLike = 1e-3,
    ki: ArrayLike = 10.0,
    ic: str | InitialCondition | Sequence[InitialCondition] = "perturbed",
    amplitude: ArrayLike = 0.1,
    t_end: float = 100.0,
    cells: int = 80,
    scheme: Scheme = "filippov",
    dt: float | None = None,
    linear: bool = False,
    record_every: int = 1,
    profile_every: int | None = None,
) -> tuple[SimulationResult, ...]:
    """Advance many closed loops together (vectorised over a batch axis).

    ``omega0``, ``kp``, ``ki`` and ``amplitude`` broadcast to a common 1-D batch; ``ic``
    is a name of :data:`IC_KINDS` (built per member), one :class:`InitialCondition` for
    all, or one per member.  Other arguments as in :func:`simulate`.
    """
    p = as_normalized(params)
    cells = _check_cells(cells)
    t_end = _check_t_end(t_end)
    _check_options(scheme, record_every, profile_every)
    arrs = []
    for name, v in (("omega0", omega0), ("kp", kp), ("ki", ki), ("amplitude", amplitude)):
        a = np.atleast_1d(np.asarray(v, dtype=float))
        if a.ndim != 1:
            raise ValueError(f"{name} must be a scalar or a 1-D array")
        if not np.all(np.isfinite(a)):
            raise ValueError(f"{name} must be finite")
        arrs.append(a)
    try:
        om, kpa, kia, amp = np.broadcast_arrays(*arrs)
    except ValueError as exc:
        raise ValueError("omega0, kp, ki and amplitude must broadcast to one batch") from exc
    if isinstance(ic, Sequence) and not isinstance(ic, str):
        if om.size == 1 and len(ic) > 1:
            om, kpa, kia, amp = (np.repeat(v, len(ic)) for v in (om, kpa, kia, amp))
    om, kpa, kia, amp = (np.array(v, dtype=float) for v in (om, kpa, kia, amp))
    if np.any(kpa < 0):
        raise ValueError("kp must be >= 0")
    dt = _resolve_dt(p, cells, scheme, dt)
    ics = _ic_list(ic, p, om, kia, amp)
    batch = _prepare(p, grid(cells), om, kpa, kia, ics)
    # the smooth extension of T_nl past a zero crossing may overflow in a discarded
    # vectorised trial step (flagged members are redone by the event handler); a real
    # divergence is caught by the finiteness check on z1
    with np.errstate(over="ignore", invalid="ignore"):
        results = _run(
            p,
            batch,
            cells=cells,
            t_end=t_end,
            dt=dt,
            scheme=scheme,
            linear=bool(linear),
            record_every=record_every,
            profile_every=profile_every,
        )
    return tuple(results)


def simulate(
    params: NormalizedParameters | None = None,
    *,
    omega0: float = 5.0,
    kp: float = 1e-3,
    ki: float = 10.0,
    ic: str | InitialCondition = "perturbed",
    amplitude: float = 0.1,
    t_end: float = 100.0,
    cells: int = 80,
    scheme: Scheme = "filippov",
    dt: float | None = None,
    linear: bool = False,
    record_every: int = 1,
    profile_every: int | None = None,
) -> SimulationResult:
    """Simulate eq:problemNonLin (or eq:problemLin with ``linear=True``).

    Parameters
    ----------
    params
        Normalised parameters (default :func:`drilltutor.normalize`).
    omega0, kp, ki
        Set point and PI gains of eq:controller.
    ic, amplitude
        Initial data: ``"rest"``, ``"equilibrium"``, ``"perturbed"`` (amplitude ``A``),
        ``"energy"`` or an :class:`InitialCondition`.
    t_end, cells
        Horizon (rounded up to a whole number of steps) and number of space cells
        (``>= 2``).
    scheme
        ``"filippov"`` (second order, true stick phase; ``dt = 1 / (c cells)``) or
        ``"paper"`` (first-order explicit, ``sign(0) = 0``; ``dt <= 1 / (c cells)``).
    dt
        Time step for the paper scheme (default ``dx / (2 c)``, CFL number 1/2: at CFL 1
        the explicit friction chatter excites an undamped grid-scale wave that grows).
    linear
        Use the linearised torque ``T = c_b theta + T0`` (eq:problemLin).
    record_every, profile_every
        Record the series every ``record_every`` steps; save ``chi`` profiles every
        ``profile_every`` steps (``None``: only the final profile).
    """
    for name, v in (("omega0", omega0), ("kp", kp), ("ki", ki), ("amplitude", amplitude)):
        check_finite(name, v)
    if not isinstance(ic, (str, InitialCondition)):
        raise TypeError("ic must be a name or an InitialCondition")
    return simulate_batch(
        params,
        omega0=omega0,
        kp=kp,
        ki=ki,
        ic=ic,
        amplitude=amplitude,
        t_end=t_end,
        cells=cells,
        scheme=scheme,
        dt=dt,
        linear=linear,
        record_every=record_every,
        profile_every=profile_every,
    )[0]


# --------------------------------------------------------------------------- sweeps
@dataclass(frozen=True, eq=False)
class SweepResult:
    """Limit-cycle statistics over a range of ``Omega0`` (bifurcation diagram data).

    ``peaks[i]`` / ``troughs[i]`` hold the local maxima / minima of ``z1`` over the final
    window for ``omega0[i]``; ``oscillating[i]`` tells whether a sustained cycle was
    detected (``frequency[i]`` is NaN otherwise: mask it before plotting).
    """

    omega0: NDArray[np.float64]
    stats: tuple[LimitCycleStats, ...]
    peaks: tuple[NDArray[np.float64], ...]
    troughs: tuple[NDArray[np.float64], ...]

    @property
    def oscillating(self) -> NDArray[np.bool_]:
        return np.array([s.period is not None and s.sustained for s in self.stats])

    @property
    def frequency(self) -> NDArray[np.float64]:
        osc = self.oscillating
        return np.array(
            [s.frequency if o else np.nan for s, o in zip(self.stats, osc, strict=True)]
        )

    def column(self, name: str) -> NDArray[np.float64]:
        """One numeric field of :class:`LimitCycleStats` across the sweep."""
        vals = [getattr(s, name) for s in self.stats]
        return np.array([np.nan if v is None else float(v) for v in vals])


def _extrema(z: NDArray) -> tuple[NDArray, NDArray]:
    dz = np.diff(z)
    i = np.nonzero((dz[:-1] > 0) & (dz[1:] <= 0))[0] + 1
    j = np.nonzero((dz[:-1] < 0) & (dz[1:] >= 0))[0] + 1
    return z[i], z[j]


def _sweep_chunk(kwargs: dict) -> list[tuple[LimitCycleStats, NDArray, NDArray]]:
    """Worker of :func:`sweep_omega0` (top level, picklable)."""
    window = kwargs.pop("window")
    out = []
    for r in simulate_batch(**kwargs):
        st = r.limit_cycle_stats(window)
        sel = r.t >= st.window_start
        pk, tr = _extrema(r.z1[sel])
        if not st.sustained:  # converging: one representative value
            pk = tr = np.array([r.z1[-1]])
        out.append((st, pk, tr))
    return out


def sweep_omega0(
    params: NormalizedParameters | None = None,
    omega0: ArrayLike = (2.0, 5.0, 10.0, 20.0),
    *,
    kp: float = 1e-3,
    ki: float = 10.0,
    ic: str = "perturbed",
    amplitude: float = 0.1,
    t_end: float = 100.0,
    cells: int = 80,
    scheme: Scheme = "filippov",
    dt: float | None = None,
    linear: bool = False,
    window: float = 1.0 / 3.0,
    batch_size: int = 64,
    executor=None,
    progress: bool = False,
) -> SweepResult:
    """Batched runs over ``omega0`` (chunks of ``batch_size``), e.g. for a bifurcation diagram.

    ``executor`` may be any :class:`concurrent.futures.Executor` (chunks are mapped onto
    it); ``progress`` shows a tqdm bar over chunks.
    """
    om = np.atleast_1d(np.asarray(omega0, dtype=float))
    if om.ndim != 1 or om.size == 0 or not np.all(np.isfinite(om)):
        raise ValueError("omega0 must be a non-empty 1-D array of finite values")
    if isinstance(batch_size, bool) or not isinstance(batch_size, numbers.Integral):
        raise TypeError("batch_size must be an integer >= 1")
    if batch_size < 1:
        raise ValueError(f"batch_size must be >= 1, got {batch_size}")
    base = dict(
        params=params,
        kp=kp,
        ki=ki,
        ic=ic,
        amplitude=amplitude,
        t_end=t_end,
        cells=cells,
        scheme=scheme,
        dt=dt,
        linear=linear,
        window=window,
    )
    chunks = [dict(base, omega0=om[i : i + batch_size]) for i in range(0, om.size, batch_size)]
    mapper = map if executor is None else executor.map
    it = mapper(_sweep_chunk, chunks)
    if progress:
        from tqdm.auto import tqdm

        it = tqdm(it, total=len(chunks), desc="Omega0 sweep")
    rows = [row for chunk in it for row in chunk]
    return SweepResult(
        omega0=om,
        stats=tuple(r[0] for r in rows),
        peaks=tuple(r[1] for r in rows),
        troughs=tuple(r[2] for r in rows),
    )


# --------------------------------------------------------------------------- axial cascade
@dataclass(frozen=True, eq=False)
class AxialResult:
    """The axial subsystem eq:problem2 driven by the torque of a torsional run.

    ``y1 = psi_t(1, t)`` (bit axial speed), ``psi_t0 = psi_t(0, t)``, ``torque`` the forcing
    ``T(z1(t)) = c_b z1 + F`` interpolated from the torsional record, ``v_inf`` the steady
    axial speed for the final torque (``u2`` constant).
    """

    t: NDArray[np.float64]
    y1: NDArray[np.float64]
    psi_t0: NDArray[np.float64]
    torque: NDArray[np.float64]
    cells: int
    dt: float
    v_inf: float


def axial_steady_speed(params: NormalizedParameters | None, torque: float, u2: float = 0.0):
    """Steady ``psi_t`` of eq:problem2 under constant ``T``: ``(u2 - beta2 T / beta1) /
    (h + gamma_a / c_a^2)`` (from ``psi_xx = gamma_a v / c_a^2`` and both boundary rows)."""
    p = as_normalized(params)
    return (u2 - p.beta2 * torque / p.beta1) / (p.h + p.gamma_a / p.c_a**2)


def simulate_axial(
    torsion: SimulationResult,
    *,
    cells: int = 80,
    u2: float = 0.0,
    psi_x0: ArrayLike = 0.0,
    psi_t0: ArrayLike = 0.0,
    y1_0: float = 0.0,
) -> AxialResult:
    """Cascade eq:problem2: the same scheme (exact transport, trapezoid damping, Heun at the
    bit) on the axial grid ``dt = 1 / (c_a cells)``, driven by ``T(z1(t))`` of ``torsion``.

    ``u2`` is the (constant, normalised) top force ``u2_tilde``; initial data default to rest.
    """
    if not isinstance(torsion, SimulationResult):
        raise TypeError("torsion must be a SimulationResult")
    p = torsion.params
    n = _check_cells(cells)
    u2 = check_finite("u2", u2)
    y1 = check_finite("y1_0", y1_0)
    ca = p.c_a
    dt = 1.0 / (ca * n)
    x = np.linspace(0.0, 1.0, n + 1)
    ic = InitialCondition(phi_x=psi_x0, phi_t=psi_t0, z=(y1, 0.0))
    px, pt, _ = ic.on_grid(x)
    U = np.stack([pt + ca * px, pt - ca * px])
    Tt = torsion.t
    Tv = p.c_b * torsion.z1 + torsion.friction
    ch = ca * p.h
    U[1, 0] = ((1 - ch) * U[0, 0] + 2 * ca * u2) / (1 + ch)
    U[0, n] = 2 * y1 - U[1, n]
    a = 0.25 * p.gamma_a * dt
    kap = a / (1 + 2 * a)
    # top: (1 + a) X + a Y = r1 ; -(1 - ch) X + (1 + ch) Y = 2 ca u2
    det = (1 + a) * (1 + ch) + a * (1 - ch)
    B1c = p.beta1 / ca

    def force(t):
        return float(np.interp(t, Tt, Tv))

    def slope(y, w, t):
        return B1c * (w - y) - p.beta2 * force(t)

    n_steps = int(math.ceil(Tt[-1] / dt - 1e-9))
    ts, ys, p0s, Fs = [0.0], [y1], [0.5 * (U[0, 0] + U[1, 0])], [force(0.0)]
    V = np.empty_like(U)
    sl = slope(y1, U[1, n], 0.0)
    for k in range(1, n_steps + 1):
        t = k * dt
        s = (U[0] + U[1]) * a
        V[0, :-1] = U[0, 1:] - s[1:]
        V[1, 1:] = U[1, :-1] - s[:-1]
        S = (V[0, 1:-1] + V[1, 1:-1]) * kap
        V[0, 1:-1] -= S
        V[1, 1:-1] -= S
        r1 = V[0, 0]
        X = ((1 + ch) * r1 - a * 2 * ca * u2) / det
        V[0, 0] = X
        V[1, 0] = ((1 - ch) * X + 2 * ca * u2) / (1 + ch)
        q = V[1, n]
        ypred = y1 + dt * sl
        w1 = q - 2 * a * ypred
        y1 = y1 + 0.5 * dt * (sl + slope(ypred, w1, t))
        wf = q - 2 * a * y1
        sl = slope(y1, wf, t)
        V[1, n] = wf
        V[0, n] = 2 * y1 - wf
        U, V = V, U
        ts.append(t)
        ys.append(y1)
        p0s.append(0.5 * (U[0, 0] + U[1, 0]))
        Fs.append(force(t))
    if not math.isfinite(y1):
        raise FloatingPointError("axial simulation diverged")
    return AxialResult(
        t=np.asarray(ts),
        y1=np.asarray(ys),
        psi_t0=np.asarray(p0s),
        torque=np.asarray(Fs),
        cells=n,
        dt=dt,
        v_inf=float(axial_steady_speed(p, Fs[-1], u2)),
    )
