"""Speed of drilltutor.models (run as a script; prints a table).

Rows (each timed in fresh processes for this checkout and for the baseline
``_timing.BASE_REF`` in the same run, imports and kernel loading outside the clock):

* ns per cell-step of one Filippov run (400 cells, 100 s) recording every step and every
  100th step, against the fused-loop limit: a compiled loop with the interior arithmetic of
  one step over contiguous arrays, measured here (target: within 3x of it);
* single runs (80 and 400 cells; targets 0.3 s and 1 s), a batch of 64 (target 3 s), the
  batch on one thread, the numpy reference, the first-order scheme (numpy and compiled);
* cold start: ``simulate`` in a fresh process with an empty numba cache (``NUMBA_CACHE_DIR``
  a new folder: every kernel compiled) and with the warm cache, for a single run, a batch
  (the threaded driver) and the compiled first-order scheme.

Run: ``PYTHONPATH=src .venv/bin/python benchmarks/bench_simulate.py [--no-cold]``
"""

from __future__ import annotations

import os
import sys
import tempfile
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

import _timing  # noqa: E402

SETUP = """
import numpy as np
import numba
from drilltutor.models import Filippov, FirstOrder, SaveAt, simulate
from drilltutor.operating import OperatingPoint
pts = [OperatingPoint(omega0=om) for om in np.linspace(2.0, 20.0, 64)]
simulate(t_end=1.0)
simulate(pts[:2], t_end=1.0)
"""

CASES = [  # (case, body, k, target, cells, steps per run x members)
    ("single 400 cells, 100 s, record every step",
     "simulate(t_end=100.0, scheme=Filippov(400)).t.size", 5, "", 400),
    ("single 400 cells, 100 s, record every 100th",
     "simulate(t_end=100.0, scheme=Filippov(400), save=SaveAt(every=100)).t.size", 5, "", 400),
    ("single 80 cells, 100 s", "simulate(t_end=100.0, scheme=Filippov(80)).t.size", 5,
     "0.3 wall", 80),
    ("single 400 cells, 100 s (target)", "simulate(t_end=100.0, scheme=Filippov(400)).t.size",
     3, "1 wall", 400),
    ("batch of 64, 100 s, 80 cells", "len(simulate(pts, t_end=100.0))", 3, "3 wall", 80),
    ("  same, 1 thread", """
numba.set_num_threads(1)
len(simulate(pts, t_end=100.0))""", 3, "", 80),
    ("batch of 64, numpy reference",
     "len(simulate(pts, t_end=100.0, scheme=Filippov(backend='numpy')))", 2, "", 80),
    ("batch of 64, first-order (numpy)",
     "len(simulate(pts, t_end=100.0, scheme=FirstOrder()))", 2, "", 80),
]
FIRST_ORDER_NUMBA = ("batch of 64, first-order (compiled)", """
simulate(pts[:2], t_end=1.0, scheme=FirstOrder(backend='numba'))
len(simulate(pts, t_end=100.0, scheme=FirstOrder(backend='numba')))""", 3, "", 80)

LIMIT = """
import numba, numpy as np
@numba.njit(cache=False)
def steps(u, v, n_steps, a, kap):
    n = u.shape[1] - 1
    for _ in range(n_steps):
        u0, u1, v0, v1 = u[0], u[1], v[0], v[1]
        for j in range(1, n):
            p0 = u0[j + 1] - (u0[j + 1] + u1[j + 1]) * a
            p1 = u1[j - 1] - (u0[j - 1] + u1[j - 1]) * a
            S = (p0 + p1) * kap
            v0[j] = p0 - S
            v1[j] = p1 - S
        v0[0], v1[n] = v0[1], v1[n - 1]
        u, v = v, u
    return u[0, 1]
u = np.random.default_rng(0).uniform(-1, 1, (2, 401)); v = u.copy()
steps(u, v, 10, 1e-3, 1e-3)
"""
LIMIT_BODY = "steps(u, v, 62970, 1e-3, 1e-3)"
N_STEPS_400 = 62970  # steps of 100 s at 400 cells (the result's t.size - 1)

COLD = {
    "simulate (single run)": "from drilltutor.models import simulate; simulate(t_end=1.0)",
    "simulate (batch, threaded)": ("from drilltutor.models import simulate\n"
                                   "from drilltutor.operating import OperatingPoint\n"
                                   "simulate([OperatingPoint(), OperatingPoint(omega0=3.0)],"
                                   " t_end=20.0)"),
    "first-order compiled": ("from drilltutor.models import simulate, FirstOrder\n"
                             "simulate(t_end=1.0, scheme=FirstOrder(backend='numba'))"),
}


def _cold_rows(tab: _timing.Table, src: str, label: str) -> None:
    for name, code in COLD.items():
        with tempfile.TemporaryDirectory() as cache:
            env = dict(os.environ, PYTHONPATH=src, NUMBA_CACHE_DIR=cache)
            env.pop(_timing.ENV_JSON, None)
            cmd = [sys.executable, "-c", code]
            cold = _timing.measure_process(cmd, k=1, env=env)
            warm = _timing.measure_process(cmd, k=3, env=env)
        tab.add(f"cold start {label}: {name}, empty cache", cold)
        tab.add(f"cold start {label}: {name}, warm cache", warm)


def main() -> None:
    new, old = _timing.here_src(), _timing.base_src()
    tab = _timing.Table("simulate")
    lim = _timing.measure_in(new, LIMIT, LIMIT_BODY, k=5)
    ns_lim = 1e9 * lim.cpu_median / (N_STEPS_400 * 401)
    tab.add("fused-loop limit, 400 cells x 62970 steps", lim,
            note=f"{ns_lim:.2f} ns per cell-step")
    for case, body, k, target, cells in CASES:
        t = _timing.measure_in(new, SETUP, body, k=k)
        b = _timing.measure_in(old, SETUP, body, k=k)
        note = ""
        if case.startswith("single 400 cells, 100 s, record"):
            ns, ns_b = (1e9 * x.cpu_median / (N_STEPS_400 * (cells + 1)) for x in (t, b))
            note = (f"{ns:.2f} ns per cell-step (before {ns_b:.2f}); {ns / ns_lim:.1f}x the "
                    "limit (target <= 3x)")
        tab.add(case, t, baseline=b, target=target, note=note)
    case, body, k, target, _ = FIRST_ORDER_NUMBA
    t = _timing.measure_in(new, SETUP, body, k=k)
    b = _timing.measure_in(old, SETUP, "len(simulate(pts, t_end=100.0, scheme=FirstOrder()))",
                           k=2)
    tab.add(case, t, baseline=b, note="baseline: the numpy first-order stepper")
    if "--no-cold" not in sys.argv:
        _cold_rows(tab, new, "now")
        _cold_rows(tab, old, "before")
    tab.emit()


if __name__ == "__main__":
    main()
