"""How much of the exactly stable region does Theorem 1 certify?  A two-sided map.

Over a grid of PI gains ``(kp, ki)``: the cells where the LMI of Theorem 1 (Corollary 1 for
a decay rate ``mu > 0``) at order ``N`` is "feasible" (an inner estimate: sufficient
condition), and the cells where the loop of the paper's Eq. (10) is exactly stable (decay
rate ``>= mu``) by :func:`drilltutor.spectrum.spectral_verdict`, which is proved over the
whole closed right half plane.  A certified cell that the spectrum calls unstable would be a
bug of the certificate (or of the verdict): :attr:`TwoSidedMap.certified_but_unstable`
counts them and must be 0 with the rigorous form.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from concurrent.futures import Executor
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from . import validate as _v
from .errors import ParameterError
from .operating import Gains
from .parallel import map_jobs
from .parameters import NormalizedParameters, as_normalized
from .spectrum import spectral_verdict

__all__ = ["TwoSidedMap", "two_sided_map", "OrderFractions", "fraction_by_order",
           "exact_region"]

FORMS = ("rigorous", "printed")


@dataclass(frozen=True)
class TwoSidedMap:
    """``certified[i, j]`` (LMI feasible at order ``N``) and ``exact[i, j]`` (spectrum:
    stable, decay rate ``>= mu``) at ``kps[i]``, ``kis[j]``; ``verdicts`` are the LMI's.

    Attributes
    ----------
    N, form, mu
        Legendre order, LMI form (``"rigorous"`` or ``"printed"``) and decay rate tested.
    kps, kis : numpy.ndarray
        The grid of gains.
    verdicts : numpy.ndarray of str
        The LMI verdicts, shape ``(len(kps), len(kis))``.
    certified, exact : numpy.ndarray of bool
        ``verdicts == "feasible"`` and the exact region (:func:`exact_region`), same shape.
    """

    N: int
    form: str
    mu: float
    kps: NDArray[np.float64]
    kis: NDArray[np.float64]
    verdicts: NDArray[np.str_]
    certified: NDArray[np.bool_]
    exact: NDArray[np.bool_]

    @property
    def exact_fraction(self) -> float:
        """Fraction of the grid that is exactly stable."""
        return float(np.mean(self.exact))

    @property
    def certified_fraction(self) -> float:
        """Fraction of the exactly stable cells that the LMI certifies (nan if none)."""
        n = int(np.sum(self.exact))
        return float(np.sum(self.certified & self.exact) / n) if n else float("nan")

    @property
    def certified_but_unstable(self) -> int:
        """Cells certified by the LMI but not exactly stable (must be 0)."""
        return int(np.sum(self.certified & ~self.exact))

    def as_dict(self) -> dict:
        """Plain dictionary (JSON serialisable)."""
        return {"N": self.N, "form": self.form, "mu": self.mu,
                "certified_fraction": self.certified_fraction,
                "exact_fraction": self.exact_fraction,
                "certified_but_unstable": self.certified_but_unstable,
                "cells": int(self.exact.size), "kps": self.kps.tolist(),
                "kis": self.kis.tolist(), "certified": self.certified.tolist(),
                "exact": self.exact.tolist()}


def _lmi_row(job: tuple) -> list[str]:
    """LMI verdicts of one ``kp`` row (module level: picklable); Theorem 1's map re-solves
    one compiled problem along the row."""
    from . import theorem1 as t1

    params, N, form, mu, kp, kis = job
    m = t1.stability_map(N, [kp], list(kis), mu=mu, form=form, params=params, progress=False)
    return [str(v) for v in m.verdicts[0]]


def _exact_row(job: tuple) -> list[bool]:
    """Exact verdicts of one ``kp`` row: stable with decay rate ``>= mu``."""
    params, mu, kp, kis = job
    out = []
    for ki in kis:
        v = spectral_verdict(Gains(kp, ki), params=params, locate=mu > 0)
        out.append(bool(v.stable and (mu == 0 or v.decay_rate >= mu)))
    return out


def _grid(kps, kis) -> tuple[NDArray, NDArray]:
    kp_arr = _v.real_array("kps", kps).ravel()
    ki_arr = _v.real_array("kis", kis).ravel()
    if kp_arr.size == 0 or ki_arr.size == 0 or kp_arr.size * ki_arr.size > 40_000:
        raise ParameterError("kps x kis must have between 1 and 40000 cells")
    if np.any(kp_arr < 0) or np.any(ki_arr == 0):
        raise ParameterError("kps must be >= 0 and kis nonzero (Lemma 1 needs ki != 0)")
    return kp_arr, ki_arr


def exact_region(
    kps: Sequence[float],
    kis: Sequence[float],
    *,
    mu: float = 0.0,
    params: NormalizedParameters | None = None,
    executor: Executor | None = None,
    progress: bool = True,
) -> NDArray[np.bool_]:
    """Exact region (stable, decay rate ``>= mu``) on the grid, ``[i, j]`` at ``kps[i], kis[j]``.

    Parameters
    ----------
    kps, kis : sequence of float
        1-D gains (``kp >= 0``, ``ki != 0``).
    mu : float
        Required decay rate ``>= 0`` (0: stability only).
    params : NormalizedParameters or None
        Normalised parameters (``None``: the paper's Table III).
    executor : concurrent.futures.Executor or None
        Runs the rows (``None``: serial); see :func:`drilltutor.parallel.map_jobs`.
    progress : bool
        Show a progress bar.

    Returns
    -------
    numpy.ndarray of bool
        ``True`` where :func:`drilltutor.spectrum.spectral_verdict` proves the loop stable with
        decay rate ``>= mu``, shape ``(len(kps), len(kis))``.
    """
    p = as_normalized(params)
    kp_arr, ki_arr = _grid(kps, kis)
    mu = _v.nonnegative("mu", mu)
    jobs = [(p, mu, float(kp), tuple(ki_arr.tolist())) for kp in kp_arr]
    rows = map_jobs(_exact_row, jobs, executor=executor, progress=progress, desc="spectrum")
    return np.array(rows, dtype=bool)


def two_sided_map(
    N: int,
    kps: Sequence[float],
    kis: Sequence[float],
    *,
    form: str = "rigorous",
    mu: float = 0.0,
    params: NormalizedParameters | None = None,
    executor: Executor | None = None,
    progress: bool = True,
    exact: NDArray[np.bool_] | None = None,
) -> TwoSidedMap:
    """Certified (Theorem 1 at order ``N``) and exact stability over the ``kp x ki`` grid.

    Parameters
    ----------
    N
        Order of the Legendre projection in Theorem 1.
    kps, kis
        1-D arrays of gains (``kp >= 0``, ``ki != 0``).
    form
        ``"rigorous"`` or ``"printed"`` (Corollary 1 as derived or as printed).
    mu
        Decay rate to certify (``0``: Theorem 1; the exact side then asks for stability).
    params
        Normalised parameters.
    executor
        ``None`` (serial) or a ``concurrent.futures.Executor`` (a spawn-context process
        pool, or a dask client's executor); rows are the jobs.
    progress
        Show progress bars.
    exact
        The exact region on the same grid, when already computed (:func:`exact_region`).

    Returns
    -------
    TwoSidedMap
    """
    p = as_normalized(params)
    N = _v.integer("N", N, 0, 30)
    form = _v.choice("form", form, FORMS)
    mu = _v.in_range("mu", mu, 0.0, _v.RATE_MAX)
    kp_arr, ki_arr = _grid(kps, kis)
    from .lmi import check_size
    from .parallel import check_executor

    check_executor(executor)
    # the whole map before any work: one Theorem 1 LMI per cell (the exact region is cheap)
    check_size(f"two-sided map, Theorem 1 LMI (N = {N})", 2 * (N + 1) + 4, 1,
               count=kp_arr.size * ki_arr.size)
    if exact is None:
        exact = exact_region(kp_arr, ki_arr, mu=mu, params=p, executor=executor,
                             progress=progress)
    exact = np.asarray(exact, dtype=bool)
    if exact.shape != (kp_arr.size, ki_arr.size):
        raise ParameterError(f"exact must have shape {(kp_arr.size, ki_arr.size)}")
    jobs = [(p, N, form, mu, float(kp), tuple(ki_arr.tolist())) for kp in kp_arr]
    rows = map_jobs(_lmi_row, jobs, executor=executor, progress=progress, desc=f"LMI N={N}")
    verdicts = np.array(rows, dtype=str)
    return TwoSidedMap(N, form, mu, kp_arr, ki_arr, verdicts, verdicts == "feasible", exact)


@dataclass(frozen=True)
class OrderFractions:
    """Result of :func:`fraction_by_order`: one :class:`TwoSidedMap` per order.

    Attributes
    ----------
    maps : tuple of TwoSidedMap
        One map per order, on the same grid.
    """

    maps: tuple[TwoSidedMap, ...]

    @property
    def N_values(self) -> tuple[int, ...]:
        """The orders."""
        return tuple(m.N for m in self.maps)

    @property
    def certified_fraction(self) -> tuple[float, ...]:
        """Certified fraction of the exact region, per order."""
        return tuple(m.certified_fraction for m in self.maps)

    @property
    def certified_but_unstable(self) -> tuple[int, ...]:
        """Certified-but-unstable cells per order (must be 0)."""
        return tuple(m.certified_but_unstable for m in self.maps)

    def as_dict(self) -> dict:
        """Plain dictionary (JSON serialisable)."""
        return {"N": list(self.N_values), "certified_fraction": list(self.certified_fraction),
                "certified_but_unstable": list(self.certified_but_unstable),
                "exact_fraction": self.maps[0].exact_fraction if self.maps else None}


def fraction_by_order(
    kps: Sequence[float],
    kis: Sequence[float],
    N_values: Iterable[int] = range(7),
    *,
    form: str = "rigorous",
    mu: float = 0.0,
    params: NormalizedParameters | None = None,
    executor: Executor | None = None,
    progress: bool = True,
) -> OrderFractions:
    """:func:`two_sided_map` for every order in ``N_values`` (exact region computed once).

    Parameters
    ----------
    kps, kis, form, mu, params, executor, progress
        As in :func:`two_sided_map`.
    N_values
        The orders (default ``0..6``).

    Returns
    -------
    OrderFractions
    """
    p = as_normalized(params)
    orders = [_v.integer("N", n, 0, 30) for n in N_values]
    kp_arr, ki_arr = _grid(kps, kis)
    exact = exact_region(kp_arr, ki_arr, mu=mu, params=p, executor=executor, progress=progress)
    return OrderFractions(tuple(two_sided_map(n, kp_arr, ki_arr, form=form, mu=mu, params=p,
                                              executor=executor, progress=progress,
                                              exact=exact) for n in orders))
