"""Figures of Theorem 2: X_bound curves, the tau0 search, simulation against the bound."""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np
from matplotlib.figure import Figure

from ..practical import BoundCurve, PracticalBound
from ..validate import finite_or_nan
from ._style import legend_outside, new_figure, styled

__all__ = [
    "plot_xbound_order",
    "plot_bound_curve",
    "plot_tau0_trace",
    "plot_energy_vs_bound",
    "plot_attractor_vs_bound",
    "plot_sector_check",
]

_LABELS = {"ki": r"integral gain $k_i$ (normalised)", "kp": r"proportional gain $k_p$ (normalised)",
           "omega0": r"set point $\Omega_0$ [rad/s]", "N": "order $N$ [-]",
           "tau0": r"LMI parameter $\tau_0$ [-]"}
_XBOUND = r"bound $X_{bound}$ [rad/s]"


def _finite(x: Sequence[float], y: Sequence[float]) -> tuple[np.ndarray, np.ndarray]:
    """Both arrays with non-finite values as NaN (gaps), never dropped."""
    return finite_or_nan(x), finite_or_nan(y)


def _mark_infeasible(ax, curve: BoundCurve, color, row: int = 0) -> bool:
    """Crosses inside the top of the axes (one row per curve, clear of the title)."""
    bad = [v for v, b in zip(curve.values, curve.bounds, strict=True)
           if not math.isfinite(b.X_bound)]
    if bad:
        ax.plot(bad, np.full(len(bad), 0.95 - 0.06 * row), "x", color=color, ms=7,
                transform=ax.get_xaxis_transform(), label="not certified")
    return bool(bad)


@styled
def plot_bound_curve(
    curves: BoundCurve | Mapping[str, BoundCurve],
    *,
    paper: Mapping[str, Any] | None = None,
    logy: bool = True,
    title: str | None = None,
) -> Figure:
    """``X_bound`` along one parameter (the paper's Figs. 8, 9 and 11).

    Parameters
    ----------
    curves
        One curve or ``{label: curve}``.
    paper
        Printed reference values ``{"x": [...], "y": [...], "label": "paper says ..."}``
        (read from ``drilltutor.paper.PRINTED`` by the caller, clearly labelled).
    logy
        Log scale for the bound.
    title
        Figure title.

    Returns
    -------
    Figure
        Points not certified (infeasible or inconclusive) are marked ``x`` on the top edge.
    """
    if isinstance(curves, BoundCurve):
        curves = {"drilltutor": curves}
    fig = new_figure(4.4)
    ax = fig.add_subplot()
    parameter = None
    marked = 0
    for k, (label, c) in enumerate(curves.items()):
        parameter = c.parameter
        x, y = _finite(c.values, c.x_bound)
        line = ax.plot(x, y, "o-", ms=4, label=label, color=f"C{k}")[0]
        marked += _mark_infeasible(ax, c, line.get_color(), row=marked)
    if paper:
        px, py = _finite(paper["x"], paper["y"])
        ax.plot(px, py, "s--", color="0.4", ms=4, label=paper.get("label", "paper says"))
    if logy:
        ax.set_yscale("log")
    if marked:  # headroom for the rows of crosses above the data
        lo, hi = ax.get_ylim()
        ax.set_ylim(lo, hi * (hi / lo) ** (0.1 * marked) if logy else hi + 0.1 * marked * (hi - lo))
    ax.set_xlabel(_LABELS.get(parameter, str(parameter)))
    ax.set_ylabel(_XBOUND)
    ax.grid(True, which="both", alpha=0.3)
    if title:
        ax.set_title(title)
    legend_outside(fig)
    return fig


@styled
def plot_xbound_order(curves: Mapping[str, BoundCurve], *,
                      paper_value: float | None = None) -> Figure:
    """The paper's Fig. 8: ``X_bound`` vs ``N`` for several ``tau0``, with the printed limit.

    Parameters
    ----------
    curves
        ``{label: curve along N}``.
    paper_value
        The printed limit (``None``: ``X_bound`` of the paper's Fig. 8 from
        ``drilltutor.paper.PRINTED``).

    Returns
    -------
    Figure
    """
    if paper_value is None:
        from ..paper import PRINTED

        paper_value = PRINTED["fig:xboundOrder/X_bound"]
    fig = plot_bound_curve.__wrapped__(
        curves, title=r"$X_{bound}$ vs order ($k_p=10^{-3}$, $k_i=10$)")
    ax = fig.axes[0]
    ax.axhline(paper_value, color="0.4", ls="--", label=f"paper says {paper_value:g}")
    for leg in list(fig.legends):
        leg.remove()
    legend_outside(fig)
    return fig


@styled
def plot_tau0_trace(bounds: PracticalBound | Mapping[str, PracticalBound]) -> Figure:
    """Every ``(tau0, X_bound)`` evaluated by the ``tau0`` search (not certified: gaps).

    Parameters
    ----------
    bounds
        One bound or ``{label: bound}`` (their ``tau0_trace``).

    Returns
    -------
    Figure
    """
    if isinstance(bounds, PracticalBound):
        bounds = {"search": bounds}
    fig = new_figure(4.2)
    ax = fig.add_subplot()
    for k, (label, b) in enumerate(bounds.items()):
        pts = sorted(b.tau0_trace)
        x, y = _finite([p[0] for p in pts], [p[1] for p in pts])
        ax.plot(x, y, "o-", ms=3, color=f"C{k}", label=label)
        if math.isfinite(b.X_bound):
            ax.plot([b.tau0], [b.X_bound], "*", ms=12, color=f"C{k}")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel(_LABELS["tau0"])
    ax.set_ylabel(r"bound $X_{bound}(\tau_0)$ [rad/s]")
    ax.grid(True, which="both", alpha=0.3)
    legend_outside(fig)
    return fig


@styled
def plot_energy_vs_bound(result, bounds: Mapping[str, PracticalBound]) -> Figure:
    """The paper's Fig. 10: simulated ``||X - X_inf||_H`` and ``|z1 - Omega0|`` vs the bounds.

    Parameters
    ----------
    result
        A nonlinear run with energy.
    bounds
        ``{label: PracticalBound}``; bounds not certified are not drawn.

    Returns
    -------
    Figure
    """
    fig = new_figure(4.6)
    ax = fig.add_subplot()
    t = np.asarray(result.t)
    ax.plot(t, finite_or_nan(np.sqrt(result.energy)), lw=1.0, color="C0",
            label=r"$\|X - X_\infty\|_H$")
    ax.plot(t, finite_or_nan(np.abs(result.z1 - result.omega0)), lw=0.8, color="C1", alpha=0.8,
            label=r"$|z_1 - \Omega_0|$")
    for k, (label, b) in enumerate(bounds.items()):
        if math.isfinite(b.X_bound):
            what = r"$|\tilde z_1|$" if b.which_eps == "printed" else r"$\|\tilde X\|_H$"
            ax.axhline(b.X_bound, color=f"C{k + 2}", ls="--",
                       label=f"{label}: {b.X_bound:.4g} (bounds {what})")
    ax.set_yscale("log")
    ax.set_xlabel("time t [s]")
    ax.set_ylabel("distance to the equilibrium [rad/s]")
    ax.grid(True, which="both", alpha=0.3)
    legend_outside(fig, ncols=1)
    return fig


@styled
def plot_attractor_vs_bound(rows: Sequence[Mapping[str, Any]]) -> Figure:
    """Simulated ultimate size vs ``X_bound`` over ``Omega0``.

    Parameters
    ----------
    rows
        Rows of ``compare_with_simulation`` (``bound``, ``simulation``, ``omega0``,
        ``X_bound``, ``max_H``, ``max_z1``).

    Returns
    -------
    Figure
    """
    fig = new_figure(4.8)
    ax = fig.add_subplot()
    sims = sorted({r["simulation"].split(",")[0] for r in rows})
    for k, lab in enumerate(sorted({r["bound"] for r in rows})):
        sel = sorted((r for r in rows if r["bound"] == lab), key=lambda r: r["omega0"])
        om = sorted({r["omega0"] for r in sel})
        xb = [next(r["X_bound"] for r in sel if r["omega0"] == o) for o in om]
        x, y = _finite(om, xb)
        ax.plot(x, y, "o--", color=f"C{k + 2}", label=f"bound: {lab}")
    for k, name in enumerate(("max_H", "max_z1")):
        for j, s in enumerate(sims):
            sel = sorted((r for r in rows if r["simulation"].split(",")[0] == s),
                         key=lambda r: r["omega0"])
            x, y = _finite([r["omega0"] for r in sel], [r[name] for r in sel])
            lab = (r"sim. $\max\|X-X_\infty\|_H$" if name == "max_H"
                   else r"sim. $\max|z_1-\Omega_0|$")
            ax.plot(x, y, ["s-", "^-"][k], color=f"C{k}", alpha=1.0 - 0.4 * j, ms=4,
                    label=f"{lab} ({s})")
    ax.set_yscale("log")
    ax.set_xlabel(_LABELS["omega0"])
    ax.set_ylabel("size of the oscillation [rad/s]")
    ax.grid(True, which="both", alpha=0.3)
    legend_outside(fig, ncols=2)
    return fig


@styled
def plot_sector_check(result, *, t_min: float, t_max: float,
                      t_window: tuple[float, float] | None = None) -> Figure:
    """Applied friction along a run, with the sector bounds and the stick phases shaded.

    Points where ``T_min^2 <= T^2`` (the paper's Lemma 3) fails are highlighted.

    Parameters
    ----------
    result
        A nonlinear run (``t``, ``friction``, ``z1``, ``omega0``, ``stick_intervals``).
    t_min, t_max
        Sector bounds [N m].
    t_window
        Time window drawn [s].

    Returns
    -------
    Figure
    """
    t = np.asarray(result.t)
    T = np.asarray(result.friction)
    sel = np.ones_like(t, dtype=bool) if t_window is None else (
        (t >= t_window[0]) & (t <= t_window[1]))
    fig = new_figure(5.4)
    ax, ax2 = fig.subplots(2, 1, sharex=True, height_ratios=[2, 1])
    ax.plot(t[sel], finite_or_nan(T[sel]) / 1e3, lw=1.0, color="C0", label="applied friction $T$")
    bad = sel & (T**2 < t_min**2)
    ax.plot(t[bad], T[bad] / 1e3, ".", ms=3, color="C3", label=r"$T_{min}^2 \leq T^2$ fails")
    ax.plot([], [], "s", ms=8, color="C1", alpha=0.3, label="stuck (shaded)")
    for v, lab, col, ls in ((t_min, r"$\pm T_{min}$", "C2", ":"),
                            (t_max, r"$\pm T_{max}$", "C1", "--")):
        ax.axhline(v / 1e3, color=col, ls=ls, lw=1.2, label=lab)
        ax.axhline(-v / 1e3, color=col, ls=ls, lw=1.2)
    for a, b in np.asarray(result.stick_intervals).reshape(-1, 2):
        if t_window is None or (b >= t_window[0] and a <= t_window[1]):
            ax.axvspan(a, b, color="C1", alpha=0.15, lw=0)
            ax2.axvspan(a, b, color="C1", alpha=0.15, lw=0)
    ax.set_ylabel("torque [kN m]")
    ax2.plot(t[sel], finite_or_nan(result.z1[sel]), lw=1.0, color="C2")
    ax2.axhline(result.omega0, color="0.4", ls=":", lw=0.8)
    ax2.set_ylabel(r"$z_1$ [rad/s]")
    ax2.set_xlabel("t [s] (shaded: stuck)")
    for a in (ax, ax2):
        a.grid(True, alpha=0.3)
    legend_outside(fig, [ax])
    return fig
