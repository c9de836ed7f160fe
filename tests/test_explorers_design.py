"""Chapter 10's explorer: Theorem 2's bound, the critical speed and the attractor, per gain."""

from __future__ import annotations

import math

import numpy as np
import pytest

from drilltutor import DrilltutorError, Filippov, Gains, OperatingPoint, SaveAt, hopf, simulate
from drilltutor import practical as pr
from drilltutor.explorers import design_explorer
from drilltutor.explorers._design import DESIGN_OPTIONS


@pytest.fixture(scope="module")
def ex():
    return design_explorer(t_end=60.0)


def test_default_frame_states_the_library_bound_and_critical_speed(ex):
    r = ex.respond()
    norm = np.array([np.nan if v is None else v for v in r.frame["data"][0]["y"]], dtype=float)
    assert np.isfinite(norm).all() and norm.min() >= 0
    b = pr.practical_bound(3, OperatingPoint(5.0, 1e-3, 10.0), options=DESIGN_OPTIONS)
    assert b.verdict == "feasible"
    assert r.frame["data"][1]["y"] == [pytest.approx(b.X_bound, rel=1e-3)] * 2
    crit = hopf.critical_omega0(Gains(1e-3, 10.0))
    summary = r.frame["summary"]
    assert f"X<sub>bound</sub> = {b.X_bound:.4g}" in summary
    assert f"{crit.omega0_critical:.2f}" in summary and "lies below it" in summary
    run = simulate(OperatingPoint(5.0, 1e-3, 10.0), ic="rest", scheme=Filippov(cells=80),
                   t_end=60.0,
                   save=SaveAt(every=6))
    att = pr.attractor(run)["max_H"]
    assert f"simulated {att:.3g}" in summary and b.X_bound > att  # the bound holds


def test_off_grid_gains_answer(ex):
    r = ex.respond(kp=1.7e-3, ki=3.3)
    assert not r.cached and "certified X<sub>bound</sub>" in r.frame["summary"]
    bound = r.frame["data"][1]["y"][0]
    assert math.isfinite(bound) and bound > 0


@pytest.mark.parametrize("bad", [{"kp": math.inf}, {"ki": "ten"}, {"omega0": 5.0}])
def test_bad_values_are_refused(ex, bad):
    with pytest.raises(DrilltutorError):
        ex.respond(**bad)
