"""Tests of drilltutor.theorem1: the Lyapunov identity, the verified LMI and the bisection."""

from __future__ import annotations

import math
from concurrent.futures import ThreadPoolExecutor

import numpy as np
import pytest

from drilltutor import Gains, PhysicalParameters, mu_max, normalize
from drilltutor import theorem1 as t1
from drilltutor.theorem1._identity import _random_admissible_state

P0 = normalize()


@pytest.mark.parametrize("N", [0, 1, 4])
@pytest.mark.parametrize("mu", [0.0, 0.37])
@pytest.mark.parametrize("seed", [0, 1])
def test_identity_derived_matrices(N, mu, seed):
    """dV/dt + 2 mu V from the PDE equals the matrix expression (eq:VNdotLinear, exact)."""
    chk = t1.lyapunov_identity(N, Gains(1e-3, 10.0), params=P0, mu=mu, seed=seed)
    assert chk.rel_error < 1e-12
    assert chk.dZ_error < 1e-12


def test_identity_other_parameters():
    """Identity with strong damping, larger gains and the consistent convention."""
    p = normalize(PhysicalParameters(gamma_t=2.0, g=5e4), convention="consistent")
    chk = t1.lyapunov_identity(3, Gains(0.3, -4.0), params=p, mu=0.1, degree=9, seed=5)
    assert chk.rel_error < 1e-12


@pytest.mark.parametrize("reading", ["defTheo", "appendix"])
def test_identity_printed_D_fails(reading):
    """The printed D_N (c M_N, -gamma_t/2; ell as in eq:defTheo or the Appendix) is wrong."""
    m = t1.build_matrices(3, Gains(1e-3, 10.0), params=P0)
    chk = t1.lyapunov_identity(3, Gains(1e-3, 10.0), params=P0, D=t1.printed_D_N(m, reading))
    assert chk.rel_error > 1e-3
    assert chk.dZ_error > 1e-3
    with pytest.raises(ValueError, match="reading"):
        t1.printed_D_N(m, "other")


def test_defTheo_reading_differs_only_by_factor_c_when_undamped():
    """With gamma_t = 0 the eq:defTheo reading is c times the derived M_N, for every N."""
    p = normalize(PhysicalParameters(gamma_t=0.0))
    for N in (1, 4):
        m = t1.build_matrices(N, Gains(1e-3, 10.0), params=p)
        np.testing.assert_allclose(t1.printed_D_N(m)[2:], m.c * m.D_N[2:], atol=1e-12)
        assert not np.allclose(t1.printed_D_N(m, "appendix")[2:], m.c * m.D_N[2:])


def test_printed_D_equals_derived_after_undoing_typos():
    """The printed D_N differs from ours only by the three stated slips."""
    m = t1.build_matrices(2, Gains(1e-3, 10.0), params=P0)
    Dp = t1.printed_D_N(m)
    assert not np.allclose(Dp, m.D_N)
    # N = 0, gamma_t = 0: ell = 0 and the damping term vanishes; only the factor c remains
    p = normalize(PhysicalParameters(gamma_t=0.0))
    m0 = t1.build_matrices(0, Gains(1e-3, 10.0), params=p)
    Dp0 = t1.printed_D_N(m0)
    np.testing.assert_allclose(Dp0[2:], m0.c * m0.D_N[2:], atol=1e-14)


def test_stability_nominal_feasible_and_verified():
    cert = t1.stability(3, Gains(1e-3, 10.0), params=P0)
    assert cert.verdict == "feasible"
    assert cert.status == "optimal"
    assert cert.margins["theta"] < 0
    assert cert.margins["P_plus_S"] > 0 and cert.margins["Q"] > 0
    assert min(cert.margins["gamma0"], cert.margins["gamma1"]) > 0
    # the margins are recomputed from the returned matrices, not copied from the solver
    again = t1.Theorem1LMI(P0, 1e-3, 10.0, 3).recheck(cert.P, cert.S, cert.R, cert.Q, 0.0)
    assert again == cert.margins
    assert 0 < cert.t <= 1


def test_stability_infeasible_beyond_mu_max():
    """eq:alphamax is necessary for the LMI: 2 mu_max is infeasible (both forms)."""
    for form in t1.FORMS:
        cert = t1.stability(2, Gains(1e-3, 10.0), mu=2 * mu_max(Gains(kp=1e-3), params=P0),
                            form=form, params=P0)
        assert cert.verdict == "infeasible"
        assert cert.t < 0


def test_forms_agree_at_mu_zero():
    a = t1.stability(1, Gains(1e-3, 10.0), form="rigorous", params=P0)
    b = t1.stability(1, Gains(1e-3, 10.0), form="printed", params=P0)
    assert math.isclose(a.t, b.t, rel_tol=1e-5)


def test_certificate_rejects_tampered_matrices():
    """A rescaled P breaks Theta < 0; the numpy recheck sees it."""
    lmi = t1.Theorem1LMI(P0, 1e-3, 10.0, 1)
    cert = lmi.solve(0.0)
    bad = lmi.recheck(-cert.P, cert.S, cert.R, cert.Q, 0.0)
    assert bad["P_plus_S"] < 0 or bad["theta"] > 0


def test_rigorous_certificate_implies_decay_inequality():
    """With a rigorous certificate at mu, dV/dt + 2 mu V < 0 on random admissible states."""
    mu = 0.004
    lmi = t1.Theorem1LMI(P0, 1e-3, 10.0, 2, "rigorous")
    cert = lmi.solve(mu)
    assert cert.feasible
    m = lmi.m
    rng = np.random.default_rng(3)
    for _ in range(5):
        p, q, z1, z2 = _random_admissible_state(P0, m.kp, m.ki, 8, rng)
        val = _vdot_plus(P0, m, cert, mu, p, q, z1, z2)
        assert val < 0


def _vdot_plus(params, m, cert, mu, p, q, z1, z2):
    from drilltutor.legendre import gauss_nodes, shifted_legendre_all

    c, gam = params.c, params.gamma_t
    pt, qt = q.deriv(), c**2 * p.deriv() - gam * q
    x, w = gauss_nodes(20)
    chi = np.vstack([q(x) + c * p(x), q(x) - c * p(x)])
    chit = np.vstack([qt(x) + c * pt(x), qt(x) - c * pt(x)])
    L = shifted_legendre_all(m.N, x)
    Z = np.concatenate([[z1, z2], ((L * w) @ chi.T).ravel()])
    Zt = np.concatenate(
        [[-params.c_b * params.alpha2 * z1 - params.alpha1 * p(1.0), q(0.0)],
         ((L * w) @ chit.T).ravel()]
    )
    S1, S2 = cert.S
    R1, R2 = cert.R
    Wx = np.array([t1.W_matrix(S1, S2, R1, R2, xx) for xx in x])
    V = Z @ cert.P @ Z + np.einsum("in,nij,jn,n->", chi, Wx, chi, w)
    Vd = 2 * Z @ cert.P @ Zt + 2 * np.einsum("in,nij,jn,n->", chi, Wx, chit, w)
    return Vd + 2 * mu * V


def test_decay_rate_hierarchy_and_bounds():
    """mu(N) is nondecreasing in N (rem:hierarchy) and the rigorous mu stays below mu_max."""
    mus = [t1.decay_rate(N, Gains(1e-3, 10.0), params=P0, tol=1e-6).mu for N in (0, 1, 2)]
    assert mus[0] > 0
    assert mus[0] <= mus[1] + 1e-6 <= mus[2] + 2e-6
    assert mus[2] < mu_max(Gains(kp=1e-3), params=P0)


def test_decay_rate_result_certified_and_bracketed():
    r = t1.decay_rate(1, Gains(1e-3, 10.0), params=P0, tol=1e-6)
    assert r.certified and r.certificate.feasible
    assert math.isclose(r.certificate.mu, r.mu)
    lo, hi = r.bracket
    assert lo == r.mu and 0 < hi - lo <= 1e-6
    assert not t1.stability(1, Gains(1e-3, 10.0), mu=hi, params=P0).feasible


def test_decay_rate_cap_mu_max():
    r = t1.decay_rate(0, Gains(1e-3, 10.0), params=P0, tol=1e-6, cap="mu_max")
    r2 = t1.decay_rate(0, Gains(1e-3, 10.0), params=P0, tol=1e-6)
    assert abs(r.mu - r2.mu) < 2e-6
    assert r.bracket[1] <= mu_max(Gains(kp=1e-3), params=P0)


def test_printed_form_at_least_rigorous():
    """eq:thetaMu is weaker than the rigorous form (it drops 2 mu int chi^T W chi - Bessel)."""
    a = t1.decay_rate(1, Gains(1e-3, 10.0), params=P0, tol=1e-6, form="printed").mu
    b = t1.decay_rate(1, Gains(1e-3, 10.0), params=P0, tol=1e-6, form="rigorous").mu
    assert a >= b - 1e-6


def test_stability_map_serial_and_executor():
    kps, kis = [1e-3, 5e-3], [1.0, 10.0]
    m1 = t1.stability_map(1, kps, kis, params=P0, progress=False)
    with ThreadPoolExecutor(max_workers=1) as ex:
        m2 = t1.stability_map(1, kps, kis, params=P0, executor=ex, progress=False)
    assert m1.verdicts.shape == (2, 2)
    assert (m1.verdicts == m2.verdicts).all()
    assert m1.feasible.all()
    m3 = t1.stability_map(1, [1e-3], [10.0], params=P0, mu="mu_max", mu_fraction=2.0,
                          progress=False)
    assert m3.verdicts[0, 0] == "infeasible"


def test_map_worker_picklable():
    import pickle

    assert pickle.loads(pickle.dumps(t1._map_row)) is t1._map_row


@pytest.mark.parametrize(
    "kwargs, exc",
    [
        ({"N": -1}, ValueError),
        ({"N": 1.5}, TypeError),
        ({"ki": 0.0}, ValueError),
        ({"kp": float("nan")}, ValueError),
        ({"kp": -1.0}, ValueError),
        ({"mu": -0.1}, ValueError),
        ({"mu": float("inf")}, ValueError),
        ({"form": "paper"}, ValueError),
    ],
)
def test_bad_input(kwargs, exc):
    args = {"kp": 1e-3, "ki": 10.0, "N": 1, "mu": 0.0, "form": "rigorous"} | kwargs
    with pytest.raises(exc):
        gains = Gains(args.pop("kp"), args.pop("ki"))
        t1.stability(args.pop("N"), gains, **args, params=P0)


def test_bad_input_sweeps():
    with pytest.raises(ValueError, match="tol"):
        t1.decay_rate(1, Gains(1e-3, 10.0), params=P0, tol=0.0)
    with pytest.raises(ValueError, match="mu"):
        t1.stability_map(1, [1e-3], [1.0], params=P0, mu="fast", progress=False)
    with pytest.raises(ValueError, match="ki"):
        t1.stability_map(1, [1e-3], [0.0], params=P0, progress=False)


def test_printed_corollary_unsound_rigorous_sound():
    """Counterexample (gamma_t = 0, kp = 1e-3, ki = 0.1): the true decay rate from the
    spectrum is ~2.45e-3; eq:thetaMu as printed certifies about twice that, the rigorous
    form stays below it."""
    from drilltutor import spectrum as sp

    und = normalize(PhysicalParameters(gamma_t=0.0))
    true_rate = sp.true_decay_rate(Gains(1e-3, 0.1), params=und, im_max=60.0)
    printed = t1.decay_rate(3, Gains(1e-3, 0.1), params=und, tol=1e-6, form="printed").mu
    rigorous = t1.decay_rate(3, Gains(1e-3, 0.1), params=und, tol=1e-6, form="rigorous").mu
    assert printed > 1.5 * true_rate
    assert rigorous <= true_rate
    assert rigorous > 0.9 * true_rate  # and it is nearly tight here


def test_parametric_gain_basis_reproduces_scaled_matrices():
    """The DPP assembly (affine in the gain monomials) equals T_Z^{-1} D_N T and G_N T."""
    for kp, ki in [(0.02, 100.0), (0.0, 0.3), (1e-3, -7.0)]:
        m = t1.build_matrices(3, Gains(kp, ki), params=P0)
        b = t1._gain_basis(m)
        tau = t1._scale(m.c, ki)
        T = np.diag([1.0, tau] + [1.0] * (m.n_xi - 2))
        Tz = T[: m.n_Z, : m.n_Z]
        a, kap = m.c * (P0.g + kp), m.c * ki * tau
        np.testing.assert_allclose(
            np.linalg.inv(Tz) @ m.D_N @ T, b.D0 + kap * b.Dk + a * b.Da + b.Dr / tau, atol=1e-12
        )
        np.testing.assert_allclose(m.G_N @ T, b.G0 + kap * b.E + a * b.Ga, atol=1e-12)


def test_resolve_with_new_gains_matches_fresh_problem():
    lmi = t1.Theorem1LMI(P0, 1e-3, 10.0, 2)
    for kp, ki in [(0.02, 100.0), (0.0, 0.5)]:
        a = lmi.solve(0.001, kp=kp, ki=ki)
        b = t1.stability(2, Gains(kp, ki), mu=0.001, params=P0)
        assert a.verdict == b.verdict == "feasible"
        assert math.isclose(a.t, b.t, rel_tol=1e-5)
        assert (a.kp, a.ki) == (kp, ki)


class _StubProblem:
    """Stands in for the cvxpy problem: keeps the variables' values, reports ``status``."""

    def __init__(self, status):
        self.status = status
        self.solver_stats = None

    def solve(self, **kwargs):
        return None

    def variables(self):  # the values stay on the LMI's own variables (read by the re-check)
        return []


class _CvxpyLMI(t1.Theorem1LMI):
    """The cvxpy reference path of Theorem 1."""

    backend = "cvxpy"


class _StubFamily:
    """Stands in for the Clarabel-direct data: returns a fixed status and solution."""

    def __init__(self, status, sol):
        self.status, self.sol = status, sol

    def solve(self, mu):
        from drilltutor.lmi import SolveInfo

        return SolveInfo(self.status, math.nan), self.sol


def test_inaccurate_status_is_inconclusive():
    lmi = _CvxpyLMI(P0, 1e-3, 10.0, 1)
    assert lmi.solve(0.0).feasible
    lmi.problem = _StubProblem("optimal_inaccurate")
    cert = lmi.solve(0.0)
    assert cert.verdict == "inconclusive" and cert.status == "optimal_inaccurate"


def test_inaccurate_status_is_inconclusive_clarabel_direct():
    lmi = t1.Theorem1LMI(P0, 1e-3, 10.0, 1)
    assert lmi.solve(0.0).feasible
    _, sol = lmi._family.solve(0.0)
    lmi._family = _StubFamily("optimal_inaccurate", sol)
    cert = lmi.solve(0.0)
    assert cert.verdict == "inconclusive" and cert.status == "optimal_inaccurate"


def test_failed_recheck_is_inconclusive():
    """Solver says optimal with a large margin, but the returned matrices are wrong."""
    lmi = _CvxpyLMI(P0, 1e-3, 10.0, 1)
    assert lmi.solve(0.0).feasible
    lmi.P.value = -lmi.P.value
    lmi.t.value = 0.1
    lmi.problem = _StubProblem("optimal")
    cert = lmi.solve(0.0)
    assert cert.t == 0.1 and cert.verdict == "inconclusive"


def test_failed_recheck_is_inconclusive_clarabel_direct():
    lmi = t1.Theorem1LMI(P0, 1e-3, 10.0, 1)
    assert lmi.solve(0.0).feasible
    _, (P, S, R, Q, _t) = lmi._family.solve(0.0)
    lmi._family = _StubFamily("optimal", (-P, S, R, Q, 0.1))
    cert = lmi.solve(0.0)
    assert cert.t == 0.1 and cert.verdict == "inconclusive"


@pytest.mark.parametrize("N", [0, 1, 3])
@pytest.mark.parametrize("form", ["rigorous", "printed"])
def test_clarabel_direct_agrees_with_cvxpy(N, form):
    """Same verdict and optimal margin on a grid of gains and rates, both forms."""
    for kp, ki in [(1e-3, 10.0), (0.02, 100.0), (0.0, 0.5), (0.05, 500.0), (1e-3, -5.0)]:
        direct = t1.Theorem1LMI(P0, kp, ki, N, form)
        ref = _CvxpyLMI(P0, kp, ki, N, form)
        for mu in (0.0, 0.002, 0.02):
            a, b = direct.solve(mu), ref.solve(mu)
            assert a.verdict == b.verdict, (kp, ki, mu, a.status, b.status)
            if b.verdict == "feasible":
                assert a.t == pytest.approx(b.t, rel=1e-4, abs=1e-9)
                assert a.margins["theta"] < 0 and a.margins["P_plus_S"] > 0


def test_clarabel_direct_data_match_the_matrices():
    """The conic data equal the numpy matrices at random points (both forms, N = 2)."""
    from drilltutor.lmi._conic import svec
    from drilltutor.theorem1._direct import build_family

    rng = np.random.default_rng(3)
    for form in ("rigorous", "printed"):
        lmi = t1.Theorem1LMI(P0, 0.02, 100.0, 2, form)
        fam = build_family(lmi.m, np.diag(lmi._T), form)
        for mu in (0.0, 0.01, 1.3):
            x = rng.normal(size=fam.n)
            s = fam.family.b - (fam.family.A0 + mu * fam.family.A1) @ x
            want = np.concatenate([svec(M) for M in fam.blocks(x, mu)])
            np.testing.assert_allclose(s[5:], want, rtol=1e-10, atol=1e-10)


def test_decay_rate_clarabel_direct_agrees_with_cvxpy(monkeypatch):
    """The certified rate is the same (within tol) on both paths."""
    from drilltutor.theorem1 import _decay

    for N in (0, 2):
        a = t1.decay_rate(N, Gains(1e-3, 10.0), params=P0, tol=1e-5)
        with monkeypatch.context() as mp:
            mp.setattr(_decay, "Theorem1LMI", _CvxpyLMI)
            b = t1.decay_rate(N, Gains(1e-3, 10.0), params=P0, tol=1e-5)
        assert a.certified and b.certified
        assert a.mu == pytest.approx(b.mu, abs=2e-5)


def test_decay_rate_mu_start_zero_refused_not_hung():
    """mu_start = 0 used to double 0 forever; now it is refused and every loop is bounded."""
    from drilltutor.errors import ParameterError

    with pytest.raises(ParameterError, match="mu_start"):
        t1.decay_rate(1, Gains(1e-3, 10.0), params=P0, search=t1.DecaySearch(mu_start=0.0))
    with pytest.raises(ParameterError, match="max_solves"):
        t1.decay_rate(1, Gains(1e-3, 10.0), params=P0, tol=1e-9,
                      search=t1.DecaySearch(max_solves=4))


def test_gains_of_any_real_type():
    a = t1.stability(np.int64(1), Gains(np.float32(1e-3), np.int64(10)), params=P0)
    b = t1.stability(1, Gains(float(np.float32(1e-3)), 10.0), params=P0)
    assert a.verdict == b.verdict == "feasible" and a.t == b.t
    assert type(a.kp) is float and type(a.N) is int
    r = t1.decay_rate(np.int64(0), Gains(np.float64(1e-3), np.float32(10.0)), params=P0, tol=1e-4)
    assert r.certified


def test_huge_order_refused_before_building():
    import time

    from drilltutor.errors import ResourceLimitError
    from drilltutor.limits import Limits

    t = time.perf_counter()
    with pytest.raises(ResourceLimitError, match="memory"):
        t1.stability(1000, Gains(1e-3, 10.0))
    with pytest.raises(ResourceLimitError, match="take about"):
        t1.stability(1000, Gains(1e-3, 10.0), limits=Limits(memory_bytes=2.0**60))
    assert time.perf_counter() - t < 2.0
    with pytest.raises(ResourceLimitError):
        t1.stability_map(1000, [1e-3], [1.0], progress=False)


def test_delay_robust_flag():
    """Above the small-delay bound (kp > g~, the paper's Section IV-C) the verdict holds
    for the delay-free model only: the certificate says so."""
    assert t1.stability(1, Gains(1e-3, 10.0), params=P0).delay_robust is True
    above = t1.stability(1, Gains(0.01, 10.0), params=P0)
    assert above.feasible and above.delay_robust is False
    assert above.as_dict()["delay_robust"] is False
    assert t1.decay_rate(0, Gains(0.01, 10.0), params=P0, tol=1e-4).delay_robust is False


def test_table_iv_numbers():
    """Table IV (mu(N) x 1e3, N = 0, 1, 2, 3, 6) in both forms, to the printed digits."""
    printed = [0.874, 4.239, 7.311, 7.592, 7.730]
    rigorous = [0.874, 4.227, 7.280, 7.557, 7.708]
    for form, ref in (("printed", printed), ("rigorous", rigorous)):
        got = [1e3 * t1.decay_rate(N, Gains(1e-3, 10.0), params=P0, tol=1e-7, cap="mu_max",
                                   form=form).mu for N in (0, 1, 2, 3, 6)]
        np.testing.assert_allclose(got, ref, atol=6e-4)


def test_certificate_is_the_core_type():
    from drilltutor import lmi

    cert = t1.stability(1, Gains(1e-3, 10.0), params=P0)
    assert isinstance(cert, lmi.Certificate)
    assert cert.verdict in lmi.VERDICTS and "Theorem 1" in cert.certifies
    assert isinstance(cert.variables, lmi.LyapunovValues)


@pytest.mark.parametrize("N, kp, ki", [(1, 1e-3, 10.0), (5, 1e-3, 10.0), (2, 5e-3, 1.0)])
def test_decay_rate_secant_half_the_solves_of_bisection(N, kp, ki):
    """The secant search on the margin t*(mu) certifies the bisection's rate (within tol) in
    at most half its solves; both count their solves in the result."""
    a = t1.decay_rate(N, Gains(kp, ki), params=P0, tol=1e-7)
    b = t1.decay_rate(N, Gains(kp, ki), params=P0, tol=1e-7, search=t1.DecaySearch("bisection"))
    assert a.method == "secant" and b.method == "bisection"
    assert a.certified and a.certificate.feasible and math.isclose(a.certificate.mu, a.mu)
    assert abs(a.mu - b.mu) <= 1e-7
    lo, hi = a.bracket
    assert lo == a.mu and 0 < hi - lo <= 1e-7
    assert a.n_solves == a.iterations <= b.iterations / 2


def test_decay_rate_secant_with_cap():
    a = t1.decay_rate(2, Gains(1e-3, 10.0), params=P0, tol=1e-7, cap="mu_max")
    b = t1.decay_rate(2, Gains(1e-3, 10.0), params=P0, tol=1e-7, cap="mu_max",
                      search=t1.DecaySearch("bisection"))
    assert abs(a.mu - b.mu) <= 1e-7 and a.iterations <= b.iterations / 2
    assert a.bracket[1] <= mu_max(Gains(kp=1e-3), params=P0)
