"""Disc-finger claims: verdicts of the exact disc analysis, re-checked by the verifier's own
square-root arithmetic.

Hand-checked case, the notched rectangle at r = 1/10. The notch apex (5, 1) has edges along
(1, 1) and (1, -1); their offsets by r meet on the bisector x = 5, r / sin(45 deg) = r sqrt(2)
below the apex: (5, 1 - sqrt(2)/10); the top one is (5, 5 + sqrt(2)/10). So
``|mn| = 4 + sqrt(2)/5`` and ``lo2 = 402/25 + 8 sqrt(2)/5``. The offset of edge 1 ends at the
arc of the convex vertex (4, 0): e = (4 + sqrt(2)/20, -sqrt(2)/20); from the top corner along
the ray (1, 1) (back along edge 6) the offset e - c = (-1 + sqrt(2)/20, -5 - 3 sqrt(2)/20) has
a negative dot product, so the candidate is ``|e - c|^2 = 521/20 + 7 sqrt(2)/5`` (D* = 5.294...),
the least of the eight (the shape is symmetric).
"""

from __future__ import annotations

import copy
import json
import math
import random
from fractions import Fraction
from typing import Any

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from exactcap import Polygon, analyse_disc
from exactcap.arithmetic.surds import SqrtTower
from exactcap.certificates.certify import certify, content_hash, parse_claims
from exactcap.certificates.verify import Root
from exactcap.inputs.exact_json import parse_json
from exactcap.strategies import notched_rectangles, star_polygons
from exactcap.verify import VerificationError, verify
from tests.certificates.test_certificates import leaves, mutations, set_leaf

NOTCHED = [(0, 0), (4, 0), (5, 1), (6, 0), (10, 0), (10, 6), (6, 6), (5, 5), (4, 6), (0, 6)]
LAMBDA = [(0, 0), (4, 0), (5, 1), (6, 0), (10, 0), (10, 6), (0, 6)]
ROOT2 = math.sqrt(2)


def disc_certificate(vertices: Any, raw: list[dict[str, Any]]) -> dict[str, Any]:
    claims, _ = parse_claims(parse_json(json.dumps({"grasps": raw})))
    polygon = vertices if isinstance(vertices, Polygon) else Polygon(vertices)
    certificate = certify(polygon, claims, polygon_sha256="0" * 64, grasps_sha256="0" * 64)
    return json.loads(json.dumps(certificate))


def value(terms: list[Any]) -> Root:
    return Root.read(terms)


def acceptance_claims(r: str, opening: list[str]) -> list[dict[str, Any]]:
    if r == "1/10":
        bottom, top = 1 - ROOT2 / 10, 5 + ROOT2 / 10
    else:  # r = 2: arc-arc corners (5, -sqrt 3) and (5, 6 + sqrt 3)
        bottom, top = -math.sqrt(3), 6 + math.sqrt(3)
    return [
        {"type": 1, "radius": r, "fingers": [[5.0, bottom], [5.0, top]], "opening": opening},
        {"type": 1, "radius": r, "features": [{"vertex": 2}, {"vertex": 7}]},
        {"type": 1, "radius": r, "features": [{"vertex": 2}, {"vertex": 8}]},  # wrong corner
        {"type": 2, "radius": r, "features": [{"vertex": 2}, {"vertex": 7}]},  # wrong type
        {"type": 1, "radius": r, "fingers": [[5.0, bottom], [5.0, top]], "opening": [4, 5]},
        {"type": 1, "radius": r, "features": [{"vertex": 2}, {"vertex": 7}], "opening": [4.3, 5.3]},
    ]


def test_acceptance_at_r_one_tenth() -> None:
    """Float finger centres match the offset vertices; the opening [4.2829, 5.29] lies in
    [4 + sqrt(2)/5, D*] = [4.28284..., 5.29432...]; [4, 5] starts below |mn|, [4.3, 5.3]
    ends beyond D*; vertex 8 is convex (no offset vertex); type 2 is the wrong type."""
    certificate = disc_certificate(NOTCHED, acceptance_claims("1/10", ["4.2829", "5.29"]))
    assert verify(certificate).startswith("certificate verified: 6 claims, 2 hold")
    claims = certificate["claims"]
    assert [c["verdict"] for c in claims] == ["holds", "holds", "fails", "fails", "fails", "fails"]
    first = claims[0]
    assert [m["vertex"] for m in first["matches"]] == [2, 7]
    interval = first["witnesses"]["interval"]
    assert (
        value(interval["lo2"]) - Root(Fraction(402, 25)) - Root({(2,): Fraction(8, 5)})
    ).sign() == 0
    assert (
        value(interval["hi2"]) - Root(Fraction(521, 20)) - Root({(2,): Fraction(7, 5)})
    ).sign() == 0
    corner = first["witnesses"]["corners"][0]
    assert (value(corner[1]) - 1 + Root({(2,): Fraction(1, 10)})).sign() == 0
    assert "vertex 8 names no offset vertex" in claims[2]["reasons"][0]
    assert "a type-1 grasp, not type 2" in claims[3]["reasons"][0]
    assert "starts below |mn| = 4 + sqrt(2)/5" in claims[4]["reasons"][0]
    assert "ends beyond D*" in claims[5]["reasons"][0]


def test_acceptance_at_r_two_is_not_covered() -> None:
    """At r = 2 the disc no longer fits the notches: the fingers sit at arc-arc corners
    (5, -sqrt 3) and (5, 6 + sqrt 3), lo = 6 + 2 sqrt 3 = 9.46...; an opening above lo fails
    as "not covered"; without one the claim fails as outside the certificates' scope."""
    raw = acceptance_claims("2", [9.5, 10])
    certificate = disc_certificate(NOTCHED, [raw[0], {**raw[0], "opening": None}])
    verify(certificate)
    reasons = [c["reasons"] for c in certificate["claims"]]
    assert "'not covered'" in reasons[0][0]
    assert "offset vertices only: arc-arc corner" in reasons[1][0]
    assert all(c["verdict"] == "fails" for c in certificate["claims"])


def test_cli_round_trip(tmp_path: Any) -> None:
    from exactcap.cli import main

    grasps = tmp_path / "discs.json"
    grasps.write_text(
        json.dumps({"radius": "1/10", "grasps": acceptance_claims("1/10", ["4.2829", "5.29"])[:2]})
    )
    out = tmp_path / "cert.json"
    assert main(["certify", "examples/notched-rectangle.json", str(grasps), "-o", str(out)]) == 0
    assert main(["verify", str(out)]) == 0


@st.composite
def root_values(draw: Any) -> tuple[dict[tuple[int, ...], Fraction], list[int]]:
    radicands = draw(
        st.lists(st.sampled_from([2, 3, 5, 6, 8, 12]), min_size=1, max_size=3, unique=True)
    )
    terms: dict[tuple[int, ...], Fraction] = {}
    for size in range(len(radicands) + 1):
        for monomial in _subsets(sorted(radicands), size):
            terms[monomial] = Fraction(draw(st.integers(-30, 30)), draw(st.integers(1, 9)))
    return terms, radicands


def _subsets(items: list[int], size: int) -> list[tuple[int, ...]]:
    from itertools import combinations

    return list(combinations(items, size))


@settings(max_examples=300, deadline=None)
@given(root_values())
def test_root_sign_agrees_with_the_library_surds(drawn: Any) -> None:
    """The verifier's sign (integer squaring) against the library's tower (another method,
    interval filter and exact fallback), with dependent radicands (2, 8, 12, 3, 6) on purpose."""
    terms, _ = drawn
    tower = SqrtTower()
    total = tower(0)
    for monomial, coefficient in terms.items():
        product = tower(coefficient)
        for r in monomial:
            product = product * tower.sqrt(r)
        total = total + product
    assert Root(terms).sign() == total.sign()


def test_root_sign_of_hidden_zeros() -> None:
    """``sqrt(8) - 2 sqrt(2) = 0`` and ``sqrt(6) - sqrt(2) sqrt(3) = 0``: zero, not a sign."""
    assert (Root({(8,): Fraction(1)}) - Root({(2,): Fraction(2)})).sign() == 0
    assert (Root({(6,): Fraction(1)}) - Root({(2, 3): Fraction(1)})).sign() == 0
    assert (Root({(2,): Fraction(1)}) - Fraction(141421356, 10**8)).sign() == 1


def type1_claims(polygon: Polygon, r: Fraction) -> list[dict[str, Any]]:
    """A features claim for every grasp of the analysis at two offset vertices (type 1) or
    an offset vertex and an edge's offset (type 2)."""
    analysis = analyse_disc(polygon, r)
    boundary = analysis.boundary
    by_index = {c.index: c for c in boundary.corners}
    raw = []
    for grasp in analysis.grasps:
        if grasp.type == 2:
            vertex = boundary.corner_vertex(by_index[grasp.first])
            kind, edge = boundary.piece_key(grasp.second)
            if vertex is not None and kind == "edge":
                raw.append({"type": 2, "radius": str(r),
                            "features": [{"vertex": vertex}, {"edge": edge}]})  # fmt: skip
            continue
        vertices = [boundary.corner_vertex(by_index[i]) for i in (grasp.first, grasp.second)]
        if None not in vertices:
            raw.append({"type": 1, "kind": grasp.kind, "radius": str(r),
                        "features": [{"vertex": v} for v in vertices]})  # fmt: skip
    return raw


@settings(max_examples=30, deadline=None, suppress_health_check=list(HealthCheck))
@given(
    notched_rectangles() | star_polygons(max_vertices=8), st.sampled_from(["1/10", "1/4", "1/2"])
)
def test_verdicts_agree_with_the_disc_analysis(vertices: Any, radius: str) -> None:
    """Every type-1 grasp the disc analysis finds at two offset vertices holds (with
    witnesses when its pieces are whole offset edges) and the verifier recomputes it; random
    pairs of concave vertices that are no grasp fail; everything verifies."""
    polygon = Polygon(vertices)
    r = Fraction(radius)
    found = type1_claims(polygon, r)
    concave = [i for i in range(len(vertices)) if _concave(vertices, i)]
    rng = random.Random(len(vertices))
    extra = []
    for _ in range(3):
        if len(concave) >= 2:
            a, b = rng.sample(concave, 2)
            extra.append({"type": 1, "radius": radius, "features": [{"vertex": a}, {"vertex": b}]})
    certificate = disc_certificate(polygon, found + extra)
    verify(certificate)
    known = {(c.get("kind", "squeezing"), _places(c)) for c in found}
    for claim, entry in zip(found + extra, certificate["claims"], strict=True):
        key = (claim.get("kind", "squeezing"), _places(claim))
        if claim in found:
            assert entry["verdict"] == "holds" or "cut by another part" in entry["reasons"][0]
        elif key not in known and (key[0], key[1][::-1]) not in known:
            assert entry["verdict"] == "fails"


def _places(claim: dict[str, Any]) -> tuple[tuple[str, int], ...]:
    return tuple(next(iter(f.items())) for f in claim["features"])


def _concave(vertices: Any, i: int) -> bool:
    n = len(vertices)
    area = sum(
        vertices[k][0] * vertices[(k + 1) % n][1] - vertices[(k + 1) % n][0] * vertices[k][1]
        for k in range(n)
    )
    (ax, ay), (bx, by), (cx, cy) = vertices[i - 1], vertices[i], vertices[(i + 1) % n]
    turn = (bx - ax) * (cy - by) - (by - ay) * (cx - bx)
    return turn * area < 0


def test_every_disc_mutation_is_rejected() -> None:
    """Every leaf of the disc witnesses and matches changed, the hash recomputed as a
    forger would: the verifier rejects each (a term's coefficient +-1, a radicand +-1, an
    index, a flag)."""
    certificates = [  # one claim each: a mutation re-checks only the claim it changes
        disc_certificate(NOTCHED, acceptance_claims("1/10", ["4.2829", "5.29"])[:1]),
        disc_certificate(LAMBDA, [
            {"type": 2, "radius": "1/10", "features": [{"vertex": 2}, {"edge": 5}],
             "opening": ["5.25", "6.1"]}]),
        disc_certificate([NOTCHED[0], *NOTCHED[:0:-1]], [
            {"type": 1, "radius": "1/4", "features": [{"vertex": 8}, {"vertex": 3}],
             "opening": ["4.5", "5"]}]),
    ]  # fmt: skip
    total = 0
    for certificate in certificates:
        verify(certificate)
        for number, entry in enumerate(certificate["claims"]):
            if "witnesses" not in entry:
                continue  # a failing claim outside the verifier's scope: nothing to recompute
            for path, old in leaves(entry):
                if path[0] not in ("witnesses", "matches", "features") or "finger" in path:
                    continue
                if path[0] == "witnesses" and path[1] == "opening":
                    continue  # the claim's own input
                for new in mutations(old):
                    mutated = copy.deepcopy(certificate)
                    set_leaf(mutated["claims"][number], path, new)
                    mutated["certificate_sha256"] = content_hash(mutated)
                    total += 1
                    with pytest.raises(VerificationError):
                        verify(mutated)
    assert total >= 300, total


def test_disc_certificates_match_the_schema() -> None:
    import jsonschema

    from tests.certificates.test_certificates import SCHEMAS

    certificate = disc_certificate(NOTCHED, acceptance_claims("1/10", ["4.2829", "5.29"]))
    schema = json.loads((SCHEMAS / "certificate.schema.json").read_text())
    jsonschema.validate(certificate, schema)
    broken = copy.deepcopy(certificate)
    broken["claims"][0]["witnesses"]["corners"][0][0] = [["5", [1]]]  # radicand 1
    with pytest.raises(jsonschema.ValidationError):
        jsonschema.validate(broken, schema)


def test_both_fingers_matched_to_one_corner_is_rejected() -> None:
    """A forger who records the second finger as matched to the first corner (so that the
    second corner is tied to no finger) is caught even with the hash recomputed."""
    certificate = disc_certificate(NOTCHED, acceptance_claims("1/10", ["4.2829", "5.29"])[:1])
    verify(certificate)
    forged = copy.deepcopy(certificate)
    matches = forged["claims"][0]["matches"]
    matches[1] = copy.deepcopy(matches[0])
    forged["certificate_sha256"] = content_hash(forged)
    with pytest.raises(VerificationError, match="not matched to the two corners"):
        verify(forged)


def test_type_two_at_the_lambda_notch() -> None:
    """Lambda notch at r = 1/10: the corner (5, 1 - sqrt(2)/10) and the offset of the top
    edge 5, the line y = 61/10: the foot is (5, 61/10), ``|mn| = 51/10 + sqrt(2)/10``; the
    far end of edge 1's offset, (4 + sqrt(2)/20, -sqrt(2)/20), is 61/10 + sqrt(2)/20 from
    that line, the least candidate: D* = 61/10 + sqrt(2)/20 = 6.17..."""
    raw = [
        {"type": 2, "radius": "1/10", "features": [{"edge": 5}, {"vertex": 2}],
         "opening": ["5.25", "6.1"]},
        {"type": 2, "radius": "1/10", "features": [{"vertex": 2}, {"edge": 5}],
         "opening": ["5.2", "6.1"]},
        {"type": 2, "radius": "1/10", "features": [{"vertex": 2}, {"edge": 4}]},
    ]  # fmt: skip
    certificate = disc_certificate(LAMBDA, raw)
    verify(certificate)
    first, low, wrong = certificate["claims"]
    assert first["verdict"] == "holds" and first["features"] == [{"vertex": 2}, {"edge": 5}]
    hi = Root(Fraction(61, 10)) + Root({(2,): Fraction(1, 20)})
    assert (value(first["witnesses"]["interval"]["hi2"]) - hi * hi).sign() == 0
    assert "starts below |mn| = 51/10 + sqrt(2)/10" in low["reasons"][0]
    assert wrong["verdict"] == "fails" and "type-2 grasp" in wrong["reasons"][0]
