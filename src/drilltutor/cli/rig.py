"""``drilltutor rig``: the commented rig-file template, the shipped rigs, or one rig checked."""

from __future__ import annotations

import argparse


def _rig(args: argparse.Namespace) -> dict:
    from ..rig import load_rig, shipped_rigs, template

    if args.template:
        return {"template": template(), "_text": template()}
    if args.rig is None:
        names = list(shipped_rigs())
        return {"shipped": names, "_table": [["shipped rig", "title"]] + [
            [n, load_rig(n).title] for n in names]}
    r = load_rig(args.rig)
    out = r.as_dict()
    rows = [["quantity", "value"], ["name", r.name], ["title", r.title], ["source", r.source]]
    rows += [[f"physical.{k}", v] for k, v in out["physical"].items()]
    rows += [[f"friction.{k}", v] for k, v in out["friction"].items()]
    rows += [["kp (normalised)", r.point.kp], ["ki (normalised)", r.point.ki],
             ["kp [N m s/rad]", r.kp_si], ["ki [N m/rad]", r.ki_si],
             ["default set point [rad/s]", r.point.omega0],
             ["set points [rad/s]", list(r.set_points())]]
    rows += [["assumption", a] for a in r.assumptions]
    out["_table"] = rows
    return out


def register(sub: argparse._SubParsersAction) -> None:
    """Add the ``rig`` subcommand.

    Parameters
    ----------
    sub : argparse._SubParsersAction
        Subparsers of the ``drilltutor`` parser; ``rig`` is added to them.
    """
    p = sub.add_parser("rig", help="print the commented rig-file template (--template), list "
                       "the shipped rigs, or check and show one rig file")
    p.add_argument("rig", nargs="?", default=None,
                   help="a rig file (.toml) or a shipped rig's name")
    p.add_argument("--template", action="store_true",
                   help="print a commented rig file (the paper's string) and exit")
    p.set_defaults(func=_rig)
