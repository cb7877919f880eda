"""jaklic2013 Slika 3.1, 3.3, 3.6, 3.8 and 5.2.

Every drawn point is computed by the independent evaluator :mod:`casteljau.numeric`."""

from __future__ import annotations

from fractions import Fraction as F
from pathlib import Path

from casteljau import numeric as nm
from casteljau.numeric import triangular as tr
from casteljau.report import figures as fg

JAK_POLYGON = ((0, 0), (F(1, 2), 2), (F(5, 2), F(5, 2)), (3, F(1, 2)))  # a planar cubic


def _jak_fig(outdir: Path, name: str, label: str, title: str, caption: str, draw) -> fg.Figure:
    fig, _ = fg.new_figure()
    ax = fig.add_subplot()
    samples = draw(ax)
    ax.set_title(title, pad=4)
    fig.subplots_adjust(left=0.11, right=0.97, bottom=0.12, top=0.91)
    path = fg.save(fig, outdir / f"jaklic2013-{name}.pdf")
    return fg.Figure(path=path, label=label, caption=caption, doc="jaklic2013", samples=samples,
                  limits=fg.limits2d(ax))


def _bernstein_basis(ax) -> list[fg.Sample]:
    """Slika 3.1: the Bernstein basis B_i^4, i = 0..4."""
    ts, samples = fg.steps(), []
    with nm.workdps(fg.DIGITS):
        for i in range(5):
            ys = [float(nm.bernstein(i, 4, t)) for t in ts]
            ax.plot([float(t) for t in ts], ys, lw=1.3, label=f"$B_{i}^4$")
            samples += [(("B", i, 4, t), (float(t), y)) for t, y in zip(ts, ys, strict=True)
                        if t in (0, F(1, 2), 1)]
    ax.set_xlabel("$t$")
    ax.legend(loc="upper center", ncol=5, frameon=False, fontsize=7)
    ax.set_ylim(-0.02, 1.12)
    return samples


def _polygon(ax, pts, **kw) -> None:
    xs, ys = zip(*[fg.floats(p) for p in pts], strict=True)
    ax.plot(xs, ys, **kw)


def _curve(ax, pts, **kw) -> list[fg.Sample]:
    ts = fg.steps()
    with nm.workdps(fg.DIGITS):
        vals = [fg.floats(nm.bezier(pts, t)) for t in ts]
    xs, ys = zip(*vals, strict=True)
    ax.plot(xs, ys, **kw)
    return [(("curve", t), v) for t, v in zip(ts, vals, strict=True) if t in (0, F(1, 2), 1)]


def _casteljau_figure(ax) -> list[fg.Sample]:
    """Slika 3.3: the de Casteljau construction at t = 0.7."""
    t = F(7, 10)
    samples = _curve(ax, JAK_POLYGON, color="C0", lw=1.6, label="$\\mathbf{b}(t)$")
    with nm.workdps(fg.DIGITS):
        levels = nm.de_casteljau(JAK_POLYGON, t, all_levels=True)
    for r, level in enumerate(levels):
        _polygon(ax, level, color=f"C{r + 1}" if r else "0.3", lw=0.9, marker="o", ms=3,
                 label=f"$r = {r}$")
        samples += [(("level", r, q), fg.floats(p)) for q, p in enumerate(level)]
    ax.set_aspect("equal")
    ax.legend(loc="lower center", ncol=5, frameon=False, fontsize=7)
    return samples


def _polar_figure(ax) -> list[fg.Sample]:
    """Slika 3.6: the first polar at t1 = 0.4 and the tangents it touches."""
    t1 = F(2, 5)
    samples = _curve(ax, JAK_POLYGON, color="C0", lw=1.6, label="cubic $\\mathbf{b}$")
    _polygon(ax, JAK_POLYGON, color="0.4", lw=0.8, marker="o", ms=3, label="control polygon")
    ts = fg.steps()
    with nm.workdps(fg.DIGITS):
        polar = [fg.floats(nm.blossom(JAK_POLYGON, [t1, t, t])) for t in ts]
        touch = [fg.floats(nm.blossom(JAK_POLYGON, [t1, t1, t1])),
                 fg.floats(nm.blossom(JAK_POLYGON, [t1, 1, 1])),
                 fg.floats(nm.blossom(JAK_POLYGON, [t1, 0, 0]))]
    xs, ys = zip(*polar, strict=True)
    ax.plot(xs, ys, color="C3", lw=1.2, ls="--", label="polar $\\mathbf{b}[t_1, t, t]$, $t_1 = 0.4$")
    for q, (pt, tt) in enumerate(zip(touch, (t1, F(1), F(0)), strict=True)):
        with nm.workdps(fg.DIGITS):
            cpt = fg.floats(nm.bezier(JAK_POLYGON, tt))
            tan = fg.floats(nm.derivative(JAK_POLYGON, tt))
        ends = [(cpt[0] + h * tan[0], cpt[1] + h * tan[1]) for h in (-0.4, 0.4)]
        ax.plot([e[0] for e in ends], [e[1] for e in ends], color="0.55", lw=0.7)
        ax.plot(*pt, "k.", ms=5)
        samples.append((("polar", q), pt))
    samples += [(("polar-curve", t), v) for t, v in zip(ts, polar, strict=True) if t in (0, 1)]
    ax.set_aspect("equal")
    ax.legend(loc="lower center", frameon=False, fontsize=7)
    return samples


def _elevation_figure(ax) -> list[fg.Sample]:
    """Slika 3.8: control polygons of repeated degree elevation converge to the curve."""
    samples = _curve(ax, JAK_POLYGON, color="C0", lw=1.8, label="curve")
    cur = list(JAK_POLYGON)
    with nm.workdps(fg.DIGITS):
        for r, color in ((1, "C1"), (3, "C2"), (12, "C3")):
            poly = nm.elevate(JAK_POLYGON, r)
            _polygon(ax, poly, color=color, lw=0.8, marker=".", ms=3, label=f"$\\mathcal{{E}}^{{{r}}}P$")
            samples.append((("elevated", r, 0), fg.floats(poly[0])))
    _polygon(ax, cur, color="0.3", lw=0.8, marker="o", ms=3, label="$P$")
    ax.set_aspect("equal")
    ax.legend(loc="lower center", ncol=5, frameon=False, fontsize=7)
    return samples


def slika_5_2_data(m: int = 12) -> dict[str, object]:
    """Data of Slika 5.2 (a cubic triangular patch with its control net): the net (exact
    Fractions), the net's triangles as index triples, and the patch sampled at the points
    ``(i, j, k)/m`` of the domain.

    >>> data = slika_5_2_data(3)
    >>> len(data["net"]), len(data["net_triangles"]), len(data["surface"])
    (10, 9, 10)
    """
    net = {(i, j, k): (F(i - k, 3) + F(j, 6), F(j, 3), F(i * j + j * k + k * i, 4) - F(j * j, 9))
           for i, j, k in tr.multi_indices(3)}
    tris = []
    for i, j, k in tr.multi_indices(2):  # upward triangles
        tris.append(((i + 1, j, k), (i, j + 1, k), (i, j, k + 1)))
    for i, j, k in tr.multi_indices(1):  # downward triangles
        tris.append(((i + 1, j + 1, k), (i + 1, j, k + 1), (i, j + 1, k + 1)))
    surface = {(i, j, k): tr.tri_bezier(net, (F(i, m), F(j, m), F(k, m)))
               for i, j, k in tr.multi_indices(m)}
    return {"net": net, "net_triangles": tris, "surface": surface}


def _triangular_figure(outdir: Path) -> fg.Figure:
    """Slika 5.2: a cubic triangular patch and its control net (numeric.triangular)."""
    with nm.workdps(fg.DIGITS):
        data = slika_5_2_data(12)
    net, surface = data["net"], data["surface"]
    fig, _ = fg.new_figure()
    ax = fig.add_subplot(projection="3d")
    keys = sorted(surface)
    index = {key: q for q, key in enumerate(keys)}
    pts = [fg.floats(surface[key]) for key in keys]
    m = max(i for i, _, _ in keys)
    tris = []
    for i, j, k in keys:  # the domain grid's triangles, upward and downward
        if i >= 1:
            tris.append((index[(i, j, k)], index[(i - 1, j + 1, k)], index[(i - 1, j, k + 1)]))
        if j >= 1 and k >= 1 and i + 1 <= m:
            tris.append((index[(i, j, k)], index[(i + 1, j - 1, k)], index[(i + 1, j, k - 1)]))
    xs, ys, zs = zip(*pts, strict=True)
    ax.plot_trisurf(xs, ys, zs, triangles=tris, color="C0", alpha=0.55, linewidth=0.1,
                    edgecolor="0.4")
    for tri in data["net_triangles"]:
        loop = [fg.floats(net[key]) for key in (*tri, tri[0])]
        ax.plot(*zip(*loop, strict=True), color="0.2", lw=0.8, marker="o", ms=2.5)
    ax.set_title("cubic triangular patch and its net", pad=2)
    ax.view_init(elev=24, azim=-58)
    fig.subplots_adjust(left=0.0, right=1.0, bottom=0.02, top=0.93)
    path = fg.save(fig, outdir / "jaklic2013-slika5.2.pdf")
    corners = [(3, 0, 0), (0, 3, 0), (0, 0, 3)]
    samples: list[fg.Sample] = [(("corner", *c), fg.floats(surface[tuple(m // 3 * x for x in c)]))
                             for c in corners]
    return fg.Figure(path=path, label="fig:jaklic2013-5.2",
                  caption="A cubic triangular Bézier patch (5.8) with its control net; the patch "
                          "interpolates the corner points and lies in the convex hull of the net "
                          "(jaklic2013, Slika 5.2).",
                  doc="jaklic2013", samples=samples, limits=((min(xs), max(xs)), (min(ys), max(ys))))


def figures(outdir: Path) -> list[fg.Figure]:
    """jaklic2013 Slika 3.1, 3.3, 3.6, 3.8 (the planar cubic JAK_POLYGON stands in for the missing
    art) and Slika 5.2 (a cubic triangular patch)."""
    outdir = Path(outdir)
    specs = [
        ("slika3.1", "fig:jaklic2013-3.1", "Bernstein basis, $n = 4$",
         "The Bernstein basis polynomials B_i^4, i = 0..4 (jaklic2013, Slika 3.1).", _bernstein_basis),
        ("slika3.3", "fig:jaklic2013-3.3", "de Casteljau at $t = 0.7$",
         "The de Casteljau construction at t = 0.7: the intermediate polygons b_i^r for r = 0..3 "
         "(jaklic2013, Slika 3.3).", _casteljau_figure),
        ("slika3.6", "fig:jaklic2013-3.6", "First polar at $t_1 = 0.4$",
         "The first polar b[0.4, t, t] of a cubic: its ends and the point b[0.4, 0.4, 0.4] lie on the "
         "tangents at t = 0, 1 and 0.4 (jaklic2013, Slika 3.6).", _polar_figure),
        ("slika3.8", "fig:jaklic2013-3.8", "Degree elevation",
         "Control polygons of the cubic elevated 1, 3 and 12 times approach the curve (jaklic2013, "
         "Slika 3.8, Izrek 10).", _elevation_figure),
    ]
    return [_jak_fig(outdir, name, label, title, caption, draw)
            for name, label, title, caption, draw in specs] + [_triangular_figure(outdir)]
