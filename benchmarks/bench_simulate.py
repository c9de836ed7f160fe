"""Speed and accuracy of drilltutor.models (run as a script; prints a table).

Targets: 100 s of the Omega0 = 5 case at 80 cells <= 0.3 s and at 400 cells <= 1 s; a batch
of 64 runs of 100 s at 80 cells <= 3 s and >= 10x faster than 64 single runs of the
pre-rebuild engine (6.21 s measured on this machine class before the rebuild: single 0.087 s,
400 cells 0.515 s, batch of 64 1.283 s).  The compiled kernel makes a single run as fast as
one member of a serial batch; a batch now shares its members among numba's threads, so it
beats single runs of the *same* engine by at most the number of threads (the kernel's loops
over the nodes are already SIMD): that ratio is printed too, with a batch on one thread.

The "before" column: the pre-rebuild engine for the single and batch rows and for the
first-order scheme (``simulate_batch(..., scheme="paper")`` of the pre-rebuild package:
1.92 s measured on this machine class next to 2.43 s for the rebuilt scheme before its
field went member-last); the numpy reference as it was before the batch went parallel
(1.47 s, the time it must stay under).  Wall times are best of N; the CPU time is that of
the best call (the machine is shared: with its cores busy a batch gains nothing from the
threads and the wall time exceeds the CPU time; on idle cores threads make the CPU time
exceed the wall time).
The first call of a session loads (or, once per machine, compiles) the kernel; it is timed
separately and excluded from the other rows.
"""

from __future__ import annotations

import time

import numba
import numpy as np

from drilltutor.models import Filippov, FirstOrder, TorsionalModel, simulate
from drilltutor.models._kernel import threads
from drilltutor.operating import OperatingPoint

BEFORE_64_SINGLE = 6.21  # s, 64 single runs with the pre-rebuild drilltutor.simulate
BEFORE = {  # s, see the module docstring
    "single80": 0.087,
    "single400": 0.515,
    "batch": 1.283,
    "numpy": 1.47,
    "first_order": 1.92,
}


def _best(fn, repeat=3):
    """Best wall time of ``repeat`` calls and the CPU time of that call (the machine is
    shared: CPU time shows the work when other processes stretch the wall time)."""
    best, cpu = np.inf, np.inf
    out = None
    for _ in range(repeat):
        t0, c0 = time.perf_counter(), time.process_time()
        out = fn()
        el = time.perf_counter() - t0
        if el < best:
            best, cpu = el, time.process_time() - c0
    return best, cpu, out


def _row(case, el, cpu, target="", before="", note=""):
    return (case, f"{el:.3f}", f"{cpu:.3f}", f"{target}", f"{before}", note)


def _batch_rows(rows: list, pts: list) -> None:
    el_b, cpu_b, _ = _best(lambda: simulate(pts, t_end=100.0), repeat=3)
    n_threads = threads()
    numba.set_num_threads(1)
    try:
        el_1, cpu_1, _ = _best(lambda: simulate(pts, t_end=100.0), repeat=2)
    finally:
        numba.set_num_threads(n_threads)

    def singles():
        for pt in pts:
            simulate(pt, t_end=100.0)

    el_s, cpu_s, _ = _best(singles, repeat=2)
    rows.append(
        _row(
            "batch of 64, 100 s, 80 cells",
            el_b,
            cpu_b,
            3.0,
            BEFORE["batch"],
            f"{n_threads} threads ({numba.threading_layer()}); x{el_s / el_b:.1f} vs 64 single "
            f"runs now; x{BEFORE_64_SINGLE / el_b:.1f} vs 64 pre-rebuild single runs "
            f"({BEFORE_64_SINGLE} s)",
        )
    )
    rows.append(_row("  same, 1 thread", el_1, cpu_1, note=f"x{el_1 / el_b:.2f} from threads"))
    rows.append(_row("  64 single runs now", el_s, cpu_s, before=BEFORE_64_SINGLE))


def _speed_rows(rows: list) -> None:
    t0, c0 = time.perf_counter(), time.process_time()
    simulate(t_end=1.0)
    simulate([OperatingPoint(), OperatingPoint(omega0=3.0)], t_end=1.0)  # the threaded one
    el, cpu = time.perf_counter() - t0, time.process_time() - c0
    rows.append(_row("first call (kernel load)", el, cpu))
    for cells, target in ((80, 0.3), (400, 1.0)):
        el, cpu, r = _best(lambda cells=cells: simulate(t_end=100.0, scheme=Filippov(cells)), 5)
        rows.append(
            _row(
                f"single, 100 s, {cells} cells",
                el,
                cpu,
                target,
                BEFORE[f"single{cells}"],
                f"{r.t.size - 1} steps",
            )
        )
    pts = [OperatingPoint(omega0=om) for om in np.linspace(2.0, 20.0, 64)]
    _batch_rows(rows, pts)
    el_n, cpu_n, _ = _best(lambda: simulate(pts, t_end=100.0, scheme=Filippov(backend="numpy")), 3)
    rows.append(_row("batch of 64, numpy reference", el_n, cpu_n, "", BEFORE["numpy"]))
    el_p, cpu_p, _ = _best(lambda: simulate(pts, t_end=100.0, scheme=FirstOrder()), 3)
    rows.append(
        _row("batch of 64, first-order scheme", el_p, cpu_p, "", BEFORE["first_order"], "CFL 1/2")
    )


def _accuracy_rows(rows: list) -> None:
    # error against a 4x refined run (same physical times)
    for linear in (True, False):
        model = TorsionalModel(linear=linear)
        ref = simulate(model=model, scheme=Filippov(320), t_end=100.0)
        r = simulate(model=model, scheme=Filippov(80), t_end=100.0)
        zr = ref.z1[: 4 * r.t.size - 3 : 4]
        m = min(zr.size, r.z1.size)
        err = np.max(np.abs(zr[:m] - r.z1[:m]))
        sr, s80 = ref.limit_cycle_stats(), r.limit_cycle_stats()
        note = "max |z1 - z1_ref| over 100 s"
        if s80.period is not None and sr.period is not None:
            note += f"; period {s80.period:.4f} vs {sr.period:.4f} s"
        case = f"80 vs 320 cells ({'linear' if linear else 'stick-slip'})"
        rows.append((case, f"{err:.3g}", "", "", "", note))


def main() -> None:
    """Print the table."""
    rows: list = [("case", "time [s]", "cpu [s]", "target [s]", "before [s]", "note")]
    _speed_rows(rows)
    _accuracy_rows(rows)
    w = [max(len(str(r[i])) for r in rows) for i in range(6)]
    for k, r in enumerate(rows):
        print("  ".join(str(v).ljust(w[i]) for i, v in enumerate(r)))
        if k == 0:
            print("  ".join("-" * x for x in w))


if __name__ == "__main__":
    main()
