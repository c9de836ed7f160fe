"""The book's explorers: one per chapter, each an :class:`drilltutor.widgets.Explorer`.

Each factory returns an explorer whose ``compute`` calls the chapter's own library helper
(a simulation, an LMI solve, a spectrum).  Displayed as a cell's last expression it runs live
with a kernel and shows its precomputed grid in the static book; ``benchmarks/bench_explorers.py``
times every one at its defaults and at its heaviest setting.

Every factory takes its grid and options by keyword and is imported on first use (the table
below is the one list of them).
"""

from __future__ import annotations

from importlib import import_module
from importlib.util import find_spec
from typing import Any

#: factory name -> module of this package that defines it (the one list of the explorers)
EXPLORERS = {
    "friction_explorer": "_friction",        # chapter 1
    "lumped_explorer": "_lumped",            # chapter 2
    "distributed_explorer": "_distributed",  # chapter 3
    "bode_explorer": "_comparison",          # chapter 4
    "closed_loop_explorer": "_closed_loop",  # chapter 5
    "legendre_explorer": "_legendre",        # chapter 6
    "theorem1_explorer": "_theorem1",        # chapter 7
    "stick_slip_explorer": "_stick_slip",    # chapter 8
    "practical_explorer": "_practical",      # chapter 9
    "design_explorer": "_design",            # chapter 10
    "rig_explorer": "_rig",                  # chapter 11
}

# the factories whose module is present (every one, once each chapter has its explorer)
__all__ = sorted(n for n, m in EXPLORERS.items() if find_spec(f"{__name__}.{m}") is not None)


def __getattr__(name: str) -> Any:
    if name in EXPLORERS:
        return getattr(import_module(f".{EXPLORERS[name]}", __name__), name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


def __dir__() -> list[str]:
    return sorted(set(globals()) | set(EXPLORERS))


def available() -> dict[str, Any]:
    """The factories whose module exists, by name (the benchmark and tests iterate them).

    Returns
    -------
    dict
        ``{name: factory}``.
    """
    out = {}
    for name, mod in EXPLORERS.items():
        try:
            out[name] = getattr(import_module(f".{mod}", __name__), name)
        except ModuleNotFoundError as exc:
            if exc.name != f"{__name__}.{mod}":
                raise
    return out
