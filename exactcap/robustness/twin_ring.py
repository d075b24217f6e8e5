"""The twin's ring in three arithmetics: its doubles, exactness flags and exact rationals.

The float twin decides on the nearest doubles of the user's coordinates, in the ring order
it chose itself (it may have reversed the list, and it sees no merged vertices). A
:class:`TwinRing` holds that ring three times over: as the doubles, as per-coordinate flags
"this double is the user's number exactly", and as the exact rationals; and the maps
between the twin's indices and the user's. Any decision of :mod:`exactcap.grasps.decisions`
built on the three gives the float value, whether its inputs were exact, and the exact
value of the same expression: :meth:`TwinRing.records`. The orientation and turn decisions
of the ring itself are recorded once, at construction. O(n) to build, O(1) per record.
"""

from __future__ import annotations

from fractions import Fraction
from typing import Any

import numpy as np

from exactcap.geometry.float_kernel import (
    UNIT_ROUNDOFF,
    bound_of,
    exactly_evaluated_of,
    value,
    value_of,
)
from exactcap.geometry.polygon import Polygon
from exactcap.grasps.decisions import RingView, orientation_terms, turn_decisions
from exactcap.grasps.equilibrium import GraspKind
from exactcap.grasps.model import EdgeFeature, Feature, VertexFeature
from exactcap.grasps.policies import UNCERTIFIED, flags_exact
from exactcap.robustness.decision_records import (
    DecisionRecord,
    certified_signs,
    decision_record,
    is_exactly,
)
from exactcap.robustness.float_twin import FloatGrasp

__all__ = ["FeatureIdentity", "TwinRing", "feature_identity"]

#: Features as the checker matches them across the two sides (edges by their user chain).
FeatureIdentity = frozenset[tuple[str, Any]]


def feature_identity(features: tuple[Feature, Feature]) -> FeatureIdentity:
    """Features as a set that matches whichever side, and order, named them."""
    return frozenset(
        ("e", f.chain) if isinstance(f, EdgeFeature) else ("v", f.index) for f in features
    )


class TwinRing:
    """The twin's ring in three arithmetics (see the module docstring)."""

    def __init__(
        self,
        polygon: Polygon,
        ring: RingView,
        exact_points: list[tuple[Fraction, Fraction]],
        kept: list[int],
        eps: float,
    ) -> None:
        self.polygon, self.ring, self.kept, self.eps = polygon, ring, kept, eps
        size = ring.size
        order = ring.user_vertex  # ring vertex -> index into the twin's input (kept) list
        self.exact_x = np.array([exact_points[i][0] for i in order], dtype=object)
        self.exact_y = np.array([exact_points[i][1] for i in order], dtype=object)
        self.flag_x = np.array(
            [is_exactly(float(x), e) for x, e in zip(ring.xs, self.exact_x, strict=True)]
        )
        self.flag_y = np.array(
            [is_exactly(float(y), e) for y, e in zip(ring.ys, self.exact_y, strict=True)]
        )
        self.user_vertices = [kept[int(i)] for i in order]
        self.ring_of_user = {user: k for k, user in enumerate(self.user_vertices)}
        # Every ring edge joins two kept vertices: the user chain between them.
        n = len(polygon)
        chain_by_ends = {
            frozenset((chain[0], (chain[-1] + 1) % n)): chain for chain in polygon.ring.user_chain
        }
        self.chains = [
            chain_by_ends[frozenset((self.user_vertices[k], self.user_vertices[(k + 1) % size]))]
            for k in range(size)
        ]
        self.ring_edge_of_chain = {chain: k for k, chain in enumerate(self.chains)}
        self.ring_edge_of_twin_edge = {ring.user_edge(k): k for k in range(size)}
        #: Ring positions by user vertex, ring edges by the first user edge of their chain
        #: (-1 elsewhere), for matching grasps a column at a time.
        self.position_of_user = np.full(n, -1, dtype=np.int64)
        self.position_of_user[self.user_vertices] = np.arange(size)
        self.edge_of_chain_start = np.full(n, -1, dtype=np.int64)
        self.edge_of_chain_start[[chain[0] for chain in self.chains]] = np.arange(size)
        #: The exact ring in the polygon's integer frame (Python ints): every decision form is
        #: homogeneous of degree 2, so its exact value is its frame value over ``scale2``.
        frame_ring = polygon.ring
        self.frame_x = np.array([frame_ring.user_xs[u] for u in self.user_vertices], dtype=object)
        self.frame_y = np.array([frame_ring.user_ys[u] for u in self.user_vertices], dtype=object)
        self.scale2 = frame_ring.frame.scale**2
        #: The orientation decision, then the turn decision of every ring vertex.
        self.ring_records = _ring_decisions(self)
        self.turn_record = {k: self.ring_records[k + 1] for k in range(size)}

    def records(
        self,
        build: Any,
        row: int,
        column: int,
        requirements: dict[str, dict[GraspKind, int]],
        kind: GraspKind,
        subject: str,
    ) -> list[DecisionRecord]:
        """Every decision of one candidate, with its bound, exact value and status."""
        ring, columns = self.ring, np.array([column])
        floats = build(ring.xs, ring.ys, ring, row, columns)
        flags = build(self.flag_x, self.flag_y, ring, row, columns)
        exacts = build(self.exact_x, self.exact_y, ring, row, columns)
        found = []
        for name, decision in floats.items():
            # Decisions on fixed features only (an edge's own length) come out scalar.
            with np.errstate(all="ignore"):
                float_value = np.atleast_1d(value_of(decision))
                bound = np.atleast_1d(bound_of(decision))
                certified = np.atleast_1d(
                    certified_signs(
                        float_value,
                        bound,
                        np.atleast_1d(exactly_evaluated_of(decision)),
                        np.atleast_1d(flags_exact(flags[name], decision)),
                    )
                )
            exact_value = Fraction(np.atleast_1d(value_of(exacts[name]))[0])
            found.append(
                decision_record(
                    name,
                    subject,
                    requirements[name][kind],
                    float(float_value[0]),
                    float(bound[0]),
                    exact_value,
                    int(certified[0]),
                    self.eps,
                )
            )
        return found

    def float_features(self, grasp: FloatGrasp) -> tuple[Feature, Feature]:
        """The twin's features in the user's indices (its input may omit merged vertices)."""
        mapped: list[Feature] = []
        for feature in grasp.features:
            if isinstance(feature, EdgeFeature):
                chain = self.chains[self.ring_edge_of_twin_edge[feature.index]]
                mapped.append(EdgeFeature(chain[0], chain))
            else:
                mapped.append(VertexFeature(self.kept[feature.index]))
        return mapped[0], mapped[1]


def _ring_decisions(twin: TwinRing) -> tuple[DecisionRecord, ...]:
    """The orientation decision, then the turn decision of every ring vertex.

    The orientation is decided on the user's own order (the twin reverses the list when
    twice the signed area is not positive); turns on the twin's ring.
    """
    ring, size = twin.ring, twin.ring.size
    user_order = np.argsort(ring.user_vertex)  # ring positions in the user's order
    xs, ys = ring.xs[user_order], ring.ys[user_order]
    with np.errstate(all="ignore"):
        area = float(np.sum(orientation_terms(xs, ys)))
        magnitude = float(np.sum(np.abs(xs * np.roll(ys, -1)) + np.abs(np.roll(xs, -1) * ys)))
    # Summing 2n products of rounded inputs: each product is off by at most 3u of its
    # magnitude, the summation by (2n - 1)u of the magnitudes' sum.
    area_bound = (2 * size + 6) * UNIT_ROUNDOFF * (1 + 2.0**-40) * magnitude + 2.0**-1060
    exact_area = Fraction(_shoelace(twin.exact_x[user_order], twin.exact_y[user_order]))
    certified_area = 1 if abs(area) > area_bound else UNCERTIFIED
    records = [
        DecisionRecord(
            "orientation: twice the signed area (counter-clockwise when positive)",
            "the polygon",
            1,
            area,
            area_bound,
            exact_area,
            "flipped"
            if (area > 0) != (exact_area > 0)
            else ("certified" if certified_area != UNCERTIFIED else "fragile"),
        )
    ]
    turns = turn_decisions(ring.xs, ring.ys, size)
    with np.errstate(all="ignore"):
        values, bounds = value(turns), bound_of(turns)
        certified = certified_signs(
            values,
            bounds,
            exactly_evaluated_of(turns),
            flags_exact(turn_decisions(twin.flag_x, twin.flag_y, size), turns),
        )
    exact_values = value(turn_decisions(twin.exact_x, twin.exact_y, size))
    for k in range(size):
        records.append(
            decision_record(
                "turn at the vertex (concave when negative)",
                f"vertex {twin.user_vertices[k]}",
                -1,
                float(values[k]),
                float(bounds[k]),
                Fraction(exact_values[k]),
                int(certified[k]),
                twin.eps,
            )
        )
    return tuple(records)


def _shoelace(xs: Any, ys: Any) -> Any:
    """Twice the signed area, exactly, in the inputs' arithmetic."""
    size = len(xs)
    return sum(xs[k] * ys[(k + 1) % size] - xs[(k + 1) % size] * ys[k] for k in range(size))
