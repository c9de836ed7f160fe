"""Tests of the ``stability``, ``decay-rate`` and ``spectrum`` subcommands."""

from __future__ import annotations

import json

import pytest

from drilltutor.cli import main


def _json(capsys, argv):
    assert main(argv + ["--json"]) == 0
    return json.loads(capsys.readouterr().out)


def test_stability_json(capsys):
    out = _json(capsys, ["stability", "--N", "2", "--kp", "1e-3", "--ki", "10"])
    assert out["verdict"] == "feasible"
    assert out["margins"]["theta"] < 0


def test_stability_infeasible_mu(capsys):
    out = _json(capsys, ["stability", "--N", "1", "--mu", "0.05", "--form", "printed"])
    assert out["verdict"] == "infeasible" and out["form"] == "printed"


def test_decay_rate_json(capsys):
    out = _json(capsys, ["decay-rate", "--N", "1", "--tol", "1e-6", "--cap", "mu_max"])
    assert out["certified"] and 0 < out["mu"] < out["mu_max"]
    lo, hi = out["bracket"]
    assert hi - lo <= 1e-6


def test_spectrum_json_and_table(capsys):
    out = _json(capsys, ["spectrum", "--count", "3", "--im-max", "30"])
    assert len(out["roots"]) == 3 and out["complete"]
    assert out["decay_rate"] == pytest.approx(-out["roots"][0][0])
    assert main(["spectrum", "--count", "2", "--im-max", "30"]) == 0
    assert "true decay rate" in capsys.readouterr().out


@pytest.mark.parametrize(
    "argv",
    [["stability", "--N", "-1"], ["stability", "--ki", "0"], ["spectrum", "--count", "0"],
     ["decay-rate", "--N", "1", "--tol", "-1"], ["stability", "--mu", "-1"]],
)
def test_bad_arguments_exit_2(capsys, argv):
    assert main(argv) == 2
    err = capsys.readouterr().err
    assert "error" in err and len(err.strip().splitlines()) == 1
