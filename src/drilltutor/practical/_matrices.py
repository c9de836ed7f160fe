"""The matrices of Theorem 2 of the paper: ``Theta_bar_N``, ``Pi_0..Pi_3`` and ``Xi_N``.

The derivation (checked against the PDE), the two S-procedure forms (``form=``), the
choice of epsilon (``which_eps=``), the torque scaling and the sector sets (``sectors=``)
are written out once, in the docstring of :mod:`drilltutor.practical`; this module builds
the matrices that text describes.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

import numpy as np
from numpy.typing import NDArray

from .. import validate
from ..errors import ParameterError, ParameterTypeError
from ..friction import T0 as torque_T0
from ..friction import T_max as torque_T_max
from ..friction import T_min as torque_T_min
from ..lmi import _gain_pair, check_form, he, order
from ..operating import Gains, OperatingPoint, as_point
from ..parameters import NormalizedParameters, normalize
from ..theorem1 import S_N, Theorem1Matrices, build_matrices, theta_N

__all__ = ["PracticalMatrices", "SECTOR_SETS", "base_matrix", "build_practical", "pi_0",
           "sector_matrices", "selectors", "theta_bar", "xi_matrix"]

SECTOR_SETS: tuple[str, ...] = ("paper", "stick", "all", "split", "piecewise")
Form = Literal["printed", "rigorous"]
Sectors = Literal["paper", "stick", "all", "split", "piecewise"]


@dataclass(frozen=True)
class PracticalMatrices:
    """Constant data of the paper's Eq. (27) for one ``(params, kp, ki, N, Omega0)``.

    Torques are stored in N m; the ``*_s`` properties are the scaled values used in the
    LMI (torque in units of ``torque_unit``, see the module docstring).

    Attributes
    ----------
    m : Theorem1Matrices
        The Theorem 1 data (``params``, ``kp``, ``ki``, ``N``).
    omega0 : float
        Target speed ``Omega0`` [rad/s].
    alpha2 : float
        ``1 / I_B`` (Table III).
    T0 : float
        Friction torque at the equilibrium ``T_nl(Omega0)`` [N m].
    t_min, t_max : float
        Sector bounds of Lemma 3 [N m].
    torque_unit : float
        Torque unit of the scaled LMI [N m].
    """

    m: Theorem1Matrices
    omega0: float
    alpha2: float
    T0: float
    t_min: float
    t_max: float
    torque_unit: float

    @property
    def n_xi(self) -> int:
        """Size of ``xi``."""
        return self.m.n_xi

    @property
    def n_bar(self) -> int:
        """Size of ``xi_bar = [xi; T_nl; 1]``."""
        return self.m.n_xi + 2

    @property
    def alpha2_s(self) -> float:
        """``alpha2`` times the torque unit."""
        return self.alpha2 * self.torque_unit

    @property
    def T0_s(self) -> float:
        """``T0`` in torque units."""
        return self.T0 / self.torque_unit

    @property
    def t_min_s(self) -> float:
        """``T_min`` in torque units."""
        return self.t_min / self.torque_unit

    @property
    def t_max_s(self) -> float:
        """``T_max`` in torque units."""
        return self.t_max / self.torque_unit


def build_practical(
    N: int,
    point: OperatingPoint | None = None,
    *,
    params: NormalizedParameters | None = None,
    t_min: float | None = None,
    t_max: float | None = None,
    torque_unit: float | None = None,
) -> PracticalMatrices:
    """Assemble the data of Theorem 2.

    Parameters
    ----------
    N
        Projection order ``>= 0``.
    point
        The operating point: reference speed ``Omega0 > 0`` [rad/s] and PI gains (``ki != 0``:
        the equilibrium of Lemma 1 must exist); ``None``: the paper's.
    params
        Normalised parameters (``None``: the paper's).
    t_min, t_max
        Sector bounds of Lemma 3 [N m]; default ``T_sb min/max(mu_cb, mu_sb)``.
        Widening them (smaller ``t_min``, larger ``t_max``) gives a bound robust to an
        uncertain friction law.
    torque_unit
        Torque unit of the LMI (default ``T_sb``); the bound does not depend on it.

    Returns
    -------
    PracticalMatrices
    """
    pt = as_point(point)
    kp, ki, omega0 = pt.kp, pt.ki, pt.omega0
    if params is None:
        params = normalize()
    if not isinstance(params, NormalizedParameters):
        raise ParameterTypeError("params must be NormalizedParameters (see drilltutor.normalize)")
    kp, ki = _gain_pair(kp, ki, need_equilibrium=True)
    N = order(N)
    omega0 = validate.positive("omega0", omega0)
    fr = params.friction
    t_min = torque_T_min(friction=fr) if t_min is None else validate.nonnegative("t_min", t_min)
    t_max = torque_T_max(friction=fr) if t_max is None else validate.finite("t_max", t_max)
    if t_max <= 0 or t_max < t_min:
        raise ParameterError(f"t_max must be > 0 and >= t_min = {t_min:g}, got {t_max:g}")
    unit = fr.T_sb if torque_unit is None else validate.positive("torque_unit", torque_unit)
    m = build_matrices(N, Gains(kp, ki), params=params)
    return PracticalMatrices(
        m=m, omega0=omega0, alpha2=params.alpha2, T0=torque_T0(omega0, friction=fr),
        t_min=float(t_min), t_max=float(t_max), torque_unit=float(unit),
    )


def selectors(pm: PracticalMatrices) -> dict[str, NDArray[np.float64]]:
    """Row selectors of Theorem 2 on ``xi_bar`` (``pi_1, pi_2, pi_3``, ``F~``, ``E``).

    ``F_m1 = pi_2`` (selects ``T_nl``), ``F_m2 = pi_3`` (selects the constant 1); ``E``
    embeds ``xi`` (``xi = E xi_bar``); ``e1`` is the first unit vector of ``R^{n_Z}``.

    Parameters
    ----------
    pm
        Data of Theorem 2 (:class:`PracticalMatrices`).

    Returns
    -------
    dict of numpy arrays
    """
    n, nb = pm.n_xi, pm.n_bar
    pi1 = np.zeros((1, nb))
    pi1[0, 0] = 1.0
    pi2 = np.zeros((1, nb))
    pi2[0, n] = 1.0
    pi3 = np.zeros((1, nb))
    pi3[0, n + 1] = 1.0
    E = np.hstack([np.eye(n), np.zeros((n, 2))])
    Ft = np.hstack([pm.m.F_N, np.zeros((pm.m.n_Z, 2))])
    e1 = np.zeros((pm.m.n_Z, 1))
    e1[0, 0] = 1.0
    return {"pi1": pi1, "pi2": pi2, "pi3": pi3, "E": E, "F_tilde": Ft, "e1": e1}


def theta_bar(pm: PracticalMatrices, P, S1, S2, R1, R2, Q):
    """``Theta_bar_N = diag(Theta_N, 0_2) - alpha2 He((F_m1 - T0 F_m2)^T e1^T P F~)`` (scaled).

    Parameters
    ----------
    pm
        Data of Theorem 2 (:class:`PracticalMatrices`).
    P, S1, S2, R1, R2, Q
        Theorem 1's decision variables, passed to
        :func:`drilltutor.theorem1.theta_N` for the ``diag(Theta_N, 0_2)`` part; ``P`` also
        builds the torque term.

    Returns
    -------
    ``n_bar x n_bar`` matrix.
    """
    sel = selectors(pm)
    E, Ft = sel["E"], sel["F_tilde"]
    r = sel["pi2"] - pm.T0_s * sel["pi3"]  # (1, n_bar): T_nl - T0
    base = E.T @ theta_N(pm.m, P, S1, S2, R1, R2, Q) @ E
    row = P[0:1, :] @ Ft  # e1^T P F~
    return base - pm.alpha2_s * he(r.T @ row)


def pi_0(pm: PracticalMatrices, P, S1, S2, v_max):
    """``Pi_0 = V_max F_m2^T F_m2 - F~^T (P_N + S_N) F~``.

    Parameters
    ----------
    pm
        Data of Theorem 2 (:class:`PracticalMatrices`).
    P, S1, S2
        ``P_N`` and the entries of ``S = diag(S1, S2)``; together they form the
        level-set matrix ``P_N + S_N``.
    v_max
        The level ``V_max``.

    Returns
    -------
    ``n_bar x n_bar`` matrix.
    """
    sel = selectors(pm)
    Ft, pi3 = sel["F_tilde"], sel["pi3"]
    return v_max * (pi3.T @ pi3) - Ft.T @ (P + S_N(pm.m, S1, S2)) @ Ft


def sector_matrices(pm: PracticalMatrices, sectors: Sectors = "paper") -> dict[str, NDArray]:
    """The sector conditions of one-region sets as quadratic forms (see the module docstring).

    Parameters
    ----------
    pm
        Data of Theorem 2.
    sectors
        ``"paper"``, ``"stick"`` or ``"all"`` (region-based sets: :func:`sector_regions`).

    Returns
    -------
    dict
        ``{"Pi_1": ..., ...}``: ``xi_bar^T Pi xi_bar <= 0`` holds on every state.
    """
    if sectors in ("split", "piecewise"):
        raise ParameterError(f"sectors={sectors!r} is region based: use sector_regions")
    return _sector_matrices(pm, sectors)


def _sector_matrices(pm: PracticalMatrices, sectors: str) -> dict[str, NDArray]:
    """Quadratic forms of the sector conditions (``xi_bar^T Pi xi_bar <= 0`` holds), scaled.

    ``"paper"``: ``Pi_1, Pi_2, Pi_3`` of Theorem 2.  ``"stick"``: ``Pi_1, Pi_3`` and
    ``Pi_4 = -He(theta^T (T - T_min))``, ``Pi_5 = -He(theta^T (T + T_min))`` with
    ``theta = pi_1 + Omega0 pi_3``, which stay true during a stick phase.
    """
    validate.choice("sectors", sectors, SECTOR_SETS)
    sel = selectors(pm)
    pi1, pi2, pi3 = sel["pi1"], sel["pi2"], sel["pi3"]
    theta = pi1 + pm.omega0 * pi3
    out = {"Pi_1": pi2.T @ pi2 - pm.t_max_s**2 * (pi3.T @ pi3)}
    if sectors in ("paper", "all", "split"):
        out["Pi_2"] = pm.t_min_s**2 * (pi3.T @ pi3) - pi2.T @ pi2
    out["Pi_3"] = -he(theta.T @ pi2)
    if sectors in ("stick", "all", "split"):
        out["Pi_4"] = -he(theta.T @ (pi2 - pm.t_min_s * pi3))
        out["Pi_5"] = -he(theta.T @ (pi2 + pm.t_min_s * pi3))
    return out


def base_matrix(pm: PracticalMatrices, P, S1, S2, R1, R2, Q, tau0, v_max, *,
                form: Form = "rigorous"):
    """``xi_matrix`` without sector terms: ``Theta_bar - tau0 Pi_0`` (printed) or
    ``Theta_bar + tau0 F~^T P F~ - tau0 V_max F_m2^T F_m2`` (rigorous: bounds
    ``V' + tau0 (V - V_max)``).

    Parameters
    ----------
    pm
        Data of Theorem 2 (:class:`PracticalMatrices`).
    P, S1, S2, R1, R2, Q
        The decision variables, as in :func:`theta_bar`; in the
        rigorous form ``P`` alone also scales the ``tau0`` term.
    tau0
        Decay rate of the S-procedure of Theorem 2.
    v_max
        The level ``V_max``.
    form
        ``"rigorous"`` or ``"printed"``.

    Returns
    -------
    ``n_bar x n_bar`` matrix.
    """
    check_form(form)
    sel = selectors(pm)
    Ft, pi3 = sel["F_tilde"], sel["pi3"]
    out = theta_bar(pm, P, S1, S2, R1, R2, Q)
    if form == "printed":
        return out - tau0 * pi_0(pm, P, S1, S2, v_max)
    return out + tau0 * (Ft.T @ P @ Ft) - (tau0 * v_max) * (pi3.T @ pi3)


def xi_matrix(pm: PracticalMatrices, v, *, form: Form = "rigorous",
              sectors: Sectors = "paper"):
    """The matrix that must be negative definite: printed ``Xi_N`` or the rigorous one.

    Parameters
    ----------
    pm
        Data of Theorem 2.
    v
        The decision variables (:class:`drilltutor.practical.PracticalVariables`, or any
        object with ``P, S1, S2, R1, R2, Q, tau0, taus, v_max``); ``taus`` are the
        multipliers of :func:`sector_matrices` in order.
    form, sectors
        As in :class:`drilltutor.practical.BoundOptions`.

    Returns
    -------
    numpy array (or cvxpy expression)
    """
    taus = v.taus
    out = base_matrix(pm, v.P, v.S1, v.S2, v.R1, v.R2, v.Q, v.tau0, v.v_max, form=form)
    pis = list(sector_matrices(pm, sectors).values())
    if len(taus) != len(pis):
        raise ParameterError(f"taus must have {len(pis)} entries for sectors={sectors!r}")
    for tau, Pi in zip(taus, pis, strict=True):
        out = out - tau * Pi
    return out
