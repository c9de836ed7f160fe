"""Figures of the analyses beyond the paper: the two-sided stability map (how much of the
exactly stable region Theorem 1 certifies), the critical speed at which the equilibrium loses
stability, the basin of the equilibrium next to the certified bound, and the certified bound
against the simulated attractor.

Every figure takes a result object of the engines (:mod:`drilltutor.region`,
:mod:`drilltutor.hopf`) or plain arrays, and never solves anything itself -- except
:func:`rightmost_sweep`, the one helper that evaluates the exact spectrum along ``Omega0`` for
:func:`critical_speed_figure` (the :class:`~drilltutor.hopf.CriticalSpeed` result keeps only
the crossing, not the curve).  Non-finite values become gaps
(:func:`drilltutor.validate.finite_or_nan`), never points and never an error.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence

import numpy as np
from matplotlib.figure import Figure

from ..errors import ParameterError
from ..operating import Gains
from ..validate import finite_or_nan
from ._style import legend_outside, new_figure, styled

__all__ = [
    "two_sided_map_figure",
    "certified_fraction_figure",
    "rightmost_sweep",
    "critical_speed_figure",
    "critical_map_figure",
    "basin_figure",
    "bound_vs_attractor_figure",
]

# Categories of the two-sided map, in the order of their integer code.
_CATEGORIES = (
    ("exactly unstable", "#e8e8e8"),
    ("exactly stable, not certified", "#a6cee3"),
    ("certified and exactly stable", "#2a7f9e"),
    ("certified but exactly unstable", "#d62728"),  # warning colour
)
#: the same four categories when a decay rate mu > 0 is asked for
_RATE_LABELS = (
    r"decays slower than $\mu$ (exact)",
    r"decays at $\mu$ (exact), not certified",
    r"certified, decays at $\mu$ (exact)",
    r"certified, slower than $\mu$ (exact)",
)
_KP_LABEL = "proportional gain $k_p$ (normalised)"
_KI_LABEL = "integral gain $k_i$ (normalised)"
_OMEGA_LABEL = r"reference speed $\Omega_0$ [rad/s]"
_NORM = r"$\|\tilde X\|_{\mathcal{H}}$"


def _log_axis(values: np.ndarray) -> bool:
    """A log axis for positive values spanning at least a decade."""
    v = values[np.isfinite(values)]
    return bool(v.size > 1 and np.all(v > 0) and v.max() / v.min() >= 10)


def _edges(values: np.ndarray, log: bool) -> np.ndarray:
    """Cell edges around grid values (midpoints; geometric on a log axis), so that every
    cell of a map looks its true size on the axis it is drawn on."""
    v = np.log(values) if log else np.asarray(values, dtype=float)
    if v.size == 1:
        mid = np.array([v[0] - 0.5, v[0] + 0.5]) if log else np.array(
            [v[0] - 0.5 * (abs(v[0]) or 1.0), v[0] + 0.5 * (abs(v[0]) or 1.0)])
    else:
        inner = 0.5 * (v[1:] + v[:-1])
        mid = np.concatenate([[2 * v[0] - inner[0]], inner, [2 * v[-1] - inner[-1]]])
    return np.exp(mid) if log else mid


def _plain_tick(value: float, _pos: int) -> str:
    # a module-level function, not a lambda: the figure must pickle (its phone rendering)
    return f"{value:g}"


def _gain_mesh(ax, kps: np.ndarray, kis: np.ndarray, values: np.ndarray, **kw):
    """``values[i, j]`` at ``kps[i], kis[j]`` as a map on labelled gain axes (``ki`` on a log
    axis when positive over a decade)."""
    from matplotlib.ticker import FuncFormatter, MaxNLocator, NullFormatter

    log = _log_axis(kis)
    mesh = ax.pcolormesh(_edges(kps, False), _edges(kis, log), np.ma.asarray(values).T, **kw)
    if log:
        ax.set_yscale("log")
        ax.yaxis.set_major_formatter(FuncFormatter(_plain_tick))
        ax.yaxis.set_minor_formatter(NullFormatter())
    ax.xaxis.set_major_locator(MaxNLocator(5))
    ax.ticklabel_format(axis="x", style="sci", scilimits=(-2, 3), useMathText=True)
    ax.set_xlabel(_KP_LABEL)
    ax.set_ylabel(_KI_LABEL)
    ax.grid(False)
    return mesh


def _two_sided_codes(certified: np.ndarray, exact: np.ndarray) -> np.ndarray:
    """Integer category of every cell (see ``_CATEGORIES``)."""
    c = np.asarray(certified, dtype=bool)
    e = np.asarray(exact, dtype=bool)
    codes = np.where(e, 1, 0)
    codes = np.where(c & e, 2, codes)
    return np.where(c & ~e, 3, codes)


@styled
def two_sided_map_figure(result) -> Figure:
    """The two-sided picture over the ``kp-ki`` plane: what Theorem 1 certifies at order
    ``N`` against what the exact spectrum says is stable.

    Each cell is one of: exactly unstable, exactly stable but not certified, certified and
    exactly stable, or -- in a warning colour, and only listed when present -- certified
    but exactly unstable (which would be a bug of the certificate: none may exist with the
    rigorous form).  Cells whose LMI was "inconclusive" carry a cross.

    Parameters
    ----------
    result
        A :class:`drilltutor.region.TwoSidedMap` (``N``, ``form``, ``mu``, ``kps``, ``kis``,
        ``verdicts``, ``certified``, ``exact``).

    Returns
    -------
    Figure
        One panel with a categorical legend below it; the title names the order, the form
        and the certified fraction of the exact region.
    """
    from matplotlib.colors import ListedColormap
    from matplotlib.lines import Line2D
    from matplotlib.patches import Patch

    kp, ki = finite_or_nan(result.kps), finite_or_nan(result.kis)
    codes = _two_sided_codes(result.certified, result.exact)
    cmap = ListedColormap([c for _, c in _CATEGORIES])
    fig = new_figure(5.0)
    ax = fig.add_subplot()
    _gain_mesh(ax, kp, ki, codes.astype(float), cmap=cmap, vmin=-0.5, vmax=3.5)
    inconclusive = np.asarray(result.verdicts) == "inconclusive"
    if inconclusive.any():
        i, j = np.nonzero(inconclusive)
        ax.plot(kp[i], ki[j], "x", color="k", ms=7, ls="none")
    frac = result.certified_fraction
    frac_txt = "n/a" if not math.isfinite(frac) else f"{100 * frac:.0f} %"
    rate = "" if result.mu == 0 else f", decay rate {result.mu:g} 1/s"
    bad = result.certified_but_unstable
    warn = f"; {bad} certified cell{'s' if bad > 1 else ''} unstable" if bad else ""
    region = "exactly stable cells" if result.mu == 0 else "cells that decay at that rate"
    ax.set_title(f"Theorem 1 at N = {result.N} ({result.form} form{rate})\n"
                 f"certifies {frac_txt} of the {region}{warn}")
    present = set(np.unique(codes).tolist())
    # with a decay rate asked for, "exact" means "decays at least that fast", not "stable"
    labels = [lb for lb, _ in _CATEGORIES] if result.mu == 0 else list(_RATE_LABELS)
    handles = [Patch(color=colour, label=labels[k])
               for k, (_, colour) in enumerate(_CATEGORIES) if k < 3 or k in present]
    if inconclusive.any():
        handles.append(Line2D([], [], marker="x", color="k", ls="none",
                              label="LMI inconclusive"))
    fig.legend(handles=handles, loc="outside lower center", ncols=2)
    return fig


@styled
def certified_fraction_figure(result) -> Figure:
    """Fraction of the exactly stable region certified by Theorem 1, against the order ``N``.

    Parameters
    ----------
    result
        A :class:`drilltutor.region.OrderFractions` (one two-sided map per order).

    Returns
    -------
    Figure
        Certified fraction [%] per order (a gap where the exact region is empty); orders with
        certified-but-unstable cells (a bug) are marked in a warning colour and counted in
        the title.
    """
    n = np.asarray(result.N_values, dtype=float)
    frac = 100 * finite_or_nan(result.certified_fraction)
    bad = np.asarray(result.certified_but_unstable, dtype=int)
    fig = new_figure(4.4)
    ax = fig.add_subplot()
    ax.plot(n, frac, "o-", color=_CATEGORIES[2][1], label="certified fraction of the exact region")
    if bad.any():
        ax.plot(n[bad > 0], frac[bad > 0], "s", ms=11, mfc="none", mew=2,
                color=_CATEGORIES[3][1], label="order with certified-but-unstable cells")
    ax.set_ylim(-3, 103)
    ax.set_xticks(n[np.isfinite(n)])
    ax.set_xlabel("order $N$ of Theorem 1 [-]")
    ax.set_ylabel("certified fraction [%]")
    exact = result.maps[0].exact_fraction if result.maps else math.nan
    forms = sorted({m.form for m in result.maps})
    ax.set_title(f"Theorem 1 ({', '.join(forms)} form): exact region = "
                 f"{100 * exact:.0f} % of the grid\n"
                 f"certified-but-unstable cells: {int(bad.sum())} in total")
    legend_outside(fig)
    return fig


def rightmost_sweep(
    result,
    omega0s: Sequence[float] | None = None,
    *,
    params=None,
) -> tuple[np.ndarray, np.ndarray]:
    """Rightmost root of the loop linearised about its equilibrium, along ``Omega0``.

    The data of :func:`critical_speed_figure` (a :class:`~drilltutor.hopf.CriticalSpeed`
    keeps only the crossing): for each speed, the rightmost root of the exact characteristic
    function with the friction slope ``T_nl'(Omega0)``, from
    :func:`drilltutor.spectrum.spectral_verdict`.

    Parameters
    ----------
    result
        A :class:`drilltutor.hopf.CriticalSpeed` (its ``kp``, ``ki`` and ``omega0_critical``).
    omega0s
        Reference speeds [rad/s] (``> 0``); default 41 speeds from ``Omega0* / 2`` to
        ``2 Omega0*`` (``1`` to ``30`` rad/s when there is no crossing).
    params
        The normalised parameters ``result`` was computed with (``None``: Table III).

    Returns
    -------
    (ndarray, ndarray)
        The speeds [rad/s] and the rightmost root per speed (complex, ``Im >= 0``; ``nan``
        where it could not be located).
    """
    from ..hopf import friction_slope
    from ..parameters import as_normalized
    from ..spectrum import spectral_verdict

    p = as_normalized(params)
    crit = float(result.omega0_critical)
    if omega0s is None:
        lo, hi = (0.5 * crit, 2.0 * crit) if math.isfinite(crit) and crit > 0 else (1.0, 30.0)
        omega0s = np.geomspace(lo, hi, 41)
    om = finite_or_nan(omega0s).ravel()
    roots = np.full(om.shape, complex(math.nan, math.nan))
    for k, w in enumerate(om):
        if math.isfinite(w) and w > 0:
            v = spectral_verdict(Gains(result.kp, result.ki), params=p,
                                 friction_slope=friction_slope(float(w), friction=p.friction))
            roots[k] = complex(v.rightmost.real, abs(v.rightmost.imag))
    return om, roots


@styled
def critical_speed_figure(
    result,
    sweep: tuple[Sequence[float], Sequence[complex]] | None = None,
    *,
    params=None,
) -> Figure:
    """Where the equilibrium loses stability: the rightmost root's real part and frequency
    against the reference speed, with the Hopf crossing ``Omega0*`` marked.

    Parameters
    ----------
    result
        A :class:`drilltutor.hopf.CriticalSpeed`.
    sweep
        ``(omega0s [rad/s], rightmost roots)`` as returned by :func:`rightmost_sweep`;
        ``None``: computed here with :func:`rightmost_sweep` (a few seconds).
    params
        Normalised parameters, used only when ``sweep`` is computed here.

    Returns
    -------
    Figure
        Top: ``Re s`` of the rightmost root [1/s] (positive: unstable); bottom: its
        frequency ``Im s / (2 pi)`` [Hz].  Non-finite roots are gaps.
    """
    om, roots = rightmost_sweep(result, params=params) if sweep is None else sweep
    om = finite_or_nan(om)
    roots = np.asarray(roots, dtype=complex)
    re, freq = finite_or_nan(roots.real), finite_or_nan(np.abs(roots.imag) / (2 * math.pi))
    crit, f_c = float(result.omega0_critical), float(result.frequency_hz)
    fig = new_figure(5.6)
    top, bottom = fig.subplots(2, 1, sharex=True)
    top.plot(om, re, "-", color="C0", label="rightmost root of the linearised loop")
    top.axhline(0.0, color="k", lw=0.8)
    bottom.plot(om, freq, "-", color="C0")
    crossing = math.isfinite(crit) and crit > 0
    if crossing and np.isfinite(om).any() and np.nanmin(om) < crit:
        # below Omega0* the verdict (not the sampled curve) says unstable: shade up to it
        top.axvspan(np.nanmin(om), crit, color="C3", alpha=0.12, label="equilibrium unstable")
    elif not crossing:
        top.fill_between(om, 0, 1, where=np.isfinite(re) & (re > 0), color="C3", alpha=0.12,
                         transform=top.get_xaxis_transform(), label="equilibrium unstable")
    if crossing:
        for ax in (top, bottom):
            ax.axvline(crit, color="C3", ls="--", lw=1.2)
        top.plot([crit], [0.0], "o", color="C3", ms=8,
                 label=rf"crossing $\Omega_0^*$ = {crit:.4g} rad/s")
        if math.isfinite(f_c):
            bottom.plot([crit], [f_c], "o", color="C3", ms=8)
            bottom.annotate(f"{f_c:.3g} Hz", (crit, f_c), xytext=(10, -18),
                            textcoords="offset points")
    top.set_ylabel(r"rightmost Re $s$ [1/s]")
    bottom.set_ylabel("frequency [Hz]")
    bottom.set_xlabel(_OMEGA_LABEL)
    top.set_xlabel(_OMEGA_LABEL)
    hz = f", {f_c:.3g} Hz" if math.isfinite(f_c) else ""
    found = rf": $\Omega_0^*$ = {crit:.4g} rad/s{hz}" if crossing else f": {result.status}"
    top.set_title(f"kp = {result.kp:g}, ki = {result.ki:g}{found}")
    legend_outside(fig, [top, bottom], ncols=2)
    return fig


@styled
def critical_map_figure(result, *, marker: tuple[float, float] | None = None) -> Figure:
    """The critical speed ``Omega0*`` over the ``kp-ki`` plane, with a colour bar.

    Parameters
    ----------
    result
        A :class:`drilltutor.hopf.CriticalMap`.
    marker
        ``(kp, ki)`` to mark with a star (for instance the paper's gains), or ``None``
        (named ``point=`` before issue 19: it is a position on the map, not an
        :class:`~drilltutor.OperatingPoint`).

    Returns
    -------
    Figure
        ``Omega0*`` [rad/s] in colour; cells stable at every speed and cells unstable at
        every speed (or with a non-finite value) in two flat colours named in the legend.
    """
    from matplotlib.colors import ListedColormap
    from matplotlib.lines import Line2D
    from matplotlib.patches import Patch

    kp, ki = finite_or_nan(result.kps), finite_or_nan(result.kis)
    status = np.asarray(result.status, dtype=str)
    crit = finite_or_nan(result.omega0_critical)
    crit[status != "crossing"] = np.nan
    fig = new_figure(5.0)
    ax = fig.add_subplot()
    flat = np.where(status == "stable at every speed", 1.0, 0.0)
    flat[np.isfinite(crit)] = np.nan
    _gain_mesh(ax, kp, ki, np.ma.masked_invalid(flat), cmap=ListedColormap(
        ["#bdbdbd", "#e5f5e0"]), vmin=-0.5, vmax=1.5)
    handles = []
    if np.isfinite(crit).any():
        mesh = _gain_mesh(ax, kp, ki, np.ma.masked_invalid(crit), cmap="viridis")
        fig.colorbar(mesh, ax=ax, label=r"critical speed $\Omega_0^*$ [rad/s]")
    if (status == "stable at every speed").any():
        handles.append(Patch(color="#e5f5e0", label="stable at every speed"))
    if (flat == 0).any():
        handles.append(Patch(color="#bdbdbd", label="unstable at every speed / no value"))
    if marker is not None:
        ax.plot([marker[0]], [marker[1]], "*", color="C3", ms=14, mec="k", ls="none")
        handles.append(Line2D([], [], marker="*", color="C3", mec="k", ms=14, ls="none",
                              label=f"kp = {marker[0]:g}, ki = {marker[1]:g}"))
    ax.set_title("Critical reference speed: the equilibrium is stable above it")
    if handles:
        fig.legend(handles=handles, loc="outside lower center", ncols=min(3, len(handles)))
    return fig


def _basin_boundary(basin) -> np.ndarray:
    """``||X~(0)||_H`` at the boundary amplitude of each speed (``nan`` where all converge)."""
    amp = np.asarray(basin.amplitudes, dtype=float)
    norm = finite_or_nan(basin.initial_norm)
    out = np.full(len(basin.omega0s), np.nan)
    for i, b in enumerate(finite_or_nan(basin.boundary)):
        hit = np.nonzero(amp == b)[0] if math.isfinite(b) else ()
        if len(hit):
            out[i] = norm[i, hit[0]]
    return out


@styled
def basin_figure(
    basin,
    *,
    bound_H: float | Mapping[float, float] | None = None,
    attractor_H: float | None = None,
) -> Figure:
    """Basin of the equilibrium in ``(Omega0, ||X~(0)||_H)`` by batched simulation, with the
    certified bound on the same norm.

    Parameters
    ----------
    basin
        A :class:`drilltutor.hopf.Basin`: one run per ``(Omega0, perturbation amplitude)``,
        drawn at the run's initial distance ``||X(0) - X_inf||_H`` to the equilibrium.
    bound_H
        A certified bound on ``||X~||_H`` (Theorem 2 or a sharper method): every trajectory
        ends inside this ball.  A number is drawn across every set point (it must hold at
        each of them); a mapping ``{Omega0: bound}`` only at the set points where it was
        computed.  ``None``: not drawn.
    attractor_H
        The simulated maximum of ``||X~||_H`` over the stick-slip attractor, or ``None``.

    Returns
    -------
    Figure
        Circles: runs that return to the equilibrium; crosses: runs that do not; the line
        joins the smallest non-returning perturbation per speed (the basin boundary);
        triangles on the bottom row: the run from rest; dashed: ``Omega0*``.
    """
    om = finite_or_nan(basin.omega0s)
    norm = finite_or_nan(basin.initial_norm)
    conv = np.asarray(basin.converged, dtype=bool)
    O = np.broadcast_to(om[:, None], norm.shape)
    fig = new_figure(5.2)
    ax = fig.add_subplot()
    if conv.any():
        ax.plot(O[conv], norm[conv], "o", color="C2", mfc="none", ms=7, ls="none",
                label="returns to the equilibrium")
    if (~conv).any():
        ax.plot(O[~conv], norm[~conv], "x", color="C1", ms=7, ls="none",
                label="does not return (stick-slip)")
    ax.plot(om, _basin_boundary(basin), "-", color="C1", lw=1.5, label="basin boundary")
    pos = norm[np.isfinite(norm) & (norm > 0)]
    log = bool(pos.size and pos.max() / pos.min() >= 20)
    # the runs from rest sit on a row of their own, below every perturbed run
    fin = norm[np.isfinite(norm)]
    y_rest = (0.5 * pos.min() if log else fin.min() - 0.1 * (np.ptp(fin) or 1.0)) if (
        fin.size) else 0.0
    rest = np.asarray(basin.from_rest, dtype=bool)
    if rest.any():
        ax.plot(om[rest], np.full(rest.sum(), y_rest), "^", color="C2", ms=8, ls="none",
                label="from rest: returns")
    if (~rest).any():
        ax.plot(om[~rest], np.full((~rest).sum(), y_rest), "^", color="C1", mfc="none",
                ms=8, ls="none", label="from rest: stick-slip")
    crit = float(basin.omega0_critical)
    if math.isfinite(crit):
        ax.axvline(crit, color="C3", ls="--", lw=1.2,
                   label=rf"$\Omega_0^*$ = {crit:.3g} rad/s (linear stability)")
    if isinstance(bound_H, Mapping):
        at = sorted((float(w), float(b)) for w, b in bound_H.items() if math.isfinite(b))
        if at:
            ax.plot([w for w, _ in at], [b for _, b in at], "s-", color="C0", lw=1.5, ms=7,
                    label=f"certified bound on {_NORM} (at the marked set points)")
    elif bound_H is not None and math.isfinite(bound_H):
        ax.axhline(bound_H, color="C0", ls="-", lw=2, label=f"certified bound on {_NORM}")
    if attractor_H is not None and math.isfinite(attractor_H):
        ax.axhline(attractor_H, color="0.3", ls=":", lw=2,
                   label=f"simulated attractor, max {_NORM}")
    if log:
        ax.set_yscale("log")
    ax.set_xlabel(_OMEGA_LABEL)
    ax.set_ylabel(r"initial $\|X(0) - X_\infty\|_{\mathcal{H}}$ (normalised)")
    ax.set_title(f"Basin of the equilibrium, $k_p$ = {basin.kp:g}, $k_i$ = {basin.ki:g} "
                 f"(runs of {basin.t_end:g} s)")
    legend_outside(fig, ncols=2)
    return fig


@styled
def bound_vs_attractor_figure(
    omega0s: Sequence[float],
    bounds_H: Sequence[float],
    attractors_H: Sequence[float],
    *,
    method: str,
) -> Figure:
    """A certified bound on ``||X~||_H`` against the simulated attractor, over ``Omega0``.

    Parameters
    ----------
    omega0s
        Reference speeds [rad/s].
    bounds_H
        Per speed, the verified certified bound on ``||X - X_inf||_H`` (``inf`` or ``nan``
        where no certificate was verified: a gap, never a point).
    attractors_H
        Per speed, the maximum of ``||X(t) - X_inf||_H`` over the simulated attractor
        (after the transient); ``nan`` where not simulated.
    method
        Name of the bounding method, for the legend (for instance ``"Theorem 2"``).

    Returns
    -------
    Figure
        Top: both curves (log axis); bottom: their ratio ``bound / attractor``.  A speed
        where the bound lies below the attractor (a bug) is marked in a warning colour.
    """
    om = finite_or_nan(omega0s).ravel()
    b = finite_or_nan(bounds_H).ravel()
    a = finite_or_nan(attractors_H).ravel()
    if not om.size == b.size == a.size:
        raise ParameterError("omega0s, bounds_H and attractors_H must have the same length")
    with np.errstate(divide="ignore", invalid="ignore"):
        ratio = finite_or_nan(b / a)
    fig = new_figure(5.6)
    top, bottom = fig.subplots(2, 1, sharex=True)
    top.semilogy(om, np.where(b > 0, b, np.nan), "o-", color="C0",
                 label=f"certified bound ({method})")
    top.semilogy(om, np.where(a > 0, a, np.nan), "s--", color="0.3",
                 label="simulated attractor, max")
    below = np.isfinite(ratio) & (ratio < 1)
    if below.any():
        top.plot(om[below], b[below], "o", ms=12, mfc="none", mew=2, color="C3",
                 label="bound below the attractor (a bug)")
    bottom.plot(om, ratio, "o-", color="C0")
    bottom.axhline(1.0, color="k", lw=0.8, label="ratio 1: bound = attractor")
    top.set_ylabel(f"max {_NORM} (normalised)")
    bottom.set_ylabel("bound / attractor [-]")
    bottom.set_xlabel(_OMEGA_LABEL)
    top.set_xlabel(_OMEGA_LABEL)
    fin = ratio[np.isfinite(ratio)]
    top.set_title(f"Certified bound vs simulated attractor ({method})"
                  + (f"\nratio {fin.min():.3g} to {fin.max():.3g}" if fin.size else ""))
    legend_outside(fig, [top, bottom], ncols=2)
    return fig
