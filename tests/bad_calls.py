"""Bad calls of the public API generated from the signatures, classified by outcome.

Every public callable of ``drilltutor.__all__`` and ``drilltutor.sharp.__all__`` is called
once per parameter and per bad value (wrong types, absurd sizes, non-finite numbers), the
other parameters at their defaults (required ones at a valid value).  An outcome is:

* ``DrilltutorError``: refused by the library (the wanted answer);
* ``accepted``: returned normally (the value is legal there, e.g. a huge speed);
* ``leak: <class>``: any other exception (raised from deep inside);
* ``timeout``: still running after :data:`TIME_LIMIT` seconds of CPU time (the process's
  own, so that a loaded machine does not change the outcome).

Run ``python tests/bad_calls.py`` for the table of counts per class (``--list`` lists the
leaks and timeouts as they happen); ``tests/test_meta_refusals.py`` asserts that nothing
leaks or hangs.
"""

from __future__ import annotations

import inspect
import math
import signal
import sys
import time
import warnings
from collections import Counter
from collections.abc import Callable, Iterator

from drilltutor import Gains

TIME_LIMIT = 1.0

#: Bad values tried for every parameter.
BAD_VALUES: dict[str, object] = {
    "str": "x",
    "object": object(),
    "list": [object()],
    "huge": 1e308,
    "-huge": -1e308,
    "bigint": 10**12,
    "nan": math.nan,
    "inf": math.inf,
}

#: Callables not called: constructors of plain data, exception classes, helpers whose
#: every argument is legal by design.
SKIP = {"DrilltutorError", "ParameterError", "ParameterTypeError", "ResourceLimitError",
        "SolverError", "ref", "numbers_json", "paper_numbers", "map_jobs"}


def _valid(name: str):
    """A valid value for a required parameter, by name (``None``: unknown)."""
    from drilltutor import PAPER_POINT, normalize

    table = {"N": 2, "point": PAPER_POINT, "kp": 1e-3, "ki": 10.0, "omega0": 5.0,
             "params": normalize(), "p": normalize(), "method": "stick", "theta": 1.0,
             "s": 1j, "kps": [1e-3], "kis": [10.0], "omegas": [5.0], "omega0s": [5.0],
             "w": [1.0], "mu": 0.0, "tau0": 0.01}
    return table.get(name)


class _Timeout(BaseException):
    pass


def _alarm(signum, frame):  # pragma: no cover - timing dependent
    raise _Timeout


def public_callables() -> list[tuple[str, Callable]]:
    """``(qualified name, callable)`` of every public function and class called."""
    import drilltutor
    from drilltutor import sharp

    out = []
    for mod, names in ((drilltutor, drilltutor.__all__), (sharp, sharp.__all__)):
        for n in names:
            obj = getattr(mod, n)
            if n in SKIP or not callable(obj) or n.isupper():
                continue
            out.append((f"{mod.__name__}.{n}", obj))
    return out


def cases() -> Iterator[tuple[str, Callable, dict, str]]:
    """``(label, callable, kwargs, bad kind)`` of every generated bad call."""
    for qual, fn in public_callables():
        try:
            sig = inspect.signature(fn)
        except (TypeError, ValueError):  # pragma: no cover
            continue
        params = [p for p in sig.parameters.values()
                  if p.kind not in (p.VAR_POSITIONAL, p.VAR_KEYWORD) and p.name != "self"]
        base = {p.name: _valid(p.name) for p in params if p.default is p.empty}
        if any(v is None for v in base.values()):
            continue  # a required parameter this table cannot fill: not a refusal test
        for p in params:
            for kind, bad in BAD_VALUES.items():
                kw = dict(base)
                kw[p.name] = bad
                yield f"{qual}({p.name}={kind})", fn, kw, kind


def run_case(fn: Callable, kwargs: dict) -> tuple[str, float]:
    """The outcome class of one call and its wall time."""
    from drilltutor.errors import DrilltutorError

    old = signal.signal(signal.SIGPROF, _alarm)
    signal.setitimer(signal.ITIMER_PROF, TIME_LIMIT)
    t = time.perf_counter()
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            fn(**kwargs)
        out = "accepted"
    except _Timeout:
        out = "timeout"
    except DrilltutorError:
        out = "DrilltutorError"
    except BaseException as exc:  # noqa: BLE001 - classified, not handled
        out = f"leak: {type(exc).__name__}"
    finally:
        signal.setitimer(signal.ITIMER_PROF, 0.0)
        signal.signal(signal.SIGPROF, old)
    return out, time.perf_counter() - t


def warm_up() -> None:
    """Import the heavy dependencies once, so that no call pays for them."""
    import cvxpy  # noqa: F401

    from drilltutor import practical_bound, simulate, stability

    stability(0, Gains(1e-3, 10.0))
    practical_bound(0)
    simulate(t_end=0.1)


def classify(kinds: tuple[str, ...] | None = None) -> list[tuple[str, str, float]]:
    """``(label, outcome, seconds)`` of every case (of the bad kinds ``kinds``, default
    all)."""
    warm_up()
    return [(label, *run_case(fn, kw)) for label, fn, kw, kind in cases()
            if kinds is None or kind in kinds]


def main(argv: list[str]) -> int:
    import contextlib
    import io

    rows = []
    with contextlib.redirect_stderr(io.StringIO()):  # progress bars
        warm_up()
        for label, fn, kw, _ in cases():
            rows.append((label, *run_case(fn, kw)))
            if "--list" in argv and (rows[-1][1].startswith("leak") or rows[-1][1] == "timeout"):
                print(f"  {rows[-1][1]:<28} {rows[-1][2]:6.2f}s  {label}", flush=True)
    counts = Counter(o for _, o, _ in rows)
    print(f"{'outcome':<32} {'calls':>6}")
    for k, v in sorted(counts.items(), key=lambda kv: -kv[1]):
        print(f"{k:<32} {v:>6}")
    print(f"{'total':<32} {len(rows):>6}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
