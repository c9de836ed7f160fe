"""The one home of drilltutor's exceptions.

Every error the library raises on bad input is a :class:`ParameterError` (a ``ValueError``)
or a :class:`ParameterTypeError` (a ``TypeError``): one line naming the parameter and the
allowed range.  Work refused before it starts because it would exceed this machine class
raises :class:`ResourceLimitError`.  A simulation that leaves its stated bound does not
raise: its result is marked diverged.  The command line turns any of these into one line on
stderr and exit code 2.
"""

from __future__ import annotations

__all__ = [
    "DrilltutorError",
    "ParameterError",
    "ParameterTypeError",
    "ResourceLimitError",
    "SolverError",
    "AssumptionError",
]


class DrilltutorError(Exception):
    """Base class of every exception drilltutor raises on purpose."""


class ParameterError(DrilltutorError, ValueError):
    """A parameter has a value outside its allowed range (the message names both)."""


class ParameterTypeError(DrilltutorError, TypeError):
    """A parameter has the wrong type (the message names the parameter and the type wanted)."""


class ResourceLimitError(DrilltutorError, ValueError):
    """The work asked for would exceed the memory or time limit (message: estimate and limit).

    A library user can raise the limit explicitly (see :mod:`drilltutor.limits`).
    """


class SolverError(DrilltutorError, RuntimeError):
    """The SDP solver failed in a way that is not a verdict (for example not installed)."""


class AssumptionError(ParameterError):
    """The data lie outside the assumptions of the proof a method relies on (for example a
    certificate that uses the facts of a decreasing, convex friction law asked for a law
    that increases); the message names the assumption and a method that still applies."""
