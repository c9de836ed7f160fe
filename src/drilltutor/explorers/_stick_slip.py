"""Chapter 8's explorer: the distributed closed loop with the true stick phase."""

from __future__ import annotations

import numpy as np

from ..explorer import Explorer, Slider, line_trace, plot_layout
from ..models import Filippov, Perturbed, SaveAt, simulate
from ..operating import OperatingPoint

__all__ = ["stick_slip_explorer"]


def _summary(r, stats) -> str:
    """One sentence on the last third of run ``r`` (``stats`` its limit-cycle statistics)."""
    if r.diverged:
        return f"the run left the divergence bound at t = {r.diverged_at:.3g} s"
    stuck = f"bit stuck {100 * stats.stuck_fraction:.0f} % of the last third"
    dev = f"max |z<sub>1</sub> − Ω<sub>0</sub>| = {stats.max_dev:.3g} rad/s"
    if stats.stuck_fraction > 0:
        cycle = (f" (cycle at {stats.frequency:.3f} Hz, period {stats.period:.3g} s)"
                 if stats.frequency is not None else "")
        return f"stick-slip{cycle}: {stuck}; {dev}"
    if stats.sustained and stats.frequency is not None:
        return f"sustained oscillation at {stats.frequency:.3f} Hz without sticking; {dev}"
    return f"returns to the equilibrium: never stuck in the last third; {dev} there"


def stick_slip_explorer(
    *,
    omega0: tuple[float, ...] = (5.0, 10.0, 20.0),
    kp: tuple[float, ...] = (5e-4, 1e-3),
    ki: tuple[float, ...] = (5.0, 10.0),
    amplitude: tuple[float, ...] = (0.1, 1.0),
    cells: int = 80,
    t_end: float = 100.0,
) -> Explorer:
    """Bit speed and phase portrait of the nonlinear loop from the paper's perturbed state.

    Each answer is one run of :func:`drilltutor.simulate` with the second-order scheme and
    the true (Filippov) stick phase, from the paper's perturbed equilibrium
    ``phi^0 = (1 + A sin x) Phi`` (its Fig. 7), recorded every 6 steps.

    Parameters
    ----------
    omega0, kp, ki, amplitude : tuple of float
        The static grid of the set point [rad/s], the normalised gains and the perturbation
        amplitude ``A``; live, the sliders cover 1-25 rad/s, 1e-4-2.1e-3 (the delay-robust
        range of ``kp``), 0.5-50 and 0-1.5.
    cells : int
        Space cells of the scheme (the time step is ``1 / (c cells)``).
    t_end : float
        Simulated time [s]; the statistics use its last third.

    Returns
    -------
    Explorer
        Bit speed against time (stuck phases marked) and the phase portrait
        ``(z1, dz1/dt)`` of the last third, with the cycle's frequency and stuck fraction.
    """
    scheme = Filippov(cells=cells)
    save = SaveAt(every=6)

    def compute(omega0: float, kp: float, ki: float, amplitude: float) -> dict:
        r = simulate(OperatingPoint(omega0, kp, ki), ic=Perturbed(amplitude), scheme=scheme,
                     t_end=t_end, save=save)
        s = r.limit_cycle_stats()
        ok = np.isfinite(r.z1)
        dz1 = np.full(r.z1.shape, np.nan)
        if ok.sum() >= 2:
            dz1[ok] = np.gradient(r.z1[ok], r.t[ok])
        last = r.t >= s.window_start
        return {"data": [{"x": r.t, "y": r.z1},
                         {"x": [0.0, t_end], "y": [omega0, omega0]},
                         {"x": r.t, "y": np.where(r.stuck, 0.0, np.nan)},
                         {"x": r.z1[last], "y": dz1[last]},
                         {"x": [omega0], "y": [0.0]}],
                "title": f"Ω<sub>0</sub> = {omega0:.3g} rad/s, k<sub>p</sub> = {kp:.2g}, "
                         f"k<sub>i</sub> = {ki:.3g}, A = {amplitude:.2g}",
                "summary": _summary(r, s)}

    traces = (
        line_trace("bit speed z<sub>1</sub>", "bit", width=1.5),
        line_trace("Ω<sub>0</sub> (set point)", "set point"),
        line_trace("bit stuck", "stuck"),
        line_trace("phase portrait (last third)", "table", width=1.2, xaxis="x2", yaxis="y2"),
        {"type": "scatter", "mode": "markers", "name": "equilibrium",
         "marker": {"color": "black", "size": 9, "symbol": "x"}, "xaxis": "x2", "yaxis": "y2"},
    )
    layout = plot_layout(
        "time t [s]", "bit speed z<sub>1</sub> [rad/s]", height=760,
        xaxis={"title": {"text": "time t [s]"}, "range": [0, t_end], "anchor": "y",
               "zeroline": False},
        yaxis={"title": {"text": "z<sub>1</sub> [rad/s]"}, "domain": [0.6, 1.0],
               "zeroline": False},
        xaxis2={"title": {"text": "bit speed z<sub>1</sub> [rad/s]"}, "anchor": "y2",
                "zeroline": False},
        yaxis2={"title": {"text": "dz<sub>1</sub>/dt [rad/s²]"}, "domain": [0.0, 0.42],
                "zeroline": False},
    )
    return Explorer(
        controls=(
            Slider("omega0", "set point Ω<sub>0</sub> [rad/s]", 1.0, 25.0, omega0, 5.0),
            Slider("kp", "proportional gain k<sub>p</sub>", 1e-4, 2.1e-3, kp, 1e-3, log=True),
            Slider("ki", "integral gain k<sub>i</sub>", 0.5, 50.0, ki, 10.0, log=True),
            Slider("amplitude", "perturbation A", 0.0, 1.5, amplitude, 0.1, step=0.01),
        ),
        compute=compute, traces=traces, layout=layout,
        alt="Top: bit speed of the distributed loop against time for the chosen set point, "
            "gains and perturbation, stuck intervals marked at zero; bottom: the phase "
            "portrait of the bit speed against its derivative over the last third of the run",
    )
