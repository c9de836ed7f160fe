""":func:`compare_methods`: every method at one operating point, against the simulation."""

from __future__ import annotations

import math
from concurrent.futures import Executor
from dataclasses import dataclass
from typing import Any

from .. import validate
from ..operating import OperatingPoint
from ..parameters import NormalizedParameters
from ._methods import METHODS, MethodResult, _check, run_method
from ._simcheck import Attractor, simulated_attractor

__all__ = ["MethodRow", "MethodsTable", "compare_methods"]


@dataclass(frozen=True)
class MethodRow:
    """One row of :class:`MethodsTable`.

    ``ratio`` is ``bound_H / attractor`` (``inf`` without a verified bound); ``below`` is
    True when a verified bound lies below the simulated attractor (a bug: never expected).

    Attributes
    ----------
    method, verdict : str
        Method name and its verdict.
    bound_H, ratio : float
        Certified bound on ``||X~||_H`` and its ratio to the simulated attractor.
    seconds, min_margin, tau0 : float
        Wall time, smallest recomputed margin and the decay multiplier used.
    below : bool
        As above.
    """

    method: str
    bound_H: float
    ratio: float
    seconds: float
    verdict: str
    min_margin: float
    tau0: float
    below: bool


@dataclass(frozen=True)
class MethodsTable:
    """The methods compared at one operating point (``attractor``: simulated ultimate size).

    Attributes
    ----------
    N, point : int, OperatingPoint
        Legendre order and operating point.
    attractor : float
        Simulated ultimate ``||X - X_inf||_H`` (``nan`` without simulation).
    rows, results
        One :class:`MethodRow` and one :class:`MethodResult` per method.
    simulation : Attractor or None
        The simulation behind ``attractor``.
    """

    N: int
    point: OperatingPoint
    attractor: float
    rows: tuple[MethodRow, ...]
    results: tuple[MethodResult, ...]
    simulation: Attractor | None

    def best(self) -> MethodRow | None:
        """The verified row with the smallest bound (``None`` if no method verified)."""
        ok = [r for r in self.rows if r.verdict == "feasible"]
        return min(ok, key=lambda r: r.bound_H) if ok else None

    def as_records(self) -> list[dict[str, Any]]:
        """Rows as dictionaries."""
        return [dict(r.__dict__) for r in self.rows]

    def to_frame(self):
        """The rows as a pandas DataFrame (needs pandas)."""
        try:
            import pandas as pd
        except ImportError as exc:  # pragma: no cover - depends on the environment
            raise ImportError("to_frame needs pandas; use as_records() instead") from exc
        return pd.DataFrame(self.as_records())

    def text(self) -> str:
        """A plain-text table."""
        head = (f"N = {self.N}, Omega0 = {self.point.omega0:g}, kp = {self.point.kp:g}, "
                f"ki = {self.point.ki:g}; simulated attractor max ||X~||_H = "
                f"{self.attractor:.2f}")
        lines = [head, f"{'method':<10} {'bound_H':>10} {'ratio':>7} {'time [s]':>9} "
                 f"{'verdict':<13} {'min margin':>11} {'tau0':>8}"]
        for r in self.rows:
            lines.append(f"{r.method:<10} {r.bound_H:>10.2f} {r.ratio:>7.2f} "
                         f"{r.seconds:>9.2f} {r.verdict:<13} {r.min_margin:>11.2e} "
                         f"{r.tau0:>8.5f}")
        return "\n".join(lines)


def compare_methods(N: int, point: OperatingPoint | None = None, *,
                    params: NormalizedParameters | None = None,
                    methods: tuple[str, ...] = METHODS, executor: Executor | None = None,
                    t_end: float = 300.0) -> MethodsTable:
    """Run every method at ``point`` and compare with the simulated attractor.

    Parameters
    ----------
    N
        Legendre order.
    point
        Operating point (default: the paper's).
    params
        Normalised parameters (default: the paper's).
    methods
        Names from :data:`~drilltutor.sharp.METHODS` (``"piecewise"`` is slow).
    executor
        Optional executor for the ``tau0`` values of the mode methods.
    t_end
        Simulation horizon [s] of each initial condition; ``0`` skips the simulation
        (``ratio`` is then ``nan``).

    Returns
    -------
    MethodsTable
    """
    N, point = _check(N, point, params, executor)
    if isinstance(methods, str) or not isinstance(methods, (tuple, list)):
        from ..errors import ParameterTypeError

        raise ParameterTypeError("methods must be a tuple of names from "
                                 f"drilltutor.sharp.METHODS, got {type(methods).__name__}")
    for m in methods:
        validate.choice("methods", m, METHODS)
    from ..parameters import normalize
    from ._assumptions import check_friction_shape

    for m in methods:  # refuse before any simulation or solve
        check_friction_shape(m, (normalize() if params is None else params).friction)
    t_end = validate.nonnegative("t_end", t_end)
    sim = simulated_attractor(point, params=params, t_end=t_end) if t_end > 0 else None
    att = sim.worst if sim is not None else math.nan
    results = tuple(run_method(N, point, m, params=params, executor=executor)
                    for m in methods)
    rows = tuple(
        MethodRow(method=r.method, bound_H=r.bound_H,
                  ratio=r.bound_H / att if att > 0 else math.nan, seconds=r.seconds,
                  verdict=r.verdict, min_margin=r.min_margin, tau0=r.tau0,
                  below=bool(r.verdict == "feasible" and att > r.bound_H))
        for r in results)
    return MethodsTable(N=N, point=point, attractor=att, rows=rows, results=results,
                        simulation=sim)
