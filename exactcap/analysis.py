"""The main job: every equilibrium grasp of a polygon, classified, with capturing intervals.

:func:`analyse` runs the paper's algorithm (Section V): enumerate the equilibrium grasps
(:mod:`exactcap.grasps`), compute the capturing interval of every squeezing grasp of type 1
or 2 (:mod:`exactcap.intervals`), and order them by interval width (:mod:`exactcap.ranking`).
Every decision is exact. O(n**2) predicate evaluations plus O(g log g) to order g grasps.
"""

from __future__ import annotations

from collections import Counter
from dataclasses import dataclass

from exactcap.equilibrium import GraspKind
from exactcap.grasps import Grasp, GraspType, StretchingChoice, find_grasps
from exactcap.polygon import Polygon
from exactcap.ranking import sort_grasps

__all__ = ["Analysis", "analyse"]


@dataclass(frozen=True, slots=True)
class Analysis:
    """The grasps of one polygon in output order: ranked squeezing types 1 and 2 first."""

    polygon: Polygon
    grasps: tuple[Grasp, ...]
    include_stretching: StretchingChoice = "immobilizing"

    @property
    def ranked(self) -> tuple[Grasp, ...]:
        """The grasps with a capturing interval (squeezing, types 1 and 2), widest first."""
        return tuple(grasp for grasp in self.grasps if grasp.interval is not None)

    def counts(self) -> dict[GraspKind, dict[GraspType, int]]:
        """How many grasps of each kind and type were found, for every type searched.

        Stretching types that ``include_stretching`` left out are not listed (rather than
        counted as zero).
        """
        tally = Counter((grasp.kind, grasp.type) for grasp in self.grasps)
        searched: dict[GraspKind, tuple[GraspType, ...]] = {GraspKind.SQUEEZING: tuple(GraspType)}
        if self.include_stretching == "all":
            searched[GraspKind.STRETCHING] = tuple(GraspType)
        elif self.include_stretching == "immobilizing":
            searched[GraspKind.STRETCHING] = (GraspType.CONCAVE_CONCAVE,)
        return {kind: {t: tally[kind, t] for t in types} for kind, types in searched.items()}


def analyse(polygon: Polygon, *, include_stretching: StretchingChoice = "immobilizing") -> Analysis:
    """Find, classify and rank every strict equilibrium grasp of ``polygon`` (point fingers).

    ``include_stretching`` is passed to :func:`exactcap.grasps.find_grasps`.
    """
    grasps = find_grasps(polygon, include_stretching=include_stretching)
    return Analysis(polygon, tuple(sort_grasps(grasps)), include_stretching)
