"""Every number the paper reports, recomputed by the library and set beside the printed one.

Face-level aggregator (no plotting).  :func:`paper_numbers` runs a fixed list of *items*;
each item runs one experiment of :mod:`drilltutor.experiments` and returns one
:class:`PaperComparison` per paper number it covers, plus the experiment's result object
(:attr:`ItemResult.result`) that ``drilltutor reproduce`` turns into the paper's figures.
A failing item never disappears: it yields one error entry per key.

Reasons are derived from the evidence computed in the same run (a second form, a second
scheme, the exact spectrum); when the cause of a difference has not been established they
say so.  Errata items ``E1..E9`` refer to the book's errata page:

E1 normalisation (``g_tilde`` lacks a factor ``L``); E2 units / wording; E3 index order of
the derivative rule (Appendix); E4 sign of ``gamma_t / 2`` in ``L_N``; E5 extra factor
``c`` in ``D_N``; E6 Corollary 1 uses a lower bound of ``V`` in the wrong direction; E7
Theorem 2's S-procedure uses the wrong inclusion; E8 ``eps_P`` (step 4) is not ``eps_1``
of eq:epsilon1; E9 small slips.
"""

from __future__ import annotations

import math
import time
import traceback
from collections.abc import Callable, Sequence
from dataclasses import asdict, dataclass, field
from typing import Any

import numpy as np

from . import experiments as X
from .errors import ParameterError
from .experiments import Resolution, resolution
from .paper import AGREE_REL_TOL as AGREE_REL_TOL
from .paper import PRINTED
from .paper import agrees_to_printed as agrees_to_printed
from .paper import printed_digits as printed_digits

__all__ = [
    "PaperComparison",
    "ItemResult",
    "Resolution",
    "CLAIMS",
    "ITEMS",
    "paper_keys",
    "resolution",
    "run_items",
    "paper_numbers",
    "numbers_json",
    "agrees_to_printed",
    "printed_digits",
]

# ---------------------------------------------------------------------------- records
@dataclass(frozen=True)
class PaperComparison:
    """One number of the paper beside the library's value.

    Attributes
    ----------
    key
        The paper's label and the quantity, e.g. ``"tab:alpha/N=3"`` (a key of
        :data:`drilltutor.paper.PRINTED` or of :data:`CLAIMS`).
    description
        What the number is.
    paper
        The printed value (float) or, for claims made in words, the claim (str).
    ours
        The library's value (``None`` when the computation failed or is not finite).
    unit
        Unit of both values (``""``: dimensionless).
    form
        Which method produced ``ours`` (e.g. ``"printed Eq. (21)"``,
        ``"filippov scheme"``).
    reason
        One line: agreement, or the evidenced cause of a difference (errata ``E1..E9``), or
        ``"cause not established"``.
    agrees
        ``True``/``False`` for numeric comparisons at the printed digits, ``None`` for
        claims in words and errors.
    notes
        Supporting evidence computed in the same run.
    error
        ``"Type: message"`` of a failed computation, else ``None``.
    """

    key: str
    description: str
    paper: float | str | None
    ours: float | str | None
    unit: str = ""
    form: str = ""
    reason: str = ""
    agrees: bool | None = None
    notes: str = ""
    error: str | None = None

    def __post_init__(self) -> None:
        # numpy scalars -> plain Python, so the record is JSON-ready and compares simply
        for name in ("paper", "ours"):
            v = getattr(self, name)
            if isinstance(v, (int, float, np.integer, np.floating)) and not isinstance(v, bool):
                object.__setattr__(self, name, float(v))
        if self.agrees is not None:
            object.__setattr__(self, "agrees", bool(self.agrees))

    def as_dict(self) -> dict[str, Any]:
        """Plain JSON dictionary (non-finite floats become ``None``)."""
        out = asdict(self)
        for k in ("paper", "ours"):
            v = out[k]
            if isinstance(v, float) and not math.isfinite(v):
                out[k] = None
        return out


@dataclass(frozen=True)
class ItemResult:
    """What one item produced.

    Attributes
    ----------
    name
        The item (a key of :data:`ITEMS`).
    comparisons
        Its rows of the comparison.
    result
        The experiment's result object (see :mod:`drilltutor.experiments`), which
        ``drilltutor reproduce`` draws; ``None`` when the item failed.
    seconds
        Wall time of the item.
    error
        ``"Type: message"`` of a failure, else ``None``.
    traceback
        The last frames of a failure (``""`` otherwise).
    """

    name: str
    comparisons: tuple[PaperComparison, ...]
    result: Any = field(repr=False)
    seconds: float
    error: str | None = None
    traceback: str = field(default="", repr=False)


# ---------------------------------------------------------------------------- claims
@dataclass(frozen=True)
class Claim:
    """A statement of the paper that is not a printed number of :data:`PRINTED`."""

    paper: float | str
    description: str
    unit: str = ""


CLAIMS: dict[str, Claim] = {
    "fig:bestKp/argmin_kp": Claim(
        0.0, "kp minimising X_bound on [0, 2.1e-3] (ki = 10): 'close to 0'"),
    "fig:xboundOmega0/variation_percent": Claim(
        "no important variation",
        "variation of X_bound over Omega0, (max - min) / min "
        f"(tau0 = {PRINTED['fig:xboundOmega0/tau0']:g}, N = 5)", "%"),
    "fig:bodeModels/resonance_LPM": Claim(
        "around sqrt(k / I_b)",
        "resonance of H_LPM (u1 -> Phi_b) against sqrt(k / I_b) of Table I",
        "rad/s"),
    "fig:kpki/ki_range_shrink": Claim(
        "increasing kp decreases the range of possible ki",
        "largest certified ki at kp = 0 over that at the largest kp of the grid"),
    "fig:energyLin/observed_decay_rate": Claim(
        "energy well bounded, bound more accurate as N grows (mu(6) = mu_max)",
        "decay rate of the simulated linear energy vs the certified mu(N)", "1/s"),
    "fig:bodeModels/resonance_DPM": Claim(
        "around sqrt(k / I_b)", "first resonance of H_DPM (u1 -> Phi(L)), T = 0", "rad/s"),
}

_DESCRIPTIONS: dict[str, tuple[str, str]] = {
    "tab:normParameters/c_t": ("normalised torsional wave speed c_t / L", "1/s"),
    "tab:normParameters/c_a": ("normalised axial wave speed c_a / L", "1/s"),
    "tab:normParameters/alpha1": ("alpha1 = G J / (L I_B)", "1/s^2"),
    "tab:normParameters/beta1": ("beta1 = E Gamma / (L M_B)", "1/s^2"),
    "tab:normParameters/alpha2": ("alpha2 = 1 / I_B", "1/(kg m^2)"),
    "tab:normParameters/beta2": ("beta2 = delta / M_B", "1/(kg m)"),
    "tab:normParameters/g": ("g_tilde (printed expression g / (G J))", "s"),
    "tab:normParameters/h": ("h_tilde (printed expression h / (E Gamma))", "s/m"),
    "eq:alphamax/mu_max": ("maximum decay rate mu_max of Eq. (23) (kp = 1e-3)", "1/s"),
    "sec:kp/kp_bound": ("largest kp robust to small delays (Section IV-C)", ""),
    "fig:smallOmega0/frequency_hz": ("stick-slip frequency at Omega0 = 5", "Hz"),
    "fig:smallOmega0/amplitude": ("stick-slip amplitude of z1 at Omega0 = 5", "rad/s"),
    "fig:stickslip/frequency_hz": (
        f"field stick-slip frequency ({PRINTED['fig:stickslip/frequency_hz']:g} Hz) vs "
        "simulated", "Hz"),
    "fig:xboundOrder/tau0_max": ("largest admissible tau0 = 2 mu_max", "1/s"),
    "fig:xboundOrder/X_bound": ("optimal X_bound (kp = 1e-3, ki = 10, Omega0 = 5)", ""),
    "fig:xboundOmega0/tau0": (
        f"tau0 used by fig:xboundOmega0 ({PRINTED['fig:xboundOmega0/tau0']:g})", "1/s"),
    "fig:energy/error_percent": ("(X_bound - max attractor) / X_bound", "%"),
    "fig:energy/max_abs_z1_minus_omega0": ("max |z1 - Omega0| on the limit cycle", "rad/s"),
    "fig:energy/max_abs_z1_over_X_bound": ("max |z1 - Omega0| / X_bound", ""),
    "fig:bestKi/X_bound_at_ki=0.5": ("X_bound at ki = 0.5 (kp = 1e-3, N = 5)", ""),
    "fig:bestKi/X_bound_at_ki=16": ("X_bound at ki = 16 (kp = 1e-3, N = 5)", ""),
    "fig:bestKi/ki_feasible_max": ("largest ki for which Theorem 2 is feasible", ""),
}
for _N in (0, 1, 2, 3, 6):
    _DESCRIPTIONS[f"tab:alpha/N={_N}"] = (
        f"decay rate certified by Corollary 1 at N = {_N} (kp = 1e-3, ki = 10)", "1/s")


def paper_keys() -> tuple[str, ...]:
    """Every key :func:`paper_numbers` reports: all of :data:`PRINTED` and :data:`CLAIMS`.

    Returns
    -------
    tuple of str
        The keys, printed numbers first.
    """
    return tuple(PRINTED) + tuple(CLAIMS)


def _paper_value(key: str) -> float | str:
    if key in PRINTED:
        return float(PRINTED[key])
    return CLAIMS[key].paper


def _describe(key: str) -> tuple[str, str]:
    if key in CLAIMS:
        return CLAIMS[key].description, CLAIMS[key].unit
    return _DESCRIPTIONS.get(key, (key, ""))


def _fmt(x: float) -> str:
    return f"{x:.4g}"


def _compare(
    key: str, ours: float | None, *, form: str = "", cause: str = "", agree_note: str = "",
    notes: str = "",
) -> PaperComparison:
    """Numeric comparison at the printed digits with a reason built from the evidence."""
    paper = _paper_value(key)
    desc, unit = _describe(key)
    if ours is None or not math.isfinite(float(ours)):
        return PaperComparison(key, desc, paper, None, unit, form,
                               f"ours not finite (not feasible); {cause or 'see notes'}",
                               False, notes)
    ours = float(ours)
    ok = agrees_to_printed(paper, ours)
    if ok:
        reason = "agrees to printed digits" + (f"; {agree_note}" if agree_note else "")
    else:
        rel = (ours - paper) / abs(paper) if paper != 0 else math.inf
        head = f"differs ({100 * rel:+.3g} %)" if math.isfinite(rel) else "differs"
        reason = f"{head}: {cause or 'cause not established'}"
    return PaperComparison(key, desc, paper, ours, unit, form, reason, ok, notes)


def _claim(key: str, ours: float | None, reason: str, *, form: str = "", notes: str = "",
           agrees: bool | None = None) -> PaperComparison:
    desc, unit = _describe(key)
    val = None if ours is None or not math.isfinite(float(ours)) else float(ours)
    return PaperComparison(key, desc, _paper_value(key), val, unit, form, reason, agrees, notes)


# ---------------------------------------------------------------------------- items
# Each item runs one experiment of :mod:`drilltutor.experiments` and sets its numbers beside
# the printed ones; the result object travels on to ``drilltutor reproduce``'s figures.
def _item_norm(res: Resolution) -> tuple[list[PaperComparison], X.NormalizedTable]:
    r = X.normalized_table(res)
    out = []
    for name in r.names:
        key = f"tab:normParameters/{name}"
        consistent = r.value(name, "consistent")
        note = ""
        if name in ("g", "h"):
            note = (f"the normalisation derived from Eq. (4) under x -> x/L gives "
                    f"{name} L/(...) = {_fmt(consistent)} (E1)")
        out.append(_compare(key, r.value(name), form="printed expressions (convention 'paper')",
                            agree_note=note, notes=f"consistent convention: {_fmt(consistent)}"))
    return out, r


def _item_limits(res: Resolution) -> tuple[list[PaperComparison], X.DecayLimits]:
    r = X.decay_limits(res)
    notes_mu = (f"exact spectrum of Eq. (10): true decay rate {_fmt(r.true_decay_rate)}, "
                f"neutral chain at Re s = {_fmt(r.chain_abscissa)}; mu_max bounds "
                f"the decay rate only for gamma_t = 0")
    notes_kp = (f"with gamma_t = {r.gamma_t:g} the small-delay bound of the damped chain "
                f"is {_fmt(r.damped_kp_bound)} (spectrum.damped_kp_delay_bound)")
    return [
        _compare("eq:alphamax/mu_max", r.mu_max, form="eq:alphamax", notes=notes_mu),
        _compare("sec:kp/kp_bound", r.kp_bound, form="Hale's condition (Section IV-C)",
                 agree_note=("(|1+cg| - |1-cg|)/(2c) = g holds exactly since c g < 1"
                             if r.kp_bound_is_g else ""), notes=notes_kp),
    ], r


def _rigorous_cause(key: str, pr: float, rg: float) -> str:
    rel = (rg - pr) / pr if pr else math.nan
    if agrees_to_printed(_paper_value(key), rg):
        return ""
    if abs(rel) < 1e-6:
        return "same value as the printed form: cause not established"
    repro = ", which reproduces the print" if agrees_to_printed(_paper_value(key), pr) else ""
    return (f"rigorous Corollary 1 (E6) certifies {rel:+.2%} relative to the "
            f"printed form{repro}")


def _item_alpha(res: Resolution) -> tuple[list[PaperComparison], X.DecayTable]:
    r = X.decay_table(res)
    top = max(r.orders)
    out = []
    for N in (0, 1, 2, 3, 6):
        key = f"tab:alpha/N={N}"
        pr, rg = r.mu(N, "printed"), r.mu(N, "rigorous")
        cap = ""
        if math.isclose(pr, r.mu_max, rel_tol=1e-9):
            cap = (f" (= mu_max, the top of the bisection bracket; at 1.01 mu_max, "
                   f"N = {top}: {r.above_printed or 'not checked'})")
        out.append(_compare(
            key, pr, form="printed Eq. (21), derived matrices (E3-E5 fixed)",
            agree_note=f"bisection to {r.tol:g}{cap}",
            cause="printed Corollary 1 form with the derived matrices does not reproduce it",
            notes=f"rigorous form: {_fmt(rg)}"))
        out.append(_compare(
            key, rg, form="rigorous Corollary 1 (Gamma_x(mu), E6), derived matrices",
            cause=_rigorous_cause(key, pr, rg), notes=f"printed form: {_fmt(pr)}"))
    return out, r


def _item_small_omega0(res: Resolution) -> tuple[list[PaperComparison], X.StickSlipRuns]:
    r = X.stick_slip_runs(res)
    (f_fi, f_pa), (a_fi, a_pa) = r.frequency_hz, r.amplitude
    win = f"final third of a {r.t_end:g} s run, {r.cells} cells"
    stuck = r.filippov_stats.stuck_fraction
    pa_f_ok = agrees_to_printed(_paper_value("fig:smallOmega0/frequency_hz"), f_pa)
    pa_a_ok = agrees_to_printed(_paper_value("fig:smallOmega0/amplitude"), a_pa)
    pace = "slower" if f_fi < f_pa else "faster"
    cause_f = (f"with a true stick phase (bit stuck {stuck:.0%} of the time) the cycle is "
               f"{pace}; the paper's first-order scheme (sign(0) = 0) gives {_fmt(f_pa)} Hz"
               + (" and reproduces the print" if pa_f_ok else ""))
    cause_a = (f"true stick phase (stuck {stuck:.0%} of the time); the paper's first-order "
               f"scheme (sign(0) = 0, no stick) gives {_fmt(a_pa)}"
               + (" and reproduces the print" if pa_a_ok else ""))
    out = [
        _compare("fig:smallOmega0/frequency_hz", f_fi, form="filippov scheme (true stick)",
                 cause=cause_f,
                 agree_note=f"{_fmt(f_fi)} Hz; the paper's scheme gives {_fmt(f_pa)} Hz",
                 notes=win),
        _compare("fig:smallOmega0/frequency_hz", f_pa, form="paper scheme (first order)",
                 notes=win),
        _compare("fig:smallOmega0/amplitude", a_fi, form="filippov scheme (true stick)",
                 cause=cause_a,
                 notes=f"amplitude read as peak-to-peak of z1 (E2: wording); "
                       f"max |z1 - Omega0| = {_fmt(r.filippov_stats.max_dev)}; {win}"),
        _compare("fig:smallOmega0/amplitude", a_pa, form="paper scheme (first order)",
                 notes=f"peak-to-peak of z1; max |z1 - Omega0| = "
                       f"{_fmt(r.paper_stats.max_dev)}"),
        _claim("fig:stickslip/frequency_hz", f_fi,
               f"field measurement, not computable: simulated {_fmt(f_fi)} Hz (filippov) and "
               f"{_fmt(f_pa)} Hz (paper scheme) beside the measured "
               f"{_fmt(_paper_value('fig:stickslip/frequency_hz'))} Hz",
               form="field data vs filippov simulation", notes=win),
    ]
    return out, r


def _item_xbound_order(res: Resolution) -> tuple[list[PaperComparison], X.XboundOrder]:
    r = X.xbound_order(res)
    paper_b, opt_b, rig = r.paper_bound, r.optimal_bound, r.rigorous_bound
    pv = _paper_value("fig:xboundOrder/X_bound")
    common = (f"rigorous form (E7) with eps_1 (E8) and stick-valid sectors: "
              f"{_fmt(rig.X_bound)} (bounds ||X~||_H)")
    out = [
        _compare("fig:xboundOrder/tau0_max", r.tau0_max, form="2 mu_max (Eq. (23))"),
        _compare("fig:xboundOrder/X_bound", paper_b.X_bound,
                 form="printed Eq. (27), eps_P, paper tau0 steps 1-3, N = 5",
                 cause=f"the print is {paper_b.X_bound / pv:.3g} x smaller than what the "
                       f"paper's own procedure gives here; cause not established",
                 notes=f"tau0 = {_fmt(paper_b.tau0)}; verdict {paper_b.verdict}; "
                       f"eps_P bounds |z1~| only (E8)"),
        _compare("fig:xboundOrder/X_bound", r.best,
                 form=f"printed form, eps_P, min over N in {list(res.xorder_N)} and tau0",
                 notes=f"optimal tau0 at N = 5: {_fmt(opt_b.X_bound)} "
                       f"(tau0 = {_fmt(opt_b.tau0)})"),
        _compare("fig:xboundOrder/X_bound", rig.X_bound,
                 form="rigorous (E7), eps_1 (E8), stick sectors, optimal tau0, N = 5",
                 cause="a different quantity: a valid bound on ||X~||_H (rigorous "
                       "S-procedure E7, eps_1 E8, stick-valid sectors); the printed procedure "
                       "bounds only |z1~| and relies on the wrong inclusion",
                 notes=common),
        _compare("fig:xboundOmega0/tau0", paper_b.tau0,
                 form="first feasible tau0 of steps 1-3 (2 mu_max 0.99^k), N = 5",
                 agree_note="the paper's decreasing search stops at this tau0",
                 notes=f"{paper_b.n_solves} solve(s)"),
    ]
    return out, r


def _item_energy(res: Resolution) -> tuple[list[PaperComparison], X.EnergyVsBound]:
    r = X.energy_vs_bound(res)
    xb, xr = r.paper_bound.X_bound, r.rigorous_bound.X_bound
    (h_fi, h_pa), (z_fi, z_pa) = r.max_H, r.max_z1
    out = []
    for form, z, other in (("filippov scheme (true stick)", z_fi, z_pa),
                           ("paper scheme", z_pa, z_fi)):
        out.append(_compare(
            "fig:energy/max_abs_z1_minus_omega0", z, form=form,
            cause=f"neither scheme reproduces it (other scheme: {_fmt(other)}); "
                  f"cause not established",
            notes="final third of the run, IC of Fig. 5"))
    out.append(_compare(
        "fig:energy/max_abs_z1_over_X_bound", z_fi / xb,
        form="filippov max|z1 - Omega0| / X_bound (printed form, eps_P)",
        cause=f"follows from X_bound = {_fmt(xb)} (Fig. 8 differs)"))
    out.append(_compare(
        "fig:energy/error_percent", 100.0 * (xb - h_fi) / xb,
        form="100 (X_bound - max ||X~||_H) / X_bound, filippov, printed X_bound",
        cause=f"follows from X_bound = {_fmt(xb)}; with the valid rigorous bound "
              f"{_fmt(xr)}: {100 * (xr - h_fi) / xr:.3g} %",
        notes=f"max ||X~||_H = {_fmt(h_fi)} (filippov), {_fmt(h_pa)} (paper "
              f"scheme); the paper does not define the error precisely (E2)"))
    return out, r


def _item_best_ki(res: Resolution) -> tuple[list[PaperComparison], X.BestKi]:
    r = X.best_ki(res)
    c = r.curve
    kmax, tested = r.ki_feasible_max, max(c.values)
    open_end = math.isfinite(kmax) and kmax == tested
    lo, hi = r.limit_lo, r.limit_hi
    form = "printed form, eps_P, paper tau0 steps, N = 5"
    out = [  # the keys name the abscissae of the two printed values
        _compare("fig:bestKi/X_bound_at_ki=0.5", r.x_bound_at(0.5), form=form),
        _compare("fig:bestKi/X_bound_at_ki=16", r.x_bound_at(16.0), form=form),
        _compare("fig:bestKi/ki_feasible_max", kmax,
                 form=f"largest feasible ki on the grid {list(c.values)}",
                 cause=("verified-feasible at every tested ki (the largest, "
                        f"{tested:g}, included): no limit found; cause not established")
                 if open_end else "cause not established",
                 notes="verdicts: " + ", ".join(f"{v:g}:{b.verdict}" for v, b in
                                                zip(c.values, c.bounds, strict=True))),
        _compare("fig:bestKi/ki_feasible_max", lo,
                 form=f"largest feasible ki with tau0 fixed at {r.fixed_tau0:g} "
                      "(fig:xboundOmega0's value), bisection",
                 cause=(f"certificates stop between ki = {lo:.3g} and {hi:.3g} (verdict there: "
                        f"{r.limit_verdict}), near the printed limit; the tau0 search removes "
                        f"it" if hi is not None else "feasible on the whole grid"),
                 notes=f"bracket [{lo:.4g}, {hi if hi is None else f'{hi:.4g}'}]"),
    ]
    return out, r


def _item_best_kp(res: Resolution) -> tuple[list[PaperComparison], X.BestKp]:
    r = X.best_kp(res)
    c, xb, kp_min = r.curve, r.curve.x_bound, r.argmin_kp
    reason = ("agrees: minimum at the lower end of the range" if r.near_zero else
              f"differs: X_bound = {_fmt(xb[0])} at kp = {c.values[0]:g} and "
              f"{_fmt(xb[-1])} at kp = {c.values[-1]:g}, minimum at kp = {kp_min:g}; "
              f"cause not established")
    return [_claim("fig:bestKp/argmin_kp", kp_min, reason, agrees=r.near_zero,
                   form="printed form, eps_P, paper tau0 steps, N = 5",
                   notes="tau0 per kp: " + ", ".join(f"{t:.3g}" for t in c.tau0))], r


def _item_xbound_omega0(res: Resolution) -> tuple[list[PaperComparison], X.XboundOmega0]:
    r = X.xbound_omega0(res)
    c, var = r.curve, r.variation_percent
    if not math.isfinite(var):
        return [_claim("fig:xboundOmega0/variation_percent", None,
                       "fewer than two feasible points: cannot compare")], r
    small = var < 20.0
    reason = (f"consistent: X_bound varies by {var:.3g} % over Omega0 in "
              f"[{min(c.values):g}, {max(c.values):g}]" if small else
              f"X_bound varies by {var:.3g} % over the range: more than 'no important "
              f"variation'")
    return [_claim("fig:xboundOmega0/variation_percent", var, reason, agrees=small,
                   form=f"printed form, eps_P, tau0 = {X.FIG9_TAU0:g}, N = 5",
                   notes="X_bound: " + ", ".join(f"{v:g}:{_fmt(b)}" for v, b in
                                                 zip(c.values, c.x_bound, strict=True)))], r


def _item_bode(res: Resolution) -> tuple[list[PaperComparison], X.BodeModels]:
    r = X.bode_models(res)
    ref = r.sqrt_k_over_Ib
    out = []
    for key, wp, name in (("fig:bodeModels/resonance_LPM", r.resonance_lpm, "LPM"),
                          ("fig:bodeModels/resonance_DPM", r.resonance_dpm, "DPM")):
        ratio = wp / ref
        ok = 0.5 <= ratio <= 2.0
        w_dp = r.resonance_dpm_paper
        extra = (f"; with the printed normalisation (E1) the peak moves to {_fmt(w_dp)} "
                 f"rad/s = {w_dp / ref:.3g} x") if name == "DPM" else ""
        out.append(_claim(
            key, wp,
            (f"{'consistent' if ok else 'differs'}: peak of |H_{name}(jw)| w at "
             f"{_fmt(wp)} rad/s = {ratio:.3g} x sqrt(k/I_b) = {_fmt(ref)}{extra}"),
            agrees=ok, form="closed-form transfer function, peak of the velocity response "
                             "|s H(s)|" + (" (DPM: consistent normalisation, E1)"
                                           if name == "DPM" else ""),
            notes=f"log grid of {r.w.size} points on [0.01, 100] rad/s"
                  + (f"; printed normalisation: {_fmt(w_dp)} rad/s" if name == "DPM" else "")))
    return out, r


def _item_energy_lin(res: Resolution) -> tuple[list[PaperComparison], X.LinearEnergy]:
    r = X.linear_energy(res)
    observed, mm = r.observed_decay_rate, r.mu_max
    ratio = observed / mm
    reason = (f"differs: the simulated energy decays at {_fmt(observed)} = {ratio:.3g} x the "
              f"best certified rate mu_max = {_fmt(mm)}; the exponential bound is far from "
              f"tight" if ratio > 2 else
              f"consistent: observed {_fmt(observed)} vs certified {_fmt(mm)}")
    return [_claim("fig:energyLin/observed_decay_rate", observed, reason, agrees=ratio <= 2,
                   form=f"least-squares slope of log ||X~||_H^2 / 2 over t >= "
                        f"{r.fit_start:g} s (linear system, filippov scheme)",
                   notes=f"exact spectrum: true decay rate {_fmt(r.true_decay_rate)}")], r


def _item_kpki(res: Resolution) -> tuple[list[PaperComparison], X.KpKiMap]:
    r = X.kpki_map(res)
    tops, kps = r.largest_ki, r.kps
    shrinks = r.shrinks
    ratio = tops[0] / tops[-1] if tops[-1] > 0 else math.inf
    reason = (f"{'consistent' if shrinks else 'differs'}: largest certified ki goes from "
              f"{tops[0]:.3g} at kp = 0 to {tops[-1]:.3g} at kp = {kps[-1]:g}"
              + ("" if shrinks else " (not monotone)"))
    notes = "largest certified ki per kp: " + ", ".join(
        f"{kp:.3g}:{t:.3g}" for kp, t in zip(kps, tops, strict=True))
    return [_claim("fig:kpki/ki_range_shrink", ratio, reason, agrees=shrinks,
                   form="Corollary 1 printed form, N = 5, mu = 0.99 mu_max(kp), "
                        f"{kps.size} x {r.kis.size} grid", notes=notes)], r


_Item = Callable[[Resolution], tuple[list[PaperComparison], Any]]

#: name -> (function, keys it reports); the order is the report's order.
ITEMS: dict[str, tuple[_Item, tuple[str, ...]]] = {
    "tab:normParameters": (_item_norm, tuple(k for k in PRINTED
                                             if k.startswith("tab:normParameters/"))),
    "Eq. (23)+Section IV-C": (_item_limits, ("eq:alphamax/mu_max", "sec:kp/kp_bound")),
    "tab:alpha": (_item_alpha, tuple(k for k in PRINTED if k.startswith("tab:alpha/"))),
    "fig:smallOmega0": (_item_small_omega0, ("fig:smallOmega0/frequency_hz",
                                             "fig:smallOmega0/amplitude",
                                             "fig:stickslip/frequency_hz")),
    "fig:xboundOrder": (_item_xbound_order, ("fig:xboundOrder/tau0_max",
                                             "fig:xboundOrder/X_bound",
                                             "fig:xboundOmega0/tau0")),
    "fig:energy": (_item_energy, tuple(k for k in PRINTED if k.startswith("fig:energy/"))),
    "fig:bestKi": (_item_best_ki, tuple(k for k in PRINTED if k.startswith("fig:bestKi/"))),
    "fig:bestKp": (_item_best_kp, ("fig:bestKp/argmin_kp",)),
    "fig:xboundOmega0": (_item_xbound_omega0, ("fig:xboundOmega0/variation_percent",)),
    "fig:bodeModels": (_item_bode, ("fig:bodeModels/resonance_LPM",
                                    "fig:bodeModels/resonance_DPM")),
    "fig:energyLin": (_item_energy_lin, ("fig:energyLin/observed_decay_rate",)),
    "fig:kpki": (_item_kpki, ("fig:kpki/ki_range_shrink",)),
}


def _error_entries(name: str, exc: BaseException) -> tuple[PaperComparison, ...]:
    msg = f"{type(exc).__name__}: {exc}"
    out = []
    for key in ITEMS[name][1]:
        desc, unit = _describe(key)
        out.append(PaperComparison(key, desc, _paper_value(key), None, unit, "",
                                   f"error: computation failed ({msg})", None, "", msg))
    return tuple(out)


def _run_item(name: str, quick: bool) -> ItemResult:
    """Run one item (top level, picklable); exceptions become error entries."""
    if name not in ITEMS:
        raise ParameterError(f"unknown item {name!r}; choose from {tuple(ITEMS)}")
    func = ITEMS[name][0]
    t0 = time.perf_counter()
    try:
        comps, result = func(resolution(quick))
        return ItemResult(name, tuple(comps), result, time.perf_counter() - t0)
    except Exception as exc:  # recorded, never silent
        tb = traceback.format_exc(limit=3)
        return ItemResult(name, _error_entries(name, exc), None, time.perf_counter() - t0,
                          f"{type(exc).__name__}: {exc}", tb)


def run_items(
    names: Sequence[str] | None = None,
    *,
    quick: bool = False,
    progress: bool = True,
    executor=None,
) -> dict[str, ItemResult]:
    """Run the named items (default: all of :data:`ITEMS`), in order.

    Parameters
    ----------
    names
        Subset of :data:`ITEMS` keys.
    quick
        Coarse grids and short runs (see :func:`resolution`).
    progress
        tqdm bar over the items.
    executor
        Any ``concurrent.futures.Executor``: items are submitted to it (``None``: serial).

    Returns
    -------
    dict
        Item name -> :class:`ItemResult`.
    """
    from tqdm.auto import tqdm

    names = list(ITEMS) if names is None else list(names)
    for n in names:
        if n not in ITEMS:
            raise ParameterError(f"unknown item {n!r}; choose from {tuple(ITEMS)}")
    if executor is None:
        it = (_run_item(n, bool(quick)) for n in names)
    else:
        futures = [executor.submit(_run_item, n, bool(quick)) for n in names]
        it = (f.result() for f in futures)
    out = {}
    for r in tqdm(it, total=len(names), disable=not progress, desc="paper numbers"):
        out[r.name] = r
    return out


def paper_numbers(
    *, quick: bool = False, progress: bool = True, executor=None
) -> list[PaperComparison]:
    """Every computable number of the paper beside the library's value.

    Parameters
    ----------
    quick
        Coarse grids and short simulations (``< 60 s``) for tests and notebooks; the full
        resolution is what ``drilltutor reproduce`` uses.
    progress
        Show a tqdm bar over the items.
    executor
        Optional ``concurrent.futures.Executor`` running the items.

    Returns
    -------
    list of PaperComparison
        Every key of :func:`paper_keys` appears at least once (several times when more than
        one method is compared); failed items appear as entries with ``error`` set.
    """
    results = run_items(quick=quick, progress=progress, executor=executor)
    return [c for r in results.values() for c in r.comparisons]


def numbers_json(comparisons: Sequence[PaperComparison]) -> dict[str, Any]:
    """Plain-JSON form: ``{"comparisons": [...], "errors": [...], "summary": {...}}``.

    Parameters
    ----------
    comparisons
        Rows of :func:`paper_numbers`.

    Returns
    -------
    dict
        ``summary`` counts rows that ``agree``/``differ`` (numbers at the printed digits,
        claims in words by the stated criterion), ``undecided`` ones, ``claims`` (rows whose
        paper value is a statement in words) and ``errors``.
    """
    rows = [c.as_dict() for c in comparisons]
    errors = [{"key": c.key, "error": c.error} for c in comparisons if c.error]
    return {
        "paper": "Barreau, Gouaisbaut & Seuret, Practical stability analysis of a drilling "
                 "pipe under friction with a PI-controller",
        "comparisons": rows,
        "errors": errors,
        "summary": {
            "n": len(rows),
            "agree": sum(1 for c in comparisons if c.agrees is True),
            "differ": sum(1 for c in comparisons if c.agrees is False),
            "undecided": sum(1 for c in comparisons if c.agrees is None and not c.error),
            "claims": sum(1 for c in comparisons if isinstance(c.paper, str)),
            "errors": len(errors),
            "keys": sorted({c.key for c in comparisons}),
        },
    }
