"""The axial cascade: the paper's Eq. (3) axial wave driven by the torsional run's torque.

The same discretisation as :mod:`.filippov` (exact transport, trapezoid damping, Heun at the
bit) on the axial grid ``dt = 1 / (c_a cells)``, driven by ``T(z1(t)) = c_b z1 + F``
interpolated from a torsional :class:`SimulationResult`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .. import validate
from ..errors import ParameterTypeError
from ..limits import Limits, check
from ..parameters import NormalizedParameters, as_normalized
from ._equilibrium import check_cells
from ._initial import InitialCondition
from ._result import SimulationResult
from .filippov import transport

__all__ = ["AxialResult", "axial_steady_speed", "simulate_axial"]


@dataclass(frozen=True, eq=False)
class AxialResult:
    """The axial subsystem driven by the torque of a torsional run.

    ``y1 = psi_t(1, t)`` (bit axial speed), ``psi_t0 = psi_t(0, t)``, ``torque`` the forcing
    ``T(z1(t)) = c_b z1 + F`` interpolated from the torsional record, ``v_inf`` the steady
    axial speed for the final torque (``u2`` constant).

    Attributes
    ----------
    t, y1, psi_t0, torque : numpy.ndarray
        Times [s] and the series above.
    cells : int
        Finite-volume cells.
    dt : float
        Time step [s].
    v_inf : float
        As above.
    """

    t: NDArray[np.float64]
    y1: NDArray[np.float64]
    psi_t0: NDArray[np.float64]
    torque: NDArray[np.float64]
    cells: int
    dt: float
    v_inf: float


def axial_steady_speed(
    torque: float, u2: float = 0.0, *, params: NormalizedParameters | None = None
) -> float:
    """Steady ``psi_t`` of the axial wave under a constant torque.

    Parameters
    ----------
    torque
        Constant bit torque ``T``.
    u2
        Constant normalised top force.
    params
        Normalised parameters (``None``: the paper's).

    Returns
    -------
    float
        ``(u2 - beta2 T / beta1) / (h + gamma_a / c_a^2)`` (from ``psi_xx = gamma_a v / c_a^2``
        and both boundary rows).
    """
    p = as_normalized(params)
    return (u2 - p.beta2 * torque / p.beta1) / (p.h + p.gamma_a / p.c_a**2)


def simulate_axial(
    torsion: SimulationResult,
    *,
    cells: int = 80,
    u2: float = 0.0,
    psi_x0: ArrayLike = 0.0,
    psi_t0: ArrayLike = 0.0,
    y1_0: float = 0.0,
    limits: Limits | None = None,
) -> AxialResult:
    """Cascade the axial wave after a torsional run.

    Parameters
    ----------
    torsion
        The torsional run whose torque drives the bit.
    cells
        Axial cells (``>= 2``).
    u2
        Constant normalised top force ``u2_tilde``.
    psi_x0, psi_t0, y1_0
        Initial data (default rest).
    limits
        Memory and time limits checked before the run (default
        :data:`drilltutor.limits.DEFAULT_LIMITS`).

    Returns
    -------
    AxialResult
        The axial series.
    """
    if not isinstance(torsion, SimulationResult):
        raise ParameterTypeError("torsion must be a SimulationResult")
    p = torsion.params
    n = check_cells(cells)
    u2 = validate.finite("u2", u2)
    y1 = validate.finite("y1_0", y1_0)
    ca = p.c_a
    dt = 1.0 / (ca * n)
    steps = torsion.t[-1] / dt
    check(
        f"simulate_axial (cells={n}, t_end={torsion.t[-1]:g})",
        memory_bytes=8.0 * (4 * steps + 6 * (n + 1)),
        seconds=steps * (2e-5 + 5e-9 * (n + 1)),
        limits=limits,
        hint="lower cells",
    )
    x = np.linspace(0.0, 1.0, n + 1)
    px, pt, _ = InitialCondition(phi_x=psi_x0, phi_t=psi_t0, z=(y1, 0.0)).on_grid(x)
    U = np.stack([pt + ca * px, pt - ca * px])
    Tt = torsion.t
    Tv = p.c_b * torsion.z1 + torsion.friction
    ch = ca * p.h
    U[1, 0] = ((1 - ch) * U[0, 0] + 2 * ca * u2) / (1 + ch)
    U[0, n] = 2 * y1 - U[1, n]
    a = 0.25 * p.gamma_a * dt
    kap = a / (1 + 2 * a)
    # top: (1 + a) X + a Y = r1 ; -(1 - ch) X + (1 + ch) Y = 2 ca u2
    det = (1 + a) * (1 + ch) + a * (1 - ch)
    B1c = p.beta1 / ca

    def slope(y, w, t):
        return B1c * (w - y) - p.beta2 * float(np.interp(t, Tt, Tv))

    n_steps = int(math.ceil(steps - 1e-9))
    ys, p0s = np.empty(n_steps + 1), np.empty(n_steps + 1)
    ys[0], p0s[0] = y1, 0.5 * (U[0, 0] + U[1, 0])
    V = np.empty_like(U)
    sl = slope(y1, U[1, n], 0.0)
    for k in range(1, n_steps + 1):
        t = k * dt
        transport(U, V, a, kap)
        X = ((1 + ch) * V[0, 0] - a * 2 * ca * u2) / det
        V[0, 0] = X
        V[1, 0] = ((1 - ch) * X + 2 * ca * u2) / (1 + ch)
        q = V[1, n]
        ypred = y1 + dt * sl
        y1 = y1 + 0.5 * dt * (sl + slope(ypred, q - 2 * a * ypred, t))
        wf = q - 2 * a * y1
        sl = slope(y1, wf, t)
        V[1, n] = wf
        V[0, n] = 2 * y1 - wf
        U, V = V, U
        ys[k], p0s[k] = y1, 0.5 * (U[0, 0] + U[1, 0])
    ts = np.arange(n_steps + 1) * dt
    torque = np.interp(ts, Tt, Tv)
    if not math.isfinite(y1):
        raise FloatingPointError("axial simulation diverged")
    return AxialResult(
        t=ts,
        y1=ys,
        psi_t0=p0s,
        torque=torque,
        cells=n,
        dt=dt,
        v_inf=float(axial_steady_speed(float(torque[-1]), u2, params=p)),
    )
