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
    assert fr.T_min(fp) == pytest.approx(15145 * 0.5)
    assert fr.T_max(fp) == pytest.approx(15145 * 0.8)
    assert fr.T0(5.0) == pytest.approx(15145 * (0.5 + 0.3 * math.exp(-4.5)))
    assert fr.T(2.0) == pytest.approx(0.03 * 2 + 15145 * (0.5 + 0.3 * math.exp(-1.8)))


def test_odd_and_sign_zero():
    th = np.linspace(-7, 7, 101)
    np.testing.assert_allclose(fr.T(-th), -fr.T(th))
    assert fr.T_nl(0.0) == 0.0


def test_limits():
    fp = FrictionParameters()
    assert fr.T_nl(1e-12, fp) == pytest.approx(fp.T_sb * fp.mu_sb)
    assert fr.T_nl(1e3, fp) == pytest.approx(fp.T_sb * fp.mu_cb)


@settings(max_examples=200, deadline=None)
@given(z=speeds, omega0=st.floats(0.1, 50), law=laws)
def test_sector_conditions_hold_away_from_zero(z, omega0, law):
    theta = z + omega0
    if theta == 0:
        return
    held = fr.sector_conditions(z, omega0, law)
    assert held["sign"] and held["upper"]
    # the lower bound is T_sb min(mu_cb, mu_sb); floating point at the bound is tolerated
    assert fr.sector_lower(z, omega0, law) <= 1e-9 * law.T_sb**2


@settings(max_examples=200, deadline=None)
@given(a=st.floats(1e-6, 100), b=st.floats(1e-6, 100), law=laws)
def test_abs_T_nl_monotone_for_positive_speed(a, b, law):
    lo, hi = sorted((a, b))
    if law.mu_sb >= law.mu_cb:
        assert abs(fr.T_nl(hi, law)) <= abs(fr.T_nl(lo, law)) + 1e-9
    else:
        assert abs(fr.T_nl(hi, law)) >= abs(fr.T_nl(lo, law)) - 1e-9


def test_stick_torque_balances_until_break_away():
    fp = FrictionParameters()
    bound = fr.static_bound(fp)
    torque, stuck = fr.stick_torque([0.0, 0.5 * bound, -bound, 1.01 * bound, -2 * bound], fp)
    np.testing.assert_array_equal(stuck, [True, True, True, False, False])
    np.testing.assert_allclose(torque, [0.0, 0.5 * bound, -bound, bound, -bound])


def test_sector_lower_fails_while_stuck_with_small_torque():
    fp = FrictionParameters()
    held = fr.sector_conditions(-5.0, 5.0, fp, tnl=np.array([0.0, 100.0, fp.T_min * 1.01]))
    np.testing.assert_array_equal(held["lower"], [False, False, True])
    np.testing.assert_array_equal(held["sign"], [True, True, True])


def test_bad_input():
    with pytest.raises(ValueError, match="theta"):
        fr.T([1.0, math.nan])
    with pytest.raises(ValueError, match="omega0"):
        fr.T0(math.inf)
    with pytest.raises(TypeError, match="friction"):
        fr.T(1.0, friction={"c_b": 1})
