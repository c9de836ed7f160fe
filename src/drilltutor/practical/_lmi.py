"""The LMI of Theorem 2 at one ``tau0``: scaled, solved, re-checked, decided.

Scaling (why the solve is posed the way it is)
----------------------------------------------
The conditions are homogeneous in the decision variables and ``V_max``; at the optimum the
states on the boundary of the invariant set have the size of the bound ``X`` (``1e2`` to
``1e5`` here) while the torque is of the order of ``T_sb`` and the constant entry of
``xi_bar`` is one.  Solved in those units with a fixed ``V_max = 1e4`` and a fixed absolute
strictness margin, the optimal ``P_N`` is of order ``V_max / X^2`` (down to ``1e-5``) next to
entries ``tau0 V_max`` of order ``1e2``: the margin then costs up to 17 % of the bound
(``N = 1``), Clarabel stops at "inaccurate" at ``N = 0`` where a certificate exists, and the
verdict flickers near a feasibility limit.  Here the problem is posed with ``V_max =
x_unit^2`` (so ``P_N`` is of order one when ``x_unit ~ X``) and the torque and constant
entries of ``xi_bar`` divided by ``x_unit`` -- a congruence ``diag(I, 1/x_unit, 1/x_unit)``,
which keeps the inertia, hence the feasible set -- and every multiplier is measured in the
unit ``x_unit^k`` of its form (``k`` = 0, 1, 2 for a form touching the state block, only
the cross block, only the ``(T, 1)`` block).  Then ``-tau0 V_max`` becomes ``-tau0`` and
the problem stays affine in ``tau0``, ``1 / x_unit`` and ``1 / x_unit^2``: its conic data
are built once and those parameters enter them linearly (:mod:`._direct`, solved by
Clarabel directly; with ``backend="cvxpy"`` they are cvxpy parameters of one compiled
problem, the reference path); the margins are relative to that scale.  ``x_unit`` follows the
solution (re-solve when the bound is more than a factor :data:`_RESCALE` away), and other
units are tried when the solver fails in the current one.  The certificate is returned in
the original units with the options' ``V_max`` (homogeneity), and the numpy re-check
rebuilds every matrix from :func:`build_practical` and :func:`base_matrix` (a code path
independent of either assembly).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray

from ..lmi import LyapunovValues, decide, gamma_mu, he, max_eig, min_eig, solve, sym
from ..theorem1 import S_N, Theorem1Matrices, theta_N
from ._matrices import PracticalMatrices, base_matrix, selectors
from ._options import BoundOptions
from ._regions import region_matrix, sector_regions

__all__ = ["eps_values", "PracticalVariables", "Certificate", "verify_certificate",
           "solve_practical"]

_RESCALE = 3.0  # re-solve when the bound is this factor away from the state unit
_MAX_RESCALES = 4  # re-solves per tau0
_LADDER = (30.0, 1.0 / 30.0)  # other state units tried when the solver fails
#: Phase 2 (:meth:`_Evaluator.certify`): the bound may lose these relative shares of
#: ``eps`` (tried in turn) for an interior point with the largest common margin.
_PHASE2_SLACKS = (1e-3, 1e-2, 5e-2)
#: The largest common margin phase 2 asks for (relative, as ``BoundOptions.margin``).
_PHASE2_MAX_MARGIN = 1e-2


def _eps_weights(m: Theorem1Matrices) -> NDArray[np.float64]:
    """Diagonal of ``diag(I_2, (1/2) I_N)`` (the paper's Eq. (17))."""
    w = np.ones(m.n_Z)
    for k in range(m.N + 1):
        w[2 + 2 * k : 4 + 2 * k] = 0.5 * (2 * k + 1)
    return w


def _eps_direction(m: Theorem1Matrices, which_eps: str) -> NDArray[np.float64]:
    """The matrix ``E`` of the bound's LMI ``P_N + S_N - eps E >= 0``: ``e_1 e_1^T`` for the
    printed ``eps_P``, else ``diag`` of :func:`_eps_weights` (``eps_1``)."""
    if which_eps == "printed":
        e = np.zeros((m.n_Z, m.n_Z))
        e[0, 0] = 1.0
        return e
    return np.diag(_eps_weights(m))


def eps_values(m: Theorem1Matrices, P: NDArray, S1: float, S2: float) -> dict[str, float]:
    """Largest ``eps_P`` and ``eps_1`` certified by numeric ``P_N, S``.

    Parameters
    ----------
    m
        Matrices of Theorem 1.
    P, S1, S2
        Numeric ``P_N`` and ``S``.

    Returns
    -------
    dict
        ``eps_P = max{e : P_N + S_N >= diag(e, 0)}`` (Schur complement on the ``z1`` entry)
        and ``eps_1 = max{e : P_N + S_N >= e diag(I_2, I_N / 2), S >= e I_2 / 2}`` (the
        paper's Eq. (17)).  Non-positive values mean no bound.
    """
    M = sym(np.asarray(P, dtype=float) + S_N(m, S1, S2))
    M22 = M[1:, 1:]
    if np.linalg.eigvalsh(M22)[0] <= 0:
        eps_p = -math.inf
    else:
        eps_p = float(M[0, 0] - M[0, 1:] @ np.linalg.solve(M22, M[1:, 0]))
    d = 1.0 / np.sqrt(_eps_weights(m))
    lam = float(np.linalg.eigvalsh(d[:, None] * M * d[None, :])[0])
    eps_1 = min(lam, 2.0 * min(S1, S2))
    return {"eps_P": eps_p, "eps_1": float(eps_1)}


@dataclass(frozen=True)
class PracticalVariables(LyapunovValues):
    """Numeric decision variables of one Theorem 2 solve (``R`` and ``tau`` clipped at 0).

    The Lyapunov variables of :class:`drilltutor.lmi.LyapunovValues` plus the S-procedure
    multipliers ``taus`` (and ``lambdas`` of the equality constraints), at ``tau0`` and
    ``v_max``.

    Attributes
    ----------
    P, S1, S2, R1, R2, Q
        As :class:`drilltutor.lmi.LyapunovValues`.
    taus : tuple of float
        S-procedure multipliers (``>= 0``).
    tau0, v_max : float
        The decay multiplier and the level ``V_max`` of the solve.
    lambdas : tuple
        Multipliers of the equality constraints (Finsler).
    """

    taus: tuple[float, ...] = ()
    tau0: float = 0.0
    v_max: float = 1.0
    lambdas: tuple = ()


#: The old name of :class:`PracticalVariables` (decision variables, not a verdict).
Certificate = PracticalVariables


def _split(pm: PracticalMatrices) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Projections on the state part ``xi`` and on ``(T, 1)`` of ``xi_bar``."""
    es = np.zeros(pm.n_bar)
    es[: pm.n_xi] = 1.0
    return np.diag(es), np.diag(1.0 - es)


def _degree(pm: PracticalMatrices, C: NDArray[np.float64]) -> int:
    """0 if ``C`` touches the state block, 1 if only the cross block, 2 if only ``(T, 1)``."""
    n = pm.n_xi
    if np.any(C[:n, :n]):
        return 0
    return 1 if np.any(C[:n, n:]) else 2


def verify_certificate(pm: PracticalMatrices, cert: PracticalVariables, *, form: str,
                       sectors: str, breakpoints=None,
                       x_unit: float | None = None) -> dict[str, float]:
    """Eigenvalue margins of every condition, recomputed with numpy (positive = holds).

    Parameters
    ----------
    pm
        Data of Theorem 2.
    cert
        The decision variables.
    form, sectors, breakpoints
        As in :class:`BoundOptions`.
    x_unit
        ``None``: margins of the matrices as they are.  A number: margins in the solve's
        scaling (``V_max = x_unit^2``, torque and constant of ``xi_bar`` divided by
        ``x_unit``: a congruence, so the signs are the same), relative margins.

    Returns
    -------
    dict
        ``Xi`` (``-lambda_max``, one per region when there are several), ``P+S_N`` (printed
        form), ``S``, ``Q``, ``Gamma_0``, ``Gamma_1`` (the paper's Eq. (12), or
        ``Gamma_x(tau0/2)`` in the rigorous form).
    """
    m, c = pm.m, cert
    if x_unit is None:
        s, d = 1.0, np.ones(pm.n_bar)
    else:
        s = x_unit**2 / c.v_max
        d = np.full(pm.n_bar, 1.0 / x_unit)
        d[: pm.n_xi] = 1.0
    D = s * d[:, None] * d[None, :]
    base = base_matrix(pm, c.P, c.S1, c.S2, c.R1, c.R2, c.Q, c.tau0, c.v_max, form=form)
    regions = sector_regions(pm, sectors, breakpoints)
    out, k = {}, 0
    for i, reg in enumerate(regions):
        n = len(reg.forms)
        lam = c.lambdas[i] if c.lambdas else None
        X = region_matrix(base, reg, c.taus[k : k + n], lam)
        k += n
        out["Xi" if len(regions) == 1 else f"Xi[{reg.name}]"] = -max_eig(D * X)
    mu = 0.0 if form == "printed" else 0.5 * c.tau0
    if form == "printed":
        out["P+S_N"] = s * min_eig(c.P + S_N(m, c.S1, c.S2))
    out["S"] = s * float(min(c.S1, c.S2))
    out["Q"] = s * min_eig(c.Q)
    for x in (0.0, 1.0):
        out[f"Gamma_{int(x)}"] = s * min_eig(gamma_mu(m, c.S1, c.S2, c.R1, c.R2, c.Q, x, mu=mu))
    return out


#: The solvers of Theorem 2: ``"clarabel"`` (conic data built once, Clarabel called
#: directly: :mod:`._direct`) and ``"cvxpy"`` (the compiled cvxpy problem: the reference).
BACKENDS: tuple[str, ...] = ("clarabel", "cvxpy")


class _PracticalLMI:
    """The LMI of one ``(pm, options)``, re-solved for many ``tau0`` and state units
    ``x_unit`` without rebuilding: by default its conic data solved by Clarabel directly
    (:class:`drilltutor.practical._direct.PracticalFamily`, the parameters entering
    linearly); ``backend="cvxpy"``: one compiled cvxpy problem with ``tau0`` and
    ``1 / x_unit`` as parameters (the reference path).

    Posed with ``V_max = x_unit^2`` and the torque and constant entries of ``xi_bar``
    divided by ``x_unit`` (see the module docstring); each multiplier is measured in the
    unit ``x_unit^degree`` of its form (:func:`_degree`).  Both backends return the
    variables unpacked the same way; the caller re-checks them with numpy.
    """

    def __init__(self, pm: PracticalMatrices, opts: BoundOptions,
                 backend: str = "clarabel") -> None:
        from .. import validate

        self.pm, self.opts = pm, opts
        self.backend = validate.choice("backend", backend, BACKENDS)
        self.last_eps = math.nan
        if self.backend == "clarabel":
            from ._direct import PracticalFamily

            self.direct = PracticalFamily(pm, opts)
            self.regions, self.degrees = self.direct.regions, self.direct.degrees
            return
        import cvxpy as cp

        nZ = pm.m.n_Z
        self.regions = sector_regions(pm, opts.sectors, opts.breakpoints)
        forms = [C for r in self.regions for C in r.forms]
        self.degrees = np.array([_degree(pm, C) for C in forms])
        self.P = cp.Variable((nZ, nZ), symmetric=True)
        self.sv, self.rv = cp.Variable(2), cp.Variable(2, nonneg=True)
        self.Q = cp.Variable((2, 2), symmetric=True)
        self.tv = cp.Variable(len(forms), nonneg=True)
        self.lams = [None if r.equality is None else cp.Variable(r.equality.shape)
                     for r in self.regions]
        self.eps = cp.Variable()
        self.tau0 = cp.Parameter(nonneg=True, value=0.0)
        self.ix = cp.Parameter(pos=True, value=1e-3)  # 1 / x_unit
        self.ix2 = cp.Parameter(pos=True, value=1e-6)  # 1 / x_unit^2
        S1, S2, R1, R2 = self.sv[0], self.sv[1], self.rv[0], self.rv[1]
        self.problem = cp.Problem(cp.Maximize(self.eps), self._constraints(S1, S2, R1, R2))
        self._phase2 = None  # compiled on first use (one search certifies once or twice)

    def phase2_problem(self):
        """Maximise the common margin ``t`` of every condition with ``eps >= eps_lo`` (a
        parameter): an interior point of the phase-1 answer's level (compiled once)."""
        if self._phase2 is None:
            import cvxpy as cp

            t = cp.Variable()
            eps_lo = cp.Parameter()
            S1, S2, R1, R2 = self.sv[0], self.sv[1], self.rv[0], self.rv[1]
            cons = self._constraints(S1, S2, R1, R2, mg=t)
            cons += [self.eps >= eps_lo, t <= _PHASE2_MAX_MARGIN]
            self._phase2 = (cp.Problem(cp.Maximize(t), cons), t, eps_lo)
        return self._phase2

    def _constraints(self, S1, S2, R1, R2, mg=None) -> list:
        """The conditions with strictness margin ``mg`` (``None``: ``opts.margin``; a cvxpy
        variable: the common margin of phase 2)."""
        import cvxpy as cp

        pm, opts, m = self.pm, self.opts, self.pm.m
        nZ, nb = m.n_Z, pm.n_bar
        mg = opts.margin if mg is None else mg
        P, Q = self.P, self.Q
        sel = selectors(pm)
        E, Ft, pi3 = sel["E"], sel["F_tilde"], sel["pi3"]
        Es, Eo = _split(pm)
        PP = P + S_N(m, S1, S2) if opts.form == "printed" else P
        # theta_bar (its state block, and its cross block times 1 / x_unit) and the tau0
        # terms: tau0 F~' PP F~ (state block), -tau0 V_max pi3' pi3 = -tau0 pi3' pi3 here
        r = sel["pi2"] - pm.T0_s * pi3  # T_nl - T0
        state = E.T @ theta_N(m, P, S1, S2, R1, R2, Q) @ E + self.tau0 * (Ft.T @ PP @ Ft)
        cross = -pm.alpha2_s * he(r.T @ (P[0:1, :] @ Ft))
        base = state + self.ix * cross - self.tau0 * (pi3.T @ pi3)
        cons = [self.sv >= mg, Q >> mg * np.eye(2)]
        k = 0
        for reg, lam in zip(self.regions, self.lams, strict=True):
            X = base
            for C in reg.forms:
                deg, t = self.degrees[k], self.tv[k]
                Cs, Cc, Co = Es @ C @ Es, Es @ C @ Eo + Eo @ C @ Es, Eo @ C @ Eo
                X = X + (t * Cs + self.ix * (t * Cc) + self.ix2 * (t * Co) if deg == 0 else
                         t * Cc + self.ix * (t * Co) if deg == 1 else t * Co)
                k += 1
            if lam is not None:
                eq = reg.equality
                X = X + he((eq @ Es).T @ lam) + self.ix * he((eq @ Eo).T @ lam)
            cons.append(sym(X) << -mg * np.eye(nb))
        mu = 0 if opts.form == "printed" else 0.5 * self.tau0
        for x in (0.0, 1.0):
            cons.append(sym(gamma_mu(m, S1, S2, R1, R2, Q, x, mu=mu)) >> mg * np.eye(2))
        M = P + S_N(m, S1, S2)
        if opts.form == "printed":
            cons.append(sym(M) >> mg * np.eye(nZ))
        cons.append(sym(M - self.eps * _eps_direction(m, opts.which_eps)) >> 0)
        if opts.which_eps != "printed":
            cons.append(cp.hstack([S1, S2]) >= 0.5 * self.eps)
        return cons

    def solve(self, tau0: float, x_unit: float,
              eps_lo: float | None = None) -> tuple[str, PracticalVariables | None]:
        """Solve at ``tau0`` in the state unit ``x_unit``; the variables come back in the
        original units with the options' ``V_max``.  ``eps_lo`` given: phase 2 (maximise
        the common margin with the solve's ``eps >= eps_lo``, in the solve's units)."""
        if self.backend == "clarabel":
            return self._solve_direct(tau0, x_unit, eps_lo)
        self.tau0.value = float(tau0)
        self.ix.value, self.ix2.value = 1.0 / x_unit, 1.0 / x_unit**2
        if eps_lo is None:
            problem = self.problem
        else:
            problem, t, lo = self.phase2_problem()
            lo.value = float(eps_lo)
        status = solve(problem).status
        if eps_lo is not None and status == "optimal" and not float(t.value) > 0:
            status = "optimal_no_margin"  # phase 2 found no interior point: inconclusive
        if self.P.value is None:
            return status, None
        v = self.opts.v_max
        k = v / x_unit**2  # homogeneity: from V_max = x_unit^2 to V_max = v
        back = np.ones(self.pm.n_bar)
        back[self.pm.n_xi :] = x_unit
        taus = [k * max(float(t), 0.0) * x_unit ** int(g)
                for t, g in zip(self.tv.value, self.degrees, strict=True)]
        cert = PracticalVariables(
            P=k * sym(np.asarray(self.P.value, dtype=float)),
            S1=k * float(self.sv.value[0]), S2=k * float(self.sv.value[1]),
            R1=k * max(float(self.rv.value[0]), 0.0), R2=k * max(float(self.rv.value[1]), 0.0),
            Q=k * sym(np.asarray(self.Q.value, dtype=float)),
            taus=tuple(taus), tau0=float(tau0), v_max=v,
            lambdas=tuple(None if lam is None else k * np.asarray(lam.value) * back[None, :]
                          for lam in self.lams),
        )
        self.last_eps = float(self.eps.value) if self.eps.value is not None else math.nan
        return status, cert

    def _solve_direct(self, tau0: float, x_unit: float,
                      eps_lo: float | None) -> tuple[str, PracticalVariables | None]:
        """:meth:`solve` by Clarabel directly (the same statuses and unpacking)."""
        info, x = self.direct.solve(tau0, x_unit, eps_lo)
        status = info.status
        if x is None:
            return status, None
        if eps_lo is not None and status == "optimal" and not float(x[self.direct.n1]) > 0:
            status = "optimal_no_margin"  # phase 2 found no interior point: inconclusive
        self.last_eps = float(x[self.direct.i_eps])
        return status, self.direct.unpack(x, tau0, x_unit)


def _bound_from_eps(v_max: float, eps: float) -> float:
    return math.sqrt(v_max / eps) if eps > 0 and math.isfinite(eps) else math.inf


class _Evaluator:
    """Solves Theorem 2 at given ``tau0`` values, keeping the state unit matched to the
    bound (and trying other units when the solver fails in the current one)."""

    def __init__(self, pm: PracticalMatrices, opts: BoundOptions, x_unit: float = 400.0,
                 backend: str = "clarabel"):
        self.pm, self.opts = pm, opts
        self.lmi = _PracticalLMI(pm, opts, backend)
        self.x_unit = float(x_unit)
        self.anchored = False  # a search answer has fixed the state unit
        self.solves = 0

    def __call__(self, tau0: float, *, search: bool = False,
                 follow: bool = True) -> dict[str, Any]:
        """Solve at one ``tau0`` and verify; returns verdict, margins, eps, X_bound.

        ``search=True`` (a trial of the tau0 search, certified later by :meth:`certify`):
        no other units are tried when the solver fails, and the unit follows accurate
        answers only; ``follow=False``: an accurate answer is kept in the unit it came
        in (the search's anchor)."""
        res = self._once(tau0, self.x_unit)
        seen = {res["x_unit"]: res}  # the same data give the same answer: not solved twice
        # a search trial tries other units only until one answer has fixed the unit
        tries = [] if search and self.anchored else [self.x_unit * f for f in _LADDER]
        good = ("optimal",) if search else ("optimal", "optimal_inaccurate")
        for _ in range(_MAX_RESCALES):
            x = res["X_raw"]
            usable = res["status"] in good and 1.0 <= x <= 1e9
            if usable:
                if not follow or 1.0 / _RESCALE <= x / res["x_unit"] <= _RESCALE:
                    break
                nxt = x  # follow the solution
            elif res["verdict"] == "infeasible" or not tries:
                break
            else:
                nxt = tries.pop(0)  # no usable solution in this unit: try another one
            new = seen[nxt] if nxt in seen else self._once(tau0, nxt)
            seen[nxt] = new
            if new["verdict"] == "feasible" or res["verdict"] != "feasible":
                res = new
        if res["verdict"] == "feasible" or (search and res["status"] == "optimal"
                                            and 1.0 <= res["X_raw"] <= 1e9):
            self.x_unit, self.anchored = res["x_unit"], True
        return res

    def certify(self, res: dict[str, Any]) -> dict[str, Any]:
        """Phase 2 at the ``tau0`` and unit of a phase-1 answer ``res``: keep ``eps`` within
        a small share of the answer's (:data:`_PHASE2_SLACKS`, tried in turn) and maximise
        the common margin, so that the numpy re-check has room; the result is verified and
        decided like any solve (``res`` itself when it has no ``eps`` to start from)."""
        eps = res.get("eps_solve", math.nan)
        if not (math.isfinite(eps) and eps > 0):
            return res
        out = res
        for slack in _PHASE2_SLACKS:
            new = self._once(res["tau0"], res["x_unit"], eps_lo=(1.0 - slack) * eps)
            new["phase"] = 2
            if new["verdict"] == "feasible":
                return new
            if out["verdict"] != "feasible":
                out = new
        return out

    def _once(self, tau0: float, x_unit: float, eps_lo: float | None = None) -> dict[str, Any]:
        self.solves += 1
        status, cert = self.lmi.solve(tau0, x_unit, eps_lo)
        opts = self.opts
        if cert is None:
            return {"status": status, "verdict": decide(status, {}, tol=opts.margin),
                    "margins": {}, "eps_P": -math.inf, "eps_1": -math.inf, "X": math.inf,
                    "X_raw": math.inf, "cert": None, "tau0": tau0, "x_unit": x_unit}
        margins = verify_certificate(self.pm, cert, form=opts.form, sectors=opts.sectors,
                                     breakpoints=opts.breakpoints, x_unit=x_unit)
        eps = eps_values(self.pm.m, cert.P, cert.S1, cert.S2)
        chosen = eps["eps_P"] if opts.which_eps == "printed" else eps["eps_1"]
        slacks = dict(margins)
        slacks["eps"] = 1.0 if chosen > 0 else -1.0  # a bound needs eps > 0
        verdict = decide(status, slacks, tol=opts.margin)
        raw = _bound_from_eps(cert.v_max, chosen)
        return {"status": status, "verdict": verdict, "margins": margins,
                "eps_P": eps["eps_P"], "eps_1": eps["eps_1"],
                "X": raw if verdict == "feasible" else math.inf, "X_raw": raw,
                "cert": cert, "tau0": tau0, "x_unit": x_unit, "eps_solve": self.lmi.last_eps}


def solve_practical(pm: PracticalMatrices, tau0: float, *,
                    options: BoundOptions | None = None,
                    backend: str = "clarabel") -> tuple[dict[str, Any], Any]:
    """Step 4 of the paper's procedure at a fixed ``tau0``: maximise eps, then verify.

    Parameters
    ----------
    pm
        Data of Theorem 2 (:func:`build_practical`).
    tau0
        The decay rate of the S-procedure, ``> 0``.
    options
        :class:`BoundOptions` (``None``: :data:`drilltutor.practical.PAPER`).
    backend
        ``"clarabel"`` (Clarabel on conic data built once) or ``"cvxpy"`` (the reference).

    Returns
    -------
    (info, variables)
        ``info`` has ``verdict``, ``status``, ``margins``, ``eps_P``, ``eps_1`` and ``X``
        (the bound for ``which_eps``); ``variables`` is a :class:`PracticalVariables` or
        ``None``.
    """
    from .. import validate
    from ._options import PAPER

    opts = PAPER if options is None else options
    tau0 = validate.positive("tau0", tau0)
    info = _Evaluator(pm, opts, backend=backend)(tau0)
    return info, info.pop("cert")
