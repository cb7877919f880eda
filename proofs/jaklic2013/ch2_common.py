r"""jaklic2013 chapter 2 (Poglavje 2): points and vectors, affine maps, linear interpolation,

This module holds the notation, domains and encodings of the chapter; its claims are in ``ch2``.
barycentric coordinates and ratios, piecewise linear interpolation, Menelaus' theorem.

Claims, in the order of the text:

* 2.1 ``translation`` (b + w) - (a + w) = b - a; ``eq2.1`` (2.1) a barycentric combination is a
  point (translating every b_j by w translates b by w); ``eq2.1/point-plus-vector``
  b = b_0 + sum_{j>=1} alpha_j (b_j - b_0); ``centroid`` g = a/3 + b/3 + c/3 is barycentric;
  ``masses`` b = sum m_j b_j / sum m_j has weights summing to 1; ``convex-hull`` the convex hull
  is convex; ``zero-sum`` weights summing to 0 give a vector, with ``zero-sum/step1``,
  ``zero-sum/step2`` the two printed lines of its proof;
* 2.2 ``eq2.2`` maps (2.2) preserve barycentric combinations, ``eq2.2/step1`` .. ``step4`` the
  four lines of the proof; ``affine/midpoint-centroid`` midpoints and centroids map to midpoints
  and centroids;
  ``affine/decomposition`` every affine map is a sequence of translations, rotations, shears
  and scalings (NUMERIC_ONLY);
* 2.3 ``eq2.3`` (2.3) is a barycentric combination through a and b, t = (1-t) 0 + t 1;
  ``eq2.3/affine-images`` a, x, b are the images of 0, t, 1; ``thm1`` (Izrek 1) linear
  interpolation is affine; ``thm1/invariance`` Phi((1-t)a + tb) = (1-t)Phi a + t Phi b;
  ``eq2.4`` (2.4) with alpha = 1 - t, beta = t; ``bary-dist`` alpha, beta as signed distance
  quotients; ``eq2.5`` (2.5) the ratio does not depend on the orientation of the line;
  ``eq2.5/infinity`` x = b; ``eq2.6``; ``eq2.7``;
* 2.4 ``eq2.8`` (2.8) the polygon interpolates; ``eq2.9`` (2.9); ``eq2.10/segment`` a plane
  meets a segment in an affine function of the parameter; ``eq2.10`` (2.10) variation
  diminishing (uses the intermediate value theorem, cited);
* 2.5 ``thm2/proof/step1`` the two segments meet at c = (1-s)a_t + s b_t = (1-t)a_s + t b_s;
  ``thm2/proof/step2`` p1, a_t, a_s, p2 and p2, b_t, b_s, p3 are the images of 0, t, s, 1;
  ``eq2.11``, ``eq2.12``; ``thm2`` (Izrek 2, Menelaus); ``rem1`` (Opomba 1);
  ``eq2.13`` the classical form.

Points of R^3 are 3-vectors of coordinate symbols where a map A x + v or a Euclidean distance
enters, and one scalar symbol per point where the claim is linear in the points.  Signed
distances along a line with direction d are dist(p, q) = (q - p).d / |d|.
"""

from __future__ import annotations

import mpmath
import sympy as sp

from casteljau import numeric as nm
from casteljau.model.claim import Interval, Natural, Real
from casteljau.strategies import affine_sums as h
from casteljau.strategies.affine_sums import LinearSolveNZ
from casteljau.strategies.core import PolyIdentity
from casteljau.strategies.rational import AllOf

from .common import j, n, s, t

SEC = "Poglavje 2"
alpha = sp.IndexedBase("alpha")
beta_ = sp.IndexedBase("beta")
mass = sp.IndexedBase("m")
aj = sp.IndexedBase("a")  # the points a_j of (2.2), scalar (one per coordinate below)
sj = sp.IndexedBase("s")  # real numbers s_j (Izrek 1)
lam, mu_ = sp.symbols("lambda mu", real=True)
al, be = sp.symbols("alpha beta", real=True)
w0 = sp.Symbol("w", real=True)
KK = sp.Symbol("k", integer=True)


def vec3(name: str) -> sp.Matrix:
    return sp.Matrix(sp.symbols(f"{name}x {name}y {name}z", real=True))


def coords(*vs: sp.Matrix) -> tuple[sp.Symbol, ...]:
    return tuple(c for v in vs for c in v)


A = sp.Matrix(3, 3, sp.symbols("A11 A12 A13 A21 A22 A23 A31 A32 A33", real=True))
V = vec3("v")
PA, PB, PC, PW, PX = vec3("a"), vec3("b"), vec3("c"), vec3("w"), vec3("x")
P1, P2, P3 = vec3("p1"), vec3("p2"), vec3("p3")
NRM = vec3("nrm")
delta = sp.Symbol("delta", real=True)
sa, sb, sc, sw, sx, q1, q2, q3 = sp.symbols("a b c w x p1 p2 p3", real=True)  # scalar points
AX = [sp.IndexedBase(f"a{k}") for k in "xyz"]  # coordinates of the points a_j of (2.2)


def Phi(x: sp.Matrix) -> sp.Matrix:
    """(2.2): Phi x = A x + v."""
    return A * x + V


def sdist(p: sp.Matrix, q: sp.Matrix, d: sp.Matrix) -> sp.Expr:
    return (q - p).dot(d) / sp.sqrt(d.dot(d))


def ratio_defined(a: sp.Matrix, x: sp.Matrix, bb: sp.Matrix) -> tuple[sp.Expr, ...]:
    """Where (2.5) is defined: a != b (a line) and x != b (``dist(x, b) != 0``), as nonzero
    hypotheses."""
    d = bb - a
    return (d.dot(d), (bb - x).dot(d))


def ratio(a: sp.Matrix, x: sp.Matrix, bb: sp.Matrix) -> sp.Expr:
    """(2.5) ratio(a, x, b) = dist(a, x) / dist(x, b) on the line oriented from a to b."""
    d = bb - a
    return sdist(a, x, d) / sdist(x, bb, d)


def vecsum(f, lo: int = 0) -> sp.Matrix:
    """sum_{j=lo}^n f(j) for a 3-vector summand, componentwise."""
    return sp.Matrix([sp.Sum(f(j)[k], (j, lo, n)) for k in range(3)])


def avec(idx) -> sp.Matrix:
    return sp.Matrix([X[idx] for X in AX])


def per_component(lhs: sp.Matrix, rhs: sp.Matrix, cont: tuple, **kw) -> AllOf:
    return AllOf(tuple(PolyIdentity(a, c, cont, **kw) for a, c in zip(lhs, rhs, strict=True)))


def eq(lhs, rhs):
    if isinstance(lhs, sp.MatrixBase):
        return sp.Eq(sp.ImmutableMatrix(lhs), sp.ImmutableMatrix(rhs), evaluate=False)
    return sp.Eq(lhs, rhs, evaluate=False)


# -- symbol domains ---------------------------------------------------------------------------
def reals(*syms) -> dict:
    return {x: Real() for x in syms}


N0 = {n: Natural(0)}
ALPHA0 = {alpha[0]: 1 - sp.Sum(alpha[j], (j, 1, n))}  # sum_{j=0}^n alpha_j = 1
ALPHA0_ZERO = {alpha[0]: -sp.Sum(alpha[j], (j, 1, n))}  # sum_{j=0}^n alpha_j = 0
BETA0 = {beta_[0]: 1 - sp.Sum(beta_[j], (j, 1, n))}


# -- numeric encodings (mpmath and casteljau.numeric only) -----------------------------------
def _weights(rng, count: int, total: int = 1) -> list:
    """count + 1 random weights alpha_0..alpha_count summing to ``total``."""
    rest = [h.mrand(rng) for _ in range(count)]
    return [total - sum(rest, mpmath.mpf(0)), *rest]


def _pts(rng, count: int) -> list:
    return [h.vec(rng) for _ in range(count)]


def _comb(ws, ps) -> list:
    return h.add(*[h.scale(w, p) for w, p in zip(ws, ps, strict=True)])


def _num_translation(S):
    a, bb, w = [S.ax, S.ay, S.az], [S.bx, S.by, S.bz], [S.wx, S.wy, S.wz]
    return h.sub(h.add(bb, w), h.add(a, w)), h.sub(bb, a)


def _num_eq21(S):
    rng = h.mrng(S)
    ws, ps, w = _weights(rng, S.n), _pts(rng, S.n + 1), h.vec(rng)
    return _comb(ws, [h.add(p, w) for p in ps]), h.add(_comb(ws, ps), w)


def _num_eq21_ppv(S):
    rng = h.mrng(S)
    ws, ps = _weights(rng, S.n), _pts(rng, S.n + 1)
    rhs = h.add(ps[0], *[h.scale(ws[k], h.sub(ps[k], ps[0])) for k in range(1, S.n + 1)])
    return _comb(ws, ps), rhs


def _num_centroid(S):
    a, bb, c = [S.ax, S.ay, S.az], [S.bx, S.by, S.bz], [S.cx, S.cy, S.cz]
    w = [S.wx, S.wy, S.wz]
    g = [(x + y + z) / 3 for x, y, z in zip(a, bb, c, strict=True)]
    gw = [(x + y + z) / 3 for x, y, z in zip(h.add(a, w), h.add(bb, w), h.add(c, w), strict=True)]
    return gw, h.add(g, w)


def _num_masses(S):
    rng = h.mrng(S)
    ms = [nm.to_mpf(nm.random_rational(rng, "1/10", 5)) for _ in range(S.n + 1)]
    total = sum(ms)
    return sum(x / total for x in ms), 1


def _num_convex(S):
    rng = h.mrng(S)
    raw_a = [nm.to_mpf(nm.random_rational(rng)) + mpmath.mpf(1) / 1000 for _ in range(S.n + 1)]
    raw_b = [nm.to_mpf(nm.random_rational(rng)) + mpmath.mpf(1) / 1000 for _ in range(S.n + 1)]
    aa, bb = [x / sum(raw_a) for x in raw_a], [x / sum(raw_b) for x in raw_b]
    lm = getattr(S, "lambda")
    g = [lm * x + (1 - lm) * y for x, y in zip(aa, bb, strict=True)]
    ps = _pts(rng, S.n + 1)
    lhs = (sum(g), min(min(g), 0), *_comb(g, ps))
    rhs = (1, 0, *h.add(h.scale(lm, _comb(aa, ps)), h.scale(1 - lm, _comb(bb, ps))))
    return lhs, rhs


def _num_zero_sum(S):
    rng = h.mrng(S)
    ws, ps, w = _weights(rng, S.n, total=0), _pts(rng, S.n + 1), h.vec(rng)
    return _comb(ws, [h.add(p, w) for p in ps]), _comb(ws, ps)


def _num_zero_step1(S):
    rng = h.mrng(S)
    ws, ps = _weights(rng, S.n, total=0), _pts(rng, S.n + 1)
    rhs = h.add(
        h.scale(-sum(ws[1:], mpmath.mpf(0)), ps[0]), *[h.scale(ws[k], ps[k]) for k in range(1, S.n + 1)]
    )
    return _comb(ws, ps), rhs


def _num_zero_step2(S):
    rng = h.mrng(S)
    ws, ps = _weights(rng, S.n, total=0), _pts(rng, S.n + 1)
    lhs = h.add(
        h.scale(-sum(ws[1:], mpmath.mpf(0)), ps[0]), *[h.scale(ws[k], ps[k]) for k in range(1, S.n + 1)]
    )
    rhs = h.add([0, 0, 0], *[h.scale(ws[k], h.sub(ps[k], ps[0])) for k in range(1, S.n + 1)])
    return lhs, rhs


def _mat(rng) -> list:
    return [h.vec(rng) for _ in range(3)]


def _phi(Am, v, x):
    return h.add(h.matvec(Am, x), v)


def _num_eq22(step: int):
    def fn(S):
        rng = h.mrng(S)
        ws, ps, Am, v = _weights(rng, S.n), _pts(rng, S.n + 1), _mat(rng), h.vec(rng)
        x = _comb(ws, ps)
        lines = [
            _phi(Am, v, x),
            h.add(h.matvec(Am, x), v),
            h.add(_comb(ws, [h.matvec(Am, p) for p in ps]), _comb(ws, [v] * len(ps))),
            _comb(ws, [h.add(h.matvec(Am, p), v) for p in ps]),
            _comb(ws, [_phi(Am, v, p) for p in ps]),
        ]
        if step == 0:
            return lines[0], lines[4]
        return lines[step - 1], lines[step]

    return fn


def _num_mid(S):
    rng = h.mrng(S)
    Am, v, (a, bb, c) = _mat(rng), h.vec(rng), _pts(rng, 3)
    mid = h.scale(mpmath.mpf(1) / 2, h.add(a, bb))
    g = h.scale(mpmath.mpf(1) / 3, h.add(a, bb, c))
    f = [_phi(Am, v, p) for p in (a, bb, c)]
    return (
        (*_phi(Am, v, mid), *_phi(Am, v, g)),
        (*h.scale(mpmath.mpf(1) / 2, h.add(f[0], f[1])), *h.scale(mpmath.mpf(1) / 3, h.add(*f))),
    )


def _num_decomp(S):
    """A random A (every other sample singular, a parallel projection-like map), its SVD made
    into rotation * diagonal * rotation (a reflection moved into the scaling)."""
    rng = h.mrng(S)
    rows = _mat(rng)
    if int(S.n) % 2:
        rows[2] = h.add(rows[0], h.scale(h.mrand(rng), rows[1]))
    Am = mpmath.matrix(rows)
    U, sv, Vt = mpmath.svd_r(Am)
    dg = [sv[k] for k in range(3)]
    if mpmath.det(U) < 0:
        U[:, 0] = -U[:, 0]
        dg[0] = -dg[0]
    if mpmath.det(Vt) < 0:
        Vt[0, :] = -Vt[0, :]
        dg[0] = -dg[0]
    D = mpmath.diag(dg)
    x, v = mpmath.matrix([S.xx, S.xy, S.xz]), mpmath.matrix(h.vec(rng))
    composed = U * (D * (Vt * x)) + v  # rotation, scaling, rotation, then translation
    I3 = mpmath.eye(3)
    ortho = list(U.T * U - I3) + list(Vt * Vt.T - I3)
    lhs = (*list(U * D * Vt - Am), *ortho, mpmath.det(U), mpmath.det(Vt), *list(composed))
    rhs = (*[0] * 9, *[0] * 18, 1, 1, *list(Am * x + v))
    return lhs, rhs


def _num_eq23(S):
    a, bb = [S.ax, S.ay, S.az], [S.bx, S.by, S.bz]
    return ((1 - S.t) + S.t, (1 - S.t) * 0 + S.t * 1, *h.lerp(a, bb, 0), *h.lerp(a, bb, 1)), (1, S.t, *a, *bb)


def _num_images(S):
    a, bb = [S.ax, S.ay, S.az], [S.bx, S.by, S.bz]
    x = h.add(h.scale(1 - S.t, a), h.scale(S.t, bb))
    return (*h.lerp(a, bb, 0), *h.lerp(a, bb, S.t), *h.lerp(a, bb, 1)), (*a, *x, *bb)


def _num_thm1(S):
    rng = h.mrng(S)
    a, bb = h.vec(rng), h.vec(rng)
    ws, ss = _weights(rng, S.n), [h.mrand(rng) for _ in range(S.n + 1)]
    x = sum(w * y for w, y in zip(ws, ss, strict=True))
    return h.lerp(a, bb, x), _comb(ws, [h.lerp(a, bb, y) for y in ss])


def _num_thm1_inv(S):
    rng = h.mrng(S)
    Am, v = _mat(rng), h.vec(rng)
    a, bb = [S.ax, S.ay, S.az], [S.bx, S.by, S.bz]
    return _phi(Am, v, h.lerp(a, bb, S.t)), h.lerp(_phi(Am, v, a), _phi(Am, v, bb), S.t)


def _num_eq24(S):
    a, bb = [S.ax, S.ay, S.az], [S.bx, S.by, S.bz]
    al_, be_ = 1 - S.t, S.t
    return (*h.lerp(a, bb, S.t), al_ + be_), (*h.add(h.scale(al_, a), h.scale(be_, bb)), 1)


def _num_bary_dist(S):
    a, bb = [S.ax, S.ay, S.az], [S.bx, S.by, S.bz]
    x = h.add(h.scale(1 - S.beta, a), h.scale(S.beta, bb))
    d = h.sub(bb, a)
    return (
        (h.sdist(x, bb, d) / h.sdist(a, bb, d), h.sdist(a, x, d) / h.sdist(a, bb, d)),
        (1 - S.beta, S.beta),
    )


def _num_eq25(S):
    a, bb = [S.ax, S.ay, S.az], [S.bx, S.by, S.bz]
    x = h.add(h.scale(1 - S.beta, a), h.scale(S.beta, bb))
    d = h.sub(a, bb)  # the opposite orientation
    return h.ratio(a, x, bb), h.sdist(a, x, d) / h.sdist(x, bb, d)


def _num_eq25_inf(S):
    a, bb = [S.ax, S.ay, S.az], [S.bx, S.by, S.bz]
    d = h.sub(bb, a)
    x = h.lerp(a, bb, 1)
    return (h.sdist(x, bb, d), h.sdist(a, x, d) ** 2), (0, h.dot(d, d))


def _num_eq26(S):
    a, bb = [S.ax, S.ay, S.az], [S.bx, S.by, S.bz]
    x = h.add(h.scale(1 - S.beta, a), h.scale(S.beta, bb))
    return h.ratio(a, x, bb), S.beta / (1 - S.beta)


def _num_eq27(S):
    rng = h.mrng(S)
    Am, v = _mat(rng), h.vec(rng)
    a, bb = [S.ax, S.ay, S.az], [S.bx, S.by, S.bz]
    x = h.add(h.scale(1 - S.beta, a), h.scale(S.beta, bb))
    return h.ratio(_phi(Am, v, a), _phi(Am, v, x), _phi(Am, v, bb)), S.beta / (1 - S.beta)


def _num_eq28(S):
    a, bb = [S.ax, S.ay, S.az], [S.bx, S.by, S.bz]
    return (*h.lerp(a, bb, 0), *h.lerp(a, bb, 1)), (*a, *bb)


def _num_eq29(S):
    rng = h.mrng(S)
    Am, v = _mat(rng), h.vec(rng)
    a, bb = [S.ax, S.ay, S.az], [S.bx, S.by, S.bz]
    return h.lerp(_phi(Am, v, a), _phi(Am, v, bb), S.s), _phi(Am, v, h.lerp(a, bb, S.s))


def _num_segment(S):
    nrm, a, bb = [S.nrmx, S.nrmy, S.nrmz], [S.ax, S.ay, S.az], [S.bx, S.by, S.bz]

    def f(x):
        return h.dot(nrm, x) - S.delta

    return f(h.lerp(a, bb, S.s)), (1 - S.s) * f(a) + S.s * f(bb)


def _num_cross(S):
    """A random cubic Bezier curve, a random plane through a curve point, the polygon of the
    curve points at i/5: sign changes of the polygon <= sign changes on a grid of the curve
    containing the points i/5 (a lower bound of cross c)."""
    rng = h.mrng(S)
    ctrl = _pts(rng, 4)

    def c(x):
        bs = nm.bernstein_basis(3, x)
        return _comb(bs, ctrl)

    nrm = h.vec(rng)
    delta_ = h.dot(nrm, c(nm.to_mpf(nm.random_rational(rng))))
    m, grid = 5, 400

    def f(x):
        return h.dot(nrm, c(x)) - delta_

    fb = [f(mpmath.mpf(i) / m) for i in range(m + 1)]
    cpl = sum(1 for i in range(m) if fb[i] * fb[i + 1] < 0)
    fc = [f(mpmath.mpf(i) / grid) for i in range(grid + 1)]
    cc = sum(1 for i in range(grid) if fc[i] * fc[i + 1] < 0)
    return min(0, cc - cpl), 0


def _menelaus(S):
    p1, p2, p3 = [S.p1x, S.p1y, S.p1z], [S.p2x, S.p2y, S.p2z], [S.p3x, S.p3y, S.p3z]
    at, as_ = h.lerp(p1, p2, S.t), h.lerp(p1, p2, S.s)
    bt, bs = h.lerp(p2, p3, S.t), h.lerp(p2, p3, S.s)
    # c: the intersection of the lines a_t b_t and a_s b_s, by least squares (normal equations)
    d1, d2, r = h.sub(bt, at), h.sub(bs, as_), h.sub(as_, at)
    M = mpmath.matrix([[h.dot(d1, d1), -h.dot(d1, d2)], [-h.dot(d1, d2), h.dot(d2, d2)]])
    rhs = mpmath.matrix([h.dot(d1, r), -h.dot(d2, r)])
    sol = mpmath.lu_solve(M, rhs)
    c = h.lerp(at, bt, sol[0])
    return dict(
        p1=p1,
        p2=p2,
        p3=p3,
        at=at,
        as_=as_,
        bt=bt,
        bs=bs,
        c=c,
        gap=h.sub(c, h.lerp(as_, bs, sol[1])),
        lam=sol[0],
        mu=sol[1],
    )


def _num_step1(S):
    M = _menelaus(S)
    return (*M["gap"], M["lam"], M["mu"]), (0, 0, 0, S.s, S.t)


def _num_step2(S):
    M = _menelaus(S)
    p1, p2, p3 = M["p1"], M["p2"], M["p3"]
    return (
        (
            *h.lerp(p1, p2, 0),
            *h.lerp(p1, p2, S.t),
            *h.lerp(p1, p2, S.s),
            *h.lerp(p1, p2, 1),
            *h.lerp(p2, p3, 0),
            *h.lerp(p2, p3, S.t),
            *h.lerp(p2, p3, S.s),
            *h.lerp(p2, p3, 1),
        ),
        (*p1, *M["at"], *M["as_"], *p2, *p2, *M["bt"], *M["bs"], *p3),
    )


def _num_eq211(S):
    M = _menelaus(S)
    return h.ratio(M["at"], M["c"], M["bt"]), S.s / (1 - S.s)


def _num_eq212(S):
    M = _menelaus(S)
    return h.ratio(M["as_"], M["c"], M["bs"]), S.t / (1 - S.t)


def _num_thm2(S):
    M = _menelaus(S)
    return (
        (h.ratio(M["at"], M["c"], M["bt"]), h.ratio(M["as_"], M["c"], M["bs"])),
        (S.s / (1 - S.s), S.t / (1 - S.t)),
    )


def _num_rem1(S):
    p1, p2, p3 = S.p1x, S.p2x, S.p3x
    st = (1 - S.t) * ((1 - S.s) * p1 + S.s * p2) + S.t * ((1 - S.s) * p2 + S.s * p3)
    ts = (1 - S.s) * ((1 - S.t) * p1 + S.t * p2) + S.s * ((1 - S.t) * p2 + S.t * p3)
    return st, ts


def _num_eq213(S):
    M = _menelaus(S)
    return (
        h.ratio(M["bs"], M["bt"], M["p2"])
        * h.ratio(M["p2"], M["at"], M["as_"])
        * h.ratio(M["as_"], M["c"], M["bs"])
    ), -1


# -- symbolic objects of the claims ---------------------------------------------------------
X_EQ22 = vecsum(lambda jj: alpha[jj] * avec(jj))  # sum alpha_j a_j
EQ22_LINES = [
    Phi(X_EQ22),
    A * X_EQ22 + V,
    vecsum(lambda jj: alpha[jj] * (A * avec(jj))) + vecsum(lambda jj: alpha[jj] * V),
    vecsum(lambda jj: alpha[jj] * (A * avec(jj) + V)),
    vecsum(lambda jj: alpha[jj] * Phi(avec(jj))),
]

XT = (1 - t) * PA + t * PB  # (2.3)
XB = al * PA + be * PB  # (2.4), alpha + beta = 1
AT, AS = (1 - t) * P1 + t * P2, (1 - s) * P1 + s * P2
BT, BS = (1 - t) * P2 + t * P3, (1 - s) * P2 + s * P3
C_ON_S = (1 - t) * AS + t * BS  # c as a point of the segment a_s b_s
C_ON_T = (1 - s) * AT + s * BT  # c as a point of the segment a_t b_t
PTS_AB = coords(PA, PB)
MEN = coords(P1, P2, P3)
SYM_AB = reals(*PTS_AB)
SYM_MEN = {**reals(*MEN), s: Interval(0, "2/5"), t: Interval("3/5", "9/10")}
MEN_NOTE = (
    "The identity is proved for all values where both sides are defined; s and t are "
    "sampled in the disjoint intervals [0, 2/5] and [3/5, 9/10] so that s != t and "
    "t != 1 (the segments a_t b_t and a_s b_s are distinct for s != t)."
)

# Menelaus, step 1: in barycentric coordinates w.r.t. the noncollinear p1, p2, p3 (unique),
# c = (1 - lam) a_t + lam b_t = (1 - mu) a_s + mu b_s has p1- and p3-coordinates
INTERSECT = LinearSolveNZ(
    equations=((1 - lam) * (1 - t) - (1 - mu_) * (1 - s), lam * t - mu_ * s),
    unknowns=(lam, mu_),
    solution={lam: s, mu_: t},
    nonzero=(s - t,),
)
