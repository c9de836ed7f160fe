"""Rig files: the shipped rigs, the template, the conversions, and every refused field."""

from __future__ import annotations

import copy
import math
import tomllib
from pathlib import Path

import pytest
from scipy.optimize import brentq

from drilltutor import PAPER_POINT, Gains, ParameterError, PhysicalParameters, normalize
from drilltutor.rig import FIELDS, Rig, load_rig, parse_rig, shipped_rigs, template

ROOT = Path(__file__).resolve().parents[1]


def _paper_dict() -> dict:
    return tomllib.loads((ROOT / "rigs" / "paper.toml").read_text())


def test_shipped_rigs_load_by_name_and_by_path():
    assert {"paper", "shallow", "deep"} <= set(shipped_rigs())
    for name in shipped_rigs():
        by_name = load_rig(name)
        by_path = load_rig(ROOT / "rigs" / f"{name}.toml")
        assert isinstance(by_name, Rig) and by_name == by_path
        assert by_name.name == name and by_name.source  # every shipped rig cites a source


def test_the_clone_and_the_package_hold_the_same_files():
    pkg = ROOT / "src" / "drilltutor" / "rigs"
    for name in shipped_rigs():
        assert (ROOT / "rigs" / f"{name}.toml").read_bytes() == (pkg / f"{name}.toml").read_bytes()


def test_paper_rig_is_the_papers_tables_and_point():
    rig = load_rig("paper")
    assert rig.physical == PhysicalParameters()
    assert rig.point == PAPER_POINT
    assert rig.params == normalize()
    # kp in SI: kp / u_scale = kp G J in the paper's convention
    p = rig.physical
    assert rig.kp_si == pytest.approx(1e-3 * p.G * p.J, rel=1e-12)


def test_template_is_the_paper_rig_with_every_field_explained():
    text = template()
    rig = parse_rig(tomllib.loads(text))
    paper = load_rig("paper")
    assert rig.physical == paper.physical and rig.point == paper.point
    for key in FIELDS:  # every field of the schema appears in the template (maybe commented)
        assert key.split(".")[1] in text, key


def test_shallow_rig_reproduces_the_sources_natural_frequencies():
    """Thomson & Dahleh's fixed-top frequencies (2.41, 7.93 rad/s) from the converted SI values:
    beta L tan(beta L) = rho J L / I_B, omega = beta L c / L."""
    p = load_rig("shallow").physical
    ratio = p.rho * p.J * p.L / p.I_B
    c = math.sqrt(p.G / p.rho)

    def f(b):
        return b * math.tan(b) - ratio

    w1 = brentq(f, 1e-6, math.pi / 2 - 1e-9) * c / p.L
    w2 = brentq(f, math.pi + 1e-9, 1.5 * math.pi - 1e-9) * c / p.L
    assert w1 == pytest.approx(2.41, rel=0.01)
    assert w2 == pytest.approx(7.93, rel=0.01)


def test_deep_rig_converts_diameters_and_si_gains():
    rig = load_rig("deep")
    od, id_ = 0.146529, 0.123024
    assert rig.physical.J == pytest.approx(math.pi * (od**4 - id_**4) / 32, rel=1e-12)
    assert rig.kp_si == pytest.approx(38e3, rel=1e-12)
    assert rig.ki_si == pytest.approx(100e3, rel=1e-12)
    assert rig.point.kp == pytest.approx(38e3 / (rig.physical.G * rig.physical.J), rel=1e-12)
    assert any("lumped at the bit" in a for a in rig.assumptions)
    assert any("axial fields not given" in a for a in rig.assumptions)


def test_weight_on_bit_and_radius_give_the_torque_scale():
    d = _paper_dict()
    del d["bit"]["static_torque"]
    d["bit"]["weight_on_bit"], d["bit"]["bit_radius"] = 97347.0, 0.155575
    rig = parse_rig(d)
    assert rig.physical.friction.T_sb == pytest.approx(97347.0 * 0.155575)


def test_set_point_grid():
    assert load_rig("paper").set_points() == (2.0, 7.0, 12.0)
    d = _paper_dict()
    d["set_point"]["count"] = 1
    assert parse_rig(d).set_points() == (7.0,)


def _mutate(change):
    d = copy.deepcopy(_paper_dict())
    change(d)
    return d


def _set(section, key, value):
    def change(d):
        d[section][key] = value
    return change


def _drop(section, key):
    def change(d):
        del d[section][key]
    return change


def _both_forms(d):
    d["string"]["outer_diameter"] = 0.127
    d["string"]["inner_diameter"] = 0.1


BAD = [
    # (change, substrings the one-line message must contain)
    (_drop("string", "length"), ("string.length", "missing", "m")),
    (_set("string", "length", -5.0), ("string.length", "(0, 15000]", "m")),
    (_set("string", "length", math.nan), ("string.length", "nan")),
    (_set("string", "length", "2000 m"), ("string.length", "number", "'2000 m'")),
    (_set("string", "shear_modulus", 79.3), ("string.shear_modulus", "Pa", "[1e+09")),
    (_set("string", "density", math.inf), ("string.density", "kg/m^3")),
    (_set("string", "torsional_damping", -0.1), ("string.torsional_damping", "1/s")),
    (_set("bha", "inertia", 0.0), ("bha.inertia", "kg m^2")),
    (_set("top", "damping", True), ("top.damping", "number")),
    (_set("bit", "coulomb_friction", 0.9), ("mu_sb", "mu_cb", "decreasing")),
    (_set("bit", "coulomb_friction", 0.8), ("mu_sb", "mu_cb", "decreasing")),
    (_set("bit", "velocity_decrease_rate", 0.0), ("bit.velocity_decrease_rate", "s/rad")),
    (_drop("bit", "static_torque"), ("bit.static_torque", "missing")),
    (_set("string", "lenght", 2000.0), ("unknown field string.lenght",)),
    (_set("controller", "kp_si", 900.0), ("controller.kp", "controller.kp_si", "not both")),
    (_set("controller", "ki", 0.0), ("controller.ki", "(0, 7000]")),
    (_set("set_point", "range", [12.0, 2.0]), ("set_point.range", "low < high")),
    (_set("set_point", "range", [2.0]), ("set_point.range", "[low, high]")),
    (_set("set_point", "count", 2.5), ("set_point.count", "whole number")),
    (_set("controller", "convention", "other"), ("controller.convention",)),
    (_both_forms, ("string.polar_moment", "string.outer_diameter", "not both")),
]


@pytest.mark.parametrize("change, words", BAD, ids=[w[0] for _, w in BAD])
def test_bad_field_is_one_line_naming_it(change, words):
    with pytest.raises((ParameterError, TypeError)) as info:
        parse_rig(_mutate(change), where="x.toml: ")
    msg = str(info.value)
    assert "\n" not in msg and msg.startswith("x.toml: ")
    for w in words:
        assert w in msg, (w, msg)


def test_unknown_section_and_bad_toml(tmp_path):
    with pytest.raises(ParameterError, match=r"unknown section \[pipe\]"):
        parse_rig({**_paper_dict(), "pipe": {"length": 1.0}})
    bad = tmp_path / "bad.toml"
    bad.write_text("[string]\nlength = = 3\n")
    with pytest.raises(ParameterError, match="bad.toml: not valid TOML"):
        load_rig(bad)
    with pytest.raises(ParameterError, match="neither a .toml file nor a shipped rig"):
        load_rig("no-such-rig")
    with pytest.raises(ParameterError, match="does not exist"):
        load_rig(tmp_path / "missing.toml")


def test_rig_explorer_frames_come_from_the_rig():
    from drilltutor.explorers import rig_explorer
    from drilltutor.explorers._rig import rig_frame
    from drilltutor.hopf import critical_omega0

    deep = load_rig("deep")
    w_star = critical_omega0(deep.point.gains, params=deep.params).omega0_critical
    below = rig_frame("deep", 0.8 * w_star)
    above = rig_frame("deep", 1.5 * w_star, kp_factor=1.0, ki_factor=1.0)
    assert "linearised at" in below["summary"] and " unstable " in below["summary"]
    assert " stable " in above["summary"]
    t, z = below["data"][0]["x"], below["data"][0]["y"]
    assert len(t) == len(z) > 100 and t[-1] >= 60.0
    assert below["data"][1]["y"] == [0.8 * w_star] * 2
    ex = rig_explorer()
    assert [c.name for c in ex.controls] == ["rig", "omega0", "kp_factor", "ki_factor"]


# ------------------------------------------------------- --rig on the older commands
def _cli_json(argv: list[str]) -> dict:
    import contextlib
    import io
    import json

    from drilltutor.cli import main

    buf = io.StringIO()
    with contextlib.redirect_stdout(buf):
        assert main([*argv, "--json"]) == 0
    return json.loads(buf.getvalue())


def test_rig_flag_gives_the_rigs_parameters_and_gains():
    deep = load_rig("deep")
    out = _cli_json(["params", "--rig", "deep"])
    assert out["normalized"] == pytest.approx(
        {k: v for k, v in deep.params.as_dict().items() if k != "convention"})
    assert (out["kp"], out["omega0"]) == (deep.point.kp, deep.point.omega0)
    assert out["normalized"] != _cli_json(["params"])["normalized"]
    # a flag still wins over the rig's default
    assert _cli_json(["params", "--rig", "deep", "--kp", "0.002"])["kp"] == 0.002


def test_rig_flag_on_the_spectrum_and_hopf_equals_the_library():
    from drilltutor.hopf import critical_omega0
    from drilltutor.spectrum import spectral_verdict

    shallow = load_rig("shallow")
    kp, ki = shallow.point.gains
    out = _cli_json(["spectrum", "--rig", "shallow"])
    v = spectral_verdict(Gains(kp, ki), params=shallow.params)
    assert (out["kp"], out["ki"], out["stable"]) == (kp, ki, v.stable)
    assert out["decay_rate"] == pytest.approx(v.decay_rate, rel=1e-9)
    crit = _cli_json(["hopf", "--rig", "shallow"])
    assert crit["omega0_critical"] == pytest.approx(
        critical_omega0(Gains(kp, ki), params=shallow.params).omega0_critical, rel=1e-9)


def test_rig_paper_equals_the_default_and_simulate_uses_the_rig():
    with_rig, default = (_cli_json(["stability", "--N", "0", *extra])
                         for extra in (["--rig", "paper"], []))
    with_rig.pop("solve_time"), default.pop("solve_time")
    assert with_rig == default
    deep = load_rig("deep")
    sim = _cli_json(["simulate", "--rig", "deep", "--t-end", "5", "--cells", "20"])
    assert (sim["omega0"], sim["kp"], sim["ki"]) == (deep.point.omega0, *deep.point.gains)
