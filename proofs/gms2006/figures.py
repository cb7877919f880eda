"""gms2006 Figure 1 (the quarter circle) and Figure 2 (mu < 1, = 1, > 1 in one triangle).

Every drawn point is computed by the independent evaluator :mod:`casteljau.numeric`."""

from __future__ import annotations

from fractions import Fraction as F
from pathlib import Path

import mpmath

from casteljau import numeric as nm
from casteljau.report import figures as fg

#: gms2006 fg.Figure 1: the quarter circle of radius r = 1 (P0(r, 0), P1(r, r), P2(0, r)).
CIRCLE_POINTS = ((1, 0), (1, 1), (0, 1))
#: gms2006 fg.Figure 2: the frame P0(0, 0), P1(x1, 0), P2(x2, y2) with x1 = 2, x2 = 0.6, y2 = 1.5.
FRAME_POINTS = ((0, 0), (2, 0), (F(3, 5), F(3, 2)))
#: gms2006 fg.Figure 2: mu of the three curves in standard form w0 = w2 = 1, w1 = sqrt(mu).
FRAME_MUS = ((F(1, 4), "ellipse"), (F(1), "parabola"), (F(4), "hyperbola"))


def _circle_w1() -> mpmath.mpf:
    return mpmath.sqrt(2) / 2


def _sqrt_fraction(q: F) -> F:
    a, b = mpmath.sqrt(q.numerator), mpmath.sqrt(q.denominator)
    if int(a) ** 2 != q.numerator or int(b) ** 2 != q.denominator:
        raise ValueError(f"mu = {q} is not the square of a rational")
    return F(int(a), int(b))


def _gms_fig1(outdir: Path) -> fg.Figure:
    ts = fg.steps()
    ps = CIRCLE_POINTS
    alphas = [F(k, fg.CURVE_STEPS) for k in range(fg.CURVE_STEPS + 1)]  # alpha = (pi/2) * a
    with nm.workdps(fg.DIGITS):
        w1 = _circle_w1()
        weights = (1, w1, 1)
        curve = {t: fg.floats(nm.rational_bezier(ps, weights, t)) for t in ts}
        angle = {a: mpmath.pi / 2 * nm.to_mpf(a) for a in alphas}
        arc = {a: (float(mpmath.cos(angle[a])), float(mpmath.sin(angle[a]))) for a in alphas}
        mu_val = float(nm.mu(*weights))
    poly = [fg.floats(p) for p in ps]

    fig, _ = fg.new_figure()
    ax = fig.add_subplot()
    xs, ys = zip(*poly, strict=True)
    ax.plot(xs, ys, color="0.35", lw=0.8, marker="o", ms=3.5, label="control polygon")
    xs, ys = zip(*(curve[t] for t in ts), strict=True)
    ax.plot(xs, ys, color="C0", lw=2.2, solid_capstyle="butt",
            label=r"rational Bézier, $w_1 = \sqrt{2}/2$")
    xs, ys = zip(*(arc[a] for a in alphas), strict=True)
    ax.plot(xs, ys, color="k", lw=0.6, ls=(0, (4, 3)), label=r"exact arc $x^2 + y^2 = 1$")
    ax.plot([0], [0], "k.", ms=3)
    fg.point_labels(ax, [(0, 0)] + poly, ["$O$", "$P_0(r, 0)$", "$P_1(r, r)$", "$P_2(0, r)$"],
                  [(-7, -7), (0, -10), (14, 8), (-4, 9)])
    ax.set_aspect("equal")
    ax.set_xlim(-0.12, 1.32)
    ax.set_ylim(-0.12, 1.18)
    ax.set_xlabel("$x$")
    ax.set_ylabel("$y$", rotation=0, labelpad=6)
    ax.legend(loc="lower left", bbox_to_anchor=(0.12, 0.12), frameon=True, framealpha=0.9)
    mu_tex = "1/2" if abs(mu_val - 0.5) < 1e-12 else f"{mu_val:.6g}"
    ax.set_title(rf"Quarter circle, $r = 1$, $w_0 = w_2 = 1$: $\mu = w_1^2/(w_0 w_2) = {mu_tex}$", pad=4)
    fig.subplots_adjust(left=0.10, right=0.97, bottom=0.12, top=0.92)
    path = fg.save(fig, outdir / "gms2006-fig1.pdf")

    samples = fg.curve_samples(("quarter circle",), ts, curve)
    samples += fg.curve_samples(("arc",), alphas, arc)
    samples += [(("polygon", k), poly[k]) for k in range(3)]
    caption = ("The quarter circle C of radius r = 1 as a rational quadratic Bézier curve (gms2006, Fig. 1 "
               "and section 2): control polygon P0(r, 0), P1(r, r), P2(0, r), weights w0 = w2 = 1, "
               "w1 = √2/2 (μ = 1/2); the exact circle arc is the thin dashed reference.")
    return fg.Figure(path=path, label="fig:gms2006-1", caption=caption, doc="gms2006", samples=samples,
                  limits=fg.limits2d(ax))


def _gms_fig2(outdir: Path) -> fg.Figure:
    ts = fg.steps()
    ps = FRAME_POINTS
    curves = []
    with nm.workdps(fg.DIGITS):
        for mu_q, kind in FRAME_MUS:
            w1 = _sqrt_fraction(mu_q)
            pts = {t: fg.floats(nm.rational_bezier(ps, (1, w1, 1), t)) for t in ts}
            curves.append((mu_q, kind, w1, float(nm.mu(1, w1, 1)), pts))
    tri = [fg.floats(p) for p in ps]

    fig, _ = fg.new_figure()
    ax = fig.add_subplot()
    xs, ys = zip(*(tri + tri[:1]), strict=True)
    ax.plot(xs, ys, color="0.35", lw=0.8, marker="o", ms=3.5, label="control triangle $P_0P_1P_2$")
    styles = [("C0", "-"), ("C2", (0, (5, 1.5))), ("C3", (0, (1.5, 1.2)))]
    for (mu_q, kind, _w1, mu_val, pts), (color, ls) in zip(curves, styles, strict=True):
        xs, ys = zip(*(pts[t] for t in ts), strict=True)
        mu_tex = f"{mu_val:g}" if mu_q.denominator == 1 else rf"{mu_q.numerator}/{mu_q.denominator}"
        ax.plot(xs, ys, color=color, ls=ls, lw=1.5, label=rf"$\mu = {mu_tex}$ ({kind})")
    fg.point_labels(ax, tri, ["$P_0(0, 0)$", "$P_1(x_1, 0)$", "$P_2(x_2, y_2)$"],
                    [(-4, -10), (0, -10), (0, 9)])
    ax.set_aspect("equal")
    ax.set_xlim(-0.25, 2.25)
    ax.set_ylim(-0.25, 1.75)
    ax.set_xlabel("$x$")
    ax.set_ylabel("$y$", rotation=0, labelpad=6)
    ax.legend(loc="upper right", frameon=True, framealpha=0.9)
    ax.set_title(r"Standard form $w_0 = w_2 = 1$, $w_1 = \sqrt{\mu}$; $x_1 = 2$, $x_2 = 0.6$, $y_2 = 1.5$",
                 pad=4)
    fig.subplots_adjust(left=0.10, right=0.97, bottom=0.12, top=0.92)
    path = fg.save(fig, outdir / "gms2006-fig2.pdf")

    samples = [(("polygon", k), tri[k]) for k in range(3)]
    for _mu_q, _kind, w1, _mu_val, pts in curves:
        samples += fg.curve_samples(("curve", w1), ts, pts)
    caption = ("Rational quadratic Bézier curves in standard form (w0 = w2 = 1, w1 = √μ) over one control "
               "triangle P0(0, 0), P1(x1, 0), P2(x2, y2) with x1 = 2, x2 = 0.6, y2 = 1.5 (gms2006, Fig. 2 "
               "and Proposition 3): μ = 1/4 < 1 gives an arc of an ellipse, μ = 1 of a parabola, "
               "μ = 4 > 1 of a hyperbola.")
    return fg.Figure(path=path, label="fig:gms2006-2", caption=caption, doc="gms2006", samples=samples,
                  limits=fg.limits2d(ax))


def figures(outdir: Path) -> list[fg.Figure]:
    """gms2006 fg.Figure 1 (the quarter circle, r = 1) and fg.Figure 2 (mu < 1, = 1, > 1 in one triangle)."""
    outdir = Path(outdir)
    return [_gms_fig1(outdir), _gms_fig2(outdir)]
