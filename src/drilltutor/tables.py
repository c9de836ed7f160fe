"""Parameter tables of the paper rendered from the library (face layer).

Each ``*_table`` function returns rows (first row = header); :func:`table` renders rows as a
real HTML table (cells escaped, so a ``|`` in a cell never breaks it; ``$...$`` in a cell is
typeset by MathJax) and as plain text.  No value is typed here: the printed column of the
normalised table reads :data:`drilltutor.paper.PRINTED`.
"""

from __future__ import annotations

import html
import math
import re
from collections.abc import Mapping, Sequence
from dataclasses import asdict, dataclass
from types import MappingProxyType

from .errors import ParameterError
from .paper import PRINTED
from .parameters import (
    FrictionParameters,
    LumpedParameters,
    PhysicalParameters,
    normalize,
)

__all__ = [
    "lumped_table",
    "physical_table",
    "friction_table",
    "normalized_table",
    "notation_rows",
    "Table",
    "table",
    "SYMBOLS",
    "typeset",
]

_LUMPED_MEANING = {
    "I_r": ("Rotary table and drive inertia", "kg m²"),
    "I_b": ("Bit and drill-string inertia", "kg m²"),
    "k": ("Drill-string stiffness", "N m/rad"),
    "lambda_r": ("Coupled damping at top", "N m s/rad"),
    "lambda_b": ("Coupled damping at bottom", "N m s/rad"),
    "d_r": ("Rotary table damping", "N m s/rad"),
    "d_b": ("Bit damping", "N m s/rad"),
}
_FRICTION_MEANING = {
    "c_b": ("Bottom damping constant", "N m s/rad"),
    "T_sb": ("Static / friction torque", "N m"),
    "mu_cb": ("Coulomb friction coefficient", "-"),
    "mu_sb": ("Static friction coefficient", "-"),
    "gamma_b": ("Velocity decrease rate", "s/rad"),
}
_PHYSICAL_MEANING = {
    "L": ("Pipe length", "m"),
    "G": ("Shear modulus", "N/m²"),
    "E": ("Young modulus", "N/m²"),
    "Gamma": ("Drill-string cross-section", "m²"),
    "J": ("Second moment of inertia", "m⁴"),
    "I_B": ("Bottom-hole lumped inertia", "kg m²"),
    "M_B": ("Bottom-hole mass", "kg"),
    "rho": ("Density", "kg/m³"),
    "g": ("Angular momentum (top damping)", "N m s/rad"),
    "h": ("Viscous friction coefficient", "kg/s"),
    "gamma_a": ("Distributed axial damping", "1/s"),
    "gamma_t": ("Distributed angle damping", "1/s"),
    "delta": ("Weight-on-bit coefficient", "1/m"),
}
_NORM_KEYS = ("c_t", "c_a", "alpha1", "beta1", "alpha2", "beta2", "g", "h")
#: The paper's printed normalised values (its Table III), read from drilltutor.paper.PRINTED.
PRINTED_NORMALIZED = MappingProxyType(
    {k: PRINTED[f"tab:normParameters/{k}"] for k in _NORM_KEYS}
)
_NORM_EXPR = {
    "c_t": r"$c_t L^{-1}$", "c_a": r"$c_a L^{-1}$", "alpha1": r"$GJ / (L I_B)$",
    "beta1": r"$E\Gamma / (L M_B)$", "alpha2": r"$I_B^{-1}$", "beta2": r"$\delta / M_B$",
    "g": r"$g / (GJ)$ (paper), $g L/(GJ)$ (consistent)",
    "h": r"$h / (E\Gamma)$ (paper), $h L/(E\Gamma)$ (consistent)",
}
#: TeX symbol of every parameter name used by the tables (for the notation page).
SYMBOLS = MappingProxyType({
    "I_r": r"$I_r$", "I_b": r"$I_b$", "k": r"$k$", "lambda_r": r"$\lambda_r$",
    "lambda_b": r"$\lambda_b$", "d_r": r"$d_r$", "d_b": r"$d_b$", "c_b": r"$c_b$",
    "T_sb": r"$T_{sb}$", "mu_cb": r"$\mu_{cb}$", "mu_sb": r"$\mu_{sb}$",
    "gamma_b": r"$\gamma_b$", "L": r"$L$", "G": r"$G$", "E": r"$E$", "Gamma": r"$\Gamma$",
    "J": r"$J$", "I_B": r"$I_B$", "M_B": r"$M_B$", "rho": r"$\rho$", "g": r"$g$", "h": r"$h$",
    "gamma_a": r"$\gamma_a$", "gamma_t": r"$\gamma_t$", "delta": r"$\delta$",
    "c_t": r"$\tilde c_t$", "c_a": r"$\tilde c_a$", "alpha1": r"$\tilde\alpha_1$",
    "beta1": r"$\tilde\beta_1$", "alpha2": r"$\tilde\alpha_2$", "beta2": r"$\tilde\beta_2$",
})


def lumped_table(p: LumpedParameters | None = None) -> list[list[object]]:
    """The paper's Table I, top half (the lumped model).

    Parameters
    ----------
    p : LumpedParameters or None
        The lumped parameters (``None``: the printed values).

    Returns
    -------
    list of list
        Header ``[symbol, meaning, value, unit]`` and one row per parameter.
    """
    p = p or LumpedParameters()
    rows: list[list[object]] = [["symbol", "meaning", "value", "unit"]]
    for key, value in asdict(p).items():
        meaning, unit = _LUMPED_MEANING[key]
        rows.append([key, meaning, value, unit])
    return rows


def friction_table(p: FrictionParameters | None = None) -> list[list[object]]:
    """The paper's Table I, bottom half (the friction law, the paper's Eq. (2)).

    Parameters
    ----------
    p : FrictionParameters or None
        The friction constants (``None``: the printed values).

    Returns
    -------
    list of list
        Header ``[symbol, meaning, value, unit]`` and one row per friction constant.
    """
    p = p or FrictionParameters()
    rows: list[list[object]] = [["symbol", "meaning", "value", "unit"]]
    for key, value in asdict(p).items():
        meaning, unit = _FRICTION_MEANING[key]
        rows.append([key, meaning, value, unit])
    return rows


def physical_table(p: PhysicalParameters | None = None) -> list[list[object]]:
    """The paper's Table II (physical parameters of the distributed model).

    Parameters
    ----------
    p : PhysicalParameters or None
        The distributed model's parameters (``None``: the printed values).

    Returns
    -------
    list of list
        Header ``[symbol, meaning, value, unit]`` and one row per physical parameter.
    """
    p = p or PhysicalParameters()
    rows: list[list[object]] = [["symbol", "meaning", "value", "unit"]]
    for key, value in asdict(p).items():
        if key == "friction":
            continue
        meaning, unit = _PHYSICAL_MEANING[key]
        rows.append([key, meaning, value, unit])
    return rows


def normalized_table(p: PhysicalParameters | None = None) -> list[list[object]]:
    """The paper's Table III computed in both conventions, beside the printed value.

    Parameters
    ----------
    p : PhysicalParameters or None
        Physical parameters to normalise (``None``: the printed values).

    Returns
    -------
    list of list
        Header ``[parameter, expression, printed, paper, consistent]``; the printed column
        comes from :data:`drilltutor.paper.PRINTED`.
    """
    paper = normalize(p, convention="paper").as_dict()
    consistent = normalize(p, convention="consistent").as_dict()
    rows: list[list[object]] = [["parameter", "expression", "printed", "paper", "consistent"]]
    for key, printed in PRINTED_NORMALIZED.items():
        rows.append([key, _NORM_EXPR[key], printed, paper[key], consistent[key]])
    return rows


def notation_rows(p: PhysicalParameters | None = None) -> list[list[object]]:
    """Every parameter: TeX symbol, meaning, unit, physical value, normalised value.

    The normalised value is the paper's convention (``"-"`` where the parameter is not
    normalised); all values are computed from :mod:`drilltutor.parameters`.

    Parameters
    ----------
    p : PhysicalParameters or None
        Physical parameters (``None``: the printed values).

    Returns
    -------
    list of list
        Header and one row per symbol of the book's notation page.
    """
    p = p or PhysicalParameters()
    norm = normalize(p, convention="paper").as_dict()
    rows: list[list[object]] = [["symbol", "meaning", "unit", "physical value",
                                 "normalised value (paper)"]]
    for key, value in asdict(LumpedParameters()).items():
        meaning, unit = _LUMPED_MEANING[key]
        rows.append([SYMBOLS[key], f"{meaning} (lumped model)", unit, value, "-"])
    for key, value in asdict(p.friction).items():
        meaning, unit = _FRICTION_MEANING[key]
        rows.append([SYMBOLS[key], meaning, unit, value, norm.get(key, "-")])
    for key, value in asdict(p).items():
        if key == "friction":
            continue
        meaning, unit = _PHYSICAL_MEANING[key]
        normed = norm.get(key, "-") if key in ("g", "h", "gamma_a", "gamma_t", "I_B") else "-"
        rows.append([SYMBOLS[key], meaning, unit, value, normed])
    for key in ("c_t", "c_a", "alpha1", "beta1", "alpha2", "beta2"):
        rows.append([SYMBOLS[key], "normalised: " + _NORM_EXPR[key], "-", "-", norm[key]])
    return rows


def _fmt(v: object) -> str:
    if isinstance(v, bool):
        return str(v)
    if isinstance(v, float | int) and not isinstance(v, bool):
        f = float(v)
        if not math.isfinite(f):
            return "-" if math.isnan(f) else ("inf" if f > 0 else "-inf")
        return f"{f:.4g}"
    return str(v)


_MATH = re.compile(r"(?<!\\)\$(.+?)(?<!\\)\$")


def _is_number(v: object) -> bool:
    """A number, or a string a notebook formatted from one (``f"{x:.4g}"``): right-aligned
    and never broken inside (a phone scrolls the table instead)."""
    if isinstance(v, float | int):
        return True
    if not isinstance(v, str):
        return False
    try:
        float(v.replace(",", ""))
    except ValueError:
        return False
    return True


def _cell_html(v: object) -> str:
    """Escape a cell; ``$...$`` becomes ``\\(...\\)`` so MathJax typesets it in an output."""
    text = _fmt(v)
    parts, last = [], 0
    for m in _MATH.finditer(text):
        parts.append(html.escape(text[last:m.start()]))
        parts.append(r"\(" + html.escape(m.group(1), quote=False) + r"\)")
        last = m.end()
    parts.append(html.escape(text[last:]))
    return "".join(parts)


@dataclass(frozen=True)
class Table:
    """Rows shown as an HTML table in a notebook or the book, as aligned text elsewhere.

    Attributes
    ----------
    rows : tuple of tuple
        Header row first, then the body rows (every row as long as the header).
    caption : str or None
        Shown above the table (MyST: ``$...$`` is typeset).
    label : str or None
        Target name (``tab-...``): the book numbers the table and ``{numref}`` refers to it.
    """

    rows: tuple[tuple[object, ...], ...]
    caption: str | None = None
    label: str | None = None

    def _repr_markdown_(self) -> str | None:
        """A MyST ``{table}`` directive: the book numbers and captions it (Sphinx numfig)."""
        if not self.caption:
            return None
        head, *body = self.rows

        def cell(v: object) -> str:
            # a "|" would end the cell; a line break would end the row
            return re.sub(r"(?<!\\)\|", r"\\|", " ".join(_fmt(v).split()))

        lines = [f":::{{table}} {' '.join(self.caption.split())}"]
        if self.label:
            lines.append(f":name: {self.label}")
        lines.append(":class: dt-table")
        lines.append("")
        lines.append("| " + " | ".join(cell(h) for h in head) + " |")
        lines.append("|" + "|".join("---:" if body and all(_is_number(r[j]) for r in body)
                                    else "---" for j in range(len(head))) + "|")
        lines.extend("| " + " | ".join(cell(v) for v in row) + " |" for row in body)
        lines.append(":::")
        return "\n".join(lines)

    def _repr_html_(self) -> str:
        head, *body = self.rows
        # mathjax_process: the book's MathJax typesets \(..\) only inside marked elements
        out = ['<div class="dt-table-wrap mathjax_process tex2jax_process">'
               '<table class="dt-table">']
        if self.caption:
            out.append(f"<caption>{_cell_html(self.caption)}</caption>")
        out.append("<thead><tr>" + "".join(f"<th>{_cell_html(h)}</th>" for h in head)
                   + "</tr></thead><tbody>")
        for row in body:
            cells = "".join(
                f'<td class="{"dt-num" if _is_number(v) else "dt-text"}">'
                f"{_cell_html(v)}</td>" for v in row)
            out.append(f"<tr>{cells}</tr>")
        out.append("</tbody></table></div>")
        return "".join(out)

    def __str__(self) -> str:
        text = [[_fmt(v) for v in row] for row in self.rows]
        widths = [max(len(r[j]) for r in text) for j in range(len(text[0]))]
        lines = ["  ".join(c.ljust(w) for c, w in zip(r, widths, strict=True)).rstrip()
                 for r in text]
        lines.insert(1, "  ".join("-" * w for w in widths))
        return "\n".join(([self.caption] if self.caption else []) + lines)

    def __repr__(self) -> str:
        return str(self)


def table(rows: Sequence[Sequence[object]] | Mapping[str, Sequence[object]], *,
          caption: str | None = None, label: str | None = None) -> Table:
    """A displayable table from rows (first row = header) or a ``{column: values}`` mapping.

    Floats print with 4 significant digits, non-finite values as ``-``/``inf``; pass strings
    to choose another format.  Every row must have the header's length.

    Parameters
    ----------
    rows : sequence of sequences, or mapping
        Rows with the header first, or ``{column name: values}``.
    caption : str or None
        Caption shown above the table (MyST; ``$...$`` typeset).
    label : str or None
        Target name such as ``"tab-decay"``: with a caption, the book numbers the table
        ("Table 7.2") and ``{numref}`tab-decay``` refers to it.

    Returns
    -------
    Table
        Renders as HTML in a notebook (``|`` and ``<`` escaped, ``$...$`` typeset), as a
        numbered MyST table in the book (its Markdown rendering, when it has a caption) and
        as aligned text with ``str``.
    """
    if label is not None and not re.fullmatch(r"[A-Za-z][\w-]*", str(label)):
        raise ParameterError(f"label must be a name such as 'tab-decay', got {label!r}")
    if label is not None and not caption:
        raise ParameterError("label needs a caption: the book numbers captioned tables only")
    if isinstance(rows, Mapping):
        cols = list(rows)
        n = {len(v) for v in rows.values()}
        if len(n) > 1:
            raise ParameterError("every column must have the same length")
        body = list(zip(*rows.values(), strict=True))
        data = [tuple(cols), *body]
    else:
        data = [tuple(r) for r in rows]
    if not data or not data[0]:
        raise ParameterError("rows must start with a non-empty header row")
    for k, r in enumerate(data):
        if len(r) != len(data[0]):
            raise ParameterError(f"row {k} has {len(r)} cells, the header has {len(data[0])}")
    return Table(tuple(data), caption, label)


# The library's plain-text names (CLI and JSON text keep them) and their typeset form on a page;
# longest first, so that "max |z1 - Omega0|" is one formula, not three.
_TYPESET = (
    (r"\|\|X~\|\|_H", r"\|\tilde X\|_{\mathcal H}"),
    (r"max ?\|z1 - Omega0\|", r"\max|z_1 - \Omega_0|"),
    (r"\|z1 - Omega0\|", r"|z_1 - \Omega_0|"),
    (r"\|z1~\|", r"|\tilde z_1|"),
    (r"Gamma_x\(mu\)", r"\Gamma_x(\mu)"),
    (r"\b2 mu_max\b", r"2\mu_{max}"),
    (r"\bmu_max\b", r"\mu_{max}"),
    (r"\bmu\((\d+)\)", r"\mu(\1)"),
    (r"\beps_P\b", r"\varepsilon_P"),
    (r"\beps_1\b", r"\varepsilon_1"),
    (r"\btau0\b", r"\tau_0"),
    (r"\bOmega0\*", r"\Omega_0^*"),
    (r"\bOmega0\b", r"\Omega_0"),
    (r"\bX_bound\b", r"X_{bound}"),
    (r"\bgamma_t\b", r"\gamma_t"),
    (r"\blambda_r\b", r"\lambda_r"),
    (r"\bkp\b", r"k_p"),
    (r"\bki\b", r"k_i"),
    (r"\bnu\b", r"\nu"),
    (r"\bz([12])\b", r"z_\1"),
    (r"\bN(?= = \d)", r"N"),
)
_TYPESET_RE = re.compile("|".join(f"(?:{pat})" for pat, _ in _TYPESET))
_MATH_SPAN = re.compile(r"(\$[^$]+\$)")


def _typeset_one(m: re.Match[str]) -> str:
    text = m.group(0)
    for pat, tex in _TYPESET:
        hit = re.fullmatch(pat, text)
        if hit:
            for k, group in enumerate(hit.groups(), start=1):  # TeX has backslashes: no expand()
                tex = tex.replace(f"\\{k}", group)
            return f"${tex}$"
    return text


def typeset(text: object) -> str:
    """A library text with its plain-text names typeset as inline math for a page.

    The library's result texts (reasons, methods, notes) keep plain names such as ``Omega0``,
    ``mu_max``, ``eps_P`` or ``||X~||_H`` because the command line and JSON show them; a page
    shows ``$\\Omega_0$``, ``$\\mu_{max}$``, ``$\\varepsilon_P$``,
    ``$\\|\\tilde X\\|_{\\mathcal H}$``.
    Text already inside ``$...$`` is left alone.

    Parameters
    ----------
    text : object
        The text (``str(text)`` is used).

    Returns
    -------
    str
        The text with every known name as MyST inline math.
    """
    parts = _MATH_SPAN.split(str(text))
    return "".join(p if p.startswith("$") and p.endswith("$") and len(p) > 1
                   else _TYPESET_RE.sub(_typeset_one, p) for p in parts)
