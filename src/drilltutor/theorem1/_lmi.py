"""The LMI of Theorem 1 / Corollary 1 with a verified certificate.

One compiled cvxpy problem per ``(params, N, form)``; ``mu`` and the gains are parameters,
so re-solving for another ``mu`` or another ``(kp, ki)`` skips the canonicalisation.  The
solve, the numpy re-check and the verdict rule are those of :mod:`drilltutor.lmi`.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from .. import validate
from ..limits import Limits
from ..lmi import (
    DEFAULT_FORM,
    Certificate,
    LyapunovValues,
    _gain_pair,
    check_form,
    check_size,
    decide,
    gamma_mu,
    he,
    min_eig,
    order,
    rate,
    solve,
    sym,
)
from ..operating import Gains, OperatingPoint, as_gains
from ..parameters import NormalizedParameters, delay_robust
from ._matrices import Q_N, S_N, Theorem1Matrices, _build_matrices, theta_mu

__all__ = ["VERDICTS", "DEFAULT_MARGIN_TOL", "StabilityCertificate", "Theorem1LMI", "stability"]

from ..lmi import VERDICTS  # noqa: E402  (re-exported here for the old import path)

DEFAULT_MARGIN_TOL = 1e-9


@dataclass(frozen=True)
class StabilityCertificate(Certificate):
    """Verified answer of :func:`stability` (Theorem 1 at ``mu = 0``, Corollary 1 else).

    ``verdict`` is ``"feasible"`` only if the solver reports ``optimal``, the optimal common
    margin ``t >= margin_tol`` and every recomputed (numpy) margin has the right sign with at
    least half of ``margin_tol``; ``"infeasible"`` only if the solver reports ``optimal``
    with ``t <= -margin_tol`` (no strict solution exists: any strict solution could be
    rescaled into the normalisation set with ``t > 0``); otherwise ``"inconclusive"``.

    ``margins`` (numpy eigenvalues of the returned matrices): ``theta`` = max eig of
    ``Theta_{N,mu}`` (must be < 0); ``P_plus_S`` = min eig of ``P + S_N``; ``gamma0``,
    ``gamma1`` = min eig of the extra conditions; ``S``, ``R``, ``Q`` = min eigenvalues.
    ``delay_robust`` is ``False`` above the small-delay bound of the paper's Section IV-C
    (``kp > g~``): the certificate then holds for the delay-free model only.

    Attributes
    ----------
    verdict, margins, variables, certifies, status, solve_time
        As :class:`drilltutor.lmi.Certificate` (details above).
    N, kp, ki, mu
        Legendre order, PI gains and the decay rate certified (0: Theorem 1).
    form : str
        ``"printed"`` or ``"rigorous"``.
    t, margin_tol : float
        The optimal common margin of the LMIs and the threshold it must exceed.
    delay_robust : bool
        As above.
    theta_eigs, P_plus_S_eigs : numpy.ndarray or None
        Eigenvalues of the (scaled) ``Theta_{N,mu}`` and ``P + S_N``.
    """

    N: int = 0
    kp: float = 0.0
    ki: float = 0.0
    mu: float = 0.0
    form: str = DEFAULT_FORM
    t: float = float("nan")
    margin_tol: float = DEFAULT_MARGIN_TOL
    delay_robust: bool = True
    theta_eigs: NDArray[np.float64] | None = None  # eigenvalues of (scaled) Theta_{N,mu}
    P_plus_S_eigs: NDArray[np.float64] | None = None  # eigenvalues of (scaled) P + S_N

    @property
    def P(self) -> NDArray[np.float64] | None:
        """``P_N`` (original coordinates), ``None`` without a solution."""
        return None if self.variables is None else self.variables.P

    @property
    def S(self) -> tuple[float, float] | None:
        """``(S1, S2)``."""
        return None if self.variables is None else self.variables.S

    @property
    def R(self) -> tuple[float, float] | None:
        """``(R1, R2)``."""
        return None if self.variables is None else self.variables.R

    @property
    def Q(self) -> NDArray[np.float64] | None:
        """``Q``."""
        return None if self.variables is None else self.variables.Q

    def as_dict(self) -> dict:
        """JSON-serialisable summary (no matrices)."""
        return {
            "verdict": self.verdict, "N": self.N, "kp": self.kp, "ki": self.ki,
            "mu": self.mu, "form": self.form, "t": self.t, "margin_tol": self.margin_tol,
            "status": self.status, "solve_time": self.solve_time,
            "margins": {k: float(v) for k, v in self.margins.items()},
            "delay_robust": self.delay_robust, "certifies": self.certifies,
        }


def _scale(c: float, ki: float) -> float:
    """``tau = 1 / max(1, c |ki|)``: the conditioning scale of ``z2`` (see Theorem1LMI)."""
    return 1.0 / max(1.0, c * abs(ki))


@dataclass(frozen=True)
class _GainBasis:
    """Gain-free pieces of the scaled ``G_N`` and ``D_N`` (affine in the gain monomials).

    In the scaled coordinates ``xi' = T^{-1} xi`` (``z2 = tau z2'``):
    ``G' = G0 + kappa E + a Ga`` with ``kappa = c ki tau``, ``a = c (g + kp)``, and
    ``D' = T_Z^{-1} D T = D0 + kappa D_kappa + a D_a + rho D_rho`` with ``rho = 1 / tau``.
    """

    G0: NDArray[np.float64]
    E: NDArray[np.float64]
    Ga: NDArray[np.float64]
    D0: NDArray[np.float64]
    Dk: NDArray[np.float64]
    Da: NDArray[np.float64]
    Dr: NDArray[np.float64]


def _gain_basis(m: Theorem1Matrices) -> _GainBasis:
    nZ, nxi = m.n_Z, m.n_xi
    G0 = np.zeros((2, nxi))
    G0[:, nZ] = 1.0
    E = np.zeros((2, nxi))
    E[:, 1] = [1.0, -1.0]
    Ga = np.zeros((2, nxi))
    Ga[:, nZ] = [1.0, -1.0]
    nX = 2 * (m.N + 1)
    sel = np.zeros((nX, nxi))
    sel[:, 2 : 2 + nX] = m.L_N
    J0 = m.J_N.copy()
    J0[1, nZ] = 0.0  # z2' = phi_t(0): becomes rho in the scaled coordinates
    D0 = np.vstack([J0, m.one_N @ m.H_N - m.onebar_N @ G0 - sel])
    Dk = np.vstack([np.zeros((2, nxi)), -m.onebar_N @ E])
    Da = np.vstack([np.zeros((2, nxi)), -m.onebar_N @ Ga])
    Dr = np.zeros((nZ, nxi))
    Dr[1, nZ] = 1.0
    return _GainBasis(G0, E, Ga, D0, Dk, Da, Dr)


def _certifies(N: int, mu: float, form: str) -> str:
    what = ("exponential stability of the linear loop (Theorem 1)" if mu == 0 else
            f"decay rate {mu:g} of the linear loop (Corollary 1, {form} form)")
    return f"{what}, N = {N}"


class Theorem1LMI:
    """One compiled cvxpy problem for fixed ``(params, N, form)`` (Theorem 1, Corollary 1).

    Problem (homogeneous LMIs made strict by a common margin ``t`` and normalised)::

        maximise t  s.t.  Theta'_{N,mu} <= -t I,  P' + S_N >= t I,  S >= t I,  Q >= t I,
                          R >= 0,  Gamma_0(mu) >= t I,  Gamma_1(mu) >= t I,
                          tr(P' + S_N) + tr(S) + tr(R) + tr(Q) = 1.

    The conditions are homogeneous, so a strict solution exists iff ``t* > 0`` (asking
    ``Gamma_x >= t I`` loses nothing: lower ``Q`` by a small multiple of ``I``).  The trace
    normalisation (an equality: it excludes the zero solution, so ``t* < 0`` when no strict
    solution exists) keeps every entry ``<= 1`` and makes ``t`` a relative margin.

    Conditioning: ``z2`` enters ``chi(0)`` multiplied by ``c ki``, so the problem is posed in
    the coordinates ``z2 = tau z2'``, ``tau = 1 / max(1, c |ki|)``: ``T = diag(1, tau, 1,
    ...)``, ``P' = T_Z P T_Z``, ``Theta' = T Theta T`` (a congruence keeps the inertia, so
    the LMIs are equivalent; only the margin's metric changes).  The certificate returns
    ``P`` in the original coordinates and the recheck rebuilds ``Theta`` from
    :func:`build_matrices` (an independent code path from the parametric assembly).

    Parameters
    ----------
    params
        Normalised parameters (``None``: the paper's).
    kp, ki
        PI gains of the paper's Eq. (9), ``ki != 0``.
    N
        Projection order ``>= 0``.
    form
        ``"rigorous"`` or ``"printed"`` (see :func:`stability`).
    margin_tol
        Relative strictness margin.
    limits
        Resource limits checked before the problem is built.
    """

    def __init__(self, params: NormalizedParameters | None, kp: float, ki: float, N: int,
                 form: str = DEFAULT_FORM, *, margin_tol: float = DEFAULT_MARGIN_TOL,
                 limits: Limits | None = None) -> None:
        self.form = check_form(form)
        kp, ki = _gain_pair(kp, ki, need_equilibrium=True)
        self.margin_tol = validate.positive("margin_tol", margin_tol)
        N = order(N)
        check_size(f"Theorem 1 LMI (N = {N})", 2 * (N + 1) + 4, 1, limits)  # before building
        self.m = _build_matrices(params, kp, ki, N)
        self.params = self.m.params
        self._family = None  # the Clarabel-direct data at the current gains (lazy)
        self.problem = None  # the cvxpy problem (built only by the cvxpy backend)
        if self.backend == "cvxpy":
            self._build_cvxpy()
        self._set_gains(kp, ki)

    #: ``"clarabel"``: conic data built once per gains and solved by Clarabel directly
    #: (:mod:`._direct`); ``"cvxpy"``: the compiled cvxpy problem (the reference path).
    backend = "clarabel"

    def _build_cvxpy(self) -> None:
        import cvxpy as cp  # heavy import kept local (and after the size check)

        m = self.m
        nZ, nxi = m.n_Z, m.n_xi
        self._basis = _gain_basis(m)
        self.mu = cp.Parameter(nonneg=True, name="mu")
        names = ("kappa", "a", "rho", "kappa2", "a2", "kappa_a")
        self._gp = {k: cp.Parameter(name=k) for k in names}
        self.P = cp.Variable((nZ, nZ), symmetric=True, name="P_scaled")
        self.s = cp.Variable(2, name="S")
        self.r = cp.Variable(2, name="R")
        self.Q = cp.Variable((2, 2), symmetric=True, name="Q")
        self.t = cp.Variable(name="t")
        S1, S2 = self.s[0], self.s[1]
        R1, R2 = self.r[0], self.r[1]
        th = self._theta_expression()
        SN = S_N(m, S1, S2)
        pps = self.P + SN
        g0 = gamma_mu(m, S1, S2, R1, R2, self.Q, 0.0, mu=self.mu, form=self.form)
        g1 = gamma_mu(m, S1, S2, R1, R2, self.Q, 1.0, mu=self.mu, form=self.form)
        I2 = np.eye(2)
        cons = [
            sym(th) << -self.t * np.eye(nxi),
            sym(pps) >> self.t * np.eye(nZ),
            self.s >= self.t,
            self.r >= 0,
            self.Q >> self.t * I2,
            sym(g0) >> self.t * I2,
            sym(g1) >> self.t * I2,
            cp.trace(pps) + cp.sum(self.s) + cp.sum(self.r) + cp.trace(self.Q) == 1,
        ]
        self.problem = cp.Problem(cp.Maximize(self.t), cons)

    def _theta_expression(self):
        """``Theta'_{N,mu}`` with ``g_i = u_i + kappa e_i + a v_i`` expanded in the
        monomials of ``(kappa, a)`` (affine in the parameters: DPP)."""
        m, b, gp, P, F = self.m, self._basis, self._gp, self.P, self.m.F_N
        S1, S2 = self.s[0], self.s[1]
        R1, R2 = self.r[0], self.r[1]
        h1, h2 = m.H_N[0:1], m.H_N[1:2]
        th1 = (S1 + R1) * (h1.T @ h1) - S2 * (h2.T @ h2)
        mono = {"1": None, "kappa": gp["kappa"], "a": gp["a"], "kappa2": gp["kappa2"],
                "a2": gp["a2"], "kappa_a": gp["kappa_a"]}
        for i, wgt in ((0, -S1), (1, S2 + R2)):
            u, e, v = b.G0[i : i + 1], b.E[i : i + 1], b.Ga[i : i + 1]
            pieces = {
                "1": u.T @ u, "kappa": he(u.T @ e), "a": he(u.T @ v), "kappa2": e.T @ e,
                "a2": v.T @ v, "kappa_a": he(e.T @ v),
            }
            for key, C in pieces.items():
                term = wgt * C
                th1 = th1 + (term if mono[key] is None else mono[key] * term)
        th2 = he(b.D0.T @ P @ F)
        for key, Dm in (("kappa", b.Dk), ("a", b.Da), ("rho", b.Dr)):
            th2 = th2 + gp[key] * he(Dm.T @ P @ F)
        th = m.c * th1 + th2 - Q_N(m, self.Q)
        SN = S_N(m, S1, S2)
        PP = P + SN if self.form == "printed" else P
        return th + 2 * self.mu * (F.T @ PP @ F)

    def _set_gains(self, kp: float, ki: float) -> None:
        kp, ki = _gain_pair(kp, ki, need_equilibrium=True)
        if (kp, ki) != (self.m.kp, self.m.ki):
            self.m = _build_matrices(self.params, kp, ki, self.m.N)
            self._family = None
        c = self.m.c
        tau = _scale(c, ki)
        kappa, a = c * ki * tau, c * (self.params.g + kp)
        vals = {"kappa": kappa, "a": a, "rho": 1.0 / tau, "kappa2": kappa**2, "a2": a**2,
                "kappa_a": kappa * a}
        if self.problem is not None:
            for k, v in vals.items():
                self._gp[k].value = v
        scale = np.ones(self.m.n_xi)
        scale[1] = tau
        self._T = np.diag(scale)

    def _scaled(self, P, S, R, Q, mu):
        m = self.m
        P = sym(P)
        th = theta_mu(m, P, S[0], S[1], R[0], R[1], Q, mu=mu, form=self.form)
        pps = P + S_N(m, S[0], S[1])
        g0 = gamma_mu(m, S[0], S[1], R[0], R[1], Q, 0.0, mu=mu, form=self.form)
        g1 = gamma_mu(m, S[0], S[1], R[0], R[1], Q, 1.0, mu=mu, form=self.form)
        Tz = self._T[: m.n_Z, : m.n_Z]
        return sym(self._T @ th @ self._T), sym(Tz @ pps @ Tz), g0, g1

    def eigenvalues(self, P, S, R, Q, mu: float) -> tuple[NDArray, NDArray]:
        """Eigenvalues of the scaled ``Theta_{N,mu}`` and ``P + S_N`` (ascending), for
        ``P`` in the original coordinates."""
        th, pps, _, _ = self._scaled(P, S, R, Q, mu)
        return np.linalg.eigvalsh(th), np.linalg.eigvalsh(pps)

    def recheck(self, P, S, R, Q, mu: float) -> dict[str, float]:
        """Margins recomputed with numpy eigenvalues for given matrices (``P`` in the
        original coordinates; ``theta`` and ``P_plus_S`` measured after the congruence of
        the class docstring: same signs)."""
        return self._recheck_eigs(P, S, R, Q, mu)[0]

    def _recheck_eigs(self, P, S, R, Q, mu: float):
        """:meth:`recheck` and the eigenvalues of :meth:`eigenvalues` from one assembly."""
        Q = sym(np.asarray(Q, dtype=float))
        th, pps, g0, g1 = self._scaled(P, S, R, Q, mu)
        if np.all(np.isfinite(th)) and np.all(np.isfinite(pps)):
            th_e, pps_e = np.linalg.eigvalsh(th), np.linalg.eigvalsh(pps)
        else:  # no verdict rests on a non-finite matrix
            th_e, pps_e = np.full(len(th), np.nan), np.full(len(pps), np.nan)
        margins = {
            "theta": float(th_e[-1]), "P_plus_S": float(pps_e[0]), "gamma0": min_eig(g0),
            "gamma1": min_eig(g1), "S": float(min(S)), "R": float(min(R)), "Q": min_eig(Q),
        }
        return margins, th_e, pps_e

    def _solve(self, mu: float):
        """One solve by the backend: ``(SolveInfo, (P' scaled, S, R, Q, t) or None)``."""
        if self.backend != "cvxpy":
            if self._family is None:
                from ._direct import build_family

                self._family = build_family(self.m, np.diag(self._T), self.form)
            return self._family.solve(mu)
        self.mu.value = mu
        info = solve(self.problem)
        if info.status != "optimal" or self.t.value is None or self.P.value is None:
            return info, None
        return info, (np.array(self.P.value), (float(self.s.value[0]), float(self.s.value[1])),
                      (float(self.r.value[0]), float(self.r.value[1])),
                      np.array(self.Q.value), float(self.t.value))

    def solve(self, mu: float = 0.0, *, kp: float | None = None,
              ki: float | None = None) -> StabilityCertificate:
        """Solve at ``mu`` (and, optionally, new gains) and return the verified certificate.

        Parameters
        ----------
        mu
            Decay rate to certify, ``>= 0`` (0: Theorem 1).
        kp, ki
            New gains (re-solve without recompiling).

        Returns
        -------
        StabilityCertificate
        """
        mu = rate("mu", mu)
        if kp is not None or ki is not None:
            self._set_gains(self.m.kp if kp is None else kp, self.m.ki if ki is None else ki)
        m, tol = self.m, self.margin_tol
        info, sol = self._solve(mu)
        common = dict(
            certifies=_certifies(m.N, mu, self.form), status=info.status,
            solve_time=info.solve_time, N=m.N, kp=m.kp, ki=m.ki, mu=mu, form=self.form,
            margin_tol=tol, delay_robust=bool(delay_robust(Gains(kp=m.kp), params=self.params)),
        )
        if info.status != "optimal" or sol is None:
            return StabilityCertificate(verdict=decide(info.status, {}, tol=tol), margins={},
                                        variables=None, **common)
        P_scaled, S, R, Q, t = sol
        Tz_inv = np.diag(1.0 / np.diag(self._T)[: m.n_Z])
        P = Tz_inv @ sym(P_scaled) @ Tz_inv  # back to the original coordinates
        margins, th_e, pps_e = self._recheck_eigs(P, S, R, Q, mu)
        slacks = {k: v for k, v in margins.items() if k not in ("theta", "R")}
        slacks["theta"] = -margins["theta"]
        # R >= 0 is not strict (R = 0 is admissible): allow solver rounding only
        slacks["R"] = margins["R"] + 0.5 * tol + 1e-3 * tol
        verdict = decide(info.status, slacks, tol=tol, proven_infeasible=t <= -tol)
        if verdict == "feasible" and t < tol:
            verdict = "inconclusive"  # the margin t is below the asked strictness
        return StabilityCertificate(
            verdict=verdict, margins=margins, variables=LyapunovValues(P, *S, *R, Q=Q),
            t=t, theta_eigs=th_e, P_plus_S_eigs=pps_e, **common,
        )


def stability(N: int, gains: Gains | OperatingPoint | None = None, *, mu: float = 0.0,
              form: str = DEFAULT_FORM,
              params: NormalizedParameters | None = None,
              margin_tol: float = DEFAULT_MARGIN_TOL,
              limits: Limits | None = None) -> StabilityCertificate:
    """Test Theorem 1 (``mu = 0``) or Corollary 1 (``mu > 0``) and verify the answer.

    Parameters
    ----------
    N
        Projection order ``>= 0``.
    gains
        The PI gains of the paper's Eq. (9) (:class:`~drilltutor.Gains` or an
        :class:`~drilltutor.OperatingPoint`; ``None``: the paper's); ``ki != 0`` (Lemma 1).
    mu
        Decay rate to certify, ``>= 0``.
    form
        ``"rigorous"`` (derived: ``Theta_N + 2 mu F^T P F < 0`` and
        ``Gamma_x(mu) = c R + (gamma_t/2) U(x) - 2 mu W(x) - Q >= 0``) or ``"printed"``
        (the paper's Eq. (21) with its Eq. (12) unchanged).  Identical at ``mu = 0``.
    params
        Normalised parameters; ``None`` for the paper's.
    margin_tol
        Relative strictness margin (see :class:`Theorem1LMI`).
    limits
        Resource limits (``drilltutor.limits.Limits``); the LMI is refused beyond them.

    Returns
    -------
    StabilityCertificate
        With ``verdict``, ``margins`` and ``delay_robust``.
    """
    kp, ki = as_gains(gains)
    return Theorem1LMI(params, kp, ki, N, form, margin_tol=margin_tol, limits=limits).solve(mu)
