"""Every local minimum of the disc centres' distance, as candidates for convergence (issue 19).

The convergence opening of a squeezing grasp ``g`` is the least level at which ``g``'s
component of ``{(p, q) in F_G x F_G : |p - q| <= c}`` meets another component that existed
below ``c`` (:mod:`exactcap.cages.capture`), and every component holds a local minimum of
``d = |p - q|``. So the bracket of :mod:`exactcap.cages.disc_convergence` needs all of them,
and a list with extra configurations in it is still sound for its lower end (a minimum over
more candidates is smaller). The candidates (``proofs/disc_convergence.py``, A-C):

* the analysis's squeezing grasps, types 1 and 2: strict local minima (``strict``);
* the *closed* type-1 pairs: two reflex corners ``m, n`` with ``n - m`` in the closed cone of
  ``m`` and ``m - n`` in that of ``n``, one of them on a cone's edge (the degenerate pairs
  the strict tests leave out; a rectilinear Z-shaped step has one). Some are minima, some
  are not, and which is not decided here;
* one configuration of each type-3 family (offset edges facing each other): the family is a
  connected set of minima at one opening, so from above that opening every member joins
  the same components, and one stands for all;
* the diagonal (both centres at one point), which the sweeps hold as their root.

Nothing else is a local minimum with the centres apart: a centre in the open free space
moves towards the other; on an arc (or where an arc meets an offset edge) the other centre
lies on the normal line at least ``2r`` away, and the distance falls along the arc (B); on an
offset edge's interior the distance falls along the edge unless the other centre is at the
perpendicular's foot, which is a type-2 configuration, and one whose foot direction lies on
the corner's cone edge has that edge parallel to the offset edge (a type-3 family member) or
is an arc's normal (B again); a foot at the edge's end is a corner pair (C).

Complexity: O(c^2) float-filtered cone tests for ``c`` reflex corners (exact surd tests only
for the pairs the filter keeps), O(1) per grasp and family.
"""

from __future__ import annotations

from dataclasses import dataclass

from exactcap.arithmetic.surds import Surd, SurdPoint
from exactcap.discs.candidates import FeatureFloats, closed_type1_pairs
from exactcap.discs.equilibria import distance2
from exactcap.discs.grasps import DiscAnalysis, DiscGrasp
from exactcap.discs.grown import GrownBoundary, GrownCorner
from exactcap.discs.predicates import cone, strictly_inside, within

__all__ = ["DiscMinimum", "local_minima"]


@dataclass(frozen=True)
class DiscMinimum:
    """A configuration that may be a local minimum of ``d`` on ``F_G x F_G``.

    ``grasp`` is the analysis's grasp when it is one (a strict local minimum); ``label``
    names it for reports: ``"grasp c4, c13"``, ``"family p0, p8"`` (type 3) or ``"corners
    c3, c7"`` (a closed type-1 pair), with the report's feature names.
    """

    fingers: tuple[SurdPoint, SurdPoint]
    distance2: Surd
    label: str
    grasp: DiscGrasp | None = None


def grasp_label(grasp: DiscGrasp) -> str:
    """``"grasp c4, c13"`` (type 1) or ``"grasp c4, p7"`` (type 2)."""
    second = f"c{grasp.second}" if grasp.type == 1 else f"p{grasp.second}"
    return f"grasp c{grasp.first}, {second}"


def local_minima(analysis: DiscAnalysis) -> list[DiscMinimum]:
    """The candidates of the module docstring for ``analysis`` (which must list every
    squeezing grasp and equilibrium: not one narrowed by ``select_grasps``): its squeezing
    grasps first, in order, then the closed type-1 pairs, then one member per type-3
    family. O(c^2) filtered tests."""
    tower = analysis.boundary.tower
    out = [
        DiscMinimum(g.fingers, g.distance2, grasp_label(g), g)
        for g in analysis.grasps
        if g.kind == "squeezing"
    ]
    out += _closed_corner_pairs(analysis.boundary)
    for equilibrium in analysis.others:
        if equilibrium.type == 3:
            family = equilibrium.family
            assert family is not None
            fingers = (family[0][0], family[1][1])  # facing each other, at one end
            (_, i), (_, j) = equilibrium.features
            out.append(DiscMinimum(fingers, tower(distance2(*fingers)), f"family p{i}, p{j}"))
    return out


def _closed_corner_pairs(boundary: GrownBoundary) -> list[DiscMinimum]:
    """Corner pairs passing the closed squeezing cone tests but not the strict ones."""
    corners = [c for c in boundary.corners if c.reflex]
    if boundary.prefilter:
        pairs = closed_type1_pairs(FeatureFloats.of(boundary))
    else:
        pairs = [(i, j) for i in range(len(corners)) for j in range(i + 1, len(corners))]
    out = []
    for i, j in pairs:
        m, n = corners[i], corners[j]
        if _closed_only(boundary, m, n):
            fingers = (m.point, n.point)
            label = f"corners c{m.index}, c{n.index}"
            out.append(DiscMinimum(fingers, boundary.tower(distance2(*fingers)), label))
    return out


def _closed_only(boundary: GrownBoundary, m: GrownCorner, n: GrownCorner) -> bool:
    mn = (n.point[0] - m.point[0], n.point[1] - m.point[1])
    nm = (-mn[0], -mn[1])
    cone_m, cone_n = cone(boundary, m), cone(boundary, n)
    if not (within(cone_m, mn) and within(cone_n, nm)):
        return False
    return not (strictly_inside(cone_m, mn) and strictly_inside(cone_n, nm))
