"""Tests of drilltutor.spectrum: the characteristic equation, root finding, second method."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from drilltutor import Gains, PhysicalParameters, kp_delay_bound, mu_max, normalize
from drilltutor import spectrum as sp

P0 = normalize()
PU = normalize(PhysicalParameters(gamma_t=0.0))


def test_zero_is_not_a_root():
    """Delta(0) = alpha1 ki != 0 (unique equilibrium, lem:equilibirum)."""
    val = sp.characteristic_function(Gains(1e-3, 10.0), 0.0, params=P0)
    assert math.isclose(abs(val), P0.alpha1 * 10.0, rel_tol=1e-12)


def test_entire_no_branch_cut():
    """Delta is continuous across the negative real axis of lambda^2 (no sqrt branch cut)."""
    s = np.array([-0.1 + 1e-9j, -0.1 - 1e-9j])
    v = sp.characteristic_function(Gains(1e-3, 10.0), s, params=P0)
    assert abs(v[0] - np.conj(v[1])) < 1e-6 * abs(v[0])


def test_roots_are_roots_and_count_matches():
    r = sp.rightmost_roots(Gains(1e-3, 10.0), params=P0, im_max=40.0)
    assert r.complete and r.count_argument > 4
    vals = sp.characteristic_function(Gains(1e-3, 10.0), r.roots, params=P0)
    scale = np.abs(sp.characteristic_function(Gains(1e-3, 10.0), r.roots + 1e-3, params=P0))
    assert np.all(np.abs(vals) < 1e-6 * scale)
    # conjugate symmetry of a real system
    assert np.allclose(np.sort_complex(r.roots), np.sort_complex(np.conj(r.roots)), atol=1e-7)


def test_chebyshev_agrees_with_characteristic_roots():
    r = sp.rightmost_roots(Gains(1e-3, 10.0), params=P0, im_max=25.0)
    ev = sp.chebyshev_eigenvalues(Gains(1e-3, 10.0), 60, params=P0)
    ev = ev[np.abs(ev.imag) < 25.0]
    for root in r.roots:
        assert np.min(np.abs(ev - root)) < 1e-6 * max(1.0, abs(root))


def test_high_frequency_chain_near_minus_mu_max_minus_half_gamma():
    r = sp.rightmost_roots(Gains(1e-3, 10.0), params=P0, im_max=120.0)
    far = r.roots[np.abs(r.roots.imag) > 100]
    assert far.size > 0
    assert np.all(np.abs(far.real - (-mu_max(Gains(kp=1e-3), params=P0) - 0.5 * P0.gamma_t)) < 0.01)


def test_mu_max_bounds_decay_only_without_damping():
    """gamma_t = 0: true rate <= mu_max; gamma_t = 0.27: the true rate exceeds mu_max."""
    r0 = sp.rightmost_roots(Gains(1e-3, 10.0), params=PU, im_max=60.0)
    assert r0.decay_rate <= mu_max(Gains(kp=1e-3), params=PU) + 1e-9
    r = sp.rightmost_roots(Gains(1e-3, 10.0), params=P0, im_max=60.0)
    assert r.decay_rate > 2 * mu_max(Gains(kp=1e-3), params=P0)


def test_unstable_for_negative_ki():
    r = sp.rightmost_roots(Gains(1e-3, -1.0), params=P0, re_max=5.0, im_max=20.0)
    assert r.complete
    assert r.decay_rate < 0
    assert np.max(r.roots.real) > 0 and abs(r.roots[0].imag) < 1e-9  # real root: Delta(0) < 0


def test_delay_destabilises_only_beyond_bound_undamped():
    g = kp_delay_bound(params=PU)
    assert (sp.delayed_chain_limit(Gains(kp=0.5 * g), params=PU) < 0
            < sp.delayed_chain_limit(Gains(kp=2.5 * g), params=PU))
    a_lo, _ = sp.delayed_abscissa(Gains(0.5 * g, 10.0), 0.01, params=PU, delay_on="proportional")
    a_hi, root = sp.delayed_abscissa(Gains(2.5 * g, 10.0), 0.01, params=PU, delay_on="proportional")
    assert a_lo < 0 < a_hi
    assert abs(root.imag * 0.01 - math.pi) < 0.3  # e^{-s h} ~ -1 on the unstable chain


def test_damped_bound_larger_and_undamped_equals_paper():
    assert math.isclose(sp.damped_kp_delay_bound(params=PU), kp_delay_bound(params=PU),
                        rel_tol=1e-6)
    assert sp.damped_kp_delay_bound(params=P0) > 10 * kp_delay_bound(params=P0)


def test_bad_input():
    with pytest.raises(ValueError, match="ki"):
        sp.characteristic_function(Gains(1e-3, 0.0), 1.0, params=P0)
    with pytest.raises(ValueError, match="delay"):
        sp.characteristic_function(Gains(1e-3, 1.0), 1.0, params=P0, delay=-1.0)
    with pytest.raises(ValueError, match="n must"):
        sp.chebyshev_eigenvalues(Gains(1e-3, 1.0), 2, params=P0)
    with pytest.raises(ValueError, match="re_min"):
        sp.rightmost_roots(Gains(1e-3, 1.0), params=P0, re_min=1.0, re_max=0.0)
    with pytest.raises(ValueError, match="delay_on"):
        sp.characteristic_function(Gains(1e-3, 1.0), 1.0, params=P0, delay=0.1, delay_on="ki")


# ------------------------------------------------------------ verdict over the right half plane
def test_negative_ki_unstable_root_far_right():
    """Issue 10: the unstable real root near +15.5 lies outside every fixed search box."""
    v = sp.spectral_verdict(Gains(1e-3, -10.0), params=P0)
    assert not v.stable and v.count >= 1
    assert v.rightmost.real == pytest.approx(15.53, abs=0.01) and v.rightmost.imag == 0.0
    val = sp.characteristic_function(Gains(1e-3, -10.0), v.rightmost, params=P0)
    scale = abs(sp.characteristic_function(Gains(1e-3, -10.0), v.rightmost + 1e-3, params=P0))
    assert abs(val) < 1e-6 * scale
    assert sp.true_decay_rate(Gains(1e-3, -10.0), params=P0) == pytest.approx(-v.rightmost.real)


def test_verdict_agrees_with_box_search_when_stable():
    v = sp.spectral_verdict(Gains(1e-3, 10.0), params=P0)
    r = sp.rightmost_roots(Gains(1e-3, 10.0), params=P0, im_max=40.0)
    assert v.stable and v.count == 0 and v.sigma < 0
    assert v.decay_rate == pytest.approx(r.decay_rate, rel=1e-9)


def test_no_root_beyond_the_modulus_bound():
    """The count in the box of radius R equals the count in a box twice as large."""
    for kp, ki, slope in ((1e-3, -10.0, 0.0), (1e-3, 10.0, -45.0), (0.3, 50.0, 0.0)):
        v = sp.spectral_verdict(Gains(kp, ki), params=P0, friction_slope=slope, locate=False)
        beta = (P0.c_b + slope) * P0.alpha2
        R = 2 * v.radius

        def fn(z, kp=kp, ki=ki, beta=beta):
            return sp._scaled(P0, kp, ki, beta, z)

        from drilltutor._roots import _count_nudged

        n2, _ = _count_nudged(fn, (v.sigma, R, -R * 1.01, R * 1.02))
        assert n2 == v.count


@pytest.mark.parametrize("kp, ki", [(5.0, 10.0), (5.0, -1.0), (0.0, 0.5), (1e-3, 300.0)])
def test_verdict_agrees_with_chebyshev_for_large_and_negative_gains(kp, ki):
    v = sp.spectral_verdict(Gains(kp, ki), params=P0)
    ev = sp.chebyshev_eigenvalues(Gains(kp, ki), 60, params=P0)
    ev = ev[np.abs(ev) < 20.0]
    assert v.stable == bool(np.max(ev.real) < 0)
    assert np.min(np.abs(ev - v.rightmost)) < 1e-5 * max(1.0, abs(v.rightmost))


def test_friction_slope_destabilises_like_chebyshev():
    v = sp.spectral_verdict(Gains(1e-3, 10.0), params=P0, friction_slope=-45.4)
    ev = sp.chebyshev_eigenvalues(Gains(1e-3, 10.0), 60, params=P0, friction_slope=-45.4)
    assert not v.stable and v.count == 2  # one complex pair
    assert np.min(np.abs(ev - v.rightmost)) < 1e-6


def test_verdict_undamped_and_numpy_scalars():
    v = sp.spectral_verdict(Gains(np.float32(1e-3), np.int64(10)), params=PU)
    assert v.stable and 0 < v.decay_rate <= mu_max(Gains(kp=1e-3), params=PU) + 1e-9


def test_verdict_bad_input():
    with pytest.raises(ValueError, match="kp"):
        sp.spectral_verdict(Gains(-1.0, 10.0), params=P0)
    with pytest.raises(ValueError, match="ki"):
        sp.spectral_verdict(Gains(1e-3, 0.0), params=P0)
    with pytest.raises(TypeError, match="friction_slope"):
        sp.spectral_verdict(Gains(1e-3, 1.0), params=P0, friction_slope=1j)
    with pytest.raises(ValueError, match="sigma"):
        sp.rhp_radius(Gains(1e-3, 1.0), params=P0, sigma=-1.0)


@settings(max_examples=12, deadline=None, derandomize=True)
@given(kp=st.floats(0.0, 1.0), ki=st.floats(-20.0, 20.0).filter(lambda x: abs(x) > 0.05),
       slope=st.floats(-50.0, 5.0))
def test_property_verdict_agrees_with_chebyshev(kp, ki, slope):
    """Any gains and friction slope: the proved verdict and the rightmost root agree with the
    eigenvalues of an independent discretisation of the PDE (low modes)."""
    v = sp.spectral_verdict(Gains(kp, ki), params=P0, friction_slope=slope)
    ev = sp.chebyshev_eigenvalues(Gains(kp, ki), 48, params=P0, friction_slope=slope)
    ev = ev[np.abs(ev) < 30.0]
    assert abs(v.rightmost) < 30.0
    assert np.min(np.abs(ev - v.rightmost)) < 1e-4 * max(1.0, abs(v.rightmost))
    assert v.stable == bool(np.max(ev.real) < 0)
