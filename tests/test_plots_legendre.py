"""Tests for drilltutor.plots.legendre: figures build, contain finite data, reject bad input."""

from __future__ import annotations

import numpy as np
import pytest
from matplotlib.figure import Figure

from drilltutor.legendre.verify import TEST_FUNCTIONS
from drilltutor.plots import legendre as pl


def _finite(fig: Figure) -> bool:
    return all(
        np.all(np.isfinite(np.asarray(line.get_ydata(), dtype=float)))
        for ax in fig.axes
        for line in ax.get_lines()
    )


def test_family_has_one_curve_per_polynomial():
    fig = pl.plot_legendre_family(4)
    assert isinstance(fig, Figure)
    curves = [ln for ln in fig.axes[0].get_lines() if ln.get_label().startswith("$")]
    assert len(curves) == 5
    np.testing.assert_allclose(curves[3].get_ydata()[[0, -1]], [-1.0, 1.0])


@pytest.mark.parametrize("name", list(TEST_FUNCTIONS))
def test_projection_figure_is_finite_for_every_test_function(name):
    fig = pl.plot_projection(30, name, N_max=40)
    assert len(fig.axes) == 2 and _finite(fig)
    # the gap curve never goes below the drawn rounding floor (log scale stays valid)
    gap_line = fig.axes[1].get_lines()[0]
    assert np.all(np.asarray(gap_line.get_ydata()) > 0)


def test_projection_converges_for_smooth_function():
    fig = pl.plot_projection(12, "exp")
    xs, f = fig.axes[0].get_lines()[0].get_data()
    _, proj = fig.axes[0].get_lines()[1].get_data()
    assert np.max(np.abs(f - proj)) < 1e-10


def test_projection_bad_input():
    with pytest.raises(ValueError, match="name"):
        pl.plot_projection(3, "sine")
    with pytest.raises(ValueError, match="N must be <= N_max"):
        pl.plot_projection(50, "step", N_max=40)
    with pytest.raises(ValueError, match=">= 0"):
        pl.plot_projection(-1, "step")


def test_lemma_figures_show_derived_below_printed():
    fig = pl.plot_lemma_residuals(range(3))
    derived, printed = fig.axes[0].get_lines()[0:2]
    assert np.all(derived.get_ydata() < 1e-12) and np.all(printed.get_ydata() > 1e-2)
    fig = pl.plot_lemma_convergence(sizes=(21, 41))
    assert _finite(fig)
