"""Figures for the Legendre chapter (the paper's Appendix A, Lemmas 4 and 5)."""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from matplotlib.figure import Figure
from matplotlib.ticker import NullFormatter

from ..errors import ParameterError
from ..legendre import check_order, shifted_legendre_all
from ..legendre.verify import (
    bessel_gaps,
    legendre_coefficients_numeric,
    lemma_residual_along,
    lemma_residual_pde,
    modal_solution,
    named_test_function,
)
from ..paper import ref
from ..validate import finite_or_nan
from ._style import legend_outside, new_figure, styled

__all__ = [
    "plot_legendre_family",
    "plot_projection",
    "plot_lemma_residuals",
    "plot_lemma_convergence",
]

_SOURCE_STYLE = {
    "numeric": ("derived (drilltutor)", "C0", "o"),
    "defTheo": (f"printed {ref('eq:defTheo')}", "C3", "s"),
    "appendix": ("printed, Appendix index order", "C1", "^"),
}


@styled
def plot_legendre_family(N: int = 5, n_points: int = 401) -> Figure:
    """``L_0, ..., L_N`` on ``[0, 1]`` with their boundary values ``(-1)^k`` and ``1``.

    Parameters
    ----------
    N
        Highest degree.
    n_points
        Sampling of ``[0, 1]``.

    Returns
    -------
    Figure
    """
    N = check_order(N)
    xs = np.linspace(0.0, 1.0, n_points)
    L = shifted_legendre_all(N, xs)
    fig = new_figure(4.2)
    ax = fig.add_subplot()
    for k in range(N + 1):
        ax.plot(xs, finite_or_nan(L[k]), label=f"$\\mathcal{{L}}_{k}$")
    ax.axhline(0.0, color="0.7", lw=0.8)
    ax.set_xlabel("normalised position $x$ [-]")
    ax.set_ylabel(r"$\mathcal{L}_k(x)$ [-]")
    ax.set_title(f"Shifted Legendre polynomials, $k \\leq {N}$")
    legend_outside(fig, ncols=min(N + 1, 6))
    return fig


@styled
def plot_projection(N: int = 5, name: str = "step", *, N_max: int = 40) -> Figure:
    """A test function, its projection ``sum_k (2k+1) X_k L_k`` and the Bessel gap vs ``N``.

    The gap of the paper's Lemma 4 is drawn on a log scale; values at rounding level
    (``<= 1e-15`` relative to ``int f^2``) are drawn at that floor and marked.

    Parameters
    ----------
    N
        Projection order shown.
    name
        A test function of ``drilltutor.legendre.verify.TEST_FUNCTIONS``.
    N_max
        Last order of the gap curve.

    Returns
    -------
    Figure
    """
    f = named_test_function(name)
    N = check_order(N)
    N_max = check_order(N_max, "N_max")
    if N > N_max:
        raise ParameterError(f"N must be <= N_max = {N_max}, got {N}")
    X, norm2 = legendre_coefficients_numeric(N, f)
    xs = np.linspace(0.0, 1.0, 801)
    k = np.arange(N + 1)
    proj = ((2 * k + 1) * X) @ shifted_legendre_all(N, xs)
    gaps = bessel_gaps(f, N_max)
    floor = 1e-15 * max(norm2, 1e-300)
    shown = np.maximum(gaps, floor)

    fig = new_figure(6.6)
    ax1, ax2 = fig.subplots(2, 1)
    ax1.plot(xs, finite_or_nan(f(xs)), color="k", lw=1.5, label="$f$")
    ax1.plot(xs, finite_or_nan(proj), color="C0", lw=1.5, label=f"projection, $N = {N}$")
    ax1.set_xlabel("normalised position $x$ [-]")
    ax1.set_ylabel("$f(x)$ [-]")
    ax1.set_title(f"{f.name}: Legendre projection")

    Ns = np.arange(N_max + 1)
    ax2.semilogy(Ns, shown, "-", color="C0", lw=1, label="Bessel gap")
    at_floor = gaps <= floor
    if np.any(at_floor):
        ax2.semilogy(Ns[at_floor], shown[at_floor], "x", color="0.5", label="rounding level")
    value = "rounding level" if at_floor[N] else f"{gaps[N]:.3g}"
    ax2.semilogy([N], [shown[N]], "o", color="C3", ms=8, label=f"$N = {N}$: {value}")
    ax2.set_xlabel("order $N$ [-]")
    ax2.set_ylabel("Bessel gap [-]")
    ax2.set_title(r"gap $\int f^2 - \sum_{k \leq N} (2k+1) X_k^2$")
    legend_outside(fig)
    return fig


@styled
def plot_lemma_residuals(
    N_values: Sequence[int] = tuple(range(9)),
    c: float = 1.5742,
    gamma_t: float = 0.27,
    seed: int = 0,
    sources: Sequence[str] = ("numeric", "defTheo", "appendix"),
) -> Figure:
    """Relative residual of the paper's Eq. (32) on a random PDE state, per matrix source.

    Parameters
    ----------
    N_values
        Orders.
    c, gamma_t
        Wave speed and damping of the normalised problem.
    seed
        Random state.
    sources
        Matrix sources (``"numeric"``, ``"defTheo"``, ``"appendix"``).

    Returns
    -------
    Figure
    """
    Ns = [check_order(n) for n in N_values]
    fig = new_figure(4.4)
    ax = fig.add_subplot()
    for src in sources:
        label, color, marker = _SOURCE_STYLE[src]
        res = [lemma_residual_pde(n, c, gamma_t, rng=seed, source=src).residual for n in Ns]
        ax.semilogy(Ns, np.maximum(res, 1e-17), marker=marker, color=color, label=label)
    ax.axhline(1e-12, color="0.6", ls="--", lw=0.8, label="$10^{-12}$")
    ax.set_xlabel("order $N$ [-]")
    ax.set_ylabel("relative residual [-]")
    ax.set_title(f"{ref('lem:Chi_k')} on a random state ($c = {c:.4g}$, "
                 f"$\\gamma_t = {gamma_t:.3g}$)")
    legend_outside(fig)
    return fig


@styled
def plot_lemma_convergence(
    N: int = 4,
    c: float = 1.5742,
    gamma_t: float = 0.27,
    *,
    sizes: Sequence[int] = (21, 41, 81, 161, 321),
    T: float = 0.6,
) -> Figure:
    """Residual of the paper's Eq. (32) along an exact damped solution vs the grid size.

    Parameters
    ----------
    N
        Order.
    c, gamma_t
        Wave speed and damping.
    sizes
        Grid sizes ``n_x = n_t``.
    T
        Time horizon.

    Returns
    -------
    Figure
    """
    N = check_order(N)
    fig = new_figure(4.4)
    ax = fig.add_subplot()
    s = np.asarray(sizes, dtype=float)
    for src in ("numeric", "defTheo", "appendix"):
        label, color, marker = _SOURCE_STYLE[src]
        rel = []
        for n in sizes:
            xs = np.linspace(0.0, 1.0, n)
            ts = np.linspace(0.0, T, n)
            chi = modal_solution(xs, ts, c, gamma_t)
            rel.append(lemma_residual_along(N, xs, ts, chi, c, gamma_t, source=src).relative)
        ax.loglog(s, rel, marker=marker, color=color, label=label)
        if src == "numeric":
            ax.loglog(s, 2 * rel[0] * (s[0] / s) ** 2, "k:", lw=0.8, label="slope $-2$")
    ax.xaxis.set_minor_formatter(NullFormatter())
    ax.set_xticks(s, [str(int(n)) for n in s])
    ax.set_xlabel("grid points $n_x = n_t$")
    ax.set_ylabel("relative residual [-]")
    ax.set_title(f"finite-difference $dX/dt$ vs {ref('eq:deriv')}, exact solution")
    legend_outside(fig)
    return fig
