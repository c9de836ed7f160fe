"""``drilltutor hopf``: the critical reference speed where the equilibrium loses stability."""

from __future__ import annotations

import argparse

from ..operating import Gains
from ._common import add_gains, params_of


def _hopf(args: argparse.Namespace) -> dict:
    from ..hopf import critical_omega0
    r = critical_omega0(Gains(args.kp, args.ki), params=params_of(args))
    out = r.as_dict()
    del out["scan"]
    out["_table"] = [["quantity", "value"], ["status", r.status],
                     ["Omega0* [rad/s]", r.omega0_critical], ["frequency [Hz]", r.frequency_hz],
                     ["bracket (unstable, stable)", list(r.bracket)],
                     ["friction slope at Omega0*", r.slope_critical]]
    return out


def register(sub: argparse._SubParsersAction) -> None:
    """Add the ``hopf`` subcommand.

    Parameters
    ----------
    sub : argparse._SubParsersAction
        Subparsers of the ``drilltutor`` parser; ``hopf`` is added to them.
    """
    p = sub.add_parser("hopf", help="critical speed Omega0* where the rightmost pair crosses "
                       "the imaginary axis (linearisation with the friction slope)")
    add_gains(p)
    p.set_defaults(func=_hopf)
