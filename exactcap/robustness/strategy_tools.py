"""What every polygon strategy shares: eager argument checks, orientation, exact helpers.

Arguments are checked when a strategy is built, never when it is drawn from, and a bad one
raises :class:`hypothesis.errors.InvalidArgument` naming it (hypothesis's own convention).
:func:`oriented` gives every family the ``orientation`` argument: ``"any"`` draws a
clockwise polygon half of the time (shrinking towards counter-clockwise),
``"counterclockwise"`` and ``"clockwise"`` fix it. A clockwise polygon is the
counter-clockwise one listed backwards from vertex 0: vertex ``i`` becomes vertex
``(n - i) mod n`` and edge ``j`` becomes edge ``(n - 1 - j) mod n`` (:func:`reversed_vertices`).
Every helper here is exact (integers or ``Fraction``) and O(n) or O(n log n).
"""

from __future__ import annotations

import functools
import math
from collections.abc import Callable, Sequence
from fractions import Fraction
from typing import Any, Literal

from hypothesis import strategies as st
from hypothesis.errors import InvalidArgument

from exactcap.errors import PolygonError
from exactcap.geometry.polygon import Polygon

__all__ = [
    "ORIENTATIONS",
    "Orientation",
    "Vertices",
    "angle_sorted",
    "check_choice",
    "check_int",
    "check_orientation",
    "check_places",
    "distinct_grid_points",
    "oriented",
    "reversed_vertices",
    "scaled",
    "signed_area2",
    "valid",
    "without_straight_corners",
]

Vertices = list[tuple[Fraction, Fraction]]
Orientation = Literal["any", "counterclockwise", "clockwise"]
ORIENTATIONS: tuple[Orientation, ...] = ("any", "counterclockwise", "clockwise")
#: More digits than this make coordinates no float family needs, and slow exact arithmetic.
MAX_DECIMAL_PLACES = 12


def check_int(name: str, value: object, least: int, most: int | None = None) -> int:
    """``value`` as an int in ``[least, most]``, else :class:`InvalidArgument` naming it."""
    if isinstance(value, bool) or not isinstance(value, int):
        raise InvalidArgument(f"{name} must be an int, not {type(value).__name__} {value!r}")
    if value < least:
        raise InvalidArgument(f"{name} must be at least {least}, got {value}")
    if most is not None and value > most:
        raise InvalidArgument(f"{name} must be at most {most}, got {value}")
    return value


def check_choice(name: str, value: object, choices: Sequence[str]) -> None:
    """:class:`InvalidArgument` unless ``value`` is one of ``choices``."""
    if not isinstance(value, str) or value not in choices:
        listed = ", ".join(repr(c) for c in choices)
        raise InvalidArgument(f"{name} must be one of {listed}, not {value!r}")


def check_orientation(orientation: object) -> None:
    check_choice("orientation", orientation, ORIENTATIONS)


def check_places(decimal_places: object) -> tuple[int, int] | None:
    """``None`` or a pair ``(lo, hi)`` with ``0 <= lo <= hi <= 12``."""
    if decimal_places is None:
        return None
    if not isinstance(decimal_places, tuple | list) or len(decimal_places) != 2:
        raise InvalidArgument(
            f"decimal_places must be a pair (lo, hi) of ints, not {decimal_places!r}"
        )
    low = check_int("decimal_places[0]", decimal_places[0], 0, MAX_DECIMAL_PLACES)
    high = check_int("decimal_places[1]", decimal_places[1], low, MAX_DECIMAL_PLACES)
    return low, high


def signed_area2(vertices: Sequence[tuple[Fraction, Fraction]]) -> Fraction:
    """Twice the signed area (positive: counter-clockwise), exactly. O(n)."""
    n = len(vertices)
    return sum(
        (
            vertices[i][0] * vertices[(i + 1) % n][1] - vertices[(i + 1) % n][0] * vertices[i][1]
            for i in range(n)
        ),
        Fraction(0),
    )


def reversed_vertices(vertices: Vertices) -> Vertices:
    """The same polygon in the other orientation, still starting at vertex 0."""
    return [vertices[0], *reversed(vertices[1:])]


def _counterclockwise(vertices: Vertices) -> Vertices:
    return vertices if signed_area2(vertices) > 0 else reversed_vertices(vertices)


def _clockwise(vertices: Vertices) -> Vertices:
    return reversed_vertices(_counterclockwise(vertices))


def oriented(
    strategy: st.SearchStrategy[Vertices], orientation: Orientation
) -> st.SearchStrategy[Vertices]:
    """``strategy``'s polygons in the requested orientation (see the module docstring).

    The orientation is drawn first and applied inside one composite draw: drawn after the
    polygon, or applied by an outer ``map``, hypothesis's generation left some families
    counter-clockwise, or at their simplest polygon, in most draws.
    """

    @st.composite
    def build(draw: Callable[[st.SearchStrategy[Any]], Any]) -> Vertices:
        clockwise = orientation == "clockwise" or (orientation == "any" and draw(st.booleans()))
        vertices: Vertices = draw(strategy)
        return _clockwise(vertices) if clockwise else _counterclockwise(vertices)

    return build()


def _half_plane(x: int, y: int) -> int:
    """0 for angles in [0, pi), 1 for [pi, 2 pi): the first key of an exact angular sort."""
    return 0 if (y > 0 or (y == 0 and x > 0)) else 1


def angle_sorted(points: list[tuple[int, int]]) -> list[tuple[int, int]]:
    """Distinct nonzero points by angle about the origin, keeping the farthest of each ray.

    Exact: half-plane first, then the sign of the cross product within a half-plane.
    """
    best: dict[tuple[int, int], tuple[int, int]] = {}
    for x, y in points:
        if x == 0 and y == 0:
            continue
        divisor = math.gcd(x, y)
        ray = (x // divisor, y // divisor)
        kept = best.get(ray)
        if kept is None or x * x + y * y > kept[0] ** 2 + kept[1] ** 2:
            best[ray] = (x, y)

    def before(a: tuple[int, int], b: tuple[int, int]) -> int:
        halves = _half_plane(*a) - _half_plane(*b)
        if halves:
            return halves
        return -1 if a[0] * b[1] - a[1] * b[0] > 0 else 1

    return sorted(best.values(), key=functools.cmp_to_key(before))


def without_straight_corners(points: list[tuple[int, int]]) -> list[tuple[int, int]]:
    """Drop vertices collinear with their neighbours until none is left (or < 3 remain)."""
    changed = True
    while changed and len(points) >= 3:
        changed = False
        for i in range(len(points)):
            (ax, ay), (bx, by), (cx, cy) = points[i - 1], points[i], points[(i + 1) % len(points)]
            if (bx - ax) * (cy - by) - (by - ay) * (cx - bx) == 0:
                del points[i]
                changed = True
                break
    return points


def scaled(points: list[tuple[int, int]], denominator: int) -> Vertices:
    return [(Fraction(x, denominator), Fraction(y, denominator)) for x, y in points]


def distinct_grid_points(
    bound: int, min_size: int, max_size: int
) -> st.SearchStrategy[list[tuple[int, int]]]:
    """Lists of distinct integer points in ``[-bound, bound]**2`` (shrinking towards 0)."""
    coordinate = st.integers(-bound, bound)
    return st.lists(
        st.tuples(coordinate, coordinate), min_size=min_size, max_size=max_size, unique=True
    )


def valid(vertices: Vertices) -> bool:
    """Whether :class:`exactcap.Polygon` accepts the vertices (the exact validation)."""
    try:
        Polygon(vertices)
    except PolygonError:
        return False
    return True
