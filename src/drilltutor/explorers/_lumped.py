"""Chapter 2's explorer: the lumped model under the PI, from rest."""

from __future__ import annotations

import numpy as np

from ..explorer import Explorer, Slider, plot_layout
from ..lumped import simulate_lumped
from ..operating import OperatingPoint

__all__ = ["lumped_explorer"]


def lumped_explorer(
    *,
    omega0: tuple[float, ...] = (2.0, 5.0, 10.0, 20.0),
    kp: tuple[float, ...] = (5e-4, 1e-3, 3e-3),
    ki: tuple[float, ...] = (5.0, 10.0, 20.0),
    t_end: float = 60.0,
) -> Explorer:
    """Bit and table speeds of the lumped model (the paper's Eq. (1)) from rest.

    Parameters
    ----------
    omega0, kp, ki : tuple of float
        The static grid of the set point [rad/s] and the normalised gains; live, the
        sliders cover 0.5-25 rad/s, 1e-4-1e-2 and 0.5-50.
    t_end : float
        Simulated time [s].

    Returns
    -------
    Explorer
        Speeds against time with the stick phases and the limit-cycle statistics.
    """

    def compute(omega0: float, kp: float, ki: float) -> dict:
        r = simulate_lumped(OperatingPoint(omega0, kp, ki), t_end=t_end, n_out=601, rtol=1e-6)
        s = r.limit_cycle_stats()
        stuck = r.z1 == 0.0
        summary = (f"{r.stick_intervals.shape[0]} stick phases; "
                   f"stuck {100 * s.stuck_fraction:.0f} % of the last third"
                   + (f"; cycle at {s.frequency:.3f} Hz" if np.isfinite(s.frequency)
                      and r.stick_intervals.shape[0] else ""))
        return {"data": [{"x": r.t, "y": r.z1}, {"x": r.t, "y": r.omega_r},
                         {"x": [0.0, t_end], "y": [omega0, omega0]},
                         {"x": r.t, "y": np.where(stuck, 0.0, np.nan)}],
                "title": f"Ω<sub>0</sub> = {omega0:.3g} rad/s, k<sub>p</sub> = {kp:.2g}, "
                         f"k<sub>i</sub> = {ki:.3g}",
                "summary": summary}

    traces = (
        {"type": "scatter", "mode": "lines", "name": "bit speed",
         "line": {"color": "#d62728", "width": 2}},
        {"type": "scatter", "mode": "lines", "name": "table speed",
         "line": {"color": "#1f77b4", "width": 1.5}},
        {"type": "scatter", "mode": "lines", "name": "Ω<sub>0</sub> (desired)",
         "line": {"color": "black", "dash": "dot"}},
        {"type": "scatter", "mode": "lines", "name": "bit stuck",
         "line": {"color": "#555", "width": 6}},
    )
    return Explorer(
        controls=(
            Slider("omega0", "set point Ω<sub>0</sub> [rad/s]", 0.5, 25.0, omega0, 5.0),
            Slider("kp", "proportional gain k<sub>p</sub>", 1e-4, 1e-2, kp, 1e-3, log=True),
            Slider("ki", "integral gain k<sub>i</sub>", 0.5, 50.0, ki, 10.0, log=True),
        ),
        compute=compute, traces=traces,
        layout=plot_layout("time t [s]", "angular speed [rad/s]",
                           xaxis={"title": {"text": "time t [s]"}, "range": [0, t_end]}),
        alt="Bit and table speeds of the lumped model against time from rest for the chosen "
            "set point and gains; stuck intervals marked at zero",
    )
