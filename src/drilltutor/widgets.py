"""Interactive figures of the book's chapters: the face of :mod:`drilltutor.explorer`.

Every chapter's interactive figure is an :class:`Explorer` (one definition, two renderings:
live ipywidgets controls and a Plotly figure with a kernel, the precomputed grid kernel-free
in the static book); the chapters' own explorers are in :mod:`drilltutor.explorers`.  The
kernel-free figure itself is :class:`KernelFreeFigure` (:mod:`drilltutor.plots.kernelfree`).
"""

from __future__ import annotations

from .explorer import Choice as Choice
from .explorer import Explorer as Explorer
from .explorer import Response as Response
from .explorer import Slider as Slider
from .explorer import plot_layout as plot_layout
from .plots.kernelfree import KernelFreeFigure as KernelFreeFigure

__all__ = ["Explorer", "Slider", "Choice", "Response", "plot_layout", "KernelFreeFigure"]
