"""``drilltutor analyze``: every JSON key against the library and the existing commands.

One analysis of the paper's rig at one set point and a small order (``N = 1``) is shared by
the key tests; each key is recomputed with the engine that owns it, or read from the existing
subcommand (``spectrum``, ``stability``, ``decay-rate``, ``hopf``, ``bound --best``).
"""

from __future__ import annotations

import contextlib
import io
import json
import math
import re
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import pytest

import drilltutor.analyze as A
from drilltutor import Gains, ParameterError, kp_delay_bound, mu_max, normalize
from drilltutor.cli import main
from drilltutor.rig import load_rig

ROOT = Path(__file__).resolve().parents[1]
N = 1
OMEGA0 = 5.0


def _cli(*argv: str) -> dict:
    out = io.StringIO()
    with contextlib.redirect_stdout(out):
        code = main(list(argv))
    assert code == 0, argv
    return json.loads(out.getvalue())


@pytest.fixture(scope="module")
def paper() -> dict:
    """``drilltutor analyze rigs/paper.toml --omega0 5 --N 1 --json`` (the best bound)."""
    res = _cli("analyze", str(ROOT / "rigs" / "paper.toml"), "--omega0", f"{OMEGA0}",
               "--N", f"{N}", "--json", "--no-progress")
    assert list(res) == ["analyses"] and len(res["analyses"]) == 1
    return res["analyses"][0]


def _keys(d: dict, prefix: str = "") -> set[str]:
    out = set()
    for k, v in d.items():
        out.add(prefix + k)
        if isinstance(v, dict) and k not in ("rig", "options", "normalized"):
            out |= _keys(v, prefix + k + ".")
    return out


def test_json_keys_are_stable_and_documented(paper):
    doc = A.__doc__
    readme = (ROOT / "README.md").read_text()
    top = {"rig", "options", "normalized", "kp", "ki", "kp_si", "ki_si", "mu_max",
           "kp_delay_bound", "delay_robust", "spectrum", "theorem1", "critical", "set_points",
           "seconds"}
    assert set(paper) == top
    point = {"omega0", "equilibrium", "linearised", "bound", "attractor", "bound_holds"}
    assert set(paper["set_points"][0]) == point
    for key in top | {f"set_points[i].{k}" for k in point - {"omega0"}}:
        assert f"``{key}" in doc or f"``{key.split('.')[0]}" in doc, key
        assert f"`{key.split('[')[0].split('.')[0]}" in readme, key
    for group in ("spectrum", "theorem1", "critical"):
        for sub in paper[group]:
            assert re.search(rf"{group}\.{sub}|``{sub}``", doc), (group, sub)


def test_rig_level_keys_equal_the_library_and_the_commands(paper):
    p, kp, ki = normalize(), 1e-3, 10.0
    assert paper["normalized"] == {k: v for k, v in p.as_dict().items()}
    assert paper["kp"] == kp and paper["ki"] == ki
    assert paper["kp_si"] == pytest.approx(kp / p.u_scale, rel=1e-12)
    assert paper["mu_max"] == mu_max(Gains(kp=kp), params=p)
    assert paper["kp_delay_bound"] == kp_delay_bound(params=p)
    spec = _cli("spectrum", "--json")
    assert paper["spectrum"]["stable"] is spec["stable"] is True
    assert paper["spectrum"]["decay_rate"] == spec["decay_rate"]
    assert paper["spectrum"]["rightmost"][0] == pytest.approx(spec["rightmost"], abs=1e-12)
    assert paper["spectrum"]["chain_abscissa"] == spec["chain_abscissa"]
    stab = _cli("stability", "--N", f"{N}", "--json")
    assert paper["theorem1"]["verdict"] == stab["verdict"] == "feasible"
    assert paper["delay_robust"] is stab["delay_robust"]
    rate = _cli("decay-rate", "--N", f"{N}", "--cap", "mu_max", "--tol", "1e-4", "--json")
    assert paper["theorem1"]["decay_rate"] == rate["mu"]
    assert paper["theorem1"]["bracket"] == rate["bracket"]
    hopf = _cli("hopf", "--json")
    for key in ("omega0_critical", "frequency_hz", "status", "bracket"):
        assert paper["critical"][key] == hopf[key], key


def test_set_point_keys_equal_the_library_and_the_commands(paper):
    from drilltutor.hopf import friction_slope
    from drilltutor.models import Filippov, TorsionalModel, equilibrium, simulate
    from drilltutor.practical import attractor
    from drilltutor.spectrum import spectral_verdict

    p, pt = normalize(), load_rig("paper").point
    sp = paper["set_points"][0]
    assert sp["omega0"] == OMEGA0
    eq = equilibrium(pt, params=p)
    assert sp["equilibrium"] == {"T0": eq.T0, "phi_x1": eq.phi_x1, "slope": eq.slope,
                                 "z2": eq.z2}
    slope = friction_slope(OMEGA0, friction=p.friction)
    v = spectral_verdict(Gains(1e-3, 10.0), params=p, friction_slope=slope)
    lin = sp["linearised"]
    assert lin["friction_slope"] == slope and lin["stable"] is v.stable is False
    assert lin["rightmost"][0] == pytest.approx([v.rightmost.real, abs(v.rightmost.imag)])
    assert lin["decay_rate"] == v.decay_rate
    # below Omega0* the linearisation is unstable, as the critical speed says
    assert OMEGA0 < paper["critical"]["omega0_critical"]
    att = sp["attractor"]
    run = simulate(pt, ic=att["ic"], model=TorsionalModel(p), scheme=Filippov(att["cells"]),
                   t_end=att["t_end"])
    st = run.limit_cycle_stats()
    assert att["frequency_hz"] == st.frequency and att["amplitude"] == st.z1_peak_to_peak
    assert att["stuck_fraction"] == st.stuck_fraction and att["sustained"] is st.sustained
    assert att["max_H"] == attractor(run)["max_H"]
    assert att["sustained"] and att["stuck_fraction"] > 0.3  # the paper's stick-slip at 5 rad/s
    assert sp["bound_holds"] is (att["max_H"] <= sp["bound"]["bound_H"])


@pytest.mark.slow
def test_set_point_bound_equals_bound_best(paper):
    best = _cli("bound", "--best", "--N", f"{N}", "--omega0", f"{OMEGA0}", "--json")
    b = paper["set_points"][0]["bound"]
    assert b == {"bound_H": best["bound_H"], "verdict": best["verdict"],
                 "method": best["method"]}
    assert b["verdict"] == "feasible" and paper["set_points"][0]["bound_holds"] is True


@pytest.mark.slow
def test_every_shipped_rig_runs_and_uses_its_own_parameters():
    """The engines take the rig's parameters everywhere: the deep string's numbers differ
    from the paper's and agree with each other (the linearisation changes verdict at its own
    critical speed)."""
    from drilltutor.hopf import critical_omega0

    opts = A.AnalyzeOptions(N=0, bound="stick", t_end=300.0, cells=20)
    crit = {}
    for name in ("paper", "shallow", "deep"):
        rig = load_rig(name)
        w_star = critical_omega0(rig.point.gains, params=rig.params).omega0_critical
        res = A.analyze(rig, [0.9 * w_star, 1.1 * w_star], options=opts)
        crit[name] = res.summary.critical["omega0_critical"]
        assert crit[name] == w_star
        below, above = res.set_points
        assert below.linearised["stable"] is False and above.linearised["stable"] is True
        assert below.bound["verdict"] in ("feasible", "infeasible", "inconclusive")
        assert below.attractor["sustained"], name  # stick-slip below the critical speed
        if below.bound_holds is not None:
            assert below.bound_holds, name
    assert len({round(w, 6) for w in crit.values()}) == 3


def test_cli_table_and_json_for_every_shipped_rig(tmp_path):
    files = sorted(str(p) for p in (ROOT / "rigs").glob("*.toml"))
    res = _cli("analyze", *files, "--omega0", "6", "--N", "0", "--bound", "none",
               "--t-end", "60", "--cells", "20", "--json", "--report", str(tmp_path / "r"))
    assert [a["rig"]["name"] for a in res["analyses"]] == ["deep", "paper", "shallow"]
    assert all(a["set_points"][0]["bound"]["bound_H"] is None for a in res["analyses"])
    page = (tmp_path / "r" / "index.html").read_text()
    assert page.count("data:image/png;base64,") == 3 and "Aarsnes" in page
    numbers = json.loads((tmp_path / "r" / "numbers.json").read_text())
    assert numbers["analyses"][1]["critical"] == res["analyses"][1]["critical"]
    out = io.StringIO()
    with contextlib.redirect_stdout(out):
        assert main(["analyze", "paper", "--omega0", "6", "--N", "0", "--bound", "none",
                     "--t-end", "60", "--cells", "20"]) == 0
    text = out.getvalue()
    assert "critical speed Omega0* [rad/s]" in text and "5.769" in text


def test_an_executor_gives_the_serial_result():
    opts = A.AnalyzeOptions(N=0, bound="none", t_end=60.0, cells=20)
    serial = A.analyze("shallow", [3.0, 8.0], options=opts)
    with ThreadPoolExecutor(2) as pool:
        threaded = A.analyze("shallow", [3.0, 8.0], options=opts, executor=pool)
    assert threaded == serial
    assert {**threaded.as_json(), "seconds": 0} == {**serial.as_json(), "seconds": 0}


def test_parse_grid_and_options():
    assert A.parse_grid("2:12:3") == (2.0, 7.0, 12.0)
    assert A.parse_grid("5") == (5.0,) and A.parse_grid("2,5") == (2.0, 5.0)
    for bad in ("2:1:3", "a:b:c", "0", "-1,2", "2:12:0", "nan"):
        with pytest.raises(ParameterError, match="omega0"):
            A.parse_grid(bad)
    with pytest.raises(ParameterError, match="bound"):
        A.AnalyzeOptions(bound="exact")
    with pytest.raises(ParameterError, match="N"):
        A.AnalyzeOptions(N=20)
    assert math.isfinite(A.AnalyzeOptions().decay_tol)


@pytest.mark.parametrize("name", ["paper", "shallow", "deep"])
def test_every_set_point_of_a_rig_range_is_analysed(name):
    """The ends of each shipped rig's own set-point range are analysed: near rest the friction
    law is steep (the deep rig's linearised slope at 2 rad/s is -1017, which a range check
    of +-1000 once refused, failing ``analyze deep --omega0 2:12:3``)."""
    rig = load_rig(name)
    lo, hi = rig.omega0_range
    out = A.analyze(rig, [lo, hi], options=A.AnalyzeOptions(N=0, bound="none", t_end=10.0,
                                                           cells=20))
    low = out.set_points[0]
    assert low.omega0 == lo and isinstance(low.linearised["stable"], bool)
    assert low.linearised["friction_slope"] < -500  # steep near rest, and still analysed
