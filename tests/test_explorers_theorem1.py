"""Chapter 7's explorer: the frame states what the library decides for that state."""

import math

import numpy as np
import pytest

from drilltutor import Gains, mu_max, normalize
from drilltutor import spectrum as sp
from drilltutor import theorem1 as t1
from drilltutor.errors import DrilltutorError
from drilltutor.explorers import theorem1_explorer
from drilltutor.explorers._theorem1 import LIVE_TOL


@pytest.fixture(scope="module")
def ex():
    return theorem1_explorer(N=(0, 1), kp=(1e-3,), ki=(10.0,))


def _bars(r):
    return r.frame["data"][0]["y"]


def test_default_frame_matches_the_library(ex):
    r = ex.respond()
    assert r.values == {"N": 3, "kp": 1e-3, "ki": 10.0}
    cert, mm, exact = _bars(r)
    assert all(math.isfinite(v) for v in (cert, mm, exact))
    p = normalize()
    assert mm == pytest.approx(mu_max(Gains(kp=1e-3), params=p), rel=1e-3)
    assert exact == pytest.approx(sp.true_decay_rate(Gains(1e-3, 10.0), params=p), rel=1e-3)
    width = LIVE_TOL * min(mm, exact)
    direct = t1.decay_rate(3, Gains(1e-3, 10.0), tol=width, cap=min(mm, exact), params=p)
    assert direct.certified
    # the same library search, the same certified rate (to the search's tolerance)
    assert cert == pytest.approx(direct.mu, abs=width)
    # a certified rate never exceeds the exact rate nor mu_max
    assert 0 < cert <= min(mm, exact)
    assert "feasible" in r.frame["summary"]
    assert f"{direct.mu:.3g}" in r.frame["summary"]


def test_off_grid_state_answers(ex):
    r = ex.respond(N=1, kp=2.3e-3, ki=7.7)
    assert not r.cached and r.seconds > 0
    cert, mm, exact = _bars(r)
    assert 0 < cert <= min(mm, exact)
    assert "N = 1" in r.frame["summary"]


def test_unstable_gains_are_not_certified(ex):
    # a large integral gain with a tiny kp: the exact spectrum says unstable here
    kp, ki = 1e-4, 200.0
    exact = sp.true_decay_rate(Gains(kp, ki), params=normalize())
    r = ex.respond(N=0, kp=kp, ki=ki)
    cert = _bars(r)[0]
    if exact < 0:
        assert cert == 0.0
        assert "unstable" in r.frame["summary"]
    verdict = t1.stability(0, Gains(kp, ki)).verdict
    assert verdict in r.frame["summary"]


@pytest.mark.parametrize("bad", [{"N": "three"}, {"kp": float("nan")}, {"nope": 1}])
def test_bad_values_are_refused(ex, bad):
    with pytest.raises(DrilltutorError):
        ex.respond(**bad)


def test_bad_tolerance_is_refused():
    with pytest.raises(DrilltutorError):
        theorem1_explorer(tol=1.5)
    with pytest.raises(DrilltutorError):
        theorem1_explorer(tol=-1.0)


def test_sliders_clip_to_their_range(ex):
    r = ex.respond(N=9, kp=1e-3, ki=10.0)
    assert r.values["N"] == 5
    assert np.isfinite(_bars(r)).all()
