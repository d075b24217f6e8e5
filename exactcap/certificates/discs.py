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

Witnesses (certificate format 2) are written for type-1 claims at two offset vertices whose
grown pieces are whole offset edges: each ends at its far vertex's offset vertex (concave)
or at the start of its arc (convex). Claims outside that scope fail with a reason saying so:
the verifier re-checks only what it can recompute. Exact values are lists of terms
``[coefficient, [radicands]]`` (``coefficient * prod sqrt(radicand)``):

* ``corners``: the two offset vertices; ``ends``: per corner, the far ends of its pieces
  along the user's edges ``i - 1`` and ``i``;
* ``tests``: the cone tests of ``certify.py`` with the corners' direction (``c`` rational,
  ``x1``, ``x2`` surds);
* ``interval`` (squeezing): ``lo2 = |c_m c_k|^2``; ``candidates``: for ``(here, there)`` in
  ``(m, k), (k, m)``, each far end of ``here`` against the rays at ``there``'s corner along
  ``-d_{there-1}`` and ``d_there``; ``hi2`` their least, ``attained_by`` its first index.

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
        if claim.get("features") is not None:
            by_vertex = {boundary.corner_vertex(c): c for c in reflex}
            for kind, index in claim["features"]:
                if kind != "vertex" or index not in by_vertex:
                    return fields, [
                        f"{kind} {index} names no offset vertex of the grown boundary: disc "
                        "claims by features name two concave vertices"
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
        return self._judge(analysis, claim, corners, fields)

    def _judge(
        self,
        analysis: DiscAnalysis,
        claim: dict[str, Any],
        corners: Sequence[GrownCorner],
        fields: dict[str, Any],
    ) -> tuple[dict[str, Any], list[str]]:
        first, second = (c.index for c in corners)
        grasp = next(
            (
                g
                for g in analysis.grasps
                if g.type == 1
                and g.kind == claim["kind"]
                and {g.first, g.second} == {first, second}
            ),
            None,
        )
        failures = []
        if first == second:
            failures.append("the two fingers are at the same corner")
        elif grasp is None:
            failures.append(
                f"not a {claim['kind']} type-1 grasp of the grown boundary (radius "
                f"{format_rational(claim['radius'])}) at these corners"
            )
        elif claim["type"] != 1:
            failures.append(f"a type-1 grasp, not type {claim['type']}")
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
        witnesses = _witnesses(
            self, analysis, claim, corners, [v for v in vertices if v is not None]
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
) -> dict[str, Any] | None:
    """The witnesses of a claim at two offset vertices (module docstring), or None when a
    grown piece there is not a whole offset edge."""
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
    points = [c.point for c in corners]
    vector = (points[1][0] - points[0][0], points[1][1] - points[0][1])
    minus = (-vector[0], -vector[1])
    squeezing = claim["kind"] == "squeezing"
    tests = {}
    at_first, at_second = (vector, minus) if squeezing else (minus, vector)
    for label, i, w in (
        ("cone_first", vertices[0], at_first),
        ("cone_second", vertices[1], at_second),
    ):
        a, b = frame.nu(i - 1), frame.nu(i)
        c = a[0] * b[1] - a[1] * b[0]
        x1, x2 = w[0] * b[1] - w[1] * b[0], a[0] * w[1] - a[1] * w[0]
        tests[label] = {"vertex": i, "c": format_rational(c), "x1": surd_terms(x1),
                        "x2": surd_terms(x2), "inside": x1 * c > 0 and x2 * c > 0}  # fmt: skip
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
        best = 0
        for number, value in enumerate(candidates):
            if value < candidates[best]:
                best = number
        lo2 = vector[0] * vector[0] + vector[1] * vector[1]
        witnesses["interval"] = {
            "lo2": surd_terms(lo2),
            "hi2": surd_terms(candidates[best]),
            "attained_by": best,
            "candidates": [surd_terms(value) for value in candidates],
        }
        witnesses["_values"] = (lo2, candidates[best])
    return witnesses


def _gap2(point: Point, finger: tuple[Fraction, Fraction]) -> Value:
    dx, dy = point[0] - finger[0], point[1] - finger[1]
    return dx * dx + dy * dy


def _equal(a: Point, b: Point) -> bool:
    return a[0] == b[0] and a[1] == b[1]
