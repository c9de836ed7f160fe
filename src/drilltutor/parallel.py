"""One sweep helper for every sweep of the package: :func:`map_jobs`.

A sweep is a list of independent jobs (one per grid cell, row or reference speed).
:func:`map_jobs` runs them serially, or on any ``concurrent.futures.Executor``:

* a process pool -- prefer the spawn context, ``ProcessPoolExecutor(2,
  mp_context=multiprocessing.get_context("spawn"))``: a forked child of a process in which
  Clarabel has already run can deadlock;
* a ``dask.distributed`` cluster -- ``Client(...).get_executor()`` is such an executor, so a
  sweep scales out to many machines without changing the sweep's code.

Results come back in the order of ``jobs`` whatever order they finish in; a tqdm bar shows
progress.  ``fn`` must be a module-level function (picklable) for a process pool or dask.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Sequence
from concurrent.futures import Executor, as_completed
from typing import Any, TypeVar

__all__ = ["map_jobs", "check_executor"]

J = TypeVar("J")
R = TypeVar("R")


def map_jobs(
    fn: Callable[[J], R],
    jobs: Iterable[J],
    *,
    executor: Executor | None = None,
    progress: bool = True,
    desc: str | None = None,
) -> list[R]:
    """Apply ``fn`` to every job, serially or on ``executor``, with a progress bar.

    Parameters
    ----------
    fn
        A picklable function of one job.
    jobs
        The jobs (materialised into a list first, so its length is known to the bar).
    executor
        ``None`` (serial, in this process) or any ``concurrent.futures.Executor``: a
        ``ProcessPoolExecutor``, a ``ThreadPoolExecutor`` or a ``dask.distributed`` client's
        ``get_executor()``.
    progress
        Show a tqdm bar.
    desc
        Label of the bar.

    Returns
    -------
    list
        ``[fn(job) for job in jobs]``, in the order of ``jobs``.  The first job that raises
        re-raises its exception here, after the remaining jobs are cancelled.
    """
    from tqdm.auto import tqdm

    check_executor(executor)
    from . import validate

    progress = validate.boolean("progress", progress)
    job_list: Sequence[J] = list(jobs)
    bar = tqdm(total=len(job_list), disable=not progress, desc=desc)
    try:
        if executor is None:
            out: list[Any] = []
            for job in job_list:
                out.append(fn(job))
                bar.update(1)
            return out
        futures = {executor.submit(fn, job): i for i, job in enumerate(job_list)}
        results: list[Any] = [None] * len(job_list)
        try:
            for fut in as_completed(futures):
                results[futures[fut]] = fut.result()
                bar.update(1)
        except BaseException:
            for fut in futures:
                fut.cancel()
            raise
        return results
    finally:
        bar.close()


def check_executor(executor: object) -> None:
    """Refuse (one line) an ``executor`` that is neither ``None`` nor an executor.

    Parameters
    ----------
    executor : object
        ``None`` or an object with a callable ``submit`` (a ``concurrent.futures``
        executor or a ``dask.distributed`` client's ``get_executor()``).

    Raises
    ------
    ParameterTypeError
        Otherwise.
    """
    if executor is None or callable(getattr(executor, "submit", None)):
        return
    from .errors import ParameterTypeError

    raise ParameterTypeError("executor must be None or a concurrent.futures.Executor (with "
                             f"a submit method), got {type(executor).__name__}")
