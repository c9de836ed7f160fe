"""Command line interface: ``drilltutor <subcommand> [--json]``.

Every subcommand prints a readable table by default and plain JSON with ``--json``.
Subcommand groups live in their own modules, each exporting ``register(subparsers)``; a group
module imports nothing heavy (cvxpy, sympy, matplotlib) at import time, so that
``drilltutor --help`` and ``drilltutor params`` start fast.

Errors: one top-level handler turns every error into one line on stderr and exit code 2
(130 for Ctrl-C); ``drilltutor --debug <subcommand> ...`` shows the traceback instead.
"""

from __future__ import annotations

import argparse
import importlib
import sys
import warnings
from collections.abc import Sequence
from typing import NoReturn

from .. import _startup

__all__ = ["main", "build_parser", "join_negative_values", "EXIT_ERROR", "EXIT_INTERRUPTED",
           "EXIT_TERMINATED", "Terminated"]

_GROUPS = ("params", "simulate", "linear", "practical", "reproduce", "spectrum", "hopf", "region",
           "rig", "analyze")

#: Exit code of every refused input or failed run.
EXIT_ERROR = 2
#: Exit code after Ctrl-C (128 + SIGINT), as shells use.
EXIT_INTERRUPTED = 130
#: Exit code after SIGTERM (128 + SIGTERM).
EXIT_TERMINATED = 143


class Terminated(KeyboardInterrupt):
    """SIGTERM, raised where the program is so that it unwinds as after Ctrl-C: process-pool
    workers ended, partial files removed (the default action killed the process outright,
    leaving spawn workers orphaned and a partial directory behind)."""


def _on_sigterm(signum, frame) -> None:
    raise Terminated


def _install_sigterm():
    """Install the SIGTERM handler (main thread only); returns the previous one or None."""
    import signal
    import threading

    if threading.current_thread() is not threading.main_thread():
        return None
    return signal.signal(signal.SIGTERM, _on_sigterm)


class _OneLineError(Exception):
    """An argparse error, carried to :func:`main` to be printed as one line."""

    def __init__(self, prog: str, message: str) -> None:
        super().__init__(message)
        self.prog = prog


class _Parser(argparse.ArgumentParser):
    """ArgumentParser whose sub-parsers all accept ``--json`` and whose errors are one line."""

    def __init__(self, *args, **kwargs):
        super().__init__(*args, **kwargs)
        if kwargs.get("add_help", True) and self.prog.count(" ") >= 1:
            self.add_argument("--json", action="store_true", help="print plain JSON")

    def error(self, message: str) -> NoReturn:
        # argparse prints the usage block and the message on two or more lines; a script
        # reading stderr wants one line naming the parameter, and `--help` has the rest.
        raise _OneLineError(self.prog, f"{message} (see '{self.prog} --help')")


def build_parser() -> argparse.ArgumentParser:
    """The top-level parser with every subcommand registered.

    Returns
    -------
    argparse.ArgumentParser
    """
    parser = _Parser(
        prog="drilltutor",
        description="Stability of a PI-controlled drilling pipe under friction "
        "(Barreau, Gouaisbaut & Seuret).",
    )
    from .. import __version__

    parser.add_argument("--version", action="version", version=f"drilltutor {__version__}")
    parser.add_argument(
        "--debug", action="store_true", help="show the Python traceback of an error"
    )
    sub = parser.add_subparsers(dest="command", required=True, parser_class=_Parser)
    for name in _GROUPS:
        importlib.import_module(f"{__name__}.{name}").register(sub)
    return parser


def _error_line(command: str, exc: BaseException) -> str:
    """One line for an exception: the library's own message, or the kind of failure."""
    from ..errors import DrilltutorError

    message = " ".join(str(exc).split()) or type(exc).__name__
    if isinstance(exc, (DrilltutorError, ValueError, TypeError)):
        return f"drilltutor {command}: error: {message}"
    if isinstance(exc, MemoryError):
        return f"drilltutor {command}: error: out of memory ({message}); ask for less work"
    if isinstance(exc, OSError):
        return f"drilltutor {command}: error: {message}"
    return f"drilltutor {command}: error: {type(exc).__name__}: {message}"


def _run(args: argparse.Namespace) -> int:
    from ._common import emit, resolve_rig

    # warnings (numpy's RuntimeWarning ...) are held back: after an error only its one line
    # is printed; after a result each distinct warning once, as one line
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("default")
        resolve_rig(args)
        result = args.func(args)
    for line in dict.fromkeys(" ".join(str(w.message).split()) for w in caught):
        print(f"drilltutor {args.command}: warning: {line}", file=sys.stderr)
    try:
        print(emit(result, getattr(args, "json", False)))
        sys.stdout.flush()
    except BrokenPipeError:  # e.g. piped into `head`
        return 0
    # a subcommand that completed but recorded failures asks for a non-zero exit
    return int(result.get("_exit_code", 0))


def _is_negative_number(token: str) -> bool:
    """Whether ``token`` is a negative number in any spelling (``-1e-3``, ``-.5``, ``-inf``)."""
    if not token.startswith("-") or token.startswith("--"):
        return False
    try:
        float(token)
    except ValueError:
        return False
    return True


def join_negative_values(argv: Sequence[str]) -> list[str]:
    """``--flag -1e-3`` written as ``--flag=-1e-3``: argparse takes a token that starts with
    ``-`` and is not a plain decimal (``-1e-3``, ``-inf``) for an option, and refuses the flag
    ("expected one argument").

    Parameters
    ----------
    argv
        The command-line arguments.

    Returns
    -------
    list of str
        The arguments with every ``--option NEGATIVE_NUMBER`` pair joined by ``=``.
    """
    out: list[str] = []
    i = 0
    while i < len(argv):
        a = argv[i]
        if (a.startswith("--") and "=" not in a and len(a) > 2 and i + 1 < len(argv)
                and _is_negative_number(argv[i + 1])):
            out.append(f"{a}={argv[i + 1]}")
            i += 2
            continue
        out.append(a)
        i += 1
    return out


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of the ``drilltutor`` console script.

    Parameters
    ----------
    argv
        The arguments (default ``sys.argv[1:]``).

    Returns
    -------
    int
        0 on success, 2 for any refused input or failed run (one line on stderr), 130 after
        Ctrl-C, 1 when ``reproduce`` recorded failed items.
    """
    argv = join_negative_values(list(sys.argv[1:] if argv is None else argv))
    debug = "--debug" in argv
    command = next((a for a in argv if not a.startswith("-")), "")
    previous = None
    try:
        # from here on Ctrl-C and SIGTERM unwind through the handlers below (the start-up
        # handler of drilltutor._startup exits at once: it covers the imports before this)
        previous = _install_sigterm()
        _startup.release()
        parser = build_parser()
        try:
            args = parser.parse_args(argv)
        except _OneLineError as exc:
            print(f"{exc.prog}: error: {exc}", file=sys.stderr)
            return EXIT_ERROR
        command = args.command
        return _run(args)
    except KeyboardInterrupt as exc:
        if debug:
            raise
        from ._common import ignore_further_ctrl_c

        ignore_further_ctrl_c()
        word = "terminated" if isinstance(exc, Terminated) else "interrupted"
        print(f"drilltutor {command}: {word}", file=sys.stderr)
        return EXIT_TERMINATED if isinstance(exc, Terminated) else EXIT_INTERRUPTED
    except SystemExit:
        raise
    except BaseException as exc:  # noqa: BLE001 -- the one top-level handler
        if debug:
            raise
        print(_error_line(command, exc), file=sys.stderr)
        return EXIT_ERROR
    finally:
        if previous is not None:
            import signal

            signal.signal(signal.SIGTERM, previous)
