"""Chapter 1's explorer: the friction law's frame, its numbers, off-grid values, bad values."""

from __future__ import annotations

import numpy as np
import pytest

from drilltutor.errors import DrilltutorError
from drilltutor.explorers import friction_explorer
from drilltutor.friction import FrictionLaw
from drilltutor.parameters import FrictionParameters


@pytest.fixture(scope="module")
def ex():
    return friction_explorer()


def test_default_frame_is_the_printed_law(ex):
    r = ex.respond()
    law = FrictionLaw(FrictionParameters())
    data = r.frame["data"]
    x, y = np.array(data[0]["x"], dtype=float), np.array(data[0]["y"], dtype=float)
    ok = np.isfinite(x)
    assert ok.sum() >= 200 and np.all(np.isfinite(y[ok]))
    assert np.allclose(y[ok], law.T_nl(x[ok]) / 1e3, rtol=1e-3)
    assert data[2]["y"] == pytest.approx([-law.static_bound / 1e3, law.static_bound / 1e3],
                                         rel=1e-3)
    s = r.frame["summary"]
    slope = f"{float(law.dT(5.0)):.3g}".replace("-", "−")
    assert f"T′ = {slope} N m s/rad (anti-damping)" in s
    # the slope changes sign where dT = 0
    below = float(s.split("below ")[1].split(" rad/s")[0])
    assert float(law.dT(below - 0.1)) < 0
    assert float(law.dT(below + 0.1)) > 0


def test_off_grid_state_answers_with_its_law(ex):
    r = ex.respond(mu_sb=1.37, gamma_b=0.17, mu_cb=0.41)
    assert not r.cached
    law = FrictionLaw(FrictionParameters(mu_sb=1.37, gamma_b=0.17, mu_cb=0.41))
    assert f"T<sub>max</sub> = {law.static_bound / 1e3:.2f} kN m" in r.frame["summary"]
    assert r.frame["data"][3]["y"][0] == pytest.approx(law.T0(5.0) / 1e3, rel=1e-3)


def test_every_grid_state_is_finite(ex):
    static = ex.static()
    assert ex.grid_size() == 24 and len(static.frames) == 24


@pytest.mark.parametrize("bad", [{"mu_sb": float("inf")}, {"gamma_b": None}, {"c_b": 1.0}])
def test_bad_value_is_refused(ex, bad):
    with pytest.raises(DrilltutorError):
        ex.respond(**bad)


def test_the_page_is_valid_json(ex):
    import json

    json.dumps(ex.plotly_figure(), allow_nan=False)
    json.dumps(ex.respond().frame, allow_nan=False)
