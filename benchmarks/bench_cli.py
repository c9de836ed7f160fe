"""Start-up time of the command line, as a ratio against ``python -c "import numpy"``.

Target (issue 10): ``drilltutor --help`` and ``drilltutor params`` under 0.3 s on the test
machine, and neither imports cvxpy, sympy or matplotlib.  Each command runs in a fresh
process, best of several runs (the minimum is the least noisy estimate of start-up cost).

Run: .venv/bin/python benchmarks/bench_cli.py
"""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

import _timing  # noqa: E402

REPEAT = 7
HEAVY = ("cvxpy", "sympy", "matplotlib")
COMMANDS = {
    'python -c "import numpy"': [sys.executable, "-c", "import numpy"],
    "drilltutor --help": [sys.executable, "-m", "drilltutor", "--help"],
    "drilltutor params": [sys.executable, "-m", "drilltutor", "params"],
    "drilltutor params --json": [sys.executable, "-m", "drilltutor", "params", "--json"],
    "drilltutor simulate --help": [sys.executable, "-m", "drilltutor", "simulate", "--help"],
    "drilltutor bound --help": [sys.executable, "-m", "drilltutor", "bound", "--help"],
}


def heavy_imports(args: list[str]) -> list[str]:
    """Heavy modules imported by ``drilltutor <args>`` (run in-process in a child)."""
    code = (
        "import sys, contextlib, io\n"
        "from drilltutor.cli import main\n"
        "with contextlib.redirect_stdout(io.StringIO()):\n"
        "    try:\n"
        f"        main({args!r})\n"
        "    except SystemExit:\n"
        "        pass\n"
        f"print(','.join(m for m in {HEAVY!r} if m in sys.modules))\n"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    return [m for m in out.stdout.strip().split(",") if m]


def main() -> None:
    tab = _timing.Table("cli")
    old_env = dict(os.environ, PYTHONPATH=_timing.base_src())
    base = None
    for name, cmd in COMMANDS.items():
        t = _timing.measure_process(cmd, k=REPEAT)
        b = _timing.measure_process(cmd, k=REPEAT, env=old_env)
        if base is None:
            base = t
        args = cmd[3:] if name.startswith("drilltutor") else None
        heavy = ",".join(heavy_imports(args)) if args is not None else ""
        target = "0.3 s" if name in ("drilltutor --help", "drilltutor params") else ""
        tab.add(name, t, baseline=b, target=target,
                note=f"{t.wall_best / base.wall_best:.2f} x numpy's; heavy: {heavy or '-'}")
    tab.emit()


if __name__ == "__main__":
    main()
