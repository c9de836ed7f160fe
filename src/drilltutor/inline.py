"""Numbers in the book's prose: inline expressions, stored and checked.

The chapters write a computed number in their Markdown as the MyST inline role
``{eval}`expression``` (jupyterlab-myst's inline expressions).  Running the notebook
(``tools/execute.py``, or JupyterLab with jupyterlab-myst) evaluates every expression in the
kernel *at the point of its cell* and stores the result in the Markdown cell's metadata
``user_expressions``, in the format of the kernel's ``execute_reply``.  JupyterLab shows the
stored result (and refreshes it on a run); the book's Sphinx extension substitutes it.

:func:`check` is the last cell of every chapter: it re-evaluates every stored expression in
the running kernel and refuses a stale one, so the nbval run of the tests fails when a
stored number no longer comes out of the library.
"""

from __future__ import annotations

import json
import re
from collections.abc import Mapping
from pathlib import Path
from typing import Any

from .errors import DrilltutorError, ParameterError

__all__ = ["EXPRESSION", "expressions", "shown", "check", "StaleNumbersError"]

#: ``{eval}`expr``` in Markdown (one backtick pair; the expression holds no backtick).
EXPRESSION = re.compile(r"\{eval\}`([^`]+)`")
_QUOTED = re.compile(r"^([\"'])(.*)\1$", re.S)


class StaleNumbersError(DrilltutorError, AssertionError):
    """A number stored in a chapter's text no longer equals what the library computes."""


def expressions(markdown: str) -> list[str]:
    """The inline expressions of one Markdown cell, in order (repeats kept once).

    Parameters
    ----------
    markdown : str
        Source of a Markdown cell.

    Returns
    -------
    list of str
    """
    seen: list[str] = []
    for m in EXPRESSION.finditer(markdown):
        if m.group(1) not in seen:
            seen.append(m.group(1))
    return seen


def shown(result: Mapping[str, Any]) -> str:
    """The text a reader sees for one stored result (as jupyterlab-myst shows it).

    Parameters
    ----------
    result : mapping
        ``{"status": "ok", "data": {"text/plain": ...}, ...}`` or an error entry.

    Returns
    -------
    str
        The plain text, without the quotes of a string's repr.
    """
    if result.get("status") != "ok":
        raise ParameterError(f"inline expression failed: {result.get('ename', '?')}: "
                             f"{result.get('evalue', '')}")
    text = str((result.get("data") or {}).get("text/plain", ""))
    m = _QUOTED.match(text)
    return m.group(2) if m else text


def _stored(cell: Mapping[str, Any]) -> dict[str, Any]:
    entries = (cell.get("metadata") or {}).get("user_expressions") or []
    return {e["expression"]: e["result"] for e in entries if "expression" in e}


def check(notebook: str | Path, namespace: Mapping[str, Any] | None = None) -> str:
    """Re-evaluate every stored inline expression of ``notebook`` and compare.

    Parameters
    ----------
    notebook : str or Path
        The chapter's ``.ipynb`` file (relative to the kernel's working directory).
    namespace : mapping, optional
        Where the expressions are evaluated (default: the running IPython kernel's).

    Returns
    -------
    str
        One sentence: how many numbers of the text agree with this run.

    Raises
    ------
    StaleNumbersError
        An expression has no stored result, or its result differs from this run's.
    """
    path = Path(notebook)
    if not path.is_file():
        raise ParameterError(f"notebook: no file {str(path)!r}")
    cells = json.loads(path.read_text(encoding="utf-8")).get("cells", [])
    ns = namespace
    ip = None
    if ns is None:
        from IPython import get_ipython

        ip = get_ipython()
        if ip is None:
            raise ParameterError("namespace: needed outside a running IPython kernel")
    problems: list[str] = []
    n = 0
    for cell in cells:
        if cell.get("cell_type") != "markdown":
            continue
        stored = _stored(cell)
        for expr in expressions("".join(cell.get("source", ""))):
            n += 1
            if expr not in stored:
                problems.append(f"{expr}: not stored (run tools/execute.py)")
                continue
            if ip is not None:
                now = ip.user_expressions({"e": expr})["e"]
            else:
                try:
                    now = {"status": "ok",
                           "data": {"text/plain": repr(eval(expr, {}, dict(ns)))}}  # noqa: S307
                except Exception as exc:  # the same expression fails for the reader too
                    now = {"status": "error", "ename": type(exc).__name__, "evalue": str(exc)}
            try:
                a, b = shown(stored[expr]), shown(now)
            except ParameterError as exc:
                problems.append(f"{expr}: {exc}")
                continue
            if a != b:
                problems.append(f"{expr}: stored {a!r}, this run {b!r}")
    if problems:
        raise StaleNumbersError(f"{path.name}: {len(problems)} of {n} inline numbers are stale: "
                                + "; ".join(problems[:5]))
    return f"All {n} numbers in the text of this chapter agree with this run."
