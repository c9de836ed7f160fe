"""Chapter 6's explorer: projection and Bessel gap as the library computes them."""

import numpy as np
import pytest

from drilltutor.errors import DrilltutorError
from drilltutor.explorers import legendre_explorer
from drilltutor.explorers._legendre import N_LIVE_MAX, ROUNDING
from drilltutor.legendre import shifted_legendre_all
from drilltutor.legendre.verify import TEST_FUNCTIONS, bessel_gaps, legendre_coefficients_numeric


@pytest.fixture(scope="module")
def ex():
    return legendre_explorer()


def test_default_frame_is_finite_and_matches_the_library(ex):
    r = ex.respond()
    assert r.values == {"name": "step", "N": 5}
    f_tr, proj_tr, gap_tr, mark_tr = r.frame["data"]
    assert np.isfinite(np.asarray(f_tr["y"], float)).all()
    assert np.isfinite(np.asarray(proj_tr["y"], float)).all()
    gaps = bessel_gaps(TEST_FUNCTIONS["step"], N_LIVE_MAX)
    assert mark_tr["y"][0] == pytest.approx(gaps[5], rel=1e-3)
    assert f"{gaps[5]:.3g}" in r.frame["summary"]
    # the projection is the library's sum of (2k+1) X_k L_k
    X, _ = legendre_coefficients_numeric(5, TEST_FUNCTIONS["step"])
    xs = np.asarray(proj_tr["x"], float)
    k = np.arange(6)
    want = ((2 * k + 1) * X) @ shifted_legendre_all(5, xs)
    assert np.asarray(proj_tr["y"], float) == pytest.approx(want, abs=1e-3)


def test_gap_decreases_and_rounding_is_left_out(ex):
    r = ex.respond(name="exp", N=30)
    gaps = np.array([np.nan if v is None else v for v in r.frame["data"][2]["y"]])
    shown = gaps[np.isfinite(gaps)]
    assert shown.size >= 3 and np.all(np.diff(shown) <= 0)
    assert np.isnan(gaps[30])  # e^x is exact to rounding long before N = 30
    assert "rounding level" in r.frame["summary"]
    assert r.frame["data"][3]["y"] == [None]


def test_off_grid_order_answers_and_polynomial_is_exact(ex):
    r = ex.respond(name="x^3", N=7)  # 7 is not on the grid
    assert "rounding level" in r.frame["summary"]
    r2 = ex.respond(name="x^3", N=2)
    assert r2.frame["data"][3]["y"][0] > ROUNDING


def test_log_ticks_are_powers_of_ten(ex):
    y2 = ex.layout["yaxis2"]
    assert y2["type"] == "log"
    assert all(np.log10(v) == round(np.log10(v)) for v in y2["tickvals"])
    assert all("e" not in t for t in y2["ticktext"])
    assert len(y2["tickvals"]) <= 6


def test_bad_values_are_refused(ex):
    with pytest.raises(DrilltutorError):
        ex.respond(name="nope")
    with pytest.raises(DrilltutorError):
        ex.respond(N="five")
    with pytest.raises(DrilltutorError):
        legendre_explorer(names=("nope",))
    with pytest.raises(DrilltutorError):
        legendre_explorer(points=3)
