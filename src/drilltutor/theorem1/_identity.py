"""The Lyapunov identity that proves the matrices of Theorem 1 and the rigorous Corollary 1.

For admissible polynomial states it compares the exact ``dV_N/dt + 2 mu V_N`` (from the PDE,
Gauss quadrature) with ``xi^T (c Theta_1 + He(D^T P F) + 2 mu F^T P F) xi - int chi^T (c R
+ (gamma_t/2) U(x) - 2 mu W(x)) chi``.  Corollary 1 as printed injects the *lower* bound of
the paper's Eq. (22) where an upper bound is needed, so the paper's Eq. (21) is not proven;
the identity gives the rigorous form.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from ..legendre import gauss_nodes, shifted_legendre_all
from ..lmi import W_matrix, gamma_mu, he
from ..operating import Gains, OperatingPoint, as_gains
from ..parameters import NormalizedParameters, normalize
from ._matrices import _build_matrices, theta1

__all__ = ["IdentityCheck", "lyapunov_identity"]


@dataclass(frozen=True)
class IdentityCheck:
    """Result of :func:`lyapunov_identity` (exact derivative vs matrix expression).

    Attributes
    ----------
    lhs : float
        ``dV_N/dt + 2 mu V_N`` computed from the PDE.
    rhs : float
        ``xi^T (c Theta_1 + He(D^T P F) + 2 mu F^T P F) xi - int chi^T Gamma chi``.
    rel_error : float
        ``|lhs - rhs| / max(|lhs|, |rhs|)``.
    dZ_error : float
        ``max |dZ_N/dt - D_N xi| / max |dZ_N/dt|``.
    """

    lhs: float  # dV_N/dt + 2 mu V_N from the PDE
    rhs: float  # xi^T (c Theta_1 + He(D^T P F) + 2 mu F^T P F) xi - int chi^T Gamma chi
    rel_error: float
    dZ_error: float  # max |dZ_N/dt - D xi| / max |dZ_N/dt|


def _random_admissible_state(
    params: NormalizedParameters, kp: float, ki: float, degree: int, rng: np.random.Generator
) -> tuple[np.polynomial.Polynomial, np.polynomial.Polynomial, float, float]:
    """Random polynomial deviation state ``(phi_x, phi_t, z1, z2)`` meeting the BCs.

    ``phi_x(0) = (g + kp) phi_t(0) + ki z2`` and ``phi_t(1) = z1`` (the paper's Eq. (10) in
    deviation variables); the constant terms are adjusted so that both hold exactly.

    Parameters
    ----------
    params
        Normalised parameters; their ``g`` enters the top boundary condition.
    kp
        Proportional gain of the paper's Eq. (9) in that condition, ``>= 0``.
    ki
        Integral gain of the paper's Eq. (9), multiplying ``z2`` there.
    degree
        Degree of the random polynomials ``phi_x`` and ``phi_t``.
    rng
        A numpy random generator.

    Returns
    -------
    ``(phi_x, phi_t, z1, z2)``.
    """
    P = np.polynomial.Polynomial
    p = P(rng.standard_normal(degree + 1))
    q = P(rng.standard_normal(degree + 1))
    z2 = float(rng.standard_normal())
    z1 = float(q(1.0))
    p = p + ((params.g + kp) * q(0.0) + ki * z2 - p(0.0))
    return p, q, z1, z2


def lyapunov_identity(
    N: int,
    gains: Gains | OperatingPoint | None = None,
    *,
    params: NormalizedParameters | None = None,
    mu: float = 0.0,
    degree: int = 7,
    seed: int = 0,
    D: NDArray[np.float64] | None = None,
) -> IdentityCheck:
    """Check ``dV_N/dt + 2 mu V_N`` (the paper's Eq. (16)) from the PDE against the matrices.

    For a random admissible polynomial state and random ``P`` (symmetric), ``S``, ``R``:

    * exact derivative: ``phi_x' = (phi_t)_x``, ``phi_t' = c^2 (phi_x)_x - gamma_t phi_t``,
      ``z1' = -c_b alpha2 z1 - alpha1 phi_x(1)``, ``z2' = phi_t(0)``, then
      ``dV/dt = 2 Z^T P dZ/dt + 2 int chi^T W chi_t`` by Gauss quadrature (exact here);
    * matrix form: ``xi^T (c Theta_1 + He(D^T P F) + 2 mu F^T P F) xi
      - int chi^T (c R + (gamma_t/2) U(x) - 2 mu W(x)) chi dx``.

    ``D`` defaults to the derived ``D_N``; pass :func:`printed_D_N` to test the print.
    Equality (to rounding) is what proves ``D_N``, ``Theta_1``, ``U`` and the rigorous
    Corollary 1 identity right.

    Parameters
    ----------
    N
        Projection order ``>= 0``.
    gains
        PI gains of the paper's Eq. (9): :class:`~drilltutor.Gains` or an
        :class:`~drilltutor.OperatingPoint` (its gains); ``None``: the paper's.
    params
        Normalised parameters (``None``: the paper's).
    mu
        Decay rate.
    degree
        Degree of the random polynomials.
    seed
        Seed of the random state and matrices.
    D
        ``D_N`` to test (``None``: the derived one).

    Returns
    -------
    IdentityCheck
    """
    if params is None:
        params = normalize()
    kp, ki = as_gains(gains)
    m = _build_matrices(params, kp, ki, N)
    rng = np.random.default_rng(seed)
    c, gam = params.c, params.gamma_t
    p, q, z1, z2 = _random_admissible_state(params, m.kp, m.ki, degree, rng)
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
        [gamma_mu(m, S1, S2, R1, R2, np.zeros((2, 2)), xx, mu=mu, form="rigorous") for xx in x]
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


