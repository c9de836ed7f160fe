"""LMI solves: Clarabel directly vs through cvxpy, and Theorem 2's tau0 search (prints a table).

Rows (each timed in a fresh process; issue 21 items 3 and 4, issue 20 item 8):

* Theorem 1 re-solve at N = 0, 1, 2, 5 (new ``mu`` each call, the numpy re-check included):
  the Clarabel-direct backend (the default) against the cvxpy backend of the same checkout
  (the reference path, ``Theorem1LMI.backend = "cvxpy"``) and against the code before this
  work (``BEFORE``); the note gives Clarabel's own solve time and the share of the wall
  time spent outside it (the per-solve overhead);
* Theorem 2's ``tau0`` search at the paper's point, N = 0..7, for ``STICK_VALID`` and the
  paper's LMI with the optimal search (``PAPER.replace(tau0_search="optimal")``): every LMI
  solve counted (trials, unit rescalings, phase 2), before and now, and the bounds.

Run: ``PYTHONPATH=src .venv/bin/python benchmarks/bench_lmi.py [--no-search]``
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

import _timing  # noqa: E402

#: The code before this work (the round's merge base): the cvxpy-only Theorem 1 and the
#: grid + Brent tau0 search.
BEFORE = "108a8f6"

RESOLVE = """
from drilltutor import normalize
from drilltutor.theorem1 import Theorem1LMI
class Cvx(Theorem1LMI):
    backend = "cvxpy"
cls = Cvx if {cvxpy} else Theorem1LMI
lmi = cls(normalize(), 1e-3, 10.0, {N})
lmi.solve(0.001)
state = {{"k": 0}}
"""
RESOLVE_BODY = """
state["k"] += 1
cert = lmi.solve(0.001 + 1e-5 * state["k"])
(cert.solve_time, cert.verdict, cert.t)
"""

SEARCH = """
import drilltutor.practical._bound as B
from drilltutor.practical import PAPER, STICK_VALID, practical_bound
made = []
_init = B._Evaluator.__init__
def _counting(self, *a, **k):
    _init(self, *a, **k)
    made.append(self)
B._Evaluator.__init__ = _counting
OPTS = {"stick_valid": STICK_VALID, "paper_optimal": PAPER.replace(tau0_search="optimal")}
def run(name):
    out = []
    for N in range(8):
        b = practical_bound(N, options=OPTS[name])
        out.append((round(b.X_bound, 1), made[-1].solves))
    return out
"""


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--no-search", action="store_true", help="skip the tau0-search rows")
    ap.add_argument("--k", type=int, default=9, help="re-solves per row")
    args = ap.parse_args()
    new, old = _timing.here_src(), _timing.base_src(BEFORE)
    tab = _timing.Table("lmi")
    for N in (0, 1, 2, 5):
        d = _timing.measure_in(new, RESOLVE.format(cvxpy=False, N=N), RESOLVE_BODY, k=args.k)
        c = _timing.measure_in(new, RESOLVE.format(cvxpy=True, N=N), RESOLVE_BODY, k=args.k)
        b = _timing.measure_in(old, RESOLVE.format(cvxpy=True, N=N).replace(
            "class Cvx(Theorem1LMI):\n    backend = \"cvxpy\"\n", "Cvx = Theorem1LMI\n"),
            RESOLVE_BODY, k=args.k)
        for label, t in (("Clarabel direct", d), ("cvxpy backend", c)):
            st, verdict, tt = eval(t.out)  # noqa: S307 - our own child's repr
            share = 1.0 - st / t.wall_median
            tab.add(f"Theorem 1 re-solve N={N}, {label}", t, baseline=b,
                    note=f"Clarabel {st * 1e3:.1f} ms, outside it {100 * share:.0f} % of "
                         f"the wall; {verdict}, t = {tt:.4g}")
    if not args.no_search:
        for name in ("stick_valid", "paper_optimal"):
            t = _timing.measure_in(new, SEARCH, f"run({name!r})", k=1, warmup=0)
            b = _timing.measure_in(old, SEARCH, f"run({name!r})", k=1, warmup=0)
            now, before = eval(t.out), eval(b.out)  # noqa: S307 - our own child's repr
            tab.add(f"tau0 search {name}, N=0..7", t, baseline=b,
                    note="solves " + " ".join(str(s) for _, s in now) + " (before "
                         + " ".join(str(s) for _, s in before) + ")")
            tab.add(f"  X_bound {name}, N=0..7", value="now",
                    note=" ".join(f"{x:g}" for x, _ in now))
            tab.add(f"  X_bound {name}, N=0..7", value="before",
                    note=" ".join(f"{x:g}" for x, _ in before))
    print(_timing.machine())
    tab.emit()


if __name__ == "__main__":
    main()
