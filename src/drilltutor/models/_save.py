"""What a run records and how often (in the manner of diffrax's ``SaveAt``)."""

from __future__ import annotations

from dataclasses import dataclass

from .. import validate
from ..errors import ParameterTypeError

__all__ = ["SaveAt"]


@dataclass(frozen=True)
class SaveAt:
    """What to record along a run.

    Parameters
    ----------
    every
        Record the series (``z1``, ``z2``, ``phi_t(0)``, energy, friction, stuck) every
        ``every`` steps (and always at the last step).
    profiles_every
        Save the Riemann profiles ``chi(x, t)`` every ``profiles_every`` steps (and at the
        last step, with the initial one); ``None``: only the final profile.
    energy
        Record the energy ``||X - X_inf||^2`` (a sum over the nodes at every record, the
        costliest series); ``False``: the result's ``energy`` is ``None``.
    """

    every: int = 1
    profiles_every: int | None = None
    energy: bool = True

    def __post_init__(self) -> None:
        object.__setattr__(self, "every", validate.integer("every", self.every, lo=1))
        if not isinstance(self.energy, bool):
            raise ParameterTypeError(f"energy must be True or False, got {self.energy!r}")
        if self.profiles_every is not None:
            object.__setattr__(
                self,
                "profiles_every",
                validate.integer("profiles_every", self.profiles_every, lo=1),
            )

    def n_records(self, n_steps: int) -> int:
        """Capacity of the series records of a run (``t = 0`` and the last step included).

        Parameters
        ----------
        n_steps
            Steps of the run.

        Returns
        -------
        int
            ``n_steps // every + 2``.
        """
        return n_steps // self.every + 2

    def n_profiles(self, n_steps: int) -> int:
        """Capacity of the saved profiles.

        Parameters
        ----------
        n_steps
            Steps of the run; every ``profiles_every``-th one keeps a profile.

        Returns
        -------
        int
            The number of profiles (``1``, the final one, when ``profiles_every`` is ``None``).
        """
        if self.profiles_every is None:
            return 1
        return n_steps // self.profiles_every + 2


#: Record every step, save only the final profile.
DEFAULT_SAVE = SaveAt()
