"""Random files never make a command fail as a bug (exit 3), and a refusal writes nothing.

Random byte strings, random JSON values and near-miss documents (a polygon document or a
grasp list with random values in its fields) are given to every subcommand that reads a
file: as a polygon to ``analyse``, ``check``, ``certify`` and ``plot``; as a grasp list to
``certify``; as a certificate to ``verify``; as a JSON Lines input to ``batch``.
"""

from __future__ import annotations

import contextlib
import io
import json
import tempfile
from pathlib import Path

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from exactcap.cli import main
from tests.helpers import ROOT

NOTCHED = (ROOT / "examples" / "notched-rectangle.json").read_bytes()
GRASPS = (ROOT / "examples" / "notched-rectangle.grasps.json").read_bytes()

json_values = st.recursive(
    st.none()
    | st.booleans()
    | st.integers()
    | st.floats(allow_nan=False, allow_infinity=False)
    | st.text(max_size=12)
    | st.sampled_from(["1/3", "0.1", "1e9999", "-0", "1/0", "7" * 50]),
    lambda children: (
        st.lists(children, max_size=5) | st.dictionaries(st.text(max_size=8), children, max_size=4)
    ),
    max_leaves=25,
)
coordinates = st.one_of(
    st.integers(-20, 20), st.sampled_from(["1/3", "0.5", "1e-3", "-2/7", "1e400"]), json_values
)
polygon_documents = st.fixed_dictionaries(
    {"vertices": st.lists(st.lists(coordinates, min_size=2, max_size=2), max_size=8)},
    optional={"name": json_values},
)
claims = st.fixed_dictionaries(
    {"type": st.one_of(st.integers(0, 7), json_values)},
    optional={
        "features": st.lists(
            st.one_of(
                st.fixed_dictionaries({"vertex": st.integers(-2, 12)}),
                st.fixed_dictionaries({"edge": st.integers(-2, 12)}),
                json_values,
            ),
            max_size=3,
        ),
        "fingers": st.lists(st.lists(coordinates, max_size=3), max_size=3),
        "opening": st.lists(coordinates, max_size=3),
        "kind": st.sampled_from(["squeezing", "stretching", "sideways"]),
        "id": json_values,
        "radius": coordinates,
    },
)
grasp_lists = st.fixed_dictionaries(
    {"grasps": st.lists(claims, max_size=3)}, optional={"tolerance": coordinates}
)


def documents(structured: st.SearchStrategy[object]) -> st.SearchStrategy[bytes]:
    return st.one_of(
        st.binary(max_size=200),
        json_values.map(lambda v: json.dumps(v).encode()),
        structured.map(lambda v: json.dumps(v).encode()),
    )


def run(argv: list[str]) -> tuple[int, str]:
    err = io.StringIO()
    with contextlib.redirect_stderr(err), contextlib.redirect_stdout(io.StringIO()):
        code = main(argv)
    return code, err.getvalue()


def check_run(folder: Path, argv: list[str], outputs: list[str]) -> None:
    code, err = run(argv)
    assert code in (0, 1, 2), err
    assert "internal error" not in err and "Traceback" not in err, err
    if code == 2:
        assert err.count("\n") == 1, err
        for name in outputs:
            assert not (folder / name).exists(), f"{name} written by a refused command"


SETTINGS = settings(max_examples=60, deadline=None, suppress_health_check=list(HealthCheck))


@SETTINGS
@given(documents(polygon_documents))
def test_random_polygon_files(data: bytes) -> None:
    with tempfile.TemporaryDirectory() as name:
        folder = Path(name)
        (folder / "p.json").write_bytes(data)
        (folder / "g.json").write_bytes(GRASPS)
        p, g = str(folder / "p.json"), str(folder / "g.json")
        check_run(folder, ["analyse", p, "--json"], [])
        check_run(folder, ["analyse", p, "--radius", "1/10"], [])
        check_run(folder, ["check", p], [])
        check_run(folder, ["certify", p, g, "-o", str(folder / "c.json")], ["c.json"])
        (folder / "in.jsonl").write_bytes(data.replace(b"\n", b" ") + b"\n")
        check_run(
            folder,
            ["batch", str(folder / "in.jsonl"), "-o", str(folder / "o.jsonl"), "--workers", "1"],
            ["o.jsonl"],
        )


@settings(max_examples=15, deadline=None, suppress_health_check=list(HealthCheck))
@given(documents(polygon_documents))
def test_random_polygon_files_plot(data: bytes) -> None:
    with tempfile.TemporaryDirectory() as name:
        folder = Path(name)
        (folder / "p.json").write_bytes(data)
        check_run(folder, ["plot", str(folder / "p.json"), "-o", str(folder / "f.png")], ["f.png"])


@SETTINGS
@given(documents(grasp_lists))
def test_random_grasp_lists(data: bytes) -> None:
    with tempfile.TemporaryDirectory() as name:
        folder = Path(name)
        (folder / "p.json").write_bytes(NOTCHED)
        (folder / "g.json").write_bytes(data)
        argv = ["certify", str(folder / "p.json"), str(folder / "g.json")]
        check_run(folder, [*argv, "-o", str(folder / "c.json")], ["c.json"])
        if (folder / "c.json").exists():  # a certificate was written: it must verify
            code, err = run(["verify", str(folder / "c.json")])
            assert code == 0, err


@SETTINGS
@given(documents(st.fixed_dictionaries({"claims": json_values, "polygon": json_values})))
def test_random_certificates(data: bytes) -> None:
    with tempfile.TemporaryDirectory() as name:
        folder = Path(name)
        (folder / "c.json").write_bytes(data)
        code, err = run(["verify", str(folder / "c.json")])
        assert code in (1, 2), err  # random bytes never verify
        assert "Traceback" not in err and err.count("\n") == 1, err
