"""Input checks and the size estimate of the package's LMIs.

Gains, orders and rates of any real type (``numpy.float32``, ``numpy.int64``, ...) are
accepted through :mod:`drilltutor.validate`; an LMI whose memory or time would exceed the
machine class is refused *before* cvxpy builds it (:func:`check_size`).
"""

from __future__ import annotations

from .. import validate
from ..errors import ParameterError
from ..limits import Limits, check

__all__ = ["order", "rate", "lmi_estimate", "check_size", "N_MAX"]

#: Largest projection order any LMI accepts: its matrices alone take (2 N)^2 floats each (at
#: N = 10**12 a MemoryError, not a refusal); the time estimate refuses far smaller ones.
N_MAX = 2000

# Calibration of :func:`lmi_estimate` on the reference machine (one core, Clarabel through
# cvxpy): Theorem 1 builds and solves in 0.27 s at N = 5 (n_xi = 16), 1.0 s at N = 10 and
# 8.8 s at N = 20 (n_xi = 46): about the fourth power of the block size.
_T_REF, _N_REF, _POWER = 0.27, 16.0, 4.0


def _gain_pair(kp, ki, *, need_equilibrium: bool = True) -> tuple[float, float]:
    """Validated PI gains of the paper's Eq. (9): ``kp >= 0`` finite, ``ki`` finite.

    Private (issue 19): the engines' check of the two numbers unpacked from a
    :class:`~drilltutor.Gains`; the public functions take the ``Gains`` itself.

    Parameters
    ----------
    kp, ki
        Any real numbers.
    need_equilibrium
        Require ``ki != 0`` (the equilibrium of the paper's Lemma 1 needs it).

    Returns
    -------
    tuple of float
    """
    kp = validate.in_range("kp", kp, 0.0, validate.KP_MAX)
    ki = validate.in_range("ki", ki, -validate.KI_MAX, validate.KI_MAX)
    if need_equilibrium and ki == 0.0:
        raise ParameterError("ki must be nonzero: the equilibrium of Lemma 1 needs ki != 0")
    return kp, ki


def order(N) -> int:
    """A projection order ``N >= 0`` of any integral type.

    Parameters
    ----------
    N
        Projection order ``>= 0``.

    Returns
    -------
    int
    """
    return validate.integer("N", N, lo=0, hi=N_MAX)


def rate(name: str, value) -> float:
    """A decay rate (or ``tau0``) ``>= 0`` of any real type.

    Parameters
    ----------
    name
        Parameter name used in the error message.
    value
        The value to check.

    Returns
    -------
    float
    """
    return validate.in_range(name, value, 0.0, validate.RATE_MAX)


def lmi_estimate(n: int, n_blocks: int = 1) -> tuple[float, float]:
    """Memory [bytes] and time [s] of one LMI whose largest block is ``n x n``.

    Parameters
    ----------
    n
        Size of the largest LMI block (``n_xi`` for Theorem 1, ``n_xi + 2`` for Theorem 2).
    n_blocks
        Number of blocks of that size (one per region of the S-procedure).

    Returns
    -------
    (memory_bytes, seconds)
        The Newton system of the interior-point method is dense in the ``~n^2 / 2`` free
        entries of ``P_N``: ``8 (n^2 / 2)^2`` bytes, plus the canonicalised constraint data
        (``n^2`` rows of up to ``n^2 / 2`` coefficients); time scales like ``n^4``
        (measured for N = 5 .. 20).
    """
    n_var = 0.5 * n * n
    memory = 8.0 * n_var**2 + 16.0 * n_blocks * n * n * n_var
    seconds = _T_REF * n_blocks * (n / _N_REF) ** _POWER
    return memory, seconds


def check_size(what: str, n: int, n_blocks: int = 1, limits: Limits | None = None,
               count: int = 1) -> None:
    """Refuse an LMI beyond the limits (one line with the estimate and the limit).

    Parameters
    ----------
    what
        Name of the problem, e.g. ``"Theorem 1 LMI (N = 1000)"``.
    n, n_blocks
        See :func:`lmi_estimate`.
    limits
        ``drilltutor.limits.Limits`` (default: ``DEFAULT_LIMITS``).
    count
        Solves of that size the whole call makes (a map: its cells); the time estimate is
        their sum, the memory that of one (they run one after the other in a process).

    Returns
    -------
    None (raises ``ResourceLimitError`` beyond the limits).
    """
    memory, seconds = lmi_estimate(n, n_blocks)
    count = max(int(count), 1)
    if count > 1:
        what = f"{what} x {count} solves"
    check(what, memory_bytes=memory, seconds=seconds * count, limits=limits,
          hint="lower N" + (" or the grid" if count > 1 else "")
          + " (or pass larger drilltutor.limits.Limits)")
