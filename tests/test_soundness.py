"""Soundness of the verdicts that are not certificates: the simulator's divergence test is
relative to the state's scale (issue 20, item 2) and the certificate methods refuse outside
the assumptions of their proofs (item 1)."""

from __future__ import annotations

import numpy as np
import pytest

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
    eq = equilibrium(P, pt)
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
