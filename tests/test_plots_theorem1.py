"""Smoke tests of the Theorem 1 figures: finite data in, a Figure out, NaN refused."""

import numpy as np
import pytest
from matplotlib.figure import Figure

from drilltutor.plots import theorem1 as pl
from drilltutor.theorem1 import stability


def test_spectrum_figure():
    fig = pl.spectrum_figure([-0.06 + 1.6j, -0.14 + 30j], mu_max=7.7e-3, gamma_t=0.27)
    assert isinstance(fig, Figure) and fig.axes
    with pytest.raises(ValueError):
        pl.spectrum_figure([complex(np.nan, 1.0)], mu_max=7.7e-3, gamma_t=0.27)


def test_energy_and_hierarchy_figures():
    t = np.linspace(0, 10, 50)
    fig = pl.energy_figure(t, np.exp(-0.1 * t), {"mu(N=5)": 0.05})
    assert len(fig.axes[0].get_lines()) == 2
    with pytest.raises(ValueError):
        pl.energy_figure(t, np.full(50, np.nan), {"mu": 0.1})
    fig = pl.hierarchy_figure([0, 1, 2], {"rigorous": [1e-3, 4e-3, 7e-3]}, mu_max=7.7e-3)
    assert isinstance(fig, Figure)


def test_certificate_figure():
    cert = stability(None, 1e-3, 10.0, 1)
    assert cert.verdict == "feasible"
    fig = pl.certificate_figure(cert, mu=0.0)
    assert "feasible" in fig.axes[0].get_title()
