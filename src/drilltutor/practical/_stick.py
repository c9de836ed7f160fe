"""Stick phases and simulations against the certificate of Theorem 2.

:func:`stick_gap` asks whether a certificate's inequality also holds at every stuck state;
:func:`sector_check` measures where the sector conditions of the paper's Lemma 3 hold along a
simulated trajectory; :func:`attractor` and :func:`compare_with_simulation` put a simulated
ultimate size next to the bounds.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray

from .. import validate
from ..errors import ParameterError
from ..friction import T_max as torque_T_max
from ..friction import T_min as torque_T_min
from ..lmi import DEFAULT_FORM
from ._bound import PracticalBound
from ._lmi import PracticalVariables
from ._matrices import SECTOR_SETS, PracticalMatrices, base_matrix

__all__ = ["stick_gap", "SectorCheck", "sector_residuals", "sector_check", "attractor",
           "compare_with_simulation"]


def stick_gap(
    pm: PracticalMatrices, cert: PracticalVariables, *, form: str = DEFAULT_FORM,
    sectors: str = "paper", balance: bool = True,
) -> dict[str, float]:
    """Does a certificate cover the stick phase?  Worst LMI bound over stuck states.

    While stuck (``theta = 0`` on a time interval: ``z1~ = -Omega0`` and, with
    ``balance=True``, ``z1~' = 0``, which fixes ``phi_x~(1)`` from the stick torque), with
    any ``|T| <= T_sb mu_sb``, the proof needs ``xi_bar^T M xi_bar <= 0``, ``M`` =
    :func:`base_matrix` (rigorous form: the bound of ``V' + tau0 (V - V_max)``).  The
    supremum over the remaining entries is a Schur complement (their block is negative
    definite when the LMI holds), leaving a quadratic in ``T`` maximised exactly.  Returns
    the maximum and the torque where it occurs; positive means the inequality the proof
    relies on fails at some stuck state.  (``sectors`` is accepted for symmetry; ``M``
    does not depend on it.)

    Parameters
    ----------
    pm
        Data of Theorem 2 (:class:`PracticalMatrices`).
    cert
        Decision variables (:class:`PracticalVariables`).
    form
        ``"rigorous"`` or ``"printed"``.
    sectors
        Sector set (see :data:`SECTOR_SETS`).
    balance
        Impose the torque balance ``z1~' = 0`` of a stick phase.

    Returns
    -------
    dict
        ``{"gap": max, "torque": T}`` (``T`` in N m; ``gap = inf`` when the free block is not
        negative definite).
    """
    validate.choice("sectors", sectors, SECTOR_SETS)
    c = cert
    M = base_matrix(pm, c.P, c.S1, c.S2, c.R1, c.R2, c.Q, c.tau0, c.v_max, form=form)
    M = 0.5 * (M + M.T)
    nb, n = pm.n_bar, pm.n_xi
    i_px1 = n - 1  # phi_x~(1), last entry of xi
    par = pm.m.params
    elim = [0, nb - 2, nb - 1] + ([i_px1] if balance else [])
    free = [i for i in range(nb) if i not in elim]
    # xi_bar = K [free; T_s; 1]
    K = np.zeros((nb, len(free) + 2))
    for j, i in enumerate(free):
        K[i, j] = 1.0
    jT, j1 = len(free), len(free) + 1
    K[nb - 2, jT] = 1.0
    K[nb - 1, j1] = 1.0
    K[0, j1] = -pm.omega0
    if balance:  # 0 = -alpha1 phi_x~(1) - alpha2 c_b z1~ - alpha2 (T - T0)
        K[i_px1, jT] = -pm.alpha2_s / par.alpha1
        K[i_px1, j1] = (par.alpha2 * par.c_b * pm.omega0 + par.alpha2 * pm.T0) / par.alpha1
    Mw = K.T @ M @ K
    nf = len(free)
    Mff = Mw[:nf, :nf]
    if np.linalg.eigvalsh(Mff)[-1] >= 0:
        return {"gap": math.inf, "torque": math.nan}
    Mfx = Mw[:nf, nf:]
    reduced = Mw[nf:, nf:] - Mfx.T @ np.linalg.solve(Mff, Mfx)  # in (T_s, 1)
    fr = par.friction
    ts = fr.T_sb * fr.mu_sb / pm.torque_unit
    a, b, d = reduced[0, 0], reduced[0, 1], reduced[1, 1]
    cands = [-ts, ts]
    if a < 0 and abs(b / a) <= ts:
        cands.append(-b / a)
    vals = [float(a * T * T + 2 * b * T + d) for T in cands]
    i = int(np.argmax(vals))
    return {"gap": vals[i], "torque": float(cands[i] * pm.torque_unit)}




@dataclass(frozen=True)
class SectorCheck:
    """Where the sector conditions hold along a simulated trajectory.

    Residuals are ``<= 0`` where a condition holds: ``upper`` ``T^2 - T_max^2``,
    ``lower`` ``T_min^2 - T^2``, ``sign`` ``-2 theta T`` (Lemma 3, [N^2 m^2]
    and [N m rad/s]) and the stick-valid ``stick_minus`` ``-theta (T - T_min)``,
    ``stick_plus`` ``-theta (T + T_min)``.  ``T`` is the *applied* friction (the
    set-valued selection while stuck).  Fractions are of time (trapezoid weights).

    Attributes
    ----------
    omega0, t_min, t_max : float
        Target speed [rad/s] and the sector bounds [N m].
    fail_fraction, fail_fraction_stuck : dict of str to float
        Per condition: fraction of the time it fails, overall and while stuck.
    worst : dict of str to float
        Per condition: the largest residual.
    stuck_fraction, min_stuck_torque : float
        Fraction of the time stuck, and the smallest ``|T|`` while stuck [N m].
    window : tuple of float
        The time window examined [s].
    """

    omega0: float
    t_min: float
    t_max: float
    fail_fraction: dict[str, float]
    fail_fraction_stuck: dict[str, float]
    worst: dict[str, float]
    stuck_fraction: float
    min_stuck_torque: float
    window: tuple[float, float]

    def as_dict(self) -> dict[str, Any]:
        """The fields as a dictionary."""
        return dict(self.__dict__)


def _time_weights(t: NDArray[np.float64]) -> NDArray[np.float64]:
    w = np.zeros_like(t)
    if t.size > 1:
        d = np.diff(t)
        w[:-1] += 0.5 * d
        w[1:] += 0.5 * d
    else:
        w[:] = 1.0
    return w


def _window(result, window: float) -> NDArray[np.bool_]:
    window = validate.in_range("window", window, 0.0, 1.0, lo_open=True)
    t = result.t
    return t >= t[-1] - window * (t[-1] - t[0])


def sector_residuals(theta, torque, t_min: float, t_max: float) -> dict[str, NDArray]:
    """The five residuals of :class:`SectorCheck` (``<= 0`` holds).

    Parameters
    ----------
    theta
        Bit speed ``theta`` [rad/s].
    torque
        Applied friction torque [N m].
    t_min
        Lower sector bound of the paper's Lemma 3 [N m] (``None``: from the friction law).
    t_max
        Upper sector bound [N m] (``None``: from the friction law).

    Returns
    -------
    dict of arrays (``<= 0`` where a condition holds).
    """
    th = np.asarray(theta, dtype=float)
    T = np.asarray(torque, dtype=float)
    return {
        "upper": T**2 - t_max**2,
        "lower": t_min**2 - T**2,
        "sign": -2.0 * th * T,
        "stick_minus": -th * (T - t_min),
        "stick_plus": -th * (T + t_min),
    }


def sector_check(
    result, *, t_min: float | None = None, t_max: float | None = None, window: float = 1.0,
    rtol: float = 1e-9,
) -> SectorCheck:
    """Check every sector condition along a :class:`drilltutor.models.SimulationResult`.

    ``theta = z1`` and ``T = result.friction`` (the applied nonlinear friction).  A
    condition fails where its residual exceeds ``rtol`` times its scale.  ``window`` is the
    final fraction of the run used (1: all of it).

    Parameters
    ----------
    result
        A simulation result (``drilltutor.models.SimulationResult``).
    t_min
        Lower sector bound of the paper's Lemma 3 [N m] (``None``: from the friction law).
    t_max
        Upper sector bound [N m] (``None``: from the friction law).
    window
        Final fraction of the run used, in ``(0, 1]``.
    rtol
        Relative tolerance of a residual.

    Returns
    -------
    SectorCheck
    """
    fr = result.params.friction
    t_min = torque_T_min(friction=fr) if t_min is None else validate.nonnegative("t_min", t_min)
    t_max = torque_T_max(friction=fr) if t_max is None else validate.positive("t_max", t_max)
    sel = _window(result, window)
    t = result.t[sel]
    w = _time_weights(t)
    total = float(np.sum(w))
    stuck = np.asarray(result.stuck[sel], dtype=bool)
    res = sector_residuals(result.z1[sel], result.friction[sel], t_min, t_max)
    scale = {"upper": t_max**2, "lower": t_max**2, "sign": t_max * max(1.0, result.omega0),
             "stick_minus": t_max * max(1.0, result.omega0),
             "stick_plus": t_max * max(1.0, result.omega0)}
    frac, frac_stuck, worst = {}, {}, {}
    w_stuck = float(np.sum(w[stuck]))
    for name, r in res.items():
        bad = r > rtol * scale[name]
        frac[name] = float(np.sum(w[bad]) / total) if total > 0 else 0.0
        frac_stuck[name] = float(np.sum(w[bad & stuck]) / w_stuck) if w_stuck > 0 else 0.0
        worst[name] = float(np.max(r))
    tq = np.abs(result.friction[sel][stuck])
    return SectorCheck(
        omega0=float(result.omega0), t_min=float(t_min), t_max=float(t_max),
        fail_fraction=frac, fail_fraction_stuck=frac_stuck, worst=worst,
        stuck_fraction=w_stuck / total if total > 0 else 0.0,
        min_stuck_torque=float(tq.min()) if tq.size else math.nan,
        window=(float(t[0]), float(t[-1])),
    )


def attractor(result, window: float = 1.0 / 3.0) -> dict[str, float]:
    """Ultimate size of a simulated trajectory over the final ``window`` of the run.

    ``max_H = max ||X - X_inf||_H`` and ``max_z1 = max |z1 - Omega0|``.

    Parameters
    ----------
    result
        A simulation result (``drilltutor.simulate.SimulationResult``).
    window
        Final fraction of the run used, in ``(0, 1]``.

    Returns
    -------
    dict with ``max_H`` and ``max_z1``.
    """
    if result.energy is None:
        raise ParameterError("the simulation has no equilibrium (ki = 0): no ||X - X_inf||_H")
    sel = _window(result, window)
    return {"max_H": float(np.sqrt(np.max(result.energy[sel]))),
            "max_z1": float(np.max(np.abs(result.z1[sel] - result.omega0)))}


def compare_with_simulation(
    results: Sequence, bounds: dict[str, PracticalBound], *, window: float = 1.0 / 3.0,
) -> list[dict[str, Any]]:
    """Simulated ultimate size vs each bound: one row per (simulation, bound).

    A bound with ``which_eps="printed"`` bounds ``|z1~|`` (compared with ``max_z1``); one
    with ``"eps1"`` bounds ``||X~||_H`` (compared with ``max_H``).  ``ratio`` is simulated
    / bound (the paper reports the analogue as "around 53%" from ``X_bound = 28``).

    Parameters
    ----------
    results
        Simulation results.
    bounds
        ``{label: PracticalBound}``.
    window
        Final fraction of the run used, in ``(0, 1]``.

    Returns
    -------
    list of dict (one row per simulation and bound).
    """
    rows = []
    for r in results:
        a = attractor(r, window)
        for label, b in bounds.items():
            sim = a["max_z1"] if b.which_eps == "printed" else a["max_H"]
            rows.append({
                "simulation": getattr(r, "label", None) or f"Omega0={r.omega0:g}",
                "omega0": float(r.omega0), "bound": label, "X_bound": b.X_bound,
                "bounds": "|z1~|" if b.which_eps == "printed" else "||X~||_H",
                "simulated": sim, "max_H": a["max_H"], "max_z1": a["max_z1"],
                "ratio": sim / b.X_bound if math.isfinite(b.X_bound) else 0.0,
            })
    return rows
