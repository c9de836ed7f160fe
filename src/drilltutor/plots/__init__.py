"""Figures of the book, one module per topic; every function returns a matplotlib Figure.

Figures are built with :class:`matplotlib.figure.Figure` (no pyplot state), so a notebook
displays exactly the figure it asks for and nothing leaks between cells.  All share one
style (:mod:`._style`): 7 in wide, 12.5-14.5 pt text, constrained layout, legends outside the data;
IPython shows each with its phone rendering (:mod:`._phone`).  Every figure function is
importable from here (``from drilltutor.plots import lumped_figure``).
"""

from matplotlib.figure import Figure as _Figure

from .analysis import basin_figure as basin_figure
from .analysis import bound_vs_attractor_figure as bound_vs_attractor_figure
from .analysis import certified_fraction_figure as certified_fraction_figure
from .analysis import critical_map_figure as critical_map_figure
from .analysis import critical_speed_figure as critical_speed_figure
from .analysis import rightmost_sweep as rightmost_sweep
from .analysis import two_sided_map_figure as two_sided_map_figure
from .friction import torque_figure as torque_figure
from .legendre import plot_legendre_family as plot_legendre_family
from .legendre import plot_lemma_convergence as plot_lemma_convergence
from .legendre import plot_lemma_residuals as plot_lemma_residuals
from .legendre import plot_projection as plot_projection
from .models import bifurcation_figure as bifurcation_figure
from .models import bode_figure as bode_figure
from .models import energy_figure as energy_figure
from .models import lumped_figure as lumped_figure
from .models import profile_animation_html as profile_animation_html
from .models import profiles_figure as profiles_figure
from .models import run_figure as run_figure
from .models import runs_figure as runs_figure
from .practical import plot_attractor_vs_bound as plot_attractor_vs_bound
from .practical import plot_bound_curve as plot_bound_curve
from .practical import plot_energy_vs_bound as plot_energy_vs_bound
from .practical import plot_sector_check as plot_sector_check
from .practical import plot_tau0_trace as plot_tau0_trace
from .practical import plot_xbound_order as plot_xbound_order
from .reproduce import comparison_figure as comparison_figure
from .reproduce import simulation_figure as simulation_figure
from .reproduce import table_figure as table_figure
from .theorem1 import certificate_figure as certificate_figure
from .theorem1 import decay_energy_figure as decay_energy_figure
from .theorem1 import delay_figure as delay_figure
from .theorem1 import hierarchy_figure as hierarchy_figure
from .theorem1 import kpki_figure as kpki_figure
from .theorem1 import spectrum_figure as spectrum_figure


def _register_ipython_png() -> None:
    """Let IPython show a bare ``Figure`` (made without pyplot) as a PNG output, carrying
    its phone rendering in the output's metadata (:mod:`._phone`)."""
    try:
        from IPython import get_ipython
    except ImportError:  # plots work without IPython
        return
    shell = get_ipython()
    if shell is None:
        return
    from ._phone import figure_png_bundle

    shell.display_formatter.formatters["image/png"].for_type(_Figure, figure_png_bundle)


_register_ipython_png()

__all__ = [
    "two_sided_map_figure",
    "certified_fraction_figure",
    "rightmost_sweep",
    "critical_speed_figure",
    "critical_map_figure",
    "basin_figure",
    "bound_vs_attractor_figure",
    "torque_figure",
    "plot_legendre_family",
    "plot_projection",
    "plot_lemma_residuals",
    "plot_lemma_convergence",
    "lumped_figure",
    "run_figure",
    "runs_figure",
    "energy_figure",
    "bode_figure",
    "bifurcation_figure",
    "profiles_figure",
    "profile_animation_html",
    "plot_xbound_order",
    "plot_bound_curve",
    "plot_tau0_trace",
    "plot_energy_vs_bound",
    "plot_attractor_vs_bound",
    "plot_sector_check",
    "table_figure",
    "simulation_figure",
    "comparison_figure",
    "spectrum_figure",
    "decay_energy_figure",
    "delay_figure",
    "hierarchy_figure",
    "kpki_figure",
    "certificate_figure",
]
