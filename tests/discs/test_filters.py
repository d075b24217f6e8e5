"""The float filters of the disc-finger analysis skip only work whose exact outcome is certain.

Three kinds of test: (1) the filtered analysis equals, byte for byte in its JSON document,
the unfiltered one (every pair tested exactly, no float anywhere) on the bundled examples
and on random polygons at several radii; (2) each filter's promise, checked against exact
arithmetic on hypothesis inputs (bounds enclose the exact value, nothing that may pass is
dropped); (3) hand cases at the edges of the float range (cancellation, overflow, zero).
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
    lower_bounds,
    possibly_positive,
    possibly_zero,
    upper_bounds,
)
from exactcap.arithmetic.surds import SqrtTower
from exactcap.discs.boxes import EdgeBoxes, down_up, meeting_pairs
from exactcap.discs.dstar_filter import PointDoubles, possibly_least
from exactcap.discs.grasps import analyse_grown
from exactcap.discs.grown import build_grown_boundary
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


@settings(max_examples=200, deadline=None)
@given(
    st.lists(
        st.tuples(
            st.sampled_from(["ray", "line"]),
            *(st.integers(-50, 50).map(Fraction) for _ in range(4)),
            st.tuples(st.integers(-5, 5), st.integers(-5, 5)).filter(lambda u: u != (0, 0)),
        ),
        min_size=1,
        max_size=8,
    )
)
def test_every_least_candidate_is_kept(rows: list[tuple]) -> None:  # type: ignore[type-arg]
    candidates = [(kind, (px, py), (ox, oy), u) for kind, px, py, ox, oy, u in rows]
    keep = possibly_least(candidates, PointDoubles())  # type: ignore[arg-type]

    def exact(kind: str, p: tuple[Fraction, Fraction], o: tuple[Fraction, Fraction],
              u: tuple[int, int]) -> Fraction:  # fmt: skip
        dx, dy = p[0] - o[0], p[1] - o[1]
        if kind == "ray" and dx * u[0] + dy * u[1] <= 0:
            return dx * dx + dy * dy
        cross = u[0] * dy - u[1] * dx
        return cross * cross / (u[0] ** 2 + u[1] ** 2)

    values = [exact(*c) for c in candidates]  # type: ignore[arg-type]
    least = min(values)
    assert all(keep[k] for k, value in enumerate(values) if value == least)
