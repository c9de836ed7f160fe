"""Ctrl-C and SIGTERM while the command line starts (standard library only).

Between the first line of ``drilltutor/__init__.py`` and the moment :func:`drilltutor.cli.main`
enters its error handler, the program imports numpy and its own modules.  A ``KeyboardInterrupt``
raised there escapes every handler of the program: Python prints a traceback and ends by
re-sending itself SIGINT (or exits with 1 when the signal lands inside ``site``).  When the
process was launched as the ``drilltutor`` command (the console script or
``python -m drilltutor``), :func:`install` replaces the SIGINT and SIGTERM handlers for that
window with one that prints one line and exits at once with 130 / 143: nothing has been
computed or written yet, so there is nothing to unwind.  :func:`release` (called by ``main``)
puts the previous handlers back.  A library import (a notebook, a test, a pool worker) is not a
command-line launch and is left alone.
"""

from __future__ import annotations

import os
import signal
import sys

__all__ = ["launched_as_cli", "install", "release"]

_previous: dict[int, object] = {}


def launched_as_cli(argv: list[str] | None = None) -> bool:
    """Whether this process is the ``drilltutor`` command (console script or ``-m``).

    Parameters
    ----------
    argv : list of str or None
        The interpreter's original command line (default ``sys.orig_argv``).

    Returns
    -------
    bool
        ``True`` for ``.../bin/drilltutor ...`` and ``python -m drilltutor ...``.
    """
    argv = list(getattr(sys, "orig_argv", sys.argv) if argv is None else argv)
    rest = iter(argv[1:])
    for a in rest:
        if a in ("-X", "-W"):  # interpreter options with a value
            next(rest, None)
        elif a == "-m":
            return next(rest, None) == "drilltutor"
        elif a.startswith("-m"):
            return a[2:] == "drilltutor"
        elif a in ("-c", "-") or a.startswith("-c"):
            return False
        elif not a.startswith("-"):
            return os.path.basename(a) == "drilltutor"
    return False


def _exit_now(signum, frame) -> None:  # pragma: no cover - runs in a real process only
    word, code = ("terminated", 143) if signum == signal.SIGTERM else ("interrupted", 130)
    try:
        sys.stderr.write(f"drilltutor: {word}\n")
        sys.stderr.flush()
    finally:
        os._exit(code)


def install() -> None:
    """Exit with one line and 130 (SIGINT) / 143 (SIGTERM) until :func:`release`; only for a
    command-line launch, in the main thread.

    Returns
    -------
    None
    """
    if _previous or not launched_as_cli():
        return
    try:
        for sig in (signal.SIGINT, signal.SIGTERM):
            _previous[sig] = signal.signal(sig, _exit_now)
    except ValueError:  # pragma: no cover - not the main thread
        _previous.clear()


def release() -> None:
    """Put back the handlers :func:`install` replaced (those still its own).

    Returns
    -------
    None
    """
    for sig, old in list(_previous.items()):
        if signal.getsignal(sig) is _exit_now:
            signal.signal(sig, old if old is not None else signal.SIG_DFL)
        del _previous[sig]
