"""Batches: ordered, resumable after SIGKILL without loss or duplicates, same on Dask."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from benchmarks.polygons import random_star_polygon
from exactcap.batch import BatchOptions, Item, analyse_item, iter_items, run_batch
from exactcap.cli import main
from tests.helpers import NOTCHED_RECTANGLE as NOTCHED
from tests.helpers import ROOT


def dataset(folder: Path, count: int, bad_every: int = 7) -> list[str]:
    """``count`` small polygons (stars of 20 to 40 vertices), every ``bad_every``-th broken."""
    folder.mkdir(parents=True, exist_ok=True)
    names = []
    for k in range(count):
        name = f"p{k:04d}.json"
        if k % bad_every == 3:
            document: dict = {"vertices": [[0, 0], [2, 2], [2, 0], [0, 2]]}  # crossing edges
        else:
            document = {"vertices": random_star_polygon(20 + k % 21, seed=k)}
        (folder / name).write_text(json.dumps(document))
        names.append(name)
    return names


def records(path: Path) -> list[dict]:
    return [json.loads(line) for line in path.read_text().splitlines()]


def test_folder_batch_is_ordered_with_error_records(tmp_path: Path) -> None:
    names = dataset(tmp_path / "in", 30)
    summary = run_batch(tmp_path / "in", tmp_path / "out.jsonl", workers=2)
    got = records(tmp_path / "out.jsonl")
    assert [r["key"] for r in got] == names
    assert (
        summary.failed == sum(1 for k in range(30) if k % 7 == 3)
        and summary.done == 30 - summary.failed
    )
    error = next(r for r in got if r["status"] == "error")
    assert error["error"] == "edges 0 and 2 cross at (1, 1)"
    ok = next(r for r in got if r["status"] == "ok")
    assert ok["result"]["polygon"]["vertices"] >= 20


def test_jsonl_input_and_resume_skips_done(tmp_path: Path) -> None:
    lines = [json.dumps({"vertices": random_star_polygon(25, seed=k)}) for k in range(12)]
    lines.insert(5, "{not json")
    source = tmp_path / "in.jsonl"
    source.write_text("\n".join(lines) + "\n")
    out = tmp_path / "out.jsonl"
    first = run_batch(source, out, workers=2)
    assert first.done == 12 and first.failed == 1
    assert records(out)[5] == {
        "key": "line 6",
        "status": "error",
        "error": records(out)[5]["error"],
    }
    again = run_batch(source, out, workers=2)
    assert again.done == 0 and again.skipped == 13 and again.skipped_failed == 1
    assert len(records(out)) == 13


def test_torn_last_line_is_dropped_on_resume(tmp_path: Path) -> None:
    dataset(tmp_path / "in", 6)
    out = tmp_path / "out.jsonl"
    run_batch(tmp_path / "in", out, workers=1)
    complete = out.read_bytes()
    out.write_bytes(complete + b'{"key":"p0006.json","status":"o')  # a hard kill mid-write
    run_batch(tmp_path / "in", out, workers=1)
    assert out.read_bytes() == complete


def test_resume_refuses_a_foreign_output(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    dataset(tmp_path / "in", 4)
    out = tmp_path / "out.jsonl"
    out.write_text('{"key":"other.json","status":"ok","result":{}}\n')
    assert main(["batch", str(tmp_path / "in"), "-o", str(out)]) == 2
    assert "not for this input" in capsys.readouterr().err


def test_kill_and_resume(tmp_path: Path) -> None:
    """Killed mid-run, the output does not exist yet; the journal holds a prefix the rerun
    resumes; the finished output is the uninterrupted run's, byte for byte."""
    names = dataset(tmp_path / "in", 240, bad_every=11)
    out = tmp_path / "out.jsonl"
    journal = tmp_path / "out.jsonl.partial"
    reference = tmp_path / "reference.jsonl"
    run_batch(tmp_path / "in", reference, workers=2)
    command = [
        sys.executable,
        "-m",
        "exactcap.cli",
        "batch",
        str(tmp_path / "in"),
        "-o",
        str(out),
        "--workers",
        "2",
    ]
    process = subprocess.Popen(command, start_new_session=True, stderr=subprocess.DEVNULL)
    deadline = time.monotonic() + 60
    while time.monotonic() < deadline and (
        not journal.exists() or journal.read_bytes().count(b"\n") < 40
    ):
        time.sleep(0.02)
    os.killpg(process.pid, signal.SIGKILL)  # the whole group: the batch and its workers
    process.wait()
    partial = journal.read_bytes().count(b"\n")
    assert 0 < partial < len(names), "the kill should land mid-run"
    assert not out.exists()
    subprocess.run(command, check=False, stderr=subprocess.DEVNULL)
    got = records(out)
    assert [r["key"] for r in got] == names  # every input exactly once, in order
    assert out.read_bytes() == reference.read_bytes()  # identical to an uninterrupted run
    assert not journal.exists()


def test_dask_engine_gives_the_same_output(tmp_path: Path) -> None:
    pytest.importorskip("dask.distributed")
    dataset(tmp_path / "in", 20)
    run_batch(tmp_path / "in", tmp_path / "process.jsonl", workers=2)
    run_batch(tmp_path / "in", tmp_path / "dask.jsonl", engine="dask", workers=2)
    assert (tmp_path / "dask.jsonl").read_bytes() == (tmp_path / "process.jsonl").read_bytes()


def test_cli_batch(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    dataset(tmp_path / "in", 8)
    assert (
        main(["batch", str(tmp_path / "in"), "-o", str(tmp_path / "o.jsonl"), "--no-progress"]) == 1
    )
    assert "done" in capsys.readouterr().err
    assert main(["batch", str(tmp_path / "missing"), "-o", str(tmp_path / "o2.jsonl")]) == 2


def test_items_never_raise() -> None:
    options = BatchOptions()
    for text in [
        "",
        "[]",
        '{"vertices": 5}',
        "\ud800",
        '{"vertices": [[1e999999, 0], [1, 0], [0, 1]]}',
    ]:
        record = analyse_item(Item("x", None, text), options)
        assert record["status"] == "error" and "\n" not in record["error"]
    assert iter_items(ROOT / "examples")


def test_jsonl_syntax_errors_name_the_column_not_line_1(tmp_path: Path) -> None:
    """The record's key names the line; the error used to say 'at line 1 column 1' too."""
    source = tmp_path / "in.jsonl"
    source.write_text('{"vertices": [[0, 0], [4, 0], [0, 3]]}\n\n   {not json}\n')
    run_batch(source, tmp_path / "out.jsonl", workers=1)
    bad = records(tmp_path / "out.jsonl")[1]
    assert bad["key"] == "line 3"
    assert (
        bad["error"]
        == "invalid JSON at column 5: Expecting property name enclosed in double quotes"
    )


def test_resume_reads_committed_records_in_bounded_memory(tmp_path: Path) -> None:
    """A journal whose records are tens of MB long is resumed reading 64 KiB of each."""
    import tracemalloc

    from exactcap.batch import _Output

    items = [Item(f"p{k}.json", None, "{}") for k in range(3)]
    journal = tmp_path / "out.jsonl.partial"
    huge = '{"key":"p0.json","status":"ok","result":{"pad":"' + "x" * 30_000_000 + '"}}\n'
    journal.write_text(huge + '{"key":"p1.json","status":"error","error":"no"}\n')
    tracemalloc.start()
    output = _Output(tmp_path / "out.jsonl", items)
    peak = tracemalloc.get_traced_memory()[1]
    tracemalloc.stop()
    assert (output.done, output.failed_before) == (2, 1)
    assert peak < 8_000_000  # the 30 MB record is never held whole
    output.close(finished=False)


def test_a_full_disk_is_a_clean_error(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    """ENOSPC while committing a record: exit 2 naming the journal; the output does not
    exist; the journal is a prefix that a rerun (with space again) completes."""
    import errno

    dataset(tmp_path / "in", 6)
    real_write = os.write
    calls = {"n": 0}

    def full_after_two(fd: int, data: bytes) -> int:
        calls["n"] += 1
        if calls["n"] > 2:
            raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC))
        return real_write(fd, data)

    monkeypatch.setattr(os, "write", full_after_two)
    out = tmp_path / "out.jsonl"
    code = main(["batch", str(tmp_path / "in"), "-o", str(out), "--workers", "1"])
    err = capsys.readouterr().err
    assert code == 2 and "out.jsonl.partial: cannot write: No space left on device" in err
    assert err.count("\n") == 1 and not out.exists()
    monkeypatch.setattr(os, "write", real_write)
    assert main(["batch", str(tmp_path / "in"), "-o", str(out), "--workers", "1"]) == 1
    run_batch(tmp_path / "in", tmp_path / "reference.jsonl", workers=1)
    assert out.read_bytes() == (tmp_path / "reference.jsonl").read_bytes()


def test_records_are_the_documents_of_analyse(tmp_path: Path) -> None:
    """Each ok record's result is --json's document (the table writer, compact), and the
    line is what json.dumps of the record writes; floats beyond the double range (which
    once crashed the batch) are null, as in --json."""
    from exactcap.batch import record_of
    from exactcap.grasps.analysis import analyse
    from exactcap.inputs.polygon_files import load_polygon
    from exactcap.reports.formatting import compact_dumps
    from exactcap.reports.grasps import analysis_document

    big = 2**1100
    (tmp_path / "huge.json").write_text(
        json.dumps({"vertices": [[x * big, y * big] for x, y in NOTCHED]})
    )
    for path in [*sorted((ROOT / "examples").glob("*.json")), tmp_path / "huge.json"]:
        if path.name.endswith(".grasps.json"):
            continue
        record = record_of(Item(path.name, str(path), None), BatchOptions(stretching="all"))
        expected = {"key": path.name, "status": "ok"}
        try:
            analysis = analyse(load_polygon(path), include_stretching="all")
            expected["result"] = analysis_document(analysis)
        except Exception:  # a polygon the batch refuses: an error record
            assert record.status == "error"
            continue
        assert record.line == (compact_dumps(expected) + "\n").encode()


def test_batch_selection_options(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    dataset(tmp_path / "in", 3, bad_every=100)
    out = tmp_path / "out.jsonl"
    argv = ["batch", str(tmp_path / "in"), "-o", str(out), "--workers", "1", "--no-progress"]
    assert main([*argv, "--immobilizing", "--top", "3"]) == 0
    for record in records(out):
        grasps = record["result"]["grasps"]
        assert len(grasps) <= 3 and all(g["immobilizing"] for g in grasps)
        assert set(record["result"]["counts"]["squeezing"]) == {"1", "2"}
