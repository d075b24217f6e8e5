"""Every subcommand against hostile and malformed input: the corpus.

Each case runs one command line in a fresh folder holding the files it needs, and checks
what a user is promised: the exit status; for a refusal, exactly one line on stderr with
the expected words, no traceback; no file created, changed or left half written, and the
inputs untouched (every file in the folder is compared byte for byte, mode included).
Paths: ``@name`` is a file of the case's folder, ``@examples/...`` a bundled example (copied
in, so that an accidental write to it shows).
"""

from __future__ import annotations

import io
import json
import os
import stat
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

import pytest

from exactcap.cli import main
from tests.helpers import ROOT

NOTCHED = (ROOT / "examples" / "notched-rectangle.json").read_bytes()
GRASPS = (ROOT / "examples" / "notched-rectangle.grasps.json").read_bytes()
TRIANGLE = b'{"vertices": [[0, 0], [4, 0], [0, 3]]}'
BOWTIE = b'{"vertices": [[0, 0], [2, 2], [2, 0], [0, 2]]}'
LONG_DENOMINATOR = "1/" + "7" * 3000


def polygon_named(name: str) -> bytes:
    return json.dumps({"name": name, "vertices": json.loads(NOTCHED)["vertices"]}).encode()


def grasp_list(*claims: dict[str, object], **top: object) -> bytes:
    return json.dumps({"grasps": list(claims), **top}).encode()


TYPE1 = {"type": 1, "features": [{"vertex": 2}, {"vertex": 7}]}


@dataclass(frozen=True)
class Case:
    """One command line and what it must do."""

    argv: tuple[str, ...]
    code: int
    message: str | None = None  # a substring of the one stderr line (refusals)
    files: dict[str, bytes] = field(default_factory=dict)
    setup: Callable[[Path], None] | None = None
    writes: tuple[str, ...] = ()  # files the command may create (exit 0 and 1 only)


def case(*argv: str, code: int = 2, message: str | None = None, **kw: object) -> Case:
    return Case(tuple(argv), code, message, **kw)  # type: ignore[arg-type]


def _folder_of_polygons(folder: Path) -> None:
    (folder / "in").mkdir()
    (folder / "in" / "a.json").write_bytes(NOTCHED)
    (folder / "in" / "b.json").write_bytes(BOWTIE)


def _output_folder(folder: Path) -> None:
    (folder / "out.png").mkdir()
    (folder / "cert.json").mkdir(exist_ok=True)
    (folder / "out.jsonl").mkdir(exist_ok=True)


def _foreign_output(folder: Path) -> None:
    _folder_of_polygons(folder)
    (folder / "out.jsonl").write_text('{"key":"other.json","status":"ok","result":{}}\n')


def _tampered(folder: Path) -> None:
    from exactcap.cli import main as run

    assert run(["certify", "p.json", "g.json", "-o", "cert.json"]) == 0
    document = json.loads((folder / "cert.json").read_text())
    document["claims"][0]["witnesses"]["interval"]["hi2"] = "27"
    (folder / "cert.json").write_text(json.dumps(document))


P = {"p.json": NOTCHED}
PG = {"p.json": NOTCHED, "g.json": grasp_list(TYPE1)}

CASES: dict[str, Case] = {
    # -- the command line itself ----------------------------------------------------------
    "no subcommand": case(message="required: command"),
    "unknown subcommand": case("frobnicate", message="invalid choice"),
    "version": case("--version", code=0),
    "help": case("--help", code=0),
    # -- analyse -----------------------------------------------------------------------------
    "analyse: missing file": case("analyse", "nothere.json", message="No such file"),
    "analyse: a folder": case("analyse", ".", message="is a folder"),
    "analyse: /dev/zero": case("analyse", "/dev/zero", message="exceeds the limit"),
    "analyse: invalid JSON": case("analyse", "@p.json", message="invalid JSON at line 1",
                                  files={"p.json": b'{"vertices": [[0, 0],'}),
    "analyse: not UTF-8": case("analyse", "@p.json", message="not UTF-8",
                               files={"p.json": b'{"name": "\xff"}'}),
    "analyse: null coordinate": case(
        "analyse", "@p.json", message="vertex 1: x: null is not a number",
        files={"p.json": b'{"vertices": [[0, 0], [null, 0], [0, 1]]}'}),
    "analyse: a list as coordinate": case(
        "analyse", "@p.json", message="a list is not a number",
        files={"p.json": b'{"vertices": [[0, 0], [[1], 0], [0, 1]]}'}),
    "analyse: NaN": case("analyse", "@p.json", message="NaN",
                         files={"p.json": b'{"vertices": [[0, 0], [NaN, 0], [0, 1]]}'}),
    "analyse: crossing edges": case("analyse", "@p.json", message="cross at (1, 1)",
                                    files={"p.json": BOWTIE}),
    "analyse: two vertices": case("analyse", "@p.json", message="at least 3",
                                  files={"p.json": b'{"vertices": [[0, 0], [1, 0]]}'}),
    "analyse: radius 1e9999": case("analyse", "@p.json", "--radius", "1e9999",
                                   message="33216 bits exceeds the limit", files=P),
    "analyse: radius 1e-9999": case("analyse", "@p.json", "--radius", "1e-9999",
                                    message="exceeds the limit", files=P),
    "analyse: radius with 3000 digits": case("analyse", "@p.json", "--radius", LONG_DENOMINATOR,
                                             message="exceeds the limit", files=P),
    "analyse: negative radius": case("analyse", "@p.json", "--radius", "-1",
                                     message="must be >= 0", files=P),
    "analyse: radius not a number": case("analyse", "@p.json", "--radius", "abc",
                                         message="not an exact number", files=P),
    "analyse: max-vertices 0": case("analyse", "@p.json", "--max-vertices", "0",
                                    message="must be from 3", files=P),
    "analyse: over max-vertices": case("analyse", "@p.json", "--max-vertices", "5",
                                       message="10 vertices exceed the limit of 5", files=P),
    "analyse: tolerance without global": case(
        "analyse", "@p.json", "--radius", "1", "--tolerance", "1/10",
        message="--tolerance is for disc fingers with --global", files=P),
    "analyse: tolerance of one": case(
        "analyse", "@p.json", "--radius", "1", "--global", "--tolerance", "1",
        message="--tolerance must be in (0, 1)", files=P),
    "analyse: tolerance not a number": case(
        "analyse", "@p.json", "--radius", "1", "--global", "--tolerance", "tiny",
        message="not an exact number", files=P),
    "analyse: arc samples without global": case(
        "analyse", "@p.json", "--radius", "1", "--arc-samples", "64",
        message="--arc-samples is for disc fingers with --global", files=P),
    "analyse: arc samples past the bound": case(
        "analyse", "@p.json", "--radius", "1", "--global", "--arc-samples", "70000",
        message="must be from 0 to 65536", files=P),
    "analyse: unknown engine": case("analyse", "@p.json", "--engine", "gpu",
                                    message="invalid choice", files=P),
    "analyse: control characters in the name": case(
        "analyse", "@p.json", code=0, files={"p.json": polygon_named("evil\x1b[2J\x00\nname")}),
    # -- check -------------------------------------------------------------------------------
    "check: max-listed -5": case("check", "@p.json", "--max-listed", "-5",
                                 message="must be from 0", files=P),
    "check: max-listed not a number": case("check", "@p.json", "--max-listed", "many",
                                           message="expected a whole number", files=P),
    "check: negative eps": case("check", "@p.json", "--eps", "-1", message="--eps", files=P),
    "check: eps nan": case("check", "@p.json", "--eps", "nan", message="--eps", files=P),
    "check: eps inf": case("check", "@p.json", "--eps", "inf", message="--eps", files=P),
    "check: eps with discs": case("check", "@p.json", "--eps", "0.1", "--radius", "1",
                                  message="point fingers only", files=P),
    "check: radius 1e9999": case("check", "@p.json", "--radius", "1e9999",
                                 message="exceeds the limit", files=P),
    "check: missing file": case("check", "nothere.json", message="No such file"),
    "check: bad polygon": case("check", "@p.json", message="cross", files={"p.json": BOWTIE}),
    "check: max-vertices 2": case("check", "@p.json", "--max-vertices", "2",
                                  message="must be from 3", files=P),
    "check: control characters in the name": case(
        "check", "@p.json", code=0, files={"p.json": polygon_named("\x1b]0;title\x07")}),
    "check --radius: control characters in the name": case(
        "check", "@p.json", "--radius", "1/10", code=1,
        files={"p.json": polygon_named("a\rb")}),
    # -- certify -----------------------------------------------------------------------------
    "certify: output is the polygon": case("certify", "@p.json", "@g.json", "-o", "@p.json",
                                           message="would overwrite the input", files=PG),
    "certify: output is the grasp list": case("certify", "@p.json", "@g.json", "-o", "@g.json",
                                              message="would overwrite the input", files=PG),
    "certify: nothing claimed": case("certify", "@p.json", "@g.json", "-o", "cert.json",
                                     message="g.json: the grasp list claims nothing",
                                     files={"p.json": NOTCHED, "g.json": grasp_list()}),
    "certify: a vertex out of range": case(
        "certify", "@p.json", "@g.json", "-o", "cert.json",
        message="g.json: grasp 0: vertex 70 does not exist",
        files={"p.json": NOTCHED,
               "g.json": grasp_list({"type": 1, "features": [{"vertex": 2}, {"vertex": 70}]})}),
    "certify: tolerance 1e9999": case("certify", "@p.json", "@g.json", "-o", "cert.json",
                                      "--tolerance", "1e9999", message="exceeds the limit",
                                      files=PG),
    "certify: negative tolerance": case("certify", "@p.json", "@g.json", "-o", "cert.json",
                                        "--tolerance", "-1", message="must be >= 0", files=PG),
    "certify: opening 1e9999 in the list": case(
        "certify", "@p.json", "@g.json", "-o", "cert.json",
        message="g.json: grasp 0: a number of 33216 bits exceeds the limit",
        files={"p.json": NOTCHED, "g.json": grasp_list({**TYPE1, "opening": ["4", "1e9999"]})}),
    "certify: null opening": case(
        "certify", "@p.json", "@g.json", "-o", "cert.json", message="null is not a number",
        files={"p.json": NOTCHED, "g.json": grasp_list({**TYPE1, "opening": [None, 5]})}),
    "certify: huge tolerance in the list": case(
        "certify", "@p.json", "@g.json", "-o", "cert.json", message="tolerance: a number of",
        files={"p.json": NOTCHED, "g.json": grasp_list(TYPE1, tolerance=LONG_DENOMINATOR)}),
    "certify: finger not a pair": case(
        "certify", "@p.json", "@g.json", "-o", "cert.json", message="two [x, y] points",
        files={"p.json": NOTCHED, "g.json": grasp_list({"type": 1, "fingers": [[5, 1], [5]]})}),
    "certify: type 9": case(
        "certify", "@p.json", "@g.json", "-o", "cert.json", message="integer 1..6",
        files={"p.json": NOTCHED, "g.json": grasp_list({**TYPE1, "type": 9})}),
    "certify: unknown key": case(
        "certify", "@p.json", "@g.json", "-o", "cert.json", message="unknown key 'extra'",
        files={"p.json": NOTCHED, "g.json": grasp_list(TYPE1, extra=1)}),
    "certify: grasp list not JSON": case(
        "certify", "@p.json", "@g.json", "-o", "cert.json", message="g.json: invalid JSON",
        files={"p.json": NOTCHED, "g.json": b"{grasps"}),
    "certify: grasp list not UTF-8": case(
        "certify", "@p.json", "@g.json", "-o", "cert.json", message="g.json: not UTF-8",
        files={"p.json": NOTCHED, "g.json": b'{"grasps": "\xfe"}'}),
    "certify: missing grasp list": case("certify", "@p.json", "nothere.json", "-o", "cert.json",
                                        message="No such file", files=P),
    "certify: output in a missing folder": case("certify", "@p.json", "@g.json", "-o",
                                                "nodir/cert.json", message="No such file",
                                                files=PG),
    "certify: output /dev/full": case("certify", "@p.json", "@g.json", "-o", "/dev/full",
                                      message="not a regular file", files=PG),
    "certify: output a folder": case("certify", "@p.json", "@g.json", "-o", "cert.json",
                                     message="is a folder", files=PG, setup=_output_folder),
    "certify: merged collinear vertices": case(
        "certify", "@p.json", "@g.json", "-o", "cert.json", message="straight",
        files={"p.json": b'{"vertices": [[0, 0], [1, 0], [2, 0], [0, 2]]}',
               "g.json": grasp_list(TYPE1)}),
    "certify: claim id with escapes": case(
        "certify", "@p.json", "@g.json", "-o", "cert.json", code=0, writes=("cert.json",),
        files={"p.json": NOTCHED, "g.json": grasp_list({**TYPE1, "id": "x\x1b[31m\ny"})}),
    # -- verify ------------------------------------------------------------------------------
    "verify: missing": case("verify", "nothere.json", message="No such file"),
    "verify: a folder": case("verify", ".", message="cannot read"),
    "verify: not JSON": case("verify", "@c.json", message="cannot read", files={"c.json": b"{"}),
    "verify: not UTF-8": case("verify", "@c.json", message="cannot read",
                              files={"c.json": b"\xff\xfe"}),
    "verify: nested deeply": case("verify", "@c.json", message="cannot read",
                                  files={"c.json": b"[" * 100_000}),
    "verify: an empty object": case("verify", "@c.json", code=1, message="REJECTED",
                                    files={"c.json": b"{}"}),
    "verify: a list": case("verify", "@c.json", code=1, message="REJECTED",
                           files={"c.json": b"[1, 2]"}),
    "verify: tampered": case("verify", "cert.json", code=1, message="REJECTED: claim 0 interval",
                             files=PG, setup=_tampered),
    # -- plot --------------------------------------------------------------------------------
    "plot: gif": case("plot", "@p.json", "-o", "f.gif", message=".png, .svg or .pdf", files=P),
    "plot: output is the polygon": case("plot", "@p.png", "-o", "@p.png",
                                        message="would overwrite the input",
                                        files={"p.png": NOTCHED}),
    "plot: dpi 0": case("plot", "@p.json", "-o", "f.png", "--dpi", "0", message="--dpi",
                        files=P),
    "plot: dpi too high": case("plot", "@p.json", "-o", "f.png", "--dpi", "99999",
                               message="--dpi", files=P),
    "plot: top -1": case("plot", "@p.json", "-o", "f.png", "--top", "-1", message="--top",
                         files=P),
    "plot: size 0x10": case("plot", "@p.json", "-o", "f.png", "--size", "0x10",
                            message="WIDTHxHEIGHT", files=P),
    "plot: size too large": case("plot", "@p.json", "-o", "f.png", "--size", "99999x10",
                                 message="too large", files=P),
    "plot: types 9": case("plot", "@p.json", "-o", "f.png", "--types", "9", message="--types",
                          files=P),
    "plot: missing folder": case("plot", "@p.json", "-o", "nodir/f.png", message="No such file",
                                 files=P),
    "plot: output under a file": case("plot", "@p.json", "-o", "p.json/f.png",
                                      message="Not a directory", files=P),
    "plot: output a folder": case("plot", "@p.json", "-o", "out.png", message="is a folder",
                                  files=P, setup=_output_folder),
    "plot: verdict colours with discs": case("plot", "@p.json", "-o", "f.png", "--radius", "1",
                                             "--colour-by", "verdict", message="--radius",
                                             files=P),
    "plot: bad polygon": case("plot", "@p.json", "-o", "f.png", message="cross",
                              files={"p.json": BOWTIE}),
    "plot: radius 1e-9999": case("plot", "@p.json", "-o", "f.png", "--radius", "1e-9999",
                                 message="exceeds the limit", files=P),
    # -- batch -------------------------------------------------------------------------------
    "batch: output in a missing folder": case("batch", "in", "-o", "nodir/out.jsonl",
                                              message="No such file", setup=_folder_of_polygons),
    "batch: output a folder": case("batch", "in", "-o", "out.jsonl", message="is a folder",
                                   setup=lambda f: (_folder_of_polygons(f), _output_folder(f))),
    "batch: output /dev/null": case("batch", "in", "-o", "/dev/null",
                                    message="not a regular file", setup=_folder_of_polygons),
    "batch: output /dev/full": case("batch", "in", "-o", "/dev/full",
                                    message="not a regular file", setup=_folder_of_polygons),
    "batch: output /dev/zero": case("batch", "in", "-o", "/dev/zero",
                                    message="not a regular file", setup=_folder_of_polygons),
    "batch: output is the input": case("batch", "@in.jsonl", "-o", "@in.jsonl",
                                       message="would overwrite the input",
                                       files={"in.jsonl": TRIANGLE + b"\n"}),
    "batch: output a polygon file of the input folder": case(
        "batch", "in", "-o", "in/out.json", message="read as a polygon",
        setup=_folder_of_polygons),
    "batch: a pretty-printed polygon file": case("batch", "@p.json", "-o", "out.jsonl",
                                                 message="not JSON Lines", files=P),
    "batch: input /dev/zero": case("batch", "/dev/zero", "-o", "out.jsonl",
                                   message="not a folder or a regular file"),
    "batch: missing input": case("batch", "nothere", "-o", "out.jsonl", message="No such file"),
    "batch: workers 0": case("batch", "in", "-o", "out.jsonl", "--workers", "0",
                             message="must be from 1", setup=_folder_of_polygons),
    "batch: max-vertices 0": case("batch", "in", "-o", "out.jsonl", "--max-vertices", "0",
                                  message="must be from 3", setup=_folder_of_polygons),
    "batch: radius 1e9999": case("batch", "in", "-o", "out.jsonl", "--radius", "1e9999",
                                 message="exceeds the limit", setup=_folder_of_polygons),
    "batch: radius with 3000 digits": case("batch", "in", "-o", "out.jsonl", "--radius",
                                           LONG_DENOMINATOR, message="exceeds the limit",
                                           setup=_folder_of_polygons),
    "batch: scheduler without dask": case("batch", "in", "-o", "out.jsonl", "--scheduler",
                                          "tcp://127.0.0.1:1", message="add --executor dask",
                                          setup=_folder_of_polygons),
    "batch: unreachable scheduler": case(
        "batch", "in", "-o", "out.jsonl", "--executor", "dask", "--scheduler",
        "tcp://127.0.0.1:1", "--scheduler-timeout", "1",
        message="--scheduler tcp://127.0.0.1:1: cannot connect", setup=_folder_of_polygons),
    "batch: engine and executor disagree": case(
        "batch", "in", "-o", "out.jsonl", "--engine", "dask", "--executor", "process",
        message="old name of --executor", setup=_folder_of_polygons),
    "batch: a foreign output": case("batch", "in", "-o", "out.jsonl", message="not for this input",
                                    setup=_foreign_output),
    "batch: a line too long is an error record": case(
        "batch", "@in.jsonl", "-o", "out.jsonl", "--no-progress", code=1, writes=("out.jsonl",),
        files={"in.jsonl": TRIANGLE + b"\n" + b"{not json\n"}),
    # -- fuzz --------------------------------------------------------------------------------
    "fuzz: unknown family": case("fuzz", "m:f", "--family", "nope", message="unknown family"),
    "fuzz: max-examples 0": case("fuzz", "m:f", "--max-examples", "0", message="--max-examples"),
    "fuzz: missing module": case("fuzz", "nothere:f", message="cannot import 'nothere'"),
    "fuzz: not MODULE:FUNCTION": case("fuzz", "justaname", message="MODULE:FUNCTION"),
    "fuzz: types 9": case("fuzz", "m:f", "--types", "9", message="--types"),
    "fuzz: unknown kind": case("fuzz", "m:f", "--kinds", "sideways", message="--kinds"),
}  # fmt: skip


def _snapshot(folder: Path) -> dict[str, tuple[int, bytes | None]]:
    """Every path below ``folder`` with its mode and contents (None for folders)."""
    found: dict[str, tuple[int, bytes | None]] = {}
    for path in sorted(folder.rglob("*")):
        mode = path.stat().st_mode
        found[str(path.relative_to(folder))] = (
            mode,
            path.read_bytes() if stat.S_ISREG(mode) else None,
        )
    return found


def _argv(case: Case) -> list[str]:
    return [a[1:] if a.startswith("@") else a for a in case.argv]


@pytest.mark.parametrize("name", sorted(CASES))
def test_corpus(
    name: str, tmp_path: Path, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    case = CASES[name]
    monkeypatch.chdir(tmp_path)
    for file_name, data in case.files.items():
        (tmp_path / file_name).write_bytes(data)
    if case.setup is not None:
        case.setup(tmp_path)
    capsys.readouterr()
    before = _snapshot(tmp_path)
    code = main(_argv(case))
    out, err = capsys.readouterr()
    assert code == case.code, err
    assert "Traceback" not in err and "internal error" not in err
    if case.code == 2 or case.message is not None:
        assert err.count("\n") == 1, err
    if case.message is not None:
        assert case.message in err, err
    after = _snapshot(tmp_path)
    for path in case.writes:
        after.pop(path, None)
        before.pop(path, None)
    assert after == before, "files were created, changed or removed"
    for text in (out, err):  # nothing a file holds reaches the terminal raw
        assert "\x1b" not in text and "\x00" not in text and "\r" not in text
        assert not any(0x80 <= ord(c) < 0xA0 for c in text)


def test_corpus_size() -> None:
    """At least 80 cases, and every subcommand among them (the note quotes the counts)."""
    counts: dict[str, int] = {}
    for name in CASES:
        command = name.split(":")[0].split(" ")[0] if ":" in name else "exactcap"
        counts[command] = counts.get(command, 0) + 1
    assert len(CASES) >= 80
    assert {"analyse", "check", "certify", "verify", "plot", "batch", "fuzz"} <= set(counts)


def test_escaped_name_is_shown_escaped(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    path = tmp_path / "p.json"
    path.write_bytes(polygon_named("evil\x1b[2J\nname"))
    assert main(["analyse", str(path)]) == 0
    first = capsys.readouterr().out.splitlines()[0]
    assert first.startswith("evil\\x1b[2J\\x0aname: 10 vertices")


def test_written_files_get_the_umask(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    """``plot`` files used to come out 0600 (the temporary file's mode)."""
    pytest.importorskip("matplotlib")
    monkeypatch.chdir(tmp_path)
    (tmp_path / "p.json").write_bytes(NOTCHED)
    (tmp_path / "g.json").write_bytes(GRASPS)
    old = os.umask(0o027)
    try:
        assert main(["plot", "p.json", "-o", "f.png"]) == 0
        assert main(["certify", "p.json", "g.json", "-o", "c.json"]) == 1
    finally:
        os.umask(old)
    assert stat.S_IMODE((tmp_path / "f.png").stat().st_mode) == 0o640
    assert stat.S_IMODE((tmp_path / "c.json").stat().st_mode) == 0o640
    os.chmod(tmp_path / "c.json", 0o604)  # a file replaced keeps its mode
    assert main(["certify", "p.json", "g.json", "-o", "c.json"]) == 1
    assert stat.S_IMODE((tmp_path / "c.json").stat().st_mode) == 0o604
    assert sorted(p.name for p in tmp_path.iterdir()) == ["c.json", "f.png", "g.json", "p.json"]


def test_a_full_disk_leaves_no_certificate(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    import errno

    monkeypatch.chdir(tmp_path)
    (tmp_path / "p.json").write_bytes(NOTCHED)
    (tmp_path / "g.json").write_bytes(GRASPS)
    (tmp_path / "c.json").write_bytes(b"old")
    real_fdopen = os.fdopen

    class Full(io.BufferedWriter):  # the disk fills up halfway through the certificate
        def write(self, data: object) -> int:
            raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC))

    def fdopen(fd: int, *args: object, **kwargs: object) -> object:
        return Full(io.FileIO(fd, "wb"))

    monkeypatch.setattr(os, "fdopen", fdopen)
    assert main(["certify", "p.json", "g.json", "-o", "c.json"]) == 2
    monkeypatch.setattr(os, "fdopen", real_fdopen)
    err = capsys.readouterr().err
    assert "c.json: cannot write: No space left on device" in err and err.count("\n") == 1
    assert (tmp_path / "c.json").read_bytes() == b"old"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["c.json", "g.json", "p.json"]


@pytest.mark.parametrize(
    "argv",
    [
        ["analyse", "big.json"],
        ["analyse", "big.json", "--json"],
        ["analyse", "big.json", "--global"],
        ["analyse", "big.json", "--radius", "1/10"],
        ["analyse", "big.json", "--radius", "1/10", "--json"],
        ["check", "big.json"],
        ["check", "big.json", "--radius", "1/10"],
        ["certify", "big.json", "g.json", "-o", "c.json"],
    ],
)
def test_exact_numbers_of_any_size_print(
    argv: list[str], tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    """Coordinates within the limits (denominators of 4000 bits) give results beyond
    CPython's 4300-digit ``str``: they used to end in an internal error."""
    big = 2**4000 + 12345
    vertices = json.loads(NOTCHED)["vertices"]
    document = {"vertices": [[f"{x}/{big}", f"{y}/{big + 2}"] for x, y in vertices]}
    monkeypatch.chdir(tmp_path)
    (tmp_path / "big.json").write_text(json.dumps(document))
    (tmp_path / "g.json").write_text(json.dumps({"grasps": [TYPE1]}))
    assert main(argv) in (0, 1)
    if argv[0] == "certify":
        assert main(["verify", "c.json"]) == 0
