"""Independent re-verification of an exactcap grasp certificate. Standard library only.

This module imports nothing from exactcap on purpose: a reviewer can read all of it and
trust a certificate without trusting the tool that wrote it. It recomputes everything
from the exact polygon recorded in the certificate: that the polygon is simple, its
orientation, and for every claim each witness (the expressions are defined in the
certificate's documentation, ``exactcap/certificates/certify.py``), which tests a claim of each
type needs, the capturing interval of paper IV-B and the claim's verdict. Any recorded
number, index or verdict that differs from the recomputation is reported by name.

Format 2 adds three kinds of witness, all recomputed here from the polygon alone:

* cages (``certify --global``, ``exactcap/certificates/cages.py``): the free-space
  triangulation is re-checked to tile the box minus the polygon (:class:`FreeSpace`), every
  link leaving the grasp's component and every link of its escape chain is recomputed
  exactly (:func:`check_cage`); ``proofs/cage_certificate.py`` says why that proves ``d+``;
* disc fingers (``exactcap/certificates/discs.py``): offset vertices, the grown pieces at
  them (re-checked at distance ``>= r`` from every edge), cones and the IV-B candidates in
  this module's own square-root arithmetic (:class:`Root`: signs by integer squaring);
* releases (``exactcap/certificates/release.py``): on the same triangulation, the class of
  vertex pairs holding a stretching grasp, every link out of it (enumerated here) and a
  chain to the box, every level recomputed (:func:`check_release`; why that proves ``d-``:
  ``proofs/release_certificate.py``); older certificates, asking no question, have none.

Usage: ``python -m exactcap.verify CERT.json`` (or ``exactcap verify CERT.json``); exit
status 0 when the certificate verifies, 1 when it does not, 2 when it cannot be read.
Cost: O(n^2) for the simplicity check of an n-gon, O(n) per point claim, O(n) surd
operations per disc claim (each sign exponential in the number of distinct radicands, at
most four), O(|K| m) per cage witness for a component of |K| pieces and m triangles, O(|K| m)
per release witness for a class of |K| vertex pairs.
"""

from __future__ import annotations

import hashlib
import json
import sys
from collections.abc import Sequence
from fractions import Fraction
from math import isqrt
from typing import Any

FORMAT = 2  # format 1 (no cage witnesses) is verified too
MAX_BYTES = 256 * 1024 * 1024
Point = tuple[Fraction, Fraction]
Feature = tuple[str, int]


class VerificationError(Exception):
    """The certificate does not verify; the message says where."""


#: Digits ``int()`` and ``str()`` convert at once: CPython refuses more than 4300.
CHUNK = 4000


def integer(digits: str) -> int:
    """``int(digits)`` of any length, by halves (exact coordinates within the input limits
    give products longer than CPython's 4300-digit ``int()``)."""
    if len(digits) <= CHUNK:
        return int(digits)
    half = len(digits) // 2
    return integer(digits[:-half]) * int(10**half) + integer(digits[-half:])


def decimal(n: int) -> str:
    """``str(n)`` of any length, by halves."""
    if n < 0:
        return "-" + decimal(-n)
    if n.bit_length() < 3 * CHUNK:  # below 10**3612: one str() call
        return str(n)
    half = n.bit_length() * 3 // 20  # about half the digits
    high, low = divmod(n, 10**half)
    return decimal(high) + decimal(low).zfill(half)


def q(text: object) -> Fraction:
    """An exact number recorded as a string (integer or p/q)."""
    if not isinstance(text, str):
        raise VerificationError(f"expected an exact number as a string, got {text!r}")
    try:
        if len(text) <= CHUNK:
            return Fraction(text)
        sign, digits = ("-", text[1:]) if text.startswith("-") else ("", text)
        numerator, _, denominator = digits.partition("/")
        if not (numerator.isdigit() and (denominator.isdigit() or not denominator)):
            raise ValueError(text)
        value = Fraction(integer(numerator), integer(denominator or "1"))
        return -value if sign else value
    except (ValueError, ZeroDivisionError):
        raise VerificationError(f"{text[:40]!r} is not an exact number") from None


def text(value: Fraction) -> str:
    if value.denominator == 1:
        return decimal(value.numerator)
    return f"{decimal(value.numerator)}/{decimal(value.denominator)}"


def cross(p: Point, r: Point) -> Fraction:
    return p[0] * r[1] - p[1] * r[0]


def dot(p: Point, r: Point) -> Fraction:
    return p[0] * r[0] + p[1] * r[1]


class Polygon:
    """The recorded polygon, re-validated: simple, no straight or repeated vertex."""

    def __init__(self, vertices: list[list[str]]) -> None:
        self.v = [(q(x), q(y)) for x, y in vertices]
        n = self.n = len(self.v)
        if n < 3 or len(set(self.v)) != n:
            raise VerificationError("polygon: fewer than 3 vertices or a repeated vertex")
        area = sum(cross(self.v[i], self.v[(i + 1) % n]) for i in range(n))
        self.s = 1 if area > 0 else -1
        for i in range(n):
            if cross(self.d(i - 1), self.d(i)) == 0:
                raise VerificationError(f"polygon: vertex {i} is straight or a spike")
        for a in range(n):
            for b in range(a + 2, n):
                if (b + 1) % n != a and self._meet(a, b):
                    raise VerificationError(f"polygon: edges {a} and {b} meet")

    def _meet(self, a: int, b: int) -> bool:
        p, r = self.v[a], self.v[(a + 1) % self.n]
        s, t = self.v[b], self.v[(b + 1) % self.n]

        def side(o: Point, x: Point, y: Point) -> int:
            value = cross((x[0] - o[0], x[1] - o[1]), (y[0] - o[0], y[1] - o[1]))
            return (value > 0) - (value < 0)

        def within(o: Point, x: Point, y: Point) -> bool:
            in_x = min(o[0], x[0]) <= y[0] <= max(o[0], x[0])
            return in_x and min(o[1], x[1]) <= y[1] <= max(o[1], x[1])

        d1, d2, d3, d4 = side(p, r, s), side(p, r, t), side(s, t, p), side(s, t, r)
        if d1 * d2 < 0 and d3 * d4 < 0:
            return True
        return any(
            d == 0 and within(o, x, y)
            for d, o, x, y in ((d1, p, r, s), (d2, p, r, t), (d3, s, t, p), (d4, s, t, r))
        )

    def d(self, j: int) -> Point:
        a, b = self.v[j % self.n], self.v[(j + 1) % self.n]
        return (b[0] - a[0], b[1] - a[1])

    def nu(self, j: int) -> Point:
        dx, dy = self.d(j)
        return (-self.s * dy, self.s * dx)

    def sub(self, i: int, k: int) -> Point:
        return (self.v[i][0] - self.v[k][0], self.v[i][1] - self.v[k][1])

    def turn(self, i: int) -> Fraction:
        return cross(self.d(i - 1), self.d(i))

    def concave(self, i: int) -> bool:
        return self.s * self.turn(i) < 0

    def cone(self, i: int, w: Point) -> dict[str, Any]:
        a, b = self.nu(i - 1), self.nu(i)
        c, x1, x2 = cross(a, b), cross(w, b), cross(a, w)
        inside = x1 * c > 0 and x2 * c > 0
        return {"vertex": i, "c": text(c), "x1": text(x1), "x2": text(x2), "inside": inside}

    def ray2(self, p: int, apex: int, through: int) -> Fraction:
        w, u = self.sub(p, apex), self.sub(through, apex)
        return dot(w, w) if dot(w, u) <= 0 else cross(u, w) ** 2 / dot(u, u)

    def line2(self, p: int, j: int) -> Fraction:
        d = self.d(j)
        return cross(d, self.sub(p, j)) ** 2 / dot(d, d)


def expect(where: str, recorded: object, computed: object) -> None:
    """Raise, naming the first differing field (descending into dicts and lists)."""
    if isinstance(recorded, dict) and isinstance(computed, dict):
        for key in sorted(set(recorded) | set(computed), key=str):
            expect(f"{where}.{key}", recorded.get(key, "<missing>"), computed.get(key, "<missing>"))
    elif (
        isinstance(recorded, list) and isinstance(computed, list) and len(recorded) == len(computed)
    ):
        for index, (left, right) in enumerate(zip(recorded, computed, strict=True)):
            expect(f"{where}[{index}]", left, right)
    elif recorded != computed or type(recorded) is not type(computed):
        raise VerificationError(f"{where}: recorded {recorded!r}, recomputed {computed!r}")


def check_tests(
    poly: Polygon, claim: dict[str, Any], features: Sequence[Feature], kind: str
) -> tuple[bool, int, dict[str, Any]]:
    """Recompute the tests of the claim's features; returns (equilibrium, type, tests)."""
    squeezing = kind == "squeezing"
    names = sorted(f[0] for f in features)
    tests: dict[str, Any]
    if names == ["vertex", "vertex"]:
        m, k = features[0][1], features[1][1]
        w = poly.sub(k, m)
        minus = (-w[0], -w[1])
        at_m, at_k = (w, minus) if squeezing else (minus, w)
        tests = {"cone_first": poly.cone(m, at_m), "cone_second": poly.cone(k, at_k)}
        equilibrium = m != k and tests["cone_first"]["inside"] and tests["cone_second"]["inside"]
        concave = [poly.concave(m), poly.concave(k)]
        return equilibrium, 1 if all(concave) else (5 if any(concave) else 6), tests
    if names == ["edge", "vertex"]:
        (_, m), (_, j) = features
        if j in (m, (m - 1) % poly.n):
            raise VerificationError(f"claim {claim['index']}: edge {j} is incident to vertex {m}")
        d = poly.d(j)
        t, length2, side = dot(poly.sub(m, j), d), dot(d, d), poly.s * cross(d, poly.sub(m, j))
        nu = poly.nu(j)
        cone = poly.cone(m, (-nu[0], -nu[1]))
        tests = {"t": text(t), "L": text(length2), "side": text(side), "cone": cone}
        equilibrium = (
            0 < t < length2 and tests["cone"]["inside"] and (side > 0 if squeezing else side < 0)
        )
        return equilibrium, 2 if poly.concave(m) else 4, tests
    (_, a), (_, b) = features
    da, db = poly.d(a), poly.d(b)
    t1, t2, length2 = dot(poly.sub(b, a), da), dot(poly.sub((b + 1) % poly.n, a), da), dot(da, da)
    side = poly.s * cross(da, poly.sub(b, a))
    tests = {"cross": text(cross(da, db)), "dot": text(dot(da, db)), "t1": text(t1), "t2": text(t2),
             "L": text(length2), "side": text(side)}  # fmt: skip
    overlap = max(Fraction(0), min(t1, t2)) < min(length2, max(t1, t2))
    equilibrium = (a != b and cross(da, db) == 0 and dot(da, db) < 0 and overlap
                   and (side > 0 if squeezing else side < 0))  # fmt: skip
    return equilibrium, 3, tests


def interval(poly: Polygon, features: Sequence[Feature], grasp_type: int) -> dict[str, Any]:
    n = poly.n
    candidates: list[dict[str, Any]] = []

    def rays(endpoint: int, apex: int) -> None:
        for through in ((apex - 1) % n, (apex + 1) % n):
            d2 = poly.ray2(endpoint, apex, through)
            candidates.append({"endpoint": endpoint, "ray": [apex, through], "d2": d2})

    if grasp_type == 1:
        (_, m), (_, k) = features
        for endpoint in ((k - 1) % n, (k + 1) % n):
            rays(endpoint, m)
        for endpoint in ((m - 1) % n, (m + 1) % n):
            rays(endpoint, k)
        lo2 = dot(poly.sub(k, m), poly.sub(k, m))
    else:
        (_, m), (_, j) = features
        for endpoint in (j, (j + 1) % n):
            rays(endpoint, m)
        for neighbour in ((m - 1) % n, (m + 1) % n):
            candidates.append({"endpoint": neighbour, "line": j, "d2": poly.line2(neighbour, j)})
        lo2 = poly.line2(m, j)
    hi2 = min(c["d2"] for c in candidates)
    return {
        "lo2": text(lo2),
        "hi2": text(hi2),
        "attained_by": next(i for i, c in enumerate(candidates) if c["d2"] == hi2),
        "candidates": [{**c, "d2": text(c["d2"])} for c in candidates],
    }


class FreeSpace:
    """The recorded triangulation of the box minus the polygon, re-checked: distinct
    vertices (the polygon's among them, the box's four corners), counter-clockwise
    triangles, every directed edge once, the unpaired ones exactly the box's sides and the
    polygon's edges, areas adding up to box minus polygon (``proofs/cage_certificate.py``)."""

    def __init__(self, poly: Polygon, record: dict[str, Any]) -> None:
        p = self.p = [(q(x), q(y)) for x, y in record["vertices"]]
        at, self.t = record["polygon_vertices"], [tuple(t) for t in record["triangles"]]
        if len(set(p)) != len(p) or [p[i] for i in at] != poly.v:
            raise VerificationError("free space: repeated vertex, or not the polygon's vertices")
        xs, ys = [x for x, _ in p], [y for _, y in p]
        x0, x1, y0, y1 = min(xs), max(xs), min(ys), max(ys)
        corners = {(x0, y0), (x1, y0), (x1, y1), (x0, y1)}
        if not corners <= set(p) or not all(x0 < x < x1 and y0 < y < y1 for x, y in poly.v):
            raise VerificationError("free space: no box with corners strictly around the polygon")
        directed: set[tuple[int, int]] = set()
        area = Fraction(0)
        self.owners: dict[tuple[int, int], list[int]] = {}
        for number, tri in enumerate(self.t):
            if len(tri) != 3 or not all(type(v) is int and 0 <= v < len(p) for v in tri):
                raise VerificationError(f"free space: triangle {number} is not 3 vertex indices")
            a, b, c = (p[v] for v in tri)
            twice = cross((b[0] - a[0], b[1] - a[1]), (c[0] - a[0], c[1] - a[1]))
            sides = {(tri[0], tri[1]), (tri[1], tri[2]), (tri[2], tri[0])}
            if twice <= 0 or sides & directed:
                raise VerificationError(f"free space: triangle {number} flat, clockwise or twice")
            area += twice
            directed |= sides
            for u, v in sides:
                self.owners.setdefault((min(u, v), max(u, v)), []).append(number)
        w, h = x1 - x0, y1 - y0

        def around(v: int) -> Fraction:  # position along the box's boundary, counter-clockwise
            x, y = p[v]
            if y == y0 or x == x1:
                return x - x0 + (y - y0)
            return 2 * w + h - (x - x0) + (y1 - y) if y == y1 else 2 * w + 2 * h - (y - y0)

        box = sorted(
            (v for v, (x, y) in enumerate(p) if x in (x0, x1) or y in (y0, y1)), key=around
        )
        outer = {(box[i - 1], box[i]) for i in range(len(box))}
        hole = {(at[j], at[(j + 1) % poly.n])[:: -poly.s] for j in range(poly.n)}
        polygon2 = sum((cross(poly.v[i - 1], poly.v[i]) for i in range(poly.n)), Fraction(0))
        polygon2 = polygon2 * poly.s  # twice the polygon's area
        unpaired = {e for e in directed if e[::-1] not in directed}
        if unpaired != outer | hole or area != 2 * w * h - polygon2:
            raise VerificationError(
                "free space: the triangles do not tile the box minus the polygon"
            )
        self.at, self.box = at, set(box)
        self.near: dict[int, list[int]] = {v: [] for v in range(len(p))}
        for u, v in sorted(self.owners):
            self.near[u].append(v)
            self.near[v].append(u)

    def level(self, edge: Sequence[int], t: int) -> Fraction:
        """The least squared distance between a triangulation edge and triangle ``t``: zero
        when they share a vertex, else between a vertex of one and a side of the other."""
        if set(edge) & set(self.t[t]):
            return Fraction(0)
        (a, b), corners = [self.p[v] for v in edge], [self.p[v] for v in self.t[t]]
        sides = [(corners[i - 1], corners[i]) for i in range(3)]
        to_sides = [segment2(x, s, e) for x in (a, b) for s, e in sides]
        return min(to_sides + [segment2(c, a, b) for c in corners])

    def link(self, moved: Sequence[int], fixed: int) -> dict[str, Any]:
        """The record of the link moving one factor across an edge (``cages.py``)."""
        across = sorted(set(self.t[moved[0]]) & set(self.t[moved[1]]))
        if len(across) != 2 or moved[0] == moved[1]:
            raise VerificationError(f"cage: triangles {list(moved)} share no edge")
        d2 = text(self.level(across, fixed))
        return {"moved": list(moved), "fixed": fixed, "across": across, "d2": d2}

    def step(self, moved: Sequence[int], fixed: int) -> dict[str, Any]:
        """The record of the vertex link sliding a finger along edge ``moved`` while the
        other waits at vertex ``fixed`` (``release.py``): its level, ``fixed`` to the edge."""
        if tuple(sorted(moved)) not in self.owners or type(fixed) is not int:
            raise VerificationError(f"release: {list(moved)} is not a triangulation edge")
        d2 = text(segment2(self.p[fixed], self.p[moved[0]], self.p[moved[1]]))
        return {"moved": list(moved), "fixed": fixed, "d2": d2}

    def value(self, node: Sequence[int]) -> Fraction:
        gap = (self.p[node[0]][0] - self.p[node[1]][0], self.p[node[0]][1] - self.p[node[1]][1])
        return dot(gap, gap)

    def holds(self, t: int, x: Point) -> bool:
        a, b, c = (self.p[v] for v in self.t[t])
        return all(cross((e[0] - s[0], e[1] - s[1]), (x[0] - s[0], x[1] - s[1])) >= 0
                   for s, e in ((a, b), (b, c), (c, a)))  # fmt: skip

    def gap(self, piece: Sequence[int]) -> Fraction:
        """The least squared distance between the piece's two disjoint triangles."""
        one, two = ([self.p[v] for v in self.t[t]] for t in piece)
        pairs = [(x, two) for x in one] + [(y, one) for y in two]
        return min(segment2(x, c[i - 1], c[i]) for x, c in pairs for i in range(3))

    def apart(self, piece: Sequence[int]) -> bool:
        """Whether the piece's two triangles are disjoint (share no vertex)."""
        return not set(self.t[piece[0]]) & set(self.t[piece[1]])


def check_cage(
    poly: Polygon, space: FreeSpace, where: str, features: list[Feature], cage: dict[str, Any]
) -> tuple[Fraction, Fraction | None]:
    """Re-check a cage witness (``exactcap/certificates/cages.py``): the grasp's piece, then
    the capture level and, if recorded, the convergence level. Returns their squares."""
    (_, m), (kind, j) = features
    first, second = poly.v[m], poly.v[j]
    if kind == "edge":
        d = poly.d(j)
        t = dot(poly.sub(m, j), d) / dot(d, d)
        second = (poly.v[j][0] + t * d[0], poly.v[j][1] + t * d[1])
    fingers = [[text(c) for c in first], [text(c) for c in second]]
    expect(f"{where} fingers", cage["fingers"], fingers)
    a, b = piece = tuple(cage["piece"])
    inside = space.holds(a, first) and space.holds(b, second)
    if not (inside or (space.holds(b, first) and space.holds(a, second))):
        raise VerificationError(f"{where}: the grasp is not in its piece")
    gap = (first[0] - second[0], first[1] - second[1])
    g2 = dot(gap, gap)
    d2 = check_level(space, where, piece, cage, "escape", g2)
    if "convergence" not in cage:
        return d2, None
    c2 = check_level(space, f"{where} convergence", piece, cage["convergence"], "meet", g2)
    return d2, c2


def check_level(
    space: FreeSpace, where: str, piece: Any, level: dict[str, Any], chain: str, g2: Fraction
) -> Fraction:
    """A component of pieces of disjoint triangles holding ``piece``, every link leaving it at
    ``>= d2``, and a chain of links ``<= d2`` from ``piece`` to touching triangles (``escape``)
    or to a piece outside the component with a minimum below ``d2`` (``meet``, another basin;
    then no other basin may join the grasp's inside the component below ``d2``)."""
    d2 = q(level["d2"])
    component = {tuple(p) for p in level["component"]}
    for i, k in component:
        if not (type(i) is int and type(k) is int and 0 <= i <= k < len(space.t)):
            raise VerificationError(f"{where}: piece {[i, k]} is not two sorted triangles")
        if not space.apart((i, k)):
            raise VerificationError(f"{where}: piece {[i, k]} holds a diagonal configuration")
    if piece not in component or g2 > d2:
        raise VerificationError(f"{where}: the grasp's piece is not in the component below d2")
    leaving, inner = [], []
    for i, k in sorted(component):
        for moving, fixed in ((i, k), (k, i)):
            for u, v in ((0, 1), (1, 2), (2, 0)):
                edge = tuple(sorted((space.t[moving][u], space.t[moving][v])))
                for other in space.owners[(edge[0], edge[1])]:
                    to = tuple(sorted((other, fixed)))
                    if other != moving and to not in component:
                        leaving.append(space.link((moving, other), fixed))
                    elif other != moving:
                        inner.append((space.level(edge, fixed), (i, k), to))
    leaving.sort(key=lambda record: (record["moved"], record["fixed"]))
    expect(f"{where} leaving", level["leaving"], leaving)
    if any(q(record["d2"]) < d2 for record in leaving):
        raise VerificationError(f"{where}: a link leaves the component below d2")
    at = sorted(piece)
    for number, step in enumerate(level[chain]):
        moved, fixed = step["moved"], step["fixed"]
        expect(f"{where} {chain}[{number}]", step, space.link(moved, fixed))
        if sorted((moved[0], fixed)) != at or q(step["d2"]) > d2:
            raise VerificationError(f"{where} {chain}[{number}]: not from the last piece, or > d2")
        at = sorted((moved[1], fixed))
    if chain == "escape" and space.apart(at):
        raise VerificationError(f"{where}: the escape does not reach the diagonal")
    if chain == "meet":
        if tuple(at) in component or space.gap(at) >= d2:
            raise VerificationError(f"{where}: the chain meets no other basin below d2")
        single_basin(space, where, component, piece, inner, d2)
    return d2


def single_basin(
    space: FreeSpace, where: str, component: set[Any], piece: Any, inner: list[Any], d2: Fraction
) -> None:
    """Kruskal inside the component: below ``d2`` the grasp's class never takes in a class
    whose minimum lies below the level of the links joining them (another basin)."""
    parent = {p: p for p in component}
    low = {p: space.gap(p) for p in component}

    def find(p: Any) -> Any:
        while parent[p] != p:
            p = parent[p]
        return p

    for value in sorted({value for value, _, _ in inner if value < d2}):
        before = {p: find(p) for p in component}
        lows = {p: low[before[p]] for p in component}
        for _, a, b in (link for link in inner if link[0] == value):
            ra, rb = find(a), find(b)
            if ra != rb:
                parent[rb], low[ra] = ra, min(low[ra], low[rb])
        mine = find(piece)
        for p in component:
            if find(p) == mine and before[p] != before[piece] and lows[p] < value:
                raise VerificationError(f"{where}: another basin joins at {text(value)} < d2")


def check_release(
    space: FreeSpace, where: str, features: list[Feature], release: dict[str, Any]
) -> Fraction:
    """Re-check a release witness (``exactcap/certificates/release.py``); returns ``d-^2``.
    ``K`` holds the grasp's node, has no node on the box, every node joined to the grasp's by
    links ``> d2`` and every other link out of it (enumerated here) recorded and ``<= d2``;
    the chain's links are ``>= d2`` and it ends on the box (``proofs/release_certificate.py``)."""
    d2, node = q(release["d2"]), sorted(space.at[i] for _, i in features)
    expect(f"{where} node", release["node"], node)
    component = {tuple(pair) for pair in release["component"]}
    for pair in component:
        valid = len(pair) == 2 and all(type(v) is int and v in space.near for v in pair)
        if not valid or pair[0] >= pair[1] or space.box & set(pair) or space.value(pair) <= d2:
            raise VerificationError(f"{where}: node {list(pair)} unsorted, on the box or <= d2")
    if tuple(node) not in component:
        raise VerificationError(f"{where}: the grasp's node is not in the component")
    leaving: list[dict[str, Any]] = []
    joined: dict[Any, list[Any]] = {pair: [] for pair in component}
    for a, b in sorted(component):
        for moving, fixed in ((a, b), (b, a)):
            for other in space.near[moving]:
                record, to = space.step((moving, other), fixed), tuple(sorted((other, fixed)))
                if to not in component:
                    leaving.append(record)
                elif q(record["d2"]) > d2:
                    joined[(a, b)].append(to)
    leaving.sort(key=lambda record: (record["moved"], record["fixed"]))
    expect(f"{where} leaving", release["leaving"], leaving)
    if any(q(record["d2"]) > d2 for record in leaving):
        raise VerificationError(f"{where}: a link leaves the component above d2")
    reached, queue = {tuple(node)}, [tuple(node)]
    while queue:  # the nodes joined to the grasp's above d2
        fresh = set(joined[queue.pop()]) - reached
        reached |= fresh
        queue += fresh
    if reached != component:
        raise VerificationError(f"{where}: the component is not joined above d2")
    at = node
    for number, step in enumerate(release["escape"]):
        moved, fixed = step["moved"], step["fixed"]
        expect(f"{where} escape[{number}]", step, space.step(moved, fixed))
        if sorted((moved[0], fixed)) != at or q(step["d2"]) < d2:
            raise VerificationError(f"{where} escape[{number}]: not from the last node, or < d2")
        at = sorted((moved[1], fixed))
    if not space.box & set(at) or space.value(at) < d2:
        raise VerificationError(f"{where}: the escape does not reach the box")
    return d2


def segment2(point: Point, a: Point, b: Point) -> Fraction:
    u, w = (b[0] - a[0], b[1] - a[1]), (point[0] - a[0], point[1] - a[1])
    t = min(Fraction(1), max(Fraction(0), dot(w, u) / dot(u, u)))
    return (a[0] + t * u[0] - point[0]) ** 2 + (a[1] + t * u[1] - point[1]) ** 2


def check_matches(poly: Polygon, claim: dict[str, Any], tol2: Fraction) -> list[Feature]:
    """Each recorded finger match: within tolerance, and the policy's choice (vertex first)."""
    features: list[Feature] = []
    for number, match in enumerate(claim["matches"]):
        finger = (q(match["finger"][0]), q(match["finger"][1]))
        to_vertex = [(x - finger[0]) ** 2 + (y - finger[1]) ** 2 for x, y in poly.v]
        to_edge = [segment2(finger, poly.v[j], poly.v[(j + 1) % poly.n]) for j in range(poly.n)]
        near_v = [i for i, d2 in enumerate(to_vertex) if d2 <= tol2]
        near_e = [j for j, d2 in enumerate(to_edge) if d2 <= tol2]
        expected: tuple[str, int, Fraction] | None = None
        if len(near_v) == 1:
            expected = ("vertex", near_v[0], to_vertex[near_v[0]])
        elif not near_v and len(near_e) == 1:
            expected = ("edge", near_e[0], to_edge[near_e[0]])
        where = f"claim {claim['index']}: finger {number}"
        recorded = next(((k, match[k]) for k in ("vertex", "edge") if k in match), None)
        if expected is None:
            expect(f"{where} match", recorded, None)
            continue
        expect(f"{where} match", recorded, expected[:2])
        expect(f"{where} distance^2", match.get("d2"), text(expected[2]))
        features.append(expected[:2])
    return features


def at_foot(poly: Polygon, claim: dict[str, Any], features: list[Feature], tol2: Fraction) -> bool:
    """A finger matched to the edge of a vertex-edge claim must be within tol of the foot."""
    m = next(i for k, i in features if k == "vertex")
    j = next(i for k, i in features if k == "edge")
    d = poly.d(j)
    t = dot(poly.sub(m, j), d) / dot(d, d)
    foot = (poly.v[j][0] + t * d[0], poly.v[j][1] + t * d[1])
    for match in claim["matches"]:
        if "edge" in match:
            finger = (q(match["finger"][0]), q(match["finger"][1]))
            if (finger[0] - foot[0]) ** 2 + (finger[1] - foot[1]) ** 2 > tol2:
                return False
    return True


class Root:
    """An exact real ``sum c * sqrt(r1) * sqrt(r2) ...`` (integer radicands ``r > 1``), for
    disc fingers. ``sign`` splits off the largest radicand ``s``, ``x = a + b sqrt(s)``, and
    decides by the signs of ``a``, ``b`` and ``a^2 - b^2 s`` (integer squaring, recursively)."""

    def __init__(self, terms: dict[tuple[int, ...], Fraction] | Fraction | int = 0) -> None:
        if not isinstance(terms, dict):
            terms = {(): Fraction(terms)}
        self.t = {m: c for m, c in terms.items() if c}

    @staticmethod
    def sqrt(value: Fraction) -> Root:
        """``sqrt(value)`` for a rational ``value >= 0``: ``sqrt(p q) / q``."""
        n, d = value.numerator * value.denominator, value.denominator
        if n < 0:
            raise VerificationError(f"square root of {value}")
        r = isqrt(n)
        return Root(Fraction(r, d)) if r * r == n else Root({(n,): Fraction(1, d)})

    @staticmethod
    def read(record: object) -> Root:
        """A recorded value: a list of ``[coefficient, [radicands]]`` terms."""
        if not isinstance(record, list):
            raise VerificationError(f"expected a list of surd terms, got {record!r}")
        out = Root()
        for coefficient, radicands in record:
            if not all(type(r) is int and r > 1 for r in radicands):
                raise VerificationError(f"bad radicands {radicands!r}")
            factor, monomial = prod_roots(radicands)
            out = out + Root({monomial: factor * q(coefficient)})
        return out

    def __add__(self, other: Root | Fraction | int) -> Root:
        out = dict(self.t)
        for m, c in lift(other).t.items():
            out[m] = out.get(m, Fraction(0)) + c
        return Root(out)

    __radd__ = __add__

    def __neg__(self) -> Root:
        return Root({m: -c for m, c in self.t.items()})

    def __sub__(self, other: Root | Fraction | int) -> Root:
        return self + -lift(other)

    def __rsub__(self, other: Fraction | int) -> Root:
        return lift(other) - self

    def __mul__(self, other: Root | Fraction | int) -> Root:
        out: dict[tuple[int, ...], Fraction] = {}
        for m1, c1 in self.t.items():
            for m2, c2 in lift(other).t.items():
                factor, monomial = prod_roots([*m1, *m2])
                out[monomial] = out.get(monomial, Fraction(0)) + factor * c1 * c2
        return Root(out)

    __rmul__ = __mul__

    def __truediv__(self, other: Fraction | int) -> Root:
        return Root({m: c / other for m, c in self.t.items()})

    def bounds(self) -> tuple[Fraction, Fraction]:
        """Rationals ``lo <= self <= hi`` (integer square roots to 2^-40)."""
        lo = hi = Fraction(0)
        for monomial, c in self.t.items():
            n = 1
            for r in monomial:
                n *= r
            root = isqrt(n << 80)
            low, high = Fraction(root, 1 << 40), Fraction(root + (root * root < n << 80), 1 << 40)
            lo, hi = lo + c * (low if c > 0 else high), hi + c * (high if c > 0 else low)
        return lo, hi

    def sign(self) -> int:
        if not self.t or set(self.t) == {()}:
            value = self.t.get((), Fraction(0))
            return (value > 0) - (value < 0)
        top = max(r for m in self.t for r in m)
        a = Root({m: c for m, c in self.t.items() if top not in m})
        b = Root({tuple(r for r in m if r != top): c for m, c in self.t.items() if top in m})
        sa, sb = a.sign(), b.sign()
        if sb in (0, sa):
            return sa
        return sb if sa == 0 else sa * (a * a - b * b * top).sign()


def lift(value: Root | Fraction | int) -> Root:
    return value if isinstance(value, Root) else Root(value)


def prod_roots(radicands: Sequence[int]) -> tuple[Fraction, tuple[int, ...]]:
    """``prod sqrt(r)`` as ``coefficient * monomial``, pairs of equal radicands taken out."""
    coefficient, inside = Fraction(1), list[int]()
    for r in sorted(radicands):
        if inside and inside[-1] == r:
            coefficient *= inside.pop()
        else:
            inside.append(r)
    return coefficient, tuple(inside)


def same(where: str, recorded: object, computed: Root) -> None:
    if (Root.read(recorded) - computed).sign() != 0:
        raise VerificationError(f"{where}: recorded {recorded!r} is not the recomputed value")


class Grown:
    """The polygon grown by ``r``: offset corners at concave vertices and the straight pieces
    of the grown boundary at them, re-checked at distance ``>= r`` from every edge."""

    def __init__(self, poly: Polygon, r: Fraction) -> None:
        self.poly, self.r = poly, r

    def offset(self, j: int) -> Root:
        """``cross(d_j, p)`` on edge ``j``'s offset line, outside at distance ``r``."""
        d = self.poly.d(j)
        moved = Root.sqrt(dot(d, d)) * (self.poly.s * self.r)
        return cross(d, self.poly.v[j % self.poly.n]) - moved

    def corner(self, i: int) -> tuple[Any, Any]:
        """The offset vertex of concave vertex ``i``: its two edges' offset lines meet."""
        a, b = self.poly.d(i - 1), self.poly.d(i)
        ka, kb, det = self.offset(i - 1), self.offset(i), cross(a, b)
        return ((ka * b[0] - kb * a[0]) / det, (ka * b[1] - kb * a[1]) / det)

    def end(self, j: int, at: int) -> tuple[Any, Any]:
        """Where edge ``j``'s offset ends at its vertex ``at``: that vertex's offset vertex
        if concave, else the start of its arc."""
        if self.poly.concave(at % self.poly.n):
            return self.corner(at)
        nu, d = self.poly.nu(j), self.poly.d(j)
        scale = Root.sqrt(dot(d, d)) * self.r / dot(d, d)
        v = self.poly.v[at % self.poly.n]
        return (v[0] - scale * nu[0], v[1] - scale * nu[1])

    def free(self, p: Any, e: Any) -> bool:
        """Whether the segment ``pe`` stays at distance ``>= r`` from every edge (at equal
        distance it touches). Meeting segments fail; else the four end-to-segment distances.
        An edge whose bounding box is more than ``r`` from the segment's (rational bounds of
        the surds) is far without more ado."""
        r2 = self.r * self.r
        bx = [bound for c in (p[0], e[0]) for bound in lift(c).bounds()]
        by = [bound for c in (p[1], e[1]) for bound in lift(c).bounds()]
        for j in range(self.poly.n):
            a, b = self.poly.v[j], self.poly.v[(j + 1) % self.poly.n]
            gap_x = max(min(a[0], b[0]) - max(bx), min(bx) - max(a[0], b[0]))
            gap_y = max(min(a[1], b[1]) - max(by), min(by) - max(a[1], b[1]))
            if max(gap_x, gap_y) > self.r:
                continue
            o = [orient(p, e, a), orient(p, e, b), orient(a, b, p), orient(a, b, e)]
            if any(o) and o[0] * o[1] <= 0 and o[2] * o[3] <= 0:
                return False
            pairs = ((p, a, b), (e, a, b), (a, p, e), (b, p, e))
            if not all(far(x, s, t, r2) for x, s, t in pairs):
                return False
        return True


def orient(a: Any, b: Any, c: Any) -> int:
    return rcross((b[0] - a[0], b[1] - a[1]), (c[0] - a[0], c[1] - a[1])).sign()


def far(x: Any, a: Any, b: Any, r2: Fraction) -> bool:
    """``dist(x, segment ab)^2 >= r2``, without dividing by a surd."""
    u, w = (b[0] - a[0], b[1] - a[1]), (x[0] - a[0], x[1] - a[1])
    t, length2 = rdot(w, u), rdot(u, u)
    if t.sign() <= 0 or (t - length2).sign() >= 0:
        z = w if t.sign() <= 0 else (x[0] - b[0], x[1] - b[1])
        return (rdot(z, z) - r2).sign() >= 0
    return (rcross(u, w) * rcross(u, w) - length2 * r2).sign() >= 0


def rcross(p: Any, r: Any) -> Root:
    return lift(p[0] * r[1] - p[1] * r[0])


def rdot(p: Any, r: Any) -> Root:
    return lift(p[0] * r[0] + p[1] * r[1])


def same_points(where: str, recorded: list[Any], computed: list[Any]) -> None:
    if len(recorded) != len(computed):
        raise VerificationError(f"{where}: {len(recorded)} points recorded, {len(computed)} due")
    for number, (point, value) in enumerate(zip(recorded, computed, strict=True)):
        same(f"{where}[{number}].x", point[0], value[0])
        same(f"{where}[{number}].y", point[1], value[1])


def ray_distance2(end: Any, apex: Any, u: Point) -> Root:
    """Squared distance from ``end`` to the ray from ``apex`` along rational ``u``."""
    off = (end[0] - apex[0], end[1] - apex[1])
    if rdot(off, u).sign() <= 0:
        return rdot(off, off)
    return rcross(u, off) * rcross(u, off) / dot(u, u)


def disc_cone(poly: Polygon, where: str, test: dict[str, Any], vertex: int, w: Any) -> bool:
    """A cone test of ``certify.py`` with a surd direction, compared with the record."""
    a, b = poly.nu(vertex - 1), poly.nu(vertex)
    c, x1, x2 = cross(a, b), rcross(w, b), rcross(a, w)
    inside = (x1 * c).sign() > 0 and (x2 * c).sign() > 0
    due = {"vertex": vertex, "c": text(c), "x1": 0, "x2": 0, "inside": inside}
    expect(where, {**test, "x1": 0, "x2": 0}, due)
    same(f"{where}.x1", test["x1"], x1)
    same(f"{where}.x2", test["x2"], x2)
    return inside


def check_disc(poly: Polygon, claim: dict[str, Any], r: Fraction, tol2: Fraction) -> list[str]:
    """Re-check a disc-finger claim at the offset vertex of concave vertex ``m`` and the
    offset vertex of concave vertex ``k`` (type 1) or the offset of edge ``j`` (type 2)
    (``exactcap/certificates/discs.py``); returns the failures."""
    where, grown, w = f"claim {claim['index']}", Grown(poly, r), claim["witnesses"]
    (k1, m), (k2, k) = [next(iter(f.items())) for f in claim["features"]]
    pair = k2 == "edge"
    if k1 != "vertex" or not poly.concave(m) or m == k or (pair and k in (m, (m - 1) % poly.n)):
        raise VerificationError(f"{where}: disc witnesses need a concave vertex and another")
    if not pair and (k2 != "vertex" or not poly.concave(k)):
        raise VerificationError(f"{where}: disc witnesses need two distinct concave vertices")
    expect(f"{where} type", w["type"], 2 if pair else 1)
    corners = [grown.corner(m)] if pair else [grown.corner(m), grown.corner(k)]
    ends = [[grown.end(i - 1, i - 1), grown.end(i, i + 1)] for i in (m, k)[: len(corners)]]
    if pair:
        ends.append([grown.end(k, k), grown.end(k, k + 1)])  # the piece along edge k
    same_points(f"{where} corners", w["corners"], corners)
    expect(f"{where} ends", len(w["ends"]), 2)
    for number, (before, after) in enumerate(ends):
        same_points(f"{where} ends[{number}]", w["ends"][number], [before, after])
        segments = [(before, after)] if number == len(corners) else []
        segments = segments or [(before, corners[number]), (corners[number], after)]
        if not all(grown.free(p, e) for p, e in segments):
            raise VerificationError(f"{where}: a grown piece ({number}) comes nearer than r")
    matches = claim.get("matches", [])
    if matches and [match["vertex"] for match in matches] != [m, k]:
        raise VerificationError(f"{where}: the fingers are not matched to the two corners")
    for number, match in enumerate(matches):
        finger = (q(match["finger"][0]), q(match["finger"][1]))
        at = corners[number]
        gap = (at[0] - finger[0], at[1] - finger[1])
        same(f"{where} finger {number} d2", match["d2"], rdot(gap, gap))
        if (rdot(gap, gap) - tol2).sign() > 0:
            raise VerificationError(f"{where}: finger {number} is not within tolerance")
    squeezing = claim["kind"] == "squeezing"
    if pair:
        inside, lo2, candidates = disc_type2(poly, where, w, corners[0], ends, (m, k))
    else:
        vector = (corners[1][0] - corners[0][0], corners[1][1] - corners[0][1])
        minus = (-vector[0], -vector[1])
        at_m, at_k = (vector, minus) if squeezing else (minus, vector)
        inside = disc_cone(poly, f"{where} cone_first", w["tests"]["cone_first"], m, at_m)
        inside &= disc_cone(poly, f"{where} cone_second", w["tests"]["cone_second"], k, at_k)
        lo2, candidates = rdot(vector, vector), []
        for here, there in ((0, 1), (1, 0)):
            index = (m, k)[there]
            back = poly.d(index - 1)
            for end in ends[here]:
                for u in ((-back[0], -back[1]), poly.d(index)):
                    candidates.append(ray_distance2(end, corners[there], u))
    equilibrium = inside and (squeezing or not pair)
    failures = [] if equilibrium else ["not an equilibrium"]
    if equilibrium and claim["claimed_type"] != w["type"]:
        failures.append("wrong type")
    if not (equilibrium and squeezing):
        if "interval" in w:
            raise VerificationError(f"{where}: an interval is recorded for a grasp that has none")
        return failures
    best = 0
    recorded = w["interval"]["candidates"]
    expect(f"{where} interval.candidates", len(recorded), len(candidates))
    for number, value in enumerate(candidates):
        same(f"{where} interval.candidates[{number}]", recorded[number], value)
        best = number if (value - candidates[best]).sign() < 0 else best
    hi2 = candidates[best]
    expect(f"{where} interval.attained_by", w["interval"]["attained_by"], best)
    same(f"{where} interval.lo2", w["interval"]["lo2"], lo2)
    same(f"{where} interval.hi2", w["interval"]["hi2"], hi2)
    if "opening" in w:
        lo, hi = q(w["opening"][0]), q(w["opening"][1])
        fits = (lo * lo - lo2).sign() >= 0 and (hi * hi - hi2).sign() <= 0
        if not (0 <= lo <= hi and fits):
            failures.append("opening outside the interval")
    return failures


def disc_type2(
    poly: Polygon, where: str, w: dict[str, Any], corner: Any, ends: Any, mj: tuple[int, int]
) -> tuple[bool, Root, list[Root]]:
    """The type-2 tests (the foot of the corner strictly inside the offset piece of edge
    ``j``, the corner on its inner side, ``-nu_j`` inside the cone) and the IV-B candidates:
    the piece's ends against the corner's rays, the corner's far ends against the line."""
    (m, j), d = mj, poly.d(mj[1])
    start, stop = ends[-1]
    offset = (corner[0] - start[0], corner[1] - start[1])
    t, side = rdot(offset, d), rcross(d, offset) * poly.s
    extent = rdot((stop[0] - start[0], stop[1] - start[1]), d)
    for key, value in (("t", t), ("extent", extent), ("side", side)):
        same(f"{where} tests.{key}", w["tests"][key], value)
    nu = poly.nu(j)
    cone = disc_cone(poly, f"{where} tests.cone", w["tests"]["cone"], m, (-nu[0], -nu[1]))
    inside = t.sign() > 0 and (t - extent).sign() < 0 and side.sign() > 0 and cone
    candidates = []
    back = poly.d(m - 1)
    for end in (start, stop):
        for u in ((-back[0], -back[1]), poly.d(m)):
            candidates.append(ray_distance2(end, corner, u))
    for end in ends[0]:
        across = rcross(d, (end[0] - start[0], end[1] - start[1]))
        candidates.append(across * across / dot(d, d))
    return inside, side * side / dot(d, d), candidates


def check_claim(
    poly: Polygon, claim: dict[str, Any], tol2: Fraction, space: FreeSpace | None = None
) -> None:
    """Recompute one claim; raise VerificationError naming the first difference."""
    where = f"claim {claim['index']}"
    failures: list[str] = []
    features: list[Feature] | None = None
    radius = q(claim.get("radius", "0"))
    if radius != 0:
        if radius < 0 or "question" in claim or "witnesses" not in claim:
            failures.append("a disc claim without witnesses")
        else:
            failures += check_disc(poly, claim, radius, tol2)
        verdict = "fails" if failures or claim["reasons"] else "holds"
        expect(f"{where} verdict", claim["verdict"], verdict)
        if failures and not claim["reasons"]:
            raise VerificationError(f"{where}: fails ({failures[0]}) but records no reason")
        return
    if "matches" in claim:
        matched = check_matches(poly, claim, tol2)
        features = matched if len(matched) == 2 else None
        if features is None:
            failures.append("unmatched finger")
    if "features" in claim:
        recorded = [next(iter(f.items())) for f in claim["features"]]
        if features is not None and sorted(features) != sorted(recorded):
            raise VerificationError(
                f"{where}: features {recorded} differ from the matched {features}"
            )
        features = recorded
    if features is not None:
        for kind, index in features:
            if kind not in ("vertex", "edge") or not (
                isinstance(index, int) and 0 <= index < poly.n
            ):
                raise VerificationError(f"{where}: bad feature {kind} {index!r}")
        kind = claim["kind"]
        if kind not in ("squeezing", "stretching"):
            raise VerificationError(f"{where}: bad kind {kind!r}")
        equilibrium, grasp_type, tests = check_tests(poly, claim, features, kind)
        witnesses = claim["witnesses"]
        turns = [
            {"vertex": i, "turn": text(poly.turn(i)), "concave": poly.concave(i)}
            for k, i in features
            if k == "vertex"
        ]
        expect(f"{where} turns", witnesses["turns"], turns)
        expect(f"{where} tests", witnesses["tests"], tests)
        expect(f"{where} type", witnesses["type"], grasp_type)
        if not equilibrium:
            failures.append("not an equilibrium")
        elif grasp_type != claim["claimed_type"]:
            failures.append("wrong type")
        immobilizing = grasp_type in (1, 2) if kind == "squeezing" else grasp_type == 1
        if equilibrium and not immobilizing:
            failures.append("does not immobilize")
        if "matches" in claim and grasp_type in (2, 4) and not at_foot(poly, claim, features, tol2):
            failures.append("edge finger away from the foot")
        if equilibrium and kind == "squeezing" and grasp_type in (1, 2):
            expect(
                f"{where} interval", witnesses.get("interval"), interval(poly, features, grasp_type)
            )
            if "opening" in witnesses:
                lo, hi = q(witnesses["opening"][0]), q(witnesses["opening"][1])
                lo2, hi2 = q(witnesses["interval"]["lo2"]), q(witnesses["interval"]["hi2"])
                if not (0 <= lo <= hi and lo * lo >= lo2 and hi * hi <= hi2):
                    failures.append("opening outside the interval")
        elif "interval" in witnesses:
            raise VerificationError(f"{where}: an interval is recorded for a grasp that has none")
        cage_grasp = equilibrium and kind == "squeezing" and grasp_type in (1, 2)
        if space is not None and cage_grasp and q(claim.get("radius", "0")) == 0:
            d2, c2 = check_cage(poly, space, f"{where} cage", features, witnesses["cage"])
            for key, value in claim.get("question", {}).items():
                asked = q(value)
                if key not in ("capture", "caged", "converges") or asked < 0:
                    raise VerificationError(f"{where}: bad question {key!r}")
                if key == "converges" and c2 is None:
                    raise VerificationError(f"{where}: no convergence witness")
                holds = {"capture": asked * asked == d2, "caged": asked * asked < d2,
                         "converges": c2 is not None and asked * asked < c2}  # fmt: skip
                if not holds[key]:
                    failures.append(f"not {key} at {value}")
        elif "cage" in witnesses:
            raise VerificationError(f"{where}: a cage witness is recorded for a grasp with none")
        release = equilibrium and kind == "stretching" and grasp_type == 1
        if space is not None and release and ("release" in witnesses or "question" in claim):
            r2 = check_release(space, f"{where} release", features, witnesses["release"])
            for key, value in claim.get("question", {}).items():
                asked = q(value)
                if key not in ("release", "held") or asked < 0:
                    raise VerificationError(f"{where}: bad question {key!r}")
                if not (asked * asked == r2 if key == "release" else asked * asked > r2):
                    failures.append(f"not {key} at {value}")
        elif "release" in witnesses:
            raise VerificationError(f"{where}: a release witness for a grasp with none")
    if "question" in claim and not (features and ({"cage", "release"} & set(claim["witnesses"]))):
        failures.append("a question without a cage or release witness")
    expect(
        f"{where} verdict", claim["verdict"], "fails" if failures or claim["reasons"] else "holds"
    )
    if failures and not claim["reasons"]:
        raise VerificationError(f"{where}: fails ({failures[0]}) but records no reason")


def verify(certificate: dict[str, Any], *, check_hash: bool = True) -> str:
    """Verify a parsed certificate: a one-line summary, or :class:`VerificationError`.

    ``check_hash=False`` skips the final integrity hash, so that only the recomputation
    can reject (the tests use it to show every witness is checked on its own).
    """
    try:
        return _verify(certificate, check_hash)
    except VerificationError:
        raise
    except (KeyError, TypeError, ValueError, AttributeError, IndexError, StopIteration) as error:
        why = f"{type(error).__name__}: {error}"
        raise VerificationError(f"malformed certificate ({why})") from None


def _verify(certificate: dict[str, Any], check_hash: bool) -> str:
    if not isinstance(certificate, dict):
        raise VerificationError("a certificate is a JSON object")
    kind = certificate.get("certificate")
    form = certificate.get("format")
    if kind != "exactcap grasp certificate" or form not in (1, FORMAT):
        raise VerificationError("not an exactcap grasp certificate of format 1 or 2")
    if form == 1 and "free_space" in certificate:
        raise VerificationError("a format 1 certificate has no free space")
    body = {k: v for k, v in certificate.items() if k != "certificate_sha256"}
    recorded_polygon = certificate["polygon"]
    poly = Polygon(recorded_polygon["vertices"])
    canonical = json.dumps(recorded_polygon["vertices"], separators=(",", ":"))
    digest = hashlib.sha256(canonical.encode()).hexdigest()
    expect("polygon canonical_sha256", recorded_polygon["canonical_sha256"], digest)
    orientation = "counterclockwise" if poly.s > 0 else "clockwise"
    expect("polygon orientation", recorded_polygon["orientation"], orientation)
    tolerance = certificate["tolerance"]
    if tolerance["given"] is None:  # the default: 1e-9 times the bounding-box diagonal
        xs, ys = [x for x, _ in poly.v], [y for _, y in poly.v]
        expected = Fraction(1, 10**18) * ((max(xs) - min(xs)) ** 2 + (max(ys) - min(ys)) ** 2)
    else:
        expected = q(tolerance["given"]) ** 2
    expect("tolerance squared", tolerance["squared"], text(expected))
    tol2 = expected
    space = FreeSpace(poly, certificate["free_space"]) if "free_space" in certificate else None
    for position, claim in enumerate(certificate["claims"]):
        expect(f"claim {position} index", claim["index"], position)
        check_claim(poly, claim, tol2, space)
    verdicts = [c["verdict"] for c in certificate["claims"]]
    summary = {
        "claims": len(verdicts),
        "hold": verdicts.count("holds"),
        "fail": verdicts.count("fails"),
    }
    expect("summary", certificate["summary"], summary)
    if check_hash:
        canonical_body = json.dumps(body, sort_keys=True, separators=(",", ":"))
        digest = hashlib.sha256(canonical_body.encode()).hexdigest()
        where = "certificate_sha256 (some field was changed)"
        expect(where, certificate.get("certificate_sha256"), digest)
    counts = f"{summary['claims']} claims, {summary['hold']} hold, {summary['fail']} fail"
    return f"certificate verified: {counts}"


def main(argv: Sequence[str] | None = None) -> int:
    args = sys.argv[1:] if argv is None else list(argv)
    if len(args) != 1:
        print("usage: python -m exactcap.verify CERT.json", file=sys.stderr)
        return 2
    try:  # at most 256 MiB: a certificate's size is bounded by the polygon's limits
        with open(args[0], "rb") as handle:
            data = handle.read(MAX_BYTES + 1)
        if len(data) > MAX_BYTES:
            raise ValueError(f"larger than {MAX_BYTES} bytes")
        certificate = json.loads(data.decode("utf-8"))
    except (OSError, ValueError, RecursionError) as error:
        reason = getattr(error, "strerror", None) or error or "nested too deeply"
        print(f"exactcap verify: error: {args[0]}: cannot read: {reason}", file=sys.stderr)
        return 2
    try:
        print(verify(certificate))
    except VerificationError as error:
        print(f"exactcap verify: REJECTED: {error}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
