"""``drilltutor simulate``: run the closed loop and print its limit-cycle statistics."""

from __future__ import annotations

import argparse

from ..parameters import normalize
from ..simulate import IC_KINDS, SCHEMES, simulate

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


def _run(args: argparse.Namespace) -> dict:
    params = normalize()
    r = simulate(
        params,
        omega0=args.omega0,
        kp=args.kp,
        ki=args.ki,
        ic=args.ic,
        amplitude=args.amplitude,
        t_end=args.t_end,
        cells=args.cells,
        scheme=args.scheme,
        dt=args.dt,
        linear=args.linear,
    )
    stats = r.limit_cycle_stats(1.0 / 3.0).as_dict()
    model = "eq:problemLin" if args.linear else "eq:problemNonLin"
    table = [["quantity (last third of the run)", "value"]]
    for key, label in _ROWS:
        v = stats[key]
        table.append([label, "none" if v is None else v])
    table.append(["window [s]", f"{stats['window_start']:.4g} .. {stats['window_end']:.4g}"])
    table.append(["stick phases (whole run)", int(r.stick_intervals.shape[0])])
    table.append(["model / scheme", f"{model} / {r.scheme}"])
    table.append(["cells / dt [s]", f"{r.cells} / {r.dt:.4g}"])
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
        "stats": stats,
        "_table": table,
    }


def register(sub: argparse._SubParsersAction) -> None:
    """Add the ``simulate`` subcommand."""
    p = sub.add_parser(
        "simulate",
        help="simulate the PI-controlled drill string, print limit-cycle statistics",
        description="Simulate eq:problemNonLin (or eq:problemLin with --linear) and print "
        "statistics of z1 = phi_t(1, t) and of the energy over the last third of the run.",
    )
    p.add_argument("--omega0", type=float, default=5.0, help="set point Omega0 [rad/s] (5)")
    p.add_argument("--kp", type=float, default=1e-3, help="proportional gain (1e-3)")
    p.add_argument("--ki", type=float, default=10.0, help="integral gain (10)")
    p.add_argument("--ic", choices=IC_KINDS, default="perturbed", help="initial data")
    p.add_argument("--amplitude", type=float, default=0.1, help="A of the perturbed data (0.1)")
    p.add_argument("--t-end", dest="t_end", type=float, default=100.0, help="horizon [s]")
    p.add_argument("--cells", type=int, default=80, help="space cells (80)")
    p.add_argument("--scheme", choices=SCHEMES, default="filippov", help="scheme")
    p.add_argument("--dt", type=float, default=None, help="time step (paper scheme only)")
    p.add_argument("--linear", action="store_true", help="linearised torque (eq:problemLin)")
    p.set_defaults(func=_run)
