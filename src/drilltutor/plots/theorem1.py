"""Figures of the chapters on the closed loop and Theorem 1 (the paper's Table IV, Figs. 5
and 6, the exact spectrum and the delay experiment)."""

from __future__ import annotations

from collections.abc import Mapping, Sequence

import numpy as np
from matplotlib.figure import Figure

from ..errors import ParameterError
from ..paper import ref
from ..validate import finite_or_nan
from ._style import legend_outside, new_figure, styled

__all__ = [
    "spectrum_figure",
    "delay_figure",
    "hierarchy_figure",
    "kpki_figure",
    "energy_figure",
    "decay_energy_figure",
    "certificate_figure",
]


@styled
def spectrum_figure(
    roots: Sequence[complex],
    *,
    mu_max: float,
    gamma_t: float,
    discretised: Sequence[complex] | None = None,
    lmi_mu: float | None = None,
    im_max: float | None = None,
) -> Figure:
    """Roots of the characteristic equation (upper half plane) with the reference lines
    ``Re s = -mu_max`` (the paper's Eq. (23)), ``-mu_max - gamma_t / 2`` and ``-mu(N)``.

    Parameters
    ----------
    roots
        Roots of the characteristic function.
    mu_max, gamma_t
        The decay-rate limit and the damping [1/s].
    discretised
        Eigenvalues of a collocation, drawn for comparison.
    lmi_mu
        Decay rate certified by Theorem 1's LMI [1/s].
    im_max
        Upper limit of the imaginary axis [rad/s].

    Returns
    -------
    Figure
    """
    r = np.asarray(roots, dtype=complex)
    r = r[np.isfinite(r) & (r.imag >= 0)]
    fig = new_figure(4.6)
    ax = fig.add_subplot()
    if discretised is not None:
        d = np.asarray(discretised, dtype=complex)
        d = d[(d.imag >= 0) & (np.abs(d.imag) <= (im_max or np.inf))]
        ax.plot(d.real, d.imag, "+", color="0.5", ms=9, label="Chebyshev collocation")
    ax.plot(r.real, r.imag, "o", mfc="none", color="C0", label=r"roots of $\Delta(s)$")
    ax.axvline(-mu_max, color="C3", ls="--", label=rf"$-\mu_{{max}}$ ({ref('eq:alphamax')})")
    ax.axvline(-mu_max - gamma_t / 2, color="C2", ls=":", label=r"$-\mu_{max}-\gamma_t/2$")
    if lmi_mu is not None:
        ax.axvline(-lmi_mu, color="C1", ls="-.", label=r"$-\mu$ certified by the LMI")
    ax.axvline(0.0, color="k", lw=0.8)
    if im_max is not None:
        ax.set_ylim(0, im_max)
    lo = min(float(r.real.min()) if r.size else 0.0, -mu_max - gamma_t / 2)
    hi = max(float(r.real.max()) if r.size else 0.0, 0.0)
    pad = 0.1 * (hi - lo) + 1e-3
    ax.set_xlim(lo - pad, hi + pad)  # collocation also has spurious far-left eigenvalues
    ax.set_xlabel(r"Re $s$ [1/s]")
    ax.set_ylabel(r"Im $s$ [rad/s]")
    ax.set_title(f"Spectrum of the linear closed loop ({ref('eq:problemLin')})")
    legend_outside(fig, ncols=2)
    return fig


@styled
def delay_figure(
    delays: Sequence[float],
    abscissas: Mapping[str, Sequence[float]],
    *,
    limits: Mapping[str, float] | None = None,
    title: str = "",
) -> Figure:
    """Rightmost real part vs the delay ``h`` (log axis), one curve per ``kp`` label;
    dashed: the ``h -> 0+`` limit of the neutral chain.

    Parameters
    ----------
    delays
        Delays [s].
    abscissas
        ``{label: rightmost real part per delay}`` [1/s].
    limits
        ``{label: limit as h -> 0+}``.
    title
        Figure title.

    Returns
    -------
    Figure
    """
    h = finite_or_nan(delays)
    fig = new_figure(4.4)
    ax = fig.add_subplot()
    for k, (label, a) in enumerate(abscissas.items()):
        ax.semilogx(h, finite_or_nan(a), "o-", color=f"C{k}", label=label)
        if limits and label in limits:
            ax.axhline(limits[label], color=f"C{k}", ls="--", lw=0.8)
    ax.axhline(0.0, color="k", lw=0.8)
    ax.set_xlabel("delay $h$ in the proportional channel [s]")
    ax.set_ylabel(r"rightmost Re $s$ [1/s]")
    ax.set_title(title)
    legend_outside(fig)
    return fig


@styled
def hierarchy_figure(
    orders: Sequence[int],
    mus: Mapping[str, Sequence[float]],
    *,
    mu_max: float,
    true_rate: float | None = None,
    paper: Mapping[int, float] | None = None,
) -> Figure:
    """The paper's Table IV as a plot: certified ``mu(N)`` per form, ``mu_max``, printed values.

    Parameters
    ----------
    orders
        Orders ``N``.
    mus
        ``{form: certified decay rate per order}`` [1/s].
    mu_max
        The limit of the paper's Eq. (23) [1/s].
    true_rate
        The exact decay rate (spectrum), named in the title.
    paper
        ``{N: printed mu}`` (from ``drilltutor.paper.PRINTED``).

    Returns
    -------
    Figure
    """
    n = np.asarray(orders)
    fig = new_figure(4.4)
    ax = fig.add_subplot()
    for k, (label, m) in enumerate(mus.items()):
        ax.plot(n, 1e3 * finite_or_nan(m), "o-", color=f"C{k}", label=label)
    if paper:
        ax.plot(list(paper), 1e3 * np.array(list(paper.values())), "k*", ms=10,
                label=f"paper ({ref('tab:alpha')})")
    ax.axhline(1e3 * mu_max, color="C3", ls="--",
               label=rf"$\mu_{{max}}$ ({ref('eq:alphamax')})")
    if true_rate is not None:
        ax.set_title(f"true decay rate (spectrum) = {true_rate:.4g} 1/s, off this scale")
    ax.set_xlabel("order $N$ [-]")
    ax.set_ylabel(r"decay rate $\mu$ [$10^{-3}$ 1/s]")
    legend_outside(fig)
    return fig


@styled
def kpki_figure(
    kps: Sequence[float],
    kis: Sequence[float],
    panels: Mapping[str, np.ndarray],
    *,
    true_ok: np.ndarray | None = None,
) -> Figure:
    """The paper's Fig. 6: certified / not certified cells, one panel per map, with the
    contour of the true-spectrum criterion ``true_ok`` (same grid) drawn on top.

    Parameters
    ----------
    kps, kis
        Grid axes (normalised gains).
    panels
        ``{title: boolean array (len(kps), len(kis))}``, True where certified.
    true_ok
        True where the exact spectrum is stable.

    Returns
    -------
    Figure
        Two colours with a legend (certified / not certified), panels stacked so each keeps
        the book's width.
    """
    from matplotlib.colors import ListedColormap
    from matplotlib.lines import Line2D
    from matplotlib.patches import Patch

    kp = finite_or_nan(kps)
    ki = finite_or_nan(kis)
    colours = ("#e8e8e8", "#2a7f9e")  # not certified, certified
    cmap = ListedColormap(colours)
    n = len(panels)
    fig = new_figure(3.4 * n + 0.8)
    axes = fig.subplots(n, 1, squeeze=False)[:, 0]
    for ax, (title, ok) in zip(axes, panels.items(), strict=True):
        ax.pcolormesh(kp, ki, np.asarray(ok, dtype=float).T, cmap=cmap, vmin=0, vmax=1,
                      shading="nearest")
        if true_ok is not None and 0 < np.mean(true_ok) < 1:
            ax.contour(kp, ki, np.asarray(true_ok, dtype=float).T, levels=[0.5],
                       colors="C3", linewidths=2)
        ax.set_yscale("log")
        ax.set_xlabel("proportional gain $k_p$ (normalised)")
        ax.set_ylabel("integral gain $k_i$ (normalised)")
        ax.set_title(title)
        ax.grid(False)
    handles = [Patch(color=colours[1], label="certified"),
               Patch(color=colours[0], label="not certified")]
    if true_ok is not None and 0 < np.mean(true_ok) < 1:
        handles.append(Line2D([], [], color="C3", lw=2, label="edge of exact stability"))
    fig.legend(handles=handles, loc="outside lower center", ncols=len(handles))
    return fig


@styled
def energy_figure(
    t: Sequence[float],
    energy: Sequence[float],
    envelopes: Mapping[str, float],
    *,
    t0: float = 0.0,
) -> Figure:
    """The paper's Fig. 5: ``||X - X_inf||_H^2`` with envelopes ``E(t0) e^{-2 mu (t - t0)}``.

    Parameters
    ----------
    t, energy
        Time [s] and energy of a linear run.
    envelopes
        ``{label: decay rate mu}`` [1/s].
    t0
        Start of the envelopes [s].

    Returns
    -------
    Figure
    """
    tt = finite_or_nan(t)
    e = finite_or_nan(energy)
    fig = new_figure(4.4)
    ax = fig.add_subplot()
    ax.semilogy(tt, e, color="k", lw=1, label=r"$\|X - X_\infty\|^2_{\mathcal{H}}$")
    ok = np.isfinite(tt) & np.isfinite(e)
    if not ok.any():
        raise ParameterError("energy has no finite value to draw")
    e0 = float(np.interp(t0, tt[ok], e[ok]))
    for k, (label, mu) in enumerate(envelopes.items()):
        ax.semilogy(tt, e0 * np.exp(-2 * mu * (tt - t0)), "--", color=f"C{k}", label=label)
    ax.set_xlabel("time t [s]")
    ax.set_ylabel(r"energy $\|X - X_\infty\|^2_{\mathcal{H}}$ (normalised)")
    legend_outside(fig)
    return fig


@styled
def certificate_figure(cert, *, mu: float | None = None, mu_max: float | None = None) -> Figure:
    """Eigenvalues of ``Theta_{N,mu}`` and ``P + S_N`` of a certificate, verdict in title.

    Parameters
    ----------
    cert
        A Theorem 1 certificate (``N``, ``kp``, ``ki``, ``verdict``, ``P``, ``theta_eigs``,
        ``P_plus_S_eigs``, ``status``).
    mu, mu_max
        Certified decay rate and its limit [1/s], named in the title.

    Returns
    -------
    Figure
    """
    fig = new_figure(4.4)
    ax = fig.add_subplot()
    title = f"N = {cert.N}, kp = {cert.kp:g}, ki = {cert.ki:g}: {cert.verdict}"
    if mu is not None or mu_max is not None:
        parts = ([f"certified μ = {mu:.4g}"] if mu is not None else []) + (
            [f"μ_max = {mu_max:.4g}"] if mu_max is not None else [])
        title += "\n" + ", ".join(parts) + " [1/s]"
    ax.set_title(title)
    if cert.P is None or cert.theta_eigs is None:
        ax.text(0.5, 0.5, f"no solution ({cert.status})", ha="center", transform=ax.transAxes)
        return fig
    ev_t, ev_p = finite_or_nan(cert.theta_eigs), finite_or_nan(cert.P_plus_S_eigs)
    ax.semilogy(np.arange(ev_t.size), np.abs(ev_t), "o", color="C0",
                label=r"$|\lambda(\Theta_{N,\mu})|$ (all < 0)" if ev_t.max() < 0 else
                r"$|\lambda(\Theta_{N,\mu})|$")
    ax.semilogy(np.arange(ev_p.size), np.abs(ev_p), "s", mfc="none", color="C1",
                label=r"$|\lambda(P_N + S_N)|$")
    ax.set_xlabel("eigenvalue index (sorted) [-]")
    ax.set_ylabel("|eigenvalue| [-]")
    legend_outside(fig)
    return fig


#: :func:`energy_figure` under the name ``drilltutor.plots`` exports it by (the models' energy
#: figure has the short name there).
decay_energy_figure = energy_figure
