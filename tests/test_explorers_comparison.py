"""Chapter 4's explorer: Bode frames from the library, the first resonance, bad values."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from drilltutor import normalize
from drilltutor.errors import DrilltutorError
from drilltutor.explorers import bode_explorer
from drilltutor.frequency import bode_models, resonances
from drilltutor.parameters import PhysicalParameters


@pytest.fixture(scope="module")
def ex():
    return bode_explorer(gamma_t=(0.27,), n_omega=20001, every=10)


def _first(gamma_t, model, n=20001):
    w = np.logspace(-2, 2, n)
    d = bode_models(w, params=normalize(replace(PhysicalParameters(), gamma_t=gamma_t)))[model]
    return resonances(d)


def test_default_frame_is_finite_and_states_the_library_resonance(ex):
    r = ex.respond()
    mag = np.array(r.frame["data"][0]["y"], dtype=float)
    assert mag.size == 2001 and np.all(np.isfinite(mag))
    peaks = _first(0.27, "DPM")
    assert peaks.size >= 2
    assert f"first resonances {peaks[0]:.3f}, {peaks[1]:.3f}" in r.frame["summary"]
    assert np.allclose(np.array(r.frame["data"][1]["x"], dtype=float), peaks, rtol=1e-3)


def test_off_grid_damping_and_other_models_answer(ex):
    r = ex.respond(gamma_t=0.83)
    assert not r.cached
    assert f"{_first(0.83, 'DPM')[0]:.3f}" in r.frame["summary"]
    # more damping lowers the first peak of the distributed model
    hi = np.array(r.frame["data"][1]["y"], dtype=float)[0]
    lo = np.array(ex.respond(gamma_t=0.1).frame["data"][1]["y"], dtype=float)[0]
    assert hi < lo
    for model in ("LPM", "LPM2"):
        f = ex.respond(model=model, gamma_t=0.83).frame
        assert np.all(np.isfinite(np.array(f["data"][0]["y"], dtype=float)))
        peaks = _first(0.83, model)
        want = f"{peaks[0]:.3f}" if peaks.size else "no resonance peak"
        assert want in f["summary"] and "only the distributed model" in f["summary"]


@pytest.mark.parametrize("bad", [{"model": "FEM"}, {"gamma_t": float("nan")},
                                 {"gamma_t": "high"}, {"zeta": 1.0}])
def test_bad_value_is_refused(ex, bad):
    with pytest.raises(DrilltutorError):
        ex.respond(**bad)
