"""Options of Theorem 2 as one frozen object, and the two named presets.

:data:`PAPER` is the paper's own procedure (the printed LMI of its Eq. (27), step 4's
``eps_P``, the sector conditions of its Lemma 3, ``tau0 = 2 mu_max 0.99^k`` decreasing until
feasible): it reproduces the paper's numbers, but it is not a proof (printed form) and it
bounds ``|z1~|`` only.  :data:`STICK_VALID` is the bound that holds for the true dynamics:
rigorous form, ``eps_1`` of the paper's Eq. (17) (a bound on ``||X~||_H``), sector
conditions that stay true while the bit is stuck, and the optimal ``tau0``.
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from typing import Any

from .. import validate
from ..lmi import DEFAULT_FORM, FORMS
from ._matrices import SECTOR_SETS

__all__ = ["EPS_CHOICES", "TAU0_SEARCHES", "BoundOptions", "PAPER", "STICK_VALID"]

EPS_CHOICES: tuple[str, ...] = ("printed", "eps1")
TAU0_SEARCHES: tuple[str, ...] = ("paper", "optimal")


def _optional(name: str, value, check) -> Any:
    return None if value is None else check(name, value)


@dataclass(frozen=True)
class BoundOptions:
    """How Theorem 2 is solved (validated on construction).

    Parameters
    ----------
    form
        ``"rigorous"`` (``V' + tau0 (V - V_max) <= 0`` on the sector set: a proof) or
        ``"printed"`` (the paper's Eq. (27) as printed).
    which_eps
        ``"printed"`` (step 4's ``eps_P``: bounds ``|z1~|``) or ``"eps1"`` (the paper's
        Eq. (17): bounds ``||X~||_H``).
    sectors
        ``"paper"`` (Lemma 3), ``"stick"`` (valid during stick phases), ``"all"``,
        ``"split"`` or ``"piecewise"`` (see :func:`drilltutor.practical.sector_regions`).
    tau0_search
        ``"paper"``: steps 1-3 of the paper, ``tau0 = 2 mu_max shrink^k`` decreasing until
        feasible; ``"optimal"``: minimise ``X_bound(tau0)`` over ``(0, 2 mu_max)`` (a
        downward sweep to the first bracket, a safeguarded bisection / parabolic / golden
        search on the solver's answer, then a phase-2 solve that maximises the common
        margin at nearly the optimal ``eps``; see ``drilltutor.practical._bound``).
    tau0
        A fixed ``tau0 > 0`` (no search) or ``None``.
    v_max
        The fixed ``V_max`` of step 4 (the bound does not depend on it: homogeneity).
    margin
        Strictness margin of every LMI, relative to the scale of the solution (the problem
        is rescaled so that its blocks are of order one; see the package docstring).
    shrink, max_steps
        The paper's search: factor per step and the bound on the number of steps.
    n_grid
        Points of the optimal search's downward sweep near ``2 mu_max`` (fractions
        ``1 - geomspace(5e-3, 0.5, n_grid)``), continued by a geometric descent until
        the minimum is bracketed.
    breakpoints
        Speeds [rad/s] of the ``"piecewise"`` sector set (``None``: the default set).
    t_min, t_max
        Sector bounds of Lemma 3 [N m] (``None``: from the friction law).
    torque_unit
        Torque unit of the LMI (``None``: ``T_sb``); the bound does not depend on it.
    """

    form: str = DEFAULT_FORM
    which_eps: str = "eps1"
    sectors: str = "stick"
    tau0_search: str = "optimal"
    tau0: float | None = None
    v_max: float = 1e4
    margin: float = 1e-7
    shrink: float = 0.99
    max_steps: int = 400
    n_grid: int = 6
    breakpoints: tuple[float, ...] | None = None
    t_min: float | None = None
    t_max: float | None = None
    torque_unit: float | None = None

    def __post_init__(self) -> None:
        put = object.__setattr__
        validate.choice("form", self.form, FORMS)
        validate.choice("which_eps", self.which_eps, EPS_CHOICES)
        validate.choice("sectors", self.sectors, SECTOR_SETS)
        validate.choice("tau0_search", self.tau0_search, TAU0_SEARCHES)
        put(self, "tau0", _optional("tau0", self.tau0, validate.positive))
        put(self, "v_max", validate.positive("v_max", self.v_max))
        put(self, "margin", validate.in_range("margin", self.margin, 0.0, 1e-2, lo_open=True))
        put(self, "shrink", validate.in_range("shrink", self.shrink, 0.0, 1.0, lo_open=True,
                                              hi_open=True))
        put(self, "max_steps", validate.integer("max_steps", self.max_steps, lo=1, hi=10_000))
        put(self, "n_grid", validate.integer("n_grid", self.n_grid, lo=2, hi=200))
        put(self, "t_min", _optional("t_min", self.t_min, validate.nonnegative))
        put(self, "t_max", _optional("t_max", self.t_max, validate.positive))
        put(self, "torque_unit", _optional("torque_unit", self.torque_unit, validate.positive))
        if self.breakpoints is not None:
            bps = validate.real_tuple("breakpoints", self.breakpoints, 0.0, 1e12,
                                      lo_open=True, max_len=1000, allow_empty=False)
            put(self, "breakpoints", bps)

    def replace(self, **changes: Any) -> BoundOptions:
        """A copy with some fields changed (validated again)."""
        return replace(self, **changes)

    @property
    def search(self) -> str:
        """``"fixed"`` when ``tau0`` is given, else :attr:`tau0_search`."""
        return "fixed" if self.tau0 is not None else self.tau0_search


#: The paper's procedure (printed Eq. (27), ``eps_P``, Lemma 3's sectors, steps 1-3).
PAPER = BoundOptions(form="printed", which_eps="printed", sectors="paper", tau0_search="paper")
#: The bound valid for the true (set-valued) dynamics: rigorous, ``eps_1``, stick-valid
#: sectors, optimal ``tau0``.
STICK_VALID = BoundOptions(form="rigorous", which_eps="eps1", sectors="stick",
                           tau0_search="optimal")
