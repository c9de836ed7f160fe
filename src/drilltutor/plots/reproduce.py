"""Figures of ``drilltutor reproduce`` that no topic module draws: tables as images, the
time series of the paper's Fig. 7 and the paper-vs-drilltutor comparison table."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np
from matplotlib.figure import Figure

from ..errors import ParameterError
from ..validate import finite_or_nan

__all__ = ["table_figure", "simulation_figure", "comparison_figure"]


def _cell(v: Any) -> str:
    if isinstance(v, (float, np.floating)):
        v = float(finite_or_nan(v))
        return "-" if np.isnan(v) else f"{v:.4g}"
    return str(v)


def table_figure(rows: Sequence[Sequence[Any]], *, title: str = "",
                 col_widths: Sequence[float] | None = None) -> Figure:
    """A table (first row = header) rendered as an image; floats to 4 significant digits.

    Parameters
    ----------
    rows
        Header row, then at least one body row.
    title
        Title above the table.
    col_widths
        Relative column widths (``None``: fitted to the text).

    Returns
    -------
    matplotlib.figure.Figure
        The table.
    """
    if len(rows) < 2:
        raise ParameterError("rows must hold a header and at least one row")
    head, *body = rows
    text = [[_cell(v) for v in r] for r in body]
    width = max(6.0, 1.6 * len(head))
    fig = Figure(figsize=(width, 0.6 + 0.32 * (len(body) + 1)))
    ax = fig.add_subplot()
    ax.axis("off")
    tab = ax.table(cellText=text, colLabels=[str(h) for h in head], loc="center",
                   cellLoc="left", colWidths=col_widths)
    tab.auto_set_font_size(False)
    tab.set_fontsize(8)
    if col_widths is None:
        tab.auto_set_column_width(list(range(len(head))))
    tab.scale(1.0, 1.25)
    for (r, _c), cell in tab.get_celld().items():
        if r == 0:
            cell.set_text_props(weight="bold")
            cell.set_facecolor("0.9")
    if title:
        ax.set_title(title, fontsize=10)
    return fig


def simulation_figure(runs: Mapping[str, Any], *, title: str = "") -> Figure:
    """Bit speed ``z1`` (top) and top speed ``phi_t(0, t)`` (bottom) of simulations, stick
    phases shaded.

    Parameters
    ----------
    runs
        Legend label -> simulation result (``t``, ``z1``, ``phi_t0``, ``stick_intervals``,
        ``omega0``), e.g. ``drilltutor.experiments.stick_slip_runs().runs()``.
    title
        Title of the upper panel.

    Returns
    -------
    matplotlib.figure.Figure
        The two panels.
    """
    if not runs:
        raise ParameterError("runs must not be empty")
    fig = Figure(figsize=(7.5, 4.8))
    ax, ax2 = fig.subplots(2, 1, sharex=True, height_ratios=[2, 1])
    for k, (label, r) in enumerate(runs.items()):
        # the face's one non-finite policy: a diverged sample is a gap, never a spike
        t = finite_or_nan(r.t)
        ax.plot(t, finite_or_nan(r.z1), lw=0.9, color=f"C{k}", label=label)
        ax2.plot(t, finite_or_nan(r.phi_t0), lw=0.9, color=f"C{k}")
        si = np.asarray(r.stick_intervals).reshape(-1, 2)
        for a, b in si:
            ax.axvspan(a, b, color=f"C{k}", alpha=0.08, lw=0)
    om = next(iter(runs.values())).omega0
    ax.axhline(om, color="0.4", ls=":", lw=0.8, label=rf"$\Omega_0 = {om:g}$")
    ax.set_ylabel(r"bit speed $z_1 = \phi_t(1, t)$")
    ax2.set_ylabel(r"$\phi_t(0, t)$")
    ax2.set_xlabel("t [s]")
    ax.legend(fontsize=7, loc="upper right")
    for a in (ax, ax2):
        a.grid(alpha=0.3)
    if title:
        ax.set_title(title, fontsize=10)
    fig.tight_layout()
    return fig


def comparison_figure(comparisons: Sequence[Any], *, title: str = "") -> Figure:
    """Paper vs drilltutor as a table.

    Parameters
    ----------
    comparisons
        :class:`drilltutor.report.PaperComparison` rows.
    title
        Title above the table.

    Returns
    -------
    matplotlib.figure.Figure
        The table.
    """
    rows: list[list[Any]] = [["key", "form", "paper", "ours", "agrees"]]
    for c in comparisons:
        ours = "error" if c.error else c.ours
        rows.append([c.key, c.form[:48], c.paper, "-" if ours is None else ours,
                     {True: "yes", False: "no", None: "-"}[c.agrees]])
    return table_figure(rows, title=title, col_widths=[0.26, 0.42, 0.12, 0.1, 0.06])
