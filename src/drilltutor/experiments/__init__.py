"""The paper's experiments, in one place: every table and figure the paper computes.

One function per experiment, grouped by section of the paper; each takes a
:class:`Resolution` (:data:`QUICK` or :data:`FULL`, the only place the grids live; ``None``
means quick) and, where it sweeps, an optional ``concurrent.futures.Executor`` (a process
pool or a ``dask.distributed`` client's ``get_executor()``), and returns a frozen result
object.  ``drilltutor.report`` (numbers.json, the paper-vs-drilltutor comparison),
``drilltutor reproduce`` and the book's chapters all call these functions.

* linear analysis (:mod:`.linear`): :func:`normalized_table` (Table III),
  :func:`decay_limits` (Eq. (23) and Section IV-C), :func:`decay_table` (Table IV),
  :func:`bode_models` (Fig. 4), :func:`linear_energy` (Fig. 5), :func:`kpki_map` (Fig. 6);
* simulations (:mod:`.simulations`): :func:`basin_runs` (Fig. 7a),
  :func:`high_speed_run` (Fig. 7b), :func:`stick_slip_runs` (Fig. 7c);
* practical stability (:mod:`.practical`): :func:`xbound_order` (Fig. 8),
  :func:`xbound_omega0` (Fig. 9), :func:`energy_vs_bound` (Fig. 10),
  :func:`best_ki` (Fig. 11a), :func:`best_kp` (Fig. 11b);
* stored results (:mod:`.stored`): the heaviest computations of the book, written to
  ``book/data`` by ``python -m drilltutor.experiments store NAME`` and read back by
  :func:`load_stored`.
"""

from __future__ import annotations

from ._resolution import FULL as FULL
from ._resolution import QUICK as QUICK
from ._resolution import Resolution as Resolution
from ._resolution import resolution as resolution
from .linear import BodeModels as BodeModels
from .linear import DecayLimits as DecayLimits
from .linear import DecayTable as DecayTable
from .linear import KpKiMap as KpKiMap
from .linear import LinearEnergy as LinearEnergy
from .linear import NormalizedTable as NormalizedTable
from .linear import bode_models as bode_models
from .linear import decay_limits as decay_limits
from .linear import decay_table as decay_table
from .linear import kpki_map as kpki_map
from .linear import linear_energy as linear_energy
from .linear import normalized_table as normalized_table
from .practical import FIG9_TAU0 as FIG9_TAU0
from .practical import PRINTED_PROCEDURE as PRINTED_PROCEDURE
from .practical import RIGOROUS_STICK as RIGOROUS_STICK
from .practical import BestKi as BestKi
from .practical import BestKp as BestKp
from .practical import BoundOptions as BoundOptions
from .practical import EnergyVsBound as EnergyVsBound
from .practical import XboundOmega0 as XboundOmega0
from .practical import XboundOrder as XboundOrder
from .practical import best_ki as best_ki
from .practical import best_kp as best_kp
from .practical import energy_vs_bound as energy_vs_bound
from .practical import xbound_omega0 as xbound_omega0
from .practical import xbound_order as xbound_order
from .simulations import BasinRuns as BasinRuns
from .simulations import HighSpeedRun as HighSpeedRun
from .simulations import StickSlipRuns as StickSlipRuns
from .simulations import basin_runs as basin_runs
from .simulations import high_speed_run as high_speed_run
from .simulations import stick_slip_runs as stick_slip_runs
from .stored import load_stored as load_stored

__all__ = [
    "FULL", "QUICK", "Resolution", "resolution",
    "BodeModels", "DecayLimits", "DecayTable", "KpKiMap", "LinearEnergy", "NormalizedTable",
    "bode_models", "decay_limits", "decay_table", "kpki_map", "linear_energy",
    "normalized_table",
    "BasinRuns", "HighSpeedRun", "StickSlipRuns", "basin_runs", "high_speed_run",
    "stick_slip_runs",
    "FIG9_TAU0", "PRINTED_PROCEDURE", "RIGOROUS_STICK", "BoundOptions",
    "BestKi", "BestKp", "EnergyVsBound", "XboundOmega0", "XboundOrder",
    "best_ki", "best_kp", "energy_vs_bound", "xbound_omega0", "xbound_order",
    "load_stored",
]
