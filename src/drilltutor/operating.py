"""Operating points of the PI-controlled drilling pipe.

An operating point is what the paper varies: the reference speed ``Omega0`` of the top drive
(the paper's Eq. (4)) and the PI gains ``kp``, ``ki`` of the controller (the paper's Eq. (3)).
The paper's own point, used for every table and figure it prints unless a sweep says
otherwise, is :data:`PAPER_POINT`.  Everything that used to take ``omega0=5, kp=1e-3, ki=10``
as loose keywords takes an :class:`OperatingPoint` instead.

The calling convention (one for every public analysis function)
----------------------------------------------------------------
1. ``N`` (the Legendre order) comes first, where the function has one.
2. Then the operating point, as one object: an :class:`OperatingPoint` for a function that needs
   the set point ``Omega0`` (a simulation, Theorem 2, the equilibrium), or :class:`Gains` for a
   function that needs only the PI gains (Theorem 1, the exact spectrum, the critical speed,
   ``mu_max``).  Wherever gains are asked for, an :class:`OperatingPoint` is accepted too (it
   has them; its ``omega0`` is then ignored); ``None`` means the paper's
   (:data:`PAPER_POINT`, :data:`PAPER_GAINS`).
3. The function's own data (a grid of gains, the Laplace variable ``s``, a frequency grid)
   follows, positionally.
4. Everything else is keyword only: the parameters (``params=``, ``lp=``, ``friction=``), the
   options (``options=``, ``form=``, ``mu=``, ...), ``executor=``, ``limits=``.

No public function takes ``params`` positionally or ``kp, ki`` as two loose floats; the
exercise checkers follow the same rule with the student's answer first
(``check_x(answer, *, N=..., gains=..., params=...)``).  ``tests/test_convention.py`` checks
this on every public signature.  Examples::

    stability(3, Gains(1e-3, 10), form="printed")
    rightmost_roots(PAPER_POINT, params=p)          # a point is accepted as its gains
    practical_bound(5, OperatingPoint(omega0=10), options=PAPER)
    mu_max(Gains(kp=3e-3))
"""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass, replace
from typing import Any

from . import validate

__all__ = ["Gains", "OperatingPoint", "PAPER_GAINS", "PAPER_POINT", "as_gains", "as_point"]


@dataclass(frozen=True)
class Gains:
    """The PI gains of the controller, without a set point.

    The argument of every function that needs only the gains (Theorem 1, the exact spectrum,
    the critical speed); an :class:`OperatingPoint` is accepted wherever a ``Gains`` is.
    ``kp, ki = gains`` unpacks it.

    Parameters
    ----------
    kp
        Proportional gain ``kp >= 0`` (normalised units of the paper's Eq. (3)).
    ki
        Integral gain ``ki`` (finite).
    """

    kp: float = 1e-3
    ki: float = 10.0

    def __post_init__(self) -> None:
        object.__setattr__(self, "kp", validate.nonnegative("kp", self.kp))
        object.__setattr__(self, "ki", validate.finite("ki", self.ki))

    def __iter__(self) -> Iterator[float]:
        return iter((self.kp, self.ki))

    def replace(self, **changes: Any) -> Gains:
        """A copy with ``kp`` and/or ``ki`` changed (validated again)."""
        return replace(self, **changes)

    def at(self, omega0: float) -> OperatingPoint:
        """The operating point with these gains and the reference speed ``omega0``."""
        return OperatingPoint(omega0=omega0, kp=self.kp, ki=self.ki)

    def as_dict(self) -> dict[str, float]:
        """``{"kp": ..., "ki": ...}``."""
        return {"kp": self.kp, "ki": self.ki}


@dataclass(frozen=True)
class OperatingPoint:
    """Reference speed and PI gains.

    Parameters
    ----------
    omega0
        Reference angular speed ``Omega0`` of the top drive [rad/s], finite.
    kp
        Proportional gain ``kp >= 0`` (normalised units of the paper's Eq. (3)).
    ki
        Integral gain ``ki`` (finite; the equilibrium of the paper's Lemma 1 needs ``ki != 0``,
        which the functions that need it check).
    """

    omega0: float = 5.0
    kp: float = 1e-3
    ki: float = 10.0

    def __post_init__(self) -> None:
        object.__setattr__(self, "omega0", validate.finite("omega0", self.omega0))
        object.__setattr__(self, "kp", validate.nonnegative("kp", self.kp))
        object.__setattr__(self, "ki", validate.finite("ki", self.ki))

    def replace(self, **changes: Any) -> OperatingPoint:
        """A copy with some of ``omega0``, ``kp``, ``ki`` changed (validated again)."""
        return replace(self, **changes)

    @property
    def gains(self) -> Gains:
        """The PI gains :class:`Gains` ``(kp, ki)`` (``kp, ki = point.gains`` unpacks them)."""
        return Gains(self.kp, self.ki)

    def as_dict(self) -> dict[str, float]:
        """``{"omega0": ..., "kp": ..., "ki": ...}``."""
        return {"omega0": self.omega0, "kp": self.kp, "ki": self.ki}


#: The paper's operating point: ``Omega0 = 5 rad/s``, ``kp = 1e-3``, ``ki = 10``.
PAPER_POINT = OperatingPoint()

#: The paper's PI gains: ``kp = 1e-3``, ``ki = 10``.
PAPER_GAINS = Gains()


def as_point(point: OperatingPoint | None) -> OperatingPoint:
    """``point``, or :data:`PAPER_POINT` for ``None``; ``ParameterTypeError`` otherwise.

    Parameters
    ----------
    point : OperatingPoint or None
        An operating point, or ``None`` for the paper's.

    Returns
    -------
    OperatingPoint
        ``point``, or :data:`PAPER_POINT`.
    """
    if point is None:
        return PAPER_POINT
    if not isinstance(point, OperatingPoint):
        from .errors import ParameterTypeError

        raise ParameterTypeError(
            f"point must be an OperatingPoint, got {type(point).__name__}"
        )
    return point


def as_gains(gains: Gains | OperatingPoint | None) -> Gains:
    """``gains`` as :class:`Gains`: a point's gains, :data:`PAPER_GAINS` for ``None``.

    Parameters
    ----------
    gains : Gains, OperatingPoint or None
        The PI gains, an operating point (its gains are taken), or ``None`` for the paper's.

    Returns
    -------
    Gains
        The gains; ``ParameterTypeError`` for anything else (two loose floats, a tuple).
    """
    if gains is None:
        return PAPER_GAINS
    if isinstance(gains, Gains):
        return gains
    if isinstance(gains, OperatingPoint):
        return gains.gains
    from .errors import ParameterTypeError

    raise ParameterTypeError(
        f"gains must be Gains(kp, ki) or an OperatingPoint, got {type(gains).__name__}"
    )
