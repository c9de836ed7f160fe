"""Run every chapter in a real JupyterLab, offline, as a reader would (issue 16).

A JupyterLab server (the venv's, with jupyterlab-myst, jupyterlab-plotly, ipywidgets and
anywidget) is started on 127.0.0.1 with a random port and token, a throwaway copy of
``book/`` as its root (JupyterLab saves a notebook it runs: the repository's stored notebooks
stay as ``tools/execute.py`` made them; autosave is off too) and throwaway Jupyter config /
data / runtime / settings / workspace directories (the venv's labextensions still load: they
live in ``sys.prefix/share/jupyter``).  Debian's ``chromium``
drives it through Playwright (never ``playwright install``) with every request that leaves
127.0.0.1 aborted and counted.  For each chapter notebook ``book/NN_*.ipynb`` with ``NN >= 02``:

* it opens without a "Select Kernel" dialog and its kernel starts;
* outputs cleared, then *Kernel > Restart Kernel and Run All Cells*: every code cell runs
  (execution counts, no queued cell, kernel idle) within :data:`RUN_TIMEOUT_S`, and no cell
  shows an error;
* the rendered Markdown (jupyterlab-myst) shows no raw MyST: no directive/role text
  (``{prf:``, ``{glue``, ````` ``` `````, ``:::{`` ...), no unresolved reference or citation
  marker, no unknown directive, no KaTeX error, no failed ``{eval}``; every role and directive
  the source uses is one jupyterlab-myst renders (a ``{glue:text}`` role shows its *key* as
  plain text there, with no marker, so only the source can tell); every ``{eval}`` has its
  stored value (what a reader sees on opening, before running anything);
* every ``{solution}`` is folded (a closed ``<details>``);
* for each live explorer (``.dt-explorer``): each control (``.dt-explorer-control``) is moved
  once like a reader (slider handle focused + ArrowRight, or the next dropdown option) and the
  answer counter ``(#n)`` of its status line (``.dt-explorer-status``) must increase within
  :data:`ANSWER_BUDGET_S` (the explorers aim at 1 s at their defaults; the margin is for a
  loaded CI machine).  The measured times are printed and recorded.

Records: ``_build/jupyterlab/<notebook>.json`` (run time, answer times, requests blocked) and
screenshots ``_build/screenshots/jupyterlab/<notebook>.png`` (whole notebook) and
``<notebook>-explorer<k>.png``.

A chapter must have an explorer, except those in :data:`NO_EXPLORER` (with the reason): they
pass every other check.  A move that needs more than ``ANSWER_BUDGET_S`` must show
"computing…" by then (a heavier setting says it is busy) and answer within
:data:`HEAVY_BUDGET_S`; such moves are recorded as ``heavy``.  Findings behind these checks:
``tests/jupyterlab_myst_findings.md`` (what jupyterlab-myst 2.7 renders and what it shows raw).
"""

from __future__ import annotations

import contextlib
import json
import os
import re
import secrets
import shutil
import socket
import subprocess
import sys
import tempfile
import time
import urllib.request
from pathlib import Path

import pytest
from test_browser import CHROMIUM, CHROMIUM_ARGS  # the one way to start Debian's chromium

from drilltutor import inline

ROOT = Path(__file__).resolve().parents[1]
OUT = ROOT / "_build" / "jupyterlab"
SHOTS = ROOT / "_build" / "screenshots" / "jupyterlab"
#: the chapters run here: book/NN_*.ipynb and book/NNx_*.ipynb (an inserted chapter such as
#: 09b) from chapter 2 on
NOTEBOOKS = sorted(p.relative_to(ROOT).as_posix()
                   for p in (ROOT / "book").glob("[0-9][0-9]*_*.ipynb") if int(p.name[:2]) >= 2)
#: chapters with no explorer of their own, and why
NO_EXPLORER = {
    "book/09b_beyond.ipynb": "its sharper methods are the method control of chapter 9's explorer",
}
RUN_TIMEOUT_S = 420        # one notebook's Restart & Run All (the slowest chapter runs ~80 s)
ANSWER_BUDGET_S = 10.0     # an explorer answers in 1 s at its defaults; margin for a loaded CI
#: a heavier setting (e.g. chapter 9's "nested" method: 12 s of CPU at N = 5) must show that it
#: is busy ("computing…") within ANSWER_BUDGET_S, then answer within this
HEAVY_BUDGET_S = 120.0
#: requests leaving 127.0.0.1 that may be blocked without failing the test (none so far:
#: JupyterLab 4.7, jupyterlab-myst, jupyterlab-plotly, ipywidgets, anywidget ask for nothing)
IGNORABLE = re.compile(r"^$")

#: roles and directives jupyterlab-myst 2.7 renders (tests/jupyterlab_myst_findings.md)
LAB_ROLES = {"eq", "numref", "prf:ref", "ref", "eval", "math", "sub", "sup", "abbr", "term",
             "underline", "strike", "smallcaps", "kbd", "code"}
LAB_DIRECTIVES = {"prf:theorem", "prf:definition", "prf:lemma", "prf:proof", "prf:corollary",
                  "prf:proposition", "prf:criterion", "prf:remark", "prf:example",
                  "prf:conjecture", "prf:axiom", "prf:algorithm", "prf:property",
                  "prf:observation", "prf:assumption", "prf:notation", "exercise", "solution",
                  "math", "figure", "admonition", "note", "tip", "warning", "important",
                  "caution", "attention", "seealso", "hint", "danger", "error", "table",
                  "list-table", "code", "code-block", "dropdown", "tab-set", "tab-item",
                  "card", "grid", "margin", "aside", "div", "raw", "csv-table"}
ROLE_RE = re.compile(r"\{([a-z][a-z0-9:_-]*)\}`")
#: a directive's opening fence (spaces only: ``\s`` would run across lines and read a closing
#: fence followed by a line starting with a role such as {eq} as a directive)
DIRECTIVE_RE = re.compile(r"^[ \t]*(?:`{3,}|:{3,})[ \t]*\{([a-z][a-z0-9:_-]*)\}", re.M)
#: MyST source a reader must never see in rendered Markdown
RAW_MYST = re.compile(r"\{(?:prf:|exercise|solution|glue|eq\}|numref|cite|eval|doc\}|ref\}|"
                      r"math\}|figure|admonition)|```|:::\{")
ERROR_TEXT = re.compile(r"\b[A-Z][A-Za-z]*Error: ")
COUNTER = re.compile(r"\(#(\d+)\)")

pytestmark = pytest.mark.browser


# ---------------------------------------------------------------- the server and the browser

def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


#: JupyterLab user settings of the throwaway settings directory
LAB_SETTINGS = {
    # every cell in the DOM (no virtual scrolling): the audit reads the whole notebook
    "@jupyterlab/notebook-extension/tracker": {"windowingMode": "none"},
    # no "get notified about Jupyter news?" toast, no update check
    "@jupyterlab/apputils-extension/notification": {"fetchNews": "false",
                                                    "checkForUpdates": False},
    # the run's outputs are never written back (the served copy is thrown away anyway)
    "@jupyterlab/docmanager-extension/plugin": {"autosave": False},
}


@contextlib.contextmanager
def lab_server(root: Path):
    """A JupyterLab server on 127.0.0.1 serving a copy of ``root/book`` (as ``book/`` of a
    throwaway root); yields ``(url, token, log_path)``."""
    tmp = Path(tempfile.mkdtemp(prefix="dt-jlab-"))
    served = tmp / "root"
    shutil.copytree(root / "book", served / "book",
                    ignore=shutil.ignore_patterns("_build", ".ipynb_checkpoints", "__pycache__"))
    env = dict(os.environ)
    for var, sub in (("JUPYTER_CONFIG_DIR", "config"), ("JUPYTER_DATA_DIR", "data"),
                     ("JUPYTER_RUNTIME_DIR", "runtime"), ("JUPYTERLAB_SETTINGS_DIR", "settings"),
                     ("JUPYTERLAB_WORKSPACES_DIR", "workspaces"), ("IPYTHONDIR", "ipython")):
        (tmp / sub).mkdir()
        env[var] = str(tmp / sub)
    for name, values in LAB_SETTINGS.items():
        f = tmp / "settings" / f"{name}.jupyterlab-settings"
        f.parent.mkdir(parents=True, exist_ok=True)
        f.write_text(json.dumps(values))
    # one BLAS thread per kernel (2 notebooks may run at once on a 2-core machine)
    env.update(OMP_NUM_THREADS="1", OPENBLAS_NUM_THREADS="1", MKL_NUM_THREADS="1")
    src = str(ROOT / "src")
    env["PYTHONPATH"] = src + (os.pathsep + env["PYTHONPATH"] if env.get("PYTHONPATH") else "")
    port, token = _free_port(), secrets.token_hex(16)
    OUT.mkdir(parents=True, exist_ok=True)
    log_path = OUT / f"server-{port}.log"  # kept: the first place to look when a test fails
    jupyter = Path(sys.executable).with_name("jupyter")
    with open(log_path, "w") as log:
        proc = subprocess.Popen(
            [str(jupyter), "lab", "--no-browser", "--ip=127.0.0.1", f"--port={port}",
             "--ServerApp.port_retries=0", f"--IdentityProvider.token={token}",
             f"--ServerApp.root_dir={served}", "--allow-root",
             "--LabApp.extension_manager=readonly", "--LabApp.news_url=",
             "--LabApp.expose_app_in_browser=True",
             "--LabApp.check_for_updates_class=jupyterlab.NeverCheckForUpdate"],
            env=env, stdout=log, stderr=subprocess.STDOUT, cwd=served)
    url = f"http://127.0.0.1:{port}"
    try:
        deadline = time.monotonic() + 300  # a loaded CI machine
        while True:
            try:
                urllib.request.urlopen(f"{url}/api/status?token={token}", timeout=5)
                break
            except OSError:
                if proc.poll() is not None or time.monotonic() > deadline:
                    raise RuntimeError("JupyterLab did not start:\n"
                                       + log_path.read_text()[-3000:]) from None
                time.sleep(0.5)
        yield url, token, log_path
    finally:
        proc.terminate()  # the server shuts its kernels down
        try:
            proc.wait(30)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait(10)
        shutil.rmtree(tmp, ignore_errors=True)


@pytest.fixture(scope="session")
def lab():
    with lab_server(ROOT) as server:
        yield server


@pytest.fixture(scope="session")
def lab_tab(lab, lab_browser):
    """A function returning this process's JupyterLab tab, made (again) when needed."""
    url, token, _ = lab
    holder: dict = {}

    def get() -> LabTab:
        tab = holder.get("tab")
        if tab is None or not tab.alive():
            if tab is not None:
                tab.close()
            tab = holder["tab"] = LabTab(lab_browser, url, token)
            print(f"\nJupyterLab loaded in {tab.load_s:.1f} s")
        return tab

    yield get
    if holder.get("tab"):
        holder["tab"].close()


@pytest.fixture(scope="session")
def lab_browser():
    if not Path(CHROMIUM).exists():
        pytest.fail("Debian's chromium is not installed (tools/dev.sh test installs it)")
    from playwright.sync_api import sync_playwright

    with sync_playwright() as pw:
        b = pw.chromium.launch(executable_path=CHROMIUM, args=CHROMIUM_ARGS)
        yield b
        b.close()


def offline_context(browser, url: str):
    """A browser context whose every request not to the server is aborted; returns
    ``(context, blocked)`` where ``blocked`` lists the aborted URLs."""
    ctx = browser.new_context(viewport={"width": 1280, "height": 900})
    blocked: list[str] = []

    def route(r):
        u = r.request.url
        if u.startswith((url + "/", "data:", "blob:")) or u == url:
            r.continue_()
        else:
            blocked.append(u)
            r.abort()

    ctx.route("**/*", route)
    ctx.set_default_timeout(120000)  # JupyterLab on a loaded 2-core CI machine is slow to react
    return ctx, blocked


# ---------------------------------------------------------------- driving JupyterLab

#: the notebook's state from JupyterLab's own model (``expose_app_in_browser``): cell types,
#: execution counts and output types, the kernel's status; the queued cells from their prompts
RUN_STATE_JS = r"""
(path) => {
  const app = window.jupyterapp;
  let panel = null;
  for (const w of app.shell.widgets('main')) {
    if (w.context && w.context.path === path && w.content && w.content.model) panel = w;
  }
  if (!panel) return {ready: false};
  const cells = panel.content.model.cells;
  let total = 0, counted = 0, errors = [], stderr = [];
  for (let i = 0; i < cells.length; i++) {
    const c = cells.get(i);
    if (c.type !== 'code') continue;
    total += 1;
    if (c.executionCount) counted += 1;
    for (let k = 0; k < c.outputs.length; k++) {
      const o = c.outputs.get(k).toJSON();
      if (o.output_type === 'error') errors.push(`cell ${i}: ${o.ename}: ${o.evalue}`);
      if (o.output_type === 'stream' && o.name === 'stderr')
        stderr.push(`cell ${i}: ${String(o.text).slice(0, 200)}`);
    }
  }
  const prompts = Array.from(panel.node.querySelectorAll('.jp-CodeCell .jp-InputPrompt'))
    .map(p => p.textContent.trim());
  const kernel = panel.sessionContext.session && panel.sessionContext.session.kernel;
  return {
    ready: true, total, counted, errors, stderr,
    queued: prompts.filter(p => p.includes('*')).length,
    kernel: kernel ? kernel.status : 'none',
    kernelName: kernel ? kernel.name : '',
    dialog: Array.from(document.querySelectorAll('.jp-Dialog')).map(d => d.innerText).join(' / '),
  };
}
"""


def _menu(page, menu: str, item: str) -> None:
    page.locator(".lm-MenuBar-itemLabel", has_text=re.compile(f"^{menu}$")).click()
    page.locator(".lm-Menu-item:not(.lm-mod-disabled) .lm-Menu-itemLabel",
                 has_text=item).first.click()


class LabTab:
    """One JupyterLab tab (an offline browser context) per test process, reused by every
    chapter: loading JupyterLab itself costs 20-40 s of a 2-core machine, once."""

    def __init__(self, browser, url: str, token: str):
        self.ctx, self.blocked = offline_context(browser, url)
        self.page = self.ctx.new_page()
        self.console: list[str] = []
        self.page.on("console",
                     lambda m: self.console.append(m.text) if m.type == "error" else None)
        self.page.on("pageerror", lambda e: self.console.append(str(e)))
        t0 = time.perf_counter()
        self.page.goto(f"{url}/lab/workspaces/t-{secrets.token_hex(4)}?reset&token={token}",
                       wait_until="domcontentloaded", timeout=180000)
        self.page.wait_for_function("() => window.jupyterapp !== undefined", timeout=180000)
        self.page.evaluate("async () => { await window.jupyterapp.restored; }")
        self.load_s = time.perf_counter() - t0

    def alive(self) -> bool:
        return not self.page.is_closed()

    def fresh(self) -> None:
        """Close every document unsaved (the copy is thrown away) and shut its kernel down;
        forget the requests and console errors seen so far."""
        self.page.evaluate(CLOSE_ALL_JS)
        self.page.wait_for_function(
            "() => !document.querySelector('.jp-NotebookPanel')", timeout=60000)
        self.blocked.clear()
        self.console.clear()

    def close(self) -> None:
        with contextlib.suppress(Exception):
            self.ctx.close()


#: close every document without the "save changes?" dialog, then shut every kernel down
CLOSE_ALL_JS = r"""
async () => {
  const app = window.jupyterapp;
  for (const w of Array.from(app.shell.widgets('main'))) {
    if (w.context && w.context.model) w.context.model.dirty = false;
    w.dispose();
  }
  await app.serviceManager.sessions.refreshRunning();
  await app.serviceManager.sessions.shutdownAll();
}
"""


def open_notebook(page, rel: str) -> float:
    """Open ``rel`` in the tab (as File > Open would); wait for its kernel to be idle; return
    seconds."""
    t0 = time.perf_counter()
    page.evaluate("async (path) => { const app = window.jupyterapp; app.shell.collapseLeft();"
                  " await app.commands.execute('docmanager:open', {path}); }", rel)
    page.wait_for_selector(".jp-NotebookPanel .jp-Notebook .jp-Cell", timeout=120000)
    deadline = time.monotonic() + 120
    while True:
        state = page.evaluate(RUN_STATE_JS, rel)
        if state.get("dialog"):
            raise AssertionError(f"{rel}: a dialog on opening: {state['dialog'][:200]!r}")
        if state.get("kernel") == "idle":
            break
        if time.monotonic() > deadline:
            raise AssertionError(f"{rel}: the kernel did not start ({state})")
        time.sleep(0.25)
    return time.perf_counter() - t0


def run_all(page, rel: str, timeout: float = RUN_TIMEOUT_S) -> tuple[float, dict]:
    """Clear the outputs, then Kernel > Restart Kernel and Run All Cells; wait until every code
    cell ran (or one failed) and the kernel is idle.  Returns ``(seconds, state)``."""
    page.locator(".jp-NotebookPanel .jp-Notebook").first.click(position={"x": 3, "y": 3})
    _menu(page, "Edit", "Clear Outputs of All Cells")
    page.wait_for_function(
        "() => !document.querySelector('.jp-NotebookPanel .jp-CodeCell .jp-OutputArea-output')",
        timeout=30000)
    _menu(page, "Kernel", "Restart Kernel and Run All Cells")
    page.locator(".jp-Dialog .jp-mod-accept").click(timeout=30000)
    t0 = time.perf_counter()
    deadline = time.monotonic() + timeout
    idle_since = None
    while True:
        s = page.evaluate(RUN_STATE_JS, rel)
        done = s["queued"] == 0 and (s["counted"] == s["total"] or s["errors"])
        if done and s["kernel"] == "idle":
            idle_since = idle_since or time.monotonic()
            if time.monotonic() - idle_since > 1.0:  # idle for a second: nothing more queued
                return time.perf_counter() - t0, s
        else:
            idle_since = None
        if time.monotonic() > deadline:
            raise AssertionError(f"{rel}: Run All did not finish within {timeout:.0f} s: {s}")
        time.sleep(0.5)


# The audit of the rendered notebook.
AUDIT_JS = r"""
() => {
  const nb = document.querySelector('.jp-NotebookPanel:not(.lm-mod-hidden) .jp-Notebook');
  const md = Array.from(nb.querySelectorAll('.jp-MarkdownCell .myst'))
    .map(e => e.innerText);
  const marked = sel => Array.from(nb.querySelectorAll('.jp-MarkdownCell .myst ' + sel))
    .map(e => e.textContent.trim().slice(0, 80));
  const sols = Array.from(nb.querySelectorAll('.jp-MarkdownCell .myst details'))
    .filter(d => /^\s*Solution/.test((d.querySelector('summary') || d).textContent));
  const solutionBoxes = Array.from(nb.querySelectorAll('.jp-MarkdownCell .myst .myst-exercise'))
    .filter(d => /^\s*Solution/.test(d.textContent)).length;
  return {
    md,
    unresolved: marked('[title="Cross Reference Not Found"]'),
    citations: marked('[title="Citation Not Found"]'),
    unknown: marked('details, aside, div').filter(t => /Unknown (Directive|Role)/.test(t)),
    katex: marked('.katex-error'),
    solutions: sols.length, solutionBoxes,
    open: sols.filter(d => d.open).map(d => d.textContent.trim().slice(0, 60)),
    explorers: nb.querySelectorAll('.dt-explorer').length,
  };
}
"""


def source_problems(nb: dict) -> tuple[list[str], int]:
    """What the source uses that JupyterLab cannot show; and the number of ``{solution}``."""
    problems, solutions = [], 0
    for k, cell in enumerate(nb["cells"]):
        if cell["cell_type"] != "markdown":
            continue
        src = "".join(cell["source"])
        roles = set(ROLE_RE.findall(src)) - LAB_ROLES
        dirs = set(DIRECTIVE_RE.findall(src)) - LAB_DIRECTIVES
        if roles:
            problems.append(f"markdown cell {k}: roles JupyterLab shows raw: {sorted(roles)}")
        if dirs:
            problems.append(f"markdown cell {k}: directives JupyterLab does not render: "
                            f"{sorted(dirs)}")
        solutions += len(re.findall(r"^[ \t]*(?:`{3,}|:{3,})[ \t]*\{solution\}", src, re.M))
        # one stored value per distinct expression (jupyterlab-myst looks a role's value up by
        # its expression, so a number used twice in a cell is stored once)
        wanted = set(inline.expressions(src))
        stored = cell.get("metadata", {}).get("user_expressions") or []
        ok = {e.get("expression") for e in stored
              if (e.get("result") or {}).get("status") == "ok"}
        if wanted - ok:
            problems.append(f"markdown cell {k}: {{eval}} role(s) without a stored value "
                            f"{sorted(wanted - ok)}: a reader opening the notebook sees the "
                            "expression")
    return problems, solutions


def audit_problems(audit: dict, n_solutions: int) -> list[str]:
    problems = []
    for k, text in enumerate(audit["md"]):
        for m in RAW_MYST.finditer(text):
            problems.append(f"raw MyST in rendered markdown {k}: "
                            f"...{text[max(0, m.start() - 40):m.end() + 40]!r}")
        for m in ERROR_TEXT.finditer(text):
            problems.append(f"an error in rendered markdown {k} (a failed {{eval}}?): "
                            f"{text[m.start():m.start() + 100]!r}")
    for key, what in (("unresolved", "cross reference not found"),
                      ("citations", "citation not found"), ("unknown", "unknown directive"),
                      ("katex", "math that did not typeset")):
        if audit[key]:
            problems.append(f"{what}: {audit[key][:6]}")
    if audit["open"]:
        problems.append(f"solutions shown unfolded: {audit['open']}")
    if audit["solutions"] < n_solutions:
        problems.append(f"the source has {n_solutions} solutions, {audit['solutions']} show "
                        "folded (each needs :class: dropdown)")
    return problems


# ---------------------------------------------------------------- the explorers

def _status(box) -> str:
    return box.locator(".dt-explorer-status").first.inner_text()


def _count(text: str) -> int:
    m = COUNTER.search(text)
    return int(m.group(1)) if m else 0


def move_control(row) -> str:
    """Move one explorer control by one step like a reader; return what was done."""
    select = row.locator("select")
    if select.count():
        sel = select.first
        n = sel.evaluate("e => e.options.length")
        if n < 2:
            return ""
        k = (sel.evaluate("e => e.selectedIndex") + 1) % n
        sel.select_option(index=k)
        return f"option {k}"
    handle = row.locator(".noUi-handle, [role=slider]").first
    if not handle.count():
        return ""
    at_max = handle.evaluate(
        "e => e.getAttribute('aria-valuenow') !== null && "
        "+e.getAttribute('aria-valuenow') >= +e.getAttribute('aria-valuemax')")
    handle.focus()
    key = "ArrowLeft" if at_max else "ArrowRight"
    handle.press(key)
    return key


def drive_explorers(page, shot_prefix: Path) -> tuple[list[dict], list[str]]:
    """Move each control of each explorer once; the answer counter must go up in budget."""
    records, problems = [], []
    boxes = page.locator(".jp-NotebookPanel .dt-explorer")
    for i in range(boxes.count()):
        box = boxes.nth(i)
        box.scroll_into_view_if_needed()
        rows = box.locator(".dt-explorer-control")
        if rows.count() == 0:
            problems.append(f"explorer {i}: no control (.dt-explorer-control)")
        for j in range(rows.count()):
            row = rows.nth(j)
            label = row.inner_text().strip().splitlines()[0] if row.inner_text().strip() else ""
            before = _count(_status(box))
            t0 = time.perf_counter()
            how = move_control(row)
            if not how:
                problems.append(f"explorer {i} control {j} ({label}): nothing to move")
                continue
            seen_busy = False
            status = ""
            budget = ANSWER_BUDGET_S
            while time.perf_counter() - t0 < budget:
                status = _status(box)
                seen_busy |= "computing" in status
                if _count(status) > before:
                    break
                if seen_busy and budget == ANSWER_BUDGET_S and (
                        time.perf_counter() - t0 > ANSWER_BUDGET_S - 0.1):
                    budget = HEAVY_BUDGET_S  # busy, and it says so: a heavier setting
                time.sleep(0.02)
            wall = time.perf_counter() - t0
            after = _count(status)
            m = re.search(r"answered in ([0-9.]+) s", status)
            rec = {"explorer": i, "control": j, "label": label, "move": how,
                   "counter_before": before, "counter_after": after,
                   "wall_s": round(wall, 3), "status": status,
                   "reported_s": float(m.group(1)) if m else None,
                   "cached": "from the cache" in status, "saw_computing": seen_busy,
                   "heavy": wall > ANSWER_BUDGET_S}
            records.append(rec)
            print(f"  explorer {i} control {j} ({label}, {how}): {status!r}, "
                  f"{wall:.2f} s in the browser")
            if after <= before:
                problems.append(f"explorer {i} control {j} ({label}): no new answer within "
                                f"{budget:.0f} s (status {status!r}"
                                + ("" if seen_busy else ", never showed that it was busy") + ")")
        box.screenshot(path=f"{shot_prefix}-explorer{i}.png")
    return records, problems


# ---------------------------------------------------------------- the test

def full_screenshot(page, path: Path) -> None:
    """The whole notebook in one picture: a viewport as tall as the notebook (at most 16000
    px, Chromium's limit), scrolled to the top."""
    outer = ".jp-NotebookPanel:not(.lm-mod-hidden) .jp-WindowedPanel-outer"
    height = page.evaluate(f"() => document.querySelector('{outer}').scrollHeight")
    page.set_viewport_size({"width": 1280, "height": min(int(height) + 200, 16000)})
    page.wait_for_timeout(500)
    page.evaluate(f"() => document.querySelector('{outer}').scrollTop = 0")
    page.wait_for_timeout(500)
    page.screenshot(path=str(path))
    page.set_viewport_size({"width": 1280, "height": 900})


def test_chapters_found():
    assert "book/02_lumped.ipynb" in NOTEBOOKS and len(NOTEBOOKS) >= 9, NOTEBOOKS


@pytest.mark.parametrize("rel", NOTEBOOKS)
def test_chapter_runs_in_jupyterlab(lab_tab, rel):
    nb = json.loads((ROOT / rel).read_text())
    name = Path(rel).stem
    OUT.mkdir(parents=True, exist_ok=True)
    SHOTS.mkdir(parents=True, exist_ok=True)
    problems, n_solutions = source_problems(nb)
    ks = nb.get("metadata", {}).get("kernelspec", {}).get("name")
    if ks != "python3":
        problems.append(f"kernelspec name {ks!r}: JupyterLab asks for a kernel (no kernelspec) "
                        "or starts none (unknown name); use 'python3'")

    tab = lab_tab()
    tab.fresh()
    page, blocked, console = tab.page, tab.blocked, tab.console
    record: dict = {"notebook": rel}
    try:
        record["open_s"] = round(open_notebook(page, rel), 2)
        run_s, state = run_all(page, rel)
        record.update(run_all_s=round(run_s, 2), cells=state["total"], ran=state["counted"])
        print(f"\n{rel}: opened in {record['open_s']:.1f} s, Run All {run_s:.1f} s "
              f"({state['counted']}/{state['total']} code cells)")
        if state["errors"]:
            problems.append(f"cell errors: {state['errors'][:3]}")
        if state["counted"] < state["total"]:
            problems.append(f"only {state['counted']} of {state['total']} code cells ran")
        audit = page.evaluate(AUDIT_JS)
        problems += audit_problems(audit, n_solutions)
        record.update(solutions=audit["solutions"], explorers=audit["explorers"],
                      stderr=state["stderr"])
        if state["stderr"]:
            print(f"  stderr outputs: {state['stderr'][:3]}")
        full_screenshot(page, SHOTS / f"{name}.png")
        answers: list[dict] = []
        if audit["explorers"]:
            answers, more = drive_explorers(page, SHOTS / name)
            problems += more
        record["answers"] = answers
        if answers:
            walls = sorted(a["wall_s"] for a in answers)
            record["answer_wall_s"] = {"median": walls[len(walls) // 2], "max": walls[-1]}
    finally:
        real = [u for u in blocked if not IGNORABLE.search(u)]
        record.update(blocked=list(blocked), console_errors=console[:20], problems=problems)
        (OUT / f"{name}.json").write_text(json.dumps(record, indent=1))
    if real:
        problems.append(f"requests leaving localhost: {real[:4]}")
    assert not problems, f"{rel} in JupyterLab:\n  " + "\n  ".join(problems)
    if rel in NO_EXPLORER:
        assert not audit["explorers"], f"{rel} has an explorer now: drop it from NO_EXPLORER"
    elif not audit["explorers"]:
        pytest.fail(f"{rel}: no live explorer (.dt-explorer) after Run All")
