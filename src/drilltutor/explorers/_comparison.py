"""Chapter 4's explorer: Bode magnitude of the distributed and lumped models, resonances marked."""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from ..explorer import Choice, Explorer, Slider, log_axis, plot_layout
from ..frequency import bode_models, resonances
from ..parameters import PhysicalParameters, normalize

__all__ = ["bode_explorer"]

#: option -> (label, key of :func:`drilltutor.frequency.bode_models`)
_MODELS = {
    "DPM": "distributed H<sub>DPM</sub>",
    "LPM": "lumped H<sub>LPM</sub>",
    "LPM2": "second-order H<sub>LPM2</sub>",
}


def _summary(model: str, gamma_t: float, peaks: np.ndarray, shown: int = 3) -> str:
    """One line: the first resonances in rad/s (and whether the damping enters)."""
    name = _MODELS[model]
    if peaks.size == 0:
        first = "no resonance peak on the grid"
    else:
        first = "first resonances " + ", ".join(f"{w:.3f}" for w in peaks[:shown]) + " rad/s"
    note = ("" if model == "DPM"
            else "; γ<sub>t</sub> enters only the distributed model")
    return f"{name}, γ<sub>t</sub> = {gamma_t:.3g} 1/s: {first}{note}"


def bode_explorer(
    *,
    gamma_t: tuple[float, ...] = (0.05, 0.27, 0.6, 1.2),
    n_omega: int = 20001,
    every: int = 10,
) -> Explorer:
    """Bode magnitude of one model of Fig. 4 for a chosen distributed damping.

    Each state is :func:`drilltutor.frequency.bode_models` on ``n_omega`` frequencies
    log-spaced over ``[1e-2, 1e2]`` rad/s, with the physical parameters' distributed torsional
    damping ``gamma_t`` replaced (then normalised with :func:`drilltutor.normalize`), and the
    peaks given by :func:`drilltutor.frequency.resonances`.

    Parameters
    ----------
    gamma_t : tuple of float
        The static grid of the distributed damping [1/s]; live, the slider covers 0.05-2 1/s
        (below, the peaks are too sharp for the frequency grid).
    n_omega : int
        Number of frequencies of the Bode grid (fine enough to unwrap the phase and find
        the peaks).
    every : int
        Every ``every``-th frequency is drawn (the page weight); the peaks come from the full grid.

    Returns
    -------
    Explorer
        Magnitude (dB) against frequency (log axis), the resonances marked, the distributed model
        at the paper's damping as a reference.
    """
    omega = np.logspace(-2, 2, int(n_omega))
    base = PhysicalParameters()
    ref = bode_models(omega, params=normalize(base))["DPM"]
    resonances(ref)  # imports scipy.signal once, so that the first answer is quick
    shown = slice(None, None, max(1, int(every)))

    def compute(model: str, gamma_t: float) -> dict:
        params = normalize(replace(base, gamma_t=gamma_t))
        data = bode_models(omega, params=params)[model]
        peaks = resonances(data)
        at = np.interp(peaks, data.omega, data.magnitude_db)
        return {"data": [{"x": omega[shown], "y": data.magnitude_db[shown]},
                         {"x": peaks, "y": at},
                         {"x": omega[shown], "y": ref.magnitude_db[shown]}],
                "title": f"{_MODELS[model]}, γ<sub>t</sub> = {gamma_t:.3g} 1/s",
                "summary": _summary(model, gamma_t, peaks)}

    traces = (
        {"type": "scatter", "mode": "lines", "name": "chosen model",
         "line": {"color": "#d62728", "width": 2}},
        {"type": "scatter", "mode": "markers", "name": "resonances",
         "marker": {"color": "black", "size": 9, "symbol": "circle-open"}},
        {"type": "scatter", "mode": "lines", "name": "H<sub>DPM</sub> at the paper's γ<sub>t</sub>",
         "line": {"color": "#999", "width": 1, "dash": "dot"}},
    )
    return Explorer(
        controls=(
            Choice("model", "model", tuple(_MODELS), "DPM", labels=tuple(_MODELS.values())),
            Slider("gamma_t", "distributed damping γ<sub>t</sub> [1/s]", 0.05, 2.0, gamma_t,
                   0.27),
        ),
        compute=compute, traces=traces,
        layout=plot_layout("frequency ω [rad/s]", "magnitude [dB]",
                           xaxis=log_axis("frequency ω [rad/s]")),
        alt="Bode magnitude in decibels against frequency on a logarithmic axis of the chosen "
            "model (distributed, lumped or second-order lumped) for the chosen distributed "
            "damping, its resonances marked, the distributed model at the paper's damping dotted",
    )
