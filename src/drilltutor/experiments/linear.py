"""Experiments of the paper's linear analysis: Tables III and IV, Eq. (23), Figs. 4, 5 and 6.

Each function takes a :class:`~drilltutor.experiments.Resolution` (``None``: quick) and,
where it sweeps, an optional ``concurrent.futures.Executor`` (a process pool or a
``dask.distributed`` client's ``get_executor()``), and returns a frozen result object.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from ..operating import PAPER_POINT
from ..parallel import map_jobs
from . import _engines as E
from ._resolution import Resolution, as_resolution

__all__ = [
    "NormalizedTable",
    "DecayLimits",
    "DecayTable",
    "BodeModels",
    "LinearEnergy",
    "KpKiMap",
    "normalized_table",
    "decay_limits",
    "decay_table",
    "bode_models",
    "linear_energy",
    "kpki_map",
]

NORMALIZED_NAMES = ("c_t", "c_a", "alpha1", "beta1", "alpha2", "beta2", "g", "h")


# ---------------------------------------------------------------------------- Table III
@dataclass(frozen=True)
class NormalizedTable:
    """The paper's Table III: normalised parameters in both conventions.

    Attributes
    ----------
    paper
        Values with the paper's printed expressions, in the order of ``names``.
    consistent
        Values of the normalisation derived from the paper's Eq. (4) (erratum E1).
    names
        Parameter names (``c_t, c_a, alpha1, beta1, alpha2, beta2, g, h``).
    rows
        The printed-vs-computed table (header first) of ``drilltutor.tables``.
    """

    paper: tuple[float, ...]
    consistent: tuple[float, ...]
    names: tuple[str, ...] = NORMALIZED_NAMES
    rows: tuple[tuple[Any, ...], ...] = field(default=(), repr=False)

    def value(self, name: str, convention: str = "paper") -> float:
        """One parameter in one convention.

        Parameters
        ----------
        name
            One of :attr:`names`.
        convention
            ``"paper"`` or ``"consistent"``.

        Returns
        -------
        float
            The value.
        """
        values = self.paper if convention == "paper" else self.consistent
        return values[self.names.index(name)]


def normalized_table(res: Resolution | None = None) -> NormalizedTable:
    """The paper's Table III in the paper's and the consistent normalisation.

    Parameters
    ----------
    res
        Resolution (unused: the table has no grid; kept for a uniform signature).

    Returns
    -------
    NormalizedTable
        Both conventions and the printed-vs-computed rows.
    """
    as_resolution(res)
    paper = E.normalized("paper").as_dict()
    consistent = E.normalized("consistent").as_dict()
    return NormalizedTable(tuple(float(paper[n]) for n in NORMALIZED_NAMES),
                           tuple(float(consistent[n]) for n in NORMALIZED_NAMES),
                           rows=E.normalized_rows())


# ---------------------------------------------------------------------------- Eq. (23)
@dataclass(frozen=True)
class DecayLimits:
    """The paper's Eq. (23) and Section IV-C at the paper's gains, with spectral evidence.

    Attributes
    ----------
    mu_max
        Maximum decay rate of Eq. (23) at ``kp = 1e-3``.
    kp_bound
        Largest ``kp`` robust to small delays (Section IV-C).
    g
        ``g_tilde`` of the normalisation (the bound equals it when ``c g < 1``).
    gamma_t
        Damping ``gamma_t`` of the normalisation.
    true_decay_rate
        Exact decay rate of the paper's Eq. (10) from its spectrum.
    chain_abscissa
        Real part of the neutral root chain.
    damped_kp_bound
        Small-delay bound of the damped chain.
    """

    mu_max: float
    kp_bound: float
    g: float
    gamma_t: float
    true_decay_rate: float
    chain_abscissa: float
    damped_kp_bound: float

    @property
    def kp_bound_is_g(self) -> bool:
        """``True`` when the Section IV-C bound equals ``g_tilde`` (to 1e-12)."""
        return math.isclose(self.kp_bound, self.g, rel_tol=1e-12)


def decay_limits(res: Resolution | None = None) -> DecayLimits:
    """The paper's Eq. (23) (``mu_max``) and Section IV-C (``kp`` bound) at its gains.

    Parameters
    ----------
    res
        Resolution (unused; uniform signature).

    Returns
    -------
    DecayLimits
        Both limits and the exact-spectrum evidence beside them.
    """
    as_resolution(res)
    p = E.normalized()
    kp, ki = PAPER_POINT.gains
    return DecayLimits(E.mu_max(kp), E.kp_delay_bound(), float(p.g), float(p.gamma_t),
                       E.true_decay_rate(kp, ki), E.chain_abscissa(kp),
                       E.damped_kp_delay_bound())


# ---------------------------------------------------------------------------- Table IV
@dataclass(frozen=True)
class DecayTable:
    """The paper's Table IV: decay rates certified by Corollary 1 (kp = 1e-3, ki = 10).

    Attributes
    ----------
    orders
        Orders ``N``.
    printed
        Certified rate per order, Corollary 1 as printed (Eq. (21)); NaN: not certified.
    rigorous
        Certified rate per order, rigorous Corollary 1 (erratum E6).
    mu_max
        The paper's Eq. (23), the top of the bisection bracket.
    tol
        Bisection tolerance.
    above_printed, above_rigorous
        Verdict at ``1.01 mu_max`` and the largest order when that form reached
        ``mu_max`` (``""``: not checked).
    """

    orders: tuple[int, ...]
    printed: tuple[float, ...]
    rigorous: tuple[float, ...]
    mu_max: float
    tol: float
    above_printed: str = ""
    above_rigorous: str = ""

    def mu(self, N: int, form: str = "printed") -> float:
        """Certified rate at order ``N``.

        Parameters
        ----------
        N
            One of :attr:`orders`.
        form
            ``"printed"`` or ``"rigorous"``.

        Returns
        -------
        float
            The rate (NaN when not certified).
        """
        values = self.printed if form == "printed" else self.rigorous
        return values[self.orders.index(N)]


def decay_table(res: Resolution | None = None, *, executor=None) -> DecayTable:
    """The paper's Table IV in the printed and the rigorous form of Corollary 1.

    Parameters
    ----------
    res
        Resolution: ``alpha_orders`` and ``decay_tol``.
    executor
        Optional ``concurrent.futures.Executor`` for the (form, N) bisections.

    Returns
    -------
    DecayTable
        Rates per order and form, and the check just above ``mu_max``.
    """
    res = as_resolution(res)
    forms = ("printed", "rigorous")
    jobs = [(form, N, res.decay_tol) for form in forms for N in res.alpha_orders]
    mus = map_jobs(E.certified_decay_rate, jobs, executor=executor, progress=False)
    n = len(res.alpha_orders)
    by_form = {"printed": tuple(mus[:n]), "rigorous": tuple(mus[n:])}
    mm = E.mu_max(PAPER_POINT.kp)
    top = max(res.alpha_orders)
    above = {}
    for form in forms:
        # the bisection is bracketed by [0, mu_max]; check the LMI just above the bracket
        if math.isclose(by_form[form][res.alpha_orders.index(top)], mm, rel_tol=1e-9):
            above[form] = E.lmi_verdict(top, 1.01 * mm, form)
    return DecayTable(tuple(res.alpha_orders), by_form["printed"], by_form["rigorous"], mm,
                      res.decay_tol, above.get("printed", ""), above.get("rigorous", ""))


# ---------------------------------------------------------------------------- Fig. 4
@dataclass(frozen=True)
class BodeModels:
    """The paper's Fig. 4: lumped and distributed transfer functions ``u1 -> angle``.

    Attributes
    ----------
    w
        Frequency grid [rad/s].
    H_dpm
        ``H_DPM(j w)``, consistent normalisation (erratum E1).
    H_dpm_paper
        ``H_DPM(j w)`` with the printed normalisation.
    H_lpm
        ``H_LPM(j w)`` of the paper's Eq. (1).
    H_lpm2
        Two-dominant-pole reduction, or ``None`` when not finite on the grid.
    sqrt_k_over_Ib
        ``sqrt(k / I_b)`` of the paper's Table I [rad/s].
    resonance_lpm, resonance_dpm, resonance_dpm_paper
        First peak of the velocity response ``|s H(s)|`` above 0.05 rad/s.
    """

    w: np.ndarray = field(repr=False)
    H_dpm: np.ndarray = field(repr=False)
    H_dpm_paper: np.ndarray = field(repr=False)
    H_lpm: np.ndarray = field(repr=False)
    H_lpm2: np.ndarray | None = field(repr=False)
    sqrt_k_over_Ib: float
    resonance_lpm: float
    resonance_dpm: float
    resonance_dpm_paper: float


def _peak(f, w: np.ndarray, w_lo: float) -> float:
    """Frequency of the first local maximum of ``|f(w)| w`` above ``w_lo`` (both models hold
    an integrator), located on the grid ``w`` and refined by a bounded scalar search between
    the neighbouring grid points."""
    from scipy.optimize import minimize_scalar

    m = np.abs(f(w)) * w
    sel = np.nonzero(w > w_lo)[0]
    ms = m[sel]
    i = np.nonzero((ms[1:-1] > ms[:-2]) & (ms[1:-1] >= ms[2:]))[0]
    if not i.size:
        return math.nan
    j = sel[i[0] + 1]
    r = minimize_scalar(lambda x: -float(np.abs(f(np.array([x]))[0]) * x),
                        bounds=(w[j - 1], w[j + 1]), method="bounded",
                        options={"xatol": 1e-10})
    return float(r.x)


def bode_models(res: Resolution | None = None) -> BodeModels:
    """The paper's Fig. 4: responses of both models and their first resonances.

    Parameters
    ----------
    res
        Resolution: ``bode_points`` on ``[0.01, 100]`` rad/s.

    Returns
    -------
    BodeModels
        Responses on the grid and the resonance frequencies.
    """
    res = as_resolution(res)
    w = np.logspace(-2, 2, res.bode_points)
    lpm2 = E.lpm2_response(w)
    keep2 = bool(np.all(np.isfinite(lpm2)) and np.all(lpm2 != 0))
    return BodeModels(
        w=w, H_dpm=E.dpm_response(w, "consistent"), H_dpm_paper=E.dpm_response(w, "paper"),
        H_lpm=E.lpm_response(w), H_lpm2=lpm2 if keep2 else None,
        sqrt_k_over_Ib=E.sqrt_k_over_Ib(),
        resonance_lpm=_peak(E.lpm_response, w, 0.05),
        resonance_dpm=_peak(lambda x: E.dpm_response(x, "consistent"), w, 0.05),
        resonance_dpm_paper=_peak(lambda x: E.dpm_response(x, "paper"), w, 0.05))


# ---------------------------------------------------------------------------- Fig. 5
@dataclass(frozen=True)
class LinearEnergy:
    """The paper's Fig. 5: energy of a linear run beside the certified exponential bounds.

    Attributes
    ----------
    run
        The simulation (linear system, the paper's Eq. (10), Fig. 5's initial condition).
    observed_decay_rate
        ``-slope / 2`` of a least-squares fit of ``log ||X~||_H^2`` over ``t >= fit_start``.
    fit_start
        Start of the fitted window [s].
    mu_max
        The paper's Eq. (23).
    true_decay_rate
        Exact decay rate from the spectrum.
    """

    run: Any = field(repr=False)
    observed_decay_rate: float
    fit_start: float
    mu_max: float
    true_decay_rate: float


def linear_energy(res: Resolution | None = None) -> LinearEnergy:
    """The paper's Fig. 5: simulated decay of the linear loop vs the certified rates.

    Parameters
    ----------
    res
        Resolution: ``sim_t_end`` and ``sim_cells``.

    Returns
    -------
    LinearEnergy
        The run and its observed decay rate.
    """
    res = as_resolution(res)
    r = E.simulate_run(PAPER_POINT, ic="energy", t_end=res.sim_t_end, cells=res.sim_cells,
                       linear=True)
    t, e = np.asarray(r.t), np.asarray(r.energy)
    start = 0.1 * float(t[-1])
    sel = (t >= start) & (e > 0)
    slope = float(np.polyfit(t[sel], np.log(e[sel]), 1)[0])
    return LinearEnergy(r, -0.5 * slope, start, E.mu_max(PAPER_POINT.kp),
                        E.true_decay_rate(*PAPER_POINT.gains))


# ---------------------------------------------------------------------------- Fig. 6
@dataclass(frozen=True)
class KpKiMap:
    """The paper's Fig. 6: gains certified by Corollary 1 (N = 5, mu = 0.99 mu_max(kp)).

    Attributes
    ----------
    kps, kis
        Grid axes.
    printed, rigorous
        ``theorem1.StabilityMap`` of each form of Corollary 1.
    true_ok
        ``True`` where the exact decay rate is at least ``0.99 mu_max(kp)``.
    mu_fraction
        The fraction of ``mu_max`` certified (0.99).
    """

    kps: np.ndarray = field(repr=False)
    kis: np.ndarray = field(repr=False)
    printed: Any = field(repr=False)
    rigorous: Any = field(repr=False)
    true_ok: np.ndarray = field(repr=False)
    mu_fraction: float = 0.99

    @property
    def largest_ki(self) -> tuple[float, ...]:
        """Largest certified ``ki`` (printed form) per ``kp`` (0 when none)."""
        fe = self.printed.feasible
        return tuple(float(self.kis[row].max()) if row.any() else 0.0 for row in fe)

    @property
    def shrinks(self) -> bool:
        """The paper's claim: the certified ``ki`` range shrinks as ``kp`` grows."""
        tops = self.largest_ki
        return all(b <= a for a, b in zip(tops, tops[1:], strict=False)) and tops[-1] < tops[0]


def _true_ok_row(kp: float, kis: tuple[float, ...], fraction: float) -> list[bool]:
    mm = E.mu_max(kp)
    return [E.true_decay_rate(kp, ki) >= fraction * mm for ki in kis]


def _true_ok_job(job: tuple[float, tuple[float, ...], float]) -> list[bool]:
    return _true_ok_row(*job)


def kpki_map(res: Resolution | None = None, *, executor=None) -> KpKiMap:
    """The paper's Fig. 6 in both forms of Corollary 1, beside the exact spectrum.

    Parameters
    ----------
    res
        Resolution: ``kpki_points`` per axis, ``kp`` in ``[0, 0.05]``, ``ki`` in
        ``[0.1, 10^2.5]``.
    executor
        Optional ``concurrent.futures.Executor`` for the ``kp`` rows.

    Returns
    -------
    KpKiMap
        Verdict grids and the spectral reference.
    """
    res = as_resolution(res)
    kps = np.linspace(0.0, 0.05, res.kpki_points)
    kis = np.logspace(-1, 2.5, res.kpki_points)
    maps = [E.stability_map(kps, kis, 5, form, 0.99, executor=executor)
            for form in ("printed", "rigorous")]
    rows = map_jobs(_true_ok_job, [(float(kp), tuple(kis.tolist()), 0.99) for kp in kps],
                    executor=executor, progress=False)
    return KpKiMap(kps, kis, maps[0], maps[1], np.array(rows, dtype=bool))
