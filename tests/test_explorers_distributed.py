"""Chapter 3's explorer: frames from the distributed simulation, its summary, bad values."""

from __future__ import annotations

import numpy as np
import pytest

from drilltutor import Filippov, OperatingPoint, SaveAt, TorsionalModel, normalize, simulate
from drilltutor.errors import DrilltutorError
from drilltutor.explorers import distributed_explorer


@pytest.fixture(scope="module")
def ex():
    return distributed_explorer(omega0=(5.0,), cells=(40,), t_end=20.0)


def test_default_frame_is_the_library_run(ex):
    r = ex.respond(cells=40)
    bit = np.array(r.frame["data"][0]["y"], dtype=float)
    assert np.all(np.isfinite(bit))
    ref = simulate(OperatingPoint(5.0), ic="rest", model=TorsionalModel(normalize()),
                   scheme=Filippov(cells=40, backend="auto"), t_end=20.0, save=SaveAt(every=4))
    assert np.allclose(bit, ref.z1, rtol=1e-3, atol=1e-6)
    s = ref.limit_cycle_stats()
    assert f"stuck {100 * s.stuck_fraction:.0f} %" in r.frame["summary"]
    assert "40 cells" in r.frame["summary"]


def test_off_grid_values_and_the_other_scheme_answer(ex):
    r = ex.respond(omega0=7.3, cells=57, scheme="first-order")
    assert not r.cached and "57 cells" in r.frame["summary"]
    assert np.all(np.isfinite(np.array(r.frame["data"][1]["y"], dtype=float)))


@pytest.mark.parametrize("bad", [{"scheme": "euler"}, {"omega0": float("nan")}, {"n": 3}])
def test_bad_value_is_refused(ex, bad):
    with pytest.raises(DrilltutorError):
        ex.respond(**bad)
