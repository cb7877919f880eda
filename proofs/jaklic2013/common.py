r"""Shared notation of jaklic2013 (Jaklič, *Krivulje in ploskve v računalniško podprtem
geometrijskem oblikovanju*, Ljubljana 2013).

Bernstein polynomials :math:`B_i^n(t) = \binom{n}{i} t^i (1-t)^{n-i}` (3.1) with the zero
convention (3.4); control points ``b[j]`` are independent symbolic points (one scalar symbol per
point stands for every coordinate, the identities being linear in the points).
"""

from __future__ import annotations

from functools import partial

import sympy as sp

from casteljau.model.claim import Source
from casteljau.model.claim import claim as make_claim

KEY = "jaklic2013"
#: the one claim constructor, bound to this document (every argument by keyword)
claim = partial(make_claim, doc=KEY)
n, i, j, k, r, m = sp.symbols("n i j k r m", integer=True)
t, s, u, v, w = sp.symbols("t s u v w", real=True)
b = sp.IndexedBase("b")


def src(section: str, label: str, where: str) -> Source:
    """A location in the notes: chapter/section, printed label ((3.8), Izrek 5), short text."""
    return Source(KEY, section, label, where)
