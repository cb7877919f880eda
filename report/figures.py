"""Figures of the report: the shared drawing helpers, and every document's figures collected.

A document draws its own figures in ``casteljau.proofs.<key>.figures`` (a function
``figures(outdir) -> list[Figure]``, found by :func:`all_figures`; a document without that module
has none).

Every drawn curve or surface point is computed by the independent evaluator `casteljau.numeric`
(mpmath at :data:`DIGITS` significant digits, converted to float only for drawing); nothing here
uses sympy or `casteljau.symbolic`.  Matplotlib is used through its object API with the PDF
canvas (no pyplot, no global backend switch), with the creation date removed from the metadata so
that a second run writes byte-identical files.

Each :class:`Figure` carries ``samples``: pairs ``(parameters, point)`` of what was drawn, where
``parameters = (tag, *values)`` names the drawn object and its parameters (e.g. ``("B2", s, t)``
for a surface point, ``("net", i, j)`` for a control point, ``("curve", w1, t)`` for a point of
a rational quadratic in standard form) and ``point`` is the drawn float point.  Tests recompute
the points from the tags; the report builder ignores them.
"""

from __future__ import annotations

import pathlib
from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass, field
from fractions import Fraction
from pathlib import Path

import matplotlib
from matplotlib.backends.backend_pdf import FigureCanvasPdf
from matplotlib.figure import Figure as MplFigure
from mpl_toolkits.mplot3d import Axes3D  # noqa: F401  (registers the "3d" projection)

__all__ = ["DIGITS", "FIGSIZE", "RC", "Figure", "all_figures", "floats", "new_figure", "save", "pick",
           "steps", "curve_samples", "limits2d", "point_labels"]

#: Working precision (significant decimal digits) of every evaluation behind a drawn point.
DIGITS = 18
#: Figure size in inches: readable at \linewidth of a LaTeX article.
FIGSIZE = (4.5, 3.5)

RC = {
    "font.size": 8,
    "axes.titlesize": 9,
    "axes.labelsize": 8,
    "xtick.labelsize": 7,
    "ytick.labelsize": 7,
    "legend.fontsize": 7.5,
    "lines.linewidth": 1.0,
    "pdf.compression": 9,
    "pdf.fonttype": 3,  # subset Type 3 fonts: small files
    "path.simplify": False,  # draw exactly the evaluated points
    "svg.hashsalt": "casteljau",
    "axes.unicode_minus": True,
}
_METADATA = {"CreationDate": None, "Creator": "casteljau.report.figures", "Producer": None}

Limits = tuple[tuple[float, float], ...]
Params = tuple
Sample = tuple[Params, tuple[float, ...]]
F = Fraction


@dataclass
class Figure:
    """One written figure and what the report needs to include it."""

    path: pathlib.Path  # the written PDF
    label: str  # e.g. "fig:kms2007-1"
    caption: str  # plain text (the builder escapes it)
    doc: str  # "kms2007" or "gms2006"
    samples: list[tuple[tuple, tuple]] = field(default_factory=list)  # (parameters, drawn point)
    limits: Limits | None = None  # axis limits read back from the drawn axes: (x, y) or (x, y, z)
    view: tuple[float, float] | None = None  # (elev, azim) of a 3D figure


# --------------------------------------------------------------------------- helpers


def floats(p: Sequence[object]) -> tuple[float, ...]:
    return tuple(float(c) for c in p)  # type: ignore[arg-type]


def new_figure() -> tuple[MplFigure, FigureCanvasPdf]:
    fig = MplFigure(figsize=FIGSIZE)
    return fig, FigureCanvasPdf(fig)


def save(fig: MplFigure, path: Path) -> Path:
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, format="pdf", metadata=_METADATA)
    return path


def pick(points: Sequence[tuple[F, F]], interior: Callable[[F, F], bool], k: int = 3) -> list[tuple[F, F]]:
    """A few grid parameters: the corners and an edge point (boundary) and up to k interior ones."""
    boundary = [p for p in points if not interior(*p)]
    inner = [p for p in points if interior(*p)]
    corners = [p for p in boundary if all(c in (0, 1) for c in p)]
    edge = [p for p in boundary if p not in corners]
    chosen = corners + edge[len(edge) // 3: len(edge) // 3 + 2]
    if inner:
        step = max(1, len(inner) // k)
        chosen += inner[len(inner) // (2 * k)::step][:k]
    return list(dict.fromkeys(chosen))


#: points per drawn curve
CURVE_STEPS = 96

Line = list[tuple[F, F]]


def steps(count: int = CURVE_STEPS) -> list[F]:
    """The parameters k/count, k = 0..count, of a drawn curve."""
    return [F(k, count) for k in range(count + 1)]


def curve_samples(tag: tuple, ts: Sequence[F], pts: dict[F, tuple[float, ...]]) -> list[Sample]:
    picks = [ts[0], ts[len(ts) // 4], ts[len(ts) // 2], ts[-1]]
    return [((*tag, t), pts[t]) for t in dict.fromkeys(picks)]


def limits2d(ax) -> tuple[tuple[float, float], tuple[float, float]]:
    (x0, x1), (y0, y1) = ax.get_xlim(), ax.get_ylim()
    return (float(x0), float(x1)), (float(y0), float(y1))


def point_labels(ax, points, names, offsets) -> None:
    for p, name, off in zip(points, names, offsets, strict=True):
        ax.annotate(name, xy=p, xytext=off, textcoords="offset points", fontsize=8,
                    ha="center", va="center")


def all_figures(outdir: Path, docs: Iterable[str]) -> list[Figure]:
    """The figures of each document key in ``docs`` (in that order, each key once): the
    ``figures`` function of ``casteljau.proofs.<key>.figures``; a document without it has none."""
    import importlib
    import importlib.util

    out: list[Figure] = []
    for doc in dict.fromkeys(docs):
        name = f"casteljau.proofs.{doc}.figures"
        try:
            found = importlib.util.find_spec(name) is not None
        except ModuleNotFoundError:  # not a document of the project
            found = False
        if found:
            with matplotlib.rc_context(RC):
                out += importlib.import_module(name).figures(Path(outdir))
    return out
