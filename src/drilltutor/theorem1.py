"""Theorem 1 (theo:StabLin): the matrices of eq:defTheo, derived from the PDE.

State of the proof: ``xi = [z1~, z2~, X_0, ..., X_N, phi_t~(0), phi_x~(1)]`` (size
``2 (N + 1) + 4``), ``Z_N = F_N xi`` (the first ``2 (N + 1) + 2`` entries),
``chi(0) = G_N xi``, ``chi(1) = H_N xi`` and ``dZ_N/dt = D_N xi``.

Derived (not copied) -- see the book's errata page:

* ``D_N = [J_N; M_N]`` with ``M_N = one_N H_N - onebar_N G_N - [0, L_N, 0]``.  The print
  has ``c M_N``; ``one_N``, ``onebar_N`` and ``L_N`` already carry ``Lambda = diag(c, -c)``,
  so the extra ``c`` counts the wave speed twice.
* ``L_N`` uses ``ell[k, j]`` (row = differentiated polynomial) and ``+ gamma_t / 2``.
* ``A = [[-c_b alpha2, 0], [0, 0]]``: the print writes ``-c_b / I_B`` which is the same
  number since ``alpha2 = 1 / I_B``.

Every expression function below accepts numpy arrays *or* cvxpy expressions for the
decision variables ``P, S1, S2, R1, R2, Q`` (``S = diag(S1, S2)``, ``R = diag(R1, R2)``),
so the identity tests and the LMI share one code path.

:func:`lyapunov_identity` proves the matrices: for admissible polynomial states it compares
the exact ``dV_N/dt + 2 mu V_N`` (from the PDE, Gauss quadrature) with
``xi^T (c Theta_1 + He(D^T P F) + 2 mu F^T P F) xi - int chi^T (c R + (gamma_t/2) U(x)
- 2 mu W(x)) chi``.

Corollary 1 (coro:alpha).  The printed proof injects the *lower* bound eq:VNapprox
``V_N >= xi^T F^T (P + S_N) F xi`` where an upper bound is needed, so eq:thetaMu is not
proven (``form="printed"`` keeps it for comparison).  The identity above gives the rigorous
form (``form="rigorous"``): ``Theta_N + 2 mu F^T P F < 0`` and
``Gamma_x(mu) = c R + (gamma_t/2) U(x) - 2 mu W(x) - Q >= 0`` at ``x = 0, 1``.

The LMI engine (:class:`Theorem1LMI`, :func:`stability`, :func:`decay_rate`,
:func:`stability_map`) verifies every answer with numpy eigenvalues after the solve.
"""

from __future__ import annotations

import warnings
from dataclasses import dataclass
from typing import Literal

import numpy as np
from numpy.typing import NDArray

from .legendre import check_order, ell_matrix, gauss_nodes, lemma_matrices, shifted_legendre_all
from .parameters import NormalizedParameters, check_finite, check_gains, normalize

__all__ = [
    "Theorem1Matrices",
    "build_matrices",
    "he",
    "theta1",
    "theta2",
    "Q_N",
    "S_N",
    "theta_N",
    "gamma_extra",
    "U_matrix",
    "W_matrix",
    "FORMS",
    "printed_D_N",
    "theta_mu",
    "gamma_mu",
    "IdentityCheck",
    "random_admissible_state",
    "lyapunov_identity",
    "StabilityCertificate",
    "Theorem1LMI",
    "stability",
    "DecayRateResult",
    "decay_rate",
    "StabilityMap",
    "stability_map",
]


@dataclass(frozen=True)
class Theorem1Matrices:
    """Constant matrices of eq:defTheo for one ``(params, kp, ki, N)``."""

    N: int
    c: float
    gamma_t: float
    kp: float
    ki: float
    A: NDArray[np.float64]
    B: NDArray[np.float64]
    G_N: NDArray[np.float64]
    H_N: NDArray[np.float64]
    F_N: NDArray[np.float64]
    J_N: NDArray[np.float64]
    M_N: NDArray[np.float64]
    D_N: NDArray[np.float64]
    one_N: NDArray[np.float64]
    onebar_N: NDArray[np.float64]
    L_N: NDArray[np.float64]
    params: NormalizedParameters

    @property
    def n_Z(self) -> int:
        """Size of ``Z_N`` (``P_N`` is ``n_Z x n_Z``)."""
        return 2 * (self.N + 1) + 2

    @property
    def n_xi(self) -> int:
        """Size of ``xi_N``."""
        return self.n_Z + 2

    def chi_block(self, k: int) -> NDArray[np.float64]:
        """Selector ``E_k`` with ``X_k = E_k xi``."""
        E = np.zeros((2, self.n_xi))
        E[:, 2 + 2 * k : 4 + 2 * k] = np.eye(2)
        return E


def build_matrices(
    params: NormalizedParameters | None, kp: float, ki: float, N: int
) -> Theorem1Matrices:
    """Assemble the constant matrices of eq:defTheo (derived orientation and signs).

    Parameters
    ----------
    params
        Normalised parameters (:func:`drilltutor.normalize`); ``None`` for the paper's.
    kp, ki
        PI gains of eq:controller (``kp >= 0``, ``ki`` finite; ``ki = 0`` is allowed here
        since the matrices exist, but then the equilibrium of lem:equilibirum does not).
    N
        Projection order, ``N >= 0``.
    """
    if params is None:
        params = normalize()
    if not isinstance(params, NormalizedParameters):
        raise TypeError("params must be NormalizedParameters (see drilltutor.normalize)")
    N = check_order(N)
    kp, ki = check_gains(kp, ki, need_equilibrium=False)
    c, gamma_t = params.c, params.gamma_t
    nX = 2 * (N + 1)
    n_Z = nX + 2
    n_xi = n_Z + 2

    A = np.array([[-params.c_b * params.alpha2, 0.0], [0.0, 0.0]])
    B = np.array([[0.0, -params.alpha1], [1.0, 0.0]])
    a = c * (params.g + kp)
    # chi(0) = [phi_t + c phi_x, phi_t - c phi_x](0), phi_x(0) = (g + kp) phi_t(0) + ki z2
    G_N = np.zeros((2, n_xi))
    G_N[:, 1] = [c * ki, -c * ki]
    G_N[:, n_Z] = [1.0 + a, 1.0 - a]
    # chi(1) = [z1 + c phi_x(1), z1 - c phi_x(1)]
    H_N = np.zeros((2, n_xi))
    H_N[:, 0] = 1.0
    H_N[:, n_Z + 1] = [c, -c]
    F_N = np.hstack([np.eye(n_Z), np.zeros((n_Z, 2))])
    J_N = np.hstack([A, np.zeros((2, nX)), B])
    one, onebar, LN = lemma_matrices(N, c, gamma_t)
    sel = np.zeros((nX, n_xi))
    sel[:, 2 : 2 + nX] = LN
    M_N = one @ H_N - onebar @ G_N - sel
    D_N = np.vstack([J_N, M_N])
    return Theorem1Matrices(
        N=N, c=c, gamma_t=gamma_t, kp=kp, ki=ki, A=A, B=B, G_N=G_N, H_N=H_N, F_N=F_N,
        J_N=J_N, M_N=M_N, D_N=D_N, one_N=one, onebar_N=onebar, L_N=LN, params=params,
    )


def he(X):
    """``He(X) = X + X^T``."""
    return X + X.T


def theta1(m: Theorem1Matrices, S1, S2, R1, R2):
    """``Theta_{1,N} = H^T diag(S1 + R1, -S2) H - G^T diag(S1, -S2 - R2) G``."""
    h1, h2 = m.H_N[0:1], m.H_N[1:2]
    g1, g2 = m.G_N[0:1], m.G_N[1:2]
    return (
        (S1 + R1) * (h1.T @ h1)
        - S2 * (h2.T @ h2)
        - S1 * (g1.T @ g1)
        + (S2 + R2) * (g2.T @ g2)
    )


def theta2(m: Theorem1Matrices, P):
    """``Theta_{2,N} = He(D_N^T P_N F_N)``."""
    return he(m.D_N.T @ P @ m.F_N)


def Q_N(m: Theorem1Matrices, Q):
    """``diag(0_2, Q, 3 Q, ..., (2 N + 1) Q, 0_2)`` as an ``n_xi x n_xi`` matrix."""
    out = 0
    for k in range(m.N + 1):
        E = m.chi_block(k)
        out = out + (2 * k + 1) * (E.T @ Q @ E)
    return out


def S_N(m: Theorem1Matrices, S1, S2):
    """``diag(0_2, S, 3 S, ..., (2 N + 1) S)`` as an ``n_Z x n_Z`` matrix."""
    w = np.zeros(m.n_Z)
    v = np.zeros(m.n_Z)
    for k in range(m.N + 1):
        w[2 + 2 * k] = 2 * k + 1
        v[3 + 2 * k] = 2 * k + 1
    return S1 * np.diag(w) + S2 * np.diag(v)


def theta_N(m: Theorem1Matrices, P, S1, S2, R1, R2, Q):
    """``Theta_N = c Theta_{1,N} + Theta_{2,N} - Q_N`` of eq:LMI."""
    return m.c * theta1(m, S1, S2, R1, R2) + theta2(m, P) - Q_N(m, Q)


def U_matrix(S1, S2, R1, R2, x: float):
    """``U(x)`` of the proof of theo:StabLin (``U_0 = U(0)``, ``U_1 = U(1)``)."""
    w1 = S1 + x * R1
    w2 = S2 + (1.0 - x) * R2
    e11 = np.array([[1.0, 0.0], [0.0, 0.0]])
    e22 = np.array([[0.0, 0.0], [0.0, 1.0]])
    off = np.array([[0.0, 1.0], [1.0, 0.0]])
    return 2 * w1 * e11 + 2 * w2 * e22 + (w1 + w2) * off


def gamma_extra(m: Theorem1Matrices, S1, S2, R1, R2, Q, x: float):
    """``Gamma_x = c R + (gamma_t / 2) U(x) - Q`` of eq:extraCondition (x = 0 or 1)."""
    R = R1 * np.array([[1.0, 0.0], [0.0, 0.0]]) + R2 * np.array([[0.0, 0.0], [0.0, 1.0]])
    return m.c * R + 0.5 * m.gamma_t * U_matrix(S1, S2, R1, R2, x) - Q


# ---------------------------------------------------------------------------------------
# The printed matrices (for the errata) and the Lyapunov identity
# ---------------------------------------------------------------------------------------

Form = Literal["rigorous", "printed"]
FORMS: tuple[str, ...] = ("rigorous", "printed")


def _check_form(form: str) -> str:
    if form not in FORMS:
        raise ValueError(f"form must be one of {FORMS}, got {form!r}")
    return form


def printed_D_N(m: Theorem1Matrices, reading: str = "defTheo") -> NDArray[np.float64]:
    """``D_N`` exactly as printed in eq:defTheo (kept only to show that it is wrong).

    Printed: ``D_N = [J_N; c M_N]`` and ``L_N = [ell_{j,k} Lambda] - (gamma_t / 2) diag(1 1; 1 1)``.
    ``reading="defTheo"`` takes the block order of eq:defTheo (block row ``j``, which is the
    derived order); ``reading="appendix"`` uses the Appendix's derivative rule
    ``d/dx L_k = sum_j ell_{j,k} L_j``, i.e. the transposed ``ell``.  Either way the extra
    ``c`` and the sign of ``gamma_t / 2`` remain, and :func:`lyapunov_identity` shows the
    result fails the exact time derivative of ``V_N``.
    """
    if reading not in ("defTheo", "appendix"):
        raise ValueError(f"reading must be 'defTheo' or 'appendix', got {reading!r}")
    N, c = m.N, m.c
    lam = np.diag([c, -c])
    ell = ell_matrix(N) if reading == "defTheo" else ell_matrix(N).T
    L_pr = np.kron(ell, lam) - np.kron(np.eye(N + 1), 0.5 * m.gamma_t * np.ones((2, 2)))
    nX = 2 * (N + 1)
    sel = np.zeros((nX, m.n_xi))
    sel[:, 2 : 2 + nX] = L_pr
    M_pr = m.one_N @ m.H_N - m.onebar_N @ m.G_N - sel
    return np.vstack([m.J_N, c * M_pr])


def W_matrix(S1, S2, R1, R2, x: float):
    """Kernel ``W(x) = diag(S1 + x R1, S2 + (1 - x) R2)`` of the integral part of eq:lyap."""
    e11 = np.array([[1.0, 0.0], [0.0, 0.0]])
    e22 = np.array([[0.0, 0.0], [0.0, 1.0]])
    return (S1 + x * R1) * e11 + (S2 + (1.0 - x) * R2) * e22


def theta_mu(m: Theorem1Matrices, P, S1, S2, R1, R2, Q, mu, form: str = "rigorous"):
    """``Theta_{N, mu}`` of Corollary 1 (coro:alpha).

    ``form="printed"`` is eq:thetaMu, ``Theta_N + 2 mu F^T (P + S_N) F``;
    ``form="rigorous"`` is ``Theta_N + 2 mu F^T P F`` (the integral part of ``2 mu V`` is
    carried by :func:`gamma_mu` instead, see the module docstring of the book chapter).
    """
    _check_form(form)
    PP = P + S_N(m, S1, S2) if form == "printed" else P
    return theta_N(m, P, S1, S2, R1, R2, Q) + 2 * mu * (m.F_N.T @ PP @ m.F_N)


def gamma_mu(m: Theorem1Matrices, S1, S2, R1, R2, Q, mu, x: float, form: str = "rigorous"):
    """Extra condition at ``x`` (0 or 1).

    ``form="printed"``: eq:extraCondition unchanged, ``c R + (gamma_t/2) U(x) - Q``.
    ``form="rigorous"``: ``Gamma_x(mu) = c R + (gamma_t/2) U(x) - 2 mu W(x) - Q``.  Both are
    affine in ``x``, so ``>= 0`` at ``x = 0, 1`` gives ``>= 0`` on ``[0, 1]``.
    """
    _check_form(form)
    out = gamma_extra(m, S1, S2, R1, R2, Q, x)
    if form == "rigorous":
        out = out - 2 * mu * W_matrix(S1, S2, R1, R2, x)
    return out


@dataclass(frozen=True)
class IdentityCheck:
    """Result of :func:`lyapunov_identity` (exact derivative vs matrix expression)."""

    lhs: float  # dV_N/dt + 2 mu V_N from the PDE
    rhs: float  # xi^T (c Theta_1 + He(D^T P F) + 2 mu F^T P F) xi - int chi^T Gamma chi
    rel_error: float
    dZ_error: float  # max |dZ_N/dt - D xi| / max |dZ_N/dt|


def random_admissible_state(
    params: NormalizedParameters, kp: float, ki: float, degree: int, rng: np.random.Generator
) -> tuple[np.polynomial.Polynomial, np.polynomial.Polynomial, float, float]:
    """Random polynomial deviation state ``(phi_x, phi_t, z1, z2)`` meeting the BCs.

    ``phi_x(0) = (g + kp) phi_t(0) + ki z2`` and ``phi_t(1) = z1`` (eq:problemLin in deviation
    variables); the constant terms are adjusted so that both hold exactly.
    """
    P = np.polynomial.Polynomial
    p = P(rng.standard_normal(degree + 1))
    q = P(rng.standard_normal(degree + 1))
    z2 = float(rng.standard_normal())
    z1 = float(q(1.0))
    p = p + ((params.g + kp) * q(0.0) + ki * z2 - p(0.0))
    return p, q, z1, z2


def lyapunov_identity(
    params: NormalizedParameters | None,
    kp: float,
    ki: float,
    N: int,
    *,
    mu: float = 0.0,
    degree: int = 7,
    seed: int = 0,
    D: NDArray[np.float64] | None = None,
) -> IdentityCheck:
    """Check ``dV_N/dt + 2 mu V_N`` (eq:lyap) computed from the PDE against the matrices.

    For a random admissible polynomial state and random ``P`` (symmetric), ``S``, ``R``:

    * exact derivative: ``phi_x' = (phi_t)_x``, ``phi_t' = c^2 (phi_x)_x - gamma_t phi_t``,
      ``z1' = -c_b alpha2 z1 - alpha1 phi_x(1)``, ``z2' = phi_t(0)``, then
      ``dV/dt = 2 Z^T P dZ/dt + 2 int chi^T W chi_t`` by Gauss quadrature (exact here);
    * matrix form: ``xi^T (c Theta_1 + He(D^T P F) + 2 mu F^T P F) xi
      - int chi^T (c R + (gamma_t/2) U(x) - 2 mu W(x)) chi dx``.

    ``D`` defaults to the derived ``D_N``; pass :func:`printed_D_N` to test the print.
    Equality (to rounding) is what proves ``D_N``, ``Theta_1``, ``U`` and the rigorous
    Corollary 1 identity right.
    """
    if params is None:
        params = normalize()
    m = build_matrices(params, kp, ki, N)
    rng = np.random.default_rng(seed)
    c, gam = params.c, params.gamma_t
    p, q, z1, z2 = random_admissible_state(params, m.kp, m.ki, degree, rng)
    pt = q.deriv()
    qt = c**2 * p.deriv() - gam * q
    z1t = -params.c_b * params.alpha2 * z1 - params.alpha1 * p(1.0)
    z2t = q(0.0)
    x, w = gauss_nodes(degree + m.N + 4)
    chi = np.vstack([q(x) + c * p(x), q(x) - c * p(x)])
    chit = np.vstack([qt(x) + c * pt(x), qt(x) - c * pt(x)])
    Lk = shifted_legendre_all(m.N, x)
    Xk = (Lk * w) @ chi.T  # (N+1, 2)
    Xkt = (Lk * w) @ chit.T
    Z = np.concatenate([[z1, z2], Xk.ravel()])
    Zt = np.concatenate([[z1t, z2t], Xkt.ravel()])
    xi = np.concatenate([Z, [q(0.0), p(1.0)]])

    A = rng.standard_normal((m.n_Z, m.n_Z))
    Pm = A + A.T
    S1, S2, R1, R2 = (float(v) for v in rng.uniform(0.5, 2.0, 4))
    Wx = np.array([W_matrix(S1, S2, R1, R2, xx) for xx in x])  # (n, 2, 2)
    Gx = np.array(
        [gamma_mu(m, S1, S2, R1, R2, np.zeros((2, 2)), mu, xx, "rigorous") for xx in x]
    )
    V = Z @ Pm @ Z + np.einsum("in,nij,jn,n->", chi, Wx, chi, w)
    Vdot = 2 * Z @ Pm @ Zt + 2 * np.einsum("in,nij,jn,n->", chi, Wx, chit, w)
    lhs = float(Vdot + 2 * mu * V)
    Dm = m.D_N if D is None else np.asarray(D, dtype=float)
    Th = c * theta1(m, S1, S2, R1, R2) + he(Dm.T @ Pm @ m.F_N) + 2 * mu * m.F_N.T @ Pm @ m.F_N
    rhs = float(xi @ Th @ xi - np.einsum("in,nij,jn,n->", chi, Gx, chi, w))
    scale = max(abs(lhs), abs(rhs), 1e-300)
    dZ_err = float(np.max(np.abs(Zt - Dm @ xi)) / max(np.max(np.abs(Zt)), 1e-300))
    return IdentityCheck(lhs=lhs, rhs=rhs, rel_error=abs(lhs - rhs) / scale, dZ_error=dZ_err)


# ---------------------------------------------------------------------------------------
# The LMI engine: Theorem 1 / Corollary 1 with a verified certificate
# ---------------------------------------------------------------------------------------

VERDICTS: tuple[str, ...] = ("feasible", "infeasible", "inconclusive")
DEFAULT_MARGIN_TOL = 1e-9


@dataclass(frozen=True)
class StabilityCertificate:
    """Verified answer of :func:`stability` (theo:StabLin / coro:alpha).

    ``verdict`` is ``"feasible"`` only if the solver reports ``optimal``, the optimal common
    margin ``t >= margin_tol`` and every recomputed (numpy) margin has the right sign with at
    least half of ``margin_tol``; ``"infeasible"`` only if the solver reports ``optimal``
    with ``t <= -margin_tol`` (no strict solution exists: any strict solution could be
    rescaled into the normalisation set with ``t > 0``); otherwise ``"inconclusive"``.

    ``margins`` (numpy eigenvalues of the returned matrices): ``theta`` = max eig of
    ``Theta_{N,mu}`` (must be < 0); ``P_plus_S`` = min eig of ``P + S_N``; ``gamma0``,
    ``gamma1`` = min eig of the extra conditions; ``S``, ``R``, ``Q`` = min eigenvalues.
    """

    verdict: str
    N: int
    kp: float
    ki: float
    mu: float
    form: str
    t: float
    margin_tol: float
    status: str
    solve_time: float
    margins: dict[str, float]
    P: NDArray[np.float64] | None
    S: tuple[float, float] | None
    R: tuple[float, float] | None
    Q: NDArray[np.float64] | None
    theta_eigs: NDArray[np.float64] | None = None  # eigenvalues of (scaled) Theta_{N,mu}
    P_plus_S_eigs: NDArray[np.float64] | None = None  # eigenvalues of (scaled) P + S_N

    @property
    def feasible(self) -> bool:
        """``True`` iff the verdict is ``"feasible"``."""
        return self.verdict == "feasible"

    def as_dict(self) -> dict:
        """JSON-serialisable summary (no matrices)."""
        return {
            "verdict": self.verdict, "N": self.N, "kp": self.kp, "ki": self.ki,
            "mu": self.mu, "form": self.form, "t": self.t, "margin_tol": self.margin_tol,
            "status": self.status, "solve_time": self.solve_time,
            "margins": {k: float(v) for k, v in self.margins.items()},
        }


def _check_mu(mu: float) -> float:
    mu = check_finite("mu", mu)
    if mu < 0:
        raise ValueError(f"mu must be >= 0, got {mu}")
    return mu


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


class Theorem1LMI:
    """One compiled cvxpy problem for fixed ``(params, N, form)``.  ``mu`` *and the gains*
    are ``cp.Parameter`` objects (DPP), so re-solving for another ``mu`` or another
    ``(kp, ki)`` skips the canonicalisation (``solve(mu, kp=..., ki=...)``).

    Problem (homogeneous LMIs made strict by a common margin ``t`` and normalised)::

        maximise t  s.t.  Theta'_{N,mu} <= -t I,  P' + S_N >= t I,  S >= t I,  Q >= t I,
                          R >= 0,  Gamma_0(mu) >= t I,  Gamma_1(mu) >= t I,
                          tr(P' + S_N) + tr(S) + tr(R) + tr(Q) = 1.

    The conditions of theo:StabLin (``mu = 0``) / coro:alpha are homogeneous, so a strict
    solution exists iff ``t* > 0`` (asking ``Gamma_x >= t I`` loses nothing: lower ``Q`` by
    a small multiple of ``I``).  The trace normalisation (an equality: it excludes the zero
    solution, so ``t* < 0`` when no strict solution exists) keeps every entry ``<= 1``
    and makes ``t`` a scale-aware (relative) margin.

    Conditioning: ``z2`` enters ``chi(0)`` multiplied by ``c ki``, so the problem is posed in
    the coordinates ``z2 = tau z2'``, ``tau = 1 / max(1, c |ki|)``: ``T = diag(1, tau, 1,
    ...)``, ``P' = T_Z P T_Z``, ``Theta' = T Theta T`` (a congruence keeps the inertia, so
    the LMIs are equivalent; only the margin's metric changes).  The certificate returns
    ``P`` in the original coordinates and the recheck rebuilds ``Theta`` from
    :func:`build_matrices` (an independent code path from the parametric assembly).
    """

    def __init__(
        self,
        params: NormalizedParameters | None,
        kp: float,
        ki: float,
        N: int,
        form: str = "rigorous",
        *,
        margin_tol: float = DEFAULT_MARGIN_TOL,
    ) -> None:
        import cvxpy as cp  # heavy import kept local

        self.form = _check_form(form)
        kp, ki = check_gains(kp, ki, need_equilibrium=True)
        self.m = build_matrices(params, kp, ki, N)
        self.params = self.m.params
        self.margin_tol = check_finite("margin_tol", margin_tol)
        if self.margin_tol <= 0:
            raise ValueError(f"margin_tol must be > 0, got {margin_tol}")
        m = self.m
        nZ, nxi = m.n_Z, m.n_xi
        b = self._basis = _gain_basis(m)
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
        gp, P, F = self._gp, self.P, m.F_N
        # Theta_1 with g_i = u_i + kappa e_i + a v_i expanded in the monomials of (kappa, a)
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
        th = th + 2 * self.mu * (F.T @ PP @ F)
        pps = P + SN
        g0 = gamma_mu(m, S1, S2, R1, R2, self.Q, self.mu, 0.0, self.form)
        g1 = gamma_mu(m, S1, S2, R1, R2, self.Q, self.mu, 1.0, self.form)
        I2 = np.eye(2)
        sym = lambda X: 0.5 * (X + X.T)  # noqa: E731 -- cvxpy needs explicit symmetry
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
        self._set_gains(kp, ki)

    def _set_gains(self, kp: float, ki: float) -> None:
        kp, ki = check_gains(kp, ki, need_equilibrium=True)
        if (kp, ki) != (self.m.kp, self.m.ki):
            self.m = build_matrices(self.params, kp, ki, self.m.N)
        c = self.m.c
        tau = _scale(c, ki)
        kappa, a = c * ki * tau, c * (self.params.g + kp)
        vals = {"kappa": kappa, "a": a, "rho": 1.0 / tau, "kappa2": kappa**2, "a2": a**2,
                "kappa_a": kappa * a}
        for k, v in vals.items():
            self._gp[k].value = v
        scale = np.ones(self.m.n_xi)
        scale[1] = tau
        self._T = np.diag(scale)

    def _expressions(self, P, S1, S2, R1, R2, Q, mu):
        m = self.m
        th = theta_mu(m, P, S1, S2, R1, R2, Q, mu, self.form)
        pps = P + S_N(m, S1, S2)
        g0 = gamma_mu(m, S1, S2, R1, R2, Q, mu, 0.0, self.form)
        g1 = gamma_mu(m, S1, S2, R1, R2, Q, mu, 1.0, self.form)
        return th, pps, g0, g1

    def _scaled(self, P, S, R, Q, mu):
        th, pps, g0, g1 = self._expressions(0.5 * (P + P.T), S[0], S[1], R[0], R[1], Q, mu)
        nz = self.m.n_Z
        th = self._T @ th @ self._T
        pps = self._T[:nz, :nz] @ pps @ self._T[:nz, :nz]
        return 0.5 * (th + th.T), 0.5 * (pps + pps.T), g0, g1

    def eigenvalues(self, P, S, R, Q, mu: float) -> tuple[NDArray, NDArray]:
        """Eigenvalues of the scaled ``Theta_{N,mu}`` and ``P + S_N`` (ascending), for ``P``
        in the original coordinates."""
        th, pps, _, _ = self._scaled(P, S, R, Q, mu)
        return np.linalg.eigvalsh(th), np.linalg.eigvalsh(pps)

    def recheck(self, P, S, R, Q, mu: float) -> dict[str, float]:
        """Margins recomputed with numpy eigenvalues for given matrices (``P`` in the
        original coordinates; ``theta`` and ``P_plus_S`` measured after the congruence of
        the class docstring: same signs)."""
        Q = 0.5 * (Q + Q.T)
        th, pps, g0, g1 = self._scaled(P, S, R, Q, mu)
        ev = lambda X: np.linalg.eigvalsh(0.5 * (X + X.T))  # noqa: E731
        return {
            "theta": float(ev(th)[-1]),
            "P_plus_S": float(ev(pps)[0]),
            "gamma0": float(ev(g0)[0]),
            "gamma1": float(ev(g1)[0]),
            "S": float(min(S)),
            "R": float(min(R)),
            "Q": float(ev(Q)[0]),
        }

    def solve(
        self, mu: float = 0.0, *, kp: float | None = None, ki: float | None = None
    ) -> StabilityCertificate:
        """Solve at ``mu`` (and, optionally, new gains) and return the verified certificate."""
        import cvxpy as cp

        mu = _check_mu(mu)
        if kp is not None or ki is not None:
            self._set_gains(self.m.kp if kp is None else kp, self.m.ki if ki is None else ki)
        self.mu.value = mu
        m, tol = self.m, self.margin_tol
        try:
            with warnings.catch_warnings():
                # "Solution may be inaccurate": the status says so and the verdict becomes
                # "inconclusive"; no need for a warning on top
                warnings.filterwarnings("ignore", message="Solution may be inaccurate")
                self.problem.solve(solver=cp.CLARABEL)
            status = str(self.problem.status)
        except cp.error.SolverError as exc:  # numerical failure -> inconclusive
            status = f"solver_error: {exc}"
        stats = self.problem.solver_stats
        solve_time = float(stats.solve_time) if stats and stats.solve_time else float("nan")
        t = self.t.value
        if status != cp.OPTIMAL or t is None or self.P.value is None:
            return StabilityCertificate(
                "inconclusive", m.N, m.kp, m.ki, mu, self.form, float("nan"), tol, status,
                solve_time, {}, None, None, None, None,
            )
        t = float(t)
        Tz_inv = np.diag(1.0 / np.diag(self._T)[: m.n_Z])
        Ps = np.array(self.P.value)
        P = Tz_inv @ (0.5 * (Ps + Ps.T)) @ Tz_inv  # back to the original coordinates
        Q = np.array(self.Q.value)
        S = (float(self.s.value[0]), float(self.s.value[1]))
        R = (float(self.r.value[0]), float(self.r.value[1]))
        margins = self.recheck(P, S, R, Q, mu)
        eigs = self.eigenvalues(P, S, R, Q, mu)
        if t >= tol:
            half = 0.5 * tol
            ok = (
                margins["theta"] <= -half
                and min(margins[k] for k in ("P_plus_S", "gamma0", "gamma1", "S", "Q")) >= half
                and margins["R"] >= -1e-3 * tol
            )
            verdict = "feasible" if ok else "inconclusive"
        elif t <= -tol:
            verdict = "infeasible"
        else:
            verdict = "inconclusive"
        return StabilityCertificate(
            verdict, m.N, m.kp, m.ki, mu, self.form, t, tol, status, solve_time, margins,
            P, S, R, Q, *eigs,
        )


def stability(
    params: NormalizedParameters | None,
    kp: float,
    ki: float,
    N: int,
    mu: float = 0.0,
    form: str = "rigorous",
    *,
    margin_tol: float = DEFAULT_MARGIN_TOL,
) -> StabilityCertificate:
    """Test theo:StabLin (``mu = 0``) or coro:alpha (``mu > 0``) and verify the answer.

    Parameters
    ----------
    params
        Normalised parameters; ``None`` for the paper's.
    kp, ki
        PI gains (eq:controller); ``ki != 0`` (lem:equilibirum).
    N
        Projection order ``>= 0``.
    mu
        Decay rate to certify, ``>= 0``.
    form
        ``"rigorous"`` (derived: ``Theta_N + 2 mu F^T P F < 0`` and
        ``Gamma_x(mu) = c R + (gamma_t/2) U(x) - 2 mu W(x) - Q >= 0``) or ``"printed"``
        (eq:thetaMu as printed with eq:extraCondition unchanged).  Identical at ``mu = 0``.
    margin_tol
        Relative strictness margin (see :class:`Theorem1LMI`).
    """
    return Theorem1LMI(params, kp, ki, N, form, margin_tol=margin_tol).solve(mu)


@dataclass(frozen=True)
class DecayRateResult:
    """Result of :func:`decay_rate`: largest certified ``mu`` (to ``tol``)."""

    mu: float  # largest mu certified "feasible" (0.0 if even mu = 0 is not)
    bracket: tuple[float, float]  # (certified, not certified)
    iterations: int  # number of solves
    certified: bool  # True iff the LMI is feasible at the returned mu
    certificate: StabilityCertificate  # at the returned mu
    form: str
    N: int


def decay_rate(
    params: NormalizedParameters | None,
    kp: float,
    ki: float,
    N: int,
    *,
    tol: float = 1e-7,
    cap: float | str | None = None,
    form: str = "rigorous",
    margin_tol: float = DEFAULT_MARGIN_TOL,
    mu_start: float = 1e-3,
    mu_limit: float = 1e3,
) -> DecayRateResult:
    """Bisection for the largest ``mu`` certified by coro:alpha (one compiled problem).

    Parameters
    ----------
    tol
        Absolute width of the final bracket.
    cap
        ``None`` (default): upper bracket found by doubling from ``mu_start`` (up to
        ``mu_limit``); ``"mu_max"``: bisect on ``[0, mu_max]`` (eq:alphamax); a float: bisect
        on ``[0, cap]``.
    form
        ``"rigorous"`` or ``"printed"`` (see :func:`stability`).
    """
    from .parameters import mu_max as _mu_max

    if params is None:
        params = normalize()
    tol = check_finite("tol", tol)
    if tol <= 0:
        raise ValueError(f"tol must be > 0, got {tol}")
    lmi = Theorem1LMI(params, kp, ki, N, form, margin_tol=margin_tol)
    iters = 0

    def ok(mu: float) -> tuple[bool, StabilityCertificate]:
        nonlocal iters
        iters += 1
        cert = lmi.solve(mu)
        return cert.feasible, cert

    good0, cert_lo = ok(0.0)
    if not good0:
        return DecayRateResult(0.0, (0.0, 0.0), iters, False, cert_lo, form, lmi.m.N)
    lo = 0.0
    if cap is None:
        hi = check_finite("mu_start", mu_start)
        while True:
            g, c_ = ok(hi)
            if not g:
                break
            lo, cert_lo = hi, c_
            hi *= 2.0
            if hi > mu_limit:
                raise ValueError(f"decay rate exceeds mu_limit={mu_limit}; raise mu_limit")
    else:
        hi = _mu_max(params, lmi.m.kp) if cap == "mu_max" else check_finite("cap", cap)
        if not hi > 0:
            raise ValueError(f"cap must be > 0 (or 'mu_max'), got {cap!r}")
        g, c_ = ok(hi)
        if g:
            return DecayRateResult(hi, (hi, hi), iters, True, c_, form, lmi.m.N)
    while hi - lo > tol:
        mid = 0.5 * (lo + hi)
        g, c_ = ok(mid)
        if g:
            lo, cert_lo = mid, c_
        else:
            hi = mid
    return DecayRateResult(lo, (lo, hi), iters, True, cert_lo, form, lmi.m.N)


# ---------------------------------------------------------------------------------------
# Sweeps in the (kp, ki) plane (fig:kpki)
# ---------------------------------------------------------------------------------------


@dataclass(frozen=True)
class StabilityMap:
    """Verdicts of :func:`stability` on a ``kps x kis`` grid (``verdicts[i, j]`` at
    ``kps[i]``, ``kis[j]``); ``t`` is the optimal margin (NaN when unavailable)."""

    kps: NDArray[np.float64]
    kis: NDArray[np.float64]
    verdicts: NDArray[np.str_]
    t: NDArray[np.float64]
    mu: float | str
    N: int
    form: str

    @property
    def feasible(self) -> NDArray[np.bool_]:
        """Boolean grid, ``True`` where the verdict is ``"feasible"``."""
        return self.verdicts == "feasible"


def _map_row(args: tuple) -> list[tuple[str, float]]:
    """Worker (top-level, picklable): one ``kp`` row of :func:`stability_map`, one compiled
    problem re-solved for every ``ki``."""
    params, kp, kis, N, mu, form, margin_tol = args
    from .parameters import mu_max as _mu_max

    mu_k = mu[1] * _mu_max(params, kp) if isinstance(mu, tuple) else mu
    lmi = Theorem1LMI(params, kp, kis[0], N, form, margin_tol=margin_tol)
    out = []
    for ki in kis:
        cert = lmi.solve(mu_k, kp=kp, ki=ki)
        out.append((cert.verdict, cert.t))
    return out


def stability_map(
    params: NormalizedParameters | None,
    kps,
    kis,
    N: int,
    *,
    mu: float | str = 0.0,
    mu_fraction: float = 1.0,
    form: str = "rigorous",
    margin_tol: float = DEFAULT_MARGIN_TOL,
    executor=None,
    progress: bool = True,
) -> StabilityMap:
    """Theorem 1 / Corollary 1 verdicts over a ``(kp, ki)`` grid (fig:kpki).

    Parameters
    ----------
    kps, kis
        1-D arrays of gains (``kp >= 0``, ``ki != 0``).
    mu
        Decay rate to certify: a float ``>= 0``, or ``"mu_max"`` for
        ``mu_fraction * mu_max(kp)`` (eq:alphamax) at each ``kp``.
    executor
        Any ``concurrent.futures.Executor``; rows are submitted to it (``None``: serial).
        For a ``ProcessPoolExecutor`` prefer ``mp_context=multiprocessing.get_context(
        "spawn")``: forking a process in which Clarabel has already run can deadlock.
    progress
        Show a tqdm bar over rows.
    """
    from tqdm.auto import tqdm

    if params is None:
        params = normalize()
    _check_form(form)
    kps = np.asarray(kps, dtype=float).ravel()
    kis = np.asarray(kis, dtype=float).ravel()
    if kps.size == 0 or kis.size == 0:
        raise ValueError("kps and kis must be non-empty")
    for kp in kps:
        check_gains(float(kp), 1.0)
    for ki in kis:
        check_gains(0.0, float(ki))
    if isinstance(mu, str):
        if mu != "mu_max":
            raise ValueError(f"mu must be a float >= 0 or 'mu_max', got {mu!r}")
        mu_arg: float | tuple = ("mu_max", check_finite("mu_fraction", mu_fraction))
    else:
        mu_arg = _check_mu(mu)
    N = check_order(N)
    tasks = [(params, float(kp), tuple(kis.tolist()), N, mu_arg, form, margin_tol) for kp in kps]
    if executor is None:
        rows = [_map_row(a) for a in tqdm(tasks, disable=not progress, desc="kp rows")]
    else:
        futures = [executor.submit(_map_row, a) for a in tasks]
        rows = [f.result() for f in tqdm(futures, disable=not progress, desc="kp rows")]
    verdicts = np.array([[v for v, _ in row] for row in rows])
    t = np.array([[tt for _, tt in row] for row in rows], dtype=float)
    return StabilityMap(kps, kis, verdicts, t, mu, N, form)
