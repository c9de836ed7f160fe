"""``drilltutor params``: table and JSON."""

import json
import subprocess
import sys

import pytest

from drilltutor.cli import main


def test_params_json(capsys):
    assert main(["params", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["convention"] == "paper"
    assert round(out["normalized"]["c_t"], 2) == 1.57
    assert round(out["derived"]["mu_max"], 5) == 7.73e-3
    assert round(out["derived"]["kp_delay_bound"], 4) == 2.1e-3
    assert out["derived"]["T0"] == pytest.approx(7622.97, abs=0.01)


def test_params_table_and_consistent(capsys):
    assert main(["params", "--convention", "consistent", "--kp", "0"]) == 0
    text = capsys.readouterr().out
    assert "printed (tab:normParameters)" in text and "4.23877" in text


def test_bad_arguments_exit_nonzero(capsys):
    assert main(["params", "--kp", "nan"]) == 2
    assert "kp" in capsys.readouterr().err
    with pytest.raises(SystemExit) as exc:
        main(["params", "--convention", "nope"])
    assert exc.value.code == 2


def test_console_entry_point_module():
    proc = subprocess.run(
        [sys.executable, "-m", "drilltutor", "params", "--json"], capture_output=True, text=True
    )
    assert proc.returncode == 0, proc.stderr
    assert json.loads(proc.stdout)["normalized"]["alpha1"] == pytest.approx(5.3015, abs=1e-4)
