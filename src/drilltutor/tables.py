"""Parameter tables of the paper rendered from the library (face layer).

Each function returns rows (first row = header) so the book renders them as Markdown and
the CLI as text; no value is typed here except the printed column kept for comparison.
"""

from __future__ import annotations

from dataclasses import asdict

from .parameters import (
    FrictionParameters,
    LumpedParameters,
    PhysicalParameters,
    normalize,
)

__all__ = ["lumped_table", "physical_table", "friction_table", "normalized_table", "markdown"]

_LUMPED_MEANING = {
    "I_r": ("Rotary table and drive inertia", "kg m^2"),
    "I_b": ("Bit and drill-string inertia", "kg m^2"),
    "k": ("Drill-string stiffness", "N m / rad"),
    "lambda_r": ("Coupled damping at top", "N m s / rad"),
    "lambda_b": ("Coupled damping at bottom", "N m s / rad"),
    "d_r": ("Rotary table damping", "N m s / rad"),
    "d_b": ("Bit damping", "N m s / rad"),
}
_FRICTION_MEANING = {
    "c_b": ("Bottom damping constant", "N m s / rad"),
    "T_sb": ("Static / friction torque", "N m"),
    "mu_cb": ("Coulomb friction coefficient", "-"),
    "mu_sb": ("Static friction coefficient", "-"),
    "gamma_b": ("Velocity decrease rate", "s / rad"),
}
_PHYSICAL_MEANING = {
    "L": ("Pipe length", "m"),
    "G": ("Shear modulus", "N / m^2"),
    "E": ("Young modulus", "N / m^2"),
    "Gamma": ("Drill-string cross-section", "m^2"),
    "J": ("Second moment of inertia", "m^4"),
    "I_B": ("Bottom-hole lumped inertia", "kg m^2"),
    "M_B": ("Bottom-hole mass", "kg"),
    "rho": ("Density", "kg / m^3"),
    "g": ("Angular momentum (top damping)", "N m s / rad"),
    "h": ("Viscous friction coefficient", "kg / s"),
    "gamma_a": ("Distributed axial damping", "1 / s"),
    "gamma_t": ("Distributed angle damping", "1 / s"),
    "delta": ("Weight-on-bit coefficient", "1 / m"),
}
# printed tab:normParameters (kept only to show the comparison column)
PRINTED_NORMALIZED = {
    "c_t": 1.57, "c_a": 2.5, "alpha1": 5.3, "beta1": 8.75, "alpha2": 1.12e-2,
    "beta2": 2.5e-5, "g": 2.1e-3, "h": 2.86e-7,
}
_NORM_EXPR = {
    "c_t": r"$c_t L^{-1}$", "c_a": r"$c_a L^{-1}$", "alpha1": r"$GJ / (L I_B)$",
    "beta1": r"$E\Gamma / (L M_B)$", "alpha2": r"$I_B^{-1}$", "beta2": r"$\delta / M_B$",
    "g": r"$g / (GJ)$ (paper), $g L/(GJ)$ (consistent)",
    "h": r"$h / (E\Gamma)$ (paper), $h L/(E\Gamma)$ (consistent)",
}


def lumped_table(p: LumpedParameters | None = None) -> list[list[object]]:
    """tab:lumpedMassModel (top half)."""
    p = p or LumpedParameters()
    rows: list[list[object]] = [["symbol", "meaning", "value", "unit"]]
    for key, value in asdict(p).items():
        meaning, unit = _LUMPED_MEANING[key]
        rows.append([key, meaning, value, unit])
    return rows


def friction_table(p: FrictionParameters | None = None) -> list[list[object]]:
    """tab:lumpedMassModel (bottom half: the friction law eq:torque)."""
    p = p or FrictionParameters()
    rows: list[list[object]] = [["symbol", "meaning", "value", "unit"]]
    for key, value in asdict(p).items():
        meaning, unit = _FRICTION_MEANING[key]
        rows.append([key, meaning, value, unit])
    return rows


def physical_table(p: PhysicalParameters | None = None) -> list[list[object]]:
    """tab:parameters."""
    p = p or PhysicalParameters()
    rows: list[list[object]] = [["symbol", "meaning", "value", "unit"]]
    for key, value in asdict(p).items():
        if key == "friction":
            continue
        meaning, unit = _PHYSICAL_MEANING[key]
        rows.append([key, meaning, value, unit])
    return rows


def normalized_table(p: PhysicalParameters | None = None) -> list[list[object]]:
    """tab:normParameters computed in both conventions, beside the printed value."""
    paper = normalize(p, "paper").as_dict()
    consistent = normalize(p, "consistent").as_dict()
    rows: list[list[object]] = [["parameter", "expression", "printed", "paper", "consistent"]]
    for key, printed in PRINTED_NORMALIZED.items():
        rows.append([key, _NORM_EXPR[key], printed, paper[key], consistent[key]])
    return rows


def _fmt(v: object) -> str:
    if isinstance(v, float):
        return f"{v:.4g}"
    return str(v)


def markdown(rows: list[list[object]]) -> str:
    """Rows as a Markdown table (floats to 4 significant digits)."""
    head, *body = rows
    lines = ["| " + " | ".join(map(str, head)) + " |", "|" + "---|" * len(head)]
    lines += ["| " + " | ".join(_fmt(v) for v in row) + " |" for row in body]
    return "\n".join(lines)
