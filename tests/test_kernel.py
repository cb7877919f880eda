"""The trusted kernel alone: its language, its cells, its certificates (no prover involved)."""

from __future__ import annotations

import ast
from fractions import Fraction
from pathlib import Path

import pytest
import sympy as sp

from casteljau.kernel import FIXED, GENERAL, NONE, REFUTED, Judgement, Statement, check, from_sympy
from casteljau.kernel import polytope as P
from casteljau.kernel.terms import to_json
from casteljau.strategies import kernel_bridge as kb

n, i, j = sp.symbols("n i j", integer=True)
t = sp.Symbol("t")
b = sp.IndexedBase("b")
I01 = ("interval", Fraction(0), Fraction(1))


def S(lhs, rhs, ints=(), cons=(), reals=()):
    return Statement(from_sympy(lhs), from_sympy(rhs), tuple(map(str, ints)),
                     tuple(from_sympy(sp.sympify(c)) for c in cons), tuple(reals))


def general(st):
    cert, j = kb.general(st, seconds=20)
    return j


def test_only_the_kernel_makes_judgements():
    with pytest.raises(TypeError):
        Judgement(GENERAL, "forged")
    root = Path(__file__).resolve().parent.parent
    for f in root.rglob("*.py"):
        if "kernel" in f.parts or ".git" in f.parts or f.name == Path(__file__).name:
            continue
        text = f.read_text(encoding="utf-8")
        assert "_SEAL" not in text and "kernel.check._j" not in text, f


def test_kernel_imports_no_other_layer():
    root = Path(__file__).resolve().parent.parent / "kernel"
    for f in root.glob("*.py"):
        tree = ast.parse(f.read_text(encoding="utf-8"))
        for node in ast.walk(tree):
            if isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
                assert not node.module.startswith("casteljau"), f
            if isinstance(node, ast.Import):
                assert not any(a.name.startswith("casteljau") for a in node.names), f


def test_cells_cover_and_imply():
    c = P.Cell(("n", "i"), (P.lin({"n": 1}), P.lin({"i": 1}), P.lin({"n": 1, "i": -1})))
    assert c.implies(P.lin({"n": 1, "i": 1}))
    assert not c.implies(P.lin({"i": 1}, -1))
    assert len(list(c.meet(P.lin({"n": -1}, 3)).points())) == 10
    deep = P.Cell(("i",), (P.lin({"i": 1}, 200), P.lin({"i": -1}, 5)))
    assert len(list(deep.points())) == 206  # i = -200 .. 5: the polytope, not a box


def test_poles_are_never_cancelled():
    with sp.evaluate(False):
        e = (2 * t - 1) / (2 * t - 1)
    j1 = check(S(e, 1, reals=(("t", I01),)), {"kind": "exact"})
    assert j1.level == REFUTED and "1/2" in j1.counterexample["undefined"]
    j2 = check(S(e, 1, reals=(("t", ("interval", Fraction(1), Fraction(2))),)), {"kind": "exact"})
    assert j2.level == GENERAL
    with sp.evaluate(False):
        f = sp.binomial(20, n) * (1 / sp.binomial(20, n))
    assert general(S(f, 1, (n,), (n,))).level == REFUTED


def test_undefined_is_never_zero_and_empty_sums_are_zero():
    with sp.evaluate(False):
        g = sp.factorial(i - 1) * 0
    assert check(S(g, 0, (i,), (i,)), {"kind": "fixed", "max_n": 5}).level == REFUTED
    with sp.evaluate(False):
        e = sp.Sum(t**j, (j, 3, 0)) + t
    assert check(S(e, t, reals=(("t", I01),)), {"kind": "exact"}).level == GENERAL


def test_case_splits_keep_every_cell():
    lhs = sp.Sum(sp.S.Zero ** (n - 21) * b[j], (j, 0, n - 21))
    st = S(lhs, lhs + sp.binomial(n, 17) * sp.binomial(17, n) * b[1], (n,), (n,))
    jg = general(st)
    assert jg.level == REFUTED and jg.counterexample["n"] == 17


def test_values_past_max_n():
    assert general(S(sp.binomial(n, 14), 0, (n,), (n,))).level == REFUTED
    assert check(S(sp.binomial(n, 14), 0, (n,), (n,)), {"kind": "fixed", "max_n": 12}).level == FIXED


def test_fixed_check_is_never_vacuous():
    j1 = check(S(n, n + 1, (n,), (n - 50,)), {"kind": "fixed", "max_n": 12})
    assert j1.level == NONE and "never vacuous" in j1.detail


def test_a_timed_fixed_check_stops_at_a_whole_degree_and_says_so():
    # sum_i binom(n, i) = 2^n on 0 <= i <= n: with no time at all the check still finishes the
    # first degree with a point, and names the degree it reached (the certificate re-checks it)
    st = S(sp.Sum(sp.binomial(n, i), (i, 0, n)), 2**n, (n,), (n,))
    j0 = check(st, {"kind": "fixed", "max_n": 12}, seconds=0)
    assert j0.level == FIXED and j0.max_n == 0 and "time budget" in j0.detail
    assert check(st, {"kind": "fixed", "max_n": j0.max_n}).level == FIXED
    assert check(st, {"kind": "fixed", "max_n": 12}).max_n == 12
    # a degree below the domain's first point is never the stop: n >= 3 reaches n = 3 at least
    st3 = S(sp.Sum(sp.binomial(n, i), (i, 0, n)), 2**n, (n,), (n - 3,))
    assert check(st3, {"kind": "fixed", "max_n": 12}, seconds=0).max_n == 3
    # and a false statement is refuted at the first bad point, budget or not
    bad = S(sp.binomial(n, 9), 0, (n,), (n,))
    assert check(bad, {"kind": "fixed", "max_n": 12}, seconds=0).level == FIXED  # stops at n = 0
    assert check(bad, {"kind": "fixed", "max_n": 12}).level == REFUTED


def test_forged_trees_are_rejected():
    st = S(sp.binomial(n, i), sp.binomial(n - 1, i) + sp.binomial(n - 1, i - 1), (n, i), (n, i, n - i))
    # Pascal for n >= 0 is false at n = i = 0 with SymPy's binomial? (binomial(-1, 0) = 1): true;
    # the zero-convention form is false there; a bare leaf is no proof either way
    assert check(st, {"kind": "cover", "trees": {"": ["leaf"]}}).level == NONE
    assert check(st, {"kind": "cover", "trees": {"": ["split", {"c": {"n": "1"}, "k": "0"},
                                                       [["leaf"]]]}}).level == NONE


def test_pascal_and_sums_for_all_n():
    st = S(sp.binomial(n, i), sp.binomial(n - 1, i) + sp.binomial(n - 1, i - 1), (n, i),
           (n - 1, i, n - i))
    assert general(st).level == GENERAL
    st2 = S(sp.Sum(b[j + 1], (j, 0, n - 1)), sp.Sum(b[j], (j, 1, n)), (n,), (n,))
    assert general(st2).level == GENERAL
    st3 = S(sp.Sum(b[j + 1], (j, 0, n)), sp.Sum(b[j], (j, 1, n)), (n,), (n,))
    assert general(st3).level == REFUTED


def test_recheck_reads_only_the_kernel(tmp_path):
    import json
    import subprocess
    import sys

    st = S(sp.Sum(b[j + 1], (j, 0, n - 1)), sp.Sum(b[j], (j, 1, n)), (n,), (n,))
    cert, judged = kb.general(st)
    rec = {"id": "x:1", "verdict": "PROVED_GENERAL",
           "kernel": {"statement": st.to_json(), "general": {"cert": cert, "level": judged.level}}}
    bad = {"id": "x:2", "verdict": "PROVED_GENERAL",
           "kernel": {"statement": st.to_json(), "general": {"cert": {"kind": "cover", "trees": {
               "b/1": ["leaf"]}}, "level": "general"}}}
    f = tmp_path / "r.json"
    f.write_text(json.dumps({"claims": [rec]}))
    code = "import sys; from casteljau.kernel.recheck import main; r = main([sys.argv[1]]); " \
           "assert not any(m.startswith(('casteljau.proofs', 'casteljau.symbolic', 'casteljau.strategies', " \
           "'casteljau.runner', 'casteljau.model')) for m in sys.modules), sorted(sys.modules); sys.exit(r)"
    assert subprocess.run([sys.executable, "-c", code, str(f)]).returncode == 0
    f.write_text(json.dumps({"claims": [rec, bad]}))
    out = subprocess.run([sys.executable, "-m", "casteljau.kernel.recheck", str(f)], capture_output=True,
                         text=True)
    assert out.returncode == 1 and "x:2" in out.stdout
    f.write_text("{")
    assert subprocess.run([sys.executable, "-m", "casteljau.kernel.recheck", str(f)]).returncode == 2
    from casteljau.kernel.recheck import main

    assert main([str(f), "--jobs", "0"]) == 2 and main(["--jobs=2"]) == 2


def H(lhs, rhs, hyps, ints=(), cons=(), reals=()):
    st = S(lhs, rhs, ints, cons, reals)
    return Statement(st.lhs, st.rhs, st.ints, st.cons, st.reals,
                     tuple(from_sympy(sp.sympify(h)) for h in hyps))


def test_nonzero_hypotheses_restrict_the_domain_and_nothing_else():
    x, y = sp.symbols("x y")
    one_over = sp.Mul(x - 1, sp.Pow(x - 1, -1, evaluate=False), evaluate=False)
    I02 = ("interval", Fraction(0), Fraction(2))
    # without the hypothesis: undefined at x = 1, refuted
    assert check(S(one_over, 1, reals=[("x", I02)]), {"kind": "exact"}).level == REFUTED
    # with it: an identity where x != 1
    assert check(H(one_over, 1, [x - 1], reals=[("x", I02)]), {"kind": "exact"}).level == GENERAL
    # a multiple of the hypothesis is covered by its irreducible factors; another factor is not
    q = sp.Mul(3 * (x - 1) ** 2 * (y + 2), sp.Pow((2 * x - 2) * (y + 2), -1, evaluate=False),
               evaluate=False)
    reals = [("x", I02), ("y", ("real",))]
    assert check(H(q, sp.Rational(3, 2) * (x - 1), [x - 1], reals=reals),
                 {"kind": "exact"}).level in (REFUTED, NONE)
    assert check(H(q, sp.Rational(3, 2) * (x - 1), [x - 1, y + 2], reals=reals),
                 {"kind": "exact"}).level == GENERAL
    # false statements stay false under a hypothesis
    j = check(H(one_over, 2, [x - 1], reals=[("x", I02)]), {"kind": "exact"})
    assert j.level == REFUTED and j.counterexample.get("x") != "1"
    # a hypothesis that never holds is never a pass (vacuous)
    assert check(H(x, x, [x - x], reals=[("x", I02)]), {"kind": "exact"}).level == NONE
    assert check(H(n, n, [sp.Integer(0) * n], ints=[n], cons=[n]),
                 {"kind": "fixed", "max_n": 4}).level == NONE


def test_index_hypotheses_exclude_points_of_the_fixed_check():
    f = sp.Mul(n - 3, sp.Pow(n - 3, -1, evaluate=False), evaluate=False)
    assert check(S(f, 1, [n], [n]), {"kind": "fixed", "max_n": 6}).level == REFUTED
    j = check(H(f, 1, [n - 3], [n], [n]), {"kind": "fixed", "max_n": 6})
    assert j.level == FIXED and "1 excluded" in j.detail
    assert check(H(f, 2, [n - 3], [n], [n]), {"kind": "fixed", "max_n": 6}).level == REFUTED
    assert check(H(f, 1, [n - 3], [n], [n]), {"kind": "refute", "point": {"n": 3}}).level == NONE


def test_hypotheses_survive_the_json_round_trip():
    x = sp.Symbol("x")
    st = H(x, x, [x - 1], reals=[("x", I01)])
    assert Statement.from_json(st.to_json()) == st


def test_fewer_summation_indices_than_subscripts_and_unrolled_constant_ranges():
    m = sp.Symbol("m", integer=True)
    k = sp.Symbol("k", integer=True)
    x = sp.Symbol("x")
    bb = sp.IndexedBase("bb")
    # sum_j bb[i, j] x^j (x = 0 keeps only j = 0): both subscripts, one summation index
    lhs = sp.Sum(bb[i, j] * sp.Pow(0, j, evaluate=False), (j, 0, n))
    ok = S(lhs, bb[i, 0], [n, i], [n, i])
    assert general(ok).level == GENERAL
    assert general(S(lhs, bb[i, 1], [n, i], [n, i])).level != GENERAL
    assert general(S(sp.Sum(bb[i, 2 * j], (j, 0, n)), sp.Sum(bb[i, j], (j, 0, n)), [n, i],
                     [n, i])).level != GENERAL
    # a summation index with constant bounds is unrolled
    two = sp.Sum(sp.Sum(b[m + k] * x**k, (k, 0, 1)), (m, 0, n))
    assert general(S(two, sp.Sum(b[m] + x * b[m + 1], (m, 0, n)), [n], [n],
                     [("x", ("real",))])).level == GENERAL
    assert general(S(two, sp.Sum(b[m] + x * b[m + 2], (m, 0, n)), [n], [n],
                     [("x", ("real",))])).level != GENERAL
    assert general(S(sp.Sum(sp.Sum(b[m + k], (k, 1, 0)), (m, 0, n)), 0, [n], [n])).level == GENERAL


def test_more_summation_indices_than_subscripts_as_virtual_subscripts():
    r, q = sp.symbols("r q", integer=True)
    cons = (r, q)

    def dbl(f, a=(i, 0, r), c=(j, 0, q)):
        return sp.Sum(sp.Sum(f * b[i + j], c), a)

    # the order of summation swapped (Fubini on the rectangle): proved for all r, q
    swap = S(dbl(sp.binomial(r, i) * j), sp.Sum(sp.Sum(sp.binomial(r, i) * j * b[i + j], (i, 0, r)),
                                                (j, 0, q)), (r, q), cons)
    assert general(swap).level == GENERAL
    # a false one (r = 1, q = 0: b[1] against 0) is never proved, and refuted
    false = S(dbl(i), dbl(j), (r, q), cons)
    assert general(false).level == REFUTED
    # a true one that needs the symmetry of the square is not proved this way, and not refuted
    sym = S(sp.Sum(sp.Sum((i - j) * b[i + j], (j, 0, r)), (i, 0, r)), 0, (r,), (r,))
    assert general(sym).level in (NONE, GENERAL)
    assert check(sym, {"kind": "fixed", "max_n": 6}).level == FIXED


def test_point_free_sums_with_symbolic_bounds_compare_summand_by_summand():
    one = S(sp.Sum(sp.binomial(n, j) * (j + 1), (j, 0, n)),
            sp.Sum(sp.binomial(n, j) * j, (j, 0, n)) + sp.Sum(sp.binomial(n, j), (j, 0, n)), (n,), (n,))
    assert general(one).level == GENERAL
    assert general(S(sp.Sum(j, (j, 0, n)), sp.Sum(1, (j, 0, n)), (n,), (n,))).level == REFUTED
    # true, but not summand by summand (a reflection; a closed form): never refuted
    for lhs, rhs in ((sp.Sum(j, (j, 0, n)), sp.Sum(n - j, (j, 0, n))),
                     (sp.Sum(sp.binomial(n, j), (j, 0, n)), 2**n)):
        assert general(S(lhs, rhs, (n,), (n,))).level in (NONE, GENERAL)


def test_ideal_certificates_need_the_statements_own_relations():
    x, y = sp.symbols("x y")
    base = S(x**2, 1, reals=[("x", ("real",)), ("y", ("real",))])
    st = Statement(base.lhs, base.rhs, (), (), base.reals, (), (from_sympy(x - 1),))
    good = {"kind": "ideal", "cofactors": [kb.to_json_term(x + 1)]}
    assert check(st, good).level == GENERAL
    assert check(st, {"kind": "ideal", "cofactors": [kb.to_json_term(x)]}).level == NONE
    # the other certificates never apply under relations
    for cert in ({"kind": "exact"}, {"kind": "fixed", "max_n": 3}, {"kind": "refute", "point": {}}):
        assert check(st, cert).level == NONE
    # a certificate cannot bring its own relations: without them x^2 = 1 is refuted
    assert check(base, good).level == NONE and check(base, {"kind": "exact"}).level == REFUTED
    # the search finds cofactors beyond plain division (a Groebner-type combination)
    l0, l1, l2, mu = sp.symbols("l0 l1 l2 mu")
    R = [("l0", ("real",)), ("l1", ("real",)), ("l2", ("real",)), ("mu", ("real",))]
    st2 = Statement(from_sympy(l1**2), from_sympy(sp.Integer(0)), (), (), tuple(R), (),
                    tuple(from_sympy(r) for r in (l0, l0 + l1 + l2 - 1, 4 * l0 * l2 * mu - l1**2)))
    cert, j = kb.general(st2)
    assert j.level == GENERAL and cert["kind"] == "ideal"
    # the JSON round trip keeps the relations
    assert Statement.from_json(st2.to_json()) == st2


def test_products_of_points_are_one_family_of_monomials():
    a = sp.IndexedBase("a")
    cons = [n]
    same = S(sp.Sum(a[j] * b[j], (j, 0, n)), sp.Sum(b[n - j] * a[n - j], (j, 0, n)), (n,), cons)
    assert general(same).level == GENERAL
    for wrong in (sp.Sum(a[j] * b[n - j], (j, 0, n)), sp.Sum(a[j] * b[j], (j, 0, n - 1)),
                  sp.Sum(a[j] * a[j], (j, 0, n))):
        st = S(sp.Sum(a[j] * b[j], (j, 0, n)), wrong, (n,), cons)
        assert general(st).level != GENERAL
        assert check(st, {"kind": "fixed", "max_n": 3}).level == REFUTED


def test_relations_with_index_symbols_reduce_to_a_statement_without_them():
    a = sp.IndexedBase("a")
    w = sp.Symbol("w")
    # sum_j a_j (b_j + w) = sum_j a_j b_j + w where sum_j a_j = 1: cofactor w
    lhs, rhs = sp.Sum(a[j] * (b[j] + w), (j, 0, n)), sp.Sum(a[j] * b[j], (j, 0, n)) + w
    rel = sp.Sum(a[j], (j, 0, n)) - 1
    st = kb.make_statement(lhs, rhs, (n,), [n], {}, (), (rel,))
    cert, j_ = kb.general(st, 20, cofactors=[w])
    assert j_.level == GENERAL and cert["kind"] == "ideal" and "then" in cert
    # a wrong cofactor, or none, or a certificate without the reduced statement's, is no proof
    assert kb.general(st, 20, cofactors=[2 * w])[1].level == NONE
    assert kb.general(st, 20)[1].level == NONE
    assert check(st, {"kind": "ideal", "cofactors": cert["cofactors"]}).level == NONE
    assert check(st, {"kind": "fixed", "max_n": 4}).level == NONE
    fixed = {**cert, "then": {"kind": "fixed", "max_n": 4}}
    assert check(st, fixed).level == FIXED
    # the true statement without its relation is false: the relation is not optional (refuted
    # at a point, so with w real: a symbol of an unmodelled region has no point to refute at)
    wr = sp.Symbol("w", real=True)
    plain = kb.make_statement(lhs.subs(w, wr), rhs.subs(w, wr), (n,), [n], {})
    assert check(plain, {"kind": "fixed", "max_n": 2}).level == REFUTED
    region = kb.make_statement(lhs, rhs, (n,), [n], {})
    assert check(region, {"kind": "fixed", "max_n": 2}).level == NONE


def test_implications_of_linear_systems_by_cofactors():
    x, y, h = sp.symbols("x y h", real=True)
    # x + y = 1, x - y = 0  <=>  x = 1/2, y = 1/2 (cofactors 1/2); h x = 1 => x = 1/h needs h != 0
    parts = kb.span_parts([({}, [x + y - 1, x - y], [x - sp.Rational(1, 2), y - sp.Rational(1, 2)],
                            [x, y], ())], {})
    cert = {"kind": "instances", "range": "test", "parts": parts}
    assert check(None, cert).level == FIXED
    assert kb.span_parts([({}, [x + y - 1], [x - sp.Rational(1, 2)], [x, y], ())], {}) is None
    forged = [{**p, "cert": {"kind": "ideal", "cofactors": [kb.to_json_term(1), kb.to_json_term(1)]}}
              for p in parts]
    assert check(None, {**cert, "parts": forged}).level == NONE
    on_h = kb.span_parts([({}, [h * x - 1], [x - 1 / h], [x], (h,))], {})
    assert check(None, {"kind": "all", "parts": [{"statement": p["statement"], "cert": p["cert"]}
                                                 for p in on_h]}).level == GENERAL
    no_h = kb.span_parts([({}, [h * x - 1], [x - 1 / h], [x], ())], {})
    assert check(None, {"kind": "instances", "range": "", "parts": no_h}).level != FIXED


def test_sign_and_squares_certificates():
    x, w, a, c = sp.symbols("x w a c")
    J = kb.to_json_term

    def sign(e, **kw):
        return check(None, {"kind": "sign", "term": J(e), "var": "x", **kw}).level

    assert sign(x * (1 - x) / (1 + x)) == GENERAL
    assert sign(x * (1 - x) / (1 + x), strict=True) == NONE  # 0 at the ends
    assert sign(x * (1 - x) / (1 + x), strict=True, open=True) == GENERAL
    assert sign(-x / (1 + x)) == NONE and sign(x / (x - 2)) == NONE  # negative
    assert sign((x - sp.Rational(1, 2)) ** 2) in (NONE, GENERAL)
    assert sign(w * x + (1 - x), positive=["w"], strict=True) == GENERAL
    assert sign(w * x - (1 - x), positive=["w"]) == NONE
    assert sign(1 / (x - sp.Rational(1, 2))) == NONE  # a pole inside: never a sign
    # (x - 1/2)^2 + 1/4 > 0: Bernstein coefficients (1/2, 0, 1/2), after one elevation all > 0
    e = (x - sp.Rational(1, 2)) ** 2 + sp.Rational(1, 4)
    assert sign(e, strict=True) == NONE and sign(e, strict=True, elevate=1) == GENERAL
    assert sign(e, strict=True, elevate=9) == NONE  # the elevation is bounded

    def squares(e, sq, **kw):
        return check(None, {"kind": "squares", "term": J(e), "squares": [[J(p), J(q)] for p, q in sq],
                            **kw}).level

    assert squares(a**2 + 2 * a * c + 2 * c**2, [(1, a + c), (1, c)]) == GENERAL
    assert squares(a**2 + 2 * a * c + 2 * c**2, [(1, a + c), (1, c)], strict=True) == NONE
    assert squares(a**2 + w, [(1, a), (w, 1)], positive=["w"], strict=True) == GENERAL
    assert squares(a**2 - w, [(1, a), (-w, 1)], positive=["w"]) == NONE
    assert squares(a**2 + 1, [(1, a)]) == NONE  # does not add up


def test_maps_certificates_and_their_pieces():
    J = kb.to_json_term
    u, v, s_ = sp.symbols("u v s")
    sq = {"vars": ["s", "t"], "constraints": [J(s_), J(1 - s_), J(sp.Symbol("t")),
                                               J(1 - sp.Symbol("t"))]}

    def maps(value, region=None, **piece):
        cert = {"kind": "maps", "region": region or {"box": ["u", "v"]}, "target": sq,
                "pieces": [{"value": [J(x) for x in value], "nonzero": piece.get("nonzero"),
                            "zero": piece.get("zero", {}), "free": []}]}
        return check(None, cert)

    assert maps(((1 - u) * v, u * v)).level == GENERAL
    assert maps(((1 - u) * v, u + v)).level == NONE  # u + v > 1 somewhere
    # a rational piece: t = u / (1 - (1-u) v) where u != 0 (the denominator dominates u)
    t6 = sp.Mul(u, sp.Pow(1 - (1 - u) * v, -1, evaluate=False), evaluate=False)
    assert maps(((1 - u) * v, t6), nonzero=J(u)).level == GENERAL
    assert maps(((1 - u) * v, t6)).level == NONE  # undefined at u = 0, v = 1
    # on the triangle x, y >= 0, x + y <= 1, with x != 1: (x, y / (1 - x)) lies in the square
    x, y = sp.symbols("x y")
    sq2 = {**sq, "vars": ["s", "t"]}
    tri = {"kind": "maps", "region": {"simplex": ["x", "y"]}, "target": sq2,
           "pieces": [{"value": [J(x), J(sp.Mul(y, sp.Pow(1 - x, -1, evaluate=False),
                                                evaluate=False))],
                       "nonzero": J(1 - x), "zero": {}, "free": []}]}
    j = check(None, tri)
    assert j.level == GENERAL and "each on its part" in j.detail
    assert check(None, {**tri, "cover": True}).level == NONE  # x = 1 is not covered
    bad = {**tri, "pieces": [{**tri["pieces"][0], "value": [J(x), J(2 * y)], "nonzero": None}]}
    assert check(None, bad).level == NONE  # 2y > 1 at (0, 1)


# -- shared subterms, substitution, peeled sums -----------------------------------------------
R = ("real",)
X, Y = ("sym", "x"), ("sym", "y")


def _num(q):
    return ("num", Fraction(q))


def test_lets_are_definitions_checked_in_order():
    sq = ("add", (X, _num(1)))
    body = ("mul", (("sym", "s0"), ("sym", "s0")))
    want = ("add", (("pow", X, _num(2)), ("mul", (_num(2), X)), _num(1)))
    ok = Statement(body, want, reals=(("x", R),), lets=(("s0", sq),))
    assert check(ok, {"kind": "exact"}).level == GENERAL
    assert check(Statement.from_json(ok.to_json()), {"kind": "exact"}).level == GENERAL
    wrong = Statement(body, ("add", (want, _num(1))), reals=(("x", R),), lets=(("s0", sq),))
    assert check(wrong, {"kind": "exact"}).level == REFUTED
    # a name defined twice, a definition used before it is made, or one that shadows a real
    for lets in ((("s0", sq), ("s0", X)), (("s1", ("sym", "s0")), ("s0", sq)), (("x", sq),)):
        st = Statement(body, want, reals=(("x", R),), lets=lets)
        assert check(st, {"kind": "exact"}).level == NONE
    # only in an exact identity (a cover, fixed or ideal certificate never reads them)
    idx = Statement(body, want, ("n",), (("sym", "n"),), (("x", R),), lets=(("s0", sq),))
    assert check(idx, {"kind": "fixed", "max_n": 2}).level == NONE


def test_substitution_after_differentiation():
    # d/dx (x^3 y) at x = 2y is 3 (2y)^2 y = 12 y^3; a pole after substitution is undefined
    f = ("mul", (("pow", X, _num(3)), Y))
    at = ("at", ("diff", f, "x", 1), "x", ("mul", (_num(2), Y)))
    rd = (("x", R), ("y", R))
    assert check(Statement(at, ("mul", (_num(12), ("pow", Y, _num(3)))), reals=rd),
                 {"kind": "exact"}).level == GENERAL
    assert check(Statement(at, ("mul", (_num(11), ("pow", Y, _num(3)))), reals=rd),
                 {"kind": "exact"}).level == REFUTED
    pole = ("at", ("pow", ("add", (X, _num(-1))), _num(-1)), "x", _num(1))
    j = check(Statement(pole, pole, reals=(("x", R),)), {"kind": "exact"})
    assert j.level == REFUTED and "undefined" in j.counterexample


def test_peel_needs_a_nonempty_sum():
    # sum_{j=0}^{n} B_j^n(0) b_j = b_0 (true): the first term split off, the rest vanishes
    st = Statement(("sum", ("mul", (("bern", ("sym", "j"), ("sym", "n"), _num(0)),
                                    ("pt", "b", (("sym", "j"),)))), "j", _num(0), ("sym", "n")),
                   ("pt", "b", (_num(0),)), ("n",), (("sym", "n"),))
    cert = kb._peeled_cover(st, 20)
    assert cert is not None and cert[1].level == GENERAL and cert[0]["ends"] == ["first"]
    # with n >= -1 the sum may be empty (n = -1: 0 = b_0 is false): no first term to split off
    loose = Statement(st.lhs, st.rhs, ("n",), (("add", (("sym", "n"), _num(1))),))
    assert check(loose, cert[0]).level == NONE
    assert kb._peeled_cover(loose, 20) is None


def test_telescoping_checks_the_step_the_ends_and_the_length():
    # sum_{j=0}^{n-1} (2j + 1) = n^2 with G(j) = -j^2
    st = S(sp.Sum(2 * j + 1, (j, 0, n - 1)), n**2, (n,), (n,))
    good = kb.telescope_certificate(st, -j**2, 20)
    assert good is not None and check(st, good).level == GENERAL
    bad = {**good, "G": kb.to_json_term(j**2)}
    assert check(st, bad).level != GENERAL
    # from n >= -1 the sum over 0..-2 is not 0 - G(...) telescoped: the certificate is refused
    loose = S(sp.Sum(2 * j + 1, (j, 0, n - 1)), n**2, (n,), (n + 1,))
    assert check(loose, good).level == NONE


def test_two_symbols_of_one_name_are_not_one_variable():
    x_real, x_plain = sp.Symbol("x", real=True), sp.Symbol("x")
    with pytest.raises(kb.Unsupported):
        from_sympy(x_real - x_plain)
    d = sp.Dummy("x")
    assert from_sympy(d + x_real) == ("add", (("sym", "_x"), ("sym", "x"))) or \
        from_sympy(d + x_real) == ("add", (("sym", "x"), ("sym", "_x")))


def test_sqrt_must_be_pinned_down():
    # (1 + sqrt 2)^2 = 3 + 2 sqrt 2 only with the relation that says what sqrt(2) is
    st = kb.make_statement((1 + sp.sqrt(2)) ** 2, 3 + 2 * sp.sqrt(2), (), [], {})
    assert dict(st.reals)["sqrt(2)"] == ("positive",) and st.rels
    cert, j = kb.general(st)
    assert j.level == GENERAL
    loose = Statement(st.lhs, st.rhs, reals=(("sqrt(2)", ("positive",)),))
    assert check(loose, cert).level == NONE
    wrong = kb.make_statement((1 + sp.sqrt(2)) ** 2, 3 + sp.sqrt(2), (), [], {})
    assert kb.general(wrong)[1].level != GENERAL


def test_sign_of_a_product_needs_every_factor():
    def cert(expr, cons):
        return {"kind": "sign-product", "var": "t", "expr": kb.to_json_term(expr),
                "ints": ["n", "i"], "cons": [kb.to_json_term(sp.sympify(c)) for c in cons]}

    good = sp.Function("binom")(n, i) * t ** (i - 1) * (1 - t) ** (n - i)  # zero convention
    assert check(None, cert(good, [n, i - 1, n - i])).level == GENERAL
    # i = 0 allowed: t^(-1) is undefined at t = 0; a factor 2t - 1 changes sign on [0, 1]
    assert check(None, cert(good, [n, i, n - i])).level == NONE
    assert check(None, cert(good * (2 * t - 1), [n, i - 1, n - i])).level == NONE


def test_a_divisor_on_the_triangle():
    u, v = sp.symbols("u v", real=True)
    w = sp.symbols("w0:3", positive=True)
    tri = {(u, v): kb.Triangle()}
    d = w[0] * u + w[1] * v + w[2] * (1 - u - v)  # > 0 on the triangle for positive weights
    assert kb.general(kb.make_statement(d / d, 1, (), [], tri))[1].level == GENERAL
    # 1/(u + v - 1/2) has a pole inside the triangle; over the box of u the pair is not pinned
    bad = kb.make_statement(1 / (u + v - sp.Rational(1, 2)), 1 / (u + v - sp.Rational(1, 2)),
                            (), [], tri)
    assert check(bad, {"kind": "exact"}).level != GENERAL
    lone = Statement(("sym", "u"), ("sym", "u"), reals=(("u", ("triangle", "v")),))
    assert check(lone, {"kind": "exact"}).level == NONE


def test_recheck_fails_a_proved_record_without_a_kernel_proof():
    from casteljau.kernel.recheck import recheck

    st = S(sp.Sum(b[j + 1], (j, 0, n - 1)), sp.Sum(b[j], (j, 1, n)), (n,), (n,))
    cert, judged = kb.general(st)
    base = {"statement": st.to_json()}
    fine = {"id": "x:1", "verdict": "PROVED_GENERAL",
            "kernel": {**base, "general": {"cert": cert, "level": judged.level}}}
    # an earlier prover's PROVED (no certificate), a fixed level under PROVED_GENERAL, no entry
    untrusted = {"id": "x:2", "verdict": "PROVED_GENERAL",
                 "kernel": {**base, "general": {"cert": None, "level": "none"}}}
    weaker = {"id": "x:3", "verdict": "PROVED_GENERAL",
              "kernel": {**base, "general": {"cert": {"kind": "fixed", "max_n": 3}, "level": "fixed"}}}
    missing = {"id": "x:4", "verdict": "PROVED_FIXED", "kernel": base}
    lines, _ = recheck([fine, untrusted, weaker, missing])
    assert sorted(line.split(":")[0] + ":" + line.split(":")[1] for line in lines) == [
        "x:2", "x:3", "x:4"]
    # in worker processes: the same lines, and a deduction from a premise that fails its own
    # re-check fails too (it is checked again with that failure, not with the file's verdict)
    deduced = {"id": "x:5", "verdict": "PROVED_GENERAL", "kernel": {"general": {
        "cert": {"kind": "deduction", "premises": ["x:2"], "assumed": []}, "level": "general",
        "premises": {"x:2": "PROVED_GENERAL"}}}}
    one, n1 = recheck([fine, untrusted, weaker, missing, deduced])
    two, n2 = recheck([fine, untrusted, weaker, missing, deduced], jobs=2)
    assert one == two and n1 == n2 and any(line.startswith("x:5") for line in two)


def test_a_definition_is_an_affine_combination_of_exactly_its_net():
    """``affine``: weights summing to 1, linear in the points, and the points used are the net
    stated apart from the expression (an index shift, a dropped or doubled point is refuted)."""
    def cert(net, max_n=4):
        return {"kind": "affine", "max_n": max_n,
                "net": [{"at": {"n": k}, "points": [["b", [x]] for x in net(k)]} for k in range(max_n + 1)]}

    def bez(pt):
        return sp.Sum(pt * sp.binomial(n, i) * t**i * (1 - t)**(n - i), (i, 0, n))

    def check_def(st, c):  # the certificate carries its definition (lhs == 1 is a marker)
        return check(None, {**c, "definition": st.to_json()})

    curve = bez(b[i])
    st = S(curve, 1, (n,), (n,), (("t", I01),))
    net = lambda k: range(k + 1)  # noqa: E731
    assert check_def(st, cert(net)).level == FIXED
    shifted = S(bez(b[i + 1]), 1, (n,), (n,), (("t", I01),))
    j = check_def(shifted, cert(net))
    assert j.level == REFUTED and j.counterexample["outside the net"]
    assert check_def(st, cert(lambda k: range(k + 2))).level == REFUTED  # a point of the net unused
    assert check_def(S(2 * curve, 1, (n,), (n,), (("t", I01),)), cert(net)).level == REFUTED
    assert check_def(S(curve + t, 1, (n,), (n,), (("t", I01),)), cert(net)).level == REFUTED
    assert check_def(S(curve * b[0], 1, (n,), (n,), (("t", I01),)), cert(net)).level == REFUTED
    assert check_def(S(curve, 2, (n,), (n,), (("t", I01),)), cert(net)).level == NONE
    half = cert(net)
    half["net"] = half["net"][:2]  # a degree without its net is not checked, never passed
    assert check_def(st, half).level == NONE
    assert check(st, cert(net)).level == NONE  # given a statement, it would prove another one


def test_a_conjunction_for_a_statement_never_brings_its_own():
    # a part's statement would be checked instead of the claim's: 1 = 2 "proved" by 1 = 1
    false = S(sp.Integer(1), sp.Integer(2))
    true = S(sp.Integer(1), sp.Integer(1)).to_json()
    forged = {"kind": "all", "parts": [{"statement": true, "cert": {"kind": "exact"}}]}
    assert check(false, forged).level == NONE
    assert check(None, forged).level == GENERAL  # a claim made of its parts states them itself


def test_a_zero_factor_to_the_power_zero_is_one():
    # 0^0 = 1 (the project's convention), also for a binomial or a delta that is 0: never 0
    n_ = ("sym", "n")
    zero = ("num", Fraction(0))
    for z in (("num", Fraction(0)), ("binom", n_, ("num", Fraction(-1))),
              ("delta", n_, ("add", (n_, ("num", Fraction(1)))))):
        one = ("pow", z, ("num", Fraction(0)))
        wrong = Statement(("mul", (one, n_)), zero, ("n",), (n_,))
        right = Statement(("mul", (one, n_)), n_, ("n",), (n_,))
        assert check(wrong, {"kind": "cover", "trees": {"": ["leaf"]}}).level != GENERAL, z
        assert general(wrong).level != GENERAL, z
        assert general(right).level == GENERAL, z


def test_forged_certificates_of_a_review_are_rejected():
    """Six forgeries an independent review built against the kernel, one per class: a summation
    bound that is not integer-valued (telescoping, merged), a value at a point mangled by
    substitution (induction, peel), nested powers that lose a base's definedness, and an
    integral over a variable named like an index."""
    from casteljau.kernel import telescoped
    from casteljau.kernel.terms import to_json

    def q(a):
        return ("num", Fraction(a))

    N, V, X = ("sym", "n"), ("sym", "v"), ("sym", "x")
    leaf = {"kind": "cover", "trees": {"": ["leaf"]}}
    half = ("mul", (q(Fraction(1, 2)), N))
    # sum_{v=n/2}^{n} 1 = n/2 + 1: no telescoping over a bound that is not an integer
    st = Statement(("sum", q(1), "v", half, N), ("add", (half, q(1))), ("n",), (N,))
    with pytest.raises(kb.Unsupported):
        telescoped(st, ("mul", (q(-1), V)))
    merged_st = Statement(("add", (("sum", q(1), "v", half, N), ("mul", (q(-1), half)))), q(1),
                          ("n",), (N,))
    cert = {"kind": "telescope", "G": to_json(("mul", (q(-1), V))), "step": leaf, "ends": leaf}
    assert check(merged_st, cert).level == NONE
    # at(x, x := 0) = x (0 = x): no substitution may turn the bound x into something else
    at = ("at", X, "x", q(0))
    st = Statement(at, X, ("n",), (N,), (("x", ("real",)),))
    ind = {"kind": "induction", "var": "n", "from": to_json(q(0)), "q": to_json(q(0)),
           "base": leaf, "step": leaf}
    assert check(st, ind).level == NONE and check(st, leaf).level == NONE
    peel = Statement(("sum", at, "k", q(0), N), ("add", (X, ("sum", at, "k", q(1), N))), ("n",),
                     (N,), (("x", ("real",)),))
    assert check(peel, {"kind": "peel", "ends": ["first", "none"], "then": {
        "kind": "cover", "trees": {"": ["leaf"], "('sum', ('k',))": ["leaf"]}}}).level == NONE
    # nested powers: (n^-1)^-1 = n at n = 0, (1/n)^0 = 1 at n = 0, fact(n - 1)^0 = 1 at n = 0
    inv = ("pow", N, q(-1))
    for lhs, rhs in ((("pow", inv, q(-1)), N), (("pow", inv, q(0)), q(1)),
                     (("pow", ("fact", ("add", (N, q(-1)))), q(0)), q(1)),
                     (("pow", ("pow", q(0), q(-1)), q(0)), q(1))):
        nested = Statement(lhs, rhs, ("n",), (N,))
        assert check(nested, leaf).level != GENERAL, lhs
        assert general(nested).level != GENERAL, lhs
    real = Statement(("pow", ("pow", X, q(-1)), q(-1)), X, (), (), (("x", ("real",)),))
    assert check(real, {"kind": "exact"}).level != GENERAL
    # int_0^1 n dn = n for 0 <= n <= 3: the integration variable is not the index n
    st = Statement(("int", N, "n", q(0), q(1)), N, ("n",), (N, ("add", (q(3), ("mul", (q(-1), N))))))
    assert check(st, {"kind": "fixed", "max_n": 3}).level == NONE


def test_forgeries_of_a_second_review_are_rejected():
    """A second forging review, one forgery per class: certificates that carry their own claim
    (given a statement), a deduction without its argued step, a split on a form that is not
    integer-valued, a derivative or a definition capturing a bound variable, names spelled with
    the kernel's own characters (fresh names, product families, point atoms), a factor times a
    sum that may be empty, a value at a point after a common factor cancelled, sides that differ
    as rational functions without a point, and a strict sign with a zero Bernstein coefficient
    at the top."""
    from casteljau.kernel.terms import to_json

    def q(a):
        return ("num", Fraction(a))

    N, J, T, X = ("sym", "n"), ("sym", "j"), ("sym", "t"), ("sym", "x")
    false = Statement(q(0), q(1))
    for cert in ({"kind": "nonneg", "box": ["x"], "terms": [to_json(X)]},
                 {"kind": "sign", "var": "x", "term": to_json(X)},
                 {"kind": "deduction", "premises": [], "assumed": ["trust me"]},
                 {"kind": "instances", "range": "", "parts": [
                     {"at": {}, "statement": Statement(q(1), q(1)).to_json()}]}):
        assert check(false, cert).level == NONE, cert["kind"]
    assert check(None, {"kind": "deduction", "premises": []}).level == NONE  # nothing argued
    # induction of assumed steps keeps them: never GENERAL with nothing assumed
    st = Statement(N, N, ("n",), (N,))
    ded = {"kind": "deduction", "premises": [], "assumed": ["trust me"]}
    j = check(st, {"kind": "induction", "var": "n", "from": to_json(q(0)), "base": ded,
                   "step": ded})
    assert j.level != GENERAL or j.assumed
    # binom(n, n) = 1 for n >= -1 (false at n = -1): a split on n/2 or on -1/2 loses n = -1
    st = Statement(("binom", N, N), q(1), ("n",), (("add", (N, q(1))),))
    for form in ({"c": {"n": "1/2"}, "k": "0"}, {"c": {}, "k": "-1/2"}):
        tree = ["split", form, [["leaf"], ["leaf"]]]
        assert check(st, {"kind": "cover", "trees": {"": tree}}).level != GENERAL
    # sum_{t=0}^{1} d/dt t^2 = 0 (it is 2); int_0^1 x dx = 7 with x := 7 (it is 1/2)
    st = Statement(("sum", ("diff", ("pow", T, q(2)), "t", 1), "t", q(0), q(1)), q(0), (), (),
                   (("t", ("real",)),))
    assert check(st, {"kind": "exact"}).level == NONE
    st = Statement(("int", X, "x", q(0), q(1)), q(7), lets=(("x", q(7)),))
    assert check(st, {"kind": "exact"}).level == NONE
    # the point P[i, j] of a family "a*b" is not a[i] b[j]; a real "b[1]" is not the point b[1]
    st = Statement(("pt", "a*b", (J, J)), ("mul", (("pt", "a", (J,)), ("pt", "b", (J,)))), ("j",),
                   (J,))
    assert check(st, {"kind": "cover", "trees": {}}).level == NONE
    st = Statement(("sym", "b[1]"), ("pt", "b", (q(1),)), (), (), (("b[1]", ("real",)),))
    assert check(st, {"kind": "exact"}).level == NONE
    # an index named like a fresh variable: sum binom(j, m) b[j] = sum b[j] is false at n = m = 1
    M = ("sym", "j~0")
    st = Statement(("sum", ("mul", (("binom", J, M), ("pt", "b", (J,)))), "j", q(0), N),
                   ("sum", ("pt", "b", (J,)), "j", q(0), N), ("n", "j~0"),
                   (N, M, ("add", (N, ("mul", (q(-1), M))))))
    assert check(st, {"kind": "cover", "trees": {repr(("pt", "b", 1)): ["leaf"]}}).level == NONE
    # (n-1)! sum_{j<n} b[j] = sum_{j<n} (n-1)! b[j]: undefined at n = 0 (0 times (-1)! is not 0)
    nm1 = ("add", (N, q(-1)))
    st = Statement(("mul", (("fact", nm1), ("sum", ("pt", "b", (J,)), "j", q(0), nm1))),
                   ("sum", ("mul", (("fact", nm1), ("pt", "b", (J,)))), "j", q(0), nm1), ("n",), (N,))
    assert general(st).level != GENERAL
    assert check(st, {"kind": "fixed", "max_n": 3}).level == REFUTED
    # ((x-1)/(x-1))|_{x=1} = 1 with x in [2, 3]: 0/0 at the point itself
    xm1 = ("add", (X, q(-1)))
    at = ("at", ("mul", (xm1, ("pow", xm1, q(-1)))), "x", q(1))
    st = Statement(at, q(1), (), (), (("x", ("interval", Fraction(2), Fraction(3))),))
    assert check(st, {"kind": "exact"}).level == REFUTED
    # ...while ((2t-1)/(2t-1))|_{t=0} = 1 on [0, 1] is true: defined where it is evaluated
    tt = ("add", (("mul", (q(2), T)), q(-1)))
    st = Statement(("at", ("mul", (tt, ("pow", tt, q(-1)))), "t", q(0)), q(1), (), (), (("t", I01),))
    assert check(st, {"kind": "exact"}).level == GENERAL
    # x = 1/2 on [1/2, 1/2] is true: no refutation without a point where the sides differ
    st = Statement(X, q(Fraction(1, 2)), (), (), (("x", ("interval", Fraction(1, 2), Fraction(1, 2))),))
    assert check(st, {"kind": "exact"}).level != REFUTED
    # 1 - t > 0 on [0, 1] is false at t = 1 (a zero coefficient at the top is still there)
    for term in (("add", (q(1), ("mul", (q(-1), T)))),
                 ("pow", ("add", (q(1), ("mul", (q(-1), T)))), q(2))):
        cert = {"kind": "sign", "var": "t", "term": to_json(term), "strict": True}
        assert check(None, cert).level != GENERAL
    # int_0^1 x^(n-1) B_1^1(x) dx = 1/(n+1) for n >= 0: x^(-1) is undefined at 0 when n = 0
    st = Statement(("int", ("mul", (("pow", X, nm1), ("bern", q(1), q(1), X))), "x", q(0), q(1)),
                   ("pow", ("add", (N, q(1))), q(-1)), ("n",), (N,))
    assert general(st).level != GENERAL


def test_a_hypothesis_on_indices_excludes_cells_and_points():
    """``i != j`` as a statement's hypothesis: the cover takes no cell on which ``i - j`` is 0,
    the fixed check skips those points, and a domain where it is 0 everywhere is never proved."""

    def q(a):
        return ("num", Fraction(a))

    I_, J_, N = ("sym", "i"), ("sym", "j"), ("sym", "n")
    d = ("add", (I_, ("mul", (q(-1), J_))))
    cons = (I_, ("add", (N, ("mul", (q(-1), I_)))), J_, ("add", (N, ("mul", (q(-1), J_)))))
    st = Statement(("mul", (d, ("pow", d, q(-1)))), q(1), ("n", "i", "j"), cons, (), (d,))
    assert general(st).level == GENERAL
    assert check(st, {"kind": "fixed", "max_n": 4}).level == FIXED
    bare = Statement(st.lhs, st.rhs, st.ints, st.cons)
    assert check(bare, {"kind": "fixed", "max_n": 4}).level == REFUTED  # undefined at i = j
    assert general(bare).level != GENERAL
    # i = j on the whole domain, and i != j assumed: nothing is claimed, nothing proved
    same = Statement(q(1), q(2), ("n", "i", "j"), (*cons, d, ("mul", (q(-1), d))), (), (d,))
    assert check(same, {"kind": "cover", "trees": {"": ["leaf"]}}).level != GENERAL
    assert check(same, {"kind": "fixed", "max_n": 4}).level != FIXED


def test_forgeries_of_a_third_review_are_rejected():
    """A third forging review: a derivative of a term without the variable (0, but only where
    the term is defined), a factor with a point times a sum that may be empty, an empty
    addition, binomials, factorials and derivatives of powers of forms that are not
    integer-valued, a definition under a substitution, an undeclared atom in a nonnegativity
    certificate, a carried name with a reserved character, a zero piece fixing two variables
    of a map's cover, instances that skip the kernel's own checks, and a definition marker."""
    from casteljau.kernel.terms import to_json

    def q(a):
        return ("num", Fraction(a))

    N, T, X, Y = ("sym", "n"), ("sym", "t"), ("sym", "x"), ("sym", "y")
    b0 = ("pt", "b", (q(0),))
    real_t = (("t", ("real",)),)
    # d/dt (t + 1/(n-2)) = 1 for n >= 0: undefined at n = 2
    st = Statement(("diff", ("add", (T, ("pow", ("add", (N, q(-2))), q(-1)))), "t", 1), q(1),
                   ("n",), (N,), real_t)
    assert general(st).level != GENERAL
    # sum_{j<n} b_j (b_0 + 1/n) n = sum_{j<n} b_j (n b_0 + 1): undefined at n = 0
    J = ("sym", "j")
    bj, nm1 = ("pt", "b", (J,)), ("add", (N, q(-1)))
    st = Statement(("mul", (("sum", bj, "j", q(0), nm1), ("add", (b0, ("pow", N, q(-1)))), N)),
                   ("sum", ("mul", (bj, ("add", (("mul", (N, b0)), q(1))))), "j", q(0), nm1),
                   ("n",), (N,))
    assert general(st).level != GENERAL
    # add() (n - 2)^-1 = 0: the empty sum is 0, the factor still undefined at n = 2
    st = Statement(("mul", (("add", ()), ("pow", ("add", (N, q(-2))), q(-1)))), q(0), ("n",), (N,))
    assert general(st).level != GENERAL
    assert check(st, {"kind": "cover", "trees": {"": ["leaf"]}}).level != GENERAL
    # d^2/dt^2 t^(n/2) = 0 for 0 <= n <= 2 (sqrt t at n = 1); binom(5, -n/2 - 1) = 0 (n = 1)
    half = ("mul", (q(Fraction(1, 2)), N))
    box = (N, ("add", (q(2), ("mul", (q(-1), N)))))
    st = Statement(("diff", ("pow", T, half), "t", 2), q(0), ("n",), box,
                   (("t", ("interval", Fraction(1), Fraction(2))),))
    assert check(st, {"kind": "cover", "trees": {"": ["leaf"]}}).level != GENERAL
    st = Statement(("binom", q(5), ("add", (("mul", (q(-1), half)), q(-1)))), q(0), ("n",), (N,))
    assert check(st, {"kind": "cover", "trees": {"": ["leaf"]}}).level != GENERAL
    # with L := t^2, (L)|_{t=0} = t^2 (it is 0)
    st = Statement(("at", ("sym", "L"), "t", q(0)), ("pow", T, q(2)), (), (), real_t,
                   lets=(("L", ("pow", T, q(2))),))
    assert check(st, {"kind": "exact"}).level == REFUTED
    # x b[0] >= 0 on [0, 1] (false for b[0] = -1): a control point is no declared variable
    cert = {"kind": "nonneg", "box": ["x"], "terms": [to_json(("mul", (X, b0)))]}
    assert check(None, cert).level != GENERAL
    # u = y - (1 - x) f into u >= 0 with f named "y~s" (the kernel's own variable of the map)
    u = ("add", (Y, ("mul", (q(-1), ("add", (q(1), ("mul", (q(-1), X)))), ("sym", "y~s")))))
    maps = {"kind": "maps", "region": {"simplex": ["x", "y"]},
            "target": {"vars": ["u"], "constraints": [to_json(("sym", "u"))]},
            "pieces": [{"value": [to_json(u)], "free": ["y~s"]}], "cover": True}
    assert check(None, maps).level != GENERAL
    # {x != 0} and {x = 0, y = 0} do not cover [0, 1]^2 (the point (0, 1/2))
    pieces = [{"nonzero": to_json(X), "value": [to_json(X)]},
              {"zero": {"x": to_json(q(0)), "y": to_json(q(0))}, "value": [to_json(q(0))]},
              {"nonzero": to_json(X), "value": [to_json(X)]}]
    cover = {"kind": "maps", "region": {"box": ["x", "y"]}, "pieces": pieces, "cover": True,
             "target": {"vars": ["u"], "constraints": [to_json(("sym", "u"))]}}
    assert check(None, cover).level != GENERAL
    # instances: a "negated" part under a relation, a part with a reserved name
    rel = Statement(X, q(1), (), (), (("x", ("real",)),), (), (("add", (X, q(-1))),))
    odd = Statement(b0, ("sym", "b[0]"), (), (), (("b[0]", ("real",)),))
    for part in ({"at": {}, "statement": rel.to_json(), "negated": True},
                 {"at": {}, "statement": odd.to_json()}):
        assert check(None, {"kind": "instances", "range": "r", "parts": [part]}).level == NONE
    # "b[0] == 1" is no definition: an affine certificate proves what it carries
    marker = Statement(("pt", "b", (q(0),)), q(1))
    aff = {"kind": "affine", "max_n": 0, "net": [{"at": {}, "points": [["b", [0]]]}]}
    assert check(marker, aff).level == NONE


def test_forgeries_of_a_fourth_review_are_rejected():
    """A fourth review, around this round's fixes: a hypothesis on a free variable applied to
    the same name bound by a value at a point, a pole of the body elsewhere in the variable's
    domain (no refutation), an integrand's divisor checked on [a, b] (not on a declared domain,
    nor as an unconstrained atom), and a one-point interval that hypotheses leave empty."""

    def q(a):
        return ("num", Fraction(a))

    T, X, S_ = ("sym", "t"), ("sym", "x"), ("sym", "s")
    tt = ("mul", (T, ("pow", T, q(-1))))
    # (t/t)|_{t=0} = 1 with t != 0 assumed for the free t: 0/0 at the point all the same
    st = Statement(("at", tt, "t", q(0)), q(1), (), (), (("t", I01),), (T,))
    assert check(st, {"kind": "exact"}).level == REFUTED
    # (1/x)|_{x=s} = 1/s, x in [0, 1], s in [1/2, 1]: true (the pole at x = 0 is not at s)
    inv = ("pow", X, q(-1))
    st = Statement(("at", inv, "x", S_), ("pow", S_, q(-1)), (), (),
                   (("s", ("interval", Fraction(1, 2), Fraction(1))), ("x", I01)))
    assert check(st, {"kind": "exact"}).level == GENERAL
    st = Statement(("at", ("diff", inv, "x", 1), "x", S_),
                   ("mul", (q(-1), ("pow", S_, q(-2)))), (), (),
                   (("s", ("interval", Fraction(1, 2), Fraction(1))), ("x", I01)))
    assert check(st, {"kind": "exact"}).level != REFUTED
    # int_0^1 (x^2 - 4)/(x - 2) dx = 5/2: true, x - 2 is nonzero on [0, 1]
    xm2 = ("add", (X, q(-2)))
    f = ("mul", (("add", (("pow", X, q(2)), q(-4))), ("pow", xm2, q(-1))))
    for reals in ((), (("x", ("interval", Fraction(0), Fraction(3))),)):
        st = Statement(("int", f, "x", q(0), q(1)), q(Fraction(5, 2)), (), (), reals)
        assert check(st, {"kind": "exact"}).level == GENERAL, reals
    # t/t = 1 on [0, 0] with t != 0: nothing is claimed, nothing is proved
    st = Statement(tt, q(1), (), (), (("t", ("interval", Fraction(0), Fraction(0))),), (T,))
    assert check(st, {"kind": "exact"}).level == NONE


def test_forgeries_of_a_fifth_review_are_rejected():
    """A fifth review: the exponents of a Beta integral's written powers are each checked (not
    only their sum), an exponent is integral before an outer power multiplies it, and a domain
    with no point is refused without index symbols too.  The honest forms are still proved
    (an ideal certificate under a relation with a zero on the domain among them)."""

    def q(a):
        return ("num", Fraction(a))

    N, X = ("sym", "n"), ("sym", "x")
    leaf = {"kind": "cover", "trees": {"": ["leaf"]}}
    # int_0^1 x^(n-1) x dx = 1/(n+1): x^(-1) at x = 0 for n = 0, though x^(n-1) x is x^n
    lhs = ("int", ("mul", (("pow", X, ("add", (N, q(-1)))), X)), "x", q(0), q(1))
    st = Statement(lhs, ("pow", ("add", (N, q(1))), q(-1)), ("n",), (N,))
    assert check(st, leaf).level != GENERAL
    assert kb.general(st, 20)[1].level == REFUTED
    st1 = Statement(lhs, ("pow", ("add", (N, q(1))), q(-1)), ("n",), (("add", (N, q(-1))),))
    assert kb.general(st1, 20)[1].level == GENERAL  # for n >= 1 it is true
    i, n, x = sp.Symbol("i", integer=True), sp.Symbol("n", integer=True), sp.Symbol("x")
    beta = Statement(from_sympy(sp.Integral(x**i * (1 - x) ** (n - i), (x, 0, 1))),
                     from_sympy(sp.factorial(i) * sp.factorial(n - i) / sp.factorial(n + 1)),
                     ("n", "i"), (from_sympy(i), from_sympy(n - i)))
    assert kb.general(beta, 30)[1].level == GENERAL
    # (x^(1/2))^2 = x on [-2, -1]: no real square root there
    dom = (("x", ("interval", Fraction(-2), Fraction(-1))),)
    st = Statement(("pow", ("pow", X, q(Fraction(1, 2))), q(2)), X, ("n",), (N,), dom)
    assert check(st, leaf).level != GENERAL
    st = Statement(("pow", ("pow", X, ("mul", (q(Fraction(1, 2)), N))), q(2)), ("pow", X, N),
                   ("n",), (N,), dom)
    assert check(st, leaf).level != GENERAL
    # 0 = 1 on the constraint -1 >= 0 (no index symbols): about nothing
    assert check(Statement(q(0), q(1), (), (q(-1),)), leaf).level != GENERAL
    assert check(Statement(q(1), q(1), (), (q(1),)), leaf).level == GENERAL
    xh = ("add", (X, q(Fraction(-1, 2))))
    st = Statement(("mul", (xh, xh)), q(0), (), (), (("x", I01),), (), (xh,))
    assert check(st, {"kind": "ideal", "cofactors": [to_json(xh)]}).level == GENERAL
