"""Polygon validation: every refusal names its place; the sweep agrees with brute force."""

from __future__ import annotations

import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st

from exactcap import Polygon, PolygonError
from exactcap.geometry.validation import (
    IntersectionKind,
    all_collinear,
    degenerate_corners,
    describe_meeting,
    find_intersection,
    find_intersection_brute_force,
    repeated_vertex,
)


@pytest.mark.parametrize(
    ("vertices", "message"),
    [
        ([[0, 0], [1, 0]], "a polygon needs at least 3 vertices, got 2"),
        ([], "a polygon needs at least 3 vertices, got 0"),
        ([[0, 0], [1, 0], [1, 1], [0, 0]], "vertices 0 and 3 are the same point (0, 0)"),
        ([[0, 0], [2, 0], [2, 2], [2, 0], [0, 2]], "vertices 1 and 3 are the same point (2, 0)"),
        ([[0, 0], [1, 1], [2, 2]], "the polygon has zero area: all 3 vertices lie on one line"),
        ([[0, 0], [1, 1], ["5/2", "5/2"], [-1, -1]], "zero area"),
        (
            [[0, 0], ["0.7", "0.4"], ["2.1", "1.2"], [0, 3]],
            "vertex 1 (7/10, 2/5) is straight: it lies on the segment between vertices 0 and 2",
        ),
        (
            [[0, 0], [2, 0], [1, 0], [1, 1]],
            "edges 0 and 1 overlap: the boundary doubles back at vertex 1 (2, 0)",
        ),
        ([[0, 0], [2, 2], [2, 0], [0, 2]], "edges 0 and 2 cross at (1, 1)"),
        ([[0, 0], [4, 0], [4, 3], [2, -1], [0, 3]], "cross at"),
        ([[0, 0], [3, 0], [0, 1], [3, 2], [0, 2]], "vertex 2 at (0, 1) touches edge 4"),
        ([[0, 0], [4, 0], [4, 2], [1, 0], [0, 2]], "vertex 3 at (1, 0) touches edge 0"),
        (
            [[0, 0], [6, 0], [6, 4], [4, 0], [3, 4], [2, 0], [2, 4], [0, 4]],
            "touches edge 0",
        ),
        (
            [[0, 0], [4, 0], [4, 3], [3, 3], [3, 0], ["5/2", 1], [1, 1], [1, 3], [0, 3]],
            "touches edge 0",
        ),
    ],
)
def test_refusals_name_the_place(vertices: list, message: str) -> None:
    with pytest.raises(PolygonError) as caught:
        Polygon(vertices)
    assert message in str(caught.value)
    assert "\n" not in str(caught.value)


def test_crossing_point_is_exact_and_in_user_indices() -> None:
    # edge 0 from (0,0) to (3,0)... edges 1 and 3 cross at (3/2, 1/2)
    with pytest.raises(PolygonError, match=r"edges 1 and 3 cross at \(3/2, 1/2\)"):
        Polygon([[0, 0], [3, 0], [0, 1], [3, 1]])


def test_overlap_is_described_as_a_segment() -> None:
    # Edge 0 runs (0,0)-(2,0) and edge 3 runs (3,0)-(1,0): they share [1, 2] x {0}.
    xs, ys = [0, 2, 2, 3, 1, 0], [0, 0, 5, 0, 0, 5]
    meeting = describe_meeting(xs, ys, 0, 3)
    assert meeting is not None
    assert meeting.kind is IntersectionKind.OVERLAP
    assert sorted(meeting.points) == [(1, 0), (2, 0)]


def test_overlap_message() -> None:
    # The same overlap inside a polygon: a vertex of one edge lies on the other, so the
    # sweep may name either meeting; both messages are exact and true.
    vertices = [[0, 0], [2, 0], [2, 5], [3, 0], [1, 0], [0, 5]]
    with pytest.raises(PolygonError) as caught:
        Polygon(vertices)
    message = str(caught.value)
    assert message in {
        "edges 0 and 3 overlap from (1, 0) to (2, 0)",
        "vertex 4 at (1, 0) touches edge 0",
        "vertex 1 at (2, 0) touches edge 3",
    }, message


def test_orientation_does_not_matter_to_validation_messages() -> None:
    with pytest.raises(PolygonError, match="cross at"):
        Polygon(list(reversed([[0, 0], [2, 2], [2, 0], [0, 2]])))


def sweep_inputs(vertices: list[tuple[int, int]]) -> tuple[list[int], list[int]] | None:
    """Integer rings that pass every check before the sweep (its preconditions)."""
    if len(vertices) < 3 or repeated_vertex(vertices) is not None:
        return None
    xs = [x for x, _ in vertices]
    ys = [y for _, y in vertices]
    if all_collinear(xs, ys) or degenerate_corners(xs, ys):
        return None
    return xs, ys


@settings(max_examples=1500, deadline=None)
@given(st.lists(st.tuples(st.integers(0, 4), st.integers(0, 4)), min_size=3, max_size=9))
def test_sweep_agrees_with_brute_force_on_tiny_grids(vertices: list[tuple[int, int]]) -> None:
    prepared = sweep_inputs(vertices)
    assume(prepared is not None)
    assert prepared is not None
    xs, ys = prepared
    swept = find_intersection(xs, ys)
    brute = find_intersection_brute_force(xs, ys)
    assert (swept is None) == (brute is None)


@settings(max_examples=300, deadline=None)
@given(
    st.lists(st.tuples(st.integers(-1000, 1000), st.integers(-1000, 1000)), min_size=3, max_size=30)
)
def test_sweep_agrees_with_brute_force_on_random_rings(vertices: list[tuple[int, int]]) -> None:
    prepared = sweep_inputs(vertices)
    assume(prepared is not None)
    assert prepared is not None
    assert (find_intersection(*prepared) is None) == (
        find_intersection_brute_force(*prepared) is None
    )


def test_sweep_handles_vertical_edges_and_shared_x() -> None:
    # A comb with vertical teeth: many vertices share x-coordinates.
    comb = [(0, 0), (7, 0), (7, 3), (6, 3), (6, 1), (5, 1), (5, 3), (4, 3), (4, 1), (3, 1),
            (3, 3), (2, 3), (2, 1), (1, 1), (1, 3), (0, 3)]  # fmt: skip
    xs, ys = [x for x, _ in comb], [y for _, y in comb]
    assert find_intersection(xs, ys) is None
    bent = list(comb)
    bent[8] = (5, 2)  # tooth tip moved onto a neighbouring tooth's side (x = 5)
    xs, ys = [x for x, _ in bent], [y for _, y in bent]
    assert find_intersection(xs, ys) is not None
    assert find_intersection_brute_force(xs, ys) is not None
