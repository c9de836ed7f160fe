"""The numbers the paper prints, kept in one place as labelled reference values.

Nothing in the library computes with these: they exist only to be shown *beside* the values
drilltutor computes (the paper-vs-drilltutor page, ``drilltutor reproduce``'s numbers.json
and the tests that compare).  Keys name the paper's labels.
"""

from __future__ import annotations

import math
from types import MappingProxyType

from .errors import ParameterKeyError

__all__ = ["PRINTED", "LABELS", "ref", "printed_digits", "agrees_to_printed", "AGREE_REL_TOL"]

PRINTED = MappingProxyType(
    {
        # tab:normParameters
        "tab:normParameters/c_t": 1.57,
        "tab:normParameters/c_a": 2.5,
        "tab:normParameters/alpha1": 5.3,
        "tab:normParameters/beta1": 8.75,
        "tab:normParameters/alpha2": 1.12e-2,
        "tab:normParameters/beta2": 2.5e-5,
        "tab:normParameters/g": 2.1e-3,
        "tab:normParameters/h": 2.86e-7,
        # eq:alphamax and sec:kp (kp = 1e-3, ki = 10)
        "eq:alphamax/mu_max": 7.73e-3,
        "sec:kp/kp_bound": 2.1e-3,
        # tab:alpha: certified decay rate mu(N) (kp = 1e-3, ki = 10)
        "tab:alpha/N=0": 0.87e-3,
        "tab:alpha/N=1": 4.24e-3,
        "tab:alpha/N=2": 7.31e-3,
        "tab:alpha/N=3": 7.59e-3,
        "tab:alpha/N=6": 7.73e-3,
        # fig:smallOmega0 (Omega0 = 5): stick-slip frequency [Hz] and amplitude [rad/s]
        "fig:smallOmega0/frequency_hz": 0.2,
        "fig:smallOmega0/amplitude": 15.0,
        # fig:stickslip (field data, not computable): 0.17 Hz, 10 to 25 rad/s
        "fig:stickslip/frequency_hz": 0.17,
        # sec. 6.2: tau0 maximum and X_bound (Omega0 = 5, kp = 1e-3, ki = 10)
        "fig:xboundOrder/tau0_max": 0.0155,
        "fig:xboundOrder/X_bound": 28.0,
        "fig:xboundOmega0/tau0": 0.0153,
        # fig:energy: (X_bound - max attractor) / X_bound "around 53 %", max|z1 - Omega0|
        "fig:energy/error_percent": 53.0,
        "fig:energy/max_abs_z1_minus_omega0": 11.7,
        "fig:energy/max_abs_z1_over_X_bound": 0.4,
        # fig:bestKi: X_bound from 25 to 43 for ki in [0.5, 16], infeasible beyond
        "fig:bestKi/X_bound_at_ki=0.5": 25.0,
        "fig:bestKi/X_bound_at_ki=16": 43.0,
        "fig:bestKi/ki_feasible_max": 16.0,
    }
)


#: The paper's LaTeX labels and the numbers under which the paper prints them (IEEEtran
#: numbering: equations (n), sub-equations (na), Tables in roman numerals, Fig. n with
#: sub-figures a, b, c).  Prose, figure titles, legends and CLI help say "the paper's Eq. (23)"
#: or "Table IV" via :func:`ref`, never the label itself.
LABELS = MappingProxyType(
    {
        "sec:model": "Section II",
        "fig:drilling": "Fig. 1",
        "eq:lumpedMassModel": "Eq. (1)",
        "fig:stickslip": "Fig. 2",
        "eq:torque": "Eq. (2)",
        "fig:torque": "Fig. 3",
        "tab:lumpedMassModel": "Table I",
        "eq:distributed": "Eq. (3)",
        "eq:torsion": "Eq. (3a)",
        "eq:axial": "Eq. (3b)",
        "eq:waves": "Eq. (3)",
        "tab:parameters": "Table II",
        "eq:topCondition": "Eq. (4)",
        "eq:topTorsion": "Eq. (4a)",
        "eq:topAxial": "Eq. (4b)",
        "eq:bottomCondition": "Eq. (5)",
        "eq:bottomTorsion": "Eq. (5a)",
        "eq:bottomAxial": "Eq. (5b)",
        "eq:bottom": "Eq. (5)",
        "fig:bodeModels": "Fig. 4",
        "eq:problem": "Eq. (6)",
        "eq:problem2": "Eq. (7)",
        "tab:normParameters": "Table III",
        "eq:torqueLin": "Eq. (8)",
        "eq:controller": "Eq. (9)",
        "eq:problemLin": "Eq. (10)",
        "def:stabExpo": "Definition 2",
        "lem:equilibirum": "Lemma 1",
        "theo:StabLin": "Theorem 1",
        "eq:LMI": "Eq. (11)",
        "eq:extraCondition": "Eq. (12)",
        "eq:defTheo": "Eq. (13)",
        "rem:hierarchy": "Remark 2",
        "lemma:epsilon": "Lemma 2",
        "eq:epsilon": "Eq. (14)",
        "eq:chi": "Eq. (15)",
        "eq:lyap": "Eq. (16)",
        "eq:epsilon1": "Eq. (17)",
        "eq:chi_t": "Eq. (18)",
        "eq:VNdotLinear": "Eq. (20)",
        "coro:alpha": "Corollary 1",
        "eq:thetaMu": "Eq. (21)",
        "eq:VNapprox": "Eq. (22)",
        "eq:alphamax": "Eq. (23)",
        "sec:kp": "Section IV-C",
        "eq:practical": "Eq. (24)",
        "eq:problemNonLin": "Eq. (25)",
        "lem:sectorsConditions": "Lemma 3",
        "eq:sectorsConditions": "Eq. (26)",
        "theo:practical": "Theorem 2",
        "eq:LMIpractical": "Eq. (27)",
        "eq:lyapDot": "Eq. (28)",
        "eq:LMI1": "Eq. (29)",
        "coro:practical": "Corollary 2",
        "eq:extendedLMI": "Eq. (30)",
        "tab:alpha": "Table IV",
        "fig:energyLin": "Fig. 5",
        "fig:kpki": "Fig. 6",
        "fig:bassinSimu": "Fig. 7a",
        "fig:highOmega0": "Fig. 7b",
        "fig:smallOmega0": "Fig. 7c",
        "fig:numericalSimulations": "Fig. 7",
        "fig:xboundOrder": "Fig. 8",
        "fig:xboundOmega0": "Fig. 9",
        "fig:energy": "Fig. 10",
        "fig:bestKi": "Fig. 11a",
        "fig:bestKp": "Fig. 11b",
        "sec:bessel": "Appendix A",
        "lemma:bessel": "Lemma 4",
        "eq:bessel": "Eq. (31)",
        "lem:Chi_k": "Lemma 5",
        "eq:deriv": "Eq. (32)",
    }
)


def ref(label: str) -> str:
    """The paper's printed name of one of its LaTeX labels.

    ``ref("eq:alphamax") == "Eq. (23)"``.

    Parameters
    ----------
    label
        One of the paper's LaTeX labels (a key of :data:`LABELS`).

    Returns
    -------
    str
        For example ``"Eq. (23)"``, ``"Table IV"``, ``"Theorem 2"``, ``"Fig. 7c"``.
    """
    try:
        return LABELS[label]
    except KeyError:
        raise ParameterKeyError(f"unknown paper label {label!r}") from None


def printed_digits(value: float) -> int:
    """Number of significant digits of a printed value (from its shortest repr).

    ``0.87e-3 -> 2``, ``7.73e-3 -> 3``, ``15.0 -> 2``, ``0.2 -> 1``.

    Parameters
    ----------
    value
        A value of :data:`PRINTED`.

    Returns
    -------
    int
        Its significant digits (at least 1).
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


#: Largest relative difference still called agreement (see :func:`agrees_to_printed`).
AGREE_REL_TOL = 0.05


def agrees_to_printed(printed: float, ours: float | None) -> bool:
    """Whether a computed value agrees with a printed one at the printed digits.

    ``True`` iff ``ours`` rounded to the printed significant digits equals the print *and*
    lies within :data:`AGREE_REL_TOL` (5 %) of it.  The second test matters for numbers
    printed with one digit: rounding alone would count 0.16 as "0.2", although the two
    differ by 20 %.

    Parameters
    ----------
    printed
        The printed value.
    ours
        The computed value (``None`` or non-finite: no agreement).

    Returns
    -------
    bool
        Agreement.
    """
    if ours is None or not math.isfinite(float(ours)):
        return False
    d = printed_digits(printed)
    same_digits = math.isclose(float(f"{float(ours):.{d}g}"), float(printed), rel_tol=1e-9,
                               abs_tol=0.0)
    return same_digits and abs(float(ours) - float(printed)) <= AGREE_REL_TOL * abs(printed)
