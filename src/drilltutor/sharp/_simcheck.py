"""Checks of the certified bounds against simulation.

* :func:`simulated_attractor`: the ultimate size ``max ||X - X_inf||_H`` over the final
  third of a run, from rest, from the perturbed equilibrium, from the paper's large-energy
  initial condition and from a state ``scale`` times further from ``X_inf``.
* :func:`lyapunov_along`: the mode certificate's ``V`` (with its Legendre projections, the
  shift and the Lur'e potential) on the simulator's saved states, and the key inequality
  ``dV/dt + tau0 (V - V_max) <= 0`` tested by finite differences.
* :func:`slope_facts_along`, :func:`slope_lyapunov_along`: the same for the slope
  (Zames-Falb filter) certificate of :mod:`drilltutor.sharp._slope`, with the virtual
  filter states ``psi, eta`` integrated along the simulated ``z1~``.

All calls to the simulator go through :func:`_simulate`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from ..operating import OperatingPoint

__all__ = ["IC_NAMES", "simulated_attractor", "Attractor", "lyapunov_along",
           "LyapunovTrace", "mode_facts_along", "slope_facts_along", "slope_lyapunov_along"]

IC_NAMES: tuple[str, ...] = ("rest", "perturbed", "energy", "large")


def _simulate(point: OperatingPoint, ic: str, *, t_end: float, params=None,
              profile_every: int | None = None, scale: float = 3.0):
    """Run the Filippov simulator once (the only call into the simulation layer)."""
    from ..models import (
        InitialCondition,
        SaveAt,
        TorsionalModel,
        equilibrium,
        ic_energy,
        simulate,
    )

    save = SaveAt(profiles_every=profile_every)
    if ic == "large":  # X_inf + scale (X_energy - X_inf): far outside the attractor
        e = ic_energy(point, params=params)
        q = equilibrium(point, params=params)
        ic = InitialCondition(
            phi_x=lambda x: q.phi_x(x) + scale * (e.phi_x(x) - q.phi_x(x)),
            phi_t=q.omega0 + scale * (2.0 * q.omega0 - q.omega0),
            z=(q.z1 + scale * q.z1, q.z2 + scale * q.z2), name="large")
    return simulate(point, ic=ic, model=TorsionalModel(params), t_end=t_end, save=save)


@dataclass(frozen=True)
class Attractor:
    """Ultimate size of the simulated trajectories at one operating point.

    Attributes
    ----------
    point : OperatingPoint
        The operating point simulated.
    max_H, peak_H : dict of str to float
        Per initial condition: the largest ``||X - X_inf||_H`` over the final third of the run,
        and over the whole run (transient included); ``inf`` if the run diverged.
    t_end : float
        Horizon of each run [s].
    """

    point: OperatingPoint
    max_H: dict[str, float]  # per initial condition, final third of the run
    peak_H: dict[str, float]  # per initial condition, whole run (transient included)
    t_end: float

    @property
    def worst(self) -> float:
        """Largest ultimate ``||X~||_H`` over the initial conditions."""
        return max(self.max_H.values())


def simulated_attractor(point: OperatingPoint, *, params=None, t_end: float = 300.0,
                        ics: tuple[str, ...] = IC_NAMES) -> Attractor:
    """``max ||X - X_inf||_H`` over the final third of runs from several initial data.

    Parameters
    ----------
    point
        Operating point.
    params
        Normalised parameters (default: the paper's).
    t_end
        Horizon of each run [s].
    ics
        Initial conditions among :data:`IC_NAMES`.

    Returns
    -------
    Attractor
    """
    from .. import validate

    ics = validate.names("ics", ics, IC_NAMES)
    out, peak = {}, {}
    for ic in ics:
        r = _simulate(point, ic, t_end=t_end, params=params)
        e = np.asarray(r.energy)
        sel = r.t >= r.t[-1] - (r.t[-1] - r.t[0]) / 3.0
        out[ic] = float(np.sqrt(np.max(e[sel]))) if np.all(np.isfinite(e)) else math.inf
        peak[ic] = float(np.sqrt(np.max(e))) if np.all(np.isfinite(e)) else math.inf
    return Attractor(point=point, max_H=out, peak_H=peak, t_end=float(t_end))


@dataclass(frozen=True)
class LyapunovTrace:
    """``V`` of a mode certificate along a simulated trajectory.

    ``residual`` is ``max (dV/dt + tau0 (V - V_max)) / (tau0 V_max)`` over the saved
    intervals (finite differences; the certificate proves ``<= 0`` for the PDE, so only a
    discretisation-sized positive value is acceptable); ``max_V`` the largest ``V / V_max``
    in the final third.

    Attributes
    ----------
    t, V, H : numpy.ndarray
        Saved times [s], ``V`` and ``||X~||_H`` along the trajectory.
    residual, max_V : float
        As above.
    v_max : float
        The certificate's level ``V_max``.
    """

    t: np.ndarray
    V: np.ndarray
    H: np.ndarray
    residual: float
    max_V: float
    v_max: float


def _projections(r, N: int):
    from scipy.integrate import trapezoid

    from ..legendre import shifted_legendre_all

    x, tp, chi = r.profiles()
    d = chi - r.eq.chi(x)[None]
    L = shifted_legendre_all(N, x)
    Xk = trapezoid(d[:, None, :, :] * L[None, :, :, None], x, axis=2)
    idx = np.clip(np.searchsorted(r.t, tp), 0, r.t.size - 1)
    z1 = r.z1[idx] - r.eq.omega0
    z2 = r.z2[idx] - r.eq.z2
    Z = np.concatenate([z1[:, None], z2[:, None], Xk.reshape(len(tp), -1)], axis=1)
    return x, tp, d, Z


def lyapunov_along(point: OperatingPoint, pm, cert, *, ic: str = "large",
                   t_end: float = 150.0, params=None, profile_every: int = 4) -> LyapunovTrace:
    """Evaluate a :class:`~drilltutor.sharp._modes.ModeCertificate` along a simulation.

    Parameters
    ----------
    pm
        The :class:`drilltutor.practical.PracticalMatrices` the certificate was solved for.
    cert
        The mode certificate; of a nested certificate (``.first``, ``.second``) the second
        step is evaluated, whose decrease is claimed only inside the first level set.
    point
        The operating point of the simulation (the one ``pm`` was built for).
    ic
        Initial condition (:data:`IC_NAMES`; ``"large"`` starts outside the level set).
    t_end, params, profile_every
        Simulation horizon, parameters and profile sampling (in time steps).

    Returns
    -------
    LyapunovTrace
    """


    cert = getattr(cert, "second", cert)
    r = _simulate(point, ic, t_end=t_end, params=params, profile_every=profile_every)
    x, tp, d, Z = _projections(r, pm.m.N)
    quad = np.einsum("ti,ij,tj->t", Z, cert.P, Z) + 2.0 * (Z @ cert.p).ravel()
    return _trace(pm, cert, (x, tp, d, Z), quad)


def _trace(pm, cert, samples: tuple, quad: NDArray[np.float64]) -> LyapunovTrace:
    """``V`` = ``quad`` (its finite-dimensional part) plus the kernel and Lur'e terms of
    ``cert`` along the projected samples ``(x, tp, d, Z)``, and its tested decrease."""
    from scipy.integrate import trapezoid

    from ._modes import potential

    x, tp, d, Z = samples
    w1 = cert.S1 + x * cert.R1
    w2 = cert.S2 + (1.0 - x) * cert.R2
    V = quad + trapezoid(w1 * d[..., 0] ** 2 + w2 * d[..., 1] ** 2, x, axis=1)
    V = V + 2.0 * cert.lure * potential(pm, Z[:, 0]) / pm.torque_unit
    H = np.sqrt(Z[:, 0] ** 2 + Z[:, 1] ** 2
                + 0.5 * trapezoid(d[..., 0] ** 2 + d[..., 1] ** 2, x, axis=1))
    dV = np.diff(V) / np.diff(tp)
    rhs = -cert.tau0 * (0.5 * (V[1:] + V[:-1]) - cert.v_max)
    res = float(np.max(dV - rhs) / (cert.tau0 * cert.v_max))
    sel = tp >= tp[-1] * 2.0 / 3.0
    return LyapunovTrace(t=tp, V=V, H=H, residual=res, max_V=float(V[sel].max() / cert.v_max),
                         v_max=cert.v_max)


def mode_facts_along(point: OperatingPoint, pm, opts, *, ic: str = "rest",
                     t_end: float = 150.0, params=None) -> dict[str, float]:
    """Worst violation of each friction mode's facts on a simulated trajectory.

    Every recorded sample is put in its mode (stuck flag of the simulator, else the sign of
    ``theta = z1``) and each affine fact ``l xi_bar >= 0`` and quadratic fact of that mode is
    evaluated on ``xi_bar = [z1~, ..., T / T_u, 1]`` (facts involve only ``z1~``, ``T`` and 1).
    A positive value beyond round-off means the assumption fails along the trajectory.

    Parameters
    ----------
    pm, opts
        Theorem 2 data and the mode options whose facts are checked.
    point
        Operating point of the simulation.
    ic, t_end, params
        Initial condition (:data:`IC_NAMES`), horizon and parameters.

    Returns
    -------
    dict
        ``{mode name: max over its samples of -fact}`` (``-inf`` when the mode is not met).
    """
    r = _simulate(point, ic, t_end=t_end, params=params)
    return _mode_worst(pm, opts, r, point)


def _mode_worst(pm, opts, r, point: OperatingPoint) -> dict[str, float]:
    """Worst violation of each mode's facts on the samples of one run (``-inf``: not met)."""
    from ._modes import _facts, _rows, mode_regions

    nb = pm.n_bar
    xb = np.zeros((r.t.size, nb))
    xb[:, 0] = r.z1 - point.omega0
    xb[:, nb - 2] = r.friction / pm.torque_unit
    xb[:, nb - 1] = 1.0
    one = _rows(pm)["one"]
    stuck = np.asarray(r.stuck, dtype=bool)
    masks = (~stuck & (r.z1 > 0), ~stuck & (r.z1 < 0), stuck)
    out = {}
    for reg, mask in zip(mode_regions(pm, opts), masks, strict=True):
        worst = -math.inf
        if np.any(mask):
            X = xb[mask]
            for C in _facts(reg, one):
                val = np.einsum("ti,ij,tj->t", X, C, X)
                worst = max(worst, float(np.max(-val)))
        out[reg.name] = worst
    return out


def _lowpass(t: np.ndarray, u: np.ndarray, a: float) -> np.ndarray:
    """``y' = a (u - y)``, ``y(0) = u(0)``, exact for ``u`` linear between the samples."""
    y = np.empty_like(u)
    y[0] = u[0]
    dt = np.diff(t)
    e = np.exp(-a * dt)
    # (1 - e) / (a dt) -> 1 as a dt -> 0 (steps of zero length are repeated samples)
    g = np.where(a * dt > 1e-12, -np.expm1(-a * dt) / np.maximum(a * dt, 1e-300), 1.0)
    for n in range(dt.size):
        y[n + 1] = u[n + 1] + e[n] * (y[n] - u[n]) - (u[n + 1] - u[n]) * g[n]
    return y


def _filters(pm, t, z, poles):
    """``psi_i`` (low-pass of ``z``) and ``eta_i`` (low-pass of ``G(z)``) per pole, N m rad/s."""
    from ._slope import convex_potential

    Gz = convex_potential(pm, z)
    psi = np.array([_lowpass(t, z, a) for a in poles])
    eta = np.array([_lowpass(t, Gz, a) for a in poles])
    return psi, eta, Gz


def slope_facts_along(point: OperatingPoint, pm, opts, *, ic: str = "rest",
                      t_end: float = 150.0, params=None) -> dict[str, float]:
    """Worst violation of the slope certificate's facts on a simulated trajectory.

    Checked (N m rad/s; positive beyond discretisation error = the assumption fails): the
    friction modes' facts (:func:`mode_facts_along`); per pole ``a``, the filter inequality
    ``w (z - psi) - G(z) + eta >= 0`` and Jensen's ``eta >= G(psi)``; per torque pole, the
    box ``|T0 + psi_T| <= T_max`` (relative to ``T_max``); per mode, the upper bound
    ``G(z) <= Phi_row + |s| z^2 / 2`` used in the LMI.  ``w = T - T0 - s z`` with ``T``
    the simulator's applied friction; ``psi, eta`` are integrated exactly for ``z`` linear
    between samples, from ``psi(0) = z(0)``, ``eta(0) = G(z(0))``.

    Parameters
    ----------
    pm
        Theorem 2 data.
    opts
        :class:`drilltutor.sharp.SlopeOptions` (its poles and friction modes).
    point, ic, t_end, params
        The simulated run: operating point, initial condition (:data:`IC_NAMES`), horizon
        and parameters.

    Returns
    -------
    dict
        ``{fact name: worst violation}`` (mode facts in scaled torque units as
        :func:`mode_facts_along`; filter facts relative to ``T_sb Omega0``).
    """
    from ._modes import mode_regions
    from ._slope import convex_potential, slope_lower

    r = _simulate(point, ic, t_end=t_end, params=params)
    out = _mode_worst(pm, opts.modes(), r, point)
    z = r.z1 - point.omega0
    s = slope_lower(pm)
    scale = pm.m.params.friction.T_sb * point.omega0
    psi, eta, Gz = _filters(pm, r.t, z, opts.poles)
    w = r.friction - pm.T0 - s * z
    for i, a in enumerate(opts.poles):
        out[f"filter[a={a:g}]"] = float(np.max(-(w * (z - psi[i]) - Gz + eta[i]))) / scale
        out[f"jensen[a={a:g}]"] = float(np.max(convex_potential(pm, psi[i]) - eta[i])) / scale
    for a in opts.torque_poles:  # T0 + psi_T in [-T_max, T_max]
        y = _lowpass(r.t, r.friction - pm.T0, a) + pm.T0
        out[f"torque box[a={a:g}]"] = float(np.max(np.abs(y)) - pm.t_max) / pm.t_max
    stuck = np.asarray(r.stuck, dtype=bool)
    masks = (~stuck & (r.z1 > 0), ~stuck & (r.z1 < 0), stuck)
    xb = np.zeros((z.size, pm.n_bar))
    xb[:, 0], xb[:, -1] = z, 1.0
    for reg, mask in zip(mode_regions(pm, opts.modes()), masks, strict=True):
        bound = (xb @ reg.phi_row.ravel()) * pm.torque_unit + 0.5 * abs(s) * z**2
        worst = float(np.max((Gz - bound)[mask])) / scale if np.any(mask) else -math.inf
        out[f"G bound[{reg.name}]"] = worst
    return out


def slope_lyapunov_along(point: OperatingPoint, pm, cert, *, ic: str = "large",
                         t_end: float = 150.0, params=None,
                         profile_every: int = 4) -> LyapunovTrace:
    """Evaluate a :class:`drilltutor.sharp.SlopeCertificate` along a simulation.

    ``V`` includes the filter states (``psi`` in ``Za``, ``kappa_i eta_i``), integrated on
    the simulator's time grid; ``residual`` and ``max_V`` are as in :func:`lyapunov_along`.

    Parameters
    ----------
    pm
        Theorem 2 data the certificate was solved for.
    cert
        The slope certificate.
    point
        The operating point of the simulation (the one ``pm`` was built for).
    ic, t_end, params, profile_every
        As :func:`lyapunov_along`.

    Returns
    -------
    LyapunovTrace
    """


    r = _simulate(point, ic, t_end=t_end, params=params, profile_every=profile_every)
    x, tp, d, Z = _projections(r, pm.m.N)
    psi, eta, _ = _filters(pm, r.t, r.z1 - point.omega0, cert.poles)
    # torque filters: low-pass copies of the scaled friction deviation (as in the LMI)
    fs = (r.friction - pm.T0) / pm.torque_unit
    psi_t = np.array([_lowpass(r.t, fs, a) for a in cert.torque_poles]).reshape(-1, r.t.size)
    idx = np.clip(np.searchsorted(r.t, tp), 0, r.t.size - 1)
    Za = np.concatenate([Z, psi[:, idx].T, psi_t[:, idx].T], axis=1)
    quad = (np.einsum("ti,ij,tj->t", Za, cert.Pa, Za) + 2.0 * (Za @ cert.pa).ravel()
            + (cert.kappas @ eta[:, idx]) / pm.torque_unit)
    return _trace(pm, cert, (x, tp, d, Z), quad)
