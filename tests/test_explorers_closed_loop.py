"""Chapter 5's explorer: roots of the linearised loop, its verdicts, bad values."""

from __future__ import annotations

import math

import numpy as np
import pytest

from drilltutor import Gains
from drilltutor.errors import DrilltutorError
from drilltutor.explorers import closed_loop_explorer
from drilltutor.hopf import friction_slope
from drilltutor.parameters import delay_robust, kp_delay_bound
from drilltutor.spectrum import characteristic_function, find_roots, rightmost_roots


@pytest.fixture(scope="module")
def ex():
    return closed_loop_explorer(omega0=(5.0, 20.0), kp=(1e-3,), ki=(10.0,), delay=(0.0,))


def test_default_frame_is_finite_and_from_the_library(ex):
    r = ex.respond()
    assert r.values == {"omega0": 5.0, "kp": 1e-3, "ki": 10.0, "delay": 0.0}
    pts = r.frame["data"][0]
    assert len(pts["x"]) > 0 and np.all(np.isfinite(pts["x"])) and np.all(np.isfinite(pts["y"]))
    ref = rightmost_roots(Gains(1e-3, 10.0), re_min=-0.6, re_max=1.0, im_max=20.0,
                          seeds_per_unit=1.0, friction_slope=friction_slope(5.0))
    assert ref.complete
    top = -ref.decay_rate
    word = "unstable" if top >= 0 else "stable"
    summary = r.frame["summary"]
    assert summary.startswith(f"<b>{word}</b>") and f"{abs(top):.3g} 1/s" in summary
    assert delay_robust(Gains(kp=1e-3)) and "robust to small delays" in summary
    assert np.isclose(max(pts["x"]), top, atol=1e-3)


def test_high_set_point_is_stable_and_big_kp_is_not_delay_robust(ex):
    ref = rightmost_roots(Gains(3e-3, 10.0), re_min=-0.6, re_max=1.0, im_max=20.0,
                          seeds_per_unit=1.0, friction_slope=friction_slope(20.0))
    s = ex.respond(omega0=20.0, kp=3e-3).frame["summary"]
    assert ref.decay_rate > 0 and s.startswith("<b>stable</b>")
    assert 3e-3 > kp_delay_bound() and "destabilises" in s


def test_delayed_state_matches_a_direct_root_search(ex):
    h, om = 0.1, 3.3
    r = ex.respond(omega0=om, delay=h)
    assert not r.cached

    def f(z):
        return characteristic_function(Gains(1e-3, 10.0), z, delay=h,
                                       friction_slope=friction_slope(om))
    roots = np.concatenate([find_roots(f, b, seeds_per_unit=1.0) for b in
                            [(-0.6, 1.0, 0.0, 20.0),
                             (-0.6, 1.0, 0.5 * math.pi / h, 1.5 * math.pi / h)]])
    top = float(np.max(roots.real))
    word = "unstable" if top >= 0 else "stable"
    assert r.frame["summary"].startswith(f"<b>{word}</b>")
    assert f"{abs(top):.3g} 1/s (delay 100 ms)" in r.frame["summary"]


def test_off_grid_values_answer(ex):
    r = ex.respond(omega0=7.3, kp=2.2e-3, ki=33.0)
    assert not r.cached and r.frame["title"].startswith("Ω<sub>0</sub> = 7.3")
    assert np.all(np.isfinite(r.frame["data"][0]["x"]))
    assert ex.respond(omega0=7.3, kp=2.2e-3, ki=33.0).cached


@pytest.mark.parametrize("bad", [{"omega0": float("nan")}, {"kp": "x"}, {"delay": float("inf")},
                                 {"speed": 3.0}])
def test_bad_values_are_refused(ex, bad):
    with pytest.raises(DrilltutorError):
        ex.respond(**bad)
