"""Chapter 2's explorer: the lumped model under the PI, from rest."""

from __future__ import annotations

import numpy as np

from ..explorer import Explorer, Slider, line_trace, plot_layout
from ..lumped import physical_gains, simulate_lumped_fixed, stability_margin
from ..operating import OperatingPoint

__all__ = ["lumped_explorer"]


def _summary(r, margin: float) -> str:
    """One line: the linearisation's verdict, then what the run from rest does."""
    lin = ("the equilibrium is linearly stable" if margin < 0
           else "the equilibrium is linearly unstable")
    if r.diverged:
        return f"{lin}; the run from rest diverges"
    s = r.limit_cycle_stats()
    speeds = f"bit speed {s.z1_min:.2f} to {s.z1_max:.2f} rad/s"
    if s.stuck_fraction > 0:
        cycle = (f", one cycle every {s.period:.2f} s ({s.frequency:.3f} Hz)"
                 if s.period is not None else "")
        return (f"{lin}; from rest: <b>stick-slip</b>, the bit stuck "
                f"{100 * s.stuck_fraction:.0f} % of the last third{cycle}; {speeds}")
    return f"{lin}; from rest: <b>no stick phase</b> in the last third; {speeds}"


def lumped_explorer(
    *,
    omega0: tuple[float, ...] = (2.0, 5.0, 10.0, 15.0, 20.0),
    kp: tuple[float, ...] = (5e-4, 1e-3, 3e-3),
    ki: tuple[float, ...] = (5.0, 10.0, 20.0),
    t_end: float = 60.0,
    dt: float = 1e-3,
) -> Explorer:
    """Bit and table speeds of the lumped model (the paper's Eq. (1)) from rest.

    Each state is one run of :func:`drilltutor.lumped.simulate_lumped` with its fixed-step
    scheme (````, held to the event finder's stick-slip period, stuck fraction
    and speed range by ``tests/test_lumped_fixed.py``), and the linearisation's verdict from
    :func:`drilltutor.lumped.stability_margin`.

    Parameters
    ----------
    omega0, kp, ki : tuple of float
        The static grid of the set point [rad/s] and the normalised gains; live, the
        sliders cover 0.5-25 rad/s, 1e-4-1e-2 and 0.5-50.
    t_end : float
        Simulated time [s].
    dt : float
        Largest step of the fixed-step scheme [s].

    Returns
    -------
    Explorer
        Speeds against time with the stick phases and the limit-cycle statistics.
    """

    def compute(omega0: float, kp: float, ki: float) -> dict:
        point = OperatingPoint(omega0, kp, ki)
        r = simulate_lumped_fixed(point, t_end=t_end, n_out=601, dt=dt)
        margin = stability_margin(physical_gains(point), omega0)
        stuck = r.stuck & np.isfinite(r.z1)
        return {"data": [{"x": r.t, "y": r.z1}, {"x": r.t, "y": r.omega_r},
                         {"x": [0.0, t_end], "y": [omega0, omega0]},
                         {"x": r.t, "y": np.where(stuck, 0.0, np.nan)}],
                "title": f"Ω<sub>0</sub> = {omega0:.3g} rad/s, k<sub>p</sub> = {kp:.2g}, "
                         f"k<sub>i</sub> = {ki:.3g}",
                "summary": _summary(r, margin)}

    traces = (
        line_trace("bit speed", "bit"),
        line_trace("table speed", "table"),
        line_trace("Ω<sub>0</sub> (desired)", "set point"),
        line_trace("bit stuck", "stuck"),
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
