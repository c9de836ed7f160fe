"""Sharper certified stick-slip bounds (beyond the paper's Theorem 2).

:func:`best_bound` returns the tightest bound on ``||X - X_inf||_H`` over the attractor that
the library can certify (re-verified with numpy eigenvalues); :func:`compare_methods` runs
every method of :data:`METHODS` and compares it with the simulated attractor.  The new LMI
and its derivation are in :mod:`drilltutor.sharp._modes`; the slope-restricted (Zames-Falb
filter) extension is in :mod:`drilltutor.sharp._slope`; :func:`necessary_radius` estimates,
from simulated trajectories, how low any certificate of these families can get
(:mod:`drilltutor.sharp._necessary`; an estimate, not a proof).
"""

from ._methods import BEST_METHODS as BEST_METHODS
from ._methods import METHODS as METHODS
from ._methods import TAU0_FRACTIONS as TAU0_FRACTIONS
from ._methods import BestBound as BestBound
from ._methods import MethodResult as MethodResult
from ._methods import best_bound as best_bound
from ._methods import bound_lure as bound_lure
from ._methods import bound_modes as bound_modes
from ._methods import bound_nested as bound_nested
from ._methods import bound_piecewise as bound_piecewise
from ._methods import bound_shifted as bound_shifted
from ._methods import bound_slope as bound_slope
from ._methods import bound_stick as bound_stick
from ._methods import run_method as run_method
from ._modes import ModeCertificate as ModeCertificate
from ._modes import ModeOptions as ModeOptions
from ._modes import radius_from_certificate as radius_from_certificate
from ._modes import solve_modes as solve_modes
from ._modes import verify_modes as verify_modes
from ._necessary import NecessaryBound as NecessaryBound
from ._necessary import necessary_radius as necessary_radius
from ._nested import NestedCertificate as NestedCertificate
from ._nested import NestedOptions as NestedOptions
from ._nested import radius_nested as radius_nested
from ._nested import solve_nested as solve_nested
from ._nested import verify_nested as verify_nested
from ._simcheck import IC_NAMES as IC_NAMES
from ._simcheck import Attractor as Attractor
from ._simcheck import LyapunovTrace as LyapunovTrace
from ._simcheck import lyapunov_along as lyapunov_along
from ._simcheck import mode_facts_along as mode_facts_along
from ._simcheck import simulated_attractor as simulated_attractor
from ._simcheck import slope_facts_along as slope_facts_along
from ._simcheck import slope_lyapunov_along as slope_lyapunov_along
from ._slope import SlopeCertificate as SlopeCertificate
from ._slope import SlopeOptions as SlopeOptions
from ._slope import radius_slope as radius_slope
from ._slope import solve_slope as solve_slope
from ._slope import verify_slope as verify_slope
from ._table import MethodRow as MethodRow
from ._table import MethodsTable as MethodsTable
from ._table import compare_methods as compare_methods

__all__ = [
    "BEST_METHODS", "METHODS", "TAU0_FRACTIONS", "BestBound", "MethodResult", "best_bound",
    "bound_lure", "bound_modes", "bound_piecewise", "bound_shifted", "bound_slope",
    "bound_stick",
    "run_method", "ModeCertificate", "ModeOptions", "radius_from_certificate", "solve_modes",
    "verify_modes", "IC_NAMES", "Attractor", "LyapunovTrace", "lyapunov_along",
    "simulated_attractor", "mode_facts_along", "MethodRow", "MethodsTable", "compare_methods",
    "SlopeCertificate", "SlopeOptions", "radius_slope", "solve_slope", "verify_slope",
    "slope_facts_along", "slope_lyapunov_along", "NecessaryBound", "necessary_radius",
    "bound_nested", "NestedCertificate", "NestedOptions", "radius_nested", "solve_nested",
    "verify_nested",
]
