r"""jaklic2013 chapter 2 (Poglavje 2): points and vectors, affine maps, linear interpolation,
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
from casteljau.model.claim import Claim, Interval, Kind, Natural, Real, Verdict, awaiting_kernel
from casteljau.strategies import affine_sums as h
from casteljau.strategies.affine_sums import FiniteSumIdentity, LinearSolveNZ, NumericOnly
from casteljau.strategies.core import Box, Nonnegative, PolyIdentity
from casteljau.strategies.rational import AllOf, Deduction

from .common import b, claim, j, n, s, t

__all__ = ["CLAIMS"]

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
    rhs = h.add(h.scale(-sum(ws[1:], mpmath.mpf(0)), ps[0]), *[h.scale(ws[k], ps[k])
                                                                 for k in range(1, S.n + 1)])
    return _comb(ws, ps), rhs


def _num_zero_step2(S):
    rng = h.mrng(S)
    ws, ps = _weights(rng, S.n, total=0), _pts(rng, S.n + 1)
    lhs = h.add(h.scale(-sum(ws[1:], mpmath.mpf(0)), ps[0]), *[h.scale(ws[k], ps[k])
                                                                 for k in range(1, S.n + 1)])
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
    return ((*_phi(Am, v, mid), *_phi(Am, v, g)),
            (*h.scale(mpmath.mpf(1) / 2, h.add(f[0], f[1])),
             *h.scale(mpmath.mpf(1) / 3, h.add(*f))))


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
    return ((1 - S.t) + S.t, (1 - S.t) * 0 + S.t * 1, *h.lerp(a, bb, 0), *h.lerp(a, bb, 1)), (
        1, S.t, *a, *bb)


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
    return ((h.sdist(x, bb, d) / h.sdist(a, bb, d), h.sdist(a, x, d) / h.sdist(a, bb, d)),
            (1 - S.beta, S.beta))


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
    return dict(p1=p1, p2=p2, p3=p3, at=at, as_=as_, bt=bt, bs=bs, c=c,
                gap=h.sub(c, h.lerp(as_, bs, sol[1])), lam=sol[0], mu=sol[1])


def _num_step1(S):
    M = _menelaus(S)
    return (*M["gap"], M["lam"], M["mu"]), (0, 0, 0, S.s, S.t)


def _num_step2(S):
    M = _menelaus(S)
    p1, p2, p3 = M["p1"], M["p2"], M["p3"]
    return ((*h.lerp(p1, p2, 0), *h.lerp(p1, p2, S.t), *h.lerp(p1, p2, S.s), *h.lerp(p1, p2, 1),
             *h.lerp(p2, p3, 0), *h.lerp(p2, p3, S.t), *h.lerp(p2, p3, S.s), *h.lerp(p2, p3, 1)),
            (*p1, *M["at"], *M["as_"], *p2, *p2, *M["bt"], *M["bs"], *p3))


def _num_eq211(S):
    M = _menelaus(S)
    return h.ratio(M["at"], M["c"], M["bt"]), S.s / (1 - S.s)


def _num_eq212(S):
    M = _menelaus(S)
    return h.ratio(M["as_"], M["c"], M["bs"]), S.t / (1 - S.t)


def _num_thm2(S):
    M = _menelaus(S)
    return ((h.ratio(M["at"], M["c"], M["bt"]), h.ratio(M["as_"], M["c"], M["bs"])),
            (S.s / (1 - S.s), S.t / (1 - S.t)))


def _num_rem1(S):
    p1, p2, p3 = S.p1x, S.p2x, S.p3x
    st = (1 - S.t) * ((1 - S.s) * p1 + S.s * p2) + S.t * ((1 - S.s) * p2 + S.s * p3)
    ts = (1 - S.s) * ((1 - S.t) * p1 + S.t * p2) + S.s * ((1 - S.t) * p2 + S.t * p3)
    return st, ts


def _num_eq213(S):
    M = _menelaus(S)
    return (h.ratio(M["bs"], M["bt"], M["p2"]) * h.ratio(M["p2"], M["at"], M["as_"])
            * h.ratio(M["as_"], M["c"], M["bs"])), -1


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
MEN_NOTE = ("The identity is proved for all values where both sides are defined; s and t are "
            "sampled in the disjoint intervals [0, 2/5] and [3/5, 9/10] so that s != t and "
            "t != 1 (the segments a_t b_t and a_s b_s are distinct for s != t).")

# Menelaus, step 1: in barycentric coordinates w.r.t. the noncollinear p1, p2, p3 (unique),
# c = (1 - lam) a_t + lam b_t = (1 - mu) a_s + mu b_s has p1- and p3-coordinates
INTERSECT = LinearSolveNZ(
    equations=((1 - lam) * (1 - t) - (1 - mu_) * (1 - s), lam * t - mu_ * s),
    unknowns=(lam, mu_), solution={lam: s, mu_: t}, nonzero=(s - t,))

CLAIMS: list[Claim] = [
    claim(label="translation", title="vectors are invariant under translations: (b + w) - (a + w) = b - a",
          section=SEC, printed="2.1", where="Na primer, če je a, b tak par",
          statement=eq((PB + PW) - (PA + PW), PB - PA), symbols=reals(*coords(PA, PB, PW)),
          strategy=per_component((PB + PW) - (PA + PW), PB - PA, coords(PA, PB, PW)),
          numeric=_num_translation, expect=Verdict.PROVED_GENERAL),
    claim(label="eq2.1",
          title="(2.1): a barycentric combination (weights summing to 1) is a point: "
                "translating every b_j by w translates b by w", section=SEC, printed="(2.1)",
          where="b = sum alpha_j b_j, sum alpha_j = 1", kind=Kind.DEFINITION,
          statement=eq(sp.Sum(alpha[j] * (b[j] + w0), (j, 0, n)), sp.Sum(alpha[j] * b[j], (j, 0, n)) + w0),
          latex=r"\mathbf{b} = \sum_{j=0}^{n} \alpha_j \mathbf{b}_j,\ \sum_{j=0}^n \alpha_j = 1"
                r"\quad\Rightarrow\quad \sum_{j=0}^{n}\alpha_j(\mathbf{b}_j + \mathbf{w}) = "
                r"\mathbf{b} + \mathbf{w}", symbols=N0,
          strategy=FiniteSumIdentity(sp.Sum(alpha[j] * (b[j] + w0), (j, 0, n)),
                                     sp.Sum(alpha[j] * b[j], (j, 0, n)) + w0, n, ALPHA0), numeric=_num_eq21,
          expect=Verdict.PROVED_GENERAL,
          note="A definition: what is checked is that it defines a point (translation "
               "covariance), for every n; sum alpha_j = 1 enters as alpha_0 = 1 - sum_{j>=1}."),
    claim(label="eq2.1/point-plus-vector", title="(2.1) rewritten: b = b_0 + sum_{j=1}^n alpha_j (b_j - b_0)",
          section=SEC, printed="after (2.1)", where="vendar lahko zapišemo (2.1) kot",
          statement=eq(sp.Sum(alpha[j] * b[j], (j, 0, n)), b[0] + sp.Sum(alpha[j] * (b[j] - b[0]), (j, 1,
                                                                                                    n))),
          symbols=N0,
          strategy=FiniteSumIdentity(sp.Sum(alpha[j] * b[j], (j, 0, n)),
                                     b[0] + sp.Sum(alpha[j] * (b[j] - b[0]), (j, 1, n)), n, ALPHA0),
          numeric=_num_eq21_ppv, expect=Verdict.PROVED_GENERAL),
    claim(label="centroid", title="the centroid g = a/3 + b/3 + c/3 is a barycentric combination (a point)",
          section=SEC, printed="after (2.1)", where="težiščna točka g trikotnika",
          statement=eq((PA + PW) / 3 + (PB + PW) / 3 + (PC + PW) / 3, PA / 3 + PB / 3 + PC / 3 + PW),
          symbols=reals(*coords(PA, PB, PC, PW)),
          strategy=per_component((PA + PW) / 3 + (PB + PW) / 3 + (PC + PW) / 3,
                                 PA / 3 + PB / 3 + PC / 3 + PW, coords(PA, PB, PC, PW)),
          numeric=_num_centroid, expect=Verdict.PROVED_GENERAL,
          note="1/3 + 1/3 + 1/3 = 1: g moves with every translation of a, b, c."),
    claim(label="masses",
          title="the centre of mass b = sum m_j b_j / sum m_j: the weights m_j / sum m_k "
                "sum to 1", section=SEC, printed="after (2.1)",
          where="njihovo težišče v točki b = sum m_j b_j / sum m_j",
          statement=eq(sp.Sum(mass[j] / sp.Sum(mass[KK], (KK, 0, n)), (j, 0, n)), 1), symbols=N0,
          strategy=FiniteSumIdentity(sp.Sum(mass[j] / sp.Sum(mass[KK], (KK, 0, n)), (j, 0, n)),
                                     sp.Integer(1), n, nonzero=(sp.Sum(mass[KK], (KK, 0, n)),)),
          numeric=_num_masses, expect=Verdict.PROVED_GENERAL, note="Masses positive, so sum m_k != 0."),
    claim(label="convex-hull",
          title="the convex hull is convex: lam alpha + (1-lam) beta are convex weights "
                "and give lam sum alpha_j b_j + (1-lam) sum beta_j b_j", section=SEC, printed="2.1",
          where="Konveksna ovojnica je konveksna množica", kind=Kind.INEQUALITY,
          statement=sp.And(eq(sp.Sum(lam * alpha[j] + (1 - lam) * beta_[j], (j, 0, n)), 1),
                           sp.Ge(lam * al + (1 - lam) * be, 0)), symbols={**N0, lam: Interval(0, 1)},
          strategy=AllOf((FiniteSumIdentity(sp.Sum(lam * alpha[j] + (1 - lam) * beta_[j], (j, 0, n)),
                                            sp.Integer(1), n, {**ALPHA0, **BETA0}),
                          Nonnegative((lam * al + (1 - lam) * be,), Box((lam, al, be))),
                          FiniteSumIdentity(sp.Sum((lam * alpha[j] + (1 - lam) * beta_[j]) * b[j],
                                                   (j, 0, n)),
                                            lam * sp.Sum(alpha[j] * b[j], (j, 0, n))
                                            + (1 - lam) * sp.Sum(beta_[j] * b[j], (j, 0, n)), n))),
          numeric=_num_convex, expect=Verdict.PROVED_GENERAL,
          note="Convex weights lie in [0, 1] (nonnegative, summing to 1), so the weight "
               "inequality is certified on the box [0,1]^3 in (lambda, alpha_j, beta_j)."),
    claim(label="zero-sum",
          title="weights summing to 0 give a vector: sum alpha_j (b_j + w) = "
                "sum alpha_j b_j", section=SEC, printed="2.1",
          where="Če je vsota koeficientov 0, ... generira vektor",
          statement=eq(sp.Sum(alpha[j] * (b[j] + w0), (j, 0, n)), sp.Sum(alpha[j] * b[j], (j, 0, n))),
          symbols=N0,
          strategy=FiniteSumIdentity(sp.Sum(alpha[j] * (b[j] + w0), (j, 0, n)),
                                     sp.Sum(alpha[j] * b[j], (j, 0, n)), n, ALPHA0_ZERO),
          numeric=_num_zero_sum, expect=Verdict.PROVED_GENERAL),
    claim(label="zero-sum/step1",
          title="alpha_0 = -alpha_1 - ... - alpha_n: sum alpha_j b_j = "
                "(-alpha_1 - ... - alpha_n) b_0 + alpha_1 b_1 + ... + alpha_n b_n", section=SEC,
          printed="2.1, Dokaz", where="first line",
          statement=eq(sp.Sum(alpha[j] * b[j], (j, 0, n)),
                       -sp.Sum(alpha[j], (j, 1, n)) * b[0] + sp.Sum(alpha[j] * b[j], (j, 1, n))), symbols=N0,
          strategy=FiniteSumIdentity(sp.Sum(alpha[j] * b[j], (j, 0, n)),
                                     -sp.Sum(alpha[j], (j, 1, n)) * b[0] + sp.Sum(alpha[j] * b[j], (j, 1, n)),
                                     n, ALPHA0_ZERO), numeric=_num_zero_step1, expect=Verdict.PROVED_GENERAL),
    claim(label="zero-sum/step2",
          title="(-alpha_1 - ... - alpha_n) b_0 + alpha_1 b_1 + ... = "
                "alpha_1 (b_1 - b_0) + ... + alpha_n (b_n - b_0)", section=SEC, printed="2.1, Dokaz",
          where="second line",
          statement=eq(-sp.Sum(alpha[j], (j, 1, n)) * b[0] + sp.Sum(alpha[j] * b[j], (j, 1, n)),
                       sp.Sum(alpha[j] * (b[j] - b[0]), (j, 1, n))), symbols=N0,
          strategy=FiniteSumIdentity(-sp.Sum(alpha[j], (j, 1, n)) * b[0] + sp.Sum(alpha[j] * b[j], (j, 1, n)),
                                     sp.Sum(alpha[j] * (b[j] - b[0]), (j, 1, n)), n), numeric=_num_zero_step2,
          expect=Verdict.PROVED_GENERAL),
    claim(label="eq2.2", title="maps Phi x = A x + v (2.2) preserve barycentric combinations", section=SEC,
          printed="(2.2)", where="Pokažimo, da preslikave oblike (2.2) ohranjajo baricentrične kombinacije",
          statement=eq(EQ22_LINES[0], EQ22_LINES[4]),
          latex=r"\Phi\Big(\sum \alpha_j \mathbf{a}_j\Big) = \sum \alpha_j \Phi\mathbf{a}_j,"
                r"\quad \Phi\mathbf{x} = A\mathbf{x} + \mathbf{v},\ \sum\alpha_j = 1", symbols=N0,
          strategy=FiniteSumIdentity(EQ22_LINES[0], EQ22_LINES[4], n, ALPHA0), numeric=_num_eq22(0),
          expect=Verdict.PROVED_GENERAL),
    *[claim(label=f"eq2.2/step{k}", title=f"proof of (2.2), line {k}", section=SEC, printed="(2.2), Dokaz",
            where=f"line {k}", statement=eq(EQ22_LINES[k - 1], EQ22_LINES[k]), latex=ltx, symbols=N0,
            strategy=FiniteSumIdentity(EQ22_LINES[k - 1], EQ22_LINES[k], n, ALPHA0 if k == 2 else {}),
            numeric=_num_eq22(k), expect=Verdict.PROVED_GENERAL)
      for k, ltx in enumerate((
          r"\Phi(\sum \alpha_j \mathbf{a}_j) = A(\sum \alpha_j \mathbf{a}_j) + \mathbf{v}",
          r"A(\sum \alpha_j \mathbf{a}_j) + \mathbf{v} = \sum \alpha_j A\mathbf{a}_j + "
          r"\sum \alpha_j \mathbf{v}\quad(\sum\alpha_j = 1)",
          r"\sum \alpha_j A\mathbf{a}_j + \sum \alpha_j \mathbf{v} = \sum \alpha_j (A\mathbf{a}_j"
          r" + \mathbf{v})",
          r"\sum \alpha_j (A\mathbf{a}_j + \mathbf{v}) = \sum \alpha_j \Phi\mathbf{a}_j"), start=1)],
    claim(label="affine/midpoint-centroid",
          title="an affine map sends the midpoint of a segment to the "
                "midpoint of its image and the centroid to the centroid of the images", section=SEC,
          printed="2.2", where="sredina daljice se preslika v sredino afine slike daljice",
          statement=sp.And(eq(Phi((PA + PB) / 2), (Phi(PA) + Phi(PB)) / 2),
                           eq(Phi((PA + PB + PC) / 3), (Phi(PA) + Phi(PB) + Phi(PC)) / 3)),
          symbols=reals(*coords(PA, PB, PC)),
          strategy=AllOf((*per_component(Phi((PA + PB) / 2), (Phi(PA) + Phi(PB)) / 2, ()).parts,
                          *per_component(Phi((PA + PB + PC) / 3), (Phi(PA) + Phi(PB) + Phi(PC)) / 3,
                                         ()).parts)), numeric=_num_mid, expect=Verdict.PROVED_GENERAL),
    claim(label="affine/decomposition",
          title="every affine map is a sequence of translations, rotations, "
                "shears and scalings", section=SEC, printed="2.2",
          where="vsako afino preslikavo lahko zapišemo kot zaporedje",
          statement=sp.Symbol(r"\Phi = T_{\mathbf{v}} \circ R_1 \circ D \circ R_2"),
          latex=r"\Phi\mathbf{x} = A\mathbf{x} + \mathbf{v} = R_1 D R_2 \mathbf{x} + \mathbf{v}",
          symbols={**N0, **reals(*PX)},
          strategy=NumericOnly("A = R1 D R2 (singular value decomposition, reflections moved into the "
                               "diagonal scaling D) needs square roots: no exact method here"),
          numeric=_num_decomp, expect=Verdict.NUMERIC_ONLY,
          note="NUMERIC_ONLY: checked by the SVD of random (also singular) A, made into rotation "
               "x diagonal x rotation (no shear is even needed); the decomposition has "
               "irrational entries, so no exact check over Q applies."),
    claim(label="eq2.3",
          title="(2.3) is a barycentric combination of a and b, through a (t = 0) and b "
                "(t = 1); t = (1-t) 0 + t 1", section=SEC, printed="(2.3)", where="x(t) = (1-t) a + t b",
          statement=sp.And(eq((1 - t) + t, 1), eq((1 - t) * 0 + t * 1, t), eq(XT.subs(t, 0), PA),
                           eq(XT.subs(t, 1), PB)), symbols={**SYM_AB, t: Real()},
          strategy=AllOf((PolyIdentity((1 - t) + t, sp.Integer(1), (t,)),
                          PolyIdentity((1 - t) * 0 + t * 1, t, (t,)),
                          *per_component(XT, PA, (), subs={t: sp.Integer(0)}).parts,
                          *per_component(XT, PB, (), subs={t: sp.Integer(1)}).parts)), numeric=_num_eq23,
          expect=Verdict.PROVED_GENERAL),
    claim(label="eq2.3/affine-images", title="a, x, b are the images of 0, t, 1 under u -> (1-u) a + u b",
          section=SEC, printed="after (2.3)", where="so točke a, x, b afine slike točk 0, t, 1",
          statement=eq(sp.ImmutableMatrix([*XT.subs(t, 0), *XT, *XT.subs(t, 1)]),
                       sp.ImmutableMatrix([*PA, *XT, *PB])), symbols={**SYM_AB, t: Real()},
          strategy=per_component(sp.Matrix([*XT.subs(t, 0), *XT, *XT.subs(t, 1)]),
                                 sp.Matrix([*PA, *XT, *PB]), ()), numeric=_num_images,
          expect=Verdict.PROVED_GENERAL),
    claim(label="thm1",
          title="Izrek 1: linear interpolation u -> (1-u) a + u b is an affine map of R "
                "(of [0, 1]) onto the line through a and b", section=SEC, printed="Izrek 1",
          where="Linearna interpolacija je afina preslikava", kind=Kind.IDENTITY,
          statement=eq((1 - sp.Sum(alpha[j] * sj[j], (j, 0, n))) * sa + sp.Sum(alpha[j] * sj[j], (j, 0,
                                                                                                  n)) * sb,
                       sp.Sum(alpha[j] * ((1 - sj[j]) * sa + sj[j] * sb), (j, 0, n))),
          latex=r"\phi(u) = (1-u)\mathbf{a} + u\mathbf{b}:\quad \phi\Big(\sum_j \alpha_j s_j\Big)"
                r" = \sum_j \alpha_j \phi(s_j),\ \sum_j \alpha_j = 1", symbols=N0,
          strategy=FiniteSumIdentity(
                       (1 - sp.Sum(alpha[j] * sj[j], (j, 0, n))) * sa + sp.Sum(alpha[j] * sj[j], (j, 0,
                                                                                                  n)) * sb,
                       sp.Sum(alpha[j] * ((1 - sj[j]) * sa + sj[j] * sb), (j, 0, n)), n, ALPHA0),
          numeric=_num_thm1, expect=Verdict.PROVED_GENERAL,
          note="Affine = preserves barycentric combinations (the definition of 2.2), for every "
               "number n + 1 of points; linear in the points, so one scalar per point."),
    claim(label="thm1/invariance",
          title="linear interpolation is affinely invariant: Phi((1-t)a + tb) = "
                "(1-t) Phi a + t Phi b", section=SEC, printed="after Izrek 1", where="Enostavno je preveriti",
          statement=eq(Phi(XT), (1 - t) * Phi(PA) + t * Phi(PB)), symbols={**SYM_AB, t: Real()},
          strategy=per_component(Phi(XT), (1 - t) * Phi(PA) + t * Phi(PB), ()), numeric=_num_thm1_inv,
          expect=Verdict.PROVED_GENERAL),
    claim(label="eq2.4", title="(2.4): x = alpha a + beta b with alpha + beta = 1, alpha = 1 - t, beta = t",
          section=SEC, printed="(2.4)", where="Povezava ... je očitna: alpha = 1-t, beta = t",
          statement=sp.And(eq(XT, XB), eq(al + be, 1)), symbols={**SYM_AB, t: Real()},
          strategy=AllOf((*per_component(XT, XB, (), subs={al: 1 - t, be: t}).parts,
                          PolyIdentity(al + be, sp.Integer(1), (), subs={al: 1 - t, be: t}))),
          numeric=_num_eq24, expect=Verdict.PROVED_GENERAL),
    claim(label="bary-dist",
          title="alpha = dist(x, b)/dist(a, b), beta = dist(a, x)/dist(a, b) (signed "
                "distances)", section=SEC, printed="after (2.4)",
          where="Baricentrične koordinate točke x ... so izražene z",
          statement=sp.And(eq(al, sdist(XB, PB, PB - PA) / sdist(PA, PB, PB - PA)),
                           eq(be, sdist(PA, XB, PB - PA) / sdist(PA, PB, PB - PA))),
          latex=r"\alpha = \frac{\operatorname{dist}(\mathbf{x},\mathbf{b})}"
                r"{\operatorname{dist}(\mathbf{a},\mathbf{b})},\quad \beta = "
                r"\frac{\operatorname{dist}(\mathbf{a},\mathbf{x})}{\operatorname{dist}(\mathbf{a},"
                r"\mathbf{b})},\quad \mathbf{x} = \alpha\mathbf{a} + \beta\mathbf{b}",
          symbols={**SYM_AB, be: Real()},
          strategy=AllOf((PolyIdentity(al, sdist(XB, PB, PB - PA) / sdist(PA, PB, PB - PA), (),
                                       subs={al: 1 - be}, nonzero=ratio_defined(PA, PA, PB)[:1]),
                          PolyIdentity(be, sdist(PA, XB, PB - PA) / sdist(PA, PB, PB - PA), (),
                                       subs={al: 1 - be}, nonzero=ratio_defined(PA, PA, PB)[:1]))),
          numeric=_num_bary_dist, expect=Verdict.PROVED_GENERAL),
    claim(label="eq2.5",
          title="(2.5): ratio(a, x, b) = dist(a, x)/dist(x, b) does not depend on the "
                "orientation of the line", section=SEC, printed="(2.5)",
          where="Razmerje treh kolinearnih točk", kind=Kind.DEFINITION,
          statement=eq(ratio(PA, XB, PB), sdist(PA, XB, PA - PB) / sdist(XB, PB, PA - PB)),
          symbols={**SYM_AB, be: Interval(-3, "9/10")},
          strategy=PolyIdentity(ratio(PA, XB, PB), sdist(PA, XB, PA - PB) / sdist(XB, PB, PA - PB), (),
                                subs={al: 1 - be}, nonzero=ratio_defined(PA, XB, PB)), numeric=_num_eq25,
          expect=Verdict.PROVED_GENERAL,
          note="A definition with signed distances: checked that it is well defined (the same "
               "for both orientations of the line)."),
    claim(label="eq2.5/infinity",
          title="for x = b: dist(x, b) = 0 while dist(a, x) = dist(a, b) != 0, so "
                "ratio(a, x, b) = infinity", section=SEC, printed="after (2.5)",
          where="Za x = b je ratio = infinity",
          statement=sp.And(eq(sdist(XT, PB, PB - PA), 0), eq(sdist(PA, XT, PB - PA) ** 2,
                                                             (PB - PA).dot(PB - PA))), symbols=SYM_AB,
          strategy=AllOf((PolyIdentity(sdist(XT, PB, PB - PA), sp.Integer(0), (), subs={t: sp.Integer(1)}),
                          PolyIdentity(sdist(PA, XT, PB - PA) ** 2, (PB - PA).dot(PB - PA), (),
                                       subs={t: sp.Integer(1)}))), numeric=_num_eq25_inf,
          expect=Verdict.PROVED_GENERAL, note="|b - a|^2 > 0 since a != b."),
    claim(label="eq2.6", title="(2.6): ratio(a, x, b) = beta/alpha", section=SEC, printed="(2.6)",
          where="Če sta alpha in beta baricentrični koordinati", statement=eq(ratio(PA, XB, PB), be / al),
          latex=r"\operatorname{ratio}(\mathbf{a},\mathbf{x},\mathbf{b}) = \frac{\beta}{\alpha}",
          symbols={**SYM_AB, be: Interval(-3, "9/10")},
          strategy=PolyIdentity(ratio(PA, XB, PB), be / al, (), subs={al: 1 - be},
                                nonzero=ratio_defined(PA, XB, PB)), numeric=_num_eq26,
          expect=Verdict.PROVED_GENERAL),
    claim(label="eq2.7",
          title="(2.7): the ratio is affinely invariant: ratio(Phi a, Phi x, Phi b) = "
                "beta/alpha", section=SEC, printed="(2.7)",
          where="razmerje (ratio) treh kolinearnih točk invariantno",
          statement=eq(ratio(Phi(PA), Phi(XB), Phi(PB)), be / al),
          latex=r"\operatorname{ratio}(\Phi\mathbf{a},\Phi\mathbf{x},\Phi\mathbf{b}) = "
                r"\frac{\beta}{\alpha}", symbols={**SYM_AB, be: Interval(-3, "9/10")},
          strategy=PolyIdentity(ratio(Phi(PA), Phi(XB), Phi(PB)), be / al, (), subs={al: 1 - be},
                                nonzero=ratio_defined(Phi(PA), Phi(XB), Phi(PB))), numeric=_num_eq27,
          expect=Verdict.PROVED_GENERAL,
          note="A(b - a) != 0 is needed for the images to span a line (e.g. A invertible); the "
               "identity is proved as rational functions of the entries of A, v, a, b, beta."),
    claim(label="eq2.8",
          title="(2.8): the polygon B = PL c: the segment i is (1-s) b_i + s b_{i+1}, "
                "through b_i (s = 0) and b_{i+1} (s = 1)", section=SEC, printed="(2.8)", where="B = PL c",
          kind=Kind.DEFINITION,
          statement=sp.And(eq(((1 - s) * PA + s * PB).subs(s, 0), PA), eq(((1 - s) * PA + s * PB).subs(s, 1),
                                                                          PB)),
          symbols=SYM_AB,
          strategy=AllOf((*per_component((1 - s) * PA + s * PB, PA, (), subs={s: sp.Integer(0)}).parts,
                          *per_component((1 - s) * PA + s * PB, PB, (), subs={s: sp.Integer(1)}).parts)),
          numeric=_num_eq28, expect=Verdict.PROVED_GENERAL,
          note="a, b stand for consecutive points b_i, b_{i+1} (any i)."),
    claim(label="eq2.9", title="(2.9): PL Phi c = Phi PL c (on each segment, for every i)", section=SEC,
          printed="(2.9)", where="invariantnost za afine transformacije",
          statement=eq((1 - s) * Phi(PA) + s * Phi(PB), Phi((1 - s) * PA + s * PB)),
          symbols={**SYM_AB, s: Interval(0, 1)},
          strategy=per_component((1 - s) * Phi(PA) + s * Phi(PB), Phi((1 - s) * PA + s * PB), ()),
          numeric=_num_eq29, expect=Verdict.PROVED_GENERAL,
          note="a, b stand for consecutive points b_i, b_{i+1}, s for the local parameter."),
    claim(label="eq2.10/segment",
          title="the plane n.x = delta meets a segment in an affine function of its "
                "parameter: at most one point unless the segment lies in the plane", section=SEC,
          printed="(2.10), Dokaz", where="Daljica med njima seka dano ravnino kvečjemu v eni točki",
          statement=eq(NRM.dot((1 - s) * PA + s * PB) - delta, (1 - s) * (NRM.dot(PA) - delta)
                       + s * (NRM.dot(PB) - delta)),
          symbols={**SYM_AB, **reals(*NRM, delta), s: Interval(0, 1)},
          strategy=PolyIdentity(NRM.dot((1 - s) * PA + s * PB) - delta,
                                (1 - s) * (NRM.dot(PA) - delta) + s * (NRM.dot(PB) - delta), ()),
          numeric=_num_segment, expect=Verdict.PROVED_GENERAL),
    claim(label="eq2.10", title="(2.10) variation diminishing: cross PL c <= cross c", section=SEC,
          printed="(2.10)", where="lastnost manjšanja variacije", kind=Kind.INEQUALITY,
          statement=sp.Le(sp.Symbol(r"\operatorname{cross}\mathcal{PL}\mathbf{c}"),
                          sp.Symbol(r"\operatorname{cross}\mathbf{c}")), symbols=N0,
          strategy=Deduction(("jaklic2013:eq2.10/segment",),
                             "On each segment the signed plane distance is affine in the parameter "
                             "(eq2.10/segment), so it has at most one zero unless the segment lies in the "
                             "plane (then only its end points are counted); where it changes sign, the "
                             "continuous curve arc between b_i and b_{i+1} meets the plane at least once "
                             "(intermediate value theorem).",
                             cited=("intermediate value theorem (continuity of c)",)), numeric=_num_cross,
          expect=Verdict.PROVED_GENERAL, uses=("jaklic2013:eq2.10/segment",),
          note="Numeric check: random cubic curves and planes, sign changes of the polygon "
               "against sign changes on a grid of the curve (a lower bound of cross c)."),
    claim(label="thm2/proof/step1",
          title="the segments a_t b_t and a_s b_s meet exactly at c = (1-s) a_t + "
                "s b_t = (1-t) a_s + t b_s (s != t)", section=SEC, printed="Izrek 2, Dokaz",
          where="c = (1-s) a_t + s b_t ter c = (1-t) a_s + t b_s",
          statement=sp.And(eq(C_ON_T, C_ON_S), sp.Eq(sp.Tuple(lam, mu_), sp.Tuple(s, t))), symbols=SYM_MEN,
          strategy=AllOf((INTERSECT, *per_component(C_ON_T, C_ON_S, MEN).parts)), numeric=_num_step1,
          expect=Verdict.PROVED_GENERAL, uses=(),
          note="Unique: in barycentric coordinates w.r.t. the noncollinear p1, p2, p3 the "
               "point (1-lam) a_t + lam b_t = (1-mu) a_s + mu b_s has p1-coordinates "
               "(1-lam)(1-t) = (1-mu)(1-s) and p3-coordinates lam t = mu s; determinant s - t. "
               + MEN_NOTE),
    claim(label="thm2/proof/step2",
          title="p1, a_t, a_s, p2 and p2, b_t, b_s, p3 are the affine images of "
                "0, t, s, 1", section=SEC, printed="Izrek 2, Dokaz", where="afine slike točk 0, t, s, 1",
          statement=eq(sp.ImmutableMatrix([*[(1 - x) * P1 + x * P2 for x in (0, t, s, 1)],
                                           *[(1 - x) * P2 + x * P3 for x in (0, t, s, 1)]]),
                       sp.ImmutableMatrix([*P1, *AT, *AS, *P2, *P2, *BT, *BS, *P3])), symbols=SYM_MEN,
          strategy=per_component(sp.Matrix([c for x in (0, t, s, 1) for c in (1 - x) * P1 + x * P2]
                                           + [c for x in (0, t, s, 1) for c in (1 - x) * P2 + x * P3]),
                                 sp.Matrix([*P1, *AT, *AS, *P2, *P2, *BT, *BS, *P3]), ()), numeric=_num_step2,
          expect=Verdict.PROVED_GENERAL),
    claim(label="eq2.11", title="(2.11): ratio(a_t, c, b_t) = s/(1-s)", section=SEC, printed="(2.11)",
          where="Izrek 2", statement=eq(ratio(AT, C_ON_S, BT), s / (1 - s)),
          latex=r"\operatorname{ratio}(\mathbf{a}_t,\mathbf{c},\mathbf{b}_t) = \frac{s}{1-s},"
                r"\quad \mathbf{c} = (1-t)\mathbf{a}_s + t\mathbf{b}_s", symbols=SYM_MEN,
          strategy=PolyIdentity(ratio(AT, C_ON_S, BT), s / (1 - s), (),
                                nonzero=ratio_defined(AT, C_ON_S, BT)), numeric=_num_eq211,
          expect=Verdict.PROVED_GENERAL, uses=("jaklic2013:thm2/proof/step1",),
          note="c enters as the point (1-t) a_s + t b_s of the other segment (the intersection "
               "by thm2/proof/step1); the numeric side computes c by solving for the "
               "intersection. " + MEN_NOTE),
    claim(label="eq2.12", title="(2.12): ratio(a_s, c, b_s) = t/(1-t)", section=SEC, printed="(2.12)",
          where="Izrek 2", statement=eq(ratio(AS, C_ON_T, BS), t / (1 - t)),
          latex=r"\operatorname{ratio}(\mathbf{a}_s,\mathbf{c},\mathbf{b}_s) = \frac{t}{1-t},"
                r"\quad \mathbf{c} = (1-s)\mathbf{a}_t + s\mathbf{b}_t", symbols=SYM_MEN,
          strategy=PolyIdentity(ratio(AS, C_ON_T, BS), t / (1 - t), (),
                                nonzero=ratio_defined(AS, C_ON_T, BS)), numeric=_num_eq212,
          expect=Verdict.PROVED_GENERAL, uses=("jaklic2013:thm2/proof/step1",),
          note="c enters as the point (1-s) a_t + s b_t of the other segment. " + MEN_NOTE),
    claim(label="thm2",
          title="Izrek 2 (Menelaus): for the intersection c of a_t b_t and a_s b_s, (2.11) and "
                "(2.12) hold", section=SEC, printed="Izrek 2", where="Menelajev izrek",
          statement=sp.And(eq(sp.Symbol(r"\operatorname{ratio}(a_t, c, b_t)"), s / (1 - s)),
                           eq(sp.Symbol(r"\operatorname{ratio}(a_s, c, b_s)"), t / (1 - t))), symbols=SYM_MEN,
          strategy=Deduction(("jaklic2013:thm2/proof/step1", "jaklic2013:eq2.11", "jaklic2013:eq2.12"),
                             "The intersection is c = (1-s) a_t + s b_t = (1-t) a_s + t b_s (unique for "
                             "s != t); the ratios of c on either segment are then (2.11) and (2.12)."),
          numeric=_num_thm2, expect=Verdict.PROVED_GENERAL,
          uses=("jaklic2013:thm2/proof/step1", "jaklic2013:eq2.11",
                "jaklic2013:eq2.12"), note=MEN_NOTE),
    claim(label="rem1",
          title="Opomba 1: c by linear interpolation first at s then at t, or in the reverse "
                "order", section=SEC, printed="Opomba 1",
          where="najprej pri s, potem pa pri t, ali pa v obratnem vrstnem redu",
          statement=eq((1 - t) * ((1 - s) * q1 + s * q2) + t * ((1 - s) * q2 + s * q3),
                       (1 - s) * ((1 - t) * q1 + t * q2) + s * ((1 - t) * q2 + t * q3)),
          symbols={**reals(*MEN), s: Interval(0, 1), t: Interval(0, 1)},
          strategy=PolyIdentity((1 - t) * ((1 - s) * q1 + s * q2) + t * ((1 - s) * q2 + s * q3),
                                (1 - s) * ((1 - t) * q1 + t * q2) + s * ((1 - t) * q2 + t * q3),
                                (s, t, q1, q2, q3)), numeric=_num_rem1, expect=Verdict.PROVED_GENERAL,
          note="Linear in the points: one scalar per point (the x coordinates in the numeric "
               "check)."),
    claim(label="eq2.13", title="(2.13): ratio(b_s, b_t, p2) ratio(p2, a_t, a_s) ratio(a_s, c, b_s) = -1",
          section=SEC, printed="(2.13)", where="CAGD različici originalnega Menelajevega izreka",
          statement=eq(ratio(BS, BT, P2) * ratio(P2, AT, AS) * ratio(AS, C_ON_T, BS), -1),
          latex=r"\operatorname{ratio}(\mathbf{b}_s,\mathbf{b}_t,\mathbf{p}_2)\cdot"
                r"\operatorname{ratio}(\mathbf{p}_2,\mathbf{a}_t,\mathbf{a}_s)\cdot"
                r"\operatorname{ratio}(\mathbf{a}_s,\mathbf{c},\mathbf{b}_s) = -1",
          symbols={**SYM_MEN, s: Interval("1/10", "2/5")},
          strategy=PolyIdentity(ratio(BS, BT, P2) * ratio(P2, AT, AS) * ratio(AS, C_ON_T, BS),
                                sp.Integer(-1), (), nonzero=(*ratio_defined(BS, BT, P2), *ratio_defined(
                                    P2, AT, AS), *ratio_defined(AS, C_ON_T, BS))), numeric=_num_eq213,
          expect=Verdict.PROVED_GENERAL, uses=("jaklic2013:thm2/proof/step1",),
          note="Needs s != t and s, t != 0 (b_s, b_t != p2), so s is sampled in [1/10, 2/5]. "
               + MEN_NOTE),
]


# claims whose argument the kernel cannot check yet: the verdict the kernel gives (an
# earlier prover's proof stays in the record as untrusted evidence)
CLAIMS = awaiting_kernel(CLAIMS, {
    "masses": (Verdict.PROVED_FIXED,
        "the general proof needs the hypothesis that the sum of the masses is nonzero, a "
        "hypothesis on control points that the kernel's cover does not take yet; the kernel "
        "checks every n <= max_n."),
    "eq2.5/infinity": (Verdict.NUMERIC_ONLY,
        "the point at infinity involves the square root of a variable; the kernel reads square "
        "roots of integers only."),
})
