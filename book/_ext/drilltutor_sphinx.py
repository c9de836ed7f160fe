"""Small Sphinx fix-ups for the drilltutor book.

* sphinx-thebe registers its inline configuration script twice under Jupyter Book 1, so every
  page redeclared ``const THEBE_JS_URL`` and logged a console error: keep each script once.
* The widgets HTML manager calls the MathJax 2 API; a tiny shim forwards it to MathJax 3.
* Table cells may wrap long inline code (drilltutor.css).
"""

from __future__ import annotations

from pathlib import Path

STATIC = Path(__file__).parent / "static"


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


def _add_static(app):
    app.config.html_static_path.append(str(STATIC))


def setup(app):
    app.connect("builder-inited", _add_static)
    app.add_js_file("mathjax-hub-shim.js", defer="defer", priority=510)
    app.add_css_file("drilltutor.css")
    app.connect("html-page-context", _dedupe_scripts, priority=1000)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
