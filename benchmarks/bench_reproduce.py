"""Benchmark of ``drilltutor reproduce``: prints a table.

Targets: ``reproduce --quick`` <= 60 s; the full run <= 10 min on two cores (one process);
an OUTDIR that cannot be created is refused (exit 2) before any computation, in well under
2 s (it used to compute for 19.5 s first); ``import drilltutor`` costs at most 2x
``import numpy`` and loads none of cvxpy, sympy, matplotlib.  The per-item timings come
from the run's own ``numbers.json``.

Run: ``.venv/bin/python benchmarks/bench_reproduce.py [--quick-only]``
"""

from __future__ import annotations

import json
import subprocess
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

import _timing  # noqa: E402


def _run(outdir: Path, quick: bool) -> tuple[_timing.Timing, int, dict]:
    cmd = [sys.executable, "-m", "drilltutor", "reproduce", str(outdir), "--no-progress",
           "--json"] + (["--quick"] if quick else [])
    t = _timing.measure_process(cmd, k=1)
    numbers = json.loads((outdir / "numbers.json").read_text()) if (
        outdir / "numbers.json").exists() else {}
    return t, t.out.returncode, numbers


def _best(cmd: list[str], repeat: int = 5) -> tuple[float, subprocess.CompletedProcess]:
    best, proc = float("inf"), None
    for _ in range(repeat):
        t = time.perf_counter()
        proc = subprocess.run(cmd, capture_output=True, text=True)
        best = min(best, time.perf_counter() - t)
    return best, proc


def _startup_rows() -> list[tuple[str, str, str, str]]:
    with tempfile.TemporaryDirectory() as tmp:
        blocker = Path(tmp) / "file"
        blocker.write_text("x")
        dt, proc = _best([sys.executable, "-m", "drilltutor", "reproduce", str(blocker / "out"),
                          "--quick", "--no-progress"], repeat=1)
    lines = len(proc.stderr.strip().splitlines())
    rows = [("reproduce into an OUTDIR it cannot create", f"{dt:.2f}", "2",
             f"exit {proc.returncode}, {lines} stderr line(s)")]
    t_np, _ = _best([sys.executable, "-c", "import numpy"])
    probe = ("import sys, drilltutor; print(sorted({m.split('.')[0] for m in sys.modules} & "
             "{'cvxpy', 'sympy', 'matplotlib'}))")
    t_dt, proc = _best([sys.executable, "-c", probe])
    rows.append(("import drilltutor / import numpy", f"{t_dt / t_np:.2f}x", "2x",
                 f"{t_dt:.3f} s vs {t_np:.3f} s; heavy loaded: {proc.stdout.strip()}"))
    return rows


def main() -> None:
    modes = [True] if "--quick-only" in sys.argv else [True, False]
    rows = [("case", "seconds", "target", "result"), *_startup_rows()]
    detail = []
    tab = _timing.Table("reproduce")
    for r in rows[1:]:
        tab.add(r[0].strip(), value=r[1], target=r[2], note=r[3])
    for quick in modes:
        with tempfile.TemporaryDirectory() as tmp:
            tim_, rc, js = _run(Path(tmp), quick)
            dt = tim_.wall_best
            files = len(list(Path(tmp).iterdir()))
        name = "reproduce --quick" if quick else "reproduce (full)"
        errors = len(js.get("errors", [])) + len(js.get("figure_errors", []))
        rows.append((name, f"{dt:.1f}", "60" if quick else "600",
                     f"exit {rc}, {files} files, {errors} errors"))
        tab.add(name, tim_, target="60 wall" if quick else "600 wall",
                note=f"exit {rc}, {files} files, {errors} errors")
        tim = js.get("timings_s", {})
        steps = [(f"item {k}", v) for k, v in tim.get("items", {}).items()]
        steps += [(f"figure {k}", v) for k, v in tim.get("figures", {}).items()]
        for step, sec in sorted(steps, key=lambda kv: -kv[1])[:6]:
            detail.append((f"  {name}: {step}", f"{sec:.1f}", "", ""))
    rows += detail
    for r in detail:
        tab.add(r[0].strip(), value=r[1], note="seconds (the run's own numbers.json)")
    widths = [max(len(r[i]) for r in rows) for i in range(4)]
    for k, r in enumerate(rows):
        print("  ".join(c.ljust(w) for c, w in zip(r, widths, strict=True)).rstrip())
        if k == 0:
            print("  ".join("-" * w for w in widths))
    tab.emit()


if __name__ == "__main__":
    main()
