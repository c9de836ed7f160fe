"""A second, independent derivation of the transfer functions of the paper's Fig. 4.

``H_LPM`` (the paper's Eq. (1), ``u1 -> Phi_b``, ``T = 0``) and ``H_DPM`` (the paper's
Eqs. (3a), (4a), (5a), ``u1 -> Phi(L)``, ``T = 0``) are written here in closed form, checked
against the equations they come from, and compared with :mod:`drilltutor.frequency` and
:mod:`drilltutor.lumped`: a broken ``frequency`` or ``lumped`` module fails here.
"""

from __future__ import annotations

import numpy as np
import pytest

from drilltutor import experiments as X
from drilltutor.frequency import H_DPM
from drilltutor.lumped import H_LPM
from drilltutor.parameters import LumpedParameters, normalize

W = np.logspace(-2, 2, 200)


def lpm_closed_form(w: np.ndarray) -> np.ndarray:
    """H_LPM(j w) from the two-inertia model with T = 0 (u1 -> Phi_b)."""
    q = LumpedParameters()
    s = 1j * np.asarray(w, dtype=float)
    top = q.I_r * s**2 + (q.lambda_r + q.d_r) * s + q.k
    bot = q.I_b * s**2 + (q.lambda_b + q.d_b) * s + q.k
    return (q.lambda_b * s + q.k) / (top * bot - (q.lambda_r * s + q.k) * (q.lambda_b * s + q.k))


def dpm_closed_form(w: np.ndarray, convention: str = "consistent") -> np.ndarray:
    """H_DPM(j w) (u1 -> Phi(L)), T = 0.

    With ``phi = a cosh(lam x) + b sinh(lam x) / lam``, ``lam^2 = s (s + gamma_t) / c^2``,
    the top condition ``b = g s a - u_scale u1`` and the bottom one
    ``s^2 phi(1) = -alpha1 phi_x(1)`` give ``phi(1) = alpha1 u_scale u1 / Delta_0(s)`` with
    ``Delta_0 = alpha1 (lam^2 Sh + g s C) + s^2 (C + g s Sh)`` (``C = cosh lam``,
    ``Sh = sinh(lam) / lam``).
    """
    p = normalize(convention=convention)
    s = 1j * np.asarray(w, dtype=float)
    lam = np.sqrt(s * (s + p.gamma_t)) / p.c
    C, Sh = np.cosh(lam), np.sinh(lam) / lam
    delta0 = p.alpha1 * (lam**2 * Sh + p.g * s * C) + s**2 * (C + p.g * s * Sh)
    return p.alpha1 * p.u_scale / delta0


@pytest.mark.parametrize("convention", ["paper", "consistent"])
def test_dpm_closed_form_solves_the_boundary_value_problem(convention):
    """Rebuild the mode shape from the closed form and check the top and bottom conditions."""
    w = np.array([0.3, 1.7, 6.0, 40.0])
    p = normalize(convention=convention)
    s = 1j * w
    u = 1.0
    phi1 = dpm_closed_form(w, convention) * u
    lam = np.sqrt(s * (s + p.gamma_t)) / p.c
    C, Sh = np.cosh(lam), np.sinh(lam) / lam
    # unknowns a = phi(0), b = phi_x(0): top b = g s a - u_scale u; phi(1) = a C + b Sh
    a = (phi1 + p.u_scale * u * Sh) / (C + p.g * s * Sh)
    b = p.g * s * a - p.u_scale * u
    phix1 = a * lam**2 * Sh + b * C
    assert np.allclose(a * C + b * Sh, phi1, rtol=1e-10)
    assert np.allclose(s**2 * phi1, -p.alpha1 * phix1, rtol=1e-8, atol=1e-14)


def test_lpm_closed_form_solves_the_two_inertia_model():
    q = LumpedParameters()
    w = np.array([0.2, 1.7, 9.0])
    s = 1j * w
    pb = lpm_closed_form(w)
    pr = pb * (q.I_b * s**2 + (q.lambda_b + q.d_b) * s + q.k) / (q.lambda_b * s + q.k)
    u = q.I_r * s**2 * pr + q.lambda_r * s * (pr - pb) + q.k * (pr - pb) + q.d_r * s * pr
    assert np.allclose(u, 1.0, rtol=1e-10)


@pytest.mark.parametrize("convention", ["paper", "consistent"])
def test_frequency_H_DPM_matches_the_closed_form(convention):
    theirs = np.asarray(H_DPM(1j * W, params=normalize(convention=convention)))
    assert theirs.shape == W.shape
    assert np.allclose(theirs, dpm_closed_form(W, convention), rtol=1e-9, atol=0)


def test_lumped_H_LPM_matches_the_closed_form():
    theirs = np.asarray(H_LPM(1j * W))
    assert theirs.shape == W.shape
    assert np.allclose(theirs, lpm_closed_form(W), rtol=1e-9, atol=0)


def test_fig4_experiment_uses_the_same_responses():
    r = X.bode_models(X.QUICK)
    assert np.allclose(r.H_dpm, dpm_closed_form(r.w, "consistent"), rtol=1e-9, atol=0)
    assert np.allclose(r.H_dpm_paper, dpm_closed_form(r.w, "paper"), rtol=1e-9, atol=0)
    assert np.allclose(r.H_lpm, lpm_closed_form(r.w), rtol=1e-9, atol=0)
    # the first resonance of the closed form lies in the same grid cell as the experiment's
    m = np.abs(lpm_closed_form(r.w)) * r.w
    sel = r.w > 0.05
    i = np.nonzero((m[sel][1:-1] > m[sel][:-2]) & (m[sel][1:-1] >= m[sel][2:]))[0][0] + 1
    w_sel = r.w[sel]
    assert w_sel[i - 1] <= r.resonance_lpm <= w_sel[i + 1]
