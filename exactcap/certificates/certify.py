"""Certificates: claimed grasps verified exactly, with every witness a reviewer needs.

``exactcap certify POLYGON.json GRASPS.json -o CERT.json`` checks each claimed grasp (the
format is ``exactcap/certificates/schemas/grasps.schema.json``): that it is a strict
equilibrium of the claimed type and kind, that it immobilizes, and that the intended opening
range lies in the exact capturing interval (paper IV-B). The certificate
(``exactcap/certificates/schemas/certificate.schema.json``) records the inputs' SHA-256, the exact
polygon, the tool version and, per claim, the verdict with its *witnesses*: the exact
values of every deciding expression. :mod:`exactcap.certificates.verify`, a small standalone module,
recomputes all of them from the polygon alone.

Witness expressions, on the user's vertex list ``v`` with orientation sign ``s`` (+1
counter-clockwise, -1 clockwise), ``d_j = v[j+1] - v[j]``, inward normal
``nu_j = s * (-d_j.y, d_j.x)``, ``cross(p, q) = p.x q.y - p.y q.x``:

* ``turn`` at vertex ``i``: ``cross(d_{i-1}, d_i)``; the vertex is concave iff ``s * turn < 0``.
* ``cone`` at vertex ``i`` for direction ``w``: ``c = cross(nu_{i-1}, nu_i)``,
  ``x1 = cross(w, nu_i)``, ``x2 = cross(nu_{i-1}, w)``; ``w`` is strictly inside the cone
  iff ``x1 * c > 0`` and ``x2 * c > 0`` (``GEOMETRY.md``).
* vertex ``m``, vertex ``n`` (``w = v_n - v_m``): squeezing needs ``w`` in cone(m) and ``-w`` in
  cone(n); stretching ``-w`` in cone(m) and ``w`` in cone(n).
* vertex ``m``, edge ``j`` (not incident): ``t = (v_m - v_j) . d_j``, ``L = d_j . d_j``,
  ``side = s * cross(d_j, v_m - v_j)``, and ``-nu_j`` in cone(m); squeezing needs ``0 < t < L``
  and ``side > 0``, stretching ``side < 0``.
* edges ``a``, ``b``: ``cross(d_a, d_b) = 0``, ``d_a . d_b < 0``, ``t1 = (v_b - v_a) . d_a``,
  ``t2 = (v_{b+1} - v_a) . d_a``, ``L = d_a . d_a`` with ``max(0, min(t1, t2)) <
  min(L, max(t1, t2))``, and ``side = s * cross(d_a, v_b - v_a)`` (> 0 squeezing, < 0
  stretching).
* interval (squeezing types 1 and 2): every IV-B candidate's squared distance (an
  endpoint against a ray, or against an edge's line), ``lo2`` (``|mn|^2``, or
  ``cross(d_j, v_m - v_j)^2 / L``) and ``hi2`` = the least candidate. An opening range
  ``[a, b]`` fits iff ``0 <= a <= b``, ``a^2 >= lo2`` and ``b^2 <= hi2``.

Finger coordinates instead of features are matched under this tolerance policy: ``tol``
is ``--tolerance`` if given, else ``1e-9`` times the polygon's bounding-box diagonal. A
finger matches the vertex within ``tol`` of it; otherwise the edge within ``tol`` of it; more
than one candidate, or none, fails the claim. A finger matched to an edge must further be
within ``tol`` of the claimed grasp's exact finger point (the foot). Every match is recorded.

With ``--global`` the certificate also records the free space and, per immobilizing squeezing
point-finger claim, a cage witness of its capture opening ``d+``; a claim may ask
``"capture": d`` (``d+ = d``), ``"caged": c`` (``c < d+``) or ``"converges": c``:
:mod:`exactcap.certificates.cages`. Per immobilizing stretching point-finger claim it records
a release witness of its release opening ``d-``; a claim may ask ``"release": d`` (``d- = d``)
or ``"held": c`` (``c > d-``): :mod:`exactcap.certificates.release`.

Claims with ``radius > 0`` are disc-finger claims: :mod:`exactcap.certificates.discs`.

All checks are exact (rationals, and square roots for disc fingers); floats appear only as
given in the claims.
"""

from __future__ import annotations

import hashlib
import json
from fractions import Fraction
from typing import Any

from exactcap._version import __version__
from exactcap.arithmetic.rationals import format_rational
from exactcap.certificates.cages import CageWitnesses, judge
from exactcap.certificates.claims import TYPES as _TYPES
from exactcap.certificates.claims import parse_claims
from exactcap.certificates.discs import DiscClaims
from exactcap.certificates.release import ReleaseWitnesses
from exactcap.errors import InputError
from exactcap.geometry.polygon import Orientation, Polygon

__all__ = ["canonical_polygon_hash", "certify", "content_hash", "parse_claims"]

FORMAT = 2
Point = tuple[Fraction, Fraction]


def canonical_polygon_hash(vertices: list[Point]) -> str:
    """SHA-256 of the exact vertex list as compact JSON of exact strings."""
    text = json.dumps(
        [[format_rational(x), format_rational(y)] for x, y in vertices], separators=(",", ":")
    )
    return hashlib.sha256(text.encode()).hexdigest()


def content_hash(certificate: dict[str, Any]) -> str:
    """SHA-256 of the certificate without its own hash field (integrity, not a signature)."""
    body = {k: v for k, v in certificate.items() if k != "certificate_sha256"}
    return hashlib.sha256(
        json.dumps(body, sort_keys=True, separators=(",", ":")).encode()
    ).hexdigest()


class _Geometry:
    """The witness expressions of the module docstring, on the user's exact vertex list."""

    def __init__(self, polygon: Polygon) -> None:
        self.v = list(polygon.vertices)
        self.n = len(self.v)
        self.s = 1 if polygon.orientation is Orientation.COUNTERCLOCKWISE else -1

    def d(self, j: int) -> Point:
        a, b = self.v[j % self.n], self.v[(j + 1) % self.n]
        return (b[0] - a[0], b[1] - a[1])

    def nu(self, j: int) -> Point:
        dx, dy = self.d(j)
        return (-self.s * dy, self.s * dx)

    def sub(self, i: int, k: int) -> Point:
        return (self.v[i][0] - self.v[k][0], self.v[i][1] - self.v[k][1])

    @staticmethod
    def cross(p: Point, q: Point) -> Fraction:
        return p[0] * q[1] - p[1] * q[0]

    @staticmethod
    def dot(p: Point, q: Point) -> Fraction:
        return p[0] * q[0] + p[1] * q[1]

    def turn(self, i: int) -> Fraction:
        return self.cross(self.d(i - 1), self.d(i))

    def concave(self, i: int) -> bool:
        return self.s * self.turn(i) < 0

    def cone(self, i: int, w: Point) -> dict[str, Any]:
        a, b = self.nu(i - 1), self.nu(i)
        c, x1, x2 = self.cross(a, b), self.cross(w, b), self.cross(a, w)
        return {"vertex": i, "c": format_rational(c), "x1": format_rational(x1),
                "x2": format_rational(x2), "inside": x1 * c > 0 and x2 * c > 0}  # fmt: skip

    def ray2(self, p: int, apex: int, through: int) -> Fraction:
        w, u = self.sub(p, apex), self.sub(through, apex)
        if self.dot(w, u) <= 0:
            return self.dot(w, w)
        return self.cross(u, w) ** 2 / self.dot(u, u)

    def line2(self, p: int, j: int) -> Fraction:
        d = self.d(j)
        return self.cross(d, self.sub(p, j)) ** 2 / self.dot(d, d)


def _bbox_diagonal2(vertices: list[Point]) -> Fraction:
    xs, ys = [x for x, _ in vertices], [y for _, y in vertices]
    return (max(xs) - min(xs)) ** 2 + (max(ys) - min(ys)) ** 2


def _segment2(point: Point, a: Point, b: Point) -> Fraction:
    ux, uy = b[0] - a[0], b[1] - a[1]
    wx, wy = point[0] - a[0], point[1] - a[1]
    t = min(Fraction(1), max(Fraction(0), (wx * ux + wy * uy) / (ux * ux + uy * uy)))
    px, py = a[0] + t * ux - point[0], a[1] + t * uy - point[1]
    return px * px + py * py


def _match(
    geometry: _Geometry, finger: Point, tol2: Fraction
) -> tuple[tuple[str, int] | None, str, Fraction]:
    """The feature a finger matches under the policy, a reason if none, and its distance^2."""
    v = geometry.v
    near_vertices = []
    for i, (x, y) in enumerate(v):
        d2 = (x - finger[0]) ** 2 + (y - finger[1]) ** 2
        if d2 <= tol2:
            near_vertices.append((i, d2))
    if len(near_vertices) == 1:
        return ("vertex", near_vertices[0][0]), "", near_vertices[0][1]
    if len(near_vertices) > 1:
        return (
            None,
            f"ambiguous: within tolerance of vertices {[i for i, _ in near_vertices]}",
            Fraction(0),
        )
    near_edges = []
    for j in range(geometry.n):
        d2 = _segment2(finger, v[j], v[(j + 1) % geometry.n])
        if d2 <= tol2:
            near_edges.append((j, d2))
    if len(near_edges) == 1:
        return ("edge", near_edges[0][0]), "", near_edges[0][1]
    if len(near_edges) > 1:
        return (
            None,
            f"ambiguous: within tolerance of edges {[j for j, _ in near_edges]}",
            Fraction(0),
        )
    return None, "no vertex or edge within tolerance", Fraction(0)


def _witnesses(
    geometry: _Geometry,
    claim: dict[str, Any],
    features: list[tuple[str, int]],
) -> dict[str, Any]:
    """Every deciding expression of the claim, exactly, and the verdict's checks; under
    ``"global"``, which whole-polygon witness the claim takes (``"cage"`` or ``"release"``,
    attached by :func:`_global_witnesses` once every claim is read)."""
    g, n = geometry, geometry.n
    kinds = sorted(f[0] for f in features)
    squeezing = claim["kind"] == "squeezing"
    checks: list[str] = []
    witnesses: dict[str, Any] = {"turns": [], "tests": {}}
    tests: dict[str, Any]
    vertices = [i for kind, i in features if kind == "vertex"]
    for i in vertices:
        witnesses["turns"].append(
            {"vertex": i, "turn": format_rational(g.turn(i)), "concave": g.concave(i)}
        )
    if kinds == ["vertex", "vertex"]:
        m, k = features[0][1], features[1][1]
        if m == k:
            raise InputError(f"grasp {claim['index']}: the two vertices are the same")
        w = g.sub(k, m)
        minus = (-w[0], -w[1])
        at_m, at_k = (w, minus) if squeezing else (minus, w)
        tests = {"cone_first": g.cone(m, at_m), "cone_second": g.cone(k, at_k)}
        equilibrium = tests["cone_first"]["inside"] and tests["cone_second"]["inside"]
        concave = [g.concave(m), g.concave(k)]
        actual_type = 1 if all(concave) else (5 if any(concave) else 6)
    elif kinds == ["edge", "vertex"]:
        m = next(i for kind, i in features if kind == "vertex")
        j = next(i for kind, i in features if kind == "edge")
        if j in (m, (m - 1) % n):
            raise InputError(f"grasp {claim['index']}: edge {j} is incident to vertex {m}")
        d = g.d(j)
        t, length2 = g.dot(g.sub(m, j), d), g.dot(d, d)
        side = g.s * g.cross(d, g.sub(m, j))
        nu = g.nu(j)
        tests = {
            "t": format_rational(t),
            "L": format_rational(length2),
            "side": format_rational(side),
            "cone": g.cone(m, (-nu[0], -nu[1])),
        }
        foot_inside = 0 < t < length2
        equilibrium = (
            foot_inside and bool(tests["cone"]["inside"]) and (side > 0 if squeezing else side < 0)
        )
        actual_type = 2 if g.concave(m) else 4
    else:
        a, b = features[0][1], features[1][1]
        da, db = g.d(a), g.d(b)
        t1, t2, length2 = g.dot(g.sub(b, a), da), g.dot(g.sub((b + 1) % n, a), da), g.dot(da, da)
        side = g.s * g.cross(da, g.sub(b, a))
        tests = {
            "cross": format_rational(g.cross(da, db)),
            "dot": format_rational(g.dot(da, db)),
            "t1": format_rational(t1),
            "t2": format_rational(t2),
            "L": format_rational(length2),
            "side": format_rational(side),
        }
        overlap = max(Fraction(0), min(t1, t2)) < min(length2, max(t1, t2))
        equilibrium = (g.cross(da, db) == 0 and g.dot(da, db) < 0 and overlap and a != b
                       and (side > 0 if squeezing else side < 0))  # fmt: skip
        actual_type = 3
    witnesses["tests"] = tests
    witnesses["type"] = actual_type
    if not equilibrium:
        why = "; ".join(_why_not(tests, claim["kind"])) or "the two features coincide"
        checks.append(f"not a strict {claim['kind']} equilibrium: {why}")
    elif actual_type != claim["type"]:
        checks.append(
            f"an equilibrium of type {actual_type} ({_TYPES[actual_type]}), "
            f"not type {claim['type']}"
        )
    immobilizing = (actual_type in (1, 2)) if squeezing else actual_type == 1
    if equilibrium and not immobilizing:
        checks.append(f"a {claim['kind']} grasp of type {actual_type} does not immobilize")
    if equilibrium and squeezing and actual_type in (1, 2):
        witnesses["interval"] = _interval(g, features, actual_type)
        opening = claim.get("opening")
        if opening is not None:
            lo, hi = opening
            lo2, hi2 = (
                Fraction(witnesses["interval"]["lo2"]),
                Fraction(witnesses["interval"]["hi2"]),
            )
            witnesses["opening"] = [format_rational(lo), format_rational(hi)]
            if not (0 <= lo <= hi):
                checks.append("the opening range is not 0 <= lo <= hi")
            elif lo * lo < lo2:
                checks.append(
                    f"the opening starts below |mn| (lo^2 = {format_rational(lo * lo)} < "
                    f"{witnesses['interval']['lo2']})"
                )
            elif hi * hi > hi2:
                checks.append(
                    f"the opening ends beyond D* (hi^2 = {format_rational(hi * hi)} > "
                    f"{witnesses['interval']['hi2']})"
                )
    elif claim.get("opening") is not None and not checks:
        checks.append("an opening range needs a squeezing grasp of type 1 or 2")
    cage_grasp = equilibrium and squeezing and actual_type in (1, 2) and claim["radius"] == 0
    release_grasp = equilibrium and not squeezing and actual_type == 1 and claim["radius"] == 0
    if cage_grasp or release_grasp:
        witnesses["global"] = "cage" if cage_grasp else "release"
    elif claim.get("question") is not None and not checks:
        checks.append(
            "a cage needs an immobilizing squeezing point-finger grasp of type 1 or 2"
            if squeezing
            else "a release needs an immobilizing stretching point-finger grasp of type 1"
        )
    witnesses["failures"] = checks
    return witnesses


def _cone_reason(label: str, cone: dict[str, Any]) -> str | None:
    if cone["inside"]:
        return None
    c, x1, x2 = Fraction(cone["c"]), Fraction(cone["x1"]), Fraction(cone["x2"])
    where = (
        "exactly on a bounding ray of"
        if 0 in (x1, x2) and (x1 * c >= 0 and x2 * c >= 0)
        else "outside"
    )
    return f"{label} is {where} the cone at vertex {cone['vertex']} (c = {c}, x1 = {x1}, x2 = {x2})"


def _why_not(tests: dict[str, Any], kind: str) -> list[str]:
    """The failing conditions of a candidate, with their exact values."""
    reasons: list[str] = []
    if "cone_first" in tests:
        for label, key in (("the direction at the first vertex", "cone_first"),
                           ("the direction at the second vertex", "cone_second")):  # fmt: skip
            reason = _cone_reason(label, tests[key])
            if reason:
                reasons.append(reason)
        return reasons
    side = Fraction(tests["side"])
    wanted_side = side > 0 if kind == "squeezing" else side < 0
    if "cone" in tests:
        t, length2 = Fraction(tests["t"]), Fraction(tests["L"])
        if t in (0, length2):
            reasons.append(f"the foot falls exactly on an end of the edge (t = {t}, L = {length2})")
        elif not 0 < t < length2:
            reasons.append(f"the foot falls outside the edge (t = {t}, L = {length2})")
        reason = _cone_reason("minus the edge's normal", tests["cone"])
        if reason:
            reasons.append(reason)
    elif Fraction(tests["cross"]) != 0:
        reasons.append(f"the edges are not parallel (cross = {tests['cross']})")
    elif Fraction(tests["dot"]) >= 0:
        reasons.append("the edges run the same way, not opposite")
    else:
        t1, t2, length2 = Fraction(tests["t1"]), Fraction(tests["t2"]), Fraction(tests["L"])
        if not max(Fraction(0), min(t1, t2)) < min(length2, max(t1, t2)):
            reasons.append(
                f"the edges' projections do not overlap (t1 = {t1}, t2 = {t2}, L = {length2})"
            )
    if not wanted_side:
        reasons.append(f"the other feature is on the wrong side (side = {side}, {kind})")
    return reasons


def _interval(g: _Geometry, features: list[tuple[str, int]], grasp_type: int) -> dict[str, Any]:
    n = g.n
    candidates: list[dict[str, Any]] = []
    if grasp_type == 1:
        m, k = features[0][1], features[1][1]
        for endpoint in ((k - 1) % n, (k + 1) % n):
            for through in ((m - 1) % n, (m + 1) % n):
                candidates.append(
                    {"endpoint": endpoint, "ray": [m, through], "d2": g.ray2(endpoint, m, through)}
                )
        for endpoint in ((m - 1) % n, (m + 1) % n):
            for through in ((k - 1) % n, (k + 1) % n):
                candidates.append(
                    {"endpoint": endpoint, "ray": [k, through], "d2": g.ray2(endpoint, k, through)}
                )
        w = g.sub(k, m)
        lo2 = g.dot(w, w)
    else:
        m = next(i for kind, i in features if kind == "vertex")
        j = next(i for kind, i in features if kind == "edge")
        for endpoint in (j, (j + 1) % n):
            for through in ((m - 1) % n, (m + 1) % n):
                candidates.append(
                    {"endpoint": endpoint, "ray": [m, through], "d2": g.ray2(endpoint, m, through)}
                )
        for neighbour in ((m - 1) % n, (m + 1) % n):
            candidates.append({"endpoint": neighbour, "line": j, "d2": g.line2(neighbour, j)})
        lo2 = g.line2(m, j)
    hi2 = min(c["d2"] for c in candidates)
    return {
        "lo2": format_rational(lo2),
        "hi2": format_rational(hi2),
        "attained_by": next(i for i, c in enumerate(candidates) if c["d2"] == hi2),
        "candidates": [{**c, "d2": format_rational(c["d2"])} for c in candidates],
    }


def certify(
    polygon: Polygon,
    claims: list[dict[str, Any]],
    *,
    polygon_sha256: str,
    grasps_sha256: str,
    tolerance: Fraction | None = None,
    cages: bool = False,
) -> dict[str, Any]:
    """The certificate of ``claims`` (from :func:`parse_claims`) on ``polygon``.

    ``cages`` (``--global``) adds the free space, a cage witness to every immobilizing
    squeezing point-finger claim (:mod:`exactcap.certificates.cages`) and a release witness to
    every immobilizing stretching one (:mod:`exactcap.certificates.release`); a claim asking a
    whole-polygon question needs it."""
    if polygon.merged_vertices:
        raise InputError("certificates need the polygon as given: do not merge collinear vertices")
    geometry = _Geometry(polygon)
    asking = [c["index"] for c in claims if c.get("question") is not None]
    if asking and not cages:
        raise InputError(
            f"grasp {asking[0]}: 'capture', 'caged', 'converges', 'release' and 'held' need "
            "--global"
        )
    cage_witnesses = CageWitnesses(polygon) if cages else None
    pending: list[tuple[str, dict[str, Any], dict[str, Any], list[tuple[str, int]]]] = []
    tol2 = (
        tolerance**2 if tolerance is not None else Fraction(1, 10**18) * _bbox_diagonal2(geometry.v)
    )
    entries = []
    disc_claims: DiscClaims | None = None
    for claim in claims:
        entry: dict[str, Any] = {
            "index": claim["index"],
            "id": claim["id"],
            "claimed_type": claim["type"],
            "kind": claim["kind"],
        }
        if claim["radius"] != 0:
            entry["radius"] = format_rational(claim["radius"])
        if claim.get("question") is not None:
            entry["question"] = {k: format_rational(v) for k, v in claim["question"].items()}
        failures: list[str] = []
        if claim["radius"] != 0:
            if claim["radius"] < 0:
                raise InputError(f"grasp {claim['index']}: the radius must not be negative")
            disc_claims = disc_claims or DiscClaims(polygon)
            fields, failures = disc_claims.entry(claim, tol2)
            if claim.get("question") is not None:
                failures.append("a whole-polygon question needs point fingers (radius 0)")
            entry.update(fields)
            entry["verdict"] = "fails" if failures else "holds"
            entry["reasons"] = failures
            entries.append(entry)
            continue
        features = claim.get("features")
        if features is None:
            matches = []
            resolved = []
            for finger, given in zip(claim["fingers"], claim["fingers_given"], strict=True):
                feature, why, d2 = _match(geometry, finger, tol2)
                record: dict[str, Any] = {
                    "finger": [format_rational(finger[0]), format_rational(finger[1])]
                }
                if feature is None:
                    failures.append(f"finger {given} matches nothing: {why}")
                else:
                    record.update({feature[0]: feature[1], "d2": format_rational(d2)})
                    resolved.append(feature)
                matches.append(record)
            entry["matches"] = matches
            features = resolved if not failures else None
        for kind, index in features or []:
            limit = geometry.n
            if not 0 <= index < limit:
                raise InputError(
                    f"grasp {claim['index']}: {kind} {index} does not exist (0..{limit - 1})"
                )
        if features is not None:
            if sorted(kind for kind, _ in features) == ["edge", "vertex"]:
                features = sorted(features, key=lambda f: f[0] != "vertex")  # vertex first
            entry["features"] = [{kind: index} for kind, index in features]
            witnesses = _witnesses(geometry, claim, features)
            if claim.get("fingers") is not None:
                failures += _finger_positions(geometry, claim, features, witnesses, tol2)
            failures += witnesses.pop("failures")
            whole = witnesses.pop("global", None)
            if whole is not None and cages:
                pending.append((whole, entry, claim, features))
            entry["witnesses"] = witnesses
        entry["verdict"] = "fails" if failures else "holds"
        entry["reasons"] = failures
        entries.append(entry)
    if cage_witnesses is not None:
        _global_witnesses(cage_witnesses, pending)
    certificate: dict[str, Any] = {
        "certificate": "exactcap grasp certificate",
        "format": FORMAT,
        "tool": {"name": "exactcap", "version": __version__},
        "inputs": {"polygon_sha256": polygon_sha256, "grasps_sha256": grasps_sha256},
        "polygon": {
            "vertices": [[format_rational(x), format_rational(y)] for x, y in geometry.v],
            "canonical_sha256": canonical_polygon_hash(geometry.v),
            "orientation": polygon.orientation.value,
        },
        "tolerance": {
            "given": None if tolerance is None else format_rational(tolerance),
            "squared": format_rational(tol2),
        },
        **({"free_space": cage_witnesses.free_space()} if cage_witnesses else {}),
        "claims": entries,
        "summary": {
            "claims": len(entries),
            "hold": sum(e["verdict"] == "holds" for e in entries),
            "fail": sum(e["verdict"] == "fails" for e in entries),
        },
    }
    certificate["certificate_sha256"] = content_hash(certificate)
    return certificate


def _global_witnesses(
    cages: CageWitnesses,
    pending: list[tuple[str, dict[str, Any], dict[str, Any], list[tuple[str, int]]]],
) -> None:
    """Attach each pending claim's cage or release witness and judge its question on it:
    one capture sweep for all the cage claims, one release sweep for all the release claims
    (the witnesses, hence the certificate's bytes, are those of one sweep per claim)."""
    releases = ReleaseWitnesses(cages.ring, cages.cover.triangulation)
    cages.prepare([features for whole, _, _, features in pending if whole == "cage"])
    releases.prepare([features for whole, _, _, features in pending if whole == "release"])
    for whole, entry, claim, features in pending:
        question = claim.get("question")
        if whole == "cage":
            witness = cages.witness(features, convergence="converges" in (question or {}))
        else:
            witness = releases.witness(features)
        entry["witnesses"][whole] = witness
        if question is not None:
            entry["reasons"] += judge(question, witness)
            entry["verdict"] = "fails" if entry["reasons"] else "holds"


def _finger_positions(
    g: _Geometry,
    claim: dict[str, Any],
    features: list[tuple[str, int]],
    witnesses: dict[str, Any],
    tol2: Fraction,
) -> list[str]:
    """A finger matched to an edge of a type-2/4 claim must sit at the foot (within tol)."""
    if witnesses["type"] not in (2, 4) or sorted(f[0] for f in features) != ["edge", "vertex"]:
        return []
    m = next(i for kind, i in features if kind == "vertex")
    j = next(i for kind, i in features if kind == "edge")
    d = g.d(j)
    t = g.dot(g.sub(m, j), d) / g.dot(d, d)
    foot = (g.v[j][0] + t * d[0], g.v[j][1] + t * d[1])
    failures = []
    for finger in claim["fingers"]:
        if _segment2(finger, g.v[j], g.v[(j + 1) % g.n]) <= tol2 and (
            (finger[0] - g.v[m][0]) ** 2 + (finger[1] - g.v[m][1]) ** 2 > tol2
        ):
            gap = (finger[0] - foot[0]) ** 2 + (finger[1] - foot[1]) ** 2
            if gap > tol2:
                failures.append(
                    f"the finger on edge {j} is not at the equilibrium point "
                    f"({format_rational(foot[0])}, {format_rational(foot[1])}): "
                    f"distance^2 {format_rational(gap)}"
                )
    return failures
