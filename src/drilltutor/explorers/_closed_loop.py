"""Chapter 5's explorer: the rightmost roots of the linearised closed loop."""

from __future__ import annotations

import math

import numpy as np

from ..explorer import Explorer, Slider, plot_layout
from ..hopf import friction_slope
from ..operating import Gains
from ..parameters import delay_robust, kp_delay_bound
from ..spectrum import characteristic_function, find_roots, rightmost_roots

__all__ = ["closed_loop_explorer", "closed_loop_roots"]


def closed_loop_roots(
    omega0: float, kp: float, ki: float, delay: float = 0.0, *, im_max: float = 20.0,
    re_min: float = -0.6, re_max: float = 1.0,
) -> tuple[np.ndarray, float]:
    """Roots of the loop linearised about ``Omega0`` in a small box, and its abscissa.

    Without delay: :func:`drilltutor.spectrum.rightmost_roots` with the friction slope
    :func:`drilltutor.hopf.friction_slope` at ``Omega0`` (the abscissa includes the
    high-frequency chain).  With a delay ``h > 0``: Newton roots of
    :func:`drilltutor.spectrum.characteristic_function` in ``[re_min, re_max] x [0, im_max]``
    and in the band ``pi / (2 h) <= Im s <= 3 pi / (2 h)`` where the delay pushes the neutral
    chain furthest right (as :func:`drilltutor.spectrum.delayed_abscissa` does).

    Parameters
    ----------
    omega0 : float
        Set point [rad/s], ``> 0``.
    kp, ki : float
        Normalised PI gains.
    delay : float
        Controller delay ``h >= 0`` [s] on the whole PI output.
    im_max, re_min, re_max : float
        The low-frequency search box (small for a quick answer).

    Returns
    -------
    roots : numpy.ndarray
        The roots found with ``Im >= 0``.
    abscissa : float
        The largest real part (``< 0``: stable; its opposite is the decay rate).
    """
    slope = friction_slope(omega0)
    if delay == 0.0:
        r = rightmost_roots(Gains(kp, ki), re_min=re_min, re_max=re_max, im_max=im_max,
                            seeds_per_unit=1.0, friction_slope=slope)
        roots = r.roots[r.roots.imag >= -1e-12]
        return roots, -r.decay_rate

    def f(z):
        return characteristic_function(Gains(kp, ki), z, delay=delay, friction_slope=slope)

    boxes = [(re_min, re_max, 0.0, im_max),
             (re_min, re_max, 0.5 * math.pi / delay, 1.5 * math.pi / delay)]
    roots = np.concatenate([find_roots(f, b, seeds_per_unit=1.0) for b in boxes])
    top = float(np.max(roots.real)) if roots.size else -math.inf
    return roots, top


def _summary(abscissa: float, kp: float, delay: float) -> str:
    """Verdict, rate and the small-delay robustness of ``kp``."""
    if abscissa < 0:
        verdict = f"<b>stable</b>: decay rate {-abscissa:.3g} 1/s"
    else:
        verdict = f"<b>unstable</b>: growth rate {abscissa:.3g} 1/s"
    where = "" if delay == 0.0 else f" (delay {1e3 * delay:.0f} ms)"
    bound = kp_delay_bound()
    robust = (f"k<sub>p</sub> below the delay bound {bound:.3g}: robust to small delays"
              if delay_robust(Gains(kp=kp))
              else f"k<sub>p</sub> above the delay bound {bound:.3g}: a small delay destabilises")
    return f"{verdict}{where}; {robust}"


def closed_loop_explorer(
    *,
    omega0: tuple[float, ...] = (2.0, 5.0, 10.0),
    kp: tuple[float, ...] = (1e-3, 3e-3),
    ki: tuple[float, ...] = (10.0,),
    delay: tuple[float, ...] = (0.0, 0.02),
    im_max: float = 20.0,
) -> Explorer:
    """Rightmost roots of the closed loop linearised about the set point ``Omega0``.

    Each state is :func:`closed_loop_roots`: the spectrum of the paper's Eq. (10) with the
    friction slope at ``Omega0`` added to the bottom damping, searched in a small box
    (``|Im s| <= im_max``, one Newton seed per unit area) so that each answer is quick.

    Parameters
    ----------
    omega0, kp, ki, delay : tuple of float
        The static grid (set point [rad/s], normalised gains, controller delay [s]); live
        the sliders cover 0.5-25 rad/s, 1e-4-1e-2, 0.5-50 and 0-0.1 s
        (steps of 20 ms: a shorter delay puts the band to search higher, costlier).
    im_max : float
        Height of the low-frequency search box.

    Returns
    -------
    Explorer
        The roots in the complex plane and the verdict.
    """

    def compute(omega0: float, kp: float, ki: float, delay: float) -> dict:
        roots, top = closed_loop_roots(omega0, kp, ki, delay, im_max=im_max)
        roots = roots[np.isfinite(roots)]
        return {"data": [{"x": roots.real, "y": roots.imag},
                         {"x": [0.0, 0.0], "y": [0.0, float(max(im_max, *roots.imag, 1.0))]}],
                "title": f"Ω<sub>0</sub> = {omega0:.3g} rad/s, k<sub>p</sub> = {kp:.2g}, "
                         f"k<sub>i</sub> = {ki:.3g}, h = {1e3 * delay:.0f} ms",
                "summary": _summary(top, kp, delay)}

    traces = (
        {"type": "scatter", "mode": "markers", "name": "roots (Im ≥ 0)",
         "marker": {"color": "#d62728", "size": 9, "symbol": "x"}},
        {"type": "scatter", "mode": "lines", "name": "imaginary axis",
         "line": {"color": "black", "dash": "dot"}},
    )
    return Explorer(
        controls=(
            Slider("omega0", "set point Ω<sub>0</sub> [rad/s]", 0.5, 25.0, omega0, 5.0),
            Slider("kp", "proportional gain k<sub>p</sub>", 1e-4, 1e-2, kp, 1e-3, log=True),
            Slider("ki", "integral gain k<sub>i</sub>", 0.5, 50.0, ki, 10.0, log=True),
            Slider("delay", "controller delay h [s]", 0.0, 0.1, delay, 0.0, step=0.02),
        ),
        compute=compute, traces=traces,
        layout=plot_layout("Re s [1/s]", "Im s [rad/s]",
                           xaxis={"title": {"text": "Re s [1/s]"}, "range": [-0.65, 1.05]}),
        alt="Rightmost roots of the linearised closed loop in the complex plane for the chosen "
            "set point, gains and delay; the imaginary axis dotted",
    )
