"""drilltutor: stability of a PI-controlled drilling pipe under friction.

A teaching companion to Barreau, Gouaisbaut & Seuret, *Practical Stability Analysis of a
Drilling Pipe under Friction with a PI-Controller*.

The public API, by layer (each layer imports only from those before it):

* parameters: :class:`PhysicalParameters`, :class:`FrictionParameters`,
  :class:`LumpedParameters`, :func:`normalize`, :func:`mu_max`, :func:`kp_delay_bound`;
* models: ``drilltutor.simulate.simulate``, :func:`simulate_batch`, :func:`sweep_omega0`,
  :func:`equilibrium`, :func:`simulate_lumped`, :func:`H_DPM`, :func:`bode_models`;
* analysis: :func:`stability`, :func:`decay_rate`, :func:`stability_map` (Theorem 1),
  :func:`rightmost_roots`, :func:`true_decay_rate` (the exact spectrum),
  :func:`practical_bound`, :func:`bound_curve` (Theorem 2), :func:`paper_numbers`.

Sub-modules (``drilltutor.legendre``, ``drilltutor.friction``, ``drilltutor.plots``, ...)
hold the rest.  Heavy modules (cvxpy, sympy) load on first use.
"""

from __future__ import annotations

import importlib
from typing import Any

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

_LAZY = {
    "simulate_batch": "simulate",
    "sweep_omega0": "simulate",
    "equilibrium": "simulate",
    "SimulationResult": "simulate",
    "simulate_lumped": "lumped",
    "H_DPM": "frequency",
    "bode_models": "frequency",
    "stability": "theorem1",
    "decay_rate": "theorem1",
    "stability_map": "theorem1",
    "rightmost_roots": "spectrum",
    "true_decay_rate": "spectrum",
    "practical_bound": "practical",
    "bound_curve": "practical",
    "paper_numbers": "report",
}

__all__ = [
    "FrictionParameters",
    "LumpedParameters",
    "NormalizedParameters",
    "PhysicalParameters",
    "kp_delay_bound",
    "mu_max",
    "normalize",
    "__version__",
    *sorted(_LAZY),
]


def __getattr__(name: str) -> Any:
    module = _LAZY.get(name)
    if module is None:
        raise AttributeError(f"module 'drilltutor' has no attribute {name!r}")
    return getattr(importlib.import_module(f".{module}", __name__), name)


def __dir__() -> list[str]:
    return sorted(set(globals()) | set(_LAZY))
