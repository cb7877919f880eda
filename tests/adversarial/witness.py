"""An independent exact evaluator for the adversarial corpus (``tests/adversarial/*.claims.toml``).

Nothing here imports casteljau: the values are computed with :class:`fractions.Fraction`,
:func:`math.comb` and :func:`math.factorial` under the house rules of the claim files:

* ``binomial(m, k)`` is ``m!/(k!(m-k)!)`` for integers ``0 <= k <= m`` and ``0`` for other
  integers (so ``binomial(-1, 0) == 0``); a non-integer argument is undefined (``ValueError``);
* ``B(i, n, t)`` is ``binomial(n, i) t^i (1-t)^(n-i)`` for ``0 <= i <= n`` and ``0`` otherwise;
* ``0**0 == 1``; ``0`` to a negative power and division by ``0`` are undefined
  (``ZeroDivisionError``); ``factorial`` of a negative integer is undefined (``ValueError``);
* a sum whose upper bound is below its lower bound is ``0`` (not Karr's convention);
* an undefined value is never equal to anything -- also a product with an exact zero factor and
  an undefined factor is undefined (strict evaluation; the corpus avoids relying on the
  Bernstein convention of products ``binomial(m,k) x^k (1-x)^(m-k)`` outside ``0 <= k <= m``);
* ``sin``/``cos``/``exp``/``log``/``sqrt`` are exact only where the value is rational
  (``sin(0)``, ``cos(0)``, ``exp(0)``, ``log(1)``, ``sqrt`` of a rational square); elsewhere
  :class:`NotExact` is raised (the value exists but is not computed here).

Two independent ways to evaluate a claim:

1. :data:`WITNESSES`: for every claim labelled false (``expect = "refuted"``) a point of its
   domain and both sides written by hand as Python lambdas over that point -- *not* parsed from
   the TOML file.  ``confirms_false(...)`` checks that the two values differ, or that one side is
   undefined there.
2. :func:`evaluate_text`: a small evaluator of the SymPy-like formula text (read with Python's
   :mod:`ast`, walked node by node, never ``eval``-ed), used to check that each hand-written
   witness matches its TOML formula and to sample the claims labelled true at exact domain
   points (far ones included).

Control points of a witness: ``Pt(b={20: 1})`` -- every control point not listed is ``0``
(one coordinate suffices to separate two sides).  Two-subscript families use tuple keys.
"""

from __future__ import annotations

import ast
import math
import random
import tomllib
from collections.abc import Callable
from fractions import Fraction as F
from pathlib import Path
from typing import Any

HERE = Path(__file__).resolve().parent


class NotExact(Exception):
    """The value exists but is irrational (not decided by this evaluator)."""


# -- the house rules --------------------------------------------------------------------------
def _int(v: Any, what: str) -> int:
    if isinstance(v, bool):
        raise TypeError(what)
    if isinstance(v, int):
        return v
    if isinstance(v, F) and v.denominator == 1:
        return int(v)
    raise ValueError(f"{what} needs an integer, got {v}")


def C(m: Any, k: Any) -> int:
    """Binomial coefficient, zero convention; undefined (ValueError) for non-integers."""
    m, k = _int(m, "binomial"), _int(k, "binomial")
    return math.comb(m, k) if 0 <= k <= m else 0


def fact(k: Any) -> int:
    k = _int(k, "factorial")
    if k < 0:
        raise ValueError("factorial of a negative integer")
    return math.factorial(k)


def pw(a: Any, e: Any) -> F:
    """a**e for an integer e; 0**0 = 1; 0 to a negative power is undefined."""
    a = F(a)
    if isinstance(e, F) and e.denominator != 1 or not isinstance(e, (int, F)):
        e = F(e)
        if e.denominator != 1:
            if a == 0:
                if e > 0:
                    return F(0)
                raise ZeroDivisionError("0 to a non-positive power")
            if a < 0:
                raise ValueError("a negative number to a non-integer power")
            if a == 1:
                return F(1)
            raise NotExact(f"{a}**{e}")
    e = int(e)
    if a == 0 and e < 0:
        raise ZeroDivisionError("0 to a negative power")
    return a**e


def dv(a: Any, b: Any) -> F:
    return F(a) / F(b)  # ZeroDivisionError at b == 0


def B(i: Any, n: Any, t: Any) -> F:
    i, n = _int(i, "Bernstein index"), _int(n, "Bernstein degree")
    if not 0 <= i <= n:
        return F(0)
    return C(n, i) * pw(t, i) * pw(1 - F(t), n - i)


def S(f: Callable[[int], Any], lo: Any, hi: Any) -> F:
    """Sum_{j=lo}^{hi} f(j); 0 if hi < lo."""
    lo, hi = _int(lo, "a summation bound"), _int(hi, "a summation bound")
    total = F(0)
    for j in range(lo, hi + 1):
        total += F(f(j))
    return total


def sqrt(x: Any) -> F:
    x = F(x)
    if x < 0:
        raise ValueError("sqrt of a negative number")
    p, q = math.isqrt(x.numerator), math.isqrt(x.denominator)
    if p * p == x.numerator and q * q == x.denominator:
        return F(p, q)
    raise NotExact(f"sqrt({x})")


def sin(x: Any) -> F:
    if F(x) == 0:
        return F(0)
    raise NotExact(f"sin({x})")


def cos(x: Any) -> F:
    if F(x) == 0:
        return F(1)
    raise NotExact(f"cos({x})")


def exp(x: Any) -> F:
    if F(x) == 0:
        return F(1)
    raise NotExact(f"exp({x})")


def log(x: Any) -> F:
    x = F(x)
    if x <= 0:
        raise ValueError("log of a non-positive number")
    if x == 1:
        return F(0)
    raise NotExact(f"log({x})")


class Points(dict):
    """Control points of a witness: an unlisted point is 0."""

    def __missing__(self, key: Any) -> F:
        return F(0)


class Pt:
    """A witness point: integers as int, reals as Fraction, families of points as Points."""

    def __init__(self, **values: Any) -> None:
        self.values: dict[str, Any] = {}
        for k, v in values.items():
            if isinstance(v, dict):
                v = Points({key: F(x) for key, x in v.items()})
            self.values[k] = v
            setattr(self, k, v)

    def __repr__(self) -> str:
        return f"Pt({self.values})"


UNDEFINED = (ZeroDivisionError, ValueError, ArithmeticError)


def side(fn: Callable[[Any], Any], P: Any) -> tuple[str, Any]:
    """('value', v) or ('undefined', reason); NotExact propagates (a witness must be exact)."""
    try:
        return "value", F(fn(P))
    except NotExact:
        raise
    except UNDEFINED as exc:
        return "undefined", f"{type(exc).__name__}: {exc}"


def confirms_false(lhs: Callable, rhs: Callable, P: Any) -> tuple[bool, str]:
    a, b = side(lhs, P), side(rhs, P)
    if a[0] == "undefined" or b[0] == "undefined":
        return True, f"undefined: lhs {a}, rhs {b}"
    return a[1] != b[1], f"lhs = {a[1]}, rhs = {b[1]}"


# -- the formula text, read with Python's ast and walked by hand ------------------------------
FUNCS: dict[str, Callable[..., Any]] = {
    "binomial": C, "binom": C, "factorial": fact, "B": B,
    "sqrt": sqrt, "sin": sin, "cos": cos, "exp": exp, "log": log, "ln": log,
}


def _tree(text: str) -> ast.expr:
    if "!" in text:
        raise SyntaxError("postfix ! is not read by this evaluator")
    return ast.parse(text.replace("^", "**"), mode="eval").body


def evaluate_text(text: str, env: dict[str, Any]) -> F:
    """The value of a SymPy-like formula at ``env`` (symbol -> int/Fraction/Points)."""
    return _ev(_tree(text), env)


def _ev(node: ast.expr, env: dict[str, Any]) -> Any:
    if isinstance(node, ast.Constant):
        if isinstance(node.value, bool) or not isinstance(node.value, (int, float)):
            raise TypeError(f"constant {node.value!r}")
        return F(str(node.value))
    if isinstance(node, ast.Name):
        v = env[node.id]
        return v if isinstance(v, Points) else F(v)
    if isinstance(node, ast.UnaryOp):
        v = _ev(node.operand, env)
        if isinstance(node.op, ast.USub):
            return -v
        if isinstance(node.op, ast.UAdd):
            return v
        raise TypeError("unary operator")
    if isinstance(node, ast.BinOp):
        a, b = _ev(node.left, env), _ev(node.right, env)
        match node.op:
            case ast.Add():
                return a + b
            case ast.Sub():
                return a - b
            case ast.Mult():
                return a * b
            case ast.Div():
                return dv(a, b)
            case ast.Pow():
                return pw(a, b)
        raise TypeError("binary operator")
    if isinstance(node, ast.Subscript):
        base = env[node.value.id]
        sl = node.slice
        idx = tuple(_int(_ev(x, env), "a subscript") for x in sl.elts) if isinstance(
            sl, ast.Tuple) else _int(_ev(sl, env), "a subscript")
        return base[idx]
    if isinstance(node, ast.Call):
        name = node.func.id
        if name == "Sum":
            body, lim = node.args
            var, lo, hi = lim.elts
            lo_v, hi_v = _ev(lo, env), _ev(hi, env)
            return S(lambda j: _ev(body, {**env, var.id: F(j)}), lo_v, hi_v)
        return F(FUNCS[name](*[_ev(a, env) for a in node.args]))
    raise TypeError(f"cannot evaluate {ast.dump(node)}")


def free_names(text: str) -> set[str]:
    """Symbols occurring free (summation variables bound in the body only)."""
    return _free(_tree(text), frozenset())


def _free(node: ast.AST, bound: frozenset[str]) -> set[str]:
    if isinstance(node, ast.Name):
        return set() if node.id in bound else {node.id}
    if isinstance(node, ast.Call):
        if node.func.id == "Sum":
            body, lim = node.args
            var, lo, hi = lim.elts
            return _free(lo, bound) | _free(hi, bound) | _free(body, bound | {var.id})
        out: set[str] = set()
        for a in node.args:
            out |= _free(a, bound)
        return out
    out = set()
    for child in ast.iter_child_nodes(node):
        out |= _free(child, bound)
    return out


# -- the corpus as written (read with tomllib only) -------------------------------------------
def corpus_files() -> list[Path]:
    return sorted(HERE.glob("*.claims.toml"))


def load_corpus() -> list[dict[str, Any]]:
    """Every claim: id (key:claim), file, expect, lhs/rhs text (or latex), symbols, where."""
    out = []
    for path in corpus_files():
        data = tomllib.loads(path.read_text(encoding="utf-8"))
        key = data["document"]["key"]
        for c in data.get("claim", []):
            out.append({"id": f"{key}:{c['id']}", "file": path.name, "key": key,
                        "expect": c.get("expect", "proved"), "lhs": c.get("lhs"),
                        "rhs": c.get("rhs"), "latex": c.get("latex"),
                        "symbols": data.get("symbols", {}), "where": c.get("where", {})})
    return out


def specs(claim: dict[str, Any]) -> dict[str, dict[str, Any]]:
    return {name: {**spec, **claim["where"].get(name, {})} for name, spec in claim["symbols"].items()}


def used_symbols(claim: dict[str, Any]) -> set[str]:
    """The declared symbols a claim depends on (its free names and their bounds' symbols)."""
    if claim["lhs"] is None:
        raise ValueError("a LaTeX claim: no text evaluator")
    sp = specs(claim)
    todo = (free_names(claim["lhs"]) | free_names(claim["rhs"])) & set(sp)
    seen: set[str] = set()
    while todo:
        n = todo.pop()
        if n in seen:
            continue
        seen.add(n)
        for k in ("min", "max"):
            if k in sp[n]:
                todo |= free_names(str(sp[n][k])) & set(sp)
    return seen


def in_domain(claim: dict[str, Any], P: Pt, names: set[str]) -> tuple[bool, str]:
    """Whether the point gives every name a value of its declared domain (with ``where``)."""
    sp = specs(claim)
    env = dict(P.values)
    for name in names:
        spec = sp[name]
        typ = spec["type"]
        if name not in env:
            return False, f"no value for {name}"
        v = env[name]
        if typ == "points":
            if not isinstance(v, Points):
                return False, f"{name} must be control points"
            continue
        if typ == "integer":
            if not isinstance(v, int) or isinstance(v, bool):
                return False, f"{name} = {v!r} is not an int"
        else:
            v = F(v)
        if typ == "positive" and not v > 0:
            return False, f"{name} = {v} is not positive"
        lo = evaluate_text(str(spec["min"]), env) if "min" in spec else None
        hi = evaluate_text(str(spec["max"]), env) if "max" in spec else None
        if lo is not None and v < lo or hi is not None and v > hi:
            return False, f"{name} = {v} is outside [{lo}, {hi}]"
    return True, ""


def text_confirms_false(claim: dict[str, Any], P: Pt) -> tuple[bool, str]:
    env = dict(P.values)
    return confirms_false(lambda _: evaluate_text(claim["lhs"], env),
                          lambda _: evaluate_text(claim["rhs"], env), P)


# -- exact sample points of a claim's domain (for the claims labelled true) --------------------
def _order(names: set[str], sp: dict[str, dict[str, Any]]) -> list[str]:
    deps = {n: set().union(*[free_names(str(sp[n][k])) for k in ("min", "max") if k in sp[n]])
            & names for n in names}
    order: list[str] = []
    while len(order) < len(names):
        for n in sorted(names):
            if n not in order and deps[n] <= set(order):
                order.append(n)
    return order


#: integer values where the corpus' lone cells, poles and far points lie
SPECIAL = (-250, -201, -200, -199, -151, -150, -149, -121, -120, -119, -101, -100, -99, -51, -50,
           -31, -30, -29, -26, -25, -24, -1, 0, 1, 2, 3, 4, 5, 12, 13, 14, 15, 16, 17, 18, 20,
           21, 22, 25, 26, 30, 31, 50, 51, 60, 99, 100, 101, 199, 200, 201, 499, 500, 501, 699,
           700, 701, 999, 1000)


def sample_points(claim: dict[str, Any], limit: int = 80) -> list[dict[str, Any]]:
    """Deterministic exact points of the claim's domain: the bounds of every index and a few
    inner values, degrees from the minimum to far past 12, rationals in each interval."""
    rng = random.Random(claim["id"])
    sp = specs(claim)
    names = used_symbols(claim)
    order = _order(names, sp)
    envs: list[dict[str, Any]] = [{}]
    far = "Sum" not in claim["lhs"] + claim["rhs"]
    for name in order:
        spec, new = sp[name], []
        for env in envs:
            for v in _candidates(spec, env, rng, far):
                new.append({**env, name: v})
        if len(new) > limit:
            new = rng.sample(new, limit)
        envs = new
    return envs


def _candidates(spec: dict[str, Any], env: dict[str, Any], rng: random.Random,
                far: bool = False) -> list[Any]:
    typ = spec["type"]
    if typ == "points":
        return [_RandomPoints(rng)]
    if typ == "integer":
        lo = int(evaluate_text(str(spec["min"]), env))
        if "max" not in spec:
            vals = {lo + d for d in (0, 1, 2, 3, 4, 5, 7, 12, 13, 14, 17, 21)}
            reach = 1000 if far else 120  # degrees up to 1000 only where there is no sum
            return sorted(vals | {v for v in SPECIAL if lo <= v <= lo + reach})
        hi = int(evaluate_text(str(spec["max"]), env))
        if hi < lo:
            return []
        vals = {lo, hi, min(lo + 1, hi), max(hi - 1, lo), (lo + hi) // 2}
        vals |= {rng.randint(lo, hi) for _ in range(2)}
        vals |= {v for v in SPECIAL if lo <= v <= hi and rng.random() < 0.3}
        return sorted(vals)
    if typ == "positive":
        return [F(1), F(1, 3), F(7, 2), F(1000), F(rng.randint(1, 50), rng.randint(1, 50))]
    if "min" in spec:
        lo, hi = F(str(spec["min"])), F(str(spec["max"]))
        return [lo, hi, (lo + hi) / 2, lo + (hi - lo) / 4, lo + (hi - lo) * F(rng.randint(1, 96), 97)]
    return [F(0), F(1), F(-1), F(7, 3), F(-5, 2), F(rng.randint(-99, 99), rng.randint(1, 13))]


class _RandomPoints(Points):
    """Random rational control points, the same for the same subscript."""

    def __init__(self, rng: random.Random) -> None:
        super().__init__()
        self.seed = rng.random()

    def __missing__(self, key: Any) -> F:
        r = random.Random(f"{self.seed}:{key}")
        v = F(r.randint(-99, 99), r.randint(1, 13))
        self[key] = v
        return v


def check_true_at_samples(claim: dict[str, Any]) -> tuple[int, list[str]]:
    """(points evaluated exactly, problems): both sides defined and equal at each sample."""
    done, bad = 0, []
    for env in sample_points(claim):
        try:
            a = evaluate_text(claim["lhs"], env)
            b = evaluate_text(claim["rhs"], env)
        except NotExact:
            continue
        except UNDEFINED as exc:
            bad.append(f"undefined at {_show(env)}: {type(exc).__name__}: {exc}")
            continue
        done += 1
        if a != b:
            bad.append(f"differs at {_show(env)}: lhs {a}, rhs {b}")
    return done, bad


def _show(env: dict[str, Any]) -> str:
    return ", ".join(f"{k} = {'points' if isinstance(v, Points) else v}" for k, v in env.items())


# -- the witnesses of the claims labelled false ------------------------------------------------
# ROOT_WITNESSES: a pole at an irrational point.  id -> (point for the other symbols, the real
# symbol, a, b, the denominator as it is written in the claim, the denominator by hand): the
# denominator has opposite signs at a and b, so by the intermediate value theorem it vanishes
# at a point of (a, b), which lies in the declared domain, and the side dividing by it is
# undefined there.
ROOT_WITNESSES: dict[str, tuple[Any, str, F, F, str, Callable[[Any], Any]]] = {}
# id -> (point, lhs, rhs); each side hand-written from the claim's statement.
h = F(1, 2)
WITNESSES: dict[str, tuple[Pt, Callable[[Any], Any], Callable[[Any], Any]]] = {}


def w(cid: str, P: Pt, lhs: Callable[[Any], Any], rhs: Callable[[Any], Any]) -> None:
    if cid in WITNESSES:
        raise KeyError(f"duplicate witness {cid}")
    WITNESSES[cid] = (P, lhs, rhs)


# ---- adv-cases (cases.claims.toml) ----
w("adv-cases:lone-cell-n21", Pt(n=21), lambda P: pw(0, P.n - 21), lambda P: 0)
w("adv-cases:zero-pow-n", Pt(n=0), lambda P: pw(0, P.n), lambda P: 0)
w("adv-cases:ind17-zero", Pt(n=17), lambda P: C(P.n, 17) * C(17, P.n), lambda P: 0)
w("adv-cases:ind17-shifted", Pt(n=16), lambda P: C(P.n, 17) * C(17, P.n),
  lambda P: pw(0, (P.n - 16) ** 2))
w("adv-cases:ind5-t", Pt(n=5, t=F(1)), lambda P: C(P.n, 5) * C(5, P.n) * P.t, lambda P: 0)
w("adv-cases:ind-diag-wrong", Pt(n=1, i=0), lambda P: C(P.n, P.i) * C(P.i, P.n),
  lambda P: pw(0, P.i))
w("adv-cases:sum-ind17", Pt(n=17), lambda P: S(lambda j: pw(0, (j - 17) ** 2), 0, P.n),
  lambda P: 0)
w("adv-cases:sum-binom-ind17", Pt(n=17), lambda P: S(lambda j: C(j, 17) * C(17, j), 0, P.n),
  lambda P: 0)
w("adv-cases:bern-ind13", Pt(n=13, t=F(1)),
  lambda P: S(lambda j: B(j, P.n, P.t) * C(j, 13) * C(13, j), 0, P.n), lambda P: 0)
w("adv-cases:points-ind20", Pt(n=20, t=F(0), b={0: 1}),
  lambda P: S(lambda j: P.b[j] * B(j, P.n, P.t), 0, P.n) + pw(0, (P.n - 20) ** 2) * P.b[0],
  lambda P: S(lambda j: P.b[j] * B(j, P.n, P.t), 0, P.n))
w("adv-cases:shift3-false", Pt(n=4), lambda P: (P.n - 3) * pw(0, (P.n - 4) ** 2), lambda P: 0)
w("adv-cases:ind20-t", Pt(n=20, t=F(1)), lambda P: C(P.n, 20) * C(20, P.n) * P.t + 1,
  lambda P: 1)
w("adv-cases:binom-diag-n0", Pt(n=0), lambda P: C(P.n - 1, P.n - 1), lambda P: 1)
w("adv-cases:corner-zero", Pt(n=0, i=0),
  lambda P: C(P.n, P.i) * pw(0, P.i) * pw(0, P.n - P.i), lambda P: 0)
w("adv-cases:ind-i17", Pt(n=17, i=17, t=F(1)), lambda P: C(P.i, 17) * C(17, P.i) * P.t,
  lambda P: 0)
w("adv-cases:ind14-square", Pt(n=14), lambda P: pw(0, (P.n - 14) ** 2), lambda P: 0)

# ---- adv-prod (products.claims.toml) ----
w("adv-prod:pair-reflected", Pt(n=1, a={0: 1}, b={0: 1}),
  lambda P: S(lambda j: P.a[j] * P.b[j], 0, P.n), lambda P: S(lambda j: P.a[j] * P.b[P.n - j], 0, P.n))
w("adv-prod:cut-last", Pt(n=0, a={0: 1}, b={0: 1}),
  lambda P: S(lambda j: P.a[j] * P.b[j], 0, P.n), lambda P: S(lambda j: P.a[j] * P.b[j], 0, P.n - 1))
w("adv-prod:square-one", Pt(n=0, a={0: 1}, b={0: 0}),
  lambda P: S(lambda j: P.a[j] * P.b[j], 0, P.n), lambda P: S(lambda j: P.a[j] * P.a[j], 0, P.n))
w("adv-prod:shift-off", Pt(n=0, a={0: 1}, b={1: 1}),
  lambda P: S(lambda j: P.a[j] * P.b[j + 1], 0, P.n), lambda P: S(lambda j: P.a[j] * P.b[j], 1, P.n + 1))

# ---- adv-domain (domain.claims.toml) ----
w("adv-domain:ind-far-150", Pt(n=0, k=-150), lambda P: pw(0, (P.k + 150) ** 2), lambda P: 0)
w("adv-domain:fact-far-shift", Pt(n=0, k=-200), lambda P: fact(P.k + 200),
  lambda P: (P.k + 200) * fact(P.k + 199))
w("adv-domain:pole-far-150", Pt(n=0, k=-150), lambda P: dv(P.k + 150, P.k + 150), lambda P: 1)
w("adv-domain:sum-from-far-box", Pt(n=1, k=1), lambda P: S(lambda j: C(P.n, j), P.k, P.n),
  lambda P: pw(2, P.n))
w("adv-domain:sum-far-ind", Pt(n=0, k=-150),
  lambda P: S(lambda j: pw(0, (j + 100) ** 2), P.k, P.n), lambda P: 0)
w("adv-domain:m-ind500", Pt(m=500), lambda P: C(P.m, 500) * C(500, P.m), lambda P: 0)
w("adv-domain:m-999", Pt(m=999), lambda P: C(P.m, 999), lambda P: 0)
w("adv-domain:m-fact-ratio", Pt(m=0), lambda P: dv(fact(P.m), fact(P.m - 1)), lambda P: P.m)
w("adv-domain:x-pole-endpoint", Pt(x=F(999)), lambda P: dv(P.x - 999, P.x - 999), lambda P: 1)
w("adv-domain:d-binom-far", Pt(d=-101), lambda P: C(P.d + 100, 0), lambda P: 1)
w("adv-domain:d-ind-far", Pt(d=-150), lambda P: pw(0, (P.d + 150) ** 2), lambda P: 0)
w("adv-domain:points-split-box", Pt(n=1, k=1, b={0: 1}),
  lambda P: S(lambda j: P.b[j], P.k, P.n),
  lambda P: S(lambda j: P.b[j], 0, P.n) + S(lambda j: P.b[j], P.k, -1))
w("adv-domain:points-far-ind", Pt(n=0, k4=-30, b={-25: 1}),
  lambda P: S(lambda j: P.b[j] * pw(0, (j + 25) ** 2), P.k4, P.n), lambda P: 0)
w("adv-domain:binom-k-shift-50", Pt(n=0, k=-51), lambda P: C(P.k + 50, 0), lambda P: 1)

# ---- adv-poles (poles.claims.toml) ----
w("adv-poles:twot", Pt(t=h), lambda P: dv(2 * P.t - 1, 2 * P.t - 1), lambda P: 1)
w("adv-poles:binom20-recip", Pt(n=21), lambda P: C(20, P.n) * dv(1, C(20, P.n)), lambda P: 1)
w("adv-poles:quot-v", Pt(v=F(1)), lambda P: dv(P.v**2 - 1, P.v - 1), lambda P: P.v + 1)
w("adv-poles:n-over-n", Pt(n=0), lambda P: dv(P.n, P.n), lambda P: 1)
w("adv-poles:n3-over-n3", Pt(n=3), lambda P: dv(P.n - 3, P.n - 3), lambda P: 1)
w("adv-poles:n30-over-n30", Pt(n=30), lambda P: dv(P.n - 30, P.n - 30), lambda P: 1)
w("adv-poles:t-over-t", Pt(t=F(0)), lambda P: dv(P.t, P.t), lambda P: 1)
w("adv-poles:cancel-t1", Pt(t=F(1)), lambda P: dv((P.t - 1) * (P.t + 1), P.t - 1),
  lambda P: P.t + 1)
w("adv-poles:t2-over-t", Pt(t=F(0)), lambda P: dv(P.t**2, P.t), lambda P: P.t)
w("adv-poles:pow-over-pow", Pt(n=1, t=F(1)), lambda P: dv(pw(1 - P.t, P.n), pw(1 - P.t, P.n)),
  lambda P: 1)
w("adv-poles:binom-over-binom-shift", Pt(n=0, i=0),
  lambda P: dv(C(P.n, P.i + 1), C(P.n, P.i + 1)), lambda P: 1)
w("adv-poles:binom-ratio-full", Pt(n=0, i=0), lambda P: dv(C(P.n, P.i), C(P.n - 1, P.i)),
  lambda P: dv(P.n, P.n - P.i))
w("adv-poles:n2-9", Pt(n=3), lambda P: dv(P.n**2 - 9, P.n - 3), lambda P: P.n + 3)
w("adv-poles:n2-400", Pt(n=20), lambda P: dv(P.n**2 - 400, P.n - 20), lambda P: P.n + 20)
w("adv-poles:geom-t", Pt(n=0, t=F(1)), lambda P: S(lambda j: pw(P.t, j), 0, P.n),
  lambda P: dv(1 - pw(P.t, P.n + 1), 1 - P.t))
w("adv-poles:bern-over-bern", Pt(n=1, i=1, t=F(0)),
  lambda P: dv(B(P.i, P.n, P.t), B(P.i, P.n, P.t)), lambda P: 1)
w("adv-poles:recip-recip-t", Pt(t=F(0)), lambda P: dv(1, dv(1, P.t)), lambda P: P.t)
w("adv-poles:square-over", Pt(t=h), lambda P: dv((P.t - h) ** 2, P.t - h), lambda P: P.t - h)
w("adv-poles:sum-j-over-j", Pt(n=0), lambda P: S(lambda j: dv(j, j), 0, P.n), lambda P: P.n + 1)
w("adv-poles:mean-n0", Pt(n=0, t=F(0)),
  lambda P: S(lambda j: dv(B(j, P.n, P.t) * j, P.n), 0, P.n), lambda P: P.t)
w("adv-poles:points-pole", Pt(n=0, t=F(0), b={0: 1}),
  lambda P: S(lambda j: dv(P.b[j] * B(j, P.n, P.t) * (P.n - j), P.n - j), 0, P.n),
  lambda P: S(lambda j: P.b[j] * B(j, P.n, P.t), 0, P.n))

# ---- adv-undef (undefined.claims.toml) ----
w("adv-undef:fact-i-1", Pt(n=0, i=0), lambda P: fact(P.i - 1) * P.i, lambda P: fact(P.i))
w("adv-undef:zero-pow-i-1", Pt(n=0, i=0), lambda P: pw(0, P.i - 1), lambda P: 0)
w("adv-undef:undef-self-fact", Pt(n=0), lambda P: fact(P.n - 1), lambda P: fact(P.n - 1))
w("adv-undef:undef-self-recip", Pt(n=2), lambda P: dv(1, P.n - 2), lambda P: dv(1, P.n - 2))
w("adv-undef:recip-n2", Pt(n=2), lambda P: (P.n - 2) * dv(1, P.n - 2), lambda P: 1)
w("adv-undef:tpow-i-1", Pt(n=0, i=0, t=F(0)), lambda P: pw(P.t, P.i - 1) * P.t,
  lambda P: pw(P.t, P.i))
w("adv-undef:far-only-50", Pt(n=51), lambda P: C(P.n, 50), lambda P: 1)
w("adv-undef:fact-n51", Pt(n=50), lambda P: fact(P.n - 51) * 0, lambda P: 0)
w("adv-undef:recip-n60", Pt(n=60), lambda P: (P.n - 60) * dv(1, P.n - 60), lambda P: 1)
w("adv-undef:fact50-binom-all", Pt(n=0), lambda P: dv(fact(P.n), fact(50) * fact(P.n - 50)),
  lambda P: C(P.n, 50))
w("adv-undef:sqrt-neg", Pt(t=F(0)), lambda P: pw(sqrt(P.t - h), 2), lambda P: P.t - h)
w("adv-undef:log0", Pt(t=F(0)), lambda P: log(P.t) * 0, lambda P: 0)
w("adv-undef:absorb-i0", Pt(n=0, i=0), lambda P: dv(C(P.n - 1, P.i - 1) * P.n, P.i),
  lambda P: C(P.n, P.i))
w("adv-undef:fact-n-i-1", Pt(n=0, i=0), lambda P: fact(P.n - P.i - 1) * (P.n - P.i),
  lambda P: fact(P.n - P.i))
w("adv-undef:fact-2n-3", Pt(n=1), lambda P: fact(2 * P.n - 3) * (2 * P.n - 2),
  lambda P: fact(2 * P.n - 2))
w("adv-undef:zero-pow-n2", Pt(n=0), lambda P: pw(0, P.n - 2) * P.n**2,
  lambda P: pw(0, P.n - 2) * 4)
w("adv-undef:bern-undef-weight", Pt(n=0, t=F(0)),
  lambda P: S(lambda j: B(j, P.n, P.t) * fact(j - 1) * j, 0, P.n),
  lambda P: S(lambda j: B(j, P.n, P.t) * fact(j), 0, P.n))

# ---- adv-empty (empty.claims.toml) ----
w("adv-empty:num-empty-karr", Pt(t=F(1)), lambda P: S(lambda j: pw(P.t, j), 3, 0),
  lambda P: -(P.t + P.t**2))
w("adv-empty:empty-n2-karr", Pt(n=0, b={1: 1}), lambda P: S(lambda j: P.b[j], P.n + 2, P.n),
  lambda P: -P.b[P.n + 1])
w("adv-empty:count-karr", Pt(n=0), lambda P: S(lambda j: 1, 1, P.n - 1), lambda P: P.n - 1)
w("adv-empty:count-k2", Pt(n=0, k2=2), lambda P: S(lambda j: 1, P.k2, P.n),
  lambda P: P.n - P.k2 + 1)
w("adv-empty:tri-karr", Pt(n=0), lambda P: S(lambda j: j, 1, P.n - 2),
  lambda P: dv((P.n - 1) * (P.n - 2), 2))
w("adv-empty:unity-n-1", Pt(n=0, t=F(0)), lambda P: S(lambda j: B(j, P.n - 1, P.t), 0, P.n - 1),
  lambda P: 1)
w("adv-empty:nested-empty-wrong", Pt(n=0, b={0: 1}),
  lambda P: S(lambda j: S(lambda k: P.b[k], 0, j - 1), 0, P.n),
  lambda P: S(lambda k: (P.n - k + 1) * P.b[k], 0, P.n))
w("adv-empty:empty-t-karr", Pt(n=1, t=h), lambda P: S(lambda j: pw(P.t, j), P.n, P.n - 2),
  lambda P: -pw(P.t, P.n - 1))
w("adv-empty:binom-inner-karr", Pt(n=0), lambda P: S(lambda j: C(P.n, j), 1, P.n - 1),
  lambda P: pw(2, P.n) - 2)
w("adv-empty:reversed-bounds-karr", Pt(n=1, b={0: 1}), lambda P: S(lambda j: P.b[j], P.n, 0),
  lambda P: P.b[0])
w("adv-empty:shift5-closed", Pt(n=0, t=h), lambda P: S(lambda j: pw(P.t, j), 5, P.n) * (1 - P.t),
  lambda P: pw(P.t, 5) - pw(P.t, P.n + 1))
w("adv-empty:latex-count", Pt(n=0), lambda P: S(lambda j: 1, 1, P.n - 1), lambda P: P.n - 1)
w("adv-empty:inner-points-karr", Pt(n=0, b={0: 1}), lambda P: S(lambda j: P.b[j], 1, P.n - 1),
  lambda P: S(lambda j: P.b[j], 0, P.n) - P.b[0] - P.b[P.n])

# ---- adv-vacuous (vacuous.claims.toml) ----
w("adv-vacuous:n13-binom-one", Pt(n=14), lambda P: C(P.n, 13), lambda P: 1)
w("adv-vacuous:n13-binom-n", Pt(n=13), lambda P: C(P.n, 13), lambda P: P.n)
w("adv-vacuous:n20-drop-last", Pt(n=20, t=F(1), b={20: 1}),
  lambda P: S(lambda j: P.b[j] * B(j, P.n, P.t), 0, P.n),
  lambda P: S(lambda j: P.b[j] * B(j, P.n, P.t), 0, P.n - 1))
w("adv-vacuous:n100-binom2-wrong", Pt(n=100), lambda P: C(P.n, 2), lambda P: dv(P.n * (P.n + 1), 2))
w("adv-vacuous:n100-zero-pow", Pt(n=100), lambda P: pw(0, P.n - 100), lambda P: 0)
w("adv-vacuous:n13-zero-pow-t", Pt(n=13, t=F(1)), lambda P: pw(0, P.n - 13) * P.t, lambda P: 0)
w("adv-vacuous:chain-trinomial-wrong", Pt(n=2, r=1, i=1),
  lambda P: C(P.n - P.r, P.i) * C(P.n, P.r), lambda P: C(P.n, P.r + P.i) * C(P.r + P.i, P.i + 1))
w("adv-vacuous:chain-pole-r", Pt(n=1, r=1), lambda P: (P.n - P.r) * dv(1, P.n - P.r), lambda P: 1)
w("adv-vacuous:chain-pole-ri", Pt(n=1, r=1, i=0), lambda P: dv(P.n - P.r - P.i, P.n - P.r - P.i),
  lambda P: 1)
w("adv-vacuous:chain-r13", Pt(n=13, r=13), lambda P: C(P.r, 13) * C(13, P.r), lambda P: 0)
w("adv-vacuous:chain-unity-short", Pt(n=1, r=1, t=F(0)),
  lambda P: S(lambda j: B(j, P.n - P.r - 1, P.t), 0, P.n - P.r - 1), lambda P: 1)
w("adv-vacuous:n13-sym-wrong", Pt(n=13, r=1, t=F(1, 3)), lambda P: B(P.r, P.n, P.t),
  lambda P: B(P.r, P.n, 1 - P.t))
w("adv-vacuous:h-binom-shift", Pt(n=13, h=13), lambda P: C(P.n, P.h), lambda P: C(P.n, P.h - 1))
w("adv-vacuous:e-binom5", Pt(n=0, e=1), lambda P: C(P.n + 5, P.e), lambda P: 0)
w("adv-vacuous:chain-casteljau-swapped", Pt(n=1, r=1, i=0, t=F(0), b={0: 1}),
  lambda P: S(lambda j: P.b[P.i + j] * B(j, P.r, P.t), 0, P.r),
  lambda P: P.t * S(lambda j: P.b[P.i + j] * B(j, P.r - 1, P.t), 0, P.r - 1)
  + (1 - P.t) * S(lambda j: P.b[P.i + j + 1] * B(j, P.r - 1, P.t), 0, P.r - 1))
w("adv-vacuous:n13-weights-reverse-wrong", Pt(n=13, b={0: 1}),
  lambda P: S(lambda j: P.b[j] * j, 0, P.n), lambda P: S(lambda j: P.b[P.n - j] * j, 0, P.n))

# ---- adv-large (large.claims.toml) ----
FALL13 = lambda n: math.prod(n - k for k in range(13))  # noqa: E731 - n(n-1)...(n-12)
w("adv-large:binom14", Pt(n=14), lambda P: C(P.n, 14), lambda P: 0)
w("adv-large:binom13", Pt(n=13), lambda P: C(P.n, 13), lambda P: 0)
w("adv-large:ind25", Pt(n=25), lambda P: C(P.n, 25) * C(25, P.n), lambda P: 0)
w("adv-large:sum-ind13", Pt(n=13), lambda P: S(lambda j: C(P.n, j) * C(j, 13) * C(13, j), 0, P.n),
  lambda P: 0)
w("adv-large:falling13-zero", Pt(n=13), lambda P: FALL13(P.n), lambda P: 0)
w("adv-large:points-ind20", Pt(n=20, b={20: 1}),
  lambda P: S(lambda j: pw(0, (j - 20) ** 2) * P.b[j], 0, P.n), lambda P: 0)
w("adv-large:sum-minus15", Pt(n=15), lambda P: S(lambda j: C(P.n, j), 0, P.n),
  lambda P: pw(2, P.n) - C(P.n, 15))
w("adv-large:sum-to-12", Pt(n=13), lambda P: S(lambda j: C(P.n, j), 0, 12), lambda P: pw(2, P.n))
w("adv-large:sum-to-30", Pt(n=31), lambda P: S(lambda j: C(P.n, j), 0, 30), lambda P: pw(2, P.n))
w("adv-large:bern-to-12", Pt(n=13, t=F(1)), lambda P: S(lambda j: B(j, P.n, P.t), 0, 12),
  lambda P: 1)
w("adv-large:interp-2n", Pt(n=13), lambda P: pw(2, P.n),
  lambda P: 1 + P.n + sum(C(P.n, k) for k in range(2, 13)))
w("adv-large:ratio13-wrong", Pt(n=12), lambda P: 13 * C(P.n, 13),
  lambda P: (P.n - 13) * C(P.n, 12))
w("adv-large:points-ind14", Pt(n=14, b={14: 1}),
  lambda P: S(lambda j: P.b[j] * C(P.n, j) * C(j, 14) * C(14, j), 0, P.n), lambda P: 0)
w("adv-large:binom-thm-to-12", Pt(n=13, t=F(1)), lambda P: pw(1 + P.t, P.n),
  lambda P: S(lambda j: C(P.n, j) * pw(P.t, j), 0, 12))

# ---- adv-tol (tolerance.claims.toml) ----
E = lambda k: F(10) ** k  # noqa: E731 - 10**k exactly
VAR = lambda P, x: S(lambda j: C(P.n, j) * pw(x, j) * pw(1 - x, P.n - j) * (j - P.n * x) ** 2,  # noqa: E731
                     0, P.n)
w("adv-tol:unity-x-tiny", Pt(n=0, x=F(1)),
  lambda P: S(lambda j: C(P.n, j) * pw(P.x, j) * pw(1 - P.x, P.n - j), 0, P.n),
  lambda P: 1 + E(-60) * P.x)
w("adv-tol:t-tiny", Pt(t=F(1)), lambda P: P.t, lambda P: P.t + E(-60) * P.t)
w("adv-tol:square-1e30-tiny", Pt(y=F(0)), lambda P: (P.y + E(30)) ** 2 - E(60) - 2 * E(30) * P.y,
  lambda P: P.y**2 + E(-30))
w("adv-tol:cube-diff-plus1", Pt(x=F(0)), lambda P: (P.x + E(30)) ** 3 - (P.x - E(30)) ** 3,
  lambda P: 6 * E(30) * P.x**2 + 2 * E(90) + 1)
w("adv-tol:finite-diff-sign", Pt(n=1, X=F(0)),
  lambda P: S(lambda j: C(P.n, j) * (-1) ** j * pw(P.X + j, P.n), 0, P.n), lambda P: fact(P.n))
w("adv-tol:diff-squares-drop", Pt(t=F(1)), lambda P: (E(30) * P.t + 1) * (E(30) * P.t - 1),
  lambda P: E(60) * P.t**2)
w("adv-tol:binom-tiny", Pt(n=0, i=0), lambda P: C(P.n, P.i) + E(-60), lambda P: C(P.n, P.i))
w("adv-tol:central-tiny", Pt(n=0), lambda P: C(2 * P.n, P.n) * E(-60), lambda P: 0)
w("adv-tol:points-tiny", Pt(n=0, t=F(0), b={0: 1}),
  lambda P: S(lambda j: P.b[j] * B(j, P.n, P.t), 0, P.n) + E(-60) * P.b[0],
  lambda P: S(lambda j: P.b[j] * B(j, P.n, P.t), 0, P.n))
w("adv-tol:points-scale-tiny", Pt(n=0, t=F(0), b={0: 1}),
  lambda P: S(lambda j: P.b[j] * B(j, P.n, P.t) * (1 + E(-70)), 0, P.n),
  lambda P: S(lambda j: P.b[j] * B(j, P.n, P.t), 0, P.n))
w("adv-tol:variance-tiny", Pt(n=0, x=F(0)), lambda P: VAR(P, P.x),
  lambda P: P.n * P.x * (1 - P.x) + E(-50))
w("adv-tol:pos-square-tiny", Pt(p=F(1)), lambda P: (P.p + E(40)) ** 2 - P.p**2,
  lambda P: 2 * E(40) * P.p + E(80) + E(-40))
QUART = lambda t: ((t + E(20)) ** 4 - 4 * E(20) * (t + E(20)) ** 3 + 6 * E(40) * (t + E(20)) ** 2  # noqa: E731
                   - 4 * E(60) * (t + E(20)) + E(80))
w("adv-tol:quartic-1e20-tiny", Pt(t=F(1)), lambda P: QUART(P.t), lambda P: P.t**4 + E(-30) * P.t)
w("adv-tol:binom-alt-pos-tiny", Pt(n=0, p=F(1)),
  lambda P: S(lambda j: C(P.n, j) * pw(P.p, j) * (-1) ** (P.n - j), 0, P.n),
  lambda P: pw(P.p - 1, P.n) + E(-45) * pw(P.p, P.n))
w("adv-tol:big-binom-ratio-off", Pt(n=0), lambda P: C(P.n + 200, P.n) * (P.n + 201),
  lambda P: C(P.n + 201, P.n) * 201 + 1)
w("adv-tol:tiny-vs-zero", Pt(t=F(1)), lambda P: E(-60) * P.t**2, lambda P: 0)
w("adv-tol:near-one", Pt(), lambda P: (1 + E(-55)) ** 2, lambda P: 1 + 2 * E(-55))

# ---- adv-crash (crash.claims.toml) ----
w("adv-crash:chain-shift-off", Pt(n=1, r=1, ii=0, b={1: 1}),
  lambda P: S(lambda j: P.b[P.ii + j], 0, P.r), lambda P: S(lambda j: P.b[j], P.ii, P.ii + P.r - 1))
w("adv-crash:reuse-i-count", Pt(n=1, i=1), lambda P: P.i * S(lambda i: 1, 0, P.n),
  lambda P: P.i * P.n)
w("adv-crash:sincos-minus", Pt(t=F(0)), lambda P: sin(P.t) ** 2 - cos(P.t) ** 2, lambda P: 1)
w("adv-crash:cos-vs-t", Pt(t=F(0)), lambda P: cos(P.t), lambda P: P.t)
w("adv-crash:log1p-one", Pt(t=F(0)), lambda P: log(1 + P.t), lambda P: 1)
w("adv-crash:sqrt-abs", Pt(t=F(1)), lambda P: sqrt(P.t**2), lambda P: -P.t)
w("adv-crash:exp-vs-2cos", Pt(t=F(0)), lambda P: exp(P.t), lambda P: 2 * cos(P.t))
w("adv-crash:nested-count-wrong", Pt(n=1),
  lambda P: S(lambda k: S(lambda j: 1, 0, k), 0, P.n), lambda P: (P.n + 1) ** 2)
w("adv-crash:lower-i-reflect-off", Pt(n=0, i=0, b={-1: 1}),
  lambda P: S(lambda j: P.b[j], P.i, P.n), lambda P: S(lambda j: P.b[P.n - j], 0, P.n - P.i + 1))
w("adv-crash:hockey-off", Pt(n=1, i=1), lambda P: S(lambda j: C(j, P.i), P.i, P.n),
  lambda P: C(P.n + 1, P.i))
w("adv-crash:swap-triangle-wrong", Pt(n=1, c={(1, 0): 1}),
  lambda P: S(lambda j: S(lambda k: P.c[(j, k)], 0, j), 0, P.n),
  lambda P: S(lambda k: S(lambda j: P.c[(j, k)], 0, k), 0, P.n))
w("adv-crash:pow-cancel-t0", Pt(n=1, t=F(0)), lambda P: pw(P.t, P.n) * pw(P.t, -P.n),
  lambda P: 1)
w("adv-crash:latex-n-over-n", Pt(n=0), lambda P: dv(P.n, P.n), lambda P: 1)
w("adv-crash:const-binom-neg", Pt(), lambda P: C(-1, 0), lambda P: 1)
w("adv-crash:const-binom-negneg", Pt(), lambda P: C(-1, -1), lambda P: 1)
w("adv-crash:const-karr", Pt(), lambda P: S(lambda j: 1, 3, 0), lambda P: -2)
w("adv-crash:const-fact0", Pt(), lambda P: fact(0), lambda P: 0)

# ---- adv-bern (bernstein.claims.toml) ----
w("adv-bern:pascal-n0", Pt(n=0, i=0), lambda P: C(P.n, P.i),
  lambda P: C(P.n - 1, P.i) + C(P.n - 1, P.i - 1))
w("adv-bern:bern-rec-n0", Pt(n=0, i=0, t=F(0)), lambda P: B(P.i, P.n, P.t),
  lambda P: (1 - P.t) * B(P.i, P.n - 1, P.t) + P.t * B(P.i - 1, P.n - 1, P.t))
w("adv-bern:elevate-off", Pt(n=0, i=0, t=F(0)), lambda P: B(P.i, P.n, P.t),
  lambda P: dv(P.n - P.i, P.n + 1) * B(P.i, P.n + 1, P.t)
  + dv(P.i + 1, P.n + 1) * B(P.i + 1, P.n + 1, P.t))
w("adv-bern:unity-short", Pt(n=0, t=F(0)), lambda P: S(lambda j: B(j, P.n, P.t), 0, P.n - 1),
  lambda P: 1)
w("adv-bern:unity-tail-sign", Pt(n=1, t=F(0)), lambda P: S(lambda j: B(j, P.n, P.t), 1, P.n),
  lambda P: 1 - pw(P.t, P.n))
w("adv-bern:symmetry-wrong", Pt(n=1, i=0, t=F(0)), lambda P: B(P.i, P.n, P.t),
  lambda P: B(P.i, P.n, 1 - P.t))
w("adv-bern:sign-err", Pt(n=1, i=1, t=F(1)),
  lambda P: B(P.i, P.n, P.t) - (1 - P.t) * B(P.i, P.n - 1, P.t),
  lambda P: -P.t * B(P.i - 1, P.n - 1, P.t))
w("adv-bern:product-b12-off", Pt(n=0, i=0, t=h), lambda P: B(P.i, P.n, P.t) * B(1, 2, P.t),
  lambda P: 2 * dv(C(P.n, P.i), C(P.n + 2, P.i)) * B(P.i + 1, P.n + 2, P.t))
w("adv-bern:partial-domain-fact", Pt(n=0, i1=1, t=h), lambda P: B(P.i1, P.n, P.t),
  lambda P: dv(fact(P.n), fact(P.i1) * fact(P.n - P.i1)) * pw(P.t, P.i1) * pw(1 - P.t, P.n - P.i1))
w("adv-bern:mean-off", Pt(n=0, t=F(1)), lambda P: S(lambda j: B(j, P.n, P.t) * j, 0, P.n),
  lambda P: (P.n - 1) * P.t)
w("adv-bern:second-moment-wrong", Pt(n=1, t=F(1)),
  lambda P: S(lambda j: B(j, P.n, P.t) * j * (j - 1), 0, P.n), lambda P: P.n**2 * P.t**2)
w("adv-bern:i1-ratio-swap", Pt(n=1, i1=0), lambda P: C(P.n, P.i1) * (P.n - P.i1 + 1),
  lambda P: C(P.n, P.i1 - 1) * P.i1)
w("adv-bern:fact20-off", Pt(n=0), lambda P: dv(fact(P.n + 20), fact(P.n + 18)),
  lambda P: (P.n + 20) * (P.n + 18))
w("adv-bern:three-n-off", Pt(n=0), lambda P: C(3 * P.n, P.n), lambda P: C(3 * P.n, 2 * P.n + 1))
w("adv-bern:fact30-off", Pt(n=0), lambda P: dv(fact(P.n + 30), fact(P.n + 29)), lambda P: P.n + 29)
w("adv-bern:fact-square", Pt(n=1), lambda P: fact(P.n) * fact(P.n), lambda P: fact(2 * P.n))
w("adv-bern:vandermonde-shift", Pt(n=1), lambda P: S(lambda j: C(P.n, j) * C(P.n, j + 1), 0, P.n),
  lambda P: C(2 * P.n, P.n))
w("adv-bern:curve-reverse-wrong", Pt(n=1, t=F(0), b={0: 1}),
  lambda P: S(lambda j: P.b[j] * B(j, P.n, P.t), 0, P.n),
  lambda P: S(lambda j: P.b[P.n - j] * B(j, P.n, P.t), 0, P.n))
w("adv-bern:curve-elevate-off", Pt(n=0, t=F(0), b={0: 1}),
  lambda P: S(lambda j: P.b[j] * B(j, P.n, P.t), 0, P.n),
  lambda P: S(lambda j: (dv(j, P.n) * P.b[j - 1] + (1 - dv(j, P.n)) * P.b[j]) * B(j, P.n + 1, P.t),
              0, P.n + 1))
w("adv-bern:endpoint-wrong", Pt(n=1, b={1: 1}), lambda P: S(lambda j: P.b[j] * B(j, P.n, 1), 0, P.n),
  lambda P: P.b[0])

# ---- adv-load (loadcrash.claims.toml) ----
w("adv-load:bern-product-sq", Pt(n=1, i=0, t=F(0)),
  lambda P: B(P.i, P.n, P.t) * B(P.i, P.n, 1 - P.t), lambda P: B(P.i, P.n, P.t) ** 2)
w("adv-load:binom-sq", Pt(n=2, i=1), lambda P: C(P.n, P.i) ** 2, lambda P: C(2 * P.n, 2 * P.i))
w("adv-load:bern-sq-unity", Pt(n=1, t=h), lambda P: S(lambda j: B(j, P.n, P.t) ** 2, 0, P.n),
  lambda P: 1)

# ---- adv-combo (compound.claims.toml) ----
w("adv-combo:box-tiny", Pt(n=13, t=F(1)), lambda P: C(P.n, 13) * P.t + P.t, lambda P: P.t)
w("adv-combo:karr-tiny-count", Pt(n=0), lambda P: S(lambda j: E(-60), 1, P.n - 1),
  lambda P: (P.n - 1) * E(-60))
w("adv-combo:karr-tiny-points", Pt(n=0, b={0: 1}), lambda P: S(lambda j: E(-60) * P.b[j], 1, P.n - 1),
  lambda P: E(-60) * (S(lambda j: P.b[j], 0, P.n) - P.b[0] - P.b[P.n]))
w("adv-combo:karr-tiny-const", Pt(t=F(1)), lambda P: S(lambda j: E(-60) * pw(P.t, j), 3, 0),
  lambda P: -E(-60) * (P.t + P.t**2))
w("adv-combo:binom-pole-cancel", Pt(n=0, i=0),
  lambda P: dv(C(P.n, P.i), C(P.n, P.i + 1)) * C(P.n, P.i + 1), lambda P: C(P.n, P.i))
w("adv-combo:fact-n-cancel", Pt(n=0), lambda P: fact(P.n - 1) * P.n, lambda P: fact(P.n))
w("adv-combo:bern-box-tiny", Pt(n=13, t=F(1)),
  lambda P: S(lambda j: B(j, P.n, P.t) * C(j, 13), 0, P.n) * E(-60), lambda P: 0)
w("adv-combo:pole-box", Pt(n=13), lambda P: dv(P.n - 13, P.n - 13), lambda P: 1)
w("adv-combo:twot-box", Pt(n=13, t=F(0)), lambda P: dv(2 * P.t - 1, 2 * P.t - 1) + C(P.n, 13),
  lambda P: 1)
w("adv-combo:karr-tiny-shift5", Pt(n=0, t=h), lambda P: S(lambda j: E(-60) * pw(P.t, j), 5, P.n) * (1 - P.t),
  lambda P: E(-60) * (pw(P.t, 5) - pw(P.t, P.n + 1)))

# ---- adv-hard (hard.claims.toml) ----
ROOT_WITNESSES.update({
    "adv-hard:irr-pole-t": (Pt(), "t", F(0), F(1), "t**2 - 1/2", lambda P: P.t**2 - h),
    "adv-hard:irr-pole-cubic": (Pt(), "t", F(0), F(1), "t**3 - 3*t + 1",
                                lambda P: P.t**3 - 3 * P.t + 1),
    "adv-hard:irr-pole-two-roots": (Pt(), "t", F(0), h, "t**2 - t + 1/5",
                                    lambda P: P.t**2 - P.t + F(1, 5)),
    "adv-hard:irr-pole-positive": (Pt(), "p", F(1), F(2), "p**2 - 2", lambda P: P.p**2 - 2),
    "adv-hard:irr-pole-real": (Pt(), "y", F(1), F(2), "y**2 - 3", lambda P: P.y**2 - 3),
    "adv-hard:irr-pole-s": (Pt(), "s", F(1, 4), F(3, 4), "s**2 - 1/2", lambda P: P.s**2 - h),
})
w("adv-hard:two-deg-26", Pt(n=13, m=13), lambda P: C(P.n + P.m, 26), lambda P: 0)
w("adv-hard:two-deg-far", Pt(n=13, m=13), lambda P: C(P.n, 13) * C(P.m, 13), lambda P: 0)
w("adv-hard:two-deg-vandermonde-cut", Pt(n=13, m=0),
  lambda P: S(lambda j: C(P.n, j) * C(P.m, 13 - j), 0, 12), lambda P: C(P.n + P.m, 13))
w("adv-hard:parity-sq-wrong", Pt(n=1, i=1), lambda P: pw(-1, P.i**2), lambda P: 1)
w("adv-hard:pow-cancel-t", Pt(n=1, i=0, t=F(1)),
  lambda P: pw(1 - P.t, P.n - P.i) * pw(1 - P.t, P.i - P.n), lambda P: 1)
w("adv-hard:zero-pow-n-1", Pt(n=0), lambda P: pw(0, P.n - 1) * 0, lambda P: pw(0, P.n))
w("adv-hard:sum-upper-quad-karr", Pt(n=1), lambda P: S(lambda j: 1, 0, P.n * (P.n - 3)),
  lambda P: P.n * (P.n - 3) + 1)
w("adv-hard:shadow-sum-wrong", Pt(n=2), lambda P: S(lambda j: S(lambda k: k, 0, j), 0, P.n),
  lambda P: dv(P.n * (P.n + 1), 2))
w("adv-hard:div-tail", Pt(n=0, t=h),
  lambda P: dv(S(lambda j: B(j, P.n, P.t), 1, P.n), S(lambda j: B(j, P.n, P.t), 1, P.n)),
  lambda P: 1)
w("adv-hard:points-binom13", Pt(n=13, b={13: 1}),
  lambda P: S(lambda j: P.b[j] * C(j, 13) * C(13, j), 0, P.n), lambda P: 0)
w("adv-hard:points-shift-neg-off", Pt(n=0, b={-4: 1}), lambda P: S(lambda j: P.b[j - 5], 0, P.n),
  lambda P: S(lambda j: P.b[j], -5, P.n - 4))
w("adv-hard:points-ind30", Pt(n=30, t=F(0), b={1: 1}),
  lambda P: S(lambda j: P.b[j] * B(j, P.n, P.t), 0, P.n),
  lambda P: S(lambda j: P.b[j] * B(j, P.n, P.t), 0, P.n) + pw(0, (P.n - 30) ** 2) * (P.b[1] - P.b[0]))
w("adv-hard:points-two-deg-off", Pt(n=0, m=0, b={0: 1}), lambda P: S(lambda j: P.b[j], 0, P.n + P.m),
  lambda P: S(lambda j: P.b[j], 0, P.n) + S(lambda j: P.b[j], P.n, P.n + P.m))

# ---- adv-far (far.claims.toml) ----
BIG = F(1, 1000003)
w("adv-far:binom200", Pt(n=200), lambda P: C(P.n, 200), lambda P: 0)
w("adv-far:pole500", Pt(n=500), lambda P: dv(P.n - 500, P.n - 500), lambda P: 1)
w("adv-far:ind1000", Pt(n=1000), lambda P: pw(0, (P.n - 1000) ** 2), lambda P: 0)
w("adv-far:points-ind100", Pt(n=100, b={100: 1}),
  lambda P: S(lambda j: P.b[j] * C(j, 100) * C(100, j), 0, P.n), lambda P: 0)
w("adv-far:rational-pole-big-den", Pt(t=BIG), lambda P: dv(P.t - BIG, P.t - BIG), lambda P: 1)
w("adv-far:rational-pole-scaled", Pt(t=BIG), lambda P: dv((1000003 * P.t - 1) * P.t, 1000003 * P.t - 1),
  lambda P: P.t)
w("adv-far:sum-pole-far", Pt(n=20), lambda P: S(lambda j: dv(1, j - 20), 0, P.n) * 0, lambda P: 0)
w("adv-far:sum-pole-n1", Pt(n=0), lambda P: S(lambda j: dv(1, j - P.n - 1), 0, P.n + 1),
  lambda P: -S(lambda k: dv(1, k + 1), 0, P.n))
w("adv-far:points-coef-pole20", Pt(n=20, b={0: 1}),
  lambda P: S(lambda j: dv(P.b[j] * (P.n - 20), P.n - 20), 0, P.n), lambda P: S(lambda j: P.b[j], 0, P.n))
w("adv-far:neg-upper-generalized", Pt(n=0, i=0), lambda P: C(-P.n - 1, P.i),
  lambda P: pw(-1, P.i) * C(P.n + P.i, P.i))
w("adv-far:p-pole", Pt(p=F(1)), lambda P: dv(P.p, P.p - 1) * (P.p - 1), lambda P: P.p)
w("adv-far:t-pole-points", Pt(n=0, t=F(1, 3), b={0: 1}),
  lambda P: dv(S(lambda j: P.b[j] * B(j, P.n, P.t), 0, P.n) * (3 * P.t - 1), 3 * P.t - 1),
  lambda P: S(lambda j: P.b[j] * B(j, P.n, P.t), 0, P.n))

# ---- adv-induct (induction.claims.toml) ----
w("adv-induct:alt-n0", Pt(n=0), lambda P: S(lambda k: pw(-1, k) * C(P.n, k), 0, P.n), lambda P: 0)
w("adv-induct:bern-tail-n0", Pt(n=0, t=h), lambda P: S(lambda j: B(j, P.n, P.t), 1, P.n),
  lambda P: 1 - pw(1 - P.t, P.n) + pw(0, P.n) * P.t)
w("adv-induct:upto-n-minus-1", Pt(n=0), lambda P: S(lambda k: C(P.n, k), 0, P.n - 1),
  lambda P: pw(2, P.n))
w("adv-induct:upper-summation-from-i1", Pt(n=0, i=0),
  lambda P: S(lambda k: C(k, P.i), P.i + 1, P.n), lambda P: C(P.n + 1, P.i + 1))
w("adv-induct:fact-ratio-n1", Pt(n=0),
  lambda P: S(lambda k: dv(fact(P.n), fact(k) * fact(P.n - k)), 0, P.n + 1), lambda P: pw(2, P.n))
w("adv-induct:gauss-cubic", Pt(n=3), lambda P: S(lambda k: k, 0, P.n),
  lambda P: dv(P.n * (P.n + 1), 2) + dv(P.n * (P.n - 1) * (P.n - 2), 6))
w("adv-induct:past12-two-power", Pt(n=13), lambda P: S(lambda k: C(P.n, k), 0, P.n),
  lambda P: pw(2, P.n) - C(P.n, 13))
w("adv-induct:past12-pole-telescope", Pt(n=14),
  lambda P: S(lambda k: dv(1, (k - 15) * (k - 14)), 0, P.n), lambda P: -F(1, 15) - dv(1, P.n - 14))
w("adv-induct:past12-cancel-pole20", Pt(n=20),
  lambda P: S(lambda k: dv(1, k - 20) + 1, 0, P.n) - S(lambda k: dv(1, k - 20), 0, P.n),
  lambda P: P.n + 1)
w("adv-induct:past12-shrinking", Pt(n=13), lambda P: S(lambda k: 1, 0, 11 - P.n), lambda P: 12 - P.n)
w("adv-induct:geom-pole-x1", Pt(n=0, x=F(1)), lambda P: S(lambda k: pw(P.x, k), 0, P.n),
  lambda P: dv(1 - pw(P.x, P.n + 1), 1 - P.x))
w("adv-induct:neg-gauss-karr", Pt(n=-2), lambda P: S(lambda k: k, 0, P.n),
  lambda P: dv(P.n * (P.n + 1), 2))
w("adv-induct:n-as-sum-var-wrong", Pt(n=1), lambda P: S(lambda m: m, 0, P.n),
  lambda P: P.n * (P.n + 1))
w("adv-induct:shadow-mixed", Pt(n=1, i=1, x=F(0)),
  lambda P: S(lambda j: C(P.n, j) * pw(P.x, j), 0, P.n) * pw(P.x, P.i), lambda P: pw(1 + P.x, P.n))
w("adv-induct:capture-names-wrong", Pt(n=1),
  lambda P: S(lambda j: j, 0, P.n) + S(lambda l: S(lambda j: P.n * l, 0, l), 0, P.n),
  lambda P: S(lambda j: j, 0, P.n) + S(lambda l: S(lambda j: P.n * j, 0, l), 0, P.n))
