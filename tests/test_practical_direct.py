"""Theorem 2 solved by Clarabel directly (conic data built once) against the cvxpy path."""

from __future__ import annotations

import math

import numpy as np
import pytest

from drilltutor.errors import DrilltutorError, ParameterError
from drilltutor.operating import OperatingPoint
from drilltutor.practical import PAPER, STICK_VALID, build_practical, practical_bound

POINT = OperatingPoint(omega0=5.0, kp=1e-3, ki=10.0)
OTHER = OperatingPoint(omega0=8.0, kp=0.02, ki=30.0)
PAPER_OPTIMAL = PAPER.replace(tau0_search="optimal")


@pytest.mark.parametrize("opts", [STICK_VALID, PAPER, STICK_VALID.replace(sectors="split"),
                                  PAPER.replace(which_eps="eps1", sectors="all")],
                         ids=["stick_valid", "paper", "split", "printed_eps1_all"])
@pytest.mark.parametrize("N", [0, 2])
def test_conic_data_equal_a_direct_evaluation(opts, N):
    """``b(p) - A(p) x`` equals every block rebuilt by base_matrix / region_matrix from the
    unpacked variables, at random points and parameters, in both phases."""
    from drilltutor.practical._direct import PracticalFamily

    fam = PracticalFamily(build_practical(N, POINT), opts)
    rng = np.random.default_rng(N)
    for phase2 in (False, True):
        data = fam.family(phase2)
        for _ in range(3):
            tau0, x_unit, eps_lo = rng.uniform(1e-3, 0.5), 10 ** rng.uniform(0, 4), rng.normal()
            x = rng.normal(size=data.shape[1])
            p = (tau0, 1 / x_unit, 1 / x_unit**2, eps_lo)
            got = data.rhs(p) - data.A(p) @ x
            want = fam.direct_slacks(x, tau0, x_unit, eps_lo, phase2)
            np.testing.assert_allclose(got, want, rtol=1e-9, atol=1e-9 * np.abs(want).max())


def test_wrong_conic_data_are_refused_before_use(monkeypatch):
    """The build-time check fails on data that do not match the matrices."""
    from drilltutor.practical import _direct

    real = _direct.PracticalFamily._constants

    def shifted(self, phase2):
        out = real(self, phase2)
        out[1, 5] += 1e-3  # one entry of the tau0 part of b
        return out

    monkeypatch.setattr(_direct.PracticalFamily, "_constants", shifted)
    with pytest.raises(DrilltutorError, match="conic data of Theorem 2"):
        _direct.PracticalFamily(build_practical(1, POINT), STICK_VALID)


def test_backend_validated():
    with pytest.raises(ParameterError, match="backend"):
        practical_bound(1, POINT, options=STICK_VALID.replace(tau0=0.01), backend="mosek")


_FIXED = [(N, opts, pt, tau0) for N in range(6) for opts in (STICK_VALID, PAPER)
          for pt, tau0 in ((POINT, 2e-3), (POINT, 0.012), (OTHER, 5e-3))]


def _same_verdict(a, b) -> None:
    """Equal verdicts; "infeasible" against "inconclusive" only when the other solver
    failed or was inaccurate (no proof either way), never "feasible" against another."""
    if a.verdict != b.verdict:
        assert "feasible" not in (a.verdict, b.verdict), (a.status, b.status)
        failed = a if a.verdict == "inconclusive" else b
        assert failed.status.startswith("solver_error") or "inaccurate" in failed.status, (
            a.status, b.status)


@pytest.mark.parametrize("N,opts,pt,tau0", _FIXED)
def test_backends_agree_at_a_fixed_tau0(N, opts, pt, tau0):
    a = practical_bound(N, pt, options=opts.replace(tau0=tau0))
    b = practical_bound(N, pt, options=opts.replace(tau0=tau0), backend="cvxpy")
    _same_verdict(a, b)
    if b.verdict == "feasible":
        assert a.X_bound == pytest.approx(b.X_bound, rel=1e-4)
        assert min(a.margins.values()) >= 0.5 * opts.margin


@pytest.mark.parametrize("opts", [STICK_VALID, PAPER], ids=["stick_valid", "paper"])
def test_backends_agree_where_no_bound_exists(opts):
    """Huge ki (linear loop unstable) and tau0 beyond 2 mu_max: never feasible, either way."""
    for pt, tau0 in ((POINT.replace(ki=1e4), 1e-3), (POINT, 0.1)):
        a = practical_bound(2, pt, options=opts.replace(tau0=tau0))
        b = practical_bound(2, pt, options=opts.replace(tau0=tau0), backend="cvxpy")
        assert a.verdict != "feasible" and b.verdict != "feasible"
        assert math.isinf(a.X_bound) and math.isinf(b.X_bound)


@pytest.mark.parametrize("N,opts", [(0, STICK_VALID), (1, STICK_VALID), (3, STICK_VALID),
                                    (1, PAPER_OPTIMAL), (2, PAPER_OPTIMAL), (3, PAPER),
                                    (5, PAPER)])
def test_backends_agree_on_the_searched_bound(N, opts):
    """The tau0 search (phase 1 trials, phase 2 certification) gives the same verdict and
    the bound within the search's tolerance (0.2 % on X plus phase 2's slack)."""
    a = practical_bound(N, options=opts)
    b = practical_bound(N, options=opts, backend="cvxpy")
    assert a.verdict == b.verdict == "feasible"
    assert a.X_bound == pytest.approx(b.X_bound, rel=3e-3)
    assert min(a.margins.values()) >= 0.5 * opts.margin


def _stub_solve(monkeypatch, status, transform):
    from drilltutor.lmi import SolveInfo
    from drilltutor.practical import _direct

    real = _direct.PracticalFamily.solve

    def solve(self, tau0, x_unit, eps_lo=None):
        info, x = real(self, tau0, x_unit, eps_lo)
        assert info.status == "optimal"
        return SolveInfo(status, info.solve_time), transform(self, x)

    monkeypatch.setattr(_direct.PracticalFamily, "solve", solve)


def test_inaccurate_direct_answer_is_inconclusive(monkeypatch):
    _stub_solve(monkeypatch, "optimal_inaccurate", lambda fam, x: x)
    b = practical_bound(2, POINT, options=STICK_VALID.replace(tau0=0.012))
    assert b.verdict == "inconclusive" and math.isinf(b.X_bound)


def test_direct_answer_failing_the_numpy_recheck_is_inconclusive(monkeypatch):
    """The solver says optimal but the returned P violates the main LMI."""
    def negate_p(fam, x):
        y = x.copy()
        y[: fam.nP] *= -1.0
        return y

    _stub_solve(monkeypatch, "optimal", negate_p)
    b = practical_bound(2, POINT, options=STICK_VALID.replace(tau0=0.012))
    assert b.verdict == "inconclusive" and math.isinf(b.X_bound)
    assert min(b.margins.values()) < 0
