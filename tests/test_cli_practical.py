"""Tests for ``drilltutor bound`` (drilltutor.cli.practical)."""

from __future__ import annotations

import json

import pytest

from drilltutor.cli import main


def test_bound_json(capsys):
    assert main(["bound", "--N", "1", "--tau0", "0.006", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["verdict"] == "feasible"
    assert out["tau0"] == pytest.approx(0.006)
    assert out["X_bound"] > 0 and out["X_bound"] == pytest.approx(out["x_bound_z1"])
    assert out["x_bound_H"] >= out["x_bound_z1"]
    assert all(v > 0 for v in out["margins"].values())
    assert out["paper_says_X_bound"] == 28.0


def test_bound_table_rigorous(capsys):
    assert main(["bound", "--N", "1", "--tau0", "0.006", "--form", "rigorous",
                 "--which-eps", "eps1", "--sectors", "stick"]) == 0
    text = capsys.readouterr().out
    assert "X_bound" in text and "rigorous" in text and "||X~||_H" in text


def test_bound_infeasible_is_reported_not_raised(capsys):
    assert main(["bound", "--N", "1", "--ki", "1e4", "--tau0", "1e-3", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["verdict"] in ("infeasible", "inconclusive")
    assert out["X_bound"] is None  # inf -> null in JSON


@pytest.mark.parametrize("argv, word", [
    (["bound", "--N", "-1"], "N"),
    (["bound", "--ki", "0"], "ki"),
    (["bound", "--tau0", "-0.1"], "tau0"),
    (["bound", "--omega0", "-5"], "omega0"),
])
def test_bound_bad_arguments(argv, word, capsys):
    assert main(argv) == 2
    err = capsys.readouterr().err
    assert word in err and "Traceback" not in err
