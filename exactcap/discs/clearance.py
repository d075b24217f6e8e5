"""Whether a point of the raw offset curve is on the grown boundary: its clearance from P.

A point of the raw offset curve (:mod:`exactcap.discs.grown`) is at distance ``<= r`` from
the polygon by construction; it lies on the grown boundary iff it is at distance ``>= r``
from every edge, i.e. no edge is strictly closer than ``r``. Each edge test is exact: the
nearest point of a segment is an end when the projection falls outside, else the foot,
and the comparison with ``r^2`` is one sign of a square-root expression.

Complexity: O(k) exact tests for the ``k`` edges asked about.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from fractions import Fraction
from typing import Any

from exactcap.arithmetic.surds import SurdPoint

__all__ = ["on_boundary"]


def on_boundary(
    point: SurdPoint,
    points: Sequence[tuple[Any, Any]],
    r: Any,
    edges: Iterable[int],
    own: tuple[int, ...] = (),
) -> bool:
    """Whether ``point`` (on the raw curve, so at distance <= r) is at distance >= r from P.

    Only ``edges`` are tested: all of them, or those a rigorous box test could not put
    farther than ``r`` (:class:`~exactcap.discs.boxes.EdgeBoxes`). ``own`` edges are skipped
    (see :func:`exactcap.discs.grown._own_edges`).
    """
    n = len(points)
    r2 = r * r
    for k in edges:
        if k in own:
            continue
        if _distance2_below(point, points[k], points[(k + 1) % n], r2):
            return False
    return True


def _distance2_below(
    point: SurdPoint, a: tuple[Fraction, Fraction], b: tuple[Fraction, Fraction], r2: Fraction
) -> bool:
    dx, dy = b[0] - a[0], b[1] - a[1]
    px, py = point[0] - a[0], point[1] - a[1]
    t = px * dx + py * dy
    length2 = dx * dx + dy * dy
    if t.sign() <= 0:
        return (px * px + py * py - r2).sign() < 0
    if (t - length2).sign() >= 0:
        qx, qy = point[0] - b[0], point[1] - b[1]
        return (qx * qx + qy * qy - r2).sign() < 0
    across = _cross(dx, dy, px, py)
    below: bool = (across * across - r2 * length2).sign() < 0
    return below


def _cross(ax: Any, ay: Any, bx: Any, by: Any) -> Any:
    return ax * by - ay * bx
