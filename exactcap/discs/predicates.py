"""Exact tests on the features of a grown boundary: cones, sides, arcs (disc fingers).

The disc-finger analogue of :mod:`exactcap.geometry.predicates`: each function returns a
sign or a boolean and constructs nothing. A reflex corner's cone is spanned by the inward
normals of its two pieces there (an arc's inward normal points to its centre); a direction
is strictly inside when both cross products with the cone's rays are positive (paper
Section II on the grown boundary, see :mod:`exactcap.discs.grasps`). Values may be
Fractions, surds or the float twin's bounded floats: every sign is one call of ``sign``.

Complexity: a constant number of exact operations each.
"""

from __future__ import annotations

from fractions import Fraction

from exactcap.arithmetic.ordering import sign
from exactcap.arithmetic.surds import Surd
from exactcap.discs.grown import GrownBoundary, GrownCorner

__all__ = [
    "Coordinate",
    "Direction",
    "cone",
    "cross",
    "dot",
    "sign",
    "strictly_inside",
    "strictly_within_arc",
    "type1_kind",
    "within",
]

Coordinate = Surd | Fraction
Direction = tuple[Coordinate, Coordinate]


def cross(u: Direction, v: Direction) -> Coordinate:
    return u[0] * v[1] - u[1] * v[0]


def dot(u: Direction, v: Direction) -> Coordinate:
    return u[0] * v[0] + u[1] * v[1]


def cone(boundary: GrownBoundary, corner: GrownCorner) -> tuple[Direction, Direction]:
    """The cone at a reflex corner, counter-clockwise from its first to its second normal."""
    pieces = boundary.pieces
    incoming, outgoing = pieces[corner.index - 1], pieces[corner.index]
    # A reflex corner turns clockwise, so the outgoing normal comes first counter-clockwise.
    return outgoing.inward_normal_at(corner.point), incoming.inward_normal_at(corner.point)


def strictly_inside(cone: tuple[Direction, Direction], w: Direction) -> bool:
    a, b = cone
    return sign(cross(a, w)) > 0 and sign(cross(w, b)) > 0


def within(cone: tuple[Direction, Direction], w: Direction) -> bool:
    """Whether ``w`` lies in the *closed* cone (its edges included): a reflex corner's cone
    spans under half a turn, so the two cross products decide it."""
    a, b = cone
    return sign(cross(a, w)) >= 0 and sign(cross(w, b)) >= 0


def type1_kind(boundary: GrownBoundary, m: GrownCorner, n: GrownCorner) -> str | None:
    mn = (n.point[0] - m.point[0], n.point[1] - m.point[1])
    nm = (-mn[0], -mn[1])
    cone_m, cone_n = cone(boundary, m), cone(boundary, n)
    if strictly_inside(cone_m, mn) and strictly_inside(cone_n, nm):
        return "squeezing"
    if strictly_inside(cone_m, nm) and strictly_inside(cone_n, mn):
        return "stretching"
    return None


def strictly_within_arc(boundary: GrownBoundary, index: int, w: Direction) -> bool:
    """Whether direction ``w`` from the arc's centre points strictly inside the arc."""
    arc = boundary.pieces[index]
    assert arc.centre is not None
    cx, cy = arc.centre
    first = (arc.start[0] - cx, arc.start[1] - cy)
    last = (arc.end[0] - cx, arc.end[1] - cy)
    return sign(cross(first, w)) > 0 and sign(cross(w, last)) > 0
