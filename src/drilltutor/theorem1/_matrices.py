"""The matrices of Theorem 1 (the paper's Eq. (11)), derived from the PDE.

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

Every expression function accepts numpy arrays *or* cvxpy expressions for the decision
variables ``P, S1, S2, R1, R2, Q`` (``S = diag(S1, S2)``, ``R = diag(R1, R2)``).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from .. import validate
from ..errors import ParameterTypeError
from ..legendre import ell_matrix, lemma_matrices
from ..lmi import DEFAULT_FORM, FORMS, _gain_pair, check_form, he, order
from ..operating import Gains, OperatingPoint, as_gains
from ..parameters import NormalizedParameters, normalize

__all__ = [
    "Theorem1Matrices",
    "build_matrices",
    "theta1",
    "theta2",
    "Q_N",
    "S_N",
    "theta_N",
    "printed_D_N",
    "theta_mu",
    "FORMS",
]
@dataclass(frozen=True)
class Theorem1Matrices:
    """Constant matrices of the paper's Eq. (13) for one ``(params, kp, ki, N)``.

    Attributes
    ----------
    N, c, gamma_t, kp, ki
        Legendre order, wave speed, distributed damping and the PI gains.
    A, B : numpy.ndarray
        ``A = [[-c_b alpha2, 0], [0, 0]]`` and ``B = [[0, -alpha1], [1, 0]]`` (``2 x 2``).
    G_N, H_N, F_N : numpy.ndarray
        ``chi(0) = G_N xi``, ``chi(1) = H_N xi``, ``Z_N = F_N xi``.
    J_N, M_N, D_N : numpy.ndarray
        ``dZ_N/dt = D_N xi`` with ``D_N = [J_N; M_N]`` (derived, see above).
    one_N, onebar_N, L_N : numpy.ndarray
        The matrices of Lemma 5 (the paper's Eq. (32)).
    params : NormalizedParameters
        The normalised parameters used.
    """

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


def build_matrices(N: int, gains: Gains | OperatingPoint | None = None, *,
                   params: NormalizedParameters | None = None) -> Theorem1Matrices:
    """Assemble the constant matrices of the paper's Eq. (13) (derived orientation and signs).

    Parameters
    ----------
    N
        Projection order, ``N >= 0``.
    gains
        The PI gains of the paper's Eq. (9): :class:`~drilltutor.Gains` or an
        :class:`~drilltutor.OperatingPoint` (its gains); ``None`` for the paper's.
        ``ki = 0`` is allowed here since the matrices exist, but then the equilibrium of
        Lemma 1 does not.
    params
        Normalised parameters (:func:`drilltutor.normalize`); ``None`` for the paper's.

    Returns
    -------
    Theorem1Matrices
    """
    kp, ki = as_gains(gains)
    return _build_matrices(params, kp, ki, N)


def _build_matrices(
    params: NormalizedParameters | None, kp: float, ki: float, N: int
) -> Theorem1Matrices:
    """Assemble the constant matrices of the paper's Eq. (13) (derived orientation and signs).

    Parameters
    ----------
    params
        Normalised parameters (:func:`drilltutor.normalize`); ``None`` for the paper's.
    kp, ki
        PI gains of the paper's Eq. (9) (``kp >= 0``, ``ki`` finite; ``ki = 0`` is allowed here
        since the matrices exist, but then the equilibrium of Lemma 1 does not).
    N
        Projection order, ``N >= 0``.

    Returns
    -------
    Theorem1Matrices
    """
    if params is None:
        params = normalize()
    if not isinstance(params, NormalizedParameters):
        raise ParameterTypeError("params must be NormalizedParameters (see drilltutor.normalize)")
    N = order(N)
    kp, ki = _gain_pair(kp, ki, need_equilibrium=False)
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


def theta1(m: Theorem1Matrices, S1, S2, R1, R2):
    """``Theta_{1,N} = H^T diag(S1 + R1, -S2) H - G^T diag(S1, -S2 - R2) G``.

    Parameters
    ----------
    m
        Matrices of Theorem 1 (:class:`Theorem1Matrices`).
    S1, S2, R1, R2
        Diagonal entries of ``S = diag(S1, S2)`` and ``R = diag(R1, R2)``;
        they weigh the boundary rows ``H_N`` and ``G_N`` in ``Theta_{1,N}``.

    Returns
    -------
    ``n_xi x n_xi`` matrix.
    """
    h1, h2 = m.H_N[0:1], m.H_N[1:2]
    g1, g2 = m.G_N[0:1], m.G_N[1:2]
    return (
        (S1 + R1) * (h1.T @ h1)
        - S2 * (h2.T @ h2)
        - S1 * (g1.T @ g1)
        + (S2 + R2) * (g2.T @ g2)
    )


def theta2(m: Theorem1Matrices, P):
    """``Theta_{2,N} = He(D_N^T P_N F_N)``.

    Parameters
    ----------
    m
        Matrices of Theorem 1 (:class:`Theorem1Matrices`).
    P
        ``P_N`` (numpy array or cvxpy expression).

    Returns
    -------
    ``n_xi x n_xi`` matrix.
    """
    return he(m.D_N.T @ P @ m.F_N)


def Q_N(m: Theorem1Matrices, Q):
    """``diag(0_2, Q, 3 Q, ..., (2 N + 1) Q, 0_2)`` as an ``n_xi x n_xi`` matrix.

    Parameters
    ----------
    m
        Matrices of Theorem 1 (:class:`Theorem1Matrices`).
    Q
        The 2 x 2 matrix ``Q`` of Theorem 1.

    Returns
    -------
    ``n_xi x n_xi`` matrix.
    """
    out = 0
    for k in range(m.N + 1):
        E = m.chi_block(k)
        out = out + (2 * k + 1) * (E.T @ Q @ E)
    return out


def S_N(m: Theorem1Matrices, S1, S2):
    """``diag(0_2, S, 3 S, ..., (2 N + 1) S)`` as an ``n_Z x n_Z`` matrix.

    Parameters
    ----------
    m
        Matrices of Theorem 1 (:class:`Theorem1Matrices`).
    S1, S2
        The two diagonal entries of ``S``: Legendre block ``k`` of ``S_N`` is
        ``(2 k + 1) diag(S1, S2)``.

    Returns
    -------
    ``n_Z x n_Z`` matrix.
    """
    w = np.zeros(m.n_Z)
    v = np.zeros(m.n_Z)
    for k in range(m.N + 1):
        w[2 + 2 * k] = 2 * k + 1
        v[3 + 2 * k] = 2 * k + 1
    return S1 * np.diag(w) + S2 * np.diag(v)


def theta_N(m: Theorem1Matrices, P, S1, S2, R1, R2, Q):
    """``Theta_N = c Theta_{1,N} + Theta_{2,N} - Q_N`` of the paper's Eq. (11).

    Parameters
    ----------
    m
        Matrices of Theorem 1 (:class:`Theorem1Matrices`).
    P
        ``P_N`` (numpy array or cvxpy expression).
    S1
        Entry of ``S = diag(S1, S2)``.
    S2
        Entry of ``S = diag(S1, S2)``.
    R1
        Entry of ``R = diag(R1, R2)``.
    R2
        Entry of ``R = diag(R1, R2)``.
    Q
        The 2 x 2 matrix ``Q`` of Theorem 1.

    Returns
    -------
    ``n_xi x n_xi`` matrix.
    """
    return m.c * theta1(m, S1, S2, R1, R2) + theta2(m, P) - Q_N(m, Q)





def printed_D_N(m: Theorem1Matrices, reading: str = "defTheo") -> NDArray[np.float64]:
    """``D_N`` exactly as printed in the paper's Eq. (13) (kept only to show that it is wrong).

    Printed: ``D_N = [J_N; c M_N]`` and ``L_N = [ell_{j,k} Lambda] - (gamma_t / 2) diag(1 1; 1 1)``.
    ``reading="defTheo"`` takes the block order of the paper's Eq. (13) (block row ``j``,
    which is the
    derived order); ``reading="appendix"`` uses the Appendix's derivative rule
    ``d/dx L_k = sum_j ell_{j,k} L_j``, i.e. the transposed ``ell``.  Either way the extra
    ``c`` and the sign of ``gamma_t / 2`` remain, and :func:`lyapunov_identity` shows the
    result fails the exact time derivative of ``V_N``.

    Parameters
    ----------
    m
        Matrices of Theorem 1 (:class:`Theorem1Matrices`).
    reading
        ``"defTheo"`` (block order of the paper's Eq. (13)) or ``"appendix"``.

    Returns
    -------
    numpy array
    """
    validate.choice("reading", reading, ("defTheo", "appendix"))
    N, c = m.N, m.c
    lam = np.diag([c, -c])
    ell = ell_matrix(N) if reading == "defTheo" else ell_matrix(N).T
    L_pr = np.kron(ell, lam) - np.kron(np.eye(N + 1), 0.5 * m.gamma_t * np.ones((2, 2)))
    nX = 2 * (N + 1)
    sel = np.zeros((nX, m.n_xi))
    sel[:, 2 : 2 + nX] = L_pr
    M_pr = m.one_N @ m.H_N - m.onebar_N @ m.G_N - sel
    return np.vstack([m.J_N, c * M_pr])


def theta_mu(m: Theorem1Matrices, P, S1, S2, R1, R2, Q, *, mu, form: str = DEFAULT_FORM):
    """``Theta_{N, mu}`` of Corollary 1 (Corollary 1).

    ``form="printed"`` is the paper's Eq. (21), ``Theta_N + 2 mu F^T (P + S_N) F``;
    ``form="rigorous"`` is ``Theta_N + 2 mu F^T P F`` (the integral part of ``2 mu V`` is
    carried by :func:`gamma_mu` instead, see the module docstring of the book chapter).

    Parameters
    ----------
    m
        Matrices of Theorem 1 (:class:`Theorem1Matrices`).
    P, S1, S2, R1, R2, Q
        The decision variables of Theorem 1, as in :func:`theta_N`
        (``P`` and ``S`` also build the ``2 mu`` term).
    mu
        Decay rate.
    form
        ``"rigorous"`` or ``"printed"``.

    Returns
    -------
    ``n_xi x n_xi`` matrix.
    """
    check_form(form)
    PP = P + S_N(m, S1, S2) if form == "printed" else P
    return theta_N(m, P, S1, S2, R1, R2, Q) + 2 * mu * (m.F_N.T @ PP @ m.F_N)
