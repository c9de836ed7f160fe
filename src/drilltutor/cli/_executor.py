"""``--workers N`` and ``--scheduler ADDRESS``: where a sweep's jobs run.

``--workers N`` (N > 1) runs them on a spawn-context process pool on this machine;
``--scheduler ADDRESS`` on a running ``dask.distributed`` scheduler (``tcp://host:8786``)
through ``Client(ADDRESS).get_executor()``.  Either way the sweep's results equal a serial
run's (:func:`drilltutor.parallel.map_jobs` keeps the jobs' order).
"""

from __future__ import annotations

import argparse
import contextlib
from collections.abc import Iterator
from concurrent.futures import Executor

from ..errors import ParameterError

__all__ = ["add_executor_args", "executor_from", "scheduler_executor", "check_workers"]


def add_executor_args(p: argparse.ArgumentParser) -> None:
    """Register ``--workers`` and ``--scheduler`` on a sweep's sub-parser.

    Parameters
    ----------
    p : argparse.ArgumentParser
        The sub-parser.
    """
    p.add_argument("--workers", type=int, default=1,
                   help="processes on this machine (default 1: serial)")
    p.add_argument("--scheduler", default=None, metavar="ADDRESS",
                   help="run on a dask.distributed scheduler, e.g. tcp://host:8786")


def check_workers(workers: int, address: str | None) -> None:
    """Refuse a bad ``--workers`` or both ``--workers`` and ``--scheduler`` (one line).

    Parameters
    ----------
    workers : int
        ``--workers``.
    address : str or None
        ``--scheduler``.
    """
    if not 1 <= workers <= 256:
        raise ParameterError(f"workers must be in [1, 256], got {workers}")
    if address is not None and workers > 1:
        raise ParameterError("give --workers or --scheduler, not both")


@contextlib.contextmanager
def scheduler_executor(address: str) -> Iterator[Executor]:
    """An executor on the ``dask.distributed`` scheduler at ``address``, closed on exit.

    Parameters
    ----------
    address : str
        ``tcp://host:8786`` (or any address ``distributed.Client`` takes).

    Yields
    ------
    concurrent.futures.Executor
    """
    try:
        from distributed import Client
    except ImportError:
        raise ParameterError("--scheduler needs dask.distributed (pip install "
                             "'drilltutor[dask]')") from None
    try:
        client = Client(address, timeout=10)
    except (OSError, ValueError, TypeError) as exc:
        raise ParameterError(f"scheduler {address!r} cannot be reached ({exc})") from None
    try:
        yield client.get_executor()
    finally:
        client.close()


@contextlib.contextmanager
def executor_from(args: argparse.Namespace) -> Iterator[Executor | None]:
    """The executor that ``--workers``/``--scheduler`` ask for (``None``: serial), closed
    on exit.

    Parameters
    ----------
    args : argparse.Namespace
        Parsed arguments with ``workers`` and ``scheduler``.

    Yields
    ------
    concurrent.futures.Executor or None
    """
    workers, address = args.workers, args.scheduler
    check_workers(workers, address)
    if address is not None:
        with scheduler_executor(address) as executor:
            yield executor
        return
    if workers == 1:
        yield None
        return
    import multiprocessing
    from concurrent.futures import ProcessPoolExecutor

    # spawn, not fork: a forked child of a process that has run Clarabel can deadlock
    pool = ProcessPoolExecutor(max_workers=workers,
                               mp_context=multiprocessing.get_context("spawn"))
    try:
        yield pool
    finally:
        pool.shutdown(cancel_futures=True)
