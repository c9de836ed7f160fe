"""Figures of the chapters on the closed loop and Theorem 1 (tab:alpha, fig:kpki,
fig:energyLin, the exact spectrum and the delay experiment)."""

from __future__ import annotations

from collections.abc import Mapping, Sequence

import numpy as np
from matplotlib.figure import Figure

__all__ = [
    "spectrum_figure",
    "delay_figure",
    "hierarchy_figure",
    "kpki_figure",
    "energy_figure",
    "certificate_figure",
]


def _finite(name: str, values) -> np.ndarray:
    arr = np.asarray(values, dtype=float)
    if not np.all(np.isfinite(arr)):
        raise ValueError(f"{name} contains non-finite values")
    return arr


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
    ``Re s = -mu_max`` (eq:alphamax), ``-mu_max - gamma_t / 2`` (chain) and ``-mu(N)``."""
    r = np.asarray(roots, dtype=complex)
    r = r[r.imag >= 0]
    fig = Figure(figsize=(7.5, 4.2))
    ax = fig.add_subplot()
    if discretised is not None:
        d = np.asarray(discretised, dtype=complex)
        d = d[(d.imag >= 0) & (np.abs(d.imag) <= (im_max or np.inf))]
        ax.plot(d.real, d.imag, "+", color="0.5", ms=9, label="Chebyshev collocation")
    ax.plot(r.real, r.imag, "o", mfc="none", color="C0", label=r"roots of $\Delta(s)$")
    ax.axvline(-mu_max, color="C3", ls="--", label=r"$-\mu_{max}$ (eq:alphamax)")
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
    ax.set_xlabel(r"Re $s$")
    ax.set_ylabel(r"Im $s$")
    ax.legend(loc="upper left", fontsize=8)
    ax.set_title("Spectrum of the linear closed loop (eq:problemLin)")
    return fig


def delay_figure(
    delays: Sequence[float],
    abscissas: Mapping[str, Sequence[float]],
    limits: Mapping[str, float] | None = None,
    *,
    title: str = "",
) -> Figure:
    """Rightmost real part vs the delay ``h`` (log axis), one curve per ``kp`` label;
    dashed: the ``h -> 0+`` limit of the neutral chain."""
    h = _finite("delays", delays)
    fig = Figure(figsize=(7.0, 4.0))
    ax = fig.add_subplot()
    for k, (label, a) in enumerate(abscissas.items()):
        ax.semilogx(h, _finite(label, a), "o-", color=f"C{k}", label=label)
        if limits and label in limits:
            ax.axhline(limits[label], color=f"C{k}", ls="--", lw=0.8)
    ax.axhline(0.0, color="k", lw=0.8)
    ax.set_xlabel("delay $h$ in the proportional channel [s]")
    ax.set_ylabel(r"max Re $s$")
    ax.legend(fontsize=8)
    ax.set_title(title)
    return fig


def hierarchy_figure(
    orders: Sequence[int],
    mus: Mapping[str, Sequence[float]],
    *,
    mu_max: float,
    true_rate: float | None = None,
    paper: Mapping[int, float] | None = None,
) -> Figure:
    """tab:alpha as a plot: certified ``mu(N)`` per form, ``mu_max`` and the paper's values."""
    n = np.asarray(orders)
    fig = Figure(figsize=(7.0, 4.0))
    ax = fig.add_subplot()
    for k, (label, m) in enumerate(mus.items()):
        ax.plot(n, 1e3 * _finite(label, m), "o-", color=f"C{k}", label=label)
    if paper:
        ax.plot(list(paper), 1e3 * np.array(list(paper.values())), "k*", ms=10,
                label="paper (tab:alpha)")
    ax.axhline(1e3 * mu_max, color="C3", ls="--", label=r"$\mu_{max}$ (eq:alphamax)")
    if true_rate is not None:
        ax.set_title(f"true decay rate (spectrum) = {true_rate:.4g}, off this scale")
    ax.set_xlabel("order $N$")
    ax.set_ylabel(r"$\mu$ $(\times 10^{-3})$")
    ax.legend(fontsize=8)
    return fig


def kpki_figure(
    kps: Sequence[float],
    kis: Sequence[float],
    panels: Mapping[str, np.ndarray],
    *,
    true_ok: np.ndarray | None = None,
) -> Figure:
    """fig:kpki: certified (black) / not certified (white) cells, one panel per map, with
    the contour of the true-spectrum criterion ``true_ok`` (same grid) drawn on top."""
    kp = _finite("kps", kps)
    ki = _finite("kis", kis)
    fig = Figure(figsize=(4.2 * len(panels), 4.0))
    for k, (title, ok) in enumerate(panels.items()):
        ax = fig.add_subplot(1, len(panels), k + 1)
        ax.pcolormesh(kp, ki, np.asarray(ok, dtype=float).T, cmap="Greys", vmin=0, vmax=1,
                      shading="nearest")
        if true_ok is not None and 0 < np.mean(true_ok) < 1:
            ax.contour(kp, ki, np.asarray(true_ok, dtype=float).T, levels=[0.5],
                       colors="C3", linewidths=2)
        ax.set_yscale("log")
        ax.set_xlabel("$k_p$")
        ax.set_ylabel("$k_i$")
        ax.set_title(title, fontsize=9)
    return fig


def energy_figure(
    t: Sequence[float],
    energy: Sequence[float],
    envelopes: Mapping[str, float],
    *,
    t0: float = 0.0,
) -> Figure:
    """fig:energyLin: ``||X - X_inf||_H^2`` with envelopes ``E(t0) e^{-2 mu (t - t0)}``."""
    tt = _finite("t", t)
    e = _finite("energy", energy)
    fig = Figure(figsize=(7.0, 4.0))
    ax = fig.add_subplot()
    ax.semilogy(tt, e, color="k", lw=1, label=r"$\|X - X_\infty\|^2_{\mathcal{H}}$")
    e0 = float(np.interp(t0, tt, e))
    for k, (label, mu) in enumerate(envelopes.items()):
        ax.semilogy(tt, e0 * np.exp(-2 * mu * (tt - t0)), "--", color=f"C{k}", label=label)
    ax.set_xlabel("time [s]")
    ax.set_ylabel("energy")
    ax.legend(fontsize=8)
    return fig


def certificate_figure(cert, *, mu: float | None = None, mu_max: float | None = None) -> Figure:
    """Eigenvalues of ``Theta_{N,mu}`` and ``P + S_N`` of a certificate, verdict in title."""
    fig = Figure(figsize=(7.0, 3.6))
    ax = fig.add_subplot()
    title = f"N={cert.N}, kp={cert.kp:g}, ki={cert.ki:g}: {cert.verdict}"
    if mu is not None:
        title += f", certified mu={mu:.4g}"
    if mu_max is not None:
        title += f", mu_max={mu_max:.4g}"
    ax.set_title(title, fontsize=9)
    if cert.P is None or cert.theta_eigs is None:
        ax.text(0.5, 0.5, f"no solution ({cert.status})", ha="center", transform=ax.transAxes)
        return fig
    ev_t, ev_p = cert.theta_eigs, cert.P_plus_S_eigs
    ax.semilogy(np.arange(ev_t.size), np.abs(ev_t), "o", color="C0",
                label=r"$|\lambda(\Theta_{N,\mu})|$ (all < 0)" if ev_t.max() < 0 else
                r"$|\lambda(\Theta_{N,\mu})|$")
    ax.semilogy(np.arange(ev_p.size), np.abs(ev_p), "s", mfc="none", color="C1",
                label=r"$|\lambda(P_N + S_N)|$")
    ax.set_xlabel("eigenvalue index")
    ax.legend(fontsize=8)
    return fig
