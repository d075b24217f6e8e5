"""The polygon model: exact inputs, orientation, the map to the user's indices, merging."""

from __future__ import annotations

from fractions import Fraction

import gmpy2
import pytest

from exactcap import NumberError, Orientation, Polygon, PolygonError, analyse
from tests.helpers import NOTCHED_RECTANGLE


def test_accepts_every_exact_type_alike() -> None:
    square = [[0, 0], [1, 0], [1, 1], [0, 1]]
    forms = [
        square,
        [[str(x), str(y)] for x, y in square],
        [[Fraction(x), Fraction(y)] for x, y in square],
        [[gmpy2.mpq(x), gmpy2.mpq(y)] for x, y in square],
        [(x, y) for x, y in square],
    ]
    polygons = [Polygon(form) for form in forms]
    assert {p.vertices for p in polygons} == {polygons[0].vertices}


def test_refuses_floats_but_converts_them_on_request() -> None:
    with pytest.raises(NumberError, match=r"vertex 1: x: 0\.5 is a float"):
        Polygon([[0, 0], [0.5, 0], [0, 1]])
    binary = Polygon.from_floats([[0.0, 0.0], [0.1, 0.0], [0.0, 0.1]])
    shortest = Polygon.from_floats([[0.0, 0.0], [0.1, 0.0], [0.0, 0.1]], mode="shortest")
    assert binary.vertices[1][0] == Fraction(0.1)
    assert shortest.vertices[1][0] == Fraction(1, 10)


def test_bad_vertex_shapes_are_named() -> None:
    with pytest.raises(PolygonError, match="vertex 2 must be a pair"):
        Polygon([[0, 0], [1, 0], [1, 1, 1]])
    with pytest.raises(PolygonError, match="vertex 0 must be a pair"):
        Polygon(["00", [1, 0], [1, 1]])
    with pytest.raises(NumberError, match="vertex 1: y:"):
        Polygon([[0, 0], [1, "one"], [1, 1]])


def test_orientation_and_reflex_vertices_in_user_indices() -> None:
    ccw = Polygon(NOTCHED_RECTANGLE)
    cw = Polygon(list(reversed(NOTCHED_RECTANGLE)))
    assert ccw.orientation is Orientation.COUNTERCLOCKWISE
    assert cw.orientation is Orientation.CLOCKWISE
    assert ccw.reflex_vertices == (2, 7)
    assert cw.reflex_vertices == (2, 7)  # 9 - 7 and 9 - 2
    ring = cw.ring
    # Ring edge k joins ring vertices k and k+1; in the user's clockwise list that is the
    # user edge from user vertex ring.user_vertex[k+1] to ring.user_vertex[k].
    for k in range(len(ring)):
        (edge,) = ring.user_chain[k]
        assert {edge, (edge + 1) % 10} == {ring.user_vertex[k], ring.user_vertex[(k + 1) % 10]}


def test_decimal_collinearity_is_decided_exactly() -> None:
    # (0.7, 0.4) lies exactly on the segment from (0, 0) to (2.1, 1.2); binary floats
    # disagree, which is why the check must be exact.
    assert 0.7 * 1.2 - 0.4 * 2.1 != 0.0
    vertices = [[0, 0], ["0.7", "0.4"], ["2.1", "1.2"], [0, 3]]
    with pytest.raises(PolygonError, match=r"vertex 1 .* is straight"):
        Polygon(vertices)
    merged = Polygon(vertices, merge_collinear=True)
    assert merged.merged_vertices == (1,)
    assert len(merged.ring) == 3
    assert merged.ring.user_chain[0] == (0, 1)


def test_merged_edges_report_the_user_edge_holding_the_finger() -> None:
    # The Lambda-notch rectangle with its top edge split at (5, 6), exactly where the
    # type-2 finger lands, and again at (2, 6).
    split = [[0, 0], [4, 0], [5, 1], [6, 0], [10, 0], [10, 6], [5, 6], [2, 6], [0, 6]]
    with pytest.raises(PolygonError, match=r"vertex 6 .* is straight"):
        Polygon(split)
    polygon = Polygon(split, merge_collinear=True)
    assert polygon.merged_vertices == (6, 7)
    (grasp,) = [g for g in analyse(polygon).ranked]
    assert grasp.type == 2
    vertex, edge = grasp.features
    assert vertex.index == 2
    assert edge.chain == (5, 6, 7)
    assert edge.index == 5  # the user edge entering the junction (5, 6)
    assert grasp.fingers[1] == (5, 6)
    assert grasp.interval is not None
    assert (grasp.interval.lo_squared, grasp.interval.hi_squared) == (25, 36)
    assert grasp.interval.witness.line == 5


def test_merge_keeps_refusing_spikes() -> None:
    with pytest.raises(PolygonError, match="doubles back"):
        Polygon([[0, 0], [2, 0], [1, 0], [1, 1]], merge_collinear=True)
