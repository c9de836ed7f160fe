"""Figures of the book, one module per topic; every function returns a matplotlib Figure.

Figures are built with :class:`matplotlib.figure.Figure` (no pyplot state), so a notebook
displays exactly the figure it asks for and nothing leaks between cells.  All share one
style (:mod:`._style`): 7 in wide, 12.5-14.5 pt text, constrained layout, legends outside the data;
IPython shows each with its phone rendering (:mod:`._phone`).
"""

from matplotlib.figure import Figure as _Figure


def _register_ipython_png() -> None:
    """Let IPython show a bare ``Figure`` (made without pyplot) as a PNG output, carrying
    its phone rendering in the output's metadata (:mod:`._phone`)."""
    try:
        from IPython import get_ipython
    except ImportError:  # plots work without IPython
        return
    shell = get_ipython()
    if shell is None:
        return
    from ._phone import figure_png_bundle

    shell.display_formatter.formatters["image/png"].for_type(_Figure, figure_png_bundle)


_register_ipython_png()
