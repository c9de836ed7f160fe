"""The blocks shared by Theorem 1, Corollary 1 and Theorem 2 of the paper.

The Lyapunov functional of the paper (its Eq. (16)) is
``V_N = Z_N^T P_N Z_N + int_0^1 chi^T W(x) chi dx`` with
``W(x) = diag(S1 + x R1, S2 + (1 - x) R2)``.  Its derivative along the PDE produces the
kernel ``U(x)`` and the boundary conditions ``Gamma_x`` (the paper's Eq. (12), and its
decay-rate version for Corollary 1).  Every function accepts numpy numbers *or* cvxpy
expressions for the decision variables, so the LMI and its numpy re-check share one code
path.
"""

from __future__ import annotations

from typing import Literal

import numpy as np

__all__ = [
    "he",
    "sym",
    "W_matrix",
    "U_matrix",
    "gamma_extra",
    "gamma_mu",
    "Form",
    "FORMS",
    "DEFAULT_FORM",
    "check_form",
]

Form = Literal["rigorous", "printed"]
#: The two forms of the decay-rate / practical conditions: ``"rigorous"`` (derived from the
#: PDE, proven) and ``"printed"`` (as the paper prints Corollary 1 and Theorem 2).
FORMS: tuple[str, ...] = ("rigorous", "printed")
#: The one default form: ``"rigorous"``, because the printed decay-rate condition of
#: Corollary 1 injects a lower bound of ``V_N`` where an upper bound is needed and the printed
#: Theorem 2 uses the wrong inclusion of level sets; only the rigorous form is a proof.  The
#: paper's own procedure is the named preset ``drilltutor.practical.PAPER``.
DEFAULT_FORM: Form = "rigorous"

_E11 = np.array([[1.0, 0.0], [0.0, 0.0]])
_E22 = np.array([[0.0, 0.0], [0.0, 1.0]])
_OFF = np.array([[0.0, 1.0], [1.0, 0.0]])


def check_form(form: str) -> str:
    """``form`` if it is one of :data:`FORMS`, else a one-line ``ParameterError``.

    Parameters
    ----------
    form
        ``"rigorous"`` or ``"printed"``.

    Returns
    -------
    str
    """
    from .. import validate

    return validate.choice("form", form, FORMS)


def he(X):
    """``He(X) = X + X^T`` (the paper's notation).

    Parameters
    ----------
    X
        A square matrix, numpy array or cvxpy expression.

    Returns
    -------
    Same type as ``X``: ``X + X^T``.
    """
    return X + X.T


def sym(X):
    """``(X + X^T) / 2``: the symmetric part, handed to the solver's PSD cone.

    cvxpy needs the symmetry of a matrix expression made explicit; numpy rounding does too.

    Parameters
    ----------
    X
        A square numpy array or cvxpy expression to symmetrise.

    Returns
    -------
    Same type as ``X``, exactly symmetric.
    """
    return 0.5 * (X + X.T)


def W_matrix(S1, S2, R1, R2, x: float):
    """Kernel ``W(x) = diag(S1 + x R1, S2 + (1 - x) R2)`` of the paper's Eq. (16).

    Parameters
    ----------
    S1, S2, R1, R2
        Entries of ``S = diag(S1, S2)`` and ``R = diag(R1, R2)`` (numbers or cvxpy).
    x
        Position along the pipe, in ``[0, 1]``.

    Returns
    -------
    2 x 2 matrix (numpy array or cvxpy expression).
    """
    return (S1 + x * R1) * _E11 + (S2 + (1.0 - x) * R2) * _E22


def U_matrix(S1, S2, R1, R2, x: float):
    """``U(x)`` of the proof of Theorem 1 (``U_0 = U(0)``, ``U_1 = U(1)``).

    Parameters
    ----------
    S1, S2, R1, R2
        Entries of ``S`` and ``R``.
    x
        Position in ``[0, 1]``.

    Returns
    -------
    2 x 2 matrix.
    """
    w1 = S1 + x * R1
    w2 = S2 + (1.0 - x) * R2
    return 2 * w1 * _E11 + 2 * w2 * _E22 + (w1 + w2) * _OFF


def gamma_extra(m, S1, S2, R1, R2, Q, x: float):
    """``Gamma_x = c R + (gamma_t / 2) U(x) - Q``, the paper's Eq. (12) at ``x`` (0 or 1).

    Parameters
    ----------
    m
        Anything with the wave speed ``c`` and damping ``gamma_t`` as attributes
        (:class:`drilltutor.theorem1.Theorem1Matrices`).
    S1, S2, R1, R2, Q
        Decision variables.
    x
        0 or 1.

    Returns
    -------
    2 x 2 matrix.
    """
    R = R1 * _E11 + R2 * _E22
    return m.c * R + 0.5 * m.gamma_t * U_matrix(S1, S2, R1, R2, x) - Q


def gamma_mu(m, S1, S2, R1, R2, Q, x: float, *, mu, form: str = DEFAULT_FORM):
    """The boundary condition at ``x`` with decay rate ``mu`` (Corollary 1, Theorem 2).

    Parameters
    ----------
    m
        Carrier of ``c`` and ``gamma_t``.
    S1, S2, R1, R2, Q
        Decision variables.
    x
        0 or 1 (the condition is affine in ``x``, so ``>= 0`` at both ends gives ``>= 0`` on
        ``[0, 1]``).
    mu
        Decay rate (Theorem 2 uses ``tau0 / 2``).
    form
        ``"rigorous"``: ``Gamma_x(mu) = c R + (gamma_t/2) U(x) - 2 mu W(x) - Q``, what the
        derivative ``dV_N/dt + 2 mu V_N`` needs; ``"printed"``: the paper's Eq. (12)
        unchanged.

    Returns
    -------
    2 x 2 matrix.
    """
    check_form(form)
    out = gamma_extra(m, S1, S2, R1, R2, Q, x)
    if form == "rigorous":
        out = out - 2 * mu * W_matrix(S1, S2, R1, R2, x)
    return out
