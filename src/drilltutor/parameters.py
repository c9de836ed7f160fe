"""Parameter sets of the paper and the normalisation of the distributed model.

Three frozen dataclasses hold the printed tables:

* :class:`LumpedParameters` -- Table I (two-inertia model),
* :class:`PhysicalParameters` -- Table II (distributed model, SI units),
* :class:`FrictionParameters` -- the bit-rock law of the paper's Eq. (2) (bottom of Table I).

:func:`normalize` turns physical values into the normalised parameters of
Table III (x -> x / L).  Two conventions exist:

``"paper"``
    The printed expressions: ``g_tilde = g / (G J)`` and ``h_tilde = h / (E Gamma)``.
    Every number of the paper uses this convention, so it is the default.
``"consistent"``
    The normalisation derived from Eq. (4) under ``phi(x, t) = Phi(x L, t)``:
    ``Phi_X = phi_x / L`` turns ``G J Phi_X(0) = g Phi_t(0) - u1`` into
    ``phi_x(0) = (g L / (G J)) phi_t(0) - (L / (G J)) u1``, so ``g_tilde = g L / (G J)``
    and ``u1_tilde = L u1 / (G J)`` (same for ``h``).  The bottom conditions
    Eq. (5) give ``alpha1 = G J / (L I_B)`` and ``alpha2 = 1 / I_B`` in both
    conventions.  The book's errata page records the factor ``L``.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass, field
from typing import Literal

from . import validate
from .errors import ParameterError, ParameterTypeError
from .operating import Gains, OperatingPoint, as_gains

Convention = Literal["paper", "consistent"]
CONVENTIONS: tuple[str, ...] = ("paper", "consistent")


def _check_positive(name: str, value: float, *, allow_zero: bool = False) -> float:
    if allow_zero:
        return validate.nonnegative(name, value)
    return validate.positive(name, value)


def check_finite(name: str, value: float) -> float:
    """Return ``float(value)`` or raise a ``ParameterTypeError``/``ParameterError`` naming ``name``.

    Parameters
    ----------
    name
        The parameter's name, for the message.
    value
        Any real number (numpy integer and float types included).

    Returns
    -------
    float
    """
    return validate.finite(name, value)


def check_gains(kp: float, ki: float, *, need_equilibrium: bool = True) -> tuple[float, float]:
    """Validate PI gains (the paper's Eq. (9)).

    Parameters
    ----------
    kp
        Proportional gain, finite and ``>= 0``.
    ki
        Integral gain, finite, and ``!= 0`` when an equilibrium is needed (the paper's
        Lemma 1 assumes ``ki != 0``).
    need_equilibrium
        Whether ``ki = 0`` is refused.

    Returns
    -------
    tuple of float
        ``(kp, ki)`` as Python floats.
    """
    kp = validate.in_range("kp", kp, 0.0, validate.KP_MAX)
    ki = validate.in_range("ki", ki, -validate.KI_MAX, validate.KI_MAX)
    if need_equilibrium and ki == 0.0:
        raise ParameterError(
            "ki must be nonzero: the equilibrium of the paper's Lemma 1 needs ki != 0"
        )
    return kp, ki


@dataclass(frozen=True)
class LumpedParameters:
    """Two-inertia lumped model, Table I (SI units).

    Attributes
    ----------
    I_r : float
        Rotary table and drive inertia [kg m^2]
    I_b : float
        Bit and drill-string inertia [kg m^2]
    k : float
        Drill-string stiffness [N m / rad]
    lambda_r : float
        Coupled damping at top [N m s / rad]
    lambda_b : float
        Coupled damping at bottom [N m s / rad]
    d_r : float
        Rotary table damping [N m s / rad]
    d_b : float
        Bit damping [N m s / rad]
    """

    I_r: float = 2122.0  # rotary table and drive inertia [kg m^2]
    I_b: float = 374.0  # bit and drill-string inertia [kg m^2]
    k: float = 1111.0  # drill-string stiffness [N m / rad]
    lambda_r: float = 425.0  # coupled damping at top [N m s / rad]
    lambda_b: float = 23.2  # coupled damping at bottom [N m s / rad]
    d_r: float = 425.0  # rotary table damping [N m s / rad]
    d_b: float = 50.0  # bit damping [N m s / rad]

    def __post_init__(self) -> None:
        for name, value in asdict(self).items():
            _check_positive(name, value, allow_zero=name.startswith(("lambda", "d_")))


@dataclass(frozen=True)
class FrictionParameters:
    """Bit-rock friction law Eq. (2), bottom half of Table I.

    Attributes
    ----------
    c_b : float
        Bottom (viscous) damping constant [N m s / rad]
    T_sb : float
        Static / friction torque [N m]
    mu_cb : float
        Coulomb friction coefficient
    mu_sb : float
        Static friction coefficient
    gamma_b : float
        Velocity decrease rate [s / rad]
    """

    c_b: float = 0.03  # bottom (viscous) damping constant [N m s / rad]
    T_sb: float = 15145.0  # static / friction torque [N m]
    mu_cb: float = 0.5  # Coulomb friction coefficient
    mu_sb: float = 0.8  # static friction coefficient
    gamma_b: float = 0.9  # velocity decrease rate [s / rad]

    def __post_init__(self) -> None:
        _check_positive("c_b", self.c_b, allow_zero=True)
        _check_positive("T_sb", self.T_sb)
        _check_positive("mu_cb", self.mu_cb)
        _check_positive("mu_sb", self.mu_sb)
        _check_positive("gamma_b", self.gamma_b, allow_zero=True)

    @property
    def T_min(self) -> float:
        """Infimum of ``|T_nl|`` away from 0: ``T_sb min(mu_cb, mu_sb)``."""
        return self.T_sb * min(self.mu_cb, self.mu_sb)

    @property
    def T_max(self) -> float:
        """Supremum of ``|T_nl|``: ``T_sb max(mu_cb, mu_sb)`` (also the static bound)."""
        return self.T_sb * max(self.mu_cb, self.mu_sb)


@dataclass(frozen=True)
class PhysicalParameters:
    """Distributed model, Table II (SI units), with the friction law attached.

    Attributes
    ----------
    L : float
        Pipe length [m]
    G : float
        Shear modulus [N / m^2]
    E : float
        Young modulus [N / m^2]
    Gamma : float
        Drill-string cross-section [m^2] (printed unit m^4)
    J : float
        Second moment of inertia [m^4]
    I_B : float
        Bottom-hole lumped inertia [kg m^2]
    M_B : float
        Bottom-hole mass [kg]
    rho : float
        Density [kg / m^3]
    g : float
        Top angular-momentum damping [N m s / rad]
    h : float
        Top axial viscous friction [kg / s]
    gamma_a : float
        Distributed axial damping [1 / s]
    gamma_t : float
        Distributed torsional damping [1 / s]
    delta : float
        Weight-on-bit coefficient [1 / m]
    friction : FrictionParameters
        TODO
    """

    L: float = 2000.0  # pipe length [m]
    G: float = 79.3e9  # shear modulus [N / m^2]
    E: float = 200e9  # Young modulus [N / m^2]
    Gamma: float = 35e-4  # drill-string cross-section [m^2] (printed unit m^4)
    J: float = 1.19e-5  # second moment of inertia [m^4]
    I_B: float = 89.0  # bottom-hole lumped inertia [kg m^2]
    M_B: float = 40000.0  # bottom-hole mass [kg]
    rho: float = 8000.0  # density [kg / m^3]
    g: float = 2000.0  # top angular-momentum damping [N m s / rad]
    h: float = 200.0  # top axial viscous friction [kg / s]
    gamma_a: float = 0.69  # distributed axial damping [1 / s]
    gamma_t: float = 0.27  # distributed torsional damping [1 / s]
    delta: float = 1.0  # weight-on-bit coefficient [1 / m]
    friction: FrictionParameters = field(default_factory=FrictionParameters)

    def __post_init__(self) -> None:
        for name, value in asdict(self).items():
            if name == "friction":
                continue
            _check_positive(name, value, allow_zero=name in ("gamma_a", "gamma_t", "g", "h"))
        if not isinstance(self.friction, FrictionParameters):
            raise ParameterTypeError("friction must be a FrictionParameters instance")


@dataclass(frozen=True)
class NormalizedParameters:
    """Normalised parameters of Table III (x in [0, 1]), and those of Eq. (10).

    ``c_t`` and ``c_a`` are the normalised wave speeds ``c_tilde``; ``g`` and ``h`` are
    ``g_tilde`` and ``h_tilde``; ``u_scale`` is the factor with ``u1_tilde = u_scale * u1``.

    Attributes
    ----------
    c_t, c_a : float
        Torsional and axial wave speeds ``sqrt(G / rho) / L`` and ``sqrt(E / rho) / L`` [1/s].
    alpha1, beta1 : float
        ``G J / (L I_B)`` and ``E Gamma / (L M_B)``.
    alpha2, beta2 : float
        ``1 / I_B`` and ``delta / M_B``.
    g, h : float
        ``g_tilde = g / (G J)`` and ``h_tilde = h / (E Gamma)`` (times ``L`` in the
        ``"consistent"`` convention).
    gamma_t, gamma_a : float
        Distributed torsional and axial damping [1/s].
    c_b : float
        Bottom viscous damping of the friction law [N m s / rad].
    I_B : float
        Bottom-hole inertia [kg m^2].
    u_scale, u2_scale : float
        Input scalings ``u1_tilde = u_scale u1``, ``u2_tilde = u2_scale u2``.
    convention : str
        ``"paper"`` or ``"consistent"`` (see :func:`normalize`).
    friction : FrictionParameters
        The friction law of the paper's Eq. (2).
    """

    c_t: float
    c_a: float
    alpha1: float
    beta1: float
    alpha2: float
    beta2: float
    g: float
    h: float
    gamma_t: float
    gamma_a: float
    c_b: float
    I_B: float
    u_scale: float
    u2_scale: float
    convention: str
    friction: FrictionParameters

    @property
    def c(self) -> float:
        """The paper's shorthand ``c = c_tilde_t`` (Eq. (10))."""
        return self.c_t

    def as_dict(self) -> dict[str, float | str]:
        """Plain dictionary (friction flattened), JSON serialisable."""
        out: dict[str, float | str] = {}
        for key, value in asdict(self).items():
            if key == "friction":
                continue
            out[key] = value
        for key, value in asdict(self.friction).items():
            out[key] = float(value)
        return out


def normalize(
    physical: PhysicalParameters | None = None, *, convention: Convention = "paper"
) -> NormalizedParameters:
    """Compute every entry of Table III from the physical values.

    Parameters
    ----------
    physical
        Physical parameter set (Table II); defaults to the printed values.
    convention
        ``"paper"`` (the printed expressions, default) or ``"consistent"`` (derived from
        Eq. (4) under ``x -> x / L``; differs by a factor ``L`` in ``g`` and ``h``).

    Returns
    -------
    NormalizedParameters
    """
    if physical is None:
        physical = PhysicalParameters()
    if not isinstance(physical, PhysicalParameters):
        raise ParameterTypeError("physical must be a PhysicalParameters instance")
    validate.choice("convention", convention, CONVENTIONS)
    p = physical
    GJ = p.G * p.J
    EG = p.E * p.Gamma
    length_factor = p.L if convention == "consistent" else 1.0
    return NormalizedParameters(
        c_t=math.sqrt(p.G / p.rho) / p.L,
        c_a=math.sqrt(p.E / p.rho) / p.L,
        alpha1=GJ / (p.L * p.I_B),
        beta1=EG / (p.L * p.M_B),
        alpha2=1.0 / p.I_B,
        beta2=p.delta / p.M_B,
        g=p.g * length_factor / GJ,
        h=p.h * length_factor / EG,
        gamma_t=p.gamma_t,
        gamma_a=p.gamma_a,
        c_b=p.friction.c_b,
        I_B=p.I_B,
        u_scale=length_factor / GJ,
        u2_scale=length_factor / EG,
        convention=convention,
        friction=p.friction,
    )


def as_normalized(params: NormalizedParameters | None) -> NormalizedParameters:
    """``params``, or the paper's normalised set for ``None``; ``TypeError`` otherwise.

    Parameters
    ----------
    params : NormalizedParameters or None
        A parameter set, or ``None`` for the paper's.

    Returns
    -------
    NormalizedParameters
        ``params``, or :func:`normalize` ``()`` for ``None``.
    """
    if params is None:
        return normalize()
    if not isinstance(params, NormalizedParameters):
        raise ParameterTypeError("params must be NormalizedParameters (see drilltutor.normalize)")
    return params


def mu_max(gains: Gains | OperatingPoint | None = None, *,
           params: NormalizedParameters | None = None) -> float:
    """Maximum decay rate allowed by the neutral structure, the paper's Eq. (23).

    Parameters
    ----------
    gains
        The PI gains (:class:`~drilltutor.Gains` or an :class:`~drilltutor.OperatingPoint`;
        ``None``: the paper's); only ``kp`` enters.
    params
        Normalised parameters (default: the paper's, Table III).

    Returns
    -------
    float
        ``mu_max = (c / 2) log |(1 + c (g + kp)) / (1 - c (g + kp))|``; ``inf`` when
        ``c (g + kp) = 1`` (the reflection at the top vanishes).
    """
    params = as_normalized(params)
    kp = as_gains(gains).kp
    c = params.c
    a = c * (params.g + kp)
    if a == 1.0:
        return math.inf
    return 0.5 * c * math.log(abs((1.0 + a) / (1.0 - a)))


def kp_delay_bound(*, params: NormalizedParameters | None = None) -> float:
    """Largest ``kp`` robust to small delays in the loop (the paper's Section IV-C).

    Parameters
    ----------
    params
        Normalised parameters (default: the paper's, Table III).

    Returns
    -------
    float
        ``(|1 + c g| - |1 - c g|) / (2 c)``, which equals ``g`` when ``c g < 1``
        (Hale & Verduyn Lunel's condition for strong stability).
    """
    params = as_normalized(params)
    c, g = params.c, params.g
    return (abs(1.0 + c * g) - abs(1.0 - c * g)) / (2.0 * c)


def delay_robust(gains: Gains | OperatingPoint | None = None, *,
                 params: NormalizedParameters | None = None) -> bool:
    """Whether the loop is robust to small delays (the paper's Section IV-C).

    Parameters
    ----------
    gains
        The PI gains (:class:`~drilltutor.Gains` or an :class:`~drilltutor.OperatingPoint`;
        ``None``: the paper's); only ``kp`` enters.
    params
        Normalised parameters (``None``: the paper's).

    Returns
    -------
    bool
        Hale's condition ``|1 - c g| / |1 + c g| + 2 |c kp| / |1 + c g| < 1``.
    """
    params = as_normalized(params)
    kp = as_gains(gains).kp
    c, g = params.c, params.g
    return abs(1 - c * g) / abs(1 + c * g) + 2 * abs(c * kp) / abs(1 + c * g) < 1.0
