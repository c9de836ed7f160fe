"""Checkers for the book's exercises: each says right, or not quite and why.

The core (:mod:`._core`) is generic: numbers, matrices and certificates (verified, not
compared).  Chapter-specific checkers live in :mod:`.models` (chapters 1-5) and
:mod:`.analysis` (chapters 6-10), built on these; every one is importable from here.
One checker per quantity, one order: ``check_x(answer, *, data by keyword)`` with the
paper's values as defaults, e.g. ``check_mu_max(answer, gains=Gains(kp=1e-3))``.
"""

from ._core import Feedback as Feedback
from ._core import check_certificate as check_certificate
from ._core import check_matrix as check_matrix
from ._core import check_number as check_number
from .analysis import check_bessel_gap_exp as check_bessel_gap_exp
from .analysis import check_cfl_number as check_cfl_number
from .analysis import check_decay_rate as check_decay_rate
from .analysis import check_ell_matrix as check_ell_matrix
from .analysis import check_kp_delay_bound as check_kp_delay_bound
from .analysis import check_legendre_norm as check_legendre_norm
from .analysis import check_lemma_L as check_lemma_L
from .analysis import check_sector_condition as check_sector_condition
from .analysis import check_tau0_limit as check_tau0_limit
from .analysis import check_theorem1_certificate as check_theorem1_certificate
from .analysis import check_upwind_diffusion as check_upwind_diffusion
from .analysis import check_x_bound as check_x_bound
from .models import check_coulomb_speed as check_coulomb_speed
from .models import check_critical_omega0 as check_critical_omega0
from .models import check_equilibrium_twist as check_equilibrium_twist
from .models import check_first_resonance as check_first_resonance
from .models import check_friction_slope as check_friction_slope
from .models import check_lumped_critical_speed as check_lumped_critical_speed
from .models import check_mu_max as check_mu_max
from .models import check_physical_kp as check_physical_kp
from .models import check_resonance_spacing as check_resonance_spacing
from .models import check_travel_time as check_travel_time
from .models import friction_slope as friction_slope
from .models import rightmost_root_with_slope as rightmost_root_with_slope

__all__ = [
    "Feedback",
    "check_number",
    "check_matrix",
    "check_certificate",
    "check_legendre_norm",
    "check_bessel_gap_exp",
    "check_ell_matrix",
    "check_lemma_L",
    "check_theorem1_certificate",
    "check_decay_rate",
    "check_cfl_number",
    "check_upwind_diffusion",
    "check_tau0_limit",
    "check_x_bound",
    "check_sector_condition",
    "check_kp_delay_bound",
    "check_friction_slope",
    "check_coulomb_speed",
    "check_physical_kp",
    "check_lumped_critical_speed",
    "check_travel_time",
    "check_equilibrium_twist",
    "check_resonance_spacing",
    "check_first_resonance",
    "check_mu_max",
    "check_critical_omega0",
    "friction_slope",
    "rightmost_root_with_slope",
]
