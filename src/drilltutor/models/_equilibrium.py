"""The grid, the time step and the equilibrium of the paper's Lemma 1."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .. import validate
from ..errors import ParameterError
from ..friction import FrictionLaw
from ..operating import OperatingPoint, as_point
from ..parameters import NormalizedParameters, as_normalized

__all__ = ["MIN_CELLS", "TorsionalModel", "grid", "time_step", "Equilibrium", "equilibrium"]

#: Fewest space cells a scheme accepts (two cells: one interior node).
MIN_CELLS = 2


def check_cells(cells: object) -> int:
    """``cells`` as an ``int >= MIN_CELLS`` (any integer type)."""
    return validate.integer("cells", cells, lo=MIN_CELLS)


@dataclass(frozen=True)
class TorsionalModel:
    """The distributed torsional loop: the paper's Eq. (6) closed by the PI of Eq. (9).

    Parameters
    ----------
    params
        Normalised parameters (the paper's Table III; default :func:`drilltutor.normalize`).
    linear
        ``True``: the linearised torque ``T = c_b theta + T0`` (the paper's Eq. (10));
        ``False``: the nonlinear friction of Eq. (2), the loop of Eq. (25).
    """

    params: NormalizedParameters | None = None
    linear: bool = False
    friction: FrictionLaw = field(init=False, repr=False, compare=False)

    def __post_init__(self) -> None:
        object.__setattr__(self, "params", as_normalized(self.params))
        if not isinstance(self.linear, (bool, np.bool_)):
            raise ParameterError(f"linear must be True or False, got {self.linear!r}")
        object.__setattr__(self, "linear", bool(self.linear))
        object.__setattr__(self, "friction", FrictionLaw(self.params.friction))

    @property
    def p(self) -> NormalizedParameters:
        """The normalised parameters (never ``None``)."""
        assert self.params is not None
        return self.params


def grid(cells: int) -> NDArray[np.float64]:
    """Nodes ``x_j = j / cells``, ``j = 0..cells``, of the unit pipe.

    Parameters
    ----------
    cells
        Number of cells (``>= 2``).

    Returns
    -------
    numpy.ndarray
        The ``cells + 1`` nodes.
    """
    return np.linspace(0.0, 1.0, check_cells(cells) + 1)


def time_step(cells: int, *, params: NormalizedParameters | None = None) -> float:
    """The step ``dt = dx / c = 1 / (c cells)`` of the second-order scheme.

    Parameters
    ----------
    cells
        Number of cells.
    params
        Normalised parameters (``None``: the paper's).

    Returns
    -------
    float
        The step on which transport along the characteristics is exact.
    """
    return 1.0 / (as_normalized(params).c * check_cells(cells))


@dataclass(frozen=True)
class Equilibrium:
    """The equilibrium ``X_inf`` of the paper's Lemma 1.

    ``phi_x^inf(x) = slope (x - 1) + phi_x1`` with ``slope = gamma_t Omega0 / c^2`` and
    ``phi_x1 = -alpha2 (c_b Omega0 + T0) / alpha1`` (the printed
    ``-c_b Omega0 / (alpha1 I_B) - alpha2 T0 / alpha1`` since ``alpha2 = 1 / I_B``);
    ``phi_t^inf = z1^inf = Omega0``; ``z2^inf = (phi_x^inf(0) - g Omega0) / ki``.

    Attributes
    ----------
    omega0 : float
        Target speed ``Omega0`` [rad/s].
    T0 : float
        Friction torque ``T_nl(Omega0)`` [N m].
    c : float
        Normalised torsional wave speed.
    slope, phi_x1, z1, z2 : float
        The constants above (``z1 = Omega0``).
    """

    omega0: float
    T0: float
    c: float
    slope: float
    phi_x1: float
    z1: float
    z2: float

    def phi_x(self, x: ArrayLike) -> NDArray[np.float64]:
        """``phi_x^inf(x)``.

        Parameters
        ----------
        x
            Points of the pipe where the (affine) strain is evaluated.

        Returns
        -------
        numpy.ndarray
            ``phi_x^inf`` at ``x``.
        """
        return self.slope * (np.asarray(x, dtype=float) - 1.0) + self.phi_x1

    def phi(self, x: ArrayLike) -> NDArray[np.float64]:
        """``int_0^x phi_x^inf(s) ds``.

        Parameters
        ----------
        x
            Upper limits of the integral, on the pipe ``[0, 1]``.

        Returns
        -------
        numpy.ndarray
            The angle profile ``Phi(x)`` at ``x``.
        """
        x = np.asarray(x, dtype=float)
        return self.slope * (0.5 * x**2 - x) + self.phi_x1 * x

    def chi(self, x: ArrayLike) -> NDArray[np.float64]:
        """Riemann coordinates of ``X_inf``.

        Parameters
        ----------
        x
            Points of the pipe.

        Returns
        -------
        numpy.ndarray
            ``(chi1, chi2)``, shape ``x.shape + (2,)``.
        """
        px = self.phi_x(x)
        return np.stack([self.omega0 + self.c * px, self.omega0 - self.c * px], axis=-1)


def equilibrium(
    point: OperatingPoint | None = None, *, params: NormalizedParameters | None = None
) -> Equilibrium:
    """``X_inf`` of the paper's Lemma 1 (needs ``ki != 0``; independent of ``kp``).

    Parameters
    ----------
    point
        Operating point (default the paper's).
    params
        Normalised parameters (``None``: the paper's).

    Returns
    -------
    Equilibrium
        With ``T0 = T_nl(Omega0)``, the torque of the linearised loop; the same point is an
        equilibrium of the nonlinear loop for ``Omega0 != 0``.
    """
    p = as_normalized(params)
    pt = as_point(point)
    if pt.ki == 0.0:
        raise ParameterError("ki must be nonzero: the paper's Lemma 1 needs ki != 0")
    T0 = FrictionLaw(p.friction).T0(pt.omega0)
    c = p.c
    slope = p.gamma_t * pt.omega0 / c**2
    phi_x1 = -p.alpha2 * (p.c_b * pt.omega0 + T0) / p.alpha1
    phi_x0 = phi_x1 - slope
    return Equilibrium(
        omega0=pt.omega0,
        T0=T0,
        c=c,
        slope=slope,
        phi_x1=phi_x1,
        z1=pt.omega0,
        z2=(phi_x0 - p.g * pt.omega0) / pt.ki,
    )
