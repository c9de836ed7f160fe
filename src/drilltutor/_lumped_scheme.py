"""The fixed-step scheme of the lumped model (:func:`drilltutor.lumped.simulate_lumped_fixed`).

Classical fourth-order Runge-Kutta steps on the slip branch or the stuck state of the bit;
a switch inside a step (a slipping bit's speed changing sign, the drive on a stuck bit
exceeding ``T_sb mu_sb``) is located by bisection on the step length, and the step is
finished on the new branch.  The functions use plain floats and ``math`` only: numba
compiles these very functions (the friction branch is
:func:`drilltutor.friction.slip_magnitude`, compiled from its own source); without numba
they run as Python (same results, slowly).
"""

from __future__ import annotations

import functools
import hashlib
import inspect
import math
import sys
from pathlib import Path

import numpy as np

from .friction import slip_magnitude
from .models._result import DIVERGENCE_BOUND

__all__ = ["run"]

_STICK, _SLIP, _REVERSE = 0, 1, 2
_KINDS = ("stick", "slip", "reverse")
#: Most switching events one step may hold (a bound on the event loop of a step).
_MAX_EVENTS_PER_STEP = 16
#: Bisection halvings locating a switching instant inside a step (``dt 2**-60``).
_BISECTIONS = 60


def _fx_rhs(th, wr, wb, z2, m, c):
    """``x'`` on slip branch ``m`` (``0``: stuck).  ``c = (I_r, I_b, k, lambda_r, lambda_b,
    d_r, d_b, c_b, T_sb, mu_cb, mu_sb - mu_cb, gamma_b, Omega0, Kp, Ki, T0, linear,
    T_sb mu_sb)``."""
    u1 = -c[13] * (wr - c[12]) - c[14] * z2
    dwr = (u1 - c[3] * (wr - wb) - c[2] * th - c[5] * wr) / c[0]
    dwb = 0.0
    if m != 0:
        if c[16] != 0.0:
            F = c[15]
        else:
            F = m * slip_magnitude(wb, m, c[8], c[9], c[10], c[11])
        dwb = (-c[4] * (wb - wr) + c[2] * th - c[6] * wb - c[7] * wb - F) / c[1]
    return wr - wb, dwr, dwb, wr - c[12]


def _fx_rk4(th, wr, wb, z2, m, h, c):
    """One classical Runge-Kutta step of length ``h`` on branch ``m``."""
    a1, a2, a3, a4 = _fx_rhs(th, wr, wb, z2, m, c)
    g = 0.5 * h
    b1, b2, b3, b4 = _fx_rhs(th + g * a1, wr + g * a2, wb + g * a3, z2 + g * a4, m, c)
    c1, c2, c3, c4 = _fx_rhs(th + g * b1, wr + g * b2, wb + g * b3, z2 + g * b4, m, c)
    d1, d2, d3, d4 = _fx_rhs(th + h * c1, wr + h * c2, wb + h * c3, z2 + h * c4, m, c)
    e = h / 6.0
    return (th + e * (a1 + 2.0 * b1 + 2.0 * c1 + d1), wr + e * (a2 + 2.0 * b2 + 2.0 * c2 + d2),
            wb + e * (a3 + 2.0 * b3 + 2.0 * c3 + d3), z2 + e * (a4 + 2.0 * b4 + 2.0 * c4 + d4))


def _fx_crossed(th, wr, wb, m, c):
    """Whether the phase on branch ``m`` has ended: a slipping bit's speed changed sign, or
    the drive on a stuck bit exceeds ``T_sb mu_sb``."""
    if c[16] != 0.0:
        return False
    if m != 0:
        return m * wb < 0.0
    return abs(c[4] * wr + c[2] * th) > c[17]


def _fx_run(y, m, c, dt, n_steps, every, R, M, ev_t, ev_k):
    """Advance ``y`` (4 floats) on branch ``m`` by ``n_steps`` steps of ``dt``, recording
    every ``every``-th state into ``R[:, j]`` and its branch into ``M[j]`` (``j >= 1``) and
    each switch into ``ev_t``, ``ev_k``.  Returns ``(events, status)``: status ``0`` done,
    ``1`` a speed left the divergence bound (records after it untouched), ``2`` the event
    buffer is full, ``3`` a step held more than ``_MAX_EVENTS_PER_STEP`` switches."""
    th, wr, wb, z2 = y[0], y[1], y[2], y[3]
    n_ev = 0
    j = 1
    for k in range(1, n_steps + 1):
        t0 = (k - 1) * dt
        done = 0.0  # part of this step already integrated
        ok = False
        for _ in range(_MAX_EVENTS_PER_STEP + 1):
            h = dt - done
            a = _fx_rk4(th, wr, wb, z2, m, h, c)
            if not _fx_crossed(a[0], a[1], a[2], m, c):
                th, wr, wb, z2 = a
                ok = True
                break
            lo, hi = 0.0, h  # the phase holds at lo, has ended at hi
            for _b in range(_BISECTIONS):
                mid = 0.5 * (lo + hi)
                if mid <= lo or mid >= hi:
                    break
                b = _fx_rk4(th, wr, wb, z2, m, mid, c)
                if _fx_crossed(b[0], b[1], b[2], m, c):
                    hi = mid
                else:
                    lo = mid
            th, wr, wb, z2 = _fx_rk4(th, wr, wb, z2, m, hi, c)
            done += hi
            if m != 0:
                wb = 0.0
                drive = c[4] * wr + c[2] * th
                if abs(drive) <= c[17]:
                    m, kind = 0, _STICK
                else:
                    m, kind = (1 if drive > 0 else -1), _REVERSE
            else:
                drive = c[4] * wr + c[2] * th
                m, kind = (1 if drive > 0 else -1), _SLIP
            if n_ev >= ev_t.shape[0]:
                return n_ev, 2
            ev_t[n_ev] = t0 + done
            ev_k[n_ev] = kind
            n_ev += 1
            if done >= dt:
                ok = True
                break
        if not ok:
            return n_ev, 3
        if not (abs(wr) <= DIVERGENCE_BOUND and abs(wb) <= DIVERGENCE_BOUND
                and abs(th) <= DIVERGENCE_BOUND and abs(z2) <= DIVERGENCE_BOUND):
            return n_ev, 1
        if k % every == 0:
            R[0, j], R[1, j], R[2, j], R[3, j] = th, wr, wb, z2
            M[j] = m
            j += 1
    return n_ev, 0


def _drop_stale_cache() -> None:
    """Forget numba's cached scheme when this module or the friction law changed (numba's
    cache checks only the time stamp of this file, the scheme inlines the friction law)."""
    from . import friction

    text = "".join(inspect.getsource(mod) for mod in (friction, sys.modules[__name__]))
    digest = hashlib.sha256(text.encode()).hexdigest()
    cache = Path(__file__).with_name("__pycache__")
    stamp = cache / "_lumped_scheme.sources.sha256"
    try:
        if stamp.is_file() and stamp.read_text() == digest:
            return
        for f in cache.glob("_lumped_scheme.*.nb[ic]"):
            f.unlink(missing_ok=True)
        cache.mkdir(exist_ok=True)
        stamp.write_text(digest)
    except OSError:  # a read-only install: numba then caches in its user directory
        return


def _rebind(fn, **deps):
    """``fn`` with some of its globals replaced (by their compiled versions)."""
    import types

    g = dict(fn.__globals__)
    g.update(deps)
    out = types.FunctionType(fn.__code__, g, fn.__name__, fn.__defaults__, fn.__closure__)
    out.__qualname__ = fn.__qualname__
    out.__module__ = fn.__module__
    return out


@functools.cache
def kernel():
    """The compiled scheme (loaded from numba's cache after the first compilation), or the
    Python one without numba."""
    try:
        import numba
    except ImportError:  # pragma: no cover - numba is a dependency
        return _fx_run
    _drop_stale_cache()
    jit = numba.njit(cache=True)
    mag = jit(slip_magnitude)
    rhs = jit(_rebind(_fx_rhs, slip_magnitude=mag))
    rk4 = jit(_rebind(_fx_rk4, _fx_rhs=rhs))
    crossed = jit(_fx_crossed)
    return jit(_rebind(_fx_run, _fx_rk4=rk4, _fx_crossed=crossed))




def run(c, y, mode: int, t_end: float, n_out: int, dt_max: float):
    """A run on ``n_out`` even samples of ``[0, t_end]``, steps of at most ``dt_max``.

    Parameters
    ----------
    c : numpy.ndarray
        The constants of :func:`_fx_rhs` in its order.
    y : numpy.ndarray
        ``(theta, omega_r, omega_b, z2)`` at ``t = 0``.
    mode : int
        Branch at ``t = 0`` (``0`` stuck, ``+-1`` slipping).
    t_end, n_out, dt_max
        Horizon, samples and largest step.

    Returns
    -------
    tuple
        ``(t, Y, M, events, status)``: samples, ``(4, n_out)`` states (NaN after a
        divergence), branches, switching events ``(time, kind)`` and the status of
        :func:`_fx_run`.
    """
    every = max(1, math.ceil(t_end / (n_out - 1) / dt_max))
    n_steps = every * (n_out - 1)
    R = np.full((4, n_out), np.nan)
    R[:, 0] = y
    M = np.ones(n_out, dtype=np.int64)  # records left NaN after a divergence: not stuck
    M[0] = mode
    cap = 100000
    ev_t, ev_k = np.empty(cap), np.empty(cap, dtype=np.int64)
    n_ev, status = kernel()(np.asarray(y, dtype=float), int(mode), np.asarray(c, dtype=float),
                            t_end / n_steps, n_steps, every, R, M, ev_t, ev_k)
    events = [(float(ev_t[i]), _KINDS[int(ev_k[i])]) for i in range(n_ev)]
    return np.linspace(0.0, t_end, n_out), R, M, events, int(status)
