"""Tests of casteljau.numeric.rational and casteljau.numeric.conics (gms2006: rational quadratic
Bézier curves are conics; Farin's rational de Casteljau algorithm in any degree and dimension).

References written here are independent of the modules: a plain polynomial de Casteljau on the
homogeneous lift, exact Fraction arithmetic where the inputs are rational, and conics
constructed from their parametrisations (rotated and translated).
"""

from __future__ import annotations

import ast
import doctest
import importlib
import random
import sys
from fractions import Fraction as F
from pathlib import Path

import mpmath
import pytest

from casteljau.numeric import (
    barycentric_weights2,
    classify_conic,
    conic_invariants,
    conic_value,
    fit_conic,
    homogeneous_lift,
    mu,
    project,
    random_rational,
    rational_bezier,
    rational_casteljau,
    rational_derivative,
    rel_diff,
    solve_parameter,
    to_mpf,
    workdps,
)

DIGITS = [50, 200]
NUMERIC_DIR = Path(__file__).resolve().parents[1] / "numeric"
NEW_MODULES = ["rational", "conics"]


def tol(digits: int) -> mpmath.mpf:
    return mpmath.mpf(10) ** (5 - digits)


def random_curve(rng: random.Random, n: int, dim: int) -> tuple[list[tuple[F, ...]], list[F]]:
    pts = [tuple(random_rational(rng, -5, 5, 97) for _ in range(dim)) for _ in range(n + 1)]
    ws = [random_rational(rng, F(1, 10), 10, 97) for _ in range(n + 1)]
    return pts, ws


def ref_casteljau(points, u):
    """Plain polynomial de Casteljau (any exact or mpf field) -- the reference for the lift."""
    level = [tuple(p) for p in points]
    while len(level) > 1:
        level = [tuple((1 - u) * a + u * b for a, b in zip(p, q, strict=True))
                 for p, q in zip(level, level[1:], strict=False)]
    return level[0]


def ref_rational_exact(points, weights, u: F) -> tuple[F, ...]:
    """Exact value of the rational curve by Fractions (de Casteljau on the lift, projected once)."""
    lifted = [tuple(w * c for c in p) + (w,) for p, w in zip(points, weights, strict=True)]
    X = ref_casteljau(lifted, u)
    return tuple(c / X[-1] for c in X[:-1])


def random_params(rng: random.Random, k: int) -> list[F]:
    return [F(0), F(1), F(1, 2)] + [random_rational(rng, 0, 1, 1000) for _ in range(k)]


# --- rational curves --------------------------------------------------------------------------


@pytest.mark.parametrize("digits", DIGITS)
def test_quotient_form_equals_rational_casteljau(digits: int) -> None:
    rng = random.Random(digits)
    with workdps(digits):
        for _ in range(25):
            n, dim = rng.randint(1, 7), rng.randint(1, 3)
            pts, ws = random_curve(rng, n, dim)
            for u in random_params(rng, 4):
                a = rational_bezier(pts, ws, u)
                b = rational_casteljau(pts, ws, u)
                assert rel_diff(a, b) <= tol(digits), (n, u)
                assert rel_diff(a, ref_rational_exact(pts, ws, u)) <= tol(digits)
            for form in (rational_bezier, rational_casteljau):  # R(0) = P_0, R(1) = P_n
                assert rel_diff(form(pts, ws, 0), pts[0]) <= tol(digits)
                assert rel_diff(form(pts, ws, 1), pts[-1]) <= tol(digits)


@pytest.mark.parametrize("digits", DIGITS)
def test_parameters_of_every_type(digits: int) -> None:
    pts, ws = [(0, 1), (F(1, 3), "2.5"), (4, -1)], [1, F(2, 7), "0.75"]
    with workdps(digits):
        ref = ref_rational_exact([(F(0), F(1)), (F(1, 3), F(5, 2)), (F(4), F(-1))],
                                 [F(1), F(2, 7), F(3, 4)], F(1, 4))
        for u in (F(1, 4), "0.25", to_mpf("0.25")):
            assert rel_diff(rational_bezier(pts, ws, u), ref) <= tol(digits)
            assert rel_diff(rational_casteljau(pts, ws, u), ref) <= tol(digits)
        assert all(isinstance(c, mpmath.mpf) for c in rational_casteljau(pts, ws, "0.25"))


def test_rational_casteljau_levels() -> None:
    rng = random.Random(7)
    with workdps(50):
        pts, ws = random_curve(rng, 4, 2)
        u = F(3, 10)
        levels = rational_casteljau(pts, ws, u, all_levels=True)
        assert [len(lev) for lev in levels] == [5, 4, 3, 2, 1]
        assert rel_diff(levels[-1][0][0], rational_casteljau(pts, ws, u)) == 0
        # the levels are the projections of the polynomial de Casteljau levels of the lift
        lifted = [tuple(to_mpf(w) * to_mpf(c) for c in p) + (to_mpf(w),)
                  for p, w in zip(pts, ws, strict=True)]
        um = to_mpf(u)
        lev = lifted
        for r, level in enumerate(levels):
            assert len(level) == len(lev)
            for (p, w), X in zip(level, lev, strict=True):
                assert rel_diff(w, X[-1]) <= tol(50), r
                assert rel_diff(p, project(X)) <= tol(50), r
                assert w > 0
            lev = [tuple((1 - um) * a + um * b for a, b in zip(p, q, strict=True))
                   for p, q in zip(lev, lev[1:], strict=False)]
        # each intermediate point is a convex combination of its two parents (segment check)
        for upper, lower in zip(levels, levels[1:], strict=False):
            for i, (p, _) in enumerate(lower):
                a, b = upper[i][0], upper[i + 1][0]
                for k in range(2):
                    assert min(a[k], b[k]) - tol(50) <= p[k] <= max(a[k], b[k]) + tol(50)


@pytest.mark.parametrize("digits", DIGITS)
def test_quarter_circle(digits: int) -> None:
    """gms2006, section 2: P0 (r, 0), P1 (r, r), P2 (0, r), w = (1, sqrt(2)/2, 1) is the arc."""
    rng = random.Random(digits + 1)
    with workdps(digits):
        for r in (F(1), F(7, 3), F(1000, 7), F(1, 1000)):
            pts = [(r, 0), (r, r), (0, r)]
            ws = [1, mpmath.sqrt(2) / 2, 1]
            r2 = to_mpf(r) ** 2
            us = [F(i, 40) for i in range(41)] + [random_rational(rng, 0, 1, 10**6) for _ in range(20)]
            for u in us:
                for form in (rational_bezier, rational_casteljau):
                    x, y = form(pts, ws, u)
                    assert abs(x * x + y * y - r2) / r2 <= tol(digits), (form.__name__, r, u)
                    assert x >= 0 and y >= 0
            # the barycentric equation of the arc: λ1^2 = 2 λ0 λ2, μ = 1/2
            assert abs(mu(*ws) - mpmath.mpf(1) / 2) <= tol(digits)


@pytest.mark.parametrize("digits", DIGITS)
def test_lift_then_polynomial_casteljau_then_project(digits: int) -> None:
    rng = random.Random(digits + 2)
    with workdps(digits):
        for _ in range(20):
            n, dim = rng.randint(0, 7), rng.randint(1, 3)
            pts, ws = random_curve(rng, n, dim)
            lifted = homogeneous_lift(pts, ws)
            assert all(len(X) == dim + 1 for X in lifted)
            for X, p, w in zip(lifted, pts, ws, strict=True):
                assert rel_diff(X, [w * c for c in p] + [w]) <= tol(digits)
                assert rel_diff(project(X), p) <= tol(digits)
            for u in random_params(rng, 3):
                X = ref_casteljau(lifted, to_mpf(u))
                assert rel_diff(project(X), rational_bezier(pts, ws, u)) <= tol(digits)


def test_input_validation() -> None:
    with pytest.raises(ValueError):
        rational_bezier([(0, 0), (1, 1)], [1, 0], "0.5")
    with pytest.raises(ValueError):
        rational_casteljau([(0, 0), (1, 1)], [1, -1], "0.5")
    with pytest.raises(ValueError):
        rational_bezier([(0, 0), (1, 1)], [1], "0.5")
    with pytest.raises(ValueError):
        rational_bezier([(0, 0), (1,)], [1, 1], "0.5")
    with pytest.raises(ValueError):
        rational_bezier([], [], "0.5")
    with pytest.raises(ZeroDivisionError):
        project((1, 0))
    with pytest.raises(ValueError):
        solve_parameter(1, 1, 1, "1.5")
    with pytest.raises(ValueError):
        fit_conic([(0, 0), (1, 0), (0, 1), (1, 1)])
    with pytest.raises(ValueError):
        conic_invariants((1, 2, 3))


# --- barycentric coordinates (gms2006 (2), (3)) and the parameter --------------------------------


@pytest.mark.parametrize("digits", DIGITS)
def test_barycentric_identities(digits: int) -> None:
    rng = random.Random(digits + 3)
    with workdps(digits):
        for _ in range(50):
            w = [random_rational(rng, F(1, 10), 10, 97) for _ in range(3)]
            u = random_rational(rng, 0, 1, 1000)
            l0, l1, l2 = barycentric_weights2(*w, u)
            assert abs(l0 + l1 + l2 - 1) <= tol(digits)
            assert abs(4 * mu(*w) * l0 * l2 - l1**2) <= tol(digits)
            assert min(l0, l1, l2) >= 0
            # (2): R(u) = λ0 P0 + λ1 P1 + λ2 P2
            pts, _ = random_curve(rng, 2, 2)
            comb = [l0 * to_mpf(a) + l1 * to_mpf(b) + l2 * to_mpf(c) for a, b, c in zip(*pts, strict=True)]
            assert rel_diff(comb, rational_bezier(pts, w, u)) <= tol(digits)
            # exact reference for λ2
            ref = w[2] * u**2 / (w[0] * (1 - u) ** 2 + 2 * w[1] * (1 - u) * u + w[2] * u**2)
            assert rel_diff(l2, ref) <= tol(digits)
        assert mu(1, 2, 4) == 1 and mu(2, 1, 2) == mpmath.mpf(1) / 4


@pytest.mark.parametrize("digits", DIGITS)
def test_solve_parameter_inverts_barycentric_weights(digits: int) -> None:
    rng = random.Random(digits + 4)
    with workdps(digits):
        for _ in range(100):
            w = [random_rational(rng, F(1, 10), 10, 97) for _ in range(3)]
            u = random_rational(rng, 0, 1, 1000)
            lam = barycentric_weights2(*w, u)
            v = solve_parameter(*w, lam[2])
            assert 0 <= v <= 1
            assert abs(v - to_mpf(u)) <= tol(digits), (w, u)
            assert rel_diff(barycentric_weights2(*w, v), lam) <= tol(digits)
        # exact λ2 (a Fraction) and the endpoints
        w = [F(2), F(3), F(5)]
        u = F(2, 7)
        lam2 = w[2] * u**2 / (w[0] * (1 - u) ** 2 + 2 * w[1] * (1 - u) * u + w[2] * u**2)
        assert abs(solve_parameter(*w, lam2) - to_mpf(u)) <= tol(digits)
        assert solve_parameter(*w, 0) == 0 and solve_parameter(*w, 1) == 1
        # tiny u: the root is found to full relative precision
        u = F(1, 10 ** (digits // 3))
        lam2 = w[2] * u**2 / (w[0] * (1 - u) ** 2 + 2 * w[1] * (1 - u) * u + w[2] * u**2)
        assert abs(solve_parameter(*w, lam2) / to_mpf(u) - 1) <= tol(digits)


# --- the derivative -------------------------------------------------------------------------------


def test_rational_derivative_against_central_difference() -> None:
    rng = random.Random(11)
    with workdps(50):
        h = mpmath.mpf(10) ** -15
        for _ in range(20):
            n, dim = rng.randint(1, 7), rng.randint(1, 3)
            pts, ws = random_curve(rng, n, dim)
            for u in [random_rational(rng, F(1, 10), F(9, 10), 1000) for _ in range(3)]:
                um = to_mpf(u)
                fd = [(a - b) / (2 * h) for a, b in
                      zip(rational_bezier(pts, ws, um + h), rational_bezier(pts, ws, um - h), strict=True)]
                assert rel_diff(rational_derivative(pts, ws, u), fd) <= mpmath.mpf(10) ** -20
        # R'(0) = n (w1/w0) (P1 - P0) and R'(1) = n (w_{n-1}/w_n) (P_n - P_{n-1})  (Farin, ch. 12)
        pts, ws = random_curve(rng, 5, 2)
        d0 = [5 * ws[1] / ws[0] * (b - a) for a, b in zip(pts[0], pts[1], strict=True)]
        d1 = [5 * ws[4] / ws[5] * (b - a) for a, b in zip(pts[4], pts[5], strict=True)]
        assert rel_diff(rational_derivative(pts, ws, 0), d0) <= tol(50)
        assert rel_diff(rational_derivative(pts, ws, 1), d1) <= tol(50)
        assert rel_diff(rational_derivative([(1, 2)], [3], "0.5"), [0, 0]) == 0


# --- conics ----------------------------------------------------------------------------------------


def _rigid(rng: random.Random):
    """A random rotation + translation of the plane (mpf)."""
    th = mpmath.mpf(rng.random()) * 2 * mpmath.pi
    c, s = mpmath.cos(th), mpmath.sin(th)
    tx, ty = to_mpf(random_rational(rng, -10, 10, 97)), to_mpf(random_rational(rng, -10, 10, 97))
    return lambda x, y: (c * x - s * y + tx, s * x + c * y + ty)


def _axes(rng: random.Random) -> tuple[mpmath.mpf, mpmath.mpf]:
    return to_mpf(random_rational(rng, F(1, 2), 5)), to_mpf(random_rational(rng, F(1, 2), 5))


def _ellipse(rng, k):
    (a, b), move = _axes(rng), _rigid(rng)
    ts = [to_mpf(rng.uniform(0, 6.28)) for _ in range(k)]
    return [move(a * mpmath.cos(t), b * mpmath.sin(t)) for t in ts]


def _hyperbola(rng, k):  # points on both branches
    (a, b), move = _axes(rng), _rigid(rng)
    ts = [to_mpf(rng.uniform(-2, 2)) for _ in range(k)]
    sgn = [1, -1] * k
    return [move(sgn[i] * a * mpmath.cosh(t), b * mpmath.sinh(t)) for i, t in enumerate(ts)]


def _parabola(rng, k):
    p, move = to_mpf(random_rational(rng, F(1, 5), 5)), _rigid(rng)
    return [move(t, p * t * t) for t in (to_mpf(rng.uniform(-3, 3)) for _ in range(k))]


def test_fit_conic_and_classify_known_conics() -> None:
    rng = random.Random(13)
    with workdps(50):
        for make, kind in ((_ellipse, "ellipse"), (_hyperbola, "hyperbola"), (_parabola, "parabola")):
            for k in (5, 6, 12):
                for _ in range(4):
                    pts = make(rng, k)
                    c = fit_conic(pts)
                    assert max(abs(x) for x in c) == 1
                    assert max(abs(conic_value(c, x, y)) for x, y in pts) <= tol(50)
                    assert classify_conic(c) == kind, (kind, k, [mpmath.nstr(v, 5) for v in c])
                    assert classify_conic(c, "1e-30") == kind
        # the circle through exact points is recovered exactly (up to rounding)
        c = fit_conic([(5, 0), (3, 4), (0, 5), (-4, 3), (-5, 0), (0, -5)])
        assert rel_diff(c, [F(-1, 25), 0, F(-1, 25), 0, 0, 1]) <= tol(50)  # sign: a = +1
        Delta, delta, eps = conic_invariants(c)
        assert Delta * eps < 0 < delta and eps < 0


def test_classify_degenerate_conics() -> None:
    with workdps(50):
        assert classify_conic((1, 0, 1, 0, 0, 1)) == "degenerate"  # imaginary ellipse
        assert classify_conic((1, 0, 1, 0, 0, 0)) == "degenerate"  # a point
        assert classify_conic((1, 0, -1, 0, 0, 0)) == "degenerate"  # crossing lines
        assert classify_conic((1, 0, 0, 0, 0, -1)) == "degenerate"  # parallel lines
        assert classify_conic((1, 0, 0, 0, 0, 0)) == "degenerate"  # double line
        assert classify_conic((0, 0, 1, -2, 0, 0)) == "parabola"
        # tolerance is relative: scaling the coefficients changes nothing
        for k in ("1e-20", 1, "1e20"):
            assert classify_conic([to_mpf(k) * v for v in (1, 0, 4, 2, 0, -4)]) == "ellipse"
        # the invariants are those of gms2006, section 4, for (11)
        x1, x2, y2, m = F(3), F(1), F(2), F(1, 2)
        c = (-y2**2, -2 * m * x1 * y2 + x2 * y2, -4 * m * x1 * (x1 - x2) - x2**2, 0, 2 * m * x1**2 * y2, 0)
        Delta, delta, eps = conic_invariants(c)
        assert Delta == to_mpf(4 * m**2 * x1**4 * y2**4)
        assert delta == to_mpf(4 * m * x1**2 * y2**2 * (1 - m))
        assert eps == to_mpf(-(y2**2 + (x2 - 2 * m * x1) ** 2 + 4 * m * x1**2 * (1 - m)))


def _random_triangle(rng: random.Random) -> list[tuple[F, F]]:
    while True:
        pts = [(random_rational(rng, -10, 10, 97), random_rational(rng, -10, 10, 97)) for _ in range(3)]
        (a, b), (c, d), (e, f) = pts
        if abs((c - a) * (f - b) - (d - b) * (e - a)) > F(1, 2):  # clearly non-collinear
            return pts


def test_proposition_3_rational_quadratic_curves_are_conics() -> None:
    """gms2006 Proposition 3: μ < 1 ellipse, μ = 1 parabola, μ > 1 hyperbola (12 samples, 50 digits)."""
    rng = random.Random(17)
    us = [F(i, 13) for i in range(1, 13)]
    with workdps(50):
        for _ in range(10):
            P = _random_triangle(rng)
            w0, w2 = random_rational(rng, F(1, 10), 10, 97), random_rational(rng, F(1, 10), 10, 97)
            root = mpmath.sqrt
            a, b = rng.randint(1, 9), rng.randint(1, 9)
            cases = [
                ([w0, root(to_mpf(random_rational(rng, F(1, 20), F(19, 20)) * w0 * w2)), w2], "ellipse"),
                ([w0, root(to_mpf(w0 * w2)), w2], "parabola"),  # μ = 1 to working precision
                ([a * a, a * b, b * b], "parabola"),  # μ = 1 exactly
                ([w0, root(to_mpf(random_rational(rng, F(21, 20), 20) * w0 * w2)), w2], "hyperbola"),
            ]
            for ws, kind in cases:
                m = mu(*ws)
                assert {"ellipse": m < 1, "hyperbola": m > 1, "parabola": abs(m - 1) <= tol(50)}[kind]
                samples = [rational_casteljau(P, ws, u) for u in us]
                c = fit_conic(samples)
                assert max(abs(conic_value(c, x, y)) for x, y in samples) <= tol(50)
                assert classify_conic(c, "1e-30") == kind, (kind, P, ws)
                # Δ != 0 (gms2006: Δ = 4 μ^2 x1^4 y2^4 > 0 in the frame of figure 2)
                assert abs(conic_invariants(c)[0]) > mpmath.mpf(10) ** -30


# --- hygiene ---------------------------------------------------------------------------------------


@pytest.mark.parametrize("name", NEW_MODULES)
def test_doctests(name: str) -> None:
    module = importlib.import_module(f"casteljau.numeric.{name}")
    result = doctest.testmod(module, optionflags=doctest.ELLIPSIS)
    assert result.attempted > 0 and result.failed == 0


@pytest.mark.parametrize("name", NEW_MODULES)
def test_new_modules_import_neither_sympy_nor_symbolic(name: str) -> None:
    path = NUMERIC_DIR / f"{name}.py"
    tree = ast.parse(path.read_text(encoding="utf-8"), filename=str(path))
    allowed = set(sys.stdlib_module_names) | {"mpmath", "numpy", "__future__"}
    siblings = {"precision", "bernstein"}
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            roots = [a.name.split(".")[0] for a in node.names]
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                assert node.level == 1 and (node.module or "").split(".")[0] in siblings, ast.dump(node)
                continue
            roots = [(node.module or "").split(".")[0]]
        elif isinstance(node, ast.Call):
            fn = getattr(node.func, "id", getattr(node.func, "attr", ""))
            assert fn not in {"__import__", "import_module"}, f"{name}: dynamic import"
            continue
        else:
            continue
        for root in roots:
            assert root in allowed and root not in {"sympy", "casteljau", "symbolic"}, (name, root)
