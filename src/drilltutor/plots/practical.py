"""Figures of Theorem 2 (theo:practical): X_bound curves, tau0 search, simulation vs bound."""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np
from matplotlib.figure import Figure

from ..practical import BoundCurve, PracticalBound

__all__ = [
    "plot_xbound_order",
    "plot_bound_curve",
    "plot_tau0_trace",
    "plot_energy_vs_bound",
    "plot_attractor_vs_bound",
    "plot_sector_check",
]

_LABELS = {"ki": r"$k_i$", "kp": r"$k_p$", "omega0": r"$\Omega_0$ [rad/s]", "N": "order $N$",
           "tau0": r"$\tau_0$"}


def _finite(x: Sequence[float], y: Sequence[float]) -> tuple[np.ndarray, np.ndarray]:
    x, y = np.asarray(x, dtype=float), np.asarray(y, dtype=float)
    ok = np.isfinite(x) & np.isfinite(y)
    return x[ok], y[ok]


def _mark_infeasible(ax, curve: BoundCurve, color) -> None:
    bad = [v for v, b in zip(curve.values, curve.bounds, strict=True)
           if not math.isfinite(b.X_bound)]
    if bad:
        ax.plot(bad, np.full(len(bad), 1.0), "x", color=color, transform=ax.get_xaxis_transform(),
                clip_on=False, label="not certified")


def plot_bound_curve(
    curves: BoundCurve | Mapping[str, BoundCurve],
    *,
    paper: Mapping[str, Any] | None = None,
    logy: bool = True,
    title: str | None = None,
) -> Figure:
    """``X_bound`` along one parameter (fig:bestKi, fig:bestKp, fig:xboundOmega0, ...).

    ``paper`` optionally draws printed reference values: ``{"x": [...], "y": [...],
    "label": "paper says ..."}`` (typed numbers, clearly labelled).  Infeasible points are
    marked with ``x`` on the top edge ("not certified": infeasible or inconclusive).
    """
    if isinstance(curves, BoundCurve):
        curves = {"drilltutor": curves}
    fig = Figure(figsize=(6.4, 3.8))
    ax = fig.add_subplot()
    parameter = None
    for k, (label, c) in enumerate(curves.items()):
        parameter = c.parameter
        x, y = _finite(c.values, c.x_bound)
        line = ax.plot(x, y, "o-", ms=4, label=label, color=f"C{k}")[0]
        _mark_infeasible(ax, c, line.get_color())
    if paper:
        px, py = _finite(paper["x"], paper["y"])
        ax.plot(px, py, "s--", color="0.4", ms=4, label=paper.get("label", "paper says"))
    if logy:
        ax.set_yscale("log")
    ax.set_xlabel(_LABELS.get(parameter, str(parameter)))
    ax.set_ylabel(r"$X_{bound}$")
    ax.grid(True, which="both", alpha=0.3)
    handles, labels = ax.get_legend_handles_labels()
    uniq = dict(zip(labels, handles, strict=True))
    ax.legend(uniq.values(), uniq.keys(), fontsize=8)
    if title:
        ax.set_title(title)
    fig.tight_layout()
    return fig


def plot_xbound_order(curves: Mapping[str, BoundCurve], *, paper_value: float = 28.0) -> Figure:
    """fig:xboundOrder: ``X_bound`` vs ``N`` for several ``tau0``, with the printed limit."""
    fig = plot_bound_curve(curves, title=r"$X_{bound}$ vs order ($k_p=10^{-3}$, $k_i=10$)")
    ax = fig.axes[0]
    ax.axhline(paper_value, color="0.4", ls="--", label=f"paper says {paper_value:g}")
    handles, labels = ax.get_legend_handles_labels()
    uniq = dict(zip(labels, handles, strict=True))
    ax.legend(uniq.values(), uniq.keys(), fontsize=8)
    return fig


def plot_tau0_trace(bounds: PracticalBound | Mapping[str, PracticalBound]) -> Figure:
    """Every ``(tau0, X_bound)`` evaluated by the ``tau0`` search (infeasible omitted)."""
    if isinstance(bounds, PracticalBound):
        bounds = {"search": bounds}
    fig = Figure(figsize=(6.4, 3.6))
    ax = fig.add_subplot()
    for k, (label, b) in enumerate(bounds.items()):
        pts = sorted(b.tau0_trace)
        x, y = _finite([p[0] for p in pts], [p[1] for p in pts])
        ax.plot(x, y, "o-", ms=3, color=f"C{k}", label=label)
        if math.isfinite(b.X_bound):
            ax.plot([b.tau0], [b.X_bound], "*", ms=12, color=f"C{k}")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel(r"$\tau_0$")
    ax.set_ylabel(r"$X_{bound}(\tau_0)$")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    return fig


def plot_energy_vs_bound(result, bounds: Mapping[str, PracticalBound]) -> Figure:
    """fig:energy: simulated ``||X - X_inf||_H`` and ``|z1 - Omega0|`` against the bounds."""
    fig = Figure(figsize=(7.0, 4.0))
    ax = fig.add_subplot()
    t = np.asarray(result.t)
    ax.plot(t, np.sqrt(result.energy), lw=0.8, color="C0", label=r"$\|X - X_\infty\|_H$")
    ax.plot(t, np.abs(result.z1 - result.omega0), lw=0.6, color="C1", alpha=0.8,
            label=r"$|z_1 - \Omega_0|$")
    for k, (label, b) in enumerate(bounds.items()):
        if math.isfinite(b.X_bound):
            what = r"$|\tilde z_1|$" if b.which_eps == "printed" else r"$\|\tilde X\|_H$"
            ax.axhline(b.X_bound, color=f"C{k + 2}", ls="--",
                       label=f"{label}: {b.X_bound:.4g} (bounds {what})")
    ax.set_yscale("log")
    ax.set_xlabel("t [s]")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=7, loc="lower right")
    fig.tight_layout()
    return fig


def plot_attractor_vs_bound(rows: Sequence[Mapping[str, Any]]) -> Figure:
    """Simulated ultimate size vs ``X_bound`` over ``Omega0`` (rows of compare_with_simulation)."""
    fig = Figure(figsize=(6.8, 3.8))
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
    ax.set_xlabel(r"$\Omega_0$ [rad/s]")
    ax.grid(True, which="both", alpha=0.3)
    handles, labels = ax.get_legend_handles_labels()
    uniq = dict(zip(labels, handles, strict=True))
    ax.legend(uniq.values(), uniq.keys(), fontsize=7)
    fig.tight_layout()
    return fig


def plot_sector_check(result, *, t_min: float, t_max: float,
                      t_window: tuple[float, float] | None = None) -> Figure:
    """Applied friction along a run, with the sector bounds and the stick phases shaded.

    Points where ``T_min^2 <= T^2`` (lem:sectorsConditions) fails are highlighted.
    """
    t = np.asarray(result.t)
    T = np.asarray(result.friction)
    sel = np.ones_like(t, dtype=bool) if t_window is None else (
        (t >= t_window[0]) & (t <= t_window[1]))
    fig = Figure(figsize=(7.0, 4.2))
    ax, ax2 = fig.subplots(2, 1, sharex=True, height_ratios=[2, 1])
    ax.plot(t[sel], T[sel] / 1e3, lw=0.8, color="C0", label="applied friction $T$")
    bad = sel & (T**2 < t_min**2)
    ax.plot(t[bad], T[bad] / 1e3, ".", ms=2, color="C3", label=r"$T_{min}^2 \leq T^2$ fails")
    for v, lab in ((t_min, r"$\pm T_{min}$"), (t_max, r"$\pm T_{max}$")):
        ax.axhline(v / 1e3, color="0.4", ls="--", lw=0.8, label=lab)
        ax.axhline(-v / 1e3, color="0.4", ls="--", lw=0.8)
    for a, b in np.asarray(result.stick_intervals).reshape(-1, 2):
        if t_window is None or (b >= t_window[0] and a <= t_window[1]):
            ax.axvspan(a, b, color="C1", alpha=0.15, lw=0)
            ax2.axvspan(a, b, color="C1", alpha=0.15, lw=0)
    ax.set_ylabel("torque [kN m]")
    ax.legend(fontsize=7, loc="lower right", ncol=2)
    ax2.plot(t[sel], result.z1[sel], lw=0.8, color="C2")
    ax2.axhline(result.omega0, color="0.4", ls=":", lw=0.8)
    ax2.set_ylabel(r"$z_1$ [rad/s]")
    ax2.set_xlabel("t [s] (shaded: stuck)")
    for a in (ax, ax2):
        a.grid(True, alpha=0.3)
    fig.tight_layout()
    return fig
