"""Benchmarks of drilltutor.practical (Theorem 2): prints a table.

Targets: one X_bound at N = 5 <= 2 s (optimal tau0 search); the Fig. 11a curve of 30
points at N = 5 <= 60 s on two worker processes.  The X_bound rows are timed in fresh
processes for this checkout and for the baseline (``_timing.BASE_REF``) in the same run;
the Fig. 11a baseline only with ``--curve-baseline`` (it is the longest row).

Run: ``PYTHONPATH=src .venv/bin/python benchmarks/bench_practical.py [--points 30]
[--curve-baseline]``
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

import _timing  # noqa: E402

SETUP = """
import cvxpy
from drilltutor.practical import PAPER, STICK_VALID, practical_bound
opts = {preset}.replace(tau0_search={search!r})
"""
BODY = """
b = practical_bound(5, None, options=opts)
(b.n_solves, float(f"{b.X_bound:.6g}"), b.verdict)
"""
CURVE_SETUP = """
import multiprocessing
from concurrent.futures import ProcessPoolExecutor
import numpy as np
import cvxpy
from drilltutor.practical import PAPER, bound_curve
ki = np.linspace(0.5, 16.0, {points})
"""
CURVE_BODY = """
with ProcessPoolExecutor(max_workers=2, mp_context=multiprocessing.get_context("spawn")) as ex:
    c = bound_curve(5, parameter="ki", values=ki, options=PAPER.replace(tau0_search="optimal"),
                    executor=ex, progress=False)
(float(np.nanmin(c.x_bound)), float(np.nanmax(c.x_bound)))
"""


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--points", type=int, default=30)
    ap.add_argument("--curve-baseline", action="store_true")
    args = ap.parse_args()
    new, old = _timing.here_src(), _timing.base_src()
    tab = _timing.Table("practical")
    for search in ("paper", "optimal"):
        for preset in ("PAPER", "STICK_VALID"):
            setup = SETUP.format(preset=preset, search=search)
            t = _timing.measure_in(new, setup, BODY, k=3, warmup=1)
            b = _timing.measure_in(old, setup, BODY, k=3, warmup=1)
            tab.add(f"X_bound N=5 {preset}, {search} search", t, baseline=b, target="2",
                    note=f"(solves, X_bound, verdict) {t.out}, before {b.out}")
    setup = CURVE_SETUP.format(points=args.points)
    t = _timing.measure_in(new, setup, CURVE_BODY, k=1, warmup=0)
    b = _timing.measure_in(old, setup, CURVE_BODY, k=1, warmup=0) if args.curve_baseline \
        else None
    tab.add(f"Fig. 11a {args.points} points N=5, optimal, 2 processes", t, baseline=b,
            target="60 wall", note=f"X_bound range {t.out}; CPU includes the workers")
    tab.emit()


if __name__ == "__main__":
    main()
