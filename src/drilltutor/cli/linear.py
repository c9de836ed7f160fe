"""``drilltutor stability | decay-rate``: Theorem 1 and Corollary 1 of the paper.

No cvxpy at import: the LMI modules load it on the first solve.
"""

from __future__ import annotations

import argparse

from ..operating import Gains
from ._common import add_gains, add_order, params_of, real_flag

FORMS = ("rigorous", "printed")  # the choices of drilltutor.lmi.FORMS (checked by the tests)

#: The warning row printed when the gain is above the small-delay bound.
DELAY_WARNING = ("the certificate holds only for the delay-free model: kp is above the "
                 "small-delay bound g~ (the paper's Section IV-C)")


def _params(args: argparse.Namespace):
    return params_of(args)


def _warning_rows(delay_robust: bool) -> list[list[str]]:
    return [] if delay_robust else [["warning", DELAY_WARNING]]


def _stability(args: argparse.Namespace) -> dict:
    from .. import theorem1 as t1

    cert = t1.stability(args.N, Gains(args.kp, args.ki), mu=args.mu, form=args.form,
                        params=_params(args))
    out = cert.as_dict()
    table = [["quantity", "value"], ["verdict", cert.verdict], ["status", cert.status],
             ["form", cert.form], ["N", cert.N], ["mu", cert.mu], ["margin t", cert.t]]
    table += [[f"margin {k}", v] for k, v in cert.margins.items()]
    table += [["delay_robust", cert.delay_robust]] + _warning_rows(cert.delay_robust)
    out["_table"] = table
    return out


def _cap(value: str | None) -> float | str | None:
    if value is None or value == "mu_max":
        return value
    try:
        x = float(value)
    except ValueError:
        x = float("nan")
    if not 0.0 < x <= 100.0 or x < 1e-12:
        raise ValueError(f"--cap must be 'mu_max' or a number in (0, 100] of magnitude >= "
                         f"1e-12, got {value!r}")
    return x


def _decay_rate(args: argparse.Namespace) -> dict:
    from .. import theorem1 as t1
    from ..parameters import mu_max

    params = _params(args)
    r = t1.decay_rate(args.N, Gains(args.kp, args.ki), tol=args.tol, cap=_cap(args.cap),
                      form=args.form, params=params)
    mm = mu_max(Gains(kp=args.kp), params=params)
    return {
        "mu": r.mu, "bracket": list(r.bracket), "iterations": r.iterations,
        "certified": r.certified, "form": r.form, "N": r.N, "kp": args.kp, "ki": args.ki,
        "mu_max": mm, "verdict_at_mu": r.certificate.verdict, "delay_robust": r.delay_robust,
        "_table": [["quantity", "value"], ["mu (certified)", r.mu],
                   ["bracket", list(r.bracket)], ["iterations", r.iterations],
                   ["form", r.form], ["N", r.N], ["mu_max (Eq. (23))", mm],
                   ["delay_robust", r.delay_robust]] + _warning_rows(r.delay_robust),
    }


def _common(p: argparse.ArgumentParser) -> None:
    add_gains(p)
    add_order(p)
    p.add_argument("--form", choices=FORMS, default="rigorous",
                   help="Corollary 1 as derived (rigorous, the default: a proof) or as "
                        "printed in the paper's Eq. (21)")


def register(sub: argparse._SubParsersAction) -> None:
    """Add the ``stability`` and ``decay-rate`` subcommands.

    Parameters
    ----------
    sub : argparse._SubParsersAction
        Subparsers of the ``drilltutor`` parser that receive the linear-loop subcommands.
    """
    p = sub.add_parser("stability", help="Theorem 1 / Corollary 1 LMI with verified margins")
    _common(p)
    p.add_argument("--mu",
                   type=real_flag("--mu"), default=0.0, help="decay rate to certify (default 0)")
    p.set_defaults(func=_stability)
    p = sub.add_parser("decay-rate", help="largest decay rate certified by Corollary 1")
    _common(p)
    p.add_argument("--cap", default=None, help="'mu_max' or a number: bisect on [0, cap]")
    p.add_argument("--tol", type=real_flag("--tol"), default=1e-7, help="bisection tolerance")
    p.set_defaults(func=_decay_rate)
