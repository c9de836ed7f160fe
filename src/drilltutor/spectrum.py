"""The exact spectrum of the linear closed loop eq:problemLin: ground truth for Theorem 1.

Characteristic equation (derived here, not in the paper).  In deviation variables, a mode
``phi(x, t) = e^{s t} v(x)`` of ``phi_tt = c^2 phi_xx - gamma_t phi_t`` has
``v'' = lambda^2 v`` with ``lambda^2 = s (s + gamma_t) / c^2``.  Write
``v = a cosh(lambda x) + b sinh(lambda x) / lambda`` (``v(0) = a``, ``v'(0) = b``).  Since
``z2' = phi_t(0)``, ``z2 - phi(0)`` is constant and can be set to 0 (the angle is defined up to
a constant), so ``z2 = a``.  The boundary conditions give

* top, eq:controller (controller delayed by ``h >= 0``):
  ``b = kappa(s) a``, ``kappa(s) = g s + (kp s + ki) e^{-s h}``;
* bottom: ``z1 = s v(1)`` and ``s z1 = -c_b alpha2 z1 - alpha1 v'(1)``.

Hence, with ``C = cosh(lambda)``, ``Sh = sinh(lambda) / lambda`` (entire functions of
``lambda^2``, so no branch cut)::

    Delta(s) = alpha1 (lambda^2 Sh + kappa C) + s (s + c_b alpha2) (C + kappa Sh) = 0.

``s = 0`` is not a root when ``ki != 0``: ``Delta(0) = alpha1 ki`` (this is lem:equilibirum's
uniqueness).  For large ``|s|``, ``lambda ~ (s + gamma_t / 2) / c`` and the leading term
``s^2 (cosh(lambda) + c (g + kp) sinh(lambda))`` puts a chain of roots near
``Re s = -mu_max - gamma_t / 2`` (eq:alphamax), so ``mu_max`` bounds the decay rate only when
``gamma_t = 0``.

Roots are found by vectorised Newton iterations from a grid of seeds, counted with the
argument principle on the boundary of the search box, and cross-checked against the
eigenvalues of a Chebyshev collocation of the PDE (:func:`chebyshev_eigenvalues`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .parameters import (
    NormalizedParameters,
    as_normalized,
    check_finite,
    check_gains,
    mu_max,
)

__all__ = [
    "characteristic_function",
    "count_roots",
    "find_roots",
    "SpectrumResult",
    "rightmost_roots",
    "true_decay_rate",
    "chain_abscissa",
    "chebyshev_eigenvalues",
    "delayed_abscissa",
    "delayed_chain_limit",
    "damped_kp_delay_bound",
]


def _cosh_sinhc(lam2: NDArray[np.complex128]) -> tuple[NDArray, NDArray]:
    """``cosh(sqrt(z))`` and ``sinh(sqrt(z)) / sqrt(z)``: even in ``sqrt(z)``, so entire."""
    lam = np.sqrt(lam2.astype(complex))
    small = np.abs(lam) < 1e-4
    safe = np.where(small, 1.0, lam)
    sh = np.where(small, 1.0 + lam2 / 6.0, np.sinh(safe) / safe)
    return np.cosh(lam), sh


def characteristic_function(
    params: NormalizedParameters | None,
    kp: float,
    ki: float,
    s: ArrayLike,
    *,
    delay: float = 0.0,
    gamma_t: float | None = None,
    delay_on: str = "both",
) -> NDArray[np.complex128]:
    """``Delta(s)`` of the module docstring (entire in ``s``); roots = closed-loop spectrum.

    ``delay`` delays the controller (sec:kp): ``delay_on="both"`` delays the whole output
    ``kp phi_t(0) + ki z2``, ``"proportional"`` only the ``kp`` channel (the neutral part);
    ``gamma_t`` overrides the damping.
    """
    p = as_normalized(params)
    kp, ki = check_gains(kp, ki, need_equilibrium=True)
    h = check_finite("delay", delay)
    if h < 0:
        raise ValueError(f"delay must be >= 0, got {delay}")
    gam = p.gamma_t if gamma_t is None else check_finite("gamma_t", gamma_t)
    s = np.asarray(s, dtype=complex)
    lam2 = s * (s + gam) / p.c**2
    C, Sh = _cosh_sinhc(lam2)
    if delay_on not in ("both", "proportional"):
        raise ValueError(f"delay_on must be 'both' or 'proportional', got {delay_on!r}")
    e = np.exp(-s * h) if h > 0 else 1.0
    if delay_on == "both":
        kappa = p.g * s + (kp * s + ki) * e
    else:
        kappa = p.g * s + kp * s * e + ki
    return p.alpha1 * (lam2 * Sh + kappa * C) + s * (s + p.c_b * p.alpha2) * (C + kappa * Sh)


def chain_abscissa(params: NormalizedParameters | None, kp: float) -> float:
    """Asymptote ``-mu_max - gamma_t / 2`` of the high-frequency root chain (no delay)."""
    p = as_normalized(params)
    return -mu_max(p, kp) - 0.5 * p.gamma_t


def count_roots(f, box: tuple[float, float, float, float], *, n: int = 4000) -> int:
    """Argument principle: number of zeros of the holomorphic ``f`` inside ``box``.

    ``box = (re_min, re_max, im_min, im_max)``; the boundary is sampled and refined until
    every phase increment is below ``pi / 4`` (raises if the boundary passes through a zero).
    """
    x0, x1, y0, y1 = box
    corners = [complex(x0, y0), complex(x1, y0), complex(x1, y1), complex(x0, y1)]
    total = 0.0
    perim = 2 * ((x1 - x0) + (y1 - y0))
    for a, b in zip(corners, corners[1:] + corners[:1], strict=True):
        m = max(16, int(n * abs(b - a) / perim))
        for _ in range(12):
            z = a + (b - a) * np.linspace(0.0, 1.0, m + 1)
            fz = f(z)
            if np.any(fz == 0) or not np.all(np.isfinite(fz)):
                raise ValueError("a root lies on the contour; move the box")
            d = np.angle(fz[1:] / fz[:-1])
            if np.max(np.abs(d)) < math.pi / 4:
                break
            m *= 4
        else:
            raise ValueError("argument principle did not resolve the phase; move the box")
        total += float(np.sum(d))
    return int(round(total / (2 * math.pi)))


def _newton(f, z: NDArray[np.complex128], iters: int = 60) -> tuple[NDArray, NDArray]:
    """Vectorised Newton with a central-difference derivative (``f`` is holomorphic)."""
    z = z.astype(complex).copy()
    for _ in range(iters):
        d = 1e-6 * np.maximum(1.0, np.abs(z))
        fz = f(z)
        df = (f(z + d) - f(z - d)) / (2 * d)
        step = np.where(df != 0, fz / np.where(df == 0, 1.0, df), 0.0)
        step = np.where(np.isfinite(step), step, 0.0)
        big = np.abs(step) > 2.0
        step[big] = 2.0 * step[big] / np.abs(step[big])  # damp wild steps
        z = z - step
    fz = f(z)
    d = 1e-6 * np.maximum(1.0, np.abs(z))
    df = (f(z + d) - f(z - d)) / (2 * d)
    resid = np.abs(fz / np.where(df == 0, np.inf, df))
    return z, resid


def find_roots(
    f, box: tuple[float, float, float, float], *, seeds_per_unit: float = 2.0, tol: float = 1e-9
) -> NDArray[np.complex128]:
    """Roots of ``f`` in ``box`` (Newton from a seed grid, duplicates merged), sorted by
    decreasing real part."""
    x0, x1, y0, y1 = box
    nx = max(3, int(seeds_per_unit * (x1 - x0) * 4) + 1)
    ny = max(3, int(seeds_per_unit * (y1 - y0)) + 1)
    X, Y = np.meshgrid(np.linspace(x0, x1, nx), np.linspace(y0, y1, ny))
    z, resid = _newton(f, (X + 1j * Y).ravel())
    ok = (resid < tol * np.maximum(1.0, np.abs(z))) & np.isfinite(z)
    z = z[ok]
    inside = (z.real > x0) & (z.real < x1) & (z.imag > y0) & (z.imag < y1)
    z = z[inside]
    roots: list[complex] = []
    for r in z[np.argsort(-z.real)]:
        if all(abs(r - q) > 1e-6 * max(1.0, abs(r)) for q in roots):
            roots.append(complex(r))
    out = np.array(roots, dtype=complex)
    return out[np.argsort(-out.real, kind="stable")] if out.size else out


@dataclass(frozen=True)
class SpectrumResult:
    """Roots of ``Delta`` in a box, the argument-principle count and the true decay rate."""

    kp: float
    ki: float
    roots: NDArray[np.complex128]  # all roots in the box, decreasing real part
    count_argument: int  # argument-principle count in the box
    box: tuple[float, float, float, float]
    chain: float  # asymptote of the high-frequency chain, -mu_max - gamma_t/2
    decay_rate: float  # -(spectral abscissa) = -max(max Re roots, chain)

    @property
    def complete(self) -> bool:
        """``True`` iff Newton found as many roots as the argument principle counts."""
        return self.count_argument == self.roots.size

    def rightmost(self, count: int = 5) -> NDArray[np.complex128]:
        """The ``count`` rightmost roots with ``Im >= 0`` (one per conjugate pair)."""
        r = self.roots[self.roots.imag >= -1e-12]
        return r[:count]


def rightmost_roots(
    params: NormalizedParameters | None,
    kp: float,
    ki: float,
    *,
    re_min: float = -0.6,
    re_max: float = 3.0,
    im_max: float = 120.0,
    seeds_per_unit: float = 2.0,
) -> SpectrumResult:
    """Every root of ``Delta`` in ``[re_min, re_max] x [-im_max, im_max]``, verified.

    The box boundary is moved slightly off symmetric values so that it avoids roots; the
    argument-principle count must equal the number of Newton roots (``complete``), else a
    denser seed grid is tried.  ``decay_rate = -max(max Re, chain)``: outside the box the
    remaining roots approach the chain asymptote ``-mu_max - gamma_t / 2``.
    """
    p = as_normalized(params)
    kp, ki = check_gains(kp, ki, need_equilibrium=True)
    for name, v in (("re_min", re_min), ("re_max", re_max), ("im_max", im_max)):
        check_finite(name, v)
    if not (re_min < re_max and im_max > 0):
        raise ValueError("need re_min < re_max and im_max > 0")
    box = (re_min - 1.234e-3, re_max + 1.1e-3, -im_max - 0.0123, im_max + 0.0117)

    def f(z):
        return characteristic_function(p, kp, ki, z)

    count = count_roots(f, box)
    spu = seeds_per_unit
    for _ in range(4):
        roots = find_roots(f, box, seeds_per_unit=spu)
        if roots.size == count:
            break
        spu *= 2
    chain = chain_abscissa(p, kp)
    top = float(np.max(roots.real)) if roots.size else -math.inf
    return SpectrumResult(kp, ki, roots, count, box, chain, -max(top, chain))


def true_decay_rate(params: NormalizedParameters | None, kp: float, ki: float, **kw) -> float:
    """``-(spectral abscissa)`` of eq:problemLin (see :func:`rightmost_roots`)."""
    return rightmost_roots(params, kp, ki, **kw).decay_rate


def chebyshev_eigenvalues(
    params: NormalizedParameters | None, kp: float, ki: float, n: int = 60
) -> NDArray[np.complex128]:
    """Eigenvalues of a Chebyshev collocation of eq:problemLin (second method).

    Unknowns ``phi_j, w_j = phi_t`` at ``n + 1`` Chebyshev points of ``[0, 1]`` and ``z1``
    (``z2 = phi(0)``, see the module docstring).  Generalised problem ``A y = s B y``:
    ``phi' = w``; ``w' = c^2 phi_xx - gamma_t w`` inside; algebraic top condition
    ``phi_x(0) = (g + kp) w(0) + ki phi(0)`` and bottom ``w(1) = z1``;
    ``z1' = -c_b alpha2 z1 - alpha1 phi_x(1)``.  Returns the finite eigenvalues sorted by
    decreasing real part.  Accurate for the low modes only (``|Im s| << c n``).
    """
    import scipy.linalg

    p = as_normalized(params)
    kp, ki = check_gains(kp, ki, need_equilibrium=True)
    if isinstance(n, bool) or not isinstance(n, int) or n < 4:
        raise ValueError(f"n must be an integer >= 4, got {n!r}")
    # Chebyshev differentiation matrix (Trefethen) on [-1, 1], mapped to x = (1 - y) / 2
    k = np.arange(n + 1)
    y = np.cos(np.pi * k / n)
    cc = np.where((k == 0) | (k == n), 2.0, 1.0) * (-1.0) ** k
    dY = y[:, None] - y[None, :]
    Dm = np.outer(cc, 1.0 / cc) / (dY + np.eye(n + 1))
    Dm -= np.diag(Dm.sum(axis=1))
    D = -2.0 * Dm  # d/dx with x = (1 - y) / 2: node 0 is x = 0, node n is x = 1
    D2 = D @ D
    size = 2 * (n + 1) + 1
    A = np.zeros((size, size))
    B = np.zeros((size, size))
    ip = np.arange(n + 1)
    iw = n + 1 + ip
    iz = size - 1
    A[ip, iw] = 1.0
    B[ip, ip] = 1.0
    for j in range(1, n):
        A[iw[j], ip] = p.c**2 * D2[j]
        A[iw[j], iw[j]] = -p.gamma_t
        B[iw[j], iw[j]] = 1.0
    A[iw[0], ip] = D[0]
    A[iw[0], iw[0]] -= p.g + kp
    A[iw[0], ip[0]] -= ki
    A[iw[n], iw[n]] = 1.0
    A[iw[n], iz] = -1.0
    A[iz, iz] = -p.c_b * p.alpha2
    A[iz, ip] = -p.alpha1 * D[n]
    B[iz, iz] = 1.0
    ev = scipy.linalg.eig(A, B, right=False)
    ev = ev[np.isfinite(ev)]
    return ev[np.argsort(-ev.real)]


def delayed_abscissa(
    params: NormalizedParameters | None,
    kp: float,
    ki: float,
    delay: float,
    *,
    gamma_t: float | None = None,
    delay_on: str = "both",
    im_low: float = 60.0,
    re_min: float = -0.6,
    re_max: float = 1.0,
) -> tuple[float, complex]:
    """Rightmost root of the loop with the controller delayed by ``delay > 0`` (sec:kp).

    Searches the low-frequency box ``0 <= Im s <= im_low`` and the band
    ``pi / (2 h) <= Im s <= 3 pi / (2 h)`` where the neutral chain is pushed furthest right
    (``e^{-s h} ~ -1``).  Returns ``(max Re, root)``.
    """
    p = as_normalized(params)
    h = check_finite("delay", delay)
    if h <= 0:
        raise ValueError(f"delay must be > 0, got {delay}")

    def f(z):
        return characteristic_function(p, kp, ki, z, delay=h, gamma_t=gamma_t, delay_on=delay_on)

    boxes = [(re_min, re_max, 0.0, im_low), (re_min, re_max, 0.5 * math.pi / h, 1.5 * math.pi / h)]
    roots = np.concatenate([find_roots(f, b, seeds_per_unit=1.0) for b in boxes])
    if roots.size == 0:
        return -math.inf, complex(math.nan, math.nan)
    k = int(np.argmax(roots.real))
    return float(roots[k].real), complex(roots[k])


def delayed_chain_limit(
    params: NormalizedParameters | None, kp: float, *, gamma_t: float | None = None
) -> float:
    """Limit ``h -> 0+`` of the abscissa of the neutral chain under a delayed ``kp``.

    ``(c / 2) log max_{|w| = 1} |(1 - c g - c kp w) / (1 + c g + c kp w)| - gamma_t / 2``;
    positive iff a small delay destabilises the loop.  For ``gamma_t = 0`` it is positive
    exactly when Hale's condition of sec:kp fails (``kp > g`` when ``c g < 1``).
    """
    p = as_normalized(params)
    kp = check_finite("kp", kp)
    gam = p.gamma_t if gamma_t is None else check_finite("gamma_t", gamma_t)
    c, g = p.c, p.g
    w = np.exp(1j * np.linspace(0, 2 * np.pi, 4001))
    rho = np.max(np.abs((1 - c * g - c * kp * w) / (1 + c * g + c * kp * w)))
    return float(0.5 * c * np.log(rho) - 0.5 * gam)


def damped_kp_delay_bound(
    params: NormalizedParameters | None = None, *, gamma_t: float | None = None
) -> float:
    """Largest ``kp`` for which :func:`delayed_chain_limit` is ``<= 0`` (small-delay robust).

    Equals :func:`drilltutor.parameters.kp_delay_bound` (``= g``) when ``gamma_t = 0``; with
    damping the chain starts at ``-gamma_t / 2`` and the bound is larger.
    """
    from scipy.optimize import brentq

    p = as_normalized(params)

    def f(kp: float) -> float:
        return delayed_chain_limit(p, kp, gamma_t=gamma_t)

    hi = max(p.g, 1e-6)
    while f(hi) <= 0:
        hi *= 2
        if hi > 1.0 / p.c:
            return math.inf
    if f(0.0) > 0:
        return 0.0
    return float(brentq(f, 0.0, hi, xtol=1e-12))
