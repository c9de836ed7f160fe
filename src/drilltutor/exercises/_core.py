"""Generic exercise checkers returning a :class:`Feedback` (face layer, numpy only)."""

from __future__ import annotations

import html
import math
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

import numpy as np

from ..errors import ParameterError

__all__ = ["Feedback", "check_number", "check_matrix", "check_certificate"]

_SIGNS = {">0": "positive definite", "<0": "negative definite",
          ">=0": "positive semidefinite", "<=0": "negative semidefinite"}


@dataclass(frozen=True)
class Feedback:
    """The verdict on one answer: ``correct`` and a one-line ``message`` saying why.

    Attributes
    ----------
    correct : bool
        Whether the answer is right.
    message : str
        One line saying why.
    """

    correct: bool
    message: str

    def __str__(self) -> str:
        return "right" + (f": {self.message}" if self.message else "") if self.correct \
            else f"not quite: {self.message}"

    def __repr__(self) -> str:
        return str(self)

    def __bool__(self) -> bool:
        return self.correct

    def _repr_html_(self) -> str:
        cls, mark = ("dt-right", "&#10003;") if self.correct else ("dt-wrong", "&#10007;")
        colour = "#1a7f37" if self.correct else "#b35900"
        return (f'<p class="dt-feedback {cls}" style="color:{colour}">{mark} '
                f"{html.escape(str(self))}</p>")


def _real(value: Any) -> float | None:
    if isinstance(value, bool | str | bytes) or value is None:
        return None
    try:
        out = float(value)
    except (TypeError, ValueError):
        return None
    if isinstance(value, complex):
        return None
    return out


def check_number(
    answer: Any,
    expected: float,
    *,
    rtol: float = 1e-2,
    atol: float = 0.0,
    name: str = "your answer",
    unit: str = "",
) -> Feedback:
    """Is ``answer`` within ``atol + rtol |expected|`` of ``expected``?

    Parameters
    ----------
    answer
        The student's number (any real number type; ``...`` means not answered yet).
    expected
        The value the library computes.
    rtol, atol
        Relative and absolute tolerance.
    name, unit
        Used in the message.

    Returns
    -------
    Feedback
        Says by how much and in which direction a wrong answer is off (a factor of 10 or a
        sign is named as such).
    """
    if answer is Ellipsis:
        return Feedback(False, f"{name} is not filled in yet (replace ... by a number)")
    x = _real(answer)
    if x is None:
        return Feedback(False, f"{name} must be a real number, got {type(answer).__name__}")
    if not math.isfinite(x):
        return Feedback(False, f"{name} is {x}, not a finite number")
    e = float(expected)
    u = f" {unit}" if unit else ""
    tol = atol + rtol * abs(e)
    if abs(x - e) <= tol:
        return Feedback(True, f"{name} = {x:.4g}{u}")
    why = f"{name} = {x:.4g}{u}, expected {e:.4g}{u} (within {tol:.2g})"
    if e != 0 and abs(x + e) <= tol:
        why += "; the sign is wrong"
    elif e != 0 and x != 0:
        ratio = x / e
        k = round(math.log10(abs(ratio)))
        if k != 0 and abs(ratio / 10.0**k - 1) <= 2 * rtol + 1e-12:
            why += f"; off by a factor 10^{k} (a unit or a scale?)"
        else:
            why += f"; {'too large' if x > e else 'too small'} by {abs(x - e) / abs(e):.1%}"
    return Feedback(False, why)


def _matrix(value: Any, name: str) -> np.ndarray | Feedback:
    if value is Ellipsis:
        return Feedback(False, f"{name} is not filled in yet")
    try:
        arr = np.asarray(value)
    except (TypeError, ValueError):
        return Feedback(False, f"{name} is not an array")
    if arr.dtype.kind not in "iuf" or arr.dtype == np.bool_:
        return Feedback(False, f"{name} must hold real numbers, got dtype {arr.dtype}")
    arr = arr.astype(float)
    if arr.ndim == 1:
        arr = arr[:, None]
    if arr.ndim != 2:
        return Feedback(False, f"{name} must be a matrix, got {arr.ndim} dimensions")
    if not np.all(np.isfinite(arr)):
        return Feedback(False, f"{name} contains non-finite entries")
    return arr


def check_matrix(
    answer: Any,
    expected: Any,
    *,
    rtol: float = 1e-6,
    atol: float = 1e-9,
    name: str = "your matrix",
) -> Feedback:
    """Same shape as ``expected`` and every entry within ``atol + rtol |expected|``?

    Parameters
    ----------
    answer
        The student's matrix (nested lists or an array).
    expected
        The right matrix.
    rtol, atol
        Relative and absolute tolerances per entry.
    name
        How the feedback names the answer.

    Returns
    -------
    Feedback
        Names the shape mismatch, or the worst entry (row, column) and its expected value;
        says so when the answer is the transpose.
    """
    a = _matrix(answer, name)
    if isinstance(a, Feedback):
        return a
    e = np.asarray(expected, dtype=float)
    e = e[:, None] if e.ndim == 1 else e
    if a.shape != e.shape:
        return Feedback(False, f"{name} has shape {a.shape}, expected {e.shape}")
    bad = np.abs(a - e) > atol + rtol * np.abs(e)
    if not bad.any():
        return Feedback(True, f"{name} matches ({a.shape[0]}x{a.shape[1]})")
    if a.shape[0] == a.shape[1] and np.allclose(a.T, e, rtol=rtol, atol=atol):
        return Feedback(False, f"{name} is the transpose of the expected matrix")
    i, j = np.unravel_index(np.argmax(np.abs(a - e) * bad), a.shape)
    return Feedback(False, f"{name}: {int(bad.sum())} entries differ, worst at row {i}, "
                           f"column {j}: {a[i, j]:.4g} instead of {e[i, j]:.4g}")


def check_certificate(
    conditions: Mapping[str, tuple[Any, str]],
    *,
    margin: float = 1e-8,
    symmetry_tol: float = 1e-8,
) -> Feedback:
    """Verify a matrix-inequality certificate by its eigenvalues (any valid one passes).

    Parameters
    ----------
    conditions
        ``{description: (matrix, sign)}`` with sign ``">0"``, ``"<0"``, ``">=0"`` or
        ``"<=0"``, e.g. ``{"P > 0": (P, ">0"), "A'P + PA < 0": (A.T @ P + P @ A, "<0")}``.
    margin
        A strict inequality needs its extreme eigenvalue beyond ``margin`` times the
        matrix's scale (a value at rounding level is inconclusive, not a pass).
    symmetry_tol
        Relative asymmetry accepted (the symmetric part is then tested).

    Returns
    -------
    Feedback
        Right when every condition holds, with the smallest margin; otherwise the first
        failing condition and its offending eigenvalue.
    """
    if not conditions:
        raise ParameterError("conditions must name at least one matrix inequality")
    margins = []
    for label, item in conditions.items():
        if not (isinstance(item, tuple) and len(item) == 2 and item[1] in _SIGNS):
            raise ParameterError(f"condition {label!r} must be (matrix, sign) with sign in "
                             f"{sorted(_SIGNS)}")
        m = _matrix(item[0], label)
        if isinstance(m, Feedback):
            return m
        sign = item[1]
        if m.shape[0] != m.shape[1]:
            return Feedback(False, f"{label}: the matrix is {m.shape[0]}x{m.shape[1]}, "
                                   "not square")
        scale = max(float(np.max(np.abs(m))), 1e-300)
        if np.max(np.abs(m - m.T)) > symmetry_tol * scale:
            return Feedback(False, f"{label}: the matrix is not symmetric")
        ev = np.linalg.eigvalsh(0.5 * (m + m.T))
        worst = float(ev.min()) if sign.startswith(">") else float(-ev.max())
        need = margin * scale if len(sign) == 2 else -margin * scale
        if worst <= need if len(sign) == 2 else worst < need:
            ext = "smallest" if sign.startswith(">") else "largest"
            val = ev.min() if sign.startswith(">") else ev.max()
            return Feedback(False, f"{label} fails: not {_SIGNS[sign]}, {ext} eigenvalue "
                                   f"{val:.3g}")
        margins.append(worst / scale)
    return Feedback(True, f"all {len(margins)} conditions hold (smallest relative margin "
                          f"{min(margins):.2g})")
