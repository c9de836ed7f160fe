"""drilltutor.sharp slope method: Zames-Falb filter certificate, verified and simulated."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from drilltutor import Gains
from drilltutor.errors import ParameterError
from drilltutor.operating import OperatingPoint
from drilltutor.sharp import (
    METHODS,
    SlopeOptions,
    bound_slope,
    radius_slope,
    simulated_attractor,
    slope_facts_along,
    slope_lyapunov_along,
    solve_slope,
    verify_slope,
)
from drilltutor.sharp._slope import convex_potential, slope_lower

PAPER = OperatingPoint()
N_TEST = 3  # small order: the tests check correctness, the benchmark checks N = 5
OPTS = SlopeOptions()


@pytest.fixture(scope="module")
def pm():
    from drilltutor.practical import build_practical

    return build_practical(N_TEST, PAPER)


@pytest.fixture(scope="module")
def slope():
    return bound_slope(N_TEST, PAPER, fractions=(0.97,))


def test_registered():
    assert "slope" in METHODS


def test_certificate_verifies_independently(pm, slope):
    assert slope.verdict == "feasible"
    margins = verify_slope(pm, slope.certificate, OPTS)
    assert min(margins.values()) > 0
    assert {"filter", "pole", "S"} <= set(margins)
    assert radius_slope(pm, slope.certificate)["rho"] == pytest.approx(slope.bound_H)
    assert np.all(slope.certificate.kappas >= 0)


def test_tampered_certificate_is_rejected(pm, slope):
    c = slope.certificate
    bad = replace(c, v_max=0.3 * c.v_max)  # smaller level set, same functional
    assert radius_slope(pm, bad)["rho"] < slope.bound_H
    assert min(verify_slope(pm, bad, OPTS).values()) < 0
    bad = replace(c, tau0=3.0 * c.tau0)  # faster decay than the linear loop allows
    assert min(verify_slope(pm, bad, OPTS).values()) < 0
    # a large filter weight: the uncancelled kappa tau0 G(z) term breaks the decay
    bad = replace(c, kappas=c.kappas + 1e3)
    assert min(verify_slope(pm, bad, OPTS).values()) < 0


def test_bound_above_simulated_attractor(slope):
    att = simulated_attractor(PAPER, t_end=240.0, ics=("rest", "perturbed", "large"))
    for ic, size in att.max_H.items():
        assert size < slope.bound_H, ic


def test_filter_facts_hold_along_simulation(pm):
    opts = SlopeOptions(poles=(0.05, 0.5, 5.0), torque_poles=(0.05, 2.0))
    for ic in ("rest", "perturbed", "large"):
        worst = slope_facts_along(PAPER, pm, opts, ic=ic, t_end=100.0)
        assert max(worst.values()) < 1e-9, (ic, worst)


def test_key_inequality_along_trajectory(pm, slope):
    tr = slope_lyapunov_along(PAPER, pm, slope.certificate, ic="large", t_end=120.0)
    assert tr.V[0] > tr.v_max
    assert tr.residual < 1e-3
    assert tr.V[-1] < tr.v_max
    assert np.all(tr.H[tr.V <= tr.v_max] <= slope.bound_H)


def test_convex_potential_and_slope(pm):
    z = np.linspace(-30.0, 40.0, 4001)
    G = convex_potential(pm, z)
    assert np.all(G >= -1e-9)
    assert np.all(np.diff(G, 2) >= -1e-6)  # convex: T - s theta is monotone
    from drilltutor.friction import FrictionLaw

    fr = FrictionLaw(pm.m.params.friction)
    th = np.linspace(1e-6, 50.0, 1001)
    assert np.all(fr.dT_nl(th) >= slope_lower(pm) - 1e-9)


def test_bad_poles(pm):
    with pytest.raises(ParameterError):
        solve_slope(pm, 0.01, SlopeOptions(poles=(0.005,)))
    with pytest.raises(ParameterError):
        solve_slope(pm, 0.01, SlopeOptions(poles=()))


def test_torque_filters_certificate(pm):
    opts = SlopeOptions(poles=(0.05,), torque_poles=(0.05, 0.5))
    from drilltutor.parameters import mu_max, normalize

    status, cert = solve_slope(pm, 0.97 * 2.0 * mu_max(Gains(kp=PAPER.kp), params=normalize()),
                               opts)
    assert status == "optimal"
    assert min(verify_slope(pm, cert, opts).values()) > 0
    assert cert.Pa.shape[0] == pm.m.n_Z + 3
    rho = radius_slope(pm, cert)["rho"]
    att = simulated_attractor(PAPER, t_end=240.0, ics=("rest", "large"))
    assert att.worst < rho
    tr = slope_lyapunov_along(PAPER, pm, cert, ic="large", t_end=120.0)
    assert tr.residual < 1e-3 and tr.V[-1] < tr.v_max
    # the box is a fact about the applied torque: checked along a trajectory, not by the LMI
    worst = slope_facts_along(PAPER, pm, opts, ic="large", t_end=100.0)
    assert worst["torque box[a=0.05]"] <= 1e-12
