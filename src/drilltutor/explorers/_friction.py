"""Chapter 1's explorer: the friction law (the paper's Eq. (2)) with its stick segment."""

from __future__ import annotations

import math

import numpy as np

from ..explorer import Explorer, Slider, plot_layout
from ..friction import FrictionLaw
from ..parameters import FrictionParameters
from ..plots.kernelfree import compact
from ..validate import positive

__all__ = ["friction_explorer"]


def _negative_slope_below(law: FrictionLaw) -> float:
    """Speed below which the slope ``T'`` of the law is negative (0: never negative)."""
    fp = law.params
    drop = fp.T_sb * law.dmu * fp.gamma_b
    if fp.gamma_b <= 0 or drop <= fp.c_b:
        return 0.0
    if fp.c_b == 0:
        return math.inf
    return math.log(drop / fp.c_b) / fp.gamma_b


def _signed(v: float) -> str:
    """Three significant digits with a typeset minus sign."""
    return f"{v:.3g}".replace("-", "−")


def friction_explorer(
    *,
    mu_sb: tuple[float, ...] = (0.6, 0.8, 1.0, 1.2),
    gamma_b: tuple[float, ...] = (0.3, 0.9, 2.0),
    mu_cb: tuple[float, ...] = (0.3, 0.5),
    theta_max: float = 20.0,
    omega0: float = 5.0,
) -> Explorer:
    """The dry friction torque ``T_nl`` against the bit speed, with the stick segment.

    Each state is :class:`drilltutor.friction.FrictionLaw` with the chosen constants (the
    other ones of Table I): its two slip branches, the set of torques a stuck bit can receive
    (``|T| <= T_sb mu_sb``), the equilibrium torque at ``omega0`` and, in the summary, the
    bounds of the law and its slope at ``omega0``.

    Parameters
    ----------
    mu_sb, gamma_b, mu_cb : tuple of float
        The static grid of the static coefficient, the decrease rate [s/rad] and the Coulomb
        coefficient; live, the sliders cover 0.55-1.5, 0.1-3 s/rad and 0.2-0.5 (so that
        ``mu_sb > mu_cb`` in every state).
    theta_max : float
        Half-width of the bit-speed axis [rad/s].
    omega0 : float
        Set point [rad/s] where the equilibrium torque and the slope are read.

    Returns
    -------
    Explorer
        Torque against bit speed; the printed law dashed.
    """
    theta_max, omega0 = positive("theta_max", theta_max), positive("omega0", omega0)
    printed = FrictionParameters()
    th = np.linspace(-theta_max, theta_max, 241)
    th = th[th != 0.0]
    # one trace with a gap at 0 draws both branches without a false vertical jump
    x = np.concatenate([th[th < 0], [np.nan], th[th > 0]])

    def curve(law: FrictionLaw) -> np.ndarray:
        return np.where(np.isnan(x), np.nan, law.T_nl(np.nan_to_num(x)) / 1e3)

    def compute(mu_sb: float, gamma_b: float, mu_cb: float) -> dict:
        law = FrictionLaw(FrictionParameters(mu_sb=mu_sb, gamma_b=gamma_b, mu_cb=mu_cb))
        bound = law.static_bound / 1e3
        T0 = law.T0(omega0) / 1e3
        slope = float(law.dT(omega0))
        below = _negative_slope_below(law)
        sign = "anti-damping" if slope < 0 else "damping"
        where = (f"negative for every speed below {below:.1f} rad/s" if below > 0
                 else "never negative")
        summary = (f"stuck bit: any torque up to T<sub>max</sub> = {bound:.2f} kN m; slipping: "
                   f"|T<sub>nl</sub>| between T<sub>min</sub> = {law.T_min / 1e3:.2f} and "
                   f"T<sub>max</sub>; at Ω<sub>0</sub> = {omega0:g} rad/s, "
                   f"T<sub>0</sub> = {T0:.2f} kN m and the slope T′ = {_signed(slope)} N m s/rad "
                   f"({sign}); the slope is {where}")
        return {"data": [{"x": x, "y": curve(law)}, None,
                         {"x": [0.0, 0.0], "y": [-bound, bound]},
                         {"x": [omega0], "y": [T0]}],
                "title": f"μ<sub>sb</sub> = {mu_sb:.3g}, γ<sub>b</sub> = {gamma_b:.3g} s/rad, "
                         f"μ<sub>cb</sub> = {mu_cb:.3g}",
                "summary": summary}

    traces = (
        {"type": "scatter", "mode": "lines", "name": "T<sub>nl</sub>(θ), chosen law",
         "line": {"color": "#1f77b4", "width": 3}},
        {"type": "scatter", "mode": "lines", "name": "printed law (Table I)",
         "x": compact(x), "y": compact(curve(FrictionLaw(printed))),
         "line": {"color": "#777", "dash": "dash"}},
        {"type": "scatter", "mode": "lines", "name": "stuck: |T| ≤ T<sub>sb</sub> μ<sub>sb</sub>",
         "line": {"color": "#d62728", "width": 5}},
        {"type": "scatter", "mode": "markers", "name": "T<sub>0</sub> at Ω<sub>0</sub>",
         "marker": {"color": "black", "size": 10}},
    )
    return Explorer(
        controls=(
            Slider("mu_sb", "static coefficient μ<sub>sb</sub>", 0.55, 1.5, mu_sb,
                   printed.mu_sb),
            Slider("gamma_b", "decrease rate γ<sub>b</sub> [s/rad]", 0.1, 3.0, gamma_b,
                   printed.gamma_b, log=True),
            Slider("mu_cb", "Coulomb coefficient μ<sub>cb</sub>", 0.2, 0.5, mu_cb,
                   printed.mu_cb),
        ),
        compute=compute, traces=traces,
        layout=plot_layout("bit speed θ [rad/s]", "torque T<sub>nl</sub> [kN m]",
                           xaxis={"title": {"text": "bit speed θ [rad/s]"},
                                  "range": [-theta_max, theta_max], "zeroline": False}),
        alt="Dry friction torque against bit speed for the chosen static and Coulomb "
            "coefficients and decrease rate, with the printed law dashed, the stick segment at "
            "zero speed and the equilibrium torque at the set point",
    )
