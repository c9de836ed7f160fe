"""The fixed-step scheme of the lumped model (````) against the event finder."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.linalg import expm

from drilltutor.errors import ParameterError
from drilltutor.friction import T_nl, static_bound
from drilltutor.lumped import (
    closed_loop_matrix,
    physical_gains,
    simulate_lumped,
    simulate_lumped_fixed,
)
from drilltutor.operating import OperatingPoint
from drilltutor.parameters import FrictionParameters, LumpedParameters

# Tolerances the fixed scheme is held to (the measured gaps are ~1e-6 of these numbers):
FREQ_REL = 1e-3      # stick-slip frequency, relative
STUCK_ABS = 5e-3     # stuck fraction of the last third, absolute
SPEED_REL = 1e-3     # bit-speed range (min and max over the last third), relative to Omega0
EVENT_ABS = 1e-4     # stick and break-away instants [s]


@pytest.fixture(scope="module", params=[(5.0, 1e-3, 10.0, 60.0), (10.0, 3e-3, 20.0, 40.0)],
                ids=["paper-point", "kp3e-3-ki20"])
def pair(request):
    om, kp, ki, t_end = request.param
    point = OperatingPoint(om, kp, ki)
    ref = simulate_lumped(point, t_end=t_end, n_out=401, rtol=1e-8)
    fast = simulate_lumped_fixed(point, t_end=t_end, n_out=401)
    return ref, fast


def test_fixed_matches_event_finder_on_the_limit_cycle(pair):
    ref, fast = pair
    a, b = ref.limit_cycle_stats(), fast.limit_cycle_stats()
    assert a.sustained and b.sustained and a.stuck_fraction > 0.1
    assert b.frequency == pytest.approx(a.frequency, rel=FREQ_REL)
    assert abs(b.stuck_fraction - a.stuck_fraction) < STUCK_ABS
    assert abs(b.z1_max - a.z1_max) < SPEED_REL * ref.omega0
    assert abs(b.z1_min - a.z1_min) < SPEED_REL * ref.omega0
    assert ref.stick_intervals.shape == fast.stick_intervals.shape
    assert np.max(np.abs(ref.stick_intervals - fast.stick_intervals)) < EVENT_ABS


def test_fixed_obeys_the_stick_law(pair):
    _, r = pair
    assert r.t.shape == (401,) and not r.diverged
    assert np.all(r.z1[r.stuck] == 0.0)
    assert np.all(np.abs(r.friction[r.stuck]) <= static_bound() * (1 + 1e-9))
    slip = ~r.stuck
    assert np.allclose(r.friction[slip], T_nl(r.z1[slip]), rtol=1e-12)
    assert r.stick_intervals[0, 0] == 0.0  # from rest the bit starts stuck


def test_fixed_quiet_run_matches_event_finder():
    point = OperatingPoint(20.0)
    ref = simulate_lumped(point, t_end=30.0, n_out=301, rtol=1e-8)
    fast = simulate_lumped_fixed(point, t_end=30.0, n_out=301)
    assert fast.stick_intervals.shape == ref.stick_intervals.shape
    assert np.max(np.abs(fast.z1 - ref.z1)) < SPEED_REL * point.omega0


def test_fixed_linear_run_matches_matrix_exponential():
    Kp, Ki = physical_gains()
    om = 5.0
    lp = LumpedParameters()
    T0 = float(T_nl(om, friction=FrictionParameters()))
    r = simulate_lumped_fixed(OperatingPoint(om), physical=(Kp, Ki), t_end=20.0, linear=True,
                              n_out=201)
    A = closed_loop_matrix((Kp, Ki), om, linear_torque=True)
    b = np.array([0.0, Kp * om / lp.I_r, -T0 / lp.I_b, -om])
    aug = np.zeros((5, 5))
    aug[:4, :4], aug[:4, 4] = A, b
    x = np.array([expm(aug * t) @ np.array([0, 0, 0, 0, 1.0]) for t in r.t])[:, :4]
    got = np.stack([r.theta, r.omega_r, r.z1, r.z2], axis=1)
    # RK4's truncation error on the 67 rad/s mode of the table loop at dt = 1e-3 s
    assert np.max(np.abs(got - x)) < 1e-5 * np.max(np.abs(x))


def test_fixed_reverse_start_and_divergence():
    r = simulate_lumped_fixed(OperatingPoint(5.0), x0=[0, 0, -3.0, 0], t_end=10.0, n_out=101)
    assert r.z1[0] == -3.0 and r.stick_intervals[0, 0] > 0  # slips backwards, then sticks
    bad = simulate_lumped_fixed(OperatingPoint(5.0), physical=(0.0, -1e7), t_end=60.0, n_out=601)
    assert bad.diverged and np.isnan(bad.z1[-1]) and np.isfinite(bad.z1[0])
    assert not bad.stuck[np.isnan(bad.z1)].any()


@pytest.mark.parametrize("kw, word", [(dict(dt=0.0), "dt"), (dict(dt=1.0), "dt"),
                                      (dict(t_end=-1.0), "t_end"), (dict(n_out=2), "n_out"),
                                      (dict(physical=(-1.0, 1.0)), "Kp")])
def test_fixed_bad_input(kw, word):
    with pytest.raises(ParameterError, match=word):
        simulate_lumped_fixed(**{"t_end": 1.0, **kw})
