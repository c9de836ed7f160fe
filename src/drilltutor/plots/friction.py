"""fig:torque and friends: the bit-rock friction law eq:torque."""

from __future__ import annotations

import numpy as np
from matplotlib.figure import Figure

from ..friction import T_nl, static_bound
from ..parameters import FrictionParameters

__all__ = ["torque_figure"]


def torque_figure(
    friction: FrictionParameters | None = None,
    *,
    theta_max: float = 20.0,
    omega0: float | None = 5.0,
    set_valued: bool = True,
    reference: FrictionParameters | None = None,
) -> Figure:
    """Plot ``T_nl(theta)`` (fig:torque) with the sector bounds of lem:sectorsConditions.

    Parameters
    ----------
    friction
        Friction law to draw (defaults to the printed table).
    theta_max
        Half-width of the velocity axis [rad/s].
    omega0
        Mark the equilibrium torque ``T_0 = T_nl(Omega_0)`` (``None`` to skip).
    set_valued
        Draw the vertical segment ``[-T_sb mu_sb, T_sb mu_sb]`` at ``theta = 0`` (stick).
    reference
        A second law drawn dashed (e.g. the printed one while a widget changes the first).
    """
    fp = friction or FrictionParameters()
    if not np.isfinite(theta_max) or theta_max <= 0:
        raise ValueError(f"theta_max must be a positive finite number, got {theta_max}")
    fig = Figure(figsize=(7.0, 4.0))
    ax = fig.add_subplot()
    theta = np.linspace(-theta_max, theta_max, 2001)
    theta = theta[theta != 0.0]
    for side in (theta < 0, theta > 0):
        line = ax.plot(theta[side], T_nl(theta[side], fp) / 1e3, color="C0", lw=2)
    line[0].set_label(r"$T_{nl}(\theta)$")
    if reference is not None:
        for side in (theta < 0, theta > 0):
            ref = ax.plot(theta[side], T_nl(theta[side], reference) / 1e3, "--", color="0.5")
        ref[0].set_label("printed law")
    if set_valued:
        b = static_bound(fp) / 1e3
        ax.plot([0, 0], [-b, b], color="C3", lw=3, label=r"stick: $|T| \leq T_{sb}\mu_{sb}$")
    ax.axhline(fp.T_min / 1e3, color="C2", ls=":", label=r"$\pm T_{min}$")
    ax.axhline(-fp.T_min / 1e3, color="C2", ls=":")
    ax.axhline(fp.T_max / 1e3, color="C1", ls=":", label=r"$\pm T_{max}$")
    ax.axhline(-fp.T_max / 1e3, color="C1", ls=":")
    if omega0 is not None:
        t0 = float(T_nl(omega0, fp)) / 1e3
        ax.plot([omega0], [t0], "ko", label=rf"$T_0 = T_{{nl}}(\Omega_0={omega0:g})$")
    ax.set_xlabel(r"bit speed $\theta = \Phi_t(L, t)$ [rad/s]")
    ax.set_ylabel("torque [kN m]")
    ax.set_title("Bit-rock friction (eq:torque)")
    ax.grid(alpha=0.3)
    ax.legend(loc="lower right", fontsize=8)
    return fig
