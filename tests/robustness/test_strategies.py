"""The public strategies: valid polygons with the degeneracies they promise; eager validation."""

from __future__ import annotations

from fractions import Fraction

import pytest
from hypothesis import HealthCheck, given, settings

from exactcap import Polygon, analyse
from exactcap import strategies as strats
from exactcap.grasps.equilibrium import GraspKind
from exactcap.grasps.explain import explain
from exactcap.grasps.model import EdgeFeature, VertexFeature

relaxed = settings(max_examples=60, deadline=None, suppress_health_check=list(HealthCheck))


@relaxed
@given(strats.near_degenerate_polygons())
def test_near_degenerate_polygons_are_valid(vertices) -> None:
    Polygon(vertices)


@relaxed
@given(strats.cone_ray_polygons(offset="exact"))
def test_cone_ray_family_has_an_exact_zero_cone_test(vertices) -> None:
    # Vertices 2 (Lambda apex) and 7 (V apex): n - m lies on a bounding ray of m's cone.
    reasons = explain(Polygon(vertices), GraspKind.SQUEEZING, (VertexFeature(2), VertexFeature(7)))
    assert any(r.exact_value == 0 and "cone at" in r.name for r in reasons)
    assert all(len(str(c).split("/")[-1]) <= 4 for x, y in vertices for c in (x, y))  # <= 3 digits


@relaxed
@given(strats.cone_ray_polygons(offset="ulp"))
def test_ulp_offset_breaks_the_tie_by_one_ulp(vertices) -> None:
    reasons = explain(Polygon(vertices), GraspKind.SQUEEZING, (VertexFeature(2), VertexFeature(7)))
    cone = [r for r in reasons if "cone at" in r.name]
    assert all(r.exact_value != 0 for r in cone)
    assert min(abs(r.exact_value) for r in cone) < Fraction(1, 10**12)


@relaxed
@given(strats.feet_at_edge_ends())
def test_feet_family_has_a_foot_exactly_at_an_edge_end(vertices) -> None:
    # Vertex 2 (the Lambda apex) against edge 6 (from F to E): the foot is E, the edge's end.
    reasons = explain(
        Polygon(vertices), GraspKind.SQUEEZING, (VertexFeature(2), EdgeFeature(6, (6,)))
    )
    assert any(r.name == "foot before the edge's end" and r.exact_value == 0 for r in reasons)


@relaxed
@given(strats.collinear_decimal_polygons())
def test_collinear_family_is_exactly_collinear_somewhere(vertices) -> None:
    # Either the Lambda's left side (edge 1) and the V's right side (edge 6) are exactly
    # antiparallel, or the Lambda apex (vertex 2) lies exactly on the line of a V side.
    polygon = Polygon(vertices)
    sides = explain(polygon, GraspKind.SQUEEZING, (EdgeFeature(1, (1,)), EdgeFeature(6, (6,))))
    parallel = any(r.name == "edges parallel" and r.exact_value == 0 for r in sides)
    on_line = any(
        r.name == "vertex on the edge's inner side" and r.exact_value == 0
        for edge in (6, 7)
        for r in explain(
            polygon, GraspKind.SQUEEZING, (VertexFeature(2), EdgeFeature(edge, (edge,)))
        )
    )
    assert parallel or on_line


@relaxed
@given(strats.kettner_polygons())
def test_kettner_family_has_a_nearly_straight_vertex(vertices) -> None:
    turn = explain(Polygon(vertices), GraspKind.SQUEEZING, (VertexFeature(1), VertexFeature(3)))[-2]
    assert turn.name.startswith("turn") and 0 < abs(turn.exact_value) < Fraction(1, 10**12)
    assert all(Fraction(float(c)) == c for x, y in vertices for c in (x, y))  # all doubles


@relaxed
@given(strats.scaled_polygons(min_exponent=-300, max_exponent=300))
def test_scaled_polygons_keep_exact_results_up_to_scale(vertices) -> None:
    analysis = analyse(Polygon(vertices))
    assert all(
        g.interval is None or g.interval.hi_squared > g.interval.lo_squared for g in analysis.grasps
    )


@relaxed
@given(strats.notched_rectangles(decimal_places=(1, 3)))
def test_decimal_notched_rectangles_have_short_decimals(vertices) -> None:
    for x, y in vertices:
        for c in (x, y):
            assert (c * 1000).denominator == 1
            assert 0 <= c <= 10


def test_arguments_are_validated_eagerly() -> None:
    with pytest.raises(ValueError, match="max_vertices"):
        strats.star_polygons(min_vertices=5, max_vertices=4)
    with pytest.raises(TypeError, match="bound"):
        strats.star_polygons(bound=2.5)  # type: ignore[arg-type]
    with pytest.raises(ValueError, match="alignment"):
        strats.notched_rectangles(alignment="diagonal")  # type: ignore[arg-type]
    with pytest.raises(ValueError, match="offset"):
        strats.cone_ray_polygons(offset="half")
    with pytest.raises(ValueError, match="decimal_places"):
        strats.notched_rectangles(decimal_places=(3, 1))
    with pytest.raises(ValueError, match="exponent"):
        strats.scaled_polygons(min_exponent=5, max_exponent=1)
