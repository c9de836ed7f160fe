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
        stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env)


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
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env)

    def busy():
        stat = Path(f"/proc/{proc.pid}/stat").read_text().rsplit(")", 1)[1].split()
        return int(stat[11]) + int(stat[12]) > 300 or proc.poll() is not None  # utime+stime

    _wait_for(busy, "CPU work")
    proc.send_signal(signal.SIGTERM)
    _, err = proc.communicate(timeout=WAIT)
    assert proc.returncode == 143, err
    assert err.strip().splitlines() == ["drilltutor simulate: terminated"]
