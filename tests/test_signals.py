"""SIGINT and SIGTERM in real processes, sent at moments marked by the program itself (a
readiness marker: the partial directory it creates, the pool workers it starts), never
after a fixed sleep: the outcome does not depend on the machine's speed (issue 20, item 4).
"""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from drilltutor.cli import reproduce as rp

WAIT = 900.0  # the most a marker may take on a loaded machine (a failure, not a fallthrough)


def _as_from_a_terminal() -> None:
    """Popen's ``preexec_fn``: the child starts with Ctrl-C at its default, as a shell's
    foreground command does.  A disposition of "ignored" is inherited through ``exec`` and the
    program rightly keeps it (POSIX; ``nohup``, a background job): a child of a test process
    that some earlier test left ignoring SIGINT would then never see the signal sent here."""
    signal.signal(signal.SIGINT, signal.SIG_DFL)


def _children(pid: int) -> list[int]:
    out = []
    for d in Path("/proc").iterdir():
        if d.name.isdigit():
            try:
                stat = (d / "stat").read_text()
            except OSError:
                continue
            if int(stat.rsplit(")", 1)[1].split()[1]) == pid:
                out.append(int(d.name))
    return out


def _alive(pid: int) -> bool:
    try:
        state = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0]
    except OSError:
        return False
    return state != "Z"


def _wait_for(cond, what: str) -> None:
    deadline = time.monotonic() + WAIT
    while not cond():
        assert time.monotonic() < deadline, f"the program never showed {what}"
        time.sleep(0.02)


def _start(out: Path, workers: str) -> subprocess.Popen:
    env = dict(os.environ, PYTHONPATH=os.pathsep.join(sys.path))
    return subprocess.Popen(
        [sys.executable, "-m", "drilltutor", "reproduce", str(out), "--quick", "--no-progress",
         "--workers", workers, "--only", "tab:alpha,fig:kpki"],
        stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env,
        preexec_fn=_as_from_a_terminal)


def _partial(out: Path) -> bool:
    return out.exists() and any(p.name.startswith(rp.PARTIAL_PREFIX) for p in out.iterdir())


def signal_reproduce(tmp_path: Path, workers: str, sig: int) -> tuple[int, str, list[int]]:
    """Run ``reproduce``, send ``sig`` once it computes (its partial directory exists and,
    with a pool, its spawn workers run); returns the exit code, stderr and the workers."""
    out = tmp_path / "out"
    proc = _start(out, workers)
    try:
        _wait_for(lambda: _partial(out) or proc.poll() is not None, "its partial directory")
        assert proc.poll() is None, proc.communicate()[1]
        kids: list[int] = []
        if workers != "1":
            def started():
                kids[:] = _children(proc.pid)
                return len(kids) >= int(workers) or proc.poll() is not None

            _wait_for(started, "its pool workers")
        proc.send_signal(sig)
        _, err = proc.communicate(timeout=WAIT)
    finally:
        if proc.poll() is None:  # pragma: no cover - only on a failed assertion
            proc.kill()
    return proc.returncode, err, kids


@pytest.mark.slow
@pytest.mark.parametrize("workers", ["1", "2"])
def test_sigterm_ends_the_workers_and_leaves_no_files(tmp_path, workers):
    code, err, kids = signal_reproduce(tmp_path, workers, signal.SIGTERM)
    assert code == 143, err
    assert err.strip().splitlines() == ["drilltutor reproduce: terminated; no output written"]
    assert not (tmp_path / "out").exists()
    deadline = time.monotonic() + 60
    while any(_alive(k) for k in kids) and time.monotonic() < deadline:
        time.sleep(0.05)
    assert not any(_alive(k) for k in kids), "a pool worker outlived the run"


@pytest.mark.slow
def test_sigterm_of_a_computing_simulation(tmp_path):
    """SIGTERM once the simulation has started (it prints nothing before the end, so the
    marker is the CPU time it has used): exit 143 and one line."""
    env = dict(os.environ, PYTHONPATH=os.pathsep.join(sys.path))
    proc = subprocess.Popen([sys.executable, "-m", "drilltutor", "simulate", "--t-end", "2e4",
                             "--cells", "200", "--scheme", "paper"],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env,
                            preexec_fn=_as_from_a_terminal)

    def busy():
        stat = Path(f"/proc/{proc.pid}/stat").read_text().rsplit(")", 1)[1].split()
        return int(stat[11]) + int(stat[12]) > 300 or proc.poll() is not None  # utime+stime

    _wait_for(busy, "CPU work")
    proc.send_signal(signal.SIGTERM)
    _, err = proc.communicate(timeout=WAIT)
    assert proc.returncode == 143, err
    assert err.strip().splitlines() == ["drilltutor simulate: terminated"]


# --------------------------------------------------------------------- start-up (imports)
#: A ``sitecustomize`` that blocks the first import of one module until a signal arrives,
#: after leaving a marker: the signal lands inside that import whatever the machine's speed.
_BLOCKER = '''
import os, sys, time

class _Block:
    def find_spec(self, name, path=None, target=None):
        if name == os.environ.get("DT_BLOCK_IMPORT"):
            open(os.environ["DT_BLOCK_MARKER"], "w").close()
            t = time.monotonic()
            while time.monotonic() - t < 600:
                time.sleep(0.01)
        return None

sys.meta_path.insert(0, _Block())
'''


def signal_during_import(tmp_path: Path, module: str, argv: list[str], sig: int,
                         launcher: list[str] | None = None) -> tuple[int, str, str]:
    """Run ``drilltutor argv``; once it is inside the import of ``module`` (its marker), send
    ``sig``; returns the exit code, stdout and stderr."""
    (tmp_path / "sitecustomize.py").write_text(_BLOCKER)
    marker = tmp_path / "importing"
    env = dict(os.environ, PYTHONPATH=os.pathsep.join([str(tmp_path), *sys.path]),
               DT_BLOCK_IMPORT=module, DT_BLOCK_MARKER=str(marker))
    launcher = launcher or [sys.executable, "-m", "drilltutor"]
    proc = subprocess.Popen([*launcher, *argv], stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True, env=env,
                            preexec_fn=_as_from_a_terminal)
    try:
        _wait_for(lambda: marker.exists() or proc.poll() is not None, f"the import of {module}")
        assert proc.poll() is None, proc.communicate()
        proc.send_signal(sig)
        out, err = proc.communicate(timeout=WAIT)
    finally:
        if proc.poll() is None:  # pragma: no cover - only on a failed assertion
            proc.kill()
    return proc.returncode, out, err


@pytest.mark.parametrize(("module", "sig", "code", "line"), [
    # the package's own first imports (numpy), before the command line's handler exists
    ("numpy", signal.SIGINT, 130, "drilltutor: interrupted"),
    ("numpy", signal.SIGTERM, 143, "drilltutor: terminated"),
    # the command line's modules, imported before main() starts
    ("argparse", signal.SIGINT, 130, "drilltutor: interrupted"),
    # the solver, imported by the subcommand (inside main's handler): Theorem 1 is solved by
    # Clarabel directly (cvxpy is only its reference path)
    ("clarabel", signal.SIGINT, 130, "drilltutor stability: interrupted"),
    ("clarabel", signal.SIGTERM, 143, "drilltutor stability: terminated"),
])
def test_a_signal_during_the_imports_ends_the_run(tmp_path, module, sig, code, line):
    got, out, err = signal_during_import(tmp_path, module, ["stability", "--N", "0"], sig)
    assert got == code, err
    assert err.strip().splitlines() == [line]
    assert out == ""


def test_a_signal_during_the_imports_of_the_console_script(tmp_path):
    script = Path(sys.executable).with_name("drilltutor")
    if not script.exists():
        pytest.skip("no console script next to this interpreter")
    got, out, err = signal_during_import(tmp_path, "numpy", ["params"], signal.SIGINT,
                                         launcher=[sys.executable, str(script)])
    assert (got, err.strip().splitlines(), out) == (130, ["drilltutor: interrupted"], "")


def test_a_library_import_keeps_python_s_ctrl_c(tmp_path):
    """Outside the command line (a notebook, a script) Ctrl-C during ``import drilltutor``
    stays a KeyboardInterrupt the caller can catch."""
    (tmp_path / "sitecustomize.py").write_text(_BLOCKER)
    marker = tmp_path / "importing"
    env = dict(os.environ, PYTHONPATH=os.pathsep.join([str(tmp_path), *sys.path]),
               DT_BLOCK_IMPORT="numpy", DT_BLOCK_MARKER=str(marker))
    code = "try:\n import drilltutor\nexcept KeyboardInterrupt:\n print('caught')\n"
    proc = subprocess.Popen([sys.executable, "-c", code], stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True, env=env,
                            preexec_fn=_as_from_a_terminal)
    _wait_for(lambda: marker.exists() or proc.poll() is not None, "the import of numpy")
    proc.send_signal(signal.SIGINT)
    out, err = proc.communicate(timeout=WAIT)
    assert (proc.returncode, out.strip()) == (0, "caught"), err


@pytest.mark.parametrize("argv", [["-m", "drilltutor", "x"], ["/v/bin/drilltutor", "x"],
                                  ["-X", "importtime", "-m", "drilltutor"], ["-mdrilltutor"]])
def test_launched_as_cli(argv):
    from drilltutor._startup import launched_as_cli

    assert launched_as_cli(["python", *argv])


@pytest.mark.parametrize("argv", [["-c", "import drilltutor"], ["-m", "pytest"], ["nb.py"],
                                  ["-m", "ipykernel_launcher"], []])
def test_not_launched_as_cli(argv):
    from drilltutor._startup import launched_as_cli

    assert not launched_as_cli(["python", *argv])


def test_a_test_process_ignoring_ctrl_c_does_not_hide_it_from_the_program(tmp_path):
    """The children above start with Ctrl-C at its default even when this process ignores it
    (as one test's leftover once did: the run below then waited for the blocker's 600 s)."""
    old = signal.signal(signal.SIGINT, signal.SIG_IGN)
    try:
        got, out, err = signal_during_import(tmp_path, "clarabel", ["stability", "--N", "0"],
                                             signal.SIGINT)
    finally:
        signal.signal(signal.SIGINT, old)
    assert (got, err.strip().splitlines(), out) == (130, ["drilltutor stability: interrupted"], "")
