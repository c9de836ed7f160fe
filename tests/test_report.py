"""Tests for drilltutor.report (paper numbers beside ours)."""

from __future__ import annotations

import math
from concurrent.futures import ProcessPoolExecutor

import numpy as np
import pytest

from drilltutor import report as R
from drilltutor.paper import PRINTED
from drilltutor.parameters import LumpedParameters, normalize


@pytest.mark.parametrize("value, digits", [
    (0.87e-3, 2), (7.73e-3, 3), (15.0, 2), (0.2, 1), (28.0, 2), (2.86e-7, 3), (1.12e-2, 3),
    (0.0155, 3), (16.0, 2), (2000.0, 1), (0.17, 2),
])
def test_printed_digits(value, digits):
    assert R.printed_digits(value) == digits


def test_agrees_to_printed():
    assert R.agrees_to_printed(1.57, 1.5742)
    assert R.agrees_to_printed(4.24e-3, 4.2350e-3)
    assert not R.agrees_to_printed(4.24e-3, 4.226e-3)
    assert not R.agrees_to_printed(28.0, 1009.0)
    assert not R.agrees_to_printed(28.0, math.inf)
    # one printed digit: rounding alone would accept 0.16 as "0.2"; 20 % apart is a difference
    assert not R.agrees_to_printed(0.2, 0.1605)
    assert R.agrees_to_printed(0.2, 0.2048)


def test_paper_keys_cover_printed_and_claims():
    keys = R.paper_keys()
    assert set(PRINTED) <= set(keys) and set(R.CLAIMS) <= set(keys)
    reported = {k for _, ks in R.ITEMS.values() for k in ks}
    assert reported == set(keys)


def test_norm_item_agrees_and_flags_E1():
    comps, data = R._item_norm(R.resolution(True))
    assert {c.key for c in comps} == {k for k in PRINTED if k.startswith("tab:normParameters/")}
    assert all(c.agrees for c in comps)
    g = next(c for c in comps if c.key.endswith("/g"))
    consistent = normalize(convention="consistent").g
    assert "E1" in g.reason and f"{consistent:.4g}" in g.reason
    assert data["rows"][0][0] == "parameter"


def test_limits_item():
    comps, data = R._item_limits(R.resolution(True))
    by = {c.key: c for c in comps}
    assert by["eq:alphamax/mu_max"].agrees and by["sec:kp/kp_bound"].agrees
    assert data["kp_bound"] == pytest.approx(normalize().g, rel=1e-12)
    assert "exactly" in by["sec:kp/kp_bound"].reason


def test_alpha_item_printed_form_reproduces_table():
    comps, data = R._item_alpha(R.resolution(True))
    printed = [c for c in comps if c.form.startswith("printed")]
    rigorous = [c for c in comps if c.form.startswith("rigorous")]
    assert len(printed) == len(rigorous) == 5
    # a known answer: Corollary 1 as printed, with the derived matrices, gives tab:alpha
    assert all(c.agrees for c in printed), [(c.key, c.ours) for c in printed]
    for c in rigorous:
        assert c.agrees or c.reason.startswith("differs")
        assert c.ours <= data["mu_max"] * (1 + 1e-9)


def test_dpm_response_solves_the_boundary_value_problem():
    """Rebuild the mode shape from H_DPM and check eq:topTorsion / eq:bottomTorsion."""
    w = np.array([0.3, 1.7, 6.0, 40.0])
    for conv in ("paper", "consistent"):
        p = normalize(convention=conv)
        s = 1j * w
        u = 1.0
        phi1 = R._dpm_response(w, conv) * u
        lam = np.sqrt(s * (s + p.gamma_t)) / p.c
        C, Sh = np.cosh(lam), np.sinh(lam) / lam
        # unknowns a = phi(0), b = phi_x(0): top b = g s a - u_scale u; phi(1) = a C + b Sh
        a = (phi1 + p.u_scale * u * Sh) / (C + p.g * s * Sh)
        b = p.g * s * a - p.u_scale * u
        phix1 = a * lam**2 * Sh + b * C
        assert np.allclose(a * C + b * Sh, phi1, rtol=1e-10)
        assert np.allclose(s**2 * phi1, -p.alpha1 * phix1, rtol=1e-8, atol=1e-14)


def test_lpm_response_solves_the_two_inertia_model():
    q = LumpedParameters()
    w = np.array([0.2, 1.7, 9.0])
    s = 1j * w
    pb = R._lpm_response(w)
    pr = pb * (q.I_b * s**2 + (q.lambda_b + q.d_b) * s + q.k) / (q.lambda_b * s + q.k)
    u = q.I_r * s**2 * pr + q.lambda_r * s * (pr - pb) + q.k * (pr - pb) + q.d_r * s * pr
    assert np.allclose(u, 1.0, rtol=1e-10)


def test_bode_item_resonances():
    comps, data = R._item_bode(R.resolution(True))
    by = {c.key: c for c in comps}
    ref = math.sqrt(LumpedParameters().k / LumpedParameters().I_b)
    assert data["sqrt_k_over_Ib"] == pytest.approx(ref)
    lpm = by["fig:bodeModels/resonance_LPM"].ours
    assert 0.9 * ref < lpm < 1.2 * ref
    assert all(np.all(np.isfinite(H)) for H in data["H"].values())


def test_failed_item_yields_error_entries(monkeypatch):
    def boom(res):
        raise RuntimeError("solver exploded")

    keys = R.ITEMS["fig:bodeModels"][1]
    monkeypatch.setitem(R.ITEMS, "fig:bodeModels", (boom, keys))
    r = R._run_item("fig:bodeModels", True)
    assert r.error == "RuntimeError: solver exploded"
    assert [c.key for c in r.comparisons] == list(keys)
    assert all(c.error and c.ours is None and c.agrees is None for c in r.comparisons)
    js = R.numbers_json(list(r.comparisons))
    assert {e["key"] for e in js["errors"]} == set(keys)
    assert js["summary"]["errors"] == len(keys)


def test_unknown_item_rejected():
    with pytest.raises(ValueError, match="unknown item"):
        R.run_items(["nope"], progress=False)


def test_run_items_with_process_pool_matches_serial():
    names = ["tab:normParameters", "fig:bodeModels"]
    serial = R.run_items(names, quick=True, progress=False)
    with ProcessPoolExecutor(max_workers=1) as ex:
        pooled = R.run_items(names, quick=True, progress=False, executor=ex)
    for n in names:
        assert [c.ours for c in serial[n].comparisons] == [c.ours for c in pooled[n].comparisons]


def test_transfer_functions_match_the_frequency_module():
    """Second derivation (drilltutor.frequency / lumped, written independently)."""
    freq = pytest.importorskip("drilltutor.frequency")
    lumped = pytest.importorskip("drilltutor.lumped")
    if not (hasattr(freq, "H_DPM") and hasattr(lumped, "H_LPM")):
        pytest.skip("frequency API not available")
    w = np.logspace(-2, 2, 50)
    for conv in ("paper", "consistent"):
        theirs = freq.H_DPM(1j * w, normalize(convention=conv))
        assert np.allclose(R._dpm_response(w, conv), theirs, rtol=1e-9, atol=0)
    assert np.allclose(R._lpm_response(w), lumped.H_LPM(1j * w), rtol=1e-9, atol=0)
