"""Rational polygons inside and around the grown polygon, with exact containment certificates.

For disc fingers of radius ``r`` the centre's free space is the closed set ``{x : dist(x, P)
>= r}``: the plane minus the interior of the grown polygon ``G = P + disc(r)``
(:mod:`exactcap.discs.grown`). ``G``'s boundary has arcs and offset edges whose lines are
irrational, so the exact point-finger sweep (:mod:`exactcap.cages.capture`) cannot run on it.
This module builds two rational simple polygons, an *inner* one ``I`` and an *outer* one
``O``, and proves for each, exactly, the containment the bracket of
:mod:`exactcap.cages.disc_capture` needs (``proofs/disc_bracket.py`` spells out the
arguments):

* **inner**: every edge of ``I`` has both ends within distance ``r`` of one feature of ``P``
  (a vertex: the edge lies in that vertex's disc; an edge: in that edge's stadium, which is
  convex). So ``boundary(I)`` lies in ``G``, and the filled ``I`` lies in the filled ``G``.
* **outer**: every edge of ``O`` is at distance ``>= r`` from every edge of ``P``, and a vertex
  of ``P`` is inside ``O``. So ``boundary(O)`` misses the interior of ``G``, which is connected
  and meets the inside of ``O``: ``G`` (and whatever ``G`` encloses) lies in the filled ``O``.

How the polygons are built does not matter for these facts; it only has to make the checks
pass. Walking ``G``'s outer loop, each junction of two pieces is moved by ``eps = r 2^-52``
into ``G`` (inner) or out of it (outer), along the sum of the two pieces' unit inward normals
(floats choose the direction; the checks are exact). Each arc gets sample directions ``u``,
rational points of the unit circle ``((1 - t^2)/(1 + t^2), 2t/(1 + t^2))``: the inner chain
takes the chord points ``centre + r u`` rounded towards the centre, the outer chain the
points where the tangents at consecutive directions, pushed out to ``r (1 + 2^-60)``, meet.
Every point is rounded to one grid ``Z / D`` (``D`` a power of two times the polygon's and
the radius's denominators), so the polygons' integer frame stays small. Extra points on
offset edges (the feet of type-2 grasps) enter the outer polygon, moved out by ``eps``.

Cost: O(k) points for k samples; the inner check O(k), the outer one O(k n) box tests in
integers and an exact segment distance for the pairs that pass.
"""

from __future__ import annotations

import bisect
import itertools
import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from fractions import Fraction

from exactcap.arithmetic.surds import Surd, SurdPoint
from exactcap.discs.grown import GrownBoundary
from exactcap.errors import InvariantError, PolygonError
from exactcap.geometry.polygon import Polygon

__all__ = [
    "ApproximationError",
    "ArcSamples",
    "GridPolygon",
    "build_inner",
    "build_outer",
    "grid_scale",
    "rational_unit",
]

GridPoint = tuple[int, int]
RationalPoint = tuple[Fraction, Fraction] | GridPoint
#: ``("vertex", ring vertex)`` or ``("edge", ring edge)``: a convex part of ``G``.
Feature = tuple[str, int]
_EPS_BITS = 52  # junctions move by r 2^-52
_TANGENT_BITS = 60  # outer tangents at r (1 + 2^-60)
_GRID_BITS = 72  # grid spacing at most r 2^-72


class ApproximationError(Exception):
    """A rational polygon could not be built or certified (reported, never a wrong bound)."""


@dataclass(frozen=True)
class ArcSamples:
    """Per arc piece of the grown boundary, the sample positions ``s`` in ``(0, 1)``.

    ``s`` is a fraction of the arc's angle from its start; every arc has the same initial
    samples (about one per 22.5 degrees) and :meth:`refined` adds more around one angle.
    """

    positions: Mapping[int, tuple[float, ...]] = field(default_factory=dict)

    @classmethod
    def initial(cls, boundary: GrownBoundary, step: float = math.pi / 8) -> ArcSamples:
        """Evenly spaced samples, at most ``step`` radians apart."""
        out: dict[int, tuple[float, ...]] = {}
        for index, piece in enumerate(boundary.pieces):
            if piece.kind == "arc":
                start, stop = arc_angles(boundary, index)
                count = max(1, math.ceil((stop - start) / step))
                out[index] = tuple(k / count for k in range(1, count))
        return cls(out)

    def refined(
        self, index: int, position: float, spacing: float, span: float, limit: int = 7
    ) -> ArcSamples:
        """Split the sample interval of arc ``index`` holding ``position`` (a fraction of the
        arc's angle ``span``) in up to eight parts, none much narrower than ``spacing``
        radians: each round shrinks the chord error near a bottleneck about 64-fold. At
        most ``limit`` samples are added."""
        old = self.positions.get(index, ())
        cuts = [0.0, *old, 1.0]
        k = min(max(bisect.bisect_left(cuts, position) - 1, 0), len(cuts) - 2)
        low, high = cuts[k], cuts[k + 1]
        parts = min(8, limit + 1, math.ceil((high - low) * span / spacing))
        if parts <= 1:
            return self
        added = set(old)
        added.update(low + (high - low) * i / parts for i in range(1, parts))
        kept: list[float] = []
        for s in sorted(s for s in added if 1e-12 < s < 1.0 - 1e-12):
            if not kept or s - kept[-1] > 1e-12:
                kept.append(s)
        positions = dict(self.positions)
        positions[index] = tuple(kept)
        return ArcSamples(positions)

    @property
    def count(self) -> int:
        """The number of samples over all arcs."""
        return sum(len(p) for p in self.positions.values())


@dataclass(frozen=True)
class GridPolygon:
    """A certified rational polygon: ``points`` on the grid ``Z / scale`` (counter-clockwise
    along ``G``'s outer loop) and the validated :class:`Polygon`. ``marks`` maps a name
    (``("corner", k)`` or ``("foot", piece)``) to the index of its point."""

    points: tuple[GridPoint, ...]
    scale: int
    polygon: Polygon
    marks: Mapping[tuple[str, int], int]

    def user_point(self, index: int) -> tuple[Fraction, Fraction]:
        """Point ``index`` in the user's units."""
        x, y = self.points[index]
        return Fraction(x, self.scale), Fraction(y, self.scale)


def grid_scale(boundary: GrownBoundary) -> int:
    """``D``: the polygon's and the radius's denominators times ``2^b``, ``2^-b <= r 2^-72``."""
    r = boundary.radius
    bits = _GRID_BITS + max(0, math.ceil(math.log2(1 / r)) + 1)
    base = math.lcm(boundary.polygon.ring.frame.scale, r.denominator)
    return base << bits


def rational_unit(angle: float) -> tuple[Fraction, Fraction]:
    """An exact rational point of the unit circle at about ``angle`` (radians)."""
    turned = math.remainder(angle, 2 * math.pi)
    flip = abs(turned) > math.pi / 2
    if flip:
        turned -= math.copysign(math.pi, turned)
    t = Fraction(math.tan(turned / 2))
    denominator = 1 + t * t
    x, y = (1 - t * t) / denominator, 2 * t / denominator
    return (-x, -y) if flip else (x, y)


def arc_angles(boundary: GrownBoundary, index: int) -> tuple[float, float]:
    """The float angles of an arc's start and end about its centre, ``start < end``."""
    piece = boundary.pieces[index]
    assert piece.centre is not None
    cx, cy = piece.centre
    start = math.atan2(float(piece.start[1] - cy), float(piece.start[0] - cx))
    stop = math.atan2(float(piece.end[1] - cy), float(piece.end[0] - cx))
    while stop <= start:
        stop += 2 * math.pi
    return start, stop


# -- construction -------------------------------------------------------------------------------
def _approximate(value: Surd | Fraction, scale: int) -> Fraction:
    """A rational within about ``1 / (256 scale)`` of ``value`` (a construction, not a decision)."""
    if isinstance(value, Fraction):
        return value
    exact = value.rational_value()
    if exact is not None:
        return exact
    bits = scale.bit_length() + 8
    low, high = value.enclosure(bits)
    return (low + high) / 2


def _snap(x: Fraction, scale: int) -> int:
    return round(x * scale)


def _unit(vector: tuple[float, float]) -> tuple[float, float]:
    length = math.hypot(*vector)
    if length == 0:
        raise ApproximationError("a junction of the grown boundary has opposite normals")
    return vector[0] / length, vector[1] / length


def _junction_direction(boundary: GrownBoundary, k: int) -> tuple[Fraction, Fraction]:
    """The unit (in floats) sum of the inward normals of pieces ``k - 1`` and ``k`` at their
    junction: it points into ``G``."""
    point = boundary.corners[k].point
    before = boundary.pieces[k - 1].inward_normal_at(point)
    after = boundary.pieces[k].inward_normal_at(point)
    a = _unit((float(before[0]), float(before[1])))
    b = _unit((float(after[0]), float(after[1])))
    m = _unit((a[0] + b[0], a[1] + b[1]))
    return Fraction(m[0]), Fraction(m[1])


def _moved(
    point: SurdPoint, direction: tuple[Fraction, Fraction], step: Fraction, scale: int
) -> GridPoint:
    x = _approximate(point[0], scale) + step * direction[0]
    y = _approximate(point[1], scale) + step * direction[1]
    return _snap(x, scale), _snap(y, scale)


def _exact_junction(boundary: GrownBoundary, k: int, scale: int) -> GridPoint | None:
    """A smooth junction (an offset edge running into its vertex's arc) that is a grid
    point: it lies on ``G``'s boundary, so both polygons keep it unmoved (exact bottlenecks
    stay exact)."""
    corner = boundary.corners[k]
    if corner.origin != "smooth":
        return None
    x, y = (c.rational_value() for c in corner.point)
    if x is None or y is None or (x * scale).denominator != 1 or (y * scale).denominator != 1:
        return None
    return int(x * scale), int(y * scale)


def _junction(boundary: GrownBoundary, k: int, step: Fraction, scale: int) -> GridPoint:
    exact = _exact_junction(boundary, k, scale)
    if exact is not None:
        return exact
    return _moved(boundary.corners[k].point, _junction_direction(boundary, k), step, scale)


def _tangent_meet(
    centre: tuple[Fraction, Fraction],
    first: tuple[Fraction, Fraction, Fraction],
    second: tuple[Fraction, Fraction, Fraction],
    scale: int,
) -> GridPoint:
    """Where the lines ``u . (x - centre) = rho`` for ``first = (ux, uy, rho)`` and ``second``
    meet, rounded to the nearest grid point (the pushed lines' margin absorbs it)."""
    (ax, ay, ra), (bx, by, rb) = first, second
    det = ax * by - ay * bx
    x = centre[0] + (ra * by - rb * ay) / det
    y = centre[1] + (ax * rb - bx * ra) / det
    return _snap(x, scale), _snap(y, scale)


def _outward_snap(value: Fraction, direction: Fraction, scale: int) -> int:
    scaled = value * scale
    if direction > 0:
        return math.ceil(scaled)
    if direction < 0:
        return math.floor(scaled)
    return round(scaled)


def _feature(boundary: GrownBoundary, index: int) -> Feature:
    piece = boundary.pieces[index]
    return ("edge" if piece.kind == "edge" else "vertex", piece.source)


def _arc_units(
    boundary: GrownBoundary, index: int, samples: ArcSamples
) -> list[tuple[Fraction, Fraction]]:
    start, stop = arc_angles(boundary, index)
    return [rational_unit(start + s * (stop - start)) for s in samples.positions.get(index, ())]


def build_inner(boundary: GrownBoundary, samples: ArcSamples) -> GridPolygon:
    """The certified inner polygon (module docstring). Raises :class:`ApproximationError`."""
    scale = grid_scale(boundary)
    r = boundary.radius
    step = r / (1 << _EPS_BITS)
    points: list[GridPoint] = []
    features: list[Feature] = []
    marks: dict[tuple[str, int], int] = {}
    for k, piece in enumerate(boundary.pieces):
        marks[("corner", k)] = len(points)
        points.append(_junction(boundary, k, step, scale))
        features.append(_feature(boundary, k))
        if piece.kind == "arc":
            assert piece.centre is not None
            cx, cy = piece.centre[0] * scale, piece.centre[1] * scale
            for ux, uy in _arc_units(boundary, k, samples):
                # Truncating the offset towards zero keeps the point inside the disc.
                points.append((int(cx) + int(r * ux * scale), int(cy) + int(r * uy * scale)))
                features.append(_feature(boundary, k))
    _certify_inner(boundary, points, features, scale)
    return _grid_polygon(points, scale, marks, "inner")


def build_outer(
    boundary: GrownBoundary,
    samples: ArcSamples,
    feet: Mapping[int, Sequence[tuple[int, SurdPoint]]],
) -> GridPolygon:
    """The certified outer polygon. ``feet[piece]`` lists ``(key, point)``: points of that
    offset edge to include (moved out by ``eps``), marked ``("foot", key)``. Raises
    :class:`ApproximationError`."""
    scale = grid_scale(boundary)
    r = boundary.radius
    step = -r / (1 << _EPS_BITS)
    reach = r + r / (1 << _TANGENT_BITS)
    points: list[GridPoint] = []
    marks: dict[tuple[str, int], int] = {}
    for k, piece in enumerate(boundary.pieces):
        marks[("corner", k)] = len(points)
        points.append(_junction(boundary, k, step, scale))
        if piece.kind == "arc":
            points.extend(_tangent_chain(boundary, k, samples, scale, reach))
        elif k in feet:
            assert piece.direction is not None
            dx, dy = piece.direction
            inward = _unit((float(-dy), float(dx)))
            direction = (Fraction(inward[0]), Fraction(inward[1]))
            # Order along the edge (a construction: a wrong order fails validation).
            for key, foot in sorted(feet[k], key=lambda kf: float(kf[1][0] * dx + kf[1][1] * dy)):
                marks[("foot", key)] = len(points)
                points.append(_moved(foot, direction, step, scale))
    _certify_outer(boundary, points, scale)
    return _grid_polygon(points, scale, marks, "outer")


def _tangent_chain(
    boundary: GrownBoundary, k: int, samples: ArcSamples, scale: int, reach: Fraction
) -> list[GridPoint]:
    """The outer chain of arc piece ``k``: where consecutive tangents meet. Tangents at the
    sample directions and at moved ends are pushed out to ``reach``; at an exact end
    (:func:`_exact_junction`) the tangent is the arc's own, and the meeting point next to it is
    rounded to that tangent's outer side."""
    piece = boundary.pieces[k]
    assert piece.centre is not None
    centre, r = piece.centre, boundary.radius
    start, stop = arc_angles(boundary, k)
    lines: list[tuple[Fraction, Fraction, Fraction]] = []
    exact_ends: list[tuple[Fraction, Fraction] | None] = [None, None]
    for end, (corner, angle) in enumerate(((k, start), ((k + 1) % len(boundary.pieces), stop))):
        point = _exact_junction(boundary, corner, scale)
        if point is not None:
            ux = (Fraction(point[0], scale) - centre[0]) / r
            uy = (Fraction(point[1], scale) - centre[1]) / r
            exact_ends[end] = (ux, uy)
            lines.append((ux, uy, r))
        else:
            ux, uy = rational_unit(angle)
            lines.append((ux, uy, reach))
        if end == 0:
            lines.extend((x, y, reach) for x, y in _arc_units(boundary, k, samples))
    out = []
    for i, (first, second) in enumerate(itertools.pairwise(lines)):
        point = _tangent_meet(centre, first, second, scale)
        near = exact_ends[0] if i == 0 else None
        if i == len(lines) - 2 and exact_ends[1] is not None:
            near = exact_ends[1] if near is None else None
        if near is not None:
            ax, ay, ra = first
            bx, by, rb = second
            det = ax * by - ay * bx
            x = centre[0] + (ra * by - rb * ay) / det
            y = centre[1] + (ax * rb - bx * ra) / det
            point = (_outward_snap(x, near[0], scale), _outward_snap(y, near[1], scale))
        out.append(point)
    return out


def _grid_polygon(
    points: list[GridPoint], scale: int, marks: dict[tuple[str, int], int], which: str
) -> GridPolygon:
    if len(set(points)) != len(points):
        raise ApproximationError(f"the {which} polygon repeats a point")
    try:
        polygon = Polygon(
            [(Fraction(x, scale), Fraction(y, scale)) for x, y in points], merge_collinear=True
        )
    except PolygonError as error:
        raise ApproximationError(f"the {which} polygon is not simple: {error}") from None
    return GridPolygon(tuple(points), scale, polygon, marks)


# -- certificates (exact, in grid integers) ------------------------------------------------------
def _ring_grid(boundary: GrownBoundary, scale: int) -> list[GridPoint]:
    return [(int(x * scale), int(y * scale)) for x, y in boundary.polygon.ring.points]


def point_segment_d2(p: RationalPoint, a: RationalPoint, b: RationalPoint) -> Fraction:
    """Squared distance from ``p`` to segment ``ab``, exactly (grid integers or Fractions)."""
    dx, dy = b[0] - a[0], b[1] - a[1]
    px, py = p[0] - a[0], p[1] - a[1]
    t = px * dx + py * dy
    length2 = dx * dx + dy * dy
    if t <= 0 or length2 == 0:
        return Fraction(px * px + py * py)
    if t >= length2:
        qx, qy = p[0] - b[0], p[1] - b[1]
        return Fraction(qx * qx + qy * qy)
    cross = dx * py - dy * px
    return Fraction(cross * cross, length2)


def _orient(a: GridPoint, b: GridPoint, c: GridPoint) -> int:
    value = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])
    return (value > 0) - (value < 0)


def _segments_meet(a: GridPoint, b: GridPoint, c: GridPoint, d: GridPoint) -> bool:
    o1, o2, o3, o4 = _orient(a, b, c), _orient(a, b, d), _orient(c, d, a), _orient(c, d, b)
    if o1 * o2 < 0 and o3 * o4 < 0:
        return True
    return (
        0 in (o1, o2, o3, o4)
        and min(
            point_segment_d2(c, a, b),
            point_segment_d2(d, a, b),
            point_segment_d2(a, c, d),
            point_segment_d2(b, c, d),
        )
        == 0
    )


def segment_segment_d2(a: GridPoint, b: GridPoint, c: GridPoint, d: GridPoint) -> Fraction:
    """Squared distance between segments ``ab`` and ``cd``, exactly."""
    if _segments_meet(a, b, c, d):
        return Fraction(0)
    return min(
        point_segment_d2(a, c, d),
        point_segment_d2(b, c, d),
        point_segment_d2(c, a, b),
        point_segment_d2(d, a, b),
    )


def _certify_inner(
    boundary: GrownBoundary, points: list[GridPoint], features: list[Feature], scale: int
) -> None:
    ring = _ring_grid(boundary, scale)
    r2 = (boundary.radius * scale) ** 2
    n = len(ring)
    for i, (kind, source) in enumerate(features):
        p, q = points[i], points[(i + 1) % len(points)]
        if kind == "vertex":
            v = ring[source]
            far = Fraction(max((w[0] - v[0]) ** 2 + (w[1] - v[1]) ** 2 for w in (p, q)))
        else:
            a, b = ring[source], ring[(source + 1) % n]
            far = max(point_segment_d2(p, a, b), point_segment_d2(q, a, b))
        if far > r2:
            raise ApproximationError("an inner edge leaves the grown polygon")


def _certify_outer(boundary: GrownBoundary, points: list[GridPoint], scale: int) -> None:
    ring = _ring_grid(boundary, scale)
    r_grid = boundary.radius * scale
    r2 = r_grid * r_grid
    n, count = len(ring), len(points)
    reach = math.ceil(r_grid)
    edges = []
    for k in range(n):
        a, b = ring[k], ring[(k + 1) % n]
        edges.append((min(a[0], b[0]), max(a[0], b[0]), min(a[1], b[1]), max(a[1], b[1]), a, b))
    for i in range(count):
        p, q = points[i], points[(i + 1) % count]
        x0, x1 = min(p[0], q[0]) - reach, max(p[0], q[0]) + reach
        y0, y1 = min(p[1], q[1]) - reach, max(p[1], q[1]) + reach
        for ex0, ex1, ey0, ey1, a, b in edges:
            if ex1 < x0 or ex0 > x1 or ey1 < y0 or ey0 > y1:
                continue  # the boxes are more than r apart along one axis
            if segment_segment_d2(p, q, a, b) < r2:
                raise ApproximationError("an outer edge comes within r of the polygon")
    if not _inside(ring[0], points):
        raise InvariantError("the outer polygon does not surround the polygon")


def _inside(p: GridPoint, polygon: Sequence[GridPoint]) -> bool:
    """Whether ``p`` is strictly inside the simple polygon (crossing number, exact)."""
    inside = False
    count = len(polygon)
    for i in range(count):
        a, b = polygon[i], polygon[(i + 1) % count]
        if (a[1] > p[1]) != (b[1] > p[1]):
            # x of the crossing compared with p's x, without division
            lhs = (p[0] - a[0]) * (b[1] - a[1])
            rhs = (b[0] - a[0]) * (p[1] - a[1])
            if (lhs < rhs) == (b[1] > a[1]):
                inside = not inside
    return inside
