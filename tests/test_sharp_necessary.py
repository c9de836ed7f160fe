"""drilltutor.sharp.necessary_radius: the trajectory lower bound sits below the certificates."""

from __future__ import annotations

import math

import pytest

from drilltutor.operating import OperatingPoint
from drilltutor.sharp import bound_shifted, bound_slope, necessary_radius

PAPER = OperatingPoint()
N_TEST = 2
KW = {"t_end": 200.0, "settle": 100.0, "every": 8, "ics": ("rest", "large")}


@pytest.fixture(scope="module")
def shifted():
    return bound_shifted(N_TEST, PAPER, fractions=(0.97,))


def test_lower_bound_below_shifted_certificate(shifted):
    nb = necessary_radius(N_TEST, PAPER, tau0_fraction=0.97, **KW)
    assert nb.status.startswith("optimal")
    assert math.isfinite(nb.rho) and nb.samples > 100
    assert nb.rho <= shifted.bound_H * (1.0 + 1e-3)


def test_lower_bound_below_slope_certificate():
    b = bound_slope(N_TEST, PAPER, fractions=(0.97,))
    nb = necessary_radius(N_TEST, PAPER, tau0_fraction=0.97, poles=(0.05,), **KW)
    assert b.verdict == "feasible" and nb.status.startswith("optimal")
    assert nb.rho <= b.bound_H * (1.0 + 1e-3)


def test_fewer_samples_weaker_bound():
    # subsampling keeps a valid but weaker necessary condition
    fine = necessary_radius(N_TEST, PAPER, **KW)
    coarse = necessary_radius(N_TEST, PAPER, **{**KW, "every": 32})
    assert coarse.rho <= fine.rho * (1.0 + 1e-3)
