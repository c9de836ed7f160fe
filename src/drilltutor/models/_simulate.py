"""``simulate``: one run or a vectorised batch of runs of the distributed loop."""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from .. import limits as _limits
from .. import validate
from ..errors import ParameterError, ParameterTypeError
from ..operating import OperatingPoint, as_point
from ._equilibrium import TorsionalModel
from ._initial import InitialCondition, as_kind
from ._problem import Problem, Records, State, build_problem, initial_state, record
from ._result import SimulationResult, stick_intervals_from_events
from ._save import DEFAULT_SAVE, SaveAt
from .filippov import Filippov
from .paper import FirstOrder

__all__ = ["SCHEMES", "simulate", "as_scheme", "estimate"]

SCHEMES: tuple[str, ...] = ("filippov", "paper")

# cost model of one step [s]: fixed per step (Python overhead of the vectorised path), per
# member and per node of a member (measured on this machine class, rounded up); used only to
# refuse runs far beyond the limits before they start
_COST = {"kernel": (0.0, 1e-7, 4e-9), "numpy": (1e-4, 2e-6, 5e-9)}


def as_scheme(scheme: object) -> Filippov | FirstOrder:
    """A scheme object from ``"filippov"`` / ``"paper"`` (80 cells) or a scheme object."""
    if isinstance(scheme, (Filippov, FirstOrder)):
        return scheme
    name = validate.choice("scheme", scheme, SCHEMES)
    return Filippov() if name == "filippov" else FirstOrder()


def _as_points(point: object) -> tuple[OperatingPoint, ...] | None:
    """``None`` for one point, else the batch of points."""
    if point is None or isinstance(point, OperatingPoint):
        return None
    if isinstance(point, Sequence) and not isinstance(point, str) and len(point) > 0:
        return tuple(as_point(pt) for pt in point)
    raise ParameterTypeError(
        "point must be an OperatingPoint or a non-empty sequence of OperatingPoints"
    )


def _batch(point: object, ic: object) -> tuple[tuple[OperatingPoint, ...], list, bool]:
    """Points and initial-condition kinds of the batch, and whether it is a batch."""
    points = _as_points(point)
    ics_seq = isinstance(ic, Sequence) and not isinstance(ic, str)
    ics = [as_kind(k) for k in ic] if ics_seq else None
    if ics_seq and len(ics) == 0:
        raise ParameterError("ic must not be an empty sequence")
    if points is None:
        one = as_point(point)  # type: ignore[arg-type]
        points = (one,) * (len(ics) if ics else 1)
    if ics is None:
        ics = [as_kind(ic)] * len(points)
    if len(ics) != len(points):
        raise ParameterError(
            f"ic sequence must have one entry per batch member ({len(points)}), got {len(ics)}"
        )
    return points, ics, bool(ics_seq or _as_points(point) is not None)


def estimate(
    model: TorsionalModel, scheme: Filippov | FirstOrder, t_end: float, save: SaveAt, B: int
) -> tuple[float, float]:
    """Estimated memory [bytes] and time [s] of a run, before it starts.

    Parameters
    ----------
    model, scheme, t_end, save
        As for :func:`simulate`.
    B
        Batch size.

    Returns
    -------
    tuple of float
        ``(memory_bytes, seconds)``.
    """
    dt = scheme.resolve_dt(model.p)
    n_steps = t_end / dt
    nodes = scheme.cells + 1
    kind = "kernel" if isinstance(scheme, Filippov) and scheme.use_kernel() else "numpy"
    memory = 8.0 * B * (6 * (n_steps / save.every + 2) + 2 * nodes * (save.n_profiles(
        int(min(n_steps, 2**62))) + 8))  # fmt: skip
    per_step, per_member, per_node = _COST[kind]
    seconds = n_steps * (per_step + B * (per_member + nodes * per_node))
    return memory, seconds


def _results(pb: Problem, scheme, state: State, rec: Records, prof) -> list[SimulationResult]:
    n_rec = rec.n_rec
    t = rec.Rt[:n_rec].copy()
    times, chis = prof
    chi = np.stack(chis, axis=1)  # (B, n_p, n + 1, 2)
    out = []
    for i in range(pb.B):
        dead = not state.alive[i]
        t_end = float(state.diverged_at[i]) if dead else float(t[-1])
        out.append(
            SimulationResult(
                t=t.copy(),
                z1=rec.R[i, 0, :n_rec].copy(),
                z2=rec.R[i, 1, :n_rec].copy(),
                phi_t0=rec.R[i, 2, :n_rec].copy(),
                energy=(rec.R[i, 3, :n_rec].copy() if pb.eqs[i] is not None and rec.energy
                        else None),
                friction=rec.R[i, 4, :n_rec].copy(),
                stuck=rec.R[i, 5, :n_rec] == 1.0,
                stick_intervals=stick_intervals_from_events(state.events[i], t_end),
                x=pb.x,
                profile_times=np.asarray(times),
                chi_profiles=chi[i],
                omega0=pb.points[i].omega0,
                kp=pb.points[i].kp,
                ki=pb.points[i].ki,
                cells=pb.cells,
                dt=pb.dt,
                scheme=scheme.name,
                linear=pb.model.linear,
                params=pb.p,
                eq=pb.eqs[i],
                diverged=dead,
                diverged_at=t_end if dead else None,
            )
        )
    return out


def _run(pb: Problem, scheme, ics: list[InitialCondition], save: SaveAt) -> list:
    state = initial_state(pb, ics)
    scheme.start(pb, state)
    rec = Records.empty(pb, save)
    record(pb, state, rec, 0, 0.0, scheme.stuck_now(pb, state))
    stepper = scheme.stepper(pb)
    every = save.profiles_every
    times, chis = [], []

    def keep(t: float) -> None:
        times.append(t)
        chis.append(np.where(state.alive[:, None, None], state.U, np.nan).transpose(0, 2, 1))

    if every is not None:
        keep(0.0)
    stops = list(range(every, pb.n_steps, every)) if every else []
    stops.append(pb.n_steps)
    for k1 in stops:
        stepper.advance(state, k1, rec)
        if every is not None or k1 == pb.n_steps:
            keep(k1 * pb.dt)
        if not state.alive.any():
            break
    return _results(pb, scheme, state, rec, (times, chis))


def simulate(
    point: OperatingPoint | Sequence[OperatingPoint] | None = None,
    *,
    ic: object = "perturbed",
    model: TorsionalModel | None = None,
    scheme: str | Filippov | FirstOrder = "filippov",
    t_end: float = 100.0,
    save: SaveAt = DEFAULT_SAVE,
    limits: _limits.Limits | None = None,
) -> SimulationResult | tuple[SimulationResult, ...]:
    """Simulate the PI-controlled drill string: the paper's Eq. (25), or Eq. (10) if linear.

    Parameters
    ----------
    point
        An :class:`~drilltutor.operating.OperatingPoint` (default the paper's), or a
        sequence of them: one vectorised run of the whole batch.
    ic
        Initial data: a name (``"rest"``, ``"equilibrium"``, ``"perturbed"`` with ``A = 0.1``,
        ``"energy"``), a kind object (:class:`Perturbed` ...), an :class:`InitialCondition`,
        or a sequence of these (one per member; with one point, a batch over the data).
    model
        :class:`TorsionalModel` (parameters, linear or not); default the paper's,
        nonlinear.
    scheme
        ``"filippov"`` / :class:`Filippov` (second order, true stick phase) or ``"paper"`` /
        :class:`FirstOrder` (the paper's first-order explicit scheme); a name means 80 cells.
    t_end
        Horizon (rounded up to a whole number of steps).
    save
        What to record (:class:`SaveAt`).
    limits
        Memory and time limits checked against the estimate before the run starts
        (default :data:`drilltutor.limits.DEFAULT_LIMITS`).

    Returns
    -------
    SimulationResult or tuple of SimulationResult
        One result for one point and one initial condition, else one per member.  A run that
        left the divergence bound is marked ``diverged`` (never an exception).
    """
    model = TorsionalModel() if model is None else model
    if not isinstance(model, TorsionalModel):
        raise ParameterTypeError(f"model must be a TorsionalModel, got {type(model).__name__}")
    scheme_obj = as_scheme(scheme)
    t_end = validate.positive("t_end", t_end)
    if not isinstance(save, SaveAt):
        raise ParameterTypeError(f"save must be a SaveAt, got {type(save).__name__}")
    points, kinds, batched = _batch(point, ic)
    dt = scheme_obj.resolve_dt(model.p)
    mem, sec = estimate(model, scheme_obj, t_end, save, len(points))
    _limits.check(
        f"simulate (cells={scheme_obj.cells}, t_end={t_end:g}, batch={len(points)})",
        memory_bytes=mem,
        seconds=sec,
        limits=limits,
        hint="lower t_end or cells, or pass a larger drilltutor.limits.Limits",
    )
    ics = []
    for pt, kind in zip(points, kinds, strict=True):
        if getattr(kind, "needs_equilibrium", False) and pt.ki == 0.0:
            raise ParameterError("ki must be nonzero for this initial condition (an equilibrium)")
        ics.append(kind.build(model.p, pt))
    pb = build_problem(model, points, scheme_obj.cells, dt, t_end)
    # a diverging member overflows to inf / NaN before the bound check marks it
    with np.errstate(over="ignore", invalid="ignore"):
        results = _run(pb, scheme_obj, ics, save)
    return tuple(results) if batched else results[0]
