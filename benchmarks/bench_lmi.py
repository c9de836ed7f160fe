"""LMI solves: Clarabel directly vs through cvxpy, and Theorem 2's tau0 search (prints a table).

Rows (each timed in a fresh process; issue 21 items 3 and 4, issue 20 item 8):

* Theorem 1 re-solve at N = 0, 1, 2, 5 (new ``mu`` each call, the numpy re-check included):
  the Clarabel-direct backend (the default) against the cvxpy backend of the same checkout
  (the reference path, ``Theorem1LMI.backend = "cvxpy"``) and against the code before this
  work (``BEFORE``); the note gives Clarabel's own solve time and the share of the wall
  time spent outside it (the per-solve overhead);
* Theorem 2 re-solve at N = 0, 1, 2, 5 at the paper's point, for ``STICK_VALID`` and
  ``PAPER`` (at the ``tau0`` and in the state unit of the preset's searched bound; a new
  ``tau0`` each call; the numpy re-check included), phase 1 (maximise ``eps``) and phase 2
  (maximise the common margin): the Clarabel-direct backend (the default) against the cvxpy
  backend (``practical_bound(..., backend="cvxpy")``, the reference path).  The note gives
  the CPU time spent inside Clarabel (its constructor and ``solve``, ``time.process_time``
  around them), Clarabel's own reported solve time (wall: inflated on a loaded machine) and
  the share of the call's CPU spent outside Clarabel (cvxpy's parameter application,
  problem building and unpacking, or the direct path's sparse sum, plus the re-check);
* Theorem 2's ``tau0`` search at the paper's point, N = 0..7, for ``STICK_VALID`` and the
  paper's LMI with the optimal search (``PAPER.replace(tau0_search="optimal")``): every LMI
  solve counted (trials, unit rescalings, phase 2), before and now, and the bounds; the
  same searches on the cvxpy backend, and the paper's own search (``PAPER``, N = 0..5) on
  both backends.

The machine is shared: every time is an upper bound (the shares too, since cvxpy's Python
overhead and Clarabel's compiled code are slowed differently by a busy cache).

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

RESOLVE2 = """
import statistics, time
import clarabel
from drilltutor.practical import PAPER, STICK_VALID, build_practical, practical_bound
from drilltutor.practical._lmi import _Evaluator
inside = {{"cpu": 0.0, "own": 0.0}}
_Real = clarabel.DefaultSolver
class _Timed:
    def __init__(self, *a, **k):
        c = time.process_time()
        self._s = _Real(*a, **k)
        inside["cpu"] += time.process_time() - c
    def solve(self):
        c = time.process_time()
        sol = self._s.solve()
        inside["cpu"] += time.process_time() - c
        inside["own"] += sol.solve_time
        return sol
    def __getattr__(self, name):
        return getattr(self._s, name)
clarabel.DefaultSolver = _Timed
opts = {{"stick_valid": STICK_VALID, "paper": PAPER}}[{preset!r}]
ref = practical_bound({N}, options=opts)
ev = _Evaluator(build_practical({N}), opts, backend={backend!r})
unit = ref.X_bound
first = ev._once(ref.tau0, unit)
eps_lo = 0.999 * first["eps_solve"] if {phase} == 2 else None
ev._once(ref.tau0, unit, eps_lo)
state = {{"k": 0, "cpu": [], "in": [], "own": []}}
"""
RESOLVE2_BODY = """
state["k"] += 1
inside["cpu"] = inside["own"] = 0.0
c = time.process_time()
r = ev._once(ref.tau0 * (1 + 1e-6 * state["k"]), unit, eps_lo)
state["cpu"].append(time.process_time() - c)
state["in"].append(inside["cpu"])
state["own"].append(inside["own"])
med = statistics.median
(med(state["cpu"]), med(state["in"]), med(state["own"]), r["verdict"], r["X_raw"])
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
OPTS = {"stick_valid": STICK_VALID, "paper_optimal": PAPER.replace(tau0_search="optimal"),
        "paper": PAPER}
def run(name, **kw):
    out = []
    for N in range(6 if name == "paper" else 8):
        b = practical_bound(N, options=OPTS[name], **kw)
        out.append((round(b.X_bound, 1), made[-1].solves))
    return out
"""


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--no-search", action="store_true", help="skip the tau0-search rows")
    ap.add_argument("--only-theorem2", action="store_true",
                    help="only the Theorem 2 rows (no Theorem 1 re-solves, no before rows)")
    ap.add_argument("--k", type=int, default=9, help="re-solves per row")
    args = ap.parse_args()
    new, old = _timing.here_src(), _timing.base_src(BEFORE)
    tab = _timing.Table("lmi")
    for N in () if args.only_theorem2 else (0, 1, 2, 5):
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
    for preset in ("stick_valid", "paper"):
        for N in (0, 1, 2, 5):
            for phase in (1, 2):
                for backend, label in (("clarabel", "Clarabel direct"), ("cvxpy", "cvxpy")):
                    t = _timing.measure_in(new, RESOLVE2.format(preset=preset, N=N, phase=phase,
                                                                backend=backend),
                                           RESOLVE2_BODY, k=args.k)
                    cpu, inside, own, verdict, x = eval(t.out)  # noqa: S307 - our own child's repr
                    tab.add(f"Theorem 2 re-solve {preset} N={N} phase {phase}, {label}", t,
                            note=f"CPU {cpu * 1e3:.1f} ms, in Clarabel {inside * 1e3:.1f} ms "
                                 f"(its own clock {own * 1e3:.1f} ms), outside it "
                                 f"{100 * (1 - inside / cpu):.0f} % of the CPU; {verdict}, "
                                 f"X = {x:.6g}")
    if not args.no_search:
        for name in () if args.only_theorem2 else ("stick_valid", "paper_optimal"):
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
        for name in ("stick_valid", "paper_optimal", "paper"):
            ns = "N=0..5" if name == "paper" else "N=0..7"
            d = _timing.measure_in(new, SEARCH, f"run({name!r})", k=1, warmup=0)
            c = _timing.measure_in(new, SEARCH, f"run({name!r}, backend='cvxpy')", k=1,
                                   warmup=0)
            dd, cc = eval(d.out), eval(c.out)  # noqa: S307 - our own child's repr
            tab.add(f"tau0 search {name}, {ns}, Clarabel direct", d, baseline=c,
                    note="solves " + " ".join(str(n) for _, n in dd) + "; X "
                         + " ".join(f"{x:g}" for x, _ in dd))
            tab.add(f"tau0 search {name}, {ns}, cvxpy backend", c,
                    note="solves " + " ".join(str(n) for _, n in cc) + "; X "
                         + " ".join(f"{x:g}" for x, _ in cc))
    print(_timing.machine())
    tab.emit()


if __name__ == "__main__":
    main()
