"""Report figures: written PDFs, drawn points = the mpmath evaluator's, shared axes, determinism."""

from __future__ import annotations

from fractions import Fraction

import mpmath
import pytest

from casteljau import numeric as nm
from casteljau.proofs.kms2007 import figures as kms_figs
from casteljau.proofs.kms2007 import patches as kp
from casteljau.proofs.kms2007.sec5 import figure_net
from casteljau.report import figures as figs

TOL = 1e-9
DOCS = ["kms2007", "gms2006"]
# the geometry of the source figures, restated here independently of the documents' figures.py
CIRCLE = [(1, 0), (1, 1), (0, 1)]  # gms2006 Fig. 1: P0(r, 0), P1(r, r), P2(0, r), r = 1
FRAME = [(0, 0), (2, 0), (Fraction(3, 5), Fraction(3, 2))]  # gms2006 Fig. 2: x1 = 2, x2 = 0.6, y2 = 1.5


@pytest.fixture(scope="module")
def built(tmp_path_factory):
    out = tmp_path_factory.mktemp("figs")
    return out, figs.all_figures(out, DOCS)


def _floats(p):
    return tuple(float(c) for c in p)


def _expected(fig, params):
    """The evaluator's value of a sample, recomputed here from the parameters alone."""
    tag, *vals = params
    net = figure_net()
    with mpmath.workdps(18):
        if tag in ("B0", "B1", "B2", "B3"):
            return _floats(getattr(kp, tag)(net, *vals))
        if tag == "net":
            return _floats(nm.to_mpf(c) for c in net[tuple(vals)])
        if tag == "polygon":
            pts = CIRCLE if fig.label == "fig:gms2006-1" else FRAME
            return _floats(nm.to_mpf(c) for c in pts[vals[0]])
        if tag == "quarter circle":
            return _floats(nm.rational_bezier(CIRCLE, [1, mpmath.sqrt(2) / 2, 1], vals[0]))
        if tag == "arc":
            a = mpmath.pi / 2 * nm.to_mpf(vals[0])
            return (float(mpmath.cos(a)), float(mpmath.sin(a)))
        if tag == "curve":
            w1, t = vals
            return _floats(nm.rational_bezier(FRAME, [1, w1, 1], t))
    raise AssertionError(f"unknown sample tag {tag!r} in {fig.label}")


def _interior(params) -> bool:
    tag, *vals = params
    if tag == "B0":
        x, y = vals
        return x > 0 and y > 0 and x + y < 1
    if tag in ("B1", "B2", "B3"):
        return all(0 < c < 1 for c in vals)
    if tag == "net":
        i, j = vals
        return i > 0 and j > 0 and i + j < 3
    if tag == "polygon":
        return vals[0] == 1
    return 0 < vals[-1] < 1  # a curve parameter t (or the arc's alpha / (pi/2)) in [0, 1]


def _object(params):
    tag, *vals = params
    return (tag, vals[0]) if tag == "curve" else tag


def test_six_figures_with_distinct_labels_and_pdf_files(built):
    _out, fs = built
    assert len(fs) == 6
    assert len({f.label for f in fs}) == 6
    assert [f.doc for f in fs] == ["kms2007"] * 4 + ["gms2006"] * 2
    for f in fs:
        data = f.path.read_bytes()
        assert data.startswith(b"%PDF") and len(data) > 1000
        assert len(data) < 150_000, f"{f.path.name} is {len(data)} bytes"
        assert f.caption and f.label.startswith("fig:" + f.doc)


def test_samples_are_the_evaluator_values(built):
    _out, fs = built
    for f in fs:
        assert f.samples, f.label
        for params, point in f.samples:
            want = _expected(f, params)
            assert len(point) == len(want)
            assert all(abs(a - b) <= TOL for a, b in zip(point, want, strict=True)), (f.label, params)


def test_every_drawn_object_is_sampled_inside_and_on_the_boundary(built):
    _out, fs = built
    for f in fs:
        kinds: dict = {}
        for params, _ in f.samples:
            kinds.setdefault(_object(params), set()).add(_interior(params))
        for obj, seen in kinds.items():
            assert seen == {True, False}, (f.label, obj, seen)
    objects = {f.label: {_object(p) for p, _ in f.samples} for f in fs}
    assert objects["fig:kms2007-1"] == {"B0", "net"}
    assert objects["fig:kms2007-4"] == {"B3", "net"}
    assert objects["fig:gms2006-1"] == {"quarter circle", "arc", "polygon"}
    assert objects["fig:gms2006-2"] == {"polygon"} | {("curve", Fraction(w)) for w in ("1/2", "1", "2")}


def test_the_quarter_circle_samples_lie_on_the_unit_circle(built):
    _out, fs = built
    fig1 = next(f for f in fs if f.label == "fig:gms2006-1")
    for params, (x, y) in fig1.samples:
        if params[0] in ("quarter circle", "arc"):
            assert abs(x * x + y * y - 1) < 1e-12


def test_kms2007_figures_share_view_and_axis_limits_containing_the_net(built):
    _out, fs = built
    kms = [f for f in fs if f.doc == "kms2007"]
    assert len({f.limits for f in kms}) == 1 and len({f.view for f in kms}) == 1
    lim = kms[0].limits
    assert lim is not None and len(lim) == 3
    assert lim == kms_figs.axis_limits(figure_net())
    for p in figure_net().values():
        assert all(lo <= float(c) <= hi for c, (lo, hi) in zip(p, lim, strict=True))
    for f in kms:  # the sampled surface points lie in the box too (convex hull property)
        assert all(lo <= c <= hi for _, pt in f.samples for c, (lo, hi) in zip(pt, lim, strict=True))


def test_captions_name_representation_and_domain(built):
    _out, fs = built
    caps = {f.label: f.caption for f in fs}
    assert "B0(x, y), (x, y) ∈ Δ" in caps["fig:kms2007-1"]
    assert "B1(u, v), (u, v) ∈ Q" in caps["fig:kms2007-2"]
    assert "B2(s, t), (s, t) ∈ Q" in caps["fig:kms2007-3"]
    assert "B3(s, t), (s, t) ∈ Q" in caps["fig:kms2007-4"]
    assert "quarter circle" in caps["fig:gms2006-1"]
    assert all(s in caps["fig:gms2006-2"] for s in ("ellipse", "parabola", "hyperbola"))


def test_second_run_is_byte_identical(built, tmp_path):
    out, fs = built
    again = figs.all_figures(tmp_path, DOCS)
    assert [f.label for f in again] == [f.label for f in fs]
    for a, b in zip(fs, again, strict=True):
        assert a.path.name == b.path.name
        assert a.path.read_bytes() == b.path.read_bytes(), a.path.name
        assert a.samples == b.samples


def test_dispatch_unknown_keys_and_repeats(tmp_path):
    assert figs.all_figures(tmp_path, ["no-such-doc"]) == []
    fs = figs.all_figures(tmp_path, ["gms2006", "unknown", "gms2006"])
    assert [f.label for f in fs] == ["fig:gms2006-1", "fig:gms2006-2"]


def test_step_parameter(tmp_path):
    fs = kms_figs.figures(tmp_path, m=4)
    assert len(fs) == 4 and all("1/4" in f.caption for f in fs)
    grid = {p for p in nm.grid_square(4)}
    assert all(tuple(p[1:]) in grid for f in fs[1:] for p, _ in f.samples if p[0] != "net")
    with pytest.raises(ValueError):
        kms_figs.figures(tmp_path, m=0)
