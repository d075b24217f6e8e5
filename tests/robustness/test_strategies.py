"""The public strategies: valid polygons with the degeneracies they promise, in either
orientation, no fallback shapes, and eager ``InvalidArgument`` validation."""

from __future__ import annotations

from fractions import Fraction

import pytest
from hypothesis import HealthCheck, Phase, given, settings
from hypothesis import strategies as st
from hypothesis.errors import InvalidArgument

from exactcap import Polygon, analyse
from exactcap import strategies as strats
from exactcap.grasps.equilibrium import GraspKind
from exactcap.grasps.explain import explain
from exactcap.grasps.model import EdgeFeature, VertexFeature

relaxed = settings(max_examples=60, deadline=None, suppress_health_check=list(HealthCheck))


def draws(strategy: st.SearchStrategy, count: int = 100) -> list:
    """``count`` derandomized draws (generation only)."""
    seen: list = []

    @settings(max_examples=count, database=None, derandomize=True, deadline=None,
              suppress_health_check=list(HealthCheck), phases=[Phase.generate])  # fmt: skip
    @given(strategy)
    def collect(vertices) -> None:
        seen.append(vertices)

    collect()
    return seen


def twice_area(vertices) -> Fraction:
    n = len(vertices)
    return sum(
        vertices[i][0] * vertices[(i + 1) % n][1] - vertices[(i + 1) % n][0] * vertices[i][1]
        for i in range(n)
    )


def vertex(vertices, i: int) -> VertexFeature:
    """Counter-clockwise vertex ``i`` of a family, in the drawn orientation."""
    n = len(vertices)
    return VertexFeature(i if twice_area(vertices) > 0 else (n - i) % n)


def edge(vertices, j: int) -> EdgeFeature:
    """Counter-clockwise edge ``j`` of a family, in the drawn orientation."""
    n = len(vertices)
    index = j if twice_area(vertices) > 0 else (n - 1 - j) % n
    return EdgeFeature(index, (index,))


@relaxed
@given(
    st.one_of(
        strats.near_degenerate_polygons(), strats.star_polygons(), strats.simple_polygons(),
        strats.staircase_polygons(), strats.notched_rectangles(), strats.kettner_polygons(),
    )
)  # fmt: skip
def test_every_family_is_valid(vertices) -> None:
    Polygon(vertices)


@relaxed
@given(strats.cone_ray_polygons(offset="exact"))
def test_cone_ray_family_has_an_exact_zero_cone_test(vertices) -> None:
    # Vertices 2 (Lambda apex) and 7 (V apex): n - m lies on a bounding ray of m's cone.
    pair = (vertex(vertices, 2), vertex(vertices, 7))
    reasons = explain(Polygon(vertices), GraspKind.SQUEEZING, pair)
    assert any(r.exact_value == 0 and "cone at" in r.name for r in reasons)
    assert all(len(str(c).split("/")[-1]) <= 4 for x, y in vertices for c in (x, y))  # <= 3 digits


@relaxed
@given(strats.cone_ray_polygons(offset="ulp"))
def test_ulp_offset_breaks_the_tie_by_one_ulp(vertices) -> None:
    pair = (vertex(vertices, 2), vertex(vertices, 7))
    cone = [r for r in explain(Polygon(vertices), GraspKind.SQUEEZING, pair) if "cone at" in r.name]
    assert all(r.exact_value != 0 for r in cone)
    assert min(abs(r.exact_value) for r in cone) < Fraction(1, 10**12)


@relaxed
@given(strats.feet_at_edge_ends())
def test_feet_family_has_a_foot_exactly_at_an_edge_end(vertices) -> None:
    # Vertex 2 (the Lambda apex) against edge 6 (from F to E): the foot is E, an end.
    pair = (vertex(vertices, 2), edge(vertices, 6))
    reasons = explain(Polygon(vertices), GraspKind.SQUEEZING, pair)
    assert any(r.name.startswith("foot") and r.exact_value == 0 for r in reasons)


@relaxed
@given(strats.collinear_decimal_polygons())
def test_collinear_family_is_exactly_collinear_somewhere(vertices) -> None:
    polygon = Polygon(vertices)
    sides = explain(polygon, GraspKind.SQUEEZING, (edge(vertices, 1), edge(vertices, 6)))
    parallel = any(r.name == "edges parallel" and r.exact_value == 0 for r in sides)
    on_line = any(
        r.name == "vertex on the edge's inner side" and r.exact_value == 0
        for j in (6, 7)
        for r in explain(polygon, GraspKind.SQUEEZING, (vertex(vertices, 2), edge(vertices, j)))
    )
    assert parallel or on_line


@relaxed
@given(strats.kettner_polygons())
def test_kettner_family_has_a_nearly_straight_vertex(vertices) -> None:
    polygon = Polygon(vertices)
    turn = explain(polygon, GraspKind.SQUEEZING, (vertex(vertices, 1), vertex(vertices, 3)))[-2]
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


def test_orientation_is_what_was_asked() -> None:
    for orientation, sign in (("clockwise", -1), ("counterclockwise", 1)):
        for strategy in (strats.star_polygons, strats.staircase_polygons, strats.feet_at_edge_ends):
            drawn = draws(strategy(orientation=orientation), 20)
            assert all(twice_area(v) * sign > 0 for v in drawn), (strategy, orientation)


def test_staircases_hold_strict_type_1_grasps_and_type_2_ties() -> None:
    drawn = draws(strats.staircase_polygons(), 100)
    grasped = [v for v in drawn if any(int(g.type) == 1 for g in analyse(Polygon(v)).ranked)]
    assert len(grasped) >= 10
    for vertices in drawn[:30]:
        assert not any(int(g.type) == 2 for g in analyse(Polygon(vertices)).grasps)


def test_star_polygons_have_no_fallback_shape() -> None:
    drawn = draws(strats.star_polygons(min_vertices=8, max_vertices=12), 200)
    assert sum(len(v) < 6 for v in drawn) < 10  # the old fallback triangle was 26% of draws
    assert all(len(v) >= 3 for v in draws(strats.star_polygons(max_vertices=3), 30))


def test_kettner_is_not_in_the_near_degenerate_mix() -> None:
    drawn = draws(strats.near_degenerate_polygons(), 200)
    corners = {(Fraction(12), Fraction(12)), (Fraction(24), Fraction(24))}  # Kettner's q and r
    assert not any(corners <= set(v) for v in drawn)


@pytest.mark.parametrize(
    "build",
    [
        lambda: strats.star_polygons(min_vertices=5, max_vertices=4),
        lambda: strats.star_polygons(bound=2.5),
        lambda: strats.star_polygons(bound=2, min_vertices=30),
        lambda: strats.simple_polygons(bound=2, min_vertices=30),
        lambda: strats.notched_rectangles(alignment="diagonal"),
        lambda: strats.notched_rectangles(width=2, height=2, max_denominator=1),
        lambda: strats.notched_rectangles(decimal_places=(3, 1)),
        lambda: strats.notched_rectangles(decimal_places=3),
        lambda: strats.cone_ray_polygons(offset="half"),
        lambda: strats.feet_at_edge_ends(decimal_places=(1, 40)),
        lambda: strats.scaled_polygons(min_exponent=5, max_exponent=1),
        lambda: strats.scaled_polygons(42),
        lambda: strats.scaled_polygons(max_exponent=5000),
        lambda: strats.staircase_polygons(max_steps=0),
        lambda: strats.star_polygons(orientation="sideways"),
        lambda: strats.near_degenerate_polygons(orientation="cw"),
    ],
)
def test_bad_arguments_raise_invalid_argument_when_built(build) -> None:
    with pytest.raises(InvalidArgument):
        build()
