"""Every call of the experiments into the engines, in one place.

The experiments are written against the engines' present APIs (``simulate``,
``theorem1``, ``practical``, ``spectrum``, ``frequency``, ``lumped``); when those APIs change,
this file is the one to adapt.  Each function here is small, module-level (picklable for a
process pool or a dask cluster) and imports its engine on first use, so that importing
:mod:`drilltutor.experiments` stays cheap.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from ..operating import PAPER_POINT, Gains, OperatingPoint
from ..practical import PAPER, STICK_VALID, BoundOptions

__all__ = [
    "BoundOptions",
    "PRINTED_PROCEDURE",
    "RIGOROUS_STICK",
    "normalized",
    "mu_max",
    "kp_delay_bound",
    "normalized_rows",
    "true_decay_rate",
    "chain_abscissa",
    "damped_kp_delay_bound",
    "certified_decay_rate",
    "lmi_verdict",
    "stability_map",
    "simulate_run",
    "cycle_stats",
    "attractor",
    "bound",
    "bound_curve",
    "dpm_response",
    "lpm_response",
    "lpm2_response",
    "sqrt_k_over_Ib",
]


#: The paper's own procedure: printed Eq. (27), ``eps_P``, the paper's Lemma 3 sectors and
#: its decreasing ``tau0`` steps (``practical.PAPER``).
PRINTED_PROCEDURE = PAPER
#: A valid bound on ``||X~||_H``: rigorous S-procedure (E7), ``eps_1`` (E8), stick-valid
#: sectors, optimal ``tau0`` (``practical.STICK_VALID``).
RIGOROUS_STICK = STICK_VALID


# ------------------------------------------------------------------------ parameters
def normalized(convention: str = "paper"):
    """``parameters.normalize(convention=...)``."""
    from ..parameters import normalize

    return normalize(convention=convention)


def mu_max(kp: float) -> float:
    """The paper's Eq. (23) at ``kp`` (paper's normalisation)."""
    from ..parameters import mu_max as _mu_max

    return float(_mu_max(Gains(kp=kp), params=normalized()))


def kp_delay_bound() -> float:
    """The small-delay bound on ``kp`` of the paper's Section IV-C."""
    from ..parameters import kp_delay_bound as _kb

    return float(_kb(params=normalized()))


def normalized_rows() -> tuple[tuple[Any, ...], ...]:
    """Rows of the paper's Table III (printed vs computed), header first."""
    from ..tables import normalized_table

    return tuple(tuple(r) for r in normalized_table())


# ------------------------------------------------------------------------ spectrum
def true_decay_rate(kp: float, ki: float) -> float:
    """Exact decay rate of the linear loop (the paper's Eq. (10)) from its spectrum."""
    from ..spectrum import true_decay_rate as _tdr

    return float(_tdr(Gains(kp, ki), params=normalized()))


def chain_abscissa(kp: float) -> float:
    """Real part of the neutral root chain at ``kp``."""
    from ..spectrum import chain_abscissa as _ca

    return float(_ca(Gains(kp=kp), params=normalized()))


def damped_kp_delay_bound() -> float:
    """Small-delay bound on ``kp`` of the damped root chain (``gamma_t > 0``)."""
    from ..spectrum import damped_kp_delay_bound as _dk

    return float(_dk(params=normalized()))


# ------------------------------------------------------------------------ Theorem 1
def certified_decay_rate(job: tuple[str, int, float]) -> float:
    """Corollary 1 decay rate (bisection on ``[0, mu_max]``) for ``(form, N, tol)``; NaN
    when not certified.  One job of the Table IV sweep."""
    from ..theorem1 import decay_rate

    form, N, tol = job
    r = decay_rate(N, PAPER_POINT, tol=tol, cap="mu_max", form=form)
    return float(r.mu) if r.certified else math.nan


def lmi_verdict(N: int, mu: float, form: str) -> str:
    """Verdict of Theorem 1 / Corollary 1 at the paper's gains, order ``N``, rate ``mu``."""
    from ..theorem1 import stability

    return stability(N, PAPER_POINT, mu=mu, form=form).verdict


def stability_map(kps, kis, N: int, form: str, mu_fraction: float, executor=None):
    """Corollary 1 verdicts on a ``(kp, ki)`` grid at ``mu_fraction * mu_max(kp)``."""
    from ..theorem1 import stability_map as _map

    return _map(N, kps, kis, mu="mu_max", mu_fraction=mu_fraction, form=form,
                executor=executor, progress=False)


# ------------------------------------------------------------------------ simulation
def simulate_run(point: OperatingPoint, *, ic: str, t_end: float, cells: int,
                 amplitude: float = 0.1, scheme: str = "filippov", linear: bool = False):
    """One simulation of the paper's Eq. (6) (``linear``: Eq. (10)) at ``point``."""
    from ..models import Filippov, FirstOrder, Perturbed, TorsionalModel, simulate

    kind = Perturbed(amplitude) if ic == "perturbed" else ic
    sch = Filippov(cells) if scheme == "filippov" else FirstOrder(cells)
    return simulate(point, ic=kind, model=TorsionalModel(linear=linear), scheme=sch,
                    t_end=t_end)


def cycle_stats(run):
    """Limit-cycle statistics of a run (final third)."""
    return run.limit_cycle_stats()


def attractor(run) -> tuple[float, float]:
    """``(max ||X - X_inf||_H, max |z1 - Omega0|)`` over the final third of a run."""
    from ..practical import attractor as _att

    a = _att(run)
    return float(a["max_H"]), float(a["max_z1"])


# ------------------------------------------------------------------------ Theorem 2
def bound(options: BoundOptions = PRINTED_PROCEDURE, point: OperatingPoint = PAPER_POINT,
          N: int = 5):
    """Theorem 2 at ``point`` and order ``N`` (``practical.practical_bound``)."""
    from ..practical import practical_bound

    return practical_bound(N, point, options=options)


def bound_curve(parameter: str, values, options: BoundOptions = PRINTED_PROCEDURE, *,
                point: OperatingPoint = PAPER_POINT, N: int = 5, executor=None):
    """``X_bound`` along ``parameter`` in ``("N", "kp", "ki", "omega0")`` (the others fixed
    at ``point`` and ``N``)."""
    from ..practical import bound_curve as _curve

    return _curve(N, point, parameter=parameter,
                  values=[float(v) if parameter != "N" else int(v) for v in values],
                  options=options, progress=False, executor=executor)


# ------------------------------------------------------------------------ transfer functions
def dpm_response(w, convention: str = "consistent") -> np.ndarray:
    """``H_DPM(j w)`` (``u1 -> Phi(L)``, ``T = 0``) of ``frequency.H_DPM``."""
    from ..frequency import H_DPM

    return np.asarray(H_DPM(1j * np.asarray(w, dtype=float), params=normalized(convention)),
                      dtype=complex)


def lpm_response(w) -> np.ndarray:
    """``H_LPM(j w)`` (``u1 -> Phi_b``, ``T = 0``) of ``lumped.H_LPM``."""
    from ..lumped import H_LPM

    return np.asarray(H_LPM(1j * np.asarray(w, dtype=float)), dtype=complex)


def lpm2_response(w) -> np.ndarray:
    """The two-dominant-pole reduction ``lumped.H_LPM2(j w)``."""
    from ..lumped import H_LPM2

    return np.asarray(H_LPM2(1j * np.asarray(w, dtype=float)), dtype=complex)


def sqrt_k_over_Ib() -> float:
    """``sqrt(k / I_b)`` of the paper's Table I [rad/s]."""
    from ..parameters import LumpedParameters

    q = LumpedParameters()
    return math.sqrt(q.k / q.I_b)
