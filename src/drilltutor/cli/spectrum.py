"""``drilltutor spectrum``: the exact spectrum and its verdict (whole right half plane)."""

from __future__ import annotations

import argparse

from ..operating import Gains
from ._common import add_gains, params_of, real_flag


def _spectrum(args: argparse.Namespace) -> dict:
    import numpy as np

    from .. import spectrum as sp
    from .. import validate as v
    from ..parameters import mu_max

    count = v.integer("count", args.count, 1, 1000)
    im_max = v.in_range("im-max", args.im_max, 0.0, 1e4, lo_open=True)
    params = params_of(args)
    verdict = sp.spectral_verdict(Gains(args.kp, args.ki), params=params)
    box = sp.rightmost_roots(Gains(args.kp, args.ki), params=params, im_max=im_max)
    # roots of the proof region (any Re >= sigma, however far right) and of the display box
    found = np.concatenate([verdict.roots, box.roots])
    found = found[found.imag >= -1e-12]
    roots: list[complex] = []
    for z in found[np.argsort(-found.real, kind="stable")]:
        if all(abs(z - w) > 1e-7 * max(1.0, abs(z)) for w in roots):
            roots.append(complex(z))
    shown = [[z.real, z.imag] for z in roots[:count]]
    mm = mu_max(Gains(kp=args.kp), params=params)
    right = [verdict.rightmost.real, verdict.rightmost.imag]
    table = [["re", "im"]] + shown
    table += [["stable (proved for Re s >= 0)", verdict.stable], ["rightmost", right],
              ["true decay rate", verdict.decay_rate], ["mu_max", mm],
              ["roots with Re s >= sigma", verdict.count], ["their modulus bound", verdict.radius]]
    return {
        "kp": args.kp, "ki": args.ki, "roots": shown, "decay_rate": verdict.decay_rate,
        "chain_abscissa": verdict.chain, "mu_max": mm,
        "count_argument_principle": box.count_argument, "complete": box.complete,
        "stable": verdict.stable, "rightmost": right,
        "rhp_count": verdict.count, "rhp_sigma": verdict.sigma, "rhp_radius": verdict.radius,
        "_table": table,
    }


def register(sub: argparse._SubParsersAction) -> None:
    """Add the ``spectrum`` subcommand.

    Parameters
    ----------
    sub
        The sub-parsers of the top-level parser; ``spectrum`` joins them.
    """
    p = sub.add_parser("spectrum", help="exact spectrum: roots and a stability verdict "
                       "proved over the whole right half plane")
    add_gains(p, ki_nonzero=False)
    p.add_argument("--count", type=int, default=5, help="number of roots to print (default 5)")
    p.add_argument("--im-max", type=real_flag("--im-max"), default=120.0,
                   help="also list the roots with |Im s| <= im-max (default 120)")
    p.set_defaults(func=_spectrum)
