"""Bit-rock friction torque (the paper's Eq. (2)) and the sector conditions of its Lemma 3.

``T(theta) = T_l(theta) + T_nl(theta)`` with ``T_l = c_b theta`` and
``T_nl(theta) = T_sb (mu_cb + (mu_sb - mu_cb) exp(-gamma_b |theta|)) sign(theta)``.

At ``theta = 0`` the law is set-valued (Filippov / Karnopp): while the bit is stuck the
friction takes whatever value in ``[-T_sb mu_sb, T_sb mu_sb]`` holds it at rest.
:func:`T_nl` returns the single-valued ``sign(0) = 0`` convention of the paper's
footnote scheme; :func:`stick_torque` returns the set-valued selection.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
from numpy.typing import ArrayLike, NDArray

from . import validate
from .errors import ParameterTypeError
from .parameters import FrictionParameters

__all__ = [
    "FrictionLaw",
    "EXP_CAP",
    "slip_magnitude",
    "T",
    "T_l",
    "T_nl",
    "T0",
    "T_min",
    "T_max",
    "static_bound",
    "stick_torque",
    "sector_upper",
    "sector_lower",
    "sector_sign",
    "sector_conditions",
]


#: Largest exponent the smooth branch continuation evaluates (``exp(700) ~ 1e304``): the
#: continuation is only used in trial steps that a scheme discards or refines; capping it
#: keeps a coarse grid's overshooting trial step finite instead of overflowing.
EXP_CAP = 700.0


def slip_magnitude(
    theta: float, branch: float, T_sb: float, mu_cb: float, dmu: float, gamma_b: float
) -> float:
    """``T_sb (mu_cb + dmu exp(-gamma_b branch theta))`` for plain floats.

    The one scalar form of the slip branch (exponent capped at :data:`EXP_CAP`), written
    with ``math`` only so that the compiled scheme kernel compiles this very function.

    Parameters
    ----------
    theta, branch
        Bit speed and slip branch (``+1`` or ``-1``).
    T_sb, mu_cb, dmu, gamma_b
        The constants of the paper's Eq. (2), ``dmu = mu_sb - mu_cb``.

    Returns
    -------
    float
        ``|T_nl|`` continued along the branch.  A law that increases (``dmu < 0``) is
        continued by its value at ``theta = 0`` instead: its exponential continuation turns
        the friction round (``mu_cb + dmu e^{+...} < 0``) and an overshooting trial step
        then pushes the bit away from zero, where a scheme accepts it (a false divergence).
    """
    arg = -gamma_b * branch * theta
    if dmu < 0.0 and arg > 0.0:
        arg = 0.0
    return T_sb * (mu_cb + dmu * math.exp(min(arg, EXP_CAP)))


@dataclass(frozen=True)
class FrictionLaw:
    """The bit-rock friction law of the paper's Eq. (2), one object for every model.

    ``T(theta) = c_b theta + T_nl(theta)`` with
    ``T_nl(theta) = T_sb (mu_cb + (mu_sb - mu_cb) exp(-gamma_b |theta|)) sign(theta)``.

    Parameters
    ----------
    params
        The friction constants (the bottom half of the paper's Table I).
    """

    params: FrictionParameters = field(default_factory=FrictionParameters)

    def __post_init__(self) -> None:
        if not isinstance(self.params, FrictionParameters):
            raise ParameterTypeError("params must be a FrictionParameters instance")

    @property
    def dmu(self) -> float:
        """``mu_sb - mu_cb`` (the velocity-weakening drop)."""
        return self.params.mu_sb - self.params.mu_cb

    def T_l(self, theta: ArrayLike) -> NDArray[np.float64]:
        """Linear (viscous) part ``c_b theta``.

        Parameters
        ----------
        theta
            Bit speed(s); the viscous part is linear in them.

        Returns
        -------
        numpy.ndarray
            ``c_b theta``.
        """
        return T_l(theta, friction=self.params)

    def T_nl(self, theta: ArrayLike) -> NDArray[np.float64]:
        """Nonlinear part with ``sign(0) = 0`` (the paper's footnote scheme).

        Parameters
        ----------
        theta
            Bit speed(s) (``0`` gives zero torque here).

        Returns
        -------
        numpy.ndarray
            ``T_nl(theta)``.
        """
        return T_nl(theta, friction=self.params)

    def T(self, theta: ArrayLike) -> NDArray[np.float64]:
        """Full torque ``T_l + T_nl`` of the paper's Eq. (2).

        Parameters
        ----------
        theta
            Bit speed(s) where viscous and nonlinear parts are summed.

        Returns
        -------
        numpy.ndarray
            ``T(theta)``.
        """
        return T(theta, friction=self.params)

    def T0(self, omega0: float) -> float:
        """Equilibrium torque ``T_0 = T_nl(Omega_0)`` of the linearised torque.

        Parameters
        ----------
        omega0
            Reference speed.

        Returns
        -------
        float
            ``T_nl(Omega_0)``.
        """
        return T0(omega0, friction=self.params)

    def dT_nl(self, theta: ArrayLike) -> NDArray[np.float64]:
        """Slope of ``T_nl`` for ``theta != 0``: ``-T_sb dmu gamma_b exp(-gamma_b |theta|)``.

        Parameters
        ----------
        theta
            Bit speed(s), nonzero.

        Returns
        -------
        numpy.ndarray
            ``-T_sb (mu_sb - mu_cb) gamma_b exp(-gamma_b |theta|)``.
        """
        fp = self.params
        th = _array(theta)
        return -fp.T_sb * self.dmu * fp.gamma_b * np.exp(-fp.gamma_b * np.abs(th))

    def dT(self, theta: ArrayLike) -> NDArray[np.float64]:
        """Slope of the whole law ``T = T_l + T_nl`` for ``theta != 0``: ``c_b + dT_nl``.

        Parameters
        ----------
        theta
            Bit speed(s), nonzero, as for :meth:`dT_nl`; the viscous part adds ``c_b``.

        Returns
        -------
        numpy.ndarray
            ``c_b - T_sb (mu_sb - mu_cb) gamma_b exp(-gamma_b |theta|)``.
        """
        return self.params.c_b + self.dT_nl(theta)

    def slip_magnitude(self, theta: float, branch: float) -> float:
        """``|T_nl|`` on the slip branch ``branch = +-1``, continued smoothly across 0.

        ``T_sb (mu_cb + dmu exp(-gamma_b branch theta))``: the value schemes use while
        slipping, and in the trial steps that locate a zero crossing of the bit speed (the
        exponent is capped at :data:`EXP_CAP`).  Scalar, for the event loops.

        Parameters
        ----------
        theta, branch
            Bit speed and slip branch (``+1`` or ``-1``).

        Returns
        -------
        float
            The magnitude.
        """
        fp = self.params
        return slip_magnitude(theta, branch, fp.T_sb, fp.mu_cb, self.dmu, fp.gamma_b)

    def slip_magnitude_array(self, theta: NDArray, branch: NDArray) -> NDArray[np.float64]:
        """:meth:`slip_magnitude` on arrays (the vectorised schemes).

        Parameters
        ----------
        theta, branch
            Bit speeds and slip branches (arrays broadcasting together).

        Returns
        -------
        numpy.ndarray
            The magnitudes.
        """
        fp = self.params
        # the continuation of an increasing law stops at theta = 0 (see slip_magnitude)
        cap = 0.0 if self.dmu < 0 else EXP_CAP
        arg = np.minimum(-fp.gamma_b * branch * theta, cap)
        return fp.T_sb * (fp.mu_cb + self.dmu * np.exp(arg))

    @property
    def T_min(self) -> float:
        """``inf |T_nl|`` over ``theta != 0``."""
        return self.params.T_min

    @property
    def T_max(self) -> float:
        """``sup |T_nl|``."""
        return self.params.T_max

    @property
    def static_bound(self) -> float:
        """Largest torque the rock holds while stuck: ``T_sb mu_sb``."""
        return static_bound(friction=self.params)

    def stick_torque(self, driving: ArrayLike) -> tuple[NDArray[np.float64], NDArray[np.bool_]]:
        """Set-valued friction at ``theta = 0`` (see :func:`stick_torque`).

        Parameters
        ----------
        driving
            The torque the rest of the system applies to the stuck bit.

        Returns
        -------
        tuple
            ``(torque, stuck)`` as :func:`stick_torque`.
        """
        return stick_torque(driving, friction=self.params)


def _fp(friction: FrictionParameters | None) -> FrictionParameters:
    if friction is None:
        return FrictionParameters()
    if not isinstance(friction, FrictionParameters):
        raise ParameterTypeError("friction must be a FrictionParameters instance")
    return friction


def _array(theta: ArrayLike, name: str = "theta") -> NDArray[np.float64]:
    return validate.real_array(name, theta)


def T_l(
    theta: ArrayLike, *, friction: FrictionParameters | None = None
) -> NDArray[np.float64]:
    """Linear (viscous) part ``c_b theta`` of the paper's Eq. (2).

    Parameters
    ----------
    theta
        Bit speed(s).
    friction
        Friction constants (default the paper's Table I).

    Returns
    -------
    numpy.ndarray
        ``c_b theta``.
    """
    fp = _fp(friction)
    return fp.c_b * _array(theta)


def T_nl(
    theta: ArrayLike, *, friction: FrictionParameters | None = None
) -> NDArray[np.float64]:
    """Nonlinear part of the paper's Eq. (2), with ``sign(0) = 0``.

    Parameters
    ----------
    theta
        Bit speed(s); ``theta = 0`` gives ``0``.
    friction
        Friction constants ``T_sb, mu_cb, mu_sb, gamma_b`` (``None``: Table I).

    Returns
    -------
    numpy.ndarray
        ``T_sb (mu_cb + (mu_sb - mu_cb) exp(-gamma_b |theta|)) sign(theta)``.
    """
    fp = _fp(friction)
    th = _array(theta)
    mag = FrictionLaw(fp).slip_magnitude_array(np.abs(th), 1.0)
    # mathematically T_min <= mag <= T_max; the clip removes a rounding excess of one ulp
    # (e.g. mu_cb + (mu_sb - mu_cb) != mu_sb) so that Lemma 3's sector holds in floats too
    return np.clip(mag, fp.T_min, fp.T_max) * np.sign(th)


def T(
    theta: ArrayLike, *, friction: FrictionParameters | None = None
) -> NDArray[np.float64]:
    """Full friction torque ``T = T_l + T_nl`` of the paper's Eq. (2) (``sign(0) = 0``).

    Parameters
    ----------
    theta
        Bit speed(s) where the full torque is evaluated.
    friction
        Friction constants of both parts (``None``: Table I).

    Returns
    -------
    numpy.ndarray
        The torque.
    """
    return T_l(theta, friction=friction) + T_nl(theta, friction=friction)


def T0(omega0: float, *, friction: FrictionParameters | None = None) -> float:
    """Equilibrium torque ``T_0 = T_nl(Omega_0)`` of the paper's linearised torque.

    Parameters
    ----------
    omega0
        Reference speed.
    friction
        Friction constants that fix ``T_nl`` (``None``: Table I).

    Returns
    -------
    float
        ``T_nl(Omega_0)``.
    """
    omega0 = validate.finite("omega0", omega0)
    return float(T_nl(omega0, friction=friction))


def T_min(*, friction: FrictionParameters | None = None) -> float:
    """The weakest slip torque, ``inf |T_nl(theta)|`` over ``theta != 0`` (the paper's Lemma 3).

    Parameters
    ----------
    friction
        Friction constants (``None``: Table I); the smaller of the Coulomb and static
        coefficients sets this lower sector bound.

    Returns
    -------
    float
        ``T_sb min(mu_cb, mu_sb)``, the lower edge of the sector.
    """
    return _fp(friction).T_min


def T_max(*, friction: FrictionParameters | None = None) -> float:
    """The strongest slip torque, ``sup |T_nl(theta)|`` (the paper's Lemma 3).

    Parameters
    ----------
    friction
        Friction constants (``None``: Table I); the larger coefficient, reached just after
        breakaway when ``mu_sb > mu_cb``, sets this upper sector bound.

    Returns
    -------
    float
        ``T_sb max(mu_cb, mu_sb)``, the upper edge of the sector.
    """
    law = _fp(friction)
    return law.T_max


def static_bound(*, friction: FrictionParameters | None = None) -> float:
    """Largest torque the rock can hold while stuck.

    Parameters
    ----------
    friction
        Friction constants; only ``T_sb`` and ``mu_sb`` matter (``None``: Table I).

    Returns
    -------
    float
        ``T_sb mu_sb``.
    """
    fp = _fp(friction)
    return fp.T_sb * fp.mu_sb


def stick_torque(
    driving: ArrayLike, *, friction: FrictionParameters | None = None
) -> tuple[NDArray[np.float64], NDArray[np.bool_]]:
    """Set-valued friction at ``theta = 0``.

    Parameters
    ----------
    driving
        The torque the rest of the system applies to the stuck bit (the friction must
        balance it).
    friction
        Friction parameters (``None``: the paper's Table I).

    Returns
    -------
    torque, stuck
        ``torque`` is ``driving`` where ``|driving| <= T_sb mu_sb`` (the bit stays stuck,
        ``stuck`` is True) and ``T_sb mu_sb sign(driving)`` elsewhere (break-away).
    """
    bound = static_bound(friction=friction)
    d = _array(driving, "driving")
    stuck = np.abs(d) <= bound
    torque = np.where(stuck, d, bound * np.sign(d))
    return torque, stuck


def _sector_args(z1_tilde: ArrayLike, omega0: float, tnl: ArrayLike | None, friction):
    """``(theta, torque, friction law)`` shared by the three residuals of Lemma 3."""
    fp = _fp(friction)
    theta = _array(z1_tilde, "z1_tilde") + validate.finite("omega0", omega0)
    value = T_nl(theta, friction=fp) if tnl is None else _array(tnl, "tnl")
    return theta, value, fp


def _bound(name: str, override: float | None, default: float) -> float:
    return default if override is None else validate.finite(name, override)


def sector_upper(
    z1_tilde: ArrayLike,
    omega0: float,
    *,
    friction: FrictionParameters | None = None,
    tnl: ArrayLike | None = None,
    t_max: float | None = None,
) -> NDArray[np.float64]:
    """First condition of the paper's Eq. (26) (Lemma 3) as a residual.

    Parameters
    ----------
    z1_tilde
        Deviation ``z1 - Omega0`` of the bit speed.
    omega0
        Reference speed.
    friction
        Friction constants (``None``: Table I).
    tnl
        Torque values overriding ``T_nl(theta)`` (e.g. the set-valued torque while stuck).
    t_max
        Bound overriding ``T_max``.

    Returns
    -------
    numpy.ndarray
        ``T_nl^2 - T_max^2`` (the condition holds where ``<= 0``).
    """
    _, value, fp = _sector_args(z1_tilde, omega0, tnl, friction)
    return value**2 - _bound("t_max", t_max, fp.T_max) ** 2


def sector_lower(
    z1_tilde: ArrayLike, omega0: float, *, friction: FrictionParameters | None = None,
    tnl: ArrayLike | None = None, t_min: float | None = None,
) -> NDArray[np.float64]:
    """Second condition of the paper's Eq. (26) (Lemma 3) as a residual.

    Parameters
    ----------
    z1_tilde, omega0, friction, tnl
        As in :func:`sector_upper`.
    t_min
        Bound overriding ``T_min``.

    Returns
    -------
    numpy.ndarray
        ``T_min^2 - T_nl^2`` (the condition holds where ``<= 0``).
    """
    _, value, fp = _sector_args(z1_tilde, omega0, tnl, friction)
    return _bound("t_min", t_min, fp.T_min) ** 2 - value**2


def sector_sign(
    z1_tilde: ArrayLike, omega0: float, *, friction: FrictionParameters | None = None,
    tnl: ArrayLike | None = None,
) -> NDArray[np.float64]:
    """Third condition of the paper's Eq. (26) (Lemma 3) as a residual.

    Parameters
    ----------
    z1_tilde, omega0, friction, tnl
        As in :func:`sector_upper` (this condition needs no bound).

    Returns
    -------
    numpy.ndarray
        ``-2 theta T_nl(theta)`` (the condition holds where ``<= 0``).
    """
    theta, value, _ = _sector_args(z1_tilde, omega0, tnl, friction)
    return -2.0 * theta * value


def sector_conditions(
    z1_tilde: ArrayLike, omega0: float, *, friction: FrictionParameters | None = None,
    tnl: ArrayLike | None = None, t_min: float | None = None,
    t_max: float | None = None,
) -> dict[str, NDArray[np.bool_]]:
    """Where each condition of the paper's Lemma 3 (Eq. (26)) holds.

    Parameters
    ----------
    z1_tilde, omega0, friction, tnl
        As in :func:`sector_upper`, passed to all three conditions.
    t_min, t_max
        Bounds overriding ``T_min`` (:func:`sector_lower`) and ``T_max`` (:func:`sector_upper`).

    Returns
    -------
    dict
        Boolean masks ``{"upper", "lower", "sign"}``.
    """
    return {
        "upper": sector_upper(z1_tilde, omega0, friction=friction, tnl=tnl, t_max=t_max) <= 0,
        "lower": sector_lower(z1_tilde, omega0, friction=friction, tnl=tnl, t_min=t_min) <= 0,
        "sign": sector_sign(z1_tilde, omega0, friction=friction, tnl=tnl) <= 0,
    }
