"""Chapter 9's explorer: a certified stick-slip bound against the simulated attractor."""

from __future__ import annotations

import math

import numpy as np

from ..explorer import Choice, Explorer, Slider, log_axis, plot_layout
from ..models import simulate
from ..operating import OperatingPoint
from ..parameters import mu_max, normalize
from ..practical import STICK_VALID, attractor, practical_bound
from ..sharp import NestedOptions, bound_nested, run_method

__all__ = ["practical_explorer", "LIVE_TAU0_FRACTIONS", "LIVE_STEP2_RATES", "live_bound"]

#: The coarse ``tau0`` search of the live ``"stick"`` bound: fractions of ``2 mu_max``, tried
#: from the top; the first certified one is kept (``X_bound`` decreases towards the cap,
#: chapter 9's figure of the ``tau0`` search).
LIVE_TAU0_FRACTIONS: tuple[float, ...] = (0.99, 0.9, 0.5, 0.2)
#: The one step-2 rate (times ``2 mu_max``) of the live ``"nested"`` bound.
LIVE_STEP2_RATES: tuple[float, ...] = (11.0,)
#: The single ``tau0`` fraction of the live ``"shifted"`` and ``"nested"`` first steps.
LIVE_MODE_FRACTIONS: tuple[float, ...] = (0.97,)
METHODS: tuple[str, ...] = ("stick", "shifted", "nested")


def live_bound(N: int, point: OperatingPoint, method: str = "stick") -> tuple[float, str, float]:
    """The certified bound on ``||X - X_inf||_H`` with the explorer's cheap settings.

    ``"stick"`` is the rigorous Theorem 2 with the stick-valid sectors
    (:data:`drilltutor.practical.STICK_VALID`) on the coarse ``tau0`` search
    :data:`LIVE_TAU0_FRACTIONS`; ``"shifted"`` and ``"nested"`` are
    :func:`drilltutor.sharp.run_method` at one ``tau0`` fraction (and one step-2 rate).

    Parameters
    ----------
    N : int
        Legendre order.
    point : OperatingPoint
        Operating point.
    method : str
        ``"stick"``, ``"shifted"`` or ``"nested"``.

    Returns
    -------
    (float, str, float)
        The bound (``inf`` without a verified certificate), the verdict and ``tau0``.
    """
    if method == "stick":
        params = normalize()
        cap = 2.0 * mu_max(point, params=params)
        verdict, tau = "inconclusive", math.nan
        for f in LIVE_TAU0_FRACTIONS:
            b = practical_bound(N, point, options=STICK_VALID.replace(tau0=f * cap), params=params)
            verdict, tau = b.verdict, b.tau0
            if b.verdict == "feasible" and math.isfinite(b.X_bound):
                return b.X_bound, b.verdict, b.tau0
        return math.inf, verdict, tau
    if method == "nested":
        r = bound_nested(N, point, fractions=LIVE_MODE_FRACTIONS,
                         options=NestedOptions(rate_factors=LIVE_STEP2_RATES))
    else:
        r = run_method(N, point, method, fractions=LIVE_MODE_FRACTIONS)
    return r.bound_H, r.verdict, r.tau0


def practical_explorer(
    *,
    N: tuple[float, ...] = (5,),
    omega0: tuple[float, ...] = (5.0, 10.0),
    kp: tuple[float, ...] = (1e-3,),
    ki: tuple[float, ...] = (10.0,),
    t_end: float = 120.0,
) -> Explorer:
    """Theorem 2's certified radius against the simulated stick-slip attractor (chapter 9).

    Parameters
    ----------
    N, omega0, kp, ki : tuple of float
        The static grid of the Legendre order, the set point [rad/s] and the normalised
        gains; live, the sliders cover 0-8, 2-20 rad/s, 3e-4-1e-2 and 1-50.  The method
        control (``"stick"``, ``"shifted"``, ``"nested"``) is precomputed for every option.
    t_end : float
        Simulated time from rest [s]; the attractor is the largest ``||X - X_inf||_H`` over
        its last third.

    Returns
    -------
    Explorer
        The distance to the equilibrium from rest against time, the certified radius and the
        simulated attractor, with the verdict and their ratio.
    """

    def compute(N: int, omega0: float, kp: float, ki: float, method: str) -> dict:
        point = OperatingPoint(omega0, kp, ki)
        bound, verdict, tau = live_bound(int(N), point, method)
        r = simulate(point, ic="rest", t_end=t_end)
        dist = np.sqrt(np.maximum(r.energy, 0.0))
        att = attractor(r)["max_H"]
        certified = math.isfinite(bound)
        head = f"certified ‖X̃‖<sub>H</sub> ≤ {bound:.4g} ({method}, τ<sub>0</sub> = {tau:.3g})"
        if not certified:
            summary = f"no certificate ({method}: {verdict}); attractor from rest {att:.3g}"
        elif att > 1e-2:
            summary = f"{head}; simulated attractor from rest {att:.3g}: ratio {bound / att:.3g}"
        else:
            summary = f"{head}; the run from rest converges"
        ends = [0.0, t_end]
        return {"data": [{"x": r.t, "y": dist},
                         {"x": ends, "y": [bound, bound] if certified else [math.nan, math.nan]},
                         {"x": ends, "y": [att, att]}],
                "title": f"N = {int(N)}, Ω<sub>0</sub> = {omega0:.3g} rad/s, "
                         f"k<sub>p</sub> = {kp:.2g}, k<sub>i</sub> = {ki:.3g}",
                "summary": summary}

    ylabel = "‖X − X<sub>∞</sub>‖<sub>H</sub>"
    traces = (
        {"type": "scatter", "mode": "lines", "name": "‖X − X<sub>∞</sub>‖<sub>H</sub> from rest",
         "line": {"color": "#1f77b4", "width": 1.5}},
        {"type": "scatter", "mode": "lines", "name": "certified radius",
         "line": {"color": "#d62728", "width": 2.5}},
        {"type": "scatter", "mode": "lines", "name": "simulated attractor",
         "line": {"color": "black", "dash": "dot"}},
    )
    return Explorer(
        controls=(
            Slider("N", "Legendre order N", 0, 8, N, 5, integer=True),
            Slider("omega0", "set point Ω<sub>0</sub> [rad/s]", 2.0, 20.0, omega0, 5.0),
            Slider("kp", "proportional gain k<sub>p</sub>", 3e-4, 1e-2, kp, 1e-3, log=True),
            Slider("ki", "integral gain k<sub>i</sub>", 1.0, 50.0, ki, 10.0, log=True),
            Choice("method", "method", METHODS, "stick"),
        ),
        compute=compute, traces=traces,
        layout=plot_layout("time t [s]", ylabel,
                           xaxis={"title": {"text": "time t [s]"}, "range": [0, t_end]},
                           yaxis=log_axis(ylabel)),
        alt="The distance to the equilibrium from rest against time on a log scale, with the "
            "certified radius of the chosen method and the simulated attractor as horizontal lines",
    )
