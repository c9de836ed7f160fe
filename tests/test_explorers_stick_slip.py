"""Chapter 8's explorer: one Filippov run per state, its statistics as the library gives them."""

from __future__ import annotations

import math

import numpy as np
import pytest

from drilltutor import DrilltutorError, Filippov, OperatingPoint, Perturbed, SaveAt, simulate
from drilltutor.explorers import stick_slip_explorer


@pytest.fixture(scope="module")
def ex():
    return stick_slip_explorer(t_end=60.0)


def _finite(values) -> np.ndarray:
    return np.array([np.nan if v is None else v for v in values], dtype=float)


def test_default_frame_is_finite_and_states_the_library_cycle(ex):
    r = ex.respond()
    assert r.values == {"omega0": 5.0, "kp": 1e-3, "ki": 10.0, "amplitude": 0.1}
    z1 = _finite(r.frame["data"][0]["y"])
    portrait = r.frame["data"][3]
    assert np.isfinite(z1).all() and np.isfinite(_finite(portrait["x"])).all()
    assert np.isfinite(_finite(portrait["y"])).all()
    direct = simulate(OperatingPoint(5.0, 1e-3, 10.0), ic=Perturbed(0.1), scheme=Filippov(cells=80),
                      t_end=60.0, save=SaveAt(every=6)).limit_cycle_stats()
    summary = r.frame["summary"]
    assert summary.startswith("stick-slip")  # the paper's point: below the critical speed
    assert f"{direct.frequency:.3f} Hz" in summary
    assert f"stuck {100 * direct.stuck_fraction:.0f} %" in summary
    assert direct.stuck_fraction > 0.3


def test_off_grid_values_answer_and_return_above_the_critical_speed(ex):
    r = ex.respond(omega0=12.3, kp=1.3e-3, ki=7.7, amplitude=0.05)
    assert not r.cached and r.frame["summary"].startswith("returns to the equilibrium")
    s = simulate(OperatingPoint(12.3, 1.3e-3, 7.7), ic=Perturbed(0.05), t_end=60.0,
                 save=SaveAt(every=6)).limit_cycle_stats()
    assert s.stuck_fraction == 0.0 and f"{s.max_dev:.3g} rad/s" in r.frame["summary"]


@pytest.mark.parametrize("bad", [{"omega0": math.nan}, {"kp": "fast"}, {"A": 0.3}])
def test_bad_values_are_refused(ex, bad):
    with pytest.raises(DrilltutorError):
        ex.respond(**bad)


def test_grid_is_a_few_dozen_states():
    assert 10 <= stick_slip_explorer().grid_size() <= 40
