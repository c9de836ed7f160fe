"""tab:normParameters, eq:alphamax and sec:kp reproduced from the physical values."""

import dataclasses
import math

import pytest

from drilltutor import Gains
from drilltutor.parameters import (
    FrictionParameters,
    LumpedParameters,
    PhysicalParameters,
    check_gains,
    delay_robust,
    kp_delay_bound,
    mu_max,
    normalize,
)

# printed tab:normParameters: value and the number of significant digits printed
PRINTED = {
    "c_t": (1.57, 3), "c_a": (2.5, 2), "alpha1": (5.3, 2), "beta1": (8.75, 3),
    "alpha2": (1.12e-2, 3), "beta2": (2.5e-5, 2), "g": (2.1e-3, 2), "h": (2.86e-7, 3),
}


def _round_sig(x: float, digits: int) -> float:
    return float(f"{x:.{digits - 1}e}")


@pytest.mark.parametrize("name", sorted(PRINTED))
def test_paper_convention_reproduces_printed_table(name):
    value, digits = PRINTED[name]
    assert _round_sig(getattr(normalize(), name), digits) == pytest.approx(value, rel=1e-12)


def test_consistent_convention_scales_top_conditions_by_length():
    paper, consistent = normalize(), normalize(convention="consistent")
    L = PhysicalParameters().L
    assert consistent.g == pytest.approx(paper.g * L)
    assert consistent.h == pytest.approx(paper.h * L)
    assert consistent.u_scale == pytest.approx(paper.u_scale * L)
    for name in ("c_t", "c_a", "alpha1", "beta1", "alpha2", "beta2"):
        assert getattr(consistent, name) == getattr(paper, name)


def test_consistent_normalisation_matches_top_condition():
    # phi(x) = Phi(x L): G J Phi_X(0) = g Phi_t(0) - u1 must read phi_x(0) = g~ phi_t(0) - u1~
    phys = PhysicalParameters()
    p = normalize(phys, convention="consistent")
    Phi_X0, Phi_t0 = 0.37, -1.9
    u1 = phys.g * Phi_t0 - phys.G * phys.J * Phi_X0  # the physical condition holds
    phi_x0 = phys.L * Phi_X0
    assert phi_x0 == pytest.approx(p.g * Phi_t0 - p.u_scale * u1)
    q = normalize(phys, convention="paper")
    assert phi_x0 != pytest.approx(q.g * Phi_t0 - q.u_scale * u1)


def test_normalize_rejects_bad_input():
    with pytest.raises(ValueError, match="convention"):
        normalize(convention="other")
    with pytest.raises(TypeError, match="physical"):
        normalize({"L": 1.0})


def test_mu_max_from_unrounded_values():
    assert round(mu_max(Gains(kp=1e-3), params=normalize()), 5) == 7.73e-3


def test_mu_max_matches_closed_form_small_gain_expansion():
    p = normalize()
    a = p.c * (p.g + 1e-3)
    assert mu_max(Gains(kp=1e-3), params=p) == pytest.approx(p.c * (a + a**3 / 3 + a**5 / 5),
                                                             rel=1e-9)


def test_kp_delay_bound_is_g_tilde():
    p = normalize()
    assert round(kp_delay_bound(params=p), 4) == 2.1e-3
    assert kp_delay_bound(params=p) == pytest.approx(p.g)
    assert delay_robust(Gains(kp=0.5 * p.g), params=p) and not delay_robust(Gains(kp=1.5 * p.g),
                                                                            params=p)


def test_kp_delay_bound_when_cg_exceeds_one():
    p = normalize(convention="consistent")  # c g ~ 6.7 > 1
    assert p.c * p.g > 1
    assert kp_delay_bound(params=p) == pytest.approx(1.0 / p.c)


@pytest.mark.parametrize("kp", [math.nan, math.inf])
def test_mu_max_rejects_non_finite_gain(kp):
    with pytest.raises(ValueError, match="kp"):
        mu_max(Gains(kp=kp), params=normalize())


def test_check_gains():
    assert check_gains(1e-3, 10) == (1e-3, 10.0)
    with pytest.raises(ValueError, match="ki"):
        check_gains(1e-3, 0.0)
    assert check_gains(1e-3, 0.0, need_equilibrium=False) == (1e-3, 0.0)
    with pytest.raises(ValueError, match="kp"):
        check_gains(-1.0, 1.0)
    with pytest.raises(TypeError, match="ki"):
        check_gains(1e-3, "10")


def test_dataclasses_are_frozen_and_validated():
    p = PhysicalParameters()
    with pytest.raises(dataclasses.FrozenInstanceError):
        p.L = 1.0  # type: ignore[misc]
    with pytest.raises(ValueError, match="L"):
        PhysicalParameters(L=-1.0)
    with pytest.raises(ValueError, match="I_b"):
        LumpedParameters(I_b=0.0)
    with pytest.raises(ValueError, match="T_sb"):
        FrictionParameters(T_sb=math.nan)
