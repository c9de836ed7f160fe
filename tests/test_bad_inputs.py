"""Table-driven bad-input tests of the command line and of the library (issue 10).

Each CLI row runs ``drilltutor <argv>`` in-process (``cli.main``) and asserts the outcome:

* ``ERR`` -- exit code 2, exactly one line on stderr, no traceback, and the line names the
  offending parameter;
* ``OK`` -- exit code 0 and a result on stdout (the documented sensible result);
* ``EITHER`` -- a sensible result or one clean error line (values at the edge of what a
  solver can decide, e.g. a gain of 1e300); never a traceback.

Rows that could start a long computation if their guard were missing run in a subprocess with
a timeout instead, so a regression fails the test rather than hanging it.
"""

from __future__ import annotations

import math
import subprocess
import sys
from dataclasses import dataclass

import numpy as np
import pytest

from drilltutor import Gains
from drilltutor.cli import main

ERR, OK, EITHER = "error", "ok", "either"


@dataclass(frozen=True)
class Row:
    argv: tuple[str, ...]
    expect: str
    names: str = ""  # substring the error line must contain
    subprocess: bool = False


def _rows() -> list[Row]:
    rows: list[Row] = []
    base = {
        "params": (),
        "simulate": ("--t-end", "2", "--cells", "20"),
        "stability": ("--N", "1"),
        "decay-rate": ("--N", "0"),
        "spectrum": (),
        "bound": ("--N", "0"),
        "hopf": (),
        "stability-map": ("--N", "0", "--grid", "2"),
    }
    # every real-valued flag: not a number, NaN, +-inf are always refused
    real_flags = {
        "params": ("--kp", "--omega0"),
        "simulate": ("--omega0", "--kp", "--ki", "--amplitude", "--t-end"),
        "stability": ("--kp", "--ki", "--mu"),
        "decay-rate": ("--kp", "--ki", "--tol"),
        "spectrum": ("--kp", "--ki"),
        "bound": ("--omega0", "--kp", "--ki", "--tau0"),
        "hopf": ("--kp", "--ki"),
    }
    for cmd, flags in real_flags.items():
        for flag in flags:
            for bad in ("abc", "nan", "inf", "-inf", "1,5", ""):
                rows.append(Row((cmd, *base[cmd], flag, bad), ERR, flag.lstrip("-").split("-")[0]))
    # integer flags: not an integer, a float, negative
    int_flags = {
        "simulate": ("--cells",),
        "stability": ("--N",),
        "decay-rate": ("--N",),
        "bound": ("--N",),
        "spectrum": ("--count",),
        "stability-map": ("--N", "--grid"),
    }
    for cmd, flags in int_flags.items():
        for flag in flags:
            for bad in ("abc", "1.5", "-1", "nan"):
                rows.append(Row((cmd, *base[cmd], flag, bad), ERR, flag.lstrip("-")))
    # negative gains kp and non-positive physical quantities
    for cmd in ("params", "simulate", "stability", "decay-rate", "spectrum", "bound", "hopf"):
        rows.append(Row((cmd, *base[cmd], "--kp", "-1"), ERR, "kp"))
    for cmd in ("simulate", "stability", "decay-rate", "bound", "hopf"):
        rows.append(Row((cmd, *base[cmd], "--ki", "0"), ERR, "ki"))
    rows += [
        Row(("simulate", *base["simulate"][:2], "--cells", "1"), ERR, "cells"),
        Row(("simulate", *base["simulate"][:2], "--cells", "0"), ERR, "cells"),
        Row(("simulate", "--cells", "20", "--t-end", "0"), ERR, "t_end"),
        Row(("simulate", "--cells", "20", "--t-end", "-5"), ERR, "t_end"),
        Row(("simulate", *base["simulate"], "--scheme", "paper", "--dt", "0"), ERR, "dt"),
        Row(("simulate", *base["simulate"], "--scheme", "paper", "--dt", "-1"), ERR, "dt"),
        Row(("simulate", *base["simulate"], "--scheme", "nope"), ERR, "scheme"),
        Row(("simulate", *base["simulate"], "--ic", "nope"), ERR, "ic"),
        Row(("stability", "--N", "1", "--mu", "-1"), ERR, "mu"),
        Row(("stability", "--N", "1", "--form", "nope"), ERR, "form"),
        Row(("stability", "--N", "1", "--convention", "nope"), ERR, "convention"),
        Row(("decay-rate", "--N", "0", "--tol", "0"), ERR, "tol"),
        Row(("decay-rate", "--N", "0", "--tol", "-1"), ERR, "tol"),
        Row(("decay-rate", "--N", "0", "--cap", "abc"), ERR, "cap"),
        Row(("decay-rate", "--N", "0", "--cap", "-1"), ERR, "cap"),
        Row(("spectrum", "--count", "0"), ERR, "count"),
        Row(("bound", "--N", "0", "--tau0", "0"), ERR, "tau0"),
        Row(("bound", "--N", "0", "--tau0", "-1"), ERR, "tau0"),
        Row(("stability-map", "--N", "0", "--grid", "1"), ERR, "grid"),
        Row(("reproduce",), ERR, "outdir"),
        Row(("nope",), ERR, "command"),
        Row((), ERR, "command"),
        Row(("params", "--unknown-flag"), ERR, "unknown"),
        # work beyond this machine class is refused before it starts (estimate and limit)
        Row(("stability", "--N", "1000"), ERR, "N", subprocess=True),
        Row(("bound", "--N", "1000"), ERR, "N", subprocess=True),
        Row(("simulate", "--t-end", "1e9"), ERR, "t_end", subprocess=True),
        Row(("simulate", "--cells", "1000000"), ERR, "cells", subprocess=True),
        Row(("simulate", "--cells", "1000000000000"), ERR, "cells", subprocess=True),
        Row(("stability-map", "--N", "5", "--grid", "100000"), ERR, "grid", subprocess=True),
        # reproduce into a directory it cannot create, checked before any work
        Row(("reproduce", "/proc/drilltutor-cannot-create", "--quick"), ERR, "outdir",
            subprocess=True),
        Row(("reproduce", "/dev/null/sub", "--quick"), ERR, "outdir", subprocess=True),
        # the documented sensible results
        Row(("params", "--kp", "0"), OK),
        Row(("params", "--kp", "1e-3", "--omega0", "0"), OK),
        Row(("params", "--convention", "consistent"), OK),
        Row(("spectrum", "--kp", "1e-3", "--ki", "-10"), OK),
        Row(("spectrum", "--kp", "0", "--ki", "10"), OK),
        # coarse grids run (coarse, not wrong); a large perturbation or a diverging loop
        # gives a result (marked diverged), not an OverflowError
        Row(("simulate", "--cells", "2"), OK),
        Row(("simulate", "--cells", "8"), OK),
        Row(("simulate", "--cells", "14"), OK),
        Row(("simulate", "--amplitude", "100"), OK),
        Row(("simulate", "--ki", "-10"), OK),
        Row(("simulate", *base["simulate"], "--ic", "rest"), OK),
        Row(("simulate", *base["simulate"], "--kp", "0"), OK),
        Row(("stability", "--N", "0", "--kp", "5e-3"), OK),
        Row(("hopf", "--kp", "1e-3", "--ki", "10"), OK),
        # edge values a solver may or may not decide: a result or one clean line
        Row(("stability", "--N", "0", "--kp", "1e300"), EITHER),
        Row(("stability", "--N", "0", "--ki", "1e300"), EITHER),
        Row(("spectrum", "--kp", "1e300"), EITHER),
        Row(("simulate", *base["simulate"], "--omega0", "1e300"), EITHER),
        Row(("simulate", *base["simulate"], "--amplitude", "1e300"), EITHER),
        Row(("simulate", *base["simulate"], "--kp", "1e300"), EITHER),
        Row(("params", "--omega0", "1e300"), EITHER),
        Row(("params", "--kp", "1e300"), EITHER),
        # issue 20: negative numbers in any spelling are values; conflicting flags refused;
        # whole-call work estimated before any work; an unstable loop has no bound
        Row(("simulate", *base["simulate"], "--ki", "-1e-3"), OK),
        Row(("simulate", *base["simulate"], "--kp", "-1E-3"), ERR, "kp"),
        Row(("spectrum", "--kp", "-1e-4"), ERR, "kp"),
        Row(("bound", "--best", "--tau0", "0.01"), ERR, "tau0"),
        Row(("bound", "--best", "--form", "printed"), ERR, "form"),
        Row(("bound", "--best", "--sectors", "stick"), ERR, "sectors"),
        Row(("bound", "--N", "1", "--ki", "-1e-3"), ERR, "ki", subprocess=True),
        Row(("stability-map", "--N", "30", "--grid", "60"), ERR, "N", subprocess=True),
    ]
    return rows + _magnitude_rows(base) + _rig_rows()


#: Every real-valued flag of every command (issue 20: any magnitude refused by the flag's name).
ALL_REAL_FLAGS = {
    "params": ("--kp", "--omega0"),
    "simulate": ("--omega0", "--kp", "--ki", "--amplitude", "--t-end", "--dt"),
    "stability": ("--kp", "--ki", "--mu"),
    "decay-rate": ("--kp", "--ki", "--tol"),
    "spectrum": ("--kp", "--ki", "--im-max"),
    "bound": ("--omega0", "--kp", "--ki", "--tau0", "--t-min", "--t-max"),
    "hopf": ("--kp", "--ki"),
    "stability-map": ("--kp-max", "--ki-max", "--mu"),
    "analyze": ("--t-end",),
}


def _magnitude_rows(base: dict) -> list[Row]:
    """Issue 20: 1e308, -1e308, inf, nan and the subnormal 1e-320 at every real flag: one
    line that names the flag (never the solver's "NaN or Inf", never an OverflowError)."""
    base = dict(base, analyze=("paper", "--omega0", "5", "--N", "0", "--bound", "none"))
    rows = []
    for cmd, flags in ALL_REAL_FLAGS.items():
        for flag in flags:
            for bad in ("1e308", "-1e308", "inf", "-inf", "nan", "1e-320", "-1e-320"):
                rows.append(Row((cmd, *base[cmd], flag, bad), ERR,
                                "argument " + flag.lstrip("-").replace("-", "")))
    for bad in ("1e308", "-1e308", "inf", "nan", "1e-320", "0"):
        rows.append(Row(("decay-rate", "--N", "0", "--cap", bad), ERR, "cap"))
    for bad in ("1e308", "1e-320", "nan", "0"):
        rows.append(Row(("analyze", "paper", "--omega0", bad), ERR, "omega0"))
    rows += [
        # --rig on the older commands: its parameters; a bad rig, a conflicting flag
        Row(("params", "--rig", "deep"), OK),
        Row(("spectrum", "--rig", "shallow"), OK),
        Row(("params", "--rig", "no-such-rig"), ERR, "shipped rig"),
        Row(("stability", "--N", "0", "--rig", "/nonexistent/rig.toml"), ERR, "rig file"),
        Row(("params", "--rig", "deep", "--convention", "paper"), ERR, "convention"),
        Row(("stability-map", "--N", "0", "--grid", "2", "--rig", "deep", "--convention",
             "consistent"), ERR, "convention"),
        # --scheduler beside --workers on every sweep
        Row(("reproduce", "/tmp/x", "--workers", "2", "--scheduler", "tcp://x:1"), ERR,
            "scheduler"),
        Row(("reproduce", "/tmp/x", "--workers", "0"), ERR, "workers"),
    ]
    return rows


def _rig_file(name: str, edit) -> str:
    """A copy of the paper's rig file with one line changed, in a scratch folder."""
    import tempfile
    from pathlib import Path

    folder = Path(tempfile.gettempdir()) / "drilltutor-bad-rigs"
    folder.mkdir(exist_ok=True)
    text = (Path(__file__).resolve().parents[1] / "rigs" / "paper.toml").read_text()
    path = folder / f"{name}.toml"
    path.write_text(edit(text))
    return str(path)


def _rig_rows() -> list[Row]:
    """Bad rig files (issue 18): missing fields, wrong units, negative lengths, NaN, a friction
    law outside the analysis' assumptions; and bad ``analyze`` flags."""
    def sub(old, new):
        return lambda text: text.replace(old, new, 1)

    files = {
        "missing-length": (sub("length = 2000.0", "# no length"), "string.length"),
        "negative-length": (sub("length = 2000.0", "length = -2000.0"), "string.length"),
        "nan-length": (sub("length = 2000.0", "length = nan"), "string.length"),
        "inf-density": (sub("density = 8000.0", "density = inf"), "string.density"),
        "units-text": (sub("length = 2000.0", 'length = "2000 m"'), "string.length"),
        "units-gpa": (sub("shear_modulus = 79.3e9", "shear_modulus = 79.3"),
                      "string.shear_modulus"),
        "units-inches": (sub("polar_moment = 1.19e-5", "outer_diameter = 5.0\ninner_diameter"
                             " = 4.276"), "string.outer_diameter"),
        "friction-increasing": (sub("coulomb_friction = 0.5", "coulomb_friction = 0.9"),
                                "mu_cb"),
        "friction-flat": (sub("coulomb_friction = 0.5", "coulomb_friction = 0.8"), "mu_cb"),
        "friction-no-decrease": (sub("velocity_decrease_rate = 0.9",
                                     "velocity_decrease_rate = 0.0"),
                                 "bit.velocity_decrease_rate"),
        "negative-inertia": (sub("inertia = 89.0", "inertia = -89.0"), "bha.inertia"),
        "missing-torque": (sub("static_torque = 15145.0", ""), "bit.static_torque"),
        "unknown-field": (sub("length = 2000.0", "lenght = 2000.0"), "string.lenght"),
        "zero-ki": (sub("ki = 10.0", "ki = 0.0"), "controller.ki"),
        "bad-range": (sub("range = [2.0, 12.0]", "range = [12.0, 2.0]"), "set_point.range"),
        "not-toml": (sub("[string]", "[string"), "TOML"),
    }
    rows = []
    for name, (edit, names) in files.items():
        path = _rig_file(name, edit)
        rows.append(Row(("analyze", path, "--N", "0"), ERR, names))
        rows.append(Row(("rig", path), ERR, names))
    quick = ("--N", "0", "--bound", "none", "--t-end", "20", "--cells", "20")
    rows += [
        Row(("analyze", "/nonexistent/rig.toml"), ERR, "rig file"),
        Row(("analyze", "no-such-rig"), ERR, "shipped rig"),
        Row(("analyze",), ERR, "RIG"),
        Row(("analyze", "paper", "--omega0", "abc"), ERR, "omega0"),
        Row(("analyze", "paper", "--omega0", "12:2:3"), ERR, "omega0"),
        Row(("analyze", "paper", "--omega0", "-1"), ERR, "omega0"),
        Row(("analyze", "paper", "--omega0", "nan"), ERR, "omega0"),
        Row(("analyze", "paper", "--N", "50"), ERR, "N"),
        Row(("analyze", "paper", "--cells", "3"), ERR, "cells"),
        Row(("analyze", "paper", "--t-end", "0"), ERR, "t_end"),
        Row(("analyze", "paper", "--bound", "exact"), ERR, "bound"),
        Row(("analyze", "paper", "--workers", "0"), ERR, "workers"),
        Row(("analyze", "paper", "--workers", "2", "--scheduler", "tcp://x:1"), ERR,
            "scheduler"),
        Row(("analyze", "paper", "--omega0", "5", *quick), OK),
        Row(("stability-map", "--N", "0", "--grid", "2", "--workers", "0"), ERR, "workers"),
        Row(("rig", "--template"), OK),
        Row(("rig", "deep"), OK),
        Row(("rig",), OK),
    ]
    return rows


ROWS = _rows()


def _run(row: Row, capsys) -> tuple[int, str, str]:
    if row.subprocess:
        proc = subprocess.run(
            [sys.executable, "-m", "drilltutor", *row.argv],
            capture_output=True, text=True, timeout=120,
        )
        return proc.returncode, proc.stdout, proc.stderr
    code = main(list(row.argv))
    out, err = capsys.readouterr()
    return code, out, err


def test_the_table_is_large_enough():
    assert len(ROWS) >= 100


@pytest.mark.parametrize("row", ROWS, ids=[" ".join(r.argv) or "<none>" for r in ROWS])
def test_cli_row(row: Row, capsys):
    code, out, err = _run(row, capsys)
    assert "Traceback" not in err and "Traceback" not in out
    lines = [line for line in err.splitlines() if line.strip()]
    if row.expect == OK or (row.expect == EITHER and code == 0):
        assert code == 0, err
        assert out.strip()
        assert "nan" not in out.lower().split() or row.expect == EITHER
        return
    assert code == 2, (code, out[-500:], err[-500:])
    assert len(lines) == 1, err
    if row.expect == ERR:
        line = lines[0].lower().replace("_", "").replace("-", "")
        assert row.names.lower().replace("_", "") in line, lines[0]


# --------------------------------------------------------------------------- library rows
def _api():
    import drilltutor

    return drilltutor


def _sharp():
    from drilltutor import sharp

    return sharp


def _paper():
    from drilltutor import paper

    return paper


def _increasing():
    from drilltutor.parameters import FrictionParameters, PhysicalParameters, normalize

    return normalize(PhysicalParameters(friction=FrictionParameters(mu_cb=0.8, mu_sb=0.5)))


def _lib_rows():
    from drilltutor import parameters as P
    from drilltutor import validate as V
    from drilltutor.limits import Limits
    from drilltutor.operating import OperatingPoint

    f32, i64 = np.float32, np.int64
    bad = [
        ("mu_max kp<0", lambda: P.mu_max(Gains(kp=-1.0)), ValueError, "kp"),
        ("mu_max kp nan", lambda: P.mu_max(Gains(kp=math.nan)), ValueError, "kp"),
        ("mu_max kp str", lambda: P.mu_max(Gains(kp="1")), TypeError, "kp"),
        ("mu_max kp complex", lambda: P.mu_max(Gains(kp=1e-3 + 1j)), TypeError, "kp"),
        ("mu_max kp bool", lambda: P.mu_max(Gains(kp=True)), TypeError, "kp"),
        ("check_gains ki=0", lambda: P.check_gains(1e-3, 0.0), ValueError, "ki"),
        ("check_gains ki inf", lambda: P.check_gains(1e-3, math.inf), ValueError, "ki"),
        ("normalize convention", lambda: P.normalize(convention="nope"), ValueError,
         "convention"),
        ("normalize physical", lambda: P.normalize(physical=3), TypeError, "physical"),
        ("Physical L<0", lambda: P.PhysicalParameters(L=-1), ValueError, "L"),
        ("Physical L nan", lambda: P.PhysicalParameters(L=math.nan), ValueError, "L"),
        ("Physical G str", lambda: P.PhysicalParameters(G="x"), TypeError, "G"),
        ("Physical friction", lambda: P.PhysicalParameters(friction=1), TypeError, "friction"),
        ("Friction T_sb 0", lambda: P.FrictionParameters(T_sb=0), ValueError, "T_sb"),
        ("Friction mu_sb complex", lambda: P.FrictionParameters(mu_sb=1j), TypeError, "mu_sb"),
        ("Lumped k<0", lambda: P.LumpedParameters(k=-1), ValueError, "k"),
        ("OperatingPoint kp<0", lambda: OperatingPoint(kp=-1), ValueError, "kp"),
        ("OperatingPoint omega0 nan", lambda: OperatingPoint(omega0=math.nan), ValueError,
         "omega0"),
        ("OperatingPoint ki complex", lambda: OperatingPoint(ki=1j), TypeError, "ki"),
        ("OperatingPoint ki str", lambda: OperatingPoint(ki="10"), TypeError, "ki"),
        ("Limits memory 0", lambda: Limits(memory_bytes=0), ValueError, "memory_bytes"),
        ("Limits seconds inf", lambda: Limits(seconds=math.inf), ValueError, "seconds"),
        ("integer float", lambda: V.integer("N", 1.5), TypeError, "N"),
        ("integer range", lambda: V.integer("N", -1, 0, 10), ValueError, "N"),
        ("real_array complex", lambda: V.real_array("ic", [1j, 2]), TypeError, "ic"),
        ("real_array nan", lambda: V.real_array("ic", [np.nan]), ValueError, "ic"),
        ("choice", lambda: V.choice("form", "x", ("printed", "rigorous")), ValueError, "form"),
        # issue 20: objects of the wrong class refused at the entry, by name
        ("simulate limits str", lambda: _api().simulate(limits="x"), TypeError, "limits"),
        ("stability limits", lambda: _api().stability(0, _api().Gains(1e-3, 10.0), limits=3),
         TypeError, "limits"),
        ("stability params", lambda: _api().stability(0, _api().Gains(1e-3, 10.0), params="x"),
         TypeError, "params"),
        ("sweep options", lambda: _api().sweep_omega0([5.0], options="x"), TypeError,
         "options"),
        ("sweep executor", lambda: _api().sweep_omega0([5.0], executor="x"), TypeError,
         "executor"),
        ("lumped params", lambda: _api().simulate_lumped(params="x"), TypeError, "params"),
        ("lumped physical gains", lambda: _api().simulate_lumped(physical="x"), TypeError,
         "physical"),
        ("FrictionLaw params", lambda: _api().FrictionLaw("x"), TypeError, "params"),
        ("modes fractions", lambda: _sharp().bound_modes(1, fractions=1.0), TypeError,
         "fractions"),
        ("modes executor", lambda: _sharp().bound_modes(1, executor="x"), TypeError,
         "executor"),
        ("compare methods", lambda: _sharp().compare_methods(1, methods=3), TypeError,
         "methods"),
        ("paper label", lambda: _paper().ref("eq:nope"), KeyError, "eq:nope"),
        ("modes increasing law", lambda: _sharp().bound_modes(1, params=_increasing()),
         ValueError, "mu_sb >= mu_cb"),
    ]
    good = [
        ("mu_max float32", lambda: P.mu_max(Gains(kp=f32(1e-3)))),
        ("mu_max int64", lambda: P.mu_max(Gains(kp=i64(0)))),
        ("check_gains numpy", lambda: P.check_gains(f32(1e-3), i64(10))),
        ("Physical float32", lambda: P.PhysicalParameters(L=f32(2000))),
        ("OperatingPoint numpy", lambda: OperatingPoint(f32(5), i64(0), f32(10))),
        ("delay_robust int64", lambda: P.delay_robust(Gains(kp=i64(0)))),
    ]
    return bad, good


BAD_LIB, GOOD_LIB = _lib_rows()


@pytest.mark.parametrize("name,fn,exc,names", BAD_LIB, ids=[r[0] for r in BAD_LIB])
def test_library_refuses(name, fn, exc, names):
    from drilltutor.errors import DrilltutorError

    with pytest.raises(exc) as info:
        fn()
    assert isinstance(info.value, DrilltutorError)
    message = str(info.value)
    assert "\n" not in message and names in message


@pytest.mark.parametrize("name,fn", GOOD_LIB, ids=[r[0] for r in GOOD_LIB])
def test_library_accepts_every_real_type(name, fn):
    result = fn()
    assert result is not None


def test_diverging_run_is_marked(capsys):
    import json

    assert main(["simulate", "--ki", "-10", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["diverged"] is True
    assert out["diverged_at"] > 0


def test_ctrl_c_is_one_line_and_130(monkeypatch, capsys):
    from drilltutor import cli

    def interrupted(args):
        raise KeyboardInterrupt

    parser = cli.build_parser()
    monkeypatch.setattr(cli, "build_parser", lambda: parser)
    parser._subparsers._group_actions[0].choices["params"].set_defaults(func=interrupted)
    assert cli.main(["params"]) == 130
    err = capsys.readouterr().err
    assert err.strip() == "drilltutor params: interrupted"


@pytest.mark.parametrize("exc", [OverflowError("math range error"), MemoryError(),
                                 FloatingPointError("overflow"), OSError(28, "No space left"),
                                 RuntimeError("boom")])
def test_every_error_is_one_line(monkeypatch, capsys, exc):
    from drilltutor import cli

    def failing(args):
        raise exc

    parser = cli.build_parser()
    monkeypatch.setattr(cli, "build_parser", lambda: parser)
    parser._subparsers._group_actions[0].choices["params"].set_defaults(func=failing)
    assert cli.main(["params"]) == 2
    lines = [line for line in capsys.readouterr().err.splitlines() if line.strip()]
    assert len(lines) == 1 and lines[0].startswith("drilltutor params: error:")
    # --debug shows the traceback instead
    with pytest.raises(type(exc)):
        cli.main(["--debug", "params"])


@pytest.mark.parametrize("fails", [True, False])
def test_no_runtime_warning_line_before_an_error(monkeypatch, capsys, fails):
    """A RuntimeWarning (numpy's overflow ...) raised before an error is not printed: the
    error's one line only; after a result each distinct warning is one line."""
    import warnings

    from drilltutor import cli

    def warns(args):
        with np.errstate(over="warn"):
            np.float64(1e308) * 10  # a real RuntimeWarning, twice
            np.float64(1e308) * 10
        warnings.warn("overflow encountered", RuntimeWarning, stacklevel=1)
        if fails:
            raise ValueError("kp must be in [0, 1000], got 1e+308")
        return {"x": 1.0}

    parser = cli.build_parser()
    monkeypatch.setattr(cli, "build_parser", lambda: parser)
    parser._subparsers._group_actions[0].choices["params"].set_defaults(func=warns)
    code = cli.main(["params"])
    lines = [line for line in capsys.readouterr().err.splitlines() if line.strip()]
    if fails:
        assert code == 2 and lines == ["drilltutor params: error: kp must be in [0, 1000], "
                                       "got 1e+308"]
    else:
        assert code == 0 and lines == ["drilltutor params: warning: overflow encountered "
                                       "in scalar multiply",
                                       "drilltutor params: warning: overflow encountered"]


def test_help_and_params_do_not_import_heavy_modules():
    code = (
        "import sys, contextlib, io\n"
        "from drilltutor.cli import main\n"
        "for argv in (['--help'], ['params'], ['params', '--json']):\n"
        "    with contextlib.redirect_stdout(io.StringIO()):\n"
        "        try:\n"
        "            main(argv)\n"
        "        except SystemExit:\n"
        "            pass\n"
        "print(sorted(m for m in ('cvxpy', 'sympy', 'matplotlib', 'clarabel') "
        "if m in sys.modules))\n"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert out.returncode == 0, out.stderr
    assert out.stdout.strip() == "[]"
