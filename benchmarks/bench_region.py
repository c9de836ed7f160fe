"""Benchmarks of drilltutor.region and drilltutor.hopf (prints a table; targets from issue 12).

Run: ``.venv/bin/python benchmarks/bench_region.py [--grid 40] [--workers 2] [--N 5]
[--orders]`` (``--orders`` adds the certified fraction per N = 0..6 on a small grid).
Target: the 40 x 40, N = 5 two-sided map under 120 s on 2 workers (spawn-context pool).
"""

from __future__ import annotations

import argparse
import multiprocessing as mp
import sys
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

import numpy as np

from drilltutor import hopf, region

sys.path.insert(0, str(Path(__file__).resolve().parent))

import _timing  # noqa: E402

from drilltutor import Gains


def grid(n: int) -> tuple[np.ndarray, np.ndarray]:
    """The plane of the CLI's ``stability-map``: kp in [0, 0.05], ki from -1000 to 1000."""
    n_neg = max(1, n // 4)
    kis = np.concatenate([-np.geomspace(1000.0, 0.1, n_neg), np.geomspace(0.1, 1000.0, n - n_neg)])
    return np.linspace(0.0, 0.05, n), kis


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--grid", type=int, default=40)
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--N", type=int, default=5)
    ap.add_argument("--orders", action="store_true")
    ap.add_argument("--order-grid", type=int, default=8)
    args = ap.parse_args()
    tab = _timing.Table("region")
    t = _timing.measure(lambda: hopf.critical_omega0(Gains(1e-3, 10.0)), k=3)
    c = t.out
    tab.add("critical_omega0 (kp=1e-3, ki=10)", t,
            note=f"Omega0* = {c.omega0_critical:.6g} rad/s, f = {c.frequency_hz:.6g} Hz")
    kps, kis = grid(args.grid)

    def run_map():
        with ProcessPoolExecutor(args.workers, mp_context=mp.get_context("spawn")) as ex:
            return region.two_sided_map(args.N, kps, kis, executor=ex, progress=False)

    t = _timing.measure(run_map, k=1)
    m = t.out
    tab.add(f"two_sided_map {args.grid}x{args.grid}, N={args.N}, {args.workers} workers", t,
            target="< 120 s wall", note=f"certified {m.certified_fraction:.4f} of exact "
            f"{m.exact_fraction:.4f}, certified-but-unstable {m.certified_but_unstable}; "
            "CPU includes the workers")
    for mu in (0.0, 0.005) if args.orders else ():
        kps, kis = grid(args.order_grid)

        def run_orders(mu=mu, kps=kps, kis=kis):
            with ProcessPoolExecutor(args.workers, mp_context=mp.get_context("spawn")) as ex:
                return region.fraction_by_order(kps, kis, mu=mu, executor=ex, progress=False)

        t = _timing.measure(run_orders, k=1)
        f = t.out
        tab.add(f"fraction_by_order N=0..6, mu={mu:g}, {args.order_grid}x{args.order_grid}", t,
                note=" ".join(f"N{n}:{x:.3f}" for n, x in zip(f.N_values, f.certified_fraction,
                                                              strict=True))
                + f" bad={sum(f.certified_but_unstable)}")
    tab.emit()


if __name__ == "__main__":
    main()
