"""jaklic2013 figures (Slika 3.1, 3.3, 3.6, 3.8, 5.2): drawn values are the evaluator's values."""

from __future__ import annotations

from fractions import Fraction

import mpmath

from casteljau import numeric as nm
from casteljau.proofs.jaklic2013.figures import JAK_POLYGON, slika_5_2_data
from casteljau.proofs.jaklic2013.figures import figures as jaklic2013_figures
from casteljau.report.figures import all_figures


def test_jaklic_figures_are_the_evaluators_values(tmp_path):
    figs = jaklic2013_figures(tmp_path)
    assert [f.label for f in figs] == ["fig:jaklic2013-3.1", "fig:jaklic2013-3.3",
                                       "fig:jaklic2013-3.6", "fig:jaklic2013-3.8",
                                       "fig:jaklic2013-5.2"]
    with mpmath.workdps(30):
        for f in figs:
            assert f.path.read_bytes()[:4] == b"%PDF" and f.samples
            for tag, point in f.samples:
                if tag[0] == "B":
                    _, i, n, t = tag
                    want = (float(t), float(nm.bernstein(i, n, t)))
                elif tag[0] == "curve":
                    want = tuple(float(c) for c in nm.bezier(JAK_POLYGON, tag[1]))
                elif tag[0] == "level":
                    want = tuple(float(c) for c in nm.de_casteljau(JAK_POLYGON, Fraction(7, 10),
                                                                   all_levels=True)[tag[1]][tag[2]])
                elif tag[0] == "polar":
                    args = [Fraction(2, 5), *[(Fraction(2, 5), 1, 0)[tag[1]]] * 2]
                    want = tuple(float(c) for c in nm.blossom(JAK_POLYGON, args))
                elif tag[0] == "polar-curve":
                    want = tuple(float(c) for c in nm.blossom(JAK_POLYGON, [Fraction(2, 5), tag[1], tag[1]]))
                elif tag[0] == "corner":  # Slika 5.2: the patch interpolates its corner points
                    want = tuple(float(c) for c in slika_5_2_data(3)["net"][tuple(tag[1:])])
                else:  # elevated polygons keep their first point
                    want = tuple(float(c) for c in JAK_POLYGON[0])
                assert max(abs(a - b) for a, b in zip(point, want, strict=True)) < 1e-9, tag


def test_polar_touches_the_tangents():
    """Slika 3.6: b[t1, t1, t1] is the curve point; b[t1, 0, 0] lies on the tangent at 0."""
    t1 = Fraction(2, 5)
    with mpmath.workdps(30):
        on = nm.blossom(JAK_POLYGON, [t1, t1, t1])
        assert nm.rel_diff(on, nm.bezier(JAK_POLYGON, t1)) < 1e-25
        a, d = nm.blossom(JAK_POLYGON, [t1, 0, 0]), nm.derivative(JAK_POLYGON, 0)
        p0 = nm.bezier(JAK_POLYGON, 0)
        cross = (a[0] - p0[0]) * d[1] - (a[1] - p0[1]) * d[0]
        assert abs(cross) < 1e-25


def test_dispatch_includes_jaklic(tmp_path):
    assert len(all_figures(tmp_path, ["jaklic2013"])) == 5
