"""``drilltutor stability-map``: the two-sided map (Theorem 1 certified vs exactly stable)."""

from __future__ import annotations

import argparse

from ._common import add_convention, add_order, add_rig, params_of, real_flag
from ._executor import add_executor_args, executor_from


def _stability_map(args: argparse.Namespace) -> dict:
    import numpy as np

    from .. import validate as v
    from ..region import two_sided_map

    grid = v.integer("grid", args.grid, 2, 60)
    kp_max = v.positive("kp-max", args.kp_max)
    ki_max = v.positive("ki-max", args.ki_max)
    kps = np.linspace(0.0, kp_max, grid)
    # negative ki (unstable: Delta(0) = alpha1 ki < 0) and positive ki up to ki-max
    n_neg = max(1, grid // 4)
    kis = np.concatenate([-np.geomspace(ki_max, 0.1, n_neg),
                          np.geomspace(0.1, ki_max, grid - n_neg)])
    with executor_from(args) as executor:
        m = two_sided_map(args.N, kps, kis, form=args.form, mu=args.mu, params=params_of(args),
            progress=False, executor=executor)
    out = {k: val for k, val in m.as_dict().items() if k not in ("certified", "exact")}
    out["_table"] = [["quantity", "value"], ["N", m.N], ["form", m.form], ["mu", m.mu],
                     ["cells", m.exact.size], ["exact fraction (stable)", m.exact_fraction],
                     ["certified fraction (of the exact region)", m.certified_fraction],
                     ["certified but unstable", m.certified_but_unstable]]
    return out


def register(sub: argparse._SubParsersAction) -> None:
    """Add the ``stability-map`` subcommand.

    Parameters
    ----------
    sub : argparse._SubParsersAction
        Subparsers of the ``drilltutor`` parser; ``stability-map`` is added to them.
    """
    p = sub.add_parser("stability-map", help="Theorem 1 certified region vs the exact "
                       "stability region over a kp-ki grid")
    add_order(p)
    p.add_argument("--form", choices=("rigorous", "printed"), default="rigorous")
    p.add_argument("--grid", type=int, default=8, help="grid points per axis (default 8)")
    p.add_argument("--kp-max",
                   type=real_flag("--kp-max"), default=0.05, help="largest kp (default 0.05)")
    p.add_argument("--ki-max",
                   type=real_flag("--ki-max"), default=1000.0, help="largest |ki| (default 1000)")
    p.add_argument("--mu", type=real_flag("--mu"), default=0.0,
                   help="decay rate (default 0): Corollary 1 vs exact decay rate >= mu")
    add_convention(p)
    add_rig(p)
    add_executor_args(p)
    p.set_defaults(func=_stability_map)
