"""A sharper practical-stability certificate: friction modes, a shifted level set, Lur'e term.

This module derives, from the closed loop of the paper's Eq. (25), an LMI whose solution
bounds ``||X~||_H`` on the attractor; it extends the rigorous form of Theorem 2 used by
:mod:`drilltutor.practical` in three independent, selectable ways.

What is assumed about the friction (the paper's Eq. (2), ``mu_sb > mu_cb``)
-------------------------------------------------------------------------
Write ``theta = z1 = z1~ + Omega0``, ``T`` the *applied* nonlinear friction and
``f = T - T0`` (``T0 = T_nl(Omega0)``).  The Filippov solution lives in three modes:

* slipping forward (``theta > 0``): ``T = T_nl(theta)`` in ``[T_min, T_max]``; ``T_nl`` is
  decreasing (so ``z1~ f <= 0``: the sign information) and convex, so it lies above its
  tangent at ``Omega0``: ``f >= k0 z1~`` with ``k0 = T_nl'(Omega0) < 0`` (the slope
  information);
* slipping backward (``theta < 0``): ``T`` in ``[-T_max, -T_min]``;
* stuck (``theta = 0`` on a time interval): then ``z1~' = 0`` a.e., which fixes ``T`` by the
  torque balance, and ``|T| <= T_sb mu_sb``.  Isolated crossings of ``theta = 0`` have measure
  zero in time and do not enter ``dV/dt``.

Each mode is a *region* of the extended state ``xi_bar = [xi; T; 1]`` with affine facts
``l(xi_bar) >= 0`` (all their pairwise products and their products with 1 enter the
S-procedure with nonnegative multipliers) and, for the stuck mode, two equalities (Finsler:
a free multiplier vector).  The set-valued dynamics is covered by construction.

Lyapunov functional
-------------------
``V = Z^T P Z + 2 p^T Z + int_0^1 chi~^T W(x) chi~ dx + 2 lambda Phi(z1~)`` with ``W(x) =
diag(S1 + x R1, S2 + (1 - x) R2)``, ``p`` a vector (``shift=True``: the level set is an
ellipsoid whose centre is free instead of pinned at ``X_inf``; the stick-slip cycle is not
centred on the equilibrium) and ``Phi(z) = int_0^z f(s + Omega0) ds`` the Lur'e-Postnikov
potential of the friction deviation (``lure=True``, ``lambda >= 0``).  ``Phi`` is Lipschitz
and ``dPhi/dt = f z1~'`` a.e. (``= 0`` while stuck).

Derivative.  With ``Z' = G_Z xi_bar`` (``G_Z = D_N E - alpha2 e1 (pi_2 - T0 pi_3)``), the PDE
identity of Theorem 1 and the rigorous decay form (``Gamma_x(tau0 / 2) >= Q >= 0`` at
``x = 0, 1``, Bessel)::

    V' + tau0 (V - V_max) <= xi_bar^T [Theta_bar + tau0 F~^T P F~ - tau0 V_max pi_3^T pi_3
                              + He(pi_3^T p^T G_Z) + tau0 He(F~^T p pi_3)
                              + lambda He((pi_2 - T0 pi_3)^T e1^T G_Z)] xi_bar
                              + 2 tau0 lambda Phi(z1~).

``Phi`` is concave on each half line ``theta > 0`` and ``theta < 0`` (``f`` is decreasing
there), so it lies below its tangents: ``Phi <= 0`` for ``theta > 0`` (tangent at
``z1~ = 0``), ``Phi <= Phi_s - (T_sb mu_sb + T0) theta`` for ``theta < 0`` (tangent at
``theta = 0^-``) and ``Phi = Phi_s = Phi(-Omega0)`` while stuck.  These affine upper bounds
make the right-hand side a quadratic form per region; requiring it ``< 0`` on every region
(S-procedure with the region's facts) proves ``V' <= -tau0 (V - V_max)`` along every
solution, so ``{V <= V_max}`` is invariant and attractive.

Ball.  With ``M = P + S_N`` and ``E = diag(I_2, I_N / 2)`` (the paper's Eq. (13) weights),
Bessel gives ``V >= Z^T M Z + 2 p^T Z + int r^T S r + 2 lambda Phi`` (``r``: the part of
``chi~`` orthogonal to the first ``N + 1`` Legendre polynomials), and
``Phi(z) >= Phi_s + f_lo max(z, 0)`` (``f_lo = T_sb mu_cb - T0 <= 0``).  If
``S >= eps I / 2`` and, for ``q`` in ``{p, p + lambda f_lo e1}``,
``[[M - eps E, q], [q^T, eps rho^2 - V_max + 2 lambda Phi_s]] >= 0`` then
``V - V_max >= eps (||X~||_H^2 - rho^2)``: ``{V <= V_max}`` lies in the ball of radius
``rho``.  Homogeneity lets ``eps = 1`` and ``V_max`` be a decision variable (an optimised
level set instead of the paper's fixed ``V_max``); ``rho^2`` is minimised directly.

Verification.  The numbers are re-verified with numpy: every region matrix's largest
eigenvalue, ``Gamma_0, Gamma_1, Q, S``; the radius is recomputed from the numeric
certificate as ``rho^2 = max_q (V_max - 2 lambda Phi_s + q^T (M - eps E)^{-1} q) / eps``
minimised over the admissible ``eps`` (``M - eps E`` positive definite, ``S >= eps I / 2``;
:func:`best_eps`).  Taking ``eps`` at its supremum instead inflates the radius by ~5%
(``M - eps E`` nearly singular).

Why the bound stops near 8x the simulated cycle (paper's point, N = 5)
----------------------------------------------------------------------
Evaluated on the simulator's states, the certified ``V`` stays below ``0.02-0.03 V_max`` on
the cycle: the ellipsoid's shape is not the loss (``sqrt(max_cycle V / eps)`` is about 26,
close to the cycle's 19.1); the level ``V_max`` is.  For a quadratic-in-``xi_bar`` bound
the S-procedure with the single constraint ``V >= V_max`` is lossless, so the multiplier
``tau0`` is what any such certificate can use.  Restricted to the linear part of the state
(no torque deviation, no constant) the certificate is the rigorous Corollary 1 with
``mu = tau0 / 2``, so ``tau0 <= 2 mu_N``, twice the decay rate that functional certifies at
order ``N``, which stays below ``2 mu_max = 0.0155`` (the paper's Eq. (23)) at every order
computed.  That cap belongs to the functional family, not to the dynamics: the loop's true
decay rate is 0.0657, 8.5 ``mu_max`` (:func:`drilltutor.spectrum.true_decay_rate`; the
book's erratum E10), whereas the functional's transport part certifies no more than the
undamped waves' ``mu_max``.  So inside the level set ``V`` may only grow at
``tau0 (V_max - V)``.  On the simulated cycle itself the shifted certificate has
``max dV/dt = 0.97 tau0 V_max`` and ``dV/dt + tau0 (V - V_max) <= -0.02 tau0 V_max``: the
certificate is nearly tight *on the true trajectory*, and ``V_max`` is pinned by
``max_cycle V' / tau0``.  The level set is longest (semi-axis ~156) along ``z1~`` and the
mean string speed ``X_0`` together: the direction in which the functional's certified decay
is slowest (not a slow mode of the loop, which decays at 8.5 ``mu_max``).

:func:`drilltutor.sharp.necessary_radius` estimates how far the family can get: requiring
only the integrated dissipation inequality on the simulated states (from rest, perturbed
and from three times the paper's large energy) and the ball condition, it finds no
functional of this family below ``rho ~ 116`` at ``N = 5`` (6.1 times the cycle), whatever
friction facts or multipliers would be used to prove it; the certified 152 is 1.31 times
that.  This is an estimate, not a theorem: finitely many trajectories over finite times,
sampled states of a discretised model, and a solve that often ends ``optimal_inaccurate``.
Splitting the friction law over speed intervals (``"piecewise"``), separate ``tau0`` per
mode, larger ``N``, the sign and tangent facts, the Lur'e potential (whose derivative
vanishes while stuck) and the slope restriction through Zames-Falb filters
(:mod:`drilltutor.sharp._slope`) do not change that balance; the shifted centre gains ~10%.
Lifting the cap on ``tau0`` does: a second functional that only has to decrease inside the
first certified level set (:mod:`drilltutor.sharp._nested`) certifies 126 at N = 5.
"""

from __future__ import annotations

import math
import warnings
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np
from numpy.typing import NDArray

from ..friction import FrictionLaw
from ..theorem1 import S_N, gamma_extra, he, theta_N
from ._assumptions import check_friction_shape

if TYPE_CHECKING:  # drilltutor.practical imports cvxpy: load it on first use only
    from ..practical import PracticalMatrices

__all__ = ["ModeOptions", "ModeCertificate", "mode_regions", "solve_modes", "verify_modes",
           "potential", "radius_from_certificate", "best_eps"]


@dataclass(frozen=True)
class ModeOptions:
    """Which extensions of the rigorous Theorem 2 LMI are switched on.

    Parameters
    ----------
    shift
        Free linear term ``2 p^T Z`` in ``V`` (the level set's centre is optimised).
    lure
        Lur'e-Postnikov term ``2 lambda Phi(z1~)`` in ``V``.
    slope
        Use the sign (``z1~ f <= 0``) and tangent (``f >= k0 z1~``) facts of the decreasing,
        convex friction law on the forward-slip region.
    margin
        Strictness of the LMIs in the first (radius-minimising) solve.
    slack
        Relative room on ``rho^2`` given to the second, margin-maximising solve.
    max_margin
        Cap on the margin maximised in the second solve.
    """

    shift: bool = True
    lure: bool = False
    slope: bool = True
    margin: float = 1e-9
    slack: float = 0.01
    max_margin: float = 1e-2


@dataclass(frozen=True)
class Region:
    """A friction mode: affine facts ``l xi_bar >= 0`` and equality rows ``r xi_bar = 0``."""

    name: str
    rows: tuple[NDArray[np.float64], ...]
    quad: tuple[NDArray[np.float64], ...]
    equality: NDArray[np.float64] | None
    phi_row: NDArray[np.float64]  # affine upper bound of Phi (scaled torque units)


@dataclass(frozen=True)
class FamilyFields:
    """What every certificate of the mode family holds besides its weights of ``Z``.

    Attributes
    ----------
    S1, S2, R1, R2 : float
        The kernel ``W(x) = diag(S1 + x R1, S2 + (1 - x) R2)`` (``R1, R2 >= 0``).
    Qs, taus, lams
        Per friction mode: the boundary matrix, the S-procedure and the Finsler multipliers.
    lure : float
        The Lur'e weight ``lambda >= 0``.
    tau0, v_max : float
        The decay multiplier and the level ``V_max``.
    """

    S1: float
    S2: float
    R1: float
    R2: float
    Qs: tuple[NDArray[np.float64], ...]
    taus: tuple[NDArray[np.float64], ...]
    lams: tuple[NDArray[np.float64] | None, ...]
    lure: float
    tau0: float
    v_max: float


@dataclass(frozen=True)
class ModeCertificate(FamilyFields):
    """Numeric decision variables of one solve.

    Attributes
    ----------
    P, p : numpy.ndarray
        The quadratic (symmetrised) and linear weights of ``Z`` in ``V`` (``p = 0`` unless
        ``shift``).
    S1, S2, R1, R2 : float
        The kernel ``W(x) = diag(S1 + x R1, S2 + (1 - x) R2)`` (``R1, R2 >= 0``).
    Qs, taus, lams
        Per friction mode: the ``2 x 2`` boundary matrix ``Q``, the S-procedure multipliers
        (``>= 0``) and the Finsler multiplier (``None`` without an equality).
    lure : float
        The Lur'e weight ``lambda >= 0`` of ``Phi`` (0 unless ``lure``).
    tau0, v_max : float
        The decay multiplier and the optimised level ``V_max``.
    """

    P: NDArray[np.float64]
    p: NDArray[np.float64]


def _friction(pm: PracticalMatrices):
    return pm.m.params.friction


def potential(pm: PracticalMatrices, z: NDArray | float) -> NDArray[np.float64]:
    """``Phi(z) = int_0^z (T_nl(s + Omega0) - T0) ds`` in N m rad/s (closed form).

    Parameters
    ----------
    pm
        Theorem 2 data (:func:`drilltutor.practical.build_practical`).
    z
        Values of ``z1~ = z1 - Omega0`` [rad/s].

    Returns
    -------
    numpy.ndarray
        ``Phi(z)``; the value of ``T_nl`` at the single point ``theta = 0`` does not matter.
    """
    fr = _friction(pm)
    d = fr.mu_sb - fr.mu_cb

    def prim(theta):  # antiderivative of T_nl(theta) - T0 vanishing at theta = 0
        a = np.abs(theta)
        g = fr.gamma_b
        mag = fr.T_sb * (fr.mu_cb * a + (d * (1.0 - np.exp(-g * a)) / g if g > 0 else d * a))
        return mag - pm.T0 * theta

    z = np.asarray(z, dtype=float)
    return prim(z + pm.omega0) - prim(np.asarray(pm.omega0))


def _consts(pm: PracticalMatrices) -> dict[str, float]:
    fr = _friction(pm)
    check_friction_shape("modes", fr)  # every mode, slope and nested solve passes here
    u = pm.torque_unit
    ts = fr.T_sb * fr.mu_sb
    k0 = float(FrictionLaw(fr).dT_nl(pm.omega0))
    return {"ts": ts / u, "k0": k0 / u, "phi_s": float(potential(pm, -pm.omega0)) / u,
            "f_lo": (fr.T_sb * fr.mu_cb - pm.T0) / u, "tmin": pm.t_min_s, "tmax": pm.t_max_s}


def _rows(pm: PracticalMatrices) -> dict[str, NDArray[np.float64]]:
    from ..practical import selectors

    sel = selectors(pm)
    n_z = pm.m.n_Z
    e1 = np.zeros((n_z, 1))
    e1[0, 0] = 1.0
    r = sel["pi2"] - pm.T0_s * sel["pi3"]
    G_Z = pm.m.D_N @ sel["E"] - pm.alpha2_s * (e1 @ r)
    return {"pi1": sel["pi1"], "T": sel["pi2"], "one": sel["pi3"], "f": r,
            "theta": sel["pi1"] + pm.omega0 * sel["pi3"], "G_Z": G_Z, "zdot": G_Z[0:1],
            "Ft": sel["F_tilde"]}


def _unit(row: NDArray[np.float64]) -> NDArray[np.float64]:
    return row / np.max(np.abs(row))


def mode_regions(pm: PracticalMatrices, opts: ModeOptions) -> tuple[Region, ...]:
    """The three friction modes with their facts (see the module docstring).

    Parameters
    ----------
    pm
        Theorem 2 data.
    opts
        Which facts to include (``opts.slope``).

    Returns
    -------
    tuple of Region
        Forward slip, backward slip, stuck.
    """
    k = _consts(pm)
    w = _rows(pm)
    one, T, th, z = w["one"], w["T"], w["theta"], w["pi1"]
    fwd = [th, T - k["tmin"] * one, k["tmax"] * one - T]
    quad_fwd: list[NDArray] = []
    if opts.slope:
        fwd.append(w["f"] - k["k0"] * z)  # convex T_nl above its tangent at Omega0
        quad_fwd.append(-0.5 * he(z.T @ w["f"]))  # decreasing: z1~ f <= 0
    # backward slip: the quadratic stick-valid facts only (T^2 <= T_max^2, theta T >= 0,
    # theta (T + T_min) >= 0); with its affine facts and their products the region admits
    # a uniform decrease of V, which drives the multipliers (and the solver) off scale
    bwd = [-th, -T - k["tmin"] * one, T + k["tmax"] * one]
    stuck = [k["ts"] * one - T, k["ts"] * one + T]
    eq = np.vstack([_unit(th), _unit(w["zdot"])])
    phi_b = k["phi_s"] * one - (k["ts"] + pm.T0_s) * th
    return (
        Region("slip forward (theta > 0)", tuple(_unit(r) for r in fwd), tuple(quad_fwd),
               None, 0.0 * one),
        Region("slip backward (theta < 0)", tuple(_unit(r) for r in bwd), (), None, phi_b),
        Region("stuck (theta = 0)", tuple(_unit(r) for r in stuck), (), eq,
               k["phi_s"] * one),
    )


def _facts(region: Region, one: NDArray) -> list[NDArray]:
    """Quadratic forms ``>= 0`` on the region: ``l * 1``, ``l_i * l_j`` and the extra ones."""
    rows = region.rows
    out = [0.5 * he(r.T @ one) for r in rows]
    for i in range(len(rows)):
        for j in range(i + 1, len(rows)):
            out.append(0.5 * he(rows[i].T @ rows[j]))
    return out + list(region.quad)


def _base(pm, w, P, p, S1, S2, R1, R2, Q, tau0, v_max, lure):
    """Bound of ``V' + tau0 (V - V_max)`` without the region terms (numpy or cvxpy)."""
    E = np.hstack([np.eye(pm.n_xi), np.zeros((pm.n_xi, 2))])
    Ft, one, G_Z = w["Ft"], w["one"], w["G_Z"]
    out = E.T @ theta_N(pm.m, P, S1, S2, R1, R2, Q) @ E
    out = out - pm.alpha2_s * he(w["f"].T @ (P[0:1, :] @ Ft))
    out = out + tau0 * (Ft.T @ P @ Ft) - (tau0 * v_max) * (one.T @ one)
    out = out + he(one.T @ (p.T @ G_Z)) + tau0 * he(Ft.T @ p @ one)
    if lure is not None:
        out = out + lure * he(w["f"].T @ w["zdot"])
    return out


def _gamma(pm, S1, S2, R1, R2, Q, tau0, x):
    e11 = np.array([[1.0, 0.0], [0.0, 0.0]])
    e22 = np.array([[0.0, 0.0], [0.0, 1.0]])
    W = (S1 + x * R1) * e11 + (S2 + (1.0 - x) * R2) * e22
    return gamma_extra(pm.m, S1, S2, R1, R2, Q, x) - tau0 * W


def _eps_weights(pm: PracticalMatrices) -> NDArray[np.float64]:
    wt = np.ones(pm.m.n_Z)
    for k in range(pm.m.N + 1):
        wt[2 + 2 * k : 4 + 2 * k] = 0.5 * (2 * k + 1)
    return wt


def _region_matrix(base, region, one, taus, lam, lure, tau0):
    out = base
    for t, C in zip(taus, _facts(region, one), strict=True):
        out = out + t * C
    if region.equality is not None and lam is not None:
        out = out + region.equality.T @ lam + lam.T @ region.equality
    if lure is not None:
        out = out + (tau0 * lure) * he(region.phi_row.T @ one)
    return out


def _shift_vectors(pm, p, lure, f_lo):
    e1 = np.zeros((pm.m.n_Z, 1))
    e1[0, 0] = 1.0
    return [p] if lure is None else [p, p + (lure * f_lo) * e1]


#: Box on the S-procedure multipliers: keeps the SDP compact (any point inside is as valid).
_CAP = 3e4


def _build(pm: PracticalMatrices, tau0: float, opts: ModeOptions):
    """Variables and constraints of the mode LMI; ``t`` is the (shared) strictness margin."""
    import cvxpy as cp

    m, w, k = pm.m, _rows(pm), _consts(pm)
    nZ, nb = m.n_Z, pm.n_bar
    v = {"P": cp.Variable((nZ, nZ), symmetric=True),
         "p": cp.Variable((nZ, 1)) if opts.shift else np.zeros((nZ, 1)),
         "S1": cp.Variable(), "S2": cp.Variable(), "R1": cp.Variable(nonneg=True),
         "R2": cp.Variable(nonneg=True), "v_max": cp.Variable(), "rho2": cp.Variable(),
         "lure": cp.Variable(nonneg=True) if opts.lure else None, "t": cp.Variable(),
         "Qs": [], "taus": [], "lams": []}
    P, p, S1, S2, R1, R2, lure, t = (v[n] for n in ("P", "p", "S1", "S2", "R1", "R2",
                                                     "lure", "t"))
    cons = [S1 >= 0.5, S2 >= 0.5]
    for reg in mode_regions(pm, opts):
        Q = cp.Variable((2, 2), symmetric=True)
        tv = cp.Variable(len(_facts(reg, w["one"])), nonneg=True)
        lam = None if reg.equality is None else cp.Variable(reg.equality.shape)
        base = _base(pm, w, P, p, S1, S2, R1, R2, Q, tau0, v["v_max"], lure)
        X = _region_matrix(base, reg, w["one"], [tv[i] for i in range(tv.size)], lam, lure,
                           tau0)
        cons += [0.5 * (X + X.T) << -t * np.eye(nb), Q >> t * np.eye(2), tv <= _CAP]
        if lam is not None:
            cons.append(cp.abs(lam) <= _CAP)
        for x in (0.0, 1.0):
            G = _gamma(pm, S1, S2, R1, R2, Q, tau0, x)
            cons.append(0.5 * (G + G.T) >> t * np.eye(2))
        v["Qs"].append(Q)
        v["taus"].append(tv)
        v["lams"].append(lam)
    M = P + S_N(m, S1, S2) - np.diag(_eps_weights(pm))
    corner = v["rho2"] - v["v_max"] + (0 if lure is None else 2 * k["phi_s"] * lure)
    for q in _shift_vectors(pm, p, lure, k["f_lo"]):
        K = cp.bmat([[M, q], [q.T, cp.reshape(corner, (1, 1), order="C")]])
        cons.append(0.5 * (K + K.T) >> 0)
    return v, cons


#: Clarabel settings tried in turn: the defaults, then without presolve and with a smaller
#: static regularisation (the mode LMIs mix multipliers of ~1e3 with margins of ~1e-5).
_SETTINGS: tuple[dict, ...] = ({}, {"presolve_enable": False,
                                    "static_regularization_constant": 1e-7, "max_iter": 300})


def _run(problem) -> str:
    import cvxpy as cp

    status = "solver_error"
    for kw in _SETTINGS:
        try:
            with warnings.catch_warnings():
                warnings.simplefilter("ignore")
                problem.solve(solver=cp.CLARABEL, **kw)
        except cp.error.SolverError:
            continue
        from ..lmi import finite_status

        status = finite_status(problem, str(problem.status))  # NaN entries: inconclusive
        if status == "optimal":
            break
    return status


def value(x) -> NDArray[np.float64]:
    """The solved value of a cvxpy expression (or a constant) as a float array."""
    return np.asarray(x.value if hasattr(x, "value") else x, dtype=float)


def symmetric_value(x) -> NDArray[np.float64]:
    """The solved value of a symmetric matrix variable, symmetrised (solver rounding)."""
    m = value(x)
    return 0.5 * (m + m.T)


def shared_fields(v: dict) -> dict[str, Any]:
    """The solved fields every mode-family certificate shares: kernels, region multipliers,
    Lur'e weight and level (nonnegative ones clipped at 0 against solver rounding)."""
    return dict(
        S1=float(v["S1"].value), S2=float(v["S2"].value),
        R1=max(float(v["R1"].value), 0.0), R2=max(float(v["R2"].value), 0.0),
        Qs=tuple(symmetric_value(Q) for Q in v["Qs"]),
        taus=tuple(np.maximum(value(t), 0.0) for t in v["taus"]),
        lams=tuple(None if lam is None else value(lam) for lam in v["lams"]),
        lure=0.0 if v.get("lure") is None else max(float(v["lure"].value), 0.0),
        v_max=float(v["v_max"].value),
    )


def mode_certificate(v: dict, tau0: float) -> ModeCertificate:
    """The :class:`ModeCertificate` of solved variables ``v`` at decay multiplier ``tau0``."""
    return ModeCertificate(P=symmetric_value(v["P"]), p=value(v["p"]).reshape(-1, 1),
                           tau0=float(tau0), **shared_fields(v))


def solve_modes(pm: PracticalMatrices, tau0: float, opts: ModeOptions):
    """Minimise the certified radius ``rho`` at a fixed ``tau0`` (two SDPs, Clarabel).

    Phase 1 minimises ``rho^2`` with a tiny margin; the optimum sits on the boundary of
    the feasible set, where the solver is often "inaccurate".  Phase 2 fixes
    ``rho^2 <= (1 + opts.slack) rho_1^2`` and maximises the common margin ``t``: an interior
    point whose numpy re-verification has room to spare (retried with 5 and 100 times the
    slack when the solver is inaccurate or a margin fails).  Returns
    ``(status, ModeCertificate or None)`` (the status of the last phase run).

    Parameters
    ----------
    pm
        Theorem 2 data.
    tau0
        Multiplier of ``V - V_max`` (fixed: the problem is an LMI for fixed ``tau0``).
    opts
        :class:`ModeOptions`.

    Returns
    -------
    tuple
        ``(status, certificate)``; verify it with :func:`verify_modes`.
    """
    v, cons = _build(pm, tau0, opts)
    return two_phase(v, cons, opts, key="P", make=lambda: mode_certificate(v, tau0),
                     verify=lambda cert: verify_modes(pm, cert, opts))


def two_phase(v: dict, cons: list, opts, *, key: str, make, verify,
              ladder: tuple[float, ...] = (1.0, 5.0, 100.0)):
    """The two SDPs every mode-family method solves (:func:`solve_modes`).

    Parameters
    ----------
    v, cons
        The problem's variables (with ``"rho2"``, ``"t"`` and ``key``) and constraints.
    opts
        Options with ``margin``, ``slack`` and ``max_margin``.
    key
        Name of the variable whose value says the solver returned a point.
    make
        ``make()`` builds the certificate from the solved variables.
    verify
        ``verify(certificate)`` returns its numpy margins.
    ladder
        Multiples of ``opts.slack`` tried in turn for phase 2.

    Returns
    -------
    tuple
        ``(status of the last phase run, certificate or None)``.
    """
    import cvxpy as cp

    status = _run(cp.Problem(cp.Minimize(v["rho2"]), cons + [v["t"] == opts.margin]))
    target = v["rho2"].value
    if target is None or not math.isfinite(float(target)):
        return status, None
    target, cert = float(target), None
    # a looser target when the first is too tight (phase 1 may stop "inaccurate" below the
    # true optimum: then the best margin ``t`` is negative)
    # phase 2 is compiled once: each rung of the ladder only changes the bound on rho^2
    # (a parameter), and cvxpy re-applies it instead of compiling the LMI again
    bound = cp.Parameter(nonneg=True)
    phase2 = cp.Problem(cp.Maximize(v["t"]),
                        cons + [v["rho2"] <= bound, v["t"] <= opts.max_margin])
    for slack in (f * opts.slack for f in ladder):
        bound.value = (1.0 + slack) * target
        status = _run(phase2)
        if v[key].value is None:
            continue
        cert = make()
        if v["t"].value is None or float(v["t"].value) <= 0:
            continue
        if status == "optimal" and min(verify(cert).values()) > 0:
            break
    return status, cert


def radius_from_certificate(pm: PracticalMatrices, cert: ModeCertificate) -> dict[str, float]:
    """The certified radius recomputed from the numeric certificate (module docstring).

    Parameters
    ----------
    pm
        Theorem 2 data.
    cert
        A :class:`ModeCertificate`.

    Returns
    -------
    dict
        ``eps`` (``V - V_max >= eps (||X~||_H^2 - rho^2)``) and ``rho`` (``inf`` if none).
    """
    k = _consts(pm)
    M = cert.P + S_N(pm.m, cert.S1, cert.S2)
    M = 0.5 * (M + M.T)
    d = 1.0 / np.sqrt(_eps_weights(pm))
    eps_max = min(float(np.linalg.eigvalsh(d[:, None] * M * d[None, :])[0]),
                  2.0 * cert.S1, 2.0 * cert.S2)
    if not eps_max > 0:
        return {"eps": eps_max, "rho": math.inf}
    lure = cert.lure if cert.lure > 0 else None
    qs = [q.ravel() for q in _shift_vectors(pm, cert.p, lure, k["f_lo"])]
    W = np.diag(_eps_weights(pm))

    def rho2(eps: float) -> float:
        A = M - eps * W
        worst = max(float(q @ np.linalg.solve(A, q)) for q in qs)
        return (cert.v_max - 2.0 * cert.lure * k["phi_s"] + worst) / eps

    eps, r2 = best_eps(rho2, eps_max)
    return {"eps": eps, "rho": math.sqrt(r2) if r2 > 0 else math.inf}


def best_eps(rho2, eps_max: float) -> tuple[float, float]:
    """Minimise ``rho^2(eps)`` over ``0 < eps < eps_max`` (every such ``eps`` is valid).

    Any ``eps`` for which ``M - eps E`` is positive definite and ``S >= eps I / 2`` gives a
    ball; at ``eps -> eps_max`` the matrix ``M - eps E`` becomes singular and
    ``q^T (M - eps E)^{-1} q`` blows up, so the best ``eps`` sits strictly inside (about
    ``0.999 eps_max`` on the paper's data, 5% smaller radius than ``eps_max (1 - 1e-6)``).
    A log-spaced grid in ``1 - eps / eps_max`` and a bounded Brent refinement; the
    returned radius is the value of ``rho2`` at the returned ``eps`` (no extrapolation).

    Parameters
    ----------
    rho2
        Callable ``eps -> rho^2`` (finite for ``0 < eps < eps_max``).
    eps_max
        The supremum of the admissible ``eps``.

    Returns
    -------
    tuple of float
        ``(eps, rho2(eps))``.
    """
    from scipy.optimize import minimize_scalar

    gaps = np.concatenate([np.logspace(-9, -1, 33), np.linspace(0.15, 0.95, 17)])
    grid = eps_max * (1.0 - gaps)
    vals = np.array([rho2(float(e)) for e in grid])
    vals = np.where(np.isfinite(vals), vals, np.inf)
    i = int(np.argmin(vals))
    lo, hi = grid[min(i + 1, grid.size - 1)], grid[max(i - 1, 0)]
    best_e, best_v = float(grid[i]), float(vals[i])
    if hi > lo:
        res = minimize_scalar(rho2, bounds=(float(lo), float(hi)), method="bounded",
                              options={"xatol": 1e-12 * eps_max})
        if np.isfinite(res.fun) and res.fun < best_v:
            best_e, best_v = float(res.x), float(rho2(float(res.x)))
    return best_e, best_v


def verify_modes(pm: PracticalMatrices, cert: ModeCertificate,
                 opts: ModeOptions) -> dict[str, float]:
    """Eigenvalue margins of every condition, recomputed with numpy (positive = holds).

    Parameters
    ----------
    pm
        Theorem 2 data.
    cert
        A :class:`ModeCertificate`.
    opts
        The options it was solved with.

    Returns
    -------
    dict
        ``Xi[mode]`` (``-lambda_max``), ``Q[mode]``, ``Gamma_0[mode]``, ``Gamma_1[mode]``
        (``lambda_min``) and ``S``.
    """
    w = _rows(pm)
    c = cert
    lure = c.lure if opts.lure else None
    out: dict[str, float] = {"S": float(min(c.S1, c.S2))}
    for i, reg in enumerate(mode_regions(pm, opts)):
        Q = c.Qs[i]
        base = _base(pm, w, c.P, c.p, c.S1, c.S2, c.R1, c.R2, Q, c.tau0, c.v_max, lure)
        X = _region_matrix(base, reg, w["one"], list(c.taus[i]), c.lams[i], lure, c.tau0)
        tag = reg.name.split(" (")[0]
        out[f"Xi[{tag}]"] = float(-np.linalg.eigvalsh(0.5 * (X + X.T))[-1])
        out[f"Q[{tag}]"] = float(np.linalg.eigvalsh(Q)[0])
        for x in (0.0, 1.0):
            G = _gamma(pm, c.S1, c.S2, c.R1, c.R2, Q, c.tau0, x)
            out[f"Gamma_{int(x)}[{tag}]"] = float(np.linalg.eigvalsh(0.5 * (G + G.T))[0])
    return out
