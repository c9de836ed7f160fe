"""The checkers of chapters 1-5 accept the right answer and reject wrong ones.

The right answers here are computed independently of the checkers (closed forms from the
parameters, or a sign change of the spectrum), so a checker that drifts fails.
"""

import math

import numpy as np
import pytest

from drilltutor import (
    FrictionParameters,
    Gains,
    LumpedParameters,
    OperatingPoint,
    PhysicalParameters,
    normalize,
)
from drilltutor.exercises import Feedback
from drilltutor.exercises import models as ex


def _slope(fp, w):
    return fp.c_b - fp.T_sb * (fp.mu_sb - fp.mu_cb) * fp.gamma_b * math.exp(-fp.gamma_b * w)


def test_friction_slope_right_wrong_and_sign():
    fp = FrictionParameters()
    right = _slope(fp, 5.0)
    fb = ex.check_friction_slope(right)
    assert isinstance(fb, Feedback) and fb.correct
    assert not ex.check_friction_slope(-right).correct
    assert "sign" in ex.check_friction_slope(-right).message
    assert not ex.check_friction_slope(right * 1.1).correct
    assert ex.check_friction_slope(_slope(fp, 10.0), omega0=10.0).correct
    assert not ex.check_friction_slope(...).correct


def test_friction_slope_rejects_zero_speed():
    with pytest.raises(ValueError, match="omega0"):
        ex.friction_slope(0.0)


def test_coulomb_speed_closed_form():
    fp = FrictionParameters()
    right = math.log(100 * (fp.mu_sb - fp.mu_cb) / fp.mu_cb) / fp.gamma_b
    assert ex.check_coulomb_speed(right).correct
    assert not ex.check_coulomb_speed(right * 1.05).correct
    right5 = math.log(20 * (fp.mu_sb - fp.mu_cb) / fp.mu_cb) / fp.gamma_b
    assert ex.check_coulomb_speed(right5, percent=5.0).correct
    with pytest.raises(ValueError, match="percent"):
        ex.check_coulomb_speed(1.0, percent=90.0)


def test_physical_kp_is_kp_times_GJ():
    pp = PhysicalParameters()
    right = 1e-3 * pp.G * pp.J
    assert ex.check_physical_kp(right).correct
    fb = ex.check_physical_kp(right / pp.L)
    assert not fb.correct
    assert not ex.check_physical_kp("943.7").correct


def test_lumped_critical_speed_is_a_sign_change():
    from drilltutor.lumped import physical_gains, stability_margin

    Kp, Ki = physical_gains(Gains(1e-3, 10.0))
    w = np.linspace(3.0, 6.0, 3001)
    m = np.array([stability_margin((Kp, Ki), x) for x in w])
    k = np.flatnonzero(np.diff(np.sign(m)) != 0)
    assert k.size == 1
    right = 0.5 * (w[k[0]] + w[k[0] + 1])
    assert ex.check_lumped_critical_speed(right).correct
    assert not ex.check_lumped_critical_speed(5.0).correct


def test_travel_time():
    pp = PhysicalParameters()
    right = pp.L / math.sqrt(pp.G / pp.rho)
    assert ex.check_travel_time(right).correct
    assert not ex.check_travel_time(math.sqrt(pp.G / pp.rho) / pp.L).correct


def test_equilibrium_twist_closed_form():
    p = normalize()
    from drilltutor import friction as fr

    for omega0 in (5.0, 10.0):
        T0 = fr.T0(omega0)
        right = -p.gamma_t * omega0 / (2 * p.c**2) - p.alpha2 / p.alpha1 * (p.c_b * omega0 + T0)
        assert ex.check_equilibrium_twist(right, point=OperatingPoint(omega0=omega0)).correct
        assert not ex.check_equilibrium_twist(-right, point=OperatingPoint(omega0=omega0)).correct


def test_resonance_spacing_and_first_resonance():
    p = normalize()
    assert ex.check_resonance_spacing(math.pi * p.c).correct
    assert not ex.check_resonance_spacing(2 * math.pi * p.c).correct
    from drilltutor.frequency import H_DPM

    for convention, band in (("paper", (2.5, 5.0)), ("consistent", (1.0, 3.0))):
        pc = normalize(convention=convention)
        w = np.linspace(*band, 20001)
        right = w[np.argmax(np.abs(w * H_DPM(1j * w, params=pc)))]  # peak of the speed response
        assert ex.check_first_resonance(right, convention=convention).correct
        assert not ex.check_first_resonance(1.2 * right, convention=convention).correct
    lp = LumpedParameters()
    assert not ex.check_first_resonance(math.sqrt(lp.k / lp.I_b), convention="paper").correct


def test_mu_max_formula():
    p = normalize()
    kp = 1e-3
    x = p.c * (p.g + kp)
    right = 0.5 * p.c * math.log(abs((1 + x) / (1 - x)))
    assert ex.check_mu_max(right, gains=Gains(kp=kp)).correct
    assert not ex.check_mu_max(right * 10, gains=Gains(kp=kp)).correct
    assert "factor 10" in ex.check_mu_max(right * 10, gains=Gains(kp=kp)).message


def test_critical_omega0_is_where_the_rightmost_root_crosses():
    fb_low = ex.rightmost_root_with_slope(OperatingPoint(omega0=5.0))
    fb_high = ex.rightmost_root_with_slope(OperatingPoint(omega0=10.0))
    assert fb_low.real > 0 > fb_high.real  # unstable at 5 rad/s, stable at 10 rad/s
    # bracket the crossing independently on a grid
    w = np.linspace(5.0, 7.0, 41)
    re = np.array([ex.rightmost_root_with_slope(OperatingPoint(omega0=x)).real for x in w])
    k = np.flatnonzero(re < 0)[0]
    right = 0.5 * (w[k - 1] + w[k])
    assert ex.check_critical_omega0(right).correct
    assert not ex.check_critical_omega0(5.0).correct
