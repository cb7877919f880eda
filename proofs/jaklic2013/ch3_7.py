"""jaklic2013 §3.7: subdivision (3.26), extrapolation."""

from __future__ import annotations

import sympy as sp

from casteljau.model.claim import (
    Claim,
    IndexRange,
    Interval,
    Kind,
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

from .ch3_6 import _bl_num, _bl_syms
from .ch3_blossom_common import DEG, S37, c, casteljau_pt, d, eq, nbez, ncolumn, s
from .common import claim, i, j, k, n

# ============================================================================================
# §3.7 subdivision (3.26), extrapolation
# ============================================================================================


def _subdiv(deg: int) -> list:
    p = pts(deg)
    cs = [blossom(p, [0] * (deg - q) + [c] * q) for q in range(deg + 1)]
    return [(curve(cs, s), curve(p, c * s), "the polygon c_i describes b on [0, c]")]


def _eq326(deg: int) -> list:
    p = pts(deg)
    return [(blossom(p, [0] * (deg - q) + [c] * q), casteljau_column(p, [c] * q)[0],
             f"j = {q}") for q in range(deg + 1)]


def _right(deg: int) -> list:
    p = pts(deg)
    ds = [casteljau_column(p, [c] * (deg - q))[q] for q in range(deg + 1)]
    out = [(ds[q], blossom(p, [c] * (deg - q) + [1] * q), f"d_{q} = b[c^<n-{q}>, 1^<{q}>]")
           for q in range(deg + 1)]
    out.append((curve(ds, s), curve(p, c + (1 - c) * s), "the polygon describes b on [c, 1]"))
    return out


def _extra(deg: int) -> list:
    p = pts(deg)
    ds = [blossom(p, [1] * (deg - q) + [d] * q) for q in range(deg + 1)]
    out = [(ds[q], casteljau_column(p, [d] * q)[deg - q], f"j = {q}") for q in range(deg + 1)]
    out.append((curve(ds, s), curve(p, 1 + (d - 1) * s), "the polygon describes b on [1, d]"))
    return out


SYM_C = {c: Interval(0, 1)}

EQ326_SUM = sp.Sum(casteljau_pt(i, n - j, 0, q=k) * bern(i, j, c), (i, 0, j))
SUBDIV = [
    claim(label="subdiv/blossom", title="c_i = b[0^<n-i>, c^<i>] is the Bézier polygon of b on [0, c]",
          section=S37, printed="§3.7", where="c_i = b[0^{<n-i>}, c^{<i>}]", kind=Kind.IDENTITY,
          statement=sp.Symbol("sum c_i B_i^n(s) = b^n(c s)"),
          latex=r"\sum_i \mathbf{c}_i B_i^n(s) = \mathbf{b}^n(cs),\ \mathbf{c}_i = "
                r"\mathbf{b}[0^{\langle n-i\rangle}, c^{\langle i\rangle}]", symbols=_bl_syms(SYM_C),
          strategy=BlossomFixed(_subdiv, DEG),
          numeric=_bl_num(lambda p, S: (nbez([num_blossom(p, [0] * (len(p) - 1 - q) + [S.c] * q)
                                              for q in range(len(p))], S.s), nbez(p, S.c * S.s))),
          expect=Verdict.PROVED_FIXED, note="Exact for n = 1..4 with symbolic c and s."),
    claim(label="eq3.26/sum", title="sum_i b_i^{n-j}(0) B_i^j(c) = b_0^j(c)", section=S37, printed="(3.26)",
          where="b[0^<n-j>, c^<j>] through blossom/two-values", kind=Kind.IDENTITY,
          statement=eq(EQ326_SUM, casteljau_pt(0, j, c, q=k)),
          symbols=_bl_syms({**SYM_C, j: IndexRange(0, n)}),
          strategy=SumIdentity(EQ326_SUM, casteljau_pt(0, j, c, q=k), (c,), params=(n, j),
                               param_domain=LinearDomain((n, j), [n, j, n - j]),
                               grid=lambda m: [{n: a, j: q} for a in range(m + 1) for q in range(a + 1)]),
          numeric=_bl_num(lambda p, S: (nbez(ncolumn(p, 0, len(p) - 1 - S.j), S.c),
                                        ncolumn(p, S.c, S.j)[0])), expect=Verdict.PROVED_GENERAL,
          uses=("jaklic2013:thm7/proof-at0",)),
    claim(label="eq3.26", title="(3.26): c_j = b_0^j(c)", section=S37, printed="(3.26)",
          where="formula delitve", kind=Kind.IDENTITY,
          statement=eq(sp.Symbol("c_j"), casteljau_pt(0, j, c, q=k)),
          symbols=_bl_syms({**SYM_C, j: IndexRange(0, n)}),
          strategy=Argued(Deduction(("jaklic2013:blossom/two-values", "jaklic2013:eq3.26/sum"),
                                    "c_j = b[0^<n-j>, c^<j>] = sum_i b_i^{n-j}(0) B_i^j(c) "
                                    "(blossom/two-values with x = 0, y = c) = b_0^j(c) (eq3.26/sum)"),
                          BlossomFixed(_eq326, DEG)),
          numeric=_bl_num(lambda p, S: (num_blossom(p, [0] * (len(p) - 1 - S.j) + [S.c] * S.j),
                                        ncolumn(p, S.c, S.j)[0])), expect=Verdict.PROVED_GENERAL,
          uses=("jaklic2013:subdiv/blossom", "jaklic2013:eq3.26/sum"),
          note="c_j is the blossom value b[0^<n-j>, c^<j>] (subdiv/blossom); exact check by the "
               "blossom of a degree-n curve for n = 1..4."),
    claim(label="subdiv/right", title="the polygon on [c, 1] is b_j^{n-j}(c)", section=S37,
          printed="after (3.26)", where="Zaradi simetrije ... b_i^{n-j}(c)", kind=Kind.IDENTITY,
          statement=sp.Symbol("d_j = b_j^{n-j}(c)"),
          latex=r"\mathbf{d}_j = \mathbf{b}_j^{n-j}(c) = \mathbf{b}[c^{\langle n-j\rangle}, "
                r"1^{\langle j\rangle}]", symbols=_bl_syms(SYM_C), strategy=BlossomFixed(_right, DEG),
          numeric=_bl_num(lambda p, S: (nbez([ncolumn(p, S.c, len(p) - 1 - q)[q] for q in range(len(p))],
                                             S.s), nbez(p, S.c + (1 - S.c) * S.s))),
          expect=Verdict.PROVED_FIXED,
          note="Printed b_i^{n-j}(c) mixes the indices i and j; read as b_j^{n-j}(c) (the only "
               "reading with n+1 points). Exact for n = 1..4."),
    claim(label="subdiv/extrapolation",
          title="extrapolation to [1, d]: d_j = b[1^<n-j>, d^<j>] = "
                "b_{n-j}^j(d)", section=S37, printed="§3.7", where="ekstrapolacija", kind=Kind.IDENTITY,
          statement=sp.Symbol("d_j = b[1^{n-j}, d^j] = b_{n-j}^j(d)"),
          latex=r"\mathbf{d}_j = \mathbf{b}[1^{\langle n-j\rangle}, d^{\langle j\rangle}] = "
                r"\mathbf{b}_{n-j}^j(d)", symbols=_bl_syms({d: Real()}), strategy=BlossomFixed(_extra, DEG),
          numeric=_bl_num(lambda p, S: (nbez([num_blossom(p, [1] * (len(p) - 1 - q) + [S.d] * q)
                                              for q in range(len(p))], S.s),
                                        nbez(p, 1 + (S.d - 1) * S.s))), expect=Verdict.PROVED_FIXED,
          note="Both equalities and that the polygon describes the curve on [1, d]; exact for "
               "n = 1..4 with symbolic d."),
]


CLAIMS: list[Claim] = [*SUBDIV]
