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
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray

from ._core import NONFINITE, SolveInfo

__all__ = ["STATUS", "svec_index", "svec", "ConicFamily", "make_family", "solve_family"]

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
    import clarabel
    import scipy.sparse as sp

    A = (fam.A0 + p * fam.A1).tocsc() if p else fam.A0
    n = A.shape[1]
    settings = clarabel.DefaultSettings()
    settings.verbose = False
    try:
        solver = clarabel.DefaultSolver(sp.csc_matrix((n, n)), fam.q, A, fam.b,
                                        _cones(fam.cones), settings)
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
