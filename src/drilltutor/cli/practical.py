"""``drilltutor bound``: X_bound of Theorem 2 (theo:practical) for one PI controller."""

from __future__ import annotations

import argparse

from ..practical import EPS_CHOICES, FORMS, SECTOR_SETS, TAU0_SEARCHES, practical_bound

PAPER_X_BOUND = 28.0  # printed (fig:xboundOrder, Omega0 = 5, kp = 1e-3, ki = 10)


def _run(args: argparse.Namespace) -> dict:
    b = practical_bound(
        None, args.kp, args.ki, args.N, args.omega0, tau0=args.tau0, form=args.form,
        which_eps=args.which_eps, sectors=args.sectors, tau0_search=args.search,
        t_min=args.t_min, t_max=args.t_max,
    )
    out = {
        "X_bound": b.X_bound,
        "bounds": "|z1~|" if b.which_eps == "printed" else "||X~||_H",
        "x_bound_z1": b.x_bound_z1,
        "x_bound_H": b.x_bound_H,
        "tau0": b.tau0,
        "tau0_search": b.tau0_search,
        "verdict": b.verdict,
        "solver_status": b.status,
        "eps_P": b.eps_P,
        "eps_1": b.eps_1,
        "margins": b.margins,
        "N": b.N, "kp": b.kp, "ki": b.ki, "omega0": b.omega0,
        "form": b.form, "which_eps": b.which_eps, "sectors": b.sectors,
        "t_min": b.t_min, "t_max": b.t_max, "v_max": b.v_max, "n_solves": b.n_solves,
        "paper_says_X_bound": PAPER_X_BOUND,
    }
    return out


def register(sub: argparse._SubParsersAction) -> None:
    """Add the ``bound`` subcommand."""
    p = sub.add_parser("bound", help="practical-stability bound X_bound (Theorem 2)")
    p.add_argument("--N", type=int, default=5, help="projection order (default 5)")
    p.add_argument("--omega0", type=float, default=5.0, help="reference speed [rad/s]")
    p.add_argument("--kp", type=float, default=1e-3, help="proportional gain (default 1e-3)")
    p.add_argument("--ki", type=float, default=10.0, help="integral gain (default 10)")
    p.add_argument("--tau0", type=float, default=None,
                   help="fixed tau0 (default: searched over (0, 2 mu_max))")
    p.add_argument("--form", choices=FORMS, default="printed",
                   help="printed eq:LMIpractical or the rigorous V' <= -tau0 (V - Vmax) form")
    p.add_argument("--which-eps", dest="which_eps", choices=EPS_CHOICES, default="printed",
                   help="printed: step 4's eps_P (bounds |z1~|); eps1: eq:epsilon1 (||X~||_H)")
    p.add_argument("--sectors", choices=SECTOR_SETS, default="paper",
                   help="paper: lem:sectorsConditions; stick: valid during stick phases")
    p.add_argument("--search", choices=TAU0_SEARCHES, default="optimal",
                   help="tau0 search: paper (2 mu_max 0.99^k) or optimal (Brent)")
    p.add_argument("--t-min", dest="t_min", type=float, default=None, help="T_min [N m]")
    p.add_argument("--t-max", dest="t_max", type=float, default=None, help="T_max [N m]")
    p.set_defaults(func=_run)
