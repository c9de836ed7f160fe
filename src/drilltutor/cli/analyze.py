"""``drilltutor analyze RIG.toml [RIG ...]``: is my string, at my speed, with my gains, stable,
and how large is its stick-slip?

For each rig and set point: the equilibrium, the normalised parameters, ``mu_max`` and the
delay-robust ``kp`` bound, the exact spectral verdict with the rightmost roots, the critical
speed, the certified decay rate (Theorem 1), the best certified stick-slip bound and the
simulated attractor (:func:`drilltutor.analyze.analyze`; its docstring documents the JSON
keys).  ``--json`` prints ``{"analyses": [one per rig]}``; ``--report DIR`` also writes
``DIR/index.html`` (figures embedded, readable offline) and ``DIR/numbers.json``.
"""

from __future__ import annotations

import argparse
import sys

from ._common import real_flag
from ._executor import add_executor_args, executor_from


def _fmt(x, digits: int = 4) -> str:
    if x is None:
        return "-"
    if isinstance(x, bool):
        return "yes" if x else "no"
    if isinstance(x, float):
        return f"{x:.{digits}g}"
    return str(x)


def _tables(result: dict) -> list[list[list[str]]]:
    """One summary table and one set-point table per analysed rig."""
    tables = []
    for a in result["analyses"]:
        s = a["spectrum"]
        top = s["rightmost"][0] if s["rightmost"] else None
        tables.append([
            ["rig " + a["rig"]["name"], a["rig"]["title"]],
            ["kp, ki (normalised)", f"{_fmt(a['kp'])}, {_fmt(a['ki'])}"],
            ["kp [N m s/rad], ki [N m/rad]", f"{_fmt(a['kp_si'])}, {_fmt(a['ki_si'])}"],
            ["mu_max, kp delay bound", f"{_fmt(a['mu_max'])}, {_fmt(a['kp_delay_bound'])}"],
            ["delay robust", _fmt(a["delay_robust"])],
            ["linear loop stable (exact)", _fmt(s["stable"])],
            ["rightmost root", "-" if top is None else f"{top[0]:.4g} + {top[1]:.4g} i"],
            [f"Theorem 1 (N = {a['options']['N']})", a["theorem1"]["verdict"]],
            ["certified decay rate", _fmt(a["theorem1"]["decay_rate"])],
            ["critical speed Omega0* [rad/s]", _fmt(a["critical"]["omega0_critical"])],
            ["crossing frequency [Hz]", _fmt(a["critical"]["frequency_hz"])],
        ])
        rows = [["Omega0 [rad/s]", "linearised stable", "bound on ||X~||_H", "method",
                 "simulated max ||X~||_H", "cycle [Hz]", "amplitude [rad/s]", "stuck"]]
        for p in a["set_points"]:
            at = p["attractor"]
            rows.append([_fmt(p["omega0"]), _fmt(p["linearised"]["stable"]),
                         _fmt(p["bound"]["bound_H"]), p["bound"]["method"], _fmt(at["max_H"]),
                         _fmt(at["frequency_hz"]) if at["sustained"] else "none",
                         _fmt(at["amplitude"]), _fmt(at["stuck_fraction"], 2)])
        tables.append(rows)
    return tables


def _options(args: argparse.Namespace):
    from ..analyze import AnalyzeOptions

    return AnalyzeOptions(N=args.N, bound=args.bound, cells=args.cells, t_end=args.t_end,
                          ic=args.ic, count=args.count)


def _analyze(args: argparse.Namespace) -> dict:
    from ..analyze import analyze, parse_grid
    from ..rig import load_rig

    rigs = [load_rig(r) for r in args.rigs]  # every file checked before any work starts
    speeds = None if args.omega0 is None else parse_grid(args.omega0)
    opts = _options(args)
    progress = not args.no_progress and sys.stderr.isatty()
    analyses = []
    with executor_from(args) as executor:
        for rig in rigs:
            analyses.append(analyze(rig, speeds, executor=executor, options=opts,
                                    progress=progress))
    result = {"analyses": [a.as_json() for a in analyses]}
    if args.report is not None:
        from ._analyze_report import write_report

        result["report"] = write_report(args.report, analyses, result)
    result["_table"] = _tables(result)
    return result


def register(sub: argparse._SubParsersAction) -> None:
    """Add the ``analyze`` subcommand.

    Parameters
    ----------
    sub : argparse._SubParsersAction
        Subparsers of the ``drilltutor`` parser; ``analyze`` is added to them.
    """
    from ..analyze import BOUNDS

    p = sub.add_parser("analyze", help="analyse a drill string from a rig file: stability, "
                       "critical speed, certified stick-slip bound, simulated attractor")
    p.add_argument("rigs", nargs="+", metavar="RIG",
                   help="rig files (.toml) or shipped rig names (see 'drilltutor rig')")
    p.add_argument("--omega0", default=None,
                   help="set points A:B:n (n speeds from A to B rad/s) or a comma list "
                        "(default: the rig's set_point.range and count)")
    p.add_argument("--N", type=int, default=5, help="Legendre order (default 5)")
    p.add_argument("--bound", choices=BOUNDS, default="best",
                   help="best (the tightest verified bound, slow), stick (one rigorous "
                        "Theorem 2 solve) or none")
    p.add_argument("--cells", type=int, default=40, help="simulation cells (default 40)")
    p.add_argument("--t-end", dest="t_end", type=real_flag("--t-end"), default=None,
                   help="simulated horizon [s] (default: 40 periods of the slowest mode, "
                        "100..4000 s)")
    p.add_argument("--ic", choices=("rest", "perturbed", "equilibrium"), default="rest",
                   help="initial condition of the simulation (default rest: a start-up)")
    p.add_argument("--count", type=int, default=3, help="rightmost roots reported")
    p.add_argument("--report", default=None, metavar="DIR",
                   help="also write DIR/index.html (figures) and DIR/numbers.json")
    p.add_argument("--no-progress", dest="no_progress", action="store_true",
                   help="hide the progress bar (shown on stderr when it is a terminal)")
    add_executor_args(p)
    p.set_defaults(func=_analyze)
