"""Initial data of the distributed loop, as objects.

A *kind* (:class:`Rest`, :class:`AtEquilibrium`, :class:`Perturbed`, :class:`EnergyTest`)
names the data of one of the paper's figures and builds, for a given operating point, the
concrete :class:`InitialCondition` (profiles on the pipe and the bit/integrator state).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .. import validate
from ..errors import ParameterError, ParameterTypeError
from ..operating import OperatingPoint, as_point
from ..parameters import NormalizedParameters
from ._equilibrium import equilibrium

__all__ = [
    "IC_KINDS",
    "InitialCondition",
    "Rest",
    "AtEquilibrium",
    "Perturbed",
    "EnergyTest",
    "ic_rest",
    "ic_equilibrium",
    "ic_perturbed",
    "ic_energy",
    "ic_from_angle",
    "initial_condition",
]

IC_KINDS: tuple[str, ...] = ("rest", "equilibrium", "perturbed", "energy")

Profile = Callable[[NDArray[np.float64]], ArrayLike] | ArrayLike


@dataclass(frozen=True, eq=False)
class InitialCondition:
    """Initial data ``(phi_x(x, 0), phi_t(x, 0), Z(0))``.

    Parameters
    ----------
    phi_x, phi_t
        The derivative of ``phi^0`` and ``phi^1``: each a callable of the grid ``x`` or an
        array with one value per node (``cells + 1``), or a constant.
    z
        ``(z1(0), z2(0))``.
    name
        A label.
    """

    phi_x: Profile
    phi_t: Profile
    z: tuple[float, float]
    name: str = "custom"

    def build(self, params: NormalizedParameters, point: OperatingPoint) -> InitialCondition:
        """Itself (an initial condition is its own kind).

        Parameters
        ----------
        params, point
            Ignored: these data are already concrete.

        Returns
        -------
        InitialCondition
            ``self``.
        """
        return self

    def on_grid(self, x: NDArray[np.float64]) -> tuple[NDArray, NDArray, NDArray]:
        """Evaluate on the nodes ``x``; validates shapes, realness and finiteness.

        Parameters
        ----------
        x
            The grid.

        Returns
        -------
        tuple of numpy.ndarray
            ``(phi_x, phi_t, z)`` on the nodes.
        """
        out = []
        for label, prof in (("phi_x", self.phi_x), ("phi_t", self.phi_t)):
            v = prof(x) if callable(prof) else prof
            v = validate.real_array(f"initial condition {label}", v, allow_nonfinite=True)
            if v.ndim == 0:
                v = np.full(x.shape, float(v))
            if v.shape != x.shape:
                raise ParameterError(
                    f"initial condition {label} must have one value per node, shape "
                    f"{x.shape}, got {v.shape}"
                )
            if not np.all(np.isfinite(v)):
                raise ParameterError(f"initial condition {label} must be finite")
            out.append(v)
        z = validate.real_array("initial condition z", self.z, allow_nonfinite=True)
        if z.shape != (2,):
            raise ParameterError(f"initial condition z must be (z1, z2), shape (2,), got {z.shape}")
        if not np.all(np.isfinite(z)):
            raise ParameterError("initial condition z must be finite")
        return out[0], out[1], z


@dataclass(frozen=True)
class Rest:
    """All zero: ``phi^0 = 0``, ``phi^1 = 0``, ``Z(0) = 0`` (the paper's Fig. 7a data)."""

    needs_equilibrium = False

    def build(self, params: NormalizedParameters, point: OperatingPoint) -> InitialCondition:
        """The concrete data (independent of the point).

        Parameters
        ----------
        params, point
            Unused: the data are zero at every operating point.

        Returns
        -------
        InitialCondition
            All zero, named ``"rest"``.
        """
        return InitialCondition(phi_x=0.0, phi_t=0.0, z=(0.0, 0.0), name="rest")


@dataclass(frozen=True)
class AtEquilibrium:
    """Start exactly at ``X_inf`` of the paper's Lemma 1."""

    needs_equilibrium = True

    def build(self, params: NormalizedParameters, point: OperatingPoint) -> InitialCondition:
        """The equilibrium data of ``point``.

        Parameters
        ----------
        params, point
            Parameters and operating point of the equilibrium ``X_inf`` (Lemma 1).

        Returns
        -------
        InitialCondition
            ``X_inf`` itself, named ``"equilibrium"``.
        """
        eq = equilibrium(point, params=params)
        return InitialCondition(
            phi_x=eq.phi_x, phi_t=eq.omega0, z=(eq.z1, eq.z2), name="equilibrium"
        )


@dataclass(frozen=True)
class Perturbed:
    """The paper's perturbed equilibrium (Figs. 6 and 7c): ``phi^0 = (1 + A sin x) Phi``.

    ``Phi = int_0^x phi_x^inf``, ``phi^1 = Omega0``, ``Z(0) = Z_inf``, hence
    ``phi_x(x, 0) = A cos(x) Phi(x) + (1 + A sin x) phi_x^inf(x)``.  Meets both boundary
    conditions.

    Parameters
    ----------
    amplitude
        ``A`` (finite).
    """

    amplitude: float = 0.1
    needs_equilibrium = True

    def __post_init__(self) -> None:
        object.__setattr__(self, "amplitude", validate.finite("amplitude", self.amplitude))

    def build(self, params: NormalizedParameters, point: OperatingPoint) -> InitialCondition:
        """The perturbed equilibrium of ``point``.

        Parameters
        ----------
        params, point
            Parameters and operating point whose equilibrium is perturbed.

        Returns
        -------
        InitialCondition
            The perturbed profiles, named ``"perturbed"``.
        """
        eq = equilibrium(point, params=params)
        amp = self.amplitude

        def phi_x(x):
            return amp * np.cos(x) * eq.phi(x) + (1.0 + amp * np.sin(x)) * eq.phi_x(x)

        return InitialCondition(phi_x=phi_x, phi_t=eq.omega0, z=(eq.z1, eq.z2), name="perturbed")


@dataclass(frozen=True)
class EnergyTest:
    """The data of the paper's energy figure (Fig. 5).

    ``phi^0 = 4 (int_0^x phi_x^inf + 0.1 cos 2x)``, ``phi^1 = 2 Omega0``, ``Z(0) = 2 Z_inf``
    (violates the top boundary condition).
    """

    needs_equilibrium = True

    def build(self, params: NormalizedParameters, point: OperatingPoint) -> InitialCondition:
        """The energy-test data of ``point``.

        Parameters
        ----------
        params, point
            Parameters and operating point whose equilibrium Fig. 5 scales.

        Returns
        -------
        InitialCondition
            The data of Fig. 5, named ``"energy"``.
        """
        eq = equilibrium(point, params=params)

        def phi_x(x):
            return 4.0 * (eq.phi_x(x) - 0.2 * np.sin(2.0 * np.asarray(x, dtype=float)))

        return InitialCondition(
            phi_x=phi_x, phi_t=2.0 * eq.omega0, z=(2.0 * eq.z1, 2.0 * eq.z2), name="energy"
        )


InitialKind = InitialCondition | Rest | AtEquilibrium | Perturbed | EnergyTest


def as_kind(ic: object, amplitude: float = 0.1) -> InitialKind:
    """A kind object from a name of :data:`IC_KINDS` or a kind/initial condition."""
    if isinstance(ic, (InitialCondition, Rest, AtEquilibrium, Perturbed, EnergyTest)):
        return ic
    if isinstance(ic, str):
        if ic == "rest":
            return Rest()
        if ic == "equilibrium":
            return AtEquilibrium()
        if ic == "perturbed":
            return Perturbed(amplitude)
        if ic == "energy":
            return EnergyTest()
        raise ParameterError(f"ic must be one of {IC_KINDS} or an InitialCondition, got {ic!r}")
    raise ParameterTypeError(
        f"ic must be a name of {IC_KINDS}, an initial-condition kind or an InitialCondition, "
        f"got {type(ic).__name__}"
    )


def ic_rest() -> InitialCondition:
    """All-zero data (see :class:`Rest`).

    Returns
    -------
    InitialCondition
        The data, zero everywhere.
    """
    return Rest().build(None, as_point(None))  # type: ignore[arg-type]


def ic_equilibrium(
    point: OperatingPoint | None = None, *, params: NormalizedParameters | None = None
) -> InitialCondition:
    """Start at ``X_inf`` (see :class:`AtEquilibrium`).

    Parameters
    ----------
    point, params
        Operating point and normalised parameters (``None``: the paper's).

    Returns
    -------
    InitialCondition
        As :meth:`AtEquilibrium.build`.
    """
    return AtEquilibrium().build(params, as_point(point))  # type: ignore[arg-type]


def ic_perturbed(
    point: OperatingPoint | None = None,
    amplitude: float = 0.1,
    *,
    params: NormalizedParameters | None = None,
) -> InitialCondition:
    """The perturbed equilibrium of the paper's Figs. 6 and 7c (see :class:`Perturbed`).

    Parameters
    ----------
    point, params
        As in :func:`ic_equilibrium`; this point's equilibrium is perturbed.
    amplitude
        ``A`` of ``(1 + A sin x)``.

    Returns
    -------
    InitialCondition
        The perturbed data.
    """
    return Perturbed(amplitude).build(params, as_point(point))  # type: ignore[arg-type]


def ic_energy(
    point: OperatingPoint | None = None, *, params: NormalizedParameters | None = None
) -> InitialCondition:
    """The data of the paper's Fig. 5 (see :class:`EnergyTest`).

    Parameters
    ----------
    point, params
        As in :func:`ic_equilibrium` (the equilibrium the data scale).

    Returns
    -------
    InitialCondition
        The data of Fig. 5.
    """
    return EnergyTest().build(params, as_point(point))  # type: ignore[arg-type]


def ic_from_angle(
    x: ArrayLike, phi0: ArrayLike, phi1: ArrayLike, z: tuple[float, float]
) -> InitialCondition:
    """Initial data from a sampled angle ``phi^0`` (second-order differences).

    Parameters
    ----------
    x
        The 1-D sample grid (>= 3 nodes).
    phi0, phi1
        ``phi(x, 0)`` on ``x`` and ``phi_t(x, 0)`` (array or constant).
    z
        ``(z1(0), z2(0))``.

    Returns
    -------
    InitialCondition
        The data, ``phi_x`` from second-order differences of ``phi0``.
    """
    x = validate.real_array("x", x)
    phi0 = validate.real_array("phi0", phi0)
    if x.ndim != 1 or phi0.shape != x.shape or x.size < 3:
        raise ParameterError("phi0 must be sampled on a 1-D grid x with >= 3 nodes")
    return InitialCondition(
        phi_x=np.gradient(phi0, x, edge_order=2), phi_t=phi1, z=tuple(z), name="custom"
    )


def initial_condition(
    point: OperatingPoint | None, kind: str, *,
    params: NormalizedParameters | None = None, amplitude: float = 0.1,
) -> InitialCondition:
    """One of :data:`IC_KINDS` by name, built for ``point``.

    Parameters
    ----------
    point, params
        As in :func:`ic_equilibrium` (the ``"rest"`` kind ignores them).
    kind
        ``"rest"``, ``"equilibrium"``, ``"perturbed"`` or ``"energy"``.
    amplitude
        ``A`` of ``"perturbed"`` (ignored by the other kinds).

    Returns
    -------
    InitialCondition
        The data of that kind.
    """
    from ..parameters import as_normalized

    return as_kind(validate.choice("ic", kind, IC_KINDS), amplitude).build(
        as_normalized(params), as_point(point)
    )
