"""Rendering cost of a book figure: the desktop and the phone PNG a notebook cell outputs.

    PYTHONPATH=src .venv/bin/python benchmarks/bench_figures.py [--k 3]

Every figure a chapter shows goes through :func:`drilltutor.plots._phone.figure_png_bundle`
(IPython's PNG formatter): a copy laid out for the 1280 px column and a copy re-laid out for
a 390 px phone, both saved as PNG.  Executing the notebooks (nbval, JupyterLab, a reader's
Run All) pays it 34 times; before this benchmark it was about 200 s of the 580 s of nbval's
kernel time.  Each row builds one of the book's figures from cheap or stored data (outside
the clock) and times the bundle, in a fresh process, for this checkout and for the baseline
(``FIGURES_BASE``, the main before the layout drew once per measurement, unless
``DRILLTUTOR_BENCH_BASE``), with the number of figure draws each made.
"""

from __future__ import annotations

import argparse
import os
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

import _timing  # noqa: E402

#: the commit before the phone and desktop layouts measured every text on one draw
FIGURES_BASE = "235cfb0"

_DATA = str(Path(__file__).resolve().parents[1] / "book" / "data")

SETUP = f"""
import os
from matplotlib.figure import Figure
from drilltutor import experiments, PAPER_POINT, simulate, SaveAt
from drilltutor.plots import (bound_vs_attractor_figure, kpki_figure, plot_legendre_family,
                              run_figure, torque_figure, two_sided_map_figure)
from drilltutor.plots._phone import figure_png_bundle
DATA = {_DATA!r}
_draws = [0]
_orig = Figure.draw_without_rendering
def _counted(self):
    _draws[0] += 1
    return _orig(self)
Figure.draw_without_rendering = _counted
"""

#: (case, statements building ``fig``)
FIGURES = [
    ("bound against attractor (2 log panels, stored sweep)", """
sweep = experiments.load_stored(os.path.join(DATA, "bound_sweep.json"))
fig = bound_vs_attractor_figure([q.omega0 for q in sweep.points],
                                [b.bound_H for b in sweep.best],
                                [a.worst for a in sweep.attractors], method="best_bound")
"""),
    ("kp-ki map (stored Fig. 6 data)", """
m = experiments.load_stored(os.path.join(DATA, "kpki_map.json"))
fig = kpki_figure(m.kps, m.kis, {"printed": m.printed.feasible, "rigorous": m.rigorous.feasible},
                  true_ok=m.true_ok)
"""),
    ("two-sided map (stored, N = 6)", """
ts = experiments.load_stored(os.path.join(DATA, "two_sided.json"))
fig = two_sided_map_figure(ts.at_zero.maps[-1])
"""),
    ("simulated run (paper's point, 60 s)", """
fig = run_figure(simulate(PAPER_POINT, ic="rest", t_end=60.0, save=SaveAt(every=10)))
"""),
    ("Legendre family N = 5", "fig = plot_legendre_family(5)"),
    ("friction torque", "fig = torque_figure()"),
]

BODY = """
_draws[0] = 0
figure_png_bundle(fig)
_draws[0]
"""


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--k", type=int, default=3)
    args = ap.parse_args()
    base_ref = os.environ.get("DRILLTUTOR_BENCH_BASE", FIGURES_BASE)
    new, old = _timing.here_src(), _timing.base_src(base_ref)
    tab = _timing.Table("figures")
    for case, build in FIGURES:
        t = _timing.measure_in(new, SETUP + build, BODY, k=args.k)
        b = _timing.measure_in(old, SETUP + build, BODY, k=args.k)
        tab.add(f"{case}: desktop + phone PNG", t, baseline=b,
                note=f"{t.out} layout draws besides the two saves (before {b.out}); "
                     f"baseline {base_ref}")
    tab.emit()


if __name__ == "__main__":
    main()
