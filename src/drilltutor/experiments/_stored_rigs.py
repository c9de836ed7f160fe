"""Stored entry ``rigs`` of :mod:`drilltutor.experiments.stored`: ``analyze`` of every shipped
rig (chapter "Your own drill string")."""

from __future__ import annotations

from typing import Any

from ..operating import OperatingPoint

#: Legendre order of the chapter "Your own drill string"
RIGS_N = 3


def rigs(N: int = RIGS_N) -> dict[str, Any]:
    """:func:`drilltutor.analyze.analyze` of every shipped rig at the set point of its file.

    Parameters
    ----------
    N
        Legendre order (:class:`~drilltutor.analyze.AnalyzeOptions`; the other options at
        their defaults: the best bound, 40 cells, from rest).

    Returns
    -------
    dict
        :class:`~drilltutor.analyze.Analysis` by rig name, in the order of
        :func:`drilltutor.rig.shipped_rigs`.
    """
    from ..analyze import AnalyzeOptions, analyze
    from ..rig import load_rig, shipped_rigs

    opts = AnalyzeOptions(N=int(N))
    return {name: analyze(name, [load_rig(name).point.omega0], options=opts)
            for name in shipped_rigs()}


def _rigs_data(result: dict[str, Any]) -> dict:
    # the documented keys of ``drilltutor analyze --json`` (Analysis.as_json), one per rig
    return {"analyses": [a.as_json() for a in result.values()]}


def _rig_back(d: dict):
    from ..parameters import FrictionParameters, PhysicalParameters
    from ..rig import Rig

    phys = PhysicalParameters(**d["physical"], friction=FrictionParameters(**d["friction"]))
    return Rig(d["name"], d["title"], d["source"], phys, OperatingPoint(**d["point"]),
               tuple(d["omega0_range"]), d["omega0_count"], d["convention"],
               tuple(d["assumptions"]))


def _analysis_back(d: dict):
    from ..analyze import Analysis, AnalyzeOptions, RigSummary, SetPointResult

    summary = RigSummary(d["mu_max"], d["kp_delay_bound"], d["delay_robust"], d["spectrum"],
                         d["theorem1"], d["critical"])
    points = tuple(SetPointResult(q["omega0"], q["equilibrium"], q["linearised"], q["bound"],
                                  q["attractor"], q["bound_holds"]) for q in d["set_points"])
    return Analysis(_rig_back(d["rig"]), AnalyzeOptions(**d["options"]), summary, points,
                    d["seconds"])


def _rigs_from_data(d: dict) -> dict[str, Any]:
    return {a["rig"]["name"]: _analysis_back(a) for a in d["analyses"]}
