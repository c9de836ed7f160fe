"""Chapter 2's explorer: frames from the lumped simulation, its verdicts, bad values."""

from __future__ import annotations

import numpy as np
import pytest

from drilltutor.errors import DrilltutorError
from drilltutor.explorers import lumped_explorer
from drilltutor.lumped import physical_gains, simulate_lumped_fixed, stability_margin
from drilltutor.operating import OperatingPoint


@pytest.fixture(scope="module")
def ex():
    return lumped_explorer(omega0=(5.0, 20.0), kp=(1e-3,), ki=(10.0,), t_end=30.0)


def test_default_frame_is_finite_and_from_the_library(ex):
    r = ex.respond()
    assert r.values == {"omega0": 5.0, "kp": 1e-3, "ki": 10.0}
    bit, top = r.frame["data"][0], r.frame["data"][1]
    assert np.all(np.isfinite(bit["y"])) and np.all(np.isfinite(top["y"]))
    ref = simulate_lumped_fixed(OperatingPoint(5.0), t_end=30.0, n_out=601)
    # the frame stores 4 significant digits
    assert np.allclose(bit["y"], ref.z1, rtol=1e-3, atol=1e-6)
    assert np.allclose(top["y"], ref.omega_r, rtol=1e-3)
    s = ref.limit_cycle_stats()
    summary = r.frame["summary"]
    assert "linearly stable" in summary and "stick-slip" in summary
    assert f"stuck {100 * s.stuck_fraction:.0f} %" in summary
    assert f"{s.frequency:.3f} Hz" in summary


def test_quiet_state_and_unstable_linearisation(ex):
    quiet = ex.respond(omega0=20.0).frame["summary"]
    assert "no stick phase" in quiet and "linearly stable" in quiet
    low = ex.respond(omega0=2.0).frame["summary"]  # below the critical set point
    assert stability_margin(physical_gains(), 2.0) > 0
    assert "linearly unstable" in low and "stick-slip" in low


def test_off_grid_values_answer(ex):
    r = ex.respond(omega0=7.3, kp=2.2e-3, ki=33.0)
    assert not r.cached and r.frame["title"].startswith("Ω<sub>0</sub> = 7.3")
    assert np.all(np.isfinite(r.frame["data"][0]["y"]))
    assert ex.respond(omega0=7.3, kp=2.2e-3, ki=33.0).cached


@pytest.mark.parametrize("bad", [{"omega0": float("nan")}, {"kp": "x"}, {"speed": 3.0}])
def test_bad_value_is_refused(ex, bad):
    with pytest.raises(DrilltutorError):
        ex.respond(**bad)
