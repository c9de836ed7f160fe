"""Stored entries ``pi_design`` (chapter 11's design curves) and ``necessary_radius``
(chapter "Beyond the paper") of :mod:`drilltutor.experiments.stored`."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from ..operating import PAPER_POINT, OperatingPoint
from ..practical import PAPER, STICK_VALID

#: chapter 11's three configurations of Theorem 2, by name
PI_CONFIGS = {"paper": PAPER, "paper_tau0": PAPER.replace(tau0=0.0153),
              "stick": STICK_VALID.replace(tau0_search="paper")}
#: chapter 11's integral gains (at ``kp = PI_KP_FOR_KI``)
PI_KIS: tuple[float, ...] = (0.5, 2.0, 4.0, 8.0, 12.0, 16.0, 20.0, 30.0)
#: the proportional gain of the ``ki`` sweep and the integral gain of the ``kp`` sweep
PI_KP_FOR_KI, PI_KI_FOR_KP = 1e-3, 10.0
#: points of the ``kp`` sweep over the delay-robust range
PI_KP_POINTS = 8
#: the sampling of :func:`necessary_radius` (every 20th time step of the simulator)
NECESSARY_EVERY = 20


@dataclass(frozen=True)
class PiDesign:
    """Chapter 11's design curves: Theorem 2's ``X_bound`` along ``ki`` and along ``kp``.

    Attributes
    ----------
    N : int
        Legendre order.
    omega0 : float
        Set point [rad/s].
    options : dict of str to BoundOptions
        The configurations, by name (:data:`PI_CONFIGS`).
    ki_curves, kp_curves : dict of str to BoundCurve
        One :class:`~drilltutor.practical.BoundCurve` per configuration, along ``ki`` (at
        ``kp = PI_KP_FOR_KI``) and along ``kp`` (at ``ki = PI_KI_FOR_KP``).  The bounds'
        ``variables`` are not stored.
    """

    N: int
    omega0: float
    options: dict[str, Any]
    ki_curves: dict[str, Any]
    kp_curves: dict[str, Any]


def pi_kp_values(points: int = PI_KP_POINTS, *, params=None) -> tuple[float, ...]:
    """The ``kp`` of chapter 11's sweep: ``points`` over ``[0, kp_delay_bound]``, 7 decimals.

    Parameters
    ----------
    points
        Number of gains.
    params
        Normalised parameters (default: the paper's).

    Returns
    -------
    tuple of float
    """
    from ..parameters import kp_delay_bound

    return tuple(float(v) for v in np.round(np.linspace(0.0, kp_delay_bound(params=params),
                                                         int(points)), 7))


def pi_design(N: int = 5, kis: Sequence[float] = PI_KIS, kps: Sequence[float] | None = None,
              *, omega0: float = PAPER_POINT.omega0, configs=None, params=None) -> PiDesign:
    """Chapter 11's two sweeps of Theorem 2, one curve per configuration.

    Parameters
    ----------
    N
        Legendre order.
    kis
        Integral gains of the first sweep (at ``kp = PI_KP_FOR_KI``).
    kps
        Proportional gains of the second sweep (at ``ki = PI_KI_FOR_KP``; ``None``:
        :func:`pi_kp_values`).
    omega0
        Set point [rad/s].
    configs
        ``{name: BoundOptions}`` (default: :data:`PI_CONFIGS`).
    params
        Normalised parameters (default: the paper's).

    Returns
    -------
    PiDesign
    """
    from ..practical import bound_curve

    configs = dict(PI_CONFIGS if configs is None else configs)
    kps = pi_kp_values(params=params) if kps is None else tuple(float(v) for v in kps)

    def sweep(parameter, values, point):
        return {k: bound_curve(N, point, parameter=parameter, values=values, options=o,
                               params=params, progress=False) for k, o in configs.items()}

    return PiDesign(int(N), float(omega0), configs,
                    sweep("ki", list(kis), OperatingPoint(omega0, kp=PI_KP_FOR_KI)),
                    sweep("kp", list(kps), OperatingPoint(omega0, ki=PI_KI_FOR_KP)))


def necessary_radius(N: int = 5, point: OperatingPoint = PAPER_POINT, *,
                     every: int = NECESSARY_EVERY, params=None):
    """:func:`drilltutor.sharp.necessary_radius` of the mode family at one point.

    Parameters
    ----------
    N, point, every, params
        As :func:`drilltutor.sharp.necessary_radius` (its other arguments at their defaults).

    Returns
    -------
    NecessaryBound
    """
    from ..sharp import necessary_radius as radius

    return radius(N, point, every=every, params=params)


def _options_data(o) -> dict:
    from dataclasses import asdict

    return asdict(o)


def _options(d: dict):
    from ..practical import BoundOptions

    bp = d.get("breakpoints")
    return BoundOptions(**{**d, "breakpoints": None if bp is None else tuple(bp)})


def _practical_bound_data(b) -> dict:
    return {**b.as_dict(), "solve_time": b.solve_time,
            "tau0_trace": [list(t) for t in b.tau0_trace]}


def _practical_bound(d: dict):
    from ..practical import PracticalBound

    return PracticalBound(**{**d, "variables": None, "margins": dict(d["margins"]),
                             "taus": tuple(d["taus"]),
                             "tau0_trace": tuple(tuple(t) for t in d["tau0_trace"])})


def _curves_data(curves: dict) -> dict:
    return {k: {"parameter": c.parameter, "values": list(c.values),
                "bounds": [_practical_bound_data(b) for b in c.bounds]}
            for k, c in curves.items()}


def _curves(d: dict) -> dict:
    from ..practical import BoundCurve

    return {k: BoundCurve(c["parameter"], tuple(c["values"]),
                          tuple(_practical_bound(b) for b in c["bounds"]))
            for k, c in d.items()}


def _pi_design_data(r: PiDesign) -> dict:
    return {"N": r.N, "omega0": r.omega0,
            "options": {k: _options_data(o) for k, o in r.options.items()},
            "ki_curves": _curves_data(r.ki_curves), "kp_curves": _curves_data(r.kp_curves)}


def _pi_design(d: dict) -> PiDesign:
    return PiDesign(d["N"], d["omega0"], {k: _options(o) for k, o in d["options"].items()},
                    _curves(d["ki_curves"]), _curves(d["kp_curves"]))


def _necessary_data(r) -> dict:
    from dataclasses import asdict

    return asdict(r)


def _necessary(d: dict):
    from ..sharp import NecessaryBound

    return NecessaryBound(**{**d, "poles": tuple(d["poles"]), "ics": tuple(d["ics"])})


#: ``name: (to JSON data, from JSON data)`` of the entries above
_CODECS = {"pi_design": (_pi_design_data, _pi_design),
           "necessary_radius": (_necessary_data, _necessary)}
