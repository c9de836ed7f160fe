"""Tests for drilltutor.legendre: sympy derivation == numpy builders, lem:Chi_k, lemma:bessel."""

from __future__ import annotations

import math

import numpy as np
import pytest
import sympy

from drilltutor.legendre import numeric, symbolic, verify
from drilltutor.legendre.symbolic import x

N_MAX = 12
RNG = np.random.default_rng(20261213)
C_RANDOM = [float(v) for v in RNG.uniform(0.3, 3.0, size=3)]
G_RANDOM = [float(v) for v in RNG.uniform(0.0, 2.0, size=3)]


# --------------------------------------------------------------------------- polynomials
@pytest.mark.parametrize("k", range(N_MAX + 1))
def test_legendre_matches_sympy_and_numpy(k):
    # independent reference: sympy's own Legendre P_k(2x - 1)
    assert sympy.expand(symbolic.symbolic_legendre(k) - sympy.legendre(k, 2 * x - 1)) == 0
    xs = np.linspace(0.0, 1.0, 7)
    f = sympy.lambdify(x, symbolic.symbolic_legendre(k), "numpy")
    np.testing.assert_allclose(f(xs), numeric.shifted_legendre(k, xs), atol=1e-11)


def test_gram_is_diagonal_with_norms_1_over_2k_plus_1():
    G = symbolic.symbolic_gram(N_MAX)
    expected = sympy.diag(*[sympy.Rational(1, 2 * k + 1) for k in range(N_MAX + 1)])
    assert G == expected
    assert G != sympy.eye(N_MAX + 1)  # "orthonormal" in the Appendix is wrong (errata)
    assert symbolic.symbolic_norms(2) == (1, sympy.Rational(1, 3), sympy.Rational(1, 5))


def test_boundary_values():
    at0, at1 = symbolic.symbolic_boundary_values(N_MAX)
    assert list(at0) == [(-1) ** k for k in range(N_MAX + 1)]
    assert list(at1) == [1] * (N_MAX + 1)


@pytest.mark.parametrize("N", range(N_MAX + 1))
def test_ell_matches_numeric_and_rebuilds_derivative(N):
    ell = symbolic.symbolic_ell(N)
    np.testing.assert_array_equal(np.array(ell, dtype=float), numeric.ell_matrix(N))
    for k in range(N + 1):
        rebuilt = sum(ell[k, j] * symbolic.symbolic_legendre(j) for j in range(N + 1))
        assert sympy.expand(rebuilt - sympy.diff(symbolic.symbolic_legendre(k), x)) == 0


def test_printed_ell_formula_correct_but_appendix_rule_transposed():
    N = 6
    assert symbolic.printed_ell(N) == symbolic.symbolic_ell(N)
    pe = symbolic.printed_ell(N)
    # Appendix: d/dx L_k = sum_{j=0}^k ell_{j,k} L_j -> gives 0 for every k (ell_{j,k} needs
    # k <= j, so only j = k survives, and ell_{k,k} = 0); over all j it gives the transpose
    for k in range(1, N + 1):
        appendix_rule = sum(pe[j, k] * symbolic.symbolic_legendre(j) for j in range(k + 1))
        assert sympy.expand(appendix_rule) == 0
        full = sum(pe[j, k] * symbolic.symbolic_legendre(j) for j in range(N + 1))
        assert sympy.expand(full - sympy.diff(symbolic.symbolic_legendre(k), x)) != 0
    assert sympy.diff(symbolic.symbolic_legendre(1), x) == 2


def test_cached_results_are_immutable():
    ell = symbolic.symbolic_ell(3)
    with pytest.raises(TypeError):
        ell[0, 0] = 5
    assert symbolic.symbolic_ell(3)[0, 0] == 0


# --------------------------------------------------------------------------- lem:Chi_k
@pytest.mark.parametrize("N", range(N_MAX + 1))
def test_symbolic_lemma_matrices_equal_numeric(N):
    f = symbolic.lambdify_lemma_matrices(N)
    for c, g in zip(C_RANDOM, G_RANDOM, strict=True):
        got = [np.asarray(m, dtype=float) for m in f(c, g)]
        ref = numeric.lemma_matrices(N, c, g)
        for a, b in zip(got, ref, strict=True):
            np.testing.assert_allclose(a, b, rtol=1e-14, atol=1e-14)


def test_symbolic_lemma_with_numbers_equals_substituted_symbols():
    one, onebar, L = symbolic.symbolic_lemma_matrices(3, c=2, gamma_t=sympy.Rational(1, 3))
    s1, s2, s3 = symbolic.symbolic_lemma_matrices(3)
    sub = {symbolic.c_sym: 2, symbolic.gamma_sym: sympy.Rational(1, 3)}
    assert L == s3.subs(sub) and one == s1.subs(sub) and onebar == s2.subs(sub)


@pytest.mark.parametrize("N", range(6))
def test_ansatz_derivation_equals_integration_by_parts(N):
    a = symbolic.symbolic_lemma_matrices(N, method="ansatz")
    b = symbolic.symbolic_lemma_matrices(N, method="ibp")
    for m1, m2 in zip(a, b, strict=True):
        assert (m1 - m2).expand() == sympy.zeros(*m1.shape)


@pytest.mark.parametrize(("N", "degree"), [(0, 4), (2, 7), (4, 9)])
def test_lemma_identity_exact_on_generic_polynomials(N, degree):
    r = symbolic.lemma_identity_residual(N, degree)
    assert all(e == 0 for e in r)


@pytest.mark.parametrize("reading", ["defTheo", "appendix"])
def test_printed_matrices_fail_the_exact_identity(reading):
    printed = symbolic.printed_lemma_matrices(2, reading=reading)
    r = symbolic.lemma_identity_residual(2, 5, matrices=printed)
    assert any(e != 0 for e in r)


def test_printed_defTheo_differs_only_by_sign_of_gamma():
    g = symbolic.gamma_sym
    for N in range(5):
        printed = symbolic.printed_lemma_matrices(N)
        derived = symbolic.symbolic_lemma_matrices(N)
        for p, d in zip(printed, derived, strict=True):
            assert (p - d.subs(g, -g)).expand() == sympy.zeros(*p.shape)
        assert printed[2] != derived[2]


def test_lemma_rhs_has_expected_structure():
    rhs = symbolic.symbolic_lemma_rhs(1)
    c, g = symbolic.c_sym, symbolic.gamma_sym
    X0_1, X0_2, X1_1 = sympy.symbols("X0_1 X0_2 X1_1")
    chi0_1, chi1_1 = sympy.symbols("chi0_1 chi1_1")
    # dX_1/dt (first component) = c chi_1(1) + c chi_1(0) - 2 c X0_1 - gamma/2 (X1_1 + X1_2)
    X1_2 = sympy.Symbol("X1_2")
    expected = c * chi1_1 + c * chi0_1 - 2 * c * X0_1 - g / 2 * (X1_1 + X1_2)
    assert sympy.expand(rhs[2] - expected) == 0
    assert X0_2 not in rhs[2].free_symbols


# --------------------------------------------------------------------------- lemma:bessel
def _random_poly(rng, degree):
    coeffs = [sympy.Rational(int(v), 7) for v in rng.integers(-9, 10, size=degree + 1)]
    return sum(a * x**i for i, a in enumerate(coeffs))


@pytest.mark.parametrize("seed", range(4))
def test_bessel_gap_equals_tail_for_polynomials(seed):
    rng = np.random.default_rng(seed)
    f = _random_poly(rng, 6)
    gaps = [symbolic.bessel_gap(N, f) for N in range(8)]
    for N, gap in enumerate(gaps):
        assert gap == symbolic.bessel_tail(N, f)
        assert gap >= 0
    assert all(gaps[i + 1] <= gaps[i] for i in range(7))
    assert gaps[6] == 0 and gaps[7] == 0  # Legendre series of a degree-6 polynomial stops


def test_bessel_gap_known_value_and_vector_form():
    # f = x: int x^2 = 1/3, X_0 = 1/2 -> gap(0) = 1/3 - 1/4 = 1/12
    assert symbolic.bessel_gap(0, x) == sympy.Rational(1, 12)
    f = sympy.Matrix([x, x**2])
    R = sympy.Matrix([[2, 1], [1, 3]])
    gap = symbolic.bessel_gap(1, f, R)
    manual = sum(
        R[i, j]
        * (
            symbolic._inner(f[i], f[j])
            - sum(
                (2 * k + 1)
                * symbolic.legendre_coefficients(1, f[i])[k]
                * symbolic.legendre_coefficients(1, f[j])[k]
                for k in range(2)
            )
        )
        for i in range(2)
        for j in range(2)
    )
    assert sympy.simplify(gap - manual) == 0 and gap > 0


def test_bessel_gap_exp_is_positive_and_matches_numeric():
    gaps = [symbolic.bessel_gap(N, sympy.exp(x)) for N in range(3)]
    vals = [float(g) for g in gaps]
    assert all(v > 0 for v in vals) and vals[0] > vals[1] > vals[2]
    num = verify.bessel_gaps(verify.TEST_FUNCTIONS["exp"], 2)
    np.testing.assert_allclose(num, vals, rtol=1e-9)


def test_bessel_tail_rejects_non_polynomial():
    with pytest.raises(TypeError, match="polynomial"):
        symbolic.bessel_tail(2, sympy.exp(x))


# --------------------------------------------------------------------------- verify (a)
@pytest.mark.parametrize("source", ["numeric", "symbolic"])
@pytest.mark.parametrize("N", [0, 1, 4, 8, 12])
def test_lemma_from_pde_holds_to_1e12(N, source):
    for seed, (c, g) in enumerate(zip(C_RANDOM, G_RANDOM, strict=True)):
        chk = verify.lemma_residual_pde(N, c, g, g_kp=0.7, ki=1.9, rng=seed, source=source)
        assert chk.residual < 1e-12


def test_random_state_meets_boundary_conditions():
    s = verify._random_state(1.5, 0.27, 0.4, 2.0, rng=5)
    r0, r1 = s.boundary_residual()
    assert abs(r0) < 1e-13 and abs(r1) < 1e-13
    # chi(0) agrees with the boundary relation used by G_N of eq:defTheo
    a = s.c * s.g_kp
    pt0 = s.phi_t(0.0)
    expected = [(1 + a) * pt0 + s.c * s.ki * s.z2, (1 - a) * pt0 - s.c * s.ki * s.z2]
    np.testing.assert_allclose(s.chi(0.0), expected, atol=1e-13)


@pytest.mark.parametrize("N", [0, 3, 8])
def test_printed_matrices_fail_pde_check(N):
    c, g = 1.5742, 0.27
    assert verify.lemma_residual_pde(N, c, g, rng=3, source="defTheo").residual > 1e-2
    assert verify.lemma_residual_pde(N, c, g, rng=3, source="appendix").residual > 1e-2
    # with gamma_t = 0 the defTheo reading is right, the Appendix's transposed ell is not
    assert verify.lemma_residual_pde(N, c, 0.0, rng=3, source="defTheo").residual < 1e-12
    if N > 0:
        assert verify.lemma_residual_pde(N, c, 0.0, rng=3, source="appendix").residual > 0.1


# --------------------------------------------------------------------------- verify (b)
@pytest.mark.parametrize("seed", range(3))
def test_bessel_random_steps_and_fourier(seed):
    for f in (verify.random_step_function(seed, 6), verify.random_fourier_series(seed, 8)):
        chk = verify.check_bessel(f, 25)
        assert chk.nonnegative and chk.nonincreasing
        assert chk.tail_check < 1e-12 * max(1.0, chk.norm2)


def test_step_function_exact_coefficients():
    # f = 1 on [1/2, 1), 0 before: X_0 = 1/2, X_1 = int_{1/2}^1 (2x - 1) = 1/4, X_2 = 0
    f = verify.step_function([0.5], [0.0, 1.0])
    X, norm2 = verify.legendre_coefficients_numeric(3, f)
    np.testing.assert_allclose(X[:3], [0.5, 0.25, 0.0], atol=1e-15)
    assert math.isclose(norm2, 0.5)


def test_bessel_step_gap_decays_like_1_over_N():
    # Parseval (completeness) for a jump: gap(N) ~ C / N -> 0, never negative
    gaps = verify.bessel_gaps(verify.TEST_FUNCTIONS["step"], 200)
    assert np.all(gaps > 0)
    ratio = gaps[100] / gaps[200]
    assert 1.7 < ratio < 2.3


def test_numeric_gap_matches_symbolic_for_x_cubed():
    num = verify.bessel_gaps(verify.TEST_FUNCTIONS["x^3"], 4)
    exact = [float(symbolic.bessel_gap(N, x**3)) for N in range(5)]
    np.testing.assert_allclose(num, exact, atol=1e-15)


def test_named_test_function_rejects_unknown():
    with pytest.raises(ValueError, match="name"):
        verify.named_test_function("nope")


# --------------------------------------------------------------------------- verify (c)
def test_modal_solution_transport_when_undamped():
    c = 1.3
    xs = np.linspace(0, 1, 11)
    ts = np.array([0.0, 0.2])
    chi = verify.modal_solution(xs, ts, c, 0.0, wavenumbers=[2.0], amplitudes=[1.0])
    # chi_1(x, t) = f(x + c t), chi_2(x, t) = g(x - c t)
    shifted = verify.modal_solution(xs + c * 0.2, [0.0], c, 0.0, [2.0], [1.0])[0, :, 0]
    np.testing.assert_allclose(chi[1, :, 0], shifted, atol=1e-14)
    back = verify.modal_solution(xs - c * 0.2, [0.0], c, 0.0, [2.0], [1.0])[0, :, 1]
    np.testing.assert_allclose(chi[1, :, 1], back, atol=1e-14)


def test_modal_solution_solves_damped_pde():
    c, g, h = 1.1, 0.8, 1e-4
    xs = np.linspace(0.1, 0.9, 5)
    chi = lambda xx, tt: verify.modal_solution(xx, tt, c, g)  # noqa: E731
    t0 = 0.3
    dt = (chi(xs, [t0 + h]) - chi(xs, [t0 - h]))[0] / (2 * h)
    dx = (chi(xs + h, [t0]) - chi(xs - h, [t0]))[0] / (2 * h)
    u = chi(xs, [t0])[0]
    res = dt - dx * np.array([c, -c]) + 0.5 * g * u.sum(axis=1, keepdims=True)
    assert np.max(np.abs(res)) < 1e-6


@pytest.mark.parametrize("gamma_t", [0.0, 0.6])
def test_lemma_residual_along_converges_on_exact_solution(gamma_t):
    c, N = 1.5742, 5
    rel = []
    for n in (41, 81, 161):
        xs = np.linspace(0.0, 1.0, n)
        ts = np.linspace(0.0, 0.6, n)
        chi = verify.modal_solution(xs, ts, c, gamma_t)
        rel.append(verify.lemma_residual_along(N, xs, ts, chi, c, gamma_t).relative)
    assert rel[-1] < 1e-4
    assert rel[0] / rel[1] > 3.5 and rel[1] / rel[2] > 3.5  # second order in dt


def test_lemma_residual_along_detects_printed_matrices():
    c, g, N = 1.5742, 0.6, 4
    xs = np.linspace(0.0, 1.0, 121)
    ts = np.linspace(0.0, 0.5, 121)
    chi = verify.modal_solution(xs, ts, c, g)
    good = verify.lemma_residual_along(N, xs, ts, chi, c, g).relative
    bad = verify.lemma_residual_along(N, xs, ts, chi, c, g, source="defTheo").relative
    bad_app = verify.lemma_residual_along(N, xs, ts, chi, c, g, source="appendix").relative
    assert good < 1e-4 and bad > 0.1 and bad_app > 0.1


def test_lemma_residual_along_explicit_boundaries_and_interior_grid():
    c, g, N = 1.2, 0.3, 3
    xs = np.linspace(0.0, 1.0, 201)
    ts = np.linspace(0.0, 0.4, 161)
    chi = verify.modal_solution(xs, ts, c, g)
    full = verify.lemma_residual_along(N, xs, ts, chi, c, g, quadrature="trapezoid")
    # same data, boundary values passed explicitly
    expl = verify.lemma_residual_along(N, xs, ts, chi, c, g, chi0=chi[:, 0], chi1=chi[:, -1],
                                       quadrature="trapezoid")
    np.testing.assert_allclose(full.residual, expl.residual)
    assert full.relative < 1e-3


# --------------------------------------------------------------------------- bad input
@pytest.mark.parametrize(
    "fn",
    [
        symbolic.symbolic_legendre,
        symbolic.symbolic_ell,
        symbolic.symbolic_gram,
        symbolic.symbolic_lemma_matrices,
        symbolic.printed_lemma_matrices,
        lambda N: symbolic.bessel_gap(N, x),
        lambda N: verify.lemma_residual_pde(N, 1.0, 0.1),
    ],
)
def test_bad_order(fn):
    with pytest.raises(ValueError, match=">= 0"):
        fn(-1)
    with pytest.raises(TypeError, match="integer"):
        fn(1.5)
    with pytest.raises(TypeError, match="integer"):
        fn(True)


@pytest.mark.parametrize("bad", [math.inf, -math.inf, math.nan, sympy.oo, sympy.nan, sympy.zoo])
def test_bad_c_and_gamma_symbolic(bad):
    with pytest.raises(ValueError, match="c must be finite"):
        symbolic.symbolic_lemma_matrices(2, c=bad)
    with pytest.raises(ValueError, match="gamma_t must be finite"):
        symbolic.symbolic_lemma_matrices(2, gamma_t=bad)
    with pytest.raises(ValueError, match="c must be finite"):
        symbolic.printed_lemma_matrices(2, c=bad)


@pytest.mark.parametrize("bad", [math.inf, math.nan])
def test_bad_c_and_gamma_verify(bad):
    with pytest.raises(ValueError, match="c must be finite"):
        verify.lemma_residual_pde(2, bad, 0.1)
    with pytest.raises(ValueError, match="gamma_t must be finite"):
        verify.lemma_residual_pde(2, 1.0, bad)
    xs = np.linspace(0, 1, 5)
    ts = np.linspace(0, 1, 4)
    chi = np.zeros((4, 5, 2))
    with pytest.raises(ValueError, match="c must be finite"):
        verify.lemma_residual_along(1, xs, ts, chi, bad, 0.1)
    with pytest.raises(ValueError, match="gamma_t must be finite"):
        verify.lemma_residual_along(1, xs, ts, chi, 1.0, bad)
    with pytest.raises(ValueError, match="gamma_t must be finite"):
        verify.modal_solution(xs, ts, 1.0, bad)


def test_bad_types_and_ranges():
    with pytest.raises(TypeError, match="c must be"):
        symbolic.symbolic_lemma_matrices(1, c="fast")
    with pytest.raises(ValueError, match="gamma_t must be >= 0"):
        symbolic.symbolic_lemma_matrices(1, gamma_t=-0.5)
    with pytest.raises(ValueError, match="gamma_t must be >= 0"):
        verify.lemma_matrices_from(1, "numeric", 1.0, -1.0)
    with pytest.raises(ValueError, match="method"):
        symbolic.symbolic_lemma_matrices(1, method="magic")
    with pytest.raises(ValueError, match="reading"):
        symbolic.printed_lemma_matrices(1, reading="other")
    with pytest.raises(ValueError, match="source"):
        verify.lemma_matrices_from(1, "paper", 1.0, 0.1)
    with pytest.raises(ValueError, match="f must depend on x only"):
        symbolic.bessel_gap(1, x * sympy.Symbol("y"))


def test_lemma_residual_along_shape_errors():
    xs = np.linspace(0, 1, 5)
    ts = np.linspace(0, 1, 4)
    with pytest.raises(ValueError, match="chi must have shape"):
        verify.lemma_residual_along(1, xs, ts, np.zeros((4, 5)), 1.0, 0.1)
    with pytest.raises(ValueError, match="times"):
        verify.lemma_residual_along(1, xs, ts[::-1], np.zeros((4, 5, 2)), 1.0, 0.1)
    with pytest.raises(ValueError, match="x must start at 0"):
        verify.lemma_residual_along(1, xs * 0.5 + 0.1, ts, np.zeros((4, 5, 2)), 1.0, 0.1)
    with pytest.raises(ValueError, match="chi0"):
        verify.lemma_residual_along(1, xs, ts, np.zeros((4, 5, 2)), 1.0, 0.1, chi0=np.zeros(4),
                                    chi1=np.zeros((4, 2)))
    bad = np.zeros((4, 5, 2))
    bad[1, 2, 0] = np.nan
    with pytest.raises(ValueError, match="finite"):
        verify.lemma_residual_along(1, xs, ts, bad, 1.0, 0.1)


def test_lemma_residual_along_nonuniform_grid():
    c, g, N = 1.2, 0.3, 3
    xs = 0.5 - 0.5 * np.cos(np.linspace(0.0, np.pi, 201))  # clustered at the ends
    ts = np.linspace(0.0, 0.4, 161)
    chi = verify.modal_solution(xs, ts, c, g)
    assert verify.lemma_residual_along(N, xs, ts, chi, c, g).relative < 1e-4
    assert verify.lemma_residual_along(N, xs, ts, chi, c, g, source="defTheo").relative > 0.05
