"""Theorem 1 / Corollary 1 verdicts over the ``(kp, ki)`` plane (the paper's Fig. 6)."""

from __future__ import annotations

from concurrent.futures import Executor
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from .. import validate
from ..errors import ParameterError
from ..limits import Limits
from ..lmi import DEFAULT_FORM, _gain_pair, check_form, check_size, order, rate
from ..operating import Gains
from ..parallel import map_jobs
from ..parameters import NormalizedParameters, normalize
from ._lmi import DEFAULT_MARGIN_TOL, Theorem1LMI

__all__ = ["StabilityMap", "stability_map"]


@dataclass(frozen=True)
class StabilityMap:
    """Verdicts of :func:`stability` on a ``kps x kis`` grid (``verdicts[i, j]`` at
    ``kps[i]``, ``kis[j]``); ``t`` is the optimal margin (NaN when unavailable).

    Attributes
    ----------
    kps, kis : numpy.ndarray
        The grid of gains.
    verdicts : numpy.ndarray of str
        ``"feasible"``, ``"infeasible"`` or ``"inconclusive"``, shape ``(len(kps), len(kis))``.
    t : numpy.ndarray
        The optimal margins, same shape.
    mu : float or str
        The decay rate tested, or ``"mu_max"`` (a fraction of the paper's Eq. (23) per ``kp``).
    N, form
        Legendre order and LMI form.
    """

    kps: NDArray[np.float64]
    kis: NDArray[np.float64]
    verdicts: NDArray[np.str_]
    t: NDArray[np.float64]
    mu: float | str
    N: int
    form: str

    @property
    def feasible(self) -> NDArray[np.bool_]:
        """Boolean grid, ``True`` where the verdict is ``"feasible"``."""
        return self.verdicts == "feasible"


def _map_row(args: tuple) -> list[tuple[str, float]]:
    """Worker (top-level, picklable): one ``kp`` row of :func:`stability_map`, one compiled
    problem re-solved for every ``ki``."""
    params, kp, kis, N, mu, form, margin_tol = args
    from ..parameters import mu_max as _mu_max

    mu_k = mu[1] * _mu_max(Gains(kp=kp), params=params) if isinstance(mu, tuple) else mu
    lmi = Theorem1LMI(params, kp, kis[0], N, form, margin_tol=margin_tol)
    out = []
    for ki in kis:
        cert = lmi.solve(mu_k, kp=kp, ki=ki)
        out.append((cert.verdict, cert.t))
    return out


def stability_map(N: int, kps, kis, *, mu: float | str = 0.0, mu_fraction: float = 1.0,
                  form: str = DEFAULT_FORM, params: NormalizedParameters | None = None,
                  executor: Executor | None = None, progress: bool = True,
                  limits: Limits | None = None) -> StabilityMap:
    """Theorem 1 / Corollary 1 verdicts over a ``(kp, ki)`` grid (the paper's Fig. 6).

    Parameters
    ----------
    N
        Projection order.
    kps, kis
        1-D arrays of gains (``kp >= 0``, ``ki != 0``): the grid's axes.
    mu
        Decay rate to certify: a float ``>= 0``, or ``"mu_max"`` for
        ``mu_fraction * mu_max(kp)`` (the paper's Eq. (23)) at each ``kp``.
    mu_fraction
        Fraction of ``mu_max`` when ``mu="mu_max"``.
    form
        ``"rigorous"`` or ``"printed"``.
    params
        Normalised parameters (``None``: the paper's).
    executor
        ``None`` (serial) or any ``concurrent.futures.Executor`` (rows are the jobs of
        :func:`drilltutor.parallel.map_jobs`; prefer a spawn-context process pool).
    progress
        Show a tqdm bar over rows.
    limits
        Resource limits of the whole map (its cells' LMIs summed), checked before any solve.

    Returns
    -------
    StabilityMap
    """
    if params is None:
        params = normalize()
    check_form(form)
    kps = validate.real_array("kps", kps).ravel()
    kis = validate.real_array("kis", kis).ravel()
    if kps.size == 0 or kis.size == 0:
        raise ParameterError("kps and kis must be non-empty")
    for kp in kps:
        _gain_pair(float(kp), 1.0)
    for ki in kis:
        _gain_pair(0.0, float(ki))
    if isinstance(mu, str):
        validate.choice("mu", mu, ("mu_max",))
        mu_arg: float | tuple = ("mu_max", validate.positive("mu_fraction", mu_fraction))
    else:
        mu_arg = rate("mu", mu)
    N = order(N)
    # the whole map at once: one LMI per cell
    check_size(f"Theorem 1 LMI (N = {N})", 2 * (N + 1) + 4, 1, limits,
               count=kps.size * kis.size)
    tasks = [(params, float(kp), tuple(kis.tolist()), N, mu_arg, form, DEFAULT_MARGIN_TOL)
             for kp in kps]
    rows = map_jobs(_map_row, tasks, executor=executor, progress=progress, desc="kp rows")
    verdicts = np.array([[v for v, _ in row] for row in rows])
    t = np.array([[tt for _, tt in row] for row in rows], dtype=float)
    return StabilityMap(kps, kis, verdicts, t, mu, N, form)
