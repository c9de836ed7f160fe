"""Chapter 6's explorer: the Legendre projection of a test function and its Bessel gap."""

from __future__ import annotations

from functools import cache

import numpy as np

from ..errors import ParameterError
from ..explorer import Choice, Explorer, Slider, plot_layout
from ..legendre import shifted_legendre_all
from ..legendre.verify import TEST_FUNCTIONS, bessel_gaps, legendre_coefficients_numeric

__all__ = ["legendre_explorer", "LABELS", "N_LIVE_MAX", "ROUNDING"]

#: How each test function of :data:`drilltutor.legendre.verify.TEST_FUNCTIONS` is shown.
LABELS = {"step": "step at x = 1/2", "|x - 1/2|": "|x − 1/2|", "exp": "eˣ", "x^3": "x³",
          "random smooth": "random smooth"}
#: Largest order of the live slider (and the last order of the gap panel).
N_LIVE_MAX = 40
#: Gaps below this fraction of ``int f^2`` are rounding, not a gap: left out of the plot.
ROUNDING = 1e-13
_DECADES = tuple(range(0, -16, -3))  # log ticks 1, 10^-3, ..., 10^-15 (every 3 decades)
_SUP = str.maketrans("-0123456789", "⁻⁰¹²³⁴⁵⁶⁷⁸⁹")


def _power_of_ten(e: int) -> str:
    return "1" if e == 0 else "10" + str(e).translate(_SUP)


def _sci(v: float) -> str:
    """``v`` with 3 significant digits, as ``2.4·10⁻⁹`` below 10⁻³ (never ``2.4e-09``)."""
    if v == 0 or 1e-3 <= abs(v) < 1e4:
        return f"{v:.3g}"
    e = int(np.floor(np.log10(abs(v))))
    m = v / 10.0**e
    if round(abs(m), 2) >= 10:  # 9.996 rounds up to the next power
        m, e = m / 10, e + 1
    return f"{m:.3g}·{_power_of_ten(e)}"


def legendre_explorer(
    *,
    names: tuple[str, ...] | None = None,
    N: tuple[int, ...] = (0, 1, 2, 3, 4, 5, 6, 8, 10, 12, 16, 20, 30, 40),
    default: tuple[str, int] = ("step", 5),
    points: int = 161,
) -> Explorer:
    """A test function, its Legendre projection of order ``N``, and the Bessel gap.

    The compute calls :func:`drilltutor.legendre.verify.legendre_coefficients_numeric`
    (composite Gauss quadrature between the break points) and
    :func:`drilltutor.legendre.verify.bessel_gaps` (the gap of the paper's Lemma 4).

    Parameters
    ----------
    names : tuple of str or None
        Test functions (keys of ``TEST_FUNCTIONS``; default: all of them).
    N : tuple of int
        The static grid of orders; live, the slider covers 0 to :data:`N_LIVE_MAX`.
    default : (str, int)
        Function and order shown first.
    points : int
        Sample points of the upper panel on ``[0, 1]`` (at least 11).

    Returns
    -------
    Explorer
        Upper panel: ``f`` and ``sum_k (2k+1) X_k L_k``; lower panel: the gap against the
        order on a log scale (ticks every three powers of ten), the chosen order marked.
    """
    names = tuple(TEST_FUNCTIONS) if names is None else tuple(names)
    for n in names:
        if n not in TEST_FUNCTIONS:
            raise ParameterError(f"names must be among {sorted(TEST_FUNCTIONS)}, got {n!r}")
    if not isinstance(points, int | np.integer) or points < 11:
        raise ParameterError(f"points must be an integer >= 11, got {points!r}")
    xs = np.linspace(0.0, 1.0, int(points))
    orders = np.arange(N_LIVE_MAX + 1)

    @cache
    def series(name: str) -> tuple[np.ndarray, float, np.ndarray]:
        # the coefficients up to the last order once per function (the quadrature's cost)
        f = TEST_FUNCTIONS[name]
        X, norm2 = legendre_coefficients_numeric(N_LIVE_MAX, f)
        return X, norm2, bessel_gaps(f, N_LIVE_MAX)

    def compute(name: str, N: int) -> dict:
        f = TEST_FUNCTIONS[name]
        X, norm2, gaps = series(name)
        k = np.arange(N + 1)
        proj = ((2 * k + 1) * X[: N + 1]) @ shifted_legendre_all(N, xs)
        floor = ROUNDING * max(norm2, np.finfo(float).tiny)
        shown = np.where(gaps > floor, gaps, np.nan)  # rounding level: no point
        gap = float(gaps[N])
        if gap > floor:
            rel = gap / norm2
            share = f"{100 * rel:.3g} %" if rel >= 1e-4 else _sci(rel)
            said = (f"Bessel gap δ<sub>{N}</sub> = {_sci(gap)}: the first {N + 1} "
                    f"coefficient{'s' if N else ''} miss {share} of ‖f‖² = {_sci(norm2)}")
        else:
            said = (f"Bessel gap δ<sub>{N}</sub> at rounding level "
                    f"(below 10⁻¹³ ‖f‖²): Π<sub>{N}</sub>f = f to machine precision")
        return {"data": [{"x": xs, "y": f(xs)}, {"x": xs, "y": proj},
                         {"x": orders, "y": shown},
                         {"x": [N], "y": [gap if gap > floor else np.nan]}],
                "title": f"{LABELS.get(name, name)}: projection of order N = {N}",
                "summary": said}

    traces = (
        {"type": "scatter", "mode": "lines", "name": "f", "line": {"color": "black", "width": 2}},
        {"type": "scatter", "mode": "lines", "name": "projection Π<sub>N</sub>f",
         "line": {"color": "#1f77b4", "width": 2}},
        {"type": "scatter", "mode": "lines+markers", "name": "Bessel gap δ<sub>N</sub>",
         "xaxis": "x2", "yaxis": "y2", "line": {"color": "#2ca02c"}, "marker": {"size": 5}},
        {"type": "scatter", "mode": "markers", "name": "chosen N", "xaxis": "x2",
         "yaxis": "y2", "marker": {"color": "#d62728", "size": 12}},
    )
    # stacked, not side by side: both panels keep the full width on a phone
    layout = plot_layout(
        "normalised position x", "f(x), Π<sub>N</sub>f(x)",
        height=680, margin={"l": 80, "r": 20, "t": 50, "b": 120},
        xaxis={"title": {"text": "normalised position x"}, "anchor": "y", "range": [0, 1]},
        yaxis={"title": {"text": "f(x), Π<sub>N</sub>f(x)"}, "domain": [0.6, 1.0],
               "zeroline": False},
        xaxis2={"title": {"text": "order N"}, "anchor": "y2", "range": [-1, N_LIVE_MAX + 1]},
        yaxis2={"title": {"text": "Bessel gap δ<sub>N</sub>"}, "type": "log", "anchor": "x2",
                "domain": [0.0, 0.4], "range": [-16, 1],
                "tickvals": [10.0**e for e in _DECADES],
                "ticktext": [_power_of_ten(e) for e in _DECADES]},
        legend={"orientation": "h", "x": 0.0, "xanchor": "left", "y": -0.14,
                "yanchor": "top"},
    )
    n0, k0 = default
    return Explorer(
        controls=(
            Choice("name", "test function f", names, n0 if n0 in names else names[0],
                   labels=tuple(LABELS.get(n, n) for n in names)),
            Slider("N", "order N", 0, N_LIVE_MAX, tuple(N), k0, integer=True),
        ),
        compute=compute, traces=traces, layout=layout,
        alt="Upper panel: a test function and its Legendre projection of the chosen order on "
            "[0, 1]; lower panel: the gap of the Bessel inequality against the order, log "
            "scale, with the chosen order marked",
    )
