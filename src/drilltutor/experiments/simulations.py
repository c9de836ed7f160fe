"""Experiments of the paper's Fig. 7: simulations of the nonlinear loop (Figs. 7a-c).

Each function takes a :class:`~drilltutor.experiments.Resolution` (``None``: quick) and an
optional executor, and returns a frozen result object whose ``runs()`` gives the labelled
simulations to draw.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any, ClassVar

from ..operating import PAPER_POINT
from ..parallel import map_jobs
from . import _engines as E
from ._resolution import Resolution, as_resolution

__all__ = ["BasinRuns", "HighSpeedRun", "StickSlipRuns", "basin_runs", "high_speed_run",
           "stick_slip_runs"]


@dataclass(frozen=True)
class _Job:
    """One simulation of a figure (picklable)."""

    omega0: float
    ic: str
    amplitude: float
    scheme: str
    linear: bool
    t_end: float
    cells: int


def _simulate(job: _Job):
    point = PAPER_POINT.replace(omega0=job.omega0)
    return E.simulate_run(point, ic=job.ic, t_end=job.t_end, cells=job.cells,
                          amplitude=job.amplitude, scheme=job.scheme, linear=job.linear)


def _run_jobs(jobs: list[_Job], executor) -> list[Any]:
    return map_jobs(_simulate, jobs, executor=executor, progress=False)


class _LabelledRuns:
    """Shared ``runs()`` of the figure results: ``_LABELS`` pairs field name and legend label."""

    _LABELS: ClassVar[tuple[tuple[str, str], ...]] = ()

    def runs(self) -> dict[str, Any]:
        """The labelled runs to draw.

        Returns
        -------
        dict
            Legend label -> simulation result.
        """
        return {label: getattr(self, name) for name, label in self._LABELS}


# ---------------------------------------------------------------------------- Fig. 7a
@dataclass(frozen=True)
class BasinRuns(_LabelledRuns):
    """The paper's Fig. 7a: linear and nonlinear loop at ``Omega0 = 10`` from
    ``phi0 = (1 + 0.32 sin x) int phi_x^inf``.

    Attributes
    ----------
    linear
        Run of the linear loop (the paper's Eq. (10)).
    nonlinear
        Run of the nonlinear loop (the paper's Eq. (25)).
    """

    linear: Any = field(repr=False)
    nonlinear: Any = field(repr=False)

    _LABELS: ClassVar[tuple[tuple[str, str], ...]] = (
        ("linear", "linear (the paper's Eq. (10))"),
        ("nonlinear", "nonlinear (the paper's Eq. (25))"),
    )


def basin_runs(res: Resolution | None = None, *, executor=None) -> BasinRuns:
    """The paper's Fig. 7a.

    Parameters
    ----------
    res
        Resolution; its ``sim_t_end`` and ``sim_cells`` serve both loops.
    executor
        Optional ``concurrent.futures.Executor`` running the linear and the nonlinear loop.

    Returns
    -------
    BasinRuns
        The linear and the nonlinear run.
    """
    res = as_resolution(res)
    jobs = [_Job(10.0, "perturbed", 0.32, "filippov", lin, res.sim_t_end, res.sim_cells)
            for lin in (True, False)]
    lin, nonlin = _run_jobs(jobs, executor)
    return BasinRuns(lin, nonlin)


# ---------------------------------------------------------------------------- Fig. 7b
@dataclass(frozen=True)
class HighSpeedRun(_LabelledRuns):
    """The paper's Fig. 7b: nonlinear loop at ``Omega0 = 20`` from rest.

    Attributes
    ----------
    run
        The simulation (Filippov scheme).
    """

    run: Any = field(repr=False)

    _LABELS: ClassVar[tuple[tuple[str, str], ...]] = (("run", "nonlinear, filippov"),)


def high_speed_run(res: Resolution | None = None, *, executor=None) -> HighSpeedRun:
    """The paper's Fig. 7b.

    Parameters
    ----------
    res
        Resolution; ``sim_t_end`` and ``sim_cells`` of the single run.
    executor
        Optional ``concurrent.futures.Executor`` (only one run to hand it).

    Returns
    -------
    HighSpeedRun
        The run.
    """
    res = as_resolution(res)
    (run,) = _run_jobs([_Job(20.0, "rest", 0.1, "filippov", False, res.sim_t_end,
                             res.sim_cells)], executor)
    return HighSpeedRun(run)


# ---------------------------------------------------------------------------- Fig. 7c
@dataclass(frozen=True)
class StickSlipRuns(_LabelledRuns):
    """The paper's Fig. 7c: stick-slip at ``Omega0 = 5`` from
    ``phi0 = (1 + 0.1 sin x) int phi_x^inf``, in two schemes.

    Attributes
    ----------
    filippov
        Run with a true stick phase (Filippov scheme).
    paper
        Run of the paper's first-order scheme (``sign(0) = 0``).
    filippov_stats, paper_stats
        Their limit-cycle statistics over the final third of the run.
    t_end
        Horizon [s].
    cells
        Grid cells.
    """

    filippov: Any = field(repr=False)
    paper: Any = field(repr=False)
    filippov_stats: Any
    paper_stats: Any
    t_end: float
    cells: int

    @staticmethod
    def _freq(stats) -> float:
        return math.nan if stats.frequency is None else float(stats.frequency)

    @property
    def frequency_hz(self) -> tuple[float, float]:
        """Stick-slip frequency ``(filippov, paper scheme)`` [Hz] (NaN: no cycle)."""
        return self._freq(self.filippov_stats), self._freq(self.paper_stats)

    @property
    def amplitude(self) -> tuple[float, float]:
        """Peak-to-peak of ``z1`` ``(filippov, paper scheme)`` [rad/s]."""
        return (float(self.filippov_stats.z1_peak_to_peak),
                float(self.paper_stats.z1_peak_to_peak))

    _LABELS: ClassVar[tuple[tuple[str, str], ...]] = (
        ("filippov", "filippov (true stick)"),
        ("paper", "paper scheme (first order, sign(0) = 0)"),
    )


def stick_slip_runs(res: Resolution | None = None, *, executor=None) -> StickSlipRuns:
    """The paper's Fig. 7c in the Filippov and the paper's first-order scheme.

    Parameters
    ----------
    res
        Resolution; ``sim_t_end`` and ``sim_cells`` are the same for both schemes.
    executor
        Optional ``concurrent.futures.Executor`` running the two schemes side by side.

    Returns
    -------
    StickSlipRuns
        Both runs and their limit-cycle statistics.
    """
    res = as_resolution(res)
    jobs = [_Job(5.0, "perturbed", 0.1, scheme, False, res.sim_t_end, res.sim_cells)
            for scheme in ("filippov", "paper")]
    fi, pa = _run_jobs(jobs, executor)
    return StickSlipRuns(fi, pa, E.cycle_stats(fi), E.cycle_stats(pa), res.sim_t_end,
                         res.sim_cells)
