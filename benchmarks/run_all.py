"""Run every benchmark script in this folder and print their rows as one table.

Each script runs in its own process (``bench_*.py``, in name order) and prints its own
table; its rows are gathered through ``$DRILLTUTOR_BENCH_JSON`` (see ``_timing.py``) and
printed again at the end as one table with CPU and wall time (best and median of ``k``), the
load average next to each figure, and the ratio against the baseline measured in the same
run.  Every figure of a note or the README is re-measured by this one command.

Run: ``PYTHONPATH=src .venv/bin/python benchmarks/run_all.py [--only simulate,theorem1]
[--skip practical]`` (names without ``bench_``).
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))

import _timing  # noqa: E402


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--only", default="", help="comma-separated benchmark names")
    ap.add_argument("--skip", default="", help="comma-separated benchmark names")
    args = ap.parse_args()
    only = {s for s in args.only.split(",") if s}
    skip = {s for s in args.skip.split(",") if s}
    status = 0
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp) / "rows.jsonl"
        env = dict(os.environ, **{_timing.ENV_JSON: str(out)})
        for script in sorted(HERE.glob("bench_*.py")):
            name = script.stem.removeprefix("bench_")
            if (only and name not in only) or name in skip:
                continue
            print(f"\n=== {script.name} ===", flush=True)
            status |= subprocess.call([sys.executable, str(script)], env=env)
        rows = [json.loads(line) for line in out.read_text().splitlines()] if out.exists() \
            else []
    print(f"\n=== all benchmarks  [{_timing.machine()}] ===")
    print("times in seconds; 'x before' = baseline CPU median / this CPU median, the baseline "
          f"({_timing.BASE_REF} unless DRILLTUTOR_BENCH_BASE) measured in the same run")
    print(_timing.format_rows(rows))
    return status


if __name__ == "__main__":
    raise SystemExit(main())
