"""kms2007 Figures 1-4: B0 on the triangle and B1, B2, B3 on the square, of one seeded net.

Every drawn point is computed by the independent evaluator :mod:`casteljau.numeric`."""

from __future__ import annotations

from collections.abc import Callable
from fractions import Fraction as F
from pathlib import Path

from mpl_toolkits.mplot3d.art3d import Poly3DCollection

from casteljau import numeric as nm
from casteljau.report import figures as fg

from . import patches as kp

#: (elevation, azimuth) of the 3D view, the same in Figures 1-4.
KMS_VIEW = (32.0, 145.0)


def _figure_net() -> dict:
    from .sec5 import figure_net  # the net of the sec5 claim

    return figure_net()


def axis_limits(net: dict) -> fg.Limits:
    """Axis limits for Figures 1-4: the bounding box of the control net, padded by 4 %.

    By the convex hull property every surface point lies in that box, so the limits depend on
    the net only and are the same for the four representations.
    """
    with nm.workdps(fg.DIGITS):
        pts = [fg.floats(p) for p in net.values()]
    out = []
    for k in range(3):
        lo, hi = min(p[k] for p in pts), max(p[k] for p in pts)
        pad = 0.04 * (hi - lo or 1.0)
        out.append((lo - pad, hi + pad))
    return (out[0], out[1], out[2])


_KMS = [
    # (key, evaluator, parameter names, domain, figure number)
    ("B0", kp.B0, ("x", "y"), "Δ", 1),
    ("B1", kp.B1, ("u", "v"), "Q", 2),
    ("B2", kp.B2, ("s", "t"), "Q", 3),
    ("B3", kp.B3, ("s", "t"), "Q", 4),
]
_DOMAIN_TEX = {"Δ": r"\Delta", "Q": "Q"}


fg.Line = list[tuple[F, F]]


def _grid_lines(key: str, m: int) -> tuple[list[tuple[F, F]], list[fg.Line], list[fg.Line]]:
    """The constant-step grid of Δ (B0) or Q (B1-B3) and its lines of constant first / second parameter."""
    if key == "B0":
        pts = nm.grid_triangle(m)
        first = [[(F(i, m), F(j, m)) for j in range(m + 1 - i)] for i in range(m + 1)]
        second = [[(F(i, m), F(j, m)) for i in range(m + 1 - j)] for j in range(m + 1)]
    else:
        pts = nm.grid_square(m)
        first = [[(F(i, m), F(j, m)) for j in range(m + 1)] for i in range(m + 1)]
        second = [[(F(i, m), F(j, m)) for i in range(m + 1)] for j in range(m + 1)]
    return pts, [ln for ln in first if len(ln) > 1], [ln for ln in second if len(ln) > 1]


def _interior(key: str) -> Callable[[F, F], bool]:
    if key == "B0":
        return lambda x, y: x > 0 and y > 0 and x + y < 1
    return lambda u, v: 0 < u < 1 and 0 < v < 1


def _net_edges(n: int) -> list[tuple[tuple[int, int], tuple[int, int]]]:
    edges = []
    for i in range(n + 1):
        for j in range(n + 1 - i):
            if i + j < n:
                edges += [((i, j), (i + 1, j)), ((i, j), (i, j + 1)), ((i + 1, j), (i, j + 1))]
    return edges


def _kms_figure(outdir: Path, net: dict, key: str, m: int, limits: fg.Limits) -> fg.Figure:
    evaluator, names, dom = next((e, nms, d) for k, e, nms, d, _ in _KMS if k == key)
    num = next(no for k, *_, no in _KMS if k == key)
    n = nm.degree(net)
    pts, first_lines, second_lines = _grid_lines(key, m)
    with nm.workdps(fg.DIGITS):
        value = {p: fg.floats(evaluator(net, *p)) for p in pts}
        poles = {k: fg.floats(p) for k, p in net.items()}

    fig, _ = fg.new_figure()
    ax = fig.add_axes((-0.03, 0.01, 1.0, 0.93), projection="3d")
    # the surface: translucent facets of the grid, then the lines of constant parameter
    if key == "B0":
        tris = []
        for i in range(m):
            for j in range(m - i):
                tris.append([(F(i, m), F(j, m)), (F(i + 1, m), F(j, m)), (F(i, m), F(j + 1, m))])
                if i + j + 1 < m:
                    tris.append([(F(i + 1, m), F(j, m)), (F(i + 1, m), F(j + 1, m)), (F(i, m), F(j + 1, m))])
        facets = [[value[p] for p in t] for t in tris]
    else:
        facets = [[value[(F(i, m), F(j, m))], value[(F(i + 1, m), F(j, m))],
                   value[(F(i + 1, m), F(j + 1, m))], value[(F(i, m), F(j + 1, m))]]
                  for i in range(m) for j in range(m)]
    ax.add_collection3d(Poly3DCollection(facets, facecolors=(0.55, 0.70, 0.95, 0.30), edgecolors="none"))
    for color, family in (("C0", first_lines), ("C3", second_lines)):
        for line in family:
            xs, ys, zs = zip(*(value[p] for p in line), strict=True)
            ax.plot(xs, ys, zs, color=color, lw=0.6)
    # the control net: points and the triangular net lines
    for a, b in _net_edges(n):
        xs, ys, zs = zip(poles[a], poles[b], strict=True)
        ax.plot(xs, ys, zs, color="0.45", lw=0.5, ls=(0, (3, 2)))
    xs, ys, zs = zip(*poles.values(), strict=True)
    ax.scatter(xs, ys, zs, color="k", s=6, depthshade=False)
    for (i, j), p in poles.items():
        ax.text(p[0], p[1], p[2], f" $P_{{{i}{j}}}$", fontsize=7, color="0.15")

    ax.set_xlim(*limits[0])
    ax.set_ylim(*limits[1])
    ax.set_zlim(*limits[2])
    ax.set_box_aspect(tuple(hi - lo for lo, hi in limits), zoom=1.0)
    ax.view_init(elev=KMS_VIEW[0], azim=KMS_VIEW[1])
    ax.set_xlabel("$x$", labelpad=-6)
    ax.set_ylabel("$y$", labelpad=-6)
    ax.set_zlabel("$z$", labelpad=-6)
    ax.tick_params(axis="both", pad=-2)
    ax.tick_params(axis="z", pad=-1)
    a, b = names
    fig.text(0.5, 0.955, rf"${key[0]}_{key[1]}({a}, {b})$, $({a}, {b}) \in {_DOMAIN_TEX[dom]}$, step $1/{m}$",
             ha="center", va="center", fontsize=9)
    drawn = tuple((float(lo), float(hi)) for lo, hi in (ax.get_xlim3d(), ax.get_ylim3d(), ax.get_zlim3d()))
    path = fg.save(fig, outdir / f"kms2007-fig{num}.pdf")

    samples: list[fg.Sample] = [((key, *p), value[p]) for p in fg.pick(pts, _interior(key))]
    samples += [(("net", i, j), poles[(i, j)]) for i, j in sorted(poles)]
    lbl = f"B{key[1]}({a}, {b}), ({a}, {b}) ∈ {dom}"
    which = {"B0": "triangular Bernstein polynomial (1)", "B1": "rectangular form B1 of Proposition 1",
             "B2": "rectangular form B2 of Proposition 2", "B3": "rectangular form B3 of Proposition 3"}[key]
    caption = (f"Graph of the polynomial {lbl} (kms2007, Fig. {num}: the {which}). "
               f"Values computed with a constant step 1/{m} in each parameter over {dom}: lines of "
               f"constant {a} (blue) and constant {b} (red); the n = {n} control net P_ij (black points, "
               f"dashed net lines; the seeded figure net) is drawn too. Same net, view and axes in "
               f"Figs. 1-4: the four representations give one surface.")
    return fg.Figure(path=path, label=f"fig:kms2007-{num}", caption=caption, doc="kms2007",
                  samples=samples, limits=drawn, view=KMS_VIEW)


def figures(outdir: Path, m: int = 12) -> list[fg.Figure]:
    """kms2007 Figures 1-4: B0 on Δ and B1, B2, B3 on Q of `figure_net()`, step 1/m in each parameter."""
    if isinstance(m, bool) or not isinstance(m, int) or m < 1:
        raise ValueError(f"m must be a positive int, got {m!r}")
    outdir = Path(outdir)
    net = _figure_net()
    limits = axis_limits(net)
    return [_kms_figure(outdir, net, key, m, limits) for key, *_ in _KMS]
