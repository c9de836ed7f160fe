"""Figures of the model chapters: lumped runs, distributed runs, Bode diagrams, sweeps."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import TYPE_CHECKING

import numpy as np
from matplotlib.figure import Figure

from ..errors import ParameterError
from ..validate import finite_or_nan
from ._style import DPI, legend_outside, new_figure, styled

if TYPE_CHECKING:  # result types only: plots take result objects
    from ..frequency import BodeData
    from ..models import SimulationResult, SweepResult

_NAN = finite_or_nan

__all__ = [
    "lumped_figure",
    "run_figure",
    "runs_figure",
    "energy_figure",
    "bode_figure",
    "bifurcation_figure",
    "profiles_figure",
    "profile_animation_html",
]


def _shade_sticks(ax, intervals, label=True):
    for k, (a, b) in enumerate(np.asarray(intervals).reshape(-1, 2)):
        ax.axvspan(a, b, color="0.85", lw=0, label="stuck" if (label and k == 0) else None)


@styled
def lumped_figure(result, *, title: str | None = None) -> Figure:
    """Bit and table speeds of a lumped run (stick phases shaded).

    Parameters
    ----------
    result
        A lumped run (``t``, ``z1``, ``omega_r``, ``omega0``, ``stick_intervals``).
    title
        Title above the axes (``None``: no title).

    Returns
    -------
    Figure
    """
    fig = new_figure(4.2)
    ax = fig.add_subplot()
    _shade_sticks(ax, result.stick_intervals)
    ax.plot(result.t, _NAN(result.z1), color="C3", lw=1.5, label=r"bit $\dot\Phi_b$")
    ax.plot(result.t, _NAN(result.omega_r), color="C0", lw=1.2, label=r"table $\dot\Phi_r$")
    ax.axhline(result.omega0, color="k", ls=":", lw=1, label=r"$\Omega_0$")
    ax.set_xlabel("time t [s]")
    ax.set_ylabel("angular speed [rad/s]")
    ax.set_title(title or "Lumped model under the PI")
    legend_outside(fig)
    return fig


@styled
def run_figure(
    result: SimulationResult,
    *,
    title: str | None = None,
    show_top: bool = True,
    energy: bool = True,
) -> Figure:
    """``z1 = phi_t(1, t)`` (and ``phi_t(0, t)``) of one distributed run, energy below.

    Parameters
    ----------
    result
        A distributed run.
    title
        Figure title (default: set point and scheme).
    show_top
        Also draw the rotary-table speed ``phi_t(0, t)``.
    energy
        Add the energy panel (when the run saved it).

    Returns
    -------
    Figure
    """
    rows = 2 if energy and result.energy is not None else 1
    fig = new_figure(6.2 if rows == 2 else 4.2)
    ax = fig.add_subplot(rows, 1, 1)
    _shade_sticks(ax, result.stick_intervals)
    ax.plot(result.t, _NAN(result.z1), color="C3", lw=1.4, label=r"bit $z_1 = \phi_t(1,t)$")
    if show_top:
        ax.plot(result.t, _NAN(result.phi_t0), color="C0", lw=1.1, label=r"top $\phi_t(0,t)$")
    ax.axhline(result.omega0, color="k", ls=":", lw=1, label=r"$\Omega_0$")
    ax.set_ylabel("angular speed [rad/s]")
    ax.set_title(title or f"$\\Omega_0$ = {result.omega0:g} rad/s, scheme {result.scheme}")
    if rows == 2:
        ax2 = fig.add_subplot(2, 1, 2, sharex=ax)
        ax2.semilogy(result.t, _NAN(np.maximum(result.energy, 1e-300)), color="C2")
        ax2.set_ylabel(r"$\Vert X - X_\infty\Vert_H^2$ (normalised)")
        ax.tick_params(labelbottom=False)
        ax2.set_xlabel("time t [s]")
    else:
        ax.set_xlabel("time t [s]")
    legend_outside(fig, [ax])
    return fig


@styled
def runs_figure(
    runs: Mapping[str, SimulationResult],
    *,
    t_range: tuple[float, float] | None = None,
    title: str | None = None,
    omega0: float | None = None,
) -> Figure:
    """Several runs' ``z1`` overlaid (e.g. schemes or time steps side by side).

    Parameters
    ----------
    runs
        ``{label: run}``.
    t_range
        Time window drawn [s].
    title
        Figure title.
    omega0
        Draw the set point [rad/s].

    Returns
    -------
    Figure
    """
    fig = new_figure(4.4)
    ax = fig.add_subplot()
    for k, (label, r) in enumerate(runs.items()):
        sel = slice(None)
        if t_range is not None:
            sel = (r.t >= t_range[0]) & (r.t <= t_range[1])
        ax.plot(r.t[sel], _NAN(r.z1[sel]), lw=1.3, color=f"C{k}", label=label)
    if omega0 is not None:
        ax.axhline(omega0, color="k", ls=":", lw=1, label=r"$\Omega_0$")
    ax.set_xlabel("time t [s]")
    ax.set_ylabel(r"bit speed $z_1$ [rad/s]")
    if title:
        ax.set_title(title)
    legend_outside(fig)
    return fig


@styled
def energy_figure(runs: Mapping[str, SimulationResult], *, title: str | None = None) -> Figure:
    """``||X - X_inf||_H^2`` of several runs on a log scale (the paper's Figs. 5 and 10).

    Parameters
    ----------
    runs
        ``{label: run}``; runs without energy are skipped.
    title
        Figure title.

    Returns
    -------
    Figure
    """
    fig = new_figure(4.2)
    ax = fig.add_subplot()
    for k, (label, r) in enumerate(runs.items()):
        if r.energy is None:
            continue
        ax.semilogy(r.t, _NAN(np.maximum(r.energy, 1e-300)), color=f"C{k}", lw=1.3, label=label)
    ax.set_xlabel("time t [s]")
    ax.set_ylabel(r"$\Vert X - X_\infty\Vert_H^2$ (normalised)")
    if title:
        ax.set_title(title)
    legend_outside(fig)
    return fig


@styled
def bode_figure(
    data: Mapping[str, BodeData],
    *,
    crossings_of: str | None = "DPM",
    fn=None,
    marker: float | None = None,
    marker_label: str = "",
) -> Figure:
    """The paper's Fig. 4: magnitude and unwrapped phase; ``-180`` crossings of one model marked.

    Parameters
    ----------
    data
        ``{name: BodeData}``.
    crossings_of
        Which model's ``-180`` degree crossings to mark.
    fn
        Transfer function of ``data[crossings_of]`` (to locate the crossings).
    marker, marker_label
        A vertical line (e.g. ``sqrt(k / I_b)``) and its legend entry.

    Returns
    -------
    Figure
    """
    from ..frequency import phase_crossings

    fig = new_figure(6.4)
    ax1 = fig.add_subplot(2, 1, 1)
    ax2 = fig.add_subplot(2, 1, 2, sharex=ax1)
    styles = {
        "DPM": ("C0", "-"),
        "LPM": ("C3", "--"),
        "LPM2": ("C2", ":"),
        "DPM (consistent)": ("C1", "-"),
    }
    for name, d in data.items():
        color, ls = styles.get(name, (None, "-"))
        ax1.semilogx(d.omega, _NAN(d.magnitude_db), color=color, ls=ls, label=d.name)
        ax2.semilogx(d.omega, _NAN(d.phase_deg), color=color, ls=ls, label=d.name)
    if crossings_of is not None and fn is not None and crossings_of in data:
        d = data[crossings_of]
        cr = phase_crossings(fn, d.omega)
        ph = np.interp(cr, d.omega, d.phase_deg)
        ax2.plot(cr, ph, "k.", ms=5, label=f"{d.name} crosses -180 (mod 360)")
    if marker is not None:
        for a in (ax1, ax2):
            a.axvline(marker, color="0.4", ls="--", lw=0.8)
        ax1.plot([], [], color="0.4", ls="--", lw=0.8, label=marker_label or f"{marker:.3g}")
    ax1.set_ylabel("magnitude [dB]")
    ax2.set_ylabel("phase [deg]")
    ax2.set_xlabel(r"$\omega$ [rad/s]")
    ax1.grid(True, which="both", lw=0.3)
    ax2.grid(True, which="both", lw=0.3)
    ax1.tick_params(labelbottom=False)
    legend_outside(fig)
    return fig


@styled
def bifurcation_figure(sweep: SweepResult, *, title: str | None = None) -> Figure:
    """Local maxima and minima of ``z1`` over the final window against ``Omega0``.

    Parameters
    ----------
    sweep
        A sweep over ``Omega0`` (``omega0``, ``peaks``, ``troughs``).
    title
        Figure title.

    Returns
    -------
    Figure
    """
    fig = new_figure(4.4)
    ax = fig.add_subplot()
    for om, pk, tr in zip(sweep.omega0, sweep.peaks, sweep.troughs, strict=True):
        ax.plot(np.full(pk.size, om), _NAN(pk), "C3.", ms=4)
        ax.plot(np.full(tr.size, om), _NAN(tr), "C0.", ms=4)
    ax.plot(sweep.omega0, sweep.omega0, "k:", lw=1, label=r"$z_1 = \Omega_0$")
    ax.plot([], [], "C3.", label="local maxima of $z_1$")
    ax.plot([], [], "C0.", label="local minima of $z_1$")
    ax.set_xlabel(r"$\Omega_0$ [rad/s]")
    ax.set_ylabel(r"$z_1$, last third of the run [rad/s]")
    ax.set_title(title or "Bifurcation diagram of the closed loop")
    legend_outside(fig)
    return fig


@styled
def profiles_figure(result: SimulationResult, times: Sequence[float]) -> Figure:
    """``phi_t(x, t)`` and ``phi_x(x, t)`` along the pipe at a few saved times.

    Parameters
    ----------
    result
        A run saved with profiles (``profile_every``).
    times
        Times to draw [s] (the nearest saved profile is used).

    Returns
    -------
    Figure
    """
    x, pt_times, pt, px = result.phi_profiles()
    fig = new_figure(5.6)
    a1 = fig.add_subplot(2, 1, 1)
    a2 = fig.add_subplot(2, 1, 2, sharex=a1)
    for k, t in enumerate(times):
        i = int(np.argmin(np.abs(pt_times - t)))
        a1.plot(x, _NAN(pt[i]), color=f"C{k}", label=f"t = {pt_times[i]:.2f} s")
        a2.plot(x, _NAN(px[i]), color=f"C{k}")
    a1.set_ylabel(r"$\phi_t(x,t)$ [rad/s]")
    a2.set_ylabel(r"$\phi_x(x,t)$ [rad]")
    a2.set_xlabel("normalised position x (0: rotary table, 1: bit)")
    a1.tick_params(labelbottom=False)
    legend_outside(fig, ncols=4)
    return fig


def profile_animation_html(
    result: SimulationResult, *, frames: int = 60, fps: int = 8, dpi: int = DPI,
    start: float | None = None,
) -> str:
    """A kernel-free animation of ``phi_t(x, t)`` travelling along the pipe.

    A Plotly figure (:mod:`drilltutor.plots.kernelfree`) with a time slider and a play
    button: vector text that stays readable on a phone, a few kB per frame instead of a PNG.

    Parameters
    ----------
    result
        A run saved with profiles (``profile_every``); ``frames`` are picked evenly.
    frames, fps
        Number of frames (at most 200) and playback speed [frames/s].
    dpi
        Unused (the figure is vector); kept so existing calls keep working.
    start
        Time [s] of the frame shown first (the nearest one); default: the first frame whose
        profile departs from a constant by 5 % of the speed range, so that a start from rest
        does not open on a flat, empty-looking line.

    Returns
    -------
    str
        Self-contained HTML (no CDN; the book serves plotly.js).
    """
    from .kernelfree import Control, build, compact

    del dpi
    x, times, pt, px = result.phi_profiles()
    if times.size < 2:
        raise ParameterError("the run saved fewer than 2 profiles; simulate with profile_every")
    if not 2 <= int(frames) <= 200:
        raise ParameterError(f"frames must be between 2 and 200, got {frames}")
    idx = np.unique(np.linspace(0, times.size - 1, min(int(frames), times.size)).astype(int))
    lo, hi = float(np.nanmin(pt[idx])), float(np.nanmax(pt[idx]))
    pad = 0.05 * (hi - lo + 1e-9)
    stamps = tuple(float(times[i]) for i in idx)
    by_time = dict(zip(stamps, idx, strict=True))

    def frame(t):
        return {"data": [{"y": pt[by_time[t]]}, None],
                "title": f"speed along the pipe at t = {t:.2f} s"}

    traces = [
        {"x": compact(x), "type": "scatter", "mode": "lines",
         "name": "φ<sub>t</sub>(x, t)", "line": {"color": "#d62728", "width": 3}},
        {"x": [0.0, 1.0], "y": [result.omega0, result.omega0], "type": "scatter",
         "mode": "lines", "name": "Ω<sub>0</sub>", "line": {"color": "black", "dash": "dot"}},
    ]
    layout = {
        "font": {"size": 16}, "height": 450, "showlegend": True, "template": None,
        "plot_bgcolor": "white", "margin": {"l": 70, "r": 20, "t": 50, "b": 130},
        "xaxis": {"title": {"text": "position x (0: rotary table, 1: bit)"},
                  "range": [0, 1]},
        "yaxis": {"title": {"text": "angular speed φ<sub>t</sub> [rad/s]"},
                  "range": [lo - pad, hi + pad]},
        "legend": {"orientation": "h", "x": 0.0, "y": -0.33, "yanchor": "top"},
    }
    if start is None:
        spread = np.nanmax(pt[idx], axis=1) - np.nanmin(pt[idx], axis=1)
        moving = np.flatnonzero(spread > 0.05 * (hi - lo + 1e-9))
        first = int(moving[0]) if moving.size else 0
    else:
        first = int(np.argmin(np.abs(np.asarray(stamps) - float(start))))
    kf = build([Control("t", "time t [s]", stamps, first, fmt="{:.2f}", play_fps=float(fps))],
               frame, traces, layout,
               alt="Animation: angular speed along the pipe, from the rotary table (x = 0) "
                   "to the bit (x = 1), as the torsional wave travels")
    return kf._repr_html_()
