"""Property-based tests (hypothesis) of invariants that hold on every valid input (issue 10).

* the spectrum's stability verdict agrees with a long linear simulation's growth or decay;
* a certified decay rate (Corollary 1, rigorous form) never exceeds the exact one;
* a simulation started at the equilibrium (the paper's Lemma 1) stays there;
* the mechanical energy balance holds along linear runs of the paper's Eq. (10).

The model calls go through the three small adapters below, so a change of the simulation API
is one edit here.
"""

from __future__ import annotations

import dataclasses

import numpy as np
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st
from scipy.integrate import trapezoid

from drilltutor import Gains
from drilltutor.parameters import normalize

P = normalize()
SETTINGS = settings(
    max_examples=6, deadline=None, derandomize=True,
    suppress_health_check=[HealthCheck.too_slow],
)

kps = st.floats(min_value=0.0, max_value=2e-3, allow_nan=False)
kis = st.one_of(st.floats(min_value=0.5, max_value=25.0), st.floats(min_value=-25.0,
                                                                     max_value=-0.5))
omegas = st.floats(min_value=1.0, max_value=25.0)


# --------------------------------------------------------------------------- adapters
def _run(params, omega0, kp, ki, ic, t_end, cells, *, linear, amplitude=0.1, profiles=None):
    from drilltutor.models import Filippov, Perturbed, SaveAt, TorsionalModel, simulate
    from drilltutor.operating import OperatingPoint

    kind = Perturbed(amplitude) if ic == "perturbed" else ic
    return simulate(OperatingPoint(omega0, kp, ki), ic=kind,
                    model=TorsionalModel(params, linear=linear), scheme=Filippov(cells),
                    t_end=t_end, save=SaveAt(profiles_every=profiles))


def _exact_rate(kp, ki):
    from drilltutor.spectrum import spectral_verdict

    return spectral_verdict(Gains(kp, ki), params=P).decay_rate


def _certified_rate(kp, ki, N):
    from drilltutor.theorem1 import decay_rate

    return decay_rate(N, Gains(kp, ki), form="rigorous").mu


# --------------------------------------------------------------------------- properties
@SETTINGS
@given(kp=kps, ki=kis)
def test_spectrum_verdict_agrees_with_linear_simulation(kp, ki):
    rate = _exact_rate(kp, ki)
    assume(abs(rate) > 0.02)  # away from the boundary, so 150 s show growth or decay clearly
    r = _run(P, 5.0, kp, ki, "perturbed", 150.0, 40, linear=True)
    e = np.asarray(r.energy, dtype=float)
    early = np.nanmax(np.abs(e[: len(e) // 10]))
    late = np.abs(e[-len(e) // 10:])
    if rate > 0:  # stable: the deviation energy decays
        assert np.all(np.isfinite(late)) and np.max(late) < 0.5 * early
    else:  # unstable: it grows (or the run is stopped as diverged)
        assert getattr(r, "diverged", False) or np.nanmax(late) > 2.0 * early


@SETTINGS
@given(kp=st.floats(min_value=1e-4, max_value=2e-3), ki=st.floats(min_value=0.5, max_value=20.0),
       N=st.sampled_from([0, 1]))
def test_certified_decay_rate_never_exceeds_the_exact_one(kp, ki, N):
    certified = _certified_rate(kp, ki, N)
    exact = _exact_rate(kp, ki)
    assert certified <= exact + 1e-6, (certified, exact)


@SETTINGS
@given(omega0=omegas, kp=kps, ki=st.floats(min_value=0.5, max_value=25.0),
       linear=st.booleans())
def test_simulation_from_the_equilibrium_stays_there(omega0, kp, ki, linear):
    # Only a stable equilibrium keeps round-off small: the linear loop must be stable and,
    # for the nonlinear loop, the friction slope T_nl'(omega0) must not feed energy in
    # (at omega0 = 1 it is about -1660 N m s and a 1e-16 deviation reaches sticking in
    # seconds; above 20 rad/s it is below 1e-4 N m s).
    assume(linear or omega0 >= 20.0)
    assume(_exact_rate(kp, ki) > 0.0)
    r = _run(P, omega0, kp, ki, "equilibrium", 50.0, 40, linear=linear)
    # round-off only; an unstable equilibrium amplifies it by at most exp(0.1 * 50) here
    assert np.max(np.abs(np.asarray(r.z1) - omega0)) < 1e-9 * max(1.0, omega0)
    assert np.max(np.abs(np.asarray(r.z2) - r.z2[0])) < 1e-9 * max(1.0, abs(r.z2[0]))


@settings(max_examples=4, deadline=None, derandomize=True,
          suppress_health_check=[HealthCheck.too_slow])
@given(kp=st.floats(min_value=5e-3, max_value=3e-2), ki=st.floats(min_value=2.0, max_value=20.0),
       amplitude=st.floats(min_value=0.05, max_value=0.5))
def test_energy_balance_along_linear_runs(kp, ki, amplitude):
    """E(t) - E(0) = -int [gamma_t ||phi_t~||^2 + c^2 (g + kp) phi_t~(0)^2
    + c^2 alpha2 c_b z1~^2 / alpha1] dt along Eq. (10) (g enlarged to make the terms visible)."""
    from drilltutor.models import physical_energy

    p1 = dataclasses.replace(P, g=0.05)
    om = 5.0
    r = _run(p1, om, kp, ki, "perturbed", 3.0, 160, linear=True, amplitude=amplitude,
             profiles=1)
    x, times, chi = r.profiles()
    idx = np.searchsorted(r.t, times)
    E = np.array([physical_energy(Gains(kp, ki), r.eq, x, chi[i], (r.z1[j], r.z2[j]),
                                   params=p1)
                  for i, j in enumerate(idx)])
    d = chi - r.eq.chi(x)[None]
    pt = 0.5 * (d[..., 0] + d[..., 1])
    diss = (p1.gamma_t * trapezoid(pt**2, x, axis=1) + p1.c**2 * (p1.g + kp) * pt[:, 0] ** 2
            + p1.c**2 * p1.alpha2 * p1.c_b / p1.alpha1 * (r.z1[idx] - om) ** 2)
    lost = np.concatenate([[0.0], np.cumsum(0.5 * (diss[1:] + diss[:-1]) * np.diff(times))])
    resid = np.abs(E - E[0] + lost)
    assert np.max(resid) < 3e-2 * max(E[0] - E[-1], 1e-12) + 1e-9 * E[0], (np.max(resid), E[0])
