"""Soundness of the verdicts that are not certificates: the simulator's divergence test is
relative to the state's scale (issue 20, item 2) and the certificate methods refuse outside
the assumptions of their proofs (item 1)."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from drilltutor import Gains
from drilltutor.models import (
    DIVERGENCE_BOUND,
    Filippov,
    FirstOrder,
    TorsionalModel,
    equilibrium,
    simulate,
)
from drilltutor.operating import OperatingPoint
from drilltutor.parameters import normalize

P = normalize()
SCHEMES = [
    Filippov(cells=20, backend="numpy"),
    Filippov(cells=20, backend="numba"),
    FirstOrder(cells=20),
]


@pytest.mark.parametrize("scheme", SCHEMES, ids=["numpy", "numba", "paper"])
@pytest.mark.parametrize("linear", [True, False])
@pytest.mark.parametrize("ki", [1e-7, 1e-5, 1e4])
def test_stable_loop_at_equilibrium_is_not_diverged(scheme, linear, ki):
    """At ki = 1e-5 the integral state z2_inf is about 1.7e6 (1.7e8 at 1e-7): an absolute
    bound of 1e6 on |z2| called the equilibrium itself diverged at the first step."""
    if ki > 1e3 and isinstance(scheme, FirstOrder):
        pytest.skip("the paper's explicit scheme is itself unstable once ki dt >> 1 (z2 grows "
                    "by a factor of about -27 a step at ki = 1e4): a true divergence")
    pt = OperatingPoint(omega0=5.0, kp=5.0, ki=ki)
    eq = equilibrium(pt, params=P)
    if ki < 1e-3:
        assert abs(eq.z2) > DIVERGENCE_BOUND  # the case the absolute test got wrong
    r = simulate(pt, ic="equilibrium", model=TorsionalModel(P, linear=linear), scheme=scheme,
                 t_end=5.0)  # fmt: skip
    assert not r.diverged and r.diverged_at is None
    assert np.all(np.isfinite(r.z2)) and np.max(np.abs(r.z1 - 5.0)) < 1e-6


@pytest.mark.parametrize("scheme", SCHEMES, ids=["numpy", "numba", "paper"])
@pytest.mark.parametrize("ki", [1e-5, 1e2])
def test_start_from_rest_far_from_a_huge_z2_inf_is_not_diverged(scheme, ki):
    """From rest z2(0) = 0 is 1.7e6 from z2_inf at ki = 1e-5: the state's own scale."""
    r = simulate(OperatingPoint(omega0=5.0, kp=5.0, ki=ki), ic="rest", scheme=scheme,
                 t_end=2.0)  # fmt: skip
    assert not r.diverged and np.all(np.isfinite(r.z1))


@pytest.mark.parametrize("scheme", SCHEMES, ids=["numpy", "numba", "paper"])
@pytest.mark.parametrize("ki", [-1.0, -10.0, -1e4])
def test_unstable_loop_still_diverges(scheme, ki):
    """A negative integral gain is unstable at every size: still marked diverged."""
    t_end = {-1.0: 100.0, -10.0: 20.0, -1e4: 60.0}[ki]
    r = simulate(OperatingPoint(ki=ki), ic="perturbed", model=TorsionalModel(P, linear=True),
                 scheme=scheme, t_end=t_end)  # fmt: skip
    assert r.diverged and 0.0 < r.diverged_at <= t_end


# ---- item 1: the certificate methods refuse outside the assumptions of their proofs ----

from drilltutor import sharp  # noqa: E402
from drilltutor.errors import AssumptionError, DrilltutorError  # noqa: E402
from drilltutor.parameters import FrictionParameters, PhysicalParameters  # noqa: E402

#: velocity strengthening: the law increases from mu_sb = 0.5 to mu_cb = 0.8 (the audit's)
INCREASING = normalize(PhysicalParameters(friction=FrictionParameters(mu_cb=0.8, mu_sb=0.5)))
PT5 = OperatingPoint(omega0=5.0)


@pytest.mark.parametrize("method", ["modes", "shifted", "lure", "slope", "nested"])
def test_shape_methods_refuse_an_increasing_friction_law(method):
    with pytest.raises(AssumptionError, match="mu_sb >= mu_cb") as e:
        sharp.run_method(3, PT5, method, params=INCREASING)
    assert isinstance(e.value, DrilltutorError) and "\n" not in str(e.value)
    assert "'stick'" in str(e.value)


def test_shape_check_guards_the_solver_entry_too():
    from drilltutor.practical import build_practical

    pm = build_practical(2, PT5, params=INCREASING)
    with pytest.raises(AssumptionError):
        sharp.solve_modes(pm, 0.01, sharp.ModeOptions())


def test_compare_methods_refuses_before_any_work():
    with pytest.raises(AssumptionError, match="'modes'"):
        sharp.compare_methods(3, PT5, params=INCREASING, methods=("stick", "modes"))


def test_stick_still_answers_and_best_bound_falls_back_to_it():
    r = sharp.bound_stick(3, PT5, params=INCREASING)
    assert r.verdict in ("feasible", "infeasible", "inconclusive")
    b = sharp.best_bound(3, PT5, params=INCREASING)
    assert [t.method for t in b.tried] == ["stick"]
    assert b.method in ("stick", "none")


def test_a_constant_law_is_inside_the_assumptions():
    from drilltutor.sharp._assumptions import friction_shape_violation

    assert friction_shape_violation(FrictionParameters()) is None
    assert friction_shape_violation(FrictionParameters(mu_cb=0.6, mu_sb=0.6)) is None
    assert friction_shape_violation(FrictionParameters(mu_cb=0.8, mu_sb=0.5)) is not None


@pytest.mark.parametrize("backend", ["numpy", "numba"])
def test_increasing_law_from_a_large_start_converges_like_the_paper_scheme(backend):
    """The Heun predictor of a large start overshoots past theta = 0; the exponential
    continuation of an increasing law there turned the friction round and the Filippov
    scheme accepted a step away from zero (diverged at t = 2.8 s; the paper's scheme,
    which never evaluates the law off its branch, converges)."""
    from drilltutor.models import Perturbed

    model = TorsionalModel(INCREASING)
    runs = [simulate(PT5, ic=Perturbed(100.0), model=model, scheme=s, t_end=60.0)
            for s in (Filippov(cells=40, backend=backend), FirstOrder(cells=40))]
    for r in runs:
        assert not r.diverged and np.all(np.isfinite(r.z1))
        assert abs(r.z1[-1] - 5.0) < 0.1


def test_decreasing_law_continuation_is_unchanged():
    from drilltutor.friction import EXP_CAP, slip_magnitude

    # the paper's law keeps its smooth continuation (bitwise: results unchanged)
    v = slip_magnitude(-1.0, 1.0, 15145.0, 0.5, 0.3, 0.9)
    assert v == 15145.0 * (0.5 + 0.3 * np.exp(min(0.9, EXP_CAP)))
    # an increasing law is continued by its value at theta = 0: never below mu_sb T_sb
    assert slip_magnitude(-50.0, 1.0, 1.0, 0.8, -0.3, 0.9) == pytest.approx(0.5)


# ---- item 6: an "optimal" answer with a NaN entry is inconclusive, never a crash ----


@pytest.fixture
def nan_solver(monkeypatch):
    """Clarabel's answer with one NaN entry in the first variable, status still optimal."""
    import cvxpy as cp

    real = cp.Problem.solve

    def solve(self, *a, **kw):
        out = real(self, *a, **kw)
        if self.status == "optimal":
            v = self.variables()[0]
            val = np.array(v.value, dtype=float, copy=True).reshape(v.shape)
            val.flat[0] = np.nan
            v.save_value(val)
        return out

    monkeypatch.setattr(cp.Problem, "solve", solve)


@pytest.fixture
def nan_clarabel(monkeypatch):
    """Clarabel called directly (Theorem 1's default backend) answers "Solved" with one NaN
    entry in its primal solution."""
    import types

    import clarabel

    real = clarabel.DefaultSolver

    class NanSolver:
        def __init__(self, *a):
            self.inner = real(*a)

        def solve(self):
            sol = self.inner.solve()
            x = np.array(sol.x, dtype=float)
            x[0] = np.nan
            return types.SimpleNamespace(status=sol.status, x=x, solve_time=sol.solve_time)

    monkeypatch.setattr(clarabel, "DefaultSolver", NanSolver)


def test_nan_answer_of_theorem1_is_inconclusive(nan_clarabel):
    from drilltutor.theorem1 import stability

    c = stability(2, Gains(1e-3, 10.0))
    assert c.verdict == "inconclusive" and c.status == "optimal_nonfinite"


def test_nan_answer_of_theorem1_cvxpy_backend_is_inconclusive(nan_solver):
    from drilltutor.theorem1 import Theorem1LMI

    class Cvx(Theorem1LMI):
        backend = "cvxpy"

    c = Cvx(None, 1e-3, 10.0, 2).solve(0.0)
    assert c.verdict == "inconclusive" and c.status == "optimal_nonfinite"


def test_nan_answer_of_theorem2_is_inconclusive(nan_clarabel):
    from drilltutor.practical import STICK_VALID, practical_bound

    b = practical_bound(2, PT5, options=STICK_VALID.replace(tau0=0.01))
    assert b.verdict == "inconclusive" and not np.isfinite(b.x_bound_H)
    assert b.status == "optimal_nonfinite"


def test_nan_answer_of_theorem2_cvxpy_backend_is_inconclusive(nan_solver):
    from drilltutor.practical import STICK_VALID, practical_bound

    b = practical_bound(2, PT5, options=STICK_VALID.replace(tau0=0.01), backend="cvxpy")
    assert b.verdict == "inconclusive" and not np.isfinite(b.x_bound_H)


def test_nan_answer_of_a_mode_method_is_inconclusive(nan_solver):
    r = sharp.bound_modes(1, PT5, fractions=(0.9,))
    assert r.verdict == "inconclusive" and r.bound_H == np.inf


def test_eigen_recheck_of_a_nan_matrix_is_nan():
    from drilltutor.lmi import decide, max_eig, min_eig

    X = np.eye(3)
    X[0, 1] = np.inf
    assert np.isnan(min_eig(X)) and np.isnan(max_eig(X))
    assert decide("optimal", {"m": min_eig(X)}, tol=1e-6) == "inconclusive"


# ---- item 5: no writable cache location: numba compiles without a cache ----

_NO_LOCATOR = """
import numba.core.caching as c
c.CacheImpl._locator_classes = []  # as with a read-only install, home and NUMBA_CACHE_DIR
from drilltutor.models import Filippov, simulate, _kernel
from drilltutor.operating import OperatingPoint
r = simulate(scheme=Filippov(cells=10, backend="numba"), t_end=1.0)
print("ok", r.diverged)
_kernel.PARALLEL_MIN_WORK = 0  # the batch on threads (with two of them or more)
simulate([OperatingPoint(), OperatingPoint(omega0=1.0)], scheme=Filippov(cells=10), t_end=5.0)
run = _kernel.compiled()
member = run.py_func.__globals__["_run_member"]
print(len(run.signatures), len(member.py_func.__globals__["_event_step"].signatures))
"""


def _run_python(code: str, env_extra: dict) -> subprocess.CompletedProcess:
    env = {**os.environ, **env_extra}
    src = str(Path(__file__).resolve().parents[1] / "src")
    env["PYTHONPATH"] = src + os.pathsep + env.get("PYTHONPATH", "")
    return subprocess.run([sys.executable, "-c", code], env=env, capture_output=True,
                          text=True, timeout=600)


def test_simulate_without_any_cache_locator():
    """numba's "cannot cache function ...: no locator available" (raised when the package
    directory, the home cache and NUMBA_CACHE_DIR are all read-only) is not a failure."""
    r = _run_python(_NO_LOCATOR, {})
    assert r.returncode == 0, r.stderr
    # and each kernel function compiled for one signature only (the cold start compiles
    # each once: no literal or unsigned argument compiling a second version)
    assert r.stdout.split() == ["ok", "False", "1", "1"]


def test_simulate_with_a_read_only_cache_dir(tmp_path):
    """A read-only NUMBA_CACHE_DIR (a directory without write permission, or, for root who
    writes anywhere, a path under a regular file that cannot be created)."""
    ro = tmp_path / "ro"
    ro.mkdir()
    ro.chmod(0o500)
    blocked = tmp_path / "a_file"
    blocked.write_text("")
    for cache in (ro / "cache", blocked / "cache"):
        code = ("from drilltutor.models import Filippov, simulate\n"
            "r = simulate(scheme=Filippov(cells=10, backend='numba'), t_end=1.0)\n"
            "print('ok', r.diverged)\n")
        r = _run_python(code, {"NUMBA_CACHE_DIR": str(cache)})
        assert r.returncode == 0, r.stderr
        assert r.stdout.split() == ["ok", "False"]
    ro.chmod(0o700)
