"""Benchmark of ``drilltutor analyze`` per shipped rig: serial, 2 workers, a dask LocalCluster.

Run: ``.venv/bin/python benchmarks/bench_analyze.py [--N 5] [--bound best|stick|none]
[--points 3] [--workers 2]``.  Each rig is analysed at its default grid (``--points`` set
points over its ``set_point.range``) three ways; the columns are wall times [s] and whether
the parallel results equal the serial one (they must).  Target: the default analysis (N = 5,
best bound, 3 set points) of one rig under 60 s on 2 workers.
"""

from __future__ import annotations

import argparse
import multiprocessing as mp
import os
import time
from concurrent.futures import ProcessPoolExecutor

from drilltutor.analyze import AnalyzeOptions, analyze
from drilltutor.rig import load_rig, shipped_rigs


def _timed(fn):
    t0 = time.perf_counter()
    out = fn()
    return out, time.perf_counter() - t0


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--N", type=int, default=5)
    ap.add_argument("--bound", default="best")
    ap.add_argument("--points", type=int, default=3)
    ap.add_argument("--workers", type=int, default=2)
    args, _ = ap.parse_known_args()  # run_all.py passes every script the same flags
    opts = AnalyzeOptions(N=args.N, bound=args.bound)
    load0 = os.getloadavg()[0]
    rows = []
    try:
        import distributed
    except ImportError:
        distributed = None
    with ProcessPoolExecutor(args.workers, mp_context=mp.get_context("spawn")) as pool:
        cluster = client = None
        if distributed is not None:
            cluster = distributed.LocalCluster(n_workers=args.workers, processes=True,
                                               threads_per_worker=1, dashboard_address=None)
            client = distributed.Client(cluster)
        # warm both pools (imports, numba compilation) before timing
        warm = AnalyzeOptions(N=0, bound="none", t_end=10.0, cells=20)
        analyze("paper", [5.0, 6.0], options=warm, executor=pool)
        if client is not None:
            analyze("paper", [5.0, 6.0], options=warm, executor=client.get_executor())
        for name in shipped_rigs():
            rig = load_rig(name)
            lo, hi = rig.omega0_range
            speeds = [lo + (hi - lo) * i / max(1, args.points - 1) for i in range(args.points)]
            serial, t_s = _timed(lambda: analyze(rig, speeds, options=opts))  # noqa: B023
            par, t_p = _timed(lambda: analyze(rig, speeds, options=opts,  # noqa: B023
                                              executor=pool))
            t_d, same_d = float("nan"), "-"
            if client is not None:
                dk, t_d = _timed(lambda: analyze(rig, speeds, options=opts,  # noqa: B023
                                                 executor=client.get_executor()))
                same_d = "yes" if dk == serial else "NO"
            rows.append((name, len(speeds), t_s, t_p, "yes" if par == serial else "NO", t_d,
                         same_d))
        if client is not None:
            client.close()
            cluster.close()
    print(f"analyze per rig: N={args.N}, bound={args.bound}, {args.points} set points, "
          f"{args.workers} workers; {os.cpu_count()} cores, load average (1 min) "
          f"{load0:.1f} at the start, {os.getloadavg()[0]:.1f} at the end")
    print(f"{'rig':8} {'points':>6} {'serial s':>9} {'pool s':>8} {'= serial':>8} "
          f"{'dask s':>8} {'= serial':>8}")
    for r in rows:
        print(f"{r[0]:8} {r[1]:6d} {r[2]:9.1f} {r[3]:8.1f} {r[4]:>8} {r[5]:8.1f} {r[6]:>8}")


if __name__ == "__main__":
    main()
