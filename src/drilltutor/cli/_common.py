"""Shared output layer of the command line: readable tables or plain JSON."""

from __future__ import annotations

import argparse
import json
import math
from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np

from ..parameters import CONVENTIONS
from ..validate import KI_MAX, KP_MAX, RATE_MAX

__all__ = ["ignore_further_ctrl_c",
           "format_float", "to_jsonable", "render_table", "emit", "add_gains", "add_convention",
           "add_order", "real_flag", "FLAG_RANGES", "add_rig", "resolve_rig"]

#: Smallest nonzero magnitude a real flag accepts: below it a value is rounding noise (and a
#: subnormal such as 1e-320 overflows on its first division).
TINY = 1e-12

#: The allowed range ``(lo, hi, lo_open)`` of every real-valued flag, checked when the
#: command line is parsed (before any import or work): a value outside is refused with one
#: line naming the flag, whatever its magnitude (1e308, -1e308, inf, nan, 1e-320).
FLAG_RANGES: dict[str, tuple[float, float, bool]] = {
    "--kp": (0.0, KP_MAX, False),         # normalised proportional gain
    "--ki": (-KI_MAX, KI_MAX, False),     # normalised integral gain (sign allowed)
    "--omega0": (0.0, 100.0, False),      # set point [rad/s]
    "--amplitude": (-1e4, 1e4, False),    # A of the perturbed initial data
    "--t-end": (0.0, 1e7, True),          # horizon [s]
    "--dt": (0.0, 1.0, True),             # time step [s]
    "--mu": (0.0, RATE_MAX, False),       # decay rate [1/s]
    "--tol": (TINY, 1.0, False),          # bisection tolerance
    "--tau0": (0.0, 100.0, True),         # fixed tau0 of Theorem 2
    "--t-min": (-1e9, 1e9, False),        # T_min [N m]
    "--t-max": (-1e9, 1e9, False),        # T_max [N m]
    "--im-max": (0.0, 1e4, True),         # imaginary-part window of the spectrum
    "--kp-max": (0.0, KP_MAX, True),      # largest kp of a map
    "--ki-max": (0.0, KI_MAX, True),      # largest |ki| of a map
}


def real_flag(flag: str, *, nonzero: bool = False):
    """The argparse ``type`` of a real-valued flag: a float within ``FLAG_RANGES[flag]``.

    Parameters
    ----------
    flag : str
        The flag, e.g. ``"--kp"`` (its range is :data:`FLAG_RANGES`'s).
    nonzero : bool
        Refuse 0 as well (a gain whose zero has no equilibrium).

    Returns
    -------
    callable
        ``str -> float``, raising ``argparse.ArgumentTypeError`` with one line that names
        the allowed range (argparse prefixes the flag).
    """
    lo, hi, lo_open = FLAG_RANGES[flag]

    def parse(text: str) -> float:
        rng = f"{'(' if lo_open else '['}{lo:g}, {hi:g}]"
        rule = f"a number in {rng}"
        if nonzero or (lo_open and lo == 0.0):
            rule += f" of magnitude >= {TINY:g}"
        elif lo <= 0.0 <= hi:
            rule += f", 0 or of magnitude >= {TINY:g}"
        try:
            x = float(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"must be {rule}, got {text!r}") from None
        bad = (not math.isfinite(x) or x > hi or x < lo or (lo_open and x == lo)
               or (x != 0.0 and abs(x) < TINY) or (nonzero and x == 0.0))
        if bad:
            raise argparse.ArgumentTypeError(f"must be {rule}, got {text}")
        return x

    parse.__name__ = flag.lstrip("-").replace("-", "_")  # argparse names it on a failure
    return parse


# The options several subcommands share, registered in one place so that their names,
# defaults (the paper's operating point) and help read the same everywhere.
def add_gains(p: argparse.ArgumentParser, *, convention: bool = True,
              ki_nonzero: bool = True) -> None:
    """Register ``--kp`` and ``--ki`` (and ``--convention`` unless ``convention=False``)
    and ``--rig``: their defaults are the paper's gains, or the rig's with ``--rig``."""
    p.add_argument("--kp", type=real_flag("--kp"), default=None,
                   help="proportional gain (default 1e-3, or the rig's)")
    p.add_argument("--ki", type=real_flag("--ki", nonzero=ki_nonzero), default=None,
                   help="integral gain (default 10, or the rig's)")
    if convention:
        add_convention(p)
    add_rig(p)


def add_convention(p: argparse.ArgumentParser) -> None:
    """Register ``--convention`` (the normalisation of the paper's Table III)."""
    p.add_argument("--convention", choices=CONVENTIONS, default=None,
                   help="normalisation of Table III (default paper; a rig names its own)")


def add_rig(p: argparse.ArgumentParser) -> None:
    """Register ``--rig RIG``: the physical parameters (and default gains and set point) of a
    rig file or a shipped rig instead of the paper's string."""
    if any("--rig" in a.option_strings for a in p._actions):
        return
    p.add_argument("--rig", default=None, metavar="RIG",
                   help="use this rig's parameters, gains and set point (a .toml file or a "
                        "shipped rig's name, see 'drilltutor rig')")


#: The paper's operating point: the defaults of ``--kp``, ``--ki``, ``--omega0``.
PAPER_DEFAULTS = {"kp": 1e-3, "ki": 10.0, "omega0": 5.0}


def resolve_rig(args: argparse.Namespace) -> None:
    """Fill the defaults ``--rig`` changes and set ``args.params`` (normalised parameters).

    Without ``--rig``: the paper's string in ``--convention`` (default ``paper``) and the
    paper's gains and set point where a flag was not given.  With ``--rig``: the rig's
    parameters, convention, gains and set point (a given flag still wins; ``--convention``
    is refused: the rig names its own).

    Parameters
    ----------
    args : argparse.Namespace
        Parsed arguments; changed in place.
    """
    if not hasattr(args, "rig"):
        return  # a command without --rig (analyze takes rigs as its arguments)
    rig = args.rig
    if rig is not None:
        from ..rig import load_rig

        if getattr(args, "convention", None) is not None:
            raise ValueError("--convention cannot be combined with --rig (the rig file "
                             "names its own convention)")
        r = load_rig(rig)
        args.params = r.params
        args.convention = r.convention
        defaults = {"kp": r.point.kp, "ki": r.point.ki, "omega0": r.point.omega0}
    else:
        if hasattr(args, "convention") and args.convention is None:
            args.convention = "paper"
        args.params = None  # the paper's (built where needed: normalize() is cheap)
        defaults = PAPER_DEFAULTS
    for key, value in defaults.items():
        if hasattr(args, key) and getattr(args, key) is None:
            setattr(args, key, value)


def params_of(args: argparse.Namespace):
    """The normalised parameters a command runs with (``--rig``'s or the paper's).

    Parameters
    ----------
    args : argparse.Namespace
        Arguments after :func:`resolve_rig`.

    Returns
    -------
    NormalizedParameters
    """
    if getattr(args, "params", None) is not None:
        return args.params
    from ..parameters import normalize

    return normalize(convention=getattr(args, "convention", None) or "paper")


def add_order(p: argparse.ArgumentParser) -> None:
    """Register ``--N``, the Legendre projection order."""
    p.add_argument("--N", type=int, default=5, help="projection order (default 5)")


def format_float(x: float, digits: int = 6) -> str:
    """Compact human formatting of a float (``inf``/``nan`` spelled out)."""
    if isinstance(x, (bool, np.bool_)):
        return str(bool(x))
    x = float(x)
    if math.isnan(x):
        return "nan"
    if math.isinf(x):
        return "inf" if x > 0 else "-inf"
    return f"{x:.{digits}g}"


def to_jsonable(obj: Any) -> Any:
    """Convert numpy scalars/arrays and tuples to plain JSON types (floats, lists, str)."""
    if isinstance(obj, Mapping):
        return {str(k): to_jsonable(v) for k, v in obj.items() if not str(k).startswith("_")}
    if isinstance(obj, (np.bool_, bool)):
        return bool(obj)
    if isinstance(obj, (np.integer, int)):
        return int(obj)
    if isinstance(obj, (np.floating, float)):
        x = float(obj)
        return x if math.isfinite(x) else None
    if isinstance(obj, np.ndarray):
        return to_jsonable(obj.tolist())
    if isinstance(obj, (list, tuple)):
        return [to_jsonable(v) for v in obj]
    if obj is None or isinstance(obj, str):
        return obj
    return str(obj)


def _cell(v: Any) -> str:
    if isinstance(v, (float, np.floating)):
        return format_float(v)
    if isinstance(v, (list, tuple, np.ndarray)):
        return "[" + ", ".join(_cell(u) for u in v) + "]"
    return str(v)


def render_table(rows: Sequence[Sequence[Any]]) -> str:
    """Render rows (first row = header) as an aligned plain-text table."""
    cells = [[_cell(v) for v in row] for row in rows]
    width = max(len(r) for r in cells)
    cells = [r + [""] * (width - len(r)) for r in cells]
    widths = [max(len(r[i]) for r in cells) for i in range(width)]
    lines = []
    for n, r in enumerate(cells):
        lines.append("  ".join(c.ljust(w) for c, w in zip(r, widths, strict=True)).rstrip())
        if n == 0:
            lines.append("  ".join("-" * w for w in widths))
    return "\n".join(lines)


def _default_rows(result: Mapping[str, Any]) -> list[list[Any]]:
    rows: list[list[Any]] = [["quantity", "value"]]
    for key, value in result.items():
        if str(key).startswith("_"):
            continue
        if isinstance(value, Mapping):
            for k2, v2 in value.items():
                rows.append([f"{key}.{k2}", v2])
        else:
            rows.append([key, value])
    return rows


def emit(result: Mapping[str, Any], as_json: bool) -> str:
    """Text for a subcommand's result: JSON (``--json``) or a table."""
    if as_json:
        return json.dumps(to_jsonable(result), indent=2)
    if "_text" in result:  # a subcommand whose readable output is a text (rig --template)
        return str(result["_text"]).rstrip("\n")
    tables = result.get("_table")
    if tables is None:
        return render_table(_default_rows(result))
    if tables and isinstance(tables[0][0], Sequence) and not isinstance(tables[0][0], str):
        return "\n\n".join(render_table(t) for t in tables)
    return render_table(tables)


def ignore_further_ctrl_c() -> None:
    """Once a run is interrupted, a further Ctrl-C no longer interrupts its ending.

    The handler that caught the first ``KeyboardInterrupt`` still has to remove partial files,
    end pool workers and print its line; a second SIGINT landing there would raise again out of
    the unwinding and end the process by the signal (exit -2) instead of with 130.  Only in the
    ``drilltutor`` command's own process: a caller of :func:`drilltutor.cli.main` (a test, a
    script) keeps its Ctrl-C.

    Returns
    -------
    None
    """
    import signal
    import threading

    from .._startup import launched_as_cli

    if launched_as_cli() and threading.current_thread() is threading.main_thread():
        signal.signal(signal.SIGINT, signal.SIG_IGN)
