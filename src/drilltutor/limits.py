"""Limits on the work a single call may start, and the estimates checked against them.

Before a simulation, an LMI or a sweep allocates, it estimates its memory and time and calls
:func:`check`, which raises :class:`~drilltutor.errors.ResourceLimitError` with one line that
states the estimate and the limit.  The defaults fit the machine class this package is tested
on (2 cores, 24 GiB); a library user raises them explicitly by passing a :class:`Limits`::

    from drilltutor.limits import Limits
    big = Limits(memory_bytes=64 * 2**30, seconds=24 * 3600)
"""

from __future__ import annotations

from dataclasses import dataclass

from . import validate
from .errors import ResourceLimitError

__all__ = ["Limits", "DEFAULT_LIMITS", "check", "as_limits", "check_sweep"]


@dataclass(frozen=True)
class Limits:
    """Largest memory [bytes] and wall time [s] one call may plan to use.

    Attributes
    ----------
    memory_bytes : float
        Memory budget [bytes] (``> 0``; default 8 GiB).
    seconds : float
        Wall-time budget [s] (``> 0``; default 30 min).
    """

    memory_bytes: float = 8 * 2**30
    seconds: float = 1800.0

    def __post_init__(self) -> None:
        object.__setattr__(
            self, "memory_bytes", validate.positive("memory_bytes", self.memory_bytes)
        )
        object.__setattr__(self, "seconds", validate.positive("seconds", self.seconds))


DEFAULT_LIMITS = Limits()


def as_limits(limits: Limits | None) -> Limits:
    """``limits`` or :data:`DEFAULT_LIMITS`.

    Parameters
    ----------
    limits : Limits or None
        Explicit limits, or ``None`` for the defaults.

    Returns
    -------
    Limits
        ``limits``, or :data:`DEFAULT_LIMITS`.

    Raises
    ------
    ParameterTypeError
        When ``limits`` is neither ``None`` nor a :class:`Limits`.
    """
    if limits is None:
        return DEFAULT_LIMITS
    if not isinstance(limits, Limits):
        from .errors import ParameterTypeError

        raise ParameterTypeError(
            f"limits must be a drilltutor.limits.Limits or None, got {type(limits).__name__}")
    return limits


def _bytes(n: float) -> str:
    for unit in ("B", "KiB", "MiB", "GiB", "TiB", "PiB"):
        if abs(n) < 1024 or unit == "PiB":
            return f"{n:.3g} {unit}"
        n /= 1024
    return f"{n:.3g} PiB"  # pragma: no cover


def _seconds(s: float) -> str:
    if s < 120:
        return f"{s:.3g} s"
    if s < 7200:
        return f"{s / 60:.3g} min"
    return f"{s / 3600:.3g} h"


def check(
    what: str,
    *,
    memory_bytes: float = 0.0,
    seconds: float = 0.0,
    limits: Limits | None = None,
    hint: str = "",
) -> None:
    """Raise ``ResourceLimitError`` when an estimate exceeds its limit.

    Parameters
    ----------
    what
        What is being estimated, e.g. ``"simulate (cells=1000000, t_end=100)"``.
    memory_bytes, seconds
        The estimates.
    limits
        The limits (default :data:`DEFAULT_LIMITS`).
    hint
        Appended to the message, e.g. which parameter to lower.
    """
    lim = as_limits(limits)
    tail = f"; {hint}" if hint else ""
    if memory_bytes > lim.memory_bytes:
        raise ResourceLimitError(
            f"{what} would need about {_bytes(memory_bytes)} of memory, "
            f"over the limit of {_bytes(lim.memory_bytes)}{tail}"
        )
    if seconds > lim.seconds:
        raise ResourceLimitError(
            f"{what} would take about {_seconds(seconds)}, "
            f"over the limit of {_seconds(lim.seconds)}{tail}"
        )


def check_sweep(
    what: str,
    count: int,
    *,
    seconds_each: float,
    memory_bytes: float = 0.0,
    limits: Limits | None = None,
    hint: str = "",
) -> None:
    """Refuse a sweep of ``count`` jobs as a whole, before its first job.

    A sweep's jobs run one after the other in a process (or a few at a time on workers: the
    estimate is the serial time, the limit a budget of work, not of waiting), so its time is
    the sum of its jobs' and its memory the largest job's.

    Parameters
    ----------
    what
        The sweep, e.g. ``"critical_map (20 x 30 cells)"``.
    count
        Its jobs.
    seconds_each
        The estimated time of one job [s].
    memory_bytes
        The estimated memory of the largest job [bytes].
    limits
        The limits (default :data:`DEFAULT_LIMITS`).
    hint
        Appended to the message, e.g. which parameter to lower.
    """
    check(f"{what}: {int(count)} jobs", memory_bytes=memory_bytes,
          seconds=float(count) * float(seconds_each), limits=limits, hint=hint)
