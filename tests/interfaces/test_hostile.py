"""Hostile input: every item of the issue's list is a one-line error, never a crash or hang."""

from __future__ import annotations

import contextlib
import json
import time
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from exactcap.batch import BatchOptions, Item, analyse_item
from exactcap.cli import main
from exactcap.errors import InputError
from exactcap.inputs.exact_json import parse_json
from exactcap.inputs.limits import Limits
from exactcap.inputs.polygon_files import load_polygon, polygon_from_document


def primes(count: int) -> list[int]:
    found: list[int] = []
    candidate = 2
    while len(found) < count:
        if all(candidate % p for p in found if p * p <= candidate):
            found.append(candidate)
        candidate += 1
    return found


def star_text(n: int) -> str:
    return json.dumps({"vertices": [[k, (k * 7919) % 1000] for k in range(n)]})


CASES: dict[str, tuple[bytes, str]] = {
    "malformed": (b'{"vertices": [[0, 0], [1, 0]', "invalid JSON"),
    "wrong type of vertices": (b'{"vertices": "triangle"}', "'vertices' must be a list"),
    "wrong type of a vertex": (b'{"vertices": [1, 2, 3]}', "must be a pair"),
    "wrong type of a coordinate": (
        b'{"vertices": [[0, 0], [{"x": 1}, 0], [0, 1]]}',
        "is not a number",
    ),
    "wrong type of the name": (
        b'{"vertices": [[0, 0], [1, 0], [0, 1]], "name": []}',
        "'name' must be a string",
    ),
    "duplicate keys": (
        b'{"vertices": [[0, 0], [1, 0], [0, 1]], "vertices": [[0, 0]]}',
        "duplicate key",
    ),
    "extra fields": (b'{"vertices": [[0, 0], [1, 0], [0, 1]], "extra": 1}', "unknown key 'extra'"),
    "huge number": (b'{"vertices": [[0, 0], [1e999999, 0], [0, 1]]}', "exponent outside"),
    "huge integer literal": (
        b'{"vertices": [[0, 0], [' + b"9" * 5000 + b", 0], [0, 1]]}",
        "is too long",
    ),
    "deeply nested arrays": (b"[" * 100000 + b"]" * 100000, "nested deeper than 32"),
    "nesting inside vertices": (
        b'{"vertices": [[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[0]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]}',
        "nested deeper",
    ),
    "non-UTF-8 bytes": (b'{"vertices": "\xff\xfe"}', "not UTF-8"),
    "NaN": (b'{"vertices": [[0, 0], [NaN, 0], [0, 1]]}', "NaN"),
    "boolean": (b'{"vertices": [[0, 0], [true, 0], [0, 1]]}', "boolean"),
    "vertex count": (star_text(100_001).encode(), "vertices exceed the limit of 100000"),
    "coordinate size": (
        ('{"vertices": [[0, 0], ["1/' + "7" * 1500 + '", 0], [0, 1]]}').encode(),
        "bits exceeds the limit",
    ),
    "common denominator": (
        json.dumps({"vertices": [[f"1/{p}", k] for k, p in enumerate(primes(2500))]}).encode(),
        "common denominator",
    ),
}


@pytest.mark.parametrize("case", sorted(CASES))
def test_single_polygon_exit_2_one_line(
    case: str, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    data, expected = CASES[case]
    path = tmp_path / "hostile.json"
    path.write_bytes(data)
    start = time.perf_counter()
    code = main(["analyse", str(path)])
    elapsed = time.perf_counter() - start
    err = capsys.readouterr().err
    assert code == 2, err
    assert err.count("\n") == 1 and expected in err, err
    assert "Traceback" not in err
    assert elapsed < 30  # a gross guard against hangs, not a performance assertion


@pytest.mark.parametrize("case", sorted(CASES))
def test_batch_error_record(case: str, tmp_path: Path) -> None:
    data, expected = CASES[case]
    path = tmp_path / "hostile.json"
    path.write_bytes(data)
    record = analyse_item(Item("hostile.json", str(path), None), BatchOptions())
    assert record["status"] == "error" and expected in record["error"], record
    assert "\n" not in record["error"]


def test_file_size_limit(tmp_path: Path) -> None:
    path = tmp_path / "big.json"
    path.write_text(json.dumps({"vertices": [[0, 0], [1, 0], [0, 1]], "name": "x" * 5000}))
    with pytest.raises(InputError, match="exceeds the limit of 1000 bytes"):
        load_polygon(path, limits=Limits(max_file_bytes=1000))
    record = analyse_item(
        Item("big.json", str(path), None), BatchOptions(limits=Limits(max_file_bytes=1000))
    )
    assert "exceeds the limit" in record["error"]


json_values = st.recursive(
    st.none() | st.booleans() | st.integers() | st.floats() | st.text(max_size=10),
    lambda children: (
        st.lists(children, max_size=5) | st.dictionaries(st.text(max_size=8), children, max_size=5)
    ),
    max_leaves=30,
)


@settings(max_examples=400, deadline=None, suppress_health_check=list(HealthCheck))
@given(st.binary(max_size=300))
def test_loaders_survive_random_bytes(data: bytes) -> None:
    record = analyse_item(
        Item("x", None, data.decode("utf-8", errors="surrogateescape")), BatchOptions()
    )
    assert record["status"] in ("ok", "error")


@settings(max_examples=400, deadline=None, suppress_health_check=list(HealthCheck))
@given(json_values | st.fixed_dictionaries({"vertices": json_values}))
def test_loaders_survive_random_json(value: object) -> None:
    text = json.dumps(value)
    with contextlib.suppress(InputError):
        polygon_from_document(parse_json(text))
    assert analyse_item(Item("x", None, text), BatchOptions())["status"] in ("ok", "error")


@settings(max_examples=200, deadline=None)
@given(
    st.lists(
        st.lists(st.one_of(st.integers(-5, 5), st.text(max_size=4), st.floats()), max_size=3),
        max_size=6,
    )
)
def test_loaders_survive_random_vertex_lists(vertices: list) -> None:
    text = json.dumps({"vertices": vertices})
    assert analyse_item(Item("x", None, text), BatchOptions())["status"] in ("ok", "error")
