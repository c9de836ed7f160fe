"""Chapter 11's explorer: a shipped drill string at a chosen set point and gains, from rest."""

from __future__ import annotations

import functools
import math

import numpy as np

from ..explorer import Choice, Explorer, Slider, plot_layout
from ..operating import Gains

__all__ = ["rig_explorer", "rig_frame"]

#: Cells of the explorer's simulation: coarse, so that one answer takes well under a second.
CELLS = 20
#: The simulated horizon is this many periods of the rig's slowest linear mode, in
#: [T_MIN, T_MAX] seconds (the deep string's stick-slip is slow).
PERIODS, T_MIN, T_MAX = 25.0, 60.0, 800.0


@functools.lru_cache(maxsize=8)
def _rig(name: str):
    from ..rig import load_rig

    return load_rig(name)


@functools.lru_cache(maxsize=64)
def _horizon(name: str, kp: float, ki: float) -> float:
    from ..spectrum import spectral_verdict

    rig = _rig(name)
    v = spectral_verdict(Gains(kp, ki), params=rig.params)
    f = abs(v.rightmost.imag) / (2 * math.pi)
    return float(min(T_MAX, max(T_MIN, PERIODS / f))) if f > 0 else T_MIN


def rig_frame(rig: str, omega0: float, kp_factor: float = 1.0,
              ki_factor: float = 1.0) -> dict:
    """One frame of :func:`rig_explorer`: the bit speed from rest, and the verdicts.

    Parameters
    ----------
    rig : str
        A shipped rig's name.
    omega0 : float
        Set point [rad/s].
    kp_factor, ki_factor : float
        The gains as multiples of the rig file's gains.

    Returns
    -------
    dict
        ``{"data": [bit speed, set point], "title": ..., "summary": ...}``; the summary
        gives the linearised verdict at the set point (exact spectrum with the friction
        slope) and the simulated cycle (frequency, amplitude, stuck fraction).
    """
    from ..hopf import friction_slope
    from ..models import Filippov, TorsionalModel, simulate
    from ..spectrum import spectral_verdict

    r = _rig(rig)
    kp, ki = r.point.kp * kp_factor, r.point.ki * ki_factor
    p = r.params
    v = spectral_verdict(Gains(kp, ki), params=p,
                         friction_slope=friction_slope(omega0, friction=p.friction))
    t_end = _horizon(rig, kp, ki)
    run = simulate(r.point.replace(omega0=omega0, kp=kp, ki=ki), ic="rest",
                   model=TorsionalModel(p), scheme=Filippov(CELLS), t_end=t_end)
    st = run.limit_cycle_stats()
    step = max(1, run.t.size // 600)
    t, z = run.t[::step], run.z1[::step]
    z = np.where(np.isfinite(z), z, np.nan)
    verdict = "stable" if v.stable else "unstable"
    root = v.rightmost
    cycle = (f"stick-slip at {st.frequency:.3g} Hz, amplitude {st.z1_peak_to_peak:.3g} rad/s, "
             f"stuck {100 * st.stuck_fraction:.0f} % of the last third"
             if st.sustained and st.frequency is not None else
             "no sustained oscillation in the last third")
    summary = (f"<b>{r.name}</b>: linearised at Ω<sub>0</sub> {verdict} (rightmost root "
               f"{root.real:.3g} ± {abs(root.imag):.3g}i); simulated from rest: {cycle}"
               + ("; the run diverged" if run.diverged else ""))
    return {"data": [{"x": t, "y": z}, {"x": [0.0, float(run.t[-1])], "y": [omega0, omega0]}],
            "title": f"{r.name}: Ω<sub>0</sub> = {omega0:.3g} rad/s, k<sub>p</sub> = "
                     f"{kp:.3g}, k<sub>i</sub> = {ki:.3g}",
            "summary": summary}


def rig_explorer(
    *,
    rigs: tuple[str, ...] = ("paper", "shallow", "deep"),
    omega0: tuple[float, ...] = (3.0, 6.0, 10.0),
    kp_factor: tuple[float, ...] = (0.5, 1.0, 2.0),
    ki_factor: tuple[float, ...] = (0.5, 1.0, 2.0),
) -> Explorer:
    """The shipped drill strings from rest: choose the rig, the set point and the gains.

    Parameters
    ----------
    rigs : tuple of str
        Shipped rig names offered.
    omega0 : tuple of float
        Static grid of the set point [rad/s]; live, the slider covers 1-15 rad/s.
    kp_factor, ki_factor : tuple of float
        Static grids of the gains as multiples of the rig file's gains; live 0.1-10.

    Returns
    -------
    Explorer
        The bit speed against time with the set point, and a summary line.
    """
    traces = (
        {"type": "scatter", "mode": "lines", "name": "bit speed",
         "line": {"color": "#d62728", "width": 2}},
        {"type": "scatter", "mode": "lines", "name": "Ω<sub>0</sub> (set point)",
         "line": {"color": "black", "dash": "dot"}},
    )
    return Explorer(
        controls=(
            Choice("rig", "drill string", options=tuple(rigs), default=rigs[0]),
            Slider("omega0", "set point Ω<sub>0</sub> [rad/s]", 1.0, 15.0, omega0, 6.0),
            Slider("kp_factor", "k<sub>p</sub> / rig's k<sub>p</sub>", 0.1, 10.0, kp_factor,
                   1.0, log=True),
            Slider("ki_factor", "k<sub>i</sub> / rig's k<sub>i</sub>", 0.1, 10.0, ki_factor,
                   1.0, log=True),
        ),
        compute=rig_frame, traces=traces,
        layout=plot_layout("time t [s]", "bit speed [rad/s]"),
        caption="Bit speed from rest for the chosen drill string, set point and gains "
                "(coarse simulation: 20 cells); the summary gives the exact verdict of the "
                "loop linearised at the set point and the simulated cycle.",
        alt="Bit speed against time from rest for the chosen shipped drill string, with the "
            "set point as a dotted line; the line under the figure states the linearised "
            "verdict and the simulated stick-slip frequency, amplitude and stuck fraction",
    )
