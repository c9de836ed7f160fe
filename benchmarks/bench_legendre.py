"""Timing of the sympy derivations in drilltutor.legendre.symbolic (cold cache, one process).

Run: .venv/bin/python benchmarks/bench_legendre.py
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

import numpy as np

from drilltutor.legendre import numeric, symbolic, verify

sys.path.insert(0, str(Path(__file__).resolve().parent))

import _timing  # noqa: E402


def _time(fn, *args, **kw) -> float:
    t0 = time.perf_counter()
    fn(*args, **kw)
    return time.perf_counter() - t0


def main() -> None:
    print(f"{'N':>3} {'ell [s]':>9} {'ibp [s]':>9} {'ansatz [s]':>11} {'lambdify [s]':>13} "
          f"{'numpy [ms]':>11} {'PDE check [ms]':>15}")
    for N in (0, 2, 4, 8, 12):
        t_ell = _time(symbolic.symbolic_ell, N)
        t_ibp = _time(symbolic.symbolic_lemma_matrices, N)
        t_ans = _time(symbolic.symbolic_lemma_matrices, N, method="ansatz")
        t_lam = _time(symbolic.lambdify_lemma_matrices, N)
        t_np = 1e3 * _time(numeric.lemma_matrices, N, 1.57, 0.27)
        t_pde = 1e3 * _time(verify.lemma_residual_pde, N, 1.57, 0.27, rng=0)
        print(f"{N:3d} {t_ell:9.3f} {t_ibp:9.3f} {t_ans:11.3f} {t_lam:13.3f} {t_np:11.3f} "
              f"{t_pde:15.2f}")
    xs = np.linspace(0, 1, 401)
    ts = np.linspace(0, 1, 401)
    chi = verify.modal_solution(xs, ts, 1.57, 0.27)
    t = _time(verify.lemma_residual_along, xs, ts, chi, 8, 1.57, 0.27)
    print(f"lemma_residual_along, 401 x 401 grid, N = 8: {1e3 * t:.1f} ms")
    tab = _timing.Table("legendre")
    tab.add("lemma_matrices N=8 (numpy)",
            _timing.measure(lambda: numeric.lemma_matrices(8, 1.57, 0.27), k=9))
    tab.add("lemma_residual_along 401 x 401, N=8",
            _timing.measure(lambda: verify.lemma_residual_along(8, xs, ts, chi, 1.57, 0.27), k=3))
    tab.emit()


if __name__ == "__main__":
    main()
