"""Certificates: verdicts match the exact analysis; verify re-checks every witness alone."""

from __future__ import annotations

import ast
import copy
import hashlib
import json
import random
from fractions import Fraction
from pathlib import Path
from typing import Any

import jsonschema
import pytest
from hypothesis import HealthCheck, given, settings

from exactcap import Polygon, analyse
from exactcap.certificates.certify import certify, parse_claims
from exactcap.cli import main
from exactcap.errors import InputError
from exactcap.inputs.exact_json import parse_json
from exactcap.inputs.polygon_files import load_polygon
from exactcap.strategies import notched_rectangles, simple_polygons, star_polygons
from exactcap.verify import VerificationError, verify
from tests.helpers import ROOT

EXAMPLES = ["notched-rectangle", "lambda-notch", "t-shape"]
SCHEMAS = ROOT / "exactcap" / "certificates" / "schemas"


def certificate_of(name: str) -> dict[str, Any]:
    polygon_path = ROOT / "examples" / f"{name}.json"
    grasps_path = ROOT / "examples" / f"{name}.grasps.json"
    claims, tolerance = parse_claims(parse_json(grasps_path.read_text()))
    return certify(
        load_polygon(polygon_path),
        claims,
        polygon_sha256=hashlib.sha256(polygon_path.read_bytes()).hexdigest(),
        grasps_sha256=hashlib.sha256(grasps_path.read_bytes()).hexdigest(),
        tolerance=tolerance,
    )


@pytest.mark.parametrize("name", EXAMPLES)
def test_round_trip_on_bundled_examples(name: str, tmp_path: Path) -> None:
    out = tmp_path / "cert.json"
    code = main(
        ["certify", f"examples/{name}.json", f"examples/{name}.grasps.json", "-o", str(out)]
    )
    assert code == 1  # every bundled grasp list has a failing claim, on purpose
    assert main(["verify", str(out)]) == 0
    certificate = json.loads(out.read_text())
    assert certificate == json.loads(json.dumps(certificate_of(name)))


def test_notched_rectangle_verdicts_and_reasons() -> None:
    claims = certificate_of("notched-rectangle")["claims"]
    assert [c["verdict"] for c in claims] == ["holds", "holds", "fails", "fails", "fails"]
    first = claims[0]
    assert first["matches"][0]["vertex"] == 2 and first["matches"][1]["vertex"] == 7
    assert first["witnesses"]["interval"]["lo2"] == "16"
    assert first["witnesses"]["interval"]["hi2"] == "26"
    assert "hi^2 = 676/25 > 26" in claims[2]["reasons"][0]  # 5.2^2 = 27.04 > 26
    assert "type 6 does not immobilize" in claims[3]["reasons"][0]
    assert "exactly on a bounding ray" in claims[4]["reasons"][0]


def test_lambda_notch_finger_must_sit_at_the_foot() -> None:
    claims = certificate_of("lambda-notch")["claims"]
    assert claims[0]["verdict"] == "holds"
    assert claims[0]["matches"][1]["edge"] == 5
    assert "not at the equilibrium point (5, 6)" in claims[2]["reasons"][0]
    assert "type 2" in claims[3]["reasons"][0]


def random_claims(polygon: Polygon, rng: random.Random) -> list[dict[str, Any]]:
    """Claims for every grasp the exact analysis finds, plus random non-grasps."""
    raw = []
    for grasp in analyse(polygon, include_stretching="all").grasps:
        features = [
            {"vertex": f.index} if type(f).__name__ == "VertexFeature" else {"edge": f.index}
            for f in grasp.features
        ]
        raw.append({"type": int(grasp.type), "kind": grasp.kind.value, "features": features})
    n = len(polygon)
    for _ in range(5):
        a, b = rng.sample(range(n), 2)
        raw.append({"type": rng.randint(1, 6), "features": [{"vertex": a}, {"vertex": b}]})
    return raw


@settings(max_examples=60, deadline=None, suppress_health_check=list(HealthCheck))
@given(notched_rectangles() | star_polygons(max_vertices=10) | simple_polygons())
def test_verdicts_agree_with_the_exact_analysis(vertices) -> None:
    polygon = Polygon(vertices)
    raw = random_claims(polygon, random.Random(len(vertices)))
    claims, _ = parse_claims({"grasps": raw})
    certificate = certify(polygon, claims, polygon_sha256="0" * 64, grasps_sha256="0" * 64)
    found = {
        (int(g.type), g.kind.value, frozenset((type(f).__name__, f.index) for f in g.features)): g
        for g in analyse(polygon, include_stretching="all").grasps
    }
    for claim, entry in zip(raw, certificate["claims"], strict=True):
        key = (
            claim["type"],
            claim.get("kind", "squeezing"),
            frozenset(
                ("VertexFeature" if "vertex" in f else "EdgeFeature", next(iter(f.values())))
                for f in claim["features"]
            ),
        )
        grasp = found.get(key)
        expected = grasp is not None and grasp.immobilizing
        assert (entry["verdict"] == "holds") == expected, (claim, entry["reasons"])
        if grasp is not None and grasp.interval is not None:
            interval = entry["witnesses"]["interval"]
            assert Fraction(interval["lo2"]) == grasp.interval.lo_squared
            assert Fraction(interval["hi2"]) == grasp.interval.hi_squared
    verify(json.loads(json.dumps(certificate)))


def leaves(node: Any, path: tuple[Any, ...] = ()) -> list[tuple[tuple[Any, ...], Any]]:
    if isinstance(node, dict):
        return [leaf for key, value in node.items() for leaf in leaves(value, (*path, key))]
    if isinstance(node, list):
        return [leaf for index, value in enumerate(node) for leaf in leaves(value, (*path, index))]
    return [(path, node)]


def mutations(value: Any) -> list[Any]:
    """Changes of one leaf: numbers, exact strings, indices, verdicts, flags, text."""
    if isinstance(value, bool):
        return [not value]
    if isinstance(value, int):
        return [value + 1, value - 1]
    if value is None:
        return ["x"]
    if isinstance(value, str):
        if value in ("holds", "fails"):
            return ["fails" if value == "holds" else "holds"]
        if value in ("squeezing", "stretching"):
            return ["stretching" if value == "squeezing" else "squeezing"]
        if value in ("counterclockwise", "clockwise"):
            return ["clockwise" if value == "counterclockwise" else "counterclockwise"]
        try:
            number = Fraction(value)
        except (ValueError, ZeroDivisionError):
            return [value + "x"]
        return [str(number + 1), str(-number) if number else "1"]
    return []


def set_leaf(node: Any, path: tuple[Any, ...], value: Any) -> None:
    for key in path[:-1]:
        node = node[key]
    node[path[-1]] = value


#: Leaves that are the claim's own inputs or informational text, not recomputed witnesses:
#: a change there is caught by the integrity hash (and by --grasps style re-checks), while
#: a change anywhere else must be caught by the recomputation itself. ``format``: a format-2
#: certificate without whole-polygon parts is a valid format-1 one (2 -> 1 is no false fact).
INFORMATIONAL = {
    "tool", "inputs", "id", "reasons", "claimed_type", "opening", "kind", "given", "finger",
    "format", "question",
}  # fmt: skip


def test_every_mutation_is_rejected() -> None:
    total = 0
    for name in EXAMPLES:
        certificate = json.loads(json.dumps(certificate_of(name)))
        assert verify(certificate)
        for path, value in leaves(certificate):
            for new in mutations(value):
                if new == value:
                    continue
                mutated = copy.deepcopy(certificate)
                set_leaf(mutated, path, new)
                total += 1
                with pytest.raises(VerificationError):
                    verify(mutated)
                if path[0] == "certificate_sha256" or INFORMATIONAL & {str(p) for p in path}:
                    continue
                with pytest.raises(VerificationError) as caught:
                    verify(mutated, check_hash=False)
                assert "certificate_sha256" not in str(caught.value), path
    assert total >= 1000


def test_verify_names_the_changed_witness() -> None:
    certificate = json.loads(json.dumps(certificate_of("notched-rectangle")))
    certificate["claims"][0]["witnesses"]["interval"]["hi2"] = "27"
    named = r"claim 0 interval.hi2: recorded .27., recomputed .26."
    with pytest.raises(VerificationError, match=named):
        verify(certificate, check_hash=False)
    certificate = json.loads(json.dumps(certificate_of("notched-rectangle")))
    certificate["claims"][3]["verdict"] = "holds"
    with pytest.raises(
        VerificationError, match=r"claim 3 verdict: recorded 'holds', recomputed 'fails'"
    ):
        verify(certificate)


def test_verifier_is_independent() -> None:
    source = (ROOT / "exactcap" / "certificates" / "verify.py").read_text()
    imported = set()
    for node in ast.walk(ast.parse(source)):
        if isinstance(node, ast.Import):
            imported |= {alias.name.split(".")[0] for alias in node.names}
        elif isinstance(node, ast.ImportFrom):
            imported.add((node.module or "").split(".")[0])
    assert imported <= {
        "__future__",
        "hashlib",
        "json",
        "sys",
        "collections",
        "fractions",
        "math",
        "typing",
    }
    # "a few hundred lines at most": 440 since it converts numbers beyond 4300 digits
    # itself, 590 since it re-checks cage witnesses (the free-space tiling, the component,
    # the escape chain), 990 since it re-checks disc claims and convergence with its own square-root
    # arithmetic, 1065 since it re-checks release witnesses; the README states the count
    assert len(source.splitlines()) <= 1065
    readme = (ROOT / "README.md").read_text()
    assert f"a single module of {len(source.splitlines())} lines" in readme


def test_schemas_describe_the_files() -> None:
    grasps_schema = json.loads((SCHEMAS / "grasps.schema.json").read_text())
    certificate_schema = json.loads((SCHEMAS / "certificate.schema.json").read_text())
    for name in EXAMPLES:
        jsonschema.validate(
            json.loads((ROOT / "examples" / f"{name}.grasps.json").read_text()), grasps_schema
        )
        jsonschema.validate(json.loads(json.dumps(certificate_of(name))), certificate_schema)
    with pytest.raises(jsonschema.ValidationError):
        jsonschema.validate({"grasps": [{"type": 7, "features": []}]}, grasps_schema)


@pytest.mark.parametrize(
    ("document", "message"),
    [
        ({"grasps": [{"type": 9, "features": [{"vertex": 0}, {"vertex": 1}]}]}, "type"),
        ({"grasps": [{"type": 1}]}, "exactly one of"),
        ({"grasps": [{"type": 1, "features": [{"vertex": 0}]}]}, "two features"),
        ({"grasps": [{"type": 1, "features": [{"face": 0}, {"vertex": 1}]}]}, "a feature is"),
        ({"grasps": [{"type": 1, "fingers": [[0, 0]]}]}, "two"),
        (
            {"grasps": [{"type": 1, "features": [{"vertex": 0}, {"vertex": 1}], "colour": 1}]},
            "unknown key",
        ),
        ({"grasps": [], "tolerance": "-1"}, "negative"),
        ({"grasps": [{"type": 1, "fingers": [[0.5, 0], [1, 1]]}]}, "float"),
        ([], "'grasps' list"),
    ],
)
def test_bad_grasp_lists(document: Any, message: str) -> None:
    with pytest.raises(InputError, match=message):
        parse_claims(document)


def test_cli_errors_and_tolerance(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    bad = tmp_path / "bad.json"
    bad.write_text('{"grasps": [{"type": 1, "features": [{"vertex": 0}, {"vertex": 99}]}]}')
    assert (
        main(
            ["certify", "examples/notched-rectangle.json", str(bad), "-o", str(tmp_path / "c.json")]
        )
        == 2
    )
    assert "vertex 99 does not exist" in capsys.readouterr().err
    loose = tmp_path / "loose.json"
    loose.write_text('{"grasps": [{"type": 1, "fingers": [[5.01, 1], [5, 5]]}]}')
    out = tmp_path / "c.json"
    assert main(["certify", "examples/notched-rectangle.json", str(loose), "-o", str(out)]) == 1
    assert (
        main(
            [
                "certify",
                "examples/notched-rectangle.json",
                str(loose),
                "-o",
                str(out),
                "--tolerance",
                "0.1",
            ]
        )
        == 0
    )
    assert main(["verify", str(out)]) == 0
    garbage = tmp_path / "garbage.json"
    garbage.write_text("not json")
    assert main(["verify", str(garbage)]) == 2
