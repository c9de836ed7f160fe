"""drilltutor: stability of a PI-controlled drilling pipe under friction.

A teaching companion to Barreau, Gouaisbaut & Seuret, *Practical Stability Analysis of a
Drilling Pipe under Friction with a PI-Controller*.

The public API, by layer (each layer imports only from those before it):

* foundation: :class:`OperatingPoint`, :data:`PAPER_POINT`, :class:`Gains`, :data:`PAPER_GAINS`,
  :class:`Limits`, :func:`map_jobs`, the errors (:class:`DrilltutorError`,
  :class:`ParameterError`, ...),
  the paper's printed numbers :data:`PRINTED` and labels :func:`ref`;
* parameters: :class:`PhysicalParameters`, :class:`FrictionParameters`,
  :class:`LumpedParameters`, :func:`normalize`, :func:`mu_max`, :func:`kp_delay_bound`;
* friction and models: :class:`FrictionLaw`, :func:`simulate` with its schemes
  (:class:`Filippov`, :class:`FirstOrder`), :class:`SaveAt`, :class:`TorsionalModel`, the
  initial conditions (:class:`Rest`, :class:`AtEquilibrium`, :class:`Perturbed`,
  :class:`EnergyTest`), :func:`sweep_omega0`, :func:`equilibrium`, :func:`simulate_lumped`,
  :func:`H_DPM`, :func:`H_LPM`, :func:`bode_models`;
* analysis: :func:`stability`, :func:`decay_rate`, :func:`stability_map` (Theorem 1),
  :func:`rightmost_roots`, :func:`true_decay_rate`, :func:`spectral_verdict` (the exact
  spectrum), :func:`critical_omega0` (where the equilibrium loses stability),
  :func:`two_sided_map` (certified vs exact region), :func:`practical_bound`,
  :func:`bound_curve` with the presets :data:`PAPER` and :data:`STICK_VALID` (Theorem 2),
  :func:`best_bound`, :func:`compare_methods` (sharper certified bounds);
* the paper's experiments: :mod:`drilltutor.experiments`, and :func:`paper_numbers`.

Public sub-packages hold the rest: ``drilltutor.experiments``, ``drilltutor.plots``
(matplotlib), ``drilltutor.legendre``, ``drilltutor.friction``, ``drilltutor.widgets``,
``drilltutor.tables``.  ``import drilltutor`` loads only the foundation (the first bullet
and the parameters); every other name is imported on first use, so that the command line
starts fast, and heavy libraries (cvxpy, sympy, matplotlib) load only when a solve or a
plot needs them.  The one list of the public names is the type stub ``__init__.pyi``
(read by type checkers and, at import, by this module).
"""

from __future__ import annotations

from . import _startup  # first: Ctrl-C while the command line imports exits with 130

_startup.install()

import ast  # noqa: E402
import importlib  # noqa: E402
from pathlib import Path  # noqa: E402
from typing import Any  # noqa: E402

__version__ = "0.1.0"

#: modules that load with the package (cheap, no heavy library): the foundation
_EAGER = ("errors", "limits", "operating", "paper", "parallel", "parameters")


def _public_names() -> dict[str, str]:
    """``{name: module}`` from the stub ``__init__.pyi`` (its ``from .m import n as n`` lines)."""
    tree = ast.parse((Path(__file__).parent / "__init__.pyi").read_text(encoding="utf-8"))
    return {a.asname or a.name: node.module for node in tree.body
            if isinstance(node, ast.ImportFrom) and node.level == 1 and node.module
            for a in node.names}


_NAMES = _public_names()
__all__ = list(_NAMES)
for _name, _module in _NAMES.items():
    if _module in _EAGER:
        globals()[_name] = getattr(importlib.import_module(f".{_module}", __name__), _name)
del _name, _module


def __getattr__(name: str) -> Any:
    module = _NAMES.get(name)
    if module is None:
        raise AttributeError(f"module 'drilltutor' has no attribute {name!r}")
    value = getattr(importlib.import_module(f".{module}", __name__), name)
    globals()[name] = value  # later look-ups skip this function
    return value


def __dir__() -> list[str]:
    return sorted(set(globals()) | set(__all__))
