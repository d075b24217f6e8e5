"""The float twin: same algorithm, same output shape; exact wherever floats are exact."""

from __future__ import annotations

import math
from collections import Counter

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from exactcap import Polygon, analyse
from exactcap.geometry.float_kernel import value_of
from exactcap.grasps.decisions import (
    EDGE_EDGE_REQUIREMENTS,
    VERTEX_EDGE_REQUIREMENTS,
    VERTEX_VERTEX_REQUIREMENTS,
    edge_edge_decisions,
    satisfied,
    vertex_edge_decisions,
    vertex_vertex_decisions,
)
from exactcap.robustness.float_twin import float_analyse, float_ring
from exactcap.strategies import (
    notched_rectangles,
    simple_polygons,
    staircase_polygons,
    star_polygons,
)
from tests.helpers import NOTCHED_RECTANGLE


def summary(grasps) -> Counter:
    return Counter(
        (int(g.type), g.kind.value, tuple((type(f).__name__, f.index) for f in g.features))
        for g in grasps
    )


def as_floats(vertices) -> list[tuple[float, float]]:
    return [(float(x), float(y)) for x, y in vertices]


def test_notched_rectangle_matches_exact_values() -> None:
    twin = float_analyse(as_floats(NOTCHED_RECTANGLE))
    (grasp,) = twin.ranked
    assert [f.index for f in grasp.features] == [2, 7]
    assert grasp.interval is not None
    assert (grasp.interval.lo_squared, grasp.interval.hi_squared) == (16.0, 26.0)
    assert grasp.interval.hi == math.sqrt(26)
    assert summary(twin.grasps) == summary(analyse(Polygon(NOTCHED_RECTANGLE)).grasps)


@settings(max_examples=150, deadline=None)
@given(st.one_of(star_polygons(), simple_polygons(), staircase_polygons(), notched_rectangles()))
def test_twin_agrees_on_small_dyadic_polygons(vertices) -> None:
    # Coordinates are small multiples of 1/4 (or integers): every float operation of the
    # twin is exact there, so it must find exactly the exact core's grasps and types.
    exact = analyse(Polygon(vertices), include_stretching="all")
    twin = float_analyse(as_floats(vertices), include_stretching="all")
    assert summary(twin.grasps) == summary(exact.grasps)
    for float_grasp, exact_grasp in zip(twin.ranked, exact.ranked, strict=True):
        assert float_grasp.interval is not None and exact_grasp.interval is not None
        assert float_grasp.interval.lo_squared == float(exact_grasp.interval.lo_squared)


def test_reversed_input_reports_user_indices() -> None:
    forward = float_analyse(as_floats(NOTCHED_RECTANGLE))
    backward = float_analyse(as_floats(NOTCHED_RECTANGLE[::-1]))
    assert forward.ring.counterclockwise_input and not backward.ring.counterclockwise_input
    assert sorted(9 - f.index for f in backward.ranked[0].features) == [2, 7]


def test_eps_widens_or_narrows_strict_tests() -> None:
    # The T-shape's squeeze direction lies on cone rays: a negative eps (inclusive tests)
    # turns the boundary case into a grasp, a positive one keeps it out.
    t_shape = [(-1.65, -7.15), (1.65, -7.15), (1.65, 1.1), (5.15, 1.1), (5.15, 4.65),
               (-5.15, 4.65), (-5.15, 1.1), (-1.65, 1.1)]  # fmt: skip
    assert float_analyse(t_shape).ranked == ()
    assert float_analyse(t_shape, eps=1e-9).ranked == ()
    inclusive = float_analyse(t_shape, eps=-1e-9).ranked
    assert any(g.type == 1 and [f.index for f in g.features] == [2, 7] for g in inclusive)


def test_vectorised_decisions_equal_scalar_replay() -> None:
    # The checker replays single candidates with the same builders: same numbers.
    vertices = [(0.0, 0.0), (1.0, 0.0), (1.1, 0.1), (1.2, 0.0), (10.0, 0.0), (10.0, 6.0),
                (1.135, 6.0), (1.11, 0.11), (1.085, 6.0), (0.0, 6.0)]  # fmt: skip
    ring = float_ring(vertices)
    size = ring.size
    plans = [
        (vertex_vertex_decisions, lambda r: np.arange(r + 1, size)),
        (
            vertex_edge_decisions,
            lambda r: np.array([j for j in range(size) if j not in (r, (r - 1) % size)]),
        ),
        (edge_edge_decisions, lambda r: np.arange(r + 1, size)),
    ]
    for build, columns_of in plans:
        for row in range(size - 1):
            columns = columns_of(row)
            whole = {
                k: np.atleast_1d(value_of(d))
                for k, d in build(ring.xs, ring.ys, ring, row, columns).items()
            }
            for position, column in enumerate(columns):
                single = build(ring.xs, ring.ys, ring, row, np.array([column]))
                for name, decision in single.items():
                    replay = np.atleast_1d(value_of(decision))[0]
                    vector = whole[name][position if len(whole[name]) > 1 else 0]
                    assert replay == vector or (math.isnan(replay) and math.isnan(vector))


def test_requirements_are_consistent() -> None:
    for requirements in (
        VERTEX_VERTEX_REQUIREMENTS,
        VERTEX_EDGE_REQUIREMENTS,
        EDGE_EDGE_REQUIREMENTS,
    ):
        for needs in requirements.values():
            assert set(needs.values()) <= {-1, 0, 1}
    assert satisfied(np.array([0.0]), 0, 0.0)[0]
    assert not satisfied(np.array([0.0]), 1, 0.0)[0]
