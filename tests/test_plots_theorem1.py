"""Smoke tests of the Theorem 1 figures: a Figure out; non-finite values are gaps, never points."""

import numpy as np
import pytest
from matplotlib.figure import Figure

from drilltutor import Gains
from drilltutor.plots import theorem1 as pl
from drilltutor.theorem1 import stability


def test_spectrum_figure():
    fig = pl.spectrum_figure([-0.06 + 1.6j, -0.14 + 30j], mu_max=7.7e-3, gamma_t=0.27)
    assert isinstance(fig, Figure) and fig.axes
    fig = pl.spectrum_figure([complex(np.nan, 1.0), -0.06 + 1.6j], mu_max=7.7e-3, gamma_t=0.27)
    roots = [ln for ln in fig.axes[0].get_lines() if ln.get_marker() == "o"][0]
    assert list(roots.get_xdata()) == [-0.06]  # a non-finite root is not drawn


def test_energy_and_hierarchy_figures():
    t = np.linspace(0, 10, 50)
    fig = pl.energy_figure(t, np.exp(-0.1 * t), {"mu(N=5)": 0.05})
    assert len(fig.axes[0].get_lines()) == 2
    with pytest.raises(ValueError, match="no finite"):
        pl.energy_figure(t, np.full(50, np.nan), {"mu": 0.1})
    e = np.exp(-0.1 * t)
    e[10] = np.inf
    line = pl.energy_figure(t, e, {"mu": 0.05}).axes[0].get_lines()[0]
    assert np.isnan(line.get_ydata()[10]) and line.get_ydata().size == 50  # a gap, not dropped
    fig = pl.hierarchy_figure([0, 1, 2], {"rigorous": [1e-3, 4e-3, 7e-3]}, mu_max=7.7e-3)
    assert isinstance(fig, Figure)


def test_certificate_figure():
    cert = stability(1, Gains(1e-3, 10.0))
    assert cert.verdict == "feasible"
    fig = pl.certificate_figure(cert, mu=0.0)
    assert "feasible" in fig.axes[0].get_title()
