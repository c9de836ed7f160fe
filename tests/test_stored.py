"""The stored results under book/data: written by the library's command, current, read back whole.

Each shipped file is re-made in part (a slice of the same computation, same arguments) and
compared with the stored values; a change in the library that moves a stored number fails here
until ``python -m drilltutor.experiments store NAME --out book/data`` is run again.
"""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pytest

from drilltutor import PAPER_POINT, OperatingPoint
from drilltutor.errors import ParameterError
from drilltutor.experiments import load_stored, stored
from drilltutor.experiments.__main__ import main

DATA = Path(__file__).resolve().parents[1] / "book" / "data"
RTOL = 1e-4  # the book prints at most four significant digits of these numbers


def _doc(name):
    return json.loads((DATA / f"{name}.json").read_text())


@pytest.mark.parametrize("name", sorted(stored.ENTRIES))
def test_shipped_files_record_the_command_that_made_them(name):
    doc = _doc(name)
    assert doc["name"] == name and doc["format"] == stored.FORMAT
    assert doc["made_by"] == f"python -m drilltutor.experiments store {name}"


def test_two_sided_row_solved_again_gives_the_stored_row():
    ts = load_stored(DATA / "two_sided.json")
    assert ts.kps.tolist() == list(stored.TWO_SIDED_KPS)
    assert ts.kis.tolist() == list(stored.TWO_SIDED_KIS)
    assert ts.mu_asked == float(f"{np.median(ts.exact_rates):.2g}")
    row = 2
    again = stored.two_sided(ts.kps[row:row + 1], ts.kis, (0, 6), mu=ts.mu_asked)
    np.testing.assert_allclose(again.exact_rates[0], ts.exact_rates[row], rtol=1e-9)
    for mine, theirs in ((again.at_zero, ts.at_zero), (again.at_mu, ts.at_mu)):
        for m in mine.maps:
            st = theirs.maps[m.N]
            assert st.N == m.N and st.mu == m.mu
            assert st.verdicts[row].tolist() == m.verdicts[0].tolist()
            assert st.exact[row].tolist() == m.exact[0].tolist()
    # the soundness the chapter states: no certified cell outside the exact region
    assert sum(ts.at_zero.certified_but_unstable) + sum(ts.at_mu.certified_but_unstable) == 0


def test_kpki_map_row_solved_again_gives_the_stored_row():
    from drilltutor.experiments import _engines as E
    from drilltutor.experiments.linear import _true_ok_job

    fig6 = load_stored(DATA / "kpki_map.json")
    assert fig6.kps.size == fig6.kis.size == stored.KPKI_POINTS and fig6.mu_fraction == 0.99
    row = 3
    kp = float(fig6.kps[row])
    for form, st in (("printed", fig6.printed), ("rigorous", fig6.rigorous)):
        again = E.stability_map([kp], fig6.kis, 5, form, 0.99)
        assert (st.N, st.form, st.mu) == (again.N, again.form, again.mu)
        assert again.verdicts[0].tolist() == st.verdicts[row].tolist()
    assert _true_ok_job((kp, tuple(fig6.kis.tolist()), 0.99)) == fig6.true_ok[row].tolist()
    # the rigorous form never certifies a cell the spectrum rejects
    assert not np.any(fig6.rigorous.feasible & ~fig6.true_ok)


def test_methods_stick_row_solved_again_gives_the_stored_row():
    from drilltutor.sharp import run_method

    mt = load_stored(DATA / "methods.json")
    assert [r.method for r in mt.rows] == list(stored.METHODS)
    assert mt.N == 5 and mt.point == PAPER_POINT
    assert mt.simulation is not None and mt.attractor == mt.simulation.worst
    row = mt.rows[0]
    again = run_method(5, PAPER_POINT, "stick")
    assert again.verdict == row.verdict
    assert math.isclose(again.bound_H, row.bound_H, rel_tol=RTOL)
    assert math.isclose(row.ratio, row.bound_H / mt.attractor, rel_tol=1e-12)
    assert not any(r.below for r in mt.rows)


def test_bound_sweep_attractor_simulated_again_gives_the_stored_one():
    from drilltutor.sharp import simulated_attractor

    sw = load_stored(DATA / "bound_sweep.json")
    assert [q.omega0 for q in sw.points] == list(stored.SWEEP_OMEGA0)
    assert all(b.point == q for b, q in zip(sw.best, sw.points, strict=True))
    # the cheapest slice: one set point's simulations, one initial condition
    q = sw.points[-1]
    again = simulated_attractor(q, ics=("rest",))
    assert math.isclose(again.max_H["rest"], sw.attractors[-1].max_H["rest"],
                        rel_tol=RTOL, abs_tol=1e-9)
    # every certified ball contains its simulated attractor
    assert all(b.bound_H > a.worst for b, a in zip(sw.best, sw.attractors, strict=True))


def test_store_and_load_round_trip(tmp_path, monkeypatch):
    small = stored.two_sided([0.0, 0.1], [1.0, 10.0], (0,), mu=0.05)
    monkeypatch.setitem(stored.ENTRIES, "two_sided", lambda: small)
    assert main(["store", "two_sided", "--out", str(tmp_path)]) == 0
    back = load_stored(tmp_path / "two_sided.json")
    assert np.array_equal(back.exact_rates, small.exact_rates) and back.mu_asked == 0.05
    for a, b in zip(back.at_zero.maps + back.at_mu.maps, small.at_zero.maps + small.at_mu.maps,
                    strict=True):
        assert (a.N, a.mu, a.form) == (b.N, b.mu, b.form)
        assert np.array_equal(a.verdicts, b.verdicts) and np.array_equal(a.exact, b.exact)
        assert np.array_equal(a.certified, b.certified)


def test_bad_names_and_files_are_refused(tmp_path):
    with pytest.raises(ParameterError, match="name must be one of"):
        stored.compute("nope")
    bad = tmp_path / "x.json"
    bad.write_text(json.dumps({"format": 1, "name": "nope", "data": {}}))
    with pytest.raises(ParameterError, match="path must be a file written by"):
        load_stored(bad)
    with pytest.raises(SystemExit) as e:
        main(["store", "nope"])
    assert e.value.code == 2


def test_operating_points_survive_the_file():
    d = stored._pt(OperatingPoint(7.5, 2e-3, 3.0))
    assert stored._point(json.loads(json.dumps(d))) == OperatingPoint(7.5, 2e-3, 3.0)



# --- rigs: chapter "Your own drill string" -------------------------------------------------


def _assert_same_json(mine, theirs, where="analysis"):
    """Equal JSON trees: numbers within RTOL, everything else exactly."""
    if isinstance(theirs, dict):
        assert sorted(mine) == sorted(theirs), where
        for k in theirs:
            if k != "seconds":  # wall time
                _assert_same_json(mine[k], theirs[k], f"{where}.{k}")
    elif isinstance(theirs, list):
        assert len(mine) == len(theirs), where
        for i, (x, y) in enumerate(zip(mine, theirs, strict=True)):
            _assert_same_json(x, y, f"{where}[{i}]")
    elif isinstance(theirs, float) and not isinstance(mine, bool):
        assert isinstance(mine, (int, float)), where
        assert math.isclose(mine, theirs, rel_tol=RTOL, abs_tol=1e-12), (where, mine, theirs)
    else:
        assert type(mine) is type(theirs) and mine == theirs, (where, mine, theirs)


def test_rigs_shallow_analysed_again_gives_the_stored_analysis():
    from drilltutor import analyze as A
    from drilltutor.rig import load_rig, shipped_rigs

    R = load_stored(DATA / "rigs.json")
    assert list(R) == list(shipped_rigs())
    for name, a in R.items():  # the file's arguments: each rig at its own set point, N = 3
        assert a.rig == load_rig(name)  # a changed rig file makes the stored one stale
        assert a.options == A.AnalyzeOptions(N=stored.RIGS_N)
        assert [q.omega0 for q in a.set_points] == [a.rig.point.omega0]
        # what the chapter's prose states: stick-slip below the critical speed, bound holds
        q = a.set_points[0]
        assert q.omega0 < a.summary.critical["omega0_critical"] and q.attractor["sustained"]
        assert q.bound_holds and q.bound["bound_H"] > q.attractor["max_H"]
    # the cheapest rig analysed again, whole (a few seconds), with the same arguments
    st = R["shallow"]
    again = A.analyze("shallow", [st.rig.point.omega0], options=st.options)
    _assert_same_json(again.as_json(), st.as_json())


def test_rigs_comparison_catches_a_moved_number():
    # the comparison above can fail: a moved number is caught
    a = load_stored(DATA / "rigs.json")["paper"].as_json()
    b = json.loads(json.dumps(a))
    b["set_points"][0]["bound"]["bound_H"] *= 1 + 10 * RTOL
    _assert_same_json(a, json.loads(json.dumps(a)))
    with pytest.raises(AssertionError):
        _assert_same_json(b, a)
# ---------------------------------------------------------------------------- paper_numbers
def test_paper_numbers_cheap_items_computed_again_give_the_stored_rows():
    from drilltutor import report

    pn = load_stored(DATA / "paper_numbers.json")
    assert pn.quick is True and list(pn.items) == list(report.ITEMS)
    assert {c.key for c in pn.comparisons} == set(report.paper_keys())
    assert not any(c.error for c in pn.comparisons)
    # the file's own summary is the one of the rows it holds
    summary = _doc("paper_numbers")["data"]["summary"]
    assert report.numbers_json(pn.comparisons)["summary"] == summary
    again = stored.paper_numbers(names=stored.PAPER_NUMBERS_CHEAP)
    assert list(again.items) == list(stored.PAPER_NUMBERS_CHEAP)
    for name, rows in again.items.items():
        assert stored.paper_numbers_mismatches(pn.items[name], rows, RTOL) == []


def test_paper_numbers_mismatches_name_what_moved():
    from dataclasses import replace

    from drilltutor import report

    rows = report.run_items(["fig:bodeModels"], quick=True, progress=False)["fig:bodeModels"]
    rows = rows.comparisons
    assert stored.paper_numbers_mismatches(rows, rows) == []
    moved = (replace(rows[0], ours=rows[0].ours * (1 + 1e-3)),) + rows[1:]
    (line,) = stored.paper_numbers_mismatches(rows, moved)
    assert line.startswith(f"{rows[0].key} (") and "ours" in line
    worded = (replace(rows[0], reason="other"),) + rows[1:]
    assert "reason" in stored.paper_numbers_mismatches(rows, worded)[0]
    assert "keys" in stored.paper_numbers_mismatches(rows, rows[:1])[0]


def test_paper_numbers_round_trip_and_failed_items_are_refused(tmp_path, monkeypatch):
    from drilltutor import report

    small = stored.paper_numbers(names=("tab:normParameters", "fig:bodeModels"))
    monkeypatch.setitem(stored.ENTRIES, "paper_numbers", lambda: small)
    assert main(["store", "paper_numbers", "--out", str(tmp_path)]) == 0
    back = load_stored(tmp_path / "paper_numbers.json")
    assert back == small and back.comparisons == small.comparisons

    def boom(res):
        raise ValueError("no")

    monkeypatch.setitem(report.ITEMS, "fig:bodeModels", (boom, report.ITEMS["fig:bodeModels"][1]))
    with pytest.raises(RuntimeError, match="fig:bodeModels: ValueError: no"):
        stored.paper_numbers(names=("fig:bodeModels",))


# --- pi_design (chapter 11) and necessary_radius (chapter "Beyond the paper") ---------------

def test_pi_design_point_solved_again_gives_the_stored_one():
    from drilltutor import practical as pr

    pd = load_stored(DATA / "pi_design.json")
    assert pd.N == 5 and pd.omega0 == PAPER_POINT.omega0 and pd.options == stored.PI_CONFIGS
    assert all(c.parameter == "ki" and c.values == stored.PI_KIS for c in pd.ki_curves.values())
    kps = stored.pi_kp_values()
    assert all(c.parameter == "kp" and c.values == kps for c in pd.kp_curves.values())
    # one point of the stick-valid kp curve (the chapter itself solves a fixed-tau0 point again)
    curve = pd.kp_curves["stick"]
    st = curve.bounds[-1]
    again = pr.practical_bound(5, OperatingPoint(pd.omega0, curve.values[-1], stored.PI_KI_FOR_KP),
                               options=pd.options["stick"])
    assert again.verdict == st.verdict and again.n_solves == st.n_solves
    assert math.isclose(again.X_bound, st.X_bound, rel_tol=RTOL)
    assert math.isclose(again.tau0, st.tau0, rel_tol=1e-12)
    # a finite bound exactly where the verdict certifies one, at the point it names
    for curves in (pd.ki_curves, pd.kp_curves):
        for c in curves.values():
            for v, b in zip(c.values, c.bounds, strict=True):
                assert (b.verdict == "feasible") == math.isfinite(b.X_bound)
                assert getattr(b, c.parameter) == v and b.omega0 == pd.omega0


def test_pi_design_survives_the_file(tmp_path, monkeypatch):
    configs = {"paper_tau0": stored.PI_CONFIGS["paper_tau0"]}
    small = stored.pi_design(kis=(0.5,), kps=(0.0,), configs=configs)
    monkeypatch.setitem(stored.ENTRIES, "pi_design", lambda: small)
    back = load_stored(stored.store("pi_design", tmp_path))
    assert back.options == small.options and (back.N, back.omega0) == (small.N, small.omega0)
    for mine, theirs in ((back.ki_curves, small.ki_curves), (back.kp_curves, small.kp_curves)):
        for k, c in theirs.items():
            b, a = mine[k].bounds[0], c.bounds[0]
            assert mine[k].values == c.values and mine[k].parameter == c.parameter
            # NaN (stick_gap of an uncertified bound) compares equal through its JSON text
            assert json.dumps(a.as_dict()) == json.dumps(b.as_dict())
            assert a.tau0_trace == b.tau0_trace
    assert back.ki_curves["paper_tau0"].bounds[0].verdict == "feasible"


def test_necessary_radius_from_rest_alone_stays_below_the_stored_one():
    from drilltutor import mu_max, sharp

    nec = load_stored(DATA / "necessary_radius.json")
    assert (nec.N, nec.poles, nec.ics) == (5, (), ("rest", "perturbed", "large"))
    assert math.isclose(nec.tau0, 0.97 * 2 * mu_max(PAPER_POINT), rel_tol=1e-12)
    assert math.isfinite(nec.rho) and nec.rho > 0
    # the cheapest slice: the same SDP on the run from rest only (one of the three simulations);
    # fewer trajectories can only lower the radius (up to the solver's accuracy)
    rest = sharp.necessary_radius(5, PAPER_POINT, every=stored.NECESSARY_EVERY, ics=("rest",))
    assert 0 < rest.samples < nec.samples
    assert rest.rho <= nec.rho * (1 + 1e-3)
