"""Slope-restricted friction through first-order Zames-Falb filters (method ``"slope"``).

This module extends the mode certificate of :mod:`drilltutor.sharp._modes` with the *slope*
information of the friction law, used through a dynamic multiplier of Zames-Falb type
(an integral quadratic constraint with a first-order filter, in the spirit of Barreau,
Scherer, Gouaisbaut and Seuret, IFAC 2020), written in the time domain so that it holds for
the set-valued (stick-slip) dynamics and under the exponential weighting ``tau0`` of the
level-set argument.

What is assumed about the friction (the paper's Eq. (2), ``mu_sb > mu_cb``)
-------------------------------------------------------------------------
With ``theta = z1``, ``z = z1~ = theta - Omega0``, ``T`` the applied nonlinear friction
(a selection of the set-valued law: ``T_nl(theta)`` while slipping, ``T`` in
``[-T_sb mu_sb, T_sb mu_sb]`` while stuck) and ``f = T - T0``:

* on each slip half line ``T_nl`` has slope ``T_nl' >= s = -T_sb (mu_sb - mu_cb) gamma_b``
  (its slope at ``theta = 0^+``; the law is convex on ``theta > 0``), and at
  ``theta = 0`` the set-valued law jumps *up* from ``-T_sb mu_sb`` to ``T_sb mu_sb``.
  Hence ``g(theta) = T - s theta`` is a monotone (non-decreasing, set-valued) relation:
  slope restricted to ``[0, inf]``, the jump included.  This is the only assumption; it is
  the slope restriction of the paper's Eq. (2) on the slip intervals plus the stick
  inclusion;
* so ``G(z) = Phi(z) - s z^2 / 2`` (``Phi`` the Lur'e potential of :mod:`._modes`) is
  convex, ``G(0) = 0``, ``G >= 0``, and ``w = f - s z`` is a subgradient of ``G`` at ``z``
  at every instant (while stuck too: the stuck torque lies in the jump).

The filter inequality (a hard, exponentially weighted Zames-Falb IQC)
---------------------------------------------------------------------
For a pole ``a > tau0`` let ``psi' = a (z - psi)`` (a low-pass copy of ``z``) and
``eta' = a (G(z) - eta)`` with ``eta(0) = G(psi(0))``; both are *virtual* states of the
analysis (any initial value works: the conclusion is about the attractor).  Then

1. subgradient: ``w (z - psi) >= G(z) - G(psi)``;
2. Jensen along the filter: ``d/dt (eta - G(psi)) >= -a (eta - G(psi))`` (by the
   subgradient inequality at ``psi``), so ``eta >= G(psi) >= 0`` for all time.

Hence ``w (z - psi) - G(z) + eta >= 0`` at every instant, an instantaneous quadratic
inequality once ``G(z)`` is bounded: ``G(z) <= Phi_row + |s| z^2 / 2`` per friction mode,
with ``Phi_row`` the affine upper bounds of ``Phi`` of :mod:`._modes` (tangents of the
concave pieces of ``Phi``; exact while stuck).

Lyapunov functional
-------------------
``V = Za^T Pa Za + 2 pa^T Za + int_0^1 chi~^T W chi~ + 2 lambda Phi(z) + sum_i kappa_i eta_i``
with ``Za = [Z; psi_1; ...; psi_k]`` (``k`` poles), ``kappa_i >= 0``.  Adding the filter
inequality with the multiplier ``kappa_i (a_i - tau0) >= 0`` to
``V' + tau0 (V - V_max)`` cancels every ``eta_i`` term exactly, and leaves
``kappa_i (a_i - tau0) w (z - psi_i) + kappa_i tau0 G(z)``; with the bound on ``G`` this is
a quadratic form in ``xa = [xi_bar; psi]`` per friction mode, and the mode S-procedure of
:mod:`._modes` (facts, Finsler equality while stuck, the rigorous Bessel/decay form of
Theorem 2) is applied unchanged on ``xa``.  ``kappa = 0`` and a tiny ``psi`` block recover
the ``"shifted"`` certificate, so the method can only tighten it (up to solver accuracy).

Ball.  ``eta_i >= 0`` is dropped from ``V`` and, with ``Ma = Pa + diag(S_N, 0)``,
``[[Ma - eps diag(E, 0), q], [q^T, eps rho^2 - V_max + 2 lambda Phi_s]] >= 0`` for ``q`` in
``{pa, pa + lambda f_lo e1}`` gives ``V - V_max >= eps (||X~||_H^2 - rho^2)`` for every value
of the filter states.

Verification re-computes with numpy every region matrix's largest eigenvalue, ``Q``,
``Gamma_0, Gamma_1``, ``S`` and the filter block of ``Ma``; the radius is recomputed from the
numeric certificate (:func:`radius_slope`).  :func:`drilltutor.sharp.slope_facts_along`
integrates ``psi, eta`` along simulated trajectories and checks the filter inequality,
``eta >= G(psi)``, the torque filters' box and the mode bounds on ``G``.

How far it gets (paper's point, ``tau0 = 0.97 * 2 mu_max``)
----------------------------------------------------------
``rho = 157.83 / 152.02 / 150.87`` at ``N = 3 / 5 / 7`` against ``157.83 / 152.04 / 150.85``
for ``"shifted"``: the slope information is valid and verified but inactive.  The optimal
``kappa`` is ~``3e-5`` (the Zames-Falb term is almost switched off) and the ``psi`` block of
``Pa`` is large (~``6e3``): the LMI keeps the filter state out of ``V`` instead of using it.
Two torque filters give 154.8 at ``N = 3`` and nothing at ``N = 5``.  Yet the family itself
seems to have room: :func:`drilltutor.sharp.necessary_radius` with one ``psi`` (pole 0.05)
estimates ~84 on the simulated trajectories against ~116 without it (estimates from finite
trajectories and often inaccurate solves, not proofs).  The loss is that the
S-procedure must hold for *every* value of the virtual state, whereas along solutions
``psi`` is tied to the past of ``z1~``; the only link the LMI sees is the filter dynamics
(and the monotonicity, which bounds the friction, not ``psi``).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from ..friction import FrictionLaw
from ..theorem1 import S_N, he
from ._modes import (
    _CAP,
    FamilyFields,
    ModeOptions,
    Region,
    _base,
    _consts,
    _eps_weights,
    _facts,
    _gamma,
    _rows,
    _unit,
    best_eps,
    mode_regions,
    potential,
    shared_fields,
    symmetric_value,
    two_phase,
    value,
)

__all__ = ["SlopeOptions", "SlopeCertificate", "solve_slope", "verify_slope",
           "radius_slope", "slope_lower", "convex_potential"]


@dataclass(frozen=True)
class SlopeOptions:
    """Options of the slope (Zames-Falb filter) certificate.

    Parameters
    ----------
    poles
        Filter rates ``a_i`` [1/s] (each must exceed ``tau0``) of the Zames-Falb filters of
        ``z1~``; one virtual state ``psi`` (and one ``eta``) each.
    torque_poles
        Rates [1/s] of low-pass copies ``psi_T' = a (f - psi_T)`` of the friction deviation
        (no multiplier: a bounded memory state, ``T0 + psi_T`` in ``[-T_max, T_max]`` since
        the applied torque is; the box and its products enter every mode's S-procedure).
    shift, lure
        As :class:`drilltutor.sharp.ModeOptions` (free linear term, Lur'e potential).
    margin, slack, max_margin
        Strictness and two-phase solve settings, as :class:`~drilltutor.sharp.ModeOptions`.
    """

    poles: tuple[float, ...] = (0.05,)
    torque_poles: tuple[float, ...] = ()
    shift: bool = True
    lure: bool = False
    margin: float = 1e-9
    slack: float = 0.01
    max_margin: float = 1e-2

    def modes(self) -> ModeOptions:
        """The :class:`~drilltutor.sharp.ModeOptions` whose friction modes are reused."""
        return ModeOptions(shift=self.shift, lure=self.lure, slope=True, margin=self.margin,
                           slack=self.slack, max_margin=self.max_margin)


@dataclass(frozen=True)
class SlopeCertificate(FamilyFields):
    """Numeric decision variables of one slope solve.

    Attributes
    ----------
    Pa, pa : numpy.ndarray
        Quadratic and linear weights of ``Za = [Z; psi]`` in ``V``.
    S1, S2, R1, R2 : float
        The kernel ``W(x)`` (as :class:`~drilltutor.sharp.ModeCertificate`).
    Qs, taus, lams
        Per friction mode: boundary matrix, S-procedure and Finsler multipliers.
    lure : float
        Lur'e weight ``lambda >= 0``.
    kappas : numpy.ndarray
        Weights ``kappa_i >= 0`` of the filter states ``eta_i`` in ``V``.
    poles, torque_poles : tuple of float
        The filter rates of ``z1~`` and of the friction deviation.
    tau0, v_max : float
        Decay multiplier and level ``V_max``.
    """

    Pa: NDArray[np.float64]
    pa: NDArray[np.float64]
    kappas: NDArray[np.float64]
    poles: tuple[float, ...]
    torque_poles: tuple[float, ...] = ()


def slope_lower(pm) -> float:
    """Smallest slope ``s = -T_sb (mu_sb - mu_cb) gamma_b`` of ``T_nl`` on a slip interval.

    Parameters
    ----------
    pm
        Theorem 2 data (:func:`drilltutor.practical.build_practical`).

    Returns
    -------
    float
        ``s`` in N m s/rad (``T_nl'(0^+)``; the law is convex on ``theta > 0``).
    """
    return float(FrictionLaw(pm.m.params.friction).dT_nl(0.0))


def convex_potential(pm, z: NDArray | float) -> NDArray[np.float64]:
    """``G(z) = Phi(z) - s z^2 / 2`` (convex, ``>= 0``), in N m rad/s.

    Parameters
    ----------
    pm
        Theorem 2 data.
    z
        Values of ``z1~`` [rad/s].

    Returns
    -------
    numpy.ndarray
    """
    z = np.asarray(z, dtype=float)
    return potential(pm, z) - 0.5 * slope_lower(pm) * z**2


def _layout(pm, poles: tuple[float, ...], torque_poles: tuple[float, ...] = ()) -> dict:
    """Rows and maps on ``xa = [xi_bar; psi; psi_T]`` (one entry per pole)."""
    w, nb, nZ = _rows(pm), pm.n_bar, pm.m.n_Z
    k = len(poles) + len(torque_poles)
    na = nb + k
    J = np.hstack([np.eye(nb), np.zeros((nb, k))])
    psi = np.hstack([np.zeros((k, nb)), np.eye(k)])
    z, f = w["pi1"] @ J, w["f"] @ J
    inputs = [(a, z) for a in poles] + [(a, f) for a in torque_poles]
    Fa = np.vstack([w["Ft"] @ J, psi])
    Ga = np.vstack([w["G_Z"] @ J] + [a * (u - psi[i:i + 1])
                                     for i, (a, u) in enumerate(inputs)])
    Ez = np.hstack([np.eye(nZ), np.zeros((nZ, k))])
    s = slope_lower(pm) / pm.torque_unit
    one = w["one"] @ J
    tmax, t0 = pm.t_max_s, pm.T0_s
    # T0 + psi_T stays in [-T_max, T_max]: a convex combination of applied torques
    box = [r for i in range(len(poles), k)
           for r in (psi[i:i + 1] + (tmax + t0) * one, (tmax - t0) * one - psi[i:i + 1])]
    return {"w": w, "J": J, "psi": psi, "z": z, "Fa": Fa, "Ga": Ga, "Ez": Ez, "na": na,
            "one": one, "wrow": (w["f"] - s * w["pi1"]) @ J, "s": s, "box": box}


def _lift(L, reg: Region) -> Region:
    """A friction mode on ``xa``: its facts lifted, plus the torque filters' box."""
    J = L["J"]
    return Region(reg.name, tuple(r @ J for r in reg.rows) + tuple(_unit(b) for b in L["box"]),
                  tuple(J.T @ C @ J for C in reg.quad),
                  None if reg.equality is None else reg.equality @ J, reg.phi_row @ J)


def _region_matrix(pm, L, reg, poles, c, tau0):
    """Upper bound of ``V' + tau0 (V - V_max)`` on one lifted friction mode (numpy or cvxpy)."""
    J, Fa, Ga, Ez, one, z = L["J"], L["Fa"], L["Ga"], L["Ez"], L["one"], L["z"]
    Pa, pa = c["Pa"], c["pa"]
    P, pZ = Pa[: Ez.shape[0], : Ez.shape[0]], pa[: Ez.shape[0]]
    base = _base(pm, L["w"], P, pZ, c["S1"], c["S2"], c["R1"], c["R2"], c["Q"], tau0,
                 c["v_max"], c["lure"])
    out = J.T @ base @ J
    # the Z block's derivative is in ``_base`` (PDE identity of Theorem 1); only the filter
    # rows and cross terms are added here
    Px = Pa - Ez.T @ P @ Ez
    px = pa - Ez.T @ pZ
    out = out + he(Fa.T @ Px @ Ga) + tau0 * (Fa.T @ Px @ Fa)
    out = out + he(one.T @ (px.T @ Ga)) + tau0 * he(Fa.T @ px @ one)
    phi = reg.phi_row
    gbound = 0.5 * he(phi.T @ one) + (0.5 * abs(L["s"])) * (z.T @ z)  # G(z) <= this
    for i, a in enumerate(poles):
        zf = z - L["psi"][i:i + 1]
        out = out + c["kappas"][i] * ((0.5 * (a - tau0)) * he(L["wrow"].T @ zf)
                                      + tau0 * gbound)
    for t, C in zip(c["taus"], _facts(reg, one), strict=True):
        out = out + t * C
    if reg.equality is not None and c["lam"] is not None:
        out = out + reg.equality.T @ c["lam"] + c["lam"].T @ reg.equality
    if c["lure"] is not None:
        out = out + (tau0 * c["lure"]) * he(phi.T @ one)
    return out


def _ball(pm, L, c, k_phi_s, f_lo):
    """The ball matrices ``[[Ma - diag(E, 0), q], [q^T, rho^2 - V_max + 2 lambda Phi_s]]``."""
    Ez = L["Ez"]
    Ma = c["Pa"] + Ez.T @ (S_N(pm.m, c["S1"], c["S2"]) - np.diag(_eps_weights(pm))) @ Ez
    e1 = np.zeros((Ez.shape[1], 1))
    e1[0, 0] = 1.0
    qs = [c["pa"]] if c["lure"] is None else [c["pa"], c["pa"] + (c["lure"] * f_lo) * e1]
    return Ma, qs


def _build(pm, tau0: float, opts: SlopeOptions):
    import cvxpy as cp

    _check_poles(opts.poles, tau0)
    _check_poles(opts.torque_poles, tau0, empty=True)
    L, k = _layout(pm, opts.poles, opts.torque_poles), _consts(pm)
    nZa = pm.m.n_Z + len(opts.poles) + len(opts.torque_poles)
    nb = L["na"]
    v = {"Pa": cp.Variable((nZa, nZa), symmetric=True),
         "pa": cp.Variable((nZa, 1)) if opts.shift else np.zeros((nZa, 1)),
         "S1": cp.Variable(), "S2": cp.Variable(), "R1": cp.Variable(nonneg=True),
         "R2": cp.Variable(nonneg=True), "v_max": cp.Variable(), "rho2": cp.Variable(),
         "lure": cp.Variable(nonneg=True) if opts.lure else None, "t": cp.Variable(),
         "kappas": cp.Variable(len(opts.poles), nonneg=True), "Qs": [], "taus": [],
         "lams": []}
    cons = [v["S1"] >= 0.5, v["S2"] >= 0.5, v["kappas"] <= _CAP]
    for reg in (_lift(L, r) for r in mode_regions(pm, opts.modes())):
        Q = cp.Variable((2, 2), symmetric=True)
        tv = cp.Variable(len(_facts(reg, L["one"])), nonneg=True)
        lam = None if reg.equality is None else cp.Variable((reg.equality.shape[0], nb))
        c = dict(v, Q=Q, taus=[tv[i] for i in range(tv.size)], lam=lam,
                 kappas=[v["kappas"][i] for i in range(len(opts.poles))])
        X = _region_matrix(pm, L, reg, opts.poles, c, tau0)
        cons += [0.5 * (X + X.T) << -v["t"] * np.eye(nb), Q >> v["t"] * np.eye(2),
                 tv <= _CAP]
        if lam is not None:
            cons.append(cp.abs(lam) <= _CAP)
        for x in (0.0, 1.0):
            G = _gamma(pm, v["S1"], v["S2"], v["R1"], v["R2"], Q, tau0, x)
            cons.append(0.5 * (G + G.T) >> v["t"] * np.eye(2))
        v["Qs"].append(Q)
        v["taus"].append(tv)
        v["lams"].append(lam)
    Ma, qs = _ball(pm, L, v, k["phi_s"], k["f_lo"])
    corner = v["rho2"] - v["v_max"] + (0 if v["lure"] is None else
                                       2 * k["phi_s"] * v["lure"])
    for q in qs:
        K = cp.bmat([[Ma, q], [q.T, cp.reshape(corner, (1, 1), order="C")]])
        cons.append(0.5 * (K + K.T) >> 0)
    return v, cons


def _check_poles(poles, tau0: float, empty: bool = False) -> None:
    from ..errors import ParameterError

    if (not poles and not empty) or any(not (math.isfinite(a) and a > tau0) for a in poles):
        raise ParameterError(f"poles must be finite and > tau0 = {tau0:g}, got {poles!r}")


def _certificate(v, tau0: float, poles, torque_poles=()) -> SlopeCertificate:
    return SlopeCertificate(
        Pa=symmetric_value(v["Pa"]), pa=value(v["pa"]).reshape(-1, 1),
        kappas=np.maximum(value(v["kappas"]), 0.0), poles=tuple(float(a) for a in poles),
        tau0=float(tau0), torque_poles=tuple(float(a) for a in torque_poles),
        **shared_fields(v))


def solve_slope(pm, tau0: float, opts: SlopeOptions):
    """Minimise the certified radius at a fixed ``tau0`` (two SDPs, as :func:`solve_modes`).

    Parameters
    ----------
    pm
        Theorem 2 data.
    tau0
        Decay multiplier (smaller than every pole).
    opts
        :class:`SlopeOptions`.

    Returns
    -------
    tuple
        ``(status, SlopeCertificate or None)``; verify it with :func:`verify_slope`.
    """
    v, cons = _build(pm, tau0, opts)
    return two_phase(v, cons, opts, key="Pa",
                     make=lambda: _certificate(v, tau0, opts.poles, opts.torque_poles),
                     verify=lambda cert: verify_slope(pm, cert, opts))


def _values(cert: SlopeCertificate, i: int, lure) -> dict:
    return {"Pa": cert.Pa, "pa": cert.pa, "S1": cert.S1, "S2": cert.S2, "R1": cert.R1,
            "R2": cert.R2, "Q": cert.Qs[i], "v_max": cert.v_max, "lure": lure,
            "kappas": list(cert.kappas), "taus": list(cert.taus[i]), "lam": cert.lams[i]}


def verify_slope(pm, cert: SlopeCertificate, opts: SlopeOptions) -> dict[str, float]:
    """Eigenvalue margins of every condition, recomputed with numpy (positive = holds).

    Parameters
    ----------
    pm
        Theorem 2 data.
    cert
        A :class:`SlopeCertificate`.
    opts
        The options it was solved with (its friction modes and ``lure``).

    Returns
    -------
    dict
        ``Xi[mode]``, ``Q[mode]``, ``Gamma_0[mode]``, ``Gamma_1[mode]`` (as
        :func:`verify_modes`), ``S``, ``filter`` (smallest eigenvalue of the filter block of
        ``Pa``) and ``pole`` (``min a_i - tau0``).
    """
    L = _layout(pm, cert.poles, cert.torque_poles)
    lure = cert.lure if opts.lure else None
    nZ = pm.m.n_Z
    out = {"S": float(min(cert.S1, cert.S2)),
           "filter": float(np.linalg.eigvalsh(cert.Pa[nZ:, nZ:])[0]),
           "pole": float(min(cert.poles + cert.torque_poles) - cert.tau0)}
    for i, reg in enumerate(_lift(L, r) for r in mode_regions(pm, opts.modes())):
        X = _region_matrix(pm, L, reg, cert.poles, _values(cert, i, lure), cert.tau0)
        tag = reg.name.split(" (")[0]
        out[f"Xi[{tag}]"] = float(-np.linalg.eigvalsh(0.5 * (X + X.T))[-1])
        out[f"Q[{tag}]"] = float(np.linalg.eigvalsh(cert.Qs[i])[0])
        for x in (0.0, 1.0):
            G = _gamma(pm, cert.S1, cert.S2, cert.R1, cert.R2, cert.Qs[i], cert.tau0, x)
            out[f"Gamma_{int(x)}[{tag}]"] = float(np.linalg.eigvalsh(0.5 * (G + G.T))[0])
    return out


def radius_slope(pm, cert: SlopeCertificate) -> dict[str, float]:
    """The certified radius recomputed from the numeric certificate.

    ``rho^2 = max_q (V_max - 2 lambda Phi_s + q^T (Ma - eps diag(E, 0))^{-1} q) / eps``,
    minimised (:func:`~drilltutor.sharp._modes.best_eps`) over the ``eps`` with
    ``Ma - eps diag(E, 0)`` positive definite (its supremum through the Schur complement of
    the filter block) and ``S >= eps I / 2``.

    Parameters
    ----------
    pm
        Theorem 2 data.
    cert
        A :class:`SlopeCertificate`.

    Returns
    -------
    dict
        ``eps`` and ``rho`` (``inf`` when the certificate gives no ball).
    """
    k, nZ = _consts(pm), pm.m.n_Z
    Ez = np.hstack([np.eye(nZ), np.zeros((nZ, len(cert.poles) + len(cert.torque_poles)))])
    Ma = cert.Pa + Ez.T @ S_N(pm.m, cert.S1, cert.S2) @ Ez
    Ma = 0.5 * (Ma + Ma.T)
    B = Ma[nZ:, nZ:]
    if not float(np.linalg.eigvalsh(B)[0]) > 0:
        return {"eps": -math.inf, "rho": math.inf}
    schur = Ma[:nZ, :nZ] - Ma[:nZ, nZ:] @ np.linalg.solve(B, Ma[nZ:, :nZ])
    d = 1.0 / np.sqrt(_eps_weights(pm))
    eps_max = min(float(np.linalg.eigvalsh(d[:, None] * schur * d[None, :])[0]),
                  2.0 * cert.S1, 2.0 * cert.S2)
    if not eps_max > 0:
        return {"eps": eps_max, "rho": math.inf}
    W = Ez.T @ np.diag(_eps_weights(pm)) @ Ez
    qs = [cert.pa.ravel()]
    if cert.lure > 0:
        e1 = np.zeros(cert.pa.size)
        e1[0] = 1.0
        qs.append(cert.pa.ravel() + cert.lure * k["f_lo"] * e1)

    def rho2(eps: float) -> float:
        A = Ma - eps * W
        worst = max(float(q @ np.linalg.solve(A, q)) for q in qs)
        return (cert.v_max - 2.0 * cert.lure * k["phi_s"] + worst) / eps

    eps, r2 = best_eps(rho2, eps_max)
    return {"eps": eps, "rho": math.sqrt(r2) if r2 > 0 else math.inf}
