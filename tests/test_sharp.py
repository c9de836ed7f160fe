"""drilltutor.sharp: verified stick-slip certificates, checked against simulation."""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pytest

from drilltutor.errors import ParameterError, ParameterTypeError
from drilltutor.operating import OperatingPoint
from drilltutor.sharp import (
    ModeOptions,
    best_bound,
    bound_shifted,
    compare_methods,
    lyapunov_along,
    mode_facts_along,
    radius_from_certificate,
    simulated_attractor,
    verify_modes,
)
from drilltutor.sharp._modes import mode_regions, potential

PAPER = OperatingPoint()
N_TEST = 3  # small order: the tests check correctness, the benchmark checks N = 5


@pytest.fixture(scope="module")
def pm():
    from drilltutor.practical import build_practical

    return build_practical(N_TEST, PAPER)


@pytest.fixture(scope="module")
def shifted():
    return bound_shifted(N_TEST, PAPER, fractions=(0.97,))


@pytest.fixture(scope="module")
def attractor5():
    return simulated_attractor(PAPER, t_end=240.0, ics=("rest", "perturbed", "large"))


def test_certificate_verifies_independently(pm, shifted):
    assert shifted.verdict == "feasible"
    margins = verify_modes(pm, shifted.certificate, ModeOptions(shift=True))
    assert min(margins.values()) > 0
    rho = radius_from_certificate(pm, shifted.certificate)["rho"]
    assert rho == pytest.approx(shifted.bound_H)


def test_wrong_certificate_is_rejected(pm, shifted):
    opts = ModeOptions(shift=True)
    c = shifted.certificate
    # a smaller level set with the same functional: the radius would shrink, the
    # dissipation inequality must fail
    bad = replace(c, v_max=0.3 * c.v_max)
    assert radius_from_certificate(pm, bad)["rho"] < shifted.bound_H
    assert min(verify_modes(pm, bad, opts).values()) < 0
    # a faster claimed decay than the linear part allows
    bad = replace(c, tau0=3.0 * c.tau0)
    assert min(verify_modes(pm, bad, opts).values()) < 0


def test_bound_above_simulated_attractor_paper_point(shifted, attractor5):
    best = best_bound(N_TEST, PAPER)
    assert best.verdict == "feasible"
    verified = [r.bound_H for r in best.tried if r.verdict == "feasible"]
    assert best.bound_H == min(verified)
    assert min(best.margins.values()) > 0
    for ic, size in attractor5.max_H.items():
        assert size < best.bound_H, ic
        assert size < shifted.bound_H, ic


def test_key_inequality_along_trajectory(pm, shifted):
    tr = lyapunov_along(PAPER, pm, shifted.certificate, ic="large", t_end=120.0)
    assert tr.V[0] > tr.v_max  # starts outside the certified level set
    assert tr.residual < 1e-3  # dV/dt + tau0 (V - V_max) <= 0 up to discretisation
    assert tr.V[-1] < tr.v_max  # and enters it
    inside = tr.V <= tr.v_max
    assert np.all(tr.H[inside] <= shifted.bound_H)


@pytest.mark.parametrize("omega0", [3.0, 12.0, 25.0])
def test_bound_above_attractor_sweep(omega0):
    point = OperatingPoint(omega0=omega0)
    b = bound_shifted(3, point, fractions=(0.97,))
    assert b.verdict == "feasible"
    att = simulated_attractor(point, t_end=200.0, ics=("rest", "perturbed", "large"))
    assert att.worst < b.bound_H


def test_friction_facts_hold_along_simulation(pm):
    opts = ModeOptions(shift=True, lure=True)
    for ic in ("rest", "large"):
        worst = mode_facts_along(PAPER, pm, opts, ic=ic, t_end=100.0)
        assert max(worst.values()) < 1e-9, worst


def test_potential_and_its_affine_bounds(pm):
    from scipy.integrate import quad

    from drilltutor.friction import T_nl

    fr = pm.m.params.friction
    for z in (-7.0, -5.0, -2.0, 0.0, 3.0, 11.0):
        ref = quad(lambda s: float(T_nl(s + pm.omega0, friction=fr)) - pm.T0, 0.0, z,
                   points=[-5.0])[0]
        assert float(potential(pm, z)) == pytest.approx(ref, rel=1e-7, abs=1e-6)
    z = np.linspace(-30.0, 40.0, 2001)
    phi = potential(pm, z)
    theta = z + pm.omega0
    phi_s = float(potential(pm, -pm.omega0))
    ts = fr.T_sb * fr.mu_sb
    assert np.all(phi[theta > 0] <= 1e-9)  # tangent at z1~ = 0
    back = theta < 0
    assert np.all(phi[back] <= phi_s - (ts + pm.T0) * theta[back] + 1e-9)
    f_lo = fr.T_sb * fr.mu_cb - pm.T0
    assert np.all(phi >= phi_s + f_lo * np.maximum(z, 0.0) - 1e-9)


def test_regions_cover_the_modes(pm):
    names = [r.name for r in mode_regions(pm, ModeOptions())]
    assert len(names) == 3 and any("stuck" in n for n in names)


def test_best_bound_dict_and_bad_input():
    with pytest.raises(ParameterError):
        best_bound(-1, PAPER)
    with pytest.raises(ParameterTypeError):
        best_bound(1, (5.0, 1e-3, 10.0))
    with pytest.raises(ParameterError):
        best_bound(1, OperatingPoint(ki=0.0))
    b = best_bound(1, PAPER)
    d = b.as_dict()
    for key in ("bound_H", "verdict", "method", "margins"):
        assert key in d
    if d["verdict"] == "feasible":
        assert math.isfinite(d["bound_H"]) and min(d["margins"].values()) > 0
    else:
        assert d["bound_H"] == math.inf


def test_compare_methods_table():
    t = compare_methods(1, PAPER, methods=("stick", "shifted"), t_end=0.0)
    assert [r.method for r in t.rows] == ["stick", "shifted"]
    assert all(math.isnan(r.ratio) for r in t.rows)
    assert "bound_H" in t.text()
    assert t.best() is not None
