"""Every number the paper reports, recomputed by the library and set beside the printed one.

Analysis-level aggregator (no plotting).  :func:`paper_numbers` runs a fixed list of
*items*; each item calls the engines (``parameters``, ``theorem1``, ``spectrum``,
``practical``, ``simulate``) once and returns one :class:`PaperComparison` per paper number
it covers, plus the engine results (``data``) that ``drilltutor reproduce`` turns into the
paper's figures.  A failing item never disappears: it yields one error entry per key.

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

from .paper import PRINTED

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

KP, KI = 1e-3, 10.0  # the gains of every example of the paper's section 6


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
        Which method produced ``ours`` (e.g. ``"printed eq:thetaMu"``,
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
    """What one item produced: its comparisons, the engine results for figures, timing."""

    name: str
    comparisons: tuple[PaperComparison, ...]
    data: dict[str, Any] = field(repr=False)
    seconds: float
    error: str | None = None


@dataclass(frozen=True)
class Resolution:
    """Grids and horizons of one run (``quick``: coarse, for tests and notebooks)."""

    quick: bool
    decay_tol: float
    alpha_orders: tuple[int, ...]
    sim_t_end: float
    sim_cells: int
    xorder_N: tuple[int, ...]
    xorder_tau0: tuple[float | None, ...]
    ki_values: tuple[float, ...]
    kp_values: tuple[float, ...]
    omega0_values: tuple[float, ...]
    bode_points: int
    kpki_points: int


def resolution(quick: bool = False) -> Resolution:
    """The settings of a quick (``< 60 s``) or full (``drilltutor reproduce``) run."""
    if quick:
        return Resolution(
            quick=True, decay_tol=1e-7, alpha_orders=(0, 1, 2, 3, 6), sim_t_end=100.0,
            sim_cells=80, xorder_N=(0, 2, 5), xorder_tau0=(0.01, None),
            ki_values=(0.5, 10.0, 16.0, 20.0), kp_values=(0.0, 1e-3, 2.1e-3),
            omega0_values=(2.0, 5.0, 20.0), bode_points=400, kpki_points=3,
        )
    return Resolution(
        quick=False, decay_tol=1e-8, alpha_orders=(0, 1, 2, 3, 4, 5, 6), sim_t_end=200.0,
        sim_cells=80, xorder_N=tuple(range(8)), xorder_tau0=(0.005, 0.01, 0.015, None),
        ki_values=(0.5, 1.0, 2.0, 4.0, 6.0, 8.0, 10.0, 12.0, 14.0, 16.0, 18.0, 20.0, 24.0,
                   32.0, 64.0),
        kp_values=tuple(float(v) for v in np.linspace(0.0, 2.1e-3, 8)),
        omega0_values=(2.0, 3.0, 5.0, 7.5, 10.0, 15.0, 20.0), bode_points=2000,
        kpki_points=12,
    )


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
        "variation of X_bound over Omega0, (max - min) / min (tau0 = 0.0153, N = 5)", "%"),
    "fig:bodeModels/resonance_LPM": Claim(
        "around sqrt(k / I_b)",
        "resonance of H_LPM (u1 -> Phi_b) against sqrt(k / I_b) of tab:lumpedMassModel",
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
    "eq:alphamax/mu_max": ("maximum decay rate mu_max of eq:alphamax (kp = 1e-3)", "1/s"),
    "sec:kp/kp_bound": ("largest kp robust to small delays (sec:kp)", ""),
    "fig:smallOmega0/frequency_hz": ("stick-slip frequency at Omega0 = 5", "Hz"),
    "fig:smallOmega0/amplitude": ("stick-slip amplitude of z1 at Omega0 = 5", "rad/s"),
    "fig:stickslip/frequency_hz": ("field stick-slip frequency (0.17 Hz) vs simulated", "Hz"),
    "fig:xboundOrder/tau0_max": ("largest admissible tau0 = 2 mu_max", "1/s"),
    "fig:xboundOrder/X_bound": ("optimal X_bound (kp = 1e-3, ki = 10, Omega0 = 5)", ""),
    "fig:xboundOmega0/tau0": ("tau0 used by fig:xboundOmega0 (0.0153)", "1/s"),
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
    """Every key :func:`paper_numbers` reports: all of :data:`PRINTED` and :data:`CLAIMS`."""
    return tuple(PRINTED) + tuple(CLAIMS)


def _paper_value(key: str) -> float | str:
    if key in PRINTED:
        return float(PRINTED[key])
    return CLAIMS[key].paper


def _describe(key: str) -> tuple[str, str]:
    if key in CLAIMS:
        return CLAIMS[key].description, CLAIMS[key].unit
    return _DESCRIPTIONS.get(key, (key, ""))


# ---------------------------------------------------------------------------- agreement
def printed_digits(value: float) -> int:
    """Number of significant digits of a printed value (from its shortest repr).

    ``0.87e-3 -> 2``, ``7.73e-3 -> 3``, ``15.0 -> 2``, ``0.2 -> 1``.
    """
    value = float(value)
    if value == 0 or not math.isfinite(value):
        return 1
    mant = repr(abs(value)).lower().split("e")[0]
    if mant.endswith(".0"):
        mant = mant[:-2]
    if "." in mant:
        digits = mant.replace(".", "").lstrip("0")
    else:  # an integer: trailing zeros are not significant
        digits = mant.lstrip("0").rstrip("0")
    return max(1, len(digits))


AGREE_REL_TOL = 0.05


def agrees_to_printed(printed: float, ours: float) -> bool:
    """``True`` iff ``ours`` rounded to the printed significant digits equals the print *and*
    lies within ``AGREE_REL_TOL`` (5 %) of it.

    The second test matters for numbers printed with one digit: rounding alone would count
    0.16 as "0.2", although the two differ by 20 %.
    """
    if ours is None or not math.isfinite(float(ours)):
        return False
    d = printed_digits(printed)
    same_digits = math.isclose(float(f"{float(ours):.{d}g}"), float(printed), rel_tol=1e-9,
                               abs_tol=0.0)
    return same_digits and abs(float(ours) - float(printed)) <= AGREE_REL_TOL * abs(printed)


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
def _item_norm(res: Resolution) -> tuple[list[PaperComparison], dict]:
    from .parameters import normalize
    from .tables import normalized_table

    paper = normalize(convention="paper").as_dict()
    consistent = normalize(convention="consistent").as_dict()
    out = []
    for name in ("c_t", "c_a", "alpha1", "beta1", "alpha2", "beta2", "g", "h"):
        key = f"tab:normParameters/{name}"
        note = ""
        if name in ("g", "h"):
            note = (f"the normalisation derived from eq:topCondition under x -> x/L gives "
                    f"{name} L/(...) = {_fmt(consistent[name])} (E1)")
        out.append(_compare(key, paper[name], form="printed expressions (convention 'paper')",
                            agree_note=note,
                            notes=f"consistent convention: {_fmt(consistent[name])}"))
    return out, {"rows": normalized_table()}


def _item_limits(res: Resolution) -> tuple[list[PaperComparison], dict]:
    from .parameters import kp_delay_bound, mu_max, normalize

    p = normalize()
    mm = mu_max(p, KP)
    kb = kp_delay_bound(p)
    notes_mu, notes_kp = "", ""
    try:
        from .spectrum import chain_abscissa, damped_kp_delay_bound, true_decay_rate

        true = true_decay_rate(p, KP, KI)
        notes_mu = (f"exact spectrum of eq:problemLin: true decay rate {_fmt(true)}, "
                    f"neutral chain at Re s = {_fmt(chain_abscissa(p, KP))}; mu_max bounds "
                    f"the decay rate only for gamma_t = 0")
        notes_kp = (f"with gamma_t = {p.gamma_t:g} the small-delay bound of the damped chain "
                    f"is {_fmt(damped_kp_delay_bound(p))} (spectrum.damped_kp_delay_bound)")
    except Exception as exc:  # spectrum is supporting evidence only
        notes_mu = notes_kp = f"spectrum unavailable: {type(exc).__name__}"
    exact = math.isclose(kb, p.g, rel_tol=1e-12)
    return [
        _compare("eq:alphamax/mu_max", mm, form="eq:alphamax", notes=notes_mu),
        _compare("sec:kp/kp_bound", kb, form="Hale's condition (sec:kp)",
                 agree_note=("(|1+cg| - |1-cg|)/(2c) = g holds exactly since c g < 1"
                             if exact else ""), notes=notes_kp),
    ], {"mu_max": mm, "kp_bound": kb}


def _item_alpha(res: Resolution) -> tuple[list[PaperComparison], dict]:
    from .parameters import mu_max, normalize
    from .theorem1 import decay_rate, stability

    p = normalize()
    mm = mu_max(p, KP)
    mus: dict[str, dict[int, float]] = {"printed": {}, "rigorous": {}}
    for form in ("printed", "rigorous"):
        for N in res.alpha_orders:
            r = decay_rate(p, KP, KI, N, tol=res.decay_tol, cap="mu_max", form=form)
            mus[form][N] = r.mu if r.certified else math.nan
    above = {}
    for form in ("printed", "rigorous"):
        # the bisection is bracketed by [0, mu_max]; check the LMI just above the bracket
        if math.isclose(mus[form][max(res.alpha_orders)], mm, rel_tol=1e-9):
            above[form] = stability(p, KP, KI, max(res.alpha_orders), 1.01 * mm, form).verdict
    out = []
    for N in (0, 1, 2, 3, 6):
        key = f"tab:alpha/N={N}"
        pr, rg = mus["printed"][N], mus["rigorous"][N]
        cap = ""
        if math.isclose(pr, mm, rel_tol=1e-9):
            cap = (f" (= mu_max, the top of the bisection bracket; at 1.01 mu_max, "
                   f"N = {max(res.alpha_orders)}: {above.get('printed', 'not checked')})")
        out.append(_compare(
            key, pr, form="printed eq:thetaMu, derived matrices (E3-E5 fixed)",
            agree_note=f"bisection to {res.decay_tol:g}{cap}",
            cause="printed Corollary 1 form with the derived matrices does not reproduce it",
            notes=f"rigorous form: {_fmt(rg)}"))
        rel = (rg - pr) / pr if pr else math.nan
        if agrees_to_printed(_paper_value(key), rg):
            cause_rg = ""
        elif abs(rel) < 1e-6:
            cause_rg = "same value as the printed form: cause not established"
        else:
            repro = ", which reproduces the print" if agrees_to_printed(
                _paper_value(key), pr) else ""
            cause_rg = (f"rigorous Corollary 1 (E6) certifies {rel:+.2%} relative to the "
                        f"printed form{repro}")
        out.append(_compare(
            key, rg, form="rigorous coro:alpha (Gamma_x(mu), E6), derived matrices",
            cause=cause_rg, notes=f"printed form: {_fmt(pr)}"))
    return out, {"mus": mus, "mu_max": mm, "orders": res.alpha_orders}


def _item_small_omega0(res: Resolution) -> tuple[list[PaperComparison], dict]:
    from .simulate import simulate

    runs = {}
    for scheme in ("filippov", "paper"):
        runs[scheme] = simulate(omega0=5.0, kp=KP, ki=KI, ic="perturbed", amplitude=0.1,
                                t_end=res.sim_t_end, cells=res.sim_cells, scheme=scheme)
    st = {k: r.limit_cycle_stats() for k, r in runs.items()}

    def freq(s):
        return math.nan if s.frequency is None else s.frequency

    f_fi, f_pa = freq(st["filippov"]), freq(st["paper"])
    a_fi, a_pa = st["filippov"].z1_peak_to_peak, st["paper"].z1_peak_to_peak
    win = f"final third of a {res.sim_t_end:g} s run, {res.sim_cells} cells"
    stuck = st["filippov"].stuck_fraction
    paper_f = _paper_value("fig:smallOmega0/frequency_hz")
    paper_a = _paper_value("fig:smallOmega0/amplitude")
    pa_f_ok = agrees_to_printed(paper_f, f_pa)
    pa_a_ok = agrees_to_printed(paper_a, a_pa)
    pace = "slower" if f_fi < f_pa else "faster"
    scheme_cause_f = (
        f"with a true stick phase (bit stuck {stuck:.0%} of the time) the cycle is {pace}; "
        f"the paper's first-order scheme (sign(0) = 0) gives {_fmt(f_pa)} Hz"
        + (" and reproduces the print" if pa_f_ok else ""))
    scheme_cause_a = (
        f"true stick phase (stuck {stuck:.0%} of the time); the paper's first-order scheme "
        f"(sign(0) = 0, no stick) gives {_fmt(a_pa)}"
        + (" and reproduces the print" if pa_a_ok else ""))
    out = [
        _compare("fig:smallOmega0/frequency_hz", f_fi, form="filippov scheme (true stick)",
                 cause=scheme_cause_f,
                 agree_note=f"{_fmt(f_fi)} Hz; the paper's scheme gives {_fmt(f_pa)} Hz",
                 notes=win),
        _compare("fig:smallOmega0/frequency_hz", f_pa, form="paper scheme (first order)",
                 notes=win),
        _compare("fig:smallOmega0/amplitude", a_fi, form="filippov scheme (true stick)",
                 cause=scheme_cause_a,
                 notes=f"amplitude read as peak-to-peak of z1 (E2: wording); "
                       f"max |z1 - Omega0| = {_fmt(st['filippov'].max_dev)}; {win}"),
        _compare("fig:smallOmega0/amplitude", a_pa, form="paper scheme (first order)",
                 notes=f"peak-to-peak of z1; max |z1 - Omega0| = {_fmt(st['paper'].max_dev)}"),
        _claim("fig:stickslip/frequency_hz", f_fi,
               f"field measurement, not computable: simulated {_fmt(f_fi)} Hz (filippov) and "
               f"{_fmt(f_pa)} Hz (paper scheme) beside the measured "
               f"{_fmt(_paper_value('fig:stickslip/frequency_hz'))} Hz",
               form="field data vs filippov simulation", notes=win),
    ]
    return out, {"runs": runs, "stats": {k: v.as_dict() for k, v in st.items()}}


def _bound(omega0: float = 5.0, **kw):
    from .practical import practical_bound

    opts = dict(form="printed", which_eps="printed", tau0_search="paper")
    opts.update(kw)
    return practical_bound(None, opts.pop("kp", KP), opts.pop("ki", KI), opts.pop("N", 5),
                           omega0, **opts)


def _item_xbound_order(res: Resolution) -> tuple[list[PaperComparison], dict]:
    from .parameters import mu_max, normalize
    from .practical import xbound_order_data

    tau_max = 2.0 * mu_max(normalize(), KP)
    paper_b = _bound(tau0_search="paper")
    opt_b = _bound(tau0_search="optimal")
    rig = _bound(form="rigorous", which_eps="eps1", sectors="stick", tau0_search="optimal")
    curves = xbound_order_data(res.xorder_N, res.xorder_tau0, progress=False)
    best = min((float(np.min(c.x_bound)) for c in curves.values()), default=math.inf)
    pv = _paper_value("fig:xboundOrder/X_bound")
    common = (f"rigorous form (E7) with eps_1 (E8) and stick-valid sectors: "
              f"{_fmt(rig.X_bound)} (bounds ||X~||_H)")
    out = [
        _compare("fig:xboundOrder/tau0_max", tau_max, form="2 mu_max (eq:alphamax)"),
        _compare("fig:xboundOrder/X_bound", paper_b.X_bound,
                 form="printed eq:LMIpractical, eps_P, paper tau0 steps 1-3, N = 5",
                 cause=f"the print is {paper_b.X_bound / pv:.3g} x smaller than what the "
                       f"paper's own procedure gives here; cause not established",
                 notes=f"tau0 = {_fmt(paper_b.tau0)}; verdict {paper_b.verdict}; "
                       f"eps_P bounds |z1~| only (E8)"),
        _compare("fig:xboundOrder/X_bound", best,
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
    return out, {"curves": curves, "paper_bound": paper_b, "optimal_bound": opt_b,
                 "rigorous_bound": rig}


def _item_energy(res: Resolution) -> tuple[list[PaperComparison], dict]:
    from .practical import attractor
    from .simulate import simulate

    runs = {scheme: simulate(omega0=5.0, kp=KP, ki=KI, ic="energy", t_end=res.sim_t_end,
                             cells=res.sim_cells, scheme=scheme)
            for scheme in ("filippov", "paper")}
    att = {k: attractor(r) for k, r in runs.items()}
    bounds = {
        "paper (printed form, eps_P)": _bound(),
        "rigorous, eps_1, stick sectors": _bound(form="rigorous", which_eps="eps1",
                                                 sectors="stick", tau0_search="optimal"),
    }
    xb = bounds["paper (printed form, eps_P)"].X_bound
    xr = bounds["rigorous, eps_1, stick sectors"].X_bound
    fi, pa = att["filippov"], att["paper"]
    out = []
    for scheme, a in (("filippov", fi), ("paper", pa)):
        form = "filippov scheme (true stick)" if scheme == "filippov" else "paper scheme"
        other = pa if scheme == "filippov" else fi
        out.append(_compare(
            "fig:energy/max_abs_z1_minus_omega0", a["max_z1"], form=form,
            cause=f"neither scheme reproduces it (other scheme: {_fmt(other['max_z1'])}); "
                  f"cause not established",
            notes="final third of the run, IC of fig:energyLin"))
    out.append(_compare(
        "fig:energy/max_abs_z1_over_X_bound", fi["max_z1"] / xb,
        form="filippov max|z1 - Omega0| / X_bound (printed form, eps_P)",
        cause=f"follows from X_bound = {_fmt(xb)} (fig:xboundOrder differs)"))
    err = 100.0 * (xb - fi["max_H"]) / xb
    out.append(_compare(
        "fig:energy/error_percent", err,
        form="100 (X_bound - max ||X~||_H) / X_bound, filippov, printed X_bound",
        cause=f"follows from X_bound = {_fmt(xb)}; with the valid rigorous bound "
              f"{_fmt(xr)}: {100 * (xr - fi['max_H']) / xr:.3g} %",
        notes=f"max ||X~||_H = {_fmt(fi['max_H'])} (filippov), {_fmt(pa['max_H'])} (paper "
              f"scheme); the paper does not define the error precisely (E2)"))
    return out, {"runs": runs, "bounds": bounds, "attractor": att}


def _item_best_ki(res: Resolution) -> tuple[list[PaperComparison], dict]:
    from .practical import bound_curve

    curve = bound_curve("ki", list(res.ki_values), kp=KP, N=5, omega0=5.0, progress=False,
                        form="printed", which_eps="printed", tau0_search="paper")
    x = dict(zip(curve.values, curve.x_bound.tolist(), strict=True))
    feas = [v for v, b in zip(curve.values, curve.bounds, strict=True) if b.verdict == "feasible"]
    kmax = max(feas) if feas else math.nan
    tested = max(curve.values)
    open_end = feas and kmax == tested
    lo, hi, verdict_hi = _ki_limit_fixed_tau0(curve.values, 0.5 if res.quick else 0.05)
    out = [
        _compare("fig:bestKi/X_bound_at_ki=0.5", x.get(0.5, math.nan),
                 form="printed form, eps_P, paper tau0 steps, N = 5"),
        _compare("fig:bestKi/X_bound_at_ki=16", x.get(16.0, math.nan),
                 form="printed form, eps_P, paper tau0 steps, N = 5"),
        _compare("fig:bestKi/ki_feasible_max", kmax,
                 form=f"largest feasible ki on the grid {list(curve.values)}",
                 cause=("verified-feasible at every tested ki (the largest, "
                        f"{tested:g}, included): no limit found; cause not established")
                 if open_end else "cause not established",
                 notes="verdicts: " + ", ".join(f"{v:g}:{b.verdict}" for v, b in
                                                zip(curve.values, curve.bounds, strict=True))),
        _compare("fig:bestKi/ki_feasible_max", lo,
                 form="largest feasible ki with tau0 fixed at 0.0153 (fig:xboundOmega0's "
                      "value), bisection",
                 cause=(f"certificates stop between ki = {lo:.3g} and {hi:.3g} (verdict there: "
                        f"{verdict_hi}), near the printed limit; the tau0 search removes it"
                        if hi is not None else "feasible on the whole grid"),
                 notes=f"bracket [{lo:.4g}, {hi if hi is None else f'{hi:.4g}'}]"),
    ]
    return out, {"curve": curve}


def _ki_limit_fixed_tau0(values: Sequence[float], tol: float,
                         tau0: float = 0.0153) -> tuple[float, float | None, str]:
    """Largest ki (scan of ``values``, then bisection to ``tol``) for which Theorem 2 with
    ``tau0`` fixed is verified feasible; returns ``(lo, hi, verdict at hi)``."""
    def verdict(ki: float) -> str:
        return _bound(ki=ki, tau0=tau0).verdict

    grid = sorted(values)
    lo, hi, v_hi = math.nan, None, ""
    for ki in grid:
        v = verdict(ki)
        if v != "feasible":
            hi, v_hi = ki, v
            break
        lo = ki
    if hi is None or not math.isfinite(lo):
        return lo, hi, v_hi
    while hi - lo > tol:
        mid = 0.5 * (lo + hi)
        v = verdict(mid)
        if v == "feasible":
            lo = mid
        else:
            hi, v_hi = mid, v
    return lo, hi, v_hi


def _item_best_kp(res: Resolution) -> tuple[list[PaperComparison], dict]:
    from .practical import bound_curve

    curve = bound_curve("kp", list(res.kp_values), ki=KI, N=5, omega0=5.0, progress=False,
                        form="printed", which_eps="printed", tau0_search="paper")
    xb = curve.x_bound
    i = int(np.argmin(xb))
    kp_min = curve.values[i] if math.isfinite(xb[i]) else math.nan
    lo, hi = min(curve.values), max(curve.values)
    near_zero = math.isfinite(kp_min) and kp_min <= lo + 0.1 * (hi - lo)
    reason = ("agrees: minimum at the lower end of the range" if near_zero else
              f"differs: X_bound = {_fmt(xb[0])} at kp = {curve.values[0]:g} and "
              f"{_fmt(xb[-1])} at kp = {curve.values[-1]:g}, minimum at kp = {kp_min:g}; "
              f"cause not established")
    return [_claim("fig:bestKp/argmin_kp", kp_min, reason, agrees=near_zero,
                   form="printed form, eps_P, paper tau0 steps, N = 5",
                   notes="tau0 per kp: " + ", ".join(f"{t:.3g}" for t in curve.tau0))], \
        {"curve": curve}


def _item_xbound_omega0(res: Resolution) -> tuple[list[PaperComparison], dict]:
    from .practical import bound_curve

    curve = bound_curve("omega0", list(res.omega0_values), kp=KP, ki=KI, N=5, progress=False,
                        form="printed", which_eps="printed", tau0=0.0153)
    xb = curve.x_bound
    fin = xb[np.isfinite(xb)]
    if fin.size < 2:
        return [_claim("fig:xboundOmega0/variation_percent", None,
                       "fewer than two feasible points: cannot compare")], {"curve": curve}
    var = 100.0 * (fin.max() - fin.min()) / fin.min()
    small = var < 20.0
    reason = (f"consistent: X_bound varies by {var:.3g} % over Omega0 in "
              f"[{min(curve.values):g}, {max(curve.values):g}]" if small else
              f"X_bound varies by {var:.3g} % over the range: more than 'no important "
              f"variation'")
    return [_claim("fig:xboundOmega0/variation_percent", var, reason, agrees=small,
                   form="printed form, eps_P, tau0 = 0.0153, N = 5",
                   notes="X_bound: " + ", ".join(f"{v:g}:{_fmt(b)}" for v, b in
                                                 zip(curve.values, xb, strict=True)))], \
        {"curve": curve}


def _lpm_response(w: np.ndarray) -> np.ndarray:
    """H_LPM(j w) from eq:lumpedMassModel with T = 0 (u1 -> Phi_b), closed form."""
    from .parameters import LumpedParameters

    q = LumpedParameters()
    s = 1j * w
    top = q.I_r * s**2 + (q.lambda_r + q.d_r) * s + q.k
    bot = q.I_b * s**2 + (q.lambda_b + q.d_b) * s + q.k
    return (q.lambda_b * s + q.k) / (top * bot - (q.lambda_r * s + q.k) * (q.lambda_b * s + q.k))


def _dpm_response(w: np.ndarray, convention: str = "consistent") -> np.ndarray:
    """H_DPM(j w) (u1 -> Phi(L)) of eq:torsion + eq:topTorsion + eq:bottomTorsion, T = 0.

    With ``phi = a cosh(lam x) + b sinh(lam x) / lam``, ``lam^2 = s (s + gamma_t) / c^2``,
    the top condition ``b = g s a - u_scale u1`` and the bottom one
    ``s^2 phi(1) = -alpha1 phi_x(1)`` give ``phi(1) = alpha1 u_scale u1 / Delta_0(s)`` with
    ``Delta_0 = alpha1 (lam^2 Sh + g s C) + s^2 (C + g s Sh)`` (``C = cosh lam``,
    ``Sh = sinh(lam) / lam``; ``cosh^2 - lam^2 Sh^2 = 1`` cancels the numerator): the
    open-loop (``kp = ki = 0``, ``c_b = 0``) form of the characteristic function of
    :mod:`drilltutor.spectrum`.  ``convention="consistent"`` (default) keeps ``u1`` in
    N m (E1); ``"paper"`` uses the printed ``g_tilde`` and ``u1_tilde``.
    """
    from .parameters import normalize

    p = normalize(convention=convention)
    s = 1j * np.asarray(w, dtype=float)
    lam = np.sqrt(s * (s + p.gamma_t)) / p.c
    C, Sh = np.cosh(lam), np.sinh(lam) / lam
    delta0 = p.alpha1 * (lam**2 * Sh + p.g * s * C) + s**2 * (C + p.g * s * Sh)
    return p.alpha1 * p.u_scale / delta0


def _peak(f: Callable[[np.ndarray], np.ndarray], w: np.ndarray, w_lo: float) -> float:
    """Frequency of the first local maximum of the velocity response ``|f(w)| w`` above
    ``w_lo`` (both models contain an integrator), located on the grid ``w`` and refined by
    a bounded scalar search between the neighbouring grid points."""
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


def _item_bode(res: Resolution) -> tuple[list[PaperComparison], dict]:
    from .parameters import LumpedParameters

    q = LumpedParameters()
    ref = math.sqrt(q.k / q.I_b)
    w = np.logspace(-2, 2, res.bode_points)
    H_lpm, H_dpm = _lpm_response(w), _dpm_response(w, "consistent")
    H_dpm_paper = _dpm_response(w, "paper")
    H: dict[str, np.ndarray] = {"DPM": H_dpm, "DPM (printed normalisation)": H_dpm_paper,
                                "LPM": H_lpm}
    cross = _cross_check_models(w, H)
    w_l = _peak(_lpm_response, w, 0.05)
    w_d = _peak(lambda x: _dpm_response(x, "consistent"), w, 0.05)
    w_dp = _peak(lambda x: _dpm_response(x, "paper"), w, 0.05)
    out = []
    for key, wp, name in (("fig:bodeModels/resonance_LPM", w_l, "LPM"),
                          ("fig:bodeModels/resonance_DPM", w_d, "DPM")):
        ratio = wp / ref
        ok = 0.5 <= ratio <= 2.0
        extra = ""
        if name == "DPM":
            extra = (f"; with the printed normalisation (E1) the peak moves to {_fmt(w_dp)} "
                     f"rad/s = {w_dp / ref:.3g} x")
        out.append(_claim(
            key, wp,
            (f"{'consistent' if ok else 'differs'}: peak of |H_{name}(jw)| w at "
             f"{_fmt(wp)} rad/s = {ratio:.3g} x sqrt(k/I_b) = {_fmt(ref)}{extra}"),
            agrees=ok, form="closed-form transfer function, peak of the velocity response "
                             "|s H(s)|" + (" (DPM: consistent normalisation, E1)"
                                           if name == "DPM" else ""),
            notes=f"log grid of {res.bode_points} points on [0.01, 100] rad/s"
                  + (f"; printed normalisation: {_fmt(w_dp)} rad/s" if name == "DPM" else "")
                  + f"; {cross}"))
    return out, {"w": w, "H": H, "sqrt_k_over_Ib": ref}


def _cross_check_models(w: np.ndarray, H: dict[str, np.ndarray]) -> str:
    """Compare the closed forms above with :mod:`drilltutor.frequency` / :mod:`lumped`
    (a second derivation) when they are available; adds ``H_LPM2`` to ``H``."""
    try:
        from .frequency import H_DPM
        from .lumped import H_LPM, H_LPM2
        from .parameters import normalize

        s = 1j * w
        theirs = {"DPM": H_DPM(s, normalize(convention="consistent")),
                  "DPM (printed normalisation)": H_DPM(s, normalize(convention="paper")),
                  "LPM": H_LPM(s)}
        diff = max(float(np.max(np.abs(H[k] - v) / np.abs(v))) for k, v in theirs.items())
        lpm2 = np.asarray(H_LPM2(s), dtype=complex)
        if np.all(np.isfinite(lpm2)) and np.all(lpm2 != 0):
            H["LPM2 (two dominant poles)"] = lpm2
        return f"cross-checked with drilltutor.frequency / lumped: max rel. diff {diff:.1e}"
    except Exception as exc:  # the second derivation is optional evidence
        return f"no cross-check (drilltutor.frequency unavailable: {type(exc).__name__})"


def _item_energy_lin(res: Resolution) -> tuple[list[PaperComparison], dict]:
    from .parameters import mu_max, normalize
    from .simulate import simulate

    p = normalize()
    r = simulate(p, omega0=5.0, kp=KP, ki=KI, ic="energy", t_end=res.sim_t_end,
                 cells=res.sim_cells, linear=True)
    t, e = np.asarray(r.t), np.asarray(r.energy)
    sel = (t >= 0.1 * t[-1]) & (e > 0)
    slope = float(np.polyfit(t[sel], np.log(e[sel]), 1)[0])
    observed = -0.5 * slope  # ||X~||_H ~ exp(-mu t)
    mm = mu_max(p, KP)
    notes = ""
    try:
        from .spectrum import true_decay_rate

        true = true_decay_rate(p, KP, KI)
        notes = f"exact spectrum: true decay rate {_fmt(true)}"
    except Exception as exc:  # supporting evidence only
        notes = f"spectrum unavailable: {type(exc).__name__}"
    ratio = observed / mm
    reason = (f"differs: the simulated energy decays at {_fmt(observed)} = {ratio:.3g} x the "
              f"best certified rate mu_max = {_fmt(mm)}; the exponential bound is far from "
              f"tight" if ratio > 2 else
              f"consistent: observed {_fmt(observed)} vs certified {_fmt(mm)}")
    return [_claim("fig:energyLin/observed_decay_rate", observed, reason, agrees=ratio <= 2,
                   form=f"least-squares slope of log ||X~||_H^2 / 2 over t >= "
                        f"{0.1 * t[-1]:g} s (linear system, filippov scheme)",
                   notes=notes)], {"run": r}


def _item_kpki(res: Resolution) -> tuple[list[PaperComparison], dict]:
    from .parameters import mu_max, normalize
    from .spectrum import true_decay_rate
    from .theorem1 import stability_map

    p = normalize()
    kps = np.linspace(0.0, 0.05, res.kpki_points)
    kis = np.logspace(-1, 2.5, res.kpki_points)
    maps = {form: stability_map(p, kps, kis, 5, mu="mu_max", mu_fraction=0.99, form=form,
                                progress=False) for form in ("printed", "rigorous")}
    true_ok = np.array([[true_decay_rate(p, kp, ki) >= 0.99 * mu_max(p, kp) for ki in kis]
                        for kp in kps])

    def ki_max(ok_row):
        return float(kis[ok_row].max()) if ok_row.any() else 0.0

    fe = maps["printed"].feasible
    tops = [ki_max(fe[i]) for i in range(kps.size)]
    shrinks = all(b <= a for a, b in zip(tops, tops[1:], strict=False)) and tops[-1] < tops[0]
    ratio = tops[0] / tops[-1] if tops[-1] > 0 else math.inf
    reason = (f"{'consistent' if shrinks else 'differs'}: largest certified ki goes from "
              f"{tops[0]:.3g} at kp = 0 to {tops[-1]:.3g} at kp = {kps[-1]:g}"
              + ("" if shrinks else " (not monotone)"))
    notes = "largest certified ki per kp: " + ", ".join(
        f"{kp:.3g}:{t:.3g}" for kp, t in zip(kps, tops, strict=True))
    return [_claim("fig:kpki/ki_range_shrink", ratio, reason, agrees=shrinks,
                   form="Corollary 1 printed form, N = 5, mu = 0.99 mu_max(kp), "
                        f"{res.kpki_points} x {res.kpki_points} grid", notes=notes)], \
        {"kps": kps, "kis": kis, "maps": maps, "true_ok": true_ok}


_Item = Callable[[Resolution], tuple[list[PaperComparison], dict]]

#: name -> (function, keys it reports); the order is the report's order.
ITEMS: dict[str, tuple[_Item, tuple[str, ...]]] = {
    "tab:normParameters": (_item_norm, tuple(k for k in PRINTED
                                             if k.startswith("tab:normParameters/"))),
    "eq:alphamax+sec:kp": (_item_limits, ("eq:alphamax/mu_max", "sec:kp/kp_bound")),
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
        raise ValueError(f"unknown item {name!r}; choose from {tuple(ITEMS)}")
    func = ITEMS[name][0]
    t0 = time.perf_counter()
    try:
        comps, data = func(resolution(quick))
        return ItemResult(name, tuple(comps), data, time.perf_counter() - t0)
    except Exception as exc:  # recorded, never silent
        tb = traceback.format_exc(limit=3)
        return ItemResult(name, _error_entries(name, exc), {"traceback": tb},
                          time.perf_counter() - t0, f"{type(exc).__name__}: {exc}")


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
    """
    from tqdm.auto import tqdm

    names = list(ITEMS) if names is None else list(names)
    for n in names:
        if n not in ITEMS:
            raise ValueError(f"unknown item {n!r}; choose from {tuple(ITEMS)}")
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

    ``summary`` counts rows that ``agree``/``differ`` (numbers at the printed digits, claims
    in words by the stated criterion), ``undecided`` ones, ``claims`` (rows whose paper value
    is a statement in words) and ``errors``.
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
