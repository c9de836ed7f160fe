"""Benchmark of drilltutor.sharp: best_bound at N = 5 (target < 10 s) and the methods table.

``best_bound`` is timed in a fresh process for this checkout and for the baseline
(``_timing.BASE_REF``) in the same run (imports and a warm-up call outside the clock).

Run: ``OMP_NUM_THREADS=1 PYTHONPATH=src python benchmarks/bench_sharp.py [--full]``.
``--full`` adds the slow ``piecewise`` method and an Omega0 sweep of best_bound against the
simulated attractor.
"""

from __future__ import annotations

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

import _timing  # noqa: E402

SETUP = """
from drilltutor.operating import OperatingPoint
from drilltutor.sharp import best_bound
best_bound(1, OperatingPoint())
"""
BODY = """
b = best_bound(5, OperatingPoint())
(round(b.bound_H, 6), b.method, b.verdict)
"""


def main(full: bool = False) -> None:
    from drilltutor.operating import OperatingPoint
    from drilltutor.sharp import METHODS, best_bound, compare_methods, simulated_attractor

    tab = _timing.Table("sharp")
    t = _timing.measure_in(_timing.here_src(), SETUP, BODY, k=3, warmup=0)
    b = _timing.measure_in(_timing.base_src(), SETUP, BODY, k=3, warmup=0)
    tab.add("best_bound N=5, paper point", t, baseline=b, target="< 10 s",
            note=f"{t.out} (before {b.out})")
    methods = METHODS if full else tuple(m for m in METHODS if m != "piecewise")
    tm = _timing.measure(lambda: compare_methods(5, OperatingPoint(), methods=methods), k=1)
    tab.add(f"compare_methods N=5 ({len(methods)} methods)", tm)
    tab.emit()
    print(tm.out.text())
    if not full:
        return
    print("\nOmega0 sweep (N = 5): best bound vs simulated attractor")
    print(f"{'Omega0':>7} {'bound_H':>9} {'method':>8} {'attractor':>10} {'ratio':>6}")
    for om in (3.0, 5.0, 8.0, 12.0, 18.0, 25.0):
        pt = OperatingPoint(omega0=om)
        bb = best_bound(5, pt)
        att = simulated_attractor(pt, t_end=300.0).worst
        # no stick-slip from any initial condition: the ratio is meaningless
        ratio = f"{bb.bound_H / att:>6.2f}" if att > 1e-2 else f"{'-':>6}"
        ok = "" if att < bb.bound_H else "  BOUND BELOW ATTRACTOR"
        print(f"{om:>7g} {bb.bound_H:>9.2f} {bb.method:>8} {att:>10.2e} {ratio}{ok}")


if __name__ == "__main__":
    main(full="--full" in sys.argv)
