"""Hand-worked grasps: the values below were derived on paper (comments show the work)."""

from __future__ import annotations

from fractions import Fraction

from exactcap import Polygon, analyse
from exactcap.grasps.equilibrium import (
    GraspKind,
    vertex_edge_equilibrium,
    vertex_vertex_equilibrium,
)
from tests.helpers import NOTCHED_RECTANGLE, canonical_grasp

LAMBDA_NOTCH = [[0, 0], [4, 0], [5, 1], [6, 0], [10, 0], [10, 6], [0, 6]]


def summary(vertices: list) -> set[tuple]:
    return {
        (g.type, g.kind.value, tuple(f.index for f in g.features))
        for g in analyse(Polygon(vertices), include_stretching="all").grasps
    }


def test_notched_rectangle_type1() -> None:
    # m = v2 = (5,1), n = v7 = (5,5), both concave (turns -2). Cone at m: normals (-1,1)
    # and (1,1); n - m = (0,4) is strictly between them, and symmetrically at n.
    # lo^2 = |mn|^2 = 16. M' = rays from (5,1) along (-1,-1) and (1,-1). n1 = (6,6):
    # (n1 - m) = (1,5), dot with both ray directions <= 0, so ds^2 = 26 (the apex); by the
    # symmetry of the figure every candidate is 26: hi^2 = 26, width sqrt(26) - 4.
    analysis = analyse(Polygon(NOTCHED_RECTANGLE))
    (grasp,) = analysis.ranked
    assert grasp.type == 1 and grasp.kind is GraspKind.SQUEEZING and grasp.immobilizing
    assert [f.index for f in grasp.features] == [2, 7]
    assert grasp.fingers == ((5, 1), (5, 5))
    assert grasp.interval is not None
    assert (grasp.interval.lo_squared, grasp.interval.hi_squared) == (16, 26)
    assert grasp.interval.witness.nearest == "apex"
    assert grasp.interval.lo == 4.0 and grasp.interval.hi == 26**0.5


def test_notched_rectangle_complete_list() -> None:
    # Besides the type-1 grasp: three type-3 families (bottom-left/top-left edges 0 and 8,
    # bottom-right/top-right 3 and 5, the sides 4 and 9) and six type-6 corner pairs whose
    # joining lines lie in both corner cones. (1, 8) is NOT one: (4,6) - (4,0) = (0,6) lies
    # on the bounding ray (0,1) of vertex 1's cone, a boundary case.
    assert summary(NOTCHED_RECTANGLE) == {
        (1, "squeezing", (2, 7)),
        (3, "squeezing", (0, 8)),
        (3, "squeezing", (3, 5)),
        (3, "squeezing", (4, 9)),
        (6, "squeezing", (0, 5)),
        (6, "squeezing", (0, 8)),
        (6, "squeezing", (1, 9)),
        (6, "squeezing", (3, 5)),
        (6, "squeezing", (4, 6)),
        (6, "squeezing", (4, 9)),
    }
    ring = Polygon(NOTCHED_RECTANGLE).ring
    assert vertex_vertex_equilibrium(ring, 1, 8) is None


def test_lambda_notch_type2() -> None:
    # m = (5,1), edge 5 from (10,6) to (0,6): -nu = (0,10) is inside m's cone, the foot
    # (5,6) is inside the edge, m is below it: type 2 with lo^2 = 25. D*^2 candidates:
    # a = (10,6) and b = (0,6) against M' give 50 (apex), m1 = (4,0) and m2 = (6,0) against
    # the line y = 6 give 36: hi^2 = 36, the interval is exactly [5, 6].
    (grasp,) = analyse(Polygon(LAMBDA_NOTCH)).ranked
    assert grasp.type == 2
    assert [f.index for f in grasp.features] == [2, 5]
    assert grasp.fingers == ((5, 1), (5, 6))
    assert grasp.interval is not None
    assert (grasp.interval.lo_squared, grasp.interval.hi_squared) == (25, 36)
    assert grasp.interval.width == 1.0
    assert grasp.interval.witness.endpoint == 1 and grasp.interval.witness.line == 5


def test_lambda_notch_feet_at_edge_ends_are_not_grasps() -> None:
    # Convex vertex 6 = (0,6) against edge 1 from (4,0) to (5,1): -nu_1 = (1,-1) is inside
    # the corner's cone and (0,6) is on the inner side, but the foot is (5,1), the end of
    # the edge: not strict. Likewise vertex 5 = (10,6) against edge 2.
    ring = Polygon(LAMBDA_NOTCH).ring
    assert vertex_edge_equilibrium(ring, 6, 1) is None
    assert vertex_edge_equilibrium(ring, 5, 2) is None
    assert not any(g[0] == 4 for g in summary(LAMBDA_NOTCH))


def test_square() -> None:
    # Two parallel-edge families and the two diagonals (type 6, the paper's omission).
    assert summary([[0, 0], [1, 0], [1, 1], [0, 1]]) == {
        (3, "squeezing", (0, 2)),
        (3, "squeezing", (1, 3)),
        (6, "squeezing", (0, 2)),
        (6, "squeezing", (1, 3)),
    }
    family = next(
        g for g in analyse(Polygon([[0, 0], [1, 0], [1, 1], [0, 1]])).grasps if g.type == 3
    )
    assert family.fingers is None and family.family is not None
    assert family.distance_squared == 1


def test_t_shape_has_no_strict_type1() -> None:
    # GEOMETRY.md's public degenerate case: the concave corners (+-1.65, 1.1) are 3.3 apart
    # and the squeeze direction lies exactly on a cone ray of each. Only the stem's sides
    # form a (non-immobilizing) parallel family, down which the fingers escape.
    t_shape = [
        ["-1.65", "-7.15"], ["1.65", "-7.15"], ["1.65", "1.1"], ["5.15", "1.1"],
        ["5.15", "4.65"], ["-5.15", "4.65"], ["-5.15", "1.1"], ["-1.65", "1.1"],
    ]  # fmt: skip
    analysis = analyse(Polygon(t_shape))
    assert analysis.ranked == ()
    stem = [g for g in analysis.grasps if g.type == 3 and {f.index for f in g.features} == {1, 7}]
    assert len(stem) == 1
    assert stem[0].distance_squared == Fraction(33, 10) ** 2


def test_c_shape_stretching_type1() -> None:
    # A C opening to the right whose arms flare outwards: the mouth's inner corners (4,4)
    # and (4,8) are concave. At (4,4) the normals are (1,-8) and (-4,0), and the push away
    # from (4,8), (0,-1) = (1,-8)/8 + (-4,0)/32, is strictly inside; symmetrically at (4,8).
    # With a square mouth (arms not flared) the push would lie on a cone ray: no grasp.
    c_shape = [[0, 0], [12, 0], [12, 5], [4, 4], [4, 8], [12, 7], [12, 12], [0, 12]]
    square_mouth = [[0, 0], [6, 0], [6, 2], [2, 2], [2, 4], [6, 4], [6, 6], [0, 6]]
    assert not any(g.kind is GraspKind.STRETCHING for g in analyse(Polygon(square_mouth)).grasps)
    stretching = [g for g in analyse(Polygon(c_shape)).grasps if g.kind is GraspKind.STRETCHING]
    assert [(g.type, [f.index for f in g.features], g.immobilizing) for g in stretching] == [
        (1, [3, 4], True)
    ]
    assert stretching[0].interval is None


def test_sliver_has_edge_pinch() -> None:
    # A thin triangle: both base angles are acute, so the base direction lies inside both
    # base corners' cones: a type-6 grasp along the base itself.
    grasps = summary([[0, 0], [10, 0], [5, 1]])
    assert (6, "squeezing", (0, 1)) in grasps


def test_output_order_is_by_width_then_features() -> None:
    # Two identical notches side by side give equal-width grasps: ties are broken by the
    # features' indices.
    twin = [
        [0, 0], [4, 0], [5, 1], [6, 0], [14, 0], [15, 1], [16, 0], [20, 0], [20, 6],
        [16, 6], [15, 5], [14, 6], [6, 6], [5, 5], [4, 6], [0, 6],
    ]  # fmt: skip
    ranked = analyse(Polygon(twin)).ranked
    assert [tuple(f.index for f in g.features) for g in ranked][:2] == [(2, 13), (5, 10)]
    widths = [canonical_grasp(g)[-1] for g in ranked[:2]]
    assert widths[0] == widths[1]
