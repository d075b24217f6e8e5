"""Metamorphic properties: results move exactly with the polygon under exact similarities.

Translations, scalings, rotations by rational rotations such as (3/5, 4/5), mirroring
(which reverses the orientation), reversing the vertex list and cyclic relabelling: the
grasps found, their finger points, squared distances and intervals must transform exactly.
"""

from __future__ import annotations

import itertools
from collections import Counter
from collections.abc import Callable
from dataclasses import dataclass
from fractions import Fraction

from hypothesis import given, settings
from hypothesis import strategies as st

from exactcap import Polygon, analyse
from exactcap.arithmetic.radicals import compare_sqrt_differences
from exactcap.strategies import notched_rectangles, simple_polygons, star_polygons
from tests.helpers import NOTCHED_RECTANGLE, as_fractions, canonical_grasp

Point = tuple[Fraction, Fraction]
ROTATIONS = [(Fraction(3, 5), Fraction(4, 5)), (Fraction(5, 13), Fraction(-12, 13)),
             (Fraction(-8, 17), Fraction(15, 17)), (Fraction(0), Fraction(1))]  # fmt: skip


@dataclass(frozen=True)
class Similarity:
    """A map of vertex lists with its effect on points, indices and squared lengths."""

    name: str
    vertices: Callable[[list[Point]], list[Point]]
    point: Callable[[Point], Point]
    vertex: Callable[[int, int], int]
    edge: Callable[[int, int], int]
    squared_scale: Fraction


def pointwise(name: str, f: Callable[[Point], Point], squared_scale: Fraction) -> Similarity:
    return Similarity(
        name, lambda vs: [f(p) for p in vs], f, lambda i, n: i, lambda j, n: j, squared_scale
    )


def translation(dx: Fraction, dy: Fraction) -> Similarity:
    return pointwise("translate", lambda p: (p[0] + dx, p[1] + dy), Fraction(1))


def scaling(s: Fraction) -> Similarity:
    return pointwise("scale", lambda p: (s * p[0], s * p[1]), s * s)


def rotation(c: Fraction, s: Fraction) -> Similarity:
    return pointwise("rotate", lambda p: (c * p[0] - s * p[1], s * p[0] + c * p[1]), Fraction(1))


MIRROR = pointwise("mirror", lambda p: (-p[0], p[1]), Fraction(1))
REVERSE = Similarity(
    "reverse",
    lambda vs: list(reversed(vs)),
    lambda p: p,
    lambda i, n: n - 1 - i,
    lambda j, n: (n - 2 - j) % n,
    Fraction(1),
)


def cyclic(k: int) -> Similarity:
    return Similarity(
        "cyclic",
        lambda vs: vs[k % len(vs) :] + vs[: k % len(vs)],
        lambda p: p,
        lambda i, n: (i - k) % n,
        lambda j, n: (j - k) % n,
        Fraction(1),
    )


def normal_form(grasp: tuple) -> tuple:
    """Forget the order of symmetric features (types 1, 3, 6), keep everything else."""
    gtype, kind, features, where, d2, interval = grasp
    pairs = tuple(zip(features, where, strict=True))
    if gtype in (1, 3, 6):
        pairs = tuple(sorted(pairs, key=lambda pair: pair[0]))
    return (gtype, kind, pairs, d2, interval)


def moved(grasp: tuple, t: Similarity, n: int) -> tuple:
    gtype, kind, features, where, d2, interval = grasp
    features = tuple((k, t.vertex(i, n) if k == "vertex" else t.edge(i, n)) for k, i in features)
    if gtype == 3:
        where = tuple(frozenset(t.point(p) for p in segment) for segment in where)
    else:
        where = tuple(t.point(p) for p in where)
    scale = t.squared_scale
    if interval is not None:
        interval = (interval[0] * scale, interval[1] * scale)
    return normal_form((gtype, kind, features, where, d2 * scale, interval))


def check(vertices: list[Point], t: Similarity) -> None:
    n = len(vertices)
    before = analyse(Polygon(vertices), include_stretching="all")
    after = analyse(Polygon(t.vertices(vertices)), include_stretching="all")
    expected = Counter(moved(canonical_grasp(g), t, n) for g in before.grasps)
    got = Counter(normal_form(canonical_grasp(g)) for g in after.grasps)
    assert got == expected, t.name
    for ranked in (before.ranked, after.ranked):
        for wider, narrower in itertools.pairwise(ranked):
            a, b = wider.interval, narrower.interval
            assert a is not None and b is not None
            assert (
                compare_sqrt_differences(a.hi_squared, a.lo_squared, b.hi_squared, b.lo_squared)
                >= 0
            )


rationals = st.fractions(min_value=-100, max_value=100, max_denominator=30)
similarities = st.one_of(
    st.builds(translation, rationals, rationals),
    st.builds(scaling, st.fractions(min_value=Fraction(1, 30), max_value=50, max_denominator=30)),
    st.sampled_from([rotation(c, s) for c, s in ROTATIONS]),
    st.just(MIRROR),
    st.just(REVERSE),
    st.builds(cyclic, st.integers(1, 40)),
)
polygons = st.one_of(star_polygons(max_vertices=12), notched_rectangles(), simple_polygons())


@settings(max_examples=200, deadline=None)
@given(polygons, similarities)
def test_results_transform_exactly(vertices: list[Point], t: Similarity) -> None:
    check(vertices, t)


def test_notched_rectangle_under_every_similarity() -> None:
    vertices = as_fractions(NOTCHED_RECTANGLE)
    for t in [translation(Fraction(1, 3), Fraction(-7, 2)), scaling(Fraction(3, 7)), MIRROR,
              REVERSE, cyclic(3), *(rotation(c, s) for c, s in ROTATIONS)]:  # fmt: skip
        check(vertices, t)


def test_reversed_notched_rectangle_reports_same_grasp_in_reversed_indices() -> None:
    (forward,) = analyse(Polygon(NOTCHED_RECTANGLE)).ranked
    (backward,) = analyse(Polygon(list(reversed(NOTCHED_RECTANGLE)))).ranked
    assert [f.index for f in forward.features] == [2, 7]
    assert sorted(9 - f.index for f in backward.features) == [2, 7]
    assert forward.interval == backward.interval or (
        forward.interval is not None
        and backward.interval is not None
        and (forward.interval.lo_squared, forward.interval.hi_squared)
        == (backward.interval.lo_squared, backward.interval.hi_squared)
    )


@settings(max_examples=25, deadline=None)
@given(polygons, st.sampled_from([2**4000 + 12345, Fraction(3, 2**3000 + 7), Fraction(2**1100)]))
def test_scalings_beyond_the_double_range(vertices: list[Point], factor: Fraction) -> None:
    """Coordinates whose doubles overflow (or underflow to 0): no float filter certifies
    anything, every decision falls back to exact integers, and the answers only scale. A
    decision on fixed features (an edge's own length) once broke the exact-float stage here."""
    check(vertices, scaling(Fraction(factor)))
