"""Exact validity checks of a closed vertex ring: degenerate corners and self-intersection.

These functions work on integer coordinates and ring indices (edge ``k`` runs from vertex
``k`` to vertex ``k + 1 mod n``) and report what they find as data; mapping ring indices to
the user's indices and wording the message is :mod:`exactcap.geometry.polygon`'s job.

The self-intersection test is the Shamos-Hoey sweep, O(n log n): a sweep over the vertices
in lexicographic order (equivalent, for every orientation test, to a sweep by a line turned
infinitesimally from vertical, since that shear has determinant one) keeps the edges that
cross the sweep line in order, and tests every pair of edges that become neighbours. If the
ring has any intersection between non-adjacent edges, the leftmost one is found by the time
the sweep passes it. Adjacent edges share a vertex and, once straight and doubling-back
corners are excluded (:func:`degenerate_corners`), meet nowhere else.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from enum import Enum
from fractions import Fraction

from exactcap.errors import InvariantError

__all__ = [
    "Corner",
    "Intersection",
    "IntersectionKind",
    "all_collinear",
    "degenerate_corners",
    "describe_meeting",
    "find_intersection",
    "find_intersection_brute_force",
    "repeated_vertex",
]


class Corner(Enum):
    """A degenerate corner: the two edges at a vertex are collinear."""

    STRAIGHT = "straight"  # the vertex lies between its neighbours
    SPIKE = "spike"  # the boundary doubles back: the two edges overlap


class IntersectionKind(Enum):
    """How two non-adjacent edges meet."""

    CROSSING = "crossing"  # interiors cross at one point
    TOUCHING = "touching"  # a vertex of one edge lies on the other edge
    OVERLAP = "overlap"  # collinear edges share a segment


@dataclass(frozen=True, slots=True)
class Intersection:
    """Two non-adjacent edges that meet, with the exact place (in frame units).

    For TOUCHING, ``vertex`` is the ring vertex that lies on edge ``second``. For OVERLAP,
    ``points`` holds both ends of the shared segment; otherwise the one meeting point.
    """

    kind: IntersectionKind
    first: int
    second: int
    points: tuple[tuple[Fraction, Fraction], ...]
    vertex: int | None = None


def repeated_vertex(points: Sequence[tuple[object, object]]) -> tuple[int, int] | None:
    """The first pair ``(i, j)``, ``i < j``, of equal points, or ``None``. O(n) expected."""
    seen: dict[tuple[object, object], int] = {}
    for index, point in enumerate(points):
        earlier = seen.setdefault(point, index)
        if earlier != index:
            return earlier, index
    return None


def all_collinear(xs: Sequence[int], ys: Sequence[int]) -> bool:
    """Whether every vertex lies on the line through the first two (distinct) vertices."""
    ax, ay, bx, by = xs[0], ys[0], xs[1], ys[1]
    return all((bx - ax) * (y - ay) == (by - ay) * (x - ax) for x, y in zip(xs, ys, strict=True))


def degenerate_corners(xs: Sequence[int], ys: Sequence[int]) -> list[tuple[int, Corner]]:
    """Every vertex whose incoming and outgoing edges are collinear, in index order. O(n)."""
    n = len(xs)
    found: list[tuple[int, Corner]] = []
    for i in range(n):
        px, py = xs[i - 1], ys[i - 1]
        qx, qy = xs[(i + 1) % n], ys[(i + 1) % n]
        ux, uy = xs[i] - px, ys[i] - py
        vx, vy = qx - xs[i], qy - ys[i]
        if ux * vy - uy * vx == 0:
            found.append((i, Corner.STRAIGHT if ux * vx + uy * vy > 0 else Corner.SPIKE))
    return found


class _EdgesMeetError(Exception):
    def __init__(self, first: int, second: int) -> None:
        super().__init__(first, second)
        self.first, self.second = first, second


def _orient(xs: Sequence[int], ys: Sequence[int], a: int, b: int, c: int) -> int:
    return (xs[b] - xs[a]) * (ys[c] - ys[a]) - (ys[b] - ys[a]) * (xs[c] - xs[a])


def _on_closed_segment(xs: Sequence[int], ys: Sequence[int], a: int, b: int, c: int) -> bool:
    """Whether vertex c, known to be collinear with a and b, lies on the segment [a, b]."""
    return min(xs[a], xs[b]) <= xs[c] <= max(xs[a], xs[b]) and min(ys[a], ys[b]) <= ys[c] <= max(
        ys[a], ys[b]
    )


def describe_meeting(
    xs: Sequence[int], ys: Sequence[int], first: int, second: int
) -> Intersection | None:
    """How ring edges ``first`` and ``second`` (non-adjacent) meet, exactly; ``None`` if not."""
    n = len(xs)
    a, b = first, (first + 1) % n
    c, d = second, (second + 1) % n
    o1 = _orient(xs, ys, a, b, c)
    o2 = _orient(xs, ys, a, b, d)
    o3 = _orient(xs, ys, c, d, a)
    o4 = _orient(xs, ys, c, d, b)
    if o1 == o2 == 0:  # collinear: overlap if the projections meet
        ux, uy = xs[b] - xs[a], ys[b] - ys[a]

        def along(k: int) -> int:
            return (xs[k] - xs[a]) * ux + (ys[k] - ys[a]) * uy

        lo = max(0, min(along(c), along(d)))
        hi = min(ux * ux + uy * uy, max(along(c), along(d)))
        if lo > hi:
            return None
        length2 = ux * ux + uy * uy
        ends = tuple(
            (
                Fraction(xs[a]) + Fraction(t * ux, length2),
                Fraction(ys[a]) + Fraction(t * uy, length2),
            )
            for t in (lo, hi)
        )
        return Intersection(IntersectionKind.OVERLAP, first, second, ends)
    if (o1 > 0 > o2 or o1 < 0 < o2) and (o3 > 0 > o4 or o3 < 0 < o4):
        t = Fraction(o3, o3 - o4)  # parameter of the crossing along [a, b]
        point = (xs[a] + t * (xs[b] - xs[a]), ys[a] + t * (ys[b] - ys[a]))
        return Intersection(IntersectionKind.CROSSING, first, second, (point,))
    for orient, vertex, edge, (p, q) in (
        (o1, c, first, (a, b)),
        (o2, d, first, (a, b)),
        (o3, a, second, (c, d)),
        (o4, b, second, (c, d)),
    ):
        if orient == 0 and _on_closed_segment(xs, ys, p, q, vertex):
            other = second if edge == first else first
            point = (Fraction(xs[vertex]), Fraction(ys[vertex]))
            return Intersection(IntersectionKind.TOUCHING, other, edge, (point,), vertex)
    return None


def _adjacent(n: int, e: int, f: int) -> bool:
    return (e + 1) % n == f or (f + 1) % n == e


def find_intersection(xs: Sequence[int], ys: Sequence[int]) -> Intersection | None:
    """Some pair of non-adjacent edges that meet, or ``None`` if the ring is simple.

    Preconditions: at least three vertices, no repeated vertex, no degenerate corner.
    Shamos-Hoey sweep, O(n log n) exact orientation tests; see the module docstring.
    """
    n = len(xs)
    keys = list(zip(xs, ys, strict=True))
    left = [0] * n
    right = [0] * n
    for e in range(n):
        f = (e + 1) % n
        left[e], right[e] = (e, f) if keys[e] < keys[f] else (f, e)

    def below(s: int, t: int) -> bool:
        """Whether active edge s lies below active edge t on the sweep line."""
        ls, lt = left[s], left[t]
        if ls == lt:  # both start at one vertex: compare directions
            o = _orient(xs, ys, lt, right[t], right[s])
            if o == 0:
                raise _EdgesMeetError(s, t)
            return o < 0
        if keys[ls] > keys[lt]:  # s started later: where does its start lie against t?
            o = _orient(xs, ys, lt, right[t], ls)
            if o == 0:
                raise _EdgesMeetError(s, t)
            return o < 0
        o = _orient(xs, ys, ls, right[s], lt)
        if o == 0:
            raise _EdgesMeetError(s, t)
        return o > 0

    def check(s: int, t: int) -> None:
        if not _adjacent(n, s, t) and describe_meeting(xs, ys, s, t) is not None:
            raise _EdgesMeetError(s, t)

    status: list[int] = []
    try:
        for p in sorted(range(n), key=keys.__getitem__):
            incident = ((p - 1) % n, p)
            for e in incident:
                if right[e] != p:
                    continue
                lo, hi = 0, len(status)
                position = -1
                while lo < hi:
                    mid = (lo + hi) // 2
                    t = status[mid]
                    if t == e:
                        position = mid
                        break
                    if below(e, t):
                        hi = mid
                    else:
                        lo = mid + 1
                if position < 0:  # cannot happen while no intersection lies left of p
                    position = status.index(e)
                del status[position]
                if 0 < position < len(status):
                    check(status[position - 1], status[position])
            for s in incident:
                if left[s] != p:
                    continue
                lo, hi = 0, len(status)
                while lo < hi:
                    mid = (lo + hi) // 2
                    if below(s, status[mid]):
                        hi = mid
                    else:
                        lo = mid + 1
                status.insert(lo, s)
                if lo > 0:
                    check(status[lo - 1], s)
                if lo + 1 < len(status):
                    check(s, status[lo + 1])
    except _EdgesMeetError as found:
        meeting = describe_meeting(xs, ys, found.first, found.second)
        if meeting is None or _adjacent(n, found.first, found.second):
            raise InvariantError(
                f"sweep reported edges {found.first} and {found.second}, which do not meet"
            ) from None
        return meeting
    return None


def find_intersection_brute_force(xs: Sequence[int], ys: Sequence[int]) -> Intersection | None:
    """The first meeting pair of non-adjacent edges in index order, testing all O(n**2) pairs.

    A slow, obviously correct reference for :func:`find_intersection`.
    """
    n = len(xs)
    for e in range(n):
        for f in range(e + 1, n):
            if not _adjacent(n, e, f):
                meeting = describe_meeting(xs, ys, e, f)
                if meeting is not None:
                    return meeting
    return None
