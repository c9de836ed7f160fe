"""Shared output layer of the command line: readable tables or plain JSON."""

from __future__ import annotations

import argparse
import json
import math
from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np

from ..parameters import CONVENTIONS

__all__ = ["format_float", "to_jsonable", "render_table", "emit", "add_gains", "add_convention",
           "add_order"]


# The options several subcommands share, registered in one place so that their names,
# defaults (the paper's operating point) and help read the same everywhere.
def add_gains(p: argparse.ArgumentParser, *, convention: bool = True) -> None:
    """Register ``--kp`` and ``--ki`` (and ``--convention`` unless ``convention=False``)."""
    p.add_argument("--kp", type=float, default=1e-3, help="proportional gain (default 1e-3)")
    p.add_argument("--ki", type=float, default=10.0, help="integral gain (default 10)")
    if convention:
        add_convention(p)


def add_convention(p: argparse.ArgumentParser) -> None:
    """Register ``--convention`` (the normalisation of the paper's Table III)."""
    p.add_argument("--convention", choices=CONVENTIONS, default="paper")


def add_order(p: argparse.ArgumentParser) -> None:
    """Register ``--N``, the Legendre projection order."""
    p.add_argument("--N", type=int, default=5, help="projection order (default 5)")


def format_float(x: float, digits: int = 6) -> str:
    """Compact human formatting of a float (``inf``/``nan`` spelled out)."""
    if isinstance(x, (bool, np.bool_)):
        return str(bool(x))
    x = float(x)
    if math.isnan(x):
        return "nan"
    if math.isinf(x):
        return "inf" if x > 0 else "-inf"
    return f"{x:.{digits}g}"


def to_jsonable(obj: Any) -> Any:
    """Convert numpy scalars/arrays and tuples to plain JSON types (floats, lists, str)."""
    if isinstance(obj, Mapping):
        return {str(k): to_jsonable(v) for k, v in obj.items() if not str(k).startswith("_")}
    if isinstance(obj, (np.bool_, bool)):
        return bool(obj)
    if isinstance(obj, (np.integer, int)):
        return int(obj)
    if isinstance(obj, (np.floating, float)):
        x = float(obj)
        return x if math.isfinite(x) else None
    if isinstance(obj, np.ndarray):
        return to_jsonable(obj.tolist())
    if isinstance(obj, (list, tuple)):
        return [to_jsonable(v) for v in obj]
    if obj is None or isinstance(obj, str):
        return obj
    return str(obj)


def _cell(v: Any) -> str:
    if isinstance(v, (float, np.floating)):
        return format_float(v)
    if isinstance(v, (list, tuple, np.ndarray)):
        return "[" + ", ".join(_cell(u) for u in v) + "]"
    return str(v)


def render_table(rows: Sequence[Sequence[Any]]) -> str:
    """Render rows (first row = header) as an aligned plain-text table."""
    cells = [[_cell(v) for v in row] for row in rows]
    width = max(len(r) for r in cells)
    cells = [r + [""] * (width - len(r)) for r in cells]
    widths = [max(len(r[i]) for r in cells) for i in range(width)]
    lines = []
    for n, r in enumerate(cells):
        lines.append("  ".join(c.ljust(w) for c, w in zip(r, widths, strict=True)).rstrip())
        if n == 0:
            lines.append("  ".join("-" * w for w in widths))
    return "\n".join(lines)


def _default_rows(result: Mapping[str, Any]) -> list[list[Any]]:
    rows: list[list[Any]] = [["quantity", "value"]]
    for key, value in result.items():
        if str(key).startswith("_"):
            continue
        if isinstance(value, Mapping):
            for k2, v2 in value.items():
                rows.append([f"{key}.{k2}", v2])
        else:
            rows.append([key, value])
    return rows


def emit(result: Mapping[str, Any], as_json: bool) -> str:
    """Text for a subcommand's result: JSON (``--json``) or a table."""
    if as_json:
        return json.dumps(to_jsonable(result), indent=2)
    if "_text" in result:  # a subcommand whose readable output is a text (rig --template)
        return str(result["_text"]).rstrip("\n")
    tables = result.get("_table")
    if tables is None:
        return render_table(_default_rows(result))
    if tables and isinstance(tables[0][0], Sequence) and not isinstance(tables[0][0], str):
        return "\n\n".join(render_table(t) for t in tables)
    return render_table(tables)
