"""Tests of drilltutor.hopf: the critical speed, its map and the basin of the equilibrium."""

from __future__ import annotations

import math

import numpy as np
import pytest

from drilltutor import Gains, friction, hopf, normalize
from drilltutor import spectrum as sp

P0 = normalize()


@pytest.fixture(scope="module")
def crit():
    return hopf.critical_omega0(Gains(1e-3, 10.0))


def test_friction_slope_is_the_derivative_of_T_nl():
    h = 1e-6
    fd = (friction.T_nl(5.0 + h) - friction.T_nl(5.0 - h)) / (2 * h)
    assert hopf.friction_slope(5.0) == pytest.approx(float(fd), rel=1e-6)


def test_critical_speed_is_a_crossing(crit):
    lo, hi = crit.bracket
    assert crit.status == "crossing" and lo < crit.omega0_critical < hi
    assert hi - lo <= 1e-5 * hi
    below = sp.spectral_verdict(Gains(1e-3, 10.0), params=P0,
                                friction_slope=hopf.friction_slope(0.99 * lo))
    above = sp.spectral_verdict(Gains(1e-3, 10.0), params=P0,
                                friction_slope=hopf.friction_slope(1.01 * hi))
    assert not below.stable and above.stable
    # a complex pair on the imaginary axis: Delta(i omega*) ~ 0 at the critical slope
    assert abs(crit.crossing.real) < 1e-4 and crit.crossing.imag > 0
    assert crit.frequency_hz == pytest.approx(crit.crossing.imag / (2 * math.pi))
    s = 1j * crit.crossing.imag
    d = sp.characteristic_function(Gains(1e-3, 10.0), s, params=P0,
                                   friction_slope=crit.slope_critical)
    ref = sp.characteristic_function(Gains(1e-3, 10.0), s + 0.01, params=P0,
                                     friction_slope=crit.slope_critical)
    assert abs(d) < 1e-2 * abs(ref)
    # the paper's Omega0 = 5 is below it (linearly unstable equilibrium)
    assert crit.omega0_critical > 5.0


def test_simulation_changes_behaviour_at_the_critical_speed(crit):
    """Nonlinear runs from a slightly perturbed equilibrium: grows just below, decays above."""
    from drilltutor.hopf import _simulate_runs

    om = np.array([0.97, 1.03]) * crit.omega0_critical  # growth rates +0.011 and -0.0095
    (last_lo, _, first_lo, _, _), (last_hi, stuck_hi, first_hi, _, _) = _simulate_runs(
        P0, om, 1e-3, 10.0, "perturbed", 0.01, 100.0, 40)
    assert last_lo > first_lo  # below Omega0*: the perturbation grows
    assert last_hi < 0.5 * first_hi and stuck_hi == 0  # above: it decays


def test_unstable_at_every_speed_for_negative_ki():
    r = hopf.critical_omega0(Gains(1e-3, -1.0))
    assert r.status == "unstable at every speed" and math.isnan(r.omega0_critical)


def test_critical_map_small_grid(crit):
    m = hopf.critical_map([1e-3], [10.0, -1.0], progress=False)
    assert m.omega0_critical.shape == (1, 2)
    assert m.omega0_critical[0, 0] == pytest.approx(crit.omega0_critical)
    assert math.isnan(m.omega0_critical[0, 1]) and m.status[0, 1] == "unstable at every speed"


def test_basin_small(crit):
    b = hopf.basin(Gains(1e-3, 10.0), [0.8 * crit.omega0_critical, 1.6 * crit.omega0_critical],
                   [0.01, 0.05], t_end=60.0, cells=40)
    assert b.converged.shape == (2, 2)
    assert np.all(b.initial_norm[:, 1] > b.initial_norm[:, 0]) and np.all(b.initial_norm > 0)
    assert not b.converged[0].any()  # below Omega0*: no amplitude returns
    assert b.converged[1, 0]  # above: a small perturbation returns
    assert b.boundary[0] == pytest.approx(0.01)
    assert b.omega0_critical == pytest.approx(crit.omega0_critical)


def test_bad_input():
    with pytest.raises(ValueError, match="omega0"):
        hopf.friction_slope(0.0)
    with pytest.raises(ValueError, match="kp"):
        hopf.critical_omega0(Gains(-1.0, 10.0))
    with pytest.raises(ValueError, match="omega0s"):
        hopf.basin(Gains(1e-3, 10.0), [-1.0], [0.1])
    with pytest.raises(ValueError, match="cells"):
        hopf.critical_map(np.zeros(200), np.ones(200), progress=False)
