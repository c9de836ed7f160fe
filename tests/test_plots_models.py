"""Smoke tests of the model figures: a Figure with finite data, from real (short) runs."""

import numpy as np
from matplotlib.figure import Figure

from drilltutor.frequency import H_DPM, bode_models
from drilltutor.lumped import simulate_lumped
from drilltutor.models import Filippov, SaveAt, SweepOptions, simulate, sweep_omega0
from drilltutor.operating import OperatingPoint
from drilltutor.plots import models as pl


def _finite_lines(fig: Figure) -> bool:
    return all(
        np.all(np.isfinite(np.asarray(line.get_ydata(), dtype=float)))
        for ax in fig.axes
        for line in ax.get_lines()
    )


def test_run_and_profile_figures():
    r = simulate(scheme=Filippov(20), t_end=4.0, save=SaveAt(profiles_every=10))
    for fig in (pl.run_figure(r), pl.energy_figure({"run": r}), pl.profiles_figure(r, [0, 2])):
        assert isinstance(fig, Figure) and _finite_lines(fig)
    html = pl.profile_animation_html(r, frames=5)
    assert "<script" in html and "dt-kernelfree" in html


def test_lumped_bode_and_bifurcation_figures():
    fig = pl.lumped_figure(simulate_lumped(OperatingPoint(5.0), t_end=5.0))
    assert _finite_lines(fig)
    w = np.logspace(-1, 1, 200)
    data = bode_models(w)
    fig = pl.bode_figure(data, fn=lambda s: H_DPM(s))
    assert len(fig.axes) == 2 and _finite_lines(fig)
    sweep = sweep_omega0(np.array([4.0, 8.0]),
                         options=SweepOptions(scheme=Filippov(20), t_end=6.0), progress=False)
    assert isinstance(pl.bifurcation_figure(sweep), Figure)
