"""Why types 3-6 do not immobilize, carried out exactly; and that types 1-2 block it.

For a grasp with a finger at a convex vertex, rotating that finger about the other one
by a small rational rotation keeps the finger distance exactly and moves it strictly out
of the object in both directions (``proofs/convex_escape.py``). Type-3 families slide.
For immobilizing grasps (types 1 and 2, and stretching type 1), the same rotations of
either finger about the other push it strictly into the object.
"""

from __future__ import annotations

from fractions import Fraction

from hypothesis import given, settings
from hypothesis import strategies as st

from exactcap import Grasp, GraspType, Polygon, VertexFeature, analyse
from exactcap.strategies import notched_rectangles, simple_polygons, star_polygons
from tests.helpers import NOTCHED_RECTANGLE, Point, as_fractions, point_location


def rotated(p: Point, centre: Point, t: Fraction) -> Point:
    """``p`` rotated about ``centre`` by the rational rotation with tan(angle/2) = t."""
    c, s = (1 - t * t) / (1 + t * t), 2 * t / (1 + t * t)
    x, y = p[0] - centre[0], p[1] - centre[1]
    return (centre[0] + c * x - s * y, centre[1] + s * x + c * y)


def both_ways(p: Point, centre: Point, vertices: list[Point], location: int) -> bool:
    """Whether rotating ``p`` about ``centre`` both ways by every small angle we try (tan of
    the half-angle 2**-40 ... 2**-60) lands at ``location`` (+1 inside, -1 outside).

    Small angles matter: the claims are about the first-order motion, and a coarse angle
    can land anywhere.
    """
    return all(
        point_location(vertices, rotated(p, centre, sign * Fraction(1, 2**k))) == location
        for k in range(40, 61, 5)
        for sign in (1, -1)
    )


def convex_finger(polygon: Polygon, grasp: Grasp) -> tuple[Point, Point]:
    """(finger at a convex vertex, the other finger) of a type-4/5/6 grasp."""
    assert grasp.fingers is not None
    reflex = set(polygon.reflex_vertices)
    first = grasp.features[0]
    assert isinstance(first, VertexFeature) and first.index not in reflex
    return grasp.fingers[0], grasp.fingers[1]


def check_polygon(vertices: list[Point]) -> None:
    polygon = Polygon(vertices)
    for grasp in analyse(polygon, include_stretching="all").grasps:
        if grasp.type == GraspType.PARALLEL_EDGES:
            assert grasp.family is not None
            (a0, a1), (b0, b1) = grasp.family
            mid_a = ((a0[0] + a1[0]) / 2, (a0[1] + a1[1]) / 2)
            mid_b = ((b0[0] + b1[0]) / 2, (b0[1] + b1[1]) / 2)
            step = ((a1[0] - a0[0]) / 4, (a1[1] - a0[1]) / 4)
            slid_a = (mid_a[0] + step[0], mid_a[1] + step[1])
            slid_b = (mid_b[0] + step[0], mid_b[1] + step[1])
            assert point_location(vertices, slid_a) == 0 and point_location(vertices, slid_b) == 0
            assert not grasp.immobilizing
        elif grasp.type in (
            GraspType.CONVEX_EDGE,
            GraspType.CONVEX_CONCAVE,
            GraspType.CONVEX_CONVEX,
        ):
            finger, other = convex_finger(polygon, grasp)
            assert both_ways(finger, other, vertices, location=-1), grasp
            assert not grasp.immobilizing
        elif grasp.immobilizing:
            assert grasp.fingers is not None
            first, second = grasp.fingers
            assert both_ways(first, second, vertices, location=1), grasp
            assert both_ways(second, first, vertices, location=1), grasp


@settings(max_examples=150, deadline=None)
@given(st.one_of(star_polygons(max_vertices=10), notched_rectangles(), simple_polygons()))
def test_escape_and_blocking(vertices: list[Point]) -> None:
    check_polygon(vertices)


def test_notched_rectangle_escape_and_blocking() -> None:
    check_polygon(as_fractions(NOTCHED_RECTANGLE))
