"""jaklic2013 §3.6: blossoms, Izrek 7 (3.22)-(3.25)."""

from __future__ import annotations

from typing import Any

import sympy as sp

from casteljau.model.claim import (
    Claim,
    IndexRange,
    Interval,
    Kind,
    Natural,
    Real,
    Verdict,
)
from casteljau.strategies.blossom import (
    BlossomFixed,
    blossom,
    casteljau_column,
    curve,
    num_blossom,
    pts,
)
from casteljau.strategies.core import SumIdentity
from casteljau.strategies.rational import Argued, Deduction
from casteljau.symbolic.functions import bern
from casteljau.symbolic.linear import LinearDomain

from .ch3_5 import PD_NR
from .ch3_blossom_common import (
    DEG,
    NET,
    P_,
    S36,
    a_,
    al,
    args_of,
    b_,
    casteljau_pt,
    eq,
    grid_nr,
    nbez,
    ncolumn,
    s,
    vadd,
)
from .common import b, claim, i, n, r, t

# ============================================================================================
# §3.6 blossoms: Izrek 7 (3.22), (3.23), diagonal, symmetry, (3.24), multi-affinity, (3.25)
# ============================================================================================


def _bl_syms(extra: dict | None = None) -> dict:
    return {**NET, n: Natural(1), t: Interval(0, 1), s: Interval(0, 1), **(extra or {})}


def _arg_syms(deg: int) -> list[sp.Symbol]:
    return list(sp.symbols(f"u1:{deg + 1}", real=True))


def _two_values(deg: int) -> list:
    p = pts(deg)
    return [(blossom(p, [t] * (deg - q) + [s] * q), curve(casteljau_column(p, [t] * (deg - q)), s),
             f"p = {deg - q}, q = {q}") for q in range(deg + 1)]


def _thm7(deg: int) -> list:
    p = pts(deg)
    return [(blossom(p, [0] * (deg - q) + [1] * q), p[q], f"r = {q}") for q in range(deg + 1)]


def _thm7_proof(deg: int) -> list:
    """sum_i b_i^{n-r}(0) B_i^r(1) = b[0^{n-r}, 1^r] = b_r."""
    p = pts(deg)
    out = []
    for q in range(deg + 1):
        col = casteljau_column(p, [0] * (deg - q))
        lhs = sum(col[a] * sp.binomial(q, a) * 1**a * 0 ** (q - a) for a in range(q + 1))
        out.append((lhs, blossom(p, [0] * (deg - q) + [1] * q), f"r = {q}, first equality"))
        out.append((lhs, p[q], f"r = {q}, = b_r"))
    return out


def _eq323(deg: int) -> list:
    p = pts(deg)
    out = []
    for rr in range(1, deg + 1):
        for ii in range(deg - rr + 1):
            z = deg - rr - ii
            lhs = blossom(p, [0] * z + [t] * rr + [1] * ii)
            rhs = ((1 - t) * blossom(p, [0] * (z + 1) + [t] * (rr - 1) + [1] * ii)
                   + t * blossom(p, [0] * z + [t] * (rr - 1) + [1] * (ii + 1)))
            out.append((lhs, rhs, f"r = {rr}, i = {ii}"))
    return out


def _points323(deg: int) -> list:
    p = pts(deg)
    out = []
    for rr in range(deg + 1):
        col = casteljau_column(p, [t] * rr)
        for ii in range(deg - rr + 1):
            out.append((blossom(p, [0] * (deg - rr - ii) + [t] * rr + [1] * ii), col[ii],
                        f"r = {rr}, i = {ii}"))
    return out


def _diagonal(deg: int) -> list:
    p = pts(deg)
    return [(blossom(p, [t] * deg), curve(p, t), "b[t^<n>] = b^n(t)")]


def _symmetry(deg: int) -> list:
    p, u = pts(deg), _arg_syms(deg)
    base = blossom(p, u)
    out = []
    for q in range(deg - 1):
        v = list(u)
        v[q], v[q + 1] = v[q + 1], v[q]
        out.append((blossom(p, v), base, f"swap arguments {q + 1}, {q + 2}"))
    return out


def _eq324(deg: int) -> list:
    p, u = pts(deg), _arg_syms(deg)
    rest = u[1:]
    lhs = blossom(p, [al * a_ + (1 - al) * b_] + rest)
    rhs = al * blossom(p, [a_] + rest) + (1 - al) * blossom(p, [b_] + rest)
    return [(lhs, rhs, "first argument, beta = 1 - alpha")]


def _multiaffine(deg: int) -> list:
    p, u = pts(deg), _arg_syms(deg)
    out = []
    for q in range(deg):
        def at(x: sp.Expr, q: int = q) -> sp.Expr:
            return blossom(p, u[:q] + [x] + u[q + 1:])

        out.append((at(al * a_ + (1 - al) * b_), al * at(a_) + (1 - al) * at(b_),
                    f"argument {q + 1}"))
    return out


A_, B_ = sp.symbols("a b", real=True)  # the interval [a, b] of (3.25)


def _interval_blossom(p: list, args: list) -> sp.Expr:
    return blossom(p, [(x - A_) / (B_ - A_) for x in args])


def _eq325(deg: int) -> list:
    p = pts(deg)
    out = [(sp.cancel(_interval_blossom(p, [A_] * (deg - q) + [B_] * q)), p[q], f"i = {q}")
           for q in range(deg + 1)]
    out.append((sp.cancel(_interval_blossom(p, [t] * deg)),
                sp.cancel(curve(p, (t - A_) / (B_ - A_))), "diagonal on [a, b]"))
    return out


def _bl_num(fn: Any) -> Any:
    """Numeric encoding for a blossom claim: ``fn(points, S) -> (lhs, rhs)``."""
    return lambda S: fn(P_(S), S)


def _num_thm7(p: list, S: Any) -> tuple:
    m = len(p) - 1
    return num_blossom(p, [0] * (m - S.r) + [1] * S.r), p[S.r]


def _num_thm7_proof(p: list, S: Any) -> tuple:
    m, rr = len(p) - 1, S.r
    col = ncolumn(p, 0, m - rr)
    return nbez(col, 1), p[rr]


def _num_eq323(p: list, S: Any) -> tuple:
    m, rr = len(p) - 1, max(S.r, 1)
    ii = min(S.i, m - rr)
    z = m - rr - ii
    lhs = num_blossom(p, [0] * z + [S.t] * rr + [1] * ii)
    rhs = vadd((1 - S.t, num_blossom(p, [0] * (z + 1) + [S.t] * (rr - 1) + [1] * ii)),
               (S.t, num_blossom(p, [0] * z + [S.t] * (rr - 1) + [1] * (ii + 1))))
    return lhs, rhs


def _num_points323(p: list, S: Any) -> tuple:
    m, rr = len(p) - 1, S.r
    ii = min(S.i, m - rr)
    return num_blossom(p, [0] * (m - rr - ii) + [S.t] * rr + [1] * ii), ncolumn(p, S.t, rr)[ii]


def _num_sym(p: list, S: Any) -> tuple:
    m = len(p) - 1
    u = args_of(S, m)
    return num_blossom(p, u), num_blossom(p, list(reversed(u)))


def _num_aff(p: list, S: Any, q: int = 0) -> tuple:
    m = len(p) - 1
    u = args_of(S, m)
    x, y, w = S.t, S.s + 2, S.alpha
    q = min(q, m - 1)

    def at(z: Any) -> tuple:
        return num_blossom(p, u[:q] + [z] + u[q + 1:])

    return at(w * x + (1 - w) * y), vadd((w, at(x)), (1 - w, at(y)))


def _num_325(p: list, S: Any) -> tuple:
    m = len(p) - 1
    lo, hi = S.s - 1, S.s + 2
    q = min(S.r, m)
    args = [(x - lo) / (hi - lo) for x in [lo] * (m - q) + [hi] * q]
    return num_blossom(p, args), p[q]


SYM_R = {r: IndexRange(0, n)}
SYM_RI = {r: IndexRange(0, n), i: IndexRange(0, n)}

BLOSSOM = [
    claim(label="blossom/two-values",
          title="b[x^<p>, y^<q>] = sum_m b_m^p(x) B_m^q(y) (p + q = n; the "
                "generalized de Casteljau algorithm with the p steps at x first)", section=S36,
          printed="§3.6", where="the blossom by the generalized de Casteljau algorithm (3.23)",
          kind=Kind.IDENTITY, statement=sp.Symbol("b[x^{<p>}, y^{<q>}] = sum_m b_m^p(x) B_m^q(y)"),
          latex=r"\mathbf{b}[x^{\langle p\rangle}, y^{\langle q\rangle}] = \sum_{m=0}^q "
                r"\mathbf{b}_m^p(x) B_m^q(y)", symbols=_bl_syms(SYM_R),
          strategy=Argued(Deduction(("jaklic2013:thm5",),
                                    "the first p columns of the generalized algorithm, all at x, are the "
                                    "de Casteljau columns b_m^p(x) (Izrek 5); the remaining q steps, all "
                                    "at y, are the de Casteljau algorithm of degree q on the points "
                                    "b_0^p(x), ..., b_q^p(x), whose result is sum_m b_m^p(x) B_m^q(y) "
                                    "(Izrek 5 with i = 0, r = q)"),
                          BlossomFixed(_two_values, DEG)),
          numeric=_bl_num(lambda p, S: (num_blossom(p, [S.t] * (len(p) - 1 - S.r) + [S.s] * S.r),
                                        nbez(ncolumn(p, S.t, len(p) - 1 - S.r), S.s))),
          expect=Verdict.PROVED_GENERAL, uses=("jaklic2013:thm5",),
          note="The lemma behind the blossom values with two distinct arguments (Izrek 7, "
               "(3.26), the polar); exact check by the generalized de Casteljau algorithm for "
               "n = 1..4 and every split p + q = n (symbolic x, y)."),
    claim(label="eq3.22", title="Izrek 7 (3.22): b_r = b[0^<n-r>, 1^<r>]", section=S36,
          printed="Izrek 7, (3.22)", where="Bézier points as blossom values", kind=Kind.IDENTITY,
          statement=eq(b[r], sp.Function("b")(sp.Symbol("0^{<n-r>}"), sp.Symbol("1^{<r>}"))),
          latex=r"\mathbf{b}_r = \mathbf{b}[0^{\langle n-r\rangle}, 1^{\langle r\rangle}]",
          symbols=_bl_syms(SYM_R),
          strategy=Argued(Deduction(("jaklic2013:blossom/two-values", "jaklic2013:thm7/proof"),
                                    "b[0^<n-r>, 1^<r>] = sum_i b_i^{n-r}(0) B_i^r(1) (blossom/two-values "
                                    "with x = 0, y = 1) = b_r (thm7/proof)"),
                          BlossomFixed(_thm7, DEG)), numeric=_bl_num(_num_thm7),
          expect=Verdict.PROVED_GENERAL, uses=("jaklic2013:blossom/two-values", "jaklic2013:thm7/proof"),
          note="Exact check: the blossom of a degree-n curve for n = 1..4."),
    claim(label="thm7/proof", title="proof of Izrek 7: sum_i b_i^{n-r}(0) B_i^r(1) = b[0^<n-r>,1^<r>] = b_r",
          section=S36, printed="proof of Izrek 7", where="the displayed equation", kind=Kind.IDENTITY,
          statement=eq(sp.Sum(casteljau_pt(i, n - r, 0) * bern(i, r, 1), (i, 0, r)), b[r]),
          symbols=_bl_syms(SYM_R),
          strategy=Argued(SumIdentity(sp.Sum(casteljau_pt(i, n - r, 0) * bern(i, r, 1), (i, 0, r)), b[r], (),
                                      params=(n, r), param_domain=PD_NR, grid=grid_nr()),
                          BlossomFixed(_thm7_proof, DEG)), numeric=_bl_num(_num_thm7_proof),
          expect=Verdict.PROVED_GENERAL, uses=("jaklic2013:thm7/proof-at0", "jaklic2013:thm7/proof-at1"),
          note="All n, r: B_i^r(1) leaves i = r, B_j^{n-r}(0) leaves j = 0 (zero convention); the "
               "equality with the blossom value is blossom/two-values (eq3.22)."),
    claim(label="thm7/proof-at0",
          title="at t = 0 the de Casteljau points are the control points: "
                "b_i^{n-r}(0) = b_i", section=S36, printed="proof of Izrek 7",
          where="pri t = 0 se kontrolne točke ohranjajo", kind=Kind.IDENTITY,
          statement=eq(casteljau_pt(i, n - r, 0), b[i]),
          symbols={**NET, n: Natural(0), r: IndexRange(0, n), i: IndexRange(0, r)},
          strategy=SumIdentity(casteljau_pt(i, n - r, 0), b[i], (), params=(n, r, i),
                             param_domain=LinearDomain((n, r, i), [n, r, n - r, i, r - i]),
                             grid=lambda m: [{n: a, r: q, i: e} for a in range(m + 1)
                                             for q in range(a + 1) for e in range(q + 1)]),
          numeric=lambda S: (ncolumn(P_(S), 0, S.n - S.r)[S.i], P_(S)[S.i]), expect=Verdict.PROVED_GENERAL),
    claim(label="thm7/proof-at1", title="sum_{i=0}^r b_i B_i^r(1) = b_r", section=S36,
          printed="proof of Izrek 7", where="the curve of degree r at parameter 1", kind=Kind.IDENTITY,
          statement=eq(sp.Sum(b[i] * bern(i, r, 1), (i, 0, r)), b[r]),
          symbols={**NET, n: Natural(0), r: IndexRange(0, n)},
          strategy=SumIdentity(sp.Sum(b[i] * bern(i, r, 1), (i, 0, r)), b[r], (), params=(r,)),
          numeric=lambda S: (nbez(P_(S, S.r), 1), P_(S, S.r)[S.r]), expect=Verdict.PROVED_GENERAL),
    claim(label="eq3.23", title="(3.23): the de Casteljau algorithm in blossom form", section=S36,
          printed="(3.23)",
          where="b[0^<n-r-i>, t^<r>, 1^<i>] = (1-t) b[0^<n-r-i+1>, ...] + t b[..., 1^<i+1>]",
          kind=Kind.IDENTITY, statement=sp.Symbol("(3.23)"),
          latex=r"\mathbf{b}[0^{\langle n-r-i\rangle}, t^{\langle r\rangle}, 1^{\langle i\rangle}]"
                r" = (1-t)\mathbf{b}[0^{\langle n-r-i+1\rangle}, t^{\langle r-1\rangle}, "
                r"1^{\langle i\rangle}] + t\mathbf{b}[0^{\langle n-r-i\rangle}, "
                r"t^{\langle r-1\rangle}, 1^{\langle i+1\rangle}]", symbols=_bl_syms(SYM_RI),
          strategy=BlossomFixed(_eq323, DEG), numeric=_bl_num(_num_eq323), expect=Verdict.PROVED_FIXED,
          note="Exact for n = 1..4, all r >= 1 and i <= n - r."),
    claim(label="eq3.23/points",
          title="the de Casteljau points are blossom values: "
                "b_i^r(t) = b[0^<n-r-i>, t^<r>, 1^<i>]", section=S36, printed="(3.23)",
          where="(3.7) in blossom form (the identification behind (3.23))", kind=Kind.IDENTITY,
          statement=sp.Symbol("b_i^r(t) = b[0^{n-r-i}, t^r, 1^i]"),
          latex=r"\mathbf{b}_i^r(t) = \mathbf{b}[0^{\langle n-r-i\rangle}, t^{\langle r\rangle},"
                r" 1^{\langle i\rangle}]", symbols=_bl_syms(SYM_RI), strategy=BlossomFixed(_points323, DEG),
          numeric=_bl_num(_num_points323), expect=Verdict.PROVED_FIXED,
          note="Exact for n = 1..4, all r and i <= n - r."),
    claim(label="blossom/diagonal", title="diagonal property: b[t^<n>] = b^n(t)", section=S36,
          printed="after (3.23)", where="diagonalna lastnost", kind=Kind.IDENTITY,
          statement=sp.Symbol("b[t^{<n>}] = b^n(t)"),
          latex=r"\mathbf{b}[t^{\langle n\rangle}] = \mathbf{b}^n(t)", symbols=_bl_syms(),
          strategy=Argued(Deduction(("jaklic2013:blossom/two-values", "jaklic2013:thm5"),
                                    "b[t^<n>] is blossom/two-values with p = n, q = 0: b_0^n(t) B_0^0 = "
                                    "b_0^n(t) = b^n(t) (Izrek 5 at i = 0, r = n)"),
                          BlossomFixed(_diagonal, DEG)),
          numeric=_bl_num(lambda p, S: (num_blossom(p, [S.t] * (len(p) - 1)), nbez(p, S.t))),
          expect=Verdict.PROVED_GENERAL, note="Exact check for n = 1..4."),
    claim(label="blossom/symmetry", title="the blossom is symmetric in its arguments", section=S36,
          printed="after (3.23)", where="Razcvet je simetrična funkcija svojih argumentov",
          kind=Kind.IDENTITY, statement=sp.Symbol("b[t_{pi(1)},...,t_{pi(n)}] = b[t_1,...,t_n]"),
          latex=r"\mathbf{b}[t_{\pi(1)},\dots,t_{\pi(n)}] = \mathbf{b}[t_1,\dots,t_n]", symbols=_bl_syms(),
          strategy=BlossomFixed(_symmetry, DEG), numeric=_bl_num(_num_sym), expect=Verdict.PROVED_FIXED,
          note="Exact for n = 1..4 (adjacent transpositions generate all permutations). The text "
               "derives it from Menelaus' theorem (2.11), (2.12); here it is checked directly."),
    claim(label="eq3.24", title="(3.24): the blossom is affine in its first argument", section=S36,
          printed="(3.24)", where="Za alpha + beta = 1", kind=Kind.IDENTITY, statement=sp.Symbol("(3.24)"),
          latex=r"\mathbf{b}[\alpha r + \beta s, t_2, \dots, t_n] = \alpha\mathbf{b}[r, t_2, "
                r"\dots, t_n] + \beta\mathbf{b}[s, t_2, \dots, t_n],\ \alpha+\beta=1",
          symbols=_bl_syms({sp.Symbol("alpha", real=True): Real()}), strategy=BlossomFixed(_eq324, DEG),
          numeric=_bl_num(_num_aff), expect=Verdict.PROVED_FIXED,
          note="Exact for n = 1..4 with symbolic alpha, r, s, t_2..t_n (beta = 1 - alpha)."),
    claim(label="blossom/multiaffine", title="the blossom is affine in each argument", section=S36,
          printed="after (3.24)", where="razcvet je afina preslikava v vseh svojih argumentih",
          kind=Kind.IDENTITY, statement=sp.Symbol("multi-affine"),
          latex=r"\mathbf{b}[\dots, \alpha r + \beta s, \dots] = \alpha\mathbf{b}[\dots, r, "
                r"\dots] + \beta\mathbf{b}[\dots, s, \dots]",
          symbols=_bl_syms({sp.Symbol("alpha", real=True): Real()}), strategy=BlossomFixed(_multiaffine, DEG),
          numeric=_bl_num(lambda p, S: _num_aff(p, S, q=len(p) - 1)), expect=Verdict.PROVED_FIXED,
          note="Exact for n = 1..4, each argument position."),
    claim(label="eq3.25", title="(3.25): on [a, b] the Bézier points are b_i = b[a^<n-i>, b^<i>]",
          section=S36, printed="(3.25)", where="razcvet krivulje nad intervalom [a, b]", kind=Kind.IDENTITY,
          statement=sp.Symbol("(3.25)"),
          latex=r"\mathbf{b}_i = \mathbf{b}[a^{\langle n-i\rangle}, b^{\langle i\rangle}]",
          symbols=_bl_syms(SYM_R), strategy=BlossomFixed(_eq325, DEG, (B_ - A_,)), numeric=_bl_num(_num_325),
          expect=Verdict.PROVED_FIXED,
          note="The generalized de Casteljau algorithm over [a, b] uses the local parameter "
               "(u-a)/(b-a); exact rational-function identities for n = 1..4 with symbolic a, b "
               "(and the diagonal over [a, b])."),
]


CLAIMS: list[Claim] = [*BLOSSOM]
