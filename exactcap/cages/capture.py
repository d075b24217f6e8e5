"""Global capture and convergence openings of immobilizing squeezing grasps, exactly.

The paper's interval (IV-B) only looks at the four edges at the grasped vertices. Here the
whole polygon counts. For point fingers at ``(p, q)`` in ``F x F`` (``F`` the closed
complement of the polygon's interior) let ``d(p, q) = |p - q|``. For an immobilizing
squeezing grasp ``g`` (a strict local minimum of ``d``):

* the **capture opening** ``d+`` is the least ``c`` at which ``g``'s component of the
  sublevel set ``{d <= c}`` reaches the diagonal (both fingers at one point, from where they
  leave together): below ``d+`` the object cannot escape;
* the **convergence opening** is the least ``c`` at which that component first meets another
  component that existed below ``c`` (another grasp's basin, a non-strict minimum, or the
  diagonal's): below it, squeezing from anywhere in the component ends in ``g``. So the
  convergence opening is at most ``d+``.

The paper's ``D*`` (IV-B) never exceeded ``d+`` on any polygon tried, but it is not always
below the convergence opening: its argument has each finger reach an end of its own edges,
a contact-space argument, and a finger can leave an edge mid-way through free space into
another grasp's basin (``examples/overhang-notch.json``, ``tests/cages/test_capture.py``).

Grasps are unordered: swapping the fingers is the same grasp, so the sweep runs on the
unordered pairs (the quotient of ``F x F`` by the swap), where ``g`` and its swap are one
point. Both values are squared distances between two features of the polygon, rational for
rational input, and reported exactly.

Method (an exact variant of Pipattanasomporn and Sudsang's convex-piece search). Why it is
complete, step by step:

1. *A box loses nothing.* Let ``B`` be a box strictly containing the polygon and ``pi``
   the nearest-point projection onto ``B``. ``pi`` maps ``F`` into ``F ∩ B`` (a point outside
   ``B`` goes to ``B``'s boundary, which misses the polygon), fixes ``F ∩ B`` and is
   1-Lipschitz, and the straight homotopy from ``x`` to ``pi(x)`` never increases the
   fingers' distance (``|(1-t)(p-q) + t(pi p - pi q)| <= |p - q|``). So the components of
   every sublevel set, and which of them meet the diagonal, are those inside ``(F ∩ B)^2``.
2. *Convex pieces.* ``F ∩ B`` is cut into triangles ``T_i`` (:mod:`exactcap.cages.free_space`).
   Each piece ``T_i x T_j`` is convex in R^4 and ``d^2`` is convex, so every sublevel set of
   a piece is convex, hence connected; its minimum is the squared distance between the two
   triangles.
3. *Meeting pieces.* ``T_i x T_j`` and ``T_k x T_l`` meet in ``(T_i ∩ T_k) x (T_j ∩ T_l)``.
   Only moves of one factor across a shared edge are needed: triangles around a shared
   vertex are chained by edges through that vertex, and a move of both factors splits into
   two one-factor moves whose common parts contain the two-factor one, so these links
   already join whatever the others would, at the same or a lower level. A link across edge
   ``e`` with the other factor ``T_j`` has value ``dist(e, T_j)^2``.
4. *Exact sweep.* Then :mod:`exactcap.cages.merge_tree` computes the components of every sublevel
   set at once (a Kruskal sweep), exactly: every value is a minimum of vertex-vertex and
   vertex-foot squared distances, rationals compared by cross-multiplication.

Free-space motions are included by construction: a finger may leave the boundary and cross
free space (Allen, Rimon and Burdick's "tunnels"), because the pieces cover all of
``(F ∩ B)^2``, not only the contact space ``∂P x ∂P`` (:mod:`exactcap.cages.contact_space` is
the contact-only search, an upper bound, kept for comparison).

Each grasp's piece must have its minimum at the grasp (a local minimum of a convex function
on a convex set is its global minimum); this is checked, an
:class:`~exactcap.errors.InvariantError` otherwise.

Cost: for ``n`` vertices there are ``m = n + 6`` triangles and ``E ~ 2n`` edges: O(n E)
vertex-segment distances, O(E m) segment-triangle minima, ``m^2/2`` pieces and about
``m^2`` links, sorted in O(n^2 log n).
"""

from __future__ import annotations

import functools
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from fractions import Fraction
from typing import TYPE_CHECKING, Literal, Protocol

from exactcap.arithmetic.radicals import nearest_float_sqrt
from exactcap.cages.free_space import Triangulation, triangulate_free_space
from exactcap.cages.merge_tree import (
    IntPairs,
    MergeEvent,
    Ratio,
    SinkEvents,
    ratio_less,
    ratio_min,
    sweep_merges,
)
from exactcap.errors import InvariantError
from exactcap.geometry.constructions import (
    foot_on_line,
    nearest_on_segment,
    squared_distance_to_line,
    squared_distance_to_segment,
)
from exactcap.geometry.polygon import Point, Ring
from exactcap.progress import task

if TYPE_CHECKING:
    from exactcap.grasps.analysis import Analysis

__all__ = [
    "FreeSpaceCover",
    "GlobalOpenings",
    "GraspSink",
    "Opening",
    "SublevelCover",
    "global_openings",
    "grasp_sinks",
    "openings_from_events",
    "ranked_sinks",
    "require_minimum_at",
    "sweep_cover",
]

FramePoint = tuple[Fraction, Fraction]
_ZERO: Ratio = (0, 1)


@dataclass(frozen=True, slots=True)
class Opening:
    """A critical opening: its exact square (user units) and a finger pair attaining it.

    ``fingers`` is a configuration at distance ``sqrt(squared)`` where the two sublevel
    components meet (for the capture opening, a point of the escape route's bottleneck).
    """

    squared: Fraction
    fingers: tuple[Point, Point]

    @property
    def value(self) -> float:
        """The opening, correctly rounded."""
        return nearest_float_sqrt(self.squared)


@dataclass(frozen=True, slots=True)
class GlobalOpenings:
    """A grasp's capture opening ``d+`` and convergence opening (module docstring).

    ``meets`` says what the grasp's basin merges with at the convergence opening, by
    priority: the escape (the diagonal's component; then ``convergence == capture``),
    another listed grasp (``other_grasp``: the index, in the list given, of the deepest one
    met, ties to the lower index; set whenever one is met), or only local minima of the
    finger distance that are not listed grasps (non-strict ones, such as a vertex pair whose
    direction lies on a cone's ray, or a family of parallel-edge equilibria hemmed in at
    both ends). ``other_minimum`` is the deepest configuration of the basins met.
    """

    capture: Opening
    convergence: Opening
    meets: Literal["escape", "grasp", "minimum"]
    other_grasp: int | None
    other_minimum: Opening


@dataclass(frozen=True, slots=True)
class GraspSink:
    """An immobilizing grasp as the sweeps need it: fingers in frame units, ``d^2``.

    ``vertex`` is the ring vertex of the first finger; ``second`` the ring vertex or ring
    edge of the other, per ``on_edge``.
    """

    first: FramePoint
    second: FramePoint
    squared: Ratio
    vertex: int
    other: int
    on_edge: bool


def grasp_sinks(
    ring: Ring, shapes: Sequence[int], firsts: Sequence[int], seconds: Sequence[int]
) -> list[GraspSink]:
    """Sinks for grasp-table rows (shape 0 vertex-vertex, 1 vertex-edge, ring indices). O(g)."""
    n = len(ring)
    sinks = []
    for shape, m, other in zip(shapes, firsts, seconds, strict=True):
        px, py = ring.xs[m], ring.ys[m]
        first = (Fraction(px), Fraction(py))
        if shape == 0:
            qx, qy = ring.xs[other], ring.ys[other]
            dx, dy = qx - px, qy - py
            sinks.append(
                GraspSink(
                    first, (Fraction(qx), Fraction(qy)), (dx * dx + dy * dy, 1), m, other, False
                )
            )
        elif shape == 1:
            ax, ay = ring.xs[other], ring.ys[other]
            bx, by = ring.xs[(other + 1) % n], ring.ys[(other + 1) % n]
            foot = foot_on_line(px, py, ax, ay, bx - ax, by - ay)
            squared = tuple(squared_distance_to_line(px, py, ax, ay, bx - ax, by - ay))
            sinks.append(GraspSink(first, foot, (squared[0], squared[1]), m, other, True))
        else:
            raise ValueError(f"grasp shape {shape} has no single finger pair")
    return sinks


def require_minimum_at(sink: GraspSink, minimum: Ratio, where: str) -> None:
    """The premise of both sweeps: the grasp's piece (cell) has its minimum at the grasp
    (a strict local minimum of a convex function on a convex set is its minimum there)."""
    if minimum[0] * sink.squared[1] != sink.squared[0] * minimum[1]:
        raise InvariantError(
            f"the {where} of the grasp at ring vertex {sink.vertex} has minimum "
            f"{Fraction(*minimum)}, not the grasp's squared distance {Fraction(*sink.squared)}"
        )


def ranked_sinks(analysis: Analysis) -> list[GraspSink]:
    """The sinks of ``analysis.ranked``, in that order. O(g)."""
    table = analysis.table
    rows = range(analysis.ranked_count)
    return grasp_sinks(
        analysis.polygon.ring,
        [int(table.shape[r]) for r in rows],
        [int(table.first[r]) for r in rows],
        [int(table.second[r]) for r in rows],
    )


def _edge_triangle_distances(tri: Triangulation) -> list[list[Ratio]]:
    """``[e][t]``: the least squared distance between edge ``e`` and triangle ``t``, exactly.

    O(n^2) exact operations: every vertex against every edge, then each edge-triangle pair
    from its edges' segment-segment distances (zero where they touch).
    """
    xs, ys, edges = tri.xs, tri.ys, tri.edges
    # Vertex-to-segment squared distances, every vertex against every edge.
    to_edge = [
        [squared_distance_to_segment(xs[v], ys[v], xs[a], ys[a], xs[b], ys[b]) for a, b in edges]
        for v in range(len(xs))
    ]
    corners = [set(t) for t in tri.triangles]

    def segment_segment(e: int, f: int) -> Ratio:
        (a, b), (c, d) = edges[e], edges[f]
        if a in (c, d) or b in (c, d):
            return _ZERO  # edges of a triangulation meet only at shared vertices
        best = ratio_min(to_edge[a][f], to_edge[b][f])
        return ratio_min(best, ratio_min(to_edge[c][e], to_edge[d][e]))

    # Segment-to-triangle: zero when the edge touches the triangle (they can only meet
    # at a corner), else the least distance to the triangle's three edges.
    edge_triangle: list[list[Ratio]] = []
    with task("whole polygon: pieces (edges)", len(edges)) as advance:
        for e, (a, b) in enumerate(edges):
            row = []
            for t, sides in enumerate(tri.triangle_edges):
                if a in corners[t] or b in corners[t]:
                    row.append(_ZERO)
                else:
                    f, g, h = sides
                    row.append(
                        ratio_min(
                            segment_segment(e, f),
                            ratio_min(segment_segment(e, g), segment_segment(e, h)),
                        )
                    )
            edge_triangle.append(row)
            advance(1)
    return edge_triangle


class FreeSpaceCover:
    """The pieces ``T_i x T_j`` (unordered) of the bounded free space and their links.

    Built once per polygon in O(n^2) exact operations (module docstring); piece ``{i, j}``
    with ``i <= j`` has id ``i * m + j``.
    """

    def __init__(self, ring: Ring, triangulation: Triangulation | None = None) -> None:
        """``triangulation`` defaults to :func:`~exactcap.cages.free_space.triangulate_free_space`;
        any triangulation of a box minus the polygon, in the ring's frame with the ring's
        vertices first, gives the same values (the tests refine it to check)."""
        self.ring = ring
        tri = triangulate_free_space(ring) if triangulation is None else triangulation
        self.triangulation = tri
        m = len(tri.triangles)
        self.size = m
        corners = [set(t) for t in tri.triangles]
        edge_triangle = _edge_triangle_distances(tri)
        self._edge_triangle = edge_triangle

        values: list[Ratio] = [_ZERO] * (m * m)
        for i in range(m):
            for j in range(i + 1, m):
                if corners[i] & corners[j]:
                    continue
                f, g, h = tri.triangle_edges[i]
                values[i * m + j] = ratio_min(
                    edge_triangle[f][j], ratio_min(edge_triangle[g][j], edge_triangle[h][j])
                )
        self.node_values = values

        ends = IntPairs()
        link_values: list[Ratio] = []
        link_sources = IntPairs()
        for e, owners in enumerate(tri.edge_triangles):
            if len(owners) != 2:
                continue
            i, k = owners
            row = edge_triangle[e]
            for j in range(m):
                ends.append((self.piece(i, j), self.piece(k, j)))
                link_values.append(row[j])
                link_sources.append((e, j))
        self.link_ends = ends
        self.link_values = link_values
        self._link_sources = link_sources
        self.root = self.piece(0, 0)
        self._vertex_triangle: dict[int, int] = {}
        for t, (a, b, c) in enumerate(tri.triangles):
            for v in (a, b, c):
                self._vertex_triangle.setdefault(v, t)
        self._edge_ids = {pair: e for e, pair in enumerate(tri.edges)}

    def piece(self, i: int, j: int) -> int:
        """The id of the unordered piece ``{T_i, T_j}``."""
        return i * self.size + j if i <= j else j * self.size + i

    def sink_piece(self, sink: GraspSink) -> int:
        """A piece holding the grasp; its minimum is checked to be the grasp's ``d^2``."""
        n = len(self.ring)
        first = self._vertex_triangle[sink.vertex]
        if not sink.on_edge:
            second = self._vertex_triangle[sink.other]
        else:
            a, b = sink.other, (sink.other + 1) % n
            edge = self._edge_ids.get((min(a, b), max(a, b)))
            if edge is not None:
                second = self.triangulation.edge_triangles[edge][0]
            else:  # the polygon's edge was split: find a triangle holding the foot. O(m)
                second = next(t for t in range(self.size) if self._holds(t, sink.second))
        piece = self.piece(first, second)
        require_minimum_at(sink, self.node_values[piece], "piece")
        return piece

    def _holds(self, t: int, point: FramePoint) -> bool:
        """Whether triangle ``t`` (closed) holds ``point``, exactly."""
        xs, ys = self.triangulation.xs, self.triangulation.ys
        corners = self.triangulation.triangles[t]
        px, py = point
        for u, w in zip(corners, (*corners[1:], corners[0]), strict=True):
            if (xs[w] - xs[u]) * (py - ys[u]) - (ys[w] - ys[u]) * (px - xs[u]) < 0:
                return False
        return True

    def link_witness(self, link: int) -> tuple[FramePoint, FramePoint]:
        """Closest points of the link's edge and triangle (frame units)."""
        e, t = self._link_sources[link]
        return self._segment_triangle_points(e, t)

    def node_witness(self, piece: int) -> tuple[FramePoint, FramePoint]:
        """Closest points of the piece's two triangles (frame units)."""
        i, j = divmod(piece, self.size)
        nearest = min(
            self.triangulation.triangle_edges[i],
            key=lambda e: Fraction(*self._edge_triangle[e][j]),
        )
        return self._segment_triangle_points(nearest, j)

    def _segment_triangle_points(self, e: int, t: int) -> tuple[FramePoint, FramePoint]:
        """Closest points of edge ``e`` and triangle ``t``: the best vertex-segment pair is
        chosen on exact integer distances, and only its points are constructed."""
        tri = self.triangulation
        xs, ys = tri.xs, tri.ys
        a, b = tri.edges[e]
        shared = {a, b} & set(tri.triangles[t])
        if shared:
            v = min(shared)
            point = (Fraction(xs[v]), Fraction(ys[v]))
            return point, point
        best: tuple[Ratio, int, int, int] | None = None
        for f in tri.triangle_edges[t]:
            c, d = tri.edges[f]
            for v, (u, w) in ((a, (c, d)), (b, (c, d)), (c, (a, b)), (d, (a, b))):
                value = squared_distance_to_segment(xs[v], ys[v], xs[u], ys[u], xs[w], ys[w])
                if best is None or ratio_less(value, best[0]):
                    best = (value, v, u, w)
        assert best is not None
        _, v, u, w = best
        near = nearest_on_segment(xs[v], ys[v], xs[u], ys[u], xs[w], ys[w])
        vertex = (Fraction(xs[v]), Fraction(ys[v]))
        return (vertex, near) if v in (a, b) else (near, vertex)


def openings_from_events(
    ring: Ring,
    events: Sequence[SinkEvents],
    link_witness: Callable[[int], tuple[FramePoint, FramePoint]],
    node_witness: Callable[[int], tuple[FramePoint, FramePoint]],
    node_values: Sequence[Ratio],
) -> list[GlobalOpenings]:
    """User-unit :class:`GlobalOpenings` from a sweep's events (shared by both covers).

    Openings are built once per distinct link or piece (many grasps share an escape) and
    shared between the grasps: memory grows with the distinct openings, not the grasps.
    """
    frame = ring.frame

    def build(value: Ratio, points: tuple[FramePoint, FramePoint]) -> Opening:
        fingers = (ring.user_point(*points[0]), ring.user_point(*points[1]))
        return Opening(frame.squared_length(Fraction(*value)), fingers)

    @functools.cache
    def at_link(link: int, value: Ratio) -> Opening:
        return build(value, link_witness(link))

    @functools.cache
    def at_piece(piece: int) -> Opening:
        return build(node_values[piece], node_witness(piece))

    out = []
    for event in events:
        if event.escape is None or event.first_merge is None:
            raise InvariantError("a grasp's component never reaches the diagonal")
        merge: MergeEvent = event.first_merge
        capture = at_link(event.escape.link, event.escape.value)
        convergence = at_link(merge.link, merge.value)
        other = merge.other_extreme
        if merge.with_root:
            meets: Literal["escape", "grasp", "minimum"] = "escape"
        elif merge.other_sink is not None:
            meets = "grasp"
        else:
            meets = "minimum"
        out.append(
            GlobalOpenings(
                capture,
                convergence,
                meets,
                merge.other_sink,
                at_piece(other),
            )
        )
    return out


def global_openings(analysis: Analysis) -> list[GlobalOpenings]:
    """Capture and convergence openings of ``analysis.ranked``, in that order. O(n^2 log n)."""
    return sweep_free_space(analysis.polygon.ring, ranked_sinks(analysis))


class SublevelCover(Protocol):
    """What the squeezing sweep needs of a cover: pieces with connected sublevel sets, their
    minima and links (:mod:`exactcap.cages.merge_tree`), each grasp's piece and witnesses."""

    @property
    def node_values(self) -> Sequence[Ratio]: ...

    @property
    def link_ends(self) -> Sequence[tuple[int, int]]: ...

    @property
    def link_values(self) -> Sequence[Ratio]: ...

    @property
    def root(self) -> int: ...

    def sink_piece(self, sink: GraspSink) -> int: ...

    def link_witness(self, link: int) -> tuple[FramePoint, FramePoint]: ...

    def node_witness(self, piece: int) -> tuple[FramePoint, FramePoint]: ...


def sweep_cover(
    ring: Ring, cover: SublevelCover, sinks: Sequence[GraspSink]
) -> list[GlobalOpenings]:
    """Capture and convergence openings of ``sinks`` on ``cover``. O(L log L) for L links."""
    pieces = [cover.sink_piece(sink) for sink in sinks]
    events = sweep_merges(cover.node_values, cover.link_ends, cover.link_values, cover.root, pieces)
    return openings_from_events(
        ring, events, cover.link_witness, cover.node_witness, cover.node_values
    )


def sweep_free_space(ring: Ring, sinks: Sequence[GraspSink]) -> list[GlobalOpenings]:
    """The free-space sweep for given sinks (see :func:`global_openings`)."""
    return sweep_cover(ring, FreeSpaceCover(ring), sinks)
