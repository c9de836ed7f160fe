"""Exact (sympy) derivation of the Legendre facts used by the paper (Appendix A, Lemma 5).

Everything here is *computed* by sympy from the Appendix's definition

.. math:: \\mathcal L_k(x) = (-1)^k \\sum_{l=0}^k (-1)^l \\binom{k}{l}\\binom{k+l}{l} x^l,

never typed in: the Gram matrix (orthogonal, ``||L_k||^2 = 1/(2k+1)``, so *not* orthonormal
as the Appendix says), the boundary values, the derivative coefficients ``ell`` (by exact
projection of ``L_k'`` on ``L_j``), the Bessel gap of Lemma 4 and the matrices of
Lemma 5 (Eq. (32), Eq. (13)).

Integrals of polynomials use :class:`sympy.Poly` coefficients (``int_0^1 x^i dx = 1/(i+1)``)
rather than :func:`sympy.integrate`, and the expensive builders are cached.  Cached results
are immutable (``sympy.ImmutableMatrix``, ``sympy.Poly``) so no caller can corrupt them.

Orientation: ``d/dx L_k = sum_j ell[k, j] L_j`` (row ``k`` = differentiated polynomial).

Lemma 5 is derived two independent ways:

``method="ibp"``
    the paper's proof: ``dX_k/dt = int chi_t L_k`` with Eq. (18), one integration by parts
    ``int chi_x L_k = [chi L_k]_0^1 - int chi L_k'`` and ``L_k' = sum_j ell[k, j] L_j``; the
    matrices are read off as Jacobians of the resulting expressions.
``method="ansatz"``
    no integration by parts, no ``ell``: for a generic polynomial ``chi`` of degree ``N + 2``
    with symbolic coefficients, ``int chi_t L_k`` is a linear functional of the coefficients,
    and so are the data ``chi(0), chi(1), X_0..X_N`` (an invertible square system); solving
    expresses ``dX/dt`` in the data.  :func:`lemma_identity_residual` then checks the result
    on polynomials of higher degree.
"""

from __future__ import annotations

import math
import numbers
from functools import cache
from typing import Literal

import sympy

from ..errors import ParameterError, ParameterTypeError
from .numeric import check_order

__all__ = [
    "x",
    "c_sym",
    "gamma_sym",
    "symbolic_legendre",
    "symbolic_legendre_poly",
    "symbolic_gram",
    "symbolic_norms",
    "symbolic_boundary_values",
    "symbolic_ell",
    "symbolic_lambda",
    "symbolic_lemma_rhs",
    "symbolic_lemma_matrices",
    "printed_ell",
    "printed_lemma_matrices",
    "lemma_identity_residual",
    "legendre_coefficients",
    "bessel_gap",
    "bessel_tail",
    "lambdify_lemma_matrices",
]

#: The space variable of every polynomial in this module.
x = sympy.Symbol("x")
#: Default symbols for the wave speed ``c`` and the damping ``gamma_t``.
c_sym = sympy.Symbol("c")
gamma_sym = sympy.Symbol("gamma_t")

Method = Literal["ibp", "ansatz"]
Reading = Literal["defTheo", "appendix"]


# --------------------------------------------------------------------------- validation
def _check_param(name: str, value, *, nonneg: bool = False) -> sympy.Expr:
    """Accept a finite real number or a sympy expression; return a sympy object."""
    if isinstance(value, bool):
        raise ParameterTypeError(
            f"{name} must be a real number or a sympy expression, got {value!r}")
    if isinstance(value, sympy.Basic):
        if value.has(sympy.nan, sympy.zoo, sympy.oo, -sympy.oo):
            raise ParameterError(f"{name} must be finite, got {value}")
        if value.is_number:
            if value.is_real is False:
                raise ParameterError(f"{name} must be real, got {value}")
            if nonneg and bool(value < 0):
                raise ParameterError(f"{name} must be >= 0, got {value}")
        return value
    if isinstance(value, numbers.Real):
        v = float(value)
        if not math.isfinite(v):
            raise ParameterError(f"{name} must be finite, got {value}")
        if nonneg and v < 0:
            raise ParameterError(f"{name} must be >= 0, got {value}")
        return sympy.Integer(int(value)) if isinstance(value, numbers.Integral) else sympy.Float(v)
    raise ParameterTypeError(f"{name} must be a real number or a sympy expression, got {value!r}")


# --------------------------------------------------------------------------- polynomials
def _int01(p: sympy.Poly) -> sympy.Expr:
    """``int_0^1 p(x) dx`` from the coefficients (exact, no sympy.integrate)."""
    return sum(
        (coef / (m[0] + 1) for m, coef in zip(p.monoms(), p.coeffs(), strict=True)),
        sympy.Integer(0),
    )


@cache
def _legendre_poly(k: int) -> sympy.Poly:
    terms = [
        (-1) ** l * sympy.binomial(k, l) * sympy.binomial(k + l, l) * x**l for l in range(k + 1)
    ]
    return sympy.Poly((-1) ** k * sympy.Add(*terms), x, domain="QQ")


def symbolic_legendre_poly(k: int) -> sympy.Poly:
    """``L_k`` as a :class:`sympy.Poly` in :data:`x` over QQ (Appendix definition).

    Parameters
    ----------
    k : int
        Degree ``>= 0`` of the polynomial.

    Returns
    -------
    sympy.Poly
        ``L_k(x) = P_k(2 x - 1)`` with rational coefficients.
    """
    return _legendre_poly(check_order(k, "k"))


def symbolic_legendre(k: int) -> sympy.Expr:
    """``L_k(x)`` as a sympy expression in :data:`x` (the paper's Appendix A).

    Parameters
    ----------
    k : int
        Degree ``>= 0`` of the expression in ``x``.

    Returns
    -------
    sympy.Expr
        ``L_k(x)``.
    """
    return symbolic_legendre_poly(k).as_expr()


@cache
def _gram(N: int) -> sympy.ImmutableMatrix:
    P = [_legendre_poly(k) for k in range(N + 1)]
    return sympy.ImmutableMatrix(N + 1, N + 1, lambda i, j: _int01(P[i] * P[j]))


def symbolic_gram(N: int) -> sympy.ImmutableMatrix:
    """Gram matrix ``[int_0^1 L_i L_j dx]_{i,j<=N}`` (exact): diagonal, not the identity.

    Parameters
    ----------
    N : int
        Highest degree ``>= 0`` of the Gram matrix.

    Returns
    -------
    sympy.ImmutableMatrix
        The ``(N + 1) x (N + 1)`` Gram matrix, ``diag(1 / (2 k + 1))``.
    """
    return _gram(check_order(N))


def symbolic_norms(N: int) -> tuple[sympy.Rational, ...]:
    """``(||L_0||^2, ..., ||L_N||^2)`` read off the Gram matrix (equals ``1 / (2 k + 1)``).

    Parameters
    ----------
    N : int
        Highest degree ``>= 0`` whose squared norm is listed last.

    Returns
    -------
    tuple of sympy.Rational
        The ``N + 1`` squared norms.
    """
    G = symbolic_gram(N)
    return tuple(G[k, k] for k in range(N + 1))


@cache
def _boundary(N: int) -> tuple[sympy.ImmutableMatrix, sympy.ImmutableMatrix]:
    P = [_legendre_poly(k) for k in range(N + 1)]
    at0 = sympy.ImmutableMatrix([p.eval(0) for p in P])
    at1 = sympy.ImmutableMatrix([p.eval(1) for p in P])
    return at0, at1


def symbolic_boundary_values(N: int) -> tuple[sympy.ImmutableMatrix, sympy.ImmutableMatrix]:
    """Column vectors ``(L_k(0))_k`` and ``(L_k(1))_k``, ``k = 0..N``.

    Parameters
    ----------
    N : int
        Highest degree ``>= 0`` evaluated at both ends.

    Returns
    -------
    at0, at1 : sympy.ImmutableMatrix
        ``(L_k(0))_k = ((-1)^k)_k`` and ``(L_k(1))_k = (1)_k``, each ``(N + 1) x 1``.
    """
    return _boundary(check_order(N))


@cache
def _ell(N: int) -> sympy.ImmutableMatrix:
    P = [_legendre_poly(k) for k in range(N + 1)]
    G = _gram(N)
    ell = sympy.zeros(N + 1, N + 1)
    for k in range(N + 1):
        dk = P[k].diff(x)
        for j in range(N + 1):
            ell[k, j] = _int01(dk * P[j]) / G[j, j]
        # the projection must reproduce L_k' exactly (deg L_k' < k, so it lies in the span)
        rebuilt = sum((ell[k, j] * P[j] for j in range(N + 1)), sympy.Poly(0, x, domain="QQ"))
        if (rebuilt - dk).is_zero is not True:
            raise ArithmeticError(f"projection of L_{k}' on L_0..L_{N} is not exact")
    return sympy.ImmutableMatrix(ell)


def symbolic_ell(N: int) -> sympy.ImmutableMatrix:
    """Derivative coefficients ``ell[k, j] = <L_k', L_j> / ||L_j||^2`` (so that
    ``d/dx L_k = sum_j ell[k, j] L_j``; row ``k`` is the differentiated polynomial).

    Strictly lower triangular; equals ``(2 j + 1)(1 - (-1)^(j + k))`` for ``j < k``.

    Parameters
    ----------
    N : int
        Highest degree ``>= 0`` whose derivative is expanded.

    Returns
    -------
    sympy.ImmutableMatrix
        ``ell``, shape ``(N + 1, N + 1)``, checked to reproduce each ``L_k'`` exactly.
    """
    return _ell(check_order(N))


def printed_ell(N: int) -> sympy.ImmutableMatrix:
    """The printed definition of Eq. (13): ``ell_{k,j} = (2j+1)(1-(-1)^{j+k})`` if ``j <= k``.

    Row index ``k``, column index ``j``, exactly as typeset (this formula is *correct*;
    the Appendix's derivation rule ``d/dx L_k = sum_j ell_{j,k} L_j`` uses its transpose).

    Parameters
    ----------
    N : int
        Highest degree ``>= 0`` of the printed table.

    Returns
    -------
    sympy.ImmutableMatrix
        The printed ``ell_{k,j}``, shape ``(N + 1, N + 1)`` (its diagonal is zero).
    """
    N = check_order(N)
    return sympy.ImmutableMatrix(
        N + 1,
        N + 1,
        lambda k, j: (2 * j + 1) * (1 - (-1) ** (j + k)) if j <= k else 0,
    )


def symbolic_lambda(c=c_sym) -> sympy.ImmutableMatrix:
    """``Lambda = diag(c, -c)`` of Eq. (13).

    Parameters
    ----------
    c : sympy expression or float
        Wave speed (default the symbol ``c``).

    Returns
    -------
    sympy.ImmutableMatrix
        The ``2 x 2`` matrix ``diag(c, -c)``.
    """
    c = _check_param("c", c)
    return sympy.ImmutableMatrix([[c, 0], [0, -c]])


# --------------------------------------------------------------------------- Lemma 5
def _data_symbols(N: int):
    chi0 = sympy.Matrix(sympy.symbols("chi0_1 chi0_2"))
    chi1 = sympy.Matrix(sympy.symbols("chi1_1 chi1_2"))
    Xs = [sympy.Matrix(sympy.symbols(f"X{k}_1 X{k}_2")) for k in range(N + 1)]
    return chi0, chi1, Xs


@cache
def _lemma_rhs_ibp(N: int, c, gamma_t) -> sympy.ImmutableMatrix:
    Lam = sympy.Matrix([[c, 0], [0, -c]])
    O = sympy.ones(2, 2)
    chi0, chi1, Xs = _data_symbols(N)
    at0, at1 = _boundary(N)
    ell = _ell(N)
    blocks = []
    for k in range(N + 1):
        # int_0^1 chi_x L_k = [chi L_k]_0^1 - int_0^1 chi L_k'   (integration by parts)
        # int_0^1 chi L_k' = sum_j ell[k, j] X_j                 (derivative rule)
        int_chi_x_Lk = at1[k] * chi1 - at0[k] * chi0
        for j in range(N + 1):
            if ell[k, j] != 0:
                int_chi_x_Lk -= ell[k, j] * Xs[j]
        # Eq. (18): chi_t = Lambda chi_x - (gamma_t / 2) [[1, 1], [1, 1]] chi
        blocks.append(Lam * int_chi_x_Lk - gamma_t / 2 * O * Xs[k])
    return sympy.ImmutableMatrix(sympy.Matrix.vstack(*blocks).expand())


def _generic_chi(M: int):
    a = sympy.symbols(f"a0:{M + 1}")
    b = sympy.symbols(f"b0:{M + 1}")
    p1 = sympy.Poly(sum(a[i] * x**i for i in range(M + 1)), x)
    p2 = sympy.Poly(sum(b[i] * x**i for i in range(M + 1)), x)
    return (p1, p2), list(a) + list(b)


def _chi_t_projections(chi, N: int, c, gamma_t) -> sympy.Matrix:
    """``[int_0^1 chi_t L_k dx]_k`` with ``chi_t`` from Eq. (18), exact for polynomial chi."""
    p1, p2 = chi
    s = p1 + p2
    t1 = p1.diff(x) * c - s * (gamma_t / 2)
    t2 = -p2.diff(x) * c - s * (gamma_t / 2)
    rows = []
    for k in range(N + 1):
        Lk = _legendre_poly(k)
        rows += [_int01(t1 * Lk), _int01(t2 * Lk)]
    return sympy.Matrix(rows)


def _data_of(chi, N: int) -> sympy.Matrix:
    """``[chi(0); chi(1); X_0; ...; X_N]`` for a polynomial ``chi``."""
    p1, p2 = chi
    rows = [p1.eval(0), p2.eval(0), p1.eval(1), p2.eval(1)]
    for k in range(N + 1):
        Lk = _legendre_poly(k)
        rows += [_int01(p1 * Lk), _int01(p2 * Lk)]
    return sympy.Matrix(rows)


@cache
def _lemma_rhs_ansatz(N: int, c, gamma_t) -> sympy.ImmutableMatrix:
    M = N + 2  # square system: 2 (N + 3) data for 2 (N + 3) coefficients
    chi, coeffs = _generic_chi(M)
    data = _data_of(chi, N)
    target = _chi_t_projections(chi, N, c, gamma_t)
    Phi = data.jacobian(coeffs)  # rational, invertible (see module docstring)
    T = target.jacobian(coeffs)  # linear in c and gamma_t
    W = (T * Phi.inv()).expand()  # dX/dt = W [chi(0); chi(1); X]
    chi0, chi1, Xs = _data_symbols(N)
    d = sympy.Matrix.vstack(chi0, chi1, *Xs)
    return sympy.ImmutableMatrix((W * d).expand())


def _check_method(method: str) -> str:
    if method not in ("ibp", "ansatz"):
        raise ParameterError(f"method must be 'ibp' or 'ansatz', got {method!r}")
    return method


def symbolic_lemma_rhs(
    N: int, c=c_sym, gamma_t=gamma_sym, method: Method = "ibp"
) -> sympy.ImmutableMatrix:
    """``[dX_0/dt; ...; dX_N/dt]`` of Lemma 5 in the symbols ``chi0_i, chi1_i, Xk_i``.

    Derived from Eq. (18) (see the module docstring for the two methods).

    Parameters
    ----------
    N : int
        Projection order ``>= 0``.
    c, gamma_t : sympy expression or float
        Wave speed and damping (``gamma_t >= 0`` when numeric); default symbols.
    method : {"ibp", "ansatz"}
        Integration by parts (the paper's proof) or the independent linear-algebra ansatz.

    Returns
    -------
    sympy.ImmutableMatrix
        The ``2 (N + 1)`` right-hand sides, linear in ``chi(0)``, ``chi(1)`` and ``X``.
    """
    N = check_order(N)
    c = _check_param("c", c)
    gamma_t = _check_param("gamma_t", gamma_t, nonneg=True)
    if _check_method(method) == "ibp":
        return _lemma_rhs_ibp(N, c, gamma_t)
    return _lemma_rhs_ansatz(N, c, gamma_t)


@cache
def _lemma_matrices(N: int, c, gamma_t, method: str):
    rhs = _lemma_rhs_ibp(N, c, gamma_t) if method == "ibp" else _lemma_rhs_ansatz(N, c, gamma_t)
    chi0, chi1, Xs = _data_symbols(N)
    X = sympy.Matrix.vstack(*Xs)
    one = rhs.jacobian(chi1)
    onebar = -rhs.jacobian(chi0)
    L = -rhs.jacobian(X)
    # the right-hand side is exactly linear in the data: nothing is left over
    rest = (rhs - one * chi1 + onebar * chi0 + L * X).expand()
    if any(e != 0 for e in rest):
        raise ArithmeticError("Lemma 5 right-hand side is not linear in chi(0), chi(1), X")
    return (
        sympy.ImmutableMatrix(one),
        sympy.ImmutableMatrix(onebar),
        sympy.ImmutableMatrix(L.expand()),
    )


def symbolic_lemma_matrices(
    N: int, c=c_sym, gamma_t=gamma_sym, method: Method = "ibp"
) -> tuple[sympy.ImmutableMatrix, sympy.ImmutableMatrix, sympy.ImmutableMatrix]:
    """``(1_N, 1bar_N, L_N)`` derived so that (Lemma 5, Eq. (32))

    .. math:: \\dot X = \\mathbb 1_N \\chi(1) - \\bar{\\mathbb 1}_N \\chi(0) - L_N X,
              \\qquad X = [X_0; \\dots; X_N].

    Parameters
    ----------
    N
        Projection order, integer ``>= 0``.
    c, gamma_t
        Wave speed and damping: sympy symbols/expressions or finite reals
        (``gamma_t >= 0`` when numeric).
    method
        ``"ibp"`` (the paper's proof) or ``"ansatz"`` (independent linear-algebra derivation).

    Returns
    -------
    Immutable sympy matrices of shapes ``(2(N+1), 2)``, ``(2(N+1), 2)``, ``(2(N+1), 2(N+1))``.
    The derivation gives ``L_N = [ell[k, j] Lambda] + (gamma_t / 2) diag([[1, 1], [1, 1]])``
    -- a *plus* sign, where Eq. (13) prints a minus.
    """
    N = check_order(N)
    c = _check_param("c", c)
    gamma_t = _check_param("gamma_t", gamma_t, nonneg=True)
    return _lemma_matrices(N, c, gamma_t, _check_method(method))


def printed_lemma_matrices(
    N: int, c=c_sym, gamma_t=gamma_sym, reading: Reading = "defTheo"
) -> tuple[sympy.ImmutableMatrix, sympy.ImmutableMatrix, sympy.ImmutableMatrix]:
    """``(1_N, 1bar_N, L_N)`` exactly as printed in Eq. (13) (typos included).

    ``reading="defTheo"``
        ``L_N = [ell_{j,k} Lambda]_{j,k} - (gamma_t/2) diag([[1,1],[1,1]])`` with block
        row ``j``, block column ``k`` and the printed ``ell_{k,j}`` definition.  Its index
        order happens to be right; the sign of ``gamma_t / 2`` is wrong.
    ``reading="appendix"``
        What the Appendix's proof produces with its derivation rule
        ``d/dx L_k = sum_j ell_{j,k} L_j``: block ``(k, j) = ell_{j,k} Lambda`` (the transpose),
        with the printed ``- gamma_t / 2``.

    Parameters
    ----------
    N, c, gamma_t
        As in :func:`symbolic_lemma_rhs`.
    reading : {"defTheo", "appendix"}
        Which reading of the print (above).

    Returns
    -------
    one_N, onebar_N, L_N : sympy.ImmutableMatrix
        Shapes ``(2(N+1), 2)``, ``(2(N+1), 2)`` and ``(2(N+1), 2(N+1))``.
    """
    N = check_order(N)
    c = _check_param("c", c)
    gamma_t = _check_param("gamma_t", gamma_t, nonneg=True)
    if reading not in ("defTheo", "appendix"):
        raise ParameterError(f"reading must be 'defTheo' or 'appendix', got {reading!r}")
    ell = printed_ell(N)
    Lam = sympy.Matrix([[c, 0], [0, -c]])
    blocks = ell if reading == "defTheo" else ell.T
    L = sympy.kronecker_product(sympy.Matrix(blocks), Lam) - gamma_t / 2 * sympy.kronecker_product(
        sympy.eye(N + 1), sympy.ones(2, 2)
    )
    one = sympy.Matrix.vstack(*[Lam] * (N + 1))
    onebar = sympy.Matrix.vstack(*[(-1) ** k * Lam for k in range(N + 1)])
    return sympy.ImmutableMatrix(one), sympy.ImmutableMatrix(onebar), sympy.ImmutableMatrix(L)


@cache
def _lambdified(N: int, which: str):
    if which == "derived":
        mats = _lemma_matrices(N, c_sym, gamma_sym, "ibp")
    else:
        mats = printed_lemma_matrices(N, c_sym, gamma_sym, reading=which)
    return sympy.lambdify((c_sym, gamma_sym), list(mats), modules="numpy")


def lambdify_lemma_matrices(N: int, which: str = "derived"):
    """A numpy function ``f(c, gamma_t) -> [one_N, onebar_N, L_N]`` (cached per ``N``).

    ``which`` is ``"derived"`` (:func:`symbolic_lemma_matrices`), ``"defTheo"`` or
    ``"appendix"`` (the two readings of :func:`printed_lemma_matrices`).

    Parameters
    ----------
    N : int
        Projection order ``>= 0``.
    which : {"derived", "defTheo", "appendix"}
        The matrix set.

    Returns
    -------
    callable
        ``f(c, gamma_t)`` returning the three matrices as numpy arrays.
    """
    N = check_order(N)
    if which not in ("derived", "defTheo", "appendix"):
        raise ParameterError(f"which must be 'derived', 'defTheo' or 'appendix', got {which!r}")
    return _lambdified(N, which)


def lemma_identity_residual(
    N: int, degree: int, matrices=None, c=c_sym, gamma_t=gamma_sym
) -> sympy.ImmutableMatrix:
    """Exact residual of Eq. (32) for a generic polynomial ``chi`` of the given degree.

    ``int_0^1 chi_t L_k`` (``chi_t`` from Eq. (18)) minus
    ``one chi(1) - onebar chi(0) - L X``, as a vector of polynomials in the symbolic
    coefficients of ``chi``.  All zero iff the matrices satisfy Lemma 5 on that space.
    ``matrices`` defaults to :func:`symbolic_lemma_matrices` ``(N, c, gamma_t)``.

    Parameters
    ----------
    N : int
        Projection order ``>= 0``.
    degree : int
        Degree ``>= 0`` of the generic polynomial ``chi``.
    matrices : tuple of three matrices or None
        ``(one_N, onebar_N, L_N)`` to test (default: the derived ones).
    c, gamma_t : sympy expression or float
        Wave speed and damping; default symbols.

    Returns
    -------
    sympy.ImmutableMatrix
        The ``2 (N + 1)`` residuals (all zero for correct matrices).
    """
    N = check_order(N)
    degree = check_order(degree, "degree")
    c = _check_param("c", c)
    gamma_t = _check_param("gamma_t", gamma_t, nonneg=True)
    if matrices is None:
        matrices = symbolic_lemma_matrices(N, c, gamma_t)
    one, onebar, L = (sympy.Matrix(m) for m in matrices)
    chi, _ = _generic_chi(degree)
    data = _data_of(chi, N)
    lhs = _chi_t_projections(chi, N, c, gamma_t)
    rhs = one * data[2:4, :] - onebar * data[0:2, :] - L * data[4:, :]
    return sympy.ImmutableMatrix((lhs - rhs).expand())


# --------------------------------------------------------------------------- Lemma 4
def _as_poly(f) -> sympy.Poly | None:
    expr = sympy.sympify(f)
    if expr.free_symbols - {x}:
        raise ParameterError(f"f must depend on x only, got free symbols {expr.free_symbols}")
    if expr.is_polynomial(x):
        return sympy.Poly(expr, x)
    return None


def _inner(f, g) -> sympy.Expr:
    pf, pg = _as_poly(f), _as_poly(g)
    if pf is not None and pg is not None:
        return _int01(pf * pg)
    return sympy.integrate(sympy.expand(sympy.sympify(f) * sympy.sympify(g)), (x, 0, 1))


def legendre_coefficients(N: int, f) -> tuple[sympy.Expr, ...]:
    """``(X_0, ..., X_N)`` with ``X_k = int_0^1 f L_k dx`` (Eq. (15)), exact.

    Polynomials use :class:`sympy.Poly`; other expressions fall back to
    :func:`sympy.integrate` (slower).

    Parameters
    ----------
    N : int
        Highest order ``>= 0``.
    f : sympy expression
        A function of :data:`x` only.

    Returns
    -------
    tuple of sympy.Expr
        ``X_0..X_N`` (``nsimplify``-ed).
    """
    N = check_order(N)
    return tuple(sympy.nsimplify(_inner(f, symbolic_legendre(k))) for k in range(N + 1))


def bessel_gap(N: int, f, R=None) -> sympy.Expr:
    """Exact gap of Lemma 4: ``int f^T R f - sum_k (2k+1) X_k^T R X_k >= 0``.

    ``f`` is a sympy expression in :data:`x` (scalar; then ``R`` must be ``None``) or a
    column of such expressions with a symmetric ``R`` (default identity).

    Parameters
    ----------
    N : int
        Order ``>= 0``.
    f : sympy expression or column sympy.Matrix
        A function of :data:`x` (scalar or vector).
    R : matrix or None
        Symmetric weight for a vector ``f`` (default identity); must be ``None`` for scalar ``f``.

    Returns
    -------
    sympy.Expr
        The simplified gap (``>= 0`` by Lemma 4).
    """
    N = check_order(N)
    if isinstance(f, sympy.MatrixBase):
        m = f.shape[0]
        if f.shape[1] != 1:
            raise ParameterError(f"f must be a column vector, got shape {f.shape}")
        R = sympy.eye(m) if R is None else sympy.Matrix(R)
        if R.shape != (m, m) or R != R.T:
            raise ParameterError(f"R must be a symmetric {m}x{m} matrix")
        coef = [legendre_coefficients(N, f[i]) for i in range(m)]
        total = sympy.Integer(0)
        for i in range(m):
            for j in range(m):
                if R[i, j] == 0:
                    continue
                proj = sum((2 * k + 1) * coef[i][k] * coef[j][k] for k in range(N + 1))
                total += R[i, j] * (_inner(f[i], f[j]) - proj)
        return sympy.simplify(total)
    if R is not None:
        raise ParameterError("R is only used with a vector-valued f (a sympy column Matrix)")
    X = legendre_coefficients(N, f)
    return sympy.simplify(_inner(f, f) - sum((2 * k + 1) * X[k] ** 2 for k in range(N + 1)))


def bessel_tail(N: int, f) -> sympy.Expr:
    """``sum_{k > N} (2k+1) X_k^2`` for a polynomial ``f`` (a finite sum up to ``deg f``).

    For polynomials the Legendre series terminates, so the Bessel gap equals this tail
    exactly (Parseval on a finite-dimensional space).

    Parameters
    ----------
    N : int
        Order ``>= 0``.
    f : sympy expression
        A polynomial in :data:`x`.

    Returns
    -------
    sympy.Expr
        The finite tail (0 when ``deg f <= N``).
    """
    N = check_order(N)
    p = _as_poly(f)
    if p is None:
        raise ParameterTypeError(
            "bessel_tail needs a polynomial f (the tail of a general f is infinite)")
    d = p.degree() if not p.is_zero else 0
    if d <= N:
        return sympy.Integer(0)
    X = legendre_coefficients(d, f)
    return sum(((2 * k + 1) * X[k] ** 2 for k in range(N + 1, d + 1)), sympy.Integer(0))
