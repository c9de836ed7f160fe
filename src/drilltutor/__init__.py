"""drilltutor: stability of a PI-controlled drilling pipe under friction.

A teaching companion to Barreau, Gouaisbaut & Seuret, *Practical Stability Analysis of a
Drilling Pipe under Friction with a PI-Controller*.
"""

from .parameters import (
    FrictionParameters,
    LumpedParameters,
    NormalizedParameters,
    PhysicalParameters,
    kp_delay_bound,
    mu_max,
    normalize,
)

__version__ = "0.1.0"

__all__ = [
    "FrictionParameters",
    "LumpedParameters",
    "NormalizedParameters",
    "PhysicalParameters",
    "kp_delay_bound",
    "mu_max",
    "normalize",
    "__version__",
]
