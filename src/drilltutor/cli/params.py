"""``drilltutor params``: the normalised parameters of tab:normParameters and friends."""

from __future__ import annotations

import argparse

from ..friction import T0, T_max, T_min, static_bound
from ..parameters import CONVENTIONS, kp_delay_bound, mu_max, normalize

PAPER_TABLE = {  # printed tab:normParameters, for the side-by-side column only
    "c_t": 1.57, "c_a": 2.5, "alpha1": 5.3, "beta1": 8.75, "alpha2": 1.12e-2,
    "beta2": 2.5e-5, "g": 2.1e-3, "h": 2.86e-7,
}


def _run(args: argparse.Namespace) -> dict:
    params = normalize(convention=args.convention)
    values = params.as_dict()
    fr = params.friction
    derived = {
        "mu_max": mu_max(params, args.kp),
        "kp_delay_bound": kp_delay_bound(params),
        "T0": T0(args.omega0, fr),
        "T_min": T_min(fr),
        "T_max": T_max(fr),
        "static_bound": static_bound(fr),
    }
    table = [["parameter", "value", "printed (tab:normParameters)"]]
    for key in ("c_t", "c_a", "alpha1", "beta1", "alpha2", "beta2", "g", "h"):
        table.append([key, values[key], PAPER_TABLE[key]])
    for key in ("gamma_t", "gamma_a", "c_b", "T_sb", "mu_cb", "mu_sb", "gamma_b"):
        table.append([key, values[key], ""])
    table.append([f"mu_max(kp={args.kp:g})", derived["mu_max"], ""])
    table.append(["kp_delay_bound", derived["kp_delay_bound"], ""])
    table.append([f"T0(omega0={args.omega0:g})", derived["T0"], ""])
    for key in ("T_min", "T_max", "static_bound"):
        table.append([key, derived[key], ""])
    return {
        "convention": args.convention,
        "kp": args.kp,
        "omega0": args.omega0,
        "normalized": {k: v for k, v in values.items() if k != "convention"},
        "derived": derived,
        "_table": table,
    }


def register(sub: argparse._SubParsersAction) -> None:
    """Add the ``params`` subcommand."""
    p = sub.add_parser("params", help="normalised parameters, mu_max, kp bound, T0")
    p.add_argument("--convention", choices=CONVENTIONS, default="paper")
    p.add_argument("--kp", type=float, default=1e-3, help="proportional gain (default 1e-3)")
    p.add_argument("--omega0", type=float, default=5.0, help="reference speed for T0 (rad/s)")
    p.set_defaults(func=_run)
