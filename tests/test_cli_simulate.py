"""The ``drilltutor simulate`` subcommand."""

from __future__ import annotations

import json

import pytest

from drilltutor.cli import main
from drilltutor.models import Filippov, simulate


def test_table_output(capsys):
    assert main(["simulate", "--t-end", "30", "--cells", "40"]) == 0
    out = capsys.readouterr().out
    assert "frequency [Hz]" in out and "max |z1 - Omega0|" in out


def test_json_matches_library(capsys):
    argv = ["simulate", "--omega0", "5", "--t-end", "30", "--cells", "40", "--json"]
    assert main(argv) == 0
    data = json.loads(capsys.readouterr().out)
    ref = simulate(t_end=30.0, scheme=Filippov(cells=40)).limit_cycle_stats()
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
        (["--t-end", "0"], "t-end"),
        (["--ki", "0"], "ki"),
        (["--scheme", "paper", "--dt", "1"], "CFL"),
        (["--dt", "0.001"], "dt"),
    ],
)
def test_bad_arguments_exit_2(argv, word, capsys):
    assert main(["simulate", *argv]) == 2
    err = capsys.readouterr().err
    assert word in err and "Traceback" not in err


def test_choices_are_the_models_names():
    from drilltutor.cli.simulate import IC_CHOICES, SCHEME_CHOICES
    from drilltutor.models import IC_KINDS, SCHEMES

    assert IC_CHOICES == IC_KINDS and SCHEME_CHOICES == SCHEMES


@pytest.mark.parametrize("cells", ["2", "3", "14"])
def test_coarse_grid_runs(cells, capsys):
    argv = ["simulate", "--cells", cells, "--t-end", "20", "--json"]
    assert main(argv) == 0
    data = json.loads(capsys.readouterr().out)
    assert data["diverged"] is False and data["diverged_at"] is None
    assert data["stats"]["z1_max"] > 5.0  # a (coarse) stick-slip cycle, not an overflow


def test_large_amplitude_runs(capsys):
    assert main(["simulate", "--amplitude", "100", "--t-end", "20", "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert data["diverged"] is False


def test_diverging_run_is_marked(capsys):
    assert main(["simulate", "--ki", "-10", "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert data["diverged"] is True
    assert 0.0 < data["diverged_at"] < 100.0
    assert main(["simulate", "--ki", "-10"]) == 0
    assert "DIVERGED" in capsys.readouterr().out


@pytest.mark.parametrize(
    "argv, words",
    [
        (["--t-end", "1e7"], ("GiB", "limit")),
        (["--cells", "1000000"], (" h,", "limit")),
    ],
)
def test_too_much_work_is_refused_in_one_line(argv, words, capsys):
    assert main(["simulate", *argv]) == 2
    err = capsys.readouterr().err
    assert all(w in err for w in words), err
    assert len(err.strip().splitlines()) == 1 and "Traceback" not in err
