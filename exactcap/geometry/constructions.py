"""Exact constructions on integer coordinates: squared distances and perpendicular feet.

The results are rationals in the units of the integer frame (divide lengths by the frame's
scale, squared lengths by its square, to get the user's units). Squared distances to a ray
and to a line follow ``GEOMETRY.md``:

* to the ray from ``o`` along ``u``: ``|p - o|**2`` when ``(p - o) . u <= 0``, otherwise
  ``cross(u, p - o)**2 / |u|**2``;
* to the line through ``a`` along ``d``: ``cross(d, p - a)**2 / |d|**2``;
* to the segment ``[a, b]``: the squared distance to ``a`` or ``b`` when the foot of ``p``
  falls outside the segment, else to its line.

Each is O(1) integer operations. A squared distance is returned as a pair
``(numerator, denominator)`` of ints with a positive denominator, so that minima can be
taken by cross-multiplication without building ``Fraction`` objects.
"""

from __future__ import annotations

from fractions import Fraction
from typing import NamedTuple

__all__ = [
    "RatioPair",
    "RayNearest",
    "foot_on_line",
    "nearest_on_segment",
    "squared_distance_to_line",
    "squared_distance_to_ray",
    "squared_distance_to_segment",
]


class RatioPair(NamedTuple):
    """A non-negative rational ``numerator / denominator`` with ``denominator > 0``."""

    numerator: int
    denominator: int

    def less_than(self, other: RatioPair) -> bool:
        """Exact ``self < other`` by cross-multiplication."""
        return self.numerator * other.denominator < other.numerator * self.denominator

    def to_fraction(self, divisor: int = 1) -> Fraction:
        """The value divided by ``divisor`` as a ``Fraction``."""
        return Fraction(self.numerator, self.denominator * divisor)


class RayNearest(NamedTuple):
    """A squared distance to a ray and whether it is attained at the ray's apex."""

    squared: RatioPair
    at_apex: bool


def squared_distance_to_ray(px: int, py: int, ox: int, oy: int, ux: int, uy: int) -> RayNearest:
    """Squared distance from ``p`` to the ray from ``o`` along ``u != 0``."""
    wx, wy = px - ox, py - oy
    if wx * ux + wy * uy <= 0:
        return RayNearest(RatioPair(wx * wx + wy * wy, 1), True)
    c = ux * wy - uy * wx
    return RayNearest(RatioPair(c * c, ux * ux + uy * uy), False)


def squared_distance_to_line(px: int, py: int, ax: int, ay: int, dx: int, dy: int) -> RatioPair:
    """Squared distance from ``p`` to the line through ``a`` along ``d != 0``."""
    c = dx * (py - ay) - dy * (px - ax)
    return RatioPair(c * c, dx * dx + dy * dy)


def foot_on_line(px: int, py: int, ax: int, ay: int, dx: int, dy: int) -> tuple[Fraction, Fraction]:
    """The foot of the perpendicular from ``p`` to the line through ``a`` along ``d != 0``.

    Returned exactly, in frame units: ``a + ((p - a) . d / |d|**2) d``.
    """
    length2 = dx * dx + dy * dy
    t = (px - ax) * dx + (py - ay) * dy
    return (Fraction(ax * length2 + t * dx, length2), Fraction(ay * length2 + t * dy, length2))


def squared_distance_to_segment(
    px: int, py: int, ax: int, ay: int, bx: int, by: int
) -> tuple[int, int]:
    """Squared distance ``(numerator, denominator)`` from ``p`` to the segment ``[a, b]``.

    A plain tuple, not a :class:`RatioPair`: the capture sweep builds millions of them.
    """
    dx, dy = bx - ax, by - ay
    wx, wy = px - ax, py - ay
    t = wx * dx + wy * dy
    if t <= 0:
        return (wx * wx + wy * wy, 1)
    length2 = dx * dx + dy * dy
    if t >= length2:
        ex, ey = px - bx, py - by
        return (ex * ex + ey * ey, 1)
    c = dx * wy - dy * wx
    return (c * c, length2)


def nearest_on_segment(
    px: int, py: int, ax: int, ay: int, bx: int, by: int
) -> tuple[Fraction, Fraction]:
    """The point of the segment ``[a, b]`` nearest to ``p``, exactly, in frame units."""
    dx, dy = bx - ax, by - ay
    t = (px - ax) * dx + (py - ay) * dy
    length2 = dx * dx + dy * dy
    if t <= 0 or length2 == 0:
        return (Fraction(ax), Fraction(ay))
    if t >= length2:
        return (Fraction(bx), Fraction(by))
    return foot_on_line(px, py, ax, ay, dx, dy)
