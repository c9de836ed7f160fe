"""The assumptions of the certificate methods, checked before they run (issue 20).

The mode, shifted, Lur'e, slope and nested certificates use the sign, tangent and
concavity facts of a friction law that decreases from ``mu_sb`` to ``mu_cb``; outside that
shape they prove nothing, so they refuse and the stick method (which needs only the law's
range) still answers.
"""

from __future__ import annotations

import math

__all__ = ["SHAPE_METHODS", "friction_shape_violation", "check_friction_shape"]


#: Methods whose proofs use the sign, tangent and concavity facts of a friction law that
#: decreases from ``mu_sb`` to ``mu_cb`` (the ``"stick"`` and ``"piecewise"`` sector sets
#: use only its range, or its chord and tangent on either shape).
SHAPE_METHODS: tuple[str, ...] = ("modes", "shifted", "lure", "slope", "nested")


def friction_shape_violation(friction) -> str | None:
    """Why a friction law is outside the assumptions of :data:`SHAPE_METHODS` (or ``None``).

    Parameters
    ----------
    friction : FrictionParameters
        The constants of the paper's Eq. (2).

    Returns
    -------
    str or None
        ``None`` when ``T_nl`` is non-increasing and convex on ``theta > 0`` (``mu_sb >=
        mu_cb``, ``gamma_b >= 0``, ``T_sb > 0``), else the reason in one line.
    """
    fr = friction
    vals = (fr.T_sb, fr.mu_cb, fr.mu_sb, fr.gamma_b)
    if not all(isinstance(v, (int, float)) and math.isfinite(v) for v in vals):
        return "the friction constants T_sb, mu_cb, mu_sb, gamma_b must be finite numbers"
    if fr.T_sb <= 0 or fr.gamma_b < 0 or fr.mu_cb <= 0:
        return "the friction law needs T_sb > 0, mu_cb > 0 and gamma_b >= 0"
    if fr.mu_sb < fr.mu_cb:
        return (f"the friction law must decrease from mu_sb to mu_cb (mu_sb >= mu_cb), got "
                f"mu_sb = {fr.mu_sb:g} < mu_cb = {fr.mu_cb:g}")
    return None


def check_friction_shape(method: str, friction) -> None:
    """Refuse (one line) a method of :data:`SHAPE_METHODS` outside its friction assumptions.

    Parameters
    ----------
    method : str
        The method's name (any other name is not checked).
    friction : FrictionParameters
        The friction constants.

    Raises
    ------
    AssumptionError
        When :func:`friction_shape_violation` finds a reason.
    """
    if method not in SHAPE_METHODS:
        return
    why = friction_shape_violation(friction)
    if why is not None:
        from ..errors import AssumptionError

        raise AssumptionError(f"method {method!r} uses the sign, tangent and concavity facts "
                              f"of a decreasing friction law: {why}; method 'stick' (or "
                              f"'piecewise') still applies")
