"""``python -m drilltutor.experiments store NAME... [--out DIR]``: write the stored results.

Each NAME (``two_sided``, ``methods``, ``bound_sweep``, ``pi_design``, ...; see :mod:`.stored`)
is computed by the library and written to ``DIR/NAME.json`` (default ``book/data``).
"""

from __future__ import annotations

import argparse
import sys

from .stored import ENTRIES, store


def main(argv: list[str] | None = None) -> int:
    """Run the command.

    Parameters
    ----------
    argv
        Arguments (default: ``sys.argv[1:]``).

    Returns
    -------
    int
        Exit code (2 on bad arguments).
    """
    ap = argparse.ArgumentParser(prog="python -m drilltutor.experiments",
                                 description="Compute the book's stored results.")
    sub = ap.add_subparsers(dest="command", required=True)
    st = sub.add_parser("store", help="compute entries and write them as JSON")
    st.add_argument("names", nargs="+", choices=sorted(ENTRIES), metavar="NAME",
                    help=f"one or more of: {', '.join(ENTRIES)}")
    st.add_argument("--out", default="book/data", help="output directory (default book/data)")
    args = ap.parse_args(argv)
    for name in args.names:
        path = store(name, args.out)
        print(f"wrote {path}", flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
