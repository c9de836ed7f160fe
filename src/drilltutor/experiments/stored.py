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
  ``N = 3`` (chapter "Your own drill string").
* ``paper_numbers``: every comparison of :func:`drilltutor.report.paper_numbers` at the quick
  resolution, item by item (the paper-vs-drilltutor page).  :mod:`drilltutor.report` is a
  face-level aggregator above this layer: it is imported inside the entry's functions only,
  so importing :mod:`drilltutor.experiments` never loads it.
"""

from __future__ import annotations

import json
import math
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
           "paper_numbers_mismatches"]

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


# --- rigs: chapter "Your own drill string" -------------------------------------------------

#: Legendre order of the chapter "Your own drill string"
RIGS_N = 3


def rigs(N: int = RIGS_N) -> dict[str, Any]:
    """:func:`drilltutor.analyze.analyze` of every shipped rig at the set point of its file.

    Parameters
    ----------
    N
        Legendre order (:class:`~drilltutor.analyze.AnalyzeOptions`; the other options at
        their defaults: the best bound, 40 cells, from rest).

    Returns
    -------
    dict
        :class:`~drilltutor.analyze.Analysis` by rig name, in the order of
        :func:`drilltutor.rig.shipped_rigs`.
    """
    from ..analyze import AnalyzeOptions, analyze
    from ..rig import load_rig, shipped_rigs

    opts = AnalyzeOptions(N=int(N))
    return {name: analyze(name, [load_rig(name).point.omega0], options=opts)
            for name in shipped_rigs()}


def _rigs_data(result: dict[str, Any]) -> dict:
    # the documented keys of ``drilltutor analyze --json`` (Analysis.as_json), one per rig
    return {"analyses": [a.as_json() for a in result.values()]}


def _rig_back(d: dict):
    from ..parameters import FrictionParameters, PhysicalParameters
    from ..rig import Rig

    phys = PhysicalParameters(**d["physical"], friction=FrictionParameters(**d["friction"]))
    return Rig(d["name"], d["title"], d["source"], phys, OperatingPoint(**d["point"]),
               tuple(d["omega0_range"]), d["omega0_count"], d["convention"],
               tuple(d["assumptions"]))


def _analysis_back(d: dict):
    from ..analyze import Analysis, AnalyzeOptions, RigSummary, SetPointResult

    summary = RigSummary(d["mu_max"], d["kp_delay_bound"], d["delay_robust"], d["spectrum"],
                         d["theorem1"], d["critical"])
    points = tuple(SetPointResult(q["omega0"], q["equilibrium"], q["linearised"], q["bound"],
                                  q["attractor"], q["bound_holds"]) for q in d["set_points"])
    return Analysis(_rig_back(d["rig"]), AnalyzeOptions(**d["options"]), summary, points,
                    d["seconds"])


def _rigs_from_data(d: dict) -> dict[str, Any]:
    return {a["rig"]["name"]: _analysis_back(a) for a in d["analyses"]}


# --- end of rigs ---------------------------------------------------------------------------


# ---------------------------------------------------------------------------- paper_numbers
#: the items of :data:`drilltutor.report.ITEMS` that take well under a second at the quick
#: resolution: what the page and ``tests/test_stored.py`` recompute to check the stored file
PAPER_NUMBERS_CHEAP: tuple[str, ...] = ("tab:normParameters", "fig:bodeModels", "fig:energyLin")


@dataclass(frozen=True)
class PaperNumbers:
    """:func:`drilltutor.report.paper_numbers`'s comparisons, item by item.

    Attributes
    ----------
    quick : bool
        The resolution they were computed at (:func:`drilltutor.experiments.resolution`).
    items : dict
        Item name (a key of :data:`drilltutor.report.ITEMS`, in its order) -> tuple of
        :class:`~drilltutor.report.PaperComparison`.
    """

    quick: bool
    items: dict[str, tuple[Any, ...]]

    @property
    def comparisons(self) -> list[Any]:
        """Every row in the order :func:`drilltutor.report.paper_numbers` gives them."""
        return [c for rows in self.items.values() for c in rows]


def paper_numbers(quick: bool = True, names: Sequence[str] | None = None) -> PaperNumbers:
    """:func:`drilltutor.report.paper_numbers`, kept item by item; a failed item is refused.

    Parameters
    ----------
    quick
        Coarse grids and short runs (the page's resolution).
    names
        Items of :data:`drilltutor.report.ITEMS` (default: all).

    Returns
    -------
    PaperNumbers

    Raises
    ------
    RuntimeError
        When an item failed: a stored file never freezes an error.
    """
    from ..report import run_items  # face level: see the module docstring

    results = run_items(names, quick=quick, progress=False)
    failed = [f"{n}: {r.error}" for n, r in results.items() if r.error]
    if failed:
        raise RuntimeError("paper_numbers items failed, nothing stored: " + "; ".join(failed))
    return PaperNumbers(bool(quick), {n: r.comparisons for n, r in results.items()})


def paper_numbers_mismatches(stored: Sequence[Any], fresh: Sequence[Any],
                             rtol: float = 1e-4) -> list[str]:
    """How two lists of :class:`~drilltutor.report.PaperComparison` differ.

    Parameters
    ----------
    stored, fresh
        The rows of one item as stored and as recomputed.
    rtol
        Relative tolerance on ``ours`` (the book prints at most four digits); every other field
        (key, form, printed value, verdict, reason, notes) must be equal.

    Returns
    -------
    list of str
        One line per difference (empty: the same rows).
    """
    if [c.key for c in stored] != [c.key for c in fresh]:
        return [f"keys {[c.key for c in stored]} != {[c.key for c in fresh]}"]
    out = []
    for a, b in zip(stored, fresh, strict=True):
        x, y = a.as_dict(), b.as_dict()
        u, v = x.pop("ours"), y.pop("ours")
        if isinstance(u, float) and isinstance(v, float):
            same = math.isclose(u, v, rel_tol=rtol, abs_tol=1e-12)
        else:
            same = u == v
        if not same:
            out.append(f"{a.key} ({a.form}): ours {u!r} stored, {v!r} now")
        out += [f"{a.key} ({a.form}): {k} {x[k]!r} stored, {y[k]!r} now"
                for k in x if x[k] != y[k]]
    return out


def _paper_numbers_data(result: PaperNumbers) -> dict:
    from ..report import numbers_json

    rows, start = {}, 0
    for name, comps in result.items.items():
        rows[name] = [start, start + len(comps)]
        start += len(comps)
    return {"quick": result.quick, "items": rows, **numbers_json(result.comparisons)}


def _paper_numbers_from(d: dict) -> PaperNumbers:
    from ..report import PaperComparison

    comps = [PaperComparison(**r) for r in d["comparisons"]]
    items = {n: tuple(comps[a:b]) for n, (a, b) in d["items"].items()}
    return PaperNumbers(bool(d["quick"]), items)


ENTRIES = {"two_sided": two_sided, "kpki_map": kpki, "methods": methods,
           "bound_sweep": bound_sweep, "rigs": rigs, "paper_numbers": paper_numbers}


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
    if name == "rigs":
        return _rigs_data(result)
    if name == "paper_numbers":
        return _paper_numbers_data(result)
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
    if name == "rigs":
        return _rigs_from_data(d)
    if name == "paper_numbers":
        return _paper_numbers_from(d)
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
        ``"two_sided"``, ``"kpki_map"``, ``"methods"``, ``"bound_sweep"`` or ``"rigs"``.

    Returns
    -------
    TwoSidedData, KpKiMap, MethodsTable, BoundSweep or dict of Analysis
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
    TwoSidedData, KpKiMap, MethodsTable, BoundSweep or dict of Analysis
        As :func:`compute` returned it when the file was made (``MethodsTable.results`` and
        ``BestBound.tried``, which hold the solvers' decision variables, are not stored; an
        :class:`~drilltutor.analyze.Analysis` comes back from its ``as_json()`` form: lists
        for tuples, ``None`` for a non-finite number, no simulated traces).
    """
    doc = json.loads(Path(path).read_text())
    if doc.get("format") != FORMAT or doc.get("name") not in ENTRIES:
        raise ParameterError(f"path must be a file written by {COMMAND}, got {path}")
    return _from_data(doc["name"], doc["data"])

