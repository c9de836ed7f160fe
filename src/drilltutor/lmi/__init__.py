"""One LMI core for Theorem 1, Corollary 1 and Theorem 2 of the paper.

* blocks: :func:`he`, :func:`sym`, :func:`W_matrix`, :func:`U_matrix`, :func:`gamma_extra`,
  :func:`gamma_mu`, the forms (:data:`FORMS`, :data:`DEFAULT_FORM`);
* the solve-recheck-decide policy: :func:`solve` (Clarabel, one warning policy),
  :func:`min_eig` / :func:`max_eig` (numpy re-check), :func:`decide` (the :data:`Verdict`
  rule: solver "inaccurate" or a violated margin is inconclusive, never feasible);
* results: :class:`LyapunovValues` and :class:`Certificate`;
* input checks and the size guard (:func:`check_size`).

cvxpy is imported inside the functions that solve, never at import time.
"""

from ._blocks import DEFAULT_FORM as DEFAULT_FORM
from ._blocks import FORMS as FORMS
from ._blocks import Form as Form
from ._blocks import U_matrix as U_matrix
from ._blocks import W_matrix as W_matrix
from ._blocks import check_form as check_form
from ._blocks import gamma_extra as gamma_extra
from ._blocks import gamma_mu as gamma_mu
from ._blocks import he as he
from ._blocks import sym as sym
from ._checks import _gain_pair as _gain_pair  # noqa: F401  (the engines' check)
from ._checks import check_size as check_size
from ._checks import lmi_estimate as lmi_estimate
from ._checks import order as order
from ._checks import rate as rate
from ._core import NONFINITE as NONFINITE
from ._core import VERDICTS as VERDICTS
from ._core import Certificate as Certificate
from ._core import LyapunovValues as LyapunovValues
from ._core import SolveInfo as SolveInfo
from ._core import Verdict as Verdict
from ._core import decide as decide
from ._core import finite_status as finite_status
from ._core import max_eig as max_eig
from ._core import min_eig as min_eig
from ._core import solve as solve

__all__ = [
    "DEFAULT_FORM", "FORMS", "Form", "U_matrix", "W_matrix", "check_form", "gamma_extra",
    "gamma_mu", "he", "sym", "check_size", "lmi_estimate", "order", "rate",
    "VERDICTS", "Certificate", "LyapunovValues", "SolveInfo", "Verdict", "decide", "max_eig",
    "min_eig", "solve", "finite_status", "NONFINITE",
]
