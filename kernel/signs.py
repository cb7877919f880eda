"""The kernel's sign certificates: certificates that carry what they prove (a term, a map of
a region) and are checked by Bernstein coefficients over Q.

``sign-product`` (a product of factors each ``>= 0`` on ``[0, 1]``), ``nonneg`` (polynomials
``>= 0`` on a box or the triangle), ``sign`` (a rational function ``>= 0`` or ``> 0``),
``squares`` (``±term = Σ c_k q_k^2``) and ``maps`` (a piecewise map of a region into
``{constraints >= 0}``); :func:`casteljau.kernel.check.check` dispatches to them.
"""

from __future__ import annotations

from fractions import Fraction
from typing import Any

from .check import GENERAL, REFUTED, Judgement, Statement, _j, fail
from .evaluate import RF, Evaluator, RealDomain, sample_value
from .normal import LeafFail, affine, subst
from .terms import Term, Unsupported, add, free, from_json, neg, num, show, validate


def check_sign_product(cert: dict[str, Any]) -> Judgement:
    """``expr >= 0`` for all integers ``ints`` with ``cons >= 0`` and ``var`` in [0, 1], where
    ``expr`` is a product of factors each ``>= 0`` there: a number ``>= 0``, a binomial (0 outside
    its range), a Bernstein polynomial at ``var``, ``var`` or ``1 - var`` to a power whose
    exponent the domain gives ``>= 0``, a factorial or an affine index form the domain gives
    ``>= 0``."""
    x = str(cert["var"])
    st = Statement(validate(from_json(cert["expr"])), num(0), tuple(map(str, cert["ints"])),
                   tuple(validate(from_json(c)) for c in cert["cons"]))
    cell, ints = st.cell(), frozenset(st.ints)
    X, one_minus = ("sym", x), add(num(1), neg(("sym", x)))

    def ok(f: Term) -> bool:
        if f[0] == "mul":
            return all(ok(g) for g in f[1])
        if f[0] == "num":
            return f[1] >= 0
        if f in (X, one_minus):
            return True
        if f[0] in ("binom", "bern", "fact"):
            idx = f[1:3] if f[0] != "fact" else f[1:2]
            if any(not _integral_affine(a, ints) for a in idx):
                return False
            return (f[0] != "bern" or f[3] == X) and (
                f[0] != "fact" or cell.implies(affine(f[1], ints)))
        if f[0] == "pow":
            return ok(f[1]) and f[1][0] != "num" and _integral_affine(f[2], ints) and \
                cell.implies(affine(f[2], ints))
        try:
            return x not in free(f) and _integral_affine(f, ints) and cell.implies(affine(f, ints))
        except (LeafFail, Unsupported):
            return False

    if not ok(st.lhs):
        return fail("a factor not shown >= 0 on the domain")
    return _j(GENERAL, f"a product of factors each >= 0 for {x} in [0, 1] on the index domain",
              checked=("all values",))


def _integral_affine(t: Term, ints: frozenset[str]) -> bool:
    try:
        f = affine(t, ints)
    except LeafFail:
        return False
    return all(c.denominator == 1 for c in f[0].values()) and f[1].denominator == 1


def check_nonneg(cert: dict[str, Any]) -> Judgement:
    """Each polynomial ``>= 0`` on ``[0,1]^k`` (``box``) or on the triangle ``x, y >= 0, x + y <= 1``
    (``simplex``, through ``y = (1 - x) s``, onto), for all positive ``positive`` parameters:
    every Bernstein coefficient a polynomial in the parameters with nonnegative coefficients."""
    from .evaluate import _bernstein_sign

    box = [str(v) for v in cert.get("box") or []]
    simplex = [str(v) for v in cert.get("simplex") or []]
    positive = [str(v) for v in cert.get("positive") or []]
    if bool(box) == bool(simplex) or (simplex and len(simplex) != 2):
        return fail("a nonnegativity certificate needs a box or a triangle")
    one = ("num", Fraction(1))
    reals = {v: ("interval", Fraction(0), one[1]) for v in box + simplex}
    reals |= {v: ("positive",) for v in positive}
    terms = [validate(from_json(t)) for t in cert.get("terms") or []]
    if not terms:
        return fail("no polynomial (never vacuous)")
    ev = Evaluator(reals)
    for t in terms:
        if simplex:
            from .normal import subst

            x, y = simplex
            t = subst(t, {y: ("mul", (("add", (one, ("mul", (("num", Fraction(-1)), ("sym", x))))),
                                      ("sym", y)))})
        (v,) = ev.values([t], {})
        if not v.den.is_constant() or v.den.leading_coefficient() <= 0:
            return fail("not a polynomial")
        if any(d > 0 and n not in reals for n, d in zip(ev.names, v.num.degrees(), strict=True)):
            return fail("a variable (a control point, a parameter) the region does not declare")
        used = [n for k, n in enumerate(ev.names) if n in reals and v.num.degrees()[k] > 0]
        if v.num.is_zero():
            continue
        if not used:
            if v.num.leading_coefficient() < 0:
                return _j(REFUTED, "a negative constant", counterexample={"value": str(v.num)})
            continue
        if not _bernstein_sign(v.num, ev.names, reals, used, strict=False):
            return fail(f"a Bernstein coefficient of {show(t)} is not >= 0")
    region = f"[0,1]^{len(box)}" if box else "the triangle"
    return _j(GENERAL, f"{len(terms)} polynomial(s) >= 0 on {region}: Bernstein coefficients >= 0",
              checked=("all values",))


def _sign_of(p: Any, ev: Evaluator, reals: dict[str, RealDomain], strict: bool, elevate: int
             ) -> int:
    """+1 / -1 if the polynomial ``p`` is > 0 / < 0 (``>= 0`` / ``<= 0`` unless strict) on the
    box times the positive orthant (Bernstein coefficients), 0 if that is not shown."""
    from .evaluate import _bernstein_sign

    used = [x for k, x in enumerate(ev.names) if p.degrees()[k] > 0]
    if any(x not in reals for x in used):
        return 0
    if not used:
        if p.is_zero():
            return 0 if strict else 1
        return 1 if p.leading_coefficient() > 0 else -1
    if strict:  # one strict sign; which one: the value at a point of the domain
        if not _bernstein_sign(p, ev.names, reals, used, True, elevate):
            return 0
        pt = {x: Fraction(1, 2) if reals[x][0] == "interval" else Fraction(1) for x in used}
        val = sample_value(RF(p, ev.ctx.constant(1)), ev.names, pt)
        return 1 if val is not None and val > 0 else -1
    for sgn in (1, -1):
        if _bernstein_sign(sgn * p, ev.names, reals, used, False, elevate):
            return sgn
    return 0


def check_sign(cert: dict[str, Any]) -> Judgement:
    """``term >= 0`` (``> 0`` if ``strict``) for ``var`` in [0, 1] (``(0, 1)`` if ``open``: the
    factors ``var^a (1 - var)^b`` of the numerator are split off) and all ``positive`` values:
    the denominator of one strict sign, the numerator of the same sign (Bernstein coefficients,
    after ``elevate`` degree elevations)."""
    var, positive = str(cert["var"]), [str(p) for p in cert.get("positive") or []]
    strict, opened, elevate = bool(cert.get("strict")), bool(cert.get("open")), int(cert.get("elevate", 0))
    if not 0 <= elevate <= 8:
        return fail("elevation between 0 and 8")
    reals = {var: ("interval", Fraction(0), Fraction(1)), **{p: ("positive",) for p in positive}}
    t = validate(from_json(cert["term"]))
    ev = Evaluator(reals)
    (v,) = ev.values([t], {})  # defined: every divisor nonzero on the domain
    den_sign = _sign_of(v.den, ev, reals, True, elevate)
    if den_sign == 0:
        return fail("the denominator is not shown of one strict sign")
    num = v.num * den_sign
    x = ev.gens[var]
    if opened:
        for f in (x, 1 - x):
            while not num.is_zero():
                q, r = divmod(num, f)
                if not r.is_zero():
                    break
                num = q
    if _sign_of(num, ev, reals, strict, elevate) != 1:
        return fail(f"the numerator is not shown {'>' if strict else '>='} 0 by its Bernstein "
                    "coefficients")
    where = f"{var} in {'(0, 1)' if opened else '[0, 1]'}" + (
        f", {', '.join(positive)} > 0" if positive else "")
    return _j(GENERAL, f"{show(t)} {'>' if strict else '>='} 0 for {where}: Bernstein coefficients",
              checked=("all values",))


def check_squares(cert: dict[str, Any]) -> Judgement:
    """``sign * term = sum c_k q_k^2`` exactly, each ``c_k`` a polynomial in the ``positive``
    parameters with nonnegative coefficients, hence ``sign * term >= 0`` everywhere; ``> 0`` if
    ``strict`` and some ``c_k`` is nonzero with ``q_k`` a nonzero monomial in the parameters."""
    positive = [str(p) for p in cert.get("positive") or []]
    sign, strict = int(cert.get("sign", 1)), bool(cert.get("strict"))
    if sign not in (1, -1):
        return fail("sign must be 1 or -1")
    t = validate(from_json(cert["term"]))
    pairs = [(validate(from_json(c)), validate(from_json(q))) for c, q in cert["squares"]]
    if not pairs:
        return fail("no squares (never vacuous)")
    from .terms import free

    names = set(free(t)).union(*(free(c) | free(q) for c, q in pairs))
    reals = {x: ("positive",) if x in positive else ("real",) for x in names}
    ev = Evaluator(reals)
    vals = ev.values([t, *[a for pq in pairs for a in pq]], {})
    tv, rest = vals[0], vals[1:]
    total = RF(ev.ctx.constant(0), ev.ctx.constant(1))
    positive_term = False
    for c, q in zip(rest[0::2], rest[1::2], strict=True):
        if not (c.den.is_constant() and q.den.is_constant()):
            return fail("cofactors and squares must be polynomials")
        cn = c.num * c.den.leading_coefficient() ** -1
        used = {ev.names[k] for k, d in enumerate(cn.degrees()) if d > 0}
        if used - set(positive) or any(a < 0 for a in cn.coeffs()):
            return fail("a coefficient is not a polynomial in the parameters with coefficients >= 0")
        qn = q.num
        qused = {ev.names[k] for k, d in enumerate(qn.degrees()) if d > 0}
        if not cn.is_zero() and len(qn.coeffs()) == 1 and not qn.is_zero() and qused <= set(positive):
            positive_term = True
        total = RF(total.num * q.den ** 2 * c.den + c.num * q.num ** 2 * total.den,
                   total.den * q.den ** 2 * c.den)
    if not RF(sign * tv.num, tv.den) == total:
        return fail("the squares do not add up to the term")
    if strict and not positive_term:
        return fail("no term is strictly positive")
    return _j(GENERAL, f"{'' if sign > 0 else '-'}({show(t)}) is a sum of {len(pairs)} square(s) with "
                       f"coefficients >= 0 in the parameters: {'> 0' if strict else '>= 0'}",
              checked=("all values",))


def check_maps(cert: dict[str, Any]) -> Judgement:
    """Each piece of a map sends its part of the region (``[0,1]^k`` or the triangle ``x, y >= 0,
    x + y <= 1``) into the target ``{constraints >= 0}``.  Pieces: ``nonzero`` (where a term is
    nonzero), ``zero`` (where ``v = c``), or unconditional; ``free`` symbols range over [0, 1].
    Whether the pieces cover the region (an unconditional piece, or ``nonzero = k (v - c)`` next
    to the piece ``v = c``) is reported, and required with ``cover``.  On each piece every
    constraint at the map is ``N / D`` with every divisor nonzero where the piece's hypothesis
    holds and ``N * D >= 0`` by Bernstein coefficients; the triangle is reached from the square
    by ``y = (1 - x) s`` (onto)."""
    from .evaluate import _bernstein_sign

    region = cert["region"]
    box, simplex = [str(v) for v in region.get("box") or []], [str(v) for v in region.get("simplex") or []]
    if bool(box) == bool(simplex) or (simplex and len(simplex) != 2):
        return fail("a region is a box or a triangle")
    tvars = [str(v) for v in cert["target"]["vars"]]
    cons = [validate(from_json(g)) for g in cert["target"]["constraints"]]
    pieces = cert.get("pieces") or []
    if not pieces or not cons:
        return fail("no pieces or no constraints (never vacuous)")
    one, rv = ("num", Fraction(1)), box or simplex
    unit = ("interval", Fraction(0), Fraction(1))
    # coverage (reported: a claim may restrict itself to its pieces, as "x < 1: ...")
    covers = True
    if not any(not p.get("nonzero") and not p.get("zero") for p in pieces):
        # {h != 0} and {v = c} cover the region when h = k (v - c): a zero piece that fixes
        # exactly one variable (fixing two, it is a point of the line v = c only)
        zeros = [(v, validate(from_json(c))) for p in pieces if len(p.get("zero") or {}) == 1
                 for v, c in p["zero"].items()]
        ok = False
        for p in pieces:
            if not p.get("nonzero"):
                continue
            ev = Evaluator({v: unit for v in rv})
            (h,) = ev.values([validate(from_json(p["nonzero"]))], {})
            for v, c in zeros:
                (cv,) = ev.values([c], {})
                if v in ev.gens and h.den.is_constant() and cv.den.is_constant() and not h.num.is_zero():
                    lin = ev.gens[v] * cv.den - cv.num
                    ok = ok or h.num * lin.leading_coefficient() == lin * h.num.leading_coefficient()
        covers = ok
    if cert.get("cover") and not covers:
        return fail("the pieces are not shown to cover the region")
    checked = 0
    for p in pieces:
        value = [validate(from_json(x)) for x in p["value"]]
        if len(value) != len(tvars):
            return fail("a value per target variable")
        free = [str(v) for v in p.get("free") or []]
        fix = {str(v): validate(from_json(c)) for v, c in (p.get("zero") or {}).items()}
        hyp = [validate(from_json(p["nonzero"]))] if p.get("nonzero") else []
        if set(fix) - set(rv) or (fix and hyp):
            return fail("a zero piece fixes region variables only, with no other condition")
        m: dict[str, Term] = dict(fix)
        if simplex:  # y = (1 - x) s with s in [0, 1]; on x = c the same with x fixed
            x, y = simplex
            if y in fix:
                x, y = y, x
            if y in fix:
                return fail("both triangle variables fixed")
            s = f"{y}~s"
            xt = fix.get(x, ("sym", x))
            m[y] = ("mul", (("add", (one, ("mul", (("num", Fraction(-1)), xt)))), ("sym", s)))
            vars_ = [v for v in (x, s) if v not in fix] + free
        else:
            vars_ = [v for v in box if v not in fix] + free
        reals = {v: unit for v in vars_}
        ev = Evaluator(reals, tuple(subst(h, m) for h in hyp))
        for g in cons:
            h = subst(subst(g, dict(zip(tvars, value, strict=True))), m)
            (val,) = ev.values([h], {})  # divisors nonzero where the hypothesis holds
            q = val.num * val.den
            used = [v for k, v in enumerate(ev.names) if q.degrees()[k] > 0]
            if set(used) - set(reals):
                return fail(f"a constraint at the map depends on {sorted(set(used) - set(reals))}")
            if q.is_zero() or (not used and q.leading_coefficient() >= 0):
                checked += 1
                continue
            if not used or not _bernstein_sign(q, ev.names, reals, used, strict=False):
                return fail(f"{show(g)} >= 0 at the map is not shown on a piece")
            checked += 1
    return _j(GENERAL, f"{len(pieces)} piece(s) ({'covering the region' if covers else 'each on its part'}"
                       f"), {checked} constraint(s) >= 0 at the map: Bernstein coefficients",
              checked=("all values",))
