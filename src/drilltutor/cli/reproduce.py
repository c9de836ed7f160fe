"""``drilltutor reproduce OUTDIR [--quick]``: every reproducible table and figure of the paper.

Writes the tables (CSV + PNG), the figures (PNG, ``dpi=120``) and ``numbers.json`` (each
number of the paper beside ours, see :mod:`drilltutor.report`).  A failing step is recorded
in ``numbers.json`` (``errors`` / ``figure_errors``), the others still run, and the command
exits with status 1 at the end.

The output directory is checked before any computation (created if needed, and writable).
Files are written into a hidden ``.reproduce-partial-*`` directory inside it and moved into
place at the end, ``numbers.json`` last: an interrupted run (Ctrl-C: one line, exit 130)
leaves no file that looks complete.
"""

from __future__ import annotations

import argparse
import csv
import json
import math
import os
import shutil
import sys
import tempfile
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np

from .. import experiments as X
from .. import report
from ..errors import ParameterError
from ..paper import PRINTED, ref
from ._common import format_float, to_jsonable

__all__ = ["register", "STEPS", "reproduce"]

PARTIAL_PREFIX = ".reproduce-partial-"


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


def _need(items: dict, name: str) -> Any:
    """The result object of a number item (raises when it did not run or failed)."""
    r = items.get(name)
    if r is None:
        raise RuntimeError(f"item {name!r} was not run")
    if r.error:
        raise RuntimeError(f"depends on failed item {name!r} ({r.error})")
    return r.result


def _plain(expr: str) -> str:
    return expr.replace("$", "").replace("\\", "").replace("{", "").replace("}", "")


def _tab_norm(items, res, out: Path) -> list[Path]:
    from ..plots.reproduce import table_figure

    rows = _need(items, "tab:normParameters").rows
    rows = [[str(c) for c in rows[0]]] + [[r[0], _plain(r[1])] + list(r[2:]) for r in rows[1:]]
    title = f"{ref('tab:normParameters')}: printed vs computed (paper and consistent conventions)"
    return [_write_csv(rows, out / "tab_normParameters.csv"),
            _save(table_figure(rows, title=title), out / "tab_normParameters.png")]


def _tab_alpha(items, res, out: Path) -> list[Path]:
    from ..plots.reproduce import table_figure

    d = _need(items, "tab:alpha")
    rows: list[list[Any]] = [["N", "paper", "printed form", "rigorous form"]]
    for N in d.orders:
        p = PRINTED.get(f"tab:alpha/N={N}")
        rows.append([N, "-" if p is None else 1e3 * p, 1e3 * d.mu(N, "printed"),
                     1e3 * d.mu(N, "rigorous")])
    rows.append(["mu_max", 1e3 * PRINTED["eq:alphamax/mu_max"], 1e3 * d.mu_max,
                 1e3 * d.mu_max])
    title = f"{ref('tab:alpha')}: certified decay rate x 1e3 (kp = 1e-3, ki = 10)"
    return [_write_csv(rows, out / "tab_alpha.csv"),
            _save(table_figure(rows, title=title), out / "tab_alpha.png")]


def _fig_torque(items, res, out: Path) -> list[Path]:
    from ..plots.friction import torque_figure

    return [_save(torque_figure(), out / "fig_torque.png")]


def _fig_bode(items, res, out: Path) -> list[Path]:
    from ..frequency import H_DPM, bode, bode_models
    from ..parameters import normalize
    from ..plots.models import bode_figure

    d = _need(items, "fig:bodeModels")
    data = bode_models()  # the library's models on a grid fine enough to unwrap the phase
    consistent = normalize(convention="consistent")
    data["DPM (consistent)"] = bode(lambda s: H_DPM(s, params=consistent), data["DPM"].omega,
                                    "H_DPM (consistent normalisation, E1)")
    fig = bode_figure(data, fn=H_DPM, marker=d.sqrt_k_over_Ib,
                      marker_label=r"$\sqrt{k / I_b}$")
    return [_save(fig, out / "fig_bodeModels.png")]


def _fig_kpki(items, res, out: Path) -> list[Path]:
    from ..plots.theorem1 import kpki_figure

    d = _need(items, "fig:kpki")
    panels = {f"Corollary 1 ({form} form), N = 5, mu = 0.99 mu_max": m.feasible
              for form, m in (("printed", d.printed), ("rigorous", d.rigorous))}
    fig = kpki_figure(d.kps, d.kis, panels, true_ok=d.true_ok)
    fig.suptitle(f"{ref('fig:kpki')} (black: certified; red: exact spectrum decay rate "
                 ">= 0.99 mu_max)", fontsize=9)
    return [_save(fig, out / "fig_kpki.png")]


def _sim_fig(runs: dict, title: str, path: Path) -> list[Path]:
    from ..plots.reproduce import simulation_figure

    return [_save(simulation_figure(runs, title=title), path)]


def _fig_bassin(items, res, out: Path) -> list[Path]:
    return _sim_fig(X.basin_runs(res).runs(),
                    f"{ref('fig:bassinSimu')}: Omega0 = 10, phi0 = (1 + 0.32 sin x) int phi_x^inf",
                    out / "fig_bassinSimu.png")


def _fig_high(items, res, out: Path) -> list[Path]:
    return _sim_fig(X.high_speed_run(res).runs(),
                    f"{ref('fig:highOmega0')}: Omega0 = 20, zero initial condition",
                    out / "fig_highOmega0.png")


def _fig_small(items, res, out: Path) -> list[Path]:
    return _sim_fig(_need(items, "fig:smallOmega0").runs(),
                    f"{ref('fig:smallOmega0')}: Omega0 = 5, phi0 = (1 + 0.1 sin x) int phi_x^inf",
                    out / "fig_smallOmega0.png")


def _fig_xorder(items, res, out: Path) -> list[Path]:
    from ..plots.practical import plot_xbound_order

    d = _need(items, "fig:xboundOrder")
    fig = plot_xbound_order(d.curve_map(), paper_value=PRINTED["fig:xboundOrder/X_bound"])
    return [_save(fig, out / "fig_xboundOrder.png")]


def _fig_xomega(items, res, out: Path) -> list[Path]:
    from ..plots.practical import plot_bound_curve

    c = _need(items, "fig:xboundOmega0").curve
    fig = plot_bound_curve({f"printed form, eps_P, tau0 = {X.FIG9_TAU0:g}": c},
                           title=rf"{ref('fig:xboundOmega0')} ($k_p=10^{{-3}}$, $k_i=10$, $N=5$)")
    return [_save(fig, out / "fig_xboundOmega0.png")]


def _fig_energy(items, res, out: Path) -> list[Path]:
    from ..plots.practical import plot_energy_vs_bound

    d = _need(items, "fig:energy")
    return [_save(plot_energy_vs_bound(d.filippov, d.bounds()), out / "fig_energy.png")]


def _fig_best(items, res, out: Path, which: str) -> list[Path]:
    from ..plots.practical import plot_bound_curve

    c = _need(items, f"fig:best{which}").curve
    paper = None
    if which == "Ki":
        lo, hi = PRINTED["fig:bestKi/X_bound_at_ki=0.5"], PRINTED["fig:bestKi/X_bound_at_ki=16"]
        paper = {"x": [0.5, 16.0], "y": [lo, hi], "label": f"paper says ({lo:g} -> {hi:g})"}
    fig = plot_bound_curve({"printed form, eps_P, paper tau0 steps": c}, paper=paper,
                           title=f"{ref(f'fig:best{which}')} ($\\Omega_0 = 5$, $N = 5$)")
    return [_save(fig, out / f"fig_best{which}.png")]


def _fig_energy_lin(items, res, out: Path) -> list[Path]:
    from ..plots.theorem1 import energy_figure

    d = _need(items, "tab:alpha")
    r = _need(items, "fig:energyLin").run
    env = {f"N = {N}: mu = {d.mu(N):.3g}": d.mu(N) for N in (0, 1, 2, 6) if N in d.orders}
    fig = energy_figure(r.t, r.energy, env)
    fig.axes[0].set_title(f"{ref('fig:energyLin')}: linear system, its initial condition",
                          fontsize=10)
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

#: number items each figure step draws (beyond the item of its own name)
_STEP_EXTRA = {"fig:energyLin": ("tab:alpha", "fig:energyLin")}


def _step_needs(item: str, steps: list[str]) -> bool:
    return any(item == s or item in _STEP_EXTRA.get(s, ()) for s in steps)


# ------------------------------------------------------------------------- output directory
def prepare_outdir(outdir: str | Path) -> tuple[Path, Path, bool]:
    """Check ``outdir`` before any computation and open a partial directory inside it.

    Parameters
    ----------
    outdir
        The output directory (created with its parents if needed).

    Returns
    -------
    tuple
        ``(out, partial, created)``: the directory, the hidden partial directory the files
        are written into, and whether ``out`` was created by this call.

    Raises
    ------
    ParameterError
        ``outdir`` is a file, cannot be created or is not writable (one line).
    """
    out = Path(outdir)
    if out.exists() and not out.is_dir():
        raise ParameterError(f"OUTDIR {str(out)!r} exists and is not a directory")
    created = not out.exists()
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise ParameterError(f"OUTDIR {str(out)!r} cannot be created: "
                             f"{exc.strerror or type(exc).__name__}") from None
    # Load the solver stack before any output exists: cvxpy turns a Ctrl-C that lands inside
    # a solver extension's initialisation into an ImportError it swallows, so an interrupt
    # during that import would be lost and the run would go on.
    import cvxpy  # noqa: F401

    try:
        partial = Path(tempfile.mkdtemp(prefix=PARTIAL_PREFIX, dir=out))
    except OSError as exc:
        if created:
            _remove_if_empty(out)
        raise ParameterError(f"OUTDIR {str(out)!r} is not writable: "
                             f"{exc.strerror or type(exc).__name__}") from None
    return out, partial, created


def _remove_if_empty(path: Path) -> None:
    try:
        path.rmdir()
    except OSError:  # not empty, or already gone: leave it
        pass


def _publish(partial: Path, out: Path, files: list[Path]) -> list[str]:
    """Move the finished files into ``out`` (``numbers.json`` last), drop ``partial``."""
    final = []
    for p in sorted(files, key=lambda q: q.name == "numbers.json"):
        target = out / p.name
        os.replace(p, target)
        final.append(str(target))
    shutil.rmtree(partial, ignore_errors=True)
    return final


# ------------------------------------------------------------------------- driver
def _check_only(only: list[str] | None) -> tuple[list[str], list[str]]:
    """``(item names, figure steps)`` to run."""
    steps = list(STEPS) if only is None else list(only)
    for s in steps:
        if s not in STEPS and s not in report.ITEMS:
            known = sorted(set(STEPS) | set(report.ITEMS))
            raise ParameterError(f"unknown item {s!r}; choose from {known}")
    item_names = list(report.ITEMS) if only is None else [
        n for n in report.ITEMS if _step_needs(n, steps)]
    return item_names, [s for s in steps if s in STEPS]


def _run_items(item_names: list[str], quick: bool, bar, executor) -> dict:
    items: dict[str, report.ItemResult] = {}
    if executor is None:
        for n in item_names:
            bar.set_postfix_str(n)
            items[n] = report._run_item(n, quick)
            bar.update()
        return items
    futures = {n: executor.submit(report._run_item, n, quick) for n in item_names}
    for n, f in futures.items():
        bar.set_postfix_str(n)
        items[n] = f.result()
        bar.update()
    return items


def _run_steps(steps: list[str], items: dict, res, partial: Path, bar):
    files: list[Path] = []
    errors: list[dict[str, str]] = []
    timings: dict[str, float] = {}
    for s in steps:
        bar.set_postfix_str(s)
        t0 = time.perf_counter()
        try:
            files += STEPS[s](items, res, partial)
        except Exception as exc:  # recorded in numbers.json, exit status 1 at the end
            errors.append({"figure": s, "error": f"{type(exc).__name__}: {exc}"})
        timings[s] = time.perf_counter() - t0
        bar.update()
    return files, errors, timings


def reproduce(outdir: str | Path, *, quick: bool = False, only: list[str] | None = None,
              progress: bool = True, executor=None) -> dict[str, Any]:
    """Run every number item and figure step, write the files, return the summary.

    Parameters
    ----------
    outdir
        Output directory (created if needed; checked before any computation).
    quick
        Coarse grids and short runs (:data:`drilltutor.experiments.QUICK`).
    only
        Restrict the figure steps (names of :data:`STEPS`); then only the number items these
        steps need (and those named) run.
    progress
        Show a tqdm bar.
    executor
        Optional ``concurrent.futures.Executor`` running the number items.

    Returns
    -------
    dict
        ``outdir``, ``quick``, ``files``, ``errors``, ``figure_errors``, ``summary``,
        ``seconds`` and ``_table`` (the rows the CLI prints).
    """
    from tqdm.auto import tqdm

    item_names, steps = _check_only(only)
    out, partial, created = prepare_outdir(outdir)
    res = X.resolution(quick)
    t_start = time.perf_counter()
    try:
        with tqdm(total=len(item_names) + len(steps), disable=not progress,
                  desc="reproduce") as bar:
            items = _run_items(item_names, quick, bar, executor)
            written, figure_errors, fig_times = _run_steps(steps, items, res, partial, bar)
        comps = [c for r in items.values() for c in r.comparisons]
        numbers = report.numbers_json(comps)
        numbers["figure_errors"] = figure_errors
        numbers["quick"] = bool(quick)
        numbers["timings_s"] = {"items": {n: r.seconds for n, r in items.items()},
                                "figures": fig_times}
        numbers_path = partial / "numbers.json"
        numbers_path.write_text(json.dumps(to_jsonable(numbers), indent=2))
        files = _publish(partial, out, [*written, numbers_path])
    except BaseException:  # Ctrl-C included: no partial file may look complete
        shutil.rmtree(partial, ignore_errors=True)
        if created:
            _remove_if_empty(out)
        raise
    return _summary(out, quick, files, comps, numbers, time.perf_counter() - t_start)


def _summary(out: Path, quick: bool, files: list[str], comps, numbers: dict,
             seconds: float) -> dict[str, Any]:
    table: list[list[Any]] = [["key", "form", "paper", "ours", "reason"]]
    for c in comps:
        table.append([c.key, c.form[:40], _short(c.paper), _short(c.ours), c.reason[:90]])
    ftable: list[list[Any]] = [["file"]] + [[f] for f in files]
    for e in numbers["figure_errors"]:
        ftable.append([f"ERROR {e['figure']}: {e['error']}"])
    return {
        "outdir": str(out), "quick": bool(quick), "files": files,
        "errors": numbers["errors"], "figure_errors": numbers["figure_errors"],
        "summary": {k: v for k, v in numbers["summary"].items() if k != "keys"},
        "seconds": seconds,
        "_table": [table, ftable],
    }


def _short(v: Any) -> Any:
    if isinstance(v, float):
        return format_float(v, 4)
    return "-" if v is None else v


def _ignore_sigint() -> None:
    """Pool initializer: Ctrl-C is handled once, by the parent, not by every worker.

    A worker may be terminated then, so it holds no inter-process lock: tqdm's default
    multiprocessing lock is replaced by a thread lock (a terminated worker would leak it).
    """
    import signal
    import threading

    from tqdm.auto import tqdm

    signal.signal(signal.SIGINT, signal.SIG_IGN)
    tqdm.set_lock(threading.RLock())


def _pool(workers: int):
    """A spawn-context process pool whose workers start whole before a signal is handled.

    The pool starts a worker when an item is submitted, in the main thread.  A Ctrl-C or
    SIGTERM handled in the middle of that start (seen under load) leaves a child the pool
    never registered (it is not ended with the others) and that never got its start-up data:
    it prints a traceback ("EOFError: Ran out of input") after the program's one line.  Here
    the two signals are held while a worker starts and is registered, and handled right after;
    the child itself starts with its signals as usual."""
    import multiprocessing
    import signal
    import threading
    from concurrent.futures import ProcessPoolExecutor

    class Pool(ProcessPoolExecutor):
        def _spawn_process(self):  # CPython's one place that starts and registers a worker
            if threading.current_thread() is not threading.main_thread():
                return super()._spawn_process()
            held: list[int] = []
            old = {sig: signal.signal(sig, lambda signum, frame: held.append(signum))
                   for sig in (signal.SIGINT, signal.SIGTERM)}
            try:
                super()._spawn_process()
            finally:
                for sig, handler in old.items():
                    signal.signal(sig, handler)
                for sig in held[:1]:  # the first one decides, as it would have
                    signal.raise_signal(sig)

    # spawn, not fork: a forked child of a process that has run Clarabel can deadlock
    return Pool(max_workers=workers, mp_context=multiprocessing.get_context("spawn"),
                initializer=_ignore_sigint)


def _stop_pool(executor) -> None:
    """Cancel pending items and end the workers now (after Ctrl-C)."""
    procs = list((getattr(executor, "_processes", None) or {}).values())
    # the workers end first: a worker still reading its start-up data when the pool closes
    # its queues fails on their vanished semaphores and prints a traceback (seen under load)
    for proc in procs:
        proc.terminate()
    for proc in procs:
        proc.join(timeout=5)
    executor.shutdown(wait=False, cancel_futures=True)
    executor.shutdown(wait=True)  # the pool notices its dead workers and releases its locks
    _forget_wakeup(executor)


def _forget_wakeup(executor) -> None:
    """Drop a stopped pool's entry from the registry CPython wakes at interpreter exit.

    Python 3.11's ``concurrent.futures.process._python_exit`` writes to the wake-up pipe of
    every manager thread still registered, without checking that the pipe is closed (3.12
    checks).  The manager of a pool stopped here has closed it, and while a reference cycle
    keeps that thread alive the write fails at exit: "Exception ignored in threading ...
    OSError: Bad file descriptor" after the one line, seen under load."""
    from concurrent.futures import process

    thread = getattr(executor, "_executor_manager_thread", None)
    registry = getattr(process, "_threads_wakeups", None)
    if thread is not None and registry is not None and not thread.is_alive():
        registry.pop(thread, None)


def _run(args: argparse.Namespace) -> dict:
    only = None
    if args.only:
        only = [s.strip() for s in args.only.split(",") if s.strip()]
    from ._common import ignore_further_ctrl_c
    from ._executor import check_workers, scheduler_executor

    check_workers(args.workers, args.scheduler)
    if args.scheduler is not None:  # a dask cluster: its workers are its own to end
        with scheduler_executor(args.scheduler) as executor:
            try:
                result = reproduce(args.outdir, quick=args.quick, only=only,
                                   progress=not args.no_progress, executor=executor)
            except KeyboardInterrupt as exc:
                ignore_further_ctrl_c()
                word = "terminated" if type(exc).__name__ == "Terminated" else "interrupted"
                print(f"drilltutor reproduce: {word}; no output written", file=sys.stderr)
                raise SystemExit(143 if word == "terminated" else 130) from None
        return _finish(result)
    executor = None
    if args.workers > 1:
        executor = _pool(args.workers)
    try:
        result = reproduce(args.outdir, quick=args.quick, only=only,
                           progress=not args.no_progress, executor=executor)
    except KeyboardInterrupt as exc:  # SIGINT, or SIGTERM (the CLI's Terminated)
        ignore_further_ctrl_c()
        if executor is not None:
            _stop_pool(executor)
            executor = None
        word = "terminated" if type(exc).__name__ == "Terminated" else "interrupted"
        print(f"drilltutor reproduce: {word}; no output written", file=sys.stderr)
        raise SystemExit(143 if word == "terminated" else 130) from None
    finally:
        if executor is not None:
            executor.shutdown()
    return _finish(result)


def _finish(result: dict) -> dict:
    """Mark a run that recorded failed items (exit code 1)."""
    if result["errors"] or result["figure_errors"]:
        n = len(result["errors"]) + len(result["figure_errors"])
        print(f"drilltutor reproduce: {n} failed item(s), see numbers.json", file=sys.stderr)
        result["_exit_code"] = 1
    return result


def register(sub: argparse._SubParsersAction) -> None:
    """Add the ``reproduce`` subcommand.

    Parameters
    ----------
    sub
        The sub-parsers of the top-level parser; ``reproduce`` joins them.
    """
    p = sub.add_parser("reproduce", help="write every reproducible table/figure of the paper "
                                         "and numbers.json (paper vs drilltutor)")
    p.add_argument("outdir", help="output directory (created if needed, checked first)")
    p.add_argument("--quick", action="store_true",
                   help="coarse grids and short runs (< 1 min) instead of the full resolution")
    p.add_argument("--only", default=None,
                   help="comma-separated subset of the tables and figures, by their names in "
                        "numbers.json (an unknown name lists them)")
    p.add_argument("--workers", type=int, default=1,
                   help="processes running the number items (default 1)")
    p.add_argument("--scheduler", default=None, metavar="ADDRESS",
                   help="run the number items on a dask.distributed scheduler, e.g. "
                        "tcp://host:8786 (instead of --workers)")
    p.add_argument("--no-progress", dest="no_progress", action="store_true",
                   help="hide the progress bar")
    p.set_defaults(func=_run)
