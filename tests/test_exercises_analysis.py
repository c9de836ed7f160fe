"""Checkers of chapters 6-10: each fed a right and a wrong answer."""

from __future__ import annotations

import math

import numpy as np
import pytest

import drilltutor.exercises as ex
from drilltutor import Gains, kp_delay_bound, mu_max, normalize

P = normalize()


def _ok(fb):
    assert fb.correct is True, fb.message
    assert isinstance(fb.message, str) and fb.message


def _bad(fb):
    assert fb.correct is False, fb.message
    assert isinstance(fb.message, str) and fb.message


@pytest.mark.parametrize("k", [0, 1, 4])
def test_legendre_norm(k):
    _ok(ex.check_legendre_norm(1.0 / (2 * k + 1), k=k))
    if k > 0:
        _bad(ex.check_legendre_norm(1.0, k=k))  # "orthonormal" is wrong for k > 0


def test_bessel_gap_exp():
    # N = 0: int e^{2x} - (int e^x)^2 = (e^2 - 1)/2 - (e - 1)^2, computed by hand here
    gap0 = (math.e**2 - 1) / 2 - (math.e - 1) ** 2
    _ok(ex.check_bessel_gap_exp(gap0, N=0))
    _bad(ex.check_bessel_gap_exp(2 * gap0, N=0))
    _bad(ex.check_bessel_gap_exp(gap0, N=1))  # the gap shrinks with N


def test_ell_matrix():
    # row k = derivative of L_k: L_1' = 2 L_0, L_2' = 6 L_1 (L_2 = 6x^2 - 6x + 1)
    right = np.array([[0.0, 0.0, 0.0], [2.0, 0.0, 0.0], [0.0, 6.0, 0.0]])
    _ok(ex.check_ell_matrix(right, N=2))
    _bad(ex.check_ell_matrix(right.T, N=2))  # the Appendix's index order


def test_lemma_L():
    from drilltutor.legendre import numeric

    right = numeric.L_N(2, P.c, P.gamma_t)
    _ok(ex.check_lemma_L(right, N=2))
    blocks = np.kron(np.eye(3), np.ones((2, 2)))
    printed = right - P.gamma_t * blocks  # the printed minus sign on gamma_t / 2
    _bad(ex.check_lemma_L(printed, N=2))


def test_mu_max_and_tau0():
    kp = 1e-3
    closed = P.c / 2 * math.log(abs((1 + P.c * (P.g + kp)) / (1 - P.c * (P.g + kp))))
    _ok(ex.check_mu_max(closed, gains=Gains(kp=kp)))
    _bad(ex.check_mu_max(2 * closed, gains=Gains(kp=kp)))
    _ok(ex.check_tau0_limit(2 * mu_max(Gains(kp=kp), params=P), gains=Gains(kp=kp)))
    _bad(ex.check_tau0_limit(mu_max(Gains(kp=kp), params=P), gains=Gains(kp=kp)))


def test_theorem1_certificate_is_verified_not_compared():
    from drilltutor import theorem1 as t1

    cert = t1.stability(2, Gains(1e-3, 10.0), params=P)
    assert cert.feasible
    _ok(ex.check_theorem1_certificate(cert, N=2))
    # a positive multiple is as valid (the LMIs are homogeneous): verified, not compared
    _ok(ex.check_theorem1_certificate(
        (3 * cert.P, 3 * np.asarray(cert.S), 3 * np.asarray(cert.R), 3 * cert.Q), N=2))
    # the tuple itself times 3 repeats it: refused with a message, not a crash
    _bad(ex.check_theorem1_certificate((cert.P, 3 * cert.S, cert.R, cert.Q), N=2))
    _bad(ex.check_theorem1_certificate((-cert.P, cert.S, cert.R, cert.Q), N=2))
    _bad(ex.check_theorem1_certificate((np.eye(3), cert.S, cert.R, cert.Q), N=2))


def test_decay_rate():
    from drilltutor import theorem1 as t1

    mu = t1.decay_rate(1, Gains(1e-3, 10.0), tol=1e-6, params=P).mu
    _ok(ex.check_decay_rate(mu, N=1, gains=Gains(1e-3, 10.0)))
    _bad(ex.check_decay_rate(mu_max(Gains(kp=1e-3), params=P), N=1))  # N = 1 is well below mu_max


def test_cfl_and_diffusion():
    dt = 0.5 / (P.c * 80)
    _ok(ex.check_cfl_number(0.5, cells=80, dt=dt))
    _bad(ex.check_cfl_number(1.0, cells=80, dt=dt))
    _ok(ex.check_upwind_diffusion(P.c / 80 * 0.25, cells=80, nu=0.5))
    _bad(ex.check_upwind_diffusion(P.c / 80 * 0.5, cells=80, nu=0.5))


def test_critical_speed():
    from drilltutor import hopf

    w = hopf.critical_omega0(Gains(1e-3, 10.0)).omega0_critical
    _ok(ex.check_critical_omega0(w, gains=Gains(1e-3, 10.0)))
    _bad(ex.check_critical_omega0(2 * w, gains=Gains(1e-3, 10.0)))


def test_x_bound():
    _ok(ex.check_x_bound(20.0, v_max=1e4, eps1=25.0))
    _bad(ex.check_x_bound(400.0, v_max=1e4, eps1=25.0))  # V_max / eps_1 without the square root
    with pytest.raises(ValueError):
        ex.check_x_bound(1.0, v_max=-1.0, eps1=25.0)


def test_sector_condition():
    fr = P.friction
    small = 0.1 * fr.T_sb * fr.mu_sb  # a stuck bit held by a small torque
    # Lemma 3's T_min^2 <= T^2 fails for a stuck bit held by a small torque
    _ok(ex.check_sector_condition(False, theta=0.0, torque=small, condition="lower"))
    _bad(ex.check_sector_condition(True, theta=0.0, torque=small, condition="lower"))
    # theta (T - Tmin) = 0
    _ok(ex.check_sector_condition(True, theta=0.0, torque=small, condition="stick_minus"))
    _ok(ex.check_sector_condition(True, theta=3.0, torque=fr.T_max, condition="sign"))
    _bad(ex.check_sector_condition(True, theta=3.0, torque=-fr.T_max, condition="sign"))
    with pytest.raises(ValueError):
        ex.check_sector_condition(True, theta=0.0, torque=small, condition="nonsense")
    with pytest.raises(TypeError):
        ex.check_sector_condition(1, theta=0.0, torque=small, condition="lower")


def test_kp_delay_bound():
    _ok(ex.check_kp_delay_bound(kp_delay_bound(params=P)))
    _bad(ex.check_kp_delay_bound(2.5 * kp_delay_bound(params=P)))
