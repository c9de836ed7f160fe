"""Fast numpy builders for the shifted Legendre family and the matrices of Lemma 5.

Conventions (the paper's Appendix A):

* ``L_k(x) = P_k(2 x - 1)`` on ``[0, 1]``, ``L_k(1) = 1``, ``L_k(0) = (-1)^k``,
  ``||L_k||^2 = 1 / (2 k + 1)`` (orthogonal, not orthonormal despite the Appendix's word).
* Derivative rule, orientation stated: ``d/dx L_k = sum_j ell[k, j] L_j`` with
  ``ell[k, j] = (2 j + 1) (1 - (-1)^(j + k))`` for ``j < k`` and 0 otherwise (row ``k``
  is the polynomial being differentiated).  The Appendix prints ``sum_j ell_{j,k} L_j``,
  which with the printed definition of ``ell_{k,j}`` sums the transpose (errata).
* Lemma 5, derived from Eq. (18): ``d/dt X = one_N chi(1) - onebar_N chi(0) - L_N X`` with
  ``X = [X_0; ...; X_N]`` (2-vectors stacked), ``one_N = [Lambda; ...; Lambda]``,
  ``onebar_N = [Lambda; -Lambda; ...; (-1)^N Lambda]`` and
  ``L_N[k, j] = ell[k, j] Lambda + delta_kj (gamma_t / 2) [[1, 1], [1, 1]]``.
  The printed Eq. (13) has ``- gamma_t / 2`` (sign slip, errata).
"""

from __future__ import annotations

import math
import numbers

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..errors import ParameterError, ParameterTypeError

__all__ = [
    "check_order",
    "shifted_legendre",
    "shifted_legendre_all",
    "ell_matrix",
    "lambda_matrix",
    "one_N",
    "onebar_N",
    "L_N",
    "lemma_matrices",
    "gauss_nodes",
    "project",
]


def check_order(N: int, name: str = "N") -> int:
    """Validate a projection order: a non-negative integer.

    Parameters
    ----------
    N : int
        The order to check (any integral type, not bool).
    name : str
        The parameter's name for the error message.

    Returns
    -------
    int
        ``int(N)``, ``>= 0``.
    """
    if isinstance(N, bool) or not isinstance(N, numbers.Integral):
        raise ParameterTypeError(f"{name} must be a non-negative integer, got {N!r}")
    if N < 0:
        raise ParameterError(f"{name} must be >= 0, got {N}")
    return int(N)


def _check_real(name: str, value: float, *, nonneg: bool = False) -> float:
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        raise ParameterTypeError(f"{name} must be a real number, got {value!r}")
    value = float(value)
    if not math.isfinite(value):
        raise ParameterError(f"{name} must be finite, got {value}")
    if nonneg and value < 0:
        raise ParameterError(f"{name} must be >= 0, got {value}")
    return value


def shifted_legendre_all(N: int, x: ArrayLike) -> NDArray[np.float64]:
    """Values ``L_0(x), ..., L_N(x)`` by the three-term recurrence (stable for large k).

    Returns an array of shape ``(N + 1,) + x.shape``.

    Parameters
    ----------
    N : int
        Highest degree ``>= 0``.
    x : array_like
        Points (usually in ``[0, 1]``).

    Returns
    -------
    numpy.ndarray
        ``out[k] = L_k(x)``, shape ``(N + 1,) + x.shape``.
    """
    N = check_order(N)
    y = 2.0 * np.asarray(x, dtype=float) - 1.0
    out = np.empty((N + 1,) + y.shape)
    out[0] = 1.0
    if N >= 1:
        out[1] = y
    for n in range(1, N):
        out[n + 1] = ((2 * n + 1) * y * out[n] - n * out[n - 1]) / (n + 1)
    return out


def shifted_legendre(k: int, x: ArrayLike) -> NDArray[np.float64]:
    """``L_k(x) = P_k(2 x - 1)``, evaluated by recurrence.

    Parameters
    ----------
    k : int
        Degree ``>= 0`` evaluated at ``x``.
    x : array_like
        Points.

    Returns
    -------
    numpy.ndarray
        ``L_k(x)``, shape of ``x``.
    """
    k = check_order(k, "k")
    return shifted_legendre_all(k, x)[k]


def ell_matrix(N: int) -> NDArray[np.float64]:
    """``ell[k, j]`` with ``d/dx L_k = sum_j ell[k, j] L_j`` (strictly lower triangular).

    Parameters
    ----------
    N : int
        Highest degree ``>= 0`` of the derivative table.

    Returns
    -------
    numpy.ndarray
        ``ell``, shape ``(N + 1, N + 1)``.
    """
    N = check_order(N)
    k = np.arange(N + 1)[:, None]
    j = np.arange(N + 1)[None, :]
    return np.where(j < k, (2 * j + 1) * (1 - (-1.0) ** (j + k)), 0.0)


def lambda_matrix(c: float) -> NDArray[np.float64]:
    """``Lambda = diag(c, -c)`` of Eq. (13).

    Parameters
    ----------
    c : float
        Wave speed (finite).

    Returns
    -------
    numpy.ndarray
        The ``2 x 2`` diagonal matrix.
    """
    c = _check_real("c", c)
    return np.diag([c, -c])


def one_N(N: int, c: float) -> NDArray[np.float64]:
    """``one_N = [Lambda; ...; Lambda]``, shape ``(2 (N + 1), 2)``.

    Parameters
    ----------
    N : int
        Projection order ``>= 0``: ``N + 1`` copies are stacked.
    c : float
        Wave speed in ``Lambda = diag(c, -c)``.

    Returns
    -------
    numpy.ndarray
        ``N + 1`` copies of ``Lambda`` stacked vertically.
    """
    N = check_order(N)
    return np.tile(lambda_matrix(c), (N + 1, 1))


def onebar_N(N: int, c: float) -> NDArray[np.float64]:
    """``onebar_N = [Lambda; -Lambda; ...; (-1)^N Lambda]`` (uses ``L_k(0) = (-1)^k``).

    Parameters
    ----------
    N : int
        Projection order ``>= 0`` (signs ``(-1)^k`` for ``k = 0..N``).
    c : float
        Wave speed of ``Lambda``.

    Returns
    -------
    numpy.ndarray
        ``(-1)^k Lambda`` stacked for ``k = 0..N``, shape ``(2 (N + 1), 2)``.
    """
    N = check_order(N)
    signs = (-1.0) ** np.arange(N + 1)
    return np.kron(signs[:, None], lambda_matrix(c))


def L_N(N: int, c: float, gamma_t: float) -> NDArray[np.float64]:
    """``L_N`` of Lemma 5, derived orientation and sign (see module docstring).

    Parameters
    ----------
    N : int
        Projection order ``>= 0``, the size of ``ell``.
    c : float
        Wave speed scaling ``kron(ell, Lambda)``.
    gamma_t : float
        Damping ``>= 0`` of Eq. (18).

    Returns
    -------
    numpy.ndarray
        ``kron(ell, Lambda) + kron(I, (gamma_t / 2) [[1, 1], [1, 1]])``, shape
        ``(2 (N + 1), 2 (N + 1))``.
    """
    N = check_order(N)
    gamma_t = _check_real("gamma_t", gamma_t, nonneg=True)
    ones = np.ones((2, 2))
    return np.kron(ell_matrix(N), lambda_matrix(c)) + np.kron(np.eye(N + 1), 0.5 * gamma_t * ones)


def lemma_matrices(
    N: int, c: float, gamma_t: float
) -> tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64]]:
    """``(one_N, onebar_N, L_N)`` with ``dX/dt = one_N chi(1) - onebar_N chi(0) - L_N X``.

    Parameters
    ----------
    N, c, gamma_t
        As in :func:`L_N`, the same for the three matrices.

    Returns
    -------
    one_N, onebar_N, L_N : numpy.ndarray
        The matrices of Lemma 5 (the paper's Eq. (32)), derived orientation and sign.
    """
    return one_N(N, c), onebar_N(N, c), L_N(N, c, gamma_t)


def gauss_nodes(n: int) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Gauss-Legendre nodes and weights on ``[0, 1]`` (exact for degree ``2 n - 1``).

    Parameters
    ----------
    n : int
        Number of nodes ``>= 1``.

    Returns
    -------
    nodes, weights : numpy.ndarray
        Nodes in ``(0, 1)`` and weights summing to 1, each shape ``(n,)``.
    """
    if isinstance(n, bool) or not isinstance(n, numbers.Integral) or n < 1:
        raise ParameterError(f"n must be an integer >= 1, got {n!r}")
    y, w = np.polynomial.legendre.leggauss(int(n))
    return 0.5 * (y + 1.0), 0.5 * w


def project(N: int, values: ArrayLike, weights: ArrayLike, nodes: ArrayLike) -> NDArray:
    """Projection coefficients ``X_k = int_0^1 f(x) L_k(x) dx`` by quadrature.

    ``values`` has shape ``(n_nodes,)`` or ``(n_nodes, m)``; the result has shape
    ``(N + 1,)`` or ``(N + 1, m)``.

    Parameters
    ----------
    N : int
        Highest order ``>= 0``.
    values : array_like
        ``f`` at the nodes, shape ``(n_nodes,)`` or ``(n_nodes, m)``.
    weights, nodes : array_like
        Quadrature weights and nodes on ``[0, 1]`` (e.g. :func:`gauss_nodes`).

    Returns
    -------
    numpy.ndarray
        ``X_0..X_N``, shape ``(N + 1,)`` or ``(N + 1, m)``.
    """
    N = check_order(N)
    basis = shifted_legendre_all(N, nodes)  # (N+1, n)
    f = np.asarray(values, dtype=float)
    w = np.asarray(weights, dtype=float)
    if f.ndim == 1:
        return basis @ (w * f)
    return basis @ (w[:, None] * f)
