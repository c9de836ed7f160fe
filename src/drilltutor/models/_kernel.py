"""The compiled (numba) kernel of the second-order Filippov scheme.

The same step as :class:`.filippov.NumpyStepper`, written member by member with plain loops
so that numba compiles it (``cache=True``: compiled once per machine).  The bit's event
functions of :mod:`._bit` and the friction branch of :mod:`drilltutor.friction` are
compiled from their own source, so the friction law stays written once.  numba is imported
on first use only.

One compiled member step and one compiled driver, a loop over a range of members that
releases the GIL (``nogil``): a single run calls it on its one member; a batch calls it on
one member at a time from a few Python threads (no ``parallel=True`` driver: its compile
cost as much as the rest of the kernel's).  Each member touches only its own rows and
scratch, so the threaded batch is bitwise the serial one.  Within a member the loops over
the nodes are already vectorised (SIMD) by LLVM.

Cold start: every kernel is compiled for the one signature its stepper passes (arrays of a
fixed dtype and layout, no literal arguments), and the kernels avoid numba features whose
implementation compiles much more than they do (a slice assignment compiles its shape
check's error message, string formatting included).
"""

from __future__ import annotations

import functools
import hashlib
import inspect
import os
import sys
import threading
import types
from pathlib import Path

import numpy as np

from ..friction import slip_magnitude
from . import _bit
from ._bit import MAX_EVENTS_PER_STEP, _event_step, slip_slope
from ._problem import Problem, Records, State
from ._result import DIVERGENCE_BOUND

__all__ = ["available", "threads", "KernelStepper", "FirstOrderKernelStepper", "njit"]

EVENT_CAPACITY = 4 * MAX_EVENTS_PER_STEP
#: Members a thread takes at a time in a parallel batch.  Members differ in cost (stick-slip
#: events) and a thread may share its core with other processes: handing out one member at
#: a time lets the other threads take up the slack (rather than one equal block per thread
#: up front).
CHUNK = 1
#: Least work (member-steps x nodes) of a kernel call worth a thread launch, a few
#: milliseconds of serial work: a launch costs tens of microseconds on idle cores and up to
#: milliseconds on cores busy with other processes (a batch saving profiles every few steps
#: would otherwise launch the threads hundreds of times for little work each).
PARALLEL_MIN_WORK = 1_000_000


@functools.cache
def available() -> bool:
    """Whether numba imports."""
    try:
        import numba  # noqa: F401
    except ImportError:  # pragma: no cover - numba is a dependency
        return False
    return True


def _run_member(i, U, z1, z2, mode, F, slope, kdone, alive, div_t, cst, M, Uinf, wflat,
                c, ints, R, ev_t, ev_k, ev_n):  # fmt: skip
    """Advance member ``i`` from ``kdone[i]`` to step ``ints[0]`` (or until its event buffer
    is nearly full).  ``cst[:, i] = (m_r1 x3, m_r3 x3, kcon x3, Omega0, T0, zinf1, zinf2,
    bound1, bound2)`` (the divergence bounds on ``|z - z_inf|``);
    ``M = (dt, a, kap)``; ``ints = (k1, n_steps, every, nsub, linear, record energy)``.
    Touches only row ``i`` of the arrays it writes, so members may run on different
    threads."""
    n1 = U.shape[2]
    n = n1 - 1
    A1c, a2cb, a2, T_sb, mu_cb, dmu, gb, bound, Kd = c
    dt, a, kap = M[0], M[1], M[2]
    k1, n_steps, every, nsub, linear = ints[0], ints[1], ints[2], ints[3], ints[4]
    with_energy = ints[5]
    hdt, a2x, hs = 0.5 * dt, 2.0 * a, dt / nsub
    room = ev_t.shape[1] - MAX_EVENTS_PER_STEP - 1
    u = U[i].copy()
    v = np.empty_like(u)
    z1f, z2f, sf, mf, Ff = z1[i], z2[i], slope[i], mode[i], F[i]
    omf, T0f = cst[9, i], cst[10, i]
    k = kdone[i]
    while k < k1 and ev_n[i] <= room:
        k += 1
        # one fused pass over the interior nodes: the bit-side correction (s = (u0 + u1) a),
        # the shift of the characteristics and the top-side correction (S), with the same
        # arithmetic in the same order as three passes (bitwise the same step)
        u0, u1, v0, v1 = u[0], u[1], v[0], v[1]
        for j in range(1, n):
            p0 = u0[j + 1] - (u0[j + 1] + u1[j + 1]) * a
            p1 = u1[j - 1] - (u0[j - 1] + u1[j - 1]) * a
            S = (p0 + p1) * kap
            v0[j] = p0 - S
            v1[j] = p1 - S
        r1 = u0[1] - (u0[1] + u1[1]) * a
        r3 = z2f + 0.5 * hdt * (u[0, 0] + u[1, 0]) - dt * omf
        v[0, 0] = cst[0, i] * r1 + cst[3, i] * r3 + cst[6, i]
        v[1, 0] = cst[1, i] * r1 + cst[4, i] * r3 + cst[7, i]
        z2f = cst[2, i] * r1 + cst[5, i] * r3 + cst[8, i]
        w0, q = u1[n], u1[n - 1] - (u0[n - 1] + u1[n - 1]) * a
        zpred = z1f + dt * sf
        w1 = q - a2x * zpred
        if linear:
            ln = A1c * (w1 - zpred) - a2cb * zpred - a2 * T0f
            z1f = z1f + hdt * (sf + ln)
            wf = q - a2x * z1f
            sf = A1c * (wf - z1f) - a2cb * z1f - a2 * T0f
            Ff = T0f
        else:
            if mf == 0 and abs(Kd * w1) <= bound:
                Ff = Kd * w1
            elif mf == 0:
                # (mf, not a literal 0: one compiled version of the event step)
                z1f, mf, Ff, sf = _event_step(
                    0.0, mf, w0, w1, dt, nsub, c, (k - 1) * dt, ev_t, ev_k, ev_n, i
                )
            else:
                zc, fa = z1f, sf
                for isub in range(nsub):
                    if isub:
                        fa = slip_slope(zc, w0 + (w1 - w0) * (isub / nsub), mf, c)
                    zp = zc + hs * fa
                    fp = slip_slope(zp, w0 + (w1 - w0) * ((isub + 1) / nsub), mf, c)
                    zc = zc + 0.5 * hs * (fa + fp)
                if mf * zc > 0:
                    z1f = zc
                    Ff = mf * slip_magnitude(zc, mf, T_sb, mu_cb, dmu, gb)
                    sf = A1c * (w1 - zc) - a2cb * zc - a2 * Ff
                else:
                    z1f, mf, Ff, sf = _event_step(
                        z1f, mf, w0, w1, dt, nsub, c, (k - 1) * dt, ev_t, ev_k, ev_n, i
                    )
            wf = q - a2x * z1f
        v[1, n] = wf
        v[0, n] = 2.0 * z1f - wf
        u, v = v, u
        if not (abs(z1f - cst[11, i]) <= cst[13, i] and abs(z2f - cst[12, i]) <= cst[14, i]):
            alive[i] = False  # (NaN compares False: a NaN member stops here too)
            div_t[i] = k * dt
            break
        j = -1
        if k % every == 0:
            j = k // every
        elif k == n_steps:
            j = n_steps // every + 1
        if j >= 0:
            R[i, 0, j] = z1f
            R[i, 1, j] = z2f
            R[i, 2, j] = 0.5 * (u[0, 0] + u[1, 0])
            if with_energy:
                e = (z1f - cst[11, i]) ** 2 + (z2f - cst[12, i]) ** 2
                R[i, 3, j] = field_energy(u, Uinf[i], wflat) + e
            R[i, 4, j] = Ff
            R[i, 5, j] = 1.0 if (mf == 0 and not linear) else 0.0
    _store(U, i, u)
    z1[i], z2[i], slope[i], mode[i], F[i], kdone[i] = z1f, z2f, sf, mf, Ff, k


def _run_range(i0, i1, U, z1, z2, mode, F, slope, kdone, alive, div_t, cst, M, Uinf, wflat,
               c, ints, R, ev_t, ev_k, ev_n):  # fmt: skip
    """Every live member of ``i0 <= i < i1`` advanced by :func:`_run_member`, one after the
    other (compiled ``nogil``: Python threads run it on different members at once)."""
    for i in range(i0, i1):
        if alive[i]:
            _run_member(i, U, z1, z2, mode, F, slope, kdone, alive, div_t, cst, M, Uinf,
                        wflat, c, ints, R, ev_t, ev_k, ev_n)  # fmt: skip


def _run_first_order(U, z1, z2, F, kdone, alive, div_t, mem, c, fo, ints, Uinf, wflat, R):
    """The paper's first-order scheme (:class:`.paper.FirstOrderStepper`'s step, member by
    member, one fused pass over the nodes): every live member from ``kdone[i]`` to step
    ``ints[0]``.  ``mem[:, i] = (Omega0, kp Omega0, 1 - c (g + kp), 1 + c (g + kp), ki, T0,
    zinf1, zinf2)``; ``fo = (nu, gamma_t dt / 2, 2 c, dt, kick)``; ``ints = (k1, n_steps,
    every, linear, record energy)``."""
    n1 = U.shape[2]
    n = n1 - 1
    A1c, a2cb, a2, T_sb, mu_cb, dmu, gb = c[0], c[1], c[2], c[3], c[4], c[5], c[6]
    nu, g2, c2x, dt, kick = fo[0], fo[1], fo[2], fo[3], fo[4]
    k1, n_steps, every, linear, with_energy = ints[0], ints[1], ints[2], ints[3], ints[4]
    for i in range(U.shape[0]):
        if not alive[i]:
            continue
        u = U[i].copy()
        v = np.empty_like(u)
        z1f, z2f, Ff = z1[i], z2[i], F[i]
        om, kpom, one_m, one_p, ki, T0 = mem[0, i], mem[1, i], mem[2, i], mem[3, i], \
            mem[4, i], mem[5, i]
        k = kdone[i]
        while k < k1:
            k += 1
            u0, u1, v0, v1 = u[0], u[1], v[0], v[1]
            v0[0] = ((u0[1] - u0[0]) * nu + u0[0]) - (u0[0] + u1[0]) * g2
            for j in range(1, n):
                sj = (u0[j] + u1[j]) * g2
                v0[j] = ((u0[j + 1] - u0[j]) * nu + u0[j]) - sj
                v1[j] = (u1[j] - (u1[j] - u1[j - 1]) * nu) - sj
            v1[n] = (u1[n] - (u1[n] - u1[n - 1]) * nu) - (u0[n] + u1[n]) * g2
            z2f = z2f + dt * (0.5 * (u0[0] + u1[0]) - om)
            v1[0] = (one_m * v0[0] + c2x * (kpom - ki * z2f)) / one_p
            z1f = z1f + dt * (A1c * (u1[n] - z1f) - a2cb * z1f - a2 * Ff)
            if linear:
                Ff = T0
            else:
                sg = 1.0 if z1f > 0 else (-1.0 if z1f < 0 else 0.0 * z1f)
                Ff = slip_magnitude(abs(z1f), 1.0, T_sb, mu_cb, dmu, gb) * sg
            v0[n] = 2.0 * z1f - v1[n]
            u, v = v, u
            if not (abs(z1f) <= DIVERGENCE_BOUND and abs(z2f) <= DIVERGENCE_BOUND):
                alive[i] = False  # (NaN compares False: a NaN member stops here too)
                div_t[i] = k * dt
                break
            j = -1
            if k % every == 0:
                j = k // every
            elif k == n_steps:
                j = n_steps // every + 1
            if j >= 0:
                R[i, 0, j] = z1f
                R[i, 1, j] = z2f
                R[i, 2, j] = 0.5 * (u[0, 0] + u[1, 0])
                if with_energy:
                    e = (z1f - mem[6, i]) ** 2 + (z2f - mem[7, i]) ** 2
                    R[i, 3, j] = field_energy(u, Uinf[i], wflat) + e
                R[i, 4, j] = Ff
                R[i, 5, j] = 1.0 if (not linear and abs(z1f) <= kick) else 0.0
        _store(U, i, u)
        z1[i], z2[i], F[i], kdone[i] = z1f, z2f, Ff, k


def _store(U, i, u):
    """``U[i] = u`` element by element (a slice assignment would compile numba's shape
    check with its error message: string formatting, about half of a cold compile)."""
    for r in range(u.shape[0]):
        for jj in range(u.shape[1]):
            U[i, r, jj] = u[r, jj]


def field_energy(u, uinf, wflat):
    """``(1/2) int |chi - chi_inf|^2`` by the trapezoid rule (weights ``wflat``)."""
    n1 = u.shape[1]
    acc = 0.0
    for r in range(2):
        for jj in range(n1):
            d = u[r, jj] - uinf[r, jj]
            acc += d * d * wflat[r * n1 + jj]
    return acc


def _rebind(fn, **deps):
    """``fn`` with some of its globals replaced (by their compiled versions)."""
    g = dict(fn.__globals__)
    g.update(deps)
    out = types.FunctionType(fn.__code__, g, fn.__name__, fn.__defaults__, fn.__closure__)
    out.__qualname__ = fn.__qualname__
    out.__module__ = fn.__module__
    return out


def _drop_stale_cache() -> None:
    """Forget cached kernels compiled from other versions of the functions they inline.

    numba's cache of a function checks only the time stamp of the file that defines it,
    while the kernel inlines functions of :mod:`._bit` and :mod:`drilltutor.friction`; a
    stamp holding the hash of all three sources drops the stale entries.
    """
    from .. import friction

    text = "".join(inspect.getsource(m) for m in (friction, _bit, sys.modules[__name__]))
    digest = hashlib.sha256(text.encode()).hexdigest()
    cache = Path(__file__).with_name("__pycache__")
    stamp = cache / "_kernel.sources.sha256"
    try:
        if stamp.is_file() and stamp.read_text() == digest:
            return
        for f in [*cache.glob("_kernel.*.nb[ic]"), *cache.glob("_bit.*.nb[ic]")]:
            f.unlink(missing_ok=True)
        cache.mkdir(exist_ok=True)
        stamp.write_text(digest)
    except OSError:  # a read-only install: numba then caches in its user directory
        return


def njit(fn=None, **options):
    """``numba.njit`` with the options every kernel of this package shares: the one place
    that decides caching (``cache=True``: compiled once per machine, loaded from the cache
    by later processes).  Used bare (``njit(f)``) or with options (``njit(nogil=True)``).
    Without a writable cache location (a read-only install with a read-only home and
    ``NUMBA_CACHE_DIR``: numba's "cannot cache function ... no locator available") the
    kernel compiles in every process instead of failing.
    """
    import numba

    def decorate(f):
        try:
            return numba.njit(cache=True, **options)(f)
        except RuntimeError as exc:
            if "cannot cache" not in str(exc):
                raise
            return numba.njit(cache=False, **options)(f)

    return decorate if fn is None else decorate(fn)


@functools.cache
def _compiled_parts():
    """The compiled friction branch and bit event step (shared by the kernels)."""
    from .. import friction

    _drop_stale_cache()
    mag = njit(friction.slip_magnitude)
    slope = njit(_rebind(_bit.slip_slope, slip_magnitude=mag))
    # the small helpers are typed inside their callers (no dispatcher, no module of their
    # own to optimise, and no version per literal argument: _push's three event kinds)
    inline = njit(inline="always")
    herm = inline(_bit._hermite)
    sign = inline(_bit._sign)
    root = njit(_rebind(_bit.hermite_root, _hermite=herm, _sign=sign))
    push = inline(_bit._push)
    ev = njit(
        _rebind(
            _bit._event_step, slip_slope=slope, slip_magnitude=mag, hermite_root=root, _push=push
        )
    )
    # the energy sum may be reassociated (vectorised); the step itself is not
    energy = njit(fastmath={"reassoc", "nsz", "contract"})(field_energy)
    store = njit(inline="always")(_store)
    return mag, slope, ev, energy, store


@functools.cache
def compiled():
    """The compiled Filippov driver :func:`_run_range` (numba imported and the functions set
    up on first call; compiled, or loaded from the cache, on its own first call)."""
    mag, slope, ev, energy, store = _compiled_parts()
    # the member step typed inside the driver: one module optimised once, not twice
    member = njit(inline="always")(
        _rebind(
            _run_member,
            _event_step=ev,
            slip_slope=slope,
            slip_magnitude=mag,
            field_energy=energy,
            _store=store,
        )
    )
    return njit(nogil=True)(_rebind(_run_range, _run_member=member))


@functools.cache
def compiled_first_order():
    """The compiled first-order scheme (:func:`_run_first_order`)."""
    mag, _, _, energy, store = _compiled_parts()
    return njit(_rebind(_run_first_order, slip_magnitude=mag, field_energy=energy,
                        _store=store))


def threads() -> int:
    """Threads a parallel batch runs on: numba's current count (``NUMBA_NUM_THREADS``, the
    machine's cores by default, or :func:`numba.set_num_threads`).

    Returns
    -------
    int
        The count (1 without numba).
    """
    if not available():  # pragma: no cover - numba is a dependency
        return 1
    import numba

    return int(numba.get_num_threads())


# A batch runs on at most one set of threads at a time per process: Python threads running
# batches at once (a sweep on a ThreadPoolExecutor) run theirs serially rather than each
# starting threads of its own on the same cores.
_PARALLEL_LOCK = threading.Lock()


def _new_lock_in_child() -> None:
    """A child forked while another thread held the lock gets a free one."""
    global _PARALLEL_LOCK
    _PARALLEL_LOCK = threading.Lock()


if hasattr(os, "register_at_fork"):
    os.register_at_fork(after_in_child=_new_lock_in_child)


class KernelStepper:
    """Advances a batch with the compiled kernel (members independently; on a few Python
    threads when the batch has two members or more and more than one thread is allowed)."""

    def __init__(self, problem: Problem) -> None:
        from .filippov import top_solve

        ts = top_solve(problem)
        self.pb = problem
        self.run = compiled()
        # a single run stays serial: no thread for one member
        self.n_threads = min(problem.B, threads()) if problem.B >= 2 else 1
        self.cst = np.ascontiguousarray(
            np.vstack([ts.m_r1, ts.m_r3, ts.kcon, problem.om, problem.T0, problem.zinf.T,
                       np.full((2, problem.B), DIVERGENCE_BOUND)])  # fmt: skip
        )  # rows 13, 14: the divergence bounds on |z - z_inf| (the state's, in advance)
        self.M = np.array([problem.dt, ts.a, ts.kap])
        self.nsub = ts.nsub
        self.ev_t = np.zeros((problem.B, EVENT_CAPACITY))
        self.ev_k = np.zeros((problem.B, EVENT_CAPACITY), dtype=np.int64)
        self.ev_n = np.zeros(problem.B, dtype=np.int64)

    def _kernel(self, work: int, *args) -> None:
        if self.n_threads > 1 and work >= PARALLEL_MIN_WORK and _PARALLEL_LOCK.acquire(
            blocking=False
        ):
            try:
                self._launch(*args)
                return
            finally:
                _PARALLEL_LOCK.release()
        self.run(0, self.pb.B, *args)

    def _launch(self, *args) -> None:
        """Every member advanced by :func:`_run_range` on ``n_threads`` threads (this one
        among them), :data:`CHUNK` members at a time in the order of the batch."""
        from concurrent.futures import ThreadPoolExecutor

        B, run = self.pb.B, self.run
        starts = iter(range(0, B, CHUNK))  # next() on it is atomic (the GIL)

        def work() -> None:
            for i0 in starts:
                run(i0, min(i0 + CHUNK, B), *args)

        with ThreadPoolExecutor(self.n_threads - 1) as pool:
            others = [pool.submit(work) for _ in range(self.n_threads - 1)]
            work()
            for f in others:
                f.result()

    def _record_times(self, rec: Records, k0: int, k: int) -> None:
        """``Rt`` of the record steps in ``(k0, k]`` (written here, not by the threads)."""
        pb, every = self.pb, rec.every
        j0, j1 = k0 // every + 1, k // every + 1  # the slots of the steps j * every
        rec.Rt[j0:j1] = (np.arange(j0, j1, dtype=np.int64) * every) * pb.dt
        if k == pb.n_steps and k0 < k and k % every:
            rec.Rt[k // every + 1] = k * pb.dt

    def advance(self, state: State, k1: int, rec: Records) -> None:
        """Steps up to ``k1``; drains the event buffers between kernel calls (bounded)."""
        pb = self.pb
        if state.zbound is not None:
            self.cst[13:15] = state.zbound.T
        ints = np.array([k1, pb.n_steps, rec.every, self.nsub, int(pb.model.linear),
                         int(rec.energy)])
        c = pb.bit.as_tuple()
        k0 = int(state.k.max())
        work = (k1 - int(state.k.min())) * pb.B * (pb.cells + 1)
        for _ in range(k1 + 2):
            self._kernel(
                work, state.U, state.z1, state.z2, state.mode, state.F, state.slope, state.k,
                state.alive, state.diverged_at, self.cst, self.M, pb.Uinf, pb.wflat,
                c, ints, rec.R, self.ev_t, self.ev_k, self.ev_n,
            )  # fmt: skip
            for i in np.nonzero(self.ev_n)[0]:
                state.events[i].extend(
                    _bit.events_to_list(self.ev_t[i], self.ev_k[i], int(self.ev_n[i]))
                )
            self.ev_n[:] = 0
            if not np.any(state.alive & (state.k < k1)):
                break
        self._record_times(rec, k0, int(state.k.max()))
        rec.n_rec = max(rec.n_rec, int(np.max(np.nonzero(np.isfinite(rec.Rt))[0])) + 1)


class FirstOrderKernelStepper:
    """Advances a batch with the compiled first-order scheme (members one after the other;
    the same arithmetic as :class:`.paper.FirstOrderStepper`, the energy sum vectorised: the
    series agree with it to rounding)."""

    def __init__(self, scheme, problem: Problem) -> None:
        self.pb = problem
        self.run = compiled_first_order()
        p = problem.p
        cG = p.c * (p.g + problem.kp)
        T0 = np.broadcast_to(problem.T0, (problem.B,))
        self.mem = np.ascontiguousarray(np.vstack([
            problem.om, problem.kp * problem.om, 1.0 - cG, 1.0 + cG, problem.ki, T0,
            problem.zinf.T]))  # fmt: skip
        self.fo = np.array([p.c * problem.dt * problem.cells, 0.5 * p.gamma_t * problem.dt,
                            2.0 * p.c, problem.dt, problem.dt * problem.bit.a2 *
                            problem.bit.bound])  # fmt: skip

    def advance(self, state: State, k1: int, rec: Records) -> None:
        """Steps up to ``k1`` of every live member (a diverged member stops at the step
        that left the bound, as in the Filippov kernel)."""
        pb = self.pb
        k0 = int(state.k.max())
        ints = np.array([k1, pb.n_steps, rec.every, int(pb.model.linear), int(rec.energy)])
        self.run(state.U, state.z1, state.z2, state.F, state.k, state.alive,
                 state.diverged_at, self.mem, np.array(pb.bit.as_tuple()), self.fo, ints,
                 pb.Uinf, pb.wflat, rec.R)  # fmt: skip
        every = rec.every
        k = int(state.k.max())
        j0, j1 = k0 // every + 1, k // every + 1
        rec.Rt[j0:j1] = (np.arange(j0, j1, dtype=np.int64) * every) * pb.dt
        if k == pb.n_steps and k0 < k and k % every:
            rec.Rt[k // every + 1] = k * pb.dt
        rec.n_rec = max(rec.n_rec, int(np.max(np.nonzero(np.isfinite(rec.Rt))[0])) + 1)
