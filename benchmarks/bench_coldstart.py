"""First use in a fresh process (issue 21 item 5; prints a table).

Each row is one whole fresh process (``python -c ...``, CPU of the waited-for child and
wall), for this checkout and for the baseline ``_timing.BASE_REF`` in the same run:

* ``import drilltutor`` alone (the floor every first use pays);
* ``simulate`` (one run of 1 s), a batch of two runs of 60 s (enough work for the batch to
  run on threads: ``_kernel.PARALLEL_MIN_WORK``; before, numba's ``parallel=True`` driver)
  and the first move of an explorer (``distributed_explorer`` and ``lumped_explorer``: one
  ``respond`` off the defaults, what a reader's first slider move computes), each with an
  empty numba cache (``NUMBA_CACHE_DIR`` a new temporary folder: every kernel compiled, one
  process per folder, ``k`` folders) and with the warm cache (the same folder again);
* a Theorem 1 solve (no numba: cvxpy or Clarabel's import and first solve).

An empty cache costs the baseline about a minute of CPU over its rows, so ``k`` is 1 by
default (about three minutes at rest on two cores); ``--only`` keeps the rows whose name
holds a word.  On a loaded machine every figure is an upper bound (the load is printed).

Run: ``PYTHONPATH=src .venv/bin/python benchmarks/bench_coldstart.py [--k 1] [--no-base]
[--only batch]`` (``DRILLTUTOR_BENCH_BASE=<ref>`` another baseline commit)
"""

from __future__ import annotations

import argparse
import os
import sys
import tempfile
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

import _timing  # noqa: E402

_EXPLORER = ("from drilltutor.explorers import available\n"
             "ex = available()[{name!r}]()\n"
             "v = dict(ex.defaults()); v['omega0'] = 6.0\n"
             "ex.respond(**v)")

CASES = {
    "import drilltutor": ("import drilltutor", False),
    "simulate, single run 1 s": ("from drilltutor.models import simulate; simulate(t_end=1.0)",
                                 True),
    "simulate, batch of 2 x 60 s (threads)": (
        "from drilltutor.models import simulate\n"
        "from drilltutor.operating import OperatingPoint\n"
        "simulate([OperatingPoint(), OperatingPoint(omega0=3.0)], t_end=60.0)", True),
    "first move, distributed_explorer": (_EXPLORER.format(name="distributed_explorer"), True),
    "first move, lumped_explorer": (_EXPLORER.format(name="lumped_explorer"), True),
    "Theorem 1 solve N=2": ("from drilltutor.theorem1 import stability\n"
                            "from drilltutor.operating import Gains\n"
                            "stability(2, Gains(1e-3, 10.0))", False),
}


def _failed(tab: _timing.Table, case: str, ts: list[_timing.Timing]) -> bool:
    """A row whose child process failed (e.g. a baseline without that function): shown as
    failed with the last line of its error, not timed."""
    bad = [t.out for t in ts if t.out.returncode != 0]
    if bad:
        last = (bad[0].stderr.strip().splitlines() or ["?"])[-1]
        tab.add(case, value="failed", note=last[:80])
    return bool(bad)


def _rows(tab: _timing.Table, src: str, label: str, k: int,
          base: dict[str, _timing.Timing] | None, only: str = "") -> dict[str, _timing.Timing]:
    out = {}
    for name, (code, numba) in CASES.items():
        if only not in name:
            continue
        cmd = [sys.executable, "-c", code]
        if not numba:
            env = dict(os.environ, PYTHONPATH=src)
            env.pop(_timing.ENV_JSON, None)
            t = _timing.measure_process(cmd, k=k, env=env)
            if _failed(tab, f"{label}: {name}", [t]):
                continue
            out[name] = t
            tab.add(f"{label}: {name}", t, baseline=None if base is None else base.get(name))
            continue
        colds, warms = [], []
        for _ in range(k):
            with tempfile.TemporaryDirectory() as cache:
                env = dict(os.environ, PYTHONPATH=src, NUMBA_CACHE_DIR=cache)
                env.pop(_timing.ENV_JSON, None)
                colds.append(_timing.measure_process(cmd, k=1, env=env))
                warms.append(_timing.measure_process(cmd, k=1, env=env))
        if _failed(tab, f"{label}: {name}", colds + warms):
            continue
        for kind, ts in (("empty cache", colds), ("warm cache", warms)):
            t = _timing.Timing(tuple(x.cpu[0] for x in ts), tuple(x.wall[0] for x in ts),
                               ts[0].load_before, ts[-1].load_after)
            key = f"{name}, {kind}"
            out[key] = t
            tab.add(f"{label}: {key}", t, baseline=None if base is None else base.get(key))
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--k", type=int, default=1, help="fresh processes per row")
    ap.add_argument("--only", default="", help="only the rows whose name holds this")
    ap.add_argument("--no-base", action="store_true", help="skip the baseline rows")
    args = ap.parse_args()
    tab = _timing.Table("coldstart")
    base = None
    if not args.no_base:
        scratch = _timing.Table("coldstart-base")
        base = _rows(scratch, _timing.base_src(), "before", args.k, None, args.only)
    _rows(tab, _timing.here_src(), "now", args.k, base, args.only)
    print(_timing.machine())
    tab.emit()


if __name__ == "__main__":
    main()
