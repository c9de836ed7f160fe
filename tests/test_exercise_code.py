"""Every code block of every exercise and solution of the book runs, with its documented verdict.

A block is a fenced ```` ```python ```` inside an ``{exercise}`` or ``{solution}`` directive of a
chapter's Markdown.  Each runs in a fresh namespace (so it imports what it uses).  If a block's
last statement is an expression whose value is a checker's :class:`~drilltutor.exercises.Feedback`,
a solution's must be right; an exercise's shows the call on a placeholder and may say anything
but must not raise.
"""

from __future__ import annotations

import ast
import json
import re
from pathlib import Path

import pytest

BOOK = Path(__file__).resolve().parents[1] / "book"
_OPEN = re.compile(r"^(?P<fence>`{3,}|:{3,})\{(?P<kind>exercise|solution)\}(?P<arg>.*)$")
_CODE = re.compile(r"^(?P<fence>`{3,})(?:python|\{code-block\}\s*python)\s*$")


def _directives(text: str):
    """``(kind, label, body lines)`` of every exercise/solution directive of a Markdown text."""
    lines = text.splitlines()
    i = 0
    while i < len(lines):
        m = _OPEN.match(lines[i].strip())
        if not m:
            i += 1
            continue
        fence, kind, arg = m["fence"], m["kind"], m["arg"].strip()
        body, i = [], i + 1
        while i < len(lines) and lines[i].strip() != fence:
            body.append(lines[i])
            i += 1
        label = arg
        for line in body:
            if line.strip().startswith(":label:"):
                label = line.split(":label:", 1)[1].strip()
        yield kind, label or "?", body
        i += 1


def _blocks(body: list[str]):
    i = 0
    while i < len(body):
        m = _CODE.match(body[i].strip())
        if not m:
            i += 1
            continue
        fence, code, i = m["fence"], [], i + 1
        while i < len(body) and body[i].strip() != fence:
            code.append(body[i])
            i += 1
        yield "\n".join(code)
        i += 1


def _cases():
    out = []
    for nb in sorted(BOOK.glob("*.ipynb")):
        cells = json.loads(nb.read_text(encoding="utf-8"))["cells"]
        for cell in cells:
            if cell["cell_type"] != "markdown":
                continue
            for kind, label, body in _directives("".join(cell["source"])):
                for k, code in enumerate(_blocks(body)):
                    out.append(pytest.param(kind, code, id=f"{nb.stem}:{kind}:{label}:{k}"))
    return out


CASES = _cases()


def _run(code: str, name: str):
    tree = ast.parse(code, filename=name)
    last = None
    if tree.body and isinstance(tree.body[-1], ast.Expr):
        last = ast.Expression(tree.body.pop().value)
    ns: dict = {"__name__": "__exercise__"}
    exec(compile(tree, name, "exec"), ns)  # noqa: S102 - the book's own exercise code
    return eval(compile(last, name, "eval"), ns) if last is not None else None  # noqa: S307


def test_the_book_has_exercise_code():
    # the chapters put runnable code in their exercises: losing all of it is a regression
    assert len(CASES) >= 10


@pytest.mark.parametrize(("kind", "code"), CASES)
def test_exercise_code_runs(kind, code, request):
    from drilltutor.exercises import Feedback

    result = _run(code, request.node.callspec.id)
    if kind == "solution" and isinstance(result, Feedback):
        assert result.correct, f"the solution's checker says: {result}"


def test_directive_parser_finds_nested_blocks():
    text = ("````{exercise} T\n:label: ex-t\n\nDo it:\n```python\nx = 1\nx + 1\n```\n````\n"
            "```{solution} ex-t\n:class: dropdown\nNo code here.\n```\n")
    found = list(_directives(text))
    assert [(k, lab) for k, lab, _ in found] == [("exercise", "ex-t"), ("solution", "ex-t")]
    assert list(_blocks(found[0][2])) == ["x = 1\nx + 1"]
    assert _run("x = 1\nx + 1", "t") == 2
