"""Checkers for the exercises of chapters 1-5 (friction, lumped model, distributed model,
comparison of the models, the PI closed loop).

Every checker computes the right answer with the library when it is called (no result is
typed in here) and returns the core's :class:`~drilltutor.exercises.Feedback` (``.correct``,
``.message``), displayed as one line in a notebook.  The student's answer comes first; the
options say which case of the exercise is checked.

Heavy modules (scipy.optimize, the spectrum, the critical-speed solver) are imported inside
the checkers that need them.
"""

from __future__ import annotations

import math

import numpy as np

from ..errors import ParameterError
from ..operating import Gains, OperatingPoint, as_gains, as_point
from ..parameters import FrictionParameters, NormalizedParameters, mu_max, normalize
from ._core import Feedback, check_number

__all__ = [
    "check_friction_slope",
    "check_coulomb_speed",
    "check_physical_kp",
    "check_lumped_critical_speed",
    "check_travel_time",
    "check_equilibrium_twist",
    "check_resonance_spacing",
    "check_first_resonance",
    "check_mu_max",
    "check_critical_omega0",
    "friction_slope",
    "rightmost_root_with_slope",
]


def _params(params: NormalizedParameters | None) -> NormalizedParameters:
    return normalize() if params is None else params


def _friction(friction: FrictionParameters | None) -> FrictionParameters:
    return FrictionParameters() if friction is None else friction


def friction_slope(omega0: float, *, friction: FrictionParameters | None = None) -> float:
    """Slope ``T'(Omega0)`` of the full friction law (the paper's Eq. (2)), viscous part included.

    Parameters
    ----------
    omega0
        Bit speed [rad/s], non-zero (the law jumps at zero).
    friction
        Friction parameters (``None``: the paper's Table I).

    Returns
    -------
    float
        ``dT/dtheta`` at ``omega0`` [N m s/rad], from :meth:`drilltutor.friction.FrictionLaw.dT`.
    """
    from ..friction import FrictionLaw

    w = float(omega0)
    if not math.isfinite(w) or abs(w) <= 1e-5:
        raise ParameterError(f"omega0 must be a finite non-zero speed, got {omega0}")
    return float(FrictionLaw(_friction(friction)).dT(w))


def check_friction_slope(answer: float, *, omega0: float = 5.0,
                         friction: FrictionParameters | None = None) -> Feedback:
    """Slope ``T'(Omega0)`` of the friction law (chapter 1, Eq. (eq-friction-slope)).

    Parameters
    ----------
    answer
        The student's slope [N m s/rad].
    omega0
        Set point [rad/s].
    friction
        Friction parameters (``None``: the paper's Table I).

    Returns
    -------
    Feedback
    """
    return check_number(answer, friction_slope(omega0, friction=friction), rtol=1e-2,
                        name="T'(Omega0)", unit="N m s/rad")


def check_coulomb_speed(answer: float, *, percent: float = 1.0,
                        friction: FrictionParameters | None = None) -> Feedback:
    """Speed above which ``T_nl`` is within ``percent`` % of ``T_min`` (chapter 1).

    Parameters
    ----------
    answer
        The student's speed [rad/s].
    percent
        The tolerance in per cent (0 < percent < 100 (mu_sb - mu_cb) / mu_cb).
    friction
        Friction parameters (``None``: the paper's Table I).

    Returns
    -------
    Feedback
    """
    from scipy.optimize import brentq

    from ..friction import T_min, T_nl

    fp = _friction(friction)
    p = float(percent)
    top = 100.0 * (fp.mu_sb - fp.mu_cb) / fp.mu_cb
    if not (0.0 < p < top):
        raise ParameterError(f"percent must be in (0, {top:.4g}), got {percent}")
    tmin = T_min(friction=fp)

    def excess(theta: float) -> float:
        return float(T_nl(theta, friction=fp)) / tmin - 1.0 - p / 100.0

    hi = 1.0
    while excess(hi) > 0.0:  # T_nl decreases to T_min, so this ends
        hi *= 2.0
    expected = brentq(excess, 1e-9, hi, xtol=1e-12)
    return check_number(answer, expected, rtol=1e-2, name="theta", unit="rad/s")


def check_physical_kp(answer: float, *, gains: Gains | OperatingPoint | None = None,
                      params: NormalizedParameters | None = None) -> Feedback:
    """Physical proportional gain ``K_p = k_p / u_scale`` (chapter 2).

    Parameters
    ----------
    answer
        The student's ``K_p`` [N m s/rad].
    gains
        Normalised PI gains (:class:`~drilltutor.Gains` or an
        :class:`~drilltutor.OperatingPoint`; ``None``: the paper's); only ``kp`` enters.
    params
        Normalised parameters (``None``: the paper's convention).

    Returns
    -------
    Feedback
    """
    from ..lumped import physical_gains

    kp, ki = as_gains(gains)
    expected = physical_gains(Gains(kp, ki), params=_params(params))[0]
    return check_number(answer, expected, rtol=1e-2, name="K_p", unit="N m s/rad")


def _lumped_critical(kp: float, ki: float) -> float:
    """Largest set point where the lumped equilibrium changes from unstable to stable."""
    from scipy.optimize import brentq

    from ..lumped import physical_gains, stability_margin

    Kp, Ki = physical_gains(Gains(kp, ki))
    grid = np.linspace(0.25, 40.0, 160)
    margin = np.array([stability_margin((Kp, Ki), w) for w in grid])
    unstable = np.flatnonzero(margin >= 0.0)
    if unstable.size == 0 or unstable[-1] == grid.size - 1:
        raise ParameterError("no loss of stability of the lumped loop for 0.25 <= Omega0 <= 40")
    k = unstable[-1]
    return brentq(lambda w: stability_margin((Kp, Ki), w), grid[k], grid[k + 1], xtol=1e-10)


def check_lumped_critical_speed(answer: float, *,
                                gains: Gains | OperatingPoint | None = None) -> Feedback:
    """Set point below which the lumped equilibrium is linearly unstable (chapter 2).

    Parameters
    ----------
    answer
        The student's set point [rad/s].
    gains
        Normalised PI gains (:class:`~drilltutor.Gains` or an
        :class:`~drilltutor.OperatingPoint`; ``None``: the paper's), converted with the
        paper's normalisation.

    Returns
    -------
    Feedback
    """
    return check_number(answer, _lumped_critical(*as_gains(gains)), rtol=1e-2,
                        name="critical Omega0", unit="rad/s")


def check_travel_time(answer: float, *, params: NormalizedParameters | None = None) -> Feedback:
    """Time ``L / c_t = 1 / c`` a twist needs from the table to the bit (chapter 3).

    Parameters
    ----------
    answer
        The student's travel time [s].
    params
        Normalised parameters (``None``: the paper's).

    Returns
    -------
    Feedback
    """
    return check_number(answer, 1.0 / _params(params).c, rtol=1e-2, name="travel time", unit="s")


def check_equilibrium_twist(answer: float, *, point: OperatingPoint | None = None,
                            params: NormalizedParameters | None = None) -> Feedback:
    """Total twist ``int_0^1 phi_x^inf dx`` of the pipe at equilibrium (chapter 3, Lemma 1).

    Parameters
    ----------
    answer
        The student's twist [rad] (negative: the pipe is wound against the rock).
    point
        The operating point (set point and integral gain matter); ``None``: the paper's.
    params
        Normalised parameters (``None``: the paper's).

    Returns
    -------
    Feedback
    """
    from ..models import equilibrium

    expected = float(equilibrium(point, params=_params(params)).phi(1.0))
    return check_number(answer, expected, rtol=1e-2, name="total twist", unit="rad")


def check_resonance_spacing(answer: float, *,
                            params: NormalizedParameters | None = None) -> Feedback:
    """Asymptotic spacing ``pi c`` of the resonances of ``H_DPM`` (chapter 4).

    Parameters
    ----------
    answer
        The student's spacing [rad/s].
    params
        Normalised parameters (``None``: the paper's).

    Returns
    -------
    Feedback
    """
    return check_number(answer, math.pi * _params(params).c, rtol=1e-2,
                        name="resonance spacing", unit="rad/s")


def check_first_resonance(answer: float, *, convention: str = "paper") -> Feedback:
    """First resonance of ``H_DPM`` for a normalisation convention (chapter 4).

    Parameters
    ----------
    answer
        The student's frequency [rad/s].
    convention
        ``"paper"`` or ``"consistent"`` (see :func:`drilltutor.normalize`).

    Returns
    -------
    Feedback
    """
    from ..frequency import H_DPM, bode, resonances

    p = normalize(convention=convention)
    omega = np.logspace(-2, 2, 20001)
    expected = float(resonances(bode(lambda s: H_DPM(s, params=p), omega))[0])
    return check_number(answer, expected, rtol=1e-2, name="first resonance", unit="rad/s")


def check_mu_max(answer: float, *, gains: Gains | OperatingPoint | None = None,
                 params: NormalizedParameters | None = None) -> Feedback:
    """The neutral decay rate ``mu_max`` of the paper's Eq. (23) (chapter 5).

    Parameters
    ----------
    answer
        The student's ``mu_max`` [1/s].
    gains
        PI gains (:class:`~drilltutor.Gains` or an :class:`~drilltutor.OperatingPoint`;
        ``None``: the paper's); only ``kp`` enters.
    params
        Normalised parameters (``None``: the paper's).

    Returns
    -------
    Feedback
    """
    return check_number(answer, mu_max(as_gains(gains), params=_params(params)), rtol=1e-2,
                        name="mu_max", unit="1/s")


def rightmost_root_with_slope(point: OperatingPoint | None = None, *,
                              params: NormalizedParameters | None = None) -> complex:
    """Rightmost closed-loop root of the loop linearised with the full friction slope.

    The paper's linearisation (its Eq. (8)) keeps only ``c_b``; here the slope of ``T_nl`` is
    added to it, so the bottom damping is ``T'(Omega0)`` of :func:`friction_slope`.

    Parameters
    ----------
    point
        The operating point (set point and PI gains); ``None``: the paper's.
    params
        Normalised parameters (``None``: the paper's).

    Returns
    -------
    complex
        The root with the largest real part and ``Im >= 0``.
    """
    from ..hopf import friction_slope as nonlinear_slope
    from ..spectrum import rightmost_roots

    p, point = _params(params), as_point(point)
    # c_b + T_nl'(Omega0) = T'(Omega0): the library adds the slope of T_nl to c_b
    slope = nonlinear_slope(point.omega0, friction=p.friction)
    roots = rightmost_roots(point, params=p, re_max=5.0, im_max=30.0, friction_slope=slope)
    return complex(roots.rightmost(1)[0])


def _critical_omega0(kp: float, ki: float) -> float:
    from ..hopf import critical_omega0

    return float(critical_omega0(Gains(kp, ki)).omega0_critical)


def check_critical_omega0(answer: float, *,
                          gains: Gains | OperatingPoint | None = None) -> Feedback:
    """Set point below which the equilibrium of the distributed loop is linearly unstable
    (chapter 5).

    Parameters
    ----------
    answer
        The student's set point [rad/s].
    gains
        PI gains: :class:`~drilltutor.Gains` or an :class:`~drilltutor.OperatingPoint` (its
        gains); ``None``: the paper's.

    Returns
    -------
    Feedback
    """
    return check_number(answer, _critical_omega0(*as_gains(gains)), rtol=1e-2,
                        name="critical Omega0", unit="rad/s")
