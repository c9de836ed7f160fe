"""Validation of drilltutor.models (the distributed loop) against independent solutions.

References used here, each written independently of the scheme under test:

* a method-of-lines solution of the *second-order* PDE in ``phi`` (central differences,
  ghost points for the boundary conditions, scipy ``solve_ivp`` with event location for
  the stick/slip switches);
* for ``gamma_t = 0``, the neutral time-delay form solved by the method of steps;
* the mechanical energy balance of eq:problemLin;
* lem:Chi_k along a simulated trajectory (drilltutor.legendre.verify).
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest
from scipy.integrate import solve_ivp, trapezoid

from drilltutor.friction import T_nl, static_bound
from drilltutor.models import (
    Filippov,
    FirstOrder,
    InitialCondition,
    Perturbed,
    SaveAt,
    SimulationResult,
    SweepOptions,
    TorsionalModel,
    equilibrium,
    ic_energy,
    ic_perturbed,
    limit_cycle_stats,
    physical_energy,
    sweep_omega0,
)
from drilltutor.models import simulate as run
from drilltutor.operating import Gains, OperatingPoint
from drilltutor.parameters import normalize

P = normalize()


def _point(omega0=5.0, kp=1e-3, ki=10.0):
    return OperatingPoint(omega0, kp, ki)


def _scheme(p, scheme, cells, dt):
    if scheme == "filippov":
        s = Filippov(cells=cells)
        s.check_dt(p, dt)
        return s
    if scheme == "paper":
        return FirstOrder(cells=cells, dt=dt)
    return scheme  # an invalid name: simulate names the parameter


def simulate(p=None, *, omega0=5.0, kp=1e-3, ki=10.0, ic="perturbed", amplitude=0.1,
             t_end=100.0, cells=80, scheme="filippov", dt=None, linear=False,
             record_every=1, profile_every=None):  # fmt: skip
    """The calls of these tests, written with the objects of the new API."""
    return run(
        _point(omega0, kp, ki),
        ic=Perturbed(amplitude) if ic == "perturbed" else ic,
        model=TorsionalModel(p, linear=linear),
        scheme=_scheme(p, scheme, cells, dt),
        t_end=t_end,
        save=SaveAt(every=record_every, profiles_every=profile_every),
    )


# --------------------------------------------------------------------------- references
def mol_solve(p, omega0, kp, ki, phi0, phi1, z0, t_end, nodes, t_eval, linear=False):
    """Method of lines on phi_tt = c^2 phi_xx - gamma_t phi_t (second-order differences)."""
    N = nodes - 1
    h = 1.0 / N
    c, gam, a1, a2, cb, g = p.c, p.gamma_t, p.alpha1, p.alpha2, p.c_b, p.g
    fp = p.friction
    bound = fp.T_sb * fp.mu_sb
    T0 = float(T_nl(omega0, friction=fp))

    def F_of(z1, mode):
        if linear:
            return T0
        return mode * fp.T_sb * (fp.mu_cb + (fp.mu_sb - fp.mu_cb) * np.exp(-fp.gamma_b * mode * z1))

    def rhs(t, y, mode):
        phi, v, z2 = y[:nodes], y[nodes : 2 * nodes], y[-1]
        dv = np.empty(nodes)
        dv[1:N] = c**2 * (phi[2:] - 2 * phi[1:N] + phi[: N - 1]) / h**2 - gam * v[1:N]
        top = (g + kp) * v[0] - kp * omega0 + ki * z2  # phi_x(0) through a ghost node
        dv[0] = c**2 * (2 * phi[1] - 2 * phi[0] - 2 * h * top) / h**2 - gam * v[0]
        z1 = v[N]
        if mode == 0:
            dv[N] = 0.0
        else:
            F = F_of(z1, mode)
            # ghost node at x = 1 eliminated between the PDE and the bit equation
            D = (gam * z1 - a2 * (cb * z1 + F) - 2 * c**2 * (phi[N - 1] - phi[N]) / h**2) / (
                c**2 / h**2 + a1 / (2 * h)
            )
            dv[N] = -a1 * D / (2 * h) - a2 * (cb * z1 + F)
        return np.concatenate([v, dv, [v[0] - omega0]])

    def stuck_torque(y):  # -(alpha1/alpha2) phi_x(1) with phi_xx(1) = 0 while stuck
        return -(a1 / a2) * (y[N] - y[N - 1]) / h

    y = np.concatenate([phi0, phi1, [z0[1]]])
    y[2 * nodes - 1] = z0[0]
    t = 0.0
    if linear:
        mode = 1
    elif z0[0] != 0:
        mode = int(np.sign(z0[0]))
    else:
        D = stuck_torque(y)
        mode = 0 if abs(D) <= bound else int(np.sign(D))
    ts, zs, events = [], [], []
    while t < t_end:
        if linear:
            evs = []
        elif mode == 0:

            def ev(t, y, *_):
                return abs(stuck_torque(y)) - bound

            ev.terminal, ev.direction = True, 1
            evs = [ev]
        else:

            def ev(t, y, *_, m=mode):
                return y[2 * nodes - 1] * m

            ev.terminal, ev.direction = True, -1
            evs = [ev]
        te = t_eval[(t_eval >= t) & (t_eval <= t_end)]
        sol = solve_ivp(
            rhs,
            (t, t_end),
            y,
            method="DOP853",
            t_eval=te,
            events=evs,
            args=(mode,),
            rtol=1e-9,
            atol=1e-9,
            max_step=h / c,
        )
        ts.append(sol.t)
        zs.append(sol.y[2 * nodes - 1])
        if sol.status != 1:
            break
        t = sol.t_events[0][0]
        y = sol.y_events[0][0].copy()
        t_eval = t_eval[t_eval > t]
        if mode == 0:
            mode = int(np.sign(stuck_torque(y)))
            events.append((t, "slip"))
        else:
            y[2 * nodes - 1] = 0.0
            D = stuck_torque(y)
            mode = 0 if abs(D) <= bound else int(np.sign(D))
            events.append((t, "stick" if mode == 0 else "reverse"))
    return np.concatenate(ts), np.concatenate(zs), events


def delay_solve(p, omega0, kp, ki, chi1_0, chi2_0, z0, t_end, linear):
    """Neutral time-delay form for gamma_t = 0 by the method of steps.

    With gamma_t = 0, chi1 and chi2 are constant along x + c t and x - c t, so with
    tau = 1 / c: w(t) = chi2(1, t) = Top(v(t - tau), z2(t - tau)) and
    v(t) = chi1(0, t) = 2 z1(t - tau) - w(t - tau), where
    Top(v, z2) = ((1 - c G) v + 2 c (kp Omega0 - ki z2)) / (1 + c G), G = g + kp.
    Hence w(t) = Top(2 z1(t - 2 tau) - w(t - 2 tau), z2(t - tau)): a neutral equation.
    For t < tau, w and v come from the initial profiles.
    """
    c = p.c
    tau = 1.0 / c
    cG = c * (p.g + kp)
    fp = p.friction
    T0 = float(T_nl(omega0, friction=fp))
    sols = []

    def z_at(t):
        k = min(int(t // tau), len(sols) - 1)
        return sols[k].sol(t)

    def top(v, z2):
        return ((1 - cG) * v + 2 * c * (kp * omega0 - ki * z2)) / (1 + cG)

    def w(t):
        if t <= tau:
            return chi2_0(1.0 - c * t)
        return top(v(t - tau), z_at(t - tau)[1])

    def v(t):
        if t <= tau:
            return chi1_0(c * t)
        return 2 * z_at(t - tau)[0] - w(t - tau)

    def rhs(t, z):
        F = T0 if linear else float(T_nl(z[0], friction=fp))
        z1dot = p.alpha1 / c * (w(t) - z[0]) - p.alpha2 * (p.c_b * z[0] + F)
        vt = v(t)
        return [z1dot, 0.5 * (vt + top(vt, z[1])) - omega0]

    z = np.asarray(z0, dtype=float)
    k = 0
    while k * tau < t_end:
        a, b = k * tau, min((k + 1) * tau, t_end)
        s = solve_ivp(rhs, (a, b), z, method="DOP853", dense_output=True, rtol=1e-11, atol=1e-11)
        sols.append(s)
        z = s.y[:, -1]
        k += 1
    return lambda t: np.array([z_at(ti)[0] for ti in np.atleast_1d(t)])


def _z_on(r: SimulationResult, times):
    return np.interp(times, r.t, r.z1)


# --------------------------------------------------------------------------- bad input
@pytest.mark.parametrize(
    "kwargs, word",
    [
        (dict(cells=1), "cells"),
        (dict(cells=0), "cells"),
        (dict(t_end=0.0), "t_end"),
        (dict(t_end=-1.0), "t_end"),
        (dict(t_end=math.nan), "t_end"),
        (dict(ki=0.0, ic="perturbed"), "ki"),
        (dict(ki=0.0, ic="equilibrium"), "ki"),
        (dict(omega0=math.inf), "omega0"),
        (dict(scheme="euler"), "scheme"),
        (dict(scheme="paper", dt=1.0), "CFL"),
        (dict(scheme="paper", dt=-1e-3), "dt"),
        (dict(scheme="filippov", dt=1e-3), "dt"),
        (dict(kp=-1.0), "kp"),
        (dict(ic="sideways"), "ic"),
        (dict(record_every=0), "every"),
    ],
)
def test_bad_input_names_the_parameter(kwargs, word):
    base = dict(t_end=0.1, cells=4)
    base.update(kwargs)
    with pytest.raises(ValueError, match=word):
        simulate(P, **base)


def test_bad_initial_condition_shape_and_values():
    ic = InitialCondition(phi_x=np.zeros(3), phi_t=0.0, z=(0.0, 0.0))
    with pytest.raises(ValueError, match="phi_x"):
        simulate(P, ic=ic, cells=4, t_end=0.1)
    ic = InitialCondition(phi_x=0.0, phi_t=np.full(5, np.nan), z=(0.0, 0.0))
    with pytest.raises(ValueError, match="phi_t.*finite"):
        simulate(P, ic=ic, cells=4, t_end=0.1)
    ic = InitialCondition(phi_x=0.0, phi_t=0.0, z=(0.0, math.inf))
    with pytest.raises(ValueError, match="z"):
        simulate(P, ic=ic, cells=4, t_end=0.1)
    ic = InitialCondition(phi_x=0.0, phi_t=0.0, z=(0.0, 1.0, 2.0))
    with pytest.raises(ValueError, match="z"):
        simulate(P, ic=ic, cells=4, t_end=0.1)


def test_ki_zero_allowed_from_rest_without_energy():
    r = simulate(P, ki=0.0, ic="rest", t_end=1.0, cells=8)
    assert r.energy is None
    assert r.limit_cycle_stats().energy_max is None


# --------------------------------------------------------------------------- equilibrium
def test_equilibrium_meets_the_pde_and_boundary_conditions():
    om, kp, ki = 5.0, 1e-3, 10.0
    eq = equilibrium(_point(om, kp, ki), params=P)
    T0 = float(T_nl(om, friction=P.friction))
    # phi_xx = gamma_t phi_t / c^2 (interior), top BC, bottom z1' = 0
    x = np.linspace(0, 1, 5)
    assert np.allclose(np.gradient(eq.phi_x(x), x), P.gamma_t * om / P.c**2)
    top = (P.g + kp) * om - kp * om + ki * eq.z2
    assert eq.phi_x(0.0) == pytest.approx(top, rel=1e-12)
    assert -P.alpha1 * eq.phi_x(1.0) - P.alpha2 * (P.c_b * om + T0) == pytest.approx(0, abs=1e-9)
    # the printed form of lem:equilibirum (alpha2 = 1 / I_B)
    printed = -P.c_b * om / (P.alpha1 * P.I_B) - P.alpha2 * T0 / P.alpha1
    assert eq.phi_x(1.0) == pytest.approx(printed, rel=1e-12)


@pytest.mark.parametrize("linear", [True, False])
@pytest.mark.parametrize("scheme", ["filippov", "paper"])
def test_equilibrium_is_stationary(linear, scheme):
    r = simulate(
        P, omega0=10.0, ic="equilibrium", t_end=5.0, cells=20, linear=linear, scheme=scheme
    )
    assert np.max(np.abs(r.z1 - 10.0)) < 1e-9
    assert np.max(r.energy) < 1e-16


# --------------------------------------------------------------------------- convergence
@pytest.mark.parametrize(
    "linear, omega0, amp, cells",
    [(True, 5.0, 0.1, (40, 80, 160, 320)), (False, 10.0, 0.32, (80, 160, 320, 640))],
)
def test_second_order_self_convergence(linear, omega0, amp, cells):
    """Errors against the next refinement drop by ~4 per halving of dx (and dt)."""
    runs = {
        n: simulate(
            P, omega0=omega0, ic="perturbed", amplitude=amp, t_end=6.0, cells=n, linear=linear
        )
        for n in cells
    }
    assert all(r.stick_intervals.size == 0 for r in runs.values())
    errs = []
    for n in cells[:-1]:
        coarse, fine = runs[n], runs[2 * n]
        m = min(coarse.t.size, (fine.t.size + 1) // 2)
        assert np.allclose(fine.t[: 2 * m - 1 : 2], coarse.t[:m])  # nested time grids
        errs.append(np.max(np.abs(fine.z1[: 2 * m - 1 : 2] - coarse.z1[:m])))
    rates = np.log2(np.array(errs[:-1]) / np.array(errs[1:]))
    assert np.all(rates > 1.8), (errs, rates)  # second order (tolerance: rate > 1.8)


def test_paper_scheme_converges_at_first_order_at_best():
    """Against the second-order solution: the error of the footnote scheme (CFL 1/2) falls
    like h^0.8-h^1 (kinks carried by the data limit the max-norm rate below 1)."""
    ref = simulate(P, omega0=5.0, ic="perturbed", t_end=4.0, cells=640, linear=True)
    times = np.linspace(0, 4.0, 41)
    errs = [
        np.max(
            np.abs(
                _z_on(
                    simulate(
                        P,
                        omega0=5.0,
                        ic="perturbed",
                        t_end=4.0,
                        cells=n,
                        linear=True,
                        scheme="paper",
                    ),
                    times,
                )
                - _z_on(ref, times)
            )
        )
        for n in (40, 80, 160)
    ]
    rates = np.log2(np.array(errs[:-1]) / np.array(errs[1:]))
    assert np.all((rates > 0.7) & (rates < 1.3)), (errs, rates)


# --------------------------------------------------------------------------- references
@pytest.mark.parametrize("case", ["linear", "stick-slip"])
def test_agrees_with_method_of_lines(case):
    """Short horizon (8 s) containing, for the nonlinear case, stick and slip phases."""
    om, kp, ki, A = 5.0, 1e-3, 10.0, 0.1
    linear = case == "linear"
    eq = equilibrium(_point(om, kp, ki), params=P)
    nodes = 401
    x = np.linspace(0, 1, nodes)
    phi0 = (1 + A * np.sin(x)) * eq.phi(x)
    te = np.linspace(0, 8.0, 161)
    ts, zs, events = mol_solve(
        P, om, kp, ki, phi0, np.full(nodes, om), (eq.z1, eq.z2), 8.0, nodes, te, linear=linear
    )
    r = simulate(
        P, omega0=om, kp=kp, ki=ki, ic="perturbed", amplitude=A, t_end=8.0, cells=320, linear=linear
    )
    scale = np.max(np.abs(zs))
    err = np.max(np.abs(_z_on(r, ts) - zs)) / scale
    assert err < 2e-3, err  # tolerance: 0.2 % of max |z1| (MOL error ~ h^2 at 400 nodes)
    if not linear:
        sticks = [t for t, k in events if k == "stick"]
        slips = [t for t, k in events if k == "slip"]
        assert len(sticks) >= 2 and len(slips) >= 1
        ours = r.stick_intervals
        assert ours.shape[0] == len(sticks)
        assert np.allclose(ours[:, 0], sticks, atol=2e-3)  # tolerance: 2 ms on event times
        assert np.allclose(ours[: len(slips), 1], slips, atol=2e-3)


def test_agrees_with_method_of_lines_from_rest():
    """From rest (fig:highOmega0 data): stuck at t = 0, break-away located inside a step."""
    om = 20.0
    nodes = 401
    te = np.linspace(0, 5.0, 101)
    zero = np.zeros(nodes)
    ts, zs, events = mol_solve(P, om, 1e-3, 10.0, zero, zero, (0.0, 0.0), 5.0, nodes, te)
    r = simulate(P, omega0=om, ic="rest", t_end=5.0, cells=320)
    assert events[0][1] == "slip"
    assert r.stick_intervals[0, 0] == 0.0
    assert r.stick_intervals[0, 1] == pytest.approx(events[0][0], abs=2e-3)
    err = np.max(np.abs(_z_on(r, ts) - zs)) / np.max(np.abs(zs))
    assert err < 5e-3, err  # tolerance 0.5 % (rest data violate the top BC: a jump travels)


@pytest.mark.parametrize("linear", [True, False])
def test_gamma_zero_matches_neutral_delay_form(linear):
    p0 = dataclasses.replace(P, gamma_t=0.0)
    om, kp, ki, A = 10.0, 1e-3, 10.0, 0.2  # no stick phase within 6 s
    ic = ic_perturbed(_point(om, kp, ki), A, params=p0)
    eq = equilibrium(_point(om, kp, ki), params=p0)

    def chi(xv, sign):
        xv = np.asarray(xv, dtype=float)
        return om + sign * p0.c * ic.phi_x(xv)

    zfun = delay_solve(
        p0, om, kp, ki, lambda s: chi(s, 1), lambda s: chi(s, -1), (eq.z1, eq.z2), 6.0, linear
    )
    r = simulate(p0, omega0=om, kp=kp, ki=ki, ic=ic, t_end=6.0, cells=160, linear=linear)
    assert r.stick_intervals.size == 0
    times = np.linspace(0, 6.0, 61)
    err = np.max(np.abs(_z_on(r, times) - zfun(times)))
    assert err < 2e-4 * om, err  # tolerance: 2e-4 relative (second order at 160 cells)


# --------------------------------------------------------------------------- energy
def _phys_energy_series(p, r, ki):
    x, times, chi = r.profiles()
    idx = np.searchsorted(r.t, times)
    return (
        times,
        np.array(
            [physical_energy(Gains(ki=ki), r.eq, x, chi[i], (r.z1[j], r.z2[j]), params=p)
             for i, j in enumerate(idx)]
        ),
        idx,
    )


def test_energy_conserved_without_dissipation():
    """gamma_t = 0, g + kp = 0, c_b = 0: the mechanical energy of eq:problemLin is constant."""
    p0 = dataclasses.replace(P, gamma_t=0.0, g=0.0, c_b=0.0)
    drift = []
    for n in (40, 80):
        r = simulate(
            p0,
            omega0=5.0,
            kp=0.0,
            ki=10.0,
            ic="perturbed",
            amplitude=0.3,
            t_end=10.0,
            cells=n,
            linear=True,
            profile_every=n // 4,
        )
        _, E, _ = _phys_energy_series(p0, r, 10.0)
        drift.append(np.max(np.abs(E - E[0])) / E[0])
    assert drift[1] < 3e-3, drift  # tolerance: 3e-3 relative drift over 10 s at 80 cells
    assert drift[0] / drift[1] > 3.0, drift  # and it is a discretisation error (~dt^2)


def test_energy_balance_with_dissipation():
    """E(t) - E(0) = -int [gamma_t ||phi_t~||^2 + c^2 (g + kp) phi_t~(0)^2 + c^2 alpha2 c_b
    z1~^2 / alpha1] (physical parameters, larger g and kp to make the terms visible)."""
    p1 = dataclasses.replace(P, g=0.05)
    kp, ki, om = 0.02, 10.0, 5.0
    r = simulate(
        p1,
        omega0=om,
        kp=kp,
        ki=ki,
        ic=ic_energy(_point(om, kp, ki), params=p1),
        t_end=5.0,
        cells=160,
        linear=True,
        profile_every=1,
    )
    times, E, idx = _phys_energy_series(p1, r, ki)
    x, _, chi = r.profiles()
    d = chi - r.eq.chi(x)[None]
    pt = 0.5 * (d[..., 0] + d[..., 1])
    diss = (
        p1.gamma_t * trapezoid(pt**2, x, axis=1)
        + p1.c**2 * (p1.g + kp) * pt[:, 0] ** 2
        + p1.c**2 * p1.alpha2 * p1.c_b / p1.alpha1 * (r.z1[idx] - om) ** 2
    )
    lost = np.concatenate([[0.0], np.cumsum(0.5 * (diss[1:] + diss[:-1]) * np.diff(times))])
    # skip the first wave transit: the energy IC violates the top BC (a jump travels)
    resid = np.abs(E - E[0] + lost)[times > 0]
    assert np.max(resid) < 2e-2 * (E[0] - E[-1]), (np.max(resid), E[0] - E[-1])
    assert E[-1] < 0.9 * E[0]


def test_energy_norm_series_matches_definition():
    r = simulate(P, omega0=5.0, ic="energy", t_end=2.0, cells=40, linear=True, profile_every=7)
    x, times, chi = r.profiles()
    idx = np.searchsorted(r.t, times)
    for i, j in enumerate(idx):
        d = chi[i] - r.eq.chi(x)
        pt = 0.5 * (d[:, 0] + d[:, 1])
        px = (d[:, 0] - d[:, 1]) / (2 * P.c)
        ref = (
            (r.z1[j] - r.eq.z1) ** 2
            + (r.z2[j] - r.eq.z2) ** 2
            + trapezoid(P.c**2 * px**2 + pt**2, x)
        )
        assert r.energy[j] == pytest.approx(ref, rel=1e-12)


# --------------------------------------------------------------------------- Legendre
def test_lemma_chi_k_along_trajectory():
    from drilltutor.legendre.verify import lemma_residual_along

    rel = []
    for n in (80, 160):
        r = simulate(
            P,
            omega0=5.0,
            ic="perturbed",
            amplitude=0.3,
            t_end=1.0,
            cells=n,
            linear=True,
            profile_every=1,
        )
        x, times, chi = r.profiles()
        res = lemma_residual_along(3, x, times[2:-2], chi[2:-2], P.c, P.gamma_t)
        rel.append(res.relative)
    # tolerance 1e-2 at 160 cells, and shrinking with the grid (the data carry kinks,
    # so the finite-difference check converges at first order here)
    assert rel[1] < 1e-2 and rel[0] / rel[1] > 1.6, rel
    for source in ("defTheo", "appendix"):  # the printed matrices fail by O(1)
        bad = lemma_residual_along(3, x, times[2:-2], chi[2:-2], P.c, P.gamma_t, source=source)
        assert bad.relative > 0.1, (source, bad.relative)


# --------------------------------------------------------------------------- friction, batch
def test_recorded_friction_is_the_set_valued_selection():
    r = simulate(P, omega0=5.0, ic="perturbed", t_end=30.0, cells=80)
    assert r.stick_intervals.shape[0] >= 3
    bound = static_bound(friction=P.friction)
    st = r.stuck
    assert np.all(np.abs(r.friction[st]) <= bound * (1 + 1e-12))
    assert np.all(r.z1[st] == 0.0)
    slip = ~st
    assert np.allclose(r.friction[slip], T_nl(r.z1[slip], friction=P.friction), rtol=1e-12,
                       atol=1e-9)
    # while stuck the selection balances the driving torque (alpha1 / (c alpha2)) chi2(1)
    assert np.any(np.abs(r.friction[st]) < 0.99 * bound)


def test_batch_equals_single_runs():
    oms = np.array([3.0, 5.0, 12.0])
    rs = run([_point(om) for om in oms], scheme=Filippov(cells=40), t_end=20.0)
    for om, rb in zip(oms, rs, strict=True):
        r1 = simulate(P, omega0=float(om), t_end=20.0, cells=40)
        assert np.max(np.abs(r1.z1 - rb.z1)) < 1e-9
        assert np.max(np.abs(r1.energy - rb.energy)) < 1e-7 * np.max(r1.energy)
        assert r1.stick_intervals.shape == rb.stick_intervals.shape
        assert np.allclose(r1.stick_intervals, rb.stick_intervals, atol=1e-12)


def test_batched_initial_conditions_and_paper_scheme():
    ics = [ic_perturbed(_point(5.0), a, params=P) for a in (0.0, 0.2)]
    rs = run(_point(5.0), ic=ics, t_end=5.0, scheme=FirstOrder(cells=20))
    assert len(rs) == 2
    assert np.max(np.abs(rs[0].z1 - 5.0)) < 1e-9  # A = 0 is the equilibrium
    assert np.max(np.abs(rs[1].z1 - 5.0)) > 1e-3


def test_sweep_uses_batches_and_executor():
    from concurrent.futures import ThreadPoolExecutor

    opts = SweepOptions(
        model=TorsionalModel(P), t_end=90.0, scheme=Filippov(cells=20), batch_size=2
    )
    a = sweep_omega0([4.0, 6.0, 30.0], options=opts)
    with ThreadPoolExecutor(max_workers=1) as ex:
        b = sweep_omega0([4.0, 6.0, 30.0], options=opts, executor=ex)
    assert np.allclose(a.column("z1_max"), b.column("z1_max"))
    assert len(a.peaks) == 3
    assert list(a.oscillating) == [True, True, False]
    assert np.isnan(a.frequency[2]) and a.frequency[0] > 0


# --------------------------------------------------------------------------- statistics
def test_limit_cycle_stats_on_a_known_signal():
    t = np.linspace(0, 60, 6001)
    z = 5 + 3 * np.sin(2 * np.pi * 0.2 * t) + 0.1 * np.sin(2 * np.pi * 3 * t)
    e = z**2
    r = SimulationResult(
        t=t,
        z1=z,
        z2=0 * t,
        phi_t0=0 * t,
        energy=e,
        friction=0 * t,
        stuck=t > 50,
        stick_intervals=np.zeros((0, 2)),
        x=np.linspace(0, 1, 3),
        profile_times=t[:1],
        chi_profiles=np.zeros((1, 3, 2)),
        omega0=5.0,
        kp=0.0,
        ki=1.0,
        cells=2,
        dt=0.01,
        scheme="filippov",
        linear=False,
        params=P,
    )
    s = limit_cycle_stats(r, window=0.5)
    assert s.frequency == pytest.approx(0.2, rel=2e-3)
    assert s.z1_max == pytest.approx(z[t >= 30].max())
    assert s.max_dev == pytest.approx(np.max(np.abs(z[t >= 30] - 5)))
    assert s.stuck_fraction == pytest.approx(1 / 3, abs=1e-3)
    assert s.sustained
    r2 = dataclasses.replace(r, z1=5 + (z - 5) * np.exp(-0.05 * t))
    s2 = limit_cycle_stats(r2, window=0.5)
    assert s2.period is not None and not s2.sustained
    with pytest.raises(ValueError, match="window"):
        limit_cycle_stats(r, window=0.0)


def test_converging_run_has_no_period():
    r = simulate(P, omega0=10.0, ic="equilibrium", t_end=10.0, cells=20)
    s = r.limit_cycle_stats()
    assert s.period is None and s.frequency is None
    assert s.stuck_fraction == 0.0


def test_phi_profiles_and_compatibility_projection():
    r = simulate(P, omega0=5.0, ic="rest", t_end=1.0, cells=20, profile_every=5)
    x, times, pt, px = r.phi_profiles()
    assert pt.shape == (times.size, x.size)
    # outgoing boundary values obey the boundary conditions at every saved time
    kp, ki = r.kp, r.ki
    idx = np.searchsorted(r.t, times)
    top = (P.g + kp) * pt[:, 0] - kp * r.omega0 + ki * r.z2[idx]
    assert np.allclose(px[:, 0], top, atol=1e-10)
    assert np.allclose(pt[:, -1], r.z1[idx], atol=1e-12)


# --------------------------------------------------------------------------- axial cascade
def test_axial_cascade_steady_speed_and_order():
    from drilltutor.models import axial_steady_speed, simulate_axial

    r = simulate(P, omega0=10.0, ic="equilibrium", t_end=60.0, cells=20, linear=True)
    a = simulate_axial(r, cells=40)
    T = P.c_b * 10.0 + float(T_nl(10.0, friction=P.friction))
    v = axial_steady_speed(T, params=P)
    assert a.v_inf == pytest.approx(v)
    assert abs(a.y1[-1] - v) < 1e-6 * abs(v)  # settles to the steady axial speed
    # psi_xx = gamma_a v / c_a^2 and both boundary rows hold at that speed
    px1 = -P.beta2 * T / P.beta1
    px0 = px1 - P.gamma_a * v / P.c_a**2
    assert px0 == pytest.approx(P.h * v, rel=1e-9)
    # second order on a smooth forcing (fine torsional record)
    tor = simulate(P, omega0=5.0, ic="perturbed", amplitude=0.3, t_end=6.0, cells=640, linear=True)
    runs = {n: simulate_axial(tor, cells=n) for n in (20, 40, 80, 160)}
    errs = []
    for n in (20, 40, 80):
        c, f = runs[n], runs[2 * n]
        m = min(c.t.size, (f.t.size + 1) // 2)
        errs.append(np.max(np.abs(f.y1[: 2 * m - 1 : 2] - c.y1[:m])))
    rates = np.log2(np.array(errs[:-1]) / np.array(errs[1:]))
    assert np.all(rates > 1.8), (errs, rates)
    with pytest.raises(ValueError, match="cells"):
        simulate_axial(tor, cells=1)
