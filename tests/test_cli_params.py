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
    assert "printed (Table III)" in text and "4.23877" in text
    assert "tab:" not in text


def test_bad_arguments_exit_nonzero(capsys):
    assert main(["params", "--kp", "nan"]) == 2
    assert "kp" in capsys.readouterr().err
    # argparse's own refusals are one line too, and return 2 instead of raising SystemExit
    assert main(["params", "--convention", "nope"]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "--convention" in err


def test_negative_kp_is_refused(capsys):
    # a negative kp used to print a negative mu_max while every other command refused it
    assert main(["params", "--kp", "-1"]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "argument --kp: must be a number in [0, 1000]" in err


def test_params_reports_delay_robustness(capsys):
    assert main(["params", "--json", "--kp", "5e-3"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["derived"]["delay_robust"] is False
    assert main(["params", "--json", "--kp", "1e-3"]) == 0
    assert json.loads(capsys.readouterr().out)["derived"]["delay_robust"] is True


def test_console_entry_point_module():
    proc = subprocess.run(
        [sys.executable, "-m", "drilltutor", "params", "--json"], capture_output=True, text=True
    )
    assert proc.returncode == 0, proc.stderr
    assert json.loads(proc.stdout)["normalized"]["alpha1"] == pytest.approx(5.3015, abs=1e-4)
