"""Disc-finger claims (``radius > 0``): checked against the exact disc analysis, with witnesses.

A disc finger of radius ``r`` is a point finger (its centre) on the grown boundary
(:mod:`exactcap.discs.grown`). A claim names two concave vertices (``{"vertex": i}``: the
finger centre at the *offset vertex* of ``i``, where its two edges' offsets meet) or gives
finger centres, matched to the grown boundary's reflex corners within the tolerance (the
point-finger policy: one corner within ``tol``, else the claim fails).

The verdict is the exact disc analysis' (:func:`exactcap.discs.grasps.analyse_disc`): the
claim holds when it is a type-1 grasp of the claimed kind there and, for an opening, that
opening lies in the proven interval. A grasp whose interval IV-B does not cover (an arc at a
finger's corner) fails with the reason "not covered" when an opening is asked.

Witnesses (certificate format 2) are written for type-1 claims at two offset vertices, and
type-2 claims at an offset vertex and an edge's offset (``[{"vertex": m}, {"edge": j}]``, by
features only), whose grown pieces are whole offset edges: each ends at its far vertex's
offset vertex (concave) or at the start of its arc (convex). Claims outside that scope fail
with a reason saying so: the verifier re-checks only what it can recompute. Exact values
are lists of terms ``[coefficient, [radicands]]`` (``coefficient * prod sqrt(radicand)``):

* ``corners``: the two offset vertices; ``ends``: per corner, the far ends of its pieces
  along the user's edges ``i - 1`` and ``i``;
* ``tests``: the cone tests of ``certify.py`` with the corners' direction (``c`` rational,
  ``x1``, ``x2`` surds);
* ``interval`` (squeezing): ``lo2 = |c_m c_k|^2``; ``candidates``: for ``(here, there)`` in
  ``(m, k), (k, m)``, each far end of ``here`` against the rays at ``there``'s corner along
  ``-d_{there-1}`` and ``d_there``; ``hi2`` their least, ``attained_by`` its first index;
* type 2: ``ends`` also holds the edge's piece, ``tests`` are ``t``, ``extent``, ``side``
  and ``cone`` (:func:`_type2_witnesses`), the candidates the piece's ends against the
  corner's rays, then the corner's far ends against the piece's line.

Cost: one disc analysis per radius (``O(n^2)`` pieces, cached), then O(n) per claim.
"""

from __future__ import annotations

from collections.abc import Sequence
from fractions import Fraction
from typing import Any

from exactcap.arithmetic.rationals import format_rational
from exactcap.arithmetic.surds import Surd
from exactcap.discs.grasps import DiscAnalysis, analyse_disc
from exactcap.discs.grown import GrownCorner
from exactcap.errors import InvariantError
from exactcap.geometry.polygon import Orientation, Polygon

__all__ = ["DiscClaims", "surd_terms"]

Value = Surd | Fraction
Point = tuple[Value, Value]


def surd_terms(value: Value) -> list[list[Any]]:
    """An exact value as ``[coefficient, [radicands]]`` terms (integer radicands), sorted."""
    if isinstance(value, Fraction):
        return [[format_rational(value), []]] if value else []
    tower, out = value.tower, []
    for monomial, coefficient in sorted(value.terms.items()):
        radicands = []
        for symbol in monomial:
            radicand = tower.radicand(symbol).rational_value()
            if radicand is None or radicand.denominator != 1:
                raise ValueError("a nested square root")
            radicands.append(int(radicand))
        c = Fraction(int(coefficient.numerator), int(coefficient.denominator))
        out.append([format_rational(c), radicands])
    return out


class DiscClaims:
    """Disc claims on one polygon: analyses cached per radius."""

    def __init__(self, polygon: Polygon) -> None:
        self.polygon = polygon
        self.v = list(polygon.vertices)
        self.n = len(self.v)
        self.s = 1 if polygon.orientation is Orientation.COUNTERCLOCKWISE else -1
        self._analyses: dict[Fraction, DiscAnalysis] = {}

    def analysis(self, r: Fraction) -> DiscAnalysis:
        if r not in self._analyses:
            self._analyses[r] = analyse_disc(self.polygon, r)
        return self._analyses[r]

    def entry(self, claim: dict[str, Any], tol2: Fraction) -> tuple[dict[str, Any], list[str]]:
        """The claim's certificate fields (features, matches, witnesses) and failures."""
        analysis = self.analysis(claim["radius"])
        boundary = analysis.boundary
        reflex = [c for c in boundary.corners if c.reflex]
        fields: dict[str, Any] = {}
        corners: list[GrownCorner] = []
        edge = None
        if claim.get("features") is not None:
            by_vertex = {boundary.corner_vertex(c): c for c in reflex}
            features = sorted(claim["features"], key=lambda f: f[0] != "vertex")
            if [kind for kind, _ in features] == ["vertex", "edge"]:
                edge = features.pop()[1]
            for kind, index in features:
                if kind != "vertex" or index not in by_vertex:
                    return fields, [
                        f"{kind} {index} names no offset vertex of the grown boundary: disc "
                        "claims by features name two concave vertices, or one and an edge"
                    ]
                corners.append(by_vertex[index])
        else:
            matches: list[dict[str, Any]] = []
            for finger, given in zip(claim["fingers"], claim["fingers_given"], strict=True):
                near = [(c, _gap2(c.point, finger)) for c in reflex]
                near = [(c, d2) for c, d2 in near if d2 <= tol2]
                if len(near) != 1:
                    why = (
                        "ambiguous" if near else "no corner of the grown boundary within tolerance"
                    )
                    return {"matches": matches}, [f"finger {given} matches nothing: {why}"]
                corner, d2 = near[0]
                record: dict[str, Any] = {"finger": [format_rational(c) for c in finger]}
                vertex = boundary.corner_vertex(corner)
                if vertex is not None:
                    record["vertex"] = vertex
                else:
                    record["corner"] = boundary.describe_corner(corner)
                matches.append({**record, "d2": surd_terms(d2)})
                corners.append(corner)
            fields["matches"] = matches
        return self._judge(analysis, claim, corners, fields, edge)

    def _judge(
        self,
        analysis: DiscAnalysis,
        claim: dict[str, Any],
        corners: Sequence[GrownCorner],
        fields: dict[str, Any],
        edge: int | None = None,
    ) -> tuple[dict[str, Any], list[str]]:
        boundary = analysis.boundary
        if edge is None:
            first, second = (c.index for c in corners)
            found, seconds = 1, {second}
        else:
            first, found, second = corners[0].index, 2, -1
            seconds = {i for i in range(len(boundary.pieces)) if _offset_of(analysis, i) == edge}
        matching = [g for g in analysis.grasps if g.type == found and g.kind == claim["kind"]]
        grasp = next(
            (g for g in matching if _same_place(g.first, g.second, first, second, seconds)), None
        )
        failures = []
        if first == second:
            failures.append("the two fingers are at the same corner")
        elif grasp is None:
            failures.append(
                f"not a {claim['kind']} type-{found} grasp of the grown boundary (radius "
                f"{format_rational(claim['radius'])}) at these features"
            )
        elif claim["type"] != found:
            failures.append(f"a type-{found} grasp, not type {claim['type']}")
        elif claim.get("opening") is not None and grasp.interval is None:
            failures.append(
                "the opening is not covered: an arc meets a finger's corner, where the paper's "
                "interval (IV-B) does not apply ('not covered')"
            )
        elif claim.get("opening") is not None:
            assert grasp.interval is not None
            lo, hi = claim["opening"]
            if not 0 <= lo <= hi:
                failures.append("the opening range is not 0 <= lo <= hi")
            elif lo * lo < grasp.interval.lo2:
                failures.append(f"the opening starts below |mn| = {grasp.interval.lo}")
            elif hi * hi > grasp.interval.hi2:
                failures.append(f"the opening ends beyond D* = {grasp.interval.hi}")
        vertices = [analysis.boundary.corner_vertex(c) for c in corners]
        if None in vertices or first == second:
            if not failures:
                failures.append(
                    "disc-finger certificates cover grasps at two offset vertices only: "
                    + " and ".join(analysis.boundary.describe_corner(c) for c in corners)
                )
            return fields, failures
        fields["features"] = [{"vertex": v} for v in vertices]
        if edge is not None:
            fields["features"].append({"edge": edge})
        witnesses = _witnesses(
            self, analysis, claim, corners, [v for v in vertices if v is not None], edge
        )
        if witnesses is None:
            if not failures:
                failures.append(
                    "a grown piece at these corners is cut by another part of the grown "
                    "boundary: not certified yet"
                )
            return fields, failures
        if grasp is not None and grasp.interval is not None and "interval" in witnesses:
            lo2, hi2 = witnesses.pop("_values")
            if (lo2 - grasp.interval.lo2).sign() or (hi2 - grasp.interval.hi2).sign():
                raise InvariantError("the disc certificate's interval differs from the analysis")
        witnesses.pop("_values", None)
        if claim.get("opening") is not None:
            witnesses["opening"] = [format_rational(x) for x in claim["opening"]]
        fields["witnesses"] = witnesses
        return fields, failures

    def d(self, j: int) -> tuple[Fraction, Fraction]:
        """Edge ``j``'s direction in the user's list."""
        a, b = self.v[j % self.n], self.v[(j + 1) % self.n]
        return (b[0] - a[0], b[1] - a[1])

    def nu(self, j: int) -> tuple[Fraction, Fraction]:
        """Edge ``j``'s inward normal."""
        dx, dy = self.d(j)
        return (-self.s * dy, self.s * dx)

    def concave(self, i: int) -> bool:
        """Whether vertex ``i`` is concave."""
        a, b = self.d(i - 1), self.d(i)
        return self.s * (a[0] * b[1] - a[1] * b[0]) < 0


def _witnesses(
    frame: DiscClaims,
    analysis: DiscAnalysis,
    claim: dict[str, Any],
    corners: Sequence[GrownCorner],
    vertices: Sequence[int],
    edge: int | None = None,
) -> dict[str, Any] | None:
    """The witnesses of a claim at two offset vertices, or one and an edge's offset (module
    docstring), or None when a grown piece there is not a whole offset edge."""
    boundary = analysis.boundary
    tower = boundary.tower
    r = claim["radius"]
    by_vertex = {boundary.corner_vertex(c): c.point for c in boundary.corners if c.reflex}

    def far_end(j: int, at: int) -> Point | None:
        at %= frame.n
        if frame.concave(at):
            return by_vertex.get(at)
        d = frame.d(j)
        scale = tower.sqrt(d[0] * d[0] + d[1] * d[1]) * r / (d[0] * d[0] + d[1] * d[1])
        nu = (-frame.s * d[1], frame.s * d[0])
        return (frame.v[at][0] - scale * nu[0], frame.v[at][1] - scale * nu[1])

    ends: list[list[Point]] = []
    for corner, i in zip(corners, vertices, strict=True):
        before, after = far_end(i - 1, i - 1), far_end(i, i + 1)
        pieces = boundary.pieces
        incoming, outgoing = pieces[corner.index - 1], pieces[corner.index]
        if before is None or after is None or "arc" in (incoming.kind, outgoing.kind):
            return None
        actual = [(incoming.start, outgoing.end), (outgoing.end, incoming.start)]
        if not any(_equal(before, x) and _equal(after, y) for x, y in actual):
            return None
        ends.append([before, after])
    if edge is not None:
        start, stop = far_end(edge, edge), far_end(edge, edge + 1)
        own = [i for i in range(len(boundary.pieces)) if _offset_of(analysis, i) == edge]
        if start is None or stop is None or len(own) != 1:
            return None
        piece = boundary.pieces[own[0]]
        actual = [(piece.start, piece.end), (piece.end, piece.start)]
        if not any(_equal(start, x) and _equal(stop, y) for x, y in actual):
            return None
        return _type2_witnesses(
            frame, claim, corners[0].point, ends, vertices[0], edge, (start, stop)
        )
    points = [c.point for c in corners]
    vector = (points[1][0] - points[0][0], points[1][1] - points[0][1])
    minus = (-vector[0], -vector[1])
    squeezing = claim["kind"] == "squeezing"
    at_first, at_second = (vector, minus) if squeezing else (minus, vector)
    tests = {
        "cone_first": _cone(frame, vertices[0], at_first),
        "cone_second": _cone(frame, vertices[1], at_second),
    }
    witnesses: dict[str, Any] = {
        "type": 1,
        "corners": [[surd_terms(x), surd_terms(y)] for x, y in points],
        "ends": [[[surd_terms(x), surd_terms(y)] for x, y in pair] for pair in ends],
        "tests": tests,
    }
    if squeezing and tests["cone_first"]["inside"] and tests["cone_second"]["inside"]:
        candidates: list[Value] = []
        for here, there in ((0, 1), (1, 0)):
            i = vertices[there]
            back, ahead = frame.d(i - 1), frame.d(i)
            for end in ends[here]:
                for u in ((-back[0], -back[1]), ahead):
                    off = (end[0] - points[there][0], end[1] - points[there][1])
                    along = off[0] * u[0] + off[1] * u[1]
                    if along <= 0:
                        candidates.append(off[0] * off[0] + off[1] * off[1])
                    else:
                        cross = u[0] * off[1] - u[1] * off[0]
                        candidates.append(cross * cross / (u[0] * u[0] + u[1] * u[1]))
        lo2 = vector[0] * vector[0] + vector[1] * vector[1]
        _interval(witnesses, lo2, candidates)
    return witnesses


def _same_place(a: int, b: int, first: int, second: int, seconds: set[int]) -> bool:
    """Whether a grasp at grown features ``a, b`` is the claim's: the two corners in either
    order (type 1, ``seconds = {second}``), or the corner and a piece of the edge (type 2)."""
    return {a, b} == {first, second} or (a == first and b in seconds and second < 0)


def _offset_of(analysis: DiscAnalysis, index: int) -> int | None:
    """The user edge whose offset grown piece ``index`` is (None for an arc)."""
    kind, source = analysis.boundary.piece_key(index)
    return source if kind == "edge" else None


def _cone(frame: DiscClaims, i: int, w: Point) -> dict[str, Any]:
    """The cone test of ``certify.py`` at vertex ``i`` for a surd direction ``w``."""
    a, b = frame.nu(i - 1), frame.nu(i)
    c = a[0] * b[1] - a[1] * b[0]
    x1, x2 = w[0] * b[1] - w[1] * b[0], a[0] * w[1] - a[1] * w[0]
    return {"vertex": i, "c": format_rational(c), "x1": surd_terms(x1),
            "x2": surd_terms(x2), "inside": x1 * c > 0 and x2 * c > 0}  # fmt: skip


def _interval(witnesses: dict[str, Any], lo2: Value, candidates: list[Value]) -> None:
    best = 0
    for number, value in enumerate(candidates):
        if value < candidates[best]:
            best = number
    witnesses["interval"] = {
        "lo2": surd_terms(lo2),
        "hi2": surd_terms(candidates[best]),
        "attained_by": best,
        "candidates": [surd_terms(value) for value in candidates],
    }
    witnesses["_values"] = (lo2, candidates[best])


def _type2_witnesses(
    frame: DiscClaims,
    claim: dict[str, Any],
    corner: Point,
    ends: list[list[Point]],
    m: int,
    j: int,
    piece: tuple[Point, Point],
) -> dict[str, Any]:
    """Type 2, the corner at vertex ``m`` and the offset of edge ``j``: ``t``, ``extent``,
    ``side`` and the cone at ``m`` for ``-nu_j`` (``0 < t < extent``, ``side > 0``), then the
    candidates: the piece's ends against the corner's rays, the corner's ends against the line."""
    start, stop = piece
    d, nu = frame.d(j), frame.nu(j)
    offset = (corner[0] - start[0], corner[1] - start[1])
    t = offset[0] * d[0] + offset[1] * d[1]
    extent = (stop[0] - start[0]) * d[0] + (stop[1] - start[1]) * d[1]
    side = (d[0] * offset[1] - d[1] * offset[0]) * frame.s
    cone = _cone(frame, m, (-nu[0], -nu[1]))
    tests = {
        "t": surd_terms(t),
        "extent": surd_terms(extent),
        "side": surd_terms(side),
        "cone": cone,
    }
    witnesses: dict[str, Any] = {
        "type": 2,
        "corners": [[surd_terms(corner[0]), surd_terms(corner[1])]],
        "ends": [
            [[surd_terms(x), surd_terms(y)] for x, y in pair] for pair in (*ends, [start, stop])
        ],
        "tests": tests,
    }
    if cone["inside"] and 0 < t < extent and side > 0 and claim["kind"] == "squeezing":
        candidates: list[Value] = []
        back, ahead = frame.d(m - 1), frame.d(m)
        length2 = d[0] * d[0] + d[1] * d[1]
        for end in (start, stop):
            for u in ((-back[0], -back[1]), ahead):
                off = (end[0] - corner[0], end[1] - corner[1])
                if off[0] * u[0] + off[1] * u[1] <= 0:
                    candidates.append(off[0] * off[0] + off[1] * off[1])
                else:
                    cross = u[0] * off[1] - u[1] * off[0]
                    candidates.append(cross * cross / (u[0] * u[0] + u[1] * u[1]))
        for end in ends[0]:
            across = d[0] * (end[1] - start[1]) - d[1] * (end[0] - start[0])
            candidates.append(across * across / length2)
        _interval(witnesses, side * side / length2, candidates)
    return witnesses


def _gap2(point: Point, finger: tuple[Fraction, Fraction]) -> Value:
    dx, dy = point[0] - finger[0], point[1] - finger[1]
    return dx * dx + dy * dy


def _equal(a: Point, b: Point) -> bool:
    return a[0] == b[0] and a[1] == b[1]
