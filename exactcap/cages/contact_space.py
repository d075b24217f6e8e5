"""The contact-space-only capture search: an upper bound on ``d+``, kept for comparison.

Allen, Rimon and Burdick's caging graph searches the contact space ``∂P x ∂P``: both fingers
stay on the boundary. Cells are pairs of edges (unordered); on a cell the squared distance
is a convex quadratic in the two edge parameters, so a cell's sublevel sets are convex;
neighbouring cells ``{a, b}`` and ``{a', b}`` (``a``, ``a'`` consecutive edges at vertex
``v``) meet along ``{v} x b`` with minimum ``dist(v, b)^2``. The same exact sweep as
:mod:`exactcap.cages.capture` (:mod:`exactcap.cages.merge_tree`) then gives each grasp the
least opening at which a *contact* motion reaches the diagonal.

Every contact motion is a motion in free space, so this value is never below the true
``d+``; it is above it exactly when the cheapest escape needs a finger to leave the
boundary and cross free space (the "tunnels" of Allen et al.: a finger moves straight
towards the other until it meets the boundary again). :func:`contact_openings` exists to
show that gap (see ``tests/cages/test_capture.py``, the handle-like polygon); the answer of
record is :func:`exactcap.cages.capture.global_openings`.

Cost: O(n^2) cells and links, sorted in O(n^2 log n).
"""

from __future__ import annotations

from collections.abc import Sequence
from fractions import Fraction

from exactcap.cages.capture import (
    FramePoint,
    GlobalOpenings,
    GraspSink,
    require_minimum_at,
    sweep_cover,
)
from exactcap.cages.merge_tree import IntPairs, Ratio, ratio_min
from exactcap.geometry.constructions import nearest_on_segment, squared_distance_to_segment
from exactcap.geometry.polygon import Ring

__all__ = ["ContactCover", "contact_openings"]


class ContactCover:
    """Cells ``{e_a, e_b}`` of pairs of ring edges (id ``a * n + b``, ``a <= b``), links."""

    def __init__(self, ring: Ring) -> None:
        self.ring = ring
        n = len(ring)
        self.size = n
        xs, ys = ring.xs, ring.ys
        to_edge = [
            [
                squared_distance_to_segment(
                    xs[v], ys[v], xs[e], ys[e], xs[(e + 1) % n], ys[(e + 1) % n]
                )
                for e in range(n)
            ]
            for v in range(n)
        ]
        self._to_edge = to_edge
        values: list[Ratio] = [(0, 1)] * (n * n)
        for a in range(n):
            for b in range(a + 2, n):
                if a == 0 and b == n - 1:
                    continue  # adjacent through vertex 0
                best = ratio_min(to_edge[a][b], to_edge[(a + 1) % n][b])
                values[a * n + b] = ratio_min(
                    best, ratio_min(to_edge[b][a], to_edge[(b + 1) % n][a])
                )
        self.node_values = values
        ends = IntPairs()
        link_values: list[Ratio] = []
        self._link_sources = IntPairs()
        for v in range(n):
            before = (v - 1) % n
            for b in range(n):
                ends.append((self.cell(before, b), self.cell(v, b)))
                link_values.append(to_edge[v][b])
                self._link_sources.append((v, b))
        self.link_ends = ends
        self.link_values = link_values
        self.root = self.cell(0, 0)

    def cell(self, a: int, b: int) -> int:
        """The id of the unordered cell ``{e_a, e_b}``."""
        return a * self.size + b if a <= b else b * self.size + a

    def sink_piece(self, sink: GraspSink) -> int:
        """A cell holding the grasp, its minimum checked to be the grasp's ``d^2``."""
        cell = self.cell(sink.vertex, sink.other)
        require_minimum_at(sink, self.node_values[cell], "contact cell")
        return cell

    def _point_edge(self, v: int, e: int) -> tuple[FramePoint, FramePoint]:
        n, xs, ys = self.size, self.ring.xs, self.ring.ys
        near = nearest_on_segment(xs[v], ys[v], xs[e], ys[e], xs[(e + 1) % n], ys[(e + 1) % n])
        return (Fraction(xs[v]), Fraction(ys[v])), near

    def link_witness(self, link: int) -> tuple[FramePoint, FramePoint]:
        """The link's vertex and its nearest point on the other edge (frame units)."""
        return self._point_edge(*self._link_sources[link])

    def node_witness(self, cell: int) -> tuple[FramePoint, FramePoint]:
        """Closest points of the cell's two edges (frame units)."""
        n = self.size
        a, b = divmod(cell, n)
        candidates = [(a, b), ((a + 1) % n, b), (b, a), ((b + 1) % n, a)]
        v, e = min(candidates, key=lambda c: Fraction(*self._to_edge[c[0]][c[1]]))
        return self._point_edge(v, e)


def contact_openings(ring: Ring, sinks: Sequence[GraspSink]) -> list[GlobalOpenings]:
    """Contact-only capture and convergence openings of ``sinks`` (upper bounds). O(n^2 log n)."""
    return sweep_cover(ring, ContactCover(ring), sinks)
