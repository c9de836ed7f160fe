"""Theorem 1 and Corollary 1 of the paper: exponential stability of the linear loop.

* :mod:`._matrices` -- the matrices of the paper's Eq. (13), derived from the PDE (and the
  printed ``D_N``, kept to show that it is wrong);
* :mod:`._identity` -- the Lyapunov identity that proves them;
* :mod:`._lmi` -- :func:`stability`: the LMI of Theorem 1 / Corollary 1, verified;
* :mod:`._decay` -- :func:`decay_rate`: the largest certified decay rate (Table IV);
* :mod:`._map` -- :func:`stability_map`: verdicts over the ``(kp, ki)`` plane (Fig. 6).

The solve, the numpy re-check and the verdict rule are the one core of
:mod:`drilltutor.lmi`; cvxpy is imported on the first solve only.
"""

from ..lmi import FORMS as FORMS
from ..lmi import U_matrix as U_matrix
from ..lmi import W_matrix as W_matrix
from ..lmi import gamma_extra as gamma_extra
from ..lmi import gamma_mu as gamma_mu
from ..lmi import he as he
from ._decay import DecayRateResult as DecayRateResult
from ._decay import DecaySearch as DecaySearch
from ._decay import decay_rate as decay_rate
from ._identity import IdentityCheck as IdentityCheck
from ._identity import lyapunov_identity as lyapunov_identity
from ._lmi import DEFAULT_MARGIN_TOL as DEFAULT_MARGIN_TOL
from ._lmi import VERDICTS as VERDICTS
from ._lmi import StabilityCertificate as StabilityCertificate
from ._lmi import Theorem1LMI as Theorem1LMI
from ._lmi import _gain_basis as _gain_basis  # noqa: F401  (tests of the DPP assembly)
from ._lmi import _scale as _scale  # noqa: F401
from ._lmi import stability as stability
from ._map import StabilityMap as StabilityMap
from ._map import _map_row as _map_row  # noqa: F401  (picklable worker)
from ._map import stability_map as stability_map
from ._matrices import Q_N as Q_N
from ._matrices import S_N as S_N
from ._matrices import Theorem1Matrices as Theorem1Matrices
from ._matrices import build_matrices as build_matrices
from ._matrices import printed_D_N as printed_D_N
from ._matrices import theta1 as theta1
from ._matrices import theta2 as theta2
from ._matrices import theta_mu as theta_mu
from ._matrices import theta_N as theta_N

__all__ = [
    "Theorem1Matrices", "build_matrices", "he", "theta1", "theta2", "Q_N", "S_N", "theta_N",
    "gamma_extra", "U_matrix", "W_matrix", "FORMS", "printed_D_N", "theta_mu", "gamma_mu",
    "IdentityCheck", "lyapunov_identity", "StabilityCertificate",
    "Theorem1LMI", "stability", "DecayRateResult", "DecaySearch", "decay_rate", "StabilityMap",
    "stability_map", "VERDICTS", "DEFAULT_MARGIN_TOL",
]
