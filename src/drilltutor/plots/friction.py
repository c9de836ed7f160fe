"""The bit-rock friction law (the paper's Eq. (2) and Fig. 3)."""

from __future__ import annotations

import numpy as np
from matplotlib.figure import Figure

from ..friction import T_nl, static_bound
from ..paper import ref
from ..parameters import FrictionParameters
from ..validate import finite_or_nan, positive
from ._style import legend_outside, new_figure, styled

__all__ = ["torque_figure"]


@styled
def torque_figure(
    *,
    friction: FrictionParameters | None = None,
    theta_max: float = 20.0,
    omega0: float | None = 5.0,
    set_valued: bool = True,
    reference: FrictionParameters | None = None,
) -> Figure:
    """Plot ``T_nl(theta)`` (the paper's Fig. 3) with the sector bounds of its Lemma 3.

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

    Returns
    -------
    Figure
    """
    fp = friction or FrictionParameters()
    theta_max = positive("theta_max", theta_max)
    fig = new_figure(4.4)
    ax = fig.add_subplot()
    theta = np.linspace(-theta_max, theta_max, 2001)
    # a NaN at 0 separates the two branches (no false vertical jump through the stick)
    theta = np.concatenate([theta[theta < 0], [np.nan], theta[theta > 0]])

    def law(p):
        return finite_or_nan(np.where(np.isnan(theta), np.nan, T_nl(np.nan_to_num(theta),
                                                                    friction=p)))

    ax.plot(theta, law(fp) / 1e3, color="C0", lw=2.2, label=r"$T_{nl}(\theta)$")
    if reference is not None:
        ax.plot(theta, law(reference) / 1e3, "--", color="0.5", label="printed law")
    if set_valued:
        b = static_bound(friction=fp) / 1e3
        ax.plot([0, 0], [-b, b], color="C3", lw=3, label=r"stick: $|T| \leq T_{sb}\mu_{sb}$")
    ax.axhline(fp.T_min / 1e3, color="C2", ls=":", label=r"$\pm T_{min}$")
    ax.axhline(-fp.T_min / 1e3, color="C2", ls=":")
    ax.axhline(fp.T_max / 1e3, color="C1", ls=":", label=r"$\pm T_{max}$")
    ax.axhline(-fp.T_max / 1e3, color="C1", ls=":")
    if omega0 is not None:
        t0 = float(T_nl(omega0, friction=fp)) / 1e3
        ax.plot([omega0], [t0], "ko", label=rf"$T_0 = T_{{nl}}(\Omega_0 = {omega0:g})$")
    ax.set_xlabel(r"bit speed $\theta = \Phi_t(L, t)$ [rad/s]")
    ax.set_ylabel("torque [kN m]")
    ax.set_title(f"Bit-rock friction, the paper's {ref('eq:torque')}")
    legend_outside(fig)
    return fig
