"""``drilltutor params``: the normalised parameters of the paper's Table III and friends."""

from __future__ import annotations

import argparse

from ..operating import Gains
from ._common import add_convention, add_rig, params_of, real_flag

_PRINTED_KEYS = ("c_t", "c_a", "alpha1", "beta1", "alpha2", "beta2", "g", "h")


def _run(args: argparse.Namespace) -> dict:
    # imported here, not at module level: `drilltutor --help` must not pay for them
    from .. import validate
    from ..friction import T0, T_max, T_min, static_bound
    from ..paper import PRINTED
    from ..parameters import delay_robust, kp_delay_bound, mu_max

    kp = validate.nonnegative("--kp", args.kp)
    omega0 = validate.finite("--omega0", args.omega0)
    params = params_of(args)
    values = params.as_dict()
    fr = params.friction
    derived = {
        "mu_max": mu_max(Gains(kp=kp), params=params),
        "kp_delay_bound": kp_delay_bound(params=params),
        "delay_robust": delay_robust(Gains(kp=kp), params=params),
        "T0": T0(omega0, friction=fr),
        "T_min": T_min(friction=fr),
        "T_max": T_max(friction=fr),
        "static_bound": static_bound(friction=fr),
    }
    table = [["parameter", "value", "printed (Table III)"]]
    for key in _PRINTED_KEYS:
        table.append([key, values[key], PRINTED[f"tab:normParameters/{key}"]])
    for key in ("gamma_t", "gamma_a", "c_b", "T_sb", "mu_cb", "mu_sb", "gamma_b"):
        table.append([key, values[key], ""])
    table.append([f"mu_max(kp={kp:g})", derived["mu_max"], PRINTED["eq:alphamax/mu_max"]])
    table.append(["kp_delay_bound", derived["kp_delay_bound"], PRINTED["sec:kp/kp_bound"]])
    table.append([f"delay robust at kp={kp:g}", derived["delay_robust"], ""])
    table.append([f"T0(omega0={omega0:g})", derived["T0"], ""])
    for key in ("T_min", "T_max", "static_bound"):
        table.append([key, derived[key], ""])
    return {
        "convention": args.convention,
        "kp": kp,
        "omega0": omega0,
        "normalized": {k: v for k, v in values.items() if k != "convention"},
        "derived": derived,
        "_table": table,
    }


def register(sub: argparse._SubParsersAction) -> None:
    """Add the ``params`` subcommand.

    Parameters
    ----------
    sub
        The sub-parsers of the top-level parser; ``params`` joins them.
    """
    p = sub.add_parser("params", help="normalised parameters, mu_max, kp bound, T0")
    add_convention(p)
    p.add_argument("--kp", type=real_flag("--kp"), default=None,
                   help="proportional gain >= 0 (default 1e-3, or the rig's)")
    p.add_argument("--omega0", type=real_flag("--omega0"), default=None,
                   help="reference speed for T0 [rad/s] (default 5, or the rig's)")
    add_rig(p)
    p.set_defaults(func=_run)
