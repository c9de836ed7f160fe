"""Heavy results the book loads instead of recomputing, made by this module's own command.

    python -m drilltutor.experiments store two_sided methods bound_sweep --out book/data

Each entry is a function of the library that computes the result (the same calls a chapter
would make), a JSON file that records it with the command and the arguments that made it,
and a loader giving back the library's own result objects (:class:`~drilltutor.region.
OrderFractions`, :class:`~drilltutor.sharp.MethodsTable`, ...).  Nothing is typed in: a file
is only ever written by :func:`store`, and ``tests/test_stored.py`` recomputes a slice of
every shipped file and compares it with the stored values.

* ``two_sided``: chapter 7's two-sided map (Theorem 1, rigorous form, orders 0..6, at
  ``mu = 0`` and at the grid's median exact decay rate) beside the exact spectrum;
* ``kpki_map``: chapter 7's Fig. 6 (:func:`~drilltutor.experiments.kpki_map` on a 12 x 12
  grid);
* ``methods``: every sharper method at the paper's point, ``N = 5``, against the simulated
  attractor (:func:`drilltutor.sharp.compare_methods`; chapter "Beyond the paper" and the
  paper-vs-drilltutor page);
* ``bound_sweep``: :func:`drilltutor.sharp.best_bound` and the simulated attractor over the
  set point (chapter "Beyond the paper");
* ``rigs``: :func:`drilltutor.analyze.analyze` of every shipped rig at its own set point,
  ``N = 3`` (chapter "Your own drill string");
* ``paper_numbers``: every comparison of :func:`drilltutor.report.paper_numbers` at the quick
  resolution, item by item (the paper-vs-drilltutor page).  :mod:`drilltutor.report` is a
  face-level aggregator above this layer: it is imported inside the entry's functions only,
  so importing :mod:`drilltutor.experiments` never loads it;
* ``pi_design``: chapter 11's design curves, Theorem 2's bound along ``ki`` and along ``kp``
  for three configurations (:func:`drilltutor.practical.bound_curve`, ``N = 5``);
* ``necessary_radius``: :func:`drilltutor.sharp.necessary_radius` at the paper's point,
  ``N = 5`` (chapter "Beyond the paper").
"""

from __future__ import annotations

import json
import time
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from ..errors import ParameterError
from ..operating import PAPER_POINT, OperatingPoint

__all__ = ["TwoSidedData", "BoundSweep", "ENTRIES", "two_sided", "kpki", "methods", "bound_sweep",
           "compute", "store", "load_stored", "rigs", "PaperNumbers", "paper_numbers",
           "paper_numbers_mismatches", "PiDesign", "PI_CONFIGS", "pi_design", "pi_kp_values",
           "necessary_radius"]

FORMAT = 1
COMMAND = "python -m drilltutor.experiments store"

#: chapter 7's grid of gains for the two-sided map
TWO_SIDED_KPS: tuple[float, ...] = tuple(np.linspace(0.0, 0.3, 8).tolist())
TWO_SIDED_KIS: tuple[float, ...] = tuple(np.geomspace(0.1, 100.0, 8).tolist())
#: points per axis of chapter 7's Fig. 6
KPKI_POINTS = 12
#: the methods compared at the paper's point ("piecewise" is slow and never the best)
METHODS: tuple[str, ...] = ("stick", "modes", "shifted", "lure", "slope", "nested")
#: the set points of the bound sweep [rad/s]
SWEEP_OMEGA0: tuple[float, ...] = (3.0, 5.0, 10.0, 15.0, 20.0)


@dataclass(frozen=True)
class TwoSidedData:
    """Chapter 7's two-sided map.

    Attributes
    ----------
    kps, kis : numpy.ndarray
        The grid of gains.
    exact_rates : numpy.ndarray
        Exact decay rate at ``kps[i], kis[j]`` (:func:`drilltutor.spectrum.true_decay_rate`).
    mu_asked : float
        The decay rate asked for: the median of ``exact_rates`` to two digits.
    at_zero, at_mu : OrderFractions
        :func:`drilltutor.region.fraction_by_order` at ``mu = 0`` and at ``mu_asked``.
    """

    kps: NDArray[np.float64]
    kis: NDArray[np.float64]
    exact_rates: NDArray[np.float64]
    mu_asked: float
    at_zero: Any
    at_mu: Any


@dataclass(frozen=True)
class BoundSweep:
    """:func:`drilltutor.sharp.best_bound` and the simulated attractor over the set point.

    Attributes
    ----------
    N : int
        Legendre order.
    points : tuple of OperatingPoint
        The operating points.
    best : tuple of BestBound
        One per point (``tried`` is not stored).
    attractors : tuple of Attractor
        One per point.
    """

    N: int
    points: tuple[OperatingPoint, ...]
    best: tuple[Any, ...]
    attractors: tuple[Any, ...]


def _median_rate(rates: NDArray[np.float64]) -> float:
    return float(f"{np.median(rates):.2g}")  # half of the grid decays at least this fast


def two_sided(kps: Sequence[float] = TWO_SIDED_KPS, kis: Sequence[float] = TWO_SIDED_KIS,
              orders: Sequence[int] = range(7), *, mu: float | None = None,
              params=None) -> TwoSidedData:
    """Chapter 7's two-sided map: rigorous Theorem 1 against the spectrum, two decay rates.

    Parameters
    ----------
    kps, kis
        The grid of gains (default: chapter 7's 8 x 8 grid).
    orders
        Legendre orders.
    mu
        Decay rate asked for (``None``: the grid's median exact rate to two digits).
    params
        Normalised parameters (default: the paper's).

    Returns
    -------
    TwoSidedData
    """
    from .. import region
    from .. import spectrum as sp
    from ..operating import Gains
    from ..parameters import as_normalized

    p = as_normalized(params)
    kps, kis = np.asarray(kps, dtype=float), np.asarray(kis, dtype=float)
    rates = np.array([[sp.true_decay_rate(Gains(a, b), params=p) for b in kis] for a in kps])
    mu = _median_rate(rates) if mu is None else float(mu)
    orders = tuple(orders)
    at_zero = region.fraction_by_order(kps, kis, orders, form="rigorous", params=p,
                                       progress=False)
    at_mu = region.fraction_by_order(kps, kis, orders, form="rigorous", mu=mu, params=p,
                                     progress=False)
    return TwoSidedData(kps, kis, rates, mu, at_zero, at_mu)


def kpki(points: int = KPKI_POINTS):
    """Chapter 7's Fig. 6: both forms of Corollary 1 at ``0.99 mu_max(kp)``, and the spectrum.

    Parameters
    ----------
    points
        Points per axis.

    Returns
    -------
    KpKiMap
        :func:`drilltutor.experiments.kpki_map` at the quick resolution with ``points``.
    """
    from dataclasses import replace

    from ._resolution import QUICK
    from .linear import kpki_map

    return kpki_map(replace(QUICK, kpki_points=int(points)))


def methods(N: int = 5, point: OperatingPoint = PAPER_POINT,
            names: Sequence[str] = METHODS, *, t_end: float = 300.0, params=None):
    """Every sharper method at one point against the simulated attractor.

    Parameters
    ----------
    N, point, params
        As :func:`drilltutor.sharp.compare_methods`.
    names
        The methods (default: all but ``"piecewise"``).
    t_end
        Simulation horizon of the attractor [s].

    Returns
    -------
    MethodsTable
        :func:`drilltutor.sharp.compare_methods`'s table.
    """
    from ..sharp import compare_methods

    return compare_methods(N, point, params=params, methods=tuple(names), t_end=t_end)


def bound_sweep(N: int = 5, gains=None, *, omega0s: Sequence[float] = SWEEP_OMEGA0,
                params=None) -> BoundSweep:
    """:func:`drilltutor.sharp.best_bound` and the simulated attractor at each set point.

    Parameters
    ----------
    N
        Legendre order.
    gains
        :class:`~drilltutor.operating.Gains` or an operating point (its gains; default: the
        paper's).
    omega0s
        Set points [rad/s].
    params
        Normalised parameters (default: the paper's).

    Returns
    -------
    BoundSweep
    """
    from ..operating import as_gains
    from ..sharp import best_bound, simulated_attractor

    kp, ki = as_gains(gains)
    points = tuple(OperatingPoint(float(w), kp, ki) for w in omega0s)
    return BoundSweep(N, points, tuple(best_bound(N, q, params=params) for q in points),
                      tuple(simulated_attractor(q, params=params) for q in points))


# the entries added for issue 21 live in their own modules (one topic each); their constants
# are re-exported here, where the other entries' are
from ._stored_design import _CODECS as _DESIGN_CODECS  # noqa: E402
from ._stored_design import NECESSARY_EVERY as NECESSARY_EVERY  # noqa: E402
from ._stored_design import PI_CONFIGS as PI_CONFIGS  # noqa: E402
from ._stored_design import PI_KI_FOR_KP as PI_KI_FOR_KP  # noqa: E402
from ._stored_design import PI_KIS as PI_KIS  # noqa: E402
from ._stored_design import PI_KP_FOR_KI as PI_KP_FOR_KI  # noqa: E402
from ._stored_design import PI_KP_POINTS as PI_KP_POINTS  # noqa: E402
from ._stored_design import PiDesign as PiDesign  # noqa: E402
from ._stored_design import necessary_radius as necessary_radius  # noqa: E402
from ._stored_design import pi_design as pi_design  # noqa: E402
from ._stored_design import pi_kp_values as pi_kp_values  # noqa: E402
from ._stored_numbers import PAPER_NUMBERS_CHEAP as PAPER_NUMBERS_CHEAP  # noqa: E402
from ._stored_numbers import PaperNumbers as PaperNumbers  # noqa: E402
from ._stored_numbers import _paper_numbers_data, _paper_numbers_from  # noqa: E402
from ._stored_numbers import paper_numbers as paper_numbers  # noqa: E402
from ._stored_numbers import paper_numbers_mismatches as paper_numbers_mismatches  # noqa: E402
from ._stored_rigs import RIGS_N as RIGS_N  # noqa: E402
from ._stored_rigs import _rigs_data, _rigs_from_data  # noqa: E402
from ._stored_rigs import rigs as rigs  # noqa: E402

ENTRIES = {"two_sided": two_sided, "kpki_map": kpki, "methods": methods,
           "bound_sweep": bound_sweep, "rigs": rigs, "paper_numbers": paper_numbers,
           "pi_design": pi_design, "necessary_radius": necessary_radius}
#: the entries kept in their own modules: name -> (to JSON data, back from it)
_CODECS = {"rigs": (_rigs_data, _rigs_from_data),
           "paper_numbers": (_paper_numbers_data, _paper_numbers_from), **_DESIGN_CODECS}


def _point(d: dict) -> OperatingPoint:
    return OperatingPoint(d["omega0"], d["kp"], d["ki"])


def _pt(q: OperatingPoint) -> dict:
    return {"omega0": q.omega0, "kp": q.kp, "ki": q.ki}


def _order_fractions_data(f) -> list[dict]:
    return [{"N": m.N, "mu": m.mu, "verdicts": m.verdicts.tolist(), "exact": m.exact.tolist()}
            for m in f.maps]


def _order_fractions(rows: list[dict], kps, kis):
    from ..region import OrderFractions, TwoSidedMap

    maps = []
    for r in rows:
        v = np.array(r["verdicts"], dtype=str)
        maps.append(TwoSidedMap(r["N"], "rigorous", r["mu"], kps, kis, v, v == "feasible",
                                np.array(r["exact"], dtype=bool)))
    return OrderFractions(tuple(maps))


def _attractor_data(a) -> dict:
    return {"point": _pt(a.point), "max_H": a.max_H, "peak_H": a.peak_H, "t_end": a.t_end}


def _attractor(d: dict):
    from ..sharp import Attractor

    return Attractor(_point(d["point"]), dict(d["max_H"]), dict(d["peak_H"]), d["t_end"])


def _map_data(m) -> dict:
    return {"verdicts": m.verdicts.tolist(), "t": m.t.tolist(), "mu": m.mu, "N": m.N,
            "form": m.form}


def _map(d: dict, kps, kis):
    from ..theorem1 import StabilityMap

    return StabilityMap(kps, kis, np.array(d["verdicts"], dtype=str),
                        np.array(d["t"], dtype=float), d["mu"], d["N"], d["form"])


def _to_data(name: str, result) -> dict:
    if name in _CODECS:
        return _CODECS[name][0](result)
    if name == "kpki_map":
        return {"kps": result.kps.tolist(), "kis": result.kis.tolist(),
                "true_ok": result.true_ok.tolist(), "mu_fraction": result.mu_fraction,
                "printed": _map_data(result.printed), "rigorous": _map_data(result.rigorous)}
    if name == "two_sided":
        return {"kps": result.kps.tolist(), "kis": result.kis.tolist(),
                "exact_rates": result.exact_rates.tolist(), "mu_asked": result.mu_asked,
                "at_zero": _order_fractions_data(result.at_zero),
                "at_mu": _order_fractions_data(result.at_mu)}
    if name == "methods":
        return {"N": result.N, "point": _pt(result.point), "attractor": result.attractor,
                "rows": result.as_records(),
                "simulation": (None if result.simulation is None
                               else _attractor_data(result.simulation))}
    return {"N": result.N, "points": [_pt(q) for q in result.points],
            "best": [{k: v for k, v in b.as_dict().items() if k != "tried"}
                     for b in result.best],
            "attractors": [_attractor_data(a) for a in result.attractors]}


def _from_data(name: str, d: dict):
    if name in _CODECS:
        return _CODECS[name][1](d)
    if name == "kpki_map":
        from .linear import KpKiMap

        kps, kis = np.array(d["kps"]), np.array(d["kis"])
        return KpKiMap(kps, kis, _map(d["printed"], kps, kis), _map(d["rigorous"], kps, kis),
                       np.array(d["true_ok"], dtype=bool), d["mu_fraction"])
    if name == "two_sided":
        kps, kis = np.array(d["kps"]), np.array(d["kis"])
        return TwoSidedData(kps, kis, np.array(d["exact_rates"]), d["mu_asked"],
                            _order_fractions(d["at_zero"], kps, kis),
                            _order_fractions(d["at_mu"], kps, kis))
    if name == "methods":
        from ..sharp import MethodRow, MethodsTable

        sim = None if d["simulation"] is None else _attractor(d["simulation"])
        return MethodsTable(N=d["N"], point=_point(d["point"]), attractor=d["attractor"],
                            rows=tuple(MethodRow(**r) for r in d["rows"]), results=(),
                            simulation=sim)
    from ..sharp import BestBound

    best = tuple(BestBound(b["bound_H"], b["verdict"], b["method"], dict(b["margins"]),
                           b["N"], _point(b), b["tau0"], b["seconds"]) for b in d["best"])
    return BoundSweep(d["N"], tuple(_point(q) for q in d["points"]), best,
                      tuple(_attractor(a) for a in d["attractors"]))


def compute(name: str):
    """The result of one entry of :data:`ENTRIES` with its default arguments.

    Parameters
    ----------
    name
        ``"two_sided"``, ``"kpki_map"``, ``"methods"``, ``"bound_sweep"``, ``"rigs"``,
        ``"paper_numbers"``, ``"pi_design"`` or ``"necessary_radius"``.

    Returns
    -------
    object
        The entry's result: TwoSidedData, KpKiMap, MethodsTable, BoundSweep, a dict of
        Analysis, PaperNumbers, PiDesign or NecessaryBound.
    """
    if name not in ENTRIES:
        raise ParameterError(f"name must be one of {', '.join(ENTRIES)}, got {name!r}")
    return ENTRIES[name]()


def store(name: str, out: str | Path) -> Path:
    """Compute one entry and write it to ``out/<name>.json``.

    Parameters
    ----------
    name
        An entry of :data:`ENTRIES`.
    out
        Directory (created if missing).

    Returns
    -------
    pathlib.Path
        The file written.
    """
    from .. import __version__

    t_cpu, t_wall = time.process_time(), time.perf_counter()
    result = compute(name)
    doc = {"format": FORMAT, "name": name, "made_by": f"{COMMAND} {name}",
           "library_version": __version__,
           "cpu_seconds": round(time.process_time() - t_cpu, 1),
           "wall_seconds": round(time.perf_counter() - t_wall, 1),
           "data": _to_data(name, result)}
    path = Path(out) / f"{name}.json"
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(json.dumps(doc, indent=1) + "\n")
    return path


def load_stored(path: str | Path):
    """Read a file written by :func:`store` back into the library's result objects.

    Parameters
    ----------
    path
        The JSON file.

    Returns
    -------
    object
        As :func:`compute` returned it when the file was made (``MethodsTable.results``,
        ``BestBound.tried`` and ``PracticalBound.variables``, which hold the solvers'
        decision variables, are not stored; an
        :class:`~drilltutor.analyze.Analysis` comes back from its ``as_json()`` form: lists
        for tuples, ``None`` for a non-finite number, no simulated traces).
    """
    doc = json.loads(Path(path).read_text())
    if doc.get("format") != FORMAT or doc.get("name") not in ENTRIES:
        raise ParameterError(f"path must be a file written by {COMMAND}, got {path}")
    return _from_data(doc["name"], doc["data"])

