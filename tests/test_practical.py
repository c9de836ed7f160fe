"""Tests for drilltutor.practical: Theorem 2 (theo:practical), its rigorous form, the bound."""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pytest

from drilltutor import Gains, normalize
from drilltutor.friction import T_nl
from drilltutor.legendre import gauss_nodes, shifted_legendre_all
from drilltutor.operating import OperatingPoint
from drilltutor.practical import (
    PAPER,
    STICK_VALID,
    PracticalVariables,
    bound_curve,
    build_practical,
    eps_values,
    gamma_mu,
    pi_0,
    practical_bound,
    sector_matrices,
    selectors,
    solve_practical,
    theta_bar,
    verify_certificate,
    xi_matrix,
)
from drilltutor.theorem1 import S_N

RNG = np.random.default_rng(20261213)
KP, KI, OMEGA0 = 1e-3, 10.0, 5.0
POINT = OperatingPoint(omega0=OMEGA0, kp=KP, ki=KI)
#: the options practical_bound used by default before the presets (paper's LMI, optimal tau0)
PRINTED_OPTIMAL = PAPER.replace(tau0_search="optimal")
_POINT_KEYS = ("kp", "ki", "omega0")


def _bound(N=5, base=PRINTED_OPTIMAL, **kw):
    """practical_bound with the point's and the options' fields given as keywords."""
    pt = {k: kw.pop(k) for k in _POINT_KEYS if k in kw}
    return practical_bound(N, POINT.replace(**pt) if pt else POINT, options=base.replace(**kw))


@pytest.fixture(scope="module")
def pm3():
    return build_practical(3, OperatingPoint(omega0=OMEGA0, kp=KP, ki=KI))


@pytest.fixture(scope="module")
def cert_rigorous(pm3):
    info, cert = solve_practical(pm3, 0.012, options=STICK_VALID)
    assert info["verdict"] == "feasible"
    return info, cert


@pytest.fixture(scope="module")
def cert_printed(pm3):
    info, cert = solve_practical(pm3, 0.012, options=PAPER)
    assert info["verdict"] == "feasible"
    return info, cert


def _random_decision(n_Z):
    A = RNG.normal(size=(n_Z, n_Z))
    P = A + A.T
    S1, S2, R1, R2 = RNG.uniform(0.1, 2.0, size=4)
    B = RNG.normal(size=(2, 2))
    return P, S1, S2, R1, R2, B @ B.T


def _polynomial_state(pm, deg=9):
    """A random smooth deviation (phi_x~, phi_t~) and everything the PDE derives from it."""
    m, par = pm.m, pm.m.params
    c, gt = m.c, m.gamma_t
    ax, at = RNG.normal(size=deg + 1), RNG.normal(size=deg + 1)
    px = np.polynomial.Polynomial(ax)
    pt = np.polynomial.Polynomial(at)
    nodes, weights = gauss_nodes(deg + m.N + 4)
    Lk = shifted_legendre_all(m.N, nodes)  # (N+1, n)
    chi = np.vstack([pt(nodes) + c * px(nodes), pt(nodes) - c * px(nodes)])  # (2, n)
    dchi = np.vstack([pt.deriv()(nodes) + c * px.deriv()(nodes),
                      pt.deriv()(nodes) - c * px.deriv()(nodes)])
    # eq:chi_t: chi_t = Lambda chi_x - (gamma_t / 2) [[1, 1], [1, 1]] chi
    chi_t = np.diag([c, -c]) @ dchi - 0.5 * gt * np.ones((2, 2)) @ chi
    z1 = pt(1.0)  # phi_t(1) = z1
    z2 = (px(0.0) - (par.g + m.kp) * pt(0.0)) / m.ki  # top boundary condition
    T = float(RNG.uniform(-1.0, 1.0) * pm.t_max)  # any torque: the identity is exact
    z1dot = -par.alpha1 * px(1.0) - par.alpha2 * par.c_b * z1 - par.alpha2 * (T - pm.T0)
    z2dot = pt(0.0)
    X = (Lk * weights) @ chi.T  # (N+1, 2): X_k = int chi L_k
    Xdot = (Lk * weights) @ chi_t.T
    Z = np.concatenate([[z1, z2], X.ravel()])
    Zdot = np.concatenate([[z1dot, z2dot], Xdot.ravel()])
    xi_bar = np.concatenate([Z, [pt(0.0), px(1.0), T / pm.torque_unit, 1.0]])
    return dict(nodes=nodes, weights=weights, chi=chi, chi_t=chi_t, X=X, Z=Z, Zdot=Zdot,
                xi_bar=xi_bar)


@pytest.mark.parametrize("N", [0, 2, 4])
def test_rigorous_bound_is_an_exact_identity_along_the_pde(N):
    """xi_bar^T M xi_bar - (V' + tau0 (V - Vmax)) = int chi^T (Gamma_x + Q) chi - Bessel sum.

    V' is computed from the PDE (eq:chi_t, boundary conditions, z1 equation with the
    nonlinear torque), independently of D_N and of the LMI; M is the rigorous matrix
    without sector terms.  Any slip in Theta_bar, in the alpha2 term or in the handling of
    the integral term under tau0 breaks the identity.
    """
    pm = build_practical(N, OperatingPoint(omega0=OMEGA0, kp=KP, ki=KI))
    m = pm.m
    P, S1, S2, R1, R2, Q = _random_decision(m.n_Z)
    tau0, v_max = 0.37, 3.0
    s = _polynomial_state(pm)
    x = s["nodes"]
    W = np.array([[S1 + x * R1, 0 * x], [0 * x, S2 + (1 - x) * R2]])  # (2, 2, n)

    def integral(Mx, a, b):
        return float(np.sum(s["weights"] * np.einsum("in,ijn,jn->n", a, Mx, b)))

    V = s["Z"] @ P @ s["Z"] + integral(W, s["chi"], s["chi"])
    Vdot = 2 * s["Zdot"] @ P @ s["Z"] + 2 * integral(W, s["chi"], s["chi_t"])
    v = PracticalVariables(P, S1, S2, R1, R2, Q, taus=(0.0,) * 4, tau0=tau0, v_max=v_max)
    M = xi_matrix(pm, v, form="rigorous", sectors="stick")
    lhs = s["xi_bar"] @ M @ s["xi_bar"] - (Vdot + tau0 * (V - v_max))
    G0 = gamma_mu(m, S1, S2, R1, R2, Q, 0.0, mu=0.5 * tau0)
    G1 = gamma_mu(m, S1, S2, R1, R2, Q, 1.0, mu=0.5 * tau0)
    Gx = np.einsum("ij,n->ijn", G0, 1 - x) + np.einsum("ij,n->ijn", G1, x)  # affine in x
    Qx = np.einsum("ij,n->ijn", Q, np.ones_like(x))
    bessel = sum((2 * k + 1) * s["X"][k] @ Q @ s["X"][k] for k in range(N + 1))
    rhs = integral(Gx + Qx, s["chi"], s["chi"]) - bessel
    assert lhs == pytest.approx(rhs, rel=1e-9, abs=1e-9 * (abs(Vdot) + abs(V)))


def test_printed_xi_is_rigorous_plus_tau0_S_N(pm3):
    P, S1, S2, R1, R2, Q = _random_decision(pm3.m.n_Z)
    taus = [0.3, 0.2, 0.1]
    v = PracticalVariables(P, S1, S2, R1, R2, Q, taus=tuple(taus), tau0=0.2, v_max=7.0)
    Xp = xi_matrix(pm3, v, form="printed")
    Xr = xi_matrix(pm3, v, form="rigorous")
    Ft = selectors(pm3)["F_tilde"]
    np.testing.assert_allclose(Xp - Xr, 0.2 * Ft.T @ S_N(pm3.m, S1, S2) @ Ft, atol=1e-12)


def test_sector_forms_evaluate_the_lemma(pm3):
    theta = 3.7
    T = float(T_nl(theta, friction=pm3.m.params.friction))
    xb = np.zeros(pm3.n_bar)
    xb[0] = theta - OMEGA0
    xb[-2] = T / pm3.torque_unit
    xb[-1] = 1.0
    u = pm3.torque_unit
    paper = sector_matrices(pm3, "paper")
    assert xb @ paper["Pi_1"] @ xb * u**2 == pytest.approx(T**2 - pm3.t_max**2)
    assert xb @ paper["Pi_2"] @ xb * u**2 == pytest.approx(pm3.t_min**2 - T**2)
    assert xb @ paper["Pi_3"] @ xb * u == pytest.approx(-2 * theta * T)
    stick = sector_matrices(pm3, "stick")
    assert xb @ stick["Pi_4"] @ xb * u == pytest.approx(-2 * theta * (T - pm3.t_min))
    assert xb @ stick["Pi_5"] @ xb * u == pytest.approx(-2 * theta * (T + pm3.t_min))
    # Pi_0 = V_max - Z^T (P + S_N) Z
    P, S1, S2, *_ = _random_decision(pm3.m.n_Z)
    xb = RNG.normal(size=pm3.n_bar)
    xb[-1] = 1.0
    Z = xb[: pm3.m.n_Z]
    assert xb @ pi_0(pm3, P, S1, S2, 5.0) @ xb == pytest.approx(
        5.0 - Z @ (P + S_N(pm3.m, S1, S2)) @ Z)


def test_theta_bar_alpha2_term(pm3):
    """Theta_bar differs from diag(Theta_N, 0) by -2 alpha2 (T - T0) e1^T P Z exactly."""
    P, S1, S2, R1, R2, Q = _random_decision(pm3.m.n_Z)
    xb = RNG.normal(size=pm3.n_bar)
    xb[-1] = 1.0
    zero = theta_bar(pm3, P, S1, S2, R1, R2, Q)
    base = np.zeros_like(zero)
    n = pm3.n_xi
    from drilltutor.theorem1 import theta_N

    base[:n, :n] = theta_N(pm3.m, P, S1, S2, R1, R2, Q)
    T = xb[-2] * pm3.torque_unit
    Z = xb[: pm3.m.n_Z]
    expected = -2 * pm3.alpha2 * (T - pm3.T0) * (P[0] @ Z)
    assert xb @ (zero - base) @ xb == pytest.approx(expected, rel=1e-10)


def _sector_samples(pm, n, stick_fraction=0.3):
    """Random xi_bar with the torque from eq:torque, or stuck (theta = 0, |T| <= T_sb mu_sb)."""
    fr = pm.m.params.friction
    out = []
    for _ in range(n):
        xb = RNG.normal(size=pm.n_bar) * RNG.uniform(0.1, 200.0)
        if RNG.uniform() < stick_fraction:
            theta = 0.0
            T = RNG.uniform(-1, 1) * fr.T_sb * fr.mu_sb
        else:
            theta = RNG.uniform(-30, 30)
            T = float(T_nl(theta, friction=fr))
        xb[0] = theta - pm.omega0
        xb[-2] = T / pm.torque_unit
        xb[-1] = 1.0
        out.append(xb)
    return out


def test_s_procedure_on_random_states_rigorous_stick(pm3, cert_rigorous):
    """With a certificate, V' + tau0 (V - Vmax) bound < 0 on every sector-admissible state,
    including stuck states with small torque."""
    _, c = cert_rigorous
    M = xi_matrix(pm3, replace(c, taus=(0.0,) * 4),
                  form="rigorous", sectors="stick")
    values = [xb @ M @ xb for xb in _sector_samples(pm3, 2000)]
    assert max(values) < 0


def test_s_procedure_on_random_states_printed(pm3, cert_printed):
    _, c = cert_printed
    Tb = theta_bar(pm3, c.P, c.S1, c.S2, c.R1, c.R2, c.Q)
    P0 = pi_0(pm3, c.P, c.S1, c.S2, c.v_max)
    checked = 0
    for xb in _sector_samples(pm3, 3000, stick_fraction=0.0):
        if xb @ P0 @ xb <= 0:  # outside {Z^T (P + S_N) Z < Vmax}
            checked += 1
            assert xb @ Tb @ xb < 0
    assert checked > 100


def test_verification_margins_and_eps(cert_rigorous, pm3):
    info, c = cert_rigorous
    assert set(info["margins"]) == {"Xi", "S", "Q", "Gamma_0", "Gamma_1"}
    assert all(v > 0 for v in info["margins"].values())
    eps = eps_values(pm3.m, c.P, c.S1, c.S2)
    assert eps["eps_1"] == pytest.approx(info["eps_1"])
    assert eps["eps_P"] >= eps["eps_1"]  # the z1 entry alone is a weaker requirement
    assert info["X"] == pytest.approx(math.sqrt(c.v_max / eps["eps_1"]))
    # eps_1 is really the eq:epsilon1 constant: both matrices PSD at eps_1, not beyond
    M = c.P + S_N(pm3.m, c.S1, c.S2)
    w = np.ones(pm3.m.n_Z)
    for k in range(pm3.m.N + 1):
        w[2 + 2 * k : 4 + 2 * k] = 0.5 * (2 * k + 1)
    e = eps["eps_1"]
    ok = min(np.linalg.eigvalsh(M - e * np.diag(w))[0], min(c.S1, c.S2) - e / 2)
    bad = min(np.linalg.eigvalsh(M - 1.01 * e * np.diag(w))[0], min(c.S1, c.S2) - 1.01 * e / 2)
    assert ok > -1e-9 * e and bad < 0


def test_corollary2_feasible_for_stable_loop_small_tau0():
    b = _bound(2, tau0=2e-3)
    assert b.verdict == "feasible" and math.isfinite(b.X_bound) and b.X_bound > 0


def test_corollary2_not_feasible_when_theorem1_fails():
    b = _bound(2, ki=1e4, tau0=1e-3)  # huge ki: linear loop unstable
    assert b.verdict in ("infeasible", "inconclusive")
    assert math.isinf(b.X_bound)


def test_tau0_at_or_beyond_2mu_max_is_not_feasible():
    from drilltutor.parameters import mu_max

    b = _bound(3, tau0=2.05 * mu_max(Gains(kp=KP), params=normalize()))
    assert b.verdict != "feasible"


def test_scaling_invariance_torque_unit_and_vmax():
    ref = _bound(3, tau0=0.012)
    kNm = _bound(3, tau0=0.012, torque_unit=1e3)
    big = _bound(3, tau0=0.012, v_max=1e7)
    assert ref.verdict == kNm.verdict == big.verdict == "feasible"
    assert kNm.X_bound == pytest.approx(ref.X_bound, rel=2e-3)
    assert big.X_bound == pytest.approx(ref.X_bound, rel=2e-3)


def test_which_eps_ordering():
    bp = _bound(3, tau0=0.012, which_eps="printed")
    b1 = _bound(3, tau0=0.012, which_eps="eps1")
    # maximising eps_P gives the smaller |z1~| bound; the H-norm bound is never smaller
    assert bp.X_bound <= b1.x_bound_z1 * (1 + 1e-3)
    assert b1.X_bound >= b1.x_bound_z1 * (1 - 1e-6)
    assert bp.x_bound_H >= bp.x_bound_z1


def test_optimal_search_not_worse_than_paper_search():
    paper = _bound(3, tau0_search="paper")
    best = _bound(3, tau0_search="optimal", n_grid=5)
    assert paper.verdict == best.verdict == "feasible"
    assert best.X_bound <= paper.X_bound * (1 + 1e-6)
    assert 0 < best.tau0 < 2 * 7.74e-3 * 1.001


def test_wider_sector_is_more_conservative():
    ref = _bound(2, tau0=0.01)
    wide = _bound(2, tau0=0.01, t_min=0.8 * ref.t_min,
                           t_max=1.2 * ref.t_max)
    assert wide.verdict == "feasible"
    assert wide.X_bound > ref.X_bound


def test_bound_curve_order_and_executor():
    from concurrent.futures import ThreadPoolExecutor

    vals = [5.0, 10.0]
    serial = bound_curve(1, parameter="ki", values=vals, options=PAPER.replace(tau0=0.006),
                         progress=False)
    with ThreadPoolExecutor(max_workers=1) as ex:
        par = bound_curve(1, parameter="ki", values=vals, options=PAPER.replace(tau0=0.006),
                          progress=False, executor=ex)
    assert serial.values == (5.0, 10.0)
    np.testing.assert_allclose(serial.x_bound, par.x_bound, rtol=1e-6)
    assert serial.verdicts == par.verdicts


@pytest.mark.parametrize(
    "kwargs, exc, word",
    [
        (dict(N=-1), ValueError, "N"),
        (dict(N=2.5), TypeError, "N"),
        (dict(ki=0.0), ValueError, "ki"),
        (dict(kp=float("nan")), ValueError, "kp"),
        (dict(omega0=0.0), ValueError, "omega0"),
        (dict(tau0=-1.0), ValueError, "tau0"),
        (dict(form="exact"), ValueError, "form"),
        (dict(which_eps="eps2"), ValueError, "which_eps"),
        (dict(sectors="none"), ValueError, "sectors"),
        (dict(v_max=0.0), ValueError, "v_max"),
        (dict(t_min=2e4), ValueError, "t_max"),
        (dict(tau0_search="grid"), ValueError, "tau0_search"),
    ],
)
def test_bad_input(kwargs, exc, word):
    with pytest.raises(exc, match=word):
        _bound(**kwargs)


def test_bound_curve_bad_parameter():
    with pytest.raises(ValueError, match="parameter"):
        bound_curve(parameter="gamma", values=[1.0], progress=False)
    with pytest.raises(ValueError, match="values"):
        bound_curve(parameter="ki", values=[], progress=False)


def test_typo_study_derived_entry_matches_the_bound():
    from drilltutor.practical import typo_study

    out = typo_study(N=2, tau0=0.01)
    ref = _bound(2, tau0=0.01)
    assert out["derived (drilltutor)"] == pytest.approx(ref.X_bound, rel=1e-6)
    assert len({round(v, 3) for v in out.values()}) == len(out)  # each typo changes the bound


def test_stick_gap_and_sector_check_on_a_synthetic_result(pm3, cert_rigorous):
    from types import SimpleNamespace

    from drilltutor.practical import sector_check, stick_gap

    _, c = cert_rigorous
    assert stick_gap(pm3, c, form="rigorous", sectors="stick")["gap"] <= 1e-6
    fr = pm3.m.params.friction
    t = np.linspace(0.0, 4.0, 401)
    z1 = np.where(t < 2.0, 0.0, 6.0)  # stuck, then slipping
    torque = np.where(t < 2.0, 0.1 * fr.T_sb * fr.mu_sb, T_nl(6.0, friction=fr))
    res = SimpleNamespace(t=t, z1=z1, friction=torque, stuck=t < 2.0, omega0=OMEGA0,
                          params=pm3.m.params)
    chk = sector_check(res)
    assert chk.fail_fraction["lower"] == pytest.approx(0.5, abs=0.01)
    assert chk.fail_fraction_stuck["lower"] == pytest.approx(1.0)
    for k in ("upper", "sign", "stick_minus", "stick_plus"):
        assert chk.fail_fraction[k] == 0.0
    assert chk.stuck_fraction == pytest.approx(0.5, abs=0.01)


def _state_in_region(pm, name):
    """A random xi_bar in the named region of sector_regions("piecewise"), true torque."""
    fr = pm.m.params.friction
    xb = RNG.normal(size=pm.n_bar) * RNG.uniform(0.1, 50.0)
    xb[-1] = 1.0
    if name.startswith("stuck"):
        T = RNG.uniform(-1, 1) * fr.T_sb * fr.mu_sb
        theta = 0.0
        par = pm.m.params
        z1t = -pm.omega0
        # phi_x~(1) from the torque balance z1~' = 0
        xb[pm.n_xi - 1] = (-par.alpha2 * par.c_b * z1t - par.alpha2 * (T - pm.T0)) / par.alpha1
    else:
        sign = 1.0 if name.startswith("theta>0") else -1.0
        if " in [" in name:
            a, b = (float(v) for v in name.split("[")[1].rstrip("]").split(","))
        else:
            a = float(name.split(">=")[1])
            b = a + 100.0
        theta = sign * RNG.uniform(a, b)
        if theta == 0.0:
            theta = sign * 1e-9
        T = float(T_nl(theta, friction=fr))
    xb[0] = theta - pm.omega0
    xb[-2] = T / pm.torque_unit
    return xb


@pytest.mark.parametrize("sectors", ["split", "piecewise"])
def test_region_forms_hold_on_their_regions(pm3, sectors):
    from drilltutor.practical import sector_regions

    regions = sector_regions(pm3, sectors, breakpoints=(1.0, 3.0, 10.0))
    assert any(r.equality is not None for r in regions)
    for reg in regions:
        for _ in range(200):
            if sectors == "split" and not reg.name.startswith("stuck"):
                xb = _state_in_region(pm3, "theta>0 >= 0" if RNG.uniform() < 0.5
                                      else "theta<0 >= 0")
            else:
                xb = _state_in_region(pm3, reg.name)
            scale = np.max(np.abs(xb)) ** 2
            for C in reg.forms:
                assert xb @ C @ xb >= -1e-12 * scale
            if reg.equality is not None:
                np.testing.assert_allclose(reg.equality @ xb, 0.0, atol=1e-9 * np.sqrt(scale))


def test_split_sectors_not_worse_than_stick():
    stick = _bound(2, tau0=0.01, form="rigorous",
                            which_eps="eps1", sectors="stick")
    split = _bound(2, tau0=0.01, form="rigorous",
                            which_eps="eps1", sectors="split")
    assert split.verdict == stick.verdict == "feasible"
    assert split.X_bound <= stick.X_bound * (1 + 1e-3)
    assert any(k.startswith("Xi[stuck") for k in split.margins)


def test_piecewise_sectors_solve_and_verify():
    b = _bound(1, tau0=0.006, form="rigorous",
                        which_eps="eps1", sectors="piecewise", breakpoints=(1.0, 5.0))
    assert b.verdict == "feasible"
    assert all(v > 0 for v in b.margins.values())
    assert b.stick_gap <= 1e-6
    with pytest.raises(ValueError, match="breakpoints"):
        _bound(1, tau0=0.006, sectors="piecewise",
                        breakpoints=(-1.0,))


def test_figure_data_quick_bestKp_and_bad_name():
    from drilltutor.practical import figure_data

    data = figure_data("bestKp", quick=True, N=3, progress=False)
    assert set(data) == {"paper procedure", "paper, fixed tau0 = 0.0153",
                         "stick-valid (rigorous, eps_1)"}
    assert all(c.parameter == "kp" and len(c.values) == 3 for c in data.values())
    # the stick-valid bound is never above the paper's at the same gains
    for a, b in zip(data["paper procedure"].bounds, data["stick-valid (rigorous, eps_1)"].bounds,
                    strict=True):
        if a.verdict == b.verdict == "feasible":
            assert b.X_bound < a.X_bound
    with pytest.raises(ValueError, match="name"):
        figure_data("fig:torque")


# ---------------------------------------------------------------- the scaled solve (issue 12)


def test_order_zero_certified_where_a_certificate_exists():
    """N = 0 was "inconclusive" (Clarabel stopped at "inaccurate" under the fixed absolute
    margin); the scaled solve certifies it, by the paper's LMI and the stick-valid one."""
    pm0 = build_practical(0, OperatingPoint(omega0=OMEGA0, kp=KP, ki=KI))
    info, cert = solve_practical(pm0, 1e-3, options=PAPER)
    assert info["verdict"] == "feasible" and info["status"] == "optimal"
    assert all(v > 0 for v in info["margins"].values())
    # the certificate in the original units passes the unscaled numpy check too
    raw = verify_certificate(pm0, cert, form="printed", sectors="paper")
    assert all(v > 0 for v in raw.values())
    assert 2e4 < info["X"] < 5e4
    b = practical_bound(0, POINT, options=STICK_VALID)
    assert b.verdict == "feasible" and math.isfinite(b.X_bound)


def test_bound_does_not_depend_on_the_units_at_order_one():
    """The bound is invariant under V_max and the torque unit (homogeneity, congruence).
    The unscaled solve spread by 0.6 % over these units at N = 1 and was 17 % above the
    optimum; the scaled one agrees to 0.2 %."""
    tau0 = 0.00734903082210558
    xs = []
    for unit in (1e3, None, 1e5):
        pm = build_practical(1, OperatingPoint(omega0=OMEGA0, kp=KP, ki=KI), torque_unit=unit)
        for v in (1.0, 1e4, 1e8):
            info, _ = solve_practical(pm, tau0, options=PAPER.replace(v_max=v))
            assert info["verdict"] == "feasible"
            xs.append(info["X"])
    assert max(xs) / min(xs) - 1 < 2e-3
    assert max(xs) < 0.9 * 14993.0  # the unscaled solve's bound at this tau0


def test_ki_limit_with_fixed_tau0_is_sharp_and_monotone():
    """With tau0 = 0.0153 the certificates grow monotonically in ki and stop once: the
    unscaled solve lost them already at ki = 15.5 (and read the limit as 15.2-15.6)."""
    opts = PAPER.replace(tau0=0.0153)
    xs = [practical_bound(5, POINT.replace(ki=ki), options=opts) for ki in (15.0, 15.3, 15.5)]
    assert [b.verdict for b in xs] == ["feasible"] * 3
    assert xs[0].X_bound < xs[1].X_bound < xs[2].X_bound
    above = practical_bound(5, POINT.replace(ki=15.7), options=opts)
    assert above.verdict != "feasible" and math.isinf(above.X_bound)


def test_presets_and_numbers_of_the_book():
    """The paper's method at N = 5 (optimal tau0: 1006; steps 1-3: 1009) and the
    stick-valid rigorous bound on ||X~||_H (177.6)."""
    from drilltutor.practical import BoundOptions

    assert PAPER.form == "printed" and STICK_VALID.form == "rigorous"
    assert BoundOptions().form == "rigorous"  # the one default form
    b = practical_bound(5, None, options=PRINTED_OPTIMAL)
    assert b.verdict == "feasible" and b.X_bound == pytest.approx(1006.2, rel=1e-3)
    s = practical_bound(5, None, options=STICK_VALID)
    assert s.verdict == "feasible" and s.X_bound == pytest.approx(177.6, rel=1e-3)
    assert s.X_bound == pytest.approx(s.x_bound_H) and s.stick_gap <= 1e-6
    assert s.delay_robust is True


def test_real_types_accepted_and_options_validated():
    from drilltutor.errors import ParameterError
    from drilltutor.practical import BoundOptions

    pt = OperatingPoint(omega0=np.float32(5.0), kp=np.float64(1e-3), ki=np.int64(10))
    a = practical_bound(np.int64(1), pt, options=PAPER.replace(tau0=np.float32(0.006)))
    b = _bound(1, tau0=0.006)
    assert a.X_bound == pytest.approx(b.X_bound, rel=1e-6)
    with pytest.raises(ParameterError, match="margin"):
        BoundOptions(margin=0.5)
    with pytest.raises(TypeError, match="options"):
        practical_bound(1, None, options={"tau0": 0.006})


def test_huge_order_refused_with_the_estimate():
    from drilltutor.errors import ResourceLimitError

    with pytest.raises(ResourceLimitError, match="memory"):
        practical_bound(1000, None, options=PAPER)


def test_optimal_search_at_N0_certifies_with_room():
    """Issue 20 item 8: at N = 0 the optimal search certifies a bound at least as tight as
    the solve at tau0 = 0.00171 (optimal there, with a margin just above the threshold),
    through a phase-2 solve whose re-checked margins clear the threshold many times."""
    best = practical_bound(0, POINT, options=STICK_VALID)
    fixed = practical_bound(0, POINT, options=STICK_VALID.replace(tau0=0.00171))
    assert best.verdict == "feasible"
    assert best.X_bound <= fixed.X_bound * (1 + 1e-6)
    assert min(best.margins.values()) >= 5 * STICK_VALID.margin
    # n_solves counts every LMI solve (trials, unit changes, phase 2): at least the trace
    assert best.n_solves >= len(best.tau0_trace) >= 5


def test_phase2_keeps_the_bound_and_widens_the_margin(pm3):
    """Phase 2 loses at most its slack on eps (X by ~slack / 2) and re-verifies with numpy."""
    from drilltutor.practical._lmi import _PHASE2_SLACKS, _Evaluator

    ev = _Evaluator(pm3, STICK_VALID)
    first = ev(0.012, search=True)
    second = ev.certify(first)
    assert second["verdict"] == "feasible" and second.get("phase") == 2
    assert second["X"] <= first["X_raw"] * (1 + _PHASE2_SLACKS[-1])
    assert second["X"] >= first["X_raw"] * (1 - 1e-6)  # the level cannot improve
    assert min(second["margins"].values()) > min(first["margins"].values())


def test_phase2_never_certifies_a_failed_recheck(pm3, monkeypatch):
    """A phase-2 answer whose matrices fail the numpy re-check is not feasible."""
    from drilltutor.practical import _lmi

    real = _lmi.verify_certificate

    def broken(*a, **k):
        out = dict(real(*a, **k))
        out["Xi"] = -1.0  # as if the returned matrices violated the main LMI
        return out

    monkeypatch.setattr(_lmi, "verify_certificate", broken)
    ev = _lmi._Evaluator(pm3, STICK_VALID)
    first = ev(0.012, search=True)
    assert first["status"] == "optimal" and first["verdict"] != "feasible"
    second = ev.certify(first)
    assert second.get("phase") == 2 and second["verdict"] != "feasible"
    assert ev.solves == 1 + len(_lmi._PHASE2_SLACKS)  # every slack tried, none accepted


def test_optimal_search_same_bound_as_a_dense_scan():
    """The search's bound is within its tolerance of the best of a dense scan (N = 3)."""
    from drilltutor.parameters import mu_max

    opts = STICK_VALID
    best = practical_bound(3, POINT, options=opts)
    tmax = 2 * mu_max(Gains(kp=KP), params=normalize())
    scan = [practical_bound(3, POINT, options=opts.replace(tau0=f * tmax)).X_bound
            for f in (0.9, 0.94, 0.96, 0.97, 0.975, 0.98, 0.985)]
    assert best.verdict == "feasible"
    assert best.X_bound <= min(scan) * (1 + 3e-3)
