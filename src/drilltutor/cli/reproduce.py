"""``drilltutor reproduce OUTDIR [--quick]``: every reproducible table and figure of the paper.

Writes the tables (CSV + PNG), the figures (PNG, ``dpi=120``) and ``numbers.json`` (each
number of the paper beside ours, see :mod:`drilltutor.report`).  A failing step is recorded
in ``numbers.json`` (``errors`` / ``figure_errors``), the others still run, and the command
exits with status 1 at the end.
"""

from __future__ import annotations

import argparse
import csv
import json
import math
import sys
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np

from .. import report
from ._common import format_float, to_jsonable

__all__ = ["register", "STEPS", "reproduce"]

KP, KI = report.KP, report.KI


# ------------------------------------------------------------------------- figure steps
def _save(fig, path: Path) -> Path:
    fig.savefig(path, dpi=120)
    return path


def _write_csv(rows, path: Path) -> Path:
    with path.open("w", newline="") as fh:
        csv.writer(fh).writerows([[_csv_cell(v) for v in r] for r in rows])
    return path


def _csv_cell(v: Any) -> Any:
    if isinstance(v, (float, np.floating)):
        return "" if not math.isfinite(float(v)) else repr(float(v))
    return v


def _need(items: dict, name: str) -> report.ItemResult:
    r = items.get(name)
    if r is None:
        raise RuntimeError(f"item {name!r} was not run")
    if r.error:
        raise RuntimeError(f"depends on failed item {name!r} ({r.error})")
    return r


def _tab_norm(items, res, out: Path) -> list[Path]:
    from ..plots.reproduce import table_figure

    rows = _need(items, "tab:normParameters").data["rows"]
    rows = [[str(c) for c in rows[0]]] + [[r[0], _plain(r[1])] + list(r[2:]) for r in rows[1:]]
    return [_write_csv(rows, out / "tab_normParameters.csv"),
            _save(table_figure(rows, title="tab:normParameters: printed vs computed (paper "
                                           "and consistent conventions)"),
                  out / "tab_normParameters.png")]


def _plain(expr: str) -> str:
    return expr.replace("$", "").replace("\\", "").replace("{", "").replace("}", "")


def _tab_alpha(items, res, out: Path) -> list[Path]:
    from ..paper import PRINTED
    from ..plots.reproduce import table_figure

    d = _need(items, "tab:alpha").data
    rows: list[list[Any]] = [["N", "paper", "printed form", "rigorous form"]]
    for N in d["orders"]:
        p = PRINTED.get(f"tab:alpha/N={N}")
        rows.append([N, "-" if p is None else 1e3 * p, 1e3 * d["mus"]["printed"][N],
                     1e3 * d["mus"]["rigorous"][N]])
    rows.append(["mu_max", 1e3 * PRINTED["eq:alphamax/mu_max"], 1e3 * d["mu_max"],
                 1e3 * d["mu_max"]])
    return [_write_csv(rows, out / "tab_alpha.csv"),
            _save(table_figure(rows, title="tab:alpha: certified decay rate x 1e3 "
                                           "(kp = 1e-3, ki = 10)"), out / "tab_alpha.png")]


def _fig_torque(items, res, out: Path) -> list[Path]:
    from ..plots.friction import torque_figure

    return [_save(torque_figure(), out / "fig_torque.png")]


def _fig_bode(items, res, out: Path) -> list[Path]:
    from ..frequency import H_DPM, bode, bode_models
    from ..parameters import normalize
    from ..plots.models import bode_figure

    d = _need(items, "fig:bodeModels").data
    data = bode_models()  # the library's models on a grid fine enough to unwrap the phase
    consistent = normalize(convention="consistent")
    data["DPM (consistent)"] = bode(lambda s: H_DPM(s, consistent), data["DPM"].omega,
                                    "H_DPM (consistent normalisation, E1)")
    fig = bode_figure(data, fn=H_DPM, marker=d["sqrt_k_over_Ib"],
                      marker_label=r"$\sqrt{k / I_b}$")
    return [_save(fig, out / "fig_bodeModels.png")]


def _fig_kpki(items, res, out: Path) -> list[Path]:
    from ..plots.theorem1 import kpki_figure

    d = _need(items, "fig:kpki").data
    panels = {f"Corollary 1 ({form} form), N = 5, mu = 0.99 mu_max": m.feasible
              for form, m in d["maps"].items()}
    fig = kpki_figure(d["kps"], d["kis"], panels, true_ok=d["true_ok"])
    fig.suptitle("fig:kpki (black: certified; red: exact spectrum decay rate "
                 ">= 0.99 mu_max)", fontsize=9)
    return [_save(fig, out / "fig_kpki.png")]


def _sim_fig(runs: dict, title: str, path: Path) -> list[Path]:
    from ..plots.reproduce import simulation_figure

    return [_save(simulation_figure(runs, title=title), path)]


def _fig_bassin(items, res, out: Path) -> list[Path]:
    from ..simulate import simulate

    runs = {("linear (eq:problemLin)" if lin else "nonlinear (eq:problemNonLin)"):
            simulate(omega0=10.0, kp=KP, ki=KI, ic="perturbed", amplitude=0.32,
                     t_end=res.sim_t_end, cells=res.sim_cells, linear=lin)
            for lin in (True, False)}
    return _sim_fig(runs, "fig:bassinSimu: Omega0 = 10, phi0 = (1 + 0.32 sin x) int phi_x^inf",
                    out / "fig_bassinSimu.png")


def _fig_high(items, res, out: Path) -> list[Path]:
    from ..simulate import simulate

    runs = {"nonlinear, filippov": simulate(omega0=20.0, kp=KP, ki=KI, ic="rest",
                                            t_end=res.sim_t_end, cells=res.sim_cells)}
    return _sim_fig(runs, "fig:highOmega0: Omega0 = 20, zero initial condition",
                    out / "fig_highOmega0.png")


def _fig_small(items, res, out: Path) -> list[Path]:
    runs = _need(items, "fig:smallOmega0").data["runs"]
    labelled = {"filippov (true stick)": runs["filippov"],
                "paper scheme (first order, sign(0) = 0)": runs["paper"]}
    return _sim_fig(labelled, "fig:smallOmega0: Omega0 = 5, phi0 = (1 + 0.1 sin x) "
                              "int phi_x^inf", out / "fig_smallOmega0.png")


def _fig_xorder(items, res, out: Path) -> list[Path]:
    from ..paper import PRINTED
    from ..plots.practical import plot_xbound_order

    d = _need(items, "fig:xboundOrder").data
    fig = plot_xbound_order(d["curves"], paper_value=PRINTED["fig:xboundOrder/X_bound"])
    return [_save(fig, out / "fig_xboundOrder.png")]


def _fig_xomega(items, res, out: Path) -> list[Path]:
    from ..plots.practical import plot_bound_curve

    c = _need(items, "fig:xboundOmega0").data["curve"]
    fig = plot_bound_curve({"printed form, eps_P, tau0 = 0.0153": c},
                           title=r"fig:xboundOmega0 ($k_p=10^{-3}$, $k_i=10$, $N=5$)")
    return [_save(fig, out / "fig_xboundOmega0.png")]


def _fig_energy(items, res, out: Path) -> list[Path]:
    from ..plots.practical import plot_energy_vs_bound

    d = _need(items, "fig:energy").data
    fig = plot_energy_vs_bound(d["runs"]["filippov"], d["bounds"])
    return [_save(fig, out / "fig_energy.png")]


def _fig_best(items, res, out: Path, which: str) -> list[Path]:
    from ..paper import PRINTED
    from ..plots.practical import plot_bound_curve

    c = _need(items, f"fig:best{which}").data["curve"]
    paper = None
    if which == "Ki":
        paper = {"x": [0.5, 16.0], "y": [PRINTED["fig:bestKi/X_bound_at_ki=0.5"],
                                          PRINTED["fig:bestKi/X_bound_at_ki=16"]],
                 "label": "paper says (25 -> 43)"}
    fig = plot_bound_curve({"printed form, eps_P, paper tau0 steps": c}, paper=paper,
                           title=f"fig:best{which} ($\\Omega_0 = 5$, $N = 5$)")
    return [_save(fig, out / f"fig_best{which}.png")]


def _fig_energy_lin(items, res, out: Path) -> list[Path]:
    from ..plots.theorem1 import energy_figure

    d = _need(items, "tab:alpha").data
    r = _need(items, "fig:energyLin").data["run"]
    env = {f"N = {N}: mu = {d['mus']['printed'][N]:.3g}": d["mus"]["printed"][N]
           for N in (0, 1, 2, 6) if N in d["mus"]["printed"]}
    fig = energy_figure(r.t, r.energy, env)
    fig.axes[0].set_title("fig:energyLin: linear system, IC of fig:energyLin", fontsize=10)
    return [_save(fig, out / "fig_energyLin.png")]


Step = Callable[..., list[Path]]

#: figure/table name -> builder(items, resolution, outdir) (in the paper's order)
STEPS: dict[str, Step] = {
    "tab:normParameters": _tab_norm,
    "tab:alpha": _tab_alpha,
    "fig:torque": _fig_torque,
    "fig:bodeModels": _fig_bode,
    "fig:kpki": _fig_kpki,
    "fig:bassinSimu": _fig_bassin,
    "fig:highOmega0": _fig_high,
    "fig:smallOmega0": _fig_small,
    "fig:xboundOrder": _fig_xorder,
    "fig:xboundOmega0": _fig_xomega,
    "fig:energy": _fig_energy,
    "fig:bestKi": lambda i, r, o: _fig_best(i, r, o, "Ki"),
    "fig:bestKp": lambda i, r, o: _fig_best(i, r, o, "Kp"),
    "fig:energyLin": _fig_energy_lin,
}


# ------------------------------------------------------------------------- driver
def reproduce(outdir: str | Path, *, quick: bool = False, only: list[str] | None = None,
              progress: bool = True, executor=None) -> dict[str, Any]:
    """Run every number item and figure step, write the files, return the summary dict.

    ``only`` restricts the figure steps (names of :data:`STEPS`); the number items run in
    full unless ``only`` is given, in which case only the items the steps need (and those
    named) run.
    """
    from tqdm.auto import tqdm

    out = Path(outdir)
    if out.exists() and not out.is_dir():
        raise ValueError(f"OUTDIR {str(out)!r} exists and is not a directory")
    steps = list(STEPS) if only is None else list(only)
    for s in steps:
        if s not in STEPS and s not in report.ITEMS:
            known = sorted(set(STEPS) | set(report.ITEMS))
            raise ValueError(f"unknown item {s!r}; choose from {known}")
    item_names = list(report.ITEMS) if only is None else [
        n for n in report.ITEMS if n in steps or _step_needs(n, steps)]
    steps = [s for s in steps if s in STEPS]
    out.mkdir(parents=True, exist_ok=True)
    res = report.resolution(quick)
    t_start = time.perf_counter()
    bar = tqdm(total=len(item_names) + len(steps), disable=not progress, desc="reproduce")
    items: dict[str, report.ItemResult] = {}
    if executor is None:
        for n in item_names:
            bar.set_postfix_str(n)
            items[n] = report._run_item(n, quick)
            bar.update()
    else:
        futures = {n: executor.submit(report._run_item, n, quick) for n in item_names}
        for n, f in futures.items():
            bar.set_postfix_str(n)
            items[n] = f.result()
            bar.update()
    files: list[str] = []
    figure_errors: list[dict[str, str]] = []
    timings: dict[str, dict[str, float]] = {
        "items": {n: r.seconds for n, r in items.items()}, "figures": {}}
    for s in steps:
        bar.set_postfix_str(s)
        t0 = time.perf_counter()
        try:
            files += [str(p) for p in STEPS[s](items, res, out)]
        except Exception as exc:  # recorded in numbers.json, exit status 1 at the end
            figure_errors.append({"figure": s, "error": f"{type(exc).__name__}: {exc}"})
        timings["figures"][s] = time.perf_counter() - t0
        bar.update()
    bar.close()
    comps = [c for r in items.values() for c in r.comparisons]
    numbers = report.numbers_json(comps)
    numbers["figure_errors"] = figure_errors
    numbers["quick"] = bool(quick)
    numbers["timings_s"] = timings
    numbers_path = out / "numbers.json"
    numbers_path.write_text(json.dumps(to_jsonable(numbers), indent=2))
    files.append(str(numbers_path))
    table: list[list[Any]] = [["key", "form", "paper", "ours", "reason"]]
    for c in comps:
        table.append([c.key, c.form[:40], _short(c.paper), _short(c.ours), c.reason[:90]])
    ftable: list[list[Any]] = [["file"]] + [[f] for f in files]
    for e in figure_errors:
        ftable.append([f"ERROR {e['figure']}: {e['error']}"])
    return {
        "outdir": str(out), "quick": bool(quick), "files": files,
        "errors": numbers["errors"], "figure_errors": figure_errors,
        "summary": {k: v for k, v in numbers["summary"].items() if k != "keys"},
        "seconds": time.perf_counter() - t_start,
        "_table": [table, ftable],
    }


_STEP_ITEMS = {"tab:normParameters": "tab:normParameters", "tab:alpha": "tab:alpha",
               "fig:bodeModels": "fig:bodeModels", "fig:smallOmega0": "fig:smallOmega0",
               "fig:xboundOrder": "fig:xboundOrder", "fig:xboundOmega0": "fig:xboundOmega0",
               "fig:energy": "fig:energy", "fig:bestKi": "fig:bestKi",
               "fig:bestKp": "fig:bestKp", "fig:kpki": "fig:kpki"}
_STEP_EXTRA = {"fig:energyLin": ("tab:alpha", "fig:energyLin")}


def _step_needs(item: str, steps: list[str]) -> bool:
    return any(_STEP_ITEMS.get(s) == item or item in _STEP_EXTRA.get(s, ()) for s in steps)


def _short(v: Any) -> Any:
    if isinstance(v, float):
        return format_float(v, 4)
    return "-" if v is None else v


def _run(args: argparse.Namespace) -> dict:
    only = None
    if args.only:
        only = [s.strip() for s in args.only.split(",") if s.strip()]
    if args.workers < 1:
        raise ValueError(f"workers must be >= 1, got {args.workers}")
    executor = None
    if args.workers > 1:
        import multiprocessing
        from concurrent.futures import ProcessPoolExecutor

        # spawn, not fork: a forked child of a process that has run Clarabel can deadlock
        ctx = multiprocessing.get_context("spawn")
        executor = ProcessPoolExecutor(max_workers=args.workers, mp_context=ctx)
    try:
        result = reproduce(args.outdir, quick=args.quick, only=only,
                           progress=not args.no_progress, executor=executor)
    finally:
        if executor is not None:
            executor.shutdown()
    if result["errors"] or result["figure_errors"]:
        n = len(result["errors"]) + len(result["figure_errors"])
        print(f"drilltutor reproduce: {n} failed item(s), see numbers.json", file=sys.stderr)
        result["_exit_code"] = 1
    return result


def register(sub: argparse._SubParsersAction) -> None:
    """Add the ``reproduce`` subcommand."""
    p = sub.add_parser("reproduce", help="write every reproducible table/figure of the paper "
                                         "and numbers.json (paper vs drilltutor)")
    p.add_argument("outdir", help="output directory (created if needed)")
    p.add_argument("--quick", action="store_true",
                   help="coarse grids and short runs (< 1 min) instead of the full resolution")
    p.add_argument("--only", default=None,
                   help="comma-separated subset of tables/figures (e.g. fig:torque,tab:alpha)")
    p.add_argument("--workers", type=int, default=1,
                   help="processes running the number items (default 1)")
    p.add_argument("--no-progress", dest="no_progress", action="store_true",
                   help="hide the progress bar")
    p.set_defaults(func=_run)
