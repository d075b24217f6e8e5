"""Cage certificates (``certify --global``): the capture opening d+ re-checked on its own.

Hand-checked case, the notched rectangle ``[0,10] x [0,6]`` with V-notches to (5, 1) and
(5, 5): the grasp at vertices 2 and 7 has fingers 4 apart. Its capture opening is 6, the
rectangle's height: at opening 6 the fingers can sit at (0, 0) and (0, 6), on the left
side, and close together left of it; below 6 every way out needs the fingers to pass round
the polygon, and the polygon is nowhere thinner than 6 between them (the global sweep and
``exactcap analyse --global`` give 36 too). So "caged below 6" holds, "caged at 6" and "caged
at 6.01" fail.
"""

from __future__ import annotations

import copy
import json
import math
from collections.abc import Callable
from fractions import Fraction
from pathlib import Path
from typing import Any

import jsonschema
import pytest
from hypothesis import HealthCheck, given, settings

from exactcap import Polygon, analyse, global_results
from exactcap.certificates.certify import certify, content_hash, parse_claims
from exactcap.cli import main
from exactcap.errors import InputError
from exactcap.inputs.exact_json import parse_json
from exactcap.inputs.polygon_files import load_polygon
from exactcap.strategies import notched_rectangles, star_polygons
from exactcap.verify import VerificationError, verify
from tests.certificates.test_certificates import SCHEMAS, leaves, mutations, set_leaf
from tests.helpers import ROOT

NOTCHED = [(0, 0), (4, 0), (5, 1), (6, 0), (10, 0), (10, 6), (6, 6), (5, 5), (4, 6), (0, 6)]
CAGE_CLAIMS = ROOT / "examples" / "notched-rectangle.cage.grasps.json"


def cage_certificate(vertices: Any, document: dict[str, Any]) -> dict[str, Any]:
    """The --global certificate of the claims, as JSON would carry it."""
    claims, tolerance = parse_claims(document)
    certificate = certify(
        vertices if isinstance(vertices, Polygon) else Polygon(vertices),
        claims,
        polygon_sha256="0" * 64,
        grasps_sha256="0" * 64,
        tolerance=tolerance,
        cages=True,
    )
    return json.loads(json.dumps(certificate))


def notched_document() -> dict[str, Any]:
    return parse_json(CAGE_CLAIMS.read_text())


def test_notched_rectangle_acceptance(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    out = tmp_path / "cage.json"
    code = main(["certify", "examples/notched-rectangle.json", str(CAGE_CLAIMS), "--global",
                 "-o", str(out)])  # fmt: skip
    assert code == 1  # the example lists failing claims on purpose
    printed = capsys.readouterr().out
    assert "claim 0 (best grasp: d+ = 6): holds" in printed
    assert "claim 1 (float fingers, caged just below d+): holds" in printed
    assert "not caged at 601/100: the part can escape at d+ = 6" in printed
    assert "not caged at 6: the part can escape at d+ = 6 (opening^2 = 36 >= 36)" in printed
    assert "a squeezing grasp of type 6 does not immobilize" in printed
    assert main(["verify", str(out)]) == 0
    certificate = json.loads(out.read_text())
    cage = certificate["claims"][0]["witnesses"]["cage"]
    assert cage["d2"] == "36" and cage["fingers"] == [["5", "1"], ["5", "5"]]
    assert min(Fraction(link["d2"]) for link in cage["leaving"]) == 36
    assert max(Fraction(link["d2"]) for link in cage["escape"]) == 36
    jsonschema.validate(certificate, json.loads((SCHEMAS / "certificate.schema.json").read_text()))
    jsonschema.validate(
        json.loads(CAGE_CLAIMS.read_text()),
        json.loads((SCHEMAS / "grasps.schema.json").read_text()),
    )


def test_questions_need_global(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    out = tmp_path / "c.json"
    code = main(["certify", "examples/notched-rectangle.json", str(CAGE_CLAIMS), "-o", str(out)])
    assert code == 2 and not out.exists()
    message = "grasp 0: 'capture', 'caged', 'converges', 'release' and 'held' need --global"
    assert message in capsys.readouterr().err


@pytest.mark.parametrize(
    ("claim", "message"),
    [
        ({"capture": 6, "caged": 5}, "at most one of"),
        ({"caged": -1}, "must not be negative"),
        ({"capture": "x"}, "grasp 0: capture"),
    ],
)
def test_bad_questions(claim: dict[str, Any], message: str) -> None:
    raw = {"type": 1, "features": [{"vertex": 2}, {"vertex": 7}], **claim}
    with pytest.raises(InputError, match=message):
        parse_claims({"grasps": [raw]})


def test_format_1_grasp_lists_ask_no_questions() -> None:
    raw = {"type": 1, "features": [{"vertex": 2}, {"vertex": 7}], "capture": 6}
    with pytest.raises(InputError, match="unknown key 'capture'"):
        parse_claims({"format": 1, "grasps": [raw]})
    with pytest.raises(InputError, match="'format' of a grasp list is 1 or 2"):
        parse_claims({"format": 3, "grasps": [raw]})


def test_format_1_certificates_still_verify() -> None:
    """Certificates written by the format-1 certify (before cages) verify unchanged."""
    for path in sorted((ROOT / "tests" / "certificates" / "data").glob("format1-*.json")):
        certificate = json.loads(path.read_text())
        assert certificate["format"] == 1
        assert verify(certificate).startswith("certificate verified")
        certificate["free_space"] = {"vertices": [], "polygon_vertices": [], "triangles": []}
        certificate["certificate_sha256"] = content_hash(certificate)
        with pytest.raises(VerificationError, match="format 1 certificate has no free space"):
            verify(certificate)


def capture_by_sweep(vertices: Any) -> dict[frozenset[tuple[str, int]], Fraction]:
    """``d+^2`` of every ranked grasp from the library's sweep (the merge tree)."""
    analysis = analyse(Polygon(vertices))
    openings = global_results(analysis).squeezing
    out = {}
    for grasp, opening in zip(analysis.ranked, openings, strict=True):
        key = frozenset(
            ("vertex" if type(f).__name__ == "VertexFeature" else "edge", f.index)
            for f in grasp.features
        )
        out[key] = opening.capture.squared
    return out


def root_bounds(squared: Fraction) -> tuple[Fraction, Fraction]:
    """Rationals ``lo <= sqrt(squared) < hi``, ``hi = lo + 1/1000``."""
    lo = Fraction(math.isqrt(math.floor(squared * 10**6)), 1000)
    return lo, lo + Fraction(1, 1000)


@settings(max_examples=40, deadline=None, suppress_health_check=list(HealthCheck))
@given(notched_rectangles() | star_polygons(max_vertices=9))
def test_cage_witnesses_agree_with_the_sweep_and_verify(vertices: Any) -> None:
    """Every immobilizing grasp gets a witness whose d+ is the merge tree's (the witness is
    built by breadth-first search, the sweep by union-find), the paper's D* is at most d+
    (paper interval inside the capture interval), and the verifier accepts it. Questions
    just below and just above d+ get the verdicts exact comparison gives."""
    swept = capture_by_sweep(vertices)
    raw = []
    for key, value in swept.items():
        features = [{k: i} for k, i in sorted(key, key=lambda f: f[0] != "vertex")]
        grasp_type = 1 if all(k == "vertex" for k, _ in key) else 2
        lo, hi = root_bounds(value)
        for question in ({"caged": str(lo)}, {"caged": str(hi)}, {"capture": str(lo)}):
            raw.append({"type": grasp_type, "features": features, **question})
    certificate = cage_certificate(vertices, {"grasps": raw})
    verify(certificate)
    for claim, entry in zip(raw, certificate["claims"], strict=True):
        cage = entry["witnesses"]["cage"]
        d2 = Fraction(cage["d2"])
        assert d2 == swept[frozenset((k, i) for f in claim["features"] for k, i in f.items())]
        interval = entry["witnesses"]["interval"]
        assert Fraction(interval["lo2"]) < Fraction(interval["hi2"]) <= d2
        asked = Fraction(next(iter(entry["question"].values())))
        holds = asked**2 < d2 if "caged" in claim else asked**2 == d2
        assert entry["verdict"] == ("holds" if holds else "fails"), entry["reasons"]


def rehash(certificate: dict[str, Any]) -> dict[str, Any]:
    """A forger's last step: recompute the integrity hash."""
    certificate["certificate_sha256"] = content_hash(certificate)
    return certificate


def cage_of(certificate: dict[str, Any], claim: int = 0) -> dict[str, Any]:
    return certificate["claims"][claim]["witnesses"]["cage"]


def rejected(certificate: dict[str, Any], match: str = "") -> None:
    with pytest.raises(VerificationError, match=match):
        verify(rehash(certificate))


def test_structural_forgeries_are_rejected() -> None:
    base = cage_certificate(NOTCHED, notched_document())
    verify(base)
    forged = copy.deepcopy(base)  # drop a leaving link
    del cage_of(forged)["leaving"][0]
    rejected(forged, "leaving")
    forged = copy.deepcopy(base)  # drop a piece of the component
    cage_of(forged)["component"].remove(next(p for p in cage_of(forged)["component"]
                                              if p != cage_of(forged)["piece"]))  # fmt: skip
    rejected(forged, "leaving")
    forged = copy.deepcopy(base)  # the escape stops short of touching triangles
    cage_of(forged)["escape"].pop()
    rejected(forged, "does not reach the diagonal")
    forged = copy.deepcopy(base)  # a smaller d+ with the verdicts it would give
    cage_of(forged)["d2"] = "35"
    rejected(forged, "> d2")
    forged = copy.deepcopy(base)  # "caged at 6.01" made to hold: d+^2 raised past 6.01^2
    for claim in forged["claims"][:4]:
        claim["witnesses"]["cage"]["d2"] = "37"
    forged["claims"][2]["verdict"], forged["claims"][2]["reasons"] = "holds", []
    forged["summary"] = {"claims": 5, "hold": 3, "fail": 2}
    rejected(forged, "leaves the component below d2")


def test_a_component_reaching_the_diagonal_is_rejected() -> None:
    """The component at level d+ itself (links <= 36) holds touching triangles: a forger
    who offers it as the cage (with its true leaving links) is caught."""
    base = cage_certificate(NOTCHED, notched_document())
    cage = cage_of(base)
    forged = copy.deepcopy(base)
    wider = {tuple(p) for p in cage["component"]}
    for link in cage["escape"]:
        moved, fixed = link["moved"], link["fixed"]
        wider.add(tuple(sorted((moved[1], fixed))))
    cage_of(forged)["component"] = [list(p) for p in sorted(wider)]
    rejected(forged, "holds a diagonal configuration")


def test_symmetric_copies_certify_the_same_opening() -> None:
    """Metamorphic: the clockwise list, a mirror image (also clockwise) and a copy scaled
    by 3/2 (d+ times 3/2, d+^2 times 9/4) give the same verdicts and the scaled d+^2, and
    all verify (the free space's hole runs the other way for a clockwise list)."""
    document = notched_document()
    base = cage_certificate(NOTCHED, document)
    k = Fraction(3, 2)
    copies = {
        "clockwise": ([NOTCHED[0], *NOTCHED[:0:-1]], {2: 8, 7: 3}, Fraction(1)),
        "mirror": ([(-x, y) for x, y in NOTCHED], {}, Fraction(1)),
        "scaled": ([(k * x, k * y) for x, y in NOTCHED], {}, k),
    }
    for name, (vertices, renumber, factor) in copies.items():
        moved = copy.deepcopy(document)
        for claim in moved["grasps"]:
            if "fingers" in claim:
                claim["features"] = [{"vertex": 2}, {"vertex": 7}]
                del claim["fingers"]
            claim["features"] = [
                {"vertex": renumber.get(int(f["vertex"]), int(f["vertex"]))}
                for f in claim["features"]
            ]
            for key in ("capture", "caged"):
                if key in claim:
                    claim[key] = str(Fraction(str(claim[key])) * factor)
        certificate = cage_certificate(vertices, moved)
        verify(certificate)
        for mine, theirs in zip(certificate["claims"], base["claims"], strict=True):
            assert mine["verdict"] == theirs["verdict"], name
            if "cage" in theirs["witnesses"]:
                ratio = Fraction(cage_of_entry(mine)["d2"]) / Fraction(cage_of_entry(theirs)["d2"])
                assert ratio == factor**2, name


def cage_of_entry(entry: dict[str, Any]) -> dict[str, Any]:
    return entry["witnesses"]["cage"]


LAMBDA = ROOT / "examples" / "lambda-notch.json"


def mutation_certificates() -> list[dict[str, Any]]:
    """Cage certificates: the notched rectangle (both orientations) and the lambda notch
    (a type-2 grasp: a finger at the foot on an edge)."""
    lam_claims = parse_json((ROOT / "examples" / "lambda-notch.grasps.json").read_text())
    return [
        cage_certificate(NOTCHED, notched_document()),
        cage_certificate([NOTCHED[0], *NOTCHED[:0:-1]], {"grasps": [
            {"type": 1, "features": [{"vertex": 8}, {"vertex": 3}], "capture": 6}]}),
        cage_certificate(load_polygon(LAMBDA), lam_claims),
        cage_certificate(load_polygon(OVERHANG), {"grasps": OVERHANG_CLAIMS[:2]}),
    ]  # fmt: skip


#: Leaves a mutation may change without making a fact false are none in the cage parts;
#: outside them the format-1 list applies (claims' own inputs, text, the hash).
INFORMATIONAL = {"tool", "inputs", "id", "reasons", "claimed_type", "opening", "kind", "given",
                 "finger", "format", "question"}  # fmt: skip


def rejected_mutations(
    certificates: list[dict[str, Any]], changed: Callable[[tuple[Any, ...]], bool]
) -> int:
    """Change every leaf whose path ``changed`` picks, in each (verified) certificate, in
    every way :func:`mutations` gives, re-hash as a forger would, and assert the verifier
    rejects each; the number of changes."""
    total = 0
    for certificate in certificates:
        assert verify(certificate)
        for path, value in leaves(certificate):
            if not changed(path):
                continue
            for new in mutations(value):
                if new == value:
                    continue
                mutated = copy.deepcopy(certificate)
                set_leaf(mutated, path, new)
                total += 1
                with pytest.raises(VerificationError):
                    verify(rehash(mutated))
    return total


def test_every_cage_mutation_is_rejected() -> None:
    """Every leaf of every witness changed (numbers +-1, indices +-1, flags, verdicts),
    the hash recomputed as a forger would: the verifier rejects each change."""
    total = rejected_mutations(
        mutation_certificates(),
        lambda path: path[0] != "certificate_sha256" and not INFORMATIONAL & set(map(str, path)),
    )
    assert total >= 2000, total


OVERHANG = ROOT / "examples" / "overhang-notch.json"
OVERHANG_CLAIMS = [
    {"type": 2, "features": [{"vertex": 7}, {"edge": 2}], "converges": 17},
    {"type": 2, "features": [{"vertex": 7}, {"edge": 2}], "converges": "17.03"},
    {"type": 2, "features": [{"vertex": 7}, {"edge": 2}], "caged": 18},
]


def test_convergence_on_the_overhang_notch() -> None:
    """The overhang notch: the grasp of vertex (7, 17) and edge 2 (from (1, 1) to (15, 0))
    cannot escape below sqrt(338), but its basin meets that of the grasp (7, 17)-(7, 0) on
    edge 0 (17 apart) when the lower finger passes the tip (8, 0) of edge 0: at
    |(7, 17) - (8, 0)|^2 = 1 + 289 = 290. So squeezing from 17 (289 < 290) ends in the
    grasp, from 17.03 (290.02...) maybe not; caged at 18 (324 < 338)."""
    certificate = cage_certificate(load_polygon(OVERHANG), {"grasps": OVERHANG_CLAIMS})
    verify(certificate)
    assert [c["verdict"] for c in certificate["claims"]] == ["holds", "fails", "holds"]
    cage = cage_of(certificate)
    assert cage["d2"] == "338" and cage["convergence"]["d2"] == "290"
    assert "meets another at sqrt(290)" in certificate["claims"][1]["reasons"][0]
    assert "convergence" not in cage_of(certificate, 2)  # only asked questions carry it


def test_a_basin_hidden_in_the_component_is_rejected() -> None:
    """A forger offering the capture component (links below 338) as the convergence one,
    with the escape as the meeting chain, to claim convergence up to sqrt(338): the grasp of
    edge 0 (its piece's minimum 289) joins inside it at 290, and the verifier finds it."""
    certificate = cage_certificate(load_polygon(OVERHANG), {"grasps": OVERHANG_CLAIMS[:1]})
    cage = cage_of(certificate)
    cage["convergence"] = {"d2": cage["d2"], "component": cage["component"],
                           "leaving": cage["leaving"], "meet": cage["escape"]}  # fmt: skip
    rejected(certificate, "another basin joins at 290 < d2")
