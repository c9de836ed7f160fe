"""Tests for ``drilltutor reproduce`` (drilltutor.cli.reproduce)."""

from __future__ import annotations

import json

import pytest

from drilltutor import report
from drilltutor.cli import main
from drilltutor.cli import reproduce as rp

PNG_MAGIC = b"\x89PNG\r\n\x1a\n"


def _numbers(outdir):
    return json.loads((outdir / "numbers.json").read_text())


def test_reproduce_subset_writes_files_and_numbers(tmp_path, capsys):
    out = tmp_path / "out"
    argv = ["reproduce", str(out), "--quick", "--no-progress", "--json",
            "--only", "tab:normParameters,fig:torque,fig:bodeModels"]
    assert main(argv) == 0
    result = json.loads(capsys.readouterr().out)
    names = {p.name for p in out.iterdir()}
    assert names == {"tab_normParameters.csv", "tab_normParameters.png", "fig_torque.png",
                     "fig_bodeModels.png", "numbers.json"}
    for n in names - {"numbers.json", "tab_normParameters.csv"}:
        assert (out / n).read_bytes()[:8] == PNG_MAGIC
    assert sorted(result["files"]) == sorted(str(out / n) for n in names)
    js = _numbers(out)
    assert js["errors"] == [] and js["figure_errors"] == [] and js["quick"] is True
    keys = {c["key"] for c in js["comparisons"]}
    expected = set(report.ITEMS["tab:normParameters"][1]) | set(report.ITEMS["fig:bodeModels"][1])
    assert keys == expected
    for c in js["comparisons"]:
        assert set(c) >= {"key", "description", "paper", "ours", "unit", "form", "reason",
                          "agrees", "error"}
    csv_text = (out / "tab_normParameters.csv").read_text().splitlines()
    assert csv_text[0].startswith("parameter,") and len(csv_text) == 9


def test_reproduce_table_output(tmp_path, capsys):
    assert main(["reproduce", str(tmp_path), "--quick", "--no-progress",
                 "--only", "tab:normParameters"]) == 0
    text = capsys.readouterr().out
    assert "tab:normParameters/g" in text and "agrees to printed digits" in text
    assert "numbers.json" in text


def test_failed_item_is_recorded_and_exit_nonzero(tmp_path, monkeypatch, capsys):
    def boom(res):
        raise RuntimeError("no solver today")

    keys = report.ITEMS["fig:bodeModels"][1]
    monkeypatch.setitem(report.ITEMS, "fig:bodeModels", (boom, keys))
    code = main(["reproduce", str(tmp_path), "--quick", "--no-progress",
                 "--only", "fig:torque,fig:bodeModels"])
    assert code == 1
    assert "failed" in capsys.readouterr().err
    js = _numbers(tmp_path)
    assert {e["key"] for e in js["errors"]} == set(keys)
    assert all("no solver today" in e["error"] for e in js["errors"])
    assert [e["figure"] for e in js["figure_errors"]] == ["fig:bodeModels"]
    assert "depends on failed item" in js["figure_errors"][0]["error"]
    assert (tmp_path / "fig_torque.png").exists()  # the other steps still ran
    assert not (tmp_path / "fig_bodeModels.png").exists()


def test_failed_figure_is_recorded(tmp_path, monkeypatch):
    def bad_figure(items, res, out):
        raise ValueError("NaN would reach the plot")

    monkeypatch.setitem(rp.STEPS, "fig:torque", bad_figure)
    code = main(["reproduce", str(tmp_path), "--quick", "--no-progress", "--json",
                 "--only", "fig:torque,tab:normParameters"])
    assert code == 1
    js = _numbers(tmp_path)
    assert js["errors"] == []
    assert js["figure_errors"] == [{"figure": "fig:torque",
                                    "error": "ValueError: NaN would reach the plot"}]
    assert (tmp_path / "tab_normParameters.png").exists()


@pytest.mark.parametrize("extra, word", [
    (["--only", "fig:nope"], "unknown item"),
    (["--workers", "0"], "workers"),
])
def test_bad_arguments(tmp_path, extra, word, capsys):
    assert main(["reproduce", str(tmp_path), "--quick", "--no-progress", *extra]) == 2
    err = capsys.readouterr().err
    assert word in err and "Traceback" not in err


def test_outdir_is_a_file(tmp_path, capsys):
    f = tmp_path / "file.txt"
    f.write_text("x")
    assert main(["reproduce", str(f), "--quick", "--only", "fig:torque"]) == 2
    assert "OUTDIR" in capsys.readouterr().err


@pytest.mark.slow
def test_reproduce_quick_everything(tmp_path, capsys):
    assert main(["reproduce", str(tmp_path), "--quick", "--no-progress", "--json"]) == 0
    result = json.loads(capsys.readouterr().out)
    expected = {"numbers.json", "tab_normParameters.csv", "tab_normParameters.png",
                "tab_alpha.csv", "tab_alpha.png"}
    expected |= {f"fig_{s.split(':')[1]}.png" for s in rp.STEPS if s.startswith("fig:")}
    assert {p.name for p in tmp_path.iterdir()} == expected
    assert len(result["files"]) == len(expected)
    js = _numbers(tmp_path)
    assert js["errors"] == [] and js["figure_errors"] == []
    assert {c["key"] for c in js["comparisons"]} == set(report.paper_keys())
    json.dumps(js, allow_nan=False)  # plain JSON
    assert js["summary"]["n"] == len(js["comparisons"])
    for c in js["comparisons"]:
        assert c["reason"] and c["form"] and c["error"] is None
        if c["agrees"] is False:
            assert c["reason"].startswith(("differs", "ours not finite"))
        if c["agrees"] is True and isinstance(c["paper"], float):
            assert report.agrees_to_printed(c["paper"], c["ours"])
    # known reproductions: the paper's first-order scheme gives the printed stick-slip
    # frequency; 2 mu_max is the printed tau0 limit; tab:alpha's printed form
    by = {(c["key"], c["form"]): c for c in js["comparisons"]}
    assert by[("fig:smallOmega0/frequency_hz", "paper scheme (first order)")]["agrees"]
    assert by[("fig:xboundOrder/tau0_max", "2 mu_max (Eq. (23))")]["agrees"]
    alpha = [c for c in js["comparisons"]
             if c["key"].startswith("tab:alpha/") and c["form"].startswith("printed")]
    assert len(alpha) == 5 and all(c["agrees"] for c in alpha)
    assert set(js["timings_s"]["items"]) == set(report.ITEMS)
    assert set(js["timings_s"]["figures"]) == set(rp.STEPS)


# ------------------------------------------------------------------ output directory, Ctrl-C
def _no_computation(monkeypatch):
    def fail(*a, **k):
        raise AssertionError("computed before checking OUTDIR")

    monkeypatch.setattr(report, "_run_item", fail)


def test_outdir_that_cannot_be_created_fails_before_computing(tmp_path, monkeypatch, capsys):
    _no_computation(monkeypatch)
    f = tmp_path / "file.txt"
    f.write_text("x")
    assert main(["reproduce", str(f / "sub"), "--quick", "--no-progress"]) == 2
    err = capsys.readouterr().err
    assert "cannot be created" in err and "Traceback" not in err
    assert len(err.strip().splitlines()) == 1


def test_outdir_not_writable_fails_before_computing(tmp_path, monkeypatch, capsys):
    _no_computation(monkeypatch)

    def denied(*a, **k):
        raise PermissionError(13, "Permission denied")

    monkeypatch.setattr(rp.tempfile, "mkdtemp", denied)
    out = tmp_path / "new"
    assert main(["reproduce", str(out), "--quick", "--no-progress"]) == 2
    err = capsys.readouterr().err
    assert "not writable" in err and "Permission denied" in err
    assert len(err.strip().splitlines()) == 1
    assert not out.exists()  # the directory it created is removed again


@pytest.mark.parametrize("existing", [False, True])
def test_ctrl_c_prints_one_line_exits_130_and_leaves_no_files(tmp_path, monkeypatch, capsys,
                                                              existing):
    def interrupted(items, res, out):
        (out / "fig_torque.png").write_bytes(b"half a figure")
        raise KeyboardInterrupt

    monkeypatch.setitem(rp.STEPS, "fig:torque", interrupted)
    out = tmp_path / "out"
    if existing:
        out.mkdir()
    with pytest.raises(SystemExit) as exc:
        main(["reproduce", str(out), "--quick", "--no-progress",
              "--only", "tab:normParameters,fig:torque"])
    assert exc.value.code == 130
    err = capsys.readouterr().err
    assert err.strip().splitlines() == ["drilltutor reproduce: interrupted; no output written"]
    assert out.exists() == existing
    if existing:
        assert list(out.iterdir()) == []


def test_finished_run_leaves_no_partial_directory(tmp_path):
    result = rp.reproduce(tmp_path, quick=True, only=["fig:torque"], progress=False)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["fig_torque.png", "numbers.json"]
    assert result["files"][-1] == str(tmp_path / "numbers.json")  # written last


@pytest.mark.slow
@pytest.mark.parametrize("workers", ["1", "2"])
def test_sigint_in_a_real_process(tmp_path, workers):
    """A real Ctrl-C (SIGINT) during the computation, also with a process pool: one line on
    stderr (no worker traceback, no leaked-lock warning), exit 130, no files."""
    import signal

    from test_signals import signal_reproduce

    # the signal is sent once the program shows it computes (its partial directory, its
    # pool workers), not after a fixed sleep: the outcome no longer depends on the machine
    code, err, _ = signal_reproduce(tmp_path, workers, signal.SIGINT)
    out = tmp_path / "out"
    assert code == 130, err
    assert err.strip().splitlines() == ["drilltutor reproduce: interrupted; no output written"]
    assert not out.exists()


def test_reproduce_figures_show_non_finite_values_as_gaps():
    from types import SimpleNamespace

    import numpy as np

    from drilltutor.plots.reproduce import simulation_figure, table_figure

    t = np.linspace(0.0, 1.0, 5)
    run = SimpleNamespace(t=t, z1=np.array([1.0, 2.0, np.inf, np.nan, 3.0]),
                          phi_t0=np.ones(5), stick_intervals=[], omega0=5.0)
    fig = simulation_figure({"diverged": run})
    y = fig.axes[0].lines[0].get_ydata()
    assert y.shape == (5,) and np.isnan(y[2]) and np.isnan(y[3]) and y[4] == 3.0
    fig = table_figure([["a", "b"], [1.5, float("inf")]])
    texts = {c.get_text().get_text() for c in fig.axes[0].tables[0].get_celld().values()}
    assert {"1.5", "-"} <= texts
    with pytest.raises(ValueError, match="header"):
        table_figure([["a"]])
