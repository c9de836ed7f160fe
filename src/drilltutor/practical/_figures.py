"""Data of the paper's practical-stability figures (Figs. 8-11) and the typo study."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from concurrent.futures import Executor
from typing import Any

import numpy as np

from .. import validate
from ..operating import OperatingPoint, as_point
from ..paper import PRINTED
from ..parameters import NormalizedParameters, normalize
from ._bound import BoundCurve, PracticalBound, bound_curve, practical_bound
from ._lmi import solve_practical
from ._matrices import PracticalMatrices, build_practical
from ._options import PAPER, STICK_VALID, BoundOptions

__all__ = ["xbound_order_data", "energy_data", "typo_study", "FIGURES", "figure_data"]


def xbound_order_data(point: OperatingPoint | None = None,
                      N_values: Sequence[int] = tuple(range(8)),
                      tau0_values: Sequence[float | None] = (0.005, 0.01, 0.015, None), *,
                      options: BoundOptions = PAPER,
                      executor: Executor | None = None,
                      progress: bool = True) -> dict[str, BoundCurve]:
    """The paper's Fig. 8: ``X_bound`` vs ``N`` for several ``tau0``.

    Parameters
    ----------
    point
        Operating point (``None``: the paper's, the figure's).
    N_values
        Orders.
    tau0_values
        Fixed ``tau0`` values; ``None`` for the optimal search.
    options
        Everything else (default :data:`PAPER`).
    executor, progress
        See :func:`bound_curve`.

    Returns
    -------
    dict
        ``{label: BoundCurve}``.
    """
    out = {}
    for t in tau0_values:
        label = "tau0 optimal" if t is None else f"tau0 = {t:g}"
        opts = (options.replace(tau0=None, tau0_search="optimal") if t is None
                else options.replace(tau0=t))
        out[label] = bound_curve(5, point, parameter="N", values=list(N_values),
                                 options=opts, executor=executor, progress=progress)
    return out


def _default_bounds() -> dict[str, BoundOptions]:
    return {"paper (printed form, eps_P)": PAPER.replace(tau0_search="optimal"),
            "rigorous, eps_1, stick sectors": STICK_VALID}


def energy_data(point: OperatingPoint | None = None, *, ic: str = "energy",
                t_end: float = 200.0, cells: int = 80, N: int = 5,
                bounds: Mapping[str, BoundOptions] | None = None,
                ) -> tuple[Any, dict[str, PracticalBound]]:
    """The paper's Fig. 10: one nonlinear simulation and the bounds to compare.

    Parameters
    ----------
    point
        Operating point (``None``: the paper's).
    ic, t_end, cells
        Initial condition, horizon [s] and grid of the simulation.
    N
        Order of the bounds.
    bounds
        ``{label: BoundOptions}``; default: the paper's (printed form and eps, optimal
        ``tau0``) and :data:`STICK_VALID`.

    Returns
    -------
    (SimulationResult, {label: PracticalBound})
    """
    from ..models import Filippov, simulate

    pt = as_point(point)
    bounds = _default_bounds() if bounds is None else dict(bounds)
    result = simulate(pt, ic=ic, scheme=Filippov(cells), t_end=t_end)
    out = {k: practical_bound(N, pt, options=v) for k, v in bounds.items()}
    return result, out


def typo_study(N: int = 5, point: OperatingPoint | None = None, *,
               params: NormalizedParameters | None = None,
               tau0: float | None = None) -> dict[str, float]:
    """``X_bound`` (paper's form and eps) with the printed typos of Eq. (13) put back.

    Variants: derived matrices; ``D_N = [J_N; c M_N]`` (printed extra ``c``); ``L_N`` with
    ``- gamma_t / 2`` (printed sign); both, as the paper's Eq. (13) prints them; ``ell``
    transposed (the Appendix's derivative rule); all of them.  Evidence for the errata:
    none of them produces the printed ``X_bound = 28``.

    Parameters
    ----------
    N
        Order.
    point
        Operating point (``None``: the paper's).
    params
        Normalised parameters.
    tau0
        The fixed ``tau0`` (``None``: the printed 0.0153 of the paper's Fig. 9).

    Returns
    -------
    dict
        ``{variant: X_bound}``.
    """
    # the fixed tau0 of the paper's Fig. 9, read from the one table of printed values
    tau0 = PRINTED["fig:xboundOmega0/tau0"] if tau0 is None else tau0
    from dataclasses import replace

    from ..legendre import ell_matrix, lambda_matrix

    pt = as_point(point)
    pm = build_practical(N, pt, params=params)
    m = pm.m

    def variant(extra_c: bool, minus_gamma: bool, transpose: bool) -> PracticalMatrices:
        ell = ell_matrix(m.N).T if transpose else ell_matrix(m.N)
        sign = -1.0 if minus_gamma else 1.0
        LN = np.kron(ell, lambda_matrix(m.c)) + sign * np.kron(
            np.eye(m.N + 1), 0.5 * m.gamma_t * np.ones((2, 2)))
        nX = 2 * (m.N + 1)
        sel = np.zeros((nX, m.n_xi))
        sel[:, 2 : 2 + nX] = LN
        M = m.one_N @ m.H_N - m.onebar_N @ m.G_N - sel
        D = np.vstack([m.J_N, (m.c if extra_c else 1.0) * M])
        return replace(pm, m=replace(m, M_N=M, D_N=D, L_N=LN))

    cases = {
        "derived (drilltutor)": (False, False, False),
        "printed c M_N in D_N": (True, False, False),
        "printed -gamma_t/2 in L_N": (False, True, False),
        "as printed in Eq. (13) (c and sign)": (True, True, False),
        "Appendix ell order (transposed)": (False, False, True),
        "Eq. (13) slips + Appendix order": (True, True, True),
    }
    out = {}
    for label, flags in cases.items():
        info, _ = solve_practical(variant(*flags), tau0, options=PAPER)
        out[label] = info["X"]
    return out


FIGURES: tuple[str, ...] = ("xboundOrder", "xboundOmega0", "bestKi", "bestKp", "energy")


def figure_data(name: str, *, quick: bool = False, N: int = 5,
                executor: Executor | None = None, progress: bool = True) -> dict[str, Any]:
    """Data of one practical-stability figure of the paper (for ``drilltutor reproduce``).

    Parameters
    ----------
    name
        One of :data:`FIGURES`.
    quick
        Small grids (book chapters, tests).
    N
        Order.
    executor, progress
        See :func:`bound_curve`.

    Returns
    -------
    dict
        Curves (:class:`BoundCurve`) keyed by a label: the paper's procedure
        (:data:`PAPER`), the paper's fixed ``tau0 = 0.0153`` where the figure uses it, and
        :data:`STICK_VALID`.  ``"energy"`` returns ``{"simulation": ..., "bounds": {...}}``.
    """
    validate.choice("name", name, FIGURES)
    kw = dict(executor=executor, progress=progress)
    fixed = PAPER.replace(tau0=PRINTED["fig:xboundOmega0/tau0"])
    if name == "xboundOrder":
        Ns = range(0, 6) if quick else range(0, 8)
        t9 = PRINTED["fig:xboundOmega0/tau0"]
        taus = (0.01, t9) if quick else (0.005, 0.01, 0.015, t9, None)
        return xbound_order_data(None, Ns, taus, **kw)
    if name == "xboundOmega0":
        om = [2.0, 5.0, 10.0, 20.0] if quick else list(np.linspace(1.0, 20.0, 20))
        return {"paper, tau0 = 0.0153": bound_curve(N, parameter="omega0", values=om,
                                                    options=fixed, **kw),
                "stick-valid (rigorous, eps_1)": bound_curve(N, parameter="omega0", values=om,
                                                             options=STICK_VALID, **kw)}
    if name in ("bestKi", "bestKp"):
        if name == "bestKi":
            par, vals = "ki", ([0.5, 8.0, 16.0, 20.0] if quick
                               else list(np.linspace(0.5, 20.0, 30)))
        else:
            from ..parameters import kp_delay_bound

            kmax = kp_delay_bound(params=normalize())
            par, vals = "kp", ([0.0, 0.5 * kmax, kmax] if quick
                               else list(np.linspace(0.0, kmax, 22)))
        return {"paper procedure": bound_curve(N, parameter=par, values=vals, options=PAPER, **kw),
                "paper, fixed tau0 = 0.0153": bound_curve(N, parameter=par, values=vals,
                                                          options=fixed, **kw),
                "stick-valid (rigorous, eps_1)": bound_curve(N, parameter=par, values=vals,
                                                             options=STICK_VALID, **kw)}
    sim, bounds = energy_data(N=N, t_end=100.0 if quick else 200.0)
    return {"simulation": sim, "bounds": bounds}
