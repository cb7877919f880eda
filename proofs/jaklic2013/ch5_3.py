"""jaklic2013 §5.3: the triangular blossom."""

from __future__ import annotations

import random

import mpmath
import sympy as sp

from casteljau.model.claim import Claim, Kind, Verdict
from casteljau.model.outcome import NumericOutcome
from casteljau.numeric import triangular as tr
from casteljau.strategies.numcheck import tolerance
from casteljau.strategies.per_degree import PerDegree
from casteljau.strategies.triangular import (
    Witness,
    keys,
    sbez,
    sblossom,
    slevels,
    snet,
)

from .ch5_common import NAT, S53, U3, UNIT, check_all, eq, fr, mp, nbary, nbern_sum, nnet, sym
from .common import KEY, claim, u, v, w

# == 5.3 the triangular blossom =============================================================


def argsyms(count: int, name: str = "x") -> list[tuple[sp.Symbol, ...]]:
    return [tuple(sp.symbols(f"{name}{q}_1:4", real=True)) for q in range(count)]


def _b_sym(deg: int) -> list:
    net, X = snet(deg), argsyms(deg)
    base = sblossom(net, X)
    out = []
    for q in range(deg - 1):
        Y = list(X)
        Y[q], Y[q + 1] = Y[q + 1], Y[q]
        out.append((base, sblossom(net, Y)))
    return out


alpha = sp.Symbol("alpha", real=True)


def _b_aff_blossom(deg: int) -> list:
    net, X = snet(deg), argsyms(deg)
    Y = argsyms(1, "y")[0]
    out = []
    for q in range(deg):
        mix = list(X)
        mix[q] = tuple(alpha * x + (1 - alpha) * y for x, y in zip(X[q], Y, strict=True))
        other = list(X)
        other[q] = Y
        out.append(
            (sblossom(net, mix), sp.expand(alpha * sblossom(net, X) + (1 - alpha) * sblossom(net, other)))
        )
    return out


def _n_sym(rng: random.Random) -> list:
    deg = rng.randint(1, 6)
    net = nnet(rng, deg)
    X = [nbary(rng, rng.choice([0, 1])) for _ in range(deg)]
    Y = list(X)
    rng.shuffle(Y)
    return [(tr.tri_blossom(net, X), tr.tri_blossom(net, Y))]


def _n_aff_blossom(rng: random.Random) -> list:
    deg = rng.randint(1, 6)
    net = nnet(rng, deg)
    X = [nbary(rng) for _ in range(deg)]
    Y = nbary(rng)
    a = fr(rng)
    q = rng.randrange(deg)
    mix, other = list(X), list(X)
    mix[q] = tuple(a * x + (1 - a) * y for x, y in zip(X[q], Y, strict=True))
    other[q] = Y
    lhs = tr.tri_blossom(net, mix)
    rhs = tuple(
        mp(a) * x + (1 - mp(a)) * y
        for x, y in zip(tr.tri_blossom(net, X), tr.tri_blossom(net, other), strict=True)
    )
    return [(lhs, rhs)]


def _n_diag(rng: random.Random) -> list:
    deg = rng.randint(0, 6)
    net, uu = nnet(rng, deg), nbary(rng)
    return [(tr.tri_blossom(net, [uu] * deg), nbern_sum(net, uu))]


def _ek(key: tuple) -> list:
    return [UNIT[0]] * key[0] + [UNIT[1]] * key[1] + [UNIT[2]] * key[2]


def _b_thm16(deg: int) -> list:
    net = snet(deg)
    return [(sblossom(net, _ek(key)), net[key]) for key in keys(deg)]


def _n_thm16(rng: random.Random) -> list:
    deg = rng.randint(0, 6)
    net = nnet(rng, deg)
    return [(tr.tri_blossom(net, _ek(key)), tuple(mp(c) for c in net[key])) for key in net]


def _b_thm16_step(deg: int) -> list:
    if deg == 0:
        return []
    net = snet(deg)
    lev = slevels(net, [UNIT[0]])[1]
    return [(lev[(a, c, k_)], net[(a + 1, c, k_)]) for a, c, k_ in keys(deg - 1)]


def _n_thm16_step(rng: random.Random) -> list:
    deg = rng.randint(1, 6)
    net = nnet(rng, deg)
    lev = tr.tri_casteljau(net, UNIT[0], all_levels=True)[1]
    return [
        (lev[(a, c, k_)], tuple(mp(x) for x in net[(a + 1, c, k_)])) for a, c, k_ in tr.multi_indices(deg - 1)
    ]


def _b_56c(deg: int) -> list:
    net = snet(deg)
    out = []
    for rr in range(deg + 1):
        lev = slevels(net, [U3] * rr)[rr]
        for key in keys(deg - rr):
            out.append((lev[key], sblossom(net, [U3] * rr + _ek(key))))
    return out


def _n_56c(rng: random.Random) -> list:
    deg = rng.randint(0, 5)
    net = nnet(rng, deg)
    uu = nbary(rng)
    levels = tr.tri_casteljau(net, uu, all_levels=True)
    return [
        (levels[rr][key], tr.tri_blossom(net, [uu] * rr + _ek(key)))
        for rr in range(deg + 1)
        for key in tr.multi_indices(deg - rr)
    ]


def _eq56_witness() -> tuple[bool, dict]:
    # n = 1, r = 0, i = (1, 0, 0): the printed right side b[e1^<1>, e2^<1>] has 2 arguments
    return False, {
        "n": 1,
        "r": 0,
        "i": "(1, 0, 0)",
        "lhs": "b_100",
        "rhs": "b[e1, e2]: 2 arguments for a degree-1 blossom (undefined); for i != j the "
        "printed argument count r + 2i + k = n + i - j is never n",
    }


def _n_eq56(digits: int, seed: int) -> NumericOutcome:
    rng = random.Random(seed)
    bad = []
    with mpmath.workdps(digits):
        for _ in range(10):
            deg = rng.randint(1, 5)
            net = nnet(rng, deg)
            for rr in range(deg + 1):
                for a, c, k_ in tr.multi_indices(deg - rr):
                    args = [nbary(rng)] * rr + [UNIT[0]] * a + [UNIT[1]] * a + [UNIT[2]] * k_
                    try:
                        tr.tri_blossom(net, args)
                    except ValueError as exc:
                        bad.append(f"n={deg}, r={rr}, i=({a},{c},{k_}): {exc}")
    return NumericOutcome(
        ok=not bad,
        digits=digits,
        max_error=mpmath.mpf(len(bad)),
        points=10,
        tolerance=tolerance(digits),
        method="mpmath (printed argument list)",
        worst={"malformed": bad[:3]} if bad else None,
    )


F9 = argsyms(3, "f")


def _b_57(deg: int) -> list:
    net = snet(deg)
    c = {key: sblossom(net, [F9[0]] * key[0] + [F9[1]] * key[1] + [F9[2]] * key[2]) for key in keys(deg)}
    img = tuple(u * F9[0][q] + v * F9[1][q] + w * F9[2][q] for q in range(3))
    return [(sbez(c, U3), sbez(net, img))]


def _n_57(rng: random.Random) -> list:
    deg = rng.randint(0, 5)
    net = nnet(rng, deg)
    fs = [nbary(rng) for _ in range(3)]
    c = tr.change_domain(net, *fs)
    up = nbary(rng)
    img = tuple(sum(up[m] * fs[m][q] for m in range(3)) for q in range(3))
    return [(tr.tri_bezier(c, up), tr.tri_bezier(net, img))]


CLAIMS: list[Claim] = [
    claim(label="tri/blossom/symmetric", title="The triangular blossom is symmetric in its arguments",
          section=S53, printed="§5.3", where="simetrična funkcija svojih parametrov",
          statement=eq(
                        sym(r"\mathbf{b}[\mathbf{u}_1,\ldots,\mathbf{u}_n]"),
                        sym(r"\mathbf{b}[\mathbf{u}_{\pi(1)},\ldots,\mathbf{u}_{\pi(n)}]"),
                    ), symbols=dict(NAT),
          strategy=PerDegree(
                       _b_sym,
                       "adjacent transpositions (they generate the symmetric group), symbolic arguments",
                       check_all(_n_sym),
                       hi=4,
                   ), expect=Verdict.PROVED_FIXED),
    claim(label="tri/blossom/multiaffine", title="The triangular blossom is affine in each argument",
          section=S53, printed="§5.3", where="afina glede na vse parametre",
          statement=eq(
                        sym(r"\mathbf{b}[\alpha\mathbf{x}+(1-\alpha)\mathbf{y},\ldots]"),
                        sym(r"\alpha\mathbf{b}[\mathbf{x},\ldots]+(1-\alpha)\mathbf{b}[\mathbf{y},\ldots]"),
                    ), symbols=dict(NAT),
          strategy=PerDegree(
                       _b_aff_blossom, "every argument position, symbolic arguments",
                             check_all(_n_aff_blossom), hi=4
                   ), expect=Verdict.PROVED_FIXED),
    claim(label="tri/blossom/diagonal", title="Diagonal property b(u) = b[u^<n>]", section=S53,
          printed="§5.3", where=r"b(u) = b[u^<n>]",
          statement=eq(sym(r"\mathbf{b}(\mathbf{u})"), sym(r"\mathbf{b}[\mathbf{u}^{\langle n\rangle}]")),
          symbols=dict(NAT),
          strategy=PerDegree(
                       lambda deg: [(sblossom(snet(deg), [U3] * deg), sbez(snet(deg), U3))],
                       "blossom with n equal symbolic arguments against the Bernstein sum",
                       check_all(_n_diag),
                   ), expect=Verdict.PROVED_FIXED, uses=(f"{KEY}:eq5.11",)),
    claim(label="thm16", title="Izrek 16 (5.5): b_i = b[e1^<i>, e2^<j>, e3^<k>]", section=S53,
          printed="Izrek 16, (5.5)", where="control points as blossom values", kind=Kind.IDENTITY,
          statement=eq(
                        sym(r"\mathbf{b}_{\mathbf{i}}"),
                        sym(
                            r"\mathbf{b}[\mathbf{e}_1^{\langle i\rangle},\mathbf{e}_2^"
                            r"{\langle j\rangle},\mathbf{e}_3^{\langle k\rangle}]"
                        ),
                    ), symbols=dict(NAT),
          strategy=PerDegree(_b_thm16, "every multi-index", check_all(_n_thm16)), expect=Verdict.PROVED_FIXED,
          uses=(f"{KEY}:thm16/step1",),
          note="For each fixed n (n <= max_n, capped at 6): no general proof (the blossom with "
               "symbolic n arguments is not a closed sum here)."),
    claim(label="thm16/step1",
          title="Proof of Izrek 16: one step with e1 gives b^1_i(e1) = b_{i+1,j,k}, |i| = n-1", section=S53,
          printed="proof of Izrek 16", where="first display",
          statement=eq(sym(r"\mathbf{b}^1_{\mathbf{i}}(\mathbf{e}_1)"), sym(r"\mathbf{b}_{i+1,j,k}")),
          symbols=dict(NAT), strategy=PerDegree(_b_thm16_step, "level 1 at e1", check_all(_n_thm16_step)),
          expect=Verdict.PROVED_FIXED,
          note="The text adds: the result is the degree n-1 net without the points b_{0,j,k}; "
               "repeating with e2, e3 gives Izrek 16."),
    claim(label="eq5.6",
          title="AS PRINTED: (5.6) b_i^r(u) = b[u^<r>, e1^<i>, e2^<i>, e3^<k>], i + j + k = n - r",
          section=S53, printed="(5.6)", where="intermediate points as blossom values",
          statement=eq(
                        sym(r"\mathbf{b}^r_{\mathbf{i}}(\mathbf{u})"),
                        sym(
                            r"\mathbf{b}[\mathbf{u}^{\langle r\rangle},\mathbf{e}_1^{\langle "
                            r"i\rangle},\mathbf{e}_2^"
                            r"{\langle i\rangle},\mathbf{e}_3^{\langle k\rangle}]"
                        ),
                    ), symbols={},
          strategy=Witness(_eq56_witness, "n = 1, r = 0, i = (1, 0, 0)", _n_eq56, universal=True),
          expect=Verdict.REFUTED, corrected_by=f"{KEY}:eq5.6-corrected",
          note="The exponent of e2 is printed <i> (a slip for <j>): the right side then has "
               "r + 2i + k = n + i - j arguments, a blossom of degree n only when i = j."),
    claim(label="eq5.6-corrected", title="(5.6) corrected: b_i^r(u) = b[u^<r>, e1^<i>, e2^<j>, e3^<k>]",
          section=S53, printed="(5.6)", where="corrected (e2^<j>)",
          statement=eq(
                        sym(r"\mathbf{b}^r_{\mathbf{i}}(\mathbf{u})"),
                        sym(
                            r"\mathbf{b}[\mathbf{u}^{\langle r\rangle},\mathbf{e}_1^{\langle "
                            r"i\rangle},\mathbf{e}_2^"
                            r"{\langle j\rangle},\mathbf{e}_3^{\langle k\rangle}]"
                        ),
                    ), symbols=dict(NAT),
          strategy=PerDegree(_b_56c, "all r and |i| = n - r, symbolic u", check_all(_n_56c), hi=5),
          expect=Verdict.PROVED_FIXED, corrects=f"{KEY}:eq5.6"),
    claim(label="eq5.7",
          title="(5.7): c_i = b[f1^<i>, f2^<j>, f3^<k>] are the control points over the domain triangle "
                "f1, f2, f3",
          section=S53, printed="(5.7)", where="change of the domain triangle",
          statement=eq(
                        sym(r"\mathbf{c}_{\mathbf{i}}"),
                        sym(
                            r"\mathbf{b}[\mathbf{f}_1^{\langle i\rangle},\mathbf{f}_2^"
                            r"{\langle j\rangle},\mathbf{f}_3^{\langle k\rangle}]"
                        ),
                    ), symbols=dict(NAT),
          strategy=PerDegree(
                       _b_57,
                       "sum c_i B_i(u') = b(u'_1 f1 + u'_2 f2 + u'_3 f3), f and u' symbolic",
                       check_all(_n_57),
                       hi=3,
                   ), expect=Verdict.PROVED_FIXED),
]
