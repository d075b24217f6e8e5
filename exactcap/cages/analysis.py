"""Whole-polygon openings for an analysis: capture, convergence and release, together.

:func:`global_results` runs the squeezing sweep (:mod:`exactcap.cages.capture`) for the ranked
grasps and the stretching sweep (:mod:`exactcap.cages.release`) for the immobilizing stretching
grasps of one :class:`~exactcap.grasps.analysis.Analysis`, exactly; ``exactcap analyse --global``
prints the result. Cost: O(n^2 log n) for each sweep that has a grasp to serve.
"""

from __future__ import annotations

from dataclasses import dataclass

from exactcap.cages.capture import GlobalOpenings, Opening, global_openings
from exactcap.cages.release import StretchingSink, release_openings, stretching_rows
from exactcap.grasps.analysis import Analysis

__all__ = ["GlobalResults", "global_results"]


@dataclass(frozen=True, slots=True)
class GlobalResults:
    """``squeezing[i]`` belongs to ``analysis.ranked[i]``; ``release`` maps rows of
    ``analysis.grasps`` (immobilizing stretching grasps) to their release openings."""

    squeezing: tuple[GlobalOpenings, ...]
    release: dict[int, Opening]


def global_results(analysis: Analysis) -> GlobalResults:
    """Capture and convergence openings of the ranked grasps, release openings of the
    immobilizing stretching ones. O(n^2 log n)."""
    squeezing = tuple(global_openings(analysis)) if analysis.ranked_count else ()
    rows = stretching_rows(analysis)
    table = analysis.table
    sinks = [StretchingSink(int(table.first[r]), int(table.second[r])) for r in rows]
    releases = release_openings(analysis.polygon.ring, sinks)
    return GlobalResults(squeezing, dict(zip(rows, releases, strict=True)))
