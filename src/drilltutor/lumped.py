"""The two-inertia lumped model of the paper (its Table I parameters) under a PI.

States ``x = (theta, omega_r, omega_b, z2)`` with ``theta = Phi_r - Phi_b``::

    I_r omega_r' = u1 - lambda_r (omega_r - omega_b) - k theta - d_r omega_r,
    I_b omega_b' = -lambda_b (omega_b - omega_r) + k theta - d_b omega_b - T(omega_b),
    theta' = omega_r - omega_b,     z2' = omega_r - Omega0,
    u1 = -Kp (omega_r - Omega0) - Ki z2            (PI on the top speed).

Gains.  The distributed model's PI (the paper's Eq. (9)) acts on ``u1_tilde = u_scale u1``
(its Table III), so the same controller in physical units is
``Kp = kp / u_scale`` and ``Ki = ki / u_scale`` (:func:`physical_gains`).  With the paper's
normalisation (``u_scale = 1 / (G J)``) the default ``kp = 1e-3``, ``ki = 10`` become
``Kp = 944 N m s / rad`` and ``Ki = 9.44e6 N m / rad``; :func:`closed_loop_matrix` and
:func:`stability_margin` check the linearisation (the book prints its eigenvalues).

Friction (the paper's Eq. (2)) acts on the bit with a true stick phase: while
``omega_b = 0`` the rock supplies ``D = lambda_b omega_r + k theta`` as long as
``|D| <= T_sb mu_sb`` (:meth:`drilltutor.friction.FrictionLaw.stick_torque`); stick and
break-away instants are located by the event finder of :func:`scipy.integrate.solve_ivp`
(:func:`simulate_lumped`, the reference), or inside the steps of a fixed-step
fourth-order Runge-Kutta scheme compiled by numba (:func:`simulate_lumped_fixed`: the same
set-valued law, each switching instant found by bisection on the step length; milliseconds
per minute of simulated time, for the live explorer).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from numpy.typing import ArrayLike, NDArray

from . import validate
from .errors import ParameterError, ParameterTypeError
from .friction import FrictionLaw
from .limits import check as check_limits
from .models._result import (
    LimitCycleStats,
    limit_cycle_stats,
    stick_intervals_from_events,
)
from .operating import Gains, OperatingPoint, as_gains, as_point
from .parameters import (
    FrictionParameters,
    LumpedParameters,
    NormalizedParameters,
    normalize,
)

check_finite = validate.finite

__all__ = [
    "physical_gains",
    "open_loop_matrices",
    "lpm_transfer",
    "lpm_poles",
    "H_LPM",
    "lpm2_transfer",
    "H_LPM2",
    "closed_loop_matrix",
    "stability_margin",
    "LumpedResult",
    "simulate_lumped",
    "simulate_lumped_fixed",
]


def _lp(lp: LumpedParameters | None) -> LumpedParameters:
    if lp is None:
        return LumpedParameters()
    if not isinstance(lp, LumpedParameters):
        raise ParameterTypeError("lp must be a LumpedParameters instance")
    return lp


def physical_gains(
    gains: Gains | OperatingPoint | None = None, *, params: NormalizedParameters | None = None
) -> tuple[float, float]:
    """The distributed model's PI gains (the paper's Eq. (9)) in physical units.

    Parameters
    ----------
    gains
        Normalised gains ``Gains(kp, ki)`` (or a point; ``None``: the paper's).
    params
        Normalised parameters (for ``u_scale``).

    Returns
    -------
    tuple of float
        ``(Kp, Ki) = (kp, ki) / u_scale`` in N m s/rad and N m/rad: the pair that
        :func:`closed_loop_matrix`, :func:`stability_margin` and ``simulate_lumped(physical=)``
        take.
    """
    kp, ki = as_gains(gains)
    p = normalize() if validate.instance("params", params, NormalizedParameters) is None \
        else params
    return kp / p.u_scale, ki / p.u_scale


def open_loop_matrices(
    *, lp: LumpedParameters | None = None,
) -> tuple[NDArray, NDArray, NDArray, NDArray]:
    """State space of the lumped model (the paper's Table I) with ``T = 0``.

    Parameters
    ----------
    lp
        Lumped parameters (inertias, stiffness, dampings of Table I).

    Returns
    -------
    tuple of numpy.ndarray
        ``(A, B, C, E)``: ``x' = A x + B u1 + E T``, output ``Phi_b = C x``, state
        ``x = (Phi_r, Phi_r', Phi_b, Phi_b')``.
    """
    p = _lp(lp)
    A = np.array(
        [
            [0, 1, 0, 0],
            [-p.k / p.I_r, -(p.lambda_r + p.d_r) / p.I_r, p.k / p.I_r, p.lambda_r / p.I_r],
            [0, 0, 0, 1],
            [p.k / p.I_b, p.lambda_b / p.I_b, -p.k / p.I_b, -(p.lambda_b + p.d_b) / p.I_b],
        ],
        dtype=float,
    )
    B = np.array([[0.0], [1.0 / p.I_r], [0.0], [0.0]])
    E = np.array([[0.0], [0.0], [0.0], [-1.0 / p.I_b]])
    C = np.array([[0.0, 0.0, 1.0, 0.0]])
    return A, B, C, E


def lpm_transfer(*, lp: LumpedParameters | None = None) -> tuple[NDArray, NDArray]:
    """``H_LPM = num / den`` (u1 -> Phi_b, ``T = 0``), polynomial coefficients (highest first).

    Parameters
    ----------
    lp
        Lumped parameters whose transfer function is formed.

    Returns
    -------
    tuple of numpy.ndarray
        ``(num, den)``.

    Notes
    -----
    From the lumped model: ``num = lambda_b s + k`` and
    ``den = (I_r s^2 + (lambda_r + d_r) s + k)(I_b s^2 + (lambda_b + d_b) s + k)
    - (lambda_r s + k)(lambda_b s + k)`` (which has a root at ``s = 0``).
    """
    p = _lp(lp)
    a = np.array([p.I_r, p.lambda_r + p.d_r, p.k])
    b = np.array([p.I_b, p.lambda_b + p.d_b, p.k])
    den = np.polysub(np.polymul(a, b), np.polymul([p.lambda_r, p.k], [p.lambda_b, p.k]))
    den[-1] = 0.0  # exactly k^2 - k^2
    return np.array([p.lambda_b, p.k], dtype=float), den


def lpm_poles(*, lp: LumpedParameters | None = None) -> NDArray[np.complex128]:
    """Poles of ``H_LPM`` sorted by modulus (the first is the integrator ``s = 0``).

    Parameters
    ----------
    lp
        Lumped parameters whose ``den`` is factored.

    Returns
    -------
    numpy.ndarray
        The poles.
    """
    _, den = lpm_transfer(lp=lp)
    r = np.roots(den)
    r[np.abs(r) < 1e-12 * np.max(np.abs(r))] = 0.0
    return r[np.argsort(np.abs(r))]


def H_LPM(s: ArrayLike, *, lp: LumpedParameters | None = None) -> NDArray[np.complex128]:
    """``H_LPM(s)`` in rad / (N m).

    Parameters
    ----------
    s
        Complex frequencies (any shape).
    lp
        Lumped parameters of the full model.

    Returns
    -------
    numpy.ndarray
        ``H_LPM`` at ``s``.
    """
    return _rational(lpm_transfer(lp=lp), s)


def _rational(num_den: tuple[NDArray, NDArray], s: ArrayLike) -> NDArray[np.complex128]:
    """``num(s) / den(s)`` of polynomial coefficients (highest power first)."""
    num, den = num_den
    s = np.asarray(s, dtype=complex)
    return np.polyval(num, s) / np.polyval(den, s)


def lpm2_transfer(*, lp: LumpedParameters | None = None) -> tuple[NDArray, NDArray]:
    """``H_LPM2``: the two dominant poles of ``H_LPM`` (smallest modulus, which are also the
    closest to the imaginary axis here: ``0`` and a real pole) with the low-frequency gain
    matched: ``lim_{s->0} s H_LPM2(s) = lim_{s->0} s H_LPM(s)`` (H_LPM has an integrator,
    so the DC gain of the speed ``Phi_b'`` is the one that can be matched).

    Parameters
    ----------
    lp
        Lumped parameters of the full model that is reduced.

    Returns
    -------
    tuple of numpy.ndarray
        ``(num, den)`` of the reduction, ``den`` of degree two.
    """
    num, den = lpm_transfer(lp=lp)
    poles = lpm_poles(lp=lp)
    dom = poles[:2]
    if np.max(np.abs(dom.imag)) > 0:
        raise ParameterError("the two dominant poles are not real; H_LPM2 keeps a real pair")
    den2 = np.real(np.poly(dom))
    # speed DC gain of H_LPM: num(0) / (den(s)/s at 0)
    g_speed = num[-1] / den[-2]
    k2 = g_speed * den2[-2]  # den2 = s (s - p1): den2[-2] = -p1
    return np.array([k2]), den2


def H_LPM2(s: ArrayLike, *, lp: LumpedParameters | None = None) -> NDArray[np.complex128]:
    """``H_LPM2(s)`` in rad / (N m).

    Parameters
    ----------
    s
        Complex frequencies where the two-pole reduction is evaluated.
    lp
        Lumped parameters whose dominant poles :func:`lpm2_transfer` keeps.

    Returns
    -------
    numpy.ndarray
        ``H_LPM2`` at ``s``, shaped like ``s``.
    """
    return _rational(lpm2_transfer(lp=lp), s)


def _friction_slope(omega0: float, fp: FrictionParameters) -> float:
    """Slope of the paper's Eq. (2) at ``Omega0`` (``c_b + dT_nl``)."""
    return float(FrictionLaw(fp).dT(omega0))


def closed_loop_matrix(
    physical: tuple[float, float] | None = None,
    omega0: float = 5.0,
    *,
    lp: LumpedParameters | None = None,
    friction: FrictionParameters | None = None,
    linear_torque: bool = False,
) -> NDArray[np.float64]:
    """Jacobian of the PI closed loop at its equilibrium, states ``(theta, omega_r, omega_b, z2)``.

    Parameters
    ----------
    physical
        Physical PI gains as one pair ``(Kp, Ki)`` [N m s/rad, N m/rad], e.g. from
        :func:`physical_gains` (``None``: the paper's gains mapped by it).
    omega0
        Reference speed.
    lp, friction
        Lumped and friction parameters.
    linear_torque
        ``True``: the linearised torque ``T = c_b theta + T0`` (slope ``c_b``); otherwise
        the slope of the paper's Eq. (2) at ``Omega0`` (negative: velocity weakening).

    Returns
    -------
    numpy.ndarray
        The 4x4 Jacobian.
    """
    p = _lp(lp)
    fp = FrictionParameters() if friction is None else friction
    Kp, Ki = _physical(physical, None)
    omega0 = check_finite("omega0", omega0)
    dT = fp.c_b if linear_torque else _friction_slope(omega0, fp)
    return np.array(
        [
            [0.0, 1.0, -1.0, 0.0],
            [-p.k / p.I_r, -(p.lambda_r + p.d_r + Kp) / p.I_r, p.lambda_r / p.I_r, -Ki / p.I_r],
            [p.k / p.I_b, p.lambda_b / p.I_b, -(p.lambda_b + p.d_b + dT) / p.I_b, 0.0],
            [0.0, 1.0, 0.0, 0.0],
        ]
    )


def stability_margin(
    physical: tuple[float, float] | None = None, omega0: float = 5.0, *,
    lp: LumpedParameters | None = None, friction: FrictionParameters | None = None,
    linear_torque: bool = False,
) -> float:
    """Largest real part of the eigenvalues of :func:`closed_loop_matrix` (< 0: stable).

    Parameters
    ----------
    physical, omega0, lp, friction, linear_torque
        As for :func:`closed_loop_matrix`.

    Returns
    -------
    float
        The spectral abscissa of the linearisation.
    """
    A = closed_loop_matrix(physical, omega0, lp=lp, friction=friction,
                           linear_torque=linear_torque)
    return float(np.max(np.linalg.eigvals(A).real))


@dataclass(frozen=True, eq=False)
class LumpedResult:
    """A run of the lumped closed loop: ``z1`` is the bit speed ``omega_b``.

    Attributes
    ----------
    t : numpy.ndarray
        Times [s].
    theta, omega_r, z1, z2 : numpy.ndarray
        Twist ``Phi_r - Phi_b`` [rad], table speed and bit speed [rad/s], and the integral
        state ``z2``.
    friction, stuck, stick_intervals : numpy.ndarray
        Applied friction [N m], stuck flags and ``(k, 2)`` stick phases ``[start, end]`` [s].
    omega0, Kp, Ki : float
        Reference speed [rad/s] and the PI gains.
    linear : bool
        Whether the linearised torque was used.
    energy : None
        Always ``None`` (no energy functional for the lumped model).
    diverged : bool
        Whether a speed left :data:`drilltutor.models.DIVERGENCE_BOUND`
        (:func:`simulate_lumped_fixed` only; the records after it are NaN).
    """

    t: NDArray[np.float64]
    theta: NDArray[np.float64]
    omega_r: NDArray[np.float64]
    z1: NDArray[np.float64]
    z2: NDArray[np.float64]
    friction: NDArray[np.float64]
    stuck: NDArray[np.bool_]
    stick_intervals: NDArray[np.float64]
    omega0: float
    Kp: float
    Ki: float
    linear: bool
    energy: None = field(default=None, repr=False)
    diverged: bool = False

    def limit_cycle_stats(self, window: float = 1.0 / 3.0) -> LimitCycleStats:
        """Same statistics as :func:`drilltutor.models.limit_cycle_stats` (no energy).

        Parameters
        ----------
        window
            The final fraction of the lumped run, in ``(0, 1]``, that the statistics cover.

        Returns
        -------
        LimitCycleStats
            The statistics; its ``energy_*`` are ``None`` (no energy here).
        """
        return limit_cycle_stats(self, window)  # type: ignore[arg-type]


@dataclass(frozen=True)
class _Loop:
    """The lumped closed loop with its friction law (right-hand side and stick torque)."""

    p: LumpedParameters
    law: FrictionLaw
    omega0: float
    Kp: float
    Ki: float
    linear: bool

    def torque(self, wb: float, mode: int) -> float:
        """Nonlinear friction on slip branch ``mode`` (``T0`` for the linear torque)."""
        if self.linear:
            return self.law.T0(self.omega0)
        return mode * self.law.slip_magnitude(float(wb), mode)

    def drive(self, y):
        """Torque of the string on the stuck bit."""
        return self.p.lambda_b * y[1] + self.p.k * y[0]

    def rhs(self, t, y, mode):
        """``x'`` on slip branch ``mode`` (``0``: stuck, ``omega_b' = 0``)."""
        p = self.p
        th, wr, wb, z2 = y
        u1 = -self.Kp * (wr - self.omega0) - self.Ki * z2
        dwr = (u1 - p.lambda_r * (wr - wb) - p.k * th - p.d_r * wr) / p.I_r
        dwb = 0.0
        if mode != 0:
            dwb = -p.lambda_b * (wb - wr) + p.k * th - p.d_b * wb - self.law.params.c_b * wb
            dwb = (dwb - self.torque(wb, mode)) / p.I_b
        return [wr - wb, dwr, dwb, wr - self.omega0]

    def mode_at_rest(self, y) -> int:
        """Stuck (``0``) or the break-away branch of a bit at rest."""
        _, st = self.law.stick_torque(self.drive(y))
        return 0 if bool(st) else int(np.sign(self.drive(y)))

    def event(self, mode: int):
        """Terminal event ending the current phase (``None`` for the linear loop)."""
        if self.linear:
            return None
        if mode == 0:

            def ev(t, y, *_):
                return abs(self.drive(y)) - self.law.static_bound

            ev.terminal, ev.direction = True, 1
            return ev

        def ev(t, y, *_, m=mode):
            return y[2] * m

        ev.terminal, ev.direction = True, -1
        return ev


def _integrate(loop: _Loop, y, t_end: float, n_out: int, rtol: float):
    """Phase by phase (at most 100000 switches) with solve_ivp's event finder."""
    from scipy.integrate import solve_ivp

    t_eval = np.linspace(0.0, t_end, n_out)
    mode = 1 if loop.linear else (int(np.sign(y[2])) if y[2] != 0 else loop.mode_at_rest(y))
    ts, ys, modes = [], [], []
    events = [(0.0, "stick")] if mode == 0 else []
    t = 0.0
    for _ in range(100000):
        if t >= t_end:  # a switch exactly at the end: nothing is left to integrate
            break
        ev = loop.event(mode)
        sol = solve_ivp(
            loop.rhs,
            (t, t_end),
            y,
            t_eval=t_eval[(t_eval >= t) & (t_eval <= t_end)],
            events=[] if ev is None else [ev],
            args=(mode,),
            rtol=rtol,
            atol=1e-9,
            method="RK45",
            max_step=0.05,
        )
        # solve_ivp hands back lists when no point of t_eval lies in a (short) phase
        st = np.asarray(sol.t, dtype=float).ravel()
        ts.append(st)
        ys.append(np.asarray(sol.y, dtype=float).reshape(len(y), st.size))
        modes.append(np.full(st.size, mode))
        if sol.status != 1:
            break
        t = float(sol.t_events[0][0])
        y = sol.y_events[0][0].copy()
        if mode == 0:
            mode = int(np.sign(loop.drive(y)))
            events.append((t, "slip"))
        else:
            y[2] = 0.0
            mode = loop.mode_at_rest(y)
            events.append((t, "stick" if mode == 0 else "reverse"))
    return np.concatenate(ts), np.concatenate(ys, axis=1), np.concatenate(modes), events


def _fixed_constants(loop: _Loop) -> NDArray[np.float64]:
    """The constants of the fixed-step scheme's right-hand side, in its order."""
    p, fp = loop.p, loop.law.params
    return np.array([
        p.I_r, p.I_b, p.k, p.lambda_r, p.lambda_b, p.d_r, p.d_b, fp.c_b,
        fp.T_sb, fp.mu_cb, loop.law.dmu, fp.gamma_b,
        loop.omega0, loop.Kp, loop.Ki, loop.law.T0(loop.omega0), 1.0 if loop.linear else 0.0,
        loop.law.static_bound,
    ], dtype=float)


#: CPU seconds per simulated second of the lumped loop (event-based integration: about 1 s
#: for the default 100 s run from rest, stick-slip included, on the reference machine; an
#: upper estimate, checked before a run against :mod:`drilltutor.limits`).
LUMPED_SECONDS_PER_SECOND = 0.02


def _physical(physical, point: OperatingPoint | None, params=None) -> tuple[float, float]:
    """The validated physical pair ``(Kp, Ki)``; ``None``: the point's gains mapped."""
    if physical is None:
        return physical_gains(point, params=params)
    if not isinstance(physical, (tuple, list)) or len(physical) != 2:
        raise ParameterTypeError("physical must be a pair (Kp, Ki) of physical gains or None")
    Kp, Ki = validate.finite("Kp", physical[0]), validate.finite("Ki", physical[1])
    if Kp < 0:
        raise ParameterError(f"Kp must be >= 0, got {Kp}")
    return Kp, Ki


def _setup(point, physical, t_end, x0, linear, lp, friction, params, n_out, name):
    """Validated inputs of a run: ``(point, loop, x0, t_end, n_out)``."""
    pt = as_point(point)
    t_end = validate.positive("t_end", t_end)
    linear = validate.boolean("linear", linear)
    Kp, Ki = _physical(physical, pt, params)
    y = np.zeros(4) if x0 is None else validate.real_array("x0", x0, allow_nonfinite=True).copy()
    if y.shape != (4,) or not np.all(np.isfinite(y)):
        raise ParameterError("x0 must be 4 finite values (theta, omega_r, omega_b, z2)")
    n_out = validate.integer("n_out", n_out, lo=3)
    check_limits(
        f"{name} (n_out={n_out}, t_end={t_end:g})",
        memory_bytes=8.0 * 12 * n_out,
        seconds=LUMPED_SECONDS_PER_SECOND * t_end,
        hint="lower n_out or t_end",
    )
    fp = FrictionParameters() if friction is None else friction
    validate.instance("friction", fp, FrictionParameters)
    loop = _Loop(_lp(lp), FrictionLaw(fp), pt.omega0, Kp, Ki, bool(linear))
    return pt, loop, y, t_end, n_out


def _result(pt, loop: _Loop, tt, Y, M, events, diverged: bool) -> LumpedResult:
    stuck = M == 0
    Y[2, stuck] = 0.0
    slipF = np.array([loop.torque(w, m) if m else 0.0 for w, m in zip(Y[2], M, strict=True)])
    return LumpedResult(
        t=tt,
        theta=Y[0],
        omega_r=Y[1],
        z1=Y[2],
        z2=Y[3],
        friction=np.where(stuck, loop.drive(Y), slipF),
        stuck=stuck,
        stick_intervals=stick_intervals_from_events(events, float(tt[-1])),
        omega0=pt.omega0,
        Kp=loop.Kp,
        Ki=loop.Ki,
        linear=loop.linear,
        diverged=diverged,
    )


def _first_mode(loop: _Loop, y) -> int:
    return 1 if loop.linear else (int(np.sign(y[2])) if y[2] != 0 else loop.mode_at_rest(y))


def simulate_lumped(
    point: OperatingPoint | None = None,
    *,
    physical: tuple[float, float] | None = None,
    t_end: float = 100.0,
    x0: ArrayLike | None = None,
    linear: bool = False,
    lp: LumpedParameters | None = None,
    friction: FrictionParameters | None = None,
    params: NormalizedParameters | None = None,
    n_out: int = 4001,
    rtol: float = 1e-9,
) -> LumpedResult:
    """Simulate the lumped closed loop of the paper's Table I (true stick phase unless linear).

    Adaptive Runge-Kutta (:func:`scipy.integrate.solve_ivp`) phase by phase, each stick and
    break-away instant located by its event finder: the reference.
    :func:`simulate_lumped_fixed` is the fast fixed-step twin.

    Parameters
    ----------
    point
        Operating point (default the paper's); its gains are the distributed model's,
        mapped to physical units by :func:`physical_gains` unless ``physical`` is given.
    physical
        Physical gains ``(Kp, Ki)`` [N m s/rad, N m/rad], overriding the point's (named
        ``gains=`` before issue 19; ``gains`` always means normalised gains).
    t_end
        Horizon [s].
    x0
        ``(theta, omega_r, omega_b, z2)`` at ``t = 0`` (default rest).
    linear
        Linearised torque ``T = c_b theta + T0``.
    lp, friction, params
        Lumped, friction and normalised parameters.
    n_out
        Output samples (``>= 3``).
    rtol
        Relative tolerance of the integrator.

    Returns
    -------
    LumpedResult
        The run (``z1`` is the bit speed).
    """
    pt, loop, y, t_end, n_out = _setup(point, physical, t_end, x0, linear, lp, friction, params,
                                       n_out, "simulate_lumped")
    tt, Y, M, events = _integrate(loop, y, t_end, n_out,
                                  validate.in_range("rtol", rtol, 1e-14, 0.1))
    return _result(pt, loop, tt, Y, M, events, False)


def simulate_lumped_fixed(
    point: OperatingPoint | None = None,
    *,
    physical: tuple[float, float] | None = None,
    t_end: float = 100.0,
    x0: ArrayLike | None = None,
    linear: bool = False,
    lp: LumpedParameters | None = None,
    friction: FrictionParameters | None = None,
    params: NormalizedParameters | None = None,
    n_out: int = 4001,
    dt: float = 1e-3,
) -> LumpedResult:
    """:func:`simulate_lumped` with fixed steps, compiled: milliseconds per simulated minute.

    Classical fourth-order Runge-Kutta steps of at most ``dt``, compiled by numba, with the
    same set-valued friction law: a switch inside a step (a slipping bit's speed changing
    sign, the drive on a stuck bit exceeding ``T_sb mu_sb``) is located by bisection on the
    step length and the step is finished on the new branch.  ``tests/test_lumped_fixed.py``
    holds it to :func:`simulate_lumped`'s stick-slip frequency (0.1 %), stuck fraction
    (0.005), bit-speed range (0.1 % of ``Omega0``) and switching instants (0.1 ms).

    Parameters
    ----------
    point, physical, t_end, x0, linear, lp, friction, params
        As for :func:`simulate_lumped`.
    n_out
        Output samples (``>= 3``), evenly spaced over ``[0, t_end]``.
    dt
        Largest step [s], in ``(0, 0.1]`` (the output interval is divided evenly).

    Returns
    -------
    LumpedResult
        The run; ``diverged`` marks a run whose speed left
        :data:`drilltutor.models.DIVERGENCE_BOUND` (its later records are NaN).
    """
    from . import _lumped_scheme

    pt, loop, y, t_end, n_out = _setup(point, physical, t_end, x0, linear, lp, friction, params,
                                       n_out, "simulate_lumped_fixed")
    dt = validate.in_range("dt", dt, 0.0, 0.1, lo_open=True)
    mode = _first_mode(loop, y)
    tt, Y, M, events, status = _lumped_scheme.run(_fixed_constants(loop), y, mode, t_end,
                                                  n_out, dt)
    if status >= 2:
        raise ParameterError("simulate_lumped_fixed: the switching events exceed the fixed "
                             "scheme's budget (100000 in all, 16 in one step); use "
                             "simulate_lumped")
    events = ([(0.0, "stick")] if mode == 0 else []) + events
    return _result(pt, loop, tt, Y, M, events, status == 1)
