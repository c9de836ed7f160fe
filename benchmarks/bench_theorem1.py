"""Benchmarks of drilltutor.theorem1 (prints a table; targets from the project issues).

Rows: one re-solve at N = 5 (against Clarabel's own solve time); Table IV (the decay rate
for N = 0..6 to 1e-7, its LMI solves counted); the kp-ki map at N = 5 on a process pool.
Each timed row is measured in a fresh process for this checkout and for the baseline
(``_timing.BASE_REF``) in the same run; the map's baseline only with ``--map-baseline``
(it doubles the longest row).

Run: ``PYTHONPATH=src .venv/bin/python benchmarks/bench_theorem1.py [--map-size 40]
[--workers 2] [--map-baseline]``.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

import _timing  # noqa: E402

SETUP = """
import numpy as np
from drilltutor import normalize
from drilltutor import theorem1 as t1
params = normalize()
"""

RESOLVE = SETUP + """
lmi = t1.Theorem1LMI(params, 1e-3, 10.0, 5)
lmi.solve(0.001)
state = {"k": 0}
"""
RESOLVE_BODY = """
state["k"] += 1
cert = lmi.solve(0.001 + 1e-5 * state["k"])
cert.solve_time
"""

TABLE_BODY = """
rs = [t1.decay_rate(N, Gains(1e-3, 10.0), params=params, tol=1e-7) for N in range(7)]
[(r.mu, r.iterations) for r in rs]
"""

MAP_SETUP = SETUP + """
import multiprocessing as mp
from concurrent.futures import ProcessPoolExecutor
kps = np.linspace(0.0, 0.02, {size})
kis = np.geomspace(0.5, 200.0, {size})
"""
MAP_BODY = """
with ProcessPoolExecutor(max_workers={workers}, mp_context=mp.get_context("spawn")) as ex:
    m = t1.stability_map(5, kps, kis, params=params, mu=0.0, executor=ex, progress=False)
int(m.feasible.sum())
"""


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--map-size", type=int, default=40)
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--map-baseline", action="store_true")
    args = ap.parse_args()
    new, old = _timing.here_src(), _timing.base_src()
    tab = _timing.Table("theorem1")

    t = _timing.measure_in(new, RESOLVE, RESOLVE_BODY, k=9)
    b = _timing.measure_in(old, RESOLVE, RESOLVE_BODY, k=9)
    tab.add("re-solve N=5", t, baseline=b, target="<= 1.5 x Clarabel",
            note=f"Clarabel's own time {float(t.out) * 1e3:.1f} ms")

    t = _timing.measure_in(new, SETUP, TABLE_BODY, k=3, warmup=1)
    b = _timing.measure_in(old, SETUP, TABLE_BODY, k=3, warmup=1)
    new_res, old_res = eval(t.out), eval(b.out)  # noqa: S307 - our own child's repr
    n_new, n_old = sum(i for _, i in new_res), sum(i for _, i in old_res)
    dmu = max(abs(a[0] - c[0]) for a, c in zip(new_res, old_res, strict=True))
    tab.add("Table IV N=0..6, tol 1e-7", t, baseline=b, target="<= 5 s",
            note=f"{n_new} LMI solves (before {n_old}); max |mu - mu_before| = {dmu:.1e}")

    setup = MAP_SETUP.format(size=args.map_size)
    body = MAP_BODY.format(workers=args.workers)
    t = _timing.measure_in(new, setup, body, k=1, warmup=0)
    b = (_timing.measure_in(old, setup, body, k=1, warmup=0) if args.map_baseline else None)
    tab.add(f"{args.map_size}x{args.map_size} map N=5, {args.workers} workers", t, baseline=b,
            target="<= 120 s wall", note=f"{t.out} feasible; CPU includes the workers")
    tab.emit()
    print("mu(N) rigorous:", ", ".join(f"N={k}: {v:.7g} ({i} solves)"
                                       for k, (v, i) in enumerate(new_res)))


if __name__ == "__main__":
    main()
