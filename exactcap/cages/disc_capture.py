"""A certified exact bracket of the capture opening of disc-finger grasps (issue 19).

For disc fingers of radius ``r`` the opening is the distance between the discs' *centres*
(as everywhere in exactcap's disc output), and a centre lives in the closed free space
``F_G = {x : dist(x, P) >= r}``, the plane minus the interior of the grown polygon ``G``
(its outer component: :mod:`exactcap.discs.grown`). The capture opening ``d+(g)`` of a
squeezing grasp ``g = (a, b)`` (two centres on ``G``'s boundary) is, as for point fingers
(:mod:`exactcap.cages.capture`), the least ``c`` such that ``g``'s component of
``{(p, q) in F_G x F_G : |p - q| <= c}`` reaches the diagonal. Whether the discs overlap each
other is not modelled, as in the paper's squeezing analysis.

The bracket (proved in ``proofs/disc_bracket.py``; the polygons come from
:mod:`exactcap.cages.disc_chains`, certified ``I subset G subset O`` after filling):

* **lower** ``= max(|g|, E_I(P))``: ``F_G`` lies in ``F_I``, the free space of the inner
  polygon, so every escape path of ``g`` in ``F_G`` is one in ``F_I`` and ``d+_G(g) >=
  d+_I(g)``. For any piece ``P = T_i x T_j`` of ``F_I``'s cover holding ``g``,
  ``d+_I(g) = max(|g|, E_I(P))`` exactly, where ``E_I(P)`` is the level at which ``P``'s class
  of the exact sweep first holds the diagonal's piece: at a level ``c >= |g|`` the piece's
  sublevel set is convex and holds ``g``, so ``g``'s component is the union over ``P``'s class.
* **upper** ``= max(|g|, |g'|, E_O(P'))`` for a rational configuration ``g' = (a', b')`` on
  the outer polygon's boundary with both segments ``[a, a']`` and ``[b, b']`` checked, exactly,
  to stay in ``F_G``: the straight motion from ``g`` to ``g'`` has opening at most
  ``max(|g|, |g'|)`` (the difference of the fingers moves affinely, its length is convex),
  and from ``g'`` the fingers reach the diagonal inside ``F_O``, a subset of ``F_G``, at
  ``max(|g'|, E_O(P'))``.

No correspondence between the grasp's basin and a local minimum of either approximation is
needed: both bounds are escape levels of the configuration ``g`` itself (or of ``g'``, joined
to it). The approximations may have no minimum near ``g`` at all, or one in another place;
the bounds hold either way. What the approximation error costs is only width.

Refinement: the arcs that the two bottlenecks (the escape links' witnesses) come near get
eight times as many samples around the witness's angle, round after round, until ``upper -
lower <= tolerance * upper`` or a round budget is spent; the width reached is reported. With
the junctions moved by ``r 2^-52`` the bracket cannot shrink below about that.

Cost per round: two sweeps (O(m^2 log m) for ``m`` polygon vertices: ``n`` plus the arc samples)
and O(n) exact surd tests per finger for the segment checks.
"""

from __future__ import annotations

import functools
import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from fractions import Fraction

from exactcap.arithmetic.ordering import sign
from exactcap.arithmetic.surds import SqrtTower, Surd, SurdPoint
from exactcap.cages.capture import FreeSpaceCover
from exactcap.cages.disc_chains import (
    ApproximationError,
    ArcSamples,
    GridPolygon,
    arc_angles,
    build_inner,
    build_outer,
    point_segment_d2,
)
from exactcap.cages.free_space import Triangulation
from exactcap.cages.merge_tree import exact_order, root_finder
from exactcap.cages.release import VertexPairCover
from exactcap.discs.grasps import DiscAnalysis, DiscGrasp
from exactcap.discs.grown import GrownBoundary
from exactcap.errors import InvariantError
from exactcap.geometry.polygon import Point
from exactcap.progress import task

__all__ = [
    "DEFAULT_ROUNDS",
    "DEFAULT_SAMPLES",
    "DEFAULT_TOLERANCE",
    "CaptureEnd",
    "DiscCapture",
    "bracket_result",
    "d2_to_segment",
    "disc_captures",
    "escape_levels",
    "locate",
    "refine_samples",
    "refinement_rounds",
    "segment_clear",
    "squeezing_grasps",
]

DEFAULT_TOLERANCE = Fraction(1, 10**9)
DEFAULT_ROUNDS = 8
DEFAULT_SAMPLES = 256


@dataclass(frozen=True)
class CaptureEnd:
    """One end of a bracket: its exact square (user units) and what attains it.

    ``attained_by`` is ``"grasp"`` (the grasp's own opening ``|g|``), ``"moved grasp"``
    (``|g'|``, upper ends only) or ``"escape"``: the exact sweep's bottleneck on the inner
    (lower) or outer (upper) polygon, with ``fingers`` a finger pair attaining it there.
    Convergence ends (:mod:`exactcap.cages.disc_convergence`) also say what the basin
    ``meets`` there, and may be attained by an ``"equilibrium"``'s own opening (``"moved
    equilibrium"``: its ``|m'|``) or a ``"meeting"`` link; ``near`` is then the bottleneck
    link below the value, where refinement samples (not a finger pair attaining it).
    """

    squared: Surd
    attained_by: str
    fingers: tuple[Point, Point] | None
    meets: str | None = None
    near: tuple[Point, Point] | None = None

    @property
    def value(self) -> Surd:
        """The opening itself, exactly (a square root of :attr:`squared`)."""
        return self.squared.tower.sqrt(self.squared)


@dataclass(frozen=True)
class DiscCapture:
    """The bracket of one grasp's opening: ``lower <= d+ <= upper`` for the capture of a
    squeezing grasp (module docstring), ``lower <= d- <= upper`` for the release of a
    stretching one (:mod:`exactcap.cages.disc_release`).

    ``upper`` is None when no outer bound could be certified (``reason`` says why).
    ``exact`` when both ends are equal; ``converged`` when ``upper - lower <= tolerance *
    upper``; ``rounds`` refinement rounds and ``samples`` arc samples were used.
    """

    grasp: DiscGrasp
    lower: CaptureEnd
    upper: CaptureEnd | None
    exact: bool
    converged: bool
    rounds: int
    samples: int
    reason: str | None = None

    @property
    def width(self) -> Surd | None:
        """``upper - lower``, exactly."""
        return None if self.upper is None else self.upper.value - self.lower.value


def squeezing_grasps(analysis: DiscAnalysis) -> list[DiscGrasp]:
    """The immobilizing squeezing grasps that get a bracket, in the analysis's order."""
    return [g for g in analysis.grasps if g.kind == "squeezing"]


def disc_captures(
    analysis: DiscAnalysis,
    *,
    tolerance: Fraction = DEFAULT_TOLERANCE,
    max_rounds: int = DEFAULT_ROUNDS,
    max_samples: int = DEFAULT_SAMPLES,
) -> list[DiscCapture]:
    """Brackets for :func:`squeezing_grasps` of ``analysis``, refined to ``tolerance``
    (relative), for at most ``max_rounds`` rounds and ``max_samples`` arc samples beyond the
    first round's (each round's sweeps cost O(m^2 log m) in the polygons' size m, so the
    budget bounds the time). See the module docstring."""
    grasps = squeezing_grasps(analysis)
    if not grasps:
        return []
    marks = GraspMarks(analysis.boundary, grasps)
    indices = range(len(grasps))

    def one_round(samples: ArcSamples, round_number: int) -> list[DiscCapture]:
        return capture_results(BracketRound(marks, samples), indices, tolerance, round_number)

    return refinement_rounds(
        analysis.boundary, one_round, "disc capture", tolerance, max_rounds=max_rounds,
        max_samples=max_samples,
    )  # fmt: skip


class GraspMarks:
    """The squeezing grasps whose fingers the outer polygon marks (their corners, and the
    feet of type-2 grasps), and whether each grasp's straight moves onto the marks stay free
    (decided on the first outer polygon built: the marks do not move with the arc samples).
    Kept across refinement rounds."""

    def __init__(self, boundary: GrownBoundary, grasps: Sequence[DiscGrasp]) -> None:
        self.boundary = boundary
        self.grasps = list(grasps)
        self.feet: dict[int, list[tuple[int, SurdPoint]]] = {}
        for index, grasp in enumerate(self.grasps):
            if grasp.type == 2:
                self.feet.setdefault(grasp.second, []).append((index, grasp.fingers[1]))
        self.clear: list[bool] | None = None

    def moved(self, outer: GridPolygon, index: int) -> tuple[Point, Point]:
        """``g'``: the outer polygon's marks of grasp ``index``'s two fingers."""
        grasp = self.grasps[index]
        first = outer.user_point(outer.marks[("corner", grasp.first)])
        key = ("corner", grasp.second) if grasp.type == 1 else ("foot", index)
        return first, outer.user_point(outer.marks[key])

    def check_moves(self, outer: GridPolygon) -> None:
        """Decide :attr:`clear` on ``outer`` (once). O(n) exact tests a finger."""
        if self.clear is None:
            self.clear = [
                all(
                    segment_clear(self.boundary, finger, target)
                    for finger, target in zip(grasp.fingers, self.moved(outer, k), strict=True)
                )
                for k, grasp in enumerate(self.grasps)
            ]


class BracketRound:
    """One refinement round's inner and outer polygons for :class:`GraspMarks`' grasps, and
    what the sweeps need of them, each built on first use: the covers, their links in exact
    order, the pieces holding given finger pairs. Shared by the capture and convergence
    brackets (:mod:`exactcap.cages.disc_convergence`), so a round builds each cover once.

    ``inner`` is None when the inner polygon could not be built (lower ends fall back to
    ``|g|``), ``outer`` None with ``reason`` when the outer one could not."""

    def __init__(self, marks: GraspMarks, samples: ArcSamples) -> None:
        self.marks, self.samples = marks, samples
        self.inner: GridPolygon | None
        self.outer: GridPolygon | None
        self.reason: str | None = None
        try:
            self.inner = build_inner(marks.boundary, samples)
        except ApproximationError:
            self.inner = None
        try:
            self.outer = build_outer(marks.boundary, samples, marks.feet)
        except ApproximationError as error:
            self.outer, self.reason = None, str(error)
        if self.outer is not None:
            marks.check_moves(self.outer)
        self._inner_pieces: dict[int, int] = {}  # by id of the finger pair

    @functools.cached_property
    def inner_cover(self) -> FreeSpaceCover:
        """The inner polygon's free-space cover (requires :attr:`inner`)."""
        assert self.inner is not None
        return FreeSpaceCover(self.inner.polygon.ring)

    @functools.cached_property
    def outer_cover(self) -> FreeSpaceCover:
        """The outer polygon's free-space cover (requires :attr:`outer`)."""
        assert self.outer is not None
        return FreeSpaceCover(self.outer.polygon.ring)

    @functools.cached_property
    def inner_order(self) -> list[int]:
        """The inner cover's links in exact increasing order. O(L log L)."""
        return exact_order(self.inner_cover.link_values)

    @functools.cached_property
    def outer_order(self) -> list[int]:
        """The outer cover's links in exact increasing order. O(L log L)."""
        return exact_order(self.outer_cover.link_values)

    def inner_piece(self, fingers: tuple[SurdPoint, SurdPoint]) -> int:
        """The inner cover's piece holding the finger pair (points of ``F_G``). O(m)."""
        piece = self._inner_pieces.get(id(fingers))
        if piece is None:
            cover = self.inner_cover
            tri, scale = cover.triangulation, cover.ring.frame.scale
            piece = cover.piece(*(locate(tri, scale, finger) for finger in fingers))
            self._inner_pieces[id(fingers)] = piece
        return piece

    @functools.cached_property
    def moved(self) -> list[tuple[Point, Point]]:
        """Every grasp's ``g'`` on the outer polygon (requires :attr:`outer`)."""
        assert self.outer is not None
        return [self.marks.moved(self.outer, k) for k in range(len(self.marks.grasps))]

    @functools.cached_property
    def moved_openings(self) -> list[Surd]:
        """``|g'|^2`` for every grasp's :attr:`moved` (user units, exactly)."""
        tower = self.marks.boundary.tower
        return [tower((px - qx) ** 2 + (py - qy) ** 2) for (px, py), (qx, qy) in self.moved]

    @functools.cached_property
    def outer_pieces(self) -> list[int]:
        """The outer cover's piece holding each grasp's ``g'``. O(m) a grasp."""
        cover = self.outer_cover
        tri, scale = cover.triangulation, cover.ring.frame.scale
        return [cover.piece(locate(tri, scale, p), locate(tri, scale, q)) for p, q in self.moved]


def capture_results(
    bracket_round: BracketRound, indices: Sequence[int], tolerance: Fraction, round_number: int
) -> list[DiscCapture]:
    """The capture brackets of grasps ``indices`` (of the round's marks) on this round's
    polygons (module docstring)."""
    grasps = [bracket_round.marks.grasps[k] for k in indices]
    if bracket_round.inner is not None:
        lowers = _lower_ends(bracket_round, grasps)
    else:  # the lower end falls back to |g|, always a lower bound
        lowers = [CaptureEnd(g.distance2, "grasp", None) for g in grasps]
    uppers = _upper_ends(bracket_round, indices) if bracket_round.outer is not None else None
    results = []
    for k, (grasp, lower) in enumerate(zip(grasps, lowers, strict=True)):
        upper = None if uppers is None else uppers[k]
        why = bracket_round.reason
        if upper is None and why is None:
            why = NO_MOVE
        results.append(
            bracket_result(grasp, lower, upper, tolerance, round_number, bracket_round.samples, why)
        )
    return results


#: Why a bracket end is unknown although the outer polygon was built: a move onto it is not
#: free (the capture brackets' upper ends, the release brackets' lower ones).
NO_MOVE = "a finger's move onto the outer polygon leaves the free space"


def refinement_rounds(
    boundary: GrownBoundary,
    one_round: Callable[[ArcSamples, int], list[DiscCapture]],
    label: str,
    tolerance: Fraction,
    *,
    max_rounds: int,
    max_samples: int,
) -> list[DiscCapture]:
    """Brackets from ``one_round(samples, round_number)``, refined round after round: more
    arc samples near the bottlenecks (:func:`refine_samples`, a quarter of ``max_samples`` a
    round at most, ``max_samples`` in all beyond the first round's) until every bracket is
    narrow enough, nothing near an arc is left to refine, or ``max_rounds`` rounds ran. The
    last round's brackets. Shared by the capture and release brackets."""
    samples = ArcSamples.initial(boundary)
    budget = samples.count + max_samples
    results: list[DiscCapture] = []
    with task(f"{label}: refinement rounds", max_rounds) as advance:
        for round_number in range(1, max_rounds + 1):
            results = one_round(samples, round_number)
            advance(1)
            allowance = min(budget, samples.count + max(max_samples // 4, 1))
            refined = refine_samples(boundary, samples, results, tolerance, allowance)
            if refined is None:
                break
            samples = refined
    return results


def bracket_result(
    grasp: DiscGrasp,
    lower: CaptureEnd,
    upper: CaptureEnd | None,
    tolerance: Fraction,
    rounds: int,
    samples: ArcSamples,
    reason: str | None,
) -> DiscCapture:
    """The bracket from its two ends (``upper`` None: not certified), with whether it is
    exact and whether it is narrower than ``tolerance`` relatively."""
    if upper is None:
        return DiscCapture(grasp, lower, None, False, False, rounds, samples.count, reason)
    if (upper.squared - lower.squared).sign() < 0:
        raise InvariantError("a disc bracket with lower > upper")
    exact = (upper.squared - lower.squared).sign() == 0
    width = upper.value - lower.value
    converged = exact or (width - upper.value * tolerance).sign() <= 0
    return DiscCapture(grasp, lower, upper, exact, converged, rounds, samples.count, None)


# -- the two sweeps ----------------------------------------------------------------------------
def _lower_ends(bracket_round: BracketRound, grasps: Sequence[DiscGrasp]) -> list[CaptureEnd]:
    cover = bracket_round.inner_cover
    pieces = [bracket_round.inner_piece(grasp.fingers) for grasp in grasps]
    levels = escape_levels(cover, pieces, order=bracket_round.inner_order)
    tower = bracket_round.marks.boundary.tower
    out = []
    for grasp, piece in zip(grasps, pieces, strict=True):
        value, fingers = levels[piece]
        if (tower(value) - grasp.distance2).sign() > 0:
            out.append(CaptureEnd(tower(value), "escape", fingers))
        else:
            out.append(CaptureEnd(grasp.distance2, "grasp", None))
    return out


def _upper_ends(bracket_round: BracketRound, indices: Sequence[int]) -> list[CaptureEnd | None]:
    marks = bracket_round.marks
    pieces = [bracket_round.outer_pieces[k] for k in indices]
    levels = escape_levels(bracket_round.outer_cover, pieces, order=bracket_round.outer_order)
    tower, clear = marks.boundary.tower, marks.clear or []
    out: list[CaptureEnd | None] = []
    for index, piece in zip(indices, pieces, strict=True):
        if not clear[index]:
            out.append(None)
            continue
        grasp, moved = marks.grasps[index], bracket_round.moved[index]
        candidates = [
            CaptureEnd(grasp.distance2, "grasp", None),
            CaptureEnd(bracket_round.moved_openings[index], "moved grasp", moved),
        ]
        value, fingers = levels[piece]
        candidates.append(CaptureEnd(tower(value), "escape", fingers))
        best = candidates[0]
        for candidate in candidates[1:]:
            if (candidate.squared - best.squared).sign() > 0:
                best = candidate
        out.append(best)
    return out


def escape_levels(
    cover: FreeSpaceCover | VertexPairCover,
    pieces: Sequence[int],
    descending: bool = False,
    order: Sequence[int] | None = None,
) -> dict[int, tuple[Fraction, tuple[Point, Point] | None]]:
    """For each piece (node), the least level at which its class holds the root's (user
    units, exactly) and the witness of that link: a Kruskal sweep in exact order (``order``,
    the links' exact increasing order if already known). With ``descending`` the greatest
    level, links taken from the top (superlevel sets: the release sweep's vertex-pair
    cover). O(L log L), O(L) given ``order``."""
    ring = cover.ring
    parent = list(range(len(cover.node_values)))

    find = root_finder(parent)

    out: dict[int, tuple[Fraction, tuple[Point, Point] | None]] = {}
    waiting: dict[int, list[int]] = {}
    for piece in set(pieces):
        if piece == cover.root:
            out[piece] = (Fraction(0), None)
        else:
            waiting.setdefault(piece, []).append(piece)
    root = cover.root
    if order is None:
        order = exact_order(cover.link_values)
    for link in reversed(order) if descending else order:
        if not waiting:
            break
        a, b = (find(end) for end in cover.link_ends[link])
        if a == b:
            continue
        top = find(root)
        if top in (a, b):
            other = b if a == top else a
            if other in waiting:
                value = ring.frame.squared_length(Fraction(*cover.link_values[link]))
                ends = cover.link_witness(link)
                fingers = (ring.user_point(*ends[0]), ring.user_point(*ends[1]))
                for piece in waiting.pop(other):
                    out[piece] = (value, fingers)
        parent[b] = a
        moved = waiting.pop(b, None)
        if moved:
            waiting.setdefault(a, []).extend(moved)
    if waiting:
        raise InvariantError("a piece of the free space never reaches the root's class")
    return out


def locate(tri: Triangulation, scale: int, point: SurdPoint | Point) -> int:
    """A triangle of a free-space triangulation (frame coordinates, ``scale`` frame units a
    user unit) holding ``point`` (user units, closed), decided exactly; floats only choose
    the order in which triangles are tried. O(m) exact tests at worst."""
    px, py = point[0] * scale, point[1] * scale
    fx, fy = float(px), float(py)

    def gap(t: int) -> float:
        xs = [tri.xs[v] for v in tri.triangles[t]]
        ys = [tri.ys[v] for v in tri.triangles[t]]
        return max(min(xs) - fx, fx - max(xs), 0.0) + max(min(ys) - fy, fy - max(ys), 0.0)

    for t in sorted(range(len(tri.triangles)), key=gap):
        corners = tri.triangles[t]
        if all(
            sign(
                (tri.xs[w] - tri.xs[u]) * (py - tri.ys[u])
                - (tri.ys[w] - tri.ys[u]) * (px - tri.xs[u])
            )
            >= 0
            for u, w in zip(corners, (*corners[1:], corners[0]), strict=True)
        ):
            return t
    raise InvariantError("a finger is in no free-space triangle")


# -- the segment checks ------------------------------------------------------------------------
def segment_clear(boundary: GrownBoundary, a: SurdPoint, target: Point) -> bool:
    """Whether the segment from ``a`` (a point of the grown boundary, so at distance ``>= r``
    from the polygon) to the rational ``target`` stays at distance ``>= r`` from every edge,
    exactly.

    When ``|a - target| < r`` a segment with both ends at distance ``>= r`` from an edge cannot
    cross it (at a crossing it would need ``r`` on each side), so its distance to the edge is
    the least of the four end-to-segment distances. Edges farther than ``r + |a - target|``
    from ``target`` are skipped (rational tests). O(n) exact tests.
    """
    tower = boundary.tower
    r = boundary.radius
    reach = sum(_upper_abs(a[k] - target[k]) for k in (0, 1))
    if reach >= r:
        return False
    points = boundary.polygon.ring.points
    n = len(points)
    for k in range(n):
        u, w = points[k], points[(k + 1) % n]
        d2 = point_segment_d2(target, u, w)
        if d2 >= (r + reach) ** 2:
            continue
        if d2 < r * r:
            return False
        for v in (u, w):
            if (d2_to_segment(tower, v, a, target) - r * r).sign() < 0:
                return False
    return True


def _upper_abs(value: Surd) -> Fraction:
    low, high = value.enclosure(64)
    return max(abs(low), abs(high))


def d2_to_segment(tower: SqrtTower, v: Point, a: SurdPoint, b: Point) -> Surd:
    """Squared distance from the rational ``v`` to the segment from the surd ``a`` to ``b``."""
    dx, dy = b[0] - a[0], b[1] - a[1]
    px, py = v[0] - a[0], v[1] - a[1]
    t = px * dx + py * dy
    length2 = dx * dx + dy * dy
    if t.sign() <= 0:
        return px * px + py * py
    if (t - length2).sign() >= 0:
        qx, qy = v[0] - b[0], v[1] - b[1]
        return tower(qx * qx + qy * qy)
    cross = dx * py - dy * px
    return cross * cross / length2


# -- refinement ----------------------------------------------------------------------------------
def refine_samples(
    boundary: GrownBoundary,
    samples: ArcSamples,
    results: Sequence[DiscCapture],
    tolerance: Fraction,
    budget: int,
) -> ArcSamples | None:
    """More samples near the bottlenecks of the brackets that are not narrow enough, never
    more than ``budget`` in all; None when every bracket is narrow enough, no unconverged
    bottleneck is near an arc, or ``budget`` samples are in use.

    A chord or tangent chain ``delta`` radians apart is within about ``r delta^2 / 8`` of its
    arc, so samples near a bottleneck are not spaced closer than an error of a quarter of the
    tolerance needs. The widest brackets go first; one interval per arc and bottleneck
    (floats choose where to sample; they decide nothing about the bounds)."""
    r = boundary.radius
    targets: list[tuple[float, Point, float]] = []
    for result in results:
        if result.converged:
            continue
        scale = float(result.upper.value if result.upper is not None else result.lower.value)
        spacing = math.sqrt(2 * float(tolerance) * scale / float(r))
        width = float(result.width) / scale if result.width is not None else math.inf
        for end in (result.lower, result.upper):
            for pair in () if end is None else (end.fingers, end.near):
                if pair is not None:
                    targets.extend((-width, point, spacing) for point in pair)
    targets.sort(key=lambda item: item[0])
    refined = samples
    for _, point, spacing in targets:
        if refined.count >= budget:
            break
        for index, piece in enumerate(boundary.pieces):
            if piece.kind != "arc" or refined.count >= budget:
                continue
            assert piece.centre is not None
            dx, dy = point[0] - piece.centre[0], point[1] - piece.centre[1]
            if not r * r / 4 <= dx * dx + dy * dy <= 4 * r * r:
                continue
            start, stop = arc_angles(boundary, index)
            angle = math.atan2(float(dy), float(dx))
            while angle < start - math.pi:
                angle += 2 * math.pi
            position = (angle - start) / (stop - start)
            if -0.25 <= position <= 1.25:
                clamped = min(max(position, 0.0), 1.0)
                limit = budget - refined.count
                refined = refined.refined(index, clamped, spacing, stop - start, limit)
    return None if refined.positions == samples.positions else refined
