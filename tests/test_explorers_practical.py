"""Chapter 9's explorer: the certified bound against the simulated attractor."""

import math

import numpy as np
import pytest

from drilltutor import OperatingPoint, mu_max, normalize
from drilltutor.errors import DrilltutorError
from drilltutor.explorers import practical_explorer
from drilltutor.explorers._practical import LIVE_TAU0_FRACTIONS, live_bound
from drilltutor.practical import STICK_VALID, practical_bound


@pytest.fixture(scope="module")
def ex():
    return practical_explorer(N=(2,), omega0=(5.0,), t_end=60.0)


def _direct_stick(N, point):
    """The first certified bound of the coarse tau0 search, by direct library calls."""
    cap = 2.0 * mu_max(point, params=normalize())
    for f in LIVE_TAU0_FRACTIONS:
        b = practical_bound(N, point, options=STICK_VALID.replace(tau0=f * cap))
        if b.verdict == "feasible":
            return b
    return None


def test_default_frame_is_finite_and_states_the_library_bound(ex):
    r = ex.respond(N=2, omega0=5.0, kp=1e-3, ki=10.0, method="stick")
    dist, bound, att = r.frame["data"]
    assert np.all(np.isfinite(dist["y"])) and len(dist["y"]) > 10
    b = _direct_stick(2, OperatingPoint(5.0, 1e-3, 10.0))
    assert b is not None and math.isfinite(b.X_bound)
    assert bound["y"][0] == pytest.approx(b.X_bound, rel=1e-3)  # frames carry 4 digits
    assert f"{b.X_bound:.4g}" in r.frame["summary"]
    # the bound contains the simulated attractor (a bug otherwise)
    assert att["y"][0] < bound["y"][0]


def test_off_grid_values_answer(ex):
    r = ex.respond(N=1, omega0=6.3, kp=1.3e-3, ki=12.0, method="stick")
    bound, verdict, _ = live_bound(1, OperatingPoint(6.3, 1.3e-3, 12.0), "stick")
    assert verdict in r.frame["summary"] or f"{bound:.4g}" in r.frame["summary"]
    assert np.all(np.isfinite(r.frame["data"][0]["y"]))


def test_no_certificate_is_said_not_drawn(ex):
    r = ex.respond(N=0, omega0=5.0, kp=1e-3, ki=10.0, method="stick")
    bound, verdict, _ = live_bound(0, OperatingPoint(5.0, 1e-3, 10.0), "stick")
    if math.isfinite(bound):
        pytest.skip("N = 0 certified here")
    assert "no certificate" in r.frame["summary"] and verdict in r.frame["summary"]
    assert all(v is None or not math.isfinite(v) for v in r.frame["data"][1]["y"])


@pytest.mark.parametrize("bad", [{"method": "magic"}, {"omega0": float("nan")}, {"N": "five"}])
def test_bad_value_is_refused(ex, bad):
    values = {"N": 2, "omega0": 5.0, "kp": 1e-3, "ki": 10.0, "method": "stick", **bad}
    with pytest.raises(DrilltutorError):
        ex.respond(**values)
