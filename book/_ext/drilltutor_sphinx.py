"""Sphinx machinery of the drilltutor book.

* sphinx-thebe registers its inline configuration script twice under Jupyter Book 1, so every
  page redeclared ``const THEBE_JS_URL`` and logged a console error: keep each script once.
* The widgets HTML manager calls the MathJax 2 API; a tiny shim forwards it to MathJax 3.
* plotly.js (vendored by tools/vendor.sh) is added only to the pages that hold a kernel-free
  figure (:mod:`drilltutor.plots.kernelfree`).
* ``widgets-assets-path.js`` makes the widgets manager load its fonts from the book, not a CDN.
* Every figure gets its phone rendering: a PNG output whose metadata carries
  ``drilltutor-phone`` (:mod:`drilltutor.plots._phone`) gains a second image node next to
  the desktop one; the page writes the pair as one ``<picture>`` whose ``<source>`` is the
  phone image below 540 px, so a reader downloads the one image that fits the screen.
* Numbers in the prose are jupyterlab-myst inline expressions ``{eval}`expr```: the result
  stored in the Markdown cell's ``user_expressions`` (``tools/execute.py``) replaces each one
  before MyST parses the page; a missing or failed one is a build warning (an error under -W).
  The notebooks' saved widget state is dropped: the static book shows every explorer by its
  kernel-free rendering (``nb_mime_priority_overrides`` in ``_config.yml``), never a control
  that needs a kernel.
* The ``drilltutor-table`` directive renders a parameter table from the library at build time
  (the notation page): ``notation``, ``lumped``, ``friction``, ``physical`` or ``normalized``.
"""

from __future__ import annotations

import binascii
import hashlib
import json
import re
from pathlib import Path

from docutils import nodes
from sphinx.util.docutils import SphinxDirective

STATIC = Path(__file__).parent / "static"
KERNEL_FREE_CLASS = "dt-kernelfree"  # drilltutor.plots.kernelfree.CSS_CLASS
PLOTLY_JS = "plotly/plotly-basic.min.js"  # under book/_vendor (html_static_path)
PHONE_KEY = "drilltutor-phone"  # drilltutor.plots._phone.PHONE_KEY
GLUE_PREFIX = "application/papermill.record/"  # myst_nb.ext.glue


def _phone_twins(notebook: Path) -> dict[str, bytes]:
    """``{sha256 of a desktop PNG: phone PNG bytes}`` for the outputs of a notebook.

    myst-nb names an output image by the sha256 of its bytes, so the hash finds its node.
    """
    twins: dict[str, bytes] = {}
    cells = json.loads(notebook.read_text(encoding="utf-8")).get("cells", [])
    for cell in cells:
        for out in cell.get("outputs", []):
            for mime, meta in (out.get("metadata") or {}).items():
                phone = meta.get(PHONE_KEY) if isinstance(meta, dict) else None
                data = out.get("data") or {}
                # a glued output keeps its metadata under the bare mime type
                desktop = data.get(mime, data.get(GLUE_PREFIX + mime))
                if phone and isinstance(desktop, str):
                    key = hashlib.sha256(binascii.a2b_base64(desktop)).hexdigest()
                    twins[key] = binascii.a2b_base64(phone)
    return twins


def _add_phone_images(app, doctree):
    source = Path(app.env.doc2path(app.env.docname))
    if source.suffix != ".ipynb":
        return
    twins = _phone_twins(source)
    for img in list(doctree.findall(nodes.image)):
        uri = img.get("uri", "")
        name = uri.rsplit("/", 1)[-1]
        phone = twins.get(name.removesuffix(".png")) if name.endswith(".png") else None
        if phone is None:
            continue
        # myst-nb's URIs are relative to the source folder when they start with "/"
        folder = (Path(app.srcdir) / uri.lstrip("/")).parent if uri.startswith("/") \
            else (source.parent / uri).parent
        phone_name = hashlib.sha256(phone).hexdigest() + ".png"
        (folder / phone_name).write_bytes(phone)
        twin = img.deepcopy()
        twin["uri"] = uri[: len(uri) - len(name)] + phone_name
        img["classes"].append("dt-desktop")
        twin["classes"].append("dt-phone")
        img.parent.insert(img.parent.index(img) + 1, twin)


#: the desktop image and its phone twin, as Sphinx writes the two image nodes
_IMAGE_PAIR = re.compile(
    r'<img (?P<pre>[^>]*?)class="(?P<cls>[^"]*\bdt-desktop\b[^"]*)"(?P<post>[^>]*?)\s*/?>\s*'
    r'<img [^>]*?class="[^"]*\bdt-phone\b[^"]*"[^>]*?src="(?P<phone>[^"]+)"[^>]*?/?>')
PHONE_MEDIA = "(max-width: 540px)"  # drilltutor.css switches the layout at the same width


def _picture(m: re.Match) -> str:
    cls = " ".join(c for c in m["cls"].split() if c != "dt-desktop")
    cls_attr = f'class="{cls}" ' if cls else ""
    return (f'<picture class="dt-picture"><source media="{PHONE_MEDIA}" srcset="{m["phone"]}" />'
            f'<img {m["pre"]}{cls_attr}{m["post"].strip()} /></picture>')


def _one_image_per_screen(app, pagename, templatename, context, doctree):
    """Each figure's two renderings become one ``<picture>``: the browser fetches one image
    (the phone one below 540 px), where two ``<img>`` hidden by CSS are both downloaded."""
    body = context.get("body")
    if body and "dt-phone" in body:
        context["body"] = _IMAGE_PAIR.sub(_picture, body)


def _dedupe_scripts(app, pagename, templatename, context, doctree):
    scripts = context.get("script_files")
    if not scripts:
        return
    seen: set[tuple[str, str]] = set()
    unique = []
    for js in scripts:
        attrs = getattr(js, "attributes", {})
        key = (str(getattr(js, "filename", js) or ""), str(attrs.get("body", "")))
        if key in seen:
            continue
        seen.add(key)
        unique.append(js)
    context["script_files"] = unique


def _plotly_where_needed(app, pagename, templatename, context, doctree):
    if KERNEL_FREE_CLASS in context.get("body", ""):
        # before require.js (priority 500 for the widgets) and deferred like MathJax
        app.add_js_file(PLOTLY_JS, priority=400, defer="defer")


def _add_static(app):
    app.config.html_static_path.append(str(STATIC))


def _cell_text(value: object) -> str:
    if isinstance(value, float):
        return f"{value:.4g}"
    return str(value)


class ParameterTable(SphinxDirective):
    """``{drilltutor-table} notation``: a table built from drilltutor.tables at build time
    (option ``:caption:``, typeset like the text)."""

    required_arguments = 1
    has_content = False
    option_spec = {"caption": str}

    def run(self):
        from drilltutor import tables

        makers = {
            "notation": tables.notation_rows,
            "lumped": tables.lumped_table,
            "friction": tables.friction_table,
            "physical": tables.physical_table,
            "normalized": tables.normalized_table,
        }
        name = self.arguments[0]
        if name not in makers:
            raise self.error(f"drilltutor-table: unknown table {name!r}; one of {sorted(makers)}")
        head, *body = makers[name]()
        if name != "notation":
            # a parameter is shown by its symbol (the library's rows name it, e.g. "alpha1");
            # the normalised g and h carry the tilde of the paper's Table III
            symbol = dict(tables.SYMBOLS)
            if name == "normalized":
                symbol.update(g=r"$\tilde g$", h=r"$\tilde h$")
            body = [[symbol.get(str(row[0]), row[0]), *row[1:]] for row in body]
        table = nodes.table(classes=["dt-param-table"])
        if "caption" in self.options:
            title, messages = self.state.inline_text(self.options["caption"], self.lineno)
            table += nodes.title("", "", *title)
            table += messages
        group = nodes.tgroup(cols=len(head))
        table += group
        for _ in head:
            group += nodes.colspec(colwidth=1)
        thead, tbody = nodes.thead(), nodes.tbody()
        group += thead
        group += tbody
        for rows, parent in (([head], thead), (body, tbody)):
            for row in rows:
                tr = nodes.row()
                for value in row:
                    entry = nodes.entry()
                    para = nodes.paragraph()
                    inline, messages = self.state.inline_text(_cell_text(value), self.lineno)
                    para += inline
                    entry += para
                    entry += messages
                    tr += entry
                parent += tr
        return [table]


def _inline_numbers(app, docname, source):
    """Substitute the stored inline expressions of a notebook; drop its widget state."""
    path = Path(app.env.doc2path(docname))
    if path.suffix != ".ipynb":
        return
    from sphinx.util import logging

    from drilltutor.inline import EXPRESSION, shown

    log = logging.getLogger(__name__)
    nb = json.loads(source[0])
    for k, cell in enumerate(nb.get("cells", [])):
        if cell.get("cell_type") != "markdown":
            continue
        text = "".join(cell.get("source", ""))
        if "{eval}" not in text:
            continue
        stored = {e.get("expression"): e.get("result", {})
                  for e in (cell.get("metadata") or {}).get("user_expressions") or []}

        def sub(m, stored=stored, k=k):
            expr = m.group(1)
            if expr not in stored:
                log.warning(f"{docname}: cell {k}: inline expression {expr!r} has no stored "
                            "result (run tools/execute.py)", location=docname)
                return "??"
            try:
                out = shown(stored[expr])
            except ValueError as exc:
                log.warning(f"{docname}: cell {k}: {exc}", location=docname)
                return "??"
            if out.startswith(("np.", "array(")):
                log.warning(f"{docname}: cell {k}: {expr!r} shows {out!r}: format it as a str",
                            location=docname)
            return out

        cell["source"] = EXPRESSION.sub(sub, text)
    nb.get("metadata", {}).pop("widgets", None)
    source[0] = json.dumps(nb)


def setup(app):
    app.connect("builder-inited", _add_static)
    app.connect("source-read", _inline_numbers)
    app.add_js_file("widgets-assets-path.js", priority=200)
    app.add_js_file("mathjax-hub-shim.js", defer="defer", priority=510)
    app.add_css_file("drilltutor.css")
    app.add_directive("drilltutor-table", ParameterTable)
    # before Sphinx's image collector (priority 500), which then copies the phone images too
    app.connect("doctree-read", _add_phone_images, priority=400)
    app.connect("html-page-context", _plotly_where_needed, priority=500)
    app.connect("html-page-context", _one_image_per_screen, priority=600)
    app.connect("html-page-context", _dedupe_scripts, priority=1000)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
