"""A nested certificate: a faster decay inside a first certified level set (method ``"nested"``).

Why.  Every certificate of :mod:`drilltutor.sharp._modes` proves
``V' <= -tau0 (V - V_max)`` on the *whole* state space, so ``tau0`` cannot exceed twice the
decay rate that its functional certifies for the linear loop (``tau0 <= 2 mu_N``, below
``2 mu_max`` of the paper's Eq. (23) at every order computed).  The cap belongs to the
functional family, not to the dynamics: the loop's true decay rate is 0.0657, 8.5 ``mu_max``
(:func:`drilltutor.spectrum.true_decay_rate`).  :func:`drilltutor.sharp.necessary_radius`
estimates (from simulated trajectories, not a proof) that this cap, not the friction
description, keeps such certificates above ~6 times the simulated cycle.  Along the cycle
itself a larger rate would do much better (the cycle-only estimate falls from 85 at
``tau0 = 0.97 * 2 mu_max`` to 62 at twice that rate, N = 5).

Construction.  Let ``(V1, V1_max)`` be a verified ``"shifted"`` certificate (step 1).  Its
LMI holds with a strictly positive margin ``t`` on ``xi_bar`` (whose last entry is 1), so
``V1' <= -tau1 (V1 - V1_max) - t``: every solution enters ``Omega1 = {V1 <= V1_max}`` in
finite time and stays there.  Step 2 looks for a second functional ``V2`` of the same family
(own ``P, p, S, R`` and level ``V2_max``) with ``V2' <= -tau2 (V2 - V2_max)`` *on Omega1
only*, ``tau2`` free (larger than ``2 mu_max``): per friction mode, the S-procedure term
``sigma (V1_max - V1)`` (``sigma >= 0``) is added to the region matrix of
:mod:`._modes` -- its finite-dimensional part ``V1_max - Z^T P1 Z - 2 p1^T Z`` on ``xi_bar``,
its integral part ``-sigma int chi~^T W1 chi~`` in the boundary conditions
(``Gamma_x - tau2 W2(x) + sigma W1(x) >= 0`` at ``x = 0, 1``, affine in ``x``).  The friction
modes, their facts and the Finsler equality of the stuck mode are those of
:func:`~drilltutor.sharp._modes.mode_regions`: everything assumed about the friction (the
paper's Eq. (2), the set-valued stick law) is as there, so the proof covers the Filippov
solutions.  Then every solution ends in ``Omega1 ∩ {V2 <= V2_max}``.

Ball.  On that intersection ``V2 - V2_max + mu (V1 / V1_max - 1) <= 0`` for any
``mu >= 0``, and by Bessel ``V2 + mu V1 / V1_max >= Z^T Mc Z + 2 qc^T Z + int r^T Sc r``
with ``k = mu / V1_max``, ``Mc = P2 + S_N(S2) + k (P1 + S_N(S1))``, ``qc = p2 + k p1``,
``Sc = S2 + k S1``; hence
``||X~||_H^2 <= rho^2 = (V2_max + mu + qc^T (Mc - eps E)^{-1} qc) / eps`` for every
``eps`` with ``Mc - eps E > 0`` and ``Sc >= eps I / 2`` (minimised over ``eps``).
(``sigma`` and ``mu`` multiply ``V1 / V1_max``: with ``V1_max ~ 2e4`` unscaled multipliers
of ``1e-4`` next to others of ``1e3`` leave the solver inaccurate.)

How far it gets (paper's point, step 1 from ``"shifted"``; default rates 8, 11, 15 times
``2 mu_max``): 150.3 / 126.3 / 117.2 at N = 3 / 5 / 7 against 157.8 / 152.0 / 150.9 for
step 1 alone (6.6 times the simulated cycle at N = 5).  The first, radius-minimising solve
reaches 125.1 at N = 5; the verified interior point costs the rest.  Adding the
Zames-Falb filter state of :mod:`._slope` to step 2 leaves 125.0: inactive here too.
Rates of 3 or less do not improve on step 1 (the S-procedure term is too weak when the
rate gain is small); 30 and more leave the solver off scale.  A third level inside both
sets (tried, not kept) gets no lower in its first solve (125.4) and has no verifiable
interior point at 1% slack.

Why it stops.  ``sigma (1 - V1 / V1_max)`` helps only *outside* ``Omega1`` and costs
strictness inside, so ``V2`` must still decay at ``tau2`` everywhere in the large ``Omega1``
(radius ~150), including the states along which the family's certified decay is slowest
(long along ``z1~``; the loop itself damps them at 8.5 ``mu_max``, the functional cannot
prove it).  The set ``{V2 <= V2_max}`` has to cover them.  The resulting
intersection is longest along ``z1~`` (semi-axis ~126); on the simulated cycle
``V2 <= 0.04 V2_max`` and ``dV2/dt + tau2 (V2 - V2_max) <= -0.79 tau2 V2_max``, so the
cycle is not what binds.

Verification recomputes with numpy every margin of *both* steps (the step-1 margins are
reported with the prefix ``first:``); the bound is reported only when all are positive.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from ..theorem1 import S_N, he
from ._modes import (
    _CAP,
    ModeCertificate,
    ModeOptions,
    _base,
    _eps_weights,
    _facts,
    _gamma,
    _region_matrix,
    _rows,
    best_eps,
    mode_certificate,
    mode_regions,
    two_phase,
    verify_modes,
)

__all__ = ["NestedOptions", "NestedCertificate", "solve_nested", "verify_nested",
           "radius_nested"]


@dataclass(frozen=True)
class NestedOptions:
    """Options of the nested certificate.

    Parameters
    ----------
    rate_factors
        ``tau2`` tried, as multiples of ``2 mu_max`` (the paper's Eq. (23)); the best
        verified one is kept.
    margin, slack, max_margin
        Strictness and two-phase solve settings of step 2, as
        :class:`~drilltutor.sharp.ModeOptions`.
    """

    rate_factors: tuple[float, ...] = (8.0, 11.0, 15.0)
    margin: float = 1e-9
    slack: float = 0.01
    max_margin: float = 1e-2

    def modes(self) -> ModeOptions:
        """The ``"shifted"`` options of both steps (same friction modes and facts)."""
        return ModeOptions(shift=True, lure=False, margin=self.margin, slack=self.slack,
                           max_margin=self.max_margin)


@dataclass(frozen=True)
class NestedCertificate:
    """Both steps of a nested certificate.

    Attributes
    ----------
    first, second : ModeCertificate
        Step 1 (``V1``, valid everywhere) and step 2 (``V2``, valid on ``V1 <= V1_max``).
    sigmas : tuple of float
        Per friction mode, the multiplier of ``1 - V1 / V1_max >= 0`` in step 2.
    mu : float
        Weight of ``V1 / V1_max - 1`` in the ball condition.
    """

    first: ModeCertificate
    second: ModeCertificate
    sigmas: tuple[float, ...]
    mu: float


def _v1_row(pm, w, c1: ModeCertificate) -> NDArray[np.float64]:
    """``xi_bar`` form of ``1 - (Z^T P1 Z + 2 p1^T Z) / V1_max`` (integral part: Gamma).

    Divided by ``V1_max`` so that ``sigma`` is of order one (``V1_max ~ 2e4`` otherwise
    leaves the solver with ``sigma ~ 1e-4`` next to multipliers of ``1e3``).
    """
    Ft, one = w["Ft"], w["one"]
    return (one.T @ one) - (Ft.T @ c1.P @ Ft + he(Ft.T @ c1.p @ one)) / c1.v_max


def _w1(c1: ModeCertificate, x: float) -> NDArray[np.float64]:
    """``W1(x) / V1_max`` (same scaling as :func:`_v1_row`)."""
    return np.diag([c1.S1 + x * c1.R1, c1.S2 + (1.0 - x) * c1.R2]) / c1.v_max


def _ball(pm, c1, P, p, S1, S2, mu):
    """``Mc`` and ``qc`` of ``V2 + mu V1 / V1_max`` (``mu`` scaled as ``sigma``)."""
    M1 = (c1.P + S_N(pm.m, c1.S1, c1.S2)) / c1.v_max
    Mc = P + S_N(pm.m, S1, S2) + mu * M1
    return Mc, p + (mu / c1.v_max) * c1.p


def _build(pm, c1: ModeCertificate, tau2: float, opts: NestedOptions):
    import cvxpy as cp

    m, w = pm.m, _rows(pm)
    nZ, nb = m.n_Z, pm.n_bar
    v = {"P": cp.Variable((nZ, nZ), symmetric=True), "p": cp.Variable((nZ, 1)),
         "S1": cp.Variable(), "S2": cp.Variable(), "R1": cp.Variable(nonneg=True),
         "R2": cp.Variable(nonneg=True), "v_max": cp.Variable(), "rho2": cp.Variable(),
         "lure": None, "t": cp.Variable(), "mu": cp.Variable(nonneg=True),
         "Qs": [], "taus": [], "lams": [], "sigmas": []}
    P, p, S1, S2, R1, R2, t = (v[n] for n in ("P", "p", "S1", "S2", "R1", "R2", "t"))
    mu = v["mu"]
    # the ball needs the combined kernel S2 + mu S1 >= 1/2 (eps = 1), not each one
    k1 = 1.0 / c1.v_max
    cons = [S1 + (mu * k1) * c1.S1 >= 0.5, S2 + (mu * k1) * c1.S2 >= 0.5, mu <= _CAP]
    v1 = _v1_row(pm, w, c1)
    for reg in mode_regions(pm, opts.modes()):
        Q = cp.Variable((2, 2), symmetric=True)
        tv = cp.Variable(len(_facts(reg, w["one"])), nonneg=True)
        lam = None if reg.equality is None else cp.Variable(reg.equality.shape)
        sig = cp.Variable(nonneg=True)
        base = _base(pm, w, P, p, S1, S2, R1, R2, Q, tau2, v["v_max"], None)
        X = _region_matrix(base, reg, w["one"], [tv[i] for i in range(tv.size)], lam, None,
                           tau2) + sig * v1
        cons += [0.5 * (X + X.T) << -t * np.eye(nb), Q >> t * np.eye(2), tv <= _CAP,
                 sig <= _CAP]
        if lam is not None:
            cons.append(cp.abs(lam) <= _CAP)
        for x in (0.0, 1.0):
            G = _gamma(pm, S1, S2, R1, R2, Q, tau2, x) + sig * _w1(c1, x)
            cons.append(0.5 * (G + G.T) >> t * np.eye(2))
        v["Qs"].append(Q)
        v["taus"].append(tv)
        v["lams"].append(lam)
        v["sigmas"].append(sig)
    Mc, qc = _ball(pm, c1, P, p, S1, S2, mu)
    Mc = Mc - np.diag(_eps_weights(pm))
    corner = v["rho2"] - v["v_max"] - mu
    K = cp.bmat([[Mc, qc], [qc.T, cp.reshape(corner, (1, 1), order="C")]])
    cons.append(0.5 * (K + K.T) >> 0)
    return v, cons


def _certificate(v, c1: ModeCertificate, tau2: float) -> NestedCertificate:
    second = mode_certificate(v, tau2)  # step 2 has no Lur'e term
    return NestedCertificate(first=c1, second=second,
                             sigmas=tuple(max(float(s.value), 0.0) for s in v["sigmas"]),
                             mu=max(float(v["mu"].value), 0.0))


def solve_nested(pm, first: ModeCertificate, tau2: float, opts: NestedOptions):
    """Step 2 at a fixed ``tau2`` given a step-1 certificate (two SDPs, Clarabel).

    Parameters
    ----------
    pm
        Theorem 2 data (:func:`drilltutor.practical.build_practical`).
    first
        A verified ``"shifted"`` :class:`~drilltutor.sharp.ModeCertificate` (no Lur'e term).
    tau2
        Decay multiplier of ``V2`` inside ``V1 <= V1_max`` (may exceed ``2 mu_max``).
    opts
        :class:`NestedOptions`.

    Returns
    -------
    tuple
        ``(status, NestedCertificate or None)``; verify it with :func:`verify_nested`.
    """

    from ..errors import ParameterError

    if first.lure != 0.0:
        raise ParameterError("the step-1 certificate must have no Lur'e term")
    v, cons = _build(pm, first, tau2, opts)
    # a finer ladder than _modes: step 2 loses ~3% of radius per rung at 5x
    return two_phase(v, cons, opts, key="P", make=lambda: _certificate(v, first, tau2),
                     verify=lambda cert: verify_nested(pm, cert, opts),
                     ladder=(1.0, 2.0, 3.0, 5.0, 100.0))


def verify_nested(pm, cert: NestedCertificate, opts: NestedOptions) -> dict[str, float]:
    """Eigenvalue margins of both steps, recomputed with numpy (positive = holds).

    Parameters
    ----------
    pm
        Theorem 2 data.
    cert
        A :class:`NestedCertificate`.
    opts
        The options it was solved with.

    Returns
    -------
    dict
        Step 2: ``Xi[mode]``, ``Q[mode]``, ``Gamma_0[mode]``, ``Gamma_1[mode]`` (with the
        ``sigma`` terms) and ``S`` (the combined kernel ``min(S2 + mu S1)``); step 1: the
        margins of :func:`verify_modes` prefixed ``first:``.
    """
    w, c, c1 = _rows(pm), cert.second, cert.first
    out = {f"first:{k}": val for k, val in verify_modes(pm, c1, opts.modes()).items()}
    k1 = cert.mu / c1.v_max
    out["S"] = float(min(c.S1 + k1 * c1.S1, c.S2 + k1 * c1.S2))
    v1 = _v1_row(pm, w, c1)
    for i, reg in enumerate(mode_regions(pm, opts.modes())):
        Q, sig = c.Qs[i], cert.sigmas[i]
        base = _base(pm, w, c.P, c.p, c.S1, c.S2, c.R1, c.R2, Q, c.tau0, c.v_max, None)
        X = _region_matrix(base, reg, w["one"], list(c.taus[i]), c.lams[i], None,
                           c.tau0) + sig * v1
        tag = reg.name.split(" (")[0]
        out[f"Xi[{tag}]"] = float(-np.linalg.eigvalsh(0.5 * (X + X.T))[-1])
        out[f"Q[{tag}]"] = float(np.linalg.eigvalsh(Q)[0])
        for x in (0.0, 1.0):
            G = _gamma(pm, c.S1, c.S2, c.R1, c.R2, Q, c.tau0, x) + sig * _w1(c1, x)
            out[f"Gamma_{int(x)}[{tag}]"] = float(np.linalg.eigvalsh(0.5 * (G + G.T))[0])
    return out


def radius_nested(pm, cert: NestedCertificate) -> dict[str, float]:
    """The radius of the ball around both level sets, from the numbers of both steps.

    Parameters
    ----------
    pm
        Theorem 2 data both steps were solved for.
    cert
        A :class:`NestedCertificate` (the ball condition of the module docstring).

    Returns
    -------
    dict
        ``eps`` and ``rho`` (``inf`` when the certificate gives no ball).
    """
    c, c1, mu = cert.second, cert.first, cert.mu
    Mc, qc = _ball(pm, c1, c.P, c.p, c.S1, c.S2, mu)
    Mc = 0.5 * (Mc + Mc.T)
    q = qc.ravel()
    d = 1.0 / np.sqrt(_eps_weights(pm))
    k1 = mu / c1.v_max
    eps_max = min(float(np.linalg.eigvalsh(d[:, None] * Mc * d[None, :])[0]),
                  2.0 * (c.S1 + k1 * c1.S1), 2.0 * (c.S2 + k1 * c1.S2))
    if not eps_max > 0:
        return {"eps": eps_max, "rho": math.inf}
    W = np.diag(_eps_weights(pm))

    def rho2(eps: float) -> float:
        return (c.v_max + mu + float(q @ np.linalg.solve(Mc - eps * W, q))) / eps

    eps, r2 = best_eps(rho2, eps_max)
    return {"eps": eps, "rho": math.sqrt(r2) if r2 > 0 else math.inf}
