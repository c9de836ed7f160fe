"""Chapter 3's explorer: the distributed model from rest, top and bit speeds, stick phases."""

from __future__ import annotations

import numpy as np

from ..explorer import Choice, Explorer, Slider, line_trace, plot_layout
from ..models import Filippov, FirstOrder, SaveAt, TorsionalModel, simulate
from ..operating import OperatingPoint
from ..parameters import normalize
from ..validate import positive

__all__ = ["distributed_explorer"]

#: scheme option -> (label, factory of the scheme at a number of cells)
_SCHEMES = {
    "filippov": ("second order, true stick (Filippov)",
                 lambda n: Filippov(cells=n, backend="auto")),
    "first-order": ("first order, sign(0) = 0 (the paper's)",
                    lambda n: FirstOrder(cells=n, backend="auto")),
}


def _summary(r) -> str:
    if r.diverged:
        return f"the run diverges at t = {r.diverged_at:.1f} s"
    s = r.limit_cycle_stats()
    grid = f"{r.cells} cells, time step {1e3 * r.dt:.2f} ms"
    speeds = f"bit speed {s.z1_min:.2f} to {s.z1_max:.2f} rad/s"
    if s.stuck_fraction > 0:
        cycle = (f", one cycle every {s.period:.2f} s" if s.period is not None else "")
        return (f"{grid}: <b>stick-slip</b>, the bit stuck {100 * s.stuck_fraction:.0f} % of "
                f"the last third{cycle}; {speeds}")
    state = "oscillating" if s.sustained else "settling"
    return f"{grid}: <b>no stick phase</b> in the last third ({state}); {speeds}"


def distributed_explorer(
    *,
    omega0: tuple[float, ...] = (3.0, 5.0, 10.0, 20.0),
    cells: tuple[int, ...] = (40, 80),
    t_end: float = 30.0,
) -> Explorer:
    """Speeds at the rotary table and at the bit of the distributed model, from rest.

    Each state is one run of :func:`drilltutor.simulate` of the nonlinear loop (the paper's
    Eq. (25), Table III) from rest, with the chosen scheme and number of cells (compiled
    kernels): the twist wave reaches the bit one travel time after the table moves, the bit
    sticks and slips, and the summary gives the stick-slip statistics of the last third.

    Parameters
    ----------
    omega0 : tuple of float
        Static grid of the set point [rad/s]; live, 1-25 rad/s.
    cells : tuple of int
        Static grid of the number of cells; live, 20-200.
    t_end : float
        Simulated time [s].

    Returns
    -------
    Explorer
        Top and bit speeds against time with the stick phases.
    """
    t_end = positive("t_end", t_end)
    params = normalize()
    model = TorsionalModel(params)

    def compute(omega0: float, cells: int, scheme: str) -> dict:
        r = simulate(OperatingPoint(omega0), ic="rest", model=model,
                     scheme=_SCHEMES[scheme][1](int(cells)), t_end=t_end,
                     save=SaveAt(every=max(1, int(cells) // 10)))
        stuck = np.asarray(r.stuck, dtype=bool) & np.isfinite(r.z1)
        return {"data": [{"x": r.t, "y": r.z1}, {"x": r.t, "y": r.phi_t0},
                         {"x": [0.0, t_end], "y": [omega0, omega0]},
                         {"x": r.t, "y": np.where(stuck, 0.0, np.nan)}],
                "title": f"Ω<sub>0</sub> = {omega0:.3g} rad/s, {int(cells)} cells, "
                         f"{_SCHEMES[scheme][0].split(',')[0]}",
                "summary": _summary(r)}

    traces = (
        line_trace("bit speed z<sub>1</sub>", "bit"),
        line_trace("table speed φ<sub>t</sub>(0, t)", "table"),
        line_trace("Ω<sub>0</sub> (desired)", "set point"),
        line_trace("bit stuck", "stuck"),
    )
    return Explorer(
        controls=(
            Slider("omega0", "set point Ω<sub>0</sub> [rad/s]", 1.0, 25.0, omega0, 5.0),
            Slider("cells", "cells along the pipe", 20, 200, cells, 80, integer=True),
            Choice("scheme", "scheme", tuple(_SCHEMES), "filippov",
                   labels=tuple(v[0] for v in _SCHEMES.values())),
        ),
        compute=compute, traces=traces,
        layout=plot_layout("time t [s]", "angular speed [rad/s]",
                           xaxis={"title": {"text": "time t [s]"}, "range": [0, t_end]}),
        alt="Speeds of the rotary table and of the bit of the distributed model against time "
            "from rest for the chosen set point, number of cells and scheme; stuck intervals "
            "marked at zero",
    )
