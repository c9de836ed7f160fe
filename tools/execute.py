"""Execute the book's notebooks in place, filling the inline numbers of their text.

    .venv/bin/python tools/execute.py book/02_lumped.ipynb [book/03_distributed.ipynb ...]
    .venv/bin/python tools/execute.py --all

Like ``jupyter execute --inplace`` (nbclient, the notebook's folder as working directory,
widget state stored), and in addition: every captioned figure gets its Markdown twin for
JupyterLab (:func:`sync_figure_twins`); every Markdown cell's ``{eval}`expr``` inline
expressions are evaluated in the kernel at that cell's place in the run -- what JupyterLab
with jupyterlab-myst does when it runs a Markdown cell -- and stored in the cell's
``metadata.user_expressions`` (see ``drilltutor.inline``).  Its kernel runs with
``DRILLTUTOR_STATIC_GRID=1`` (``drilltutor.explorer.STATIC_GRID_ENV``): the one run whose
explorers compute their whole precomputed grid, which the static book shows kernel-free (any
other run -- Jupyter, nbval -- computes an explorer's states on demand).
"""

from __future__ import annotations

import argparse
import os
import re
import sys
import time
from pathlib import Path

import nbformat
from nbclient import NotebookClient
from nbclient.util import ensure_async

from drilltutor.explorer import STATIC_GRID_ENV
from drilltutor.inline import expressions

ROOT = Path(__file__).resolve().parents[1]
#: named in every notebook, so that JupyterLab never asks which kernel to start
KERNELSPEC = {"name": "python3", "display_name": "Python 3 (ipykernel)", "language": "python"}


CHECK_TAG = "inline-check"  # the chapter's last cell: drilltutor.inline.check(...)


class InlineClient(NotebookClient):
    """nbclient that also evaluates the inline expressions of Markdown cells."""

    def __init__(self, nb, path: Path, **kw):
        super().__init__(nb, **kw)
        self.path = path

    async def async_execute_cell(self, cell, cell_index, execution_count=None,
                                 store_history=True):
        if CHECK_TAG in cell.metadata.get("tags", []):
            # the check reads the notebook file: give it this run's inline numbers first
            nbformat.write(self.nb, self.path)
        if cell.cell_type != "markdown":
            return await super().async_execute_cell(cell, cell_index, execution_count,
                                                    store_history)
        exprs = expressions(cell.source)
        if not exprs:
            cell.metadata.pop("user_expressions", None)
            return cell
        msg_id = await ensure_async(self.kc.execute(
            "", silent=False, store_history=False,
            user_expressions={str(i): e for i, e in enumerate(exprs)}))
        reply = await self.async_wait_for_reply(msg_id, cell)
        results = reply["content"].get("user_expressions", {})
        cell.metadata["user_expressions"] = [
            {"expression": e, "result": results[str(i)]} for i, e in enumerate(exprs)]
        bad = [e for i, e in enumerate(exprs) if results[str(i)].get("status") != "ok"]
        if bad:
            raise RuntimeError(f"cell {cell_index}: inline expression(s) failed: {bad}")
        return cell


WIDGET_VIEW = "application/vnd.jupyter.widget-view+json"
KERNEL_FREE = 'class="dt-kernelfree"'  # drilltutor.plots.kernelfree.CSS_CLASS


def strip_live_views(nb) -> None:
    """Store an explorer's output without its live widget view, and no widget state.

    The live view needs a kernel anyway (a reader runs the cell to get it back); its saved
    state would carry Plotly's whole widget bundle (about 5 MB) per explorer.  Without it a
    stored notebook opened in JupyterLab draws the explorer's default state with
    JupyterLab's own Plotly renderer, and the book its kernel-free rendering.
    """
    for cell in nb.cells:
        for out in cell.get("outputs", []):
            data = out.get("data", {})
            if WIDGET_VIEW in data and KERNEL_FREE in str(data.get("text/html", "")):
                del data[WIDGET_VIEW]
    nb.metadata.pop("widgets", None)


TWIN_TAGS = ["figure-twin", "remove-cell"]


def sync_figure_twins(nb) -> None:
    """After every code cell whose figure has a caption (myst-nb's ``mystnb.figure``
    metadata), a Markdown twin tagged ``figure-twin`` and ``remove-cell``: a ``{figure}``
    without image, so that JupyterLab (jupyterlab-myst) shows the caption and numbers the
    figure for ``{numref}``; the book drops the twin and captions the output itself.
    """
    cells = [c for c in nb.cells if "figure-twin" not in c.metadata.get("tags", [])]
    out = []
    for cell in cells:
        out.append(cell)
        fig = (cell.metadata.get("mystnb") or {}).get("figure") or {}
        if cell.cell_type == "code" and fig.get("caption"):
            lines = [":::{figure}"] + ([f":label: {fig['name']}"] if fig.get("name") else [])
            twin = nbformat.v4.new_markdown_cell("\n".join([*lines, fig["caption"], ":::"]))
            twin.id = f"{cell.get('id', 'cell')}-fig"[:64]  # stable: no churn between runs
            twin.metadata["tags"] = list(TWIN_TAGS)
            out.append(twin)
    nb.cells = out


TABLE_TWIN_TAGS = ["table-twin", "remove-cell"]
_TABLE = re.compile(r"^:::\{table\} (?P<caption>.*)\n(?::name: (?P<name>\S+)\n)?")


def sync_table_twins(nb) -> None:
    """After every code cell that displayed a captioned, labelled table
    (``drilltutor.tables.table(..., label=...)``), a Markdown twin tagged ``table-twin`` and
    ``remove-cell``: a ``{table}`` with that caption and label under the output, so that
    JupyterLab numbers it and resolves ``{numref}`` to it; the book drops the twin and
    numbers the output's own MyST table.
    """
    cells = [c for c in nb.cells if "table-twin" not in c.metadata.get("tags", [])]
    out = []
    for cell in cells:
        out.append(cell)
        if cell.cell_type != "code":
            continue
        for k, o in enumerate(cell.get("outputs", [])):
            m = _TABLE.match(str(o.get("data", {}).get("text/markdown", "")))
            if m and m["name"]:
                twin = nbformat.v4.new_markdown_cell(
                    f":::{{table}} {m['caption']}\n:label: {m['name']}\n"
                    "The table above, as this run computed it.\n:::")
                twin.id = f"{cell.get('id', 'cell')}-tab{k}"[:64]
                twin.metadata["tags"] = list(TABLE_TWIN_TAGS)
                out.append(twin)
    nb.cells = out


def kernel_env() -> dict[str, str]:
    """The environment of the storing kernel: this one, with the static grid switched on."""
    return {**os.environ, STATIC_GRID_ENV: "1"}


def execute(path: Path, timeout: int = 1800) -> float:
    nb = nbformat.read(path, as_version=4)
    sync_figure_twins(nb)
    nb.metadata["kernelspec"] = KERNELSPEC
    t0 = time.perf_counter()
    InlineClient(nb, path, timeout=timeout, kernel_name="python3",
                 resources={"metadata": {"path": str(path.parent)}}).execute(
                     env=kernel_env())
    strip_live_views(nb)
    sync_table_twins(nb)
    nbformat.write(nb, path)
    return time.perf_counter() - t0


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("notebooks", nargs="*", type=Path)
    ap.add_argument("--all", action="store_true", help="every notebook under book/")
    ap.add_argument("--twins", action="store_true",
                    help="only refresh the figure and table twins from the stored outputs")
    args = ap.parse_args(argv)
    paths = sorted((ROOT / "book").glob("*.ipynb")) if args.all else args.notebooks
    if not paths:
        ap.error("name notebooks or --all")
    for p in paths:
        if args.twins:
            nb = nbformat.read(p, as_version=4)
            sync_figure_twins(nb)
            sync_table_twins(nb)
            nbformat.write(nb, p)
            continue
        print(f"{p}: {execute(p):.1f} s", flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
