"""The paper's first-order explicit scheme (the footnote of its simulation section).

Explicit Euler + upwind on the Riemann coordinates (CFL ``c dt / dx <= 1``), explicit
Euler on ``z1, z2`` and the single-valued ``sign(0) = 0`` friction of the paper's Eq. (2)
(no stick phase: a stuck bit chatters around 0 by one friction kick per step).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from .. import validate
from ..errors import ParameterError
from ..parameters import NormalizedParameters
from ._equilibrium import check_cells
from ._problem import Problem, Records, State, advance_steps
from ._scheme import SchemeBase

__all__ = ["FirstOrder"]


@dataclass(frozen=True)
class FirstOrder(SchemeBase):
    """First-order explicit scheme of the paper, ``sign(0) = 0``.

    Parameters
    ----------
    cells
        Space cells (``>= 2``).
    dt
        Time step; default ``dx / (2 c)`` (CFL number 1/2: at CFL 1 the explicit friction
        chatter excites an undamped grid-scale wave that grows); must satisfy
        ``dt <= dx / c``.
    backend
        ``"numpy"`` (default: the vectorised numpy stepper, the reference), ``"numba"`` or
        ``"auto"`` (compiled kernel when numba imports, else numpy; about 10x less CPU).
        The kernel makes the same arithmetic; only ``exp`` in the friction may differ from
        numpy's (SIMD) one by an ulp, and the explicit friction chatter of a stuck bit
        amplifies such a difference (as it does one between two numpy builds): linear and
        slipping runs agree to rounding, stick-slip runs agree until the chatter starts,
        then statistically.
    """

    cells: int = 80
    dt: float | None = None
    backend: str = "numpy"
    name = "paper"

    def __post_init__(self) -> None:
        from .filippov import BACKENDS

        validate.choice("backend", self.backend, BACKENDS)
        object.__setattr__(self, "cells", check_cells(self.cells))
        if self.dt is not None:
            object.__setattr__(self, "dt", validate.positive("dt", self.dt))

    def resolve_dt(self, p: NormalizedParameters) -> float:
        """The step, checked against the CFL condition.

        Parameters
        ----------
        p
            Normalised parameters; the wave speed ``c`` sets the CFL limit ``dx / c``.

        Returns
        -------
        float
            ``dt`` (default ``dx / (2 c)``).
        """
        dx_c = 1.0 / (p.c * self.cells)
        if self.dt is None:
            return 0.5 * dx_c
        if self.dt > dx_c * (1 + 1e-12):
            raise ParameterError(
                f"dt = {self.dt:.6g} breaks the CFL condition c dt / dx <= 1 of the paper "
                f"scheme: dt must be <= dx / c = {dx_c:.6g} for cells = {self.cells}"
            )
        return self.dt

    def _friction(self, problem: Problem, z1: NDArray) -> NDArray:
        if problem.model.linear:
            return problem.T0
        law = problem.model.friction
        return law.slip_magnitude_array(np.abs(z1), 1.0) * np.sign(z1)

    def start(self, problem: Problem, state: State) -> None:
        """``F = T_nl(z1)`` (``sign(0) = 0``) or ``T0``.

        Parameters
        ----------
        problem
            The batch whose friction law (or ``T0``, when linear) gives ``F``.
        state
            Its state; only ``F`` is set (the scheme keeps no stick mode).
        """
        state.F = np.broadcast_to(self._friction(problem, state.z1), state.z1.shape).copy()

    def _stuck(self, problem: Problem, state: State) -> NDArray[np.bool_]:
        """``|z1|`` below one explicit friction kick ``dt alpha2 T_sb mu_sb``."""
        return np.abs(state.z1) <= problem.dt * problem.bit.a2 * problem.bit.bound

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
        """The compiled or the numpy (vectorised) stepper.

        Parameters
        ----------
        problem
            The batch.

        Returns
        -------
        Stepper
            The compiled ``FirstOrderKernelStepper`` or :class:`FirstOrderStepper`.
        """
        if self.use_kernel():
            from ._kernel import FirstOrderKernelStepper

            return FirstOrderKernelStepper(self, problem)
        return FirstOrderStepper(self, problem)


class FirstOrderStepper:
    """Explicit Euler + upwind, vectorised over the batch (buffers reused step to step).

    The field is stepped in a layout of its own, ``W[r, j, i]`` (member last), and copied
    back into ``state.U[i, r, j]`` at the end of :meth:`advance`: every operation of the
    step is then one contiguous loop over ``members x nodes`` (on ``state.U``'s layout
    numpy loops member by member over the nodes, several times slower at 80 cells).  The
    arithmetic is the same, so the values are those of the step on ``state.U``.
    """

    def __init__(self, scheme: FirstOrder, problem: Problem) -> None:
        self.scheme, self.pb = scheme, problem
        B, n1 = problem.B, problem.cells + 1
        self.W = np.empty((2, n1, B))
        self.V = np.empty_like(self.W)
        self.s = np.empty((n1, B))
        p = problem.p
        self.nu = p.c * problem.dt * problem.cells  # CFL number
        self.g2 = 0.5 * p.gamma_t * problem.dt
        # the top condition (see Problem.top_outgoing), its constants computed once
        cG = p.c * (p.g + problem.kp)
        self.top = (1.0 - cG, 1.0 + cG, problem.kp * problem.om, 2.0 * p.c, problem.ki)
        self.kick = problem.dt * problem.bit.a2 * problem.bit.bound

    def step(self, state: State, k: int) -> None:
        """Step ``k - 1 -> k`` of every member (``state.F`` holds ``T_nl(z1)`` of the
        current ``z1``: the explicit friction of this step)."""
        pb, b = self.pb, self.pb.bit
        n, dt, nu = pb.cells, pb.dt, self.nu
        W, V, s = self.W, self.V, self.s
        c1, c2 = W[0], W[1]
        np.add(c1, c2, out=s)
        s *= self.g2
        v1 = V[0, :-1]  # c1 + nu (c1[j+1] - c1[j]) - s
        np.subtract(c1[1:], c1[:-1], out=v1)
        v1 *= nu
        v1 += c1[:-1]
        v1 -= s[:-1]
        v2 = V[1, 1:]  # c2 - nu (c2[j] - c2[j-1]) - s
        np.subtract(c2[1:], c2[:-1], out=v2)
        v2 *= nu
        np.subtract(c2[1:], v2, out=v2)
        v2 -= s[1:]
        state.z2 = state.z2 + dt * (0.5 * (c1[0] + c2[0]) - pb.om)
        one_m, one_p, kpom, c2x, ki = self.top
        V[1, 0] = (one_m * V[0, 0] + c2x * (kpom - ki * state.z2)) / one_p
        z1 = state.z1
        state.z1 = z1 + dt * (b.A1c * (c2[n] - z1) - b.a2cb * z1 - b.a2 * state.F)
        state.F = self.scheme._friction(pb, state.z1)
        V[0, n] = 2.0 * state.z1 - V[1, n]
        self.W, self.V = V, W

    def field(self) -> NDArray:
        """The field as :func:`~._problem.record` reads it, rows ``(B, 2 (cells + 1))``:
        a view of ``W`` (no copy)."""
        return self.W.reshape(-1, self.pb.B).T

    def advance(self, state: State, k1: int, rec: Records) -> None:
        """Steps ``state.k + 1 .. k1``, recording and checking the bound."""
        pb = self.pb
        self.W[...] = state.U.transpose(1, 2, 0)
        if pb.model.linear:
            none = np.zeros(pb.B, dtype=bool)
            advance_steps(pb, state, k1, rec, self.step, lambda st: none, self.field)
        else:
            stuck = lambda st: np.abs(st.z1) <= self.kick  # noqa: E731
            advance_steps(pb, state, k1, rec, self.step, stuck, self.field)
        state.U[...] = self.W.transpose(2, 0, 1)
