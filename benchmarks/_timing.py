"""Timing helpers shared by every benchmark script (not part of the package).

Every figure is measured the same way: ``k`` calls, CPU time (this process and its waited-for
children, :func:`resource.getrusage`) and wall time of each, reported as best and median;
the machine's core count and its load average (:func:`os.getloadavg`) before and after; and,
where a row has a baseline measured in the same run (the old code path kept callable), the
ratio ``baseline / new`` of the median CPU times (> 1: the new path is faster).

Every script builds a :class:`Table` and calls :meth:`Table.emit`: it prints the table, and
when ``DRILLTUTOR_BENCH_JSON`` names a file it appends the rows there as JSON lines, which
``benchmarks/run_all.py`` gathers into one table.
"""

from __future__ import annotations

import json
import os
import resource
import statistics
import subprocess
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

ENV_JSON = "DRILLTUTOR_BENCH_JSON"


def _cpu() -> float:
    s = resource.getrusage(resource.RUSAGE_SELF)
    c = resource.getrusage(resource.RUSAGE_CHILDREN)
    return s.ru_utime + s.ru_stime + c.ru_utime + c.ru_stime


def load() -> tuple[float, float, float]:
    """The 1, 5 and 15 minute load averages."""
    return os.getloadavg()


def machine() -> str:
    """One line: core count and the load average now."""
    la = load()
    return f"{os.cpu_count()} cores, load {la[0]:.2f} {la[1]:.2f} {la[2]:.2f}"


@dataclass(frozen=True)
class Timing:
    """``k`` measured calls: CPU and wall seconds of each, the load around them."""

    cpu: tuple[float, ...]
    wall: tuple[float, ...]
    load_before: float
    load_after: float
    out: Any = field(default=None, repr=False, compare=False)

    @property
    def k(self) -> int:
        return len(self.wall)

    @property
    def cpu_best(self) -> float:
        return min(self.cpu)

    @property
    def cpu_median(self) -> float:
        return statistics.median(self.cpu)

    @property
    def wall_best(self) -> float:
        return min(self.wall)

    @property
    def wall_median(self) -> float:
        return statistics.median(self.wall)

    @property
    def load(self) -> float:
        return max(self.load_before, self.load_after)


def measure(fn: Callable[[], Any], k: int = 5, warmup: int = 0) -> Timing:
    """Call ``fn`` ``warmup`` times unmeasured, then ``k`` times measured."""
    for _ in range(warmup):
        fn()
    cpu, wall = [], []
    out = None
    lb = load()[0]
    for _ in range(k):
        c0, t0 = _cpu(), time.perf_counter()
        out = fn()
        wall.append(time.perf_counter() - t0)
        cpu.append(_cpu() - c0)
    return Timing(tuple(cpu), tuple(wall), lb, load()[0], out)


def measure_process(cmd: list[str], k: int = 5, env: dict | None = None) -> Timing:
    """``k`` runs of ``cmd`` in fresh processes (CPU time from the waited-for child)."""
    def run():
        return subprocess.run(cmd, capture_output=True, text=True, env=env)
    return measure(run, k)


@dataclass
class Table:
    """Rows of one benchmark script: ``(case, timing or None, target, note, baseline)``."""

    title: str
    rows: list[dict[str, Any]] = field(default_factory=list)

    def add(self, case: str, t: Timing | None = None, *, target: str = "", note: str = "",
            baseline: Timing | None = None, value: str = "") -> None:
        """One row; ``baseline`` (measured in the same run) gives the ``before/after`` ratio;
        ``value`` stands in for the times of a row that is not a timing (an error, a count)."""
        row: dict[str, Any] = {"bench": self.title, "case": case, "target": target,
                               "note": note, "value": value}
        if t is not None:
            row.update(k=t.k, cpu_best=t.cpu_best, cpu_median=t.cpu_median,
                       wall_best=t.wall_best, wall_median=t.wall_median, load=t.load)
        if baseline is not None and t is not None and t.cpu_median > 0:
            row.update(base_cpu=baseline.cpu_median, base_wall=baseline.wall_median,
                       ratio=baseline.cpu_median / t.cpu_median)
        self.rows.append(row)

    def emit(self) -> None:
        """Print the table (and append the rows as JSON lines to ``$DRILLTUTOR_BENCH_JSON``)."""
        print(f"{self.title}  [{machine()}]")
        print(format_rows(self.rows, with_bench=False))
        path = os.environ.get(ENV_JSON)
        if path:
            with open(path, "a", encoding="utf-8") as fh:
                for r in self.rows:
                    fh.write(json.dumps(r) + "\n")


def _f(x: Any, fmt: str = ".3f") -> str:
    return "" if x is None else format(x, fmt)


def format_rows(rows: list[dict[str, Any]], with_bench: bool = True) -> str:
    """The rows as an aligned text table (CPU and wall, best and median, load, ratio)."""
    head = (["bench"] if with_bench else []) + [
        "case", "k", "cpu best", "cpu med", "wall best", "wall med", "load", "before cpu",
        "x before", "target", "note"]
    lines = [head]
    for r in rows:
        val = r.get("value", "")
        times = ([str(r.get("k", "")), _f(r.get("cpu_best")), _f(r.get("cpu_median")),
                  _f(r.get("wall_best")), _f(r.get("wall_median")), _f(r.get("load"), ".2f")]
                 if "k" in r else [val, "", "", "", "", ""])
        lines.append(([r["bench"]] if with_bench else []) + [r["case"], *times,
                     _f(r.get("base_cpu")), _f(r.get("ratio"), ".2f"), r.get("target", ""),
                     r.get("note", "")])
    w = [max(len(str(line[i])) for line in lines) for i in range(len(head))]
    out = []
    for n, line in enumerate(lines):
        out.append("  ".join(str(v).ljust(w[i]) for i, v in enumerate(line)).rstrip())
        if n == 0:
            out.append("  ".join("-" * x for x in w))
    return "\n".join(out)


#: The code a baseline is measured on: the package as it was before issue 21 (a commit of
#: this repository, so a clean clone has it); ``DRILLTUTOR_BENCH_BASE`` picks another ref.
BASE_REF = "4e94391"
_ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

_CHILD = r"""
import json, sys
sys.path.insert(0, {bench!r})
import _timing
{setup}
def _fn():
{body}
t = _timing.measure(_fn, {k}, {warmup})
print("@@TIMING@@" + json.dumps([t.cpu, t.wall, t.load_before, t.load_after,
      repr(t.out)[:200]]))
"""


def base_src(ref: str | None = None) -> str:
    """The ``src`` folder of ``ref`` (default :data:`BASE_REF`) extracted once into a cache
    folder beside this file (``benchmarks/.base/<ref>/src``, ignored by git)."""
    import io
    import tarfile

    ref = ref or os.environ.get("DRILLTUTOR_BENCH_BASE", BASE_REF)
    dest = os.path.join(_ROOT, "benchmarks", ".base", ref)
    if not os.path.isdir(os.path.join(dest, "src")):
        blob = subprocess.run(["git", "-C", _ROOT, "archive", ref, "src"], capture_output=True,
                              check=True).stdout
        os.makedirs(dest, exist_ok=True)
        with tarfile.open(fileobj=io.BytesIO(blob)) as tar:
            tar.extractall(dest, filter="data")
    return os.path.join(dest, "src")


def here_src() -> str:
    """This checkout's ``src`` folder."""
    return os.path.join(_ROOT, "src")


def measure_in(src: str, setup: str, body: str, k: int = 5, warmup: int = 1,
               env: dict | None = None) -> Timing:
    """``body`` (an expression or statements; the last value is returned) timed ``k`` times
    in a fresh process importing the package from ``src``, after ``setup`` and ``warmup``
    unmeasured calls.  New and baseline code measured this way in the same run pay the same
    process, import and compile costs outside the clock."""
    import sys
    import textwrap

    lines = textwrap.dedent(body).strip().splitlines()
    lines[-1] = "return " + lines[-1] if not lines[-1].startswith(("return", "for ", "if ")) \
        else lines[-1]
    code = _CHILD.format(bench=os.path.join(_ROOT, "benchmarks"), setup=textwrap.dedent(setup),
                         body=textwrap.indent("\n".join(lines), "    "), k=k, warmup=warmup)
    e = dict(os.environ if env is None else env)
    e["PYTHONPATH"] = src
    e.pop(ENV_JSON, None)
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=e)
    for line in proc.stdout.splitlines():
        if line.startswith("@@TIMING@@"):
            cpu, wall, lb, la, out = json.loads(line[len("@@TIMING@@"):])
            return Timing(tuple(cpu), tuple(wall), lb, la, out)
    raise RuntimeError(f"benchmark child failed:\n{proc.stderr[-3000:]}")
