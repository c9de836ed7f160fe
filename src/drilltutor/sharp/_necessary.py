"""How far can the certificates get?  An estimate from simulated trajectories.

Every certificate of :mod:`drilltutor.sharp._modes` (methods ``"modes"``, ``"shifted"``) and
:mod:`drilltutor.sharp._slope` (method ``"slope"``) proves, for its functional ``V`` and
level ``V_max``, the dissipation inequality ``V' <= -tau0 (V - V_max)`` along *every*
solution, hence, integrated between any two saved times of a simulated solution,

    ``V(t_m) - V_max <= exp(-tau0 (t_m - t_n)) (V(t_n) - V_max)``,

together with the ball condition ``V - V_max >= eps (||X~||_H^2 - rho^2)``.  On the saved
states of a simulation both are *linear* in the unknowns of ``V`` (``Pa, pa, S, R``, the
filter weights ``kappa``) and in ``V_max``, ``rho^2`` (``eps = 1`` by homogeneity), so the
smallest ``rho`` compatible with them is a small SDP (:func:`necessary_radius`).  Its value
estimates from below what *any* certificate of that family can reach at that ``tau0``
(an estimate, not a proof: the inequalities are imposed on finitely many saved states of
finitely many simulated trajectories of a discretised model, and the solve often ends
``optimal_inaccurate``; more trajectories can only raise it, the discretisation and the
solver's accuracy can move it either way), whatever friction facts,
multipliers or S-procedure are used to prove the inequality: when it is far above the
simulated attractor, the loss is in the family of ``V`` and in ``tau0``, not in the
description of the friction.
"""

from __future__ import annotations

import math
import time
import warnings
from dataclasses import dataclass

import numpy as np

from ..operating import OperatingPoint, as_point

__all__ = ["NecessaryBound", "necessary_radius"]


@dataclass(frozen=True)
class NecessaryBound:
    """Result of :func:`necessary_radius`.

    Attributes
    ----------
    rho : float
        Smallest certified radius compatible with the sampled trajectories (``nan`` when
        the solver returned no value).
    v_max : float
        The level ``V_max`` at that optimum (``eps = 1`` normalisation).
    status : str
        Solver status (``"optimal_inaccurate"`` is common: the value is then approximate).
    samples : int
        Number of saved states used.
    N, tau0, poles, ics
        Legendre order, decay multiplier, filter poles (``()``: the ``"shifted"`` family)
        and initial conditions simulated.
    seconds : float
        Wall time.
    """

    rho: float
    v_max: float
    status: str
    samples: int
    N: int
    tau0: float
    poles: tuple[float, ...]
    ics: tuple[str, ...]
    seconds: float


def _samples(pm, point, ic, poles, t_end, settle, every, params):
    """Saved ``Za``, the four kernel integrals and the filter states ``eta`` of one run."""
    from scipy.integrate import trapezoid

    from ._simcheck import _filters, _projections, _simulate

    r = _simulate(point, ic, t_end=t_end, params=params, profile_every=every)
    x, tp, d, Z = _projections(r, pm.m.N)
    eta = np.zeros((0, tp.size))
    if poles:
        psi, eta_all, _ = _filters(pm, r.t, r.z1 - point.omega0, poles)
        idx = np.clip(np.searchsorted(r.t, tp), 0, r.t.size - 1)
        Z = np.concatenate([Z, psi[:, idx].T], axis=1)
        eta = eta_all[:, idx] / pm.torque_unit
    # from rest, the first ``settle`` seconds are the approach to the cycle (also valid
    # data, but the cycle is what must be certified cheaply)
    keep = tp >= (settle if ic == "rest" else 0.0)
    ints = np.array([trapezoid(d[..., 0] ** 2, x, axis=1),
                     trapezoid(x * d[..., 0] ** 2, x, axis=1),
                     trapezoid(d[..., 1] ** 2, x, axis=1),
                     trapezoid((1.0 - x) * d[..., 1] ** 2, x, axis=1)]).T
    return tp[keep], Z[keep], ints[keep], eta[:, keep]


def necessary_radius(N: int = 5, point: OperatingPoint | None = None, *,
                     tau0_fraction: float = 0.97, poles: tuple[float, ...] = (),
                     ics: tuple[str, ...] = ("rest", "perturbed", "large"),
                     t_end: float = 300.0, settle: float = 150.0, every: int = 2,
                     params=None) -> NecessaryBound:
    """Estimated smallest radius a certificate of the mode/slope family reaches (module docstring).

    Parameters
    ----------
    N
        Legendre order of the family.
    point
        Operating point (default: the paper's).
    tau0_fraction
        ``tau0`` as a fraction of ``2 mu_max`` (the paper's Eq. (23)).
    poles
        Filter poles of the ``"slope"`` family (``()``: ``"modes"``/``"shifted"``).
    ics
        Initial conditions simulated (:data:`drilltutor.sharp.IC_NAMES`).
    t_end, settle
        Horizon [s]; from rest only the states after ``settle`` [s] are used.
    every
        Profile sampling of the simulator (in time steps); a coarser sampling keeps a
        valid (weaker) necessary condition.
    params
        Normalised parameters (default: the paper's).

    Returns
    -------
    NecessaryBound
    """
    import cvxpy as cp

    from .. import validate
    from ..lmi import order
    from ..parameters import mu_max, normalize
    from ..practical import build_practical
    from ..theorem1 import S_N
    from ._modes import _eps_weights
    from ._simcheck import IC_NAMES

    t0 = time.perf_counter()
    point = as_point(point)
    N = order(N)
    tau0_fraction = validate.in_range("tau0_fraction", tau0_fraction, 0.0, 1.0, lo_open=True)
    poles = validate.real_tuple("poles", poles, -1e3, 1e3, max_len=20)
    ics = validate.names("ics", ics, IC_NAMES)
    t_end = validate.positive("t_end", t_end)
    settle = validate.in_range("settle", settle, 0.0, t_end, hi_open=True)
    every = validate.integer("every", every, 1, 10_000)
    p = normalize() if params is None else params
    tau0 = tau0_fraction * 2.0 * mu_max(point, params=p)
    pm = build_practical(N, point, params=params)
    nZ, k = pm.m.n_Z, len(poles)
    na = nZ + k
    Pa = cp.Variable((na, na), symmetric=True)
    pa = cp.Variable(na)
    ker = cp.Variable(4)  # S1, R1, S2, R2
    kap = cp.Variable(k, nonneg=True) if k else None
    v_max, rho2 = cp.Variable(), cp.Variable()
    Ez = np.hstack([np.eye(nZ), np.zeros((nZ, k))])
    M = Pa + Ez.T @ (S_N(pm.m, ker[0], ker[2]) - np.diag(_eps_weights(pm))) @ Ez
    K = cp.bmat([[M, cp.reshape(pa, (na, 1), order="C")],
                 [cp.reshape(pa, (1, na), order="C"),
                  cp.reshape(rho2 - v_max, (1, 1), order="C")]])
    cons = [0.5 * (K + K.T) >> 0, ker[0] >= 0.5, ker[2] >= 0.5, ker[1] >= 0, ker[3] >= 0]
    n = 0
    for ic in ics:
        tp, Z, ints, eta = _samples(pm, point, ic, poles, t_end, settle, every, params)
        quad = np.einsum("ti,tj->tij", Z, Z).reshape(tp.size, -1)
        V = quad @ cp.vec(Pa, order="C") + 2.0 * (Z @ pa) + ints @ ker
        if k:
            V = V + eta.T @ kap
        decay = np.exp(-tau0 * np.diff(tp))
        cons.append(V[1:] - v_max <= cp.multiply(decay, V[:-1] - v_max))
        n += tp.size
    prob = cp.Problem(cp.Minimize(rho2), cons)
    try:
        with warnings.catch_warnings():  # an inaccurate solve is reported in ``status``
            warnings.simplefilter("ignore")
            prob.solve(solver=cp.CLARABEL)
        from ..lmi import finite_status

        status = finite_status(prob, str(prob.status))  # NaN entries: not an answer
    except cp.error.SolverError:
        status = "solver_error"
    r2 = rho2.value
    rho = math.sqrt(float(r2)) if r2 is not None and float(r2) > 0 else math.nan
    vm = float(v_max.value) if v_max.value is not None else math.nan
    return NecessaryBound(rho=rho, v_max=vm, status=status, samples=n, N=N, tau0=tau0,
                          poles=tuple(poles), ics=tuple(ics),
                          seconds=time.perf_counter() - t0)
