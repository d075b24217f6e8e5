"""The float filters of the disc-finger analysis skip only work whose exact outcome is certain.

Four kinds of test: (1) the filtered analysis equals, byte for byte in its JSON document,
the unfiltered one (every pair tested exactly, no float anywhere) on the bundled examples
and on random polygons at several radii; (2) each filter's promise, checked against exact
arithmetic on hypothesis inputs (bounds enclose the exact value, nothing that may pass is
dropped, what is marked certain passes exactly, width bounds enclose the exact width);
(3) hand cases at the edges of the float range (cancellation, overflow, zero); (4) the
filtered analysis defers its exact values and builds each once.
"""

from __future__ import annotations

import math
from fractions import Fraction

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from exactcap import Polygon
from exactcap.arithmetic.float_filter import (
    Enclosed,
    certainly_positive,
    lower_bounds,
    possibly_positive,
    possibly_zero,
    upper_bounds,
)
from exactcap.arithmetic.surds import SqrtTower
from exactcap.discs.boxes import EdgeBoxes, down_up, meeting_pairs
from exactcap.discs.candidates import FeatureFloats, arc_corner_pairs, piece_pairs, type1_pairs
from exactcap.discs.dstar_filter import PointDoubles, least_candidates, possibly_least
from exactcap.discs.equilibria import _arc_arc, _arc_corner, _arc_edge
from exactcap.discs.grasps import analyse_disc, analyse_grown
from exactcap.discs.grown import build_grown_boundary, grow
from exactcap.discs.predicates import type1_kind
from exactcap.errors import PolygonError
from exactcap.inputs.polygon_files import load_polygon
from exactcap.reports.discs import disc_document
from exactcap.reports.formatting import dumps
from exactcap.strategies import simple_polygons, star_polygons
from tests.helpers import NOTCHED_RECTANGLE, ROOT

EXAMPLES = ["notched-rectangle.json", "lambda-notch.json", "fork.json", "glyphs/glyph-S.json"]


def _document(polygon: Polygon, radius: Fraction, prefilter: bool) -> str:
    tower = SqrtTower()
    boundary = build_grown_boundary(
        polygon, radius, tower, polygon.ring.points, radius, prefilter=prefilter
    )
    return dumps(disc_document(analyse_grown(boundary)))


def _same_with_and_without_filters(polygon: Polygon, radius: Fraction) -> None:
    try:
        filtered = _document(polygon, radius, True)
    except Exception as error:  # the same refusal both ways
        with pytest.raises(type(error)):
            _document(polygon, radius, False)
        return
    assert filtered == _document(polygon, radius, False)


@pytest.mark.parametrize("name", EXAMPLES)
@pytest.mark.parametrize("radius", [Fraction(1, 10), Fraction(1, 2), Fraction(2)])
def test_examples_are_analysed_alike_with_and_without_filters(name: str, radius: Fraction) -> None:
    _same_with_and_without_filters(load_polygon(ROOT / "examples" / name), radius)


@settings(max_examples=40, deadline=None, derandomize=True)
@given(
    vertices=st.one_of(star_polygons(min_vertices=5, max_vertices=14), simple_polygons()),
    radius=st.sampled_from([Fraction(1, 100), Fraction(1, 3), Fraction(3, 2), Fraction(7)]),
)
def test_random_polygons_are_analysed_alike_with_and_without_filters(
    vertices: list[tuple[int, int]], radius: Fraction
) -> None:
    _same_with_and_without_filters(Polygon(vertices), radius)


def test_the_notched_rectangle_keeps_its_grasps_at_a_tiny_radius() -> None:
    # Far below every feature's size: the filters drop almost every pair, keep the grasps.
    _same_with_and_without_filters(Polygon(NOTCHED_RECTANGLE), Fraction(1, 10**9))


# -- the bounds --------------------------------------------------------------------------------
exact_numbers = st.one_of(
    st.fractions(max_denominator=10**6).filter(lambda f: abs(f) < 10**12),
    st.integers(-(2**70), 2**70).map(Fraction),
    st.integers(1, 2**60).map(lambda k: Fraction(1, k)),
)


def _enclosed(values: list[Fraction]) -> Enclosed:
    return Enclosed.of(values)


def _encloses(enclosed: Enclosed, exact: list[Fraction]) -> None:
    low, high = lower_bounds(enclosed), upper_bounds(enclosed)
    for k, value in enumerate(exact):
        assert Fraction(low[k]) <= value <= Fraction(high[k]), (k, value, low[k], high[k])


@settings(max_examples=300, deadline=None)
@given(st.lists(st.tuples(exact_numbers, exact_numbers, exact_numbers, exact_numbers), min_size=1))
def test_bounds_enclose_the_exact_value_of_cross_products_and_quotients(
    rows: list[tuple[Fraction, Fraction, Fraction, Fraction]],
) -> None:
    a, b, c, d = (_enclosed([row[k] for row in rows]) for k in range(4))
    cross = a * d - b * c
    _encloses(cross, [p * s - q * r for p, q, r, s in rows])
    _encloses(a + b - c, [p + q - r for p, q, r, _ in rows])
    quotient = cross / (c * c + d * d)
    low, high = lower_bounds(quotient), upper_bounds(quotient)
    for k, (p, q, r, s) in enumerate(rows):
        if r * r + s * s:
            assert Fraction(low[k]) <= (p * s - q * r) / (r * r + s * s) <= Fraction(high[k])


def test_cancellation_keeps_the_sign_open_and_exact_zero_is_never_dropped() -> None:
    # (1e16 + 1) - 1e16 rounds to 0 or 2 in doubles; the exact value is 1 > 0.
    big = Fraction(10**16)
    difference = _enclosed([big + 1]) - _enclosed([big])
    assert possibly_positive(difference).all()
    assert not possibly_positive(_enclosed([Fraction(-1)])).any()
    zero = _enclosed([Fraction(3)]) * _enclosed([Fraction(0)])
    assert possibly_zero(zero).all()
    assert not possibly_zero(_enclosed([Fraction(1, 3)])).any()


def test_overflow_and_nan_keep_every_candidate() -> None:
    huge = _enclosed([Fraction(10) ** 400, -(Fraction(10) ** 400)])
    assert np.isinf(huge.bound).all()
    product = huge * huge  # inf * inf, and inf - inf below: NaN
    assert possibly_positive(product).all() and possibly_positive(product - product).all()
    assert possibly_zero(product - product).all()
    assert lower_bounds(product - product)[0] == -math.inf


# -- the boxes -----------------------------------------------------------------------------------
def _distance2(
    point: tuple[Fraction, Fraction], a: tuple[int, int], b: tuple[int, int]
) -> Fraction:
    ax, ay, bx, by = (Fraction(v) for v in (*a, *b))
    dx, dy = bx - ax, by - ay
    t = ((point[0] - ax) * dx + (point[1] - ay) * dy) / (dx * dx + dy * dy)
    t = min(max(t, Fraction(0)), Fraction(1))
    qx, qy = ax + t * dx - point[0], ay + t * dy - point[1]
    return qx * qx + qy * qy


@settings(max_examples=200, deadline=None)
@given(
    vertices=star_polygons(min_vertices=3, max_vertices=12),
    x=st.fractions(-(10**7), 10**7, max_denominator=1000),
    y=st.fractions(-(10**7), 10**7, max_denominator=1000),
    radius=st.fractions(Fraction(1, 10**6), 10**7, max_denominator=10**6),
)
def test_edge_boxes_drop_only_edges_farther_than_the_radius(
    vertices: list[tuple[int, int]], x: Fraction, y: Fraction, radius: Fraction
) -> None:
    near = set(EdgeBoxes(vertices, radius).near((x, y)))
    n = len(vertices)
    for k in range(n):
        if k not in near:
            assert _distance2((x, y), vertices[k], vertices[(k + 1) % n]) > radius * radius


@given(st.lists(st.tuples(exact_numbers, exact_numbers), min_size=1, max_size=8))
def test_boxes_of_the_same_point_always_meet(points: list[tuple[Fraction, Fraction]]) -> None:
    boxes = np.array([(*down_up(x)[:1], *down_up(y)[:1], down_up(x)[1], down_up(y)[1])
                      for x, y in points])  # fmt: skip
    assert meeting_pairs(boxes).diagonal().all()


#: IV-B candidates: a ray or line through a small integer point along a small direction.
candidate_rows = st.lists(
    st.tuples(
        st.sampled_from(["ray", "line"]),
        *(st.integers(-50, 50).map(Fraction) for _ in range(4)),
        st.tuples(st.integers(-5, 5), st.integers(-5, 5)).filter(lambda u: u != (0, 0)),
    ),
    min_size=1,
    max_size=8,
)


def _exact_candidate(
    kind: str, p: tuple[Fraction, Fraction], o: tuple[Fraction, Fraction], u: tuple[int, int]
) -> Fraction:
    """The squared distance from ``p`` to the ray (or line) from ``o`` along ``u``, in Fractions."""
    dx, dy = p[0] - o[0], p[1] - o[1]
    if kind == "ray" and dx * u[0] + dy * u[1] <= 0:
        return dx * dx + dy * dy
    cross = u[0] * dy - u[1] * dx
    return cross * cross / (u[0] ** 2 + u[1] ** 2)


@settings(max_examples=200, deadline=None)
@given(candidate_rows)
def test_every_least_candidate_is_kept(rows: list[tuple]) -> None:  # type: ignore[type-arg]
    candidates = [(kind, (px, py), (ox, oy), u) for kind, px, py, ox, oy, u in rows]
    keep = possibly_least(candidates, PointDoubles())  # type: ignore[arg-type]

    values = [_exact_candidate(*c) for c in candidates]  # type: ignore[arg-type]
    least = min(values)
    assert all(keep[k] for k, value in enumerate(values) if value == least)


# -- what the filters prove --------------------------------------------------------------------
@given(
    st.lists(exact_numbers, min_size=1, max_size=6), st.lists(exact_numbers, min_size=1, max_size=6)
)
def test_certainly_positive_only_where_the_exact_value_is(
    left: list[Fraction], right: list[Fraction]
) -> None:
    size = min(len(left), len(right))
    left, right = left[:size], right[:size]
    difference = _enclosed(left) * _enclosed(right) - _enclosed(right)
    certain = certainly_positive(difference)
    for k in range(size):
        if certain[k]:
            assert left[k] * right[k] - right[k] > 0


def _proven_pairs_pass_their_exact_tests(polygon: Polygon, radius: Fraction) -> int:
    """Every pair a filter marks certain passes the unchanged exact test; returns how many."""
    boundary = grow(polygon, radius)
    floats = FeatureFloats.of(boundary)
    corners = [c for c in boundary.corners if c.reflex]
    pieces = boundary.pieces
    proven = 0
    pairs, kinds = type1_pairs(floats, include_stretching=True)
    for (i, j), kind in zip(pairs, kinds, strict=True):
        if kind is not None:
            assert type1_kind(boundary, corners[i], corners[j]) == kind
            proven += 1
    kept = piece_pairs(floats)
    for (i, j), certain in zip(kept.pairs, kept.certain, strict=True):
        if certain:
            kinds2 = (pieces[i].kind, pieces[j].kind)
            assert kinds2 != ("edge", "edge")  # parallel is an exact zero: never proven
            if kinds2 == ("arc", "arc"):
                assert _arc_arc(boundary, i, j, False) is not None
            else:
                arc, edge = (i, j) if kinds2[0] == "arc" else (j, i)
                # the vertex's own edges are skipped combinatorially, before any test
                if pieces[edge].source not in (
                    pieces[arc].source,
                    (pieces[arc].source - 1) % len(polygon.ring),
                ):
                    assert _arc_edge(boundary, arc, edge, False) is not None
            proven += 1
    kept = arc_corner_pairs(floats)
    for (arc, k), certain in zip(kept.pairs, kept.certain, strict=True):
        if certain and corners[k].index not in (arc, (arc + 1) % len(pieces)):
            assert _arc_corner(boundary, arc, corners[k], False) is not None
            proven += 1
    return proven


@pytest.mark.parametrize("name", EXAMPLES)
@pytest.mark.parametrize("radius", [Fraction(1, 10), Fraction(2)])
def test_pairs_the_filters_prove_pass_exactly_on_the_examples(name: str, radius: Fraction) -> None:
    polygon = load_polygon(ROOT / "examples" / name)
    try:
        grow(polygon, radius)
    except PolygonError:
        pytest.skip("the grown boundary touches itself")
    assert _proven_pairs_pass_their_exact_tests(polygon, radius) > 0


@settings(max_examples=30, deadline=None, derandomize=True)
@given(
    vertices=star_polygons(min_vertices=5, max_vertices=14),
    radius=st.sampled_from([Fraction(1, 100), Fraction(1, 3), Fraction(3, 2)]),
)
def test_pairs_the_filters_prove_pass_exactly(
    vertices: list[tuple[int, int]], radius: Fraction
) -> None:
    polygon = Polygon(vertices)
    try:
        grow(polygon, radius)
    except PolygonError:
        return
    _proven_pairs_pass_their_exact_tests(polygon, radius)


@settings(max_examples=200, deadline=None)
@given(
    candidate_rows,
    st.tuples(*(st.integers(-20, 20).map(Fraction) for _ in range(4))),
)
def test_width_bounds_enclose_the_exact_width(rows: list[tuple], ends: tuple) -> None:  # type: ignore[type-arg]
    """``least_candidates`` bounds ``sqrt(least candidate) - |mn|``, checked in surds."""
    candidates = [(kind, (px, py), (ox, oy), u) for kind, px, py, ox, oy, u in rows]
    m, n = (ends[0], ends[1]), (ends[2], ends[3])
    (least,) = least_candidates([candidates], [(m, n)], PointDoubles())  # type: ignore[list-item]

    tower = SqrtTower()
    hi2 = min(_exact_candidate(*c) for c in candidates)  # type: ignore[arg-type]
    lo2 = (m[0] - n[0]) ** 2 + (m[1] - n[1]) ** 2
    width = tower.sqrt(hi2) - tower.sqrt(lo2)
    low, high = least.width_bounds
    if math.isfinite(low):
        assert (width - Fraction(low)).sign() >= 0
    if math.isfinite(high):
        assert (width - Fraction(high)).sign() <= 0


def test_a_prefiltered_analysis_builds_values_only_when_read() -> None:
    """The deferred values are built on first access, once, and equal the eager analysis's."""
    polygon = load_polygon(ROOT / "examples" / "fork.json")
    lazy = analyse_disc(polygon, Fraction(1, 10))
    assert lazy.others and any(g.interval is not None for g in lazy.grasps)
    assert not any("construction" in vars(o) for o in lazy.others)
    assert not any("ends" in vars(g.interval) for g in lazy.grasps if g.interval is not None)
    tower = SqrtTower()
    eager = analyse_grown(
        build_grown_boundary(polygon, Fraction(1, 10), tower, polygon.ring.points,
                             Fraction(1, 10), prefilter=False)
    )  # fmt: skip
    assert all("construction" in vars(o) for o in eager.others)
    for a, b in zip(lazy.others, eager.others, strict=True):
        assert a == b and str(a.fingers) == str(b.fingers) and str(a.distance2) == str(b.distance2)
        assert a.construction is a.construction  # built once
    for a, b in zip(lazy.grasps, eager.grasps, strict=True):
        assert (a.interval is None) == (b.interval is None)
        if a.interval is not None and b.interval is not None:
            assert str(a.interval.hi2) == str(b.interval.hi2)
            assert a.interval.attained_by == b.interval.attained_by
