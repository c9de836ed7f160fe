"""LMI families solved by Clarabel directly: conic data built once, a parameter entering
linearly, no cvxpy between the data and the solver.

cvxpy re-applies its parameters and unpacks the solution on every solve; for the small
LMIs of Theorem 1 that is most of the time of a solve (72 % at N = 0).  Here a family

    minimise  q^T x   s.t.  A(p) x + s = b,  s in K,   A(p) = A0 + p A1

(``K`` = zero, nonnegative and PSD-triangle cones, in Clarabel's convention: the upper
triangle by columns with the off-diagonal entries times ``sqrt(2)``) is solved for any
``p`` by one sparse sum and one Clarabel call.  The status strings are cvxpy's
(:data:`STATUS`), so :func:`drilltutor.lmi.decide` reads them unchanged; the caller
re-checks every answer with numpy eigenvalues of matrices rebuilt from the returned
variables, as with cvxpy.

:class:`AffineFamily` is the same with several parameters entering both ``A`` and ``b``
linearly, ``A(p) = A_0 + sum_i p_i A_i``, ``b(p) = b_0 + sum_i p_i b_i`` (Theorem 2: the
decay multiplier, the state unit's ``1 / x`` and ``1 / x^2``, phase 2's lower bound on
``eps``); its matrices share one sparsity pattern, so a solve forms ``A(p)`` by one small
matrix-vector product on the stored entries.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray

from ._core import NONFINITE, SolveInfo

__all__ = ["STATUS", "svec_index", "svec", "ConicFamily", "make_family", "solve_family",
           "AffineFamily", "make_affine_family", "solve_affine"]

#: Clarabel's status -> cvxpy's status string (as cvxpy's own Clarabel interface maps it).
STATUS = {
    "Solved": "optimal",
    "PrimalInfeasible": "infeasible",
    "DualInfeasible": "unbounded",
    "AlmostSolved": "optimal_inaccurate",
    "AlmostPrimalInfeasible": "infeasible_inaccurate",
    "AlmostDualInfeasible": "unbounded_inaccurate",
    "MaxIterations": "user_limit",
    "MaxTime": "user_limit",
}
_WITH_SOLUTION = ("optimal", "optimal_inaccurate", "user_limit")


def svec_index(n: int) -> tuple[NDArray[np.intp], NDArray[np.intp], NDArray[np.float64]]:
    """Rows, columns and weights of Clarabel's PSD-triangle vectorisation of ``n x n``.

    Parameters
    ----------
    n
        Matrix size.

    Returns
    -------
    (rows, cols, weights)
        ``svec(M) = weights * M[rows, cols]``: the upper triangle by columns, off-diagonal
        entries times ``sqrt(2)``.
    """
    c, r = np.tril_indices(n)  # (c, r) with r <= c, by columns of the upper triangle
    w = np.where(r == c, 1.0, math.sqrt(2.0))
    return r, c, w


def svec(M: NDArray[np.float64]) -> NDArray[np.float64]:
    """Clarabel's vectorisation of a symmetric matrix, or of a stack ``(k, n, n)`` of them.

    Parameters
    ----------
    M
        ``n x n`` or ``k x n x n``.

    Returns
    -------
    numpy.ndarray
        ``n (n + 1) / 2`` entries (per matrix).
    """
    M = np.asarray(M, dtype=float)
    r, c, w = svec_index(M.shape[-1])
    return w * M[..., r, c]


@dataclass(frozen=True)
class ConicFamily:
    """``min q^T x  s.t.  (A0 + p A1) x + s = b,  s in K`` for any scalar ``p``.

    Attributes
    ----------
    q : numpy.ndarray
        Objective.
    A0, A1 : scipy.sparse.csc_matrix
        Constraint data (rows in the order of ``cones``; see :func:`make_family`).
    b : numpy.ndarray
        Right-hand side.
    cones : tuple of (str, int)
        ``("zero", k)``, ``("nonneg", k)`` or ``("psd", n)`` in row order.
    """

    q: NDArray[np.float64]
    A0: Any
    A1: Any
    b: NDArray[np.float64]
    cones: tuple[tuple[str, int], ...]


def make_family(q, A0, A1, b, cones) -> ConicFamily:
    """A :class:`ConicFamily` from dense or sparse data (stored as CSC, zeros dropped).

    Parameters
    ----------
    q, A0, A1, b, cones
        As the attributes of :class:`ConicFamily`.

    Returns
    -------
    ConicFamily
    """
    import scipy.sparse as sp

    return ConicFamily(q=np.asarray(q, dtype=float), A0=sp.csc_matrix(A0),
                       A1=sp.csc_matrix(A1), b=np.asarray(b, dtype=float),
                       cones=tuple((str(k), int(n)) for k, n in cones))


def _cones(spec: tuple[tuple[str, int], ...]) -> list:
    import clarabel

    make = {"zero": clarabel.ZeroConeT, "nonneg": clarabel.NonnegativeConeT,
            "psd": clarabel.PSDTriangleConeT}
    return [make[kind](k) for kind, k in spec]


def solve_family(fam: ConicFamily, p: float) -> tuple[SolveInfo, NDArray[np.float64] | None]:
    """Solve the family at ``p`` with Clarabel's default settings (those cvxpy passes).

    Parameters
    ----------
    fam
        The conic data.
    p
        The parameter.

    Returns
    -------
    (SolveInfo, x)
        cvxpy's status string (``"solver_error: ..."`` when Clarabel fails, ``NONFINITE``
        for an "optimal" answer with a non-finite entry) and the primal solution (``None``
        when there is none or it is not finite).
    """
    A = (fam.A0 + p * fam.A1).tocsc() if p else fam.A0
    return _clarabel(fam.q, A, fam.b, fam.cones)


def _clarabel(q, A, b, cones) -> tuple[SolveInfo, NDArray[np.float64] | None]:
    """One Clarabel solve of ``min q^T x  s.t.  A x + s = b,  s in cones`` (see
    :func:`solve_family` for what is returned)."""
    import clarabel
    import scipy.sparse as sp

    n = A.shape[1]
    settings = clarabel.DefaultSettings()
    settings.verbose = False
    try:
        solver = clarabel.DefaultSolver(sp.csc_matrix((n, n)), q, A, b, _cones(cones), settings)
        sol = solver.solve()
    except Exception as exc:  # noqa: BLE001  (a solver failure is an inconclusive answer)
        return SolveInfo(f"solver_error: Clarabel: {exc}", math.nan), None
    raw = str(sol.status)
    status = STATUS.get(raw, f"solver_error: Clarabel {raw}")
    t = float(sol.solve_time) if sol.solve_time else math.nan
    if status not in _WITH_SOLUTION:
        return SolveInfo(status, t), None
    x = np.asarray(sol.x, dtype=float)
    if not np.all(np.isfinite(x)):
        return SolveInfo(NONFINITE if status == "optimal" else status, t), None
    return SolveInfo(status, t), x


@dataclass(frozen=True)
class AffineFamily:
    """``min q^T x  s.t.  A(p) x + s = b(p),  s in K`` for a parameter vector ``p``.

    ``A(p) = A_0 + sum_i p_i A_i`` and ``b(p) = b_0 + sum_i p_i b_i``.

    Attributes
    ----------
    q : numpy.ndarray
        Objective.
    data : numpy.ndarray
        ``(1 + k, nnz)``: the entries of ``A_0, A_1, ..., A_k`` on the common pattern.
    indices, indptr : numpy.ndarray
        The CSC pattern (``shape`` rows and columns).
    shape : tuple of int
        ``(rows, columns)`` of ``A``.
    b : numpy.ndarray
        ``(1 + k, rows)``: ``b_0, b_1, ..., b_k``.
    cones : tuple of (str, int)
        As :class:`ConicFamily`.
    """

    q: NDArray[np.float64]
    data: NDArray[np.float64]
    indices: NDArray[np.int32]
    indptr: NDArray[np.int32]
    shape: tuple[int, int]
    b: NDArray[np.float64]
    cones: tuple[tuple[str, int], ...]

    @property
    def n_params(self) -> int:
        """Number ``k`` of parameters."""
        return self.data.shape[0] - 1

    def A(self, p) -> Any:
        """``A(p)`` as a CSC matrix."""
        import scipy.sparse as sp

        w = np.concatenate([[1.0], np.asarray(p, dtype=float)])
        return sp.csc_matrix((w @ self.data, self.indices, self.indptr), shape=self.shape)

    def rhs(self, p) -> NDArray[np.float64]:
        """``b(p)``."""
        return np.concatenate([[1.0], np.asarray(p, dtype=float)]) @ self.b


def make_affine_family(q, As, bs, cones) -> AffineFamily:
    """An :class:`AffineFamily` from dense matrices ``As = (A_0, ..., A_k)`` and right-hand
    sides ``bs = (b_0, ..., b_k)`` (the pattern: every entry nonzero in one of them).

    Parameters
    ----------
    q
        Objective.
    As, bs
        Sequences of ``1 + k`` dense ``(rows, n)`` matrices and ``(rows,)`` vectors.
    cones
        As :class:`ConicFamily`.

    Returns
    -------
    AffineFamily
    """
    import scipy.sparse as sp

    stack = np.asarray(As, dtype=float)
    bs = np.asarray(bs, dtype=float)
    if stack.ndim != 3 or bs.shape != (stack.shape[0], stack.shape[1]):
        raise ValueError("As must be (1 + k, rows, n) and bs (1 + k, rows)")
    pattern = sp.csc_matrix(np.any(stack != 0.0, axis=0).astype(float))
    pattern.sort_indices()
    cols = np.repeat(np.arange(stack.shape[2]), np.diff(pattern.indptr))
    data = stack[:, pattern.indices, cols]
    return AffineFamily(q=np.asarray(q, dtype=float), data=np.ascontiguousarray(data),
                        indices=pattern.indices.copy(), indptr=pattern.indptr.copy(),
                        shape=(stack.shape[1], stack.shape[2]), b=bs,
                        cones=tuple((str(k), int(n)) for k, n in cones))


def solve_affine(fam: AffineFamily, p) -> tuple[SolveInfo, NDArray[np.float64] | None]:
    """Solve the family at the parameter vector ``p`` (Clarabel's default settings).

    Parameters
    ----------
    fam
        The conic data.
    p
        The ``k`` parameters.

    Returns
    -------
    (SolveInfo, x)
        As :func:`solve_family`.
    """
    return _clarabel(fam.q, fam.A(p), fam.rhs(p), fam.cones)
