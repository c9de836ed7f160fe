"""Speed and accuracy of drilltutor.simulate (run as a script; prints a table).

Targets: 100 s of the Omega0 = 5 case at 80 cells <= 0.3 s and at 400 cells <= 1 s; a batch
of 64 runs of 100 s at 80 cells <= 3 s (and >= 10x faster than 64 single runs).
"""

from __future__ import annotations

import time

import numpy as np

from drilltutor.parameters import normalize
from drilltutor.simulate import simulate, simulate_batch


def _best(fn, repeat=3):
    best = np.inf
    out = None
    for _ in range(repeat):
        t0 = time.perf_counter()
        out = fn()
        best = min(best, time.perf_counter() - t0)
    return best, out


def main() -> None:
    p = normalize()
    rows = [("case", "time [s]", "target [s]", "note")]
    for cells, target in ((80, 0.3), (400, 1.0)):
        el, r = _best(lambda cells=cells: simulate(p, omega0=5.0, t_end=100.0, cells=cells))
        rows.append(
            (f"single, 100 s, {cells} cells", f"{el:.3f}", f"{target}", f"{r.t.size - 1} steps")
        )
    oms = np.linspace(2.0, 20.0, 64)
    el_b, _ = _best(lambda: simulate_batch(p, omega0=oms, t_end=100.0, cells=80), repeat=1)
    t0 = time.perf_counter()
    for om in oms[:8]:
        simulate(p, omega0=float(om), t_end=100.0, cells=80)
    el_s = (time.perf_counter() - t0) * 8
    rows.append(
        (
            "batch of 64, 100 s, 80 cells",
            f"{el_b:.3f}",
            "3.0",
            f"64 single runs ~{el_s:.2f} s (x{el_s / el_b:.1f})",
        )
    )
    # accuracy: error against a 4x refined run (same physical times)
    for linear in (True, False):
        kw = dict(omega0=5.0, t_end=100.0, linear=linear)
        ref = simulate(p, cells=320, **kw)
        r = simulate(p, cells=80, **kw)
        zr = ref.z1[: 4 * r.t.size - 3 : 4]
        m = min(zr.size, r.z1.size)
        err = np.max(np.abs(zr[:m] - r.z1[:m]))
        sr, s80 = ref.limit_cycle_stats(), r.limit_cycle_stats()
        note = "max |z1 - z1_ref| over 100 s"
        if s80.period is not None and sr.period is not None:
            note += f"; period {s80.period:.4f} vs {sr.period:.4f} s"
        rows.append(
            (f"80 vs 320 cells ({'linear' if linear else 'stick-slip'})", f"{err:.3g}", "", note)
        )
    w = [max(len(str(r[i])) for r in rows) for i in range(4)]
    for k, r in enumerate(rows):
        print("  ".join(str(v).ljust(w[i]) for i, v in enumerate(r)))
        if k == 0:
            print("  ".join("-" * x for x in w))


if __name__ == "__main__":
    main()
