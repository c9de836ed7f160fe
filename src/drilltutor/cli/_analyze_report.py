"""``drilltutor analyze --report DIR``: one offline HTML page (figures embedded) and
``numbers.json``."""

from __future__ import annotations

import base64
import html
import io
import json
import math
from pathlib import Path

__all__ = ["write_report"]


def _figure(analysis) -> str:
    """Base64 PNG: the simulated bit speed per set point, and bound vs simulated size."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(10, 3.6), layout="constrained")
    for p in analysis.set_points:
        t = [x - p.trace_t[0] for x in p.trace_t] if p.trace_t else []
        ax1.plot(t, p.trace_z1, lw=1.2, label=f"$\\Omega_0$ = {p.omega0:.3g} rad/s")
    ax1.set_xlabel("time in the final third of the run [s]")
    ax1.set_ylabel("bit speed $z_1$ [rad/s]")
    ax1.legend(fontsize=8)
    om = [p.omega0 for p in analysis.set_points]
    bnd = [p.bound["bound_H"] for p in analysis.set_points]
    sim = [p.attractor["max_H"] for p in analysis.set_points]
    ok = [(w, b) for w, b in zip(om, bnd, strict=True) if math.isfinite(b)]
    if ok:
        ax2.plot(*zip(*ok, strict=True), "o-", label="certified bound")
    fin = [(w, s) for w, s in zip(om, sim, strict=True) if math.isfinite(s) and s > 0]
    if fin:
        ax2.plot(*zip(*fin, strict=True), "s--", label="simulated max")
    crit = analysis.summary.critical["omega0_critical"]
    if math.isfinite(crit) and crit > 0:
        ax2.axvline(crit, color="0.4", lw=1, ls=":", label="$\\Omega_0^*$")
    if ok or fin:
        ax2.set_yscale("log")
    ax2.set_xlabel("set point $\\Omega_0$ [rad/s]")
    ax2.set_ylabel("$\\|X - X_\\infty\\|_{\\mathcal{H}}$")
    ax2.legend(fontsize=8)
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=110)
    plt.close(fig)
    return base64.b64encode(buf.getvalue()).decode("ascii")


def _table_html(rows) -> str:
    head = "".join(f"<th>{html.escape(str(c))}</th>" for c in rows[0])
    body = "".join("<tr>" + "".join(f"<td>{html.escape(str(c))}</td>" for c in r) + "</tr>"
                   for r in rows[1:])
    return f"<table><thead><tr>{head}</tr></thead><tbody>{body}</tbody></table>"


def write_report(outdir: str, analyses, result: dict) -> dict:
    """Write ``index.html`` and ``numbers.json`` into ``outdir`` (created if needed).

    Parameters
    ----------
    outdir : str
        The output directory.
    analyses : sequence of drilltutor.analyze.Analysis
        The analyses (their traces give the figures).
    result : dict
        The JSON result (``{"analyses": [...]}``) written to ``numbers.json``.

    Returns
    -------
    dict
        ``{"html": path, "numbers": path}``.
    """
    from .analyze import _tables

    out = Path(outdir)
    if out.exists() and not out.is_dir():
        raise ValueError(f"report: {outdir} exists and is not a directory")
    out.mkdir(parents=True, exist_ok=True)
    numbers = out / "numbers.json"
    numbers.write_text(json.dumps(result, indent=2) + "\n", encoding="utf-8")
    tables = _tables(result)
    parts = []
    for i, a in enumerate(analyses):
        parts.append(f"<h2>{html.escape(a.rig.title or a.rig.name)}</h2>"
                     f"<p class='src'>Source: {html.escape(a.rig.source)}</p>")
        parts.append(_table_html([["quantity", "value"]] + tables[2 * i][1:]))
        parts.append(_table_html(tables[2 * i + 1]))
        parts.append(f"<img alt='Simulated bit speed per set point, and the certified bound "
                     f"against the simulated size of the attractor, for {a.rig.name}' "
                     f"src='data:image/png;base64,{_figure(a)}'>")
        if a.rig.assumptions:
            parts.append("<ul>" + "".join(f"<li>{html.escape(s)}</li>"
                                          for s in a.rig.assumptions) + "</ul>")
    page = ("<!doctype html><html lang='en'><head><meta charset='utf-8'>"
            "<title>drilltutor analyze</title><style>body{font-family:sans-serif;"
            "max-width:60em;margin:auto}table{border-collapse:collapse;margin:1em 0}"
            "td,th{border:1px solid #ccc;padding:2px 6px}img{max-width:100%}"
            ".src{color:#555}</style></head><body><h1>drilltutor analyze</h1>"
            + "".join(parts) + "<p>Every number: numbers.json.</p></body></html>\n")
    index = out / "index.html"
    index.write_text(page, encoding="utf-8")
    return {"html": str(index), "numbers": str(numbers)}
