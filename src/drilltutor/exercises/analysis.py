"""Checkers for the exercises of chapters 6-10 (Legendre projections, Theorem 1, stick-slip,
Theorem 2, PI design).

Every checker computes the right answer with the library at the moment it is called (no
number is typed in here) and returns the core's :class:`~drilltutor.exercises.Feedback`
(``.correct``, ``.message``), displayed as one line in the notebook.  A certificate is not
compared with a reference certificate: it is *verified* (any valid matrices pass).

Heavy modules (cvxpy for the decay rate, the critical-speed solver) are imported inside the
checkers that need them.
"""

from __future__ import annotations

import math

import numpy as np

from ..errors import ParameterError, ParameterTypeError
from ..operating import Gains, OperatingPoint, as_gains
from ..parameters import NormalizedParameters, kp_delay_bound, mu_max, normalize
from ._core import Feedback, check_certificate, check_matrix, check_number

__all__ = [
    "check_legendre_norm",
    "check_bessel_gap_exp",
    "check_ell_matrix",
    "check_lemma_L",
    "check_theorem1_certificate",
    "check_decay_rate",
    "check_cfl_number",
    "check_upwind_diffusion",
    "check_tau0_limit",
    "check_x_bound",
    "check_sector_condition",
    "check_kp_delay_bound",
]


def _params(params: NormalizedParameters | None) -> NormalizedParameters:
    return normalize() if params is None else params


def _order(N: int) -> int:
    if isinstance(N, bool) or not isinstance(N, (int, np.integer)) or N < 0:
        raise ParameterError(f"N must be an integer >= 0, got {N!r}")
    return int(N)


# --- chapter 6: Legendre polynomials and the Bessel inequality --------------------------------

def check_legendre_norm(answer: float, *, k: int) -> Feedback:
    """Squared norm ``||L_k||^2`` on ``[0, 1]`` (computed by Gauss quadrature).

    Parameters
    ----------
    answer
        The student's value of ``int_0^1 L_k(x)^2 dx``.
    k
        Degree of the shifted Legendre polynomial, ``>= 0``.

    Returns
    -------
    Feedback
    """
    from ..legendre import numeric

    k = _order(k)
    nodes, weights = numeric.gauss_nodes(k + 2)
    expected = float(np.sum(weights * numeric.shifted_legendre(k, nodes) ** 2))
    return check_number(answer, expected, rtol=1e-9, name=f"||L_{k}||^2")


def check_bessel_gap_exp(answer: float, *, N: int) -> Feedback:
    """Bessel gap ``delta_N(e^x) = int e^{2x} - sum_k (2k+1) X_k^2`` (exact, via sympy).

    Parameters
    ----------
    answer
        The student's value of the gap.
    N
        Projection order, ``>= 0``.

    Returns
    -------
    Feedback
    """
    import sympy

    from ..legendre import symbolic

    N = _order(N)
    expected = float(symbolic.bessel_gap(N, sympy.exp(symbolic.x)))
    return check_number(answer, expected, rtol=1e-6, name=f"delta_{N}(e^x)")


def check_ell_matrix(answer, *, N: int) -> Feedback:
    """The derivative coefficients ``ell_{k,j}`` (row ``k`` = the differentiated polynomial).

    Parameters
    ----------
    answer
        The student's matrix.
    N
        Order; the matrix is ``(N+1) x (N+1)``.

    Returns
    -------
    Feedback
    """
    from ..legendre import numeric

    return check_matrix(answer, numeric.ell_matrix(_order(N)), rtol=1e-12)


def check_lemma_L(answer, *, N: int, params: NormalizedParameters | None = None) -> Feedback:
    """The matrix ``L_N`` of the paper's Lemma 5 as derived (plus sign on ``gamma_t / 2``).

    Parameters
    ----------
    answer
        The student's ``L_N`` (``2(N+1) x 2(N+1)``).
    N
        Order.
    params
        Normalised parameters (``None``: the paper's).

    Returns
    -------
    Feedback
    """
    from ..legendre import numeric

    p = _params(params)
    return check_matrix(answer, numeric.L_N(_order(N), p.c, p.gamma_t), rtol=1e-9)


# --- chapter 7: Theorem 1 and Corollary 1 -----------------------------------------------------



def check_theorem1_certificate(certificate, *, N: int,
                               gains: Gains | OperatingPoint | None = None,
                               params: NormalizedParameters | None = None) -> Feedback:
    """Verify a Theorem 1 certificate ``(P_N, S, R, Q)`` with numpy eigenvalues.

    Parameters
    ----------
    certificate
        ``(P, S, R, Q)``, or an object with those attributes (what
        :func:`drilltutor.theorem1.stability` returns): ``P_N`` symmetric, ``(2 + 2(N+1))``
        square; ``S`` and ``R`` pairs ``(S_1, S_2)``, ``(R_1, R_2)`` of scalars; ``Q`` a
        ``2 x 2`` symmetric matrix.
    N
        Projection order.
    gains
        PI gains: :class:`~drilltutor.Gains` or an :class:`~drilltutor.OperatingPoint` (its
        gains); ``None``: the paper's.
    params
        Normalised parameters (``None``: the paper's).

    Returns
    -------
    Feedback
        Right iff ``Theta_N < 0``, ``P_N + S_N > 0``, ``Gamma_0, Gamma_1 >= 0``, ``S > 0``,
        ``R >= 0`` and ``Q > 0`` (the paper's Theorem 1 asks for ``Q`` positive definite).
    """
    from .. import theorem1 as t1

    if all(hasattr(certificate, a) for a in "PSRQ"):
        P, S, R, Q = certificate.P, certificate.S, certificate.R, certificate.Q
    else:
        try:
            P, S, R, Q = certificate
        except (TypeError, ValueError):
            return Feedback(correct=False, message="give the certificate as (P, S, R, Q)")
    m = t1.build_matrices(_order(N), as_gains(gains), params=_params(params))
    P = np.asarray(P, dtype=float)
    Q = np.asarray(Q, dtype=float)
    if P.shape != (m.n_Z, m.n_Z) or Q.shape != (2, 2):
        return Feedback(correct=False,
                        message=f"P must be {m.n_Z} x {m.n_Z} and Q 2 x 2 at N = {N} "
                                f"(got {P.shape} and {Q.shape})")
    try:
        (s1, s2), (r1, r2) = (float(v) for v in S), (float(v) for v in R)
    except (TypeError, ValueError):
        return Feedback(correct=False, message="S and R must each be a pair of two numbers "
                                                "(multiply each entry, not the tuple)")
    return check_certificate({
        "Theta_N < 0": (t1.theta_N(m, P, s1, s2, r1, r2, Q), "<0"),
        "P_N + S_N > 0": (P + t1.S_N(m, s1, s2), ">0"),
        "Gamma_0 >= 0": (t1.gamma_extra(m, s1, s2, r1, r2, Q, 0.0), ">=0"),
        "Gamma_1 >= 0": (t1.gamma_extra(m, s1, s2, r1, r2, Q, 1.0), ">=0"),
        "S > 0": (np.diag([s1, s2]), ">0"),
        "R >= 0": (np.diag([r1, r2]), ">=0"),
        "Q > 0": (Q, ">0"),
    })


def check_decay_rate(answer: float, *, N: int, gains: Gains | OperatingPoint | None = None,
                     params: NormalizedParameters | None = None) -> Feedback:
    """Largest decay rate certified by the rigorous Corollary 1 at order ``N``.

    Parameters
    ----------
    answer
        The student's certified ``mu``.
    N
        Projection order.
    gains
        PI gains: :class:`~drilltutor.Gains` or an :class:`~drilltutor.OperatingPoint` (its
        gains); ``None``: the paper's.
    params
        Normalised parameters (``None``: the paper's).

    Returns
    -------
    Feedback
    """
    from .. import theorem1 as t1

    mu = t1.decay_rate(_order(N), as_gains(gains), tol=1e-6, form="rigorous",
                       params=_params(params)).mu
    return check_number(answer, mu, rtol=1e-3, name=f"certified mu (N = {N})")


# --- chapter 8: stick-slip, the schemes and the critical speed --------------------------------

def check_cfl_number(answer: float, *, cells: int, dt: float,
                     params: NormalizedParameters | None = None) -> Feedback:
    """CFL number ``nu = c dt / dx`` of the first-order scheme (``dx = 1 / cells``).

    Parameters
    ----------
    answer
        The student's ``nu``.
    cells
        Number of space cells.
    dt
        Time step.
    params
        Normalised parameters giving the wave speed ``c`` (``None``: Table III).

    Returns
    -------
    Feedback
    """
    nu = _params(params).c * float(dt) * int(cells)
    return check_number(answer, nu, rtol=1e-3, name="CFL number")


def check_upwind_diffusion(answer: float, *, cells: int, nu: float,
                           params: NormalizedParameters | None = None) -> Feedback:
    """Numerical diffusion ``c dx (1 - nu) / 2`` added by upwinding (modified equation).

    Parameters
    ----------
    answer
        The student's diffusion coefficient.
    cells
        Number of space cells, ``dx = 1 / cells``.
    nu
        CFL number in ``(0, 1]``.
    params
        Normalised parameters (``None``: the paper's).

    Returns
    -------
    Feedback
    """
    expected = _params(params).c / int(cells) * (1.0 - float(nu)) / 2.0
    return check_number(answer, expected, rtol=1e-3, name="numerical diffusion")




# --- chapters 9 and 10: Theorem 2 and the design ----------------------------------------------

def check_tau0_limit(answer: float, *, gains: Gains | OperatingPoint | None = None,
                     params: NormalizedParameters | None = None) -> Feedback:
    """Upper limit of ``tau0`` in Theorem 2: ``2 mu_max(kp)`` (Corollary 2's remark).

    Parameters
    ----------
    answer
        The student's limit.
    gains
        PI gains: :class:`~drilltutor.Gains` or an :class:`~drilltutor.OperatingPoint` (its
        gains); ``None``: the paper's.
    params
        Normalised parameters (``None``: the paper's).

    Returns
    -------
    Feedback
    """
    return check_number(answer, 2.0 * mu_max(as_gains(gains), params=_params(params)), rtol=1e-3,
                        name="2 mu_max")


def check_x_bound(answer: float, *, v_max: float, eps1: float) -> Feedback:
    """``X_bound = sqrt(V_max / eps_1)`` of Theorem 2.

    Parameters
    ----------
    answer
        The student's ``X_bound``.
    v_max, eps1
        Level of the invariant set and the lower constant of ``V``, both ``> 0``.

    Returns
    -------
    Feedback
    """
    if not (v_max > 0 and eps1 > 0):
        raise ParameterError(f"v_max and eps1 must be > 0, got {v_max!r}, {eps1!r}")
    return check_number(answer, math.sqrt(v_max / eps1), rtol=1e-6, name="X_bound")


_CONDITIONS = ("upper", "lower", "sign", "stick_minus", "stick_plus")


def check_sector_condition(answer: bool, *, theta: float, torque: float, condition: str,
                           params: NormalizedParameters | None = None) -> Feedback:
    """Does one sector condition hold at the state ``(theta, T)``?

    Parameters
    ----------
    answer
        The student's ``True`` (holds) or ``False``.
    theta
        Bit speed ``z1`` [rad/s].
    torque
        Friction torque ``T`` [N m] (while stuck: the torque that holds the bit).
    condition
        ``"upper"`` (``T^2 <= Tmax^2``), ``"lower"`` (``Tmin^2 <= T^2``), ``"sign"``
        (``theta T >= 0``), ``"stick_minus"`` / ``"stick_plus"`` (``theta (T -/+ Tmin) >= 0``).
    params
        Normalised parameters (``None``: the paper's).

    Returns
    -------
    Feedback
    """
    from .. import practical as pr

    if condition not in _CONDITIONS:
        raise ParameterError(
            f"condition must be one of {', '.join(_CONDITIONS)}, got {condition!r}")
    if not isinstance(answer, (bool, np.bool_)):
        raise ParameterTypeError(f"answer must be True or False, got {answer!r}")
    fr = _params(params).friction
    residuals = pr.sector_residuals(float(theta), float(torque), fr.T_min, fr.T_max)
    residual = float(residuals[condition])
    holds = residual <= 0.0
    if bool(answer) == holds:
        verdict = "holds" if holds else "fails"
        return Feedback(correct=True, message=f"the condition {verdict} (residual {residual:.4g})")
    return Feedback(correct=False,
                    message=f"the residual is {residual:.4g}, so the condition "
                            f"{'holds' if holds else 'fails'}")


def check_kp_delay_bound(answer: float, *, params: NormalizedParameters | None = None) -> Feedback:
    """The delay-robust limit on ``kp`` of the paper's Section IV-C (``kp <= g~``).

    Parameters
    ----------
    answer
        The student's largest delay-robust ``kp``.
    params
        Normalised parameters (``None``: the paper's).

    Returns
    -------
    Feedback
    """
    return check_number(answer, kp_delay_bound(params=_params(params)), rtol=1e-3, name="kp limit")
