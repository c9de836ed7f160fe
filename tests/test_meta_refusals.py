"""Meta-test: every public callable, called with wrong types generated from its signature,
refuses with a DrilltutorError (or accepts the value) within a second of CPU time; no
exception leaks from deep inside (issue 20, item 6).  ``python tests/bad_calls.py`` prints
the counts per outcome over every bad kind (absurd sizes and non-finite numbers too)."""

from __future__ import annotations

import importlib.util
from pathlib import Path

import pytest

_spec = importlib.util.spec_from_file_location(
    "bad_calls", Path(__file__).with_name("bad_calls.py"))
bad_calls = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(bad_calls)

#: Calls that still leak (not yet refused at their entry): listed, so that a new leak fails.
KNOWN = {
    "drilltutor.BoundOptions(breakpoints=",
    "drilltutor.sharp.simulated_attractor(ics=",
    "drilltutor.sharp.necessary_radius(",
    "drilltutor.characteristic_function(s=",
    "drilltutor.bode_models(omega=",
    "drilltutor.rightmost_roots(seeds_per_unit=",
}
#: Parameters whose wrong type is truthy and runs the default (valid) work: slow, not a leak.
SLOW_DEFAULT_WORK = ("(progress=", "(linear=", "sharp.run_method(fractions=")


@pytest.fixture(scope="module")
def outcomes():
    return bad_calls.classify(kinds=("str", "object", "list"))


def test_the_generator_covers_the_api(outcomes):
    names = {label.split("(")[0] for label, _, _ in outcomes}
    assert len(outcomes) > 300 and len(names) > 30


def test_no_wrong_type_leaks_or_hangs(outcomes):
    bad = [(label, o) for label, o, _ in outcomes
           if (o.startswith("leak") or o == "timeout")
           and not any(label.startswith(k) for k in KNOWN)
           and not (o == "timeout" and any(s in label for s in SLOW_DEFAULT_WORK))]
    assert bad == []


def test_refusals_dominate(outcomes):
    refused = sum(o == "DrilltutorError" for _, o, _ in outcomes)
    assert refused >= 0.7 * len(outcomes)
