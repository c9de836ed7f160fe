"""Theorem 2 (theo:practical): the practical-stability (stick-slip) bound ``X_bound``.

Derivation (checked against the PDE, not copied)
------------------------------------------------
Around the equilibrium of lem:equilibirum (``0 = -alpha1 phi_x^inf(1) - alpha2 (c_b Omega0
+ T0)``) the bit equation of eq:problemNonLin reads

    z1~' = -alpha1 phi_x~(1) - alpha2 c_b z1~ - alpha2 (T_nl(z1~ + Omega0) - T0),

so ``dZ_N/dt = D_N xi - alpha2 (T_nl - T0) e1`` and, with the extended state
``xi_bar = [xi; T_nl; 1]``, ``T_nl - T0 = (F_m1 - T0 F_m2) xi_bar`` and
``Z_N = F~ xi_bar``; the extra term of ``2 Z_N'^T P_N Z_N`` is
``-alpha2 xi_bar^T He((F_m1 - T0 F_m2)^T e1^T P_N F~) xi_bar``: the printed
``Theta_bar_N`` is right.  ``Pi_1, Pi_2, Pi_3`` encode the three inequalities of
lem:sectorsConditions exactly as printed (``xi_bar^T Pi_1 xi_bar = T^2 - T_max^2``,
``xi_bar^T Pi_2 xi_bar = T_min^2 - T^2``, ``xi_bar^T Pi_3 xi_bar = -2 (z1~ + Omega0) T``)
and ``xi_bar^T Pi_0 xi_bar = V_max - Z_N^T (P_N + S_N) Z_N``.

Two forms of the S-procedure (``form=``)
----------------------------------------
``"printed"``
    ``Xi_N = Theta_bar - tau0 Pi_0 - sum tau_i Pi_i < 0`` and ``P_N + S_N > 0``.  It proves
    ``V' < 0`` on ``{Z_N^T (P_N + S_N) Z_N >= V_max}``.  Since ``V >= Z_N^T (P_N + S_N) Z_N``
    (Bessel), that set is a *subset* of ``{V >= V_max}``: the wrong inclusion, so the
    invariance of ``{V <= V_max}`` claimed in the proof does not follow (errata).
``"rigorous"``
    ``V' + tau0 (V - V_max) <= 0`` on the sector set.  Writing
    ``V = Z^T P Z + int chi^T W(x) chi``, ``W(x) = diag(S1 + x R1, S2 + (1 - x) R2)``, the
    integral term of ``V' + tau0 V`` is ``-int chi^T (c R + (gamma_t / 2) U(x) - tau0 W(x))
    chi``; if ``Gamma_x(tau0 / 2) = c R + (gamma_t/2) U(x) - tau0 W(x) - Q >= 0`` at
    ``x = 0, 1`` (affine in ``x``), Bessel bounds it by ``-sum (2k+1) X_k^T Q X_k``, which
    ``Theta_N`` already contains.  Hence
    ``V' + tau0 (V - V_max) <= xi_bar^T (Theta_bar + tau0 F~^T P F~ - tau0 V_max
    F_m2^T F_m2) xi_bar`` and the LMI is
    ``Theta_bar + tau0 F~^T P F~ - tau0 V_max F_m2^T F_m2 - sum tau_i Pi_i < 0``.  Then
    ``(V - V_max)^+`` decays like ``exp(-tau0 t)``: ``{V <= V_max}`` is invariant and
    attractive.  (The printed ``Xi_N`` is the same matrix with ``P + S_N`` in place of
    ``P``; the ``S_N`` part is what the wrong inclusion buys.)

Which epsilon (``which_eps=``)
------------------------------
``"printed"``
    step 4 of the paper: maximise ``eps_P`` with ``P_N + S_N >= diag(eps_P, 0)``.  This gives
    ``V >= eps_P z1~^2``: ``sqrt(V_max / eps_P)`` bounds ``|z1~|`` only.
``"eps1"``
    the constant of eq:epsilon1 (``P_N + S_N >= eps1 diag(I_2, I_N / 2)``,
    ``S >= eps1 I_2 / 2``), which gives ``V >= eps1 ||X~||_H^2``: a bound on ``||X~||_H``.

Both ``eps`` are recomputed from the returned matrices (they are explicit functions of
``P_N + S_N`` and ``S``) and reported whatever was maximised.

Torque scaling
--------------
The torque enters ``xi_bar`` in N m (``~1e4``) next to states of order 1.  With
``xi_bar = D xi_bar_s``, ``D = diag(I, T_u, 1)`` and ``T_s = T / T_u``, every quadratic form
obeys ``xi_bar^T M xi_bar = xi_bar_s^T (D M D) xi_bar_s``; ``D Theta_bar(alpha2, T0) D =
Theta_bar(alpha2 T_u, T0 / T_u)``, ``D Pi_1 D = T_u^2 Pi_1(T_max / T_u)``,
``D Pi_2 D = T_u^2 Pi_2(T_min / T_u)``, ``D Pi_3 D = T_u Pi_3`` and ``D Pi_0 D = Pi_0``.
Congruence keeps definiteness and the positive factors are absorbed in ``tau_1..tau_3``,
so the feasible ``(P, S, R, Q, tau0)`` and hence ``X_bound`` do not depend on ``T_u``;
only the conditioning does (``torque_unit`` defaults to ``T_sb``).

Sector sets (``sectors=``)
--------------------------
``"paper"``: ``Pi_1, Pi_2, Pi_3``.  During a stick phase (``theta = 0``) the applied
friction is any value in ``[-T_sb mu_sb, T_sb mu_sb]`` and ``T_min^2 <= T^2`` fails when
the driving torque is small.  ``"stick"``: ``Pi_1``, ``Pi_3`` and
``theta (T - T_min) >= 0``, ``theta (T + T_min) >= 0``, which hold for every ``theta != 0``
of eq:torque *and* for ``theta = 0`` with any stick torque: a bound valid for the true
(set-valued) dynamics.  ``"all"``: both.  Region-based (:func:`sector_regions`, one set of
multipliers per region, the same Lyapunov functional): ``"split"`` (slipping states with all
five conditions; stuck states with ``theta = 0`` and the torque balance ``z1~' = 0`` as
equalities, Finsler) and ``"piecewise"`` (the friction law region by region: chord and
parallel tangent of the convex ``T_nl`` on each interval of ``theta``).  For the paper's
data the three stick-valid sets give the same ``X_bound``: the certificate is tight at a
stuck state holding ``T_sb mu_sb`` (:func:`stick_gap`).
"""

from __future__ import annotations

import math
import warnings
from collections.abc import Sequence
from concurrent.futures import Executor
from dataclasses import dataclass, field
from typing import Any, Literal

import cvxpy as cp
import numpy as np
from numpy.typing import NDArray
from scipy.optimize import minimize_scalar

from .friction import T0 as torque_T0
from .friction import T_max as torque_T_max
from .friction import T_min as torque_T_min
from .legendre import check_order
from .parameters import NormalizedParameters, check_finite, check_gains, mu_max, normalize
from .theorem1 import S_N, Theorem1Matrices, build_matrices, gamma_extra, he, theta_N

__all__ = [
    "FORMS",
    "EPS_CHOICES",
    "SECTOR_SETS",
    "TAU0_SEARCHES",
    "PracticalMatrices",
    "PracticalBound",
    "BoundCurve",
    "build_practical",
    "selectors",
    "theta_bar",
    "pi_0",
    "sector_matrices",
    "xi_matrix",
    "gamma_mu",
    "W_matrix",
    "eps_values",
    "verify_certificate",
    "solve_practical",
    "practical_bound",
    "bound_curve",
    "BOUND_CURVE_PARAMETERS",
    "Certificate",
    "stick_gap",
    "SectorCheck",
    "sector_residuals",
    "sector_check",
    "attractor",
    "compare_with_simulation",
    "xbound_order_data",
    "energy_data",
    "typo_study",
    "Region",
    "DEFAULT_BREAKPOINTS",
    "sector_regions",
    "region_matrix",
    "base_matrix",
    "FIGURES",
    "figure_data",
]

FORMS: tuple[str, ...] = ("printed", "rigorous")
EPS_CHOICES: tuple[str, ...] = ("printed", "eps1")
SECTOR_SETS: tuple[str, ...] = ("paper", "stick", "all", "split", "piecewise")
TAU0_SEARCHES: tuple[str, ...] = ("paper", "optimal")
BOUND_CURVE_PARAMETERS: tuple[str, ...] = ("ki", "kp", "omega0", "N", "tau0")

Form = Literal["printed", "rigorous"]
WhichEps = Literal["printed", "eps1"]
Sectors = Literal["paper", "stick", "all", "split", "piecewise"]


def _choice(name: str, value: str, allowed: tuple[str, ...]) -> str:
    if value not in allowed:
        raise ValueError(f"{name} must be one of {allowed}, got {value!r}")
    return value


def _positive(name: str, value: float) -> float:
    value = check_finite(name, value)
    if value <= 0:
        raise ValueError(f"{name} must be > 0, got {value}")
    return value


@dataclass(frozen=True)
class PracticalMatrices:
    """Constant data of eq:LMIpractical for one ``(params, kp, ki, N, Omega0)``.

    Torques are stored in N m; the ``*_s`` properties are the scaled values used in the
    LMI (torque in units of ``torque_unit``, see the module docstring).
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
        return self.m.n_xi

    @property
    def n_bar(self) -> int:
        """Size of ``xi_bar = [xi; T_nl; 1]``."""
        return self.m.n_xi + 2

    @property
    def alpha2_s(self) -> float:
        return self.alpha2 * self.torque_unit

    @property
    def T0_s(self) -> float:
        return self.T0 / self.torque_unit

    @property
    def t_min_s(self) -> float:
        return self.t_min / self.torque_unit

    @property
    def t_max_s(self) -> float:
        return self.t_max / self.torque_unit


def build_practical(
    params: NormalizedParameters | None,
    kp: float,
    ki: float,
    N: int,
    omega0: float,
    *,
    t_min: float | None = None,
    t_max: float | None = None,
    torque_unit: float | None = None,
) -> PracticalMatrices:
    """Assemble the data of theo:practical.

    Parameters
    ----------
    params
        Normalised parameters (``None``: the paper's).
    kp, ki
        PI gains (``ki != 0``: the equilibrium of lem:equilibirum must exist).
    N
        Projection order ``>= 0``.
    omega0
        Reference speed ``Omega0 > 0`` [rad/s].
    t_min, t_max
        Sector bounds of lem:sectorsConditions [N m]; default ``T_sb min/max(mu_cb, mu_sb)``.
        Widening them (smaller ``t_min``, larger ``t_max``) gives a bound robust to an
        uncertain friction law.
    torque_unit
        Torque unit of the LMI (default ``T_sb``); the bound does not depend on it.
    """
    if params is None:
        params = normalize()
    if not isinstance(params, NormalizedParameters):
        raise TypeError("params must be NormalizedParameters (see drilltutor.normalize)")
    kp, ki = check_gains(kp, ki, need_equilibrium=True)
    N = check_order(N)
    omega0 = _positive("omega0", omega0)
    fr = params.friction
    t_min = torque_T_min(fr) if t_min is None else check_finite("t_min", t_min)
    t_max = torque_T_max(fr) if t_max is None else check_finite("t_max", t_max)
    if t_min < 0:
        raise ValueError(f"t_min must be >= 0, got {t_min}")
    if t_max <= 0 or t_max < t_min:
        raise ValueError(f"t_max must be > 0 and >= t_min = {t_min}, got {t_max}")
    unit = fr.T_sb if torque_unit is None else _positive("torque_unit", torque_unit)
    m = build_matrices(params, kp, ki, N)
    return PracticalMatrices(
        m=m, omega0=omega0, alpha2=params.alpha2, T0=torque_T0(omega0, fr),
        t_min=float(t_min), t_max=float(t_max), torque_unit=float(unit),
    )


def selectors(pm: PracticalMatrices) -> dict[str, NDArray[np.float64]]:
    """Row selectors of theo:practical on ``xi_bar`` (``pi_1, pi_2, pi_3``, ``F~``, ``E``).

    ``F_m1 = pi_2`` (selects ``T_nl``), ``F_m2 = pi_3`` (selects the constant 1); ``E``
    embeds ``xi`` (``xi = E xi_bar``); ``e1`` is the first unit vector of ``R^{n_Z}``.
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
    """``Theta_bar_N = diag(Theta_N, 0_2) - alpha2 He((F_m1 - T0 F_m2)^T e1^T P F~)`` (scaled)."""
    sel = selectors(pm)
    E, Ft = sel["E"], sel["F_tilde"]
    r = sel["pi2"] - pm.T0_s * sel["pi3"]  # (1, n_bar): T_nl - T0
    base = E.T @ theta_N(pm.m, P, S1, S2, R1, R2, Q) @ E
    row = P[0:1, :] @ Ft  # e1^T P F~
    return base - pm.alpha2_s * he(r.T @ row)


def pi_0(pm: PracticalMatrices, P, S1, S2, v_max):
    """``Pi_0 = V_max F_m2^T F_m2 - F~^T (P_N + S_N) F~``."""
    sel = selectors(pm)
    Ft, pi3 = sel["F_tilde"], sel["pi3"]
    return v_max * (pi3.T @ pi3) - Ft.T @ (P + S_N(pm.m, S1, S2)) @ Ft


def sector_matrices(pm: PracticalMatrices, sectors: Sectors = "paper") -> dict[str, NDArray]:
    if sectors in ("split", "piecewise"):
        raise ValueError(f"sectors={sectors!r} is region based: use sector_regions")
    return _sector_matrices(pm, sectors)


def _sector_matrices(pm: PracticalMatrices, sectors: str) -> dict[str, NDArray]:
    """Quadratic forms of the sector conditions (``xi_bar^T Pi xi_bar <= 0`` holds), scaled.

    ``"paper"``: ``Pi_1, Pi_2, Pi_3`` of theo:practical.  ``"stick"``: ``Pi_1, Pi_3`` and
    ``Pi_4 = -He(theta^T (T - T_min))``, ``Pi_5 = -He(theta^T (T + T_min))`` with
    ``theta = pi_1 + Omega0 pi_3``, which stay true during a stick phase.
    """
    _choice("sectors", sectors, SECTOR_SETS)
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


def W_matrix(S1, S2, R1, R2, x: float):
    """``W(x) = diag(S1 + x R1, S2 + (1 - x) R2)``, the weight of the integral term of eq:lyap."""
    e11 = np.array([[1.0, 0.0], [0.0, 0.0]])
    e22 = np.array([[0.0, 0.0], [0.0, 1.0]])
    return (S1 + x * R1) * e11 + (S2 + (1.0 - x) * R2) * e22


def gamma_mu(m: Theorem1Matrices, S1, S2, R1, R2, Q, mu, x: float):
    """``Gamma_x(mu) = c R + (gamma_t / 2) U(x) - 2 mu W(x) - Q`` (rigorous decay-rate form)."""
    return gamma_extra(m, S1, S2, R1, R2, Q, x) - 2 * mu * W_matrix(S1, S2, R1, R2, x)


def base_matrix(pm: PracticalMatrices, P, S1, S2, R1, R2, Q, tau0, v_max, *,
                form: Form = "printed"):
    """``xi_matrix`` without sector terms: ``Theta_bar - tau0 Pi_0`` (printed) or
    ``Theta_bar + tau0 F~^T P F~ - tau0 V_max F_m2^T F_m2`` (rigorous: bounds
    ``V' + tau0 (V - V_max)``)."""
    _choice("form", form, FORMS)
    sel = selectors(pm)
    Ft, pi3 = sel["F_tilde"], sel["pi3"]
    out = theta_bar(pm, P, S1, S2, R1, R2, Q)
    if form == "printed":
        return out - tau0 * pi_0(pm, P, S1, S2, v_max)
    return out + tau0 * (Ft.T @ P @ Ft) - (tau0 * v_max) * (pi3.T @ pi3)


def xi_matrix(
    pm: PracticalMatrices, P, S1, S2, R1, R2, Q, tau0, taus: Sequence, v_max,
    *, form: Form = "printed", sectors: Sectors = "paper",
):
    """The matrix that must be negative definite: printed ``Xi_N`` or the rigorous one.

    ``taus`` are the multipliers of :func:`sector_matrices` in order.
    """
    out = base_matrix(pm, P, S1, S2, R1, R2, Q, tau0, v_max, form=form)
    pis = list(sector_matrices(pm, sectors).values())
    if len(taus) != len(pis):
        raise ValueError(f"taus must have {len(pis)} entries for sectors={sectors!r}")
    for tau, Pi in zip(taus, pis, strict=True):
        out = out - tau * Pi
    return out


@dataclass(frozen=True)
class Region:
    """A set of states with the quadratic forms known to be ``>= 0`` on it.

    ``forms``: matrices ``C`` with ``xi_bar^T C xi_bar >= 0`` on the region (nonnegative
    multipliers); ``equality``: a row ``r`` with ``r xi_bar = 0`` on the region (a free
    multiplier vector, Finsler's lemma).  The S-procedure asks, for every region,
    ``M + sum tau_i C_i + He(r^T lambda) < 0`` with the *same* Lyapunov variables in ``M``.
    """

    name: str
    forms: tuple[NDArray[np.float64], ...]
    equality: NDArray[np.float64] | None = None


DEFAULT_BREAKPOINTS: tuple[float, ...] = (0.25, 0.5, 1.0, 2.0, 4.0, 8.0, 16.0)


def _affine_row(pm: PracticalMatrices, c_theta: float, c_T: float, c_1: float) -> NDArray:
    """Row of ``c_theta theta + c_T T + c_1`` on ``xi_bar`` (``T`` in N m), unit max entry."""
    sel = selectors(pm)
    row = (c_theta * (sel["pi1"] + pm.omega0 * sel["pi3"]) + c_T * pm.torque_unit * sel["pi2"]
           + c_1 * sel["pi3"])
    return row / np.max(np.abs(row))


def _products(pm: PracticalMatrices, rows: Sequence[NDArray]) -> tuple[NDArray, ...]:
    """All ``l_i * 1`` and ``l_i * l_j`` (i < j) as quadratic forms, for rows ``l >= 0``."""
    pi3 = selectors(pm)["pi3"]
    out = [0.5 * he(r.T @ pi3) for r in rows]
    for i in range(len(rows)):
        for j in range(i + 1, len(rows)):
            out.append(0.5 * he(rows[i].T @ rows[j]))
    return tuple(out)


def _interval_lines(fr, a: float, b: float) -> tuple[tuple[float, float], tuple[float, float]]:
    """Lines ``(value at a, slope)`` below and above ``T_nl`` on ``[a, b]`` (``0 <= a < b``).

    ``T_nl`` is convex on ``theta > 0`` when ``mu_sb > mu_cb`` (concave if ``<``): the chord
    lies above (below) it and the tangent parallel to the chord below (above).
    """
    def f(t):
        return fr.T_sb * (fr.mu_cb + (fr.mu_sb - fr.mu_cb) * math.exp(-fr.gamma_b * t))

    fa, fb = f(a), f(b)
    s = (fb - fa) / (b - a)
    k = fr.T_sb * (fr.mu_sb - fr.mu_cb) * fr.gamma_b  # f'(t) = -k exp(-gamma_b t)
    if k == 0 or s == 0:
        return (fa, 0.0), (fa, 0.0)
    t_star = min(max(-math.log(-s / k) / fr.gamma_b, a), b)
    tangent = (f(t_star) + s * (a - t_star), s)
    chord = (fa, s)
    return (tangent, chord) if k > 0 else (chord, tangent)


def _stuck_region(pm: PracticalMatrices) -> Region:
    """``theta = 0`` held on a time interval: then ``z1~' = 0`` too, which fixes the stick
    torque by ``-alpha1 phi_x~(1) - alpha2 c_b z1~ - alpha2 (T - T0) = 0``, and
    ``|T| <= T_sb mu_sb``.  (Isolated crossings of 0 have measure zero in time.)"""
    fr = pm.m.params.friction
    ts = fr.T_sb * fr.mu_sb
    rows = [_affine_row(pm, 0.0, -1.0, ts), _affine_row(pm, 0.0, 1.0, ts)]
    zdot = np.concatenate([pm.m.D_N[0], [-pm.alpha2_s, pm.alpha2 * pm.T0]])[None, :]
    eq = np.vstack([_affine_row(pm, 1.0, 0.0, 0.0), zdot / np.max(np.abs(zdot))])
    return Region("stuck (theta = 0)", _products(pm, rows), equality=eq)


def sector_regions(
    pm: PracticalMatrices, sectors: Sectors = "paper",
    breakpoints: Sequence[float] | None = None,
) -> tuple[Region, ...]:
    """The regions of the S-procedure.

    ``"paper"``, ``"stick"``, ``"all"``: one region (every state) with ``C = -Pi`` of
    :func:`sector_matrices`.  ``"split"``: slipping states (``theta != 0``, where all of
    ``Pi_1 .. Pi_5`` hold) and the stick region (below).  ``"piecewise"``: the friction
    law itself, region by region:
    ``theta`` in ``[b_j, b_(j+1)]`` (and ``[b_K, inf)``) with ``T`` between the chord and
    the parallel tangent of ``T_nl`` there; the mirror images for ``theta < 0``; and the
    stick region: ``theta = 0`` and ``z1~' = 0`` (equalities, the torque balances the
    string) with ``|T| <= T_sb mu_sb``.  Each region uses every
    product of its affine inequalities.  Valid for the set-valued dynamics by construction.
    """
    _choice("sectors", sectors, SECTOR_SETS)
    if sectors == "split":
        forms = tuple(-Pi for Pi in _sector_matrices(pm, "split").values())
        return (Region("slipping (theta != 0)", forms), _stuck_region(pm))
    if sectors != "piecewise":
        return (Region("all states", tuple(-Pi for Pi in sector_matrices(pm, sectors).values())),)
    fr = pm.m.params.friction
    bps = DEFAULT_BREAKPOINTS if breakpoints is None else tuple(float(b) for b in breakpoints)
    if not bps or any((not math.isfinite(b)) or b <= 0 for b in bps):
        raise ValueError("breakpoints must be finite and > 0")
    bps = (0.0,) + tuple(sorted(set(bps) | {pm.omega0}))
    f_inf = fr.T_sb * fr.mu_cb
    regions = []
    for sign, label in ((1.0, "theta>0"), (-1.0, "theta<0")):
        for j in range(len(bps)):
            a = bps[j]
            if j + 1 < len(bps):
                b = bps[j + 1]
                (l0, ls), (u0, us) = _interval_lines(fr, a, b)
                # in terms of s = sign theta, U = sign T:  s - a, b - s, U - L(s), U(s) - U
                lin = [(1.0, 0.0, -a), (-1.0, 0.0, b), (-ls, 1.0, -(l0 - ls * a)),
                       (us, -1.0, u0 - us * a)]
                name = f"{label} in [{a:g}, {b:g}]"
            else:
                fa = fr.T_sb * (fr.mu_cb + (fr.mu_sb - fr.mu_cb) * math.exp(-fr.gamma_b * a))
                lo, hi = min(fa, f_inf), max(fa, f_inf)
                lin = [(1.0, 0.0, -a), (0.0, 1.0, -lo), (0.0, -1.0, hi)]
                name = f"{label} >= {a:g}"
            rows = [_affine_row(pm, sign * ct, sign * cT, c1) for ct, cT, c1 in lin]
            regions.append(Region(name, _products(pm, rows)))
    regions.append(_stuck_region(pm))
    return tuple(regions)


def region_matrix(base, region: Region, taus: Sequence, lam=None):
    """``M + sum tau_i C_i + He(r^T lambda)`` for one region (numpy or cvxpy)."""
    out = base
    for tau, C in zip(taus, region.forms, strict=True):
        out = out + tau * C
    if region.equality is not None and lam is not None:
        out = out + region.equality.T @ lam + lam.T @ region.equality
    return out


def _eps_weights(m: Theorem1Matrices) -> NDArray[np.float64]:
    """Diagonal of ``diag(I_2, (1/2) I_N)`` (eq:epsilon1)."""
    w = np.ones(m.n_Z)
    for k in range(m.N + 1):
        w[2 + 2 * k : 4 + 2 * k] = 0.5 * (2 * k + 1)
    return w


def eps_values(m: Theorem1Matrices, P: NDArray, S1: float, S2: float) -> dict[str, float]:
    """Largest ``eps_P`` and ``eps_1`` certified by numeric ``P_N, S``.

    ``eps_P = max{e : P_N + S_N >= diag(e, 0)}`` (Schur complement on the ``z1`` entry) and
    ``eps_1 = max{e : P_N + S_N >= e diag(I_2, I_N / 2), S >= e I_2 / 2}`` (eq:epsilon1).
    Non-positive values mean no bound.
    """
    M = np.asarray(P, dtype=float) + S_N(m, S1, S2)
    M = 0.5 * (M + M.T)
    M22 = M[1:, 1:]
    if np.linalg.eigvalsh(M22)[0] <= 0:
        eps_p = -math.inf
    else:
        eps_p = float(M[0, 0] - M[0, 1:] @ np.linalg.solve(M22, M[1:, 0]))
    d = 1.0 / np.sqrt(_eps_weights(m))
    lam = float(np.linalg.eigvalsh(d[:, None] * M * d[None, :])[0])
    eps_1 = min(lam, 2.0 * min(S1, S2))
    return {"eps_P": eps_p, "eps_1": float(eps_1)}


@dataclass(frozen=True)
class Certificate:
    """Numeric decision variables of one solve (``R`` and ``tau`` clipped at 0)."""

    P: NDArray[np.float64]
    S1: float
    S2: float
    R1: float
    R2: float
    Q: NDArray[np.float64]
    taus: tuple[float, ...]
    tau0: float
    v_max: float
    lambdas: tuple = ()


def verify_certificate(
    pm: PracticalMatrices, cert: Certificate, *, form: Form, sectors: Sectors,
    breakpoints: Sequence[float] | None = None,
) -> dict[str, float]:
    """Eigenvalue margins of every condition, recomputed with numpy (positive = holds).

    Keys: ``Xi`` (``-lambda_max``), ``P+S_N`` (printed form), ``S``, ``Q``, ``Gamma_0``,
    ``Gamma_1`` (eq:extraCondition, or ``Gamma_x(tau0/2)`` in the rigorous form).
    """
    m = pm.m
    c = cert
    base = base_matrix(pm, c.P, c.S1, c.S2, c.R1, c.R2, c.Q, c.tau0, c.v_max, form=form)
    regions = sector_regions(pm, sectors, breakpoints)
    out = {}
    k = 0
    for i, reg in enumerate(regions):
        n = len(reg.forms)
        lam = c.lambdas[i] if c.lambdas else None
        X = region_matrix(base, reg, c.taus[k : k + n], lam)
        k += n
        key = "Xi" if len(regions) == 1 else f"Xi[{reg.name}]"
        out[key] = float(-np.linalg.eigvalsh(0.5 * (X + X.T))[-1])
    mu = 0.0 if form == "printed" else 0.5 * c.tau0
    if form == "printed":
        M = c.P + S_N(m, c.S1, c.S2)
        out["P+S_N"] = float(np.linalg.eigvalsh(0.5 * (M + M.T))[0])
    out["S"] = float(min(c.S1, c.S2))
    out["Q"] = float(np.linalg.eigvalsh(c.Q)[0])
    for x in (0.0, 1.0):
        G = gamma_mu(m, c.S1, c.S2, c.R1, c.R2, c.Q, mu, x)
        out[f"Gamma_{int(x)}"] = float(np.linalg.eigvalsh(0.5 * (G + G.T))[0])
    return out


@dataclass(frozen=True)
class PracticalBound:
    """Result of :func:`practical_bound`.

    ``X_bound = sqrt(V_max / eps)`` with the ``eps`` chosen by ``which_eps``, recomputed
    from the verified matrices; ``x_bound_z1 = sqrt(V_max / eps_P)`` bounds ``|z1~|`` and
    ``x_bound_H = sqrt(V_max / eps_1)`` bounds ``||X~||_H``.  ``inf`` when not feasible.
    ``stick_gap`` (:func:`stick_gap`) ``<= 0`` means the certificate's inequality also holds
    at every stuck state (theta = 0, any stick torque); ``nan`` when not feasible.
    """

    X_bound: float
    x_bound_z1: float
    x_bound_H: float
    tau0: float
    verdict: str
    status: str
    margins: dict[str, float]
    eps_P: float
    eps_1: float
    taus: tuple[float, ...]
    v_max: float
    N: int
    kp: float
    ki: float
    omega0: float
    form: str
    which_eps: str
    sectors: str
    tau0_search: str
    t_min: float
    t_max: float
    n_solves: int = 0
    stick_gap: float = math.nan
    tau0_trace: tuple[tuple[float, float], ...] = field(default=(), repr=False)

    def as_dict(self) -> dict[str, Any]:
        """JSON-friendly dictionary (trace omitted)."""
        out = {k: getattr(self, k) for k in self.__dataclass_fields__ if k != "tau0_trace"}
        out["margins"] = dict(self.margins)
        out["taus"] = list(self.taus)
        return out


def _bound_from_eps(v_max: float, eps: float) -> float:
    return math.sqrt(v_max / eps) if eps > 0 and math.isfinite(eps) else math.inf


class _PracticalLMI:
    """One cvxpy problem per configuration, re-solved for many ``tau0`` (DPP parameter)."""

    def __init__(self, pm: PracticalMatrices, form: str, which_eps: str, sectors: str,
                 v_max: float, margin: float,
                 breakpoints: Sequence[float] | None = None) -> None:
        self.pm, self.form, self.which_eps, self.sectors = pm, form, which_eps, sectors
        self.breakpoints = breakpoints
        self.v_max = v_max
        m = pm.m
        nZ = m.n_Z
        self.P = cp.Variable((nZ, nZ), symmetric=True)
        self.S1, self.S2 = cp.Variable(), cp.Variable()
        self.R1, self.R2 = cp.Variable(nonneg=True), cp.Variable(nonneg=True)
        self.Q = cp.Variable((2, 2), symmetric=True)
        regions = sector_regions(pm, sectors, breakpoints)
        n_tau = sum(len(r.forms) for r in regions)
        self.taus = cp.Variable(n_tau, nonneg=True)
        nb = pm.n_bar
        self.lams = [None if r.equality is None else cp.Variable(r.equality.shape)
                     for r in regions]
        self.eps = cp.Variable()
        self.tau0 = cp.Parameter(nonneg=True, value=0.0)
        P, S1, S2, R1, R2, Q = self.P, self.S1, self.S2, self.R1, self.R2, self.Q
        base = base_matrix(pm, P, S1, S2, R1, R2, Q, self.tau0, v_max, form=form)
        sym = lambda X: 0.5 * (X + X.T)  # noqa: E731  (exactly symmetric already)
        margin = margin * v_max  # relative to V_max: the problem is homogeneous in it
        cons = [S1 >= margin, S2 >= margin, Q >> margin * np.eye(2)]
        k = 0
        for reg, lam in zip(regions, self.lams, strict=True):
            n = len(reg.forms)
            X = region_matrix(base, reg, [self.taus[i] for i in range(k, k + n)], lam)
            k += n
            cons.append(sym(X) << -margin * np.eye(nb))
        mu = 0 if form == "printed" else 0.5 * self.tau0
        for x in (0.0, 1.0):
            cons.append(sym(gamma_mu(m, S1, S2, R1, R2, Q, mu, x)) >> margin * np.eye(2))
        M = P + S_N(m, S1, S2)
        if form == "printed":
            cons.append(sym(M) >> margin * np.eye(nZ))
        if which_eps == "printed":
            e = np.zeros((nZ, nZ))
            e[0, 0] = 1.0
            cons.append(sym(M - self.eps * e) >> 0)
        else:
            cons.append(sym(M - self.eps * np.diag(_eps_weights(m))) >> 0)
            cons += [S1 >= 0.5 * self.eps, S2 >= 0.5 * self.eps]
        self.problem = cp.Problem(cp.Maximize(self.eps), cons)

    def solve(self, tau0: float) -> tuple[str, Certificate | None]:
        self.tau0.value = float(tau0)
        try:
            with warnings.catch_warnings():  # "inaccurate" is reported through the verdict
                warnings.simplefilter("ignore", UserWarning)
                self.problem.solve(solver=cp.CLARABEL)
        except cp.error.SolverError:
            return "solver_error", None
        status = str(self.problem.status)
        if self.P.value is None:
            return status, None
        P = np.asarray(self.P.value, dtype=float)
        cert = Certificate(
            P=0.5 * (P + P.T), S1=float(self.S1.value), S2=float(self.S2.value),
            R1=max(float(self.R1.value), 0.0), R2=max(float(self.R2.value), 0.0),
            Q=0.5 * (self.Q.value + self.Q.value.T),
            taus=tuple(max(float(t), 0.0) for t in self.taus.value),
            tau0=float(tau0), v_max=self.v_max,
            lambdas=tuple(None if lam is None else np.asarray(lam.value) for lam in self.lams),
        )
        return status, cert


def _evaluate(lmi: _PracticalLMI, tau0: float) -> dict[str, Any]:
    """Solve at one ``tau0`` and verify; returns verdict, margins, eps, X_bound."""
    status, cert = lmi.solve(tau0)
    pm = lmi.pm
    if cert is None:
        verdict = "infeasible" if status in ("infeasible", "infeasible_inaccurate") else (
            "inconclusive")
        if status == "infeasible_inaccurate":
            verdict = "inconclusive"
        return {"status": status, "verdict": verdict, "margins": {}, "eps_P": -math.inf,
                "eps_1": -math.inf, "X": math.inf, "cert": None, "tau0": tau0}
    margins = verify_certificate(pm, cert, form=lmi.form, sectors=lmi.sectors,
                                 breakpoints=lmi.breakpoints)
    eps = eps_values(pm.m, cert.P, cert.S1, cert.S2)
    chosen = eps["eps_P"] if lmi.which_eps == "printed" else eps["eps_1"]
    ok = status == "optimal" and all(v > 0 for v in margins.values()) and chosen > 0
    verdict = "feasible" if ok else "inconclusive"
    return {"status": status, "verdict": verdict, "margins": margins, "eps_P": eps["eps_P"],
            "eps_1": eps["eps_1"], "X": _bound_from_eps(lmi.v_max, chosen) if ok else math.inf,
            "cert": cert, "tau0": tau0}


def solve_practical(
    pm: PracticalMatrices, tau0: float, *, form: Form = "printed",
    which_eps: WhichEps = "printed", sectors: Sectors = "paper", v_max: float = 1e4,
    margin: float = 1e-12, breakpoints: Sequence[float] | None = None,
) -> tuple[dict[str, Any], Certificate | None]:
    """Step 4 of the paper's procedure at a fixed ``tau0``: maximise eps, then verify.

    Returns ``(info, certificate)``; ``info`` has ``verdict``, ``status``, ``margins``,
    ``eps_P``, ``eps_1`` and ``X`` (the bound for ``which_eps``).
    """
    _choice("form", form, FORMS)
    _choice("which_eps", which_eps, EPS_CHOICES)
    _choice("sectors", sectors, SECTOR_SETS)
    tau0 = _positive("tau0", tau0)
    v_max = _positive("v_max", v_max)
    info = _evaluate(_PracticalLMI(pm, form, which_eps, sectors, v_max, margin, breakpoints),
                     tau0)
    return info, info.pop("cert")


def _search_paper(lmi: _PracticalLMI, tau_max: float, shrink: float, max_steps: int):
    """Steps 1-3: ``tau0 = 2 mu_max shrink^k``, k = 1, 2, ... until the LMI is feasible."""
    trace = []
    best = None
    for k in range(1, max_steps + 1):
        res = _evaluate(lmi, tau_max * shrink**k)
        trace.append((res["tau0"], res["X"]))
        if res["verdict"] == "feasible":
            best = res
            break
        best = res if best is None else best
    return best, trace


def _search_optimal(lmi: _PracticalLMI, tau_max: float, n_grid: int, xatol: float):
    """Coarse geometric grid over ``(0, 2 mu_max)`` then bounded Brent around the best point."""
    trace: list[tuple[float, float]] = []
    cache: dict[float, dict[str, Any]] = {}

    def run(t: float) -> dict[str, Any]:
        if t not in cache:
            cache[t] = _evaluate(lmi, t)
            trace.append((t, cache[t]["X"]))
        return cache[t]

    grid = tau_max * (1.0 - np.geomspace(1.0, 1e-3, n_grid))  # dense near 2 mu_max
    grid = np.concatenate([tau_max * np.array([1e-2, 0.3]), grid[1:]])
    grid = np.unique(grid[(grid > 0) & (grid < tau_max)])
    results = [run(float(t)) for t in grid]
    feas = [i for i, r in enumerate(results) if r["verdict"] == "feasible"]
    if not feas:
        return min(results, key=lambda r: r["X"]), trace
    i = min(feas, key=lambda j: results[j]["X"])
    lo = float(grid[i - 1]) if i > 0 else 0.5 * float(grid[0])
    hi = float(grid[i + 1]) if i + 1 < len(grid) else 0.5 * (float(grid[i]) + tau_max)
    penalty = 10.0 * results[i]["X"]

    def objective(t: float) -> float:
        x = run(float(t))["X"]
        return x if math.isfinite(x) else penalty

    minimize_scalar(objective, bounds=(lo, hi), method="bounded",
                    options={"xatol": xatol * tau_max, "maxiter": 20})
    feasible = [r for r in cache.values() if r["verdict"] == "feasible"]
    return min(feasible, key=lambda r: r["X"]), trace


def practical_bound(
    params: NormalizedParameters | None = None,
    kp: float = 1e-3,
    ki: float = 10.0,
    N: int = 5,
    omega0: float = 5.0,
    *,
    tau0: float | None = None,
    form: Form = "printed",
    which_eps: WhichEps = "printed",
    sectors: Sectors = "paper",
    tau0_search: str = "optimal",
    t_min: float | None = None,
    t_max: float | None = None,
    v_max: float = 1e4,
    torque_unit: float | None = None,
    margin: float = 1e-12,
    shrink: float = 0.99,
    max_steps: int = 100,
    n_grid: int = 6,
    breakpoints: Sequence[float] | None = None,
) -> PracticalBound:
    """``X_bound`` of theo:practical by the paper's five-step procedure or a better search.

    Parameters
    ----------
    params, kp, ki, N, omega0, t_min, t_max, torque_unit
        See :func:`build_practical`.
    tau0
        Fixed ``tau0`` (skips the search).  Otherwise ``tau0_search`` decides.
    form
        ``"printed"`` (eq:LMIpractical as printed) or ``"rigorous"`` (module docstring).
    which_eps
        ``"printed"`` (step 4's ``eps_P``: bounds ``|z1~|``) or ``"eps1"`` (eq:epsilon1:
        bounds ``||X~||_H``).
    sectors
        ``"paper"`` (lem:sectorsConditions), ``"stick"`` (valid during stick phases),
        ``"all"`` (both) or ``"piecewise"`` (the friction law region by region, see
        :func:`sector_regions`; ``breakpoints`` in rad/s).
    tau0_search
        ``"paper"``: steps 1-3, ``tau0 = 2 mu_max shrink^k`` decreasing until feasible.
        ``"optimal"``: minimise ``X_bound(tau0)`` over ``(0, 2 mu_max)`` (geometric grid of
        ``n_grid`` points, then bounded Brent around the best one).
    v_max
        The fixed ``V_max`` of step 4 (the bound does not depend on it: homogeneity).
    margin
        Strictness margin of the LMIs, relative to ``v_max`` (every margin is re-verified
        with numpy; the bound is then exactly invariant under ``v_max``).

    Returns
    -------
    PracticalBound
        ``verdict`` is ``"feasible"`` only when the solver reports ``optimal`` *and* every
        numpy-recomputed margin is positive.
    """
    _choice("form", form, FORMS)
    _choice("which_eps", which_eps, EPS_CHOICES)
    _choice("sectors", sectors, SECTOR_SETS)
    _choice("tau0_search", tau0_search, TAU0_SEARCHES)
    v_max = _positive("v_max", v_max)
    if not (0 < shrink < 1):
        raise ValueError(f"shrink must be in (0, 1), got {shrink}")
    pm = build_practical(params, kp, ki, N, omega0, t_min=t_min, t_max=t_max,
                         torque_unit=torque_unit)
    tau_max = 2.0 * mu_max(pm.m.params, pm.m.kp)
    lmi = _PracticalLMI(pm, form, which_eps, sectors, v_max, margin, breakpoints)
    if tau0 is not None:
        tau0 = _positive("tau0", tau0)
        best = _evaluate(lmi, tau0)
        trace = [(tau0, best["X"])]
        search = "fixed"
    elif not (tau_max > 0 and math.isfinite(tau_max)):
        raise ValueError(f"2 mu_max = {tau_max} is not a positive finite tau0 range; give tau0")
    elif tau0_search == "paper":
        best, trace = _search_paper(lmi, tau_max, shrink, max_steps)
        search = "paper"
    else:
        best, trace = _search_optimal(lmi, tau_max, n_grid, 1e-3)
        search = "optimal"
    ok = best["verdict"] == "feasible"
    eps_p, eps_1 = best["eps_P"], best["eps_1"]
    gap = stick_gap(pm, best["cert"], form=form, sectors=sectors)["gap"] if ok else math.nan
    return PracticalBound(
        X_bound=best["X"],
        x_bound_z1=_bound_from_eps(v_max, eps_p) if ok else math.inf,
        x_bound_H=_bound_from_eps(v_max, eps_1) if ok else math.inf,
        tau0=float(best["tau0"]), verdict=best["verdict"], status=best["status"],
        margins=dict(best["margins"]), eps_P=float(eps_p), eps_1=float(eps_1),
        taus=best["cert"].taus if best["cert"] is not None else (),
        v_max=v_max, N=pm.m.N, kp=pm.m.kp, ki=pm.m.ki, omega0=pm.omega0, form=form,
        which_eps=which_eps, sectors=sectors, tau0_search=search, t_min=pm.t_min,
        t_max=pm.t_max, n_solves=len(trace), stick_gap=gap, tau0_trace=tuple(trace),
    )


# ---------------------------------------------------------------- sweeps


@dataclass(frozen=True)
class BoundCurve:
    """``X_bound`` along one parameter (``inf`` where not feasible)."""

    parameter: str
    values: tuple[float, ...]
    bounds: tuple[PracticalBound, ...]

    @property
    def x_bound(self) -> NDArray[np.float64]:
        return np.array([b.X_bound for b in self.bounds])

    @property
    def verdicts(self) -> tuple[str, ...]:
        return tuple(b.verdict for b in self.bounds)

    @property
    def tau0(self) -> NDArray[np.float64]:
        return np.array([b.tau0 for b in self.bounds])


def _bound_worker(kwargs: dict[str, Any]) -> PracticalBound:
    """Top-level (picklable) worker of :func:`bound_curve`."""
    return practical_bound(**kwargs)


def bound_curve(
    parameter: str,
    values: Sequence[float],
    *,
    params: NormalizedParameters | None = None,
    kp: float = 1e-3,
    ki: float = 10.0,
    N: int = 5,
    omega0: float = 5.0,
    executor: Executor | None = None,
    progress: bool = True,
    **options: Any,
) -> BoundCurve:
    """``X_bound`` as a function of ``parameter`` in ``{"ki", "kp", "omega0", "N", "tau0"}``.

    Other keyword ``options`` go to :func:`practical_bound` (``form``, ``which_eps``,
    ``sectors``, ``tau0_search``, ``tau0``...).  ``executor`` may be any
    ``concurrent.futures.Executor``; results keep the order of ``values``.  With a process
    pool use the ``"spawn"`` (or ``"forkserver"``) context: forking a process that already
    ran the multi-threaded solver can deadlock.
    fig:bestKi is ``bound_curve("ki", ...)``, fig:bestKp ``bound_curve("kp", ...)``,
    fig:xboundOmega0 ``bound_curve("omega0", ..., tau0=0.0153)``, fig:xboundOrder
    ``bound_curve("N", ...)`` (per ``tau0``).
    """
    from tqdm.auto import tqdm

    _choice("parameter", parameter, BOUND_CURVE_PARAMETERS)
    vals = list(values)
    if not vals:
        raise ValueError("values must not be empty")
    base = dict(params=params, kp=kp, ki=ki, N=N, omega0=omega0, **options)
    jobs = []
    for v in vals:
        kw = dict(base)
        kw[parameter] = int(v) if parameter == "N" else v
        jobs.append(kw)
    # validate once in the caller's process, so bad input fails fast and clearly
    for kw in jobs:
        build_practical(kw["params"], kw["kp"], kw["ki"], kw["N"], kw["omega0"],
                        t_min=kw.get("t_min"), t_max=kw.get("t_max"))
    if executor is None:
        out = [_bound_worker(kw) for kw in tqdm(jobs, disable=not progress, desc=parameter)]
    else:
        futures = [executor.submit(_bound_worker, kw) for kw in jobs]
        out = [f.result() for f in tqdm(futures, disable=not progress, desc=parameter)]
    return BoundCurve(parameter=parameter, values=tuple(float(v) for v in vals),
                      bounds=tuple(out))



# ---------------------------------------------------------------- stick phases


def stick_gap(
    pm: PracticalMatrices, cert: Certificate, *, form: Form = "rigorous",
    sectors: Sectors = "paper", balance: bool = True,
) -> dict[str, float]:
    """Does a certificate cover the stick phase?  Worst LMI bound over stuck states.

    While stuck (``theta = 0`` on a time interval: ``z1~ = -Omega0`` and, with
    ``balance=True``, ``z1~' = 0``, which fixes ``phi_x~(1)`` from the stick torque), with
    any ``|T| <= T_sb mu_sb``, the proof needs ``xi_bar^T M xi_bar <= 0``, ``M`` =
    :func:`base_matrix` (rigorous form: the bound of ``V' + tau0 (V - V_max)``).  The
    supremum over the remaining entries is a Schur complement (their block is negative
    definite when the LMI holds), leaving a quadratic in ``T`` maximised exactly.  Returns
    the maximum and the torque where it occurs; positive means the inequality the proof
    relies on fails at some stuck state.  (``sectors`` is accepted for symmetry; ``M``
    does not depend on it.)
    """
    _choice("sectors", sectors, SECTOR_SETS)
    c = cert
    M = base_matrix(pm, c.P, c.S1, c.S2, c.R1, c.R2, c.Q, c.tau0, c.v_max, form=form)
    M = 0.5 * (M + M.T)
    nb, n = pm.n_bar, pm.n_xi
    i_px1 = n - 1  # phi_x~(1), last entry of xi
    par = pm.m.params
    elim = [0, nb - 2, nb - 1] + ([i_px1] if balance else [])
    free = [i for i in range(nb) if i not in elim]
    # xi_bar = K [free; T_s; 1]
    K = np.zeros((nb, len(free) + 2))
    for j, i in enumerate(free):
        K[i, j] = 1.0
    jT, j1 = len(free), len(free) + 1
    K[nb - 2, jT] = 1.0
    K[nb - 1, j1] = 1.0
    K[0, j1] = -pm.omega0
    if balance:  # 0 = -alpha1 phi_x~(1) - alpha2 c_b z1~ - alpha2 (T - T0)
        K[i_px1, jT] = -pm.alpha2_s / par.alpha1
        K[i_px1, j1] = (par.alpha2 * par.c_b * pm.omega0 + par.alpha2 * pm.T0) / par.alpha1
    Mw = K.T @ M @ K
    nf = len(free)
    Mff = Mw[:nf, :nf]
    if np.linalg.eigvalsh(Mff)[-1] >= 0:
        return {"gap": math.inf, "torque": math.nan}
    Mfx = Mw[:nf, nf:]
    reduced = Mw[nf:, nf:] - Mfx.T @ np.linalg.solve(Mff, Mfx)  # in (T_s, 1)
    fr = par.friction
    ts = fr.T_sb * fr.mu_sb / pm.torque_unit
    a, b, d = reduced[0, 0], reduced[0, 1], reduced[1, 1]
    cands = [-ts, ts]
    if a < 0 and abs(b / a) <= ts:
        cands.append(-b / a)
    vals = [float(a * T * T + 2 * b * T + d) for T in cands]
    i = int(np.argmax(vals))
    return {"gap": vals[i], "torque": float(cands[i] * pm.torque_unit)}


# ---------------------------------------------------------------- simulation comparison


@dataclass(frozen=True)
class SectorCheck:
    """Where the sector conditions hold along a simulated trajectory.

    Residuals are ``<= 0`` where a condition holds: ``upper`` ``T^2 - T_max^2``,
    ``lower`` ``T_min^2 - T^2``, ``sign`` ``-2 theta T`` (lem:sectorsConditions, [N^2 m^2]
    and [N m rad/s]) and the stick-valid ``stick_minus`` ``-theta (T - T_min)``,
    ``stick_plus`` ``-theta (T + T_min)``.  ``T`` is the *applied* friction (the
    set-valued selection while stuck).  Fractions are of time (trapezoid weights).
    """

    omega0: float
    t_min: float
    t_max: float
    fail_fraction: dict[str, float]
    fail_fraction_stuck: dict[str, float]
    worst: dict[str, float]
    stuck_fraction: float
    min_stuck_torque: float
    window: tuple[float, float]

    def as_dict(self) -> dict[str, Any]:
        return dict(self.__dict__)


def _time_weights(t: NDArray[np.float64]) -> NDArray[np.float64]:
    w = np.zeros_like(t)
    if t.size > 1:
        d = np.diff(t)
        w[:-1] += 0.5 * d
        w[1:] += 0.5 * d
    else:
        w[:] = 1.0
    return w


def _window(result, window: float) -> NDArray[np.bool_]:
    window = check_finite("window", window)
    if not 0 < window <= 1:
        raise ValueError(f"window must be in (0, 1], got {window}")
    t = result.t
    return t >= t[-1] - window * (t[-1] - t[0])


def sector_residuals(theta, torque, t_min: float, t_max: float) -> dict[str, NDArray]:
    """The five residuals of :class:`SectorCheck` (``<= 0`` holds)."""
    th = np.asarray(theta, dtype=float)
    T = np.asarray(torque, dtype=float)
    return {
        "upper": T**2 - t_max**2,
        "lower": t_min**2 - T**2,
        "sign": -2.0 * th * T,
        "stick_minus": -th * (T - t_min),
        "stick_plus": -th * (T + t_min),
    }


def sector_check(
    result, *, t_min: float | None = None, t_max: float | None = None, window: float = 1.0,
    rtol: float = 1e-9,
) -> SectorCheck:
    """Check every sector condition along a :class:`drilltutor.simulate.SimulationResult`.

    ``theta = z1`` and ``T = result.friction`` (the applied nonlinear friction).  A
    condition fails where its residual exceeds ``rtol`` times its scale.  ``window`` is the
    final fraction of the run used (1: all of it).
    """
    fr = result.params.friction
    t_min = torque_T_min(fr) if t_min is None else check_finite("t_min", t_min)
    t_max = torque_T_max(fr) if t_max is None else check_finite("t_max", t_max)
    sel = _window(result, window)
    t = result.t[sel]
    w = _time_weights(t)
    total = float(np.sum(w))
    stuck = np.asarray(result.stuck[sel], dtype=bool)
    res = sector_residuals(result.z1[sel], result.friction[sel], t_min, t_max)
    scale = {"upper": t_max**2, "lower": t_max**2, "sign": t_max * max(1.0, result.omega0),
             "stick_minus": t_max * max(1.0, result.omega0),
             "stick_plus": t_max * max(1.0, result.omega0)}
    frac, frac_stuck, worst = {}, {}, {}
    w_stuck = float(np.sum(w[stuck]))
    for name, r in res.items():
        bad = r > rtol * scale[name]
        frac[name] = float(np.sum(w[bad]) / total) if total > 0 else 0.0
        frac_stuck[name] = float(np.sum(w[bad & stuck]) / w_stuck) if w_stuck > 0 else 0.0
        worst[name] = float(np.max(r))
    tq = np.abs(result.friction[sel][stuck])
    return SectorCheck(
        omega0=float(result.omega0), t_min=float(t_min), t_max=float(t_max),
        fail_fraction=frac, fail_fraction_stuck=frac_stuck, worst=worst,
        stuck_fraction=w_stuck / total if total > 0 else 0.0,
        min_stuck_torque=float(tq.min()) if tq.size else math.nan,
        window=(float(t[0]), float(t[-1])),
    )


def attractor(result, window: float = 1.0 / 3.0) -> dict[str, float]:
    """Ultimate size of a simulated trajectory over the final ``window`` of the run.

    ``max_H = max ||X - X_inf||_H`` and ``max_z1 = max |z1 - Omega0|``.
    """
    if result.energy is None:
        raise ValueError("the simulation has no equilibrium (ki = 0): no ||X - X_inf||_H")
    sel = _window(result, window)
    return {"max_H": float(np.sqrt(np.max(result.energy[sel]))),
            "max_z1": float(np.max(np.abs(result.z1[sel] - result.omega0)))}


def compare_with_simulation(
    results: Sequence, bounds: dict[str, PracticalBound], *, window: float = 1.0 / 3.0,
) -> list[dict[str, Any]]:
    """Simulated ultimate size vs each bound: one row per (simulation, bound).

    A bound with ``which_eps="printed"`` bounds ``|z1~|`` (compared with ``max_z1``); one
    with ``"eps1"`` bounds ``||X~||_H`` (compared with ``max_H``).  ``ratio`` is simulated
    / bound (the paper reports the analogue as "around 53%" from ``X_bound = 28``).
    """
    rows = []
    for r in results:
        a = attractor(r, window)
        for label, b in bounds.items():
            sim = a["max_z1"] if b.which_eps == "printed" else a["max_H"]
            rows.append({
                "simulation": getattr(r, "label", None) or f"Omega0={r.omega0:g}",
                "omega0": float(r.omega0), "bound": label, "X_bound": b.X_bound,
                "bounds": "|z1~|" if b.which_eps == "printed" else "||X~||_H",
                "simulated": sim, "max_H": a["max_H"], "max_z1": a["max_z1"],
                "ratio": sim / b.X_bound if math.isfinite(b.X_bound) else 0.0,
            })
    return rows


# ---------------------------------------------------------------- paper figures (data)


def xbound_order_data(
    N_values: Sequence[int] = tuple(range(8)),
    tau0_values: Sequence[float | None] = (0.005, 0.01, 0.015, None),
    *, executor: Executor | None = None, progress: bool = True, **options: Any,
) -> dict[str, BoundCurve]:
    """fig:xboundOrder: ``X_bound`` vs ``N`` for several ``tau0`` (``None``: optimal search).

    Defaults ``kp = 1e-3``, ``ki = 10``, ``Omega0 = 5`` (the figure's).
    """
    out = {}
    for t in tau0_values:
        label = "tau0 optimal" if t is None else f"tau0 = {t:g}"
        out[label] = bound_curve("N", list(N_values), tau0=t, executor=executor,
                                 progress=progress, **options)
    return out


def energy_data(
    omega0: float = 5.0, kp: float = 1e-3, ki: float = 10.0, *, ic: str = "energy",
    t_end: float = 200.0, cells: int = 80, N: int = 5,
    bounds: dict[str, dict[str, Any]] | None = None,
) -> tuple[Any, dict[str, PracticalBound]]:
    """fig:energy: one nonlinear simulation (IC of fig:energyLin) and the bounds to compare.

    ``bounds`` maps a label to :func:`practical_bound` options; default: the paper's
    (printed form and eps) and the stick-valid rigorous one.  Returns
    ``(SimulationResult, {label: PracticalBound})``.
    """
    from .simulate import simulate

    if bounds is None:
        bounds = {
            "paper (printed form, eps_P)": dict(form="printed", which_eps="printed"),
            "rigorous, eps_1, stick sectors": dict(form="rigorous", which_eps="eps1",
                                                   sectors="stick"),
        }
    result = simulate(omega0=omega0, kp=kp, ki=ki, ic=ic, t_end=t_end, cells=cells)
    out = {k: practical_bound(None, kp, ki, N, omega0, **v) for k, v in bounds.items()}
    return result, out


def typo_study(
    params: NormalizedParameters | None = None, kp: float = 1e-3, ki: float = 10.0,
    N: int = 5, omega0: float = 5.0, tau0: float = 0.0153,
) -> dict[str, float]:
    """``X_bound`` (paper's form and eps) with the printed typos of eq:defTheo put back.

    Variants: derived matrices; ``D_N = [J_N; c M_N]`` (printed extra ``c``); ``L_N`` with
    ``- gamma_t / 2`` (printed sign); both, as eq:defTheo prints them; ``ell`` transposed
    (the Appendix's derivative rule); all of them.
    Evidence for the errata: none of them produces the printed ``X_bound = 28``.
    """
    from dataclasses import replace

    from .legendre import ell_matrix, lambda_matrix

    pm = build_practical(params, kp, ki, N, omega0)
    m = pm.m

    def variant(extra_c: bool, minus_gamma: bool, transpose: bool) -> PracticalMatrices:
        ell = ell_matrix(m.N).T if transpose else ell_matrix(m.N)
        sign = -1.0 if minus_gamma else 1.0
        LN = np.kron(ell, lambda_matrix(m.c)) + sign * np.kron(
            np.eye(m.N + 1), 0.5 * m.gamma_t * np.ones((2, 2)))
        nX = 2 * (m.N + 1)
        sel = np.zeros((nX, m.n_xi))
        sel[:, 2 : 2 + nX] = LN
        M = m.one_N @ m.H_N - m.onebar_N @ m.G_N - sel
        D = np.vstack([m.J_N, (m.c if extra_c else 1.0) * M])
        return replace(pm, m=replace(m, M_N=M, D_N=D, L_N=LN))

    cases = {
        "derived (drilltutor)": (False, False, False),
        "printed c M_N in D_N": (True, False, False),
        "printed -gamma_t/2 in L_N": (False, True, False),
        "as printed in eq:defTheo (c and sign)": (True, True, False),
        "Appendix ell order (transposed)": (False, False, True),
        "eq:defTheo slips + Appendix order": (True, True, True),
    }
    out = {}
    for label, flags in cases.items():
        info, _ = solve_practical(variant(*flags), tau0)
        out[label] = info["X"]
    return out


FIGURES: tuple[str, ...] = ("xboundOrder", "xboundOmega0", "bestKi", "bestKp", "energy")

_STICK = dict(form="rigorous", which_eps="eps1", sectors="stick", tau0_search="paper")


def figure_data(
    name: str, *, quick: bool = False, N: int = 5, executor: Executor | None = None,
    progress: bool = True,
) -> dict[str, Any]:
    """Data of one practical-stability figure of the paper (for ``drilltutor reproduce``).

    ``name`` in :data:`FIGURES`.  Curves are :class:`BoundCurve` keyed by a label: the
    paper's procedure, the paper's fixed ``tau0 = 0.0153`` where the figure uses it, and the
    stick-valid rigorous bound.  ``quick`` uses small grids (book chapters, tests).
    ``"energy"`` returns ``{"simulation": SimulationResult, "bounds": {...}}``.
    """
    _choice("name", name, FIGURES)
    kw = dict(executor=executor, progress=progress)
    if name == "xboundOrder":
        Ns = range(0, 6) if quick else range(0, 8)
        taus = (0.01, 0.0153) if quick else (0.005, 0.01, 0.015, 0.0153, None)
        return xbound_order_data(Ns, taus, **kw)
    if name == "xboundOmega0":
        om = [2.0, 5.0, 10.0, 20.0] if quick else list(np.linspace(1.0, 20.0, 20))
        return {"paper, tau0 = 0.0153": bound_curve("omega0", om, N=N, tau0=0.0153, **kw),
                "stick-valid (rigorous, eps_1)": bound_curve("omega0", om, N=N, **_STICK, **kw)}
    if name in ("bestKi", "bestKp"):
        if name == "bestKi":
            par, vals = "ki", ([0.5, 8.0, 16.0, 20.0] if quick
                               else list(np.linspace(0.5, 20.0, 30)))
        else:
            from .parameters import kp_delay_bound

            kmax = kp_delay_bound(normalize())
            par, vals = "kp", ([0.0, 0.5 * kmax, kmax] if quick
                               else list(np.linspace(0.0, kmax, 22)))
        return {"paper procedure": bound_curve(par, vals, N=N, tau0_search="paper", **kw),
                "paper, fixed tau0 = 0.0153": bound_curve(par, vals, N=N, tau0=0.0153, **kw),
                "stick-valid (rigorous, eps_1)": bound_curve(par, vals, N=N, **_STICK, **kw)}
    sim, bounds = energy_data(N=N, t_end=100.0 if quick else 200.0)
    return {"simulation": sim, "bounds": bounds}
