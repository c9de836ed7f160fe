"""drilltutor.models: the compiled kernel against the numpy reference, the object API and
the edges (coarse grids, divergence, resource limits, number types, complex data)."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from drilltutor.errors import ParameterError, ParameterTypeError, ResourceLimitError
from drilltutor.limits import Limits
from drilltutor.models import (
    DIVERGENCE_BOUND,
    AtEquilibrium,
    Filippov,
    FirstOrder,
    InitialCondition,
    Perturbed,
    Rest,
    SaveAt,
    TorsionalModel,
    equilibrium,
    estimate,
    ic_perturbed,
    simulate,
)
from drilltutor.operating import OperatingPoint
from drilltutor.parameters import normalize

P = normalize()
NUMPY = Filippov(cells=40, backend="numpy")
NUMBA = Filippov(cells=40, backend="numba")


@pytest.mark.parametrize("linear", [False, True])
def test_kernel_agrees_with_numpy_reference(linear):
    """Batch over speeds with stick-slip (3, 5), reversal-free slip (12) and from rest."""
    pts = [OperatingPoint(omega0=om) for om in (3.0, 5.0, 12.0)]
    model = TorsionalModel(P, linear=linear)
    for ic in ("perturbed", "rest"):
        ref = simulate(pts, ic=ic, model=model, scheme=NUMPY, t_end=30.0)
        new = simulate(pts, ic=ic, model=model, scheme=NUMBA, t_end=30.0)
        for a, b in zip(ref, new, strict=True):
            assert np.array_equal(a.t, b.t)
            assert np.max(np.abs(a.z1 - b.z1)) < 1e-9
            assert np.max(np.abs(a.z2 - b.z2)) < 1e-9
            assert np.max(np.abs(a.energy - b.energy)) < 1e-9 * np.max(a.energy)
            assert np.array_equal(a.stuck, b.stuck)
            assert a.stick_intervals.shape == b.stick_intervals.shape
            assert np.allclose(a.stick_intervals, b.stick_intervals, atol=1e-12)
            assert not linear or a.stick_intervals.size == 0
        assert linear or sum(r.stick_intervals.shape[0] for r in ref) >= 3


def test_kernel_agrees_with_profiles_and_sparse_records():
    save = SaveAt(every=7, profiles_every=50)
    a = simulate(scheme=NUMPY, t_end=10.0, save=save)
    b = simulate(scheme=NUMBA, t_end=10.0, save=save)
    assert np.array_equal(a.t, b.t) and np.array_equal(a.profile_times, b.profile_times)
    assert np.max(np.abs(a.chi_profiles - b.chi_profiles)) < 1e-8
    assert np.max(np.abs(a.z1 - b.z1)) < 1e-9
    # records every 7 steps and at the last one
    assert np.allclose(np.diff(a.t[:-1]), 7 * a.dt)


@pytest.fixture
def launches(monkeypatch):
    """Counts the threaded kernel launches; every kernel call of a batch launches threads
    (however little its work)."""
    from drilltutor.models import _kernel

    monkeypatch.setattr(_kernel, "PARALLEL_MIN_WORK", 0)
    calls: list[int] = []
    launch = _kernel.KernelStepper._launch
    monkeypatch.setattr(
        _kernel.KernelStepper, "_launch", lambda self, *a: calls.append(1) or launch(self, *a)
    )
    return calls


_FIELDS = ("t", "z1", "z2", "phi_t0", "energy", "friction", "stuck", "stick_intervals",
           "chi_profiles")  # fmt: skip


def test_parallel_batch_equals_serial_kernel_member_by_member(launches):
    """The threaded batch is bitwise the serial kernel's, with members that stick-slip
    (events), slip only and diverge (an early exit), and records between profiles."""
    numba = pytest.importorskip("numba")
    if numba.config.NUMBA_NUM_THREADS < 2:
        pytest.skip("one numba thread: no parallel batch")
    pts = [OperatingPoint(omega0=om) for om in (2.0, 3.0, 4.0, 5.0, 8.0, 12.0, 20.0)]
    pts.append(OperatingPoint(ki=-10.0))
    save = SaveAt(every=3, profiles_every=400)
    par = simulate(pts, scheme=NUMBA, t_end=30.0, save=save)
    n_launches = len(launches)
    assert n_launches >= 1
    before = numba.get_num_threads()
    numba.set_num_threads(1)
    try:
        ser = simulate(pts, scheme=NUMBA, t_end=30.0, save=save)
    finally:
        numba.set_num_threads(before)
    assert len(launches) == n_launches  # one thread: the serial kernel only
    assert par[-1].diverged and sum(r.stick_intervals.shape[0] for r in par) >= 3
    for a, b in zip(par, ser, strict=True):
        for f in _FIELDS:
            assert np.array_equal(getattr(a, f), getattr(b, f), equal_nan=True), f
        assert a.diverged_at == b.diverged_at
    # a single run (the serial kernel, no threads) is the same trajectory bit for bit (up to
    # its own end when it diverges: the batch records on); the energy's vectorised sum may
    # round differently with the member's place in the batch
    for pt, a in zip(pts, par, strict=True):
        one = simulate(pt, scheme=NUMBA, t_end=30.0, save=save)
        m = one.t.size
        for f in ("t", "z1", "z2", "friction"):
            assert np.array_equal(getattr(a, f)[:m], getattr(one, f), equal_nan=True), f
        assert np.array_equal(a.stick_intervals, one.stick_intervals)


_SIX = [OperatingPoint(omega0=om) for om in (3.0, 4.0, 5.0, 8.0, 12.0, 20.0)]


def _six_z1() -> list:
    return [r.z1 for r in simulate(_SIX, scheme=NUMBA, t_end=20.0)]


def test_concurrent_batches_from_threads(launches):
    """Python threads running batches at once (one at a time launches threads, the others
    run the serial kernel) get the results of one run at a time."""
    from concurrent.futures import ThreadPoolExecutor

    ref = _six_z1()
    with ThreadPoolExecutor(max_workers=2) as ex:
        outs = list(ex.map(lambda _: _six_z1(), range(4)))
    assert launches
    for out in outs:
        assert all(np.array_equal(a, b) for a, b in zip(ref, out, strict=True))


def test_batch_in_a_forked_child_of_a_threaded_process(launches):
    """A fork process pool after a threaded batch (GNU OpenMP would abort the child)."""
    import multiprocessing
    from concurrent.futures import ProcessPoolExecutor

    if "fork" not in multiprocessing.get_all_start_methods():
        pytest.skip("no fork on this platform")
    ref = _six_z1()
    assert launches
    with ProcessPoolExecutor(1, mp_context=multiprocessing.get_context("fork")) as ex:
        out = ex.submit(_six_z1).result(timeout=300)
    assert all(np.array_equal(a, b) for a, b in zip(ref, out, strict=True))


def test_kernels_compile_for_one_signature_each(launches):
    """A single run and a threaded batch share one compiled driver (a second signature is a
    second compile of the whole kernel in a fresh process; the functions it calls are
    checked where they are compiled, tests/test_soundness.py, no cache)."""
    pytest.importorskip("numba")
    from drilltutor.models import _kernel

    simulate(scheme=NUMBA, t_end=2.0)
    simulate(_SIX[:2], scheme=NUMBA, t_end=2.0)
    if _kernel.threads() > 1:
        assert launches
    assert len(_kernel.compiled().signatures) == 1, _kernel.compiled().signatures


def test_batch_over_points_and_over_initial_conditions():
    pts = [OperatingPoint(omega0=4.0), OperatingPoint(omega0=6.0, kp=2e-3)]
    rs = simulate(pts, scheme=Filippov(cells=20), t_end=5.0)
    assert isinstance(rs, tuple) and [r.omega0 for r in rs] == [4.0, 6.0]
    assert rs[1].kp == 2e-3 and rs[1].point == pts[1]
    one = simulate(pts[1], scheme=Filippov(cells=20), t_end=5.0)
    assert np.max(np.abs(one.z1 - rs[1].z1)) < 1e-12
    kinds = [Rest(), AtEquilibrium(), Perturbed(0.3)]
    rs2 = simulate(ic=kinds, scheme=Filippov(cells=20), t_end=2.0)
    assert len(rs2) == 3 and np.max(np.abs(rs2[1].z1 - 5.0)) < 1e-9
    with pytest.raises(ParameterError, match="one entry per batch member"):
        simulate(pts, ic=[Rest()], t_end=1.0)


@pytest.mark.parametrize("cells", [2, 3, 7, 14])
@pytest.mark.parametrize("ic", ["perturbed", "rest", "energy"])
def test_coarse_grids_run(cells, ic):
    r = simulate(ic=ic, scheme=Filippov(cells=cells), t_end=30.0)
    assert not r.diverged and np.all(np.isfinite(r.z1)) and np.all(np.isfinite(r.energy))
    assert r.stick_intervals.shape[0] >= 1


def test_huge_amplitude_runs_both_backends():
    for scheme in (NUMPY, NUMBA, FirstOrder(cells=40)):
        r = simulate(ic=Perturbed(100.0), scheme=scheme, t_end=10.0)
        assert not r.diverged and np.all(np.isfinite(r.z1))


@pytest.mark.parametrize("scheme", [NUMPY, NUMBA, FirstOrder(cells=40)])
def test_diverging_run_is_marked_not_raised(scheme):
    r = simulate(OperatingPoint(ki=-10.0), scheme=scheme, t_end=20.0)
    assert r.diverged and r.diverged_at is not None
    ok = np.isfinite(r.z1)
    assert ok[0] and not ok[-1]
    t_last = r.t[ok][-1]
    # the record before the bound was crossed is inside the bound (relative to the state's
    # scale, here max(1, Omega0) for z1); the crossing is one step on
    assert np.max(np.abs(r.z1[ok] - r.omega0)) <= DIVERGENCE_BOUND * max(1.0, r.omega0)
    assert t_last < r.diverged_at <= t_last + r.dt * (1 + 1e-9)
    s = r.limit_cycle_stats()
    assert s.window_end == pytest.approx(t_last)


def test_batch_with_one_diverging_member():
    pts = [OperatingPoint(), OperatingPoint(ki=-10.0)]
    a, b = simulate(pts, scheme=Filippov(cells=20), t_end=20.0)
    assert not a.diverged and b.diverged
    assert np.all(np.isfinite(a.z1)) and a.t[-1] == pytest.approx(20.0, abs=a.dt)


def test_resource_limits_are_checked_first():
    with pytest.raises(ResourceLimitError, match="TiB.*limit"):
        simulate(t_end=1e9)
    with pytest.raises(ResourceLimitError, match="would take"):
        simulate(scheme=Filippov(cells=1_000_000))
    with pytest.raises(ResourceLimitError):
        simulate(t_end=10.0, limits=Limits(memory_bytes=1e3))
    from drilltutor.lumped import simulate_lumped
    from drilltutor.models import simulate_axial

    with pytest.raises(ResourceLimitError, match="simulate_axial"):
        simulate_axial(simulate(scheme=Filippov(cells=20), t_end=1.0), cells=10**9)
    with pytest.raises(ResourceLimitError, match="n_out"):
        simulate_lumped(n_out=10**12)
    mem, sec = estimate(TorsionalModel(), Filippov(), 100.0, SaveAt(), 1)
    assert 1e5 < mem < 1e8 and 0 < sec < 10


def test_numpy_number_types_are_accepted():
    pt = OperatingPoint(np.float32(5.0), np.float32(1e-3), np.int64(10))
    r = simulate(pt, ic=Perturbed(np.float32(0.1)), scheme=Filippov(cells=np.int64(20)),
                 t_end=np.float32(2.0))  # fmt: skip
    ref = simulate(ic=Perturbed(0.1), scheme=Filippov(cells=20), t_end=2.0)
    assert r.cells == 20 and isinstance(r.omega0, float)
    assert np.max(np.abs(r.z1 - ref.z1)) < 1e-5


def test_complex_and_wrong_typed_input_is_rejected():
    x = np.linspace(0, 1, 21)
    bad = InitialCondition(phi_x=np.zeros(21) + 1j, phi_t=0.0, z=(0.0, 0.0))
    with pytest.raises(ParameterTypeError, match="complex"):
        simulate(ic=bad, scheme=Filippov(cells=20), t_end=1.0)
    bad_z = InitialCondition(phi_x=0.0, phi_t=0.0, z=(1j, 0.0))
    with pytest.raises(ParameterTypeError, match="complex"):
        simulate(ic=bad_z, scheme=Filippov(cells=20), t_end=1.0)
    with pytest.raises(ParameterTypeError, match="point"):
        simulate("5", t_end=1.0)
    with pytest.raises(ParameterTypeError, match="ic"):
        simulate(ic=3.0, t_end=1.0)
    with pytest.raises(ParameterTypeError, match="save"):
        simulate(save=5, t_end=1.0)
    with pytest.raises(ParameterTypeError, match="cells"):
        Filippov(cells=2.0)
    with pytest.raises(ParameterError, match="backend"):
        Filippov(backend="gpu")
    assert x.size == 21


def test_equilibrium_and_initial_kinds_take_points():
    pt = OperatingPoint(omega0=7.0, ki=5.0)
    eq = equilibrium(pt, params=P)
    ic = ic_perturbed(pt, 0.0, params=P)
    x = np.linspace(0, 1, 11)
    px, ptv, z = ic.on_grid(x)
    assert np.allclose(px, eq.phi_x(x)) and np.allclose(ptv, 7.0)
    assert tuple(z) == (eq.z1, eq.z2)
    with pytest.raises(ParameterError, match="ki"):
        equilibrium(OperatingPoint(ki=0.0), params=P)


def test_sweep_on_a_spawned_process_pool_matches_serial():
    import multiprocessing
    from concurrent.futures import ProcessPoolExecutor

    from drilltutor.models import SweepOptions, sweep_omega0

    opts = SweepOptions(t_end=30.0, scheme=Filippov(cells=20), batch_size=2)
    serial = sweep_omega0([3.0, 6.0, 25.0], options=opts)
    ctx = multiprocessing.get_context("spawn")
    with ProcessPoolExecutor(1, mp_context=ctx) as ex:
        pooled = sweep_omega0([3.0, 6.0, 25.0], options=opts, executor=ex)
    for name in ("z1_max", "z1_min", "period", "stuck_fraction"):
        assert np.array_equal(serial.column(name), pooled.column(name), equal_nan=True)
    assert all(np.array_equal(a, b) for a, b in zip(serial.peaks, pooled.peaks, strict=True))


@settings(max_examples=12, deadline=None)
@given(
    omega0=st.floats(10.0, 30.0),
    kp=st.floats(0.0, 5e-3),
    ki=st.floats(1.0, 20.0),
    linear=st.booleans(),
    paper=st.booleans(),
)
def test_a_run_from_the_equilibrium_stays_there(omega0, kp, ki, linear, paper):
    """Above the speed where velocity weakening destabilises it (below ~8 rad/s the
    equilibrium is unstable and rounding errors grow, as they should)."""
    scheme = FirstOrder(cells=20) if paper else Filippov(cells=20)
    r = simulate(
        OperatingPoint(omega0, kp, ki),
        ic="equilibrium",
        model=TorsionalModel(P, linear=linear),
        scheme=scheme,
        t_end=2.0,
    )
    assert not r.diverged and r.stick_intervals.size == 0
    assert np.max(np.abs(r.z1 - omega0)) < 1e-8 * max(1.0, omega0)
    assert np.max(r.energy) < 1e-12 * max(1.0, omega0**2)


def test_first_order_kernel_agrees_with_numpy_reference():
    """The compiled first-order scheme makes the numpy stepper's arithmetic: linear and
    slipping members agree to rounding (bitwise but for the energy sum); a stuck bit's
    chatter amplifies ulp differences of exp, so stick-slip agrees bitwise only before it."""
    from drilltutor.models import FirstOrder

    pts = [OperatingPoint(omega0=om) for om in (3.0, 12.0, 40.0)]
    for linear in (False, True):
        model = TorsionalModel(P, linear=linear)
        for save in (SaveAt(), SaveAt(every=7, profiles_every=50)):
            kw = dict(model=model, t_end=20.0, save=save)
            ref = simulate(pts, scheme=FirstOrder(40, backend="numpy"), **kw)
            new = simulate(pts, scheme=FirstOrder(40, backend="numba"), **kw)
            for n, (a, b) in enumerate(zip(ref, new, strict=True)):
                assert np.array_equal(a.t, b.t)
                assert np.array_equal(a.profile_times, b.profile_times)
                m = a.t.size if (linear or n > 0) else int(np.searchsorted(a.t, 1.0))
                for f in ("z1", "z2", "phi_t0", "friction", "stuck"):
                    assert np.array_equal(getattr(a, f)[:m], getattr(b, f)[:m]), f
                assert np.allclose(a.energy[:m], b.energy[:m], rtol=1e-12, atol=0)
                if linear or n > 0:
                    assert np.array_equal(a.chi_profiles, b.chi_profiles)


@pytest.mark.parametrize("scheme", [NUMPY, NUMBA, "first-order numpy", "first-order numba"])
def test_save_without_energy(scheme):
    """SaveAt(energy=False) skips the energy sum: energy is None, every other series is
    bitwise the same as with it."""
    from drilltutor.models import FirstOrder

    if isinstance(scheme, str):
        scheme = FirstOrder(40, backend=scheme.split()[-1])
    pts = [OperatingPoint(omega0=om) for om in (5.0, 12.0)]
    a = simulate(pts, scheme=scheme, t_end=10.0, save=SaveAt(every=3))
    b = simulate(pts, scheme=scheme, t_end=10.0, save=SaveAt(every=3, energy=False))
    for x, y in zip(a, b, strict=True):
        assert x.energy is not None and y.energy is None
        for f in ("t", "z1", "z2", "phi_t0", "friction", "stuck", "chi_profiles"):
            assert np.array_equal(getattr(x, f), getattr(y, f)), f
    with pytest.raises(TypeError, match="energy"):
        SaveAt(energy=1)
