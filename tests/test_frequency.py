"""H_DPM against a finite-difference boundary-value solve; Bode data of fig:bodeModels."""

from __future__ import annotations

import numpy as np
import pytest

from drilltutor.frequency import (
    H_DPM,
    H_DPM_normalized,
    bode,
    bode_models,
    dpm_speed_dc_gain,
    phase_crossings,
    resonances,
)
from drilltutor.lumped import H_LPM, lpm_poles
from drilltutor.parameters import normalize

P = normalize()


def fd_bvp(s, p, nodes=4001):
    """phi'' = lambda^2 phi, phi'(0) = g s phi(0) - 1, s^2 phi(1) = -alpha1 phi'(1)
    (second-order central differences with ghost nodes); returns phi(1)."""
    N = nodes - 1
    h = 1.0 / N
    lam2 = s * (s + p.gamma_t) / p.c**2
    A = np.zeros((nodes, nodes), dtype=complex)
    b = np.zeros(nodes, dtype=complex)
    i = np.arange(1, N)
    A[i, i - 1] = A[i, i + 1] = 1 / h**2
    A[i, i] = -2 / h**2 - lam2
    # ghost phi_{-1} = phi_1 - 2 h (g s phi_0 - 1)
    A[0, 0] = (-2 - 2 * h * p.g * s) / h**2 - lam2
    A[0, 1] = 2 / h**2
    b[0] = -2 * h / h**2
    # ghost phi_{N+1} = phi_{N-1} + 2 h phi'(1), phi'(1) = -s^2 phi_N / alpha1
    A[N, N - 1] = 2 / h**2
    A[N, N] = (-2 - 2 * h * s**2 / p.alpha1) / h**2 - lam2
    from scipy.linalg import solve_banded

    ab = np.zeros((3, nodes), dtype=complex)
    ab[0, 1:] = np.diag(A, 1)
    ab[1] = np.diag(A)
    ab[2, :-1] = np.diag(A, -1)
    return solve_banded((1, 1), ab, b)[-1]


@pytest.mark.parametrize("s", [0.3j, 2.0j, 3.64j, 9.0j, 0.5 + 1.0j, -0.05 + 5.0j])
@pytest.mark.parametrize("convention", ["paper", "consistent"])
def test_closed_form_matches_finite_differences(s, convention):
    p = normalize(convention=convention)
    ref = fd_bvp(s, p)
    got = H_DPM_normalized(s, params=p)
    assert abs(got - ref) < 1e-5 * abs(ref), (got, ref)  # tolerance: FD error ~ (lambda h)^2


def test_low_frequency_limit_and_scaling():
    eps = 1e-7j
    assert (eps * H_DPM(eps)).real == pytest.approx(dpm_speed_dc_gain(), rel=1e-5)
    assert dpm_speed_dc_gain() == pytest.approx(P.u_scale / (P.g + P.gamma_t / P.c**2))
    assert H_DPM(2j) == pytest.approx(P.u_scale * H_DPM_normalized(2j))
    with pytest.raises(ValueError, match="pole"):
        H_DPM(0.0)


def test_branch_of_square_root_does_not_matter():
    s = np.array([0.7 + 3j, 2j, -0.1 + 8j])
    lam = np.sqrt(s * (s + P.gamma_t)) / P.c
    # the formula is even in lambda: evaluate with -lambda explicitly
    ch, sh = np.cosh(-lam), np.sinh(-lam)
    den = -lam * (s**2 * ch - P.alpha1 * lam * sh) + P.g * s * (s**2 * sh - P.alpha1 * lam * ch)
    assert np.allclose(-P.alpha1 * lam / den, H_DPM_normalized(s, params=P), rtol=1e-12)


def test_bode_models_and_resonances():
    data = bode_models()
    assert set(data) == {"DPM", "LPM", "LPM2"}
    for d in data.values():
        assert np.all(np.isfinite(d.magnitude_db)) and np.all(np.isfinite(d.phase_deg))
        assert d.phase_deg[0] == pytest.approx(-90.0, abs=5.0)  # integrator at low frequency
    # LPM: one resonance, at the imaginary part of its complex poles (~ sqrt(k / I_b))
    r_lpm = resonances(data["LPM"])
    assert r_lpm.size == 1
    assert r_lpm[0] == pytest.approx(abs(lpm_poles()[-1].imag), rel=0.05)
    # DPM: many resonances, about pi c apart at high frequency (round trip 2 / c)
    r_dpm = resonances(data["DPM"])
    assert r_dpm.size >= 10
    assert np.diff(r_dpm)[-3:] == pytest.approx(np.pi * P.c, rel=0.02)
    assert resonances(data["LPM2"]).size == 0
    # the DPM phase keeps falling like a delay 1/c (phase ~ -omega / c)
    d = data["DPM"]
    slope = np.polyfit(d.omega[d.omega > 50], np.radians(d.phase_deg[d.omega > 50]), 1)[0]
    assert slope == pytest.approx(-1.0 / P.c, rel=0.02)


def test_phase_crossings_of_minus_180():
    w = np.logspace(-2, 2, 20001)
    cr = phase_crossings(lambda s: H_DPM(s), w)
    assert cr.size >= 9
    H = H_DPM(1j * cr)
    assert np.allclose(np.angle(H, deg=True) % 360, 180.0, atol=1e-6)
    # and they agree with the unwrapped Bode phase: odd multiples of -180
    d = bode(lambda s: H_DPM(s), w)
    ph = np.interp(cr, d.omega, d.phase_deg)
    k = (ph + 180) / 360
    assert np.allclose(k, np.round(k), atol=1e-3)
    # the LPM crosses -180 exactly once (its phase falls from -90 to -360 past one resonance)
    assert phase_crossings(lambda s: H_LPM(s), w).size == 1


def test_bode_rejects_bad_grids():
    with pytest.raises(ValueError, match="omega"):
        bode(lambda s: H_DPM(s), [1.0, 0.5])
    with pytest.raises(ValueError, match="coarse"):
        bode(lambda s: H_DPM(s), np.linspace(0.1, 100, 20))


def test_bode_from_response_matches_bode_and_checks_input():
    from drilltutor.frequency import H_DPM, bode, bode_from_response

    w = np.logspace(-1, 1, 4001)
    a = bode(lambda s: H_DPM(s), w, "DPM")
    b = bode_from_response(H_DPM(1j * w), w, "DPM")
    np.testing.assert_array_equal(a.magnitude_db, b.magnitude_db)
    np.testing.assert_array_equal(a.phase_deg, b.phase_deg)
    with pytest.raises(ValueError, match="one value per frequency"):
        bode_from_response(H_DPM(1j * w[:-1]), w)
    with pytest.raises(ValueError, match="too coarse"):
        bode_from_response(H_DPM(1j * np.logspace(-1, 2, 20)), np.logspace(-1, 2, 20))
