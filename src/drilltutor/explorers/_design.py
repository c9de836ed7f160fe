"""Chapter 10's explorer: the PI gains against the certified bound and the simulated attractor."""

from __future__ import annotations

import math

import numpy as np

from ..explorer import Explorer, Slider, plot_layout
from ..hopf import critical_omega0
from ..models import Filippov, SaveAt, simulate
from ..operating import Gains, OperatingPoint
from ..practical import STICK_VALID, attractor, practical_bound

__all__ = ["design_explorer", "DESIGN_OPTIONS"]

#: The live bound: Theorem 2 valid for the true dynamics (rigorous form, ``eps_1``, stick-valid
#: sectors) with a coarse version of the paper's tau0 search (``tau0 = 2 mu_max 0.9^k``, at
#: most 6 solves) instead of the optimal search (about 15 solves).
DESIGN_OPTIONS = STICK_VALID.replace(tau0_search="paper", shrink=0.9, max_steps=6)


def _critical_text(crit, omega0: float) -> str:
    if crit.status != "crossing":
        return f"Ω<sub>0</sub><sup>*</sup>: {crit.status}"
    side = "below" if omega0 < crit.omega0_critical else "above"
    return (f"Ω<sub>0</sub><sup>*</sup> = {crit.omega0_critical:.3f} rad/s "
            f"(Ω<sub>0</sub> = {omega0:g} lies {side} it)")


def design_explorer(
    *,
    kp: tuple[float, ...] = (3e-4, 1e-3, 2e-3),
    ki: tuple[float, ...] = (0.5, 2.0, 10.0, 30.0),
    omega0: float = 5.0,
    N: int = 3,
    cells: int = 80,
    t_end: float = 100.0,
) -> Explorer:
    """The certified bound, the critical speed and the simulated attractor against the gains.

    Each answer solves Theorem 2 with :data:`DESIGN_OPTIONS` at order ``N``
    (:func:`drilltutor.practical.practical_bound`), locates the critical set point
    (:func:`drilltutor.hopf.critical_omega0`, relative tolerance 1e-3) and simulates the loop
    from rest (:func:`drilltutor.simulate`, second-order scheme, true stick phase).

    Parameters
    ----------
    kp, ki : tuple of float
        The static grid of the normalised gains; live, the sliders cover 2e-4-2.1e-3 (the
        delay-robust range of ``kp``) and 0.5-50.
    omega0 : float
        The set point [rad/s] (the paper's 5 by default).
    N : int
        Projection order of Theorem 2.
    cells : int
        Space cells of the simulation.
    t_end : float
        Simulated time [s]; the attractor is measured over its last third.

    Returns
    -------
    Explorer
        ``||X~(t)||_H`` of the run from rest with the certified bound and the attractor's
        maximum, and a summary with ``X_bound``, the ratio and ``Omega0*``.
    """
    scheme = Filippov(cells=cells)
    save = SaveAt(every=6)

    def compute(kp: float, ki: float) -> dict:
        point = OperatingPoint(omega0, kp, ki)
        b = practical_bound(N, point, options=DESIGN_OPTIONS)
        crit = critical_omega0(Gains(kp, ki), xtol=1e-3, omega_max=20.0)
        r = simulate(point, ic="rest", scheme=scheme, t_end=t_end, save=save)
        norm = np.sqrt(r.energy)
        att = attractor(r)["max_H"]
        ok = b.verdict == "feasible" and math.isfinite(b.X_bound)
        bound = (f"certified X<sub>bound</sub> = {b.X_bound:.4g} (τ<sub>0</sub> = {b.tau0:.3g}), "
                 f"{b.X_bound / att:.1f} times the simulated {att:.3g}" if ok
                 else f"no certificate ({b.verdict}); simulated attractor {att:.3g}")
        return {"data": [{"x": r.t, "y": norm},
                         {"x": [0.0, t_end], "y": [b.X_bound, b.X_bound] if ok
                          else [np.nan, np.nan]},
                         {"x": [t_end * 2 / 3, t_end], "y": [att, att]}],
                "title": f"k<sub>p</sub> = {kp:.2g}, k<sub>i</sub> = {ki:.3g}, "
                         f"Ω<sub>0</sub> = {omega0:g} rad/s, N = {N}",
                "summary": f"{bound}; {_critical_text(crit, omega0)}"}

    traces = (
        {"type": "scatter", "mode": "lines", "name": "simulated ‖X̃(t)‖<sub>H</sub> from rest",
         "line": {"color": "#1f77b4", "width": 1.2}},
        {"type": "scatter", "mode": "lines", "name": "certified bound X<sub>bound</sub>",
         "line": {"color": "#d62728", "width": 2.5}},
        {"type": "scatter", "mode": "lines", "name": "attractor: max over the last third",
         "line": {"color": "black", "dash": "dot", "width": 2}},
    )
    return Explorer(
        controls=(
            Slider("kp", "proportional gain k<sub>p</sub>", 2e-4, 2.1e-3, kp, 1e-3, log=True),
            Slider("ki", "integral gain k<sub>i</sub>", 0.5, 50.0, ki, 10.0, log=True),
        ),
        compute=compute, traces=traces,
        layout=plot_layout("time t [s]", "‖X̃‖<sub>H</sub> (normalised)",
                           xaxis={"title": {"text": "time t [s]"}, "range": [0, t_end]},
                           yaxis={"title": {"text": "‖X̃‖<sub>H</sub> (normalised)"},
                                  "rangemode": "tozero"}),
        alt="The distance of the simulated state from the equilibrium against time for the "
            "chosen gains, with the certified bound of Theorem 2 as a horizontal line far "
            "above it and the simulated attractor's maximum as a dotted line",
    )
