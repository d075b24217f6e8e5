"""Release certificates (``certify --global``): the release opening d- re-checked on its own.

Hand-checked case, the steep dovetail: a block ``[-20, 20] x [-8, 12]`` with a cavity whose
floor runs from (-10, 0) to (10, 0) and whose walls rise along ``(9, 12) = 3 (3, 4)`` (and its
mirror) to the mouth (-1, 12)-(1, 12). The stretching grasp at the floor corners, vertices 4
(10, 0) and 5 (-10, 0), holds the fingers 20 apart. Keep the finger at (10, 0) and slide the
other up the left wall ``(-10, 0) + t (9, 12)``: the squared distance is least at the foot,
``t = (20, 0).(9, 12) / 225 = 4/5`` (inside the wall), point (-2.8, 9.6), where it is
``cross((9, 12), (20, 0))^2 / 225 = 240^2 / 225 = 256``; then it grows to
``|(10, 0) - (-1, 12)|^2 = 265`` at the mouth, and that finger leaves straight up. So
``d-^2 >= 256``. Conversely every link out of the grasp's vertex pair is at most 256: moving
either finger along a wall meets the foot (256), along the floor it meets the other (0), and
along the triangulation's diagonal from (-10, 0) to (1, 12) it passes the foot of (10, 0) at
``t = (20, 0).(11, 12) / 265 = 220/265``, squared distance ``240^2 / 265 = 11520/53``. So the
class above 256 is the grasp's pair alone, and (``proofs/release_certificate.py``) held more
than 16 apart the fingers cannot let the part go: ``d- = 16`` exactly.
"""

from __future__ import annotations

import copy
import json
import math
from fractions import Fraction
from pathlib import Path
from typing import Any

import jsonschema
import pytest
from hypothesis import HealthCheck, given, settings

from exactcap import Polygon, analyse, global_results
from exactcap.certificates.certify import parse_claims
from exactcap.cli import main
from exactcap.errors import InputError
from exactcap.verify import VerificationError, verify
from tests.cages.test_capture import with_stretching
from tests.certificates.test_cages import cage_certificate, rehash, rejected_mutations
from tests.certificates.test_certificates import SCHEMAS
from tests.helpers import ROOT

STEEP = [(-20, -8), (20, -8), (20, 12), (1, 12), (10, 0), (-10, 0), (-1, 12), (-20, 12)]
DOVETAIL = ROOT / "examples" / "dovetail.json"
DOVETAIL_CLAIMS = ROOT / "examples" / "dovetail.release.grasps.json"
#: Cavities with a neck (a rounded chamber under a mouth 4 wide): several stretching grasps,
#: classes of several vertex pairs.
CHAMBERS = [
    [(-30, -30), (30, -30), (30, 30), (2, 30), (2, 14), (11, 9), (14, -1), (9, -10), (0, -14),
     (-9, -10), (-14, -1), (-11, 9), (-2, 14), (-2, 30), (-30, 30)],
    [(-30, -30), (30, -30), (30, 30), (2, 30), (2, 14), (10, 10), (14, 3), (13, -5), (8, -12),
     (0, -14), (-8, -12), (-13, -5), (-14, 3), (-10, 10), (-2, 14), (-2, 30), (-30, 30)],
]  # fmt: skip


def stretch(m: int, k: int, **question: Any) -> dict[str, Any]:
    return {"type": 1, "kind": "stretching", "features": [{"vertex": m}, {"vertex": k}],
            **question}  # fmt: skip


def release_of(certificate: dict[str, Any], claim: int = 0) -> dict[str, Any]:
    return certificate["claims"][claim]["witnesses"]["release"]


def rejected(certificate: dict[str, Any], match: str = "") -> None:
    with pytest.raises(VerificationError, match=match):
        verify(rehash(certificate))


def test_steep_dovetail_by_hand() -> None:
    questions = [{"release": 16}, {"release": "16.001"}, {"release": "15.999"},
                 {"held": "16.001"}, {"held": 16}, {"held": "15.99"}, {"held": 20}]  # fmt: skip
    certificate = cage_certificate(STEEP, {"grasps": [stretch(4, 5, **q) for q in questions]})
    assert verify(certificate) == "certificate verified: 7 claims, 3 hold, 4 fail"
    verdicts = [claim["verdict"] for claim in certificate["claims"]]
    assert verdicts == ["holds", "fails", "fails", "holds", "fails", "fails", "holds"]
    release = release_of(certificate)
    at = certificate["free_space"]["polygon_vertices"]
    assert release["d2"] == "256" and release["node"] == sorted([at[4], at[5]])
    assert release["component"] == [release["node"]]
    assert sorted(Fraction(link["d2"]) for link in release["leaving"]) == [
        0, 0, Fraction(11520, 53), 256, 256]  # fmt: skip
    assert min(Fraction(link["d2"]) for link in release["escape"]) == 256
    reasons = certificate["claims"][1]["reasons"]
    assert reasons == ["the release opening d- is 16, not 16001/1000"]
    assert certificate["claims"][4]["reasons"] == [
        "not held at 16: the fingers can let the part go at d- = 16 (opening^2 = 256 <= 256)"
    ]


def test_bundled_dovetail(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """``examples/dovetail.json``: d-^2 = 100^2 / 109 (``tests/cages/test_capture.py``), so
    d- = 9.5782...: held at 9.58 (91.7764 > 91.7431...) holds, at 9.57 fails; d- is not a
    decimal, so a release question at 9.578 fails naming sqrt(10000/109)."""
    out = tmp_path / "release.json"
    code = main(["certify", str(DOVETAIL), str(DOVETAIL_CLAIMS), "--global", "-o", str(out)])
    assert code == 1
    printed = capsys.readouterr().out
    assert "claim 0 (held just above d-): holds" in printed
    assert "not held at 957/100: the fingers can let the part go at d- = sqrt(10000/109)" in (
        printed
    )
    assert "the release opening d- is sqrt(10000/109), not 4789/500" in printed
    assert main(["verify", str(out)]) == 0
    certificate = json.loads(out.read_text())
    assert release_of(certificate)["d2"] == "10000/109"
    jsonschema.validate(certificate, json.loads((SCHEMAS / "certificate.schema.json").read_text()))
    jsonschema.validate(
        json.loads(DOVETAIL_CLAIMS.read_text()),
        json.loads((SCHEMAS / "grasps.schema.json").read_text()),
    )


@pytest.mark.parametrize(
    ("claim", "message"),
    [
        (stretch(4, 5, release=16, held=17), "at most one of"),
        (stretch(4, 5, held=-1), "'held' must not be negative"),
        (stretch(4, 5, release="x"), "grasp 0: release"),
        ({**stretch(4, 5, release=16), "kind": "squeezing"},
         "'release' asks about a stretching grasp, not a squeezing one"),
        (stretch(4, 5, caged=16), "'caged' asks about a squeezing grasp, not a stretching one"),
    ],
)  # fmt: skip
def test_bad_release_questions(claim: dict[str, Any], message: str) -> None:
    with pytest.raises(InputError, match=message):
        parse_claims({"grasps": [claim]})


def test_the_grasps_schema_ties_questions_to_kinds() -> None:
    schema = json.loads((SCHEMAS / "grasps.schema.json").read_text())
    good = [stretch(4, 5, release=16), stretch(4, 5, held="16.5"),
            {"type": 1, "features": [{"vertex": 2}, {"vertex": 7}], "caged": 6}]  # fmt: skip
    jsonschema.validate({"format": 2, "grasps": good}, schema)
    bad = [
        {"type": 1, "features": [{"vertex": 4}, {"vertex": 5}], "release": 16},  # squeezing
        stretch(4, 5, caged=16),
        stretch(4, 5, release=16, held=17),
    ]
    for claim in bad:
        with pytest.raises(jsonschema.ValidationError):
            jsonschema.validate({"format": 2, "grasps": [claim]}, schema)


def test_release_questions_need_global_and_a_release_grasp() -> None:
    claims, _ = parse_claims({"grasps": [stretch(4, 5, held=17)]})
    assert claims[0]["question"] == {"held": 17}
    with pytest.raises(InputError, match="'release' and 'held' need --global"):
        from exactcap.certificates.certify import certify

        certify(Polygon(STEEP), claims, polygon_sha256="", grasps_sha256="")
    # Vertices 3 and 6 (the mouth's corners) are convex: no immobilizing stretching grasp.
    certificate = cage_certificate(STEEP, {"grasps": [stretch(3, 6, held=1)]})
    verify(certificate)
    assert certificate["claims"][0]["verdict"] == "fails"
    assert "release" not in certificate["claims"][0]["witnesses"]


def test_structural_forgeries_are_rejected() -> None:
    base = cage_certificate(CHAMBERS[0], {"grasps": [stretch(6, 10, held=1)]})
    verify(base)
    release = release_of(base)
    assert len(release["component"]) > 1
    forged = copy.deepcopy(base)  # drop a leaving link
    del release_of(forged)["leaving"][0]
    rejected(forged, "leaving")
    forged = copy.deepcopy(base)  # drop a node of the class
    release_of(forged)["component"] = [p for p in release["component"] if p != release["node"]][:1]
    rejected(forged, "not in the component")
    forged = copy.deepcopy(base)  # the escape stops short of the box
    release_of(forged)["escape"].pop()
    rejected(forged, "does not reach the box")
    forged = copy.deepcopy(base)  # d- raised, so that "held" at a lower opening would hold
    release_of(forged)["d2"] = str(Fraction(release["d2"]) + Fraction(1, 10**6))
    rejected(forged, "< d2")
    forged = copy.deepcopy(base)  # d- lowered: a leaving link is then above it
    release_of(forged)["d2"] = str(Fraction(release["d2"]) - Fraction(1, 10**6))
    rejected(forged, "leaves the component above d2")


def test_a_class_reaching_the_box_is_rejected() -> None:
    """The class at level d- itself (links >= d-^2) reaches the box: offered as K, with its
    true leaving links recomputed, it is caught by its node on the box."""
    base = cage_certificate(STEEP, {"grasps": [stretch(4, 5)]})
    release = release_of(base)
    wider = {tuple(release["node"])}
    for link in release["escape"]:
        wider.add(tuple(sorted((link["moved"][1], link["fixed"]))))
    forged = copy.deepcopy(base)
    release_of(forged)["component"] = [list(p) for p in sorted(wider)]
    rejected(forged, "on the box")


def root_bounds(squared: Fraction) -> tuple[Fraction, Fraction]:
    """Rationals ``lo <= sqrt(squared) < hi``, ``hi = lo + 1/1000``."""
    lo = Fraction(math.isqrt(math.floor(squared * 10**6)), 1000)
    return lo, lo + Fraction(1, 1000)


@settings(max_examples=60, deadline=None, derandomize=True, suppress_health_check=list(HealthCheck))
@given(with_stretching)
def test_release_witnesses_agree_with_the_sweep_and_verify(vertices: Any) -> None:
    """Every immobilizing stretching grasp gets a witness whose d- is the release sweep's
    (the witness's class by breadth-first search, the sweep by union-find over all links),
    and the verifier accepts it; "held" just above and just below d-, and "release" at a
    decimal just below, get the verdicts exact comparison gives."""
    analysis = analyse(Polygon(vertices))
    swept = global_results(analysis).release
    raw, expected = [], []
    for row, opening in swept.items():
        m, k = (f.index for f in analysis.grasps[row].features)
        lo, hi = root_bounds(opening.squared)
        for question in ({"held": str(hi)}, {"held": str(lo)}, {"release": str(lo)}):
            raw.append(stretch(m, k, **question))
            expected.append(opening.squared)
    if not raw:
        return
    certificate = cage_certificate(vertices, {"grasps": raw})
    verify(certificate)
    for claim, entry, d2 in zip(raw, certificate["claims"], expected, strict=True):
        assert Fraction(entry["witnesses"]["release"]["d2"]) == d2
        asked = Fraction(next(iter(entry["question"].values())))
        holds = asked**2 > d2 if "held" in claim else asked**2 == d2
        assert entry["verdict"] == ("holds" if holds else "fails"), entry["reasons"]


def mutation_certificates() -> list[dict[str, Any]]:
    """Release certificates: the steep dovetail in both orientations, the bundled dovetail and
    the two chambers with every immobilizing stretching grasp of each."""
    out = [
        cage_certificate(STEEP, {"grasps": [stretch(4, 5, release=16)]}),
        cage_certificate([STEEP[0], *STEEP[:0:-1]], {"grasps": [stretch(4, 3, held=17)]}),
        cage_certificate(Polygon(json.loads(DOVETAIL.read_text())["vertices"]),
                         {"grasps": [stretch(5, 4, held=10)]}),
    ]  # fmt: skip
    for vertices in CHAMBERS:
        analysis = analyse(Polygon(vertices))
        rows = global_results(analysis).release
        claims = [stretch(*(f.index for f in analysis.grasps[row].features)) for row in rows]
        out.append(cage_certificate(vertices, {"grasps": claims}))
    return out


def test_every_release_mutation_is_rejected() -> None:
    """Every leaf of every release witness changed (numbers +-1 or negated, indices +-1), the
    hash recomputed as a forger would: the verifier rejects each change."""
    total = rejected_mutations(mutation_certificates(), lambda path: "release" in path)
    assert total >= 2000, total


def test_the_review_shows_release_verdicts(tmp_path: Path) -> None:
    cert, review = tmp_path / "cert.json", tmp_path / "review.html"
    main(["certify", str(DOVETAIL), str(DOVETAIL_CLAIMS), "--global", "-o", str(cert),
          "--report", str(review)])  # fmt: skip
    page = " ".join(review.read_text().split())
    assert "held apart at any opening above d- = sqrt(10000/109) = 9.57826, the fingers" in page
    assert "none above d-^2 = 10000/109); at d- they can, along 2 links to the box" in page
    claim0 = page[page.index('id="claim-0"') : page.index('id="claim-1"')]
    assert claim0.count('stroke="#b58900"') == 2  # the wall slid along, the span to its foot
    assert "Question: held at 957/100." in page
    assert "Verdict: the claim fails: not held at 957/100" in page


def test_one_sweep_per_polygon_gives_the_same_bytes(monkeypatch: pytest.MonkeyPatch) -> None:
    """``certify --global`` sweeps once for all cage claims and once for all release claims
    (not once per claim), and the certificate is byte for byte the one a sweep per claim
    gives: 3 squeezing grasps asked twice each (features in both orders) and 5 stretching
    ones."""
    import exactcap.cages.capture
    import exactcap.certificates.release
    from exactcap.certificates.cages import CageWitnesses
    from exactcap.certificates.release import ReleaseWitnesses

    vertices = CHAMBERS[0]
    analysis = analyse(Polygon(vertices))
    raw = []
    for grasp in analysis.ranked:
        features = [{type(f).__name__[:-7].lower(): f.index} for f in grasp.features]
        raw += [{"type": int(grasp.type), "features": features, "converges": 1},
                {"type": int(grasp.type), "features": features[::-1], "caged": 2}]  # fmt: skip
    for row in global_results(analysis).release:
        raw.append(stretch(*(f.index for f in analysis.grasps[row].features), held=3))
    assert len(raw) == 11
    calls = []
    for module in (exactcap.cages.capture, exactcap.certificates.release):
        real = module.sweep_merges

        def counted(*args: Any, real: Any = real, **kwargs: Any) -> Any:
            calls.append(len(args[4]))  # the sinks swept together
            return real(*args, **kwargs)

        monkeypatch.setattr(module, "sweep_merges", counted)
    once = json.dumps(cage_certificate(vertices, {"grasps": raw}))
    assert sorted(calls) == [3, 5]
    calls.clear()
    for cls in (CageWitnesses, ReleaseWitnesses):  # only witness()'s own one-grasp sweeps

        def single(self: Any, claims: Any, real: Any = cls.prepare) -> None:
            if len(claims) == 1:
                real(self, claims)

        monkeypatch.setattr(cls, "prepare", single)
    assert json.dumps(cage_certificate(vertices, {"grasps": raw})) == once
    assert calls == [1] * 8  # each grasp swept alone (its second claim reads the first's)


def test_certificates_without_release_witnesses_still_verify() -> None:
    """A --global certificate written before release witnesses existed (a stretching claim
    without one, asking nothing) verifies; a claim asking 'held' must carry one."""
    certificate = cage_certificate(STEEP, {"grasps": [stretch(4, 5), stretch(4, 5, held=17)]})
    older = copy.deepcopy(certificate)
    del older["claims"][0]["witnesses"]["release"]
    assert verify(rehash(older))
    del older["claims"][1]["witnesses"]["release"]
    rejected(older, "release")
