"""The lumped model eq:lumpedMassModel: transfer functions, linearisation, stick phase."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.linalg import expm

from drilltutor.friction import T_nl, static_bound
from drilltutor.lumped import (
    H_LPM,
    H_LPM2,
    closed_loop_matrix,
    lpm2_transfer,
    lpm_poles,
    open_loop_matrices,
    physical_gains,
    simulate_lumped,
    stability_margin,
)
from drilltutor.operating import Gains, OperatingPoint
from drilltutor.parameters import FrictionParameters, LumpedParameters, normalize

LP = LumpedParameters()


def test_transfer_function_equals_state_space():
    A, B, C, _ = open_loop_matrices(lp=LP)
    for s in (0.3j, 1.8j, 5.0 + 1j, 20j):
        ss = (C @ np.linalg.solve(s * np.eye(4) - A, B))[0, 0]
        assert H_LPM(s) == pytest.approx(ss, rel=1e-10)
    assert np.allclose(
        np.sort_complex(np.linalg.eigvals(A)), np.sort_complex(lpm_poles()), atol=1e-9
    )


def test_lpm2_two_dominant_poles_and_matched_speed_gain():
    poles = lpm_poles()
    assert poles[0] == 0
    num2, den2 = lpm2_transfer()
    assert np.allclose(np.sort(np.roots(den2).real), np.sort(poles[:2].real), atol=1e-12)
    eps = 1e-8j
    assert (eps * H_LPM2(eps)).real == pytest.approx((eps * H_LPM(eps)).real, rel=1e-6)
    # the speed DC gain is 1 / (d_r + d_b): at steady speed both dampers take the torque
    assert (eps * H_LPM(eps)).real == pytest.approx(1 / (LP.d_r + LP.d_b), rel=1e-6)


def test_gain_mapping():
    p = normalize()
    Kp, Ki = physical_gains(Gains(1e-3, 10.0), params=p)
    assert Kp * p.u_scale == pytest.approx(1e-3)
    assert Ki * p.u_scale == pytest.approx(10.0)
    with pytest.raises(ValueError, match="kp"):
        physical_gains(Gains(-1.0, 1.0))


def test_closed_loop_matrix_is_the_jacobian():
    """Compare with a finite-difference Jacobian of the nonlinear closed loop."""
    fp = FrictionParameters()
    Kp, Ki = physical_gains()
    om = 5.0

    def f(x):
        th, wr, wb, z2 = x
        u1 = -Kp * (wr - om) - Ki * z2
        T = fp.c_b * wb + float(T_nl(wb, friction=fp))
        return np.array(
            [
                wr - wb,
                (u1 - LP.lambda_r * (wr - wb) - LP.k * th - LP.d_r * wr) / LP.I_r,
                (-LP.lambda_b * (wb - wr) + LP.k * th - LP.d_b * wb - T) / LP.I_b,
                wr - om,
            ]
        )

    x0 = np.array([1.0, om, om, -0.1])
    J = np.empty((4, 4))
    for j in range(4):
        e = np.zeros(4)
        e[j] = 1e-6
        J[:, j] = (f(x0 + e) - f(x0 - e)) / 2e-6
    assert np.allclose(J, closed_loop_matrix((Kp, Ki), om), rtol=1e-6, atol=1e-8)


def test_mapped_gains_stable_linearisation_at_5_and_20():
    Kp, Ki = physical_gains()
    assert stability_margin((Kp, Ki), 5.0) < 0
    assert stability_margin((Kp, Ki), 20.0) < 0
    assert stability_margin((Kp, Ki), 2.0) > 0  # velocity weakening wins at low speed


def test_linear_run_matches_matrix_exponential():
    Kp, Ki = physical_gains()
    om = 5.0
    fp = FrictionParameters()
    T0 = float(T_nl(om, friction=fp))
    r = simulate_lumped(
        OperatingPoint(om), physical=(Kp, Ki), t_end=20.0, linear=True, rtol=1e-10, n_out=201
    )
    A = closed_loop_matrix((Kp, Ki), om, linear_torque=True)
    # affine part: x' = A x + b
    b = np.array([0.0, Kp * om / LP.I_r, -T0 / LP.I_b, -om])
    Aug = np.zeros((5, 5))
    Aug[:4, :4] = A
    Aug[:4, 4] = b
    x = np.array([expm(Aug * t) @ np.array([0, 0, 0, 0, 1.0]) for t in r.t])[:, :4]
    got = np.stack([r.theta, r.omega_r, r.z1, r.z2], axis=1)
    assert np.max(np.abs(got - x)) < 1e-5 * np.max(np.abs(x))


def test_stick_phase_from_rest():
    r = simulate_lumped(OperatingPoint(5.0), t_end=60.0)
    bound = static_bound()
    assert r.stick_intervals.shape[0] >= 3 and r.stick_intervals[0, 0] == 0.0
    assert np.all(r.z1[r.stuck] == 0.0)
    assert np.all(np.abs(r.friction[r.stuck]) <= bound * (1 + 1e-9))
    slip = ~r.stuck
    assert np.allclose(r.friction[slip], T_nl(r.z1[slip]), rtol=1e-12)
    s = r.limit_cycle_stats()
    assert s.period is not None and s.stuck_fraction > 0.1


@pytest.mark.parametrize(
    "kw, word",
    [
        (dict(t_end=0.0), "t_end"),
        (dict(physical=(-1.0, 1.0)), "Kp"),
        (dict(x0=[0, 0, 0]), "x0"),
        (dict(point=np.nan), "omega0"),
    ],
)
def test_bad_input(kw, word):
    with pytest.raises(ValueError, match=word):
        point = OperatingPoint(kw.pop("point")) if "point" in kw else None
        simulate_lumped(point, **kw)


def test_numpy_number_types_and_complex_state():
    r = simulate_lumped(OperatingPoint(np.float32(5.0), np.float32(1e-3), np.int64(10)),
                        t_end=np.float32(2.0), n_out=np.int64(11))  # fmt: skip
    assert r.t.size >= 11 and isinstance(r.Kp, float)
    with pytest.raises(TypeError, match="complex"):
        simulate_lumped(x0=[0, 0, 1j, 0], t_end=1.0)
