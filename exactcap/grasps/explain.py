"""Exact reasons: why a pair of features is, or is not, an equilibrium grasp of a kind.

:func:`explain` evaluates, exactly and in the user's units, the same named decisions the
float twin and the checker use (:mod:`exactcap.robustness.float_twin`), on the exact polygon's own
counter-clockwise ring with its exact concavity. Each comes back with its exact value and
whether it meets the requirement of the asked kind, so a report can say, for example,
"vertices 2 and 7: cone at the first vertex, first ray = 0 (needs > 0)". O(1) per call
after an O(n) view of the polygon.
"""

from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction
from typing import Any

import numpy as np

from exactcap.arithmetic.rationals import format_rational
from exactcap.geometry.float_kernel import value_of
from exactcap.geometry.polygon import Polygon
from exactcap.grasps.decisions import (
    EDGE_EDGE_REQUIREMENTS,
    VERTEX_EDGE_REQUIREMENTS,
    VERTEX_VERTEX_REQUIREMENTS,
    RingView,
    edge_edge_decisions,
    turn_decisions,
    vertex_edge_decisions,
    vertex_vertex_decisions,
)
from exactcap.grasps.equilibrium import GraspKind
from exactcap.grasps.model import EdgeFeature, Feature, VertexFeature

__all__ = ["ExactReason", "ExactView", "explain"]

_TESTS = {1: "> 0", -1: "< 0", 0: "= 0"}


@dataclass(frozen=True, slots=True)
class ExactReason:
    """One decision on the exact input: its value and whether it meets the requirement."""

    subject: str
    name: str
    required: int
    exact_value: Fraction
    holds: bool

    def __str__(self) -> str:
        verdict = "holds" if self.holds else "fails"
        return (
            f"{self.subject}: {self.name} = {format_rational(self.exact_value)} "
            f"(needs {_TESTS[self.required]}: {verdict})"
        )


class ExactView:
    """A polygon's exact ring as a :class:`~exactcap.grasps.decisions.RingView` of rationals."""

    def __init__(self, polygon: Polygon) -> None:
        ring = polygon.ring
        size = len(ring)
        xs = np.array([p[0] for p in ring.points], dtype=object)
        ys = np.array([p[1] for p in ring.points], dtype=object)
        reflex = np.array(ring.reflex, dtype=bool)
        self.polygon = polygon
        self.ring = RingView.with_cones(xs, ys, np.array(ring.user_vertex), True, reflex)
        self.vertex_of_user = {user: k for k, user in enumerate(ring.user_vertex)}
        self.edge_of_user = {edge: k for k, chain in enumerate(ring.user_chain) for edge in chain}
        self.turns = value_of(turn_decisions(xs, ys, size))

    def turn(self, user_vertex: int) -> ExactReason:
        """The exact turn at a vertex: concave when negative."""
        value = Fraction(self.turns[self.vertex_of_user[user_vertex]])
        return ExactReason(
            f"vertex {user_vertex}", "turn (concave when negative)", -1, value, value < 0
        )


def explain(
    polygon: Polygon | ExactView, kind: GraspKind, features: tuple[Feature, Feature]
) -> list[ExactReason]:
    """Every decision of the candidate ``features`` for ``kind``, exactly, with turns.

    Features are in the user's indices (vertex-vertex, vertex-edge or edge-edge, in any
    order). Raises ``KeyError`` for indices that are not vertices or edges of the polygon,
    and ``ValueError`` for an edge incident to the vertex (not a candidate).
    """
    view = polygon if isinstance(polygon, ExactView) else ExactView(polygon)
    first, second = features
    if isinstance(first, EdgeFeature) and isinstance(second, VertexFeature):
        first, second = second, first
    ring = view.ring
    build: Any
    if isinstance(first, VertexFeature) and isinstance(second, VertexFeature):
        a, b = sorted((view.vertex_of_user[first.index], view.vertex_of_user[second.index]))
        build, requirements, row, column = vertex_vertex_decisions, VERTEX_VERTEX_REQUIREMENTS, a, b
        subject = f"vertices {ring.user_vertex[a]} and {ring.user_vertex[b]}"
        extra = [view.turn(first.index), view.turn(second.index)]
    elif isinstance(first, VertexFeature) and isinstance(second, EdgeFeature):
        row = view.vertex_of_user[first.index]
        column = view.edge_of_user[second.index]
        if column == row or (column + 1) % ring.size == row:
            raise ValueError(f"edge {second.index} is incident to vertex {first.index}")
        build, requirements = vertex_edge_decisions, VERTEX_EDGE_REQUIREMENTS
        subject = f"vertex {first.index} and edge {second.index}"
        extra = [view.turn(first.index)]
    else:
        assert isinstance(first, EdgeFeature) and isinstance(second, EdgeFeature)
        row, column = sorted((view.edge_of_user[first.index], view.edge_of_user[second.index]))
        build, requirements = edge_edge_decisions, EDGE_EDGE_REQUIREMENTS
        subject = f"edges {first.index} and {second.index}"
        extra = []
    decisions = build(ring.xs, ring.ys, ring, row, np.array([column]))
    reasons = []
    for name, decision in decisions.items():
        exact_value = Fraction(np.atleast_1d(value_of(decision))[0])
        required = requirements[name][kind]
        holds = (
            exact_value > 0
            if required > 0
            else exact_value < 0
            if required < 0
            else exact_value == 0
        )
        reasons.append(ExactReason(subject, name, required, exact_value, holds))
    return reasons + extra
