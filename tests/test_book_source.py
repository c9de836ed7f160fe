"""The book's sources read the same in JupyterLab as in the static book (issue 16).

jupyterlab-myst resolves a cross reference (``{prf:ref}``, ``{eq}``, ``{numref}``, ``{ref}``)
only to a label of the *same* notebook; one to another chapter shows an orange "Cross
Reference Not Found" there (the static book resolves it).  A reference to another chapter is
written as a link to it (``[Theorem 7.1](07_theorem1.ipynb)``), and
``test_browser.test_chapter_links_name_what_the_target_numbers`` checks, on the built book,
that the number in such a link exists on the page it links to.  These checks read the
sources only: no kernel, no browser (the JupyterLab test sees the same problems, minutes
later; the role and directive check is its own :func:`test_jupyterlab.source_problems`).
"""

from __future__ import annotations

import json
import re
from pathlib import Path

import pytest
from test_jupyterlab import source_problems  # the one list of what jupyterlab-myst renders

ROOT = Path(__file__).resolve().parents[1]
NOTEBOOKS = sorted(p.relative_to(ROOT).as_posix() for p in (ROOT / "book").glob("*.ipynb"))
REF = re.compile(r"\{(prf:ref|eq|numref|ref)\}`([^`]+)`")
#: how a label is defined: a directive's ``:label:``/``:name:``, ``$$ ... $$ (label)``, or a
#: ``(label)=`` target line
LABELS = (re.compile(r"^[ \t]*:(?:label|name):[ \t]*(\S+)", re.M),
          re.compile(r"\$\$[ \t]*\(([^)\s]+)\)"),
          re.compile(r"^\(([^)\s]+)\)=[ \t]*$", re.M))


def _labels(nb: dict) -> set[str]:
    text = "\n".join("".join(c["source"]) for c in nb["cells"])
    return {m for pat in LABELS for m in pat.findall(text)}


def cross_notebook_refs(nb: dict) -> list[str]:
    """Every reference in a markdown cell of ``nb`` to a label ``nb`` does not define."""
    labels, out = _labels(nb), []
    for k, cell in enumerate(nb["cells"]):
        if cell["cell_type"] != "markdown":
            continue
        for role, target in REF.findall("".join(cell["source"])):
            label = re.sub(r"^.*<(.+)>$", r"\1", target)  # {ref}`text <label>`
            if label not in labels:
                out.append(f"markdown cell {k}: {{{role}}}`{target}`")
    return out


def test_the_check_finds_a_reference_to_another_notebook():
    nb = {"cells": [{"cell_type": "markdown", "source": [
        ":::{prf:theorem} T\n:label: thm-here\nx\n:::\n\n$$ a $$ (eq-here)\n\n",
        "{prf:ref}`thm-here`, {eq}`eq-here`, {prf:ref}`thm-elsewhere`, {eq}`eq-gone`"]}]}
    assert cross_notebook_refs(nb) == ["markdown cell 0: {prf:ref}`thm-elsewhere`",
                                       "markdown cell 0: {eq}`eq-gone`"]


@pytest.mark.parametrize("rel", NOTEBOOKS)
def test_every_reference_resolves_within_its_notebook(rel):
    nb = json.loads((ROOT / rel).read_text())
    bad = cross_notebook_refs(nb)
    assert not bad, (f"{rel}: references JupyterLab cannot resolve (a label of another "
                     "notebook; link the chapter instead, e.g. [Theorem 7.1](07_theorem1.ipynb)):"
                     "\n  " + "\n  ".join(bad))


@pytest.mark.parametrize("rel", NOTEBOOKS)
def test_every_role_and_directive_renders_in_jupyterlab(rel):
    """The JupyterLab test's own source check (roles and directives jupyterlab-myst renders,
    every ``{eval}`` with its stored value), on every notebook, without a browser."""
    nb = json.loads((ROOT / rel).read_text())
    problems, _ = source_problems(nb)
    assert not problems, f"{rel}:\n  " + "\n  ".join(problems)


#: a directive's opening fence: three or more backticks, then ``{name}`` and its argument
FENCE = re.compile(r"^[ \t]*(`{3,})\{[\w:-]+\}(.*)$", re.M)


def fences_with_backticks(nb: dict) -> list[str]:
    """Directive fences whose argument holds a backtick: CommonMark forbids a backtick in a
    backtick fence's info string, so JupyterLab shows the whole directive as raw text."""
    return [m.group(0).strip()[:80] for c in nb["cells"] if c["cell_type"] == "markdown"
            for m in FENCE.finditer("".join(c["source"])) if "`" in m.group(2)]


def test_the_fence_check_finds_a_backtick_in_a_caption():
    nb = {"cells": [{"cell_type": "markdown", "source": ["```{table} From `analyze`.\n", "```\n"]},
                    {"cell_type": "markdown", "source": ["```{table} From analyze.\n", "```\n"]}]}
    assert fences_with_backticks(nb) == ["```{table} From `analyze`."]


@pytest.mark.parametrize("rel", NOTEBOOKS)
def test_no_directive_argument_holds_a_backtick(rel):
    nb = json.loads((ROOT / rel).read_text())
    assert fences_with_backticks(nb) == []
