"""Immobilizing grasps of disc fingers of radius r > 0 and their capturing intervals, exactly.

A disc finger of radius ``r`` touching the polygon is a point finger (its centre) touching
the grown boundary (:mod:`exactcap.discs.grown`). The grown boundary's reflex corners play the
part of the concave vertices of the point-finger case, whatever their origin (an offset
vertex, an arc meeting an offset edge, two arcs meeting), and its offset edges the part of
the edges. So, on the grown boundary, exactly as in :mod:`exactcap.grasps.equilibrium`:

- type 1, corners m and n: ``n - m`` strictly inside cone(m) and ``m - n`` strictly inside
  cone(n), where a corner's cone is spanned by the inward normals of its two pieces there
  (an arc's inward normal points to its centre). Squeezing; the mirror conditions give the
  stretching type 1. Immobilizing: first-order, the normals alone decide.
- type 2, corner m and offset edge e (not incident to m): the foot of the perpendicular from
  m strictly inside e, m on e's inner side, and the foot direction strictly inside cone(m).
  Immobilizing: m is held by its corner; along the straight piece the distance to m has a
  strict minimum at the foot.

Capturing interval (paper IV-B) when both pieces at each corner finger are straight: the
same ``D*`` formula with the grown pieces' far ends as ``m1, m2, n1, n2`` (and the offset
edge's line for type 2). When a piece at a corner finger is an arc the paper's argument does
not apply as written, and the grasp is reported with ``interval = None`` (not covered):
exactcap never reports an interval it has not proven safe. Types 3-6 (not immobilizing) are
enumerated too, squeezing only, by :mod:`exactcap.discs.equilibria`; the cone and side tests
are :mod:`exactcap.discs.predicates`.

Complexity: O(c^2 + c p) candidate pairs for c reflex corners and p pieces, each a constant
number of exact surd signs (mostly decided by the interval filter); with a boundary built
with ``prefilter`` only the pairs :mod:`exactcap.discs.candidates` keeps are tested, and a
corner pair whose type-1 cone tests it proves is not tested again.
"""

from __future__ import annotations

import dataclasses
import functools
import math
from collections.abc import Callable
from dataclasses import dataclass, field
from fractions import Fraction
from typing import Literal, NamedTuple

from exactcap.arithmetic.surds import SqrtTower, Surd, SurdPoint
from exactcap.discs.candidates import FeatureFloats, type1_pairs, type2_pairs
from exactcap.discs.dstar_filter import Candidate, Least, PointDoubles, least_candidates
from exactcap.discs.equilibria import DiscEquilibrium, distance2, other_equilibria, stepping
from exactcap.discs.grown import GrownBoundary, GrownCorner, grow
from exactcap.discs.predicates import Direction, cone, cross, dot, sign, strictly_inside, type1_kind
from exactcap.errors import InvariantError
from exactcap.geometry.polygon import Polygon

__all__ = [
    "DiscAnalysis",
    "DiscEquilibrium",
    "DiscGrasp",
    "DiscInterval",
    "IntervalEnds",
    "analyse_disc",
    "analyse_grown",
    "select_grasps",
]


class IntervalEnds(NamedTuple):
    """The exact ends of a disc grasp's interval, and the IV-B candidate attaining ``D*``."""

    lo2: Surd
    hi2: Surd
    lo: Surd
    hi: Surd
    attained_by: str


@dataclass(frozen=True, eq=False)
class DiscInterval:
    """``[lo, hi] = [sqrt(lo2), sqrt(hi2)]``, proven by IV-B; ``attained_by`` names the D* end.

    The values are built by ``build`` on first access and kept: ``D*^2`` is the least of
    the IV-B candidates in square-root arithmetic, which costs more than finding the grasp,
    so an analysis computes only the intervals its reader looks at; its ranking needs only
    ``width_bounds``, certified doubles around the width (exact comparisons only where those
    overlap). ``lo2`` is the grasp's own ``|mn|^2``.
    """

    build: Callable[[], IntervalEnds] = field(repr=False)
    width_bounds: tuple[float, float] = (-math.inf, math.inf)

    @classmethod
    def of(cls, ends: IntervalEnds) -> DiscInterval:
        """An interval whose ends are known."""
        return cls(functools.partial(IntervalEnds, *ends))

    @functools.cached_property
    def ends(self) -> IntervalEnds:
        """The exact ends, built on first access and kept."""
        return self.build()

    @property
    def lo2(self) -> Surd:
        """``|mn|^2``."""
        return self.ends.lo2

    @property
    def hi2(self) -> Surd:
        """``D*^2``."""
        return self.ends.hi2

    @property
    def lo(self) -> Surd:
        """``|mn|``."""
        return self.ends.lo

    @property
    def hi(self) -> Surd:
        """``D*``."""
        return self.ends.hi

    @property
    def attained_by(self) -> str:
        """The IV-B candidate attaining ``D*`` (the first least one)."""
        return self.ends.attained_by

    @functools.cached_property
    def width(self) -> Surd:
        """``hi - lo``, exactly (built on first access and kept: the ranking compares it)."""
        return self.hi - self.lo


@dataclass(frozen=True)
class DiscGrasp:
    """A type-1 (corner, corner) or type-2 (corner, offset edge) grasp of two disc fingers.

    ``first`` is a corner index of the grown boundary; ``second`` a corner index (type 1)
    or a piece index (type 2). ``fingers`` are the finger centres. ``interval`` is None for
    stretching grasps and when an arc meets a corner finger (IV-B does not cover it).
    ``interval_failure`` says why a covered grasp has none: only a float run's rounding.
    """

    type: int
    kind: Literal["squeezing", "stretching"]
    first: int
    second: int
    fingers: tuple[SurdPoint, SurdPoint]
    interval: DiscInterval | None
    covered: bool
    interval_failure: str | None = None

    @functools.cached_property
    def distance2(self) -> Surd:
        """``|mn|^2``, the squared distance of the finger centres (built on first access)."""
        return distance2(*self.fingers)


@dataclass(frozen=True)
class DiscAnalysis:
    """Disc-finger grasps: immobilizing ones (widest covered interval first), then the rest."""

    boundary: GrownBoundary
    grasps: tuple[DiscGrasp, ...]
    others: tuple[DiscEquilibrium, ...] = ()

    @property
    def radius(self) -> Fraction:
        """The finger radius."""
        return self.boundary.radius


def select_grasps(
    analysis: DiscAnalysis,
    types: frozenset[int] | None = None,
    immobilizing: bool = False,
    top: int | None = None,
) -> DiscAnalysis:
    """The grasps to list: of the given types, only the immobilizing ones, the first
    ``top`` (immobilizing ones first, as the analysis orders them). O(g)."""
    grasps = [g for g in analysis.grasps if types is None or g.type in types]
    others = (
        [] if immobilizing else [g for g in analysis.others if types is None or g.type in types]
    )
    if top is not None:
        others = others[: max(0, top - len(grasps))]
        grasps = grasps[:top]
    return dataclasses.replace(analysis, grasps=tuple(grasps), others=tuple(others))


def analyse_disc(
    polygon: Polygon,
    radius: object,
    *,
    include_stretching: bool = True,
    tower: SqrtTower | None = None,
) -> DiscAnalysis:
    """Grasps of two disc fingers of radius ``radius > 0`` (an exact rational) on ``polygon``.

    Squeezing grasps of types 1 and 2, then (if ``include_stretching``) stretching type 1.
    Covered squeezing grasps come first, by decreasing exact width ``hi - lo``; the rest
    follow in boundary order. ``tower`` as in :func:`exactcap.discs.grown.grow`.
    """
    return analyse_grown(grow(polygon, radius, tower), include_stretching=include_stretching)


def analyse_grown(boundary: GrownBoundary, *, include_stretching: bool = True) -> DiscAnalysis:
    """The grasps of :func:`analyse_disc` on a grown boundary built in any arithmetic context.

    Each candidate's signs are taken inside ``boundary.tower.scope(...)`` named by the
    candidate's features, so the checker can attribute float decisions to grasps.
    """
    tower = boundary.tower
    corners = [c for c in boundary.corners if c.reflex]
    floats = FeatureFloats.of(boundary) if boundary.prefilter else None
    doubles = PointDoubles() if boundary.prefilter else None
    count = len(boundary.pieces)
    found: list[_Found] = []
    if floats is not None:
        corner_pairs, sure_kinds = type1_pairs(floats, include_stretching)
    else:
        corner_pairs = [(i, j) for i in range(len(corners)) for j in range(i + 1, len(corners))]
        sure_kinds = [None] * len(corner_pairs)
    for (i, j), sure in zip(stepping("disc grasps: corner pairs", corner_pairs), sure_kinds,
                            strict=True):  # fmt: skip
        m, n = corners[i], corners[j]
        scope = ("type 1", boundary.corner_key(m), boundary.corner_key(n))
        with tower.scope(*scope):
            kind = sure or type1_kind(boundary, m, n)
            if kind == "squeezing" or (kind == "stretching" and include_stretching):
                found.append(_type1(boundary, m, n, kind, scope))
    if floats is not None:
        edge_pairs = type2_pairs(floats)
    else:
        edge_pairs = [(i, k) for i in range(len(corners)) for k in range(count)]
    for i, index in stepping("disc grasps: corner-edge pairs", edge_pairs):
        m = corners[i]
        if boundary.pieces[index].kind != "edge" or index in (m.index, (m.index - 1) % count):
            continue
        scope = ("type 2", boundary.corner_key(m), boundary.piece_key(index))
        with tower.scope(*scope):
            foot = _type2_foot(boundary, m, index)
            if foot is not None:
                found.append(_type2(boundary, m, index, foot, scope))
    grasps = _grasps(found, tower, doubles)
    covered = [g for g in grasps if g.interval is not None]
    with tower.scope("ranking"):
        covered = _widest_first(covered, boundary.prefilter)
    rest = [g for g in grasps if g.interval is None]
    return DiscAnalysis(boundary, tuple(covered + rest), tuple(other_equilibria(boundary, floats)))


def _type2_foot(boundary: GrownBoundary, m: GrownCorner, index: int) -> SurdPoint | None:
    piece = boundary.pieces[index]
    assert piece.direction is not None
    d = piece.direction
    a = piece.start
    am = (m.point[0] - a[0], m.point[1] - a[1])
    if sign(cross(d, am)) <= 0:  # m must be on the inner side
        return None
    t = dot(am, d)
    extent = dot((piece.end[0] - a[0], piece.end[1] - a[1]), d)
    if sign(t) <= 0 or sign(t - extent) >= 0:
        return None
    outward = (d[1], -d[0])  # from m towards the foot
    if not strictly_inside(cone(boundary, m), outward):
        return None
    length2 = d[0] * d[0] + d[1] * d[1]
    return (a[0] + t * d[0] / length2, a[1] + t * d[1] / length2)


# -- constructions ----------------------------------------------------------------------------
def _ray_distance2(point: SurdPoint, origin: SurdPoint, u: Direction) -> Surd:
    offset = (point[0] - origin[0], point[1] - origin[1])
    if sign(dot(offset, u)) <= 0:
        return offset[0] * offset[0] + offset[1] * offset[1]
    across = cross(u, offset)
    return across * across / dot(u, u)  # type: ignore[return-value]


def _line_distance2(point: SurdPoint, origin: SurdPoint, u: Direction) -> Surd:
    across = cross(u, (point[0] - origin[0], point[1] - origin[1]))
    return across * across / dot(u, u)  # type: ignore[return-value]


def _straight_corner(boundary: GrownBoundary, corner: GrownCorner) -> bool:
    pieces = boundary.pieces
    return pieces[corner.index - 1].kind == "edge" and pieces[corner.index].kind == "edge"


def _rays(boundary: GrownBoundary, corner: GrownCorner) -> list[tuple[str, SurdPoint, Direction]]:
    """The far ends of a straight corner's pieces and the rays from the corner through them."""
    pieces = boundary.pieces
    incoming, outgoing = pieces[corner.index - 1], pieces[corner.index]
    assert incoming.direction is not None and outgoing.direction is not None
    back = (-incoming.direction[0], -incoming.direction[1])
    return [
        (boundary.describe_piece(corner.index - 1), incoming.start, back),
        (boundary.describe_piece(corner.index), outgoing.end, outgoing.direction),
    ]


@dataclass(frozen=True)
class _Found:
    """A type-1 or type-2 grasp found, with its IV-B candidates (``covered``) not yet reduced
    to ``D*``: the candidates of all grasps are filtered together."""

    type: int
    kind: str
    first: int
    second: int
    fingers: tuple[SurdPoint, SurdPoint]
    covered: bool
    candidates: list[tuple[Candidate, str]]
    scope: tuple[object, ...]  # the candidate's decision scope, kept for its interval's signs

    def grasp(self, tower: SqrtTower, least: Least | None) -> DiscGrasp:
        """The grasp, its interval the least of the candidates ``least`` keeps (all if None).

        With ``least`` (an exact, prefiltered analysis) the interval is built on first
        access; without, at once, and in a float context an interval whose rounding breaks
        ``D* > |mn|`` is left out and the failure recorded on the grasp; exactly, it is an
        :class:`InvariantError`."""
        interval, failure = None, None
        if self.covered and least is not None:
            candidates = [c for c, kept in zip(self.candidates, least.kept, strict=True) if kept]
            build = functools.partial(_ends, self.fingers, candidates, tower)
            interval = DiscInterval(build, least.width_bounds)
        elif self.covered:
            with tower.scope(*self.scope):
                try:
                    interval = DiscInterval.of(_ends(self.fingers, self.candidates, tower))
                except InvariantError as error:
                    if isinstance(tower, SqrtTower):
                        raise  # exactly, D* > |mn| always holds: a bug
                    failure = str(error)  # the float twin's own rounding: its finding
        return DiscGrasp(
            self.type, self.kind, self.first, self.second, self.fingers, interval,  # type: ignore[arg-type]
            self.covered, failure,
        )  # fmt: skip


def _grasps(found: list[_Found], tower: SqrtTower, doubles: PointDoubles | None) -> list[DiscGrasp]:
    """The grasps of ``found``, the IV-B candidates filtered by ``doubles`` in one pass."""
    if doubles is None:
        return [f.grasp(tower, None) for f in found]
    covered = [f for f in found if f.covered]
    groups = [[c for c, _ in f.candidates] for f in covered]
    least = iter(least_candidates(groups, [f.fingers for f in covered], doubles))
    return [f.grasp(tower, next(least) if f.covered else None) for f in found]


def _ends(
    fingers: tuple[SurdPoint, SurdPoint],
    candidates: list[tuple[Candidate, str]],
    tower: SqrtTower,
) -> IntervalEnds:
    """``|mn|^2``; ``D*^2`` the least candidate, attained by the first least one; their
    square roots."""
    lo2 = distance2(*fingers)
    values = [(_candidatedistance2(c), label) for c, label in candidates]
    hi2, attained = values[0]
    for value, label in values[1:]:
        hi2, kept = hi2.minimum(value)  # ties need no decision: both give the same D*
        if not kept:
            attained = label
    if hi2 <= lo2:
        raise InvariantError("D* <= |mn| for a grasp of the grown boundary")
    return IntervalEnds(lo2, hi2, tower.sqrt(lo2), tower.sqrt(hi2), attained)


def _candidatedistance2(candidate: Candidate) -> Surd:
    kind, point, origin, u = candidate
    if kind == "ray":
        return _ray_distance2(point, origin, u)
    return _line_distance2(point, origin, u)


def _type1(
    boundary: GrownBoundary, m: GrownCorner, n: GrownCorner, kind: str, scope: tuple[object, ...]
) -> _Found:
    covered = (
        kind == "squeezing" and _straight_corner(boundary, m) and _straight_corner(boundary, n)
    )
    candidates: list[tuple[Candidate, str]] = []
    if covered:
        for here, there in ((m, n), (n, m)):
            rays = _rays(boundary, there)
            for label, end, _ in _rays(boundary, here):
                for _, _, u in rays:
                    candidates.append((("ray", end, there.point, u), f"end of {label}"))
    fingers = (m.point, n.point)
    return _Found(1, kind, m.index, n.index, fingers, covered, candidates, scope)


def _type2(
    boundary: GrownBoundary, m: GrownCorner, index: int, foot: SurdPoint, scope: tuple[object, ...]
) -> _Found:
    piece = boundary.pieces[index]
    assert piece.direction is not None
    covered = _straight_corner(boundary, m)
    candidates: list[tuple[Candidate, str]] = []
    if covered:
        label = boundary.describe_piece(index)
        candidates = [
            (("ray", end, m.point, u), f"end of {label}")
            for end in (piece.start, piece.end)
            for _, _, u in _rays(boundary, m)
        ]
        candidates += [
            (("line", end, piece.start, piece.direction), f"end of {own}")
            for own, end, _ in _rays(boundary, m)
        ]
    fingers = (m.point, foot)
    return _Found(2, "squeezing", m.index, index, fingers, covered, candidates, scope)


def _widest_first(covered: list[DiscGrasp], prefilter: bool) -> list[DiscGrasp]:
    """``covered`` by decreasing exact width, stably. O(g log g) comparisons.

    With ``prefilter``, two widths whose certified float bounds are apart are ordered by
    them; the rest by the exact sign of their difference, as without."""
    intervals = [g.interval for g in covered if g.interval is not None]

    def wider_first(i: int, j: int) -> int:
        if prefilter:
            if intervals[i].width_bounds[0] > intervals[j].width_bounds[1]:
                return -1
            if intervals[j].width_bounds[0] > intervals[i].width_bounds[1]:
                return 1
        return (intervals[j].width - intervals[i].width).sign()

    order = sorted(range(len(covered)), key=functools.cmp_to_key(wider_first))
    return [covered[k] for k in order]
