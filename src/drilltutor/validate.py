"""One validation module: every public function checks its inputs with these helpers.

They accept every real number type (``int``, ``float``, ``numpy`` integers and floats of any
width, ``fractions.Fraction``, ...) and reject ``bool``, complex numbers, strings, NaN and
infinities with one line that names the parameter and the allowed range.  They return plain
Python ``float``/``int`` so that no numpy scalar type leaks into results.
"""

from __future__ import annotations

import math
import numbers
from collections.abc import Sequence
from typing import Any

import numpy as np

from .errors import ParameterError, ParameterTypeError

__all__ = [
    "instance",
    "real",
    "finite",
    "positive",
    "nonnegative",
    "in_range",
    "integer",
    "choice",
    "real_array",
    "finite_or_nan",
    "boolean",
    "real_tuple",
    "names",
    "KP_MAX",
    "KI_MAX",
    "RATE_MAX",
    "SLOPE_MAX",
]

#: Largest normalised proportional gain ``kp`` any function accepts (the paper's is 1e-3,
#: its delay-robust bound about 0.03): beyond it the LMI data and the spectrum's contour
#: overflow or take without end.
KP_MAX = 1e3
#: Largest ``|ki|`` (normalised integral gain; the paper's is 10).
KI_MAX = 1e8
#: Largest decay rate ``mu`` [1/s] a certificate is asked for (the paper's ``mu_max`` is
#: below 0.01; the exact decay rate of any loop here below 10).
RATE_MAX = 100.0
#: Largest ``|friction_slope|`` of a linearisation (normalised).  The friction laws here are
#: steep near rest: the paper's law gives -676 at 2 rad/s, the deep rig's -1017 (in its own
#: set-point range); the spectrum stays fast well beyond (tested at 1e5).
SLOPE_MAX = 1e5


def _type_name(value: Any) -> str:
    return type(value).__name__


def instance(name: str, value: Any, kind: type | tuple[type, ...], *,
             allow_none: bool = True) -> Any:
    """``value`` if it is an instance of ``kind`` (or ``None`` when allowed), else refused.

    Parameters
    ----------
    name
        Parameter name (for the message).
    value
        The value.
    kind
        The class (or classes) wanted.
    allow_none
        Whether ``None`` (the default of most such parameters) is accepted.

    Returns
    -------
    object
        ``value``.

    Raises
    ------
    ParameterTypeError
        One line naming the parameter, the class wanted and the one given.
    """
    if (value is None and allow_none) or isinstance(value, kind):
        return value
    kinds = kind if isinstance(kind, tuple) else (kind,)
    wanted = " or ".join(k.__name__ for k in kinds) + (" or None" if allow_none else "")
    raise ParameterTypeError(f"{name} must be {wanted}, got {_type_name(value)}")


def real(name: str, value: Any) -> float:
    """``float(value)`` for any real number (NaN and inf allowed); ``ParameterTypeError`` else.

    Parameters
    ----------
    name : str
        The parameter's name, used in the error message.
    value : Any
        The value to check: any real number type (Python or numpy); not bool, complex or str.

    Returns
    -------
    float
        ``float(value)``.

    Raises
    ------
    ParameterTypeError
        If ``value`` is not a real number.
    """
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, numbers.Real):
        if isinstance(value, numbers.Complex):
            raise ParameterTypeError(
                f"{name} must be a real number, got the complex value {value!r}"
            )
        raise ParameterTypeError(f"{name} must be a real number, got {_type_name(value)}")
    return float(value)


def finite(name: str, value: Any) -> float:
    """A finite real number, as ``float``.

    Parameters
    ----------
    name, value
        As in :func:`real`; here ``value`` must also be finite.

    Returns
    -------
    float
        ``float(value)``, finite.

    Raises
    ------
    ParameterTypeError, ParameterError
        If ``value`` is not real, or is NaN or infinite.
    """
    x = real(name, value)
    if not math.isfinite(x):
        raise ParameterError(f"{name} must be a finite real number, got {x}")
    return x


def positive(name: str, value: Any) -> float:
    """A finite real number ``> 0``.

    Parameters
    ----------
    name, value
        As in :func:`real`; ``value`` must be finite and ``> 0``.

    Returns
    -------
    float
        ``float(value)``, finite and ``> 0``.

    Raises
    ------
    ParameterTypeError, ParameterError
        If ``value`` is not real, not finite or ``<= 0``.
    """
    x = finite(name, value)
    if x <= 0:
        raise ParameterError(f"{name} must be > 0, got {x:g}")
    return x


def nonnegative(name: str, value: Any) -> float:
    """A finite real number ``>= 0``.

    Parameters
    ----------
    name, value
        As in :func:`real`; ``value`` must be finite and ``>= 0``.

    Returns
    -------
    float
        ``float(value)``, finite and ``>= 0``.

    Raises
    ------
    ParameterTypeError, ParameterError
        If ``value`` is not real, not finite or ``< 0``.
    """
    x = finite(name, value)
    if x < 0:
        raise ParameterError(f"{name} must be >= 0, got {x:g}")
    return x


def in_range(
    name: str,
    value: Any,
    lo: float = -math.inf,
    hi: float = math.inf,
    *,
    lo_open: bool = False,
    hi_open: bool = False,
) -> float:
    """A finite real number in ``[lo, hi]`` (ends open on request).

    Parameters
    ----------
    name, value
        As in :func:`real`; ``value`` must be finite and within ``[lo, hi]``.
    lo, hi : float
        The ends of the allowed interval (default: the whole real line).
    lo_open, hi_open : bool
        Exclude the lower / upper end (default: both ends included).

    Returns
    -------
    float
        ``float(value)``, finite and in the interval.

    Raises
    ------
    ParameterTypeError, ParameterError
        If ``value`` is not real, not finite or outside the interval.
    """
    x = finite(name, value)
    bad_lo = x <= lo if lo_open else x < lo
    bad_hi = x >= hi if hi_open else x > hi
    if bad_lo or bad_hi:
        left = "(" if lo_open else "["
        right = ")" if hi_open else "]"
        raise ParameterError(f"{name} must be in {left}{lo:g}, {hi:g}{right}, got {x:g}")
    return x


def integer(name: str, value: Any, lo: int | None = None, hi: int | None = None) -> int:
    """An integer (any integral type; a float with an integral value is not accepted).

    Parameters
    ----------
    name : str
        The parameter's name, used in the error message.
    value : Any
        The value to check: any integral type (Python or numpy int); not bool.
    lo, hi : int or None
        Inclusive bounds (``None``: unbounded on that side).

    Returns
    -------
    int
        ``int(value)``.

    Raises
    ------
    ParameterTypeError, ParameterError
        If ``value`` is not an integer or is outside ``[lo, hi]``.
    """
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, numbers.Integral):
        raise ParameterTypeError(f"{name} must be an integer, got {_type_name(value)} {value!r}")
    n = int(value)
    if lo is not None and n < lo:
        rng = f">= {lo}" if hi is None else f"in [{lo}, {hi}]"
        raise ParameterError(f"{name} must be an integer {rng}, got {n}")
    if hi is not None and n > hi:
        rng = f"<= {hi}" if lo is None else f"in [{lo}, {hi}]"
        raise ParameterError(f"{name} must be an integer {rng}, got {n}")
    return n


def choice(name: str, value: Any, allowed: Sequence[str]) -> str:
    """One of the ``allowed`` strings.

    Parameters
    ----------
    name : str
        The parameter's name, used in the error message.
    value : Any
        The value to check.
    allowed : sequence of str
        The accepted strings.

    Returns
    -------
    str
        ``value`` itself.

    Raises
    ------
    ParameterError
        If ``value`` is not one of ``allowed``.
    """
    if not isinstance(value, str) or value not in allowed:
        raise ParameterError(f"{name} must be one of {tuple(allowed)}, got {value!r}")
    return value


def real_array(name: str, value: Any, *, allow_nonfinite: bool = False) -> np.ndarray:
    """A float64 array; complex input is rejected (never silently truncated).

    Parameters
    ----------
    name : str
        The parameter's name, used in the error message.
    value : array_like
        Real numbers (bool, integer or float dtype).
    allow_nonfinite : bool
        Accept NaN and inf entries (default ``False``: every entry must be finite).

    Returns
    -------
    numpy.ndarray
        ``value`` as a float64 array of the same shape.

    Raises
    ------
    ParameterTypeError, ParameterError
        If the array is complex or not numeric, or has a non-finite entry when not allowed.
    """
    arr = np.asarray(value)
    if np.iscomplexobj(arr):
        raise ParameterTypeError(f"{name} must be real, got a complex array")
    if arr.dtype == object or arr.dtype.kind not in "biuf":
        raise ParameterTypeError(f"{name} must be an array of real numbers, got dtype {arr.dtype}")
    arr = arr.astype(np.float64)
    if not allow_nonfinite and not np.all(np.isfinite(arr)):
        raise ParameterError(f"{name} must be finite everywhere")
    return arr


def finite_or_nan(values: Any) -> np.ndarray:
    """The one non-finite policy of the face: ``inf`` and NaN become NaN (a gap in a plot).

    Plots and tables call this on every array they draw; matplotlib leaves a gap at NaN, so
    a missing value shows as missing and never as a spike or a silently shortened curve.

    Parameters
    ----------
    values : array_like
        Real numbers, possibly with ``inf`` or NaN entries.

    Returns
    -------
    numpy.ndarray
        A float64 copy of ``values`` with every non-finite entry replaced by NaN.
    """
    arr = np.array(values, dtype=np.float64, copy=True)
    arr[~np.isfinite(arr)] = np.nan
    return arr


def boolean(name: str, value: Any) -> bool:
    """``True`` or ``False`` (also ``numpy.bool_``); anything else refused, never its truth.

    Parameters
    ----------
    name : str
        The parameter's name, used in the error message.
    value : Any
        The value to check.

    Returns
    -------
    bool
        ``bool(value)``.

    Raises
    ------
    ParameterTypeError
        If ``value`` is not a bool.
    """
    if not isinstance(value, (bool, np.bool_)):
        raise ParameterTypeError(f"{name} must be True or False, got {_type_name(value)}")
    return bool(value)


def real_tuple(name: str, value: Any, lo: float = -math.inf, hi: float = math.inf, *,
               lo_open: bool = False, hi_open: bool = False, max_len: int = 10_000,
               allow_empty: bool = True) -> tuple[float, ...]:
    """A tuple of finite real numbers in ``[lo, hi]`` from any sequence of them.

    Parameters
    ----------
    name : str
        The parameter's name, used in the error message.
    value : sequence of real
        The numbers (a tuple, list or 1-D array; not a single number, not a string).
    lo, hi, lo_open, hi_open
        The allowed interval of each entry, as in :func:`in_range`.
    max_len : int
        Most entries allowed.
    allow_empty : bool
        Whether an empty sequence is accepted.

    Returns
    -------
    tuple of float

    Raises
    ------
    ParameterTypeError, ParameterError
        If ``value`` is not a sequence of real numbers, is too long or empty, or an entry
        lies outside the interval.
    """
    if isinstance(value, np.ndarray):
        value = value.tolist() if value.ndim == 1 else value
    if isinstance(value, (str, bytes)) or not isinstance(value, (tuple, list)):
        raise ParameterTypeError(f"{name} must be a sequence of real numbers, got "
                                 f"{_type_name(value)}")
    if len(value) > max_len or (not value and not allow_empty):
        raise ParameterError(f"{name} must have between {0 if allow_empty else 1} and "
                             f"{max_len} entries, got {len(value)}")
    return tuple(in_range(f"{name}[{i}]", v, lo, hi, lo_open=lo_open, hi_open=hi_open)
                 for i, v in enumerate(value))


def names(name: str, value: Any, allowed: Sequence[str], *,
          allow_empty: bool = False) -> tuple[str, ...]:
    """A tuple of names, each one of ``allowed``.

    Parameters
    ----------
    name : str
        The parameter's name, used in the error message.
    value : sequence of str
        The names (a tuple or list; a single string is refused, not split into letters).
    allowed : sequence of str
        The accepted names.
    allow_empty : bool
        Whether an empty sequence is accepted.

    Returns
    -------
    tuple of str

    Raises
    ------
    ParameterTypeError, ParameterError
        If ``value`` is not a sequence of strings or names an unknown one.
    """
    if isinstance(value, (str, bytes)) or not isinstance(value, (tuple, list)):
        raise ParameterTypeError(f"{name} must be a tuple of names from {tuple(allowed)}, "
                                 f"got {_type_name(value)}")
    if not value and not allow_empty:
        raise ParameterError(f"{name} must name at least one of {tuple(allowed)}")
    return tuple(choice(f"{name}[{i}]", v, allowed) for i, v in enumerate(value))
