"""Meta-test: every public callable, called with wrong types, absurd sizes and non-finite
numbers generated from its signature (``tests/bad_calls.py``), refuses with a
DrilltutorError (or accepts the value) within a second of CPU time; no exception leaks from
deep inside and no call runs on (issue 20, item 6).  No list of known leaks: a new leak, or a
call that works for more than a second on a bad value, fails the test.

``python tests/bad_calls.py --list`` prints the counts per outcome and the failing calls.
"""

from __future__ import annotations

import importlib.util
import time
from pathlib import Path

import numpy as np
import pytest

_spec = importlib.util.spec_from_file_location(
    "bad_calls", Path(__file__).with_name("bad_calls.py"))
bad_calls = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(bad_calls)


@pytest.fixture(scope="module")
def outcomes():
    return bad_calls.classify()


@pytest.mark.slow
def test_the_generator_covers_the_api(outcomes):
    names = {label.split("(")[0] for label, _, _ in outcomes}
    assert len(outcomes) > 2000 and len(names) > 30
    assert set(bad_calls.BAD_VALUES) == {"str", "object", "list", "huge", "-huge", "bigint",
                                         "nan", "inf"}


@pytest.mark.slow
def test_no_bad_call_leaks_or_runs_on(outcomes):
    bad = [(label, o) for label, o, _ in outcomes if o.startswith("leak") or o == "timeout"]
    assert bad == []


@pytest.mark.slow
def test_refusals_dominate(outcomes):
    refused = sum(o == "DrilltutorError" for _, o, _ in outcomes)
    assert refused >= 0.75 * len(outcomes)


# ------------------------------------------------------------------ whole-call estimates
def _refused_fast(call, *words):
    """``call`` raises ResourceLimitError naming ``words`` after < 1 s of CPU time."""
    from drilltutor.errors import ResourceLimitError

    t = time.process_time()
    with pytest.raises(ResourceLimitError) as exc:
        call()
    assert time.process_time() - t < 1.0
    for w in words:
        assert w in str(exc.value), str(exc.value)
    assert "\n" not in str(exc.value)


def test_bound_curve_is_estimated_as_a_whole():
    from drilltutor import Limits, bound_curve

    small = Limits(seconds=60.0)
    _refused_fast(lambda: bound_curve(5, parameter="ki",
                                      values=np.geomspace(1, 100, 400).tolist(),
                                      progress=False, limits=small), "bound_curve", "400")
    _refused_fast(lambda: bound_curve(parameter="N", values=list(range(40)),
                                      progress=False),
                  "bound_curve (N: 40 values)")


def test_sweep_omega0_is_estimated_as_a_whole():
    from drilltutor import Limits, SweepOptions, sweep_omega0

    _refused_fast(lambda: sweep_omega0(np.linspace(1, 10, 10**6)), "sweep_omega0", "1000000")
    _refused_fast(lambda: sweep_omega0([2.0, 5.0], options=SweepOptions(t_end=1e5),
                                       limits=Limits(seconds=10.0)), "sweep_omega0")


def test_critical_map_is_estimated_as_a_whole():
    from drilltutor.hopf import critical_map

    _refused_fast(lambda: critical_map(np.linspace(0, 0.02, 60), np.geomspace(1, 100, 60),
                                       progress=False), "critical_map (60 x 60 cells)")


def test_analyze_is_estimated_as_a_whole():
    from drilltutor.analyze import AnalyzeOptions, analyze

    _refused_fast(lambda: analyze("paper", np.linspace(2, 12, 200).tolist(),
                                  options=AnalyzeOptions(N=5, bound="best")),
                  "analyze paper (200 set points")
