"""Stored entry ``paper_numbers`` of :mod:`drilltutor.experiments.stored`: every comparison of
:func:`drilltutor.report.paper_numbers` at the quick resolution (the paper-vs-drilltutor page).

:mod:`drilltutor.report` is a face-level aggregator above this layer: it is imported inside
the functions only, so importing :mod:`drilltutor.experiments` never loads it.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

#: the items of :data:`drilltutor.report.ITEMS` that take well under a second at the quick
#: resolution: what the page and ``tests/test_stored.py`` recompute to check the stored file
PAPER_NUMBERS_CHEAP: tuple[str, ...] = ("tab:normParameters", "fig:bodeModels", "fig:energyLin")


@dataclass(frozen=True)
class PaperNumbers:
    """:func:`drilltutor.report.paper_numbers`'s comparisons, item by item.

    Attributes
    ----------
    quick : bool
        The resolution they were computed at (:func:`drilltutor.experiments.resolution`).
    items : dict
        Item name (a key of :data:`drilltutor.report.ITEMS`, in its order) -> tuple of
        :class:`~drilltutor.report.PaperComparison`.
    """

    quick: bool
    items: dict[str, tuple[Any, ...]]

    @property
    def comparisons(self) -> list[Any]:
        """Every row in the order :func:`drilltutor.report.paper_numbers` gives them."""
        return [c for rows in self.items.values() for c in rows]


def paper_numbers(quick: bool = True, names: Sequence[str] | None = None) -> PaperNumbers:
    """:func:`drilltutor.report.paper_numbers`, kept item by item; a failed item is refused.

    Parameters
    ----------
    quick
        Coarse grids and short runs (the page's resolution).
    names
        Items of :data:`drilltutor.report.ITEMS` (default: all).

    Returns
    -------
    PaperNumbers

    Raises
    ------
    RuntimeError
        When an item failed: a stored file never freezes an error.
    """
    from ..report import run_items  # face level: see the module docstring

    results = run_items(names, quick=quick, progress=False)
    failed = [f"{n}: {r.error}" for n, r in results.items() if r.error]
    if failed:
        raise RuntimeError("paper_numbers items failed, nothing stored: " + "; ".join(failed))
    return PaperNumbers(bool(quick), {n: r.comparisons for n, r in results.items()})


def paper_numbers_mismatches(stored: Sequence[Any], fresh: Sequence[Any],
                             rtol: float = 1e-4) -> list[str]:
    """How two lists of :class:`~drilltutor.report.PaperComparison` differ.

    Parameters
    ----------
    stored, fresh
        The rows of one item as stored and as recomputed.
    rtol
        Relative tolerance on ``ours`` (the book prints at most four digits); every other field
        (key, form, printed value, verdict, reason, notes) must be equal.

    Returns
    -------
    list of str
        One line per difference (empty: the same rows).
    """
    if [c.key for c in stored] != [c.key for c in fresh]:
        return [f"keys {[c.key for c in stored]} != {[c.key for c in fresh]}"]
    out = []
    for a, b in zip(stored, fresh, strict=True):
        x, y = a.as_dict(), b.as_dict()
        u, v = x.pop("ours"), y.pop("ours")
        if isinstance(u, float) and isinstance(v, float):
            same = math.isclose(u, v, rel_tol=rtol, abs_tol=1e-12)
        else:
            same = u == v
        if not same:
            out.append(f"{a.key} ({a.form}): ours {u!r} stored, {v!r} now")
        out += [f"{a.key} ({a.form}): {k} {x[k]!r} stored, {y[k]!r} now"
                for k in x if x[k] != y[k]]
    return out


def _paper_numbers_data(result: PaperNumbers) -> dict:
    from ..report import numbers_json

    rows, start = {}, 0
    for name, comps in result.items.items():
        rows[name] = [start, start + len(comps)]
        start += len(comps)
    return {"quick": result.quick, "items": rows, **numbers_json(result.comparisons)}


def _paper_numbers_from(d: dict) -> PaperNumbers:
    from ..report import PaperComparison

    comps = [PaperComparison(**r) for r in d["comparisons"]]
    items = {n: tuple(comps[a:b]) for n, (a, b) in d["items"].items()}
    return PaperNumbers(bool(d["quick"]), items)
