"""Shifted Legendre polynomials, the Bessel inequality and lem:Chi_k (sec:bessel).

* :mod:`.numeric` -- fast numpy builders (used by the models and the LMIs);
* :mod:`.symbolic` -- the same objects derived exactly with sympy;
* :mod:`.verify` -- numerical checks of lem:Chi_k and lemma:bessel (PDE states, sampled
  trajectories, test functions).
"""

from .numeric import (
    L_N,
    check_order,
    ell_matrix,
    gauss_nodes,
    lambda_matrix,
    lemma_matrices,
    one_N,
    onebar_N,
    project,
    shifted_legendre,
    shifted_legendre_all,
)
from .symbolic import (
    bessel_gap,
    bessel_tail,
    lambdify_lemma_matrices,
    legendre_coefficients,
    lemma_identity_residual,
    printed_ell,
    printed_lemma_matrices,
    symbolic_boundary_values,
    symbolic_ell,
    symbolic_gram,
    symbolic_legendre,
    symbolic_lemma_matrices,
    symbolic_lemma_rhs,
    symbolic_norms,
)
from .verify import (
    TEST_FUNCTIONS,
    check_bessel,
    lemma_residual_along,
    lemma_residual_pde,
    modal_solution,
)

__all__ = [
    "L_N",
    "check_order",
    "ell_matrix",
    "gauss_nodes",
    "lambda_matrix",
    "lemma_matrices",
    "one_N",
    "onebar_N",
    "project",
    "shifted_legendre",
    "shifted_legendre_all",
    "bessel_gap",
    "bessel_tail",
    "lambdify_lemma_matrices",
    "legendre_coefficients",
    "lemma_identity_residual",
    "printed_ell",
    "printed_lemma_matrices",
    "symbolic_boundary_values",
    "symbolic_ell",
    "symbolic_gram",
    "symbolic_lemma_matrices",
    "symbolic_lemma_rhs",
    "symbolic_legendre",
    "symbolic_norms",
    "TEST_FUNCTIONS",
    "check_bessel",
    "lemma_residual_along",
    "lemma_residual_pde",
    "modal_solution",
]
