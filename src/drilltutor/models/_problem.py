"""A batch of closed loops set up on a grid: constants, state, records.

The schemes (one per file) advance a :class:`State` between steps ``k0`` and ``k1`` and
write into a :class:`Records`; :mod:`._simulate` builds both and turns them into results.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Protocol

import numpy as np
from numpy.typing import NDArray

from ..operating import OperatingPoint
from ..parameters import NormalizedParameters
from ._bit import BitConstants, bit_constants
from ._equilibrium import Equilibrium, TorsionalModel, equilibrium
from ._initial import InitialCondition
from ._result import DIVERGENCE_BOUND
from ._save import SaveAt

__all__ = ["Problem", "State", "Records", "Stepper", "Scheme", "build_problem"]


@dataclass(frozen=True, eq=False)
class Problem:
    """Everything constant over a run of ``B`` members on ``cells`` cells."""

    model: TorsionalModel
    points: tuple[OperatingPoint, ...]
    cells: int
    dt: float
    n_steps: int
    x: NDArray[np.float64]
    om: NDArray[np.float64]
    kp: NDArray[np.float64]
    ki: NDArray[np.float64]
    T0: NDArray[np.float64]
    eqs: tuple[Equilibrium | None, ...]
    Uinf: NDArray[np.float64]  # (B, 2, n + 1) Riemann coordinates of X_inf (0 if none)
    zinf: NDArray[np.float64]  # (B, 2)
    wflat: NDArray[np.float64]  # trapezoid weights of (1/2) int |chi~|^2 on the flat (2, n+1)
    bit: BitConstants

    @property
    def p(self) -> NormalizedParameters:
        """Normalised parameters."""
        return self.model.p

    @property
    def B(self) -> int:
        """Batch size."""
        return self.om.size

    def top_outgoing(self, chi1_0: NDArray, z2: NDArray) -> NDArray:
        """``chi2(0)`` from the top condition ``phi_x(0) = (g + kp) phi_t(0) - kp Omega0 +
        ki z2`` of the paper's Eq. (6) with the PI of Eq. (9)."""
        p = self.p
        cG = p.c * (p.g + self.kp)
        return ((1.0 - cG) * chi1_0 + 2.0 * p.c * (self.kp * self.om - self.ki * z2)) / (1.0 + cG)


@dataclass(eq=False)
class State:
    """The evolving state of the batch (mutated by the steppers)."""

    U: NDArray[np.float64]  # (B, 2, n + 1): chi1, chi2 on the nodes
    z1: NDArray[np.float64]
    z2: NDArray[np.float64]
    mode: NDArray[np.int64]  # +1 / -1 slipping on that branch, 0 stuck
    F: NDArray[np.float64]  # applied nonlinear friction
    slope: NDArray[np.float64]  # z1' at the end of the last step
    k: NDArray[np.int64]  # steps done, per member
    alive: NDArray[np.bool_]  # not diverged
    diverged_at: NDArray[np.float64]  # NaN while alive
    events: list[list[tuple[float, str]]] = field(default_factory=list)
    #: (B, 2) the largest ``|z1 - z1_inf|``, ``|z2 - z2_inf|`` still counted as bounded
    #: (:func:`divergence_scale`); infinite unless set
    zbound: NDArray[np.float64] | None = None


@dataclass(eq=False)
class Records:
    """Series records ``R[i, q, j]`` (member ``i``; q: z1, z2, phi_t0, energy, F, stuck;
    record ``j``) at times ``Rt[j]``."""

    R: NDArray[np.float64]
    Rt: NDArray[np.float64]
    every: int
    n_rec: int = 0
    energy: bool = True  # whether the energy series is recorded (NaN otherwise)
    _scratch: NDArray[np.float64] | None = None

    def scratch(self, B: int, m: int) -> NDArray[np.float64]:
        """A reusable ``(B, m)`` work array."""
        if self._scratch is None or self._scratch.shape != (B, m):
            self._scratch = np.empty((B, m))
        return self._scratch

    @classmethod
    def empty(cls, problem: Problem, save: SaveAt) -> Records:
        """Records for a run of ``problem`` saved by ``save``."""
        cap = save.n_records(problem.n_steps)
        R = np.full((problem.B, 6, cap), np.nan)
        return cls(R=R, Rt=np.full(cap, np.nan), every=save.every, energy=save.energy)

    def slot(self, k: int, n_steps: int) -> int:
        """Index of the record of step ``k`` (``-1`` if step ``k`` is not recorded)."""
        if k == 0:
            return 0
        if k % self.every == 0:
            return k // self.every
        if k == n_steps:
            return n_steps // self.every + 1
        return -1


class Stepper(Protocol):
    """Advances a :class:`State` of a :class:`Problem`."""

    def advance(self, state: State, k1: int, rec: Records) -> None:
        """Advance every live member from ``state.k`` to step ``k1`` (recording as it goes)."""


class Scheme(Protocol):
    """A discretisation of the distributed loop (one per file)."""

    name: str
    cells: int

    def resolve_dt(self, p: NormalizedParameters) -> float:
        """The time step on ``cells`` cells."""

    def stepper(self, problem: Problem) -> Stepper:
        """A stepper for ``problem``."""

    def start(self, problem: Problem, state: State) -> None:
        """Initial ``mode``, ``F`` and ``slope`` (and the events at ``t = 0``)."""

    def stuck_now(self, problem: Problem, state: State) -> NDArray[np.bool_]:
        """Whether each member counts as stuck now."""


def build_problem(
    model: TorsionalModel,
    points: tuple[OperatingPoint, ...],
    cells: int,
    dt: float,
    t_end: float,
) -> Problem:
    """Constants of a batch run (equilibria, energy weights, step count)."""
    p = model.p
    x = np.linspace(0.0, 1.0, cells + 1)
    om = np.array([pt.omega0 for pt in points], dtype=float)
    eqs = tuple(equilibrium(pt, params=p) if pt.ki != 0 else None for pt in points)
    B = len(points)
    Uinf = np.zeros((B, 2, cells + 1))
    zinf = np.zeros((B, 2))
    for i, e in enumerate(eqs):
        if e is not None:
            Uinf[i] = e.chi(x).T
            zinf[i] = (e.z1, e.z2)
    wq = np.full(cells + 1, 1.0 / cells)
    wq[0] = wq[-1] = 0.5 / cells
    return Problem(
        model=model,
        points=points,
        cells=cells,
        dt=dt,
        n_steps=int(math.ceil(t_end / dt - 1e-9)),
        x=x,
        om=om,
        kp=np.array([pt.kp for pt in points], dtype=float),
        ki=np.array([pt.ki for pt in points], dtype=float),
        T0=np.array([model.friction.T0(o) for o in om]),
        eqs=eqs,
        Uinf=Uinf,
        zinf=zinf,
        wflat=0.5 * np.concatenate([wq, wq]),
        bit=bit_constants(p, model.friction),
    )


def initial_state(problem: Problem, ics: list[InitialCondition]) -> State:
    """State at ``t = 0``; the outgoing boundary values are projected onto the boundary
    conditions (data that violate them send a jump into the pipe: the weak solution)."""
    p = problem.p
    B, n = problem.B, problem.cells
    U = np.empty((B, 2, n + 1))
    z = np.empty((B, 2))
    for i in range(B):
        px, pt, zi = ics[i].on_grid(problem.x)
        U[i, 0] = pt + p.c * px
        U[i, 1] = pt - p.c * px
        z[i] = zi
    z1, z2 = z[:, 0].copy(), z[:, 1].copy()
    zbound = divergence_scale(problem.zinf, z)
    U[:, 1, 0] = problem.top_outgoing(U[:, 0, 0], z2)
    U[:, 0, n] = 2.0 * z1 - U[:, 1, n]
    return State(
        U=U,
        z1=z1,
        z2=z2,
        mode=np.zeros(B, dtype=np.int64),
        F=np.zeros(B),
        slope=np.zeros(B),
        k=np.zeros(B, dtype=np.int64),
        alive=np.ones(B, dtype=bool),
        diverged_at=np.full(B, np.nan),
        events=[[] for _ in range(B)],
        zbound=zbound,
    )


def divergence_scale(zinf: NDArray, z0: NDArray) -> NDArray[np.float64]:
    """The divergence bound of each member on ``|z - z_inf|``, component by component.

    :data:`DIVERGENCE_BOUND` times the state's own scale ``max(1, |z_inf|, |z(0) - z_inf|)``:
    the integral state ``z2_inf = (phi_x(0) - g Omega0) / ki`` is about ``1.7e6`` at
    ``ki = 1e-5``, so an absolute bound would call the equilibrium itself diverged (and a
    start far from it would be diverged at ``t = 0``).

    Parameters
    ----------
    zinf, z0 : ndarray, shape (B, 2)
        The equilibrium's ``(z1, z2)`` (0 without one) and the initial ``(z1, z2)``.

    Returns
    -------
    ndarray, shape (B, 2)
        The bounds (a NaN start gives a NaN bound: that member is diverged at once).
    """
    scale = np.maximum(np.maximum(1.0, np.abs(zinf)), np.abs(np.asarray(z0) - zinf))
    return DIVERGENCE_BOUND * scale


def record(
    problem: Problem, state: State, rec: Records, j: int, t: float, stuck, field=None
) -> None:
    """Write record ``j`` (time ``t``) for the whole batch (vectorised).

    ``field`` is the field of every member as rows ``(B, 2 (cells + 1))``, ``chi_1`` nodes
    then ``chi_2`` nodes (default: ``state.U``'s); a stepper that holds the field in a
    layout of its own passes a view of it.
    """
    B = problem.B
    if field is None:
        field = state.U.reshape(B, -1)
    if rec.energy:
        d = rec.scratch(B, problem.Uinf.size // B)
        np.subtract(field, problem.Uinf.reshape(B, -1), out=d)
        np.multiply(d, d, out=d)
        e = d @ problem.wflat
        e += (state.z1 - problem.zinf[:, 0]) ** 2 + (state.z2 - problem.zinf[:, 1]) ** 2
    else:
        e = np.nan
    phi_t0 = 0.5 * (field[:, 0] + field[:, problem.cells + 1])
    col = rec.R[:, :, j]
    col[:, 0] = state.z1
    col[:, 1] = state.z2
    col[:, 2] = phi_t0
    col[:, 3] = e
    col[:, 4] = state.F
    if not state.alive.all():
        col[~state.alive, :5] = np.nan
    col[:, 5] = stuck
    rec.Rt[j] = t
    rec.n_rec = max(rec.n_rec, j + 1)


def check_divergence(state: State, t: float, zinf: NDArray | None = None) -> None:
    """Mark members whose ``|z1 - z1_inf|`` or ``|z2 - z2_inf|`` left ``state.zbound``
    (:func:`divergence_scale`) at time ``t`` (``zinf``: the problem's, default 0)."""
    zb = state.zbound if state.zbound is not None else np.full((state.z1.size, 2), np.inf)
    d1, d2 = np.abs(state.z1), np.abs(state.z2)
    if zinf is not None:
        d1, d2 = np.abs(state.z1 - zinf[:, 0]), np.abs(state.z2 - zinf[:, 1])
    ok = (d1 <= zb[:, 0]) & (d2 <= zb[:, 1])  # (NaN compares False)
    if ok.all():
        return  # the common case: every member inside the bound
    bad = state.alive & ~ok
    if bad.any():
        state.alive &= ~bad
        state.diverged_at[bad] = t


def advance_steps(
    problem: Problem, state: State, k1: int, rec: Records, step, stuck, field=None
) -> None:
    """Steps ``state.k + 1 .. k1`` of a vectorised stepper: ``step(state, k)`` advances
    every member, then the bound is checked and the step recorded (``stuck(state)``;
    ``field()`` gives the ``field`` argument of :func:`record`, if any)."""
    for k in range(int(state.k.min()) + 1, k1 + 1):
        step(state, k)
        t = k * problem.dt
        check_divergence(state, t, problem.zinf)
        j = rec.slot(k, problem.n_steps)
        if j >= 0:
            record(problem, state, rec, j, t, stuck(state), None if field is None else field())
        if not state.alive.any():
            break
    state.k[:] = k1
