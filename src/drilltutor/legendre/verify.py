"""Numerical verification of Lemma 5 and Lemma 4 (library functions, no plotting).

(a) :func:`lemma_residual_pde` -- a random smooth state ``(phi_x, phi_t, z1, z2)`` meeting the
    boundary conditions of Eq. (10) (deviation form), the *exact* ``dX_k/dt`` from the
    PDE (``phi_xt = d/dx phi_t``, ``phi_tt = c^2 phi_xx - gamma_t phi_t``) against the
    right-hand side of Eq. (32) built from the derived, the sympy or the printed matrices.
(b) :func:`bessel_gaps` -- the gap of Lemma 4 for piecewise-smooth test functions
    (steps, ``|x - 1/2|``, random Fourier series...), with the Legendre coefficients from
    composite Gauss quadrature (exact for piecewise polynomials).
(c) :func:`lemma_residual_along` -- given a sampled trajectory ``chi(x, t)`` (plain arrays,
    e.g. from a simulator), compares a finite-difference ``dX/dt`` with Eq. (32).
    :func:`modal_solution` provides exact solutions of Eq. (18) (damped or not) to test it.
"""

from __future__ import annotations

import math
import numbers
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Literal

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..errors import ParameterError, ParameterTypeError
from .numeric import _check_real, check_order, gauss_nodes, lemma_matrices, shifted_legendre_all
from .symbolic import lambdify_lemma_matrices

__all__ = [
    "MATRIX_SOURCES",
    "lemma_matrices_from",
    "TrigProfile",
    "random_trig_profile",
    "RandomState",
    "LemmaCheck",
    "lemma_residual_pde",
    "PiecewiseFunction",
    "step_function",
    "random_step_function",
    "random_fourier_series",
    "named_test_function",
    "TEST_FUNCTIONS",
    "legendre_coefficients_numeric",
    "bessel_gaps",
    "BesselCheck",
    "check_bessel",
    "modal_solution",
    "LemmaResidual",
    "lemma_residual_along",
]

Source = Literal["numeric", "symbolic", "defTheo", "appendix"]
#: Where the matrices of Eq. (32) come from: numpy builders, sympy derivation, or the print
#: (two readings, see :func:`drilltutor.legendre.symbolic.printed_lemma_matrices`).
MATRIX_SOURCES: tuple[str, ...] = ("numeric", "symbolic", "defTheo", "appendix")


def _check_rng(rng) -> np.random.Generator:
    if rng is None or isinstance(rng, numbers.Integral):
        return np.random.default_rng(rng)
    if isinstance(rng, np.random.Generator):
        return rng
    raise ParameterTypeError(f"rng must be None, an int seed or a numpy Generator, got {rng!r}")


def lemma_matrices_from(
    N: int, source: Source, c: float, gamma_t: float
) -> tuple[NDArray, NDArray, NDArray]:
    """``(one_N, onebar_N, L_N)`` as float arrays from one of :data:`MATRIX_SOURCES`.

    Parameters
    ----------
    N, source, c, gamma_t : int, str, float, float
        The order ``N >= 0``, one of :data:`MATRIX_SOURCES`, wave speed and damping ``>= 0``.

    Returns
    -------
    one_N, onebar_N, L_N : numpy.ndarray
        The matrices of the paper's Eq. (32).
    """
    N = check_order(N)
    c = _check_real("c", c)
    gamma_t = _check_real("gamma_t", gamma_t, nonneg=True)
    if source == "numeric":
        return lemma_matrices(N, c, gamma_t)
    if source not in MATRIX_SOURCES:
        raise ParameterError(f"source must be one of {MATRIX_SOURCES}, got {source!r}")
    which = "derived" if source == "symbolic" else source
    mats = lambdify_lemma_matrices(N, which)(c, gamma_t)
    return tuple(np.asarray(m, dtype=float) for m in mats)


def _rhs(mats, chi0: NDArray, chi1: NDArray, X: NDArray) -> NDArray:
    """``one chi(1) - onebar chi(0) - L X`` for stacked samples."""
    one, onebar, L = mats
    return chi1 @ one.T - chi0 @ onebar.T - X @ L.T


# --------------------------------------------------------------------------- (a) PDE check
@dataclass(frozen=True)
class TrigProfile:
    """``f(x) = a0 + a1 x + sum_m (A_m cos(m pi x) + B_m sin(m pi x))``, ``m = 1..M``.

    Attributes
    ----------
    a0, a1, A, B : float, float, tuple of float, tuple of float
        Constant and linear coefficients; cosine and sine amplitudes of the modes ``1..M``.
    """

    a0: float
    a1: float
    A: tuple[float, ...]
    B: tuple[float, ...]

    def _modes(self):
        m = np.arange(1, len(self.A) + 1) * np.pi
        return m, np.asarray(self.A, dtype=float), np.asarray(self.B, dtype=float)

    def __call__(self, xs: ArrayLike) -> NDArray:
        xs = np.asarray(xs, dtype=float)
        m, A, B = self._modes()
        arg = np.multiply.outer(xs, m)
        return self.a0 + self.a1 * xs + np.cos(arg) @ A + np.sin(arg) @ B

    def d(self, xs: ArrayLike) -> NDArray:
        """First derivative."""
        xs = np.asarray(xs, dtype=float)
        m, A, B = self._modes()
        arg = np.multiply.outer(xs, m)
        return self.a1 + np.cos(arg) @ (m * B) - np.sin(arg) @ (m * A)

    def d2(self, xs: ArrayLike) -> NDArray:
        """Second derivative."""
        xs = np.asarray(xs, dtype=float)
        m, A, B = self._modes()
        arg = np.multiply.outer(xs, m)
        return -(np.cos(arg) @ (m**2 * A) + np.sin(arg) @ (m**2 * B))

    def shifted(self, delta: float) -> TrigProfile:
        """The same profile plus a constant."""
        return TrigProfile(self.a0 + delta, self.a1, self.A, self.B)


def random_trig_profile(rng=None, n_modes: int = 6, decay: float = 1.5) -> TrigProfile:
    """Random smooth profile, mode ``m`` with amplitude ``~ m^(-decay)``.

    Parameters
    ----------
    rng, n_modes, decay : None/int/Generator, int, float
        Random source (seed or generator), number of modes ``M`` and amplitude exponent.

    Returns
    -------
    TrigProfile
        Standard-normal coefficients, mode ``m`` scaled by ``m^(-decay)``.
    """
    rng = _check_rng(rng)
    n_modes = check_order(n_modes, "n_modes")
    scale = np.arange(1, n_modes + 1, dtype=float) ** (-decay)
    return TrigProfile(
        float(rng.normal()),
        float(rng.normal()),
        tuple(float(v) for v in rng.normal(size=n_modes) * scale),
        tuple(float(v) for v in rng.normal(size=n_modes) * scale),
    )


@dataclass(frozen=True)
class RandomState:
    """A state of Eq. (10) in deviation form meeting its boundary conditions
    ``phi_x(0) = (g + kp) phi_t(0) + ki z2`` and ``phi_t(1) = z1``.

    Attributes
    ----------
    phi_x, phi_t : TrigProfile
        Strain and velocity profiles on ``[0, 1]``.
    z1, z2, c, gamma_t, g_kp, ki : float
        Lumped state, wave speed, damping, ``g_tilde + kp`` and the integral gain.
    """

    phi_x: TrigProfile
    phi_t: TrigProfile
    z1: float
    z2: float
    c: float
    gamma_t: float
    g_kp: float
    ki: float

    def chi(self, xs: ArrayLike) -> NDArray:
        """Eq. (15): ``[phi_t + c phi_x, phi_t - c phi_x]``, shape ``xs.shape + (2,)``."""
        pt, px = self.phi_t(xs), self.phi_x(xs)
        return np.stack([pt + self.c * px, pt - self.c * px], axis=-1)

    def chi_t(self, xs: ArrayLike) -> NDArray:
        """``d chi/dt`` from the PDE alone: ``phi_xt = (phi_t)_x``,
        ``phi_tt = c^2 phi_xx - gamma_t phi_t`` (Eq. (10))."""
        phi_xt = self.phi_t.d(xs)
        phi_tt = self.c**2 * self.phi_x.d(xs) - self.gamma_t * self.phi_t(xs)
        return np.stack([phi_tt + self.c * phi_xt, phi_tt - self.c * phi_xt], axis=-1)

    def boundary_residual(self) -> tuple[float, float]:
        """Residuals of the two boundary conditions (zero by construction)."""
        r0 = self.phi_x(0.0) - self.g_kp * self.phi_t(0.0) - self.ki * self.z2
        r1 = self.phi_t(1.0) - self.z1
        return float(r0), float(r1)


def _random_state(
    c: float,
    gamma_t: float,
    g_kp: float,
    ki: float,
    rng=None,
    n_modes: int = 6,
) -> RandomState:
    """Random smooth ``(phi_x, phi_t, z1, z2)`` meeting the boundary conditions of Eq. (10).

    The constants of the two profiles are shifted so both boundary conditions hold exactly.

    Parameters
    ----------
    c, gamma_t, g_kp, ki : float
        Wave speed, damping ``>= 0``, ``g_tilde + kp`` and the integral gain.
    rng, n_modes : None/int/Generator, int
        Random source and number of modes per profile.

    Returns
    -------
    RandomState
        A state whose boundary residuals vanish to rounding.
    """
    c = _check_real("c", c)
    gamma_t = _check_real("gamma_t", gamma_t, nonneg=True)
    g_kp = _check_real("g_kp", g_kp)
    ki = _check_real("ki", ki)
    rng = _check_rng(rng)
    z1, z2 = (float(v) for v in rng.normal(size=2))
    pt = random_trig_profile(rng, n_modes)
    pt = pt.shifted(z1 - float(pt(1.0)))
    px = random_trig_profile(rng, n_modes)
    px = px.shifted(g_kp * float(pt(0.0)) + ki * z2 - float(px(0.0)))
    return RandomState(px, pt, z1, z2, c, gamma_t, g_kp, ki)


@dataclass(frozen=True)
class LemmaCheck:
    """Exact ``dX/dt`` (from the PDE) against the right-hand side of Eq. (32).

    Attributes
    ----------
    N, source : int, str
        Projection order and where the matrices came from (:data:`MATRIX_SOURCES`).
    dXdt, rhs : numpy.ndarray
        Exact ``dX/dt`` (from the PDE) and the right-hand side of Eq. (32), ``(2(N+1),)``.
    """

    N: int
    source: str
    dXdt: NDArray[np.float64]
    rhs: NDArray[np.float64]

    @property
    def residual(self) -> float:
        """``max |dX/dt - rhs| / max |dX/dt|``."""
        return float(np.max(np.abs(self.dXdt - self.rhs)) / np.max(np.abs(self.dXdt)))


def lemma_residual_pde(
    N: int,
    c: float,
    gamma_t: float,
    *,
    g_kp: float = 1.0, ki: float = 1.0,
    rng=None,
    source: Source = "numeric",
    n_quad: int = 64,
    state: RandomState | None = None,
) -> LemmaCheck:
    """Check (a): Lemma 5 on a random state of Eq. (10) (see module docstring).

    ``dX_k/dt = int_0^1 chi_t L_k`` with ``chi_t`` from the PDE (Gauss quadrature with
    ``n_quad`` nodes, exact to rounding for these smooth profiles), versus
    ``one chi(1) - onebar chi(0) - L X`` with matrices from ``source``.

    Parameters
    ----------
    N, source, n_quad : int, str, int
        Projection order, matrices to test (:data:`MATRIX_SOURCES`), Gauss nodes.
    c, gamma_t, g_kp, ki, rng
        Parameters and random source of the random state (unused when ``state`` is given).
    state : RandomState or None
        A given state (default: a random one).

    Returns
    -------
    LemmaCheck
        ``dX/dt`` and the right-hand side; ``.residual`` is their relative gap.
    """
    N = check_order(N)
    if state is None:
        state = _random_state(c, gamma_t, g_kp, ki, rng=rng)
    nodes, w = gauss_nodes(n_quad)
    basis = shifted_legendre_all(N, nodes)  # (N+1, n)
    X = (basis @ (w[:, None] * state.chi(nodes))).reshape(-1)
    dXdt = (basis @ (w[:, None] * state.chi_t(nodes))).reshape(-1)
    mats = lemma_matrices_from(N, source, state.c, state.gamma_t)
    rhs = _rhs(mats, state.chi(0.0), state.chi(1.0), X)
    return LemmaCheck(N=N, source=source, dXdt=dXdt, rhs=rhs)


# --------------------------------------------------------------------------- (b) Bessel
@dataclass(frozen=True)
class PiecewiseFunction:
    """A function on ``[0, 1]`` smooth between ``breaks`` (vectorised callable ``f``).

    Attributes
    ----------
    name, f, breaks : str, callable, tuple of float
        A label, the vectorised function, and its jump/kink points in ``(0, 1)``.
    """

    name: str
    f: Callable[[NDArray], NDArray]
    breaks: tuple[float, ...] = ()

    def __call__(self, xs: ArrayLike) -> NDArray:
        return np.asarray(self.f(np.asarray(xs, dtype=float)), dtype=float)

    def pieces(self) -> list[tuple[float, float]]:
        """Sub-intervals of ``[0, 1]`` between the break points."""
        pts = [0.0, *sorted(b for b in self.breaks if 0.0 < b < 1.0), 1.0]
        return [(a, b) for a, b in zip(pts[:-1], pts[1:], strict=True) if b > a]


def step_function(breaks: ArrayLike, values: ArrayLike, name: str = "step") -> PiecewiseFunction:
    """Piecewise constant: ``values[i]`` on ``[breaks[i-1], breaks[i])``.

    Parameters
    ----------
    breaks, values, name : array_like, array_like, str
        Jump points, the ``len(breaks) + 1`` finite values, and a label.

    Returns
    -------
    PiecewiseFunction
        The step function, with ``breaks`` as its break points.
    """
    br = np.sort(np.asarray(breaks, dtype=float))
    vals = np.asarray(values, dtype=float)
    if vals.shape != (br.size + 1,):
        raise ParameterError("values must have one more entry than breaks")
    if br.size and (br[0] <= 0.0 or br[-1] >= 1.0):
        raise ParameterError("breaks must lie strictly inside (0, 1)")
    if not (np.all(np.isfinite(br)) and np.all(np.isfinite(vals))):
        raise ParameterError("breaks and values must be finite")

    def f(xs):
        return vals[np.searchsorted(br, xs, side="right")]

    return PiecewiseFunction(name, f, tuple(float(b) for b in br))


def random_step_function(rng=None, n_pieces: int = 5) -> PiecewiseFunction:
    """Random step function with ``n_pieces`` pieces (an ``L^2`` function with jumps).

    Parameters
    ----------
    rng, n_pieces : None/int/Generator, int
        Random source and number of pieces ``>= 1`` (jumps uniform in ``(0.05, 0.95)``).

    Returns
    -------
    PiecewiseFunction
        The step function (standard-normal values).
    """
    rng = _check_rng(rng)
    if check_order(n_pieces, "n_pieces") < 1:
        raise ParameterError("n_pieces must be >= 1")
    br = np.sort(rng.uniform(0.05, 0.95, size=n_pieces - 1))
    return step_function(br, rng.normal(size=n_pieces), name="random step")


def random_fourier_series(rng=None, n_modes: int = 8, decay: float = 1.0) -> PiecewiseFunction:
    """Random smooth Fourier series (mode ``m`` amplitude ``~ m^(-decay)``).

    Parameters
    ----------
    rng, n_modes, decay : None/int/Generator, int, float
        Random source, number of modes and amplitude exponent.

    Returns
    -------
    PiecewiseFunction
        The series (no break points).
    """
    prof = random_trig_profile(rng, n_modes, decay)
    return PiecewiseFunction("random Fourier", prof)


def _abs_half(xs):
    return np.abs(xs - 0.5)


def _step_half(xs):
    return np.where(xs < 0.5, -1.0, 1.0)


def _smooth_seeded(xs):
    return random_trig_profile(2024, 6, 2.0)(xs)


#: Named test functions for the book's widget.
TEST_FUNCTIONS: dict[str, PiecewiseFunction] = {
    "step": PiecewiseFunction("step", _step_half, (0.5,)),
    "|x - 1/2|": PiecewiseFunction("|x - 1/2|", _abs_half, (0.5,)),
    "exp": PiecewiseFunction("exp", np.exp),
    "x^3": PiecewiseFunction("x^3", lambda xs: xs**3),
    "random smooth": PiecewiseFunction("random smooth", _smooth_seeded),
}


def named_test_function(name: str) -> PiecewiseFunction:
    """One of :data:`TEST_FUNCTIONS`.

    Parameters
    ----------
    name : str
        A key of :data:`TEST_FUNCTIONS`.

    Returns
    -------
    PiecewiseFunction
        The test function.
    """
    if name not in TEST_FUNCTIONS:
        raise ParameterError(f"name must be one of {sorted(TEST_FUNCTIONS)}, got {name!r}")
    return TEST_FUNCTIONS[name]


def _composite_nodes(f: PiecewiseFunction, n_per_piece: int):
    y, w = gauss_nodes(n_per_piece)
    xs, ws = [], []
    for a, b in f.pieces():
        xs.append(a + (b - a) * y)
        ws.append((b - a) * w)
    return np.concatenate(xs), np.concatenate(ws)


def legendre_coefficients_numeric(
    N: int, f: PiecewiseFunction, *, n_per_piece: int | None = None
) -> tuple[NDArray[np.float64], float]:
    """``(X_0..X_N, int_0^1 f^2)`` by composite Gauss quadrature between the break points,
    exact (to rounding) for piecewise polynomials of degree ``<= 2 n_per_piece - 1 - N``.

    Parameters
    ----------
    N, f, n_per_piece : int, PiecewiseFunction, int or None
        The highest order, the function, Gauss nodes per piece (default ``max(64, N + 32)``).

    Returns
    -------
    X, norm2 : numpy.ndarray, float
        ``X_k = int_0^1 f L_k`` for ``k = 0..N`` and ``int_0^1 f^2``.
    """
    N = check_order(N)
    if not isinstance(f, PiecewiseFunction):
        raise ParameterTypeError("f must be a PiecewiseFunction (see step_function)")
    n = max(64, N + 32) if n_per_piece is None else n_per_piece
    xs, ws = _composite_nodes(f, n)
    vals = f(xs)
    if not np.all(np.isfinite(vals)):
        raise ParameterError(f"f ({f.name}) returned non-finite values")
    X = shifted_legendre_all(N, xs) @ (ws * vals)
    return X, float(ws @ vals**2)


def bessel_gaps(f: PiecewiseFunction, N_max: int) -> NDArray[np.float64]:
    """Gaps ``int f^2 - sum_{k<=N} (2k+1) X_k^2`` of Lemma 4 for ``N = 0..N_max``.

    Parameters
    ----------
    f, N_max : PiecewiseFunction, int
        The function and the highest order.

    Returns
    -------
    numpy.ndarray
        The gaps for ``N = 0..N_max`` (``>= 0`` by Lemma 4).
    """
    X, norm2 = legendre_coefficients_numeric(N_max, f)
    k = np.arange(X.size)
    return norm2 - np.cumsum((2 * k + 1) * X**2)


@dataclass(frozen=True)
class BesselCheck:
    """Result of :func:`check_bessel` (``tol`` relative to ``int f^2``).

    Attributes
    ----------
    name, norm2, gaps, tol : str, float, numpy.ndarray, float
        Function name, ``int f^2``, the gaps for ``N = 0..N_max``, relative tolerance.
    tail_check : float
        Largest mismatch between gap and series tail (NaN: not computed).
    """

    name: str
    norm2: float
    gaps: NDArray[np.float64]
    tol: float
    tail_check: float = field(default=math.nan)

    @property
    def nonnegative(self) -> bool:
        return bool(np.all(self.gaps >= -self.tol * self.norm2))

    @property
    def nonincreasing(self) -> bool:
        return bool(np.all(np.diff(self.gaps) <= self.tol * self.norm2))


def check_bessel(
    f: PiecewiseFunction, N_max: int, K_tail: int | None = None, tol: float = 1e-12
) -> BesselCheck:
    """Check (b): the Bessel gap is ``>= 0``, non-increasing, and equals the series tail.

    ``tail_check`` = ``max_N |gap(N) - sum_{N<k<=K} (2k+1) X_k^2 - gap(K)|`` computed from an
    independent quadrature to order ``K_tail``, ``gap(K)`` the remaining (small) gap.

    Parameters
    ----------
    f, N_max, K_tail, tol : PiecewiseFunction, int, int or None, float
        The function, highest order, tail order (default ``4 N_max + 40``), tolerance.

    Returns
    -------
    BesselCheck
        The gaps, ``.nonnegative`` / ``.nonincreasing`` verdicts and ``tail_check``.
    """
    N_max = check_order(N_max, "N_max")
    gaps = bessel_gaps(f, N_max)
    _, norm2 = legendre_coefficients_numeric(0, f)
    K = 4 * N_max + 40 if K_tail is None else check_order(K_tail, "K_tail")
    XK, _ = legendre_coefficients_numeric(K, f, n_per_piece=K + 48)
    k = np.arange(K + 1)
    terms = (2 * k + 1) * XK**2
    tail = np.array([terms[N + 1 :].sum() for N in range(N_max + 1)])
    gapK = norm2 - terms.sum()
    tail_check = float(np.max(np.abs(gaps - tail - gapK)))
    return BesselCheck(f.name, norm2, gaps, tol, tail_check)


# --------------------------------------------------------------------------- (c) trajectory
def modal_solution(
    xs: ArrayLike,
    times: ArrayLike,
    c: float,
    gamma_t: float,
    wavenumbers: ArrayLike = (1.0, 2.5),
    amplitudes: ArrayLike = (1.0, 0.5),
) -> NDArray[np.float64]:
    """Exact solution of Eq. (18), shape ``(n_t, n_x, 2)``: a sum of real parts of modes.

    For ``chi = v exp(i w x + lam t)``, Eq. (18) gives ``lam v = M v`` with
    ``M = i w Lambda - (gamma_t/2) [[1,1],[1,1]]``; each wavenumber ``w`` contributes both
    eigenmodes, scaled by ``amplitudes``.  ``gamma_t = 0`` gives pure transport
    ``chi_1 = f(x + c t)``, ``chi_2 = g(x - c t)``.

    Parameters
    ----------
    xs, times, c, gamma_t : array_like, array_like, float, float
        Space samples in ``[0, 1]`` ``(n_x,)``, times ``(n_t,)``, wave speed, damping ``>= 0``.
    wavenumbers, amplitudes : array_like
        The wavenumbers ``w`` and their amplitudes (same length).

    Returns
    -------
    numpy.ndarray
        ``chi(x, t)``, shape ``(n_t, n_x, 2)``.
    """
    c = _check_real("c", c)
    gamma_t = _check_real("gamma_t", gamma_t, nonneg=True)
    xs = np.asarray(xs, dtype=float)
    ts = np.asarray(times, dtype=float)
    out = np.zeros((ts.size, xs.size, 2))
    for w, amp in zip(np.ravel(wavenumbers), np.ravel(amplitudes), strict=True):
        M = 1j * w * np.diag([c, -c]) - 0.5 * gamma_t * np.ones((2, 2))
        lam, V = np.linalg.eig(M)
        for i in range(2):
            phase = np.exp(np.add.outer(lam[i] * ts, 1j * w * xs))  # (n_t, n_x)
            out += amp * np.real(phase[..., None] * V[:, i])
    return out


@dataclass(frozen=True)
class LemmaResidual:
    """Finite-difference ``dX/dt`` along a trajectory against Eq. (32).

    Attributes
    ----------
    times, X, dXdt, rhs : numpy.ndarray
        Times ``(n_t,)``; ``X``, finite-difference ``dX/dt`` and Eq. (32)'s right-hand side,
        each ``(n_t, 2(N+1))``.
    """

    times: NDArray[np.float64]
    X: NDArray[np.float64]  # (n_t, 2 (N + 1))
    dXdt: NDArray[np.float64]
    rhs: NDArray[np.float64]

    @property
    def residual(self) -> NDArray[np.float64]:
        """``dX/dt - rhs`` per time, shape ``(n_t, 2 (N + 1))``."""
        return self.dXdt - self.rhs

    @property
    def relative(self) -> float:
        """``max |dX/dt - rhs| / max |rhs|`` over the interior times."""
        inner = slice(1, -1) if self.times.size > 2 else slice(None)
        scale = np.max(np.abs(self.rhs[inner]))
        return float(np.max(np.abs(self.residual[inner])) / scale) if scale > 0 else math.inf


def lemma_residual_along(
    N: int, x: ArrayLike, times: ArrayLike, chi: ArrayLike, c: float, gamma_t: float,
    chi0: ArrayLike | None = None, chi1: ArrayLike | None = None, *,
    source: Source = "numeric", quadrature: Literal["simpson", "trapezoid"] = "simpson",
) -> LemmaResidual:
    """Check (c): Eq. (32) along a sampled trajectory (e.g. from a simulator).

    Parameters
    ----------
    N
        Projection order.
    x
        Strictly increasing grid from 0 to 1, shape ``(n_x,)`` (non-uniform allowed).
    times
        Increasing sample times, shape ``(n_t,)``, ``n_t >= 3``.
    chi
        ``chi(x, t)`` samples, shape ``(n_t, n_x, 2)`` (Riemann coordinates, Eq. (15)).
    c, gamma_t
        The parameters of Eq. (18).
    chi0, chi1
        ``chi(0, t)``, ``chi(1, t)``, shape ``(n_t, 2)`` (e.g. boundary values a simulator
        keeps separately); default: the grid's end samples ``chi[:, 0]``, ``chi[:, -1]``.
    source
        Matrices to test (:data:`MATRIX_SOURCES`).
    quadrature
        Rule for ``X_k(t) = int chi L_k`` on the grid (Simpson: O(h^4) on smooth data).

    Returns
    -------
    LemmaResidual
        ``X``, ``dX/dt`` and the right-hand side per time (``.relative``: relative gap).

    ``dX/dt`` uses second-order central differences (:func:`numpy.gradient`), so the
    residual of a correct matrix set is ``O(dt^2 + h^4)``, and ``O(1)`` for a wrong one.
    """
    from scipy.integrate import simpson, trapezoid

    N = check_order(N)
    c = _check_real("c", c)
    gamma_t = _check_real("gamma_t", gamma_t, nonneg=True)
    xs = np.asarray(x, dtype=float)
    ts = np.asarray(times, dtype=float)
    ch = np.asarray(chi, dtype=float)
    if xs.ndim != 1 or xs.size < 3 or np.any(np.diff(xs) <= 0):
        raise ParameterError("x must be a strictly increasing 1-D grid with >= 3 points")
    if not (math.isclose(xs[0], 0.0, abs_tol=1e-14) and math.isclose(xs[-1], 1.0)):
        raise ParameterError("x must start at 0 and end at 1 (X_k integrates over [0, 1])")
    if ts.ndim != 1 or ts.size < 3 or np.any(np.diff(ts) <= 0):
        raise ParameterError("times must be strictly increasing with >= 3 samples")
    if ch.shape != (ts.size, xs.size, 2):
        want = (ts.size, xs.size, 2)
        raise ParameterError(f"chi must have shape (n_t, n_x, 2) = {want}, got {ch.shape}")
    if not np.all(np.isfinite(ch)):
        raise ParameterError("chi must be finite")
    c0 = ch[:, 0, :] if chi0 is None else np.asarray(chi0, dtype=float)
    c1 = ch[:, -1, :] if chi1 is None else np.asarray(chi1, dtype=float)
    for name, v in (("chi0", c0), ("chi1", c1)):
        if v.shape != (ts.size, 2):
            raise ParameterError(f"{name} must have shape (n_t, 2), got {v.shape}")
    if quadrature not in ("simpson", "trapezoid"):
        raise ParameterError(f"quadrature must be 'simpson' or 'trapezoid', got {quadrature!r}")
    rule = simpson if quadrature == "simpson" else trapezoid
    basis = shifted_legendre_all(N, xs)  # (N+1, n_x)
    integrand = basis[None, :, :, None] * ch[:, None, :, :]  # (n_t, N+1, n_x, 2)
    X = rule(integrand, x=xs, axis=2).reshape(ts.size, -1)  # (n_t, 2(N+1))
    dXdt = np.gradient(X, ts, axis=0, edge_order=2)
    mats = lemma_matrices_from(N, source, c, gamma_t)
    rhs = _rhs(mats, c0, c1, X)
    return LemmaResidual(times=ts, X=X, dXdt=dXdt, rhs=rhs)
