"""Exact geometric predicates on integer coordinates.

Every function here decides a sign and returns a boolean or an enum; none constructs a
point (constructions live in :mod:`exactcap.geometry.constructions`). Inputs are Python ``int``s:
the polygon's coordinates scaled by their common denominator (:mod:`exactcap.arithmetic.frame`). All
predicates are homogeneous, so their answers are those of the rational input. Each costs a
constant number of integer multiplications, O(M(b)) for b-bit coordinates.

Cones follow ``GEOMETRY.md``: the cone of a vertex is the open cone spanned by the inward
normals of its two edges, always narrower than a half-plane. Here a cone is given by its
two bounding directions ``a`` and ``b`` in counter-clockwise order (``cross(a, b) > 0``).
"""

from __future__ import annotations

from enum import Enum, IntEnum

__all__ = [
    "ConePosition",
    "FootPosition",
    "Sign",
    "cone_position",
    "foot_position",
    "orientation",
    "strictly_inside_cone",
]


class Sign(IntEnum):
    """The sign of an exact quantity."""

    NEGATIVE = -1
    ZERO = 0
    POSITIVE = 1

    @classmethod
    def of(cls, value: int) -> Sign:
        """The sign of ``value``."""
        return cls((value > 0) - (value < 0))


class ConePosition(Enum):
    """Where a direction lies relative to an open cone ``(a, b)``."""

    INSIDE = "inside"
    ON_FIRST_RAY = "on the first bounding ray"
    ON_SECOND_RAY = "on the second bounding ray"
    OUTSIDE = "outside"


class FootPosition(Enum):
    """Where the perpendicular foot of a point falls on a segment ``[a, b]``."""

    BEFORE_START = "before the start"
    AT_START = "at the start"
    INSIDE = "strictly inside"
    AT_END = "at the end"
    BEYOND_END = "beyond the end"


def orientation(ax: int, ay: int, bx: int, by: int, cx: int, cy: int) -> Sign:
    """Sign of ``cross(b - a, c - a)``: POSITIVE when ``a, b, c`` turn counter-clockwise."""
    return Sign.of((bx - ax) * (cy - ay) - (by - ay) * (cx - ax))


def strictly_inside_cone(wx: int, wy: int, ax: int, ay: int, bx: int, by: int) -> bool:
    """Whether direction ``w`` lies strictly inside the open cone from ``a`` to ``b``.

    The cone is given counter-clockwise (``cross(a, b) > 0``); ``w`` is inside iff
    ``cross(a, w) > 0`` and ``cross(w, b) > 0``. A direction on a bounding ray is not inside.
    """
    return ax * wy - ay * wx > 0 and wx * by - wy * bx > 0


def cone_position(wx: int, wy: int, ax: int, ay: int, bx: int, by: int) -> ConePosition:
    """Classify direction ``w != 0`` against the open cone from ``a`` to ``b`` (counter-clockwise).

    Distinguishes the two boundary rays, which are exactly where float code flips.
    """
    first = ax * wy - ay * wx
    second = wx * by - wy * bx
    if first > 0 and second > 0:
        return ConePosition.INSIDE
    if first == 0 and ax * wx + ay * wy > 0:
        return ConePosition.ON_FIRST_RAY
    if second == 0 and bx * wx + by * wy > 0:
        return ConePosition.ON_SECOND_RAY
    return ConePosition.OUTSIDE


def foot_position(px: int, py: int, ax: int, ay: int, bx: int, by: int) -> FootPosition:
    """Where the foot of the perpendicular from ``p`` falls on the segment ``[a, b]``.

    Decided by ``t = (p - a) . (b - a)`` against ``0`` and ``|b - a|**2``, no division.
    """
    dx, dy = bx - ax, by - ay
    t = (px - ax) * dx + (py - ay) * dy
    length2 = dx * dx + dy * dy
    if t < 0:
        return FootPosition.BEFORE_START
    if t == 0:
        return FootPosition.AT_START
    if t < length2:
        return FootPosition.INSIDE
    if t == length2:
        return FootPosition.AT_END
    return FootPosition.BEYOND_END
