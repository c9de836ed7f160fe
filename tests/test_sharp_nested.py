"""drilltutor.sharp nested method: a second functional inside the first level set."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from drilltutor.operating import OperatingPoint
from drilltutor.sharp import (
    METHODS,
    NestedOptions,
    bound_nested,
    bound_shifted,
    lyapunov_along,
    radius_nested,
    simulated_attractor,
    verify_nested,
)

PAPER = OperatingPoint()
N_TEST = 3
OPTS = NestedOptions()


@pytest.fixture(scope="module")
def pm():
    from drilltutor.practical import build_practical

    return build_practical(N_TEST, PAPER)


@pytest.fixture(scope="module")
def nested():
    return bound_nested(N_TEST, PAPER, fractions=(0.97,))


def test_registered_and_tighter_than_step_one(nested):
    assert "nested" in METHODS
    assert nested.verdict == "feasible"
    first = bound_shifted(N_TEST, PAPER, fractions=(0.97,))
    assert nested.bound_H < first.bound_H
    assert nested.tau0 > 2.0 * first.tau0  # step 2 decays faster than 2 mu_max allows


def test_certificate_verifies_independently(pm, nested):
    m = verify_nested(pm, nested.certificate, OPTS)
    assert min(m.values()) > 0
    assert any(k.startswith("first:") for k in m)
    assert radius_nested(pm, nested.certificate)["rho"] == pytest.approx(nested.bound_H)


def test_tampered_certificate_is_rejected(pm, nested):
    c = nested.certificate
    bad = replace(c, second=replace(c.second, v_max=0.3 * c.second.v_max))
    assert radius_nested(pm, bad)["rho"] < nested.bound_H
    assert min(verify_nested(pm, bad, OPTS).values()) < 0
    # without the restriction to {V1 <= V1_max} the fast decay is false
    bad = replace(c, sigmas=tuple(0.0 for _ in c.sigmas))
    assert min(verify_nested(pm, bad, OPTS).values()) < 0
    # a wrong first step invalidates the second
    bad = replace(c, first=replace(c.first, v_max=0.3 * c.first.v_max))
    assert min(v for k, v in verify_nested(pm, bad, OPTS).items() if k.startswith("first:")) < 0


def test_bound_above_simulated_attractor(nested):
    att = simulated_attractor(PAPER, t_end=240.0, ics=("rest", "perturbed", "large"))
    assert att.worst < nested.bound_H


def test_second_inequality_inside_first_level_set(pm, nested):
    c = nested.certificate
    for ic in ("large", "rest"):
        t1 = lyapunov_along(PAPER, pm, c.first, ic=ic, t_end=150.0)
        t2 = lyapunov_along(PAPER, pm, c.second, ic=ic, t_end=150.0)
        inside = (t1.V[1:] <= t1.v_max) & (t1.V[:-1] <= t1.v_max)
        assert np.any(inside)
        dV = np.diff(t2.V) / np.diff(t2.t)
        rhs = -c.second.tau0 * (0.5 * (t2.V[1:] + t2.V[:-1]) - c.second.v_max)
        res = np.max((dV - rhs)[inside]) / (c.second.tau0 * c.second.v_max)
        assert res < 1e-3, ic
        both = (t1.V <= t1.v_max) & (t2.V <= t2.v_max)
        assert np.any(both) and np.all(t2.H[both] <= nested.bound_H)
