"""The ``drilltutor simulate`` subcommand."""

from __future__ import annotations

import json

import pytest

from drilltutor.cli import main
from drilltutor.simulate import simulate


def test_table_output(capsys):
    assert main(["simulate", "--t-end", "30", "--cells", "40"]) == 0
    out = capsys.readouterr().out
    assert "frequency [Hz]" in out and "max |z1 - Omega0|" in out


def test_json_matches_library(capsys):
    argv = ["simulate", "--omega0", "5", "--t-end", "30", "--cells", "40", "--json"]
    assert main(argv) == 0
    data = json.loads(capsys.readouterr().out)
    ref = simulate(omega0=5.0, t_end=30.0, cells=40).limit_cycle_stats()
    assert data["stats"]["max_dev"] == pytest.approx(ref.max_dev, rel=1e-12)
    assert data["stats"]["stuck_fraction"] == pytest.approx(ref.stuck_fraction, rel=1e-12)
    assert data["scheme"] == "filippov" and data["stick_phases"] >= 1


def test_paper_scheme_and_linear(capsys):
    argv = [
        "simulate",
        "--scheme",
        "paper",
        "--dt",
        "0.002",
        "--t-end",
        "5",
        "--cells",
        "40",
        "--ic",
        "energy",
        "--linear",
        "--json",
    ]
    assert main(argv) == 0
    data = json.loads(capsys.readouterr().out)
    assert data["dt"] == 0.002 and data["linear"] is True
    assert data["stats"]["stuck_fraction"] == 0.0


@pytest.mark.parametrize(
    "argv, word",
    [
        (["--cells", "1"], "cells"),
        (["--t-end", "0"], "t_end"),
        (["--ki", "0"], "ki"),
        (["--scheme", "paper", "--dt", "1"], "CFL"),
        (["--dt", "0.001"], "dt"),
    ],
)
def test_bad_arguments_exit_2(argv, word, capsys):
    assert main(["simulate", *argv]) == 2
    err = capsys.readouterr().err
    assert word in err and "Traceback" not in err
