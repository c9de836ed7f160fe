"""Response time of every chapter's explorer with a kernel (issue 16's targets).

    .venv/bin/python benchmarks/bench_explorers.py [--repeat 3] [--only lumped_explorer]

For each explorer of ``drilltutor.explorers``: the time of a live answer at the defaults moved
off the precomputed grid (uncached, what a reader waits for after moving a control), the best
and median wall time of ``--repeat`` such answers (each at a fresh value) and their median CPU
time (this process, every thread), the same at the explorer's heaviest setting (``HEAVIEST``
below), and the load average when the row started.  On a shared machine the wall time is about
the CPU time times load / cores; the CPU time is what the code costs.  The first answer of a
process also pays one-off costs (numba compilation, imports): it is reported apart as "first".
Targets: 1 s at the defaults (0.5 s for a simulation), the heaviest setting
busy-but-responsive (no target: the explorer shows "computing…").
"""

from __future__ import annotations

import argparse
import os
import statistics
import time

from drilltutor.explorers import available

#: per explorer, the heaviest setting a reader can choose (beyond the defaults); a list gives
#: several (one row each after the first)
HEAVIEST = {
    "lumped_explorer": {"omega0": 25.0, "kp": 1e-4},
    "distributed_explorer": {"cells": 320},
    "theorem1_explorer": {"N": 5},
    "practical_explorer": [{"N": 8}, {"method": "shifted"}, {"method": "nested"},
                           {"N": 8, "method": "nested"}],
    "closed_loop_explorer": {"delay": 0.1},
    "bode_explorer": {"gamma_t": 2.0},
    "design_explorer": {"kp": 1e-2},
    "stick_slip_explorer": {"omega0": 2.0},
    "legendre_explorer": {"N": 40},
}
#: explorers whose compute is a simulation (target 0.5 s instead of 1 s)
SIMULATIONS = {"lumped_explorer", "distributed_explorer", "stick_slip_explorer"}


def _nudged(ex, k: int, base: dict) -> dict:
    """The values ``base`` with every slider moved off the grid by a small, distinct step."""
    from drilltutor.explorer import Slider

    out = dict(base)
    for c in ex.controls:
        # a slider with its own step (a delay in steps of 20 ms) only reaches its steps: not
        # nudged (an off-step value such as a 0.7 ms delay is no state a reader can choose)
        if isinstance(c, Slider) and not c.integer and c.step is None and c.name not in base:
            span = c.hi - c.lo
            v = ex.defaults()[c.name] * (1 + 0.013 * (k + 1)) if c.log \
                else ex.defaults()[c.name] + 0.0071 * (k + 1) * span
            out[c.name] = min(max(v, c.lo), c.hi)
    return out


def _times(ex, repeat: int, base: dict) -> tuple[list[float], list[float]]:
    """Wall and CPU seconds of ``repeat`` uncached answers near ``base``."""
    walls, cpus = [], []
    for k in range(repeat):
        c0 = time.process_time()
        walls.append(ex.respond(**_nudged(ex, k, base)).seconds)
        cpus.append(time.process_time() - c0)
    return walls, cpus


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--only", default=None)
    args = ap.parse_args()
    load = os.getloadavg()
    print(f"cores {os.cpu_count()}, load average {load[0]:.2f} {load[1]:.2f} {load[2]:.2f}")
    head = ("explorer", "load", "first [s]", "defaults wall best [s]", "median [s]",
            "cpu median [s]", "target [s]", "heaviest", "wall best [s]", "cpu [s]")
    rows = []
    for name, factory in available().items():
        if args.only and name != args.only:
            continue
        row_load = os.getloadavg()[0]
        ex = factory()
        first = ex.respond(**_nudged(ex, 99, {})).seconds
        d, dc = _times(ex, args.repeat, {})
        settings = HEAVIEST.get(name, {})
        settings = settings if isinstance(settings, list) else [settings]
        for k, heavy in enumerate(settings):
            h, hc = _times(ex, max(1, args.repeat // 2), heavy) if heavy else ([], [])
            cells = ((name, f"{row_load:.1f}", f"{first:.3f}", f"{min(d):.3f}",
                      f"{statistics.median(d):.3f}", f"{statistics.median(dc):.3f}",
                      "0.5" if name in SIMULATIONS else "1.0") if k == 0
                     else (name, f"{os.getloadavg()[0]:.1f}", *(["″"] * 5)))
            rows.append((*cells,
                         ", ".join(f"{a}={v:g}" if not isinstance(v, str) else f"{a}={v}"
                                   for a, v in heavy.items()) or "-",
                         f"{min(h):.3f}" if h else "-",
                         f"{statistics.median(hc):.3f}" if hc else "-"))
    widths = [max(len(str(r[i])) for r in (head, *rows)) for i in range(len(head))]
    for r in (head, *rows):
        print("  ".join(str(v).ljust(w) for v, w in zip(r, widths, strict=True)))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
