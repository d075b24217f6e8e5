"""What a grasp is: its type, the features the fingers touch, and the exact grasp itself.

Types follow the paper (Section II) with convex vertices in the role of its circular arcs,
plus the (convex, convex) type the paper's list omits (``GEOMETRY.md``):

=====  ==============================  ===========================================
type   features                        immobilizing
=====  ==============================  ===========================================
1      concave vertex, concave vertex  yes (squeezing and stretching)
2      concave vertex, edge            yes when squeezing
3      edge, edge (antiparallel)       no: the object slides along the edges
4      convex vertex, edge             no: see below
5      convex vertex, concave vertex   no
6      convex vertex, convex vertex    no
=====  ==============================  ===========================================

A finger at a convex vertex can always move on the circle about the other finger without
entering the object, because the tangent of that circle points strictly out of the
vertex's interior wedge (``proofs/convex_escape.py``); so types 4 to 6 never immobilize, and
type 3 escapes by sliding. Stretching type 2 escapes by rotation about the concave vertex
(paper, Fig. 3).

Every engine reports grasps in these terms: the reference path
(:mod:`exactcap.grasps.reference`), the filtered analysis (:mod:`exactcap.grasps.analysis`,
whose rows become :class:`Grasp` objects through :mod:`exactcap.grasps.construction`) and
the float twin (:mod:`exactcap.robustness.float_twin`). Nothing here computes anything.
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass
from enum import IntEnum
from fractions import Fraction
from typing import Literal

from exactcap.geometry.polygon import Point
from exactcap.grasps.equilibrium import GraspKind
from exactcap.grasps.intervals import CapturingInterval

__all__ = [
    "EdgeFeature",
    "Feature",
    "Grasp",
    "GraspKind",
    "GraspType",
    "StretchingChoice",
    "VertexFeature",
    "features_label",
]


class GraspType(IntEnum):
    """The six types of equilibrium grasp by the features the fingers touch."""

    CONCAVE_CONCAVE = 1
    CONCAVE_EDGE = 2
    PARALLEL_EDGES = 3
    CONVEX_EDGE = 4
    CONVEX_CONCAVE = 5
    CONVEX_CONVEX = 6


@dataclass(frozen=True, slots=True)
class VertexFeature:
    """A finger at user vertex ``index``."""

    index: int


@dataclass(frozen=True, slots=True)
class EdgeFeature:
    """A finger on user edge ``index``.

    ``chain`` lists the user edges that form the same straight edge when collinear vertices
    were merged (just ``(index,)`` otherwise); ``index`` is the one holding the finger.
    """

    index: int
    chain: tuple[int, ...]


Feature = VertexFeature | EdgeFeature


def features_label(features: Iterable[Feature]) -> str:
    """Short text for features, as every report writes them: ``"v2, e7"``."""
    return ", ".join(f"{'e' if isinstance(f, EdgeFeature) else 'v'}{f.index}" for f in features)


@dataclass(frozen=True, slots=True)
class Grasp:
    """One strict equilibrium grasp, in the user's indices and coordinates, exactly.

    ``fingers`` are the two finger points (``None`` for type 3, whose equilibria form a
    family: ``family`` then holds, for each edge, the closed segment swept by its finger,
    the two segments' first points facing each other). ``distance_squared`` is the squared
    distance between the fingers (for type 3, between the two edges' lines). ``interval``
    is the paper's capturing interval, present for squeezing grasps of types 1 and 2.
    Features, fingers and family segments come in the same order: the concave vertex first
    for type 2, the convex vertex first for types 4 and 5, ascending indices otherwise.
    """

    type: GraspType
    kind: GraspKind
    features: tuple[Feature, Feature]
    fingers: tuple[Point, Point] | None
    family: tuple[tuple[Point, Point], tuple[Point, Point]] | None
    distance_squared: Fraction
    interval: CapturingInterval | None

    @property
    def immobilizing(self) -> bool:
        """Whether the grasp immobilizes the object (paper Section III)."""
        if self.kind is GraspKind.SQUEEZING:
            return self.type in (GraspType.CONCAVE_CONCAVE, GraspType.CONCAVE_EDGE)
        return self.type is GraspType.CONCAVE_CONCAVE


StretchingChoice = Literal["immobilizing", "all", "none"]
