"""The second-order scheme in Riemann coordinates with the true Filippov stick phase.

Riemann coordinates ``chi1 = phi_t + c phi_x`` (travels toward ``x = 0``, enters at
``x = 1``) and ``chi2 = phi_t - c phi_x`` (enters at ``x = 0``) of the paper's Eq. (6).
With ``dx = c dt`` the transport is exact on the grid; the damping ``-gamma_t / 2 (chi1 +
chi2)`` is integrated along both characteristics with the implicit trapezoid rule (a
closed-form 2x2 solve per node).  At ``x = 0`` the top condition with the PI of the paper's
Eq. (9), the characteristic and the trapezoid rule for ``z2`` form a linear 3x3 system
solved exactly.  At ``x = 1``, ``phi_t(1) = z1`` gives ``chi1(1) = 2 z1 - chi2(1)`` and the
bit ODE driven by the incoming wave is integrated with Heun's method, with the set-valued
friction of the paper's Eq. (2) at ``z1 = 0`` (see :mod:`._bit`).

Two implementations of the same step: the pure-numpy one (vectorised over the batch, the
reference) and a compiled one (numba, :mod:`._kernel`) that agrees with it to rounding.  The
compiled one steps the members of a batch on as many threads as numba's thread count
(``NUMBA_NUM_THREADS``, by default one per core; Python threads running the compiled member
step without the GIL; a single run stays on the calling thread), with the results of a
serial run bit for bit.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from .. import validate
from ..errors import ParameterError
from ..parameters import NormalizedParameters
from ._bit import KIND_NAMES, MAX_EVENTS_PER_STEP, _event_step, initial_mode, substeps
from ._equilibrium import check_cells
from ._problem import Problem, Records, State, advance_steps
from ._scheme import SchemeBase

__all__ = ["Filippov", "BACKENDS"]

BACKENDS: tuple[str, ...] = ("auto", "numba", "numpy")


@dataclass(frozen=True)
class Filippov(SchemeBase):
    """Second-order scheme, exact transport, true stick phase (the default).

    Parameters
    ----------
    cells
        Space cells (``>= 2``); the step is ``dt = dx / c = 1 / (c cells)``.
    backend
        ``"auto"`` (compiled kernel when numba imports, else numpy), ``"numba"`` or
        ``"numpy"`` (the pure-numpy reference).  The kernel runs a batch on as many threads
        as numba's count (``numba.set_num_threads`` or ``NUMBA_NUM_THREADS`` limit them).
    """

    cells: int = 80
    backend: str = "auto"
    name = "filippov"

    def __post_init__(self) -> None:
        object.__setattr__(self, "cells", check_cells(self.cells))
        validate.choice("backend", self.backend, BACKENDS)

    def resolve_dt(self, p: NormalizedParameters) -> float:
        """The step, fixed by the grid.

        Parameters
        ----------
        p
            Normalised parameters (their wave speed ``c`` and the grid fix ``dt``).

        Returns
        -------
        float
            ``dt = 1 / (c cells)``.
        """
        return 1.0 / (p.c * self.cells)

    def check_dt(self, p: NormalizedParameters, dt: float | None) -> None:
        """Refuse a ``dt`` other than the one the grid fixes.

        Parameters
        ----------
        p
            Normalised parameters.
        dt
            A requested step (``None``: nothing to check).
        """
        if dt is None:
            return
        dx_c = self.resolve_dt(p)
        if not math.isclose(validate.finite("dt", dt), dx_c, rel_tol=1e-9):
            raise ParameterError(
                f"dt is fixed by the grid for scheme='filippov' (dt = dx / c = {dx_c:.6g}); "
                "change cells instead"
            )

    def start(self, problem: Problem, state: State) -> None:
        """Initial slip branch or stick state of every member.

        Parameters
        ----------
        problem
            The batch: its model (linear or not) and friction law pick each member's mode.
        state
            Its state; ``mode``, ``F`` and ``slope`` are set here (stick events logged).
        """
        n, b = problem.cells, problem.bit
        c = b.as_tuple()
        if problem.model.linear:
            state.F[:] = problem.T0
            state.slope[:] = b.A1c * (state.U[:, 1, n] - state.z1) - b.a2cb * state.z1
            state.slope -= b.a2 * problem.T0
            state.mode[:] = 1
            return
        law = problem.model.friction
        for i in range(problem.B):
            z, w = float(state.z1[i]), float(state.U[i, 1, n])
            m = initial_mode(z, w, c)
            state.mode[i] = m
            if m == 0:
                state.F[i] = b.Kd * w
                state.events[i].append((0.0, "stick"))
            else:
                state.F[i] = m * law.slip_magnitude(z, m)
                state.slope[i] = b.A1c * (w - z) - b.a2cb * z - b.a2 * state.F[i]

    def _stuck(self, problem: Problem, state: State) -> NDArray[np.bool_]:
        """Members in a true stick phase (``mode == 0``)."""
        return state.mode == 0

    def use_kernel(self) -> bool:
        """Whether this run uses the compiled kernel.

        Returns
        -------
        bool
            ``True`` for the numba kernel.
        """
        if self.backend == "numpy":
            return False
        from . import _kernel

        if self.backend == "numba" and not _kernel.available():
            raise ParameterError("backend='numba' needs numba installed (pip install numba)")
        return _kernel.available()

    def stepper(self, problem: Problem):
        """The compiled or the numpy stepper.

        Parameters
        ----------
        problem
            The batch to step.

        Returns
        -------
        Stepper
            :class:`NumpyStepper` or the compiled ``KernelStepper``.
        """
        if self.use_kernel():
            from ._kernel import KernelStepper

            return KernelStepper(problem)
        return NumpyStepper(problem)


@dataclass(frozen=True, eq=False)
class TopSolve:
    """The exact 3x3 solve at ``x = 0``, as rows of its inverse (shape ``(3, B)`` each)."""

    m_r1: NDArray[np.float64]
    m_r3: NDArray[np.float64]
    kcon: NDArray[np.float64]
    a: float
    kap: float
    nsub: int


def top_solve(problem: Problem) -> TopSolve:
    """Constants of the implicit trapezoid rule and of the top boundary solve.

    Unknowns ``X = chi1(0)``, ``Y = chi2(0)``, ``Z = z2`` at the new step::

        (1 + a) X + a Y = r1,
        -(1 - c G) X + (1 + c G) Y + 2 c ki Z = 2 c kp Omega0,
        -dt/4 X - dt/4 Y + Z = z2 + dt/2 phi_t0 - dt Omega0,

    with ``a = gamma_t dt / 4`` and ``G = g + kp``.
    """
    p, dt, B = problem.p, problem.dt, problem.B
    c = p.c
    a = 0.25 * p.gamma_t * dt
    cG = c * (p.g + problem.kp)
    M = np.zeros((B, 3, 3))
    M[:, 0, 0] = 1.0 + a
    M[:, 0, 1] = a
    M[:, 1, 0] = -(1.0 - cG)
    M[:, 1, 1] = 1.0 + cG
    M[:, 1, 2] = 2.0 * c * problem.ki
    M[:, 2, 0] = -0.25 * dt
    M[:, 2, 1] = -0.25 * dt
    M[:, 2, 2] = 1.0
    Mi = np.linalg.inv(M)
    return TopSolve(
        m_r1=Mi[:, :, 0].T.copy(),
        m_r3=Mi[:, :, 2].T.copy(),
        kcon=(Mi[:, :, 1] * (2.0 * c * problem.kp * problem.om)[:, None]).T.copy(),
        a=a,
        kap=a / (1.0 + 2.0 * a),
        nsub=substeps(p, problem.model.friction, dt),
    )


def transport(U: NDArray, V: NDArray, a: float, kap: float) -> None:
    """Interior of a step: exact transport and the implicit trapezoid rule for the damping.

    ``U`` and ``V`` have shape ``(..., 2, n + 1)``; ``V`` receives the new values on every
    node but the incoming boundary ones (``chi1`` at ``x = 1``, ``chi2`` at ``x = 0``).
    """
    s = (U[..., 0, :] + U[..., 1, :]) * a
    V[..., 0, :-1] = U[..., 0, 1:] - s[..., 1:]
    V[..., 1, 1:] = U[..., 1, :-1] - s[..., :-1]
    S = (V[..., 0, 1:-1] + V[..., 1, 1:-1]) * kap
    V[..., 0, 1:-1] -= S
    V[..., 1, 1:-1] -= S


class NumpyStepper:
    """The pure-numpy step, vectorised over the batch (the reference implementation)."""

    def __init__(self, problem: Problem) -> None:
        self.pb = problem
        self.ts = top_solve(problem)
        self.V = np.empty((problem.B, 2, problem.cells + 1))
        self.ev_t = np.zeros((problem.B, MAX_EVENTS_PER_STEP + 1))
        self.ev_k = np.zeros((problem.B, MAX_EVENTS_PER_STEP + 1), dtype=np.int64)
        self.c = problem.bit.as_tuple()

    def _bit(self, state: State, w0: NDArray, w1: NDArray, t: float) -> NDArray:
        """New ``z1`` of every member (Heun sub-steps; switching members event-stepped)."""
        pb, b, nsub = self.pb, self.pb.bit, self.ts.nsub
        dt, law = pb.dt, pb.model.friction
        sm = state.mode.astype(float)
        zc, fa, h = state.z1, state.slope, dt / nsub

        def f(z, w):
            return b.A1c * (w - z) - b.a2cb * z - b.a2 * sm * law.slip_magnitude_array(z, sm)

        for isub in range(nsub):
            if isub:
                fa = f(zc, w0 + (w1 - w0) * (isub / nsub))
            zp = zc + h * fa
            fp = f(zp, w0 + (w1 - w0) * ((isub + 1) / nsub))
            zc = zc + 0.5 * h * (fa + fp)
        stuck = state.mode == 0
        D1 = b.Kd * w1
        flag = np.where(stuck, np.abs(D1) > b.bound, sm * zc <= 0) & state.alive
        z1 = np.where(stuck, 0.0, zc)
        Fs = sm * law.slip_magnitude_array(z1, sm)
        state.F = np.where(stuck, D1, Fs)
        state.slope = b.A1c * (w1 - z1) - b.a2cb * z1 - b.a2 * Fs
        state.slope[stuck] = 0.0
        c = self.c
        ev_n = np.zeros(pb.B, dtype=np.int64)
        for i in np.nonzero(flag)[0]:
            zi, mi, Fi, si = _event_step(
                float(state.z1[i]), int(state.mode[i]), float(w0[i]), float(w1[i]),
                dt, nsub, c, t, self.ev_t, self.ev_k, ev_n, i,
            )  # fmt: skip
            z1[i], state.mode[i], state.F[i], state.slope[i] = zi, mi, Fi, si
            state.events[i].extend(
                (float(self.ev_t[i, j]), KIND_NAMES[self.ev_k[i, j]]) for j in range(ev_n[i])
            )
        return z1

    def step(self, state: State, k: int) -> None:
        """Step ``k - 1 -> k`` of every member."""
        pb, ts, b = self.pb, self.ts, self.pb.bit
        n, dt, U, V = pb.cells, pb.dt, state.U, self.V
        transport(U, V, ts.a, ts.kap)
        r3 = state.z2 + (0.25 * dt) * (U[:, 0, 0] + U[:, 1, 0]) - dt * pb.om
        sol = ts.m_r1 * V[:, 0, 0] + ts.m_r3 * r3 + ts.kcon
        V[:, 0, 0], V[:, 1, 0], state.z2 = sol[0], sol[1], sol[2]
        w0, q = U[:, 1, n], V[:, 1, n].copy()
        zpred = state.z1 + dt * state.slope
        w1 = q - (2.0 * ts.a) * zpred
        if pb.model.linear:
            ln = b.A1c * (w1 - zpred) - b.a2cb * zpred - b.a2 * pb.T0
            state.z1 = state.z1 + 0.5 * dt * (state.slope + ln)
            wf = q - 2.0 * ts.a * state.z1
            state.slope = b.A1c * (wf - state.z1) - b.a2cb * state.z1 - b.a2 * pb.T0
        else:
            state.z1 = self._bit(state, w0, w1, (k - 1) * dt)
            wf = q - 2.0 * ts.a * state.z1
        V[:, 1, n] = wf
        V[:, 0, n] = 2.0 * state.z1 - wf
        state.U, self.V = V, U

    def advance(self, state: State, k1: int, rec: Records) -> None:
        """Steps ``state.k + 1 .. k1`` (all members in step), recording and checking."""
        pb = self.pb
        linear = pb.model.linear
        advance_steps(pb, state, k1, rec, self.step, lambda st: (st.mode == 0) & (not linear))
