"""A certified exact bracket of the release opening of stretching disc-finger grasps.

The mirror of :mod:`exactcap.cages.disc_capture`. For disc fingers of radius ``r`` a finger
centre lives in ``F_G``, the plane minus the interior of the grown polygon ``G``; a
stretching grasp ``g = (a, b)`` (two centres at concave corners of ``G``, pushing apart) has
the release opening ``d-(g)``: the largest ``c`` such that some motion from ``g`` to
infinity keeps the centres at least ``c`` apart (:mod:`exactcap.cages.release` for point
fingers). The bracket (proved in ``proofs/disc_release.py``), with ``I`` and ``O`` the
certified rational polygons inside and around ``G`` (:mod:`exactcap.cages.disc_chains`,
``F_O subset F_G subset F_I``):

* **upper** ``= min(|g|, R_I(v*))``: every motion in ``F_G`` is one in the larger ``F_I``,
  so ``d-_G(g) <= d-_I(g)``. In the vertex-pair cover of ``F_I``
  (:class:`~exactcap.cages.release.VertexPairCover`) let ``Q = T_i x T_j`` be a piece
  holding ``g``, ``delta = a - b``, and ``v* = (u*, w*)`` with ``u*`` a vertex of ``T_i``
  maximising ``delta . u`` and ``w*`` a vertex of ``T_j`` minimising ``delta . w``. The
  convex set ``{x in Q : delta . (x_1 - x_2) >= |delta|^2}`` holds ``g`` and ``v*`` and lies
  in ``{d >= |g|}`` (Cauchy-Schwarz), so at every level ``c <= |g|`` the two are joined and
  ``d-_I(g) = min(|g|, R_I(v*))``, ``R_I(v*)`` the level at which ``v*``'s class joins the
  root's in the exact sweep.
* **lower** ``= min(s, R_O(v*'))`` for ``g' = (a', b')``, the outer polygon's corners at the
  grasp's two corners, with both segments ``[a, a']``, ``[b, b']`` checked exactly to stay
  in ``F_G`` (:func:`~exactcap.cages.disc_capture.segment_clear`): moving straight from
  ``g`` to ``g'`` keeps the opening at least ``s``, the distance from the origin to the
  segment ``[a - b, a' - b']`` (the difference moves affinely), and from ``g'`` the
  centres leave inside ``F_O``, a subset of ``F_G``, at ``d-_O(g') = min(|g'|, R_O(v*'))``
  (the same argument; ``s <= |g'|``).

When a move leaves the free space (or the outer polygon cannot be certified) the lower
end is ``0``, always a lower bound, and ``reason`` says why. As for capture, no critical
point of an approximation has to correspond to the grasp. Refinement, tolerance and sample
budget are those of the capture brackets (:func:`~exactcap.cages.disc_capture.
refine_samples`).

Cost per round: two sweeps over vertex pairs, O(m^2 log m) for ``m`` polygon vertices
(``n`` plus the arc samples), and O(n) exact surd tests per finger for the segment checks.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Sequence
from fractions import Fraction

from exactcap.arithmetic.ordering import sign
from exactcap.arithmetic.surds import SurdPoint
from exactcap.cages.disc_capture import (
    DEFAULT_ROUNDS,
    DEFAULT_SAMPLES,
    DEFAULT_TOLERANCE,
    NO_MOVE,
    BracketRound,
    CaptureEnd,
    DiscCapture,
    GraspMarks,
    bracket_result,
    d2_to_segment,
    escape_levels,
    locate,
    refinement_rounds,
)
from exactcap.cages.disc_chains import ArcSamples, GridPolygon
from exactcap.cages.release import VertexPairCover
from exactcap.discs.grasps import DiscAnalysis, DiscGrasp
from exactcap.discs.grown import GrownBoundary
from exactcap.geometry.polygon import Point

__all__ = ["disc_releases", "stretching_grasps"]


def stretching_grasps(analysis: DiscAnalysis) -> list[DiscGrasp]:
    """The immobilizing stretching grasps (two corners) that get a bracket, in order."""
    return [g for g in analysis.grasps if g.kind == "stretching" and g.type == 1]


def disc_releases(
    analysis: DiscAnalysis,
    *,
    tolerance: Fraction = DEFAULT_TOLERANCE,
    max_rounds: int = DEFAULT_ROUNDS,
    max_samples: int = DEFAULT_SAMPLES,
) -> list[DiscCapture]:
    """Brackets ``lower <= d- <= upper`` for :func:`stretching_grasps` of ``analysis``,
    refined as :func:`~exactcap.cages.disc_capture.disc_captures` refines capture brackets
    (``tolerance`` relative, at most ``max_rounds`` rounds and ``max_samples`` arc samples
    beyond the first round's). See the module docstring."""
    boundary = analysis.boundary
    grasps = stretching_grasps(analysis)
    if not grasps:
        return []
    marks = GraspMarks(boundary, grasps)  # type-1 grasps: their corners, no feet

    def one_round(samples: ArcSamples, round_number: int) -> list[DiscCapture]:
        polygons = BracketRound(marks, samples)  # its covers are for squeezing: not built
        if polygons.inner is not None:
            uppers = _upper_ends(polygons.inner, grasps)
        else:  # the upper end falls back to |g|, always an upper bound
            uppers = [CaptureEnd(g.distance2, "grasp", None) for g in grasps]
        lowers = _lower_ends(boundary, polygons, grasps) if polygons.outer else None
        results = []
        for index, grasp in enumerate(grasps):
            lower = None if lowers is None else lowers[index]
            why = None if lower is not None else polygons.reason or NO_MOVE
            if lower is None:
                lower = CaptureEnd(boundary.tower(0), "nothing", None)
            result = bracket_result(
                grasp, lower, uppers[index], tolerance, round_number, samples, None
            )
            results.append(dataclasses.replace(result, reason=why))
        return results

    return refinement_rounds(
        boundary, one_round, "disc release", tolerance, max_rounds=max_rounds,
        max_samples=max_samples,
    )  # fmt: skip


def _gradient_node(
    cover: VertexPairCover, first: SurdPoint | Point, second: SurdPoint | Point
) -> int:
    """``v* = (u*, w*)`` of the module docstring for the configuration ``(first, second)``:
    of the triangles holding the fingers, the vertices extreme along ``first - second``."""
    tri, scale = cover.triangulation, cover.ring.frame.scale
    dx, dy = first[0] - second[0], first[1] - second[1]

    def extreme(point: SurdPoint | Point, largest: bool) -> int:
        best: int | None = None
        for vertex in tri.triangles[locate(tri, scale, point)]:
            if best is None:
                best = vertex
                continue
            gap = dx * (tri.xs[vertex] - tri.xs[best]) + dy * (tri.ys[vertex] - tri.ys[best])
            if sign(gap) == (1 if largest else -1):
                best = vertex
        assert best is not None
        return best

    return cover.node(extreme(first, True), extreme(second, False))


def _upper_ends(inner: GridPolygon, grasps: Sequence[DiscGrasp]) -> list[CaptureEnd]:
    """``min(|g|, R_I(v*))`` per grasp (module docstring)."""
    cover = VertexPairCover(inner.polygon.ring)
    nodes = [_gradient_node(cover, *grasp.fingers) for grasp in grasps]
    levels = escape_levels(cover, nodes, descending=True)
    out = []
    for grasp, node in zip(grasps, nodes, strict=True):
        value, fingers = levels[node]
        release = grasp.distance2.tower(value)
        if (release - grasp.distance2).sign() < 0:
            out.append(CaptureEnd(release, "release", fingers))
        else:
            out.append(CaptureEnd(grasp.distance2, "grasp", None))
    return out


def _lower_ends(
    boundary: GrownBoundary, polygons: BracketRound, grasps: Sequence[DiscGrasp]
) -> list[CaptureEnd | None]:
    """``min(s, R_O(v*'))`` per grasp whose moves onto the outer polygon's corners are
    clear, else None (module docstring)."""
    assert polygons.outer is not None
    cover = VertexPairCover(polygons.outer.polygon.ring)
    moved = polygons.moved
    nodes = [_gradient_node(cover, *pair) for pair in moved]
    levels = escape_levels(cover, nodes, descending=True)
    tower = boundary.tower
    clear = polygons.marks.clear or []
    out: list[CaptureEnd | None] = []
    for index, grasp in enumerate(grasps):
        if not clear[index]:
            out.append(None)
            continue
        (ax, ay), (bx, by) = grasp.fingers
        (px, py), (qx, qy) = moved[index]
        start = (ax - bx, ay - by)
        least = d2_to_segment(tower, (Fraction(0), Fraction(0)), start, (px - qx, py - qy))
        value, fingers = levels[nodes[index]]
        release = tower(value)
        if (release - least).sign() < 0:
            out.append(CaptureEnd(release, "release", fingers))
        else:
            out.append(CaptureEnd(least, "move", moved[index]))
    return out
