"""Experiments of the paper's practical-stability section: Figs. 8-11 (Theorem 2).

Each function takes a :class:`~drilltutor.experiments.Resolution` (``None``: quick) and an
optional ``concurrent.futures.Executor`` for its sweeps, and returns a frozen result object.
The Theorem 2 options are :data:`PRINTED_PROCEDURE` (the paper's procedure) and
:data:`RIGOROUS_STICK` (a valid bound on ``||X~||_H``).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from ..operating import PAPER_POINT
from ..paper import PRINTED
from ..parallel import map_jobs
from . import _engines as E
from ._engines import PRINTED_PROCEDURE, RIGOROUS_STICK, BoundOptions
from ._resolution import Resolution, as_resolution

__all__ = [
    "BoundOptions",
    "PRINTED_PROCEDURE",
    "RIGOROUS_STICK",
    "FIG9_TAU0",
    "XboundOrder",
    "XboundOmega0",
    "EnergyVsBound",
    "BestKi",
    "BestKp",
    "xbound_order",
    "xbound_omega0",
    "energy_vs_bound",
    "best_ki",
    "best_kp",
]

#: The ``tau0`` the paper's Fig. 9 uses (0.0153, the first feasible one of its decreasing
#: search): an input of the figure, so it is read from the table of printed values.
FIG9_TAU0: float = float(PRINTED["fig:xboundOmega0/tau0"])


# ---------------------------------------------------------------------------- Fig. 8
@dataclass(frozen=True)
class XboundOrder:
    """The paper's Fig. 8 (``X_bound`` vs ``N``) and the bounds of its Section VI-B.

    Attributes
    ----------
    tau0_max
        Largest admissible ``tau0 = 2 mu_max``.
    paper_bound
        Theorem 2 by the paper's procedure at ``N = 5`` (``practical.PracticalBound``).
    optimal_bound
        Same with the optimal ``tau0``.
    rigorous_bound
        :data:`RIGOROUS_STICK` at ``N = 5``.
    labels
        Curve labels (``"tau0 = 0.01"``, ``"tau0 optimal"``).
    curves
        ``practical.BoundCurve`` along ``N``, one per label.
    """

    tau0_max: float
    paper_bound: Any
    optimal_bound: Any
    rigorous_bound: Any
    labels: tuple[str, ...]
    curves: tuple[Any, ...] = field(repr=False)

    @property
    def best(self) -> float:
        """Smallest ``X_bound`` over every curve (``inf``: none feasible)."""
        return min((float(np.min(c.x_bound)) for c in self.curves), default=math.inf)

    def curve_map(self) -> dict[str, Any]:
        """The curves by label (for plotting).

        Returns
        -------
        dict
            Label -> ``BoundCurve``.
        """
        return dict(zip(self.labels, self.curves, strict=True))


def _bound_job(job: tuple[BoundOptions, float, int]):
    options, omega0, N = job
    return E.bound(options, PAPER_POINT.replace(omega0=omega0), N)


def xbound_order(res: Resolution | None = None, *, executor=None) -> XboundOrder:
    """The paper's Fig. 8 and the three bounds at ``N = 5``.

    Parameters
    ----------
    res
        Resolution: ``xorder_N`` and ``xorder_tau0``.
    executor
        Optional ``concurrent.futures.Executor`` for the bounds and the curve points.

    Returns
    -------
    XboundOrder
        The curves and the bounds.
    """
    res = as_resolution(res)
    singles = [PRINTED_PROCEDURE, PRINTED_PROCEDURE.replace(tau0_search="optimal"), RIGOROUS_STICK]
    paper_b, opt_b, rig_b = map_jobs(_bound_job, [(o, PAPER_POINT.omega0, 5) for o in singles],
                                     executor=executor, progress=False)
    labels, curves = [], []
    for t in res.xorder_tau0:
        labels.append("tau0 optimal" if t is None else f"tau0 = {t:g}")
        curves.append(E.bound_curve("N", res.xorder_N,
                                    PRINTED_PROCEDURE.replace(tau0_search="optimal", tau0=t),
                                    executor=executor))
    return XboundOrder(2.0 * E.mu_max(PAPER_POINT.kp), paper_b, opt_b, rig_b, tuple(labels),
                       tuple(curves))


# ---------------------------------------------------------------------------- Fig. 9
@dataclass(frozen=True)
class XboundOmega0:
    """The paper's Fig. 9: ``X_bound`` vs ``Omega0`` at the printed ``tau0``, ``N = 5``.

    Attributes
    ----------
    curve
        ``practical.BoundCurve`` along ``Omega0``.
    """

    curve: Any = field(repr=False)

    @property
    def variation_percent(self) -> float:
        """``100 (max - min) / min`` of the finite ``X_bound`` (NaN: fewer than two)."""
        xb = self.curve.x_bound
        fin = xb[np.isfinite(xb)]
        if fin.size < 2:
            return math.nan
        return float(100.0 * (fin.max() - fin.min()) / fin.min())


def xbound_omega0(res: Resolution | None = None, *, executor=None) -> XboundOmega0:
    """The paper's Fig. 9.

    Parameters
    ----------
    res
        Resolution: ``omega0_values``.
    executor
        Optional ``concurrent.futures.Executor`` for the curve points.

    Returns
    -------
    XboundOmega0
        The curve.
    """
    res = as_resolution(res)
    options = PRINTED_PROCEDURE.replace(tau0_search="optimal", tau0=FIG9_TAU0)
    return XboundOmega0(E.bound_curve("omega0", res.omega0_values, options,
                                      executor=executor))


# ---------------------------------------------------------------------------- Fig. 10
@dataclass(frozen=True)
class EnergyVsBound:
    """The paper's Fig. 10: the attractor of a nonlinear run beside ``X_bound``.

    Attributes
    ----------
    filippov, paper
        Runs at ``Omega0 = 5`` from the initial condition of Fig. 5, in the Filippov and
        the paper's first-order scheme.
    max_H
        ``max ||X - X_inf||_H`` over the final third ``(filippov, paper)``.
    max_z1
        ``max |z1 - Omega0|`` over the final third ``(filippov, paper)``.
    paper_bound
        Theorem 2 by the paper's procedure (``practical.PracticalBound``).
    rigorous_bound
        :data:`RIGOROUS_STICK`.
    """

    filippov: Any = field(repr=False)
    paper: Any = field(repr=False)
    max_H: tuple[float, float]
    max_z1: tuple[float, float]
    paper_bound: Any
    rigorous_bound: Any

    def bounds(self) -> dict[str, Any]:
        """The bounds by label (for plotting).

        Returns
        -------
        dict
            Label -> ``PracticalBound``.
        """
        return {"paper (printed form, eps_P)": self.paper_bound,
                "rigorous, eps_1, stick sectors": self.rigorous_bound}


def energy_vs_bound(res: Resolution | None = None, *, executor=None) -> EnergyVsBound:
    """The paper's Fig. 10.

    Parameters
    ----------
    res
        Resolution: ``sim_t_end``, ``sim_cells``.
    executor
        Optional ``concurrent.futures.Executor`` for the two bounds.

    Returns
    -------
    EnergyVsBound
        Runs, attractor sizes and bounds.
    """
    res = as_resolution(res)
    runs = [E.simulate_run(PAPER_POINT, ic="energy", t_end=res.sim_t_end, cells=res.sim_cells,
                           scheme=s) for s in ("filippov", "paper")]
    att = [E.attractor(r) for r in runs]
    pb, rb = map_jobs(_bound_job, [(o, PAPER_POINT.omega0, 5)
                                   for o in (PRINTED_PROCEDURE, RIGOROUS_STICK)],
                      executor=executor, progress=False)
    return EnergyVsBound(runs[0], runs[1], (att[0][0], att[1][0]), (att[0][1], att[1][1]),
                         pb, rb)


# ---------------------------------------------------------------------------- Fig. 11
@dataclass(frozen=True)
class BestKi:
    """The paper's Fig. 11a: ``X_bound`` vs ``ki`` (``kp = 1e-3``, ``N = 5``).

    Attributes
    ----------
    curve
        ``practical.BoundCurve`` along ``ki`` (the paper's procedure).
    fixed_tau0
        ``tau0`` of the fixed-``tau0`` limit search (Fig. 9's value).
    limit_lo, limit_hi
        Largest feasible / smallest non-feasible ``ki`` found with ``tau0`` fixed
        (``limit_hi`` is ``None`` when feasible on the whole grid).
    limit_verdict
        Verdict at ``limit_hi``.
    """

    curve: Any = field(repr=False)
    fixed_tau0: float
    limit_lo: float
    limit_hi: float | None
    limit_verdict: str

    @property
    def ki_feasible_max(self) -> float:
        """Largest ``ki`` of the grid with a verified-feasible certificate (NaN: none)."""
        feas = [v for v, b in zip(self.curve.values, self.curve.bounds, strict=True)
                if b.verdict == "feasible"]
        return max(feas) if feas else math.nan

    def x_bound_at(self, ki: float) -> float:
        """``X_bound`` at a grid value of ``ki`` (NaN when not on the grid).

        Parameters
        ----------
        ki
            A value of the grid.

        Returns
        -------
        float
            The bound.
        """
        x = dict(zip(self.curve.values, self.curve.x_bound.tolist(), strict=True))
        return x.get(float(ki), math.nan)


def _ki_limit_fixed_tau0(values: Sequence[float], tol: float,
                         tau0: float) -> tuple[float, float | None, str]:
    """Largest ``ki`` (scan of ``values``, then bisection to ``tol``) for which Theorem 2
    with ``tau0`` fixed is verified feasible; ``(lo, hi, verdict at hi)``."""
    options = PRINTED_PROCEDURE.replace(tau0=tau0)

    def verdict(ki: float) -> str:
        return E.bound(options, PAPER_POINT.replace(ki=ki), 5).verdict

    lo, hi, v_hi = math.nan, None, ""
    for ki in sorted(values):
        v = verdict(ki)
        if v != "feasible":
            hi, v_hi = ki, v
            break
        lo = ki
    if hi is None or not math.isfinite(lo):
        return lo, hi, v_hi
    for _ in range(200):  # bounded: the bracket halves each step
        if hi - lo <= tol:
            break
        mid = 0.5 * (lo + hi)
        v = verdict(mid)
        if v == "feasible":
            lo = mid
        else:
            hi, v_hi = mid, v
    return lo, hi, v_hi


def best_ki(res: Resolution | None = None, *, executor=None) -> BestKi:
    """The paper's Fig. 11a and the largest ``ki`` certified at fixed ``tau0``.

    Parameters
    ----------
    res
        Resolution: ``ki_values`` and the limit tolerance.
    executor
        Optional ``concurrent.futures.Executor`` for the curve points.

    Returns
    -------
    BestKi
        The curve and the fixed-``tau0`` limit.
    """
    res = as_resolution(res)
    curve = E.bound_curve("ki", res.ki_values, PRINTED_PROCEDURE, executor=executor)
    lo, hi, v_hi = _ki_limit_fixed_tau0(curve.values, res.ki_limit_tol, FIG9_TAU0)
    return BestKi(curve, FIG9_TAU0, lo, hi, v_hi)


@dataclass(frozen=True)
class BestKp:
    """The paper's Fig. 11b: ``X_bound`` vs ``kp`` (``ki = 10``, ``N = 5``).

    Attributes
    ----------
    curve
        ``practical.BoundCurve`` along ``kp`` (the paper's procedure).
    """

    curve: Any = field(repr=False)

    @property
    def argmin_kp(self) -> float:
        """``kp`` of the smallest ``X_bound`` (NaN: none feasible)."""
        xb = self.curve.x_bound
        i = int(np.argmin(xb))
        return float(self.curve.values[i]) if math.isfinite(xb[i]) else math.nan

    @property
    def near_zero(self) -> bool:
        """The paper's claim: the minimum lies in the lowest tenth of the range."""
        lo, hi = min(self.curve.values), max(self.curve.values)
        k = self.argmin_kp
        return math.isfinite(k) and k <= lo + 0.1 * (hi - lo)


def best_kp(res: Resolution | None = None, *, executor=None) -> BestKp:
    """The paper's Fig. 11b.

    Parameters
    ----------
    res
        Resolution: ``kp_values``.
    executor
        Optional ``concurrent.futures.Executor`` for the curve points.

    Returns
    -------
    BestKp
        The curve.
    """
    res = as_resolution(res)
    return BestKp(E.bound_curve("kp", res.kp_values, PRINTED_PROCEDURE, executor=executor))
