"""Corollary 1: the largest decay rate certified by the LMI.

The search works on the solver's optimal common margin ``t*(mu)`` (decreasing in ``mu``,
almost linear up to the limit): the certified limit is where ``t*`` falls to the margin
threshold.  A safeguarded regula falsi (Illinois) on ``t*(mu) - margin_tol`` brackets it in
about half the solves of a bisection; every step keeps a bracket ``[certified, not
certified]`` decided by the verdicts (the numpy-rechecked ones), never by the margin alone,
so the returned ``mu`` is certified exactly as the bisection's and within ``tol`` of it.
``method="bisection"`` keeps the plain bisection.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from .. import validate
from ..errors import ParameterError, ParameterTypeError
from ..limits import Limits
from ..lmi import DEFAULT_FORM
from ..operating import Gains, OperatingPoint, as_gains
from ..parameters import NormalizedParameters, normalize
from ._lmi import StabilityCertificate, Theorem1LMI

__all__ = ["DecayRateResult", "DecaySearch", "decay_rate", "MAX_SOLVES", "SEARCH_METHODS"]

#: Search methods of :func:`decay_rate`.
SEARCH_METHODS = ("secant", "bisection")

#: Upper bound on the number of LMI solves of one :func:`decay_rate` (doubling + bisection).
MAX_SOLVES = 200


@dataclass(frozen=True)
class DecaySearch:
    """How :func:`decay_rate` searches.

    Parameters
    ----------
    method
        ``"secant"`` (default): the bracket is grown by extrapolating the solver's margin
        ``t*(mu)`` through the last two certified rates and narrowed next to the
        extrapolated limit, with bisection steps as the safeguard; ``"bisection"``:
        doubling then bisection.  Both stop at a bracket ``[certified, not certified]`` of
        width ``<= tol`` decided by the (numpy-rechecked) verdicts.
    mu_start
        First trial rate above 0, ``> 0``.
    max_solves
        Bound on the number of LMI solves (every loop terminates).
    """

    method: str = "secant"
    mu_start: float = 1e-3
    max_solves: int = MAX_SOLVES

    def __post_init__(self) -> None:
        object.__setattr__(self, "method",
                           validate.choice("method", self.method, SEARCH_METHODS))
        object.__setattr__(self, "mu_start", validate.positive("mu_start", self.mu_start))
        object.__setattr__(self, "max_solves",
                           validate.integer("max_solves", self.max_solves, lo=2))


@dataclass(frozen=True)
class DecayRateResult:
    """Result of :func:`decay_rate`: largest certified ``mu`` (to ``tol``).

    ``delay_robust`` is ``False`` above the small-delay bound (the paper's Section IV-C):
    the rate is then certified for the delay-free model only.

    Attributes
    ----------
    mu : float
        Largest ``mu`` certified ``"feasible"`` (0.0 if even ``mu = 0`` is not).
    bracket : tuple of float
        ``(certified, not certified)`` ends of the final bracket.
    iterations : int
        Number of LMI solves (bracketing and search together).
    certified : bool
        ``True`` iff the LMI is feasible at the returned ``mu``.
    certificate : StabilityCertificate
        The certificate at the returned ``mu``.
    form, N
        LMI form (``"printed"`` or ``"rigorous"``) and Legendre order.
    delay_robust : bool
        As above.
    method : str
        The search (one of :data:`SEARCH_METHODS`).
    """

    mu: float  # largest mu certified "feasible" (0.0 if even mu = 0 is not)
    bracket: tuple[float, float]  # (certified, not certified)
    iterations: int  # number of solves
    certified: bool  # True iff the LMI is feasible at the returned mu
    certificate: StabilityCertificate  # at the returned mu
    form: str
    N: int
    delay_robust: bool = True
    method: str = "secant"

    @property
    def n_solves(self) -> int:
        """Number of LMI solves (the same as ``iterations``)."""
        return self.iterations


def _upper_cap(cap, params, kp: float) -> float:
    from ..parameters import mu_max as _mu_max

    if isinstance(cap, str):
        validate.choice("cap", cap, ("mu_max",))
        return _mu_max(Gains(kp=kp), params=params)
    return validate.in_range("cap", cap, 0.0, validate.RATE_MAX, lo_open=True)


#: Relative overshoot of the extrapolated limit while bracketing (a first "not certified"
#: end just above the limit makes the bracket tight).
_OVERSHOOT = 1e-2
#: Least growth of the trial rate per bracketing step (the bracketing terminates).
_GROWTH = 1.25
#: Most growth of the trial rate per bracketing step.
_REACH = 4.0
#: Extrapolated trials of one search at most; bisection after them.
_MAX_SECANT = 12


def _margin(cert: StabilityCertificate) -> float:
    """``t*(mu) - margin_tol`` of a certificate (NaN when the solver gave no margin)."""
    t = cert.t
    return t - cert.margin_tol if t is not None and math.isfinite(t) else math.nan


def _limit(prev: float, g_prev: float, lo: float, g_lo: float) -> float:
    """Where the margin through the last two certified rates reaches 0 (NaN if it does not
    decrease there).  Only certified rates are used: above the limit the solver's margin
    is pinned near 0 by the normalisation and carries no slope."""
    if all(math.isfinite(v) for v in (prev, g_prev, lo, g_lo)) and g_prev > g_lo > 0 \
            and lo > prev:
        return lo + g_lo * (lo - prev) / (g_prev - g_lo)
    return math.nan


def _trial(lo: float, hi: float | None, r: float, tol: float, mu_start: float,
           missed: bool) -> float:
    """The next rate to solve at, from the certified ``lo``, the not-certified ``hi`` (or
    ``None`` while bracketing) and the extrapolated limit ``r`` (NaN: none).

    Bracketing: ``r`` overshot by :data:`_OVERSHOOT` (between :data:`_GROWTH` and
    :data:`_REACH` times ``lo``: a margin flat at small rates extrapolates far), else
    doubling.  Inside a bracket: ``0.4 tol`` below ``r`` (a certified point there makes the
    next extrapolation sharp and leaves ``lo`` within ``tol`` of the limit), ``0.9 tol``
    from an end that ``r`` is within ``tol / 2`` of (the verdict then closes the bracket);
    after such a trial ``missed`` (not certified: the margin bends down and ``r``
    overshoots) ``4/5`` of the way from ``lo`` to ``r``, where the next extrapolation is
    sharper; without ``r`` the midpoint."""
    if hi is None:
        if lo == 0.0:
            return mu_start
        if math.isfinite(r) and r > lo:
            return min(_REACH * lo, max(_GROWTH * lo, r * (1.0 + _OVERSHOOT)))
        return 2.0 * lo
    if math.isfinite(r) and missed and r - lo > 2.0 * tol:
        return lo + 0.8 * min(r - lo, hi - lo)
    if math.isfinite(r) and lo < r < hi:
        if r - lo < 0.5 * tol:
            return lo + 0.9 * tol
        if hi - r < 0.5 * tol:
            return hi - 0.9 * tol
        return r - 0.4 * tol
    if lo == 0.0 and mu_start < 0.5 * hi:
        return mu_start  # a second certified rate to extrapolate from
    return 0.5 * (lo + hi)


def decay_rate(N: int, gains: Gains | OperatingPoint | None = None, *, tol: float = 1e-7,
               cap: float | str | None = None, form: str = DEFAULT_FORM,
               params: NormalizedParameters | None = None,
               search: DecaySearch | None = None,
               limits: Limits | None = None) -> DecayRateResult:
    """The largest ``mu`` certified by Corollary 1 (one compiled problem, bounded search).

    Parameters
    ----------
    N
        Projection order ``>= 0``.
    gains
        The PI gains (the paper's Eq. (9); :class:`~drilltutor.Gains` or an
        :class:`~drilltutor.OperatingPoint`; ``None``: the paper's), ``ki != 0``.
    tol
        Absolute width of the final bracket, ``> 0``.
    cap
        ``None`` (default): upper bracket found by growing the trial rate from ``mu_start``;
        ``"mu_max"``: search ``[0, mu_max]`` (the paper's Eq. (23)); a float: search
        ``[0, cap]``.
    form
        ``"rigorous"`` or ``"printed"`` (see :func:`stability`).
    params
        Normalised parameters (``None``: the paper's).
    search
        :class:`DecaySearch` (method, first trial rate, bound on the solves); ``None``: the
        default secant search.
    limits
        Resource limits for the LMI.

    Returns
    -------
    DecayRateResult
        ``iterations`` counts the LMI solves.
    """
    if params is None:
        params = normalize()
    tol = validate.positive("tol", tol)
    if search is None:
        search = DecaySearch()
    elif not isinstance(search, DecaySearch):
        raise ParameterTypeError("search must be a DecaySearch or None")
    mu_start, max_solves, method = search.mu_start, search.max_solves, search.method
    secant = method == "secant"
    kp, ki = as_gains(gains)
    lmi = Theorem1LMI(params, kp, ki, N, form, limits=limits)
    hi = None if cap is None else _upper_cap(cap, params, lmi.m.kp)
    iters = 0

    def ok(mu: float) -> tuple[bool, StabilityCertificate]:
        nonlocal iters
        if iters >= max_solves:
            raise ParameterError(f"decay_rate needed more than max_solves = {max_solves} "
                                 f"solves; raise max_solves or tol")
        iters += 1
        cert = lmi.solve(mu)
        return cert.feasible, cert

    def result(mu, bracket, certified, cert) -> DecayRateResult:
        return DecayRateResult(mu, bracket, iters, certified, cert, lmi.form, lmi.m.N,
                               cert.delay_robust, method)

    good0, cert_lo = ok(0.0)
    if not good0:
        return result(0.0, (0.0, 0.0), False, cert_lo)
    lo, g_lo, prev, g_prev = 0.0, _margin(cert_lo), math.nan, math.nan
    if hi is not None:
        g, c_ = ok(hi)
        if g:
            return result(hi, (hi, hi), True, c_)
    n_secant, missed = 0, False
    while hi is None or hi - lo > tol:  # bounded: max_solves
        use = secant and n_secant < _MAX_SECANT
        r = _limit(prev, g_prev, lo, g_lo) if use else math.nan
        x = _trial(lo, hi, r, tol, mu_start, missed)
        inside = hi is not None and math.isfinite(r) and lo < r < hi
        n_secant += inside
        if not math.isfinite(x):
            raise ParameterError("the certified decay rate is unbounded; give cap")
        g, c_ = ok(x)
        missed = inside and not g and not missed
        if g:
            prev, g_prev = lo, g_lo
            lo, g_lo, cert_lo = x, _margin(c_), c_
        else:
            hi = x
    return result(lo, (lo, hi), True, cert_lo)
