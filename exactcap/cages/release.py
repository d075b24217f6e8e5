"""Release openings of immobilizing stretching grasps: the mirror of the capture sweep.

A stretching grasp ``g`` (fingers pushing apart, type 1) is a strict local *maximum* of the
finger distance ``d`` on ``F x F``. Its **release opening** ``d-`` is the largest ``c`` such
that some motion of the fingers from ``g`` to infinity keeps ``d >= c`` throughout: held at
least ``c`` apart with ``c > d-``, the fingers cannot let the object go.

Method, and why it is exact and complete:

1. *Infinity is the box.* Let ``B`` be the free-space box of :mod:`exactcap.cages.free_space`. A
   configuration with a finger on ``∂B`` reaches infinity with ``d`` never decreasing: move
   that finger along the ray from the other finger through it (beyond ``∂B`` the ray never
   re-enters the convex ``B``, so never meets the polygon, and ``d`` grows). Conversely a
   motion to infinity first touches ``∂B`` inside ``B x B``. All such configurations form one
   class at every level (far away, one finger can go round anything while ``d`` stays
   large), represented by one root node.
2. *Vertices carry the superlevel sets.* On a piece ``Q = T_i x T_j`` (a polytope) the set
   ``{d^2 < c}`` is convex and open. A point ``x`` of ``Q`` outside it is separated from it by
   a linear functional ``l``; ``{l >= l(x)} ∩ Q`` is convex, misses the convex set, and holds
   a vertex of ``Q``: every component of ``{d >= c} ∩ Q`` holds a vertex ``(a, b)`` (a pair of
   triangulation vertices). Two vertices are in one component iff they are joined by edges
   of ``Q`` lying wholly in ``{d >= c}``: the vertices in an open half-space ``{l > s}``
   induce a connected subgraph of the polytope's graph (the simplex method's argument), and
   two such half-spaces that both miss the convex set are bridged by their convex
   combinations, whose maximising vertices move along faces inside the half-spaces. The same
   holds on the faces where pieces meet, whose vertices are vertices of both pieces. So the
   components of ``{d >= c}`` in ``(F ∩ B)^2`` are those of a graph: nodes ``{a, b}``
   with value ``|a - b|^2``, links ``{a, b} - {a', b}`` for every triangulation edge
   ``a a'`` with value ``dist(b, [a, a'])^2`` (the least squared distance along that edge).
3. *Exact sweep.* :func:`exactcap.cages.merge_tree.sweep_merges` in decreasing order; ``d-`` is the
   level at which ``g``'s class joins the root's.

Cost: ``V ~ n`` triangulation vertices, ``E ~ 2n`` edges: ``E V`` vertex-segment distances
and links, sorted in O(n^2 log n).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from fractions import Fraction
from typing import TYPE_CHECKING

import numpy as np

from exactcap.cages.capture import FramePoint, Opening
from exactcap.cages.free_space import Triangulation, triangulate_free_space
from exactcap.cages.merge_tree import IntPairs, Ratio, sweep_merges
from exactcap.errors import InvariantError
from exactcap.geometry.constructions import nearest_on_segment, squared_distance_to_segment
from exactcap.geometry.polygon import Ring
from exactcap.grasps.table import STRETCHING_CODE

if TYPE_CHECKING:
    from exactcap.grasps.analysis import Analysis

__all__ = ["StretchingSink", "VertexPairCover", "release_openings", "stretching_rows"]


@dataclass(frozen=True, slots=True)
class StretchingSink:
    """An immobilizing stretching grasp: its two ring vertices."""

    first: int
    second: int


class VertexPairCover:
    """Nodes ``{a, b}`` (``a <= b``, id ``a * V + b``) of triangulation vertex pairs, links.

    Node ``V * V`` is the root: every configuration with a finger on the box. Built in
    O(n^2) exact operations.
    """

    def __init__(self, ring: Ring, triangulation: Triangulation | None = None) -> None:
        """``triangulation`` as for :class:`~exactcap.cages.capture.FreeSpaceCover`."""
        self.ring = ring
        tri = triangulate_free_space(ring) if triangulation is None else triangulation
        self.triangulation = tri
        xs, ys = tri.xs, tri.ys
        size = len(xs)
        self.size = size
        values: list[Ratio] = [(0, 1)] * (size * size + 1)
        largest = 0
        for a in range(size):
            for b in range(a + 1, size):
                dx, dy = xs[b] - xs[a], ys[b] - ys[a]
                values[a * size + b] = (dx * dx + dy * dy, 1)
                largest = max(largest, dx * dx + dy * dy)
        self.root = size * size
        values[self.root] = (largest + 1, 1)  # above every node: the root is never left
        self.node_values = values
        ends = IntPairs()
        link_values: list[Ratio] = []
        sources = IntPairs()  # (edge, vertex); edge -1 for a root link
        for e, (u, w) in enumerate(tri.edges):
            for b in range(size):
                ends.append((self.node(u, b), self.node(w, b)))
                link_values.append(
                    squared_distance_to_segment(xs[b], ys[b], xs[u], ys[u], xs[w], ys[w])
                )
                sources.append((e, b))
        for a in range(tri.polygon_vertex_count, size):
            if not tri.on_box(a):
                continue
            for b in range(size):
                ends.append((self.node(a, b), self.root))
                link_values.append(values[self.node(a, b)])
                sources.append((-1, a * size + b))
        self.link_ends = ends
        self.link_values = link_values
        self._sources = sources

    def node(self, a: int, b: int) -> int:
        """The id of the unordered vertex pair ``{a, b}``."""
        return a * self.size + b if a <= b else b * self.size + a

    def sink_node(self, sink: StretchingSink) -> int:
        """The grasp's node, checked to be a strict local maximum along every link."""
        tri = self.triangulation
        xs, ys = tri.xs, tri.ys
        node = self.node(sink.first, sink.second)
        value = self.node_values[node]
        for mover, other in ((sink.first, sink.second), (sink.second, sink.first)):
            for u, w in tri.edges:
                if mover in (u, w):
                    along = squared_distance_to_segment(
                        xs[other], ys[other], xs[u], ys[u], xs[w], ys[w]
                    )
                    if along[0] * value[1] >= value[0] * along[1] and other not in (u, w):
                        raise InvariantError(
                            f"the stretching grasp at ring vertices {sink.first}, {sink.second} "
                            f"is not a strict local maximum along edge ({u}, {w})"
                        )
        return node

    def link_witness(self, link: int) -> tuple[FramePoint, FramePoint]:
        """A finger pair at the link's value (frame units)."""
        tri = self.triangulation
        xs, ys = tri.xs, tri.ys
        e, b = self._sources[link]
        if e < 0:
            first, second = divmod(b, self.size)
            return (Fraction(xs[first]), Fraction(ys[first])), (
                Fraction(xs[second]),
                Fraction(ys[second]),
            )
        u, w = tri.edges[e]
        near = nearest_on_segment(xs[b], ys[b], xs[u], ys[u], xs[w], ys[w])
        return (Fraction(xs[b]), Fraction(ys[b])), near


def stretching_rows(analysis: Analysis) -> list[int]:
    """Rows of ``analysis.table`` holding immobilizing stretching grasps (type 1), read off
    the table's columns. O(g)."""
    table = analysis.table
    stretching = table.kind == STRETCHING_CODE
    return [int(row) for row in np.flatnonzero(stretching & (table.type == 1))]


def release_openings(ring: Ring, sinks: Sequence[StretchingSink]) -> list[Opening]:
    """The release opening of each stretching grasp, exactly. O(n^2 log n)."""
    if not sinks:
        return []
    cover = VertexPairCover(ring)
    nodes = [cover.sink_node(sink) for sink in sinks]
    events = sweep_merges(
        cover.node_values, cover.link_ends, cover.link_values, cover.root, nodes, descending=True
    )
    out = []
    for event in events:
        if event.escape is None:
            raise InvariantError("a stretching grasp's component never reaches the box")
        points = cover.link_witness(event.escape.link)
        out.append(
            Opening(
                ring.frame.squared_length(Fraction(*event.escape.value)),
                (ring.user_point(*points[0]), ring.user_point(*points[1])),
            )
        )
    return out
