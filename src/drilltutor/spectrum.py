"""The exact spectrum of the linear closed loop (the paper's Eq. (10)): ground truth for Theorem 1.

Characteristic equation (derived here, not in the paper).  In deviation variables, a mode
``phi(x, t) = e^{s t} v(x)`` of ``phi_tt = c^2 phi_xx - gamma_t phi_t`` has
``v'' = lambda^2 v`` with ``lambda^2 = s (s + gamma_t) / c^2``.  Write
``v = a cosh(lambda x) + b sinh(lambda x) / lambda`` (``v(0) = a``, ``v'(0) = b``).  Since
``z2' = phi_t(0)``, ``z2 - phi(0)`` is constant and can be set to 0 (the angle is defined up to
a constant), so ``z2 = a``.  The boundary conditions give

* top, the controller of Eq. (9) (delayed by ``h >= 0``):
  ``b = kappa(s) a``, ``kappa(s) = g s + (kp s + ki) e^{-s h}``;
* bottom: ``z1 = s v(1)`` and ``s z1 = -c_b alpha2 z1 - alpha1 v'(1)``.

Hence, with ``C = cosh(lambda)``, ``Sh = sinh(lambda) / lambda`` (entire functions of
``lambda^2``, so no branch cut)::

    Delta(s) = alpha1 (lambda^2 Sh + kappa C) + s (s + c_b alpha2) (C + kappa Sh) = 0.

``s = 0`` is not a root when ``ki != 0``: ``Delta(0) = alpha1 ki`` (the uniqueness in
Lemma 1).  For large ``|s|``, ``lambda ~ (s + gamma_t / 2) / c`` and the leading term
``s^2 (cosh(lambda) + c (g + kp) sinh(lambda))`` puts a chain of roots near
``Re s = -mu_max - gamma_t / 2`` (Eq. (23)), so ``mu_max`` bounds the decay rate only when
``gamma_t = 0``.

Linearised about the equilibrium of the nonlinear loop, the friction torque adds its slope
``T_nl'(Omega0)`` to the bottom damping: ``c_b -> c_b + T_nl'(Omega0)`` (``friction_slope``).

A verdict for the whole closed right half plane (:func:`spectral_verdict`).  Choose the
branch ``lambda = (s / c) u``, ``u = sqrt(1 + gamma_t / s)`` (principal), and factor
``e^lambda / 2``: with ``q = e^{-2 lambda}``, ``r = kappa / lambda``, ``beta = (c_b + T_nl')
alpha2``, ``a = c (g + kp)``::

    2 e^{-lambda} Delta = s (s + beta) [(1 + r) + (1 - r) q] + alpha1 [(lambda + kappa)
                          + (kappa - lambda) q].

For ``Re s >= sigma`` and ``|s| = rho >= max(2 gamma_t, 1)``: ``Re(c lambda) >= sigma +
gamma_t / 2 - gamma_t^2 / (2 rho)`` (as ``|u - 1| <= |w|`` for ``w = gamma_t / s``), so
``|q| <= Q(rho) = exp(-2 (sigma + gamma_t / 2 - gamma_t^2 / (2 rho)) / c)``; ``|r - a| <=
eps(rho) = sqrt(2) (a gamma_t + |ki| c) / rho``; ``|lambda| <= sqrt(1.5) rho / c``.  Hence no
root where ``(rho - |beta|) (|1 + a| - Q |1 - a| - (1 + Q) eps) > alpha1 (1 + Q)
(sqrt(1.5) / c + g + kp + |ki| / rho)``: the left side grows with ``rho``, the right side
decreases, and the bracket stays positive for large ``rho`` exactly when ``Q(inf) |1 - a| <
|1 + a|``, i.e. the difference part is stable to the right of ``sigma`` (``sigma`` right of
the chain ``-mu_max - gamma_t / 2``; at ``sigma = 0`` the condition ``|1 - a| / |1 + a| <
1`` of the neutral system).  The smallest such ``rho = R`` (:func:`rhp_radius`) bounds every
root with ``Re s >= sigma``; the argument principle on the box ``[sigma, R] x [-R, R]``
counts them and a subdivision of the box with counts locates each one.

:func:`rightmost_roots` (Newton from seeds in a fixed box: no verdict) and the Chebyshev
collocation of the PDE (:func:`chebyshev_eigenvalues`) are second methods.
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from . import validate as _v
from ._roots import _count_sym, _locate
from ._roots import count_roots as count_roots
from ._roots import find_roots as find_roots
from .errors import ParameterError, ParameterTypeError, ResourceLimitError, SolverError
from .operating import Gains, OperatingPoint, as_gains
from .parameters import (
    NormalizedParameters,
    as_normalized,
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
    "rhp_radius",
    "SpectralVerdict",
    "spectral_verdict",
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
    gains: Gains | OperatingPoint | None,
    s: ArrayLike,
    *,
    params: NormalizedParameters | None = None,
    delay: float = 0.0,
    gamma_t: float | None = None,
    delay_on: str = "both",
    friction_slope: float = 0.0,
) -> NDArray[np.complex128]:
    """``Delta(s)`` of the module docstring (entire in ``s``); roots = closed-loop spectrum.

    Parameters
    ----------
    gains
        PI gains of the paper's Eq. (9): :class:`~drilltutor.Gains` or an
        :class:`~drilltutor.OperatingPoint` (its gains); ``None``: the paper's.
    s
        Points of the complex plane.
    params
        Normalised parameters (``None``: the paper's Table III).
    delay, delay_on
        Delay of the controller (the paper's Section IV-C): ``delay_on="both"`` delays the
        whole output ``kp phi_t(0) + ki z2``, ``"proportional"`` only the ``kp`` channel.
    gamma_t
        Overrides the distributed damping.
    friction_slope
        ``T_nl'(Omega0)`` added to the bottom damping ``c_b`` (linearisation of the
        nonlinear loop about its equilibrium; 0 for the paper's Eq. (10)).

    Returns
    -------
    numpy.ndarray
        ``Delta(s)``, complex, the shape of ``s``.
    """
    kp, ki = as_gains(gains)
    return _characteristic_function(params, kp, ki, s, delay=delay, gamma_t=gamma_t,
                                    delay_on=delay_on, friction_slope=friction_slope)


def _characteristic_function(params, kp, ki, s, *, delay=0.0, gamma_t=None, delay_on="both",
                             friction_slope=0.0):
    """:func:`characteristic_function` with the gains as two floats (the internal form)."""
    p = as_normalized(params)
    kp, ki = check_gains(kp, ki)
    h = _v.nonnegative("delay", delay)
    gam = p.gamma_t if gamma_t is None else _v.finite("gamma_t", gamma_t)
    slope = _v.in_range("friction_slope", friction_slope, -_v.SLOPE_MAX, _v.SLOPE_MAX)
    _v.choice("delay_on", delay_on, ("both", "proportional"))
    try:
        s = np.asarray(s, dtype=complex)
    except (TypeError, ValueError):
        raise ParameterTypeError(f"s must be a complex number or an array of them, got "
                                 f"{type(s).__name__}") from None
    lam2 = s * (s + gam) / p.c**2
    C, Sh = _cosh_sinhc(lam2)
    e = np.exp(-s * h) if h > 0 else 1.0
    if delay_on == "both":
        kappa = p.g * s + (kp * s + ki) * e
    else:
        kappa = p.g * s + kp * s * e + ki
    beta = (p.c_b + slope) * p.alpha2
    return p.alpha1 * (lam2 * Sh + kappa * C) + s * (s + beta) * (C + kappa * Sh)


def chain_abscissa(
    gains: Gains | OperatingPoint | None = None, *, params: NormalizedParameters | None = None
) -> float:
    """Asymptote ``-mu_max - gamma_t / 2`` of the high-frequency root chain (no delay).

    Parameters
    ----------
    gains
        PI gains: :class:`~drilltutor.Gains` or an :class:`~drilltutor.OperatingPoint` (its
        gains; only ``kp`` enters); ``None``: the paper's.
    params : NormalizedParameters or None
        Normalised parameters (``None``: the paper's Table III).

    Returns
    -------
    float
        ``-mu_max(kp) - gamma_t / 2`` (the paper's Eq. (23)).
    """
    kp = as_gains(gains).kp
    return -mu_max(Gains(kp=kp), params=as_normalized(params)) - 0.5 * as_normalized(params).gamma_t


def _scaled(p: NormalizedParameters, kp: float, ki: float, beta: float, s: NDArray):
    """``(E, lambda)`` with ``Delta = e^lambda E`` and ``lambda = (s / c) sqrt(1 + gamma_t /
    s)``: no overflow for ``Re s >= sigma``, and ``lambda`` is continuous off the real
    segment ``[-gamma_t, 0]`` (so a contour's phase can be followed through ``e^lambda``)."""
    nz = np.where(s == 0, 1.0, s)  # lambda(0) = 0
    lam = np.where(s == 0, 0.0, (nz / p.c) * np.sqrt(1.0 + p.gamma_t / nz))
    q = np.exp(-2.0 * lam)
    small = np.abs(lam) < 1e-4
    safe = np.where(small, 1.0, lam)
    sh = np.where(small, 1.0 - lam + (2.0 / 3.0) * lam**2, -np.expm1(-2.0 * safe) / (2.0 * safe))
    ch = 0.5 * (1.0 + q)
    kappa = (p.g + kp) * s + ki
    E = p.alpha1 * (lam**2 * sh + kappa * ch) + s * (s + beta) * (ch + kappa * sh)
    return E, lam


@dataclass(frozen=True)
class SpectrumResult:
    """Roots of ``Delta`` in a box, the argument-principle count and the true decay rate.

    Attributes
    ----------
    kp, ki : float
        The PI gains.
    roots : numpy.ndarray
        All roots found in the box, by decreasing real part.
    count_argument : int
        Argument-principle count in the box.
    box : tuple of float
        ``(re_min, re_max, im_min, im_max)`` of the search.
    chain : float
        Asymptote of the high-frequency chain, ``-mu_max - gamma_t / 2``.
    decay_rate : float
        ``-max(max Re roots, chain)``.
    """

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
    gains: Gains | OperatingPoint | None = None,
    *,
    params: NormalizedParameters | None = None,
    re_min: float = -0.6,
    re_max: float = 3.0,
    im_max: float = 120.0,
    seeds_per_unit: float = 2.0,
    friction_slope: float = 0.0,
) -> SpectrumResult:
    """Every root of ``Delta`` in ``[re_min, re_max] x [-im_max, im_max]``, verified.

    The box boundary is moved slightly off symmetric values so that it avoids roots; the
    argument-principle count must equal the number of Newton roots (``complete``), else a
    denser seed grid is tried.  ``decay_rate = -max(max Re, chain)``: outside the box the
    remaining roots approach the chain asymptote ``-mu_max - gamma_t / 2``.  A fixed box
    proves nothing about the roots outside it: for a stability verdict use
    :func:`spectral_verdict`.  ``friction_slope`` as in :func:`characteristic_function`.

    Parameters
    ----------
    gains, params, friction_slope
        As in :func:`characteristic_function`.
    re_min, re_max, im_max : float
        The box ``[re_min, re_max] x [-im_max, im_max]`` (``re_min < re_max``, ``im_max > 0``).
    seeds_per_unit : float
        Initial density of the Newton seed grid (doubled up to 4 times).

    Returns
    -------
    SpectrumResult
        The roots, the count and the decay rate.
    """
    p, (kp, ki) = as_normalized(params), check_gains(*as_gains(gains))
    for name, v in (("re_min", re_min), ("re_max", re_max)):
        _v.in_range(name, v, -1e3, 1e3)
    _v.in_range("im_max", im_max, 0.0, 1e4, lo_open=True)
    seeds_per_unit = _v.in_range("seeds_per_unit", seeds_per_unit, 0.1, 100.0)
    if not (re_min < re_max and im_max > 0):
        raise ParameterError(f"need re_min < re_max and im_max > 0, got re_min={re_min:g}, "
                             f"re_max={re_max:g}, im_max={im_max:g}")
    box = (re_min - 1.234e-3, re_max + 1.1e-3, -im_max - 0.0123, im_max + 0.0117)
    slope = _v.in_range("friction_slope", friction_slope, -_v.SLOPE_MAX, _v.SLOPE_MAX)

    def f(z):
        return _characteristic_function(p, kp, ki, z, friction_slope=slope)
    count = count_roots(f, box)
    spu = seeds_per_unit
    for _ in range(4):
        roots = find_roots(f, box, seeds_per_unit=spu)
        if roots.size == count:
            break
        spu *= 2
    chain = chain_abscissa(Gains(kp=kp), params=p)
    top = float(np.max(roots.real)) if roots.size else -math.inf
    return SpectrumResult(kp, ki, roots, count, box, chain, -max(top, chain))


def rhp_radius(
    gains: Gains | OperatingPoint | None = None,
    *,
    params: NormalizedParameters | None = None,
    sigma: float = 0.0,
    friction_slope: float = 0.0,
) -> float:
    """Radius ``R``: every root of ``Delta`` with ``Re s >= sigma`` has ``|s| < R``.

    The explicit bound of the module docstring, evaluated at its smallest ``R`` (doubling,
    then bisection on the monotone inequality).

    Parameters
    ----------
    gains, params, friction_slope
        As in :func:`characteristic_function`.
    sigma
        Left edge of the region; must lie right of the chain ``-mu_max - gamma_t / 2``.

    Returns
    -------
    float
        The radius ``R``.
    """
    kp, ki = as_gains(gains)
    p = as_normalized(params)
    kp, ki = check_gains(kp, ki)
    sig = _v.finite("sigma", sigma)
    slope = _v.in_range("friction_slope", friction_slope, -_v.SLOPE_MAX, _v.SLOPE_MAX)
    beta = abs((p.c_b + slope) * p.alpha2)
    c, gam, a = p.c, p.gamma_t, p.c * (p.g + kp)
    if (1 + a) <= math.exp(-2 * (sig + gam / 2) / c) * abs(1 - a):
        raise ParameterError(f"sigma must lie right of the root chain at "
                             f"{chain_abscissa(Gains(kp=kp), params=p):.6g}, got {sig:g}")

    def ok(rho: float) -> bool:
        Q = math.exp(min(700.0, -2.0 * (sig + gam / 2 - gam**2 / (2 * rho)) / c))
        eps = math.sqrt(2.0) * (a * gam + abs(ki) * c) / rho
        lhs = (rho - beta) * ((1 + a) - Q * abs(1 - a) - (1 + Q) * eps)
        rhs = p.alpha1 * (1 + Q) * (math.sqrt(1.5) / c + p.g + kp + abs(ki) / rho)
        return lhs > rhs and rho > beta

    lo = hi = max(2.0 * gam, 1.0)
    for _ in range(80):
        if ok(hi):
            break
        lo, hi = hi, 2.0 * hi
    else:
        raise SolverError("rhp_radius: no bound below 2^80 (sigma too close to the chain)")
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        lo, hi = (lo, mid) if ok(mid) else (mid, hi)
    return hi


@dataclass(frozen=True)
class SpectralVerdict:
    """Stability of the linear loop, proved over the closed right half plane:
    ``count`` roots have ``Re s >= sigma`` (``sigma <= 0``): none has ``|s| >= radius``
    (:func:`rhp_radius`), the argument principle on ``box = [sigma, R] x [-R, R]`` counts
    them (and a second count left of the axis decides), ``roots`` lists them, located.
    ``stable`` iff every root has ``Re s < 0``.  ``rightmost`` is the rightmost root (``nan``
    unless located); ``decay_rate = -max(Re rightmost, chain)``.

    Attributes
    ----------
    kp, ki, friction_slope : float
        The PI gains and the friction slope of the linearisation.
    stable, rightmost, decay_rate, sigma, radius, box, count, roots
        As above (``sigma`` is the left edge of ``box``).
    chain : float
        Asymptote ``-mu_max - gamma_t / 2`` of the high-frequency chain.
    """

    kp: float
    ki: float
    friction_slope: float
    stable: bool
    rightmost: complex
    decay_rate: float
    sigma: float
    radius: float
    box: tuple[float, float, float, float]
    count: int
    roots: NDArray[np.complex128]
    chain: float

    def as_dict(self) -> dict:
        """Plain dictionary (JSON serialisable)."""
        out = {k: getattr(self, k) for k in ("kp", "ki", "friction_slope", "stable",
                                             "decay_rate", "sigma", "radius", "count")}
        return out | {"rightmost": [self.rightmost.real, self.rightmost.imag],
                      "box": list(self.box), "chain_abscissa": self.chain,
                      "roots": [[z.real, z.imag] for z in self.roots]}


def spectral_verdict(
    gains: Gains | OperatingPoint | None = None,
    *,
    params: NormalizedParameters | None = None,
    friction_slope: float = 0.0,
    locate: bool = True,
) -> SpectralVerdict:
    """Exact stability verdict of the paper's Eq. (10) (or of the loop linearised about the
    equilibrium of Eq. (25) with ``friction_slope = T_nl'(Omega0)``), for every root.

    Parameters
    ----------
    gains
        The PI gains (:class:`~drilltutor.Gains` or an :class:`~drilltutor.OperatingPoint`;
        ``None``: the paper's), ``ki != 0``.
    params
        Normalised parameters (``None``: the paper's).
    friction_slope
        Slope of the friction law at the equilibrium speed, added to the bottom damping.
    locate
        Locate the roots with ``Re s >= sigma`` (or, when there is none, search a box left
        of ``sigma`` for the rightmost root); the verdict is proved by counts either way.

    Returns
    -------
    SpectralVerdict
    """
    p, (kp, ki) = as_normalized(params), check_gains(*as_gains(gains))
    slope = _v.in_range("friction_slope", friction_slope, -_v.SLOPE_MAX, _v.SLOPE_MAX)
    chain = chain_abscissa(Gains(kp=kp), params=p)
    sigma = -min(0.01, 0.25 * -chain) if math.isfinite(chain) else -0.01
    R = rhp_radius(Gains(kp, ki), params=p, sigma=sigma, friction_slope=slope)
    if R > 2e5:  # the contour grows like |ki|: ~1 s per 3e4 of radius on this machine class
        raise ResourceLimitError(f"spectral verdict: contour radius {R:.3g} > 2e5 (|ki| = "
                                 f"{abs(ki):g} too large; the limit is about |ki| <= 7000)")
    fn = functools.partial(_scaled, p, kp, ki, (p.c_b + slope) * p.alpha2)

    def f(z):
        return _characteristic_function(p, kp, ki, z, friction_slope=slope)

    count, box = _count_sym(fn, (sigma, R * 1.01, -R * 1.017, R * 1.017))
    stable = count == 0
    if count:  # the verdict itself: count again with the left edge just left of the axis
        n0, _ = _count_sym(fn, (-1e-9, box[1], box[2], box[3]))
        stable = n0 == 0
    roots = np.zeros(0, complex)
    if count and locate:
        roots = np.array(_locate(fn, f, box, count), dtype=complex)
        roots = roots[np.argsort(-roots.real, kind="stable")]
        if roots.size != count or (roots[0].real < 0) != stable:
            raise SolverError(f"located {roots.size} of the {count} roots with Re s >= {sigma:g}")
    if roots.size:
        rightmost = complex(roots[0])
    elif locate and count == 0:
        left = rightmost_roots(Gains(kp, ki), params=p, re_min=max(chain, sigma - 1.0) - 0.05,
                               re_max=sigma, im_max=60.0, seeds_per_unit=1.0,
                               friction_slope=slope)
        rightmost = complex(left.roots[0]) if left.roots.size else complex(chain, math.nan)
    else:
        rightmost = complex(math.nan, math.nan)
    stable = bool(stable)
    top = rightmost.real
    decay = -max(top, chain) if math.isfinite(top) else (math.nan if count == 0 else -top)
    return SpectralVerdict(kp, ki, slope, stable, rightmost, float(decay), float(box[0]),
                           float(R), box, int(count), roots, float(chain))


def true_decay_rate(
    gains: Gains | OperatingPoint | None = None,
    *,
    params: NormalizedParameters | None = None,
    friction_slope: float = 0.0,
    im_max: float | None = None,
) -> float:
    """``-(spectral abscissa)`` of the paper's Eq. (10) from :func:`spectral_verdict` (< 0 when
    unstable); ``im_max`` is ignored (kept for old callers): the verdict has no box.

    Parameters
    ----------
    gains, params, friction_slope
        As in :func:`spectral_verdict`.
    im_max : float or None
        Ignored.

    Returns
    -------
    float
        The decay rate of :func:`spectral_verdict`.
    """
    del im_max
    return spectral_verdict(gains, params=params, friction_slope=friction_slope).decay_rate


def chebyshev_eigenvalues(
    gains: Gains | OperatingPoint | None = None, n: int = 60,
    *, params: NormalizedParameters | None = None, friction_slope: float = 0.0,
) -> NDArray[np.complex128]:
    """Eigenvalues of a Chebyshev collocation of the paper's Eq. (10) (second method).

    Unknowns ``phi_j, w_j = phi_t`` at ``n + 1`` Chebyshev points of ``[0, 1]`` and ``z1``
    (``z2 = phi(0)``, see the module docstring).  Generalised problem ``A y = s B y``:
    ``phi' = w``; ``w' = c^2 phi_xx - gamma_t w`` inside; algebraic top condition
    ``phi_x(0) = (g + kp) w(0) + ki phi(0)`` and bottom ``w(1) = z1``;
    ``z1' = -c_b alpha2 z1 - alpha1 phi_x(1)``.  Returns the finite eigenvalues sorted by
    decreasing real part.  Accurate for the low modes only (``|Im s| << c n``).
    ``friction_slope`` is added to ``c_b`` as in :func:`characteristic_function`.

    Parameters
    ----------
    gains
        As in :func:`characteristic_function`.
    n : int
        Chebyshev degree (``>= 4``).
    params, friction_slope
        As in :func:`characteristic_function`.

    Returns
    -------
    numpy.ndarray
        The finite eigenvalues, by decreasing real part.
    """
    kp, ki = as_gains(gains)
    import scipy.linalg

    p = as_normalized(params)
    kp, ki = check_gains(kp, ki)
    if isinstance(n, bool) or not isinstance(n, int) or n < 4:
        raise ParameterError(f"n must be an integer >= 4, got {n!r}")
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
    slope = _v.in_range("friction_slope", friction_slope, -_v.SLOPE_MAX, _v.SLOPE_MAX)
    A[iz, iz] = -(p.c_b + slope) * p.alpha2
    A[iz, ip] = -p.alpha1 * D[n]
    B[iz, iz] = 1.0
    ev = scipy.linalg.eig(A, B, right=False)
    ev = ev[np.isfinite(ev)]
    return ev[np.argsort(-ev.real)]


def delayed_abscissa(
    gains: Gains | OperatingPoint | None,
    delay: float,
    *,
    params: NormalizedParameters | None = None,
    gamma_t: float | None = None,
    delay_on: str = "both",
    im_low: float = 60.0,
    re_min: float = -0.6,
    re_max: float = 1.0,
) -> tuple[float, complex]:
    """Rightmost root with the controller delayed by ``delay > 0`` (the paper's Section IV-C).

    Searches the low-frequency box ``0 <= Im s <= im_low`` and the band
    ``pi / (2 h) <= Im s <= 3 pi / (2 h)`` where the neutral chain is pushed furthest right
    (``e^{-s h} ~ -1``).  Returns ``(max Re, root)``.

    Parameters
    ----------
    gains
        As in :func:`characteristic_function`.
    delay : float
        Controller delay ``h > 0`` [s].
    params, gamma_t, delay_on
        As in :func:`characteristic_function`.
    im_low, re_min, re_max : float
        The low-frequency box ``[re_min, re_max] x [0, im_low]`` (also the real range of the band).

    Returns
    -------
    max_re, root : float, complex
        The largest real part found and its root (``-inf`` and NaN when none is found).
    """
    kp, ki = as_gains(gains)
    p = as_normalized(params)
    h = _v.finite("delay", delay)
    if h <= 0:
        raise ParameterError(f"delay must be > 0, got {delay}")

    def f(z):
        return _characteristic_function(p, kp, ki, z, delay=h, gamma_t=gamma_t,
                                        delay_on=delay_on)

    boxes = [(re_min, re_max, 0.0, im_low), (re_min, re_max, 0.5 * math.pi / h, 1.5 * math.pi / h)]
    roots = np.concatenate([find_roots(f, b, seeds_per_unit=1.0) for b in boxes])
    if roots.size == 0:
        return -math.inf, complex(math.nan, math.nan)
    k = int(np.argmax(roots.real))
    return float(roots[k].real), complex(roots[k])


def delayed_chain_limit(
    gains: Gains | OperatingPoint | None = None, *, params: NormalizedParameters | None = None,
    gamma_t: float | None = None,
) -> float:
    """Limit ``h -> 0+`` of the abscissa of the neutral chain under a delayed ``kp``.

    ``(c / 2) log max_{|w| = 1} |(1 - c g - c kp w) / (1 + c g + c kp w)| - gamma_t / 2``;
    positive iff a small delay destabilises the loop.  For ``gamma_t = 0`` it is positive
    exactly when Hale's condition of the paper's Section IV-C fails (``kp > g`` when ``c g < 1``).

    Parameters
    ----------
    gains
        PI gains: :class:`~drilltutor.Gains` or an :class:`~drilltutor.OperatingPoint` (its
        gains; only ``kp``, the delayed channel, enters); ``None``:
        the paper's.
    params : NormalizedParameters or None
        Normalised parameters (``None``: the paper's Table III).
    gamma_t : float or None
        Overrides the distributed damping.

    Returns
    -------
    float
        The limit abscissa.
    """
    kp = as_gains(gains).kp
    p, kp = as_normalized(params), _v.finite("kp", kp)
    gam = p.gamma_t if gamma_t is None else _v.finite("gamma_t", gamma_t)
    c, g = p.c, p.g
    w = np.exp(1j * np.linspace(0, 2 * np.pi, 4001))
    rho = np.max(np.abs((1 - c * g - c * kp * w) / (1 + c * g + c * kp * w)))
    return float(0.5 * c * np.log(rho) - 0.5 * gam)


def damped_kp_delay_bound(
    *, params: NormalizedParameters | None = None, gamma_t: float | None = None
) -> float:
    """Largest ``kp`` for which :func:`delayed_chain_limit` is ``<= 0`` (small-delay robust).

    Equals :func:`drilltutor.parameters.kp_delay_bound` (``= g``) when ``gamma_t = 0``; with
    damping the chain starts at ``-gamma_t / 2`` and the bound is larger.

    Parameters
    ----------
    params : NormalizedParameters or None
        Normalised parameters (``None``: the paper's Table III).
    gamma_t : float or None
        Overrides the distributed damping.

    Returns
    -------
    float
        The bound (``inf`` when no ``kp <= 1 / c`` makes the limit positive).
    """
    from scipy.optimize import brentq

    p = as_normalized(params)
    def f(kp: float) -> float:
        return delayed_chain_limit(Gains(kp=kp), params=p, gamma_t=gamma_t)

    hi = max(p.g, 1e-6)
    while f(hi) <= 0:
        hi *= 2
        if hi > 1.0 / p.c:
            return math.inf
    if f(0.0) > 0:
        return 0.0
    return float(brentq(f, 0.0, hi, xtol=1e-12))
