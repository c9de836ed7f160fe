"""The command line: negative numbers in any spelling, conflicting flags refused, whole-call
work estimates refused before any work (issue 20, items 3 and 7)."""

from __future__ import annotations

import json
import time

import pytest

from drilltutor.cli import join_negative_values, main


@pytest.mark.parametrize("value", ["-1e-3", "-1E-3", "-.5", "-1.", "-2", "-inf", "-1e+2"])
def test_negative_values_are_joined(value):
    assert join_negative_values(["simulate", "--ki", value]) == ["simulate", f"--ki={value}"]


def test_options_and_positionals_are_left_alone():
    argv = ["bound", "--best", "--N", "3", "--json", "-h", "--", "x"]
    assert join_negative_values(argv) == argv


def test_negative_ki_in_scientific_notation_is_a_value(capsys):
    assert main(["simulate", "--ki", "-1e-3", "--t-end", "0.5", "--cells", "10",
                 "--json"]) == 0
    assert json.loads(capsys.readouterr().out)["ki"] == -1e-3


@pytest.mark.parametrize("extra,named", [
    (["--tau0", "0.01"], "--tau0"),
    (["--form", "printed"], "--form"),
    (["--sectors", "stick"], "--sectors"),
    (["--form", "rigorous", "--search", "optimal"], "--form, --search"),
])
def test_best_refuses_the_procedure_flags(capsys, extra, named):
    assert main(["bound", "--best", "--N", "1", *extra]) == 2
    err = capsys.readouterr().err.strip()
    assert "\n" not in err and "--best" in err and named in err


def test_bound_on_an_unstable_loop_refuses_before_any_solve(capsys, monkeypatch):
    import drilltutor.practical as practical

    def boom(*a, **k):  # pragma: no cover - must not be reached
        raise AssertionError("an LMI was solved")

    monkeypatch.setattr(practical, "practical_bound", boom)
    assert main(["bound", "--N", "1", "--ki", "-1e-3"]) == 2
    err = capsys.readouterr().err
    assert "unstable" in err and err.count("\n") == 1


def test_stability_map_is_estimated_as_a_whole(capsys):
    t = time.process_time()
    assert main(["stability-map", "--N", "30", "--grid", "60"]) == 2
    assert time.process_time() - t < 1.0
    err = capsys.readouterr().err
    assert "3600 solves" in err and "over the limit" in err
