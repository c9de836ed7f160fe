"""``drilltutor stability | decay-rate | spectrum``: Theorem 1, Corollary 1, exact spectrum."""

from __future__ import annotations

import argparse

from .. import spectrum as sp
from .. import theorem1 as t1
from ..parameters import CONVENTIONS, mu_max, normalize


def _params(args: argparse.Namespace):
    return normalize(convention=args.convention)


def _stability(args: argparse.Namespace) -> dict:
    cert = t1.stability(_params(args), args.kp, args.ki, args.N, args.mu, args.form)
    out = cert.as_dict()
    table = [["quantity", "value"], ["verdict", cert.verdict], ["status", cert.status],
             ["form", cert.form], ["N", cert.N], ["mu", cert.mu], ["margin t", cert.t]]
    table += [[f"margin {k}", v] for k, v in cert.margins.items()]
    out["_table"] = table
    return out


def _decay_rate(args: argparse.Namespace) -> dict:
    params = _params(args)
    cap = None if args.cap is None else ("mu_max" if args.cap == "mu_max" else float(args.cap))
    r = t1.decay_rate(params, args.kp, args.ki, args.N, tol=args.tol, cap=cap, form=args.form)
    mm = mu_max(params, args.kp)
    return {
        "mu": r.mu, "bracket": list(r.bracket), "iterations": r.iterations,
        "certified": r.certified, "form": r.form, "N": r.N, "kp": args.kp, "ki": args.ki,
        "mu_max": mm, "verdict_at_mu": r.certificate.verdict,
        "_table": [["quantity", "value"], ["mu (certified)", r.mu],
                   ["bracket", list(r.bracket)], ["iterations", r.iterations],
                   ["form", r.form], ["N", r.N], ["mu_max (eq:alphamax)", mm]],
    }


def _spectrum(args: argparse.Namespace) -> dict:
    if args.count < 1:
        raise ValueError(f"count must be >= 1, got {args.count}")
    params = _params(args)
    r = sp.rightmost_roots(params, args.kp, args.ki, im_max=args.im_max)
    roots = [[float(z.real), float(z.imag)] for z in r.rightmost(args.count)]
    table = [["re", "im"]] + roots
    table.append(["true decay rate", r.decay_rate])
    table.append(["mu_max", mu_max(params, args.kp)])
    return {
        "kp": args.kp, "ki": args.ki, "roots": roots, "decay_rate": r.decay_rate,
        "chain_abscissa": r.chain, "mu_max": mu_max(params, args.kp),
        "count_argument_principle": r.count_argument, "complete": r.complete,
        "_table": table,
    }


def _common(p: argparse.ArgumentParser, *, order: bool = True) -> None:
    p.add_argument("--kp", type=float, default=1e-3, help="proportional gain (default 1e-3)")
    p.add_argument("--ki", type=float, default=10.0, help="integral gain (default 10)")
    p.add_argument("--convention", choices=CONVENTIONS, default="paper")
    if order:
        p.add_argument("--N", type=int, default=5, help="projection order (default 5)")
        p.add_argument("--form", choices=t1.FORMS, default="rigorous",
                       help="Corollary 1 as derived (rigorous) or as printed (eq:thetaMu)")


def register(sub: argparse._SubParsersAction) -> None:
    """Add the ``stability``, ``decay-rate`` and ``spectrum`` subcommands."""
    p = sub.add_parser("stability", help="Theorem 1 / Corollary 1 LMI with verified margins")
    _common(p)
    p.add_argument("--mu", type=float, default=0.0, help="decay rate to certify (default 0)")
    p.set_defaults(func=_stability)
    p = sub.add_parser("decay-rate", help="largest decay rate certified by Corollary 1")
    _common(p)
    p.add_argument("--cap", default=None, help="'mu_max' or a number: bisect on [0, cap]")
    p.add_argument("--tol", type=float, default=1e-7, help="bisection tolerance")
    p.set_defaults(func=_decay_rate)
    p = sub.add_parser("spectrum", help="rightmost roots of the exact characteristic equation")
    _common(p, order=False)
    p.add_argument("--count", type=int, default=5, help="number of roots to print")
    p.add_argument("--im-max", type=float, default=120.0, help="search box |Im s| <= im-max")
    p.set_defaults(func=_spectrum)
