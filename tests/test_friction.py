"""eq:torque, the stick law and lem:sectorsConditions (property-based)."""

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from drilltutor import friction as fr
from drilltutor.parameters import FrictionParameters

speeds = st.floats(min_value=-1e3, max_value=1e3, allow_nan=False).filter(lambda x: x != 0)
laws = st.builds(
    FrictionParameters,
    c_b=st.floats(0, 1),
    T_sb=st.floats(1, 1e5),
    mu_cb=st.floats(0.05, 1.0),
    mu_sb=st.floats(0.05, 1.5),
    gamma_b=st.floats(0.0, 5.0),
)


def test_printed_values():
    fp = FrictionParameters()
    assert fr.T_min(friction=fp) == pytest.approx(15145 * 0.5)
    assert fr.T_max(friction=fp) == pytest.approx(15145 * 0.8)
    assert fr.T0(5.0) == pytest.approx(15145 * (0.5 + 0.3 * math.exp(-4.5)))
    assert fr.T(2.0) == pytest.approx(0.03 * 2 + 15145 * (0.5 + 0.3 * math.exp(-1.8)))


def test_odd_and_sign_zero():
    th = np.linspace(-7, 7, 101)
    np.testing.assert_allclose(fr.T(-th), -fr.T(th))
    assert fr.T_nl(0.0) == 0.0


def test_limits():
    fp = FrictionParameters()
    assert fr.T_nl(1e-12, friction=fp) == pytest.approx(fp.T_sb * fp.mu_sb)
    assert fr.T_nl(1e3, friction=fp) == pytest.approx(fp.T_sb * fp.mu_cb)


@settings(max_examples=200, deadline=None)
@given(z=speeds, omega0=st.floats(0.1, 50), law=laws)
def test_sector_conditions_hold_away_from_zero(z, omega0, law):
    theta = z + omega0
    if theta == 0:
        return
    held = fr.sector_conditions(z, omega0, friction=law)
    assert held["sign"] and held["upper"]
    # the lower bound is T_sb min(mu_cb, mu_sb); floating point at the bound is tolerated
    assert fr.sector_lower(z, omega0, friction=law) <= 1e-9 * law.T_sb**2


@settings(max_examples=200, deadline=None)
@given(a=st.floats(1e-6, 100), b=st.floats(1e-6, 100), law=laws)
def test_abs_T_nl_monotone_for_positive_speed(a, b, law):
    lo, hi = sorted((a, b))
    if law.mu_sb >= law.mu_cb:
        assert abs(fr.T_nl(hi, friction=law)) <= abs(fr.T_nl(lo, friction=law)) + 1e-9
    else:
        assert abs(fr.T_nl(hi, friction=law)) >= abs(fr.T_nl(lo, friction=law)) - 1e-9


def test_stick_torque_balances_until_break_away():
    fp = FrictionParameters()
    bound = fr.static_bound(friction=fp)
    torque, stuck = fr.stick_torque([0.0, 0.5 * bound, -bound, 1.01 * bound, -2 * bound],
                                    friction=fp)
    np.testing.assert_array_equal(stuck, [True, True, True, False, False])
    np.testing.assert_allclose(torque, [0.0, 0.5 * bound, -bound, bound, -bound])


def test_sector_lower_fails_while_stuck_with_small_torque():
    fp = FrictionParameters()
    held = fr.sector_conditions(-5.0, 5.0, friction=fp, tnl=np.array([0.0, 100.0, fp.T_min * 1.01]))
    np.testing.assert_array_equal(held["lower"], [False, False, True])
    np.testing.assert_array_equal(held["sign"], [True, True, True])


def test_bad_input():
    with pytest.raises(ValueError, match="theta"):
        fr.T([1.0, math.nan])
    with pytest.raises(ValueError, match="omega0"):
        fr.T0(math.inf)
    with pytest.raises(TypeError, match="friction"):
        fr.T(1.0, friction={"c_b": 1})


# --------------------------------------------------------------------------- FrictionLaw
@given(laws, speeds)
@settings(max_examples=60, deadline=None)
def test_friction_law_object_matches_module_functions(fp, th):
    law = fr.FrictionLaw(fp)
    assert law.T(th) == fr.T(th, friction=fp) and law.T_nl(th) == fr.T_nl(th, friction=fp)
    assert law.T_l(th) == fr.T_l(th, friction=fp) and law.T0(th) == fr.T0(th, friction=fp)
    assert (law.T_min, law.T_max, law.static_bound) == (
        fr.T_min(friction=fp),
        fr.T_max(friction=fp),
        fr.static_bound(friction=fp),
    )
    s = 1.0 if th > 0 else -1.0
    # the slip branch continued through 0 is |T_nl| on its own side
    assert s * law.slip_magnitude(th, s) == pytest.approx(float(fr.T_nl(th, friction=fp)),
                                                          rel=1e-12)
    arr = law.slip_magnitude_array(np.array([th]), np.array([s]))
    assert arr[0] == pytest.approx(law.slip_magnitude(th, s), rel=1e-14)


@given(laws, speeds.filter(lambda x: abs(x) > 1e-2))
@settings(max_examples=40, deadline=None)
def test_friction_law_slope_is_the_derivative(fp, th):
    law = fr.FrictionLaw(fp)
    h = 1e-6 * max(1.0, abs(th))
    fd = (float(fr.T_nl(th + h, friction=fp)) - float(fr.T_nl(th - h, friction=fp))) / (2 * h)
    scale = fp.T_sb * max(fp.mu_sb, fp.mu_cb) * max(1.0, fp.gamma_b)
    assert float(law.dT_nl(th)) == pytest.approx(fd, rel=1e-5, abs=1e-7 * scale)


def test_friction_law_default_stick_and_cap():
    law = fr.FrictionLaw()
    assert law.params == FrictionParameters()
    torque, stuck = law.stick_torque([100.0, 1e6])
    assert list(stuck) == [True, False] and torque[1] == pytest.approx(law.static_bound)
    # the continuation far past 0 stays finite (the exponent is capped)
    big = law.slip_magnitude(-1e6, 1.0)
    assert math.isfinite(big) and big > 1e200
    with pytest.raises(TypeError, match="FrictionParameters"):
        fr.FrictionLaw(1.0)
