"""One style for every figure: book width, readable text, labelled axes with units, legends
outside the data, no raw paper label in any text."""

import re

import numpy as np
import pytest
from matplotlib.figure import Figure

from drilltutor.lumped import simulate_lumped
from drilltutor.operating import OperatingPoint
from drilltutor.plots import friction, legendre, models, practical, theorem1
from drilltutor.plots._style import SIZES, WIDTH

RAW = re.compile(r"\b(?:eq|tab|fig|lem|lemma|theo|cor|coro|sec|def|rem):[A-Za-z]")


class _B:
    def __init__(self, x):
        self.X_bound, self.which_eps, self.tau0 = x, "printed", 0.01


class _Curve:
    parameter = "ki"
    values = (1.0, 5.0, 10.0)
    bounds = (_B(20.0), _B(25.0), _B(np.inf))

    @property
    def x_bound(self):
        return np.array([b.X_bound for b in self.bounds])


def _figures():
    t = np.linspace(0, 10, 60)
    kp, ki = np.linspace(0, 3e-3, 4), np.logspace(-1, 1, 5)
    ok = np.outer(kp < 2e-3, ki < 5)
    return {
        "torque": lambda: friction.torque_figure(),
        "lumped": lambda: models.lumped_figure(
            simulate_lumped(OperatingPoint(5.0), t_end=3.0, n_out=200)),
        "family": lambda: legendre.plot_legendre_family(4),
        "projection": lambda: legendre.plot_projection(3, "step", N_max=10),
        "hierarchy": lambda: theorem1.hierarchy_figure(
            [0, 1, 2], {"rigorous": [1e-3, 4e-3, 7e-3]}, mu_max=7.7e-3, paper={1: 4e-3}),
        "energy": lambda: theorem1.energy_figure(t, np.exp(-0.1 * t), {"mu": 0.05}),
        "kpki": lambda: theorem1.kpki_figure(kp, ki, {"certified, N = 2": ok}, true_ok=ok),
        "spectrum": lambda: theorem1.spectrum_figure([-0.06 + 1.6j], mu_max=7.7e-3,
                                                     gamma_t=0.27),
        "delay": lambda: theorem1.delay_figure([1e-3, 1e-2], {"kp = 1e-3": [-0.1, 0.1]}),
        "bound": lambda: practical.plot_bound_curve({"N = 3": _Curve()}),
    }


@pytest.mark.parametrize("name", list(_figures()))
def test_figure_follows_the_book_style(name):
    fig = _figures()[name]()
    assert isinstance(fig, Figure)
    assert abs(fig.get_figwidth() - WIDTH) < 0.01
    assert fig.get_layout_engine() is not None  # constrained: nothing clipped
    fig.canvas.draw()
    texts = []
    for ax in fig.axes:
        assert ax.get_xlabel().strip(), f"{name}: x axis without a label"
        assert ax.get_ylabel().strip(), f"{name}: y axis without a label"
        for lab in (ax.get_xlabel(), ax.get_ylabel()):
            assert re.search(r"\[.*\]|\(normalised\)|index", lab), f"{name}: no unit in {lab!r}"
        assert ax.get_legend() is None, f"{name}: legend inside the axes"
        for tick in ax.get_xticklabels() + ax.get_yticklabels():
            assert tick.get_fontsize() >= SIZES["tick"]
        assert ax.xaxis.label.get_fontsize() >= SIZES["tick"]
        texts += [ax.get_title(), ax.get_xlabel(), ax.get_ylabel()]
    for leg in fig.legends:
        texts += [t.get_text() for t in leg.get_texts()]
        assert all(t.get_fontsize() >= SIZES["tick"] for t in leg.get_texts())
    raw = [t for t in texts if RAW.search(t)]
    assert not raw, f"{name}: raw paper labels {raw}"


def test_kpki_map_has_a_legend_and_no_black():
    fig = _figures()["kpki"]()
    labels = [t.get_text() for leg in fig.legends for t in leg.get_texts()]
    assert {"certified", "not certified"} <= set(labels)
    mesh = fig.axes[0].collections[0]
    colours = mesh.cmap(np.linspace(0, 1, 2))
    assert np.all(colours[:, :3].sum(axis=1) > 0.3)  # no black region


def test_animation_is_readable_and_described():
    from drilltutor.models import Filippov, SaveAt, simulate

    r = simulate(scheme=Filippov(20), t_end=2.0, save=SaveAt(profiles_every=10))
    html = models.profile_animation_html(r, frames=5)
    assert 'aria-label="Animation: angular speed along the pipe' in html
    assert 'class="dt-kf-play"' in html and "dt-kernelfree" in html
    assert len(html) < 60_000  # vector frames: a few kB each, not PNGs
    with pytest.raises(ValueError):
        models.profile_animation_html(r, frames=1)
