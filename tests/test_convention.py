"""The one calling convention of the analysis functions, checked from their signatures.

The convention (``drilltutor.operating``'s module docstring):

1. ``N``, where a function has one as a positional parameter, comes first;
2. then the operating point as one object (``point``: an ``OperatingPoint``; ``gains``: a
   ``Gains`` or a point), positional;
3. the function's own data (a grid, ``s``, a frequency grid) follows;
4. the parameters (``params``, ``lp``, ``friction``, ...) and the options are keyword only;
   no gain (``kp``, ``ki``, ``g_kp``) is ever positional, and no analysis function takes
   ``kp`` and ``ki`` as two loose numbers (keyword or not).

Every public function of every public module is checked (the inventory of
``tests/test_meta.py``).  Two families keep their own shape: the exercise checkers take the
student's answer first and every datum by keyword (``check_x(answer, *, N=, gains=,
params=)``), so their point is keyword only; the explorers and widget factories, whose
``kp=``/``ki=`` are the axes of a precomputed grid (tuples, keyword only), are exempt from the
last clause.  Functions not yet moved are listed in :data:`PENDING` (a ratchet: a new
violation fails, and so does an entry that no longer violates).
``test_the_rules_catch_the_old_forms`` shows that the checks fail on the old signatures.
"""

from __future__ import annotations

import importlib
import inspect

import pytest
from test_meta import PUBLIC_OBJECTS  # the inventory of public functions

#: parameters and options that must be keyword only
KEYWORD_ONLY = {"params", "lp", "friction", "options", "limits", "executor", "progress",
                "form", "mu", "convention", "tol", "opts_kw"}
#: gains that must never be positional
GAIN_NAMES = {"kp", "ki", "g_kp"}
#: the operating point's parameter names
POINT_NAMES = {"point", "gains"}
#: modules whose ``kp``/``ki`` keywords are grid axes (tuples of values), not one loop
GRID_MODULES = ("drilltutor.explorers", "drilltutor.widgets", "drilltutor.explorer")


def _functions() -> list[tuple[str, str]]:
    return [(m, n) for m, n in PUBLIC_OBJECTS
            if inspect.isfunction(getattr(importlib.import_module(m), n))]


def violations(func, module: str = "") -> list[str]:
    """Every way ``func``'s signature breaks the convention (empty: it follows it)."""
    name = func.__name__
    if name.startswith(("as_", "check_")) and not module.startswith("drilltutor.exercises"):
        return []  # a validator takes what it validates: check_gains(kp, ki), as_limits(limits)
    sig = inspect.signature(func)
    params = [p for p in sig.parameters.values()
              if p.kind not in (p.VAR_POSITIONAL, p.VAR_KEYWORD)]
    positional = [p.name for p in params
                  if p.kind in (p.POSITIONAL_ONLY, p.POSITIONAL_OR_KEYWORD)]
    names = [p.name for p in params]
    out = []
    for name in positional:
        if name in KEYWORD_ONLY:
            out.append(f"{name!r} is positional (must be keyword only)")
        if name in GAIN_NAMES:
            out.append(f"gain {name!r} is positional (pass Gains or an OperatingPoint)")
    if "N" in positional and positional[0] != "N":
        out.append(f"'N' is positional #{positional.index('N') + 1} (must be first)")
    checker = func.__name__.startswith("check_") and module.startswith("drilltutor.exercises")
    for name in POINT_NAMES & set(names):
        if checker:
            if name in positional:
                out.append(f"checker takes {name!r} positionally (data are keyword only)")
        elif name not in positional:
            out.append(f"{name!r} is keyword only (must be positional, after N)")
        elif positional.index(name) != (1 if positional[0] == "N" else 0):
            out.append(f"{name!r} is positional #{positional.index(name) + 1} "
                       "(must follow N, or come first)")
    if {"kp", "ki"} <= set(names) and not module.startswith(GRID_MODULES):
        out.append("takes kp and ki separately (take gains=Gains(kp, ki) or a point)")
    return out


#: public functions not yet moved to the convention: empty since issue 19 (every public
#: function follows it); a function that cannot must be made private or justified here
PENDING: set[str] = set()


@pytest.mark.parametrize("module, name", _functions())
def test_public_function_follows_the_convention(module, name):
    func = getattr(importlib.import_module(module), name)
    problems = violations(func, module)
    if f"{module}.{name}" in PENDING:
        assert problems, f"{module}.{name} follows the convention now: remove it from PENDING"
        return
    assert not problems, f"{module}.{name}{inspect.signature(func)}: " + "; ".join(problems)


def test_pending_lists_public_functions():
    assert PENDING <= {f"{m}.{n}" for m, n in _functions()}


def test_the_analysis_functions_are_checked():
    checked = {n for _, n in _functions()}
    for name in ("stability", "decay_rate", "stability_map", "build_matrices",
                 "practical_bound", "bound_curve", "build_practical", "best_bound",
                 "rightmost_roots", "spectral_verdict", "true_decay_rate",
                 "characteristic_function", "critical_omega0", "two_sided_map", "simulate",
                 "sweep_omega0", "equilibrium", "mu_max", "delay_robust", "kp_delay_bound",
                 "H_DPM", "bode_models", "check_decay_rate", "lyapunov_along"):
        assert name in checked, name


# the old forms (before issue 19), as signatures: each must be caught
def _old_stability(N, kp, ki, *, mu=0.0, params=None): ...
def _old_rightmost_roots(params, kp, ki, *, re_min=-0.6): ...
def _old_critical_omega0(kp, ki, *, params=None): ...
def _old_stability_map(kps, kis, N, *, mu=0.0): ...
def _old_mu_max(params=None, kp=1e-3): ...
def _old_equilibrium(params=None, point=None): ...
def _old_practical_bound(N=5, point=None, options=None, *, params=None): ...
def _old_lyapunov_along(pm, cert, point, *, ic="large"): ...
def _old_check_decay_rate(answer, *, N, kp=1e-3, ki=10.0, params=None): ...
def _old_H_DPM(s, params=None): ...
def _new_stability(N, gains=None, *, mu=0.0, params=None): ...
def _new_rightmost_roots(gains=None, *, params=None, re_min=-0.6): ...
def _new_characteristic_function(gains, s, *, params=None): ...


@pytest.mark.parametrize("old", [
    _old_stability, _old_rightmost_roots, _old_critical_omega0, _old_stability_map,
    _old_mu_max, _old_equilibrium, _old_practical_bound, _old_lyapunov_along,
    _old_check_decay_rate, _old_H_DPM])
def test_the_rules_catch_the_old_forms(old):
    assert violations(old, "drilltutor"), old.__name__


@pytest.mark.parametrize("new", [_new_stability, _new_rightmost_roots,
                                 _new_characteristic_function])
def test_the_rules_accept_the_convention(new):
    assert violations(new, "drilltutor") == []
