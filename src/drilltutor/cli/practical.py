"""``drilltutor bound``: X_bound of Theorem 2 for one PI controller (and ``--best``).

No cvxpy at import: the LMI modules load it on the first solve.  The defaults are the
paper's procedure (``drilltutor.practical.PAPER``); ``--best`` asks ``drilltutor.sharp`` for
the tightest verified bound.
"""

from __future__ import annotations

import argparse

from ..operating import Gains
from ._common import add_gains, add_order, params_of, real_flag
from .linear import DELAY_WARNING

# the choices of drilltutor.practical (kept literal here so that --help needs no solver)
FORMS = ("printed", "rigorous")
EPS_CHOICES = ("printed", "eps1")
SECTOR_SETS = ("paper", "stick", "all", "split", "piecewise")
TAU0_SEARCHES = ("paper", "optimal")


def _point(args: argparse.Namespace):
    from ..operating import OperatingPoint

    return OperatingPoint(omega0=args.omega0, kp=args.kp, ki=args.ki)


def _best(args: argparse.Namespace) -> dict:
    import importlib

    try:  # through sys.modules, so that a build without the package fails cleanly here
        sharp = importlib.import_module("drilltutor.sharp")
    except ImportError:
        raise ValueError("--best needs drilltutor.sharp (the sharper bound), which is not "
                         "installed in this build") from None
    from ..parameters import delay_robust

    point = _point(args)
    params = params_of(args)
    out = dict(sharp.best_bound(args.N, point, params=params).as_dict())
    out.setdefault("delay_robust", bool(delay_robust(point, params=params)))
    if not out["delay_robust"]:
        out["_table"] = [["quantity", "value"]] + [
            [k, v] for k, v in out.items() if not str(k).startswith("_")
        ] + [["warning", DELAY_WARNING]]
    return out


#: The options of the paper's procedure, meaningless with ``--best`` (which picks its own),
#: with their defaults (``None`` in the parser, so that a given one is told from a default).
PROCEDURE_DEFAULTS = {"tau0": None, "form": "printed", "which_eps": "printed",
                      "sectors": "paper", "search": "paper", "t_min": None, "t_max": None}


def _refuse_unstable(args: argparse.Namespace) -> None:
    """Refuse, before any LMI, a PI loop whose linear part is unstable.

    With ``T = T0`` (inside every sector set) the LMI of Theorem 2 asks the linear loop of
    the paper's Eq. (10) to enter a bounded level set: no bound exists when its exact
    spectrum has a root with ``Re s >= 0``, and the search would run hundreds of solves to
    find that out.  The exact verdict takes a fraction of a second (skipped where it would
    not, ``|ki|`` beyond the contour limit).
    """
    from ..errors import DrilltutorError
    from ..spectrum import spectral_verdict

    if args.ki == 0 or args.kp < 0:
        return  # refused by the library with its own message
    try:
        v = spectral_verdict(Gains(args.kp, args.ki), params=params_of(args), locate=False)
    except DrilltutorError:
        return
    if not v.stable:
        raise ValueError(f"the PI loop kp = {args.kp:g}, ki = {args.ki:g} is unstable (its exact "
                         "spectrum has a root with Re s >= 0; see 'drilltutor spectrum'): "
                         "Theorem 2 has no bound there")


def _run(args: argparse.Namespace) -> dict:
    given = [k for k in PROCEDURE_DEFAULTS if getattr(args, k) is not None]
    if args.best and given:
        flags = ", ".join("--" + k.replace("_", "-") for k in given)
        raise ValueError(f"--best picks its own method, tau0 and form: it cannot be "
                         f"combined with {flags}")
    _refuse_unstable(args)
    if args.best:
        return _best(args)
    for k, v in PROCEDURE_DEFAULTS.items():
        if getattr(args, k) is None:
            setattr(args, k, v)
    from ..paper import PRINTED
    from ..practical import PAPER, practical_bound

    opts = PAPER.replace(tau0=args.tau0, form=args.form, which_eps=args.which_eps,
                         sectors=args.sectors, tau0_search=args.search, t_min=args.t_min,
                         t_max=args.t_max)
    b = practical_bound(args.N, _point(args), options=opts, params=params_of(args))
    out = {
        "X_bound": b.X_bound,
        "bounds": "|z1~|" if b.which_eps == "printed" else "||X~||_H",
        "x_bound_z1": b.x_bound_z1, "x_bound_H": b.x_bound_H,
        "tau0": b.tau0, "tau0_search": b.tau0_search,
        "verdict": b.verdict, "solver_status": b.status,
        "eps_P": b.eps_P, "eps_1": b.eps_1, "margins": b.margins,
        "N": b.N, "kp": b.kp, "ki": b.ki, "omega0": b.omega0,
        "form": b.form, "which_eps": b.which_eps, "sectors": b.sectors,
        "t_min": b.t_min, "t_max": b.t_max, "v_max": b.v_max, "n_solves": b.n_solves,
        "delay_robust": b.delay_robust,
        "paper_says_X_bound": PRINTED["fig:xboundOrder/X_bound"],
    }
    if not b.delay_robust:
        rows = [["quantity", "value"]]
        for k, v in out.items():
            rows += ([[f"margins.{a}", c] for a, c in v.items()] if isinstance(v, dict)
                     else [[k, v]])
        out["_table"] = rows + [["warning", DELAY_WARNING]]
    return out


def register(sub: argparse._SubParsersAction) -> None:
    """Add the ``bound`` subcommand.

    Parameters
    ----------
    sub : argparse._SubParsersAction
        Subparsers of the ``drilltutor`` parser; ``bound`` is added to them.
    """
    p = sub.add_parser("bound", help="practical-stability bound X_bound (Theorem 2)")
    add_order(p)
    p.add_argument("--omega0", type=real_flag("--omega0"), default=None,
                   help="reference speed [rad/s] (default 5, or the rig's)")
    add_gains(p, convention=False)
    p.add_argument("--tau0", type=real_flag("--tau0"), default=None,
                   help="fixed tau0 (default: searched over (0, 2 mu_max))")
    p.add_argument("--form", choices=FORMS, default=None,
                   help="printed (the paper's Eq. (27), the default: the paper's procedure) "
                        "or rigorous (V' <= -tau0 (V - Vmax): a proof)")
    p.add_argument("--which-eps", dest="which_eps", choices=EPS_CHOICES, default=None,
                   help="printed (the default): step 4's eps_P (bounds |z1~|); eps1: the "
                        "paper's Eq. (17) (bounds ||X~||_H)")
    p.add_argument("--sectors", choices=SECTOR_SETS, default=None,
                   help="paper: the paper's Lemma 3 (the default); stick: valid during stick "
                        "phases")
    p.add_argument("--search", choices=TAU0_SEARCHES, default=None,
                   help="tau0 search: paper (2 mu_max 0.99^k, the default) or optimal")
    p.add_argument("--t-min", dest="t_min",
                   type=real_flag("--t-min"), default=None, help="T_min [N m]")
    p.add_argument("--t-max", dest="t_max",
                   type=real_flag("--t-max"), default=None, help="T_max [N m]")
    p.add_argument("--best", action="store_true",
                   help="the tightest verified bound on ||X~||_H (drilltutor.sharp)")
    p.set_defaults(func=_run)
