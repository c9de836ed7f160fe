"""Figures of the analyses beyond the paper (two-sided map, critical speed, basin, bound vs
attractor): built from small real results, in the book's style, and non-finite values are gaps.

The real results are tiny (a 3 x 3 map at N = 0 and 1, the critical speed at the paper's
gains, a 2 x 2 basin of 10 s runs); the non-finite cases use result objects built directly
from synthetic arrays, since an engine never returns an infinite bound on purpose.
"""

from __future__ import annotations

import math
import re

import numpy as np
import pytest
from matplotlib.figure import Figure

from drilltutor import Gains, hopf, region
from drilltutor.plots import analysis as pa
from drilltutor.plots._style import SIZES, WIDTH

RAW = re.compile(r"\b(?:eq|tab|fig|lem|lemma|theo|cor|coro|sec|def|rem):[A-Za-z]")
UNIT = re.compile(r"\[.*\]|\(normalised\)")
KPS = np.array([0.0, 1e-3, 2e-2])
KIS = np.array([-5.0, 1.0, 10.0])


@pytest.fixture(scope="module")
def fractions():
    return region.fraction_by_order(KPS, KIS, N_values=(0, 1), progress=False)


@pytest.fixture(scope="module")
def critical():
    return hopf.critical_omega0(Gains(1e-3, 10.0))


def _texts(fig: Figure) -> list[str]:
    out = [fig._suptitle.get_text()] if fig._suptitle is not None else []
    for ax in fig.axes:
        out += [ax.get_title(), ax.get_xlabel(), ax.get_ylabel()]
        out += [t.get_text() for t in ax.texts]
    for leg in fig.legends:
        out += [t.get_text() for t in leg.get_texts()]
    return out


def _colourbars(fig: Figure) -> list:
    return [ax for ax in fig.axes if hasattr(ax, "_colorbar")]


def _check_style(fig: Figure) -> None:
    """Book width, constrained layout, units on every axis, legend outside or a colour bar,
    readable text, no raw paper label."""
    assert isinstance(fig, Figure)
    assert abs(fig.get_figwidth() - WIDTH) < 0.01
    assert fig.get_layout_engine() is not None
    fig.canvas.draw()
    cbars = _colourbars(fig)
    for ax in fig.axes:
        if ax in cbars:
            assert UNIT.search(ax.get_ylabel()), f"colour bar without unit: {ax.get_ylabel()!r}"
            continue
        for lab in (ax.get_xlabel(), ax.get_ylabel()):
            assert UNIT.search(lab), f"no unit in axis label {lab!r}"
        assert ax.get_legend() is None, "legend inside the axes"
        for tick in ax.get_xticklabels() + ax.get_yticklabels():
            assert tick.get_fontsize() >= SIZES["tick"]
    assert fig.legends or cbars, "neither a legend nor a colour bar"
    for leg in fig.legends:
        assert all(t.get_fontsize() >= SIZES["tick"] for t in leg.get_texts())
    texts = _texts(fig)
    assert not [t for t in texts if RAW.search(t)], texts
    assert not [t for t in texts if re.search(r"eq:|fig:|tab:", t)]


def _legend_labels(fig: Figure) -> list[str]:
    return [t.get_text() for leg in fig.legends for t in leg.get_texts()]


def test_two_sided_map_figure_from_a_real_map(fractions):
    m = fractions.maps[0]
    assert m.N == 0 and m.certified_but_unstable == 0 and not m.exact[:, 0].any()
    fig = pa.two_sided_map_figure(m)
    _check_style(fig)
    labels = _legend_labels(fig)
    assert {"exactly unstable", "certified and exactly stable"} <= set(labels)
    assert "certified but exactly unstable" not in labels  # no such cell: not listed
    mesh = fig.axes[0].collections[0]
    codes = np.asarray(mesh.get_array()).reshape(len(KIS), len(KPS))
    assert np.all(codes[0] == 0)  # ki < 0: exactly unstable everywhere
    assert "N = 0" in fig.axes[0].get_title() and "rigorous" in fig.axes[0].get_title()


def test_two_sided_map_flags_certified_but_unstable_cells():
    kp, ki = np.array([0.0, 1.0]), np.array([1.0, 10.0, 100.0])
    cert = np.array([[True, False, False], [True, True, False]])
    exact = np.array([[True, True, False], [False, True, False]])
    verdicts = np.array([["feasible", "infeasible", "inconclusive"],
                         ["feasible", "feasible", "infeasible"]])
    m = region.TwoSidedMap(2, "printed", 0.0, kp, ki, verdicts, cert, exact)
    assert m.certified_but_unstable == 1
    fig = pa.two_sided_map_figure(m)
    _check_style(fig)
    labels = _legend_labels(fig)
    assert "certified but exactly unstable" in labels and "LMI inconclusive" in labels
    assert "1 certified cell unstable" in fig.axes[0].get_title()
    assert fig.axes[0].get_yscale() == "log"  # ki > 0 over two decades
    codes = np.asarray(fig.axes[0].collections[0].get_array()).reshape(3, 2)
    assert codes.T.tolist() == [[2, 1, 0], [3, 2, 0]]
    edges = fig.axes[0].collections[0].get_coordinates()[:, 0, 1]
    assert np.allclose(np.log10(edges), [-0.5, 0.5, 1.5, 2.5])  # equal cells on the log axis


def test_certified_fraction_figure(fractions):
    fig = pa.certified_fraction_figure(fractions)
    _check_style(fig)
    line = fig.axes[0].get_lines()[0]
    assert list(line.get_xdata()) == [0, 1]
    assert np.allclose(line.get_ydata(), 100 * np.array(fractions.certified_fraction))
    # an empty exact region gives a nan fraction: a gap, not an error
    empty = region.TwoSidedMap(3, "rigorous", 0.0, KPS, KIS, np.full((3, 3), "infeasible"),
                               np.zeros((3, 3), bool), np.zeros((3, 3), bool))
    fig = pa.certified_fraction_figure(region.OrderFractions(fractions.maps + (empty,)))
    y = fig.axes[0].get_lines()[0].get_ydata()
    assert y.size == 3 and np.isnan(y[-1]) and np.isfinite(y[:2]).all()


def test_critical_speed_figure_at_the_paper_gains(critical):
    assert critical.status == "crossing" and 5.0 < critical.omega0_critical < 7.0
    om, roots = pa.rightmost_sweep(critical, np.linspace(4.0, 8.0, 9))
    assert om.size == 9 and np.all(np.diff(roots.real) < 0)  # damping grows with Omega0
    assert roots[0].real > 0 > roots[-1].real
    fig = pa.critical_speed_figure(critical, (om, roots))
    _check_style(fig)
    top, bottom = fig.axes
    assert np.allclose(top.get_lines()[0].get_ydata(), roots.real)
    assert any(math.isclose(ln.get_xdata()[0], critical.omega0_critical) for ln in
               top.get_lines() if ln.get_marker() == "o")
    assert np.allclose(bottom.get_lines()[0].get_ydata(), roots.imag / (2 * np.pi))
    assert any("rad/s" in lab for lab in _legend_labels(fig))
    assert [t.get_text() for t in bottom.texts] == [f"{critical.frequency_hz:.3g} Hz"]


def test_critical_speed_figure_default_sweep_and_gaps(critical):
    fig = pa.critical_speed_figure(critical)  # computes its own sweep around Omega0*
    x = fig.axes[0].get_lines()[0].get_xdata()
    assert x.min() == pytest.approx(critical.omega0_critical / 2)
    roots = np.array([0.1 + 10j, complex(np.nan, np.nan), complex(np.inf, 1.0), -0.1 + 10j])
    none = hopf.CriticalSpeed(1e-3, 10.0, math.nan, math.nan, (math.nan, math.nan),
                              complex(math.nan, math.nan), 0.0, "unstable at every speed", ())
    fig = pa.critical_speed_figure(none, ([3.0, 4.0, 5.0, np.inf], roots))
    _check_style(fig)
    y = fig.axes[0].get_lines()[0].get_ydata()
    assert y.size == 4 and np.isnan(y[1:3]).all() and y[0] == 0.1
    assert np.isnan(fig.axes[0].get_lines()[0].get_xdata()[3])


def test_critical_map_figure():
    cm = hopf.critical_map([5e-4, 1e-3], [5.0, 10.0], progress=False)
    fig = pa.critical_map_figure(cm, marker=(1e-3, 10.0))
    _check_style(fig)
    assert len(_colourbars(fig)) == 1
    assert "rad/s" in _colourbars(fig)[0].get_ylabel()
    mesh = fig.axes[0].collections[-1]
    assert np.allclose(np.ma.filled(mesh.get_array(), np.nan).ravel(), cm.omega0_critical.T.ravel())
    # non-finite and non-crossing cells are gaps in the colour map, named in the legend
    status = np.array([["crossing", "stable at every speed"], ["crossing",
                       "unstable at every speed"]])
    vals = np.array([[np.inf, 0.0], [5.7, np.nan]])
    synth = hopf.CriticalMap(cm.kps, cm.kis, vals, np.full((2, 2), 0.25), status)
    fig = pa.critical_map_figure(synth)
    _check_style(fig)
    data = fig.axes[0].collections[-1].get_array()
    assert np.ma.count(data) == 1 and float(np.ma.max(data)) == 5.7
    assert {"stable at every speed", "unstable at every speed / no value"} <= set(
        _legend_labels(fig))


def test_basin_figure_from_short_runs():
    b = hopf.basin(Gains(1e-3, 10.0), [6.0, 12.0], [0.1, 1.0], t_end=10.0, cells=16)
    assert b.converged.shape == (2, 2) and np.isfinite(b.initial_norm).all()
    fig = pa.basin_figure(b, bound_H=177.6, attractor_H=19.1)
    _check_style(fig)
    ax = fig.axes[0]
    labels = _legend_labels(fig)
    assert any("certified bound" in lab for lab in labels)
    assert any("attractor" in lab for lab in labels)
    assert any(math.isclose(ln.get_ydata()[0], 177.6) for ln in ax.get_lines()
               if len(ln.get_ydata()) == 2 and ln.get_linestyle() == "-")
    runs = sum(len(ln.get_xdata()) for ln in ax.get_lines() if ln.get_marker() in ("o", "x"))
    assert runs == 4


def test_basin_figure_bound_only_where_computed():
    b = hopf.basin(Gains(1e-3, 10.0), [4.0, 6.0, 12.0], [0.1], t_end=10.0, cells=16)
    fig = pa.basin_figure(b, bound_H={6.0: 170.0, 12.0: 150.0, 4.0: math.inf})
    ln = [ln for ln in fig.axes[0].get_lines() if "certified bound" in ln.get_label()]
    assert len(ln) == 1  # one curve through the computed set points, no line across
    assert list(ln[0].get_xdata()) == [6.0, 12.0] and list(ln[0].get_ydata()) == [170.0, 150.0]


def test_basin_figure_non_finite_values_are_gaps():
    om, amp = np.array([4.0, 8.0, 16.0]), np.array([0.1, 1.0])
    conv = np.array([[False, False], [True, False], [True, True]])
    norm = np.array([[np.inf, 24.0], [2.4, 24.0], [np.nan, 24.0]])
    b = hopf.Basin(1e-3, 10.0, om, amp, conv, np.zeros((3, 2)), norm,
                   np.array([0.1, 1.0, np.nan]), np.array([False, True, True]), math.nan,
                   10.0, 16)
    fig = pa.basin_figure(b, bound_H=math.inf)
    _check_style(fig)
    lines = {ln.get_label(): ln for ln in fig.axes[0].get_lines()}
    assert not any("certified bound" in lab for lab in lines)  # an infinite bound: not drawn
    edge = lines["basin boundary"].get_ydata()
    assert edge[1] == 24.0 and np.isnan(edge[2])  # all converge at 16 rad/s: a gap
    assert np.isnan(edge[0])  # the boundary run's norm is infinite: a gap
    y = lines["returns to the equilibrium"].get_ydata()
    assert y.size == 3 and np.isnan(y).sum() == 1


def test_bound_vs_attractor_figure():
    om = np.array([3.0, 5.0, 10.0, 25.0])
    bounds = np.array([180.0, np.inf, 150.0, 5.0])
    attractor = np.array([25.0, 19.1, np.nan, 6.0])
    fig = pa.bound_vs_attractor_figure(om, bounds, attractor, method="Theorem 2")
    _check_style(fig)
    top, bottom = fig.axes
    b_line = top.get_lines()[0]
    assert b_line.get_ydata().size == 4 and np.isnan(b_line.get_ydata()[1])
    ratio = bottom.get_lines()[0].get_ydata()
    assert ratio[0] == pytest.approx(7.2) and np.isnan(ratio[1:3]).all()
    assert "bound below the attractor (a bug)" in _legend_labels(fig)  # 5 < 6 at 25 rad/s
    assert "certified bound (Theorem 2)" in _legend_labels(fig)
    with pytest.raises(ValueError, match="same length"):
        pa.bound_vs_attractor_figure(om, bounds[:2], attractor, method="x")
