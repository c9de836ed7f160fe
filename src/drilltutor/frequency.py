"""Frequency responses of the torsional models (Fig. 4).

``H_DPM`` is derived from the Laplace transform (zero initial data) of the linearised
torsional DPM with ``T = 0`` (Eq. (6)):

* ``s^2 phi = c^2 phi_xx - gamma_t s phi``, so ``phi_xx = lambda^2 phi`` with
  ``lambda = sqrt(s (s + gamma_t)) / c`` and ``phi = A cosh(lambda x) + B sinh(lambda x)``;
* top ``phi_x(0) = g s phi(0) - u1_tilde`` gives ``lambda B = g s A - u1_tilde``;
* bottom ``s^2 phi(1) = -alpha1 phi_x(1)``.

Eliminating ``A, B`` (the numerator collapses since ``cosh^2 - sinh^2 = 1``)::

    phi(1) / u1_tilde = alpha1 lambda / ( lambda (s^2 cosh + alpha1 lambda sinh)
                                         + g s (s^2 sinh + alpha1 lambda cosh) )

(even in ``lambda``, so the branch of the square root does not matter).  With the physical
input ``u1`` (``u1_tilde = u_scale u1``), ``H_DPM = u_scale phi(1) / u1_tilde``; the output
``phi(1) = Phi(L)`` is in rad.  ``s H_DPM(s) -> u_scale / (g + gamma_t / c^2)`` as
``s -> 0`` (an integrator, like ``H_LPM``).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy.optimize import brentq

from .errors import ParameterError
from .lumped import H_LPM, H_LPM2
from .parameters import LumpedParameters, NormalizedParameters, as_normalized

__all__ = [
    "H_DPM_normalized",
    "H_DPM",
    "dpm_speed_dc_gain",
    "BodeData",
    "bode",
    "bode_from_response",
    "bode_models",
    "resonances",
    "phase_crossings",
]


def H_DPM_normalized(
    s: ArrayLike, *, params: NormalizedParameters | None = None
) -> NDArray[np.complex128]:
    """``phi(1) / u1_tilde`` of the linearised torsional DPM with ``T = 0``.

    Parameters
    ----------
    s : array_like
        Nonzero complex frequencies [rad/s] (only space is normalised).
    params : NormalizedParameters or None
        Normalised parameters (``None``: the paper's Table III).

    Returns
    -------
    numpy.ndarray
        The complex transfer function at ``s``.
    """
    p = as_normalized(params)
    s = np.asarray(s, dtype=complex)
    if np.any(s == 0):
        raise ParameterError("s = 0 is a pole of H_DPM (integrator); use dpm_speed_dc_gain")
    lam = np.sqrt(s * (s + p.gamma_t)) / p.c
    ch, sh = np.cosh(lam), np.sinh(lam)
    a1, g = p.alpha1, p.g
    den = lam * (s**2 * ch + a1 * lam * sh) + g * s * (s**2 * sh + a1 * lam * ch)
    return a1 * lam / den


def H_DPM(
    s: ArrayLike, *, params: NormalizedParameters | None = None
) -> NDArray[np.complex128]:
    """``Phi(L) / u1`` in rad / (N m): ``u_scale * H_DPM_normalized``.

    Parameters
    ----------
    s : array_like
        Nonzero complex frequencies [rad/s].
    params : NormalizedParameters or None
        Normalised parameters (``None``: the paper's Table III).

    Returns
    -------
    numpy.ndarray
        The complex transfer function ``u1 -> Phi(L)`` at ``s``.
    """
    p = as_normalized(params)
    return p.u_scale * H_DPM_normalized(s, params=p)


def dpm_speed_dc_gain(*, params: NormalizedParameters | None = None) -> float:
    """``lim_{s -> 0} s H_DPM(s) = u_scale / (g + gamma_t / c^2)`` (steady bit speed per N m).

    Parameters
    ----------
    params : NormalizedParameters or None
        Normalised parameters (``None``: the paper's Table III).

    Returns
    -------
    float
        The DC gain from ``u1`` [N m] to the bit speed [rad/s].
    """
    p = as_normalized(params)
    return p.u_scale / (p.g + p.gamma_t / p.c**2)


@dataclass(frozen=True, eq=False)
class BodeData:
    """Magnitude (dB), unwrapped phase (degrees) of one model on ``omega`` (rad/s).

    Attributes
    ----------
    name : str
        Model label.
    omega : numpy.ndarray
        Increasing positive frequencies [rad/s].
    response : numpy.ndarray
        Complex ``H(j omega)``.
    magnitude_db, phase_deg : numpy.ndarray
        ``20 log10 |H|`` [dB] and the unwrapped phase [deg].
    """

    name: str
    omega: NDArray[np.float64]
    response: NDArray[np.complex128]
    magnitude_db: NDArray[np.float64]
    phase_deg: NDArray[np.float64]


def _unwrapped_phase(H: NDArray, omega: NDArray) -> NDArray:
    ph = np.unwrap(np.angle(H))
    jumps = np.abs(np.diff(ph))
    if jumps.size and np.max(jumps) > np.pi / 2:
        raise ParameterError("frequency grid too coarse to unwrap the phase; use more points")
    return np.degrees(ph)


def bode(fn, omega: ArrayLike, name: str = "H") -> BodeData:
    """Bode data of ``fn(1j omega)``; the phase starts in ``(-180, 180]`` at ``omega[0]``.

    Parameters
    ----------
    fn : callable
        ``fn(s)`` evaluating the transfer function at complex ``s`` (vectorised).
    omega : array_like
        Increasing positive frequencies [rad/s] where ``fn`` is sampled.
    name : str
        Model label carried into the returned data.

    Returns
    -------
    BodeData
        The sampled response; raises ``ValueError`` if the grid is too coarse to unwrap.
    """
    w = np.asarray(omega, dtype=float)
    _check_grid(w)
    return bode_from_response(np.asarray(fn(1j * w), dtype=complex), w, name)


def _check_grid(w: NDArray) -> None:
    if w.ndim != 1 or w.size < 2 or np.any(w <= 0) or np.any(np.diff(w) <= 0):
        raise ParameterError("omega must be an increasing 1-D array of positive frequencies")


def bode_from_response(response: ArrayLike, omega: ArrayLike, name: str = "H") -> BodeData:
    """Bode data of a response ``H(j omega)`` already sampled on ``omega``.

    Parameters
    ----------
    response : array_like
        Finite nonzero complex ``H(j omega)``, one value per frequency.
    omega : array_like
        The increasing positive frequencies [rad/s] of ``response``.
    name : str
        Label of the model that produced ``response``.

    Returns
    -------
    BodeData
        Magnitude and unwrapped phase of ``response``.
    """
    w = np.asarray(omega, dtype=float)
    _check_grid(w)
    H = np.asarray(response, dtype=complex)
    if H.shape != w.shape:
        raise ParameterError(f"{name} must have one value per frequency")
    if not np.all(np.isfinite(H)) or np.any(H == 0):
        raise ParameterError(f"{name} is not finite and nonzero on the frequency grid")
    return BodeData(
        name=name,
        omega=w,
        response=H,
        magnitude_db=20 * np.log10(np.abs(H)),
        phase_deg=_unwrapped_phase(H, w),
    )


def bode_models(
    omega: ArrayLike | None = None,
    *,
    params: NormalizedParameters | None = None,
    lp: LumpedParameters | None = None,
) -> dict[str, BodeData]:
    """Fig. 4: Bode data of ``H_DPM``, ``H_LPM`` and ``H_LPM2`` (u1 -> bit angle).

    Parameters
    ----------
    omega : array_like or None
        Frequencies [rad/s] (default: 20001 points log-spaced over ``[1e-2, 1e2]``).
    params : NormalizedParameters or None
        Parameters of the DPM (``None``: the paper's Table III).
    lp : LumpedParameters or None
        Parameters of the lumped models (``None``: the paper's Table I).

    Returns
    -------
    dict of str to BodeData
        Keys ``"DPM"``, ``"LPM"``, ``"LPM2"``.
    """
    p = as_normalized(params)
    if omega is None:
        w = np.logspace(-2, 2, 20001)
    else:
        from . import validate

        w = validate.real_array("omega", omega).ravel()
        if not 1 <= w.size <= 10**6:
            raise ParameterError(f"omega must have between 1 and 1e6 frequencies, got {w.size}")
    return {
        "DPM": bode(lambda s: H_DPM(s, params=p), w, "H_DPM"),
        "LPM": bode(lambda s: H_LPM(s, lp=lp), w, "H_LPM"),
        "LPM2": bode(lambda s: H_LPM2(s, lp=lp), w, "H_LPM2"),
    }


def resonances(data: BodeData, prominence_db: float = 1.0) -> NDArray[np.float64]:
    """Resonant frequencies (rad/s): peaks of ``|omega H(i omega)|`` (the integrator's
    -20 dB/decade slope removed) with a prominence of at least ``prominence_db``.

    Parameters
    ----------
    data : BodeData
        Bode data of an integrating model.
    prominence_db : float
        Minimum peak prominence [dB].

    Returns
    -------
    numpy.ndarray
        The resonant frequencies [rad/s], increasing.
    """
    from scipy.signal import find_peaks

    trend = data.magnitude_db + 20 * np.log10(data.omega)
    idx, _ = find_peaks(trend, prominence=prominence_db)
    return data.omega[idx]


def phase_crossings(fn, omega: ArrayLike, level_deg: float = -180.0) -> NDArray[np.float64]:
    """Frequencies where the phase of ``fn(1j omega)`` crosses ``level_deg`` modulo 360
    (Nyquist crossings of the ray of angle ``level_deg``; -180: negative real axis).

    Found as sign changes of ``Im(e^{-i level} H)`` with ``Re(e^{-i level} H) > 0``,
    refined with :func:`scipy.optimize.brentq` (independent of any phase unwrapping).

    Parameters
    ----------
    fn : callable
        ``fn(s)`` evaluating the transfer function at complex ``s``.
    omega : array_like
        Increasing frequency grid [rad/s] bracketing the crossings.
    level_deg : float
        The phase level [deg].

    Returns
    -------
    numpy.ndarray
        The crossing frequencies [rad/s].
    """
    w = np.asarray(omega, dtype=float)
    rot = np.exp(-1j * np.radians(level_deg))

    def im(om):
        return float(np.imag(rot * fn(1j * om)))

    H = rot * np.asarray(fn(1j * w), dtype=complex)
    out = []
    for i in np.nonzero(np.sign(H.imag[:-1]) * np.sign(H.imag[1:]) < 0)[0]:
        if H.real[i] > 0 and H.real[i + 1] > 0:
            out.append(brentq(im, w[i], w[i + 1], xtol=1e-12 * w[i], rtol=1e-12))
    return np.asarray(out)
