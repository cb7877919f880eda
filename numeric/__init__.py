"""Independent arbitrary-precision evaluator (mpmath). Never imports symbolic.

Layers (each imports only the ones above it, plus stdlib, mpmath and numpy):
`precision` -> `bernstein` -> `sampling` -> `nets` (triangular control nets).
A document's own evaluators live with the document (kms2007's four representations B0-B3 and
its parameter maps: ``casteljau.proofs.kms2007.patches`` / ``.maps``).
Curves: `rational`, `curves`; surfaces: `tensor` (tensor-product patches, jaklic2013 ch. 4),
`triangular` (triangular patches, ch. 5), `simplex` (B-forms and blossoms in R^m, ch. 6);
`fast` (numpy float fast paths: VS, Woźny–Chudy,
plain and compensated de Casteljau), used as submodules; `expr` evaluates parsed user formulas.
"""

from .bernstein import bernstein, bernstein_basis, binom, multinomial, tri_bernstein
from .conics import classify_conic, conic_invariants, conic_value, fit_conic
from .curves import (
    bezier,
    blossom,
    cross_ratio,
    de_casteljau,
    derivative,
    elevate,
    elevate_direct,
    forward_difference,
    hodograph,
    reduce_backward,
    reduce_forward,
    subdivide,
)
from .nets import Net, degree, random_net
from .precision import exact_or_mpf, one_minus, rel_diff, to_mpf, workdps
from .rational import (
    barycentric_weights2,
    homogeneous_lift,
    mu,
    project,
    rational_bezier,
    rational_casteljau,
    rational_derivative,
    solve_parameter,
)
from .sampling import (
    EXACT_PAIRS_LIMIT,
    boundary_points_square,
    boundary_points_triangle,
    grid_square,
    grid_triangle,
    hausdorff,
    in_square,
    in_triangle,
    random_point_square,
    random_point_triangle,
    random_rational,
)

__all__ = [
    "workdps",
    "to_mpf",
    "one_minus",
    "rel_diff",
    "exact_or_mpf",
    "binom",
    "multinomial",
    "bernstein",
    "bernstein_basis",
    "tri_bernstein",
    "Net",
    "degree",
    "random_net",
    "in_triangle",
    "in_square",
    "EXACT_PAIRS_LIMIT",
    "random_rational",
    "random_point_square",
    "random_point_triangle",
    "boundary_points_square",
    "boundary_points_triangle",
    "grid_square",
    "grid_triangle",
    "hausdorff",
    "rational_bezier",
    "rational_casteljau",
    "homogeneous_lift",
    "project",
    "barycentric_weights2",
    "mu",
    "rational_derivative",
    "solve_parameter",
    "conic_value",
    "fit_conic",
    "conic_invariants",
    "classify_conic",
    "de_casteljau",
    "bezier",
    "blossom",
    "forward_difference",
    "hodograph",
    "derivative",
    "subdivide",
    "elevate",
    "elevate_direct",
    "reduce_forward",
    "reduce_backward",
    "cross_ratio",
]
