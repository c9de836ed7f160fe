"""Sweeps over the reference speed ``Omega0`` (bifurcation-diagram data)."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .. import limits as _limits
from .. import validate
from ..errors import ParameterError
from ..operating import OperatingPoint, as_point
from ..parallel import map_jobs
from ._equilibrium import TorsionalModel
from ._result import LimitCycleStats
from ._save import SaveAt
from ._simulate import as_scheme, estimate, simulate
from .filippov import Filippov
from .paper import FirstOrder

__all__ = ["SweepOptions", "SweepResult", "sweep_omega0"]


@dataclass(frozen=True)
class SweepOptions:
    """How each run of an ``Omega0`` sweep is made.

    Parameters
    ----------
    point
        Gains ``kp``, ``ki`` (its ``omega0`` is replaced by the swept values).
    ic
        Initial data (name or kind object; see :func:`simulate`).
    model
        The model (parameters, linear or not).
    scheme
        Scheme name or object.
    t_end
        Horizon of each run.
    window
        Fraction of the run the statistics use.
    batch_size
        Members per vectorised run (one job of :func:`drilltutor.parallel.map_jobs`).
    """

    point: OperatingPoint = field(default_factory=OperatingPoint)
    ic: object = "perturbed"
    model: TorsionalModel = field(default_factory=TorsionalModel)
    scheme: str | Filippov | FirstOrder = "filippov"
    t_end: float = 100.0
    window: float = 1.0 / 3.0
    batch_size: int = 64

    def __post_init__(self) -> None:
        as_point(self.point)
        object.__setattr__(self, "scheme", as_scheme(self.scheme))
        object.__setattr__(self, "t_end", validate.positive("t_end", self.t_end))
        object.__setattr__(
            self, "window", validate.in_range("window", self.window, 0.0, 1.0, lo_open=True)
        )
        object.__setattr__(
            self, "batch_size", validate.integer("batch_size", self.batch_size, lo=1)
        )


@dataclass(frozen=True, eq=False)
class SweepResult:
    """Limit-cycle statistics over a range of ``Omega0``.

    ``peaks[i]`` / ``troughs[i]`` hold the local maxima / minima of ``z1`` over the final
    window for ``omega0[i]``; ``oscillating[i]`` tells whether a sustained cycle was
    detected (``frequency[i]`` is NaN otherwise).

    Attributes
    ----------
    omega0 : numpy.ndarray
        The reference speeds [rad/s].
    stats : tuple of LimitCycleStats
        One per speed.
    peaks, troughs : tuple of numpy.ndarray
        As above.
    """

    omega0: NDArray[np.float64]
    stats: tuple[LimitCycleStats, ...]
    peaks: tuple[NDArray[np.float64], ...]
    troughs: tuple[NDArray[np.float64], ...]

    @property
    def oscillating(self) -> NDArray[np.bool_]:
        """Whether each run ends on a sustained oscillation."""
        return np.array([s.period is not None and s.sustained for s in self.stats])

    @property
    def frequency(self) -> NDArray[np.float64]:
        """Frequency of the cycle, NaN where none."""
        osc = self.oscillating
        return np.array(
            [s.frequency if o else np.nan for s, o in zip(self.stats, osc, strict=True)]
        )

    def column(self, name: str) -> NDArray[np.float64]:
        """One numeric field of :class:`LimitCycleStats` across the sweep (None -> NaN).

        Parameters
        ----------
        name
            The field.

        Returns
        -------
        numpy.ndarray
            Its values.
        """
        vals = [getattr(s, name) for s in self.stats]
        return np.array([np.nan if v is None else float(v) for v in vals])


def _extrema(z: NDArray) -> tuple[NDArray, NDArray]:
    dz = np.diff(z)
    i = np.nonzero((dz[:-1] > 0) & (dz[1:] <= 0))[0] + 1
    j = np.nonzero((dz[:-1] < 0) & (dz[1:] >= 0))[0] + 1
    return z[i], z[j]


def _sweep_chunk(job: tuple[SweepOptions, tuple[float, ...]]):
    """One job: a vectorised run over a chunk of ``Omega0`` (module level: picklable)."""
    opts, oms = job
    points = [opts.point.replace(omega0=float(om)) for om in oms]
    runs = simulate(
        points, ic=opts.ic, model=opts.model, scheme=opts.scheme, t_end=opts.t_end, save=SaveAt()
    )
    out = []
    for r in runs:
        st = r.limit_cycle_stats(opts.window)
        pk, tr = _extrema(r.z1[r.t >= st.window_start])
        if not st.sustained:  # converging: one representative value
            pk = tr = np.array([r.z1[np.isfinite(r.z1)][-1]])
        out.append((st, pk, tr))
    return out


def sweep_omega0(
    omega0: ArrayLike = (2.0, 5.0, 10.0, 20.0),
    *,
    options: SweepOptions | None = None,
    executor=None,
    progress: bool = False,
    limits=None,
) -> SweepResult:
    """Batched runs over ``Omega0`` (the data of the paper's Figs. 7 and 8 style diagrams).

    Parameters
    ----------
    omega0
        The reference speeds.
    options
        :class:`SweepOptions` (default: the paper's gains, perturbed data, 100 s).
    executor
        ``None`` (serial) or any ``concurrent.futures.Executor`` (a process pool, a
        ``dask.distributed`` client's ``get_executor()``): one job per chunk.
    progress
        Show a progress bar over chunks.
    limits
        :class:`drilltutor.limits.Limits` the whole sweep is checked against before its
        first run (the simulator's estimate for every speed; default the package's).

    Returns
    -------
    SweepResult
        Statistics, peaks and troughs per speed.
    """
    opts = SweepOptions() if options is None else validate.instance(
        "options", options, SweepOptions)
    from ..parallel import check_executor

    check_executor(executor)
    om = validate.real_array("omega0", np.atleast_1d(omega0))
    if om.ndim != 1 or om.size == 0:
        raise ParameterError("omega0 must be a non-empty 1-D array of finite values")
    bs = opts.batch_size
    scheme = as_scheme(opts.scheme)
    mem, sec = estimate(opts.model, scheme, opts.t_end, SaveAt(), om.size)
    mem_chunk, _ = estimate(opts.model, scheme, opts.t_end, SaveAt(), min(bs, om.size))
    _limits.check(f"sweep_omega0 ({om.size} speeds, cells={scheme.cells}, "
                  f"t_end={opts.t_end:g})", memory_bytes=mem_chunk, seconds=sec,
                  limits=limits, hint="use fewer speeds, a shorter t_end or fewer cells")
    jobs = [(opts, tuple(om[i : i + bs])) for i in range(0, om.size, bs)]
    chunks = map_jobs(_sweep_chunk, jobs, executor=executor, progress=progress, desc="Omega0 sweep")
    rows = [row for chunk in chunks for row in chunk]
    return SweepResult(
        omega0=om,
        stats=tuple(r[0] for r in rows),
        peaks=tuple(r[1] for r in rows),
        troughs=tuple(r[2] for r in rows),
    )
