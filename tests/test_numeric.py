"""Tests of casteljau.numeric against tiny exact Fraction references written here (kms2007)."""

from __future__ import annotations

import ast
import doctest
import importlib
import math
import random
import subprocess
import sys
from fractions import Fraction as F
from pathlib import Path

import mpmath
import pytest

from casteljau.numeric import (
    bernstein,
    bernstein_basis,
    binom,
    boundary_points_square,
    boundary_points_triangle,
    degree,
    grid_square,
    grid_triangle,
    hausdorff,
    in_square,
    in_triangle,
    multinomial,
    one_minus,
    random_net,
    random_point_square,
    random_point_triangle,
    random_rational,
    rel_diff,
    to_mpf,
    tri_bernstein,
    workdps,
)
from casteljau.proofs.kms2007.maps import map3, map3_inverse, map6, map6_inverse, map8, map8_inverse
from casteljau.proofs.kms2007.patches import B0, B1, B2, B3, B0_casteljau

DIGITS = [15, 50, 200]
DEGREES = range(7)
NUMERIC_DIR = Path(__file__).resolve().parents[1] / "numeric"
MODULES = ["precision", "bernstein", "sampling", "nets", "rational", "conics", "curves", "expr",
           "tensor", "triangular", "fast", "simplex"]
#: a document's own evaluators (its numeric side): only casteljau.numeric, mpmath and stdlib
DOCUMENT_NUMERIC = ["casteljau.proofs.kms2007.patches", "casteljau.proofs.kms2007.maps"]


# --- exact references (independent of the module) -------------------------------------------


def ref_binom(m: int, k: int) -> int:
    return math.comb(m, k) if 0 <= k <= m else 0


def ref_b(k: int, m: int, x: F) -> F:
    return ref_binom(m, k) * x**k * (1 - x) ** (m - k) if 0 <= k <= m else F(0)


def ref_tri(i: int, j: int, n: int, x: F, y: F) -> F:
    k = n - i - j
    if min(i, j, k) < 0:
        return F(0)
    c = math.factorial(n) // (math.factorial(i) * math.factorial(j) * math.factorial(k))
    return c * x**i * y**j * (1 - x - y) ** k


def ref_n(net) -> int:
    return max(i + j for i, j in net)


def _comb_pts(terms) -> tuple[F, ...]:
    terms = list(terms)
    dim = len(terms[0][1])
    return tuple(sum((w * p[k] for w, p in terms), F(0)) for k in range(dim))


def ref_B0(net, x, y):
    n = ref_n(net)
    return _comb_pts((ref_tri(i, j, n, x, y), net[i, j]) for i, j in net)


def _ref_square(net, s, t, key):
    n = ref_n(net)
    return _comb_pts(
        (ref_b(i, n, s) * ref_b(j, n - i, t), net[key(n, i, j)])
        for i in range(n + 1)
        for j in range(n - i + 1)
    )


def ref_B1(net, u, v):
    return _ref_square(net, u, v, lambda n, i, j: (i, j))


def ref_B2(net, s, t):
    return _ref_square(net, s, t, lambda n, i, j: (j, i))


def ref_B3(net, s, t):
    return _ref_square(net, s, t, lambda n, i, j: (j, n - i - j))


def ref_map3(u, v):
    return u, (1 - u) * v


def ref_map6(u, v):
    s = (1 - u) * v
    return (s, F(0)) if u == 0 else (s, u / (1 - s))


# --- helpers --------------------------------------------------------------------------------


def tol(digits: int) -> mpmath.mpf:
    return mpmath.mpf(10) ** (5 - digits)


def close(a, b, digits: int) -> bool:
    return rel_diff(a, b) <= tol(digits)


def square_points(rng: random.Random, k: int = 6) -> list[tuple[F, F]]:
    return [random_point_square(rng) for _ in range(k)] + boundary_points_square()


def triangle_points(rng: random.Random, k: int = 6) -> list[tuple[F, F]]:
    return [random_point_triangle(rng) for _ in range(k)] + boundary_points_triangle()


def as_mpf(p):
    return tuple(to_mpf(c) for c in p)


# --- precision ------------------------------------------------------------------------------


@pytest.mark.parametrize("digits", DIGITS)
def test_to_mpf_and_workdps(digits: int) -> None:
    with workdps(digits) as d:
        assert d == digits and mpmath.mp.dps == digits
        assert to_mpf(F(1, 3)) == mpmath.mpf(1) / 3
        assert to_mpf(F(-22, 7)) == mpmath.mpf(-22) / 7
        assert to_mpf(5) == 5 and to_mpf("0.25") == mpmath.mpf(1) / 4
        assert abs(to_mpf("0.1") - mpmath.mpf(1) / 10) <= mpmath.mpf(10) ** -digits
        assert mpmath.mpf(3) * to_mpf(F(1, 3)) - 1 <= tol(digits)
    assert mpmath.mp.dps == 15
    with pytest.raises(ValueError):
        with workdps(0):
            pass
    with pytest.raises(TypeError):
        to_mpf(object())


@pytest.mark.parametrize("digits", DIGITS)
def test_one_minus_is_exact_on_rationals(digits: int) -> None:
    with workdps(digits):
        x, y = F(1, 3) + F(1, 10**300), F(2, 3)
        assert one_minus(x, y) == to_mpf(-F(1, 10**300))
        assert one_minus(to_mpf("0.25")) == mpmath.mpf(3) / 4


def test_rel_diff() -> None:
    assert rel_diff(1, 1) == 0
    assert rel_diff([1, 2], [1, F(5, 2)]) == mpmath.mpf("0.2")
    assert rel_diff((F(1, 10**20), 0), (0, 0)) == mpmath.mpf(10) ** -20  # absolute near 0
    assert rel_diff(1000, 1001) == mpmath.mpf(1) / 1001  # relative to the larger term
    assert rel_diff([], []) == 0
    with pytest.raises(ValueError):
        rel_diff([1, 2], [1])
    with pytest.raises(TypeError):
        rel_diff(1, [1])


# --- bernstein ------------------------------------------------------------------------------


def test_binom_convention_and_multinomial() -> None:
    assert binom(-1, 0) == 0 and binom(3, -1) == 0 and binom(3, 4) == 0 and binom(0, 0) == 1
    for m in range(-2, 12):
        for k in range(-2, 14):
            assert binom(m, k) == ref_binom(m, k)
    for n in range(8):
        for i in range(-1, n + 2):
            for j in range(-1, n + 2):
                exp = ref_binom(n, i) * ref_binom(n - i, j) if i >= 0 else 0
                assert multinomial(n, i, j) == exp


def test_bernstein_out_of_range_and_zero_power() -> None:
    for x in [F(0), F(1, 3), F(1), "0.5"]:
        assert bernstein(-1, 3, x) == 0 and bernstein(4, 3, x) == 0 and bernstein(0, -1, x) == 0
        assert tri_bernstein(-1, 0, 2, x, 0) == 0 and tri_bernstein(2, 1, 2, x, 0) == 0
        assert bernstein(0, 0, x) == 1 and tri_bernstein(0, 0, 0, x, 0) == 1
    # 0**0 == 1 at the ends of the interval and at the vertices of the triangle
    assert bernstein(0, 3, 0) == 1 and bernstein(3, 3, 1) == 1 and bernstein(1, 3, 0) == 0
    assert tri_bernstein(0, 0, 3, 0, 0) == 1
    assert tri_bernstein(3, 0, 3, 1, 0) == 1 and tri_bernstein(0, 3, 3, 0, 1) == 1
    assert bernstein_basis(-1, F(1, 2)) == []


@pytest.mark.parametrize("digits", DIGITS)
def test_bernstein_against_fractions(digits: int) -> None:
    rng = random.Random(digits)
    xs = [random_rational(rng, -1, 2) for _ in range(4)] + [F(0), F(1), F(1, 2)]
    with workdps(digits):
        for x in xs:
            for m in range(8):
                basis = bernstein_basis(m, x)
                assert close(sum(basis), 1, digits)  # partition of unity
                for k in range(-1, m + 2):
                    assert close(bernstein(k, m, x), ref_b(k, m, x), digits)
                    if 0 <= k <= m:
                        assert close(basis[k], ref_b(k, m, x), digits)
                    assert close(bernstein(k, m, as_mpf([x])[0]), ref_b(k, m, x), digits)
        for x, y in triangle_points(rng) + [(F(-1, 2), F(3, 2))]:
            for n in range(6):
                for i in range(-1, n + 2):
                    for j in range(-1, n + 2 - i):
                        assert close(tri_bernstein(i, j, n, x, y), ref_tri(i, j, n, x, y), digits)


# --- patches --------------------------------------------------------------------------------


def test_degree_validation_and_random_net() -> None:
    rng = random.Random(0)
    for n in DEGREES:
        net = random_net(rng, n, dim=2, lo=-3, hi=4, den=11)
        assert degree(net) == n and len(net) == (n + 1) * (n + 2) // 2
        assert all(-3 <= c <= 4 and c.denominator <= 11 for p in net.values() for c in p)
        assert all(isinstance(c, F) for p in net.values() for c in p)
    assert random_net(random.Random(5), 3) == random_net(random.Random(5), 3)
    net = random_net(rng, 2)
    with pytest.raises(ValueError):
        degree({k: p for k, p in net.items() if k != (1, 1)})
    with pytest.raises(ValueError):
        degree({**net, (0, 0): (1, 2)})
    with pytest.raises(ValueError):
        degree({})


@pytest.mark.parametrize("digits", DIGITS)
def test_patches_against_fractions(digits: int) -> None:
    rng = random.Random(100 + digits)
    with workdps(digits):
        for n in DEGREES:
            net = random_net(rng, n, dim=1 + n % 3)
            for x, y in triangle_points(rng, 3):
                ref = ref_B0(net, x, y)
                assert close(B0(net, x, y), ref, digits)
                assert close(B0_casteljau(net, x, y), ref, digits)
                assert close(B0(net, *as_mpf((x, y))), ref, digits)
            for s, t in square_points(rng, 3):
                assert close(B1(net, s, t), ref_B1(net, s, t), digits)
                assert close(B2(net, s, t), ref_B2(net, s, t), digits)
                assert close(B3(net, s, t), ref_B3(net, s, t), digits)
                assert close(B3(net, *as_mpf((s, t))), ref_B3(net, s, t), digits)


@pytest.mark.parametrize("digits", DIGITS)
def test_B0_equals_casteljau(digits: int) -> None:
    rng = random.Random(digits)
    with workdps(digits):
        for n in DEGREES:
            net = random_net(rng, n, dim=3)
            outside = [(F(-1, 2), F(2)), (F(3, 2), F(1, 4))]  # a polynomial identity: anywhere
            for x, y in triangle_points(rng, 4) + outside:
                assert close(B0(net, x, y), B0_casteljau(net, x, y), digits)


@pytest.mark.parametrize("digits", DIGITS)
def test_degenerate_edges_are_constant(digits: int) -> None:
    """B1(1, v) = P_n0 (kms2007 after Prop. 1); likewise B2(1, t) = P_0n, B3(1, t) = P_00."""
    rng = random.Random(digits)
    with workdps(digits):
        for n in DEGREES:
            net = random_net(rng, n)
            for t in [F(0), F(1, 3), F(1), random_rational(rng)]:
                assert close(B1(net, 1, t), net[n, 0], digits)
                assert close(B2(net, 1, t), net[0, n], digits)
                assert close(B3(net, 1, t), net[0, 0], digits)


def test_set_equalities_exact_reference() -> None:
    """Propositions 1-3 hold exactly in rational arithmetic for the references themselves."""
    rng = random.Random(7)
    for n in DEGREES:
        net = random_net(rng, n)
        for u, v in square_points(rng, 3):
            b1 = ref_B1(net, u, v)
            assert ref_B0(net, *ref_map3(u, v)) == b1
            assert ref_B2(net, *ref_map6(u, v)) == b1
            assert ref_B3(net, *ref_map6(u, 1 - v)) == b1


@pytest.mark.parametrize("digits", DIGITS)
@pytest.mark.parametrize("use_mpf", [False, True])
def test_set_equalities_pointwise(digits: int, use_mpf: bool) -> None:
    """(2), (5), (7) pointwise through (3), (6), (8) and their inverses, degenerate points too."""
    rng = random.Random(1000 * digits + use_mpf)
    conv = as_mpf if use_mpf else tuple
    with workdps(digits):
        for n in DEGREES:
            net = random_net(rng, n)
            for p in square_points(rng, 3):
                q = conv(p)
                b1 = B1(net, *q)
                assert close(B0(net, *map3(*q)), b1, digits)
                assert close(B2(net, *map6(*q)), b1, digits)
                assert close(B3(net, *map8(*q)), b1, digits)
                assert close(B1(net, *map6_inverse(*q)), B2(net, *q), digits)
                assert close(B1(net, *map8_inverse(*q)), B3(net, *q), digits)
            for p in triangle_points(rng, 3):
                q = conv(p)
                assert close(B1(net, *map3_inverse(*q)), B0(net, *q), digits)
            for v_free in [F(0), F(1, 3), F(1)]:  # the vertex (1, 0): any v works
                x, y = conv((F(1), F(0)))
                assert close(B1(net, *map3_inverse(x, y, v_free)), B0(net, x, y), digits)


# --- maps -----------------------------------------------------------------------------------


def _pts_square() -> list[tuple[F, F]]:
    return square_points(random.Random(3), 20) + grid_square(6)


def _pts_triangle() -> list[tuple[F, F]]:
    return triangle_points(random.Random(4), 20) + grid_triangle(6)


def test_maps_send_domains_and_satisfy_relations() -> None:
    for u, v in _pts_square():
        x, y = map3(u, v)
        assert in_triangle(x, y) and (x, y) == (u, (1 - u) * v)
        s, t = map6(u, v)
        assert in_square(s, t) and s == (1 - u) * v and (1 - s) * t == u  # (6)
        s, t = map8(u, v)
        assert in_square(s, t) and s == (1 - u) * (1 - v) and (1 - s) * t == u  # (8)
        # inverses of (6), (8) applied to (u, v) read as (s, t)
        a, b = map6_inverse(u, v)
        assert in_square(a, b) and u == (1 - a) * b and (1 - u) * v == a
        a, b = map8_inverse(u, v)
        assert in_square(a, b) and u == (1 - a) * (1 - b) and (1 - u) * v == a
    for x, y in _pts_triangle():
        u, v = map3_inverse(x, y)
        assert in_square(u, v) and map3(u, v) == (x, y)


def test_map_after_inverse_is_identity_on_target() -> None:
    for x, y in _pts_triangle():
        for v_free in [0, F(1, 2), 1]:
            assert map3(*map3_inverse(x, y, v_free)) == (x, y)
    for s, t in _pts_square():
        if s < 1 or t == 0:
            assert map6(*map6_inverse(s, t)) == (s, t)
            assert map8(*map8_inverse(s, t)) == (s, t)
        else:  # the edge s = 1 is reached only from (0, 1) resp. (0, 0), with the text's t = 0
            assert map6(*map6_inverse(s, t)) == (1, 0) and map6_inverse(s, t) == (0, 1)
            assert map8(*map8_inverse(s, t)) == (1, 0) and map8_inverse(s, t) == (0, 0)


def test_inverse_after_map_is_identity_off_the_collapsed_edge() -> None:
    for u, v in _pts_square():
        if u < 1:
            assert map3_inverse(*map3(u, v)) == (u, v)
        else:
            assert map3_inverse(*map3(u, v), v_free=v) == (u, v)
        assert map6_inverse(*map6(u, v)) == ((u, v) if u < 1 or v == 0 else (1, 0))
        assert map8_inverse(*map8(u, v)) == ((u, v) if u < 1 or v == 1 else (1, 1))


def test_map_degenerate_points_as_in_text() -> None:
    half = F(1, 2)
    assert map3_inverse(1, 0) == (1, 0) and map3_inverse(1, 0, half) == (1, half)
    assert map6(0, half) == (half, 0) and map6(0, 1) == (1, 0) and map6(1, half) == (0, 1)
    assert map6_inverse(0, half) == (half, 0) and map6_inverse(0, 1) == (1, 0)
    assert map8(0, half) == (half, 0) and map8(0, 0) == (1, 0) and map8(1, 0) == (0, 1)
    assert map8_inverse(0, 1) == (1, 1) and map8_inverse(1, half) == (0, 0)
    assert all(isinstance(c, F) for c in map6(0, 1) + map8_inverse(0, 1) + map3(1, 1))


@pytest.mark.parametrize("digits", DIGITS)
def test_maps_mpf_against_fractions(digits: int) -> None:
    with workdps(digits):
        for p in _pts_square():
            q = as_mpf(p)
            for f in (map3, map6, map8, map6_inverse, map8_inverse):
                out = f(*q)
                assert all(isinstance(c, mpmath.mpf) for c in out)
                assert close(out, f(*p), digits)
        for p in _pts_triangle():
            assert close(map3_inverse(*as_mpf(p)), map3_inverse(*p), digits)
        u, v = map6(to_mpf(0), F(1, 3))  # mixed kinds -> mpf
        assert isinstance(u, mpmath.mpf) and isinstance(v, mpmath.mpf)


def test_domain_predicates() -> None:
    assert in_triangle(0, 0) and in_triangle(1, 0) and in_triangle(F(1, 2), F(1, 2))
    assert not in_triangle(F(1, 2), F(1, 2) + F(1, 10**30)) and not in_triangle(-F(1, 10**9), 0)
    assert in_triangle(F(1, 2), F(1, 2) + F(1, 10**30), tol=F(1, 10**20))
    assert in_square(0, 1) and not in_square(F(11, 10), 0) and in_square(F(11, 10), 0, tol=0.2)
    assert in_square(to_mpf("1e-20") + 1, 0, tol=to_mpf("1e-10"))


# --- sampling -------------------------------------------------------------------------------


def test_sampling() -> None:
    rng = random.Random(11)
    for _ in range(200):
        r = random_rational(rng, F(-1, 3), 2, den=13)
        assert F(-1, 3) <= r <= 2 and r.denominator <= 13
        assert in_square(*random_point_square(rng)) and in_triangle(*random_point_triangle(rng))
    sq, tr = boundary_points_square(), boundary_points_triangle()
    assert len(set(sq)) == len(sq) and len(set(tr)) == len(tr)
    assert all(in_square(*p) and (min(p) == 0 or max(p) == 1) for p in sq)
    assert all(in_triangle(*p) and (min(p) == 0 or sum(p) == 1) for p in tr)
    for p in [(0, 0), (1, 0), (0, 1), (1, 1), (F(1, 2), 0), (0, F(1, 2)), (1, F(1, 2))]:
        assert p in sq
    for p in [(0, 0), (1, 0), (0, 1), (F(1, 2), 0), (0, F(1, 2)), (F(1, 2), F(1, 2))]:
        assert p in tr
    for m in [1, 3, 8]:
        g = grid_square(m)
        assert len(g) == (m + 1) ** 2 and g[0] == (0, 0) and g[-1] == (1, 1)
        assert {c for p in g for c in p} == {F(k, m) for k in range(m + 1)}
        g = grid_triangle(m)
        assert len(g) == (m + 1) * (m + 2) // 2 and all(in_triangle(*p) for p in g)
    with pytest.raises(ValueError):
        grid_square(0)


def test_hausdorff() -> None:
    pts = [tuple(c for c in p) + (F(1, 7),) for p in grid_triangle(5)]
    assert hausdorff(pts, pts) == 0
    assert hausdorff(pts, pts, exact=False) == 0
    assert hausdorff([(0, 0)], [(3, 4), (0, 1)]) == 5  # one-sided distances 1 and 5
    assert hausdorff([(0, 0), (1, 0)], [(0, 0)]) == 1
    assert hausdorff([(0, 0), (F(1, 2), 0), (1, 0)], [(0, 0), (1, 0)]) == F(1, 2)
    with workdps(50):
        d = hausdorff([(0, 0)], [(1, 1)])
        assert abs(d - mpmath.sqrt(2)) <= mpmath.mpf(10) ** -49
    # the float path (forced, and automatic for large sets) agrees with the exact one
    a = grid_square(12)
    b = [(u + F(1, 1000), v) for u, v in grid_square(12)]
    assert abs(hausdorff(a, b) - F(1, 1000)) < 1e-15
    assert abs(hausdorff(a, b, exact=False) - F(1, 1000)) < 1e-15
    big = grid_square(60)
    assert len(big) ** 2 > 10_000 and hausdorff(big, big) == 0
    assert abs(hausdorff(big, [(F(1, 2), F(1, 2))]) - mpmath.sqrt(2) / 2) < 1e-15
    with pytest.raises(ValueError):
        hausdorff([], [(0, 0)])
    with pytest.raises(ValueError):
        hausdorff([(0, 0)], [(0, 0, 0)])


# --- hygiene --------------------------------------------------------------------------------


@pytest.mark.parametrize("name", MODULES + DOCUMENT_NUMERIC)
def test_doctests(name: str) -> None:
    module = importlib.import_module(name if "." in name else f"casteljau.numeric.{name}")
    result = doctest.testmod(module, optionflags=doctest.ELLIPSIS)
    assert result.attempted > 0 and result.failed == 0


@pytest.mark.parametrize("name", DOCUMENT_NUMERIC)
def test_a_documents_evaluators_import_only_the_numeric_side(name: str) -> None:
    path = Path(importlib.import_module(name).__file__)
    allowed = set(sys.stdlib_module_names) | {"mpmath", "__future__"}
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
        if isinstance(node, ast.Import):
            mods = [a.name for a in node.names]
        elif isinstance(node, ast.ImportFrom):
            assert node.level == 0, f"{path.name}: relative import"
            mods = [node.module or ""]
        else:
            continue
        for mod in mods:
            assert mod.split(".")[0] in allowed or mod == "casteljau.numeric" or mod.startswith(
                "casteljau.numeric."), (path.name, mod)


def test_numeric_imports_only_stdlib_mpmath_numpy() -> None:
    files = sorted(NUMERIC_DIR.glob("*.py"))
    assert {f.stem for f in files} >= set(MODULES) | {"__init__"}
    allowed = set(sys.stdlib_module_names) | {"mpmath", "numpy", "__future__"}
    for path in files:
        tree = ast.parse(path.read_text(encoding="utf-8"), filename=str(path))
        for node in ast.walk(tree):
            if isinstance(node, ast.Import):
                roots = [a.name.split(".")[0] for a in node.names]
            elif isinstance(node, ast.ImportFrom):
                if node.level == 1:  # sibling module inside numeric/
                    assert (node.module or "").split(".")[0] in MODULES, ast.dump(node)
                    continue
                assert node.level == 0, f"{path.name}: relative import out of numeric/"
                roots = [(node.module or "").split(".")[0]]
            elif isinstance(node, ast.Call) and isinstance(node.func, (ast.Name, ast.Attribute)):
                name = getattr(node.func, "id", getattr(node.func, "attr", ""))
                assert name not in {"__import__", "import_module"}, f"{path.name}: dynamic import"
                continue
            else:
                continue
            for root in roots:
                assert root in allowed and root not in {"sympy", "casteljau"}, (path.name, root)


def test_importing_numeric_does_not_load_sympy() -> None:
    code = (
        "import sys, casteljau.numeric\n"
        "bad = [m for m in sys.modules if m.split('.')[0] == 'sympy' or m.startswith("
        "('casteljau.symbolic', 'casteljau.proofs', 'casteljau.report'))]\n"
        "assert not bad, bad\n"
    )
    subprocess.run([sys.executable, "-c", code], check=True)
