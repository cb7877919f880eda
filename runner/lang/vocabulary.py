"""Rewrites of a parsed formula before either back end reads it: the orders of derivatives
decided from the declarations, the LaTeX ``B_i^n(t)`` read as the Bernstein polynomial, and the
CAGD vocabulary (``bezier``, ``casteljau``, ``hodograph``, ``elevate``, ``blossom``, ``Btri``)
written out as the sums that define it.  Both the SymPy side and the mpmath evaluator read the
rewritten tree."""

from __future__ import annotations

from fractions import Fraction
from typing import Any

from casteljau.runner.lang.exprparse import (
    Add,
    Call,
    Diff,
    Div,
    Index,
    Mul,
    Neg,
    Num,
    ParseError,
    Pow,
    Sum,
    Sym,
    flat_mul,
    rebuild,
)

__all__ = ["resolve", "expand_vocabulary"]


def resolve(node: Any, is_integer: Any, bernstein_b: bool = True) -> Any:
    """The AST with every derivative's orders decided: in ``diff(f, u, v)`` a symbol ``v``
    after a variable is its order when ``is_integer(v)`` (a declared integer), else a second
    variable; an order not given is 1.  With ``bernstein_b`` (no symbol ``B`` declared) the
    LaTeX ``B_i^n(t)`` -- read as ``B[i]**n`` times ``t`` -- is the Bernstein polynomial, and so
    is ``B_{i,n}(t)``."""

    def bern_factor(f: Any) -> Any:  # B_i^n or B_{i,n} (or -B_i^n: a leading minus)
        if isinstance(f, Neg):
            return bern_factor(f.arg)
        if isinstance(f, Pow) and isinstance(f.base, Index) and f.base.base.name == "B" \
                and len(f.base.subscripts) == 1:
            return f.base.subscripts[0], f.exp
        if isinstance(f, Index) and f.base.name == "B" and len(f.subscripts) == 2:
            return f.subscripts
        return None

    def one(x: Any) -> Any:
        if bernstein_b and isinstance(x, Mul) and any(bern_factor(f) for f in flat_mul(x)):
            fs = flat_mul(x)
            out: list[Any] = []
            k = 0
            while k < len(fs):
                hit = bern_factor(fs[k])
                if hit is not None and k + 1 < len(fs):
                    arg = fs[k + 1]
                    if isinstance(arg, Pow) and arg.paren:  # B_i^n(t)^2: (B_i^n(t))^2
                        got: Any = Pow(Call("bernstein", (hit[0], hit[1], arg.base)), arg.exp)
                    else:
                        got = Call("bernstein", (hit[0], hit[1], arg))
                    out.append(Neg(got) if isinstance(fs[k], Neg) else got)
                    k += 2
                    continue
                out.append(fs[k])
                k += 1
            return out[0] if len(out) == 1 else Mul(tuple(out))
        if not isinstance(x, Diff):
            return x
        wrt: list[tuple[Any, Any]] = []
        implicit = False
        for v, o in x.wrt:
            if o is None and is_integer(v.name) and wrt and implicit:
                wrt[-1] = (wrt[-1][0], v)
                implicit = False
                continue
            implicit = o is None
            wrt.append((v, Num(Fraction(1), v.pos) if o is None else o))
        return Diff(x.body, tuple(wrt), x.dpos)

    return rebuild(node, one)


def expand_vocabulary(node: Any) -> Any:
    """The CAGD vocabulary written out as sums (the definitions of jaklic2013 ch. 3):

    * ``bezier(b, n, t)`` = ``sum_{j=0}^{n} b_j B_j^n(t)``;
    * ``casteljau(b, r, i, t)`` = ``b_i^r(t)`` = ``sum_{j=0}^{r} b_{i+j} B_j^r(t)``;
    * ``hodograph(b, n, t)`` = ``n sum_{j=0}^{n-1} (b_{j+1} - b_j) B_j^{n-1}(t)``;
    * ``elevate(b, n, j)`` = ``j/(n+1) b_{j-1} + (1 - j/(n+1)) b_j`` (degree elevation);
    * ``blossom(b, n, t1, (t2, k), ...)`` = ``sum b_{i1 + i2 + ...} B_{i1}^{1}(t1) B_{i2}^{k}(t2) ...``
      (the multiplicities add up to ``n``), times ``k!/k!`` for each degree or multiplicity
      ``k`` that is not a number: undefined where ``k < 0`` (a literal one is a file error);
    * ``Btri(i, j, k, u, v, w)`` = ``binom(i+j+k, i) binom(j+k, j) u^i v^j w^k`` where
      ``i, j, k >= 0``, and 0 where an index is negative (as ``B_i^n``, convention (3.4)): the
      powers are written ``B_i^i(u) = u^i``.

    Summation variables are fresh (``j'``, ``j''`` ...: names no formula can spell)."""
    fresh = iter("j" + "'" * k for k in range(1, 10**6))
    one, m1 = Num(Fraction(1)), Num(Fraction(-1))

    def B(k: Any, m: Any, x: Any) -> Call:
        return Call("bernstein", (k, m, x))

    def one_call(x: Any) -> Any:
        if not isinstance(x, Call) or x.name not in ("bezier", "casteljau", "hodograph",
                                                     "elevate", "blossom", "Btri"):
            return x
        a = x.args
        if x.name not in ("Btri",) and not isinstance(a[0], Sym):
            raise ParseError(f"the first argument of {x.name} is a family of points", 0)
        if x.name == "bezier":
            j = Sym(next(fresh))
            return Sum(Mul((Index(a[0], (j,)), B(j, a[1], a[2]))), j, Num(Fraction(0)), a[1])
        if x.name == "casteljau":
            j = Sym(next(fresh))
            return Sum(Mul((Index(a[0], (Add((a[2], j)),)), B(j, a[1], a[3]))), j,
                       Num(Fraction(0)), a[1])
        if x.name == "hodograph":
            j = Sym(next(fresh))
            top = Add((a[1], m1))
            diff_ = Add((Index(a[0], (Add((j, one)),)), Neg(Index(a[0], (j,)))))
            return Mul((a[1], Sum(Mul((diff_, B(j, top, a[2]))), j, Num(Fraction(0)), top)))
        if x.name == "elevate":
            w = Div(a[2], Add((a[1], one)))
            return Add((Mul((w, Index(a[0], (Add((a[2], m1)),)))),
                        Mul((Add((one, Neg(w))), Index(a[0], (a[2],))))))
        if x.name == "Btri":
            i, j, k, u, v, w = a  # x^i as B_i^i(x): 0 for a negative i, never 0^(-1)
            return Mul((Call("binomial", (Add((i, j, k)), i)), Call("binomial", (Add((j, k)), j)),
                        B(i, i, u), B(j, j, v), B(k, k, w)))
        # blossom(b, n, t1, k1, t2, k2, ...)
        pairs = list(zip(a[2::2], a[3::2], strict=True))
        names = [Sym(next(fresh)) for _ in pairs]
        body: Any = Mul((Index(a[0], (Add(tuple(names)) if len(names) > 1 else names[0],)),
                         *(B(v, k, t) for v, (t, k) in zip(names, pairs, strict=True))))
        for v, (_, k) in reversed(list(zip(names, pairs, strict=True))):
            body = Sum(body, v, Num(Fraction(0)), k)
        for k in (a[1], *a[3::2]):  # a negative number of arguments: no blossom (never 0)
            if not isinstance(k, Num):
                body = Mul((Div(Call("factorial", (k,)), Call("factorial", (k,))), body))
        return body

    return rebuild(node, one_call)
