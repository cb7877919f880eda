"""Sums over control points for symbolic indices: the coefficient of each point, cell by cell.

A side is distributed into pieces ``sum_{u in U} c(u) * b[g(u)]`` (nested sums flattened, bound
variables renamed apart; distribution over finite sums is exact, an empty sum contributing 0).
The map ``u -> g(u)`` must be injective with a unimodular block (the other subscripts are then
equalities), so the coefficient of ``b[k]`` is ``c(g^-1(k))`` on the image of ``U``; a summation
index with constant bounds is unrolled.  Summation indices the subscripts leave over (and those
of sums without points) are *virtual subscripts*, chosen by name: the coefficients must then
cancel at every point of the larger index set, which is sufficient.  On each cell of (parameters,
``k``) every piece is certified inside or outside its range, and the coefficients of the pieces
inside must cancel (:func:`.normal.terms_vanish`).  Pieces without points or sums are a term
identity of their own.
"""

from __future__ import annotations

from fractions import Fraction
from itertools import combinations, product

from . import polytope as P
from .normal import LeafFail, NeedSplit, _lin_term, affine, fresh, subst, terms_vanish
from .terms import Term, Unsupported, free

Piece = tuple[list[tuple[str, Term, Term]], list[Term]]


def _has(t: Term, tags: set[str]) -> bool:
    if t[0] in tags:
        return True
    if t[0] in ("num", "sym"):
        return False
    if t[0] in ("add", "mul"):
        return any(_has(a, tags) for a in t[1])
    if t[0] == "pt":
        return any(_has(a, tags) for a in t[2])
    return any(isinstance(a, tuple) and _has(a, tags) for a in t[1:])


def derive(t: Term, x: str) -> Term:
    """``d/dx t`` as a term: linearity, the product rule, ``d(b**e) = dpow(b, e, 1) db`` (0 when
    ``e = 0``), ``dB_k^m = m (B_{k-1}^{m-1} - B_k^{m-1})`` (every integer k, m), sums summand by
    summand; anything else that depends on ``x`` is :class:`Unsupported`."""
    zero = ("num", Fraction(0))
    if x not in free(t):  # 0, defined only where t is: 0 * t (a number or a symbol is defined)
        return zero if t[0] in ("num", "sym") else ("mul", (zero, t))
    tag = t[0]
    if tag == "sym":
        return ("num", Fraction(1))
    if tag == "add":
        return ("add", tuple(derive(a, x) for a in t[1]))
    if tag == "mul":
        fs = t[1]
        return ("add", tuple(("mul", (*fs[:k], derive(f, x), *fs[k + 1:])) for k, f in enumerate(fs)
                             if x in free(f)))
    if tag == "pow" and x not in free(t[2]):
        return ("mul", (("dpow", t[1], t[2], ("num", Fraction(1))), derive(t[1], x)))
    if tag == "dpow" and x not in free(t[2]) and t[3][0] == "num":
        return ("mul", (("dpow", t[1], t[2], ("num", t[3][1] + 1)), derive(t[1], x)))
    if tag == "if" and x not in free(t[1]):  # a case distinction on indices: case by case
        return ("if", t[1], derive(t[2], x), derive(t[3], x))
    if tag == "bern" and x not in free(t[1]) | free(t[2]):
        k, m, y = t[1:]
        km1 = ("add", (k, ("num", Fraction(-1))))
        mm1 = ("add", (m, ("num", Fraction(-1))))
        return ("mul", (m, ("add", (("bern", km1, mm1, y), ("mul", (("num", Fraction(-1)),
                                                                      ("bern", k, mm1, y))))),
                        derive(y, x)))
    if tag == "sum" and x not in free(t[3]) | free(t[4]) and t[2] != x:
        return ("sum", derive(t[1], x), t[2], t[3], t[4])
    if tag == "diff":
        return derive(_derived(t), x)
    raise Unsupported(f"a derivative of {tag} with respect to {x}")


def _derived(t: Term) -> Term:
    """The derivative term ``("diff", f, var, order)`` carried out (a numeric order only)."""
    if not isinstance(t[3], int):
        raise Unsupported("a derivative of symbolic order")
    inner = t[1]
    for _ in range(t[3]):
        inner = derive(inner, t[2])
    return inner


def _no_diffs(t: Term) -> Term:
    """``t`` with every derivative carried out (:func:`derive`)."""
    tag = t[0]
    if tag == "diff":
        return _no_diffs(_derived(t))
    if tag in ("add", "mul"):
        return (tag, tuple(_no_diffs(a) for a in t[1]))
    if tag in ("sum", "prod", "int"):
        return (tag, _no_diffs(t[1]), *t[2:])
    if tag == "if":
        return (tag, t[1], _no_diffs(t[2]), _no_diffs(t[3]))
    if tag == "at":
        return subst(_no_diffs(t[1]), {t[2]: t[3]})
    if tag == "pow":
        return (tag, _no_diffs(t[1]), t[2])
    return t


def _beta(fs: list[Term], t: Term) -> list[Term]:
    """The factors of one piece of ``int_0^1 ... dx`` with the integral carried out: the
    factors without ``x`` stay, and ``x^a (1-x)^b B_k1^m1(x) ...`` (``a``, ``b`` and the
    indices free of ``x``) becomes the Beta integral ``("ibern", a, b, k1, m1, ...)``; a written
    exponent that is not a number ``>= 0`` brings the factor ``e!/e!``, defined where ``e >= 0``."""
    x = t[2]
    if t[3] != ("num", Fraction(0)) or t[4] != ("num", Fraction(1)):
        raise Unsupported("an integral with symbolic bounds or not over [0, 1]")
    one_minus = {("add", (("num", Fraction(1)), ("mul", (("num", Fraction(-1)), ("sym", x))))),
                 ("add", (("mul", (("num", Fraction(-1)), ("sym", x))), ("num", Fraction(1))))}
    zero, one = ("num", Fraction(0)), ("num", Fraction(1))
    a = b = zero
    berns: list[Term] = []
    rest = []
    for f in fs:
        if x not in free(f):
            rest.append(f)
            continue
        base, e = (f[1], f[2]) if f[0] == "pow" else (f, one)
        if x in free(e):
            raise Unsupported("an exponent that depends on the integration variable")
        if base in one_minus or base == ("sym", x):
            if not (e[0] == "num" and e[1].denominator == 1 and e[1] >= 0):
                # each written power needs its own exponent >= 0 (x^(n-1) x is undefined at
                # x = 0 for n = 0, though the sum n is not): e!/e! is 1 just where e >= 0
                rest += [("fact", e), ("pow", ("fact", e), ("num", Fraction(-1)))]
            if base == ("sym", x):
                a = ("add", (a, e))
            else:
                b = ("add", (b, e))
        elif base[0] == "bern" and e[0] == "num" and e[1].denominator == 1 and 1 <= e[1] <= 4 \
                and base[3] == ("sym", x) and x not in free(base[1]) | free(base[2]):
            berns += [base[1], base[2]] * int(e[1])
        else:
            raise Unsupported("an integrand other than x^a (1-x)^b B_k^m(x) ... times constants")
    return [*rest, ("ibern", a, b, *berns)]


def pieces(t: Term) -> list[Piece]:
    tag = t[0]
    if tag == "diff":
        return pieces(_derived(t))
    if tag == "add":  # the empty sum is 0
        return [p for a in t[1] for p in pieces(a)] if t[1] else [([], [("num", Fraction(0))])]
    if tag == "mul":
        out: list[Piece] = [([], [])]
        for a in t[1]:
            out = [(u1 + u2, f1 + f2) for (u1, f1), (u2, f2) in product(out, pieces(a))]
        if len(t[1]) > 1 and any(_has(a, {"sum"}) for a in t[1]):
            # a factor times a sum that may be empty is still defined only where the factor is
            # (0 times undefined is undefined): each factor's pieces times 0, checked on every
            # cell where the factor's own ranges are not empty (points and numbers need none)
            for a in t[1]:
                out += [(u, [("num", Fraction(0)), *fs]) for u, fs in pieces(a)
                        if any(f[0] not in ("pt", "num") for f in fs)]
        return out
    if tag == "pow" and t[2][0] == "num" and t[2][1].denominator == 1 and 1 <= t[2][1] <= 12 \
            and _has(t[1], {"add", "sum"}):
        return pieces(("mul", (t[1],) * int(t[2][1])))
    if tag == "sum":
        v = fresh(t[2])
        body = subst(t[1], {t[2]: ("sym", v)})
        return [([(v, t[3], t[4]), *u], f) for u, f in pieces(body)]
    if tag == "int":
        return [(u, _beta(fs, t)) for u, fs in pieces(t[1])]
    if tag == "at":  # differentiate first, then substitute
        return pieces(subst(_no_diffs(t[1]), {t[2]: t[3]}))
    if _has(t, {"sum", "pt"}) and tag != "pt":
        raise Unsupported(f"a sum or point inside {tag}")
    return [([], [t])]


def _rank(M: list[list[Fraction]]) -> int:
    """The rank of a rational matrix (Gaussian elimination)."""
    rows = [list(r) for r in M]
    rank = 0
    for c in range(len(rows[0]) if rows else 0):
        p = next((r for r in range(rank, len(rows)) if rows[r][c] != 0), None)
        if p is None:
            continue
        rows[rank], rows[p] = rows[p], rows[rank]
        for r in range(len(rows)):
            if r != rank and rows[r][c] != 0:
                f = rows[r][c] / rows[rank][c]
                rows[r] = [a - f * b for a, b in zip(rows[r], rows[rank], strict=True)]
        rank += 1
    return rank


def _integral(f: P.Lin) -> bool:
    return all(c.denominator == 1 for c in f[0].values()) and f[1].denominator == 1


def _inverse(M: list[list[Fraction]]) -> list[list[Fraction]] | None:
    d = len(M)
    A = [[Fraction(x) for x in row] + [Fraction(int(i == j)) for j in range(d)] for i, row in enumerate(M)]
    det = Fraction(1)
    for c in range(d):
        piv = next((r for r in range(c, d) if A[r][c]), None)
        if piv is None:
            return None
        if piv != c:
            A[c], A[piv] = A[piv], A[c]
            det = -det
        det *= A[c][c]
        inv = 1 / A[c][c]
        A[c] = [x * inv for x in A[c]]
        for r in range(d):
            if r != c and A[r][c]:
                k = A[r][c]
                A[r] = [x - k * y for x, y in zip(A[r], A[c], strict=True)]
    if abs(det) != 1:
        return None
    return [row[d:] for row in A]


class Blocks:
    """Coefficient blocks of ``lhs - rhs`` per point family, and the point-free terms."""

    def __init__(self, lhs: Term, rhs: Term, params: tuple[str, ...],
                 virtual: dict[int, list[str]] | None = None) -> None:
        self.params = params
        self.families: dict[str, list[tuple[Term, list[P.Lin]]]] = {}
        self.keys: dict[str, tuple[str, ...]] = {}  #: a family's cell variables (its subscripts)
        self.free_terms: list[Term] = []
        #: piece number -> (its summation indices by name, how many are virtual): the choices
        self.open: dict[int, tuple[list[str], int]] = {}
        self.virtual = virtual or {}
        k = 0
        for sign, side in ((1, lhs), (-1, rhs)):
            for u, fs in pieces(side):
                self._add(u, fs if sign > 0 else [("num", Fraction(-1)), *fs], k)
                k += 1

    def _add(self, u: list[tuple[str, Term, Term]], fs: list[Term], piece: int = -1) -> None:
        pts = [f for f in fs if f[0] == "pt"]
        rest = [f for f in fs if f[0] != "pt"]
        if any(_has(f, {"pt", "sum"}) for f in rest):
            raise Unsupported("a point or sum inside another factor")
        uvars = [v for v, _, _ in u]
        ints = frozenset(self.params) | frozenset(uvars)
        cons: list[P.Lin] = []
        for v, lo, hi in u:
            try:
                lo_f, hi_f = affine(lo, ints), affine(hi, ints)
            except LeafFail as exc:
                raise Unsupported(f"a summation bound that is not affine: {exc}") from exc
            if not (_integral(lo_f) and _integral(hi_f)):
                raise Unsupported("a summation bound with non-integer coefficients")
            cons += [P.add(P.lin({v: 1}), P.scale(lo_f, -1)), P.add(hi_f, P.lin({v: -1}))]
        if not pts:
            if not u:
                self.free_terms.append(("mul", tuple(rest)))
                return
            mark = len(self.free_terms)
            try:
                self._unroll(u, rest)
                return
            except Unsupported:  # symbolic bounds: the summation indices are the subscripts
                del self.free_terms[mark:]
            tags = sorted(v.split("~")[0] for v in uvars)
            if len(set(tags)) < len(tags):
                raise Unsupported("a sum without points and with symbolic bounds (no method here)")
            g = [P.lin({v: 1}) for v in sorted(uvars, key=lambda v: v.split("~")[0])]
            fam, ks, d = repr(("sum", tuple(tags))), [f"~#v:{t}" for t in tags], len(g)
        else:
            # a product of points is one family of monomials, its subscripts side by side (the
            # coefficient of each monomial then cancels: sufficient whether or not they are
            # independent)
            pts = sorted(pts, key=lambda f: (str(f[1]), repr(f[2])))
            base, subs = "*".join(str(f[1]) for f in pts), tuple(x for f in pts for x in f[2])
            try:
                g = [affine(s, ints) for s in subs]
            except LeafFail as exc:
                raise Unsupported(f"a subscript that is not affine: {exc}") from exc
            if not all(_integral(gj) for gj in g):
                raise Unsupported("a subscript with non-integer coefficients")
            d = len(g)
            fam = repr(("pt", str(base), d))
            ks = [f"{base}#{j}" for j in range(d)]
            M0 = [[gj[0].get(v, Fraction(0)) for v in uvars] for gj in g]
            rank = _rank(M0)
            if len(uvars) > rank:  # a summation index with constant bounds is unrolled, one by one
                for k, (v, lo, hi) in enumerate(u):
                    try:
                        a, b = affine(lo, ints), affine(hi, ints)
                    except LeafFail as exc:
                        raise Unsupported(f"a summation bound that is not affine: {exc}") from exc
                    if not a[0] and not b[0] and b[1] - a[1] < 64:
                        for val in range(int(a[1]), int(b[1]) + 1):
                            m = {v: ("num", Fraction(val))}
                            self._add([(w, subst(x, m), subst(y, m)) for w, x, y in u[:k] + u[k + 1:]],
                                      [subst(f, m) for f in fs], piece)
                        return
                # otherwise the extra summation indices are kept as virtual subscripts, in the
                # order the certificate names them (by default the largest names): with the map
                # (indices -> subscripts, virtual) unimodular on every piece, the coefficients
                # cancelling at every point of the larger index set is sufficient, whichever
                # indices each piece makes virtual (the sum over them is then 0 too)
                count = len(uvars) - rank
                self.open[piece] = (sorted({v.split("~")[0] for v in uvars}), count)
                g = g + self._virtual(u, g, count, self.virtual.get(piece), ints)
                fam = repr(("pt", str(base), d, count))
                ks = ks + [f"{base}#v{q}" for q in range(count)]
                d = len(g)
        if set(ks) & (ints | free(("mul", tuple(rest)))):
            raise Unsupported("a subscript name that is also a symbol of the statement")
        self.keys[fam] = tuple(ks)
        M = [[gj[0].get(v, Fraction(0)) for v in uvars] for gj in g]
        if any(x.denominator != 1 for row in M for x in row):
            raise Unsupported("a subscript with non-integer coefficients")
        if uvars:
            # the summation indices from len(uvars) of the subscripts (a unimodular block); the
            # other subscripts are then determined: equalities of the family's cell
            rows = next((r for r in combinations(range(d), len(uvars))
                         if _inverse([M[j] for j in r]) is not None), None)
            if rows is None:
                raise Unsupported("the subscripts are not a unimodular map of the summation indices")
            inv = _inverse([M[j] for j in rows])
            rest_g = [({v: c for v, c in gj[0].items() if v not in uvars}, gj[1]) for gj in g]
            sol = {}
            for i, v in enumerate(uvars):
                f = P.lin()
                for jj, j in enumerate(rows):
                    f = P.add(f, P.add(P.lin({ks[j]: 1}), P.scale(rest_g[j], -1)), inv[i][jj])
                sol[v] = f
            coeff = subst(("mul", tuple(rest)), {v: _lin_term(f) for v, f in sol.items()})
            cons = [self._subst_lin(c, sol) for c in cons]
            for j in set(range(d)) - set(rows):
                h = P.add(P.lin({ks[j]: 1}), P.scale(self._subst_lin(g[j], sol), -1))
                cons += [h, P.scale(h, -1)]
        else:
            coeff = ("mul", tuple(rest))
            for j in range(d):
                h = P.add(P.lin({ks[j]: 1}), P.scale(g[j], -1))
                cons += [h, P.scale(h, -1)]
        self.families.setdefault(fam, []).append((coeff, cons))

    @staticmethod
    def _virtual(u: list[tuple[str, Term, Term]], g: list[P.Lin], count: int,
                 names: list[str] | None, ints: frozenset[str]) -> list[P.Lin]:
        """``count`` virtual subscripts left over by a unimodular block of the subscripts: the
        summation indices ``names`` gives (by name, in order; ``-v`` is ``v`` reflected in its
        range, ``lo + hi - v``), else the largest names.  The map is checked unimodular later."""
        uvars = [v for v, _, _ in u]
        by = {v.split("~")[0]: (v, lo, hi) for v, lo, hi in u}
        if names is not None:
            if len(names) != count or len({x.lstrip("-") for x in names}) != count or not \
                    {x.lstrip("-") for x in names} <= set(by):
                raise Unsupported(f"bad virtual subscripts {names}")
            options = [names]
        else:
            named = sorted(by, reverse=True)
            options = [list(c) for c in combinations(named, count)]
        for virt in options:
            used = {by[x.lstrip("-")][0] for x in virt}
            solved = [v for v in uvars if v not in used]
            M = [[gj[0].get(v, Fraction(0)) for v in solved] for gj in g]
            if any(_inverse([M[j] for j in r]) is not None for r in combinations(range(len(g)),
                                                                                 len(solved))):
                out = []
                for x in virt:
                    v, lo, hi = by[x.lstrip("-")]
                    try:
                        form = P.add(P.add(affine(lo, ints), affine(hi, ints)), P.lin({v: -1})) \
                            if x.startswith("-") else P.lin({v: 1})
                    except LeafFail as exc:
                        raise Unsupported("a reflected index with a bound that is not affine") from exc
                    out.append(form)
                return out
        raise Unsupported("more summation indices than subscripts (no unimodular block)")

    @staticmethod
    def _subst_lin(c: P.Lin, sol: dict[str, P.Lin]) -> P.Lin:
        for v, f in sol.items():
            c = P.subs(c, v, f)
        return c

    def _unroll(self, u: list[tuple[str, Term, Term]], rest: list[Term]) -> None:
        v, lo, hi = u[0]
        if lo[0] != "num" or hi[0] != "num":
            raise Unsupported("a sum without points and with symbolic bounds (no method here)")
        for k in range(int(lo[1]), int(hi[1]) + 1):
            m = {v: ("num", Fraction(k))}
            u2 = [(w, subst(a, m), subst(b, m)) for w, a, b in u[1:]]
            r2 = [subst(f, m) for f in rest]
            if u2:
                self._unroll(u2, r2)
            else:
                self.free_terms.append(("mul", tuple(r2)))

    def family_cell(self, fam: str, base: P.Cell) -> P.Cell:
        return P.Cell(base.variables + self.keys[fam], base.ineqs)

    def leaf(self, fam: str, cell: P.Cell, reals: dict, hyps: tuple = ()) -> str:
        active = []
        for coeff, cons in self.families[fam]:
            state = "in"
            for c in cons:
                if cell.implies(c):
                    continue
                if cell.implies(P.add(P.scale(c, -1), P.lin(const=-1))):
                    state = "out"
                    break
                if not c[0]:
                    raise LeafFail("a constant range condition")
                raise NeedSplit(c, "a summation range boundary")
            if state == "in":
                active.append(coeff)
        if not active:
            return "no point of this family here"
        return terms_vanish(active, cell, reals, hyps)
