"""``drilltutor simulate``: run the closed loop and print its limit-cycle statistics."""

from __future__ import annotations

import argparse

from ._common import add_rig, real_flag

# the choices, spelled here so that registering the subcommand imports no model code
# (tests check they equal drilltutor.models.IC_KINDS and SCHEMES)
IC_CHOICES = ("rest", "equilibrium", "perturbed", "energy")
SCHEME_CHOICES = ("filippov", "paper")

_ROWS = (
    ("period", "period [s]"),
    ("frequency", "frequency [Hz]"),
    ("n_cycles", "cycles in window"),
    ("z1_min", "min z1 [rad/s]"),
    ("z1_max", "max z1 [rad/s]"),
    ("z1_peak_to_peak", "peak-to-peak z1 [rad/s]"),
    ("max_dev", "max |z1 - Omega0| [rad/s]"),
    ("energy_max", "max ||X - X_inf||_H^2"),
    ("energy_min", "min ||X - X_inf||_H^2"),
    ("stuck_fraction", "fraction of time stuck"),
    ("sustained", "sustained oscillation"),
)


def _scheme(args: argparse.Namespace, params):
    from ..models import Filippov, FirstOrder

    if args.scheme == "filippov":
        scheme = Filippov(cells=args.cells)
        scheme.check_dt(params, args.dt)
        return scheme
    return FirstOrder(cells=args.cells, dt=args.dt)


def _table(r, stats: dict, args: argparse.Namespace) -> list[list]:
    model = "linear loop (Eq. (10))" if args.linear else "nonlinear loop (Eq. (25))"
    table = [["quantity (last third of the run)", "value"]]
    for key, label in _ROWS:
        v = stats[key]
        table.append([label, "none" if v is None else v])
    table.append(["window [s]", f"{stats['window_start']:.4g} .. {stats['window_end']:.4g}"])
    table.append(["stick phases (whole run)", int(r.stick_intervals.shape[0])])
    table.append(["model / scheme", f"{model} / {r.scheme}"])
    table.append(["cells / dt [s]", f"{r.cells} / {r.dt:.4g}"])
    if r.diverged:
        table.append(["DIVERGED at t [s]", f"{r.diverged_at:.4g} (|z - z_inf| > 1e6 x its scale)"])
    return table


def _run(args: argparse.Namespace) -> dict:
    from ..models import Perturbed, TorsionalModel, simulate
    from ..operating import OperatingPoint
    from ._common import params_of

    params = params_of(args)
    point = OperatingPoint(args.omega0, args.kp, args.ki)
    ic = Perturbed(args.amplitude) if args.ic == "perturbed" else args.ic
    r = simulate(
        point,
        ic=ic,
        model=TorsionalModel(params, linear=args.linear),
        scheme=_scheme(args, params),
        t_end=args.t_end,
    )
    stats = r.limit_cycle_stats(1.0 / 3.0).as_dict()
    return {
        "omega0": r.omega0,
        "kp": r.kp,
        "ki": r.ki,
        "ic": args.ic,
        "amplitude": args.amplitude,
        "t_end": float(r.t[-1]),
        "cells": r.cells,
        "dt": r.dt,
        "scheme": r.scheme,
        "linear": bool(args.linear),
        "stick_phases": int(r.stick_intervals.shape[0]),
        "diverged": bool(r.diverged),
        "diverged_at": r.diverged_at,
        "stats": stats,
        "_table": _table(r, stats, args),
    }


def register(sub: argparse._SubParsersAction) -> None:
    """Add the ``simulate`` subcommand.

    Parameters
    ----------
    sub : argparse._SubParsersAction
        Subparsers of the ``drilltutor`` parser; ``simulate`` is added to them.
    """
    p = sub.add_parser(
        "simulate",
        help="simulate the PI-controlled drill string, print limit-cycle statistics",
        description="Simulate the paper's nonlinear loop (Eq. (25)), or the linear loop "
        "(Eq. (10)) with --linear, and print statistics of z1 = phi_t(1, t) and of the "
        "energy over the last third of the run.  A run whose |z1| or |z2| exceeds 1e6 is "
        "reported as diverged (with the time it did).",
    )
    p.add_argument("--omega0", type=real_flag("--omega0"), default=None,
                   help="set point Omega0 [rad/s] (5, or the rig's)")
    p.add_argument("--kp", type=real_flag("--kp"), default=None,
                   help="proportional gain (1e-3, or the rig's)")
    p.add_argument("--ki", type=real_flag("--ki", nonzero=True), default=None,
                   help="integral gain (10, or the rig's)")
    p.add_argument("--ic", choices=IC_CHOICES, default="perturbed", help="initial data")
    p.add_argument("--amplitude",
                   type=real_flag("--amplitude"), default=0.1, help="A of the perturbed data (0.1)")
    p.add_argument("--t-end", dest="t_end",
                   type=real_flag("--t-end"), default=100.0, help="horizon [s]")
    p.add_argument("--cells", type=int, default=80, help="space cells, >= 2 (80)")
    p.add_argument("--scheme", choices=SCHEME_CHOICES, default="filippov", help="scheme")
    p.add_argument("--dt",
                   type=real_flag("--dt"), default=None, help="time step (paper scheme only)")
    p.add_argument("--linear", action="store_true", help="linearised torque (Eq. (10))")
    add_rig(p)
    p.set_defaults(func=_run)
