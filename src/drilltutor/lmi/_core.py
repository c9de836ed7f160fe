"""Solve, re-check and decide: the one LMI policy of Theorem 1, Corollary 1 and Theorem 2.

* :func:`solve` runs Clarabel through cvxpy under one warning policy and returns the status.
* :func:`min_eig` / :func:`max_eig` are the numpy eigenvalue re-check of a returned matrix.
* :func:`decide` turns a status and the re-checked margins into a :data:`Verdict`:
  ``"feasible"`` only when the solver reports ``optimal`` *and* every re-checked margin is at
  least half the strictness margin; ``"infeasible"`` only on the solver's (accurate) proof
  that no strict solution exists; anything else -- ``*_inaccurate``, a solver error, a
  violated margin -- is ``"inconclusive"``, never ``"feasible"``.
* :class:`Certificate` is what every LMI of the package returns.
"""

from __future__ import annotations

import math
import warnings
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any, Literal

import numpy as np
from numpy.typing import NDArray

__all__ = [
    "Verdict",
    "VERDICTS",
    "LyapunovValues",
    "Certificate",
    "SolveInfo",
    "solve",
    "finite_status",
    "NONFINITE",
    "min_eig",
    "max_eig",
    "decide",
]

Verdict = Literal["feasible", "infeasible", "inconclusive"]
VERDICTS: tuple[str, ...] = ("feasible", "infeasible", "inconclusive")


@dataclass(frozen=True)
class LyapunovValues:
    """Numeric Lyapunov variables of the paper's Eq. (12): ``P_N``, ``S``, ``R``, ``Q``.

    ``S = diag(S1, S2)``, ``R = diag(R1, R2)``; ``Q`` is the 2 x 2 matrix of Theorem 1.

    Attributes
    ----------
    P : numpy.ndarray
        ``P_N``, symmetric, ``n_Z x n_Z``.
    S1, S2, R1, R2 : float
        The diagonal entries of ``S`` and ``R``.
    Q : numpy.ndarray
        The symmetric ``2 x 2`` matrix ``Q``.
    """

    P: NDArray[np.float64]
    S1: float
    S2: float
    R1: float
    R2: float
    Q: NDArray[np.float64]

    @property
    def S(self) -> tuple[float, float]:
        """``(S1, S2)``."""
        return (self.S1, self.S2)

    @property
    def R(self) -> tuple[float, float]:
        """``(R1, R2)``."""
        return (self.R1, self.R2)


@dataclass(frozen=True)
class Certificate:
    """A verified LMI answer: what was certified, the verdict and the re-checked margins.

    Attributes
    ----------
    verdict
        ``"feasible"``, ``"infeasible"`` or ``"inconclusive"`` (see :func:`decide`).
    margins
        Eigenvalue margins recomputed with numpy from the returned matrices.
    variables
        The Lyapunov variables (``None`` when the solver returned none).
    certifies
        What a ``"feasible"`` verdict proves, in words.
    status
        The solver's status (``"optimal"``, ``"optimal_inaccurate"``, ...).
    solve_time
        Solver time [s] (NaN when unknown).
    """

    verdict: str
    margins: dict[str, float]
    variables: Any
    certifies: str
    status: str
    solve_time: float

    @property
    def feasible(self) -> bool:
        """``True`` iff the verdict is ``"feasible"``."""
        return self.verdict == "feasible"


@dataclass(frozen=True)
class SolveInfo:
    """Status and solver time of one :func:`solve`.

    Attributes
    ----------
    status : str
        cvxpy's status string (``"optimal"``, ``"optimal_inaccurate"``, ``"infeasible"``, ...).
    solve_time : float
        Solver time [s] (NaN when unknown).
    """

    status: str
    solve_time: float

    @property
    def optimal(self) -> bool:
        """``True`` iff the solver reports an accurate optimum."""
        return self.status == "optimal"


def solve(problem) -> SolveInfo:
    """Solve a cvxpy problem with Clarabel under the package's one warning policy.

    Parameters
    ----------
    problem
        A ``cvxpy.Problem``.

    Returns
    -------
    SolveInfo
        The status (``"solver_error: ..."`` when Clarabel fails) and the solver time.

    Notes
    -----
    cvxpy warns "Solution may be inaccurate" next to an ``*_inaccurate`` status; the status
    is what :func:`decide` reads (it makes the verdict inconclusive), so the warning is not
    repeated to the user.  Every other warning passes through.
    """
    import cvxpy as cp

    try:
        with warnings.catch_warnings():
            warnings.filterwarnings("ignore", message="Solution may be inaccurate")
            problem.solve(solver=cp.CLARABEL)
        status = str(problem.status)
    except cp.error.SolverError as exc:
        status = f"solver_error: {exc}"
    status = finite_status(problem, status)
    stats = getattr(problem, "solver_stats", None)
    t = getattr(stats, "solve_time", None) if stats is not None else None
    return SolveInfo(status, float(t) if t else math.nan)


#: The status given to an "optimal" answer with a NaN or infinite entry (inconclusive).
NONFINITE = "optimal_nonfinite"


def finite_status(problem, status: str) -> str:
    """``status``, unless the solver said optimal but a variable has a non-finite entry.

    Such an answer proves nothing: its status becomes :data:`NONFINITE` (which
    :func:`decide` calls inconclusive) and every variable's value is cleared, so that no
    re-check computes eigenvalues of NaN.

    Parameters
    ----------
    problem
        A solved ``cvxpy.Problem``.
    status
        The status the solver reported.

    Returns
    -------
    str
        The status to use.
    """
    if status != "optimal":
        return status
    variables = problem.variables()
    ok = True
    for v in variables:
        val = v.value
        if val is not None and not np.all(np.isfinite(np.asarray(val, dtype=float))):
            ok = False
            break
    if ok:
        return status
    for v in variables:
        v.value = None
    return NONFINITE


def min_eig(X) -> float:
    """Smallest eigenvalue of the symmetric part of ``X`` (numpy re-check).

    Parameters
    ----------
    X
        A square numpy matrix (a solved cvxpy value), re-checked in float64.

    Returns
    -------
    float
        ``> 0`` certifies ``X + X^T > 0``.
    """
    return float(_sym_eigs(X)[0])


def _sym_eigs(X) -> NDArray[np.float64]:
    """Ascending eigenvalues of ``(X + X^T) / 2`` in float64 (all NaN when ``X`` has a
    non-finite entry: no verdict can rest on it)."""
    X = np.asarray(X, dtype=float)
    if not np.all(np.isfinite(X)):
        return np.full(max(X.shape[0], 1) if X.ndim else 1, np.nan)
    return np.linalg.eigvalsh(0.5 * (X + X.T))


def max_eig(X) -> float:
    """Largest eigenvalue of the symmetric part of ``X`` (numpy re-check).

    Parameters
    ----------
    X
        A square numpy matrix; an LMI ``X < 0`` holds when the result is negative.

    Returns
    -------
    float
        The largest eigenvalue of ``(X + X^T) / 2``.
    """
    return float(_sym_eigs(X)[-1])


def decide(status: str, slacks: Mapping[str, float], *, tol: float,
           proven_infeasible: bool = False) -> str:
    """The verdict rule shared by every LMI of the package.

    Parameters
    ----------
    status
        Solver status.
    slacks
        Re-checked margins oriented so that ``>= 0`` means the condition holds.
    tol
        Strictness margin asked of the solver; a re-checked slack must be ``>= tol / 2``.
    proven_infeasible
        The solver's accurate answer shows that no strict solution exists.

    Returns
    -------
    str
        ``"feasible"``, ``"infeasible"`` or ``"inconclusive"``.
    """
    if status != "optimal":
        return "infeasible" if status == "infeasible" else "inconclusive"
    if proven_infeasible:
        return "infeasible"
    if slacks and all(math.isfinite(v) and v >= 0.5 * tol for v in slacks.values()):
        return "feasible"
    return "inconclusive"
