"""Batches: analyse a folder or a JSON Lines file of polygons, resumably, on every core.

``exactcap batch INPUT -o OUTPUT``: INPUT is a folder of polygon files (``*.json``, in
name order) or a JSON Lines file (one polygon document a line). OUTPUT is a JSON Lines
file with exactly one record per input, in input order::

    {"key": "notched-rectangle.json", "status": "ok", "result": {... as analyse --json ...}}
    {"key": "line 17", "status": "error", "error": "edges 3 and 7 cross at (2, 5/3)"}

Crash safety: a record is committed with a single ``write`` of its whole line, and only
in input order (results that finish early wait in memory, for at most the window of
tasks in flight). So the output is always a complete, ordered prefix, apart from at most
one torn last line after a hard kill; rerunning the same command checks that prefix
against the input, drops a torn line, skips what is done and appends the rest, never
duplicating a record. Records hold no timestamps: an interrupted and resumed run writes
the same bytes as an uninterrupted one.

Engines: a local process pool over all cores (default), or Dask (``engine="dask"``,
``pip install 'exactcap[dask]'``) on a ``LocalCluster`` or the scheduler given. A bad
polygon becomes an error record; a worker that dies (out of memory, a crash) is replaced
and its task retried once before it is recorded as an error.
"""

from __future__ import annotations

import concurrent.futures
import json
import os
import sys
from collections.abc import Callable, Iterator
from dataclasses import dataclass
from fractions import Fraction
from pathlib import Path
from typing import Any

from exactcap.errors import ExactcapError, InputError
from exactcap.grasps.analysis import analyse
from exactcap.inputs.exact_json import parse_json
from exactcap.inputs.limits import DEFAULT_LIMITS, Limits
from exactcap.inputs.polygon_files import polygon_from_document
from exactcap.reports.grasps import analysis_document

__all__ = ["BatchOptions", "Item", "Summary", "analyse_item", "iter_items", "run_batch"]


@dataclass(frozen=True, slots=True)
class BatchOptions:
    """The analysis options applied to every polygon (as for ``exactcap analyse``)."""

    merge_collinear: bool = False
    stretching: str = "immobilizing"
    limits: Limits = DEFAULT_LIMITS
    radius: Fraction = Fraction(0)  # > 0: disc fingers (the record holds the radius)


@dataclass(frozen=True, slots=True)
class Item:
    """One input: its key in the output, and a file path or the text of a JSON line."""

    key: str
    path: str | None
    text: str | None


@dataclass(slots=True)
class Summary:
    """What a run did: records written now (ok and failed) and inputs already done."""

    done: int = 0
    failed: int = 0
    skipped: int = 0
    skipped_failed: int = 0

    @property
    def errors(self) -> int:
        """Error records in the whole output, earlier runs' included."""
        return self.failed + self.skipped_failed

    def __str__(self) -> str:
        text = f"{self.done} done, {self.failed} failed, {self.skipped} skipped"
        if self.skipped_failed:
            text += f" ({self.skipped_failed} of them error records from an earlier run)"
        return text


def iter_items(source: str | Path) -> list[Item]:
    """The inputs of a folder (``*.json`` by name) or of a JSON Lines file (by line)."""
    source = Path(source)
    if source.is_dir():
        return [
            Item(path.name, str(path), None)
            for path in sorted(source.glob("*.json"), key=lambda p: p.name)
        ]
    try:
        with source.open("rb") as handle:
            lines = handle.read().split(b"\n")
    except OSError as error:
        raise InputError(f"{source}: cannot read: {error.strerror or error}") from None
    items = []
    for number, raw in enumerate(lines, start=1):
        if raw.strip():
            items.append(
                Item(f"line {number}", None, raw.decode("utf-8", errors="surrogateescape"))
            )
    return items


def analyse_item(item: Item, options: BatchOptions) -> dict[str, Any]:
    """The output record of one input; never raises for bad input (an error record)."""
    try:
        if item.path is not None:
            path = Path(item.path)
            options.limits.check_size(path.stat().st_size)
            raw = path.read_bytes()
            try:
                text = raw.decode("utf-8")
            except UnicodeDecodeError as error:
                raise InputError(f"not UTF-8 text (byte {error.start})") from None
        else:
            assert item.text is not None
            options.limits.check_size(len(item.text))
            try:
                text = item.text.encode("utf-8").decode("utf-8")
            except UnicodeEncodeError:
                raise InputError("not UTF-8 text") from None
        document = parse_json(text, options.limits)
        polygon = polygon_from_document(
            document,
            merge_collinear=options.merge_collinear,
            default_name=Path(item.key).stem if item.path else None,
            limits=options.limits,
        )
        if options.radius > 0:
            from exactcap.discs.grasps import analyse_disc
            from exactcap.reports.discs import disc_document

            discs = analyse_disc(
                polygon, options.radius, include_stretching=options.stretching != "none"
            )
            return {"key": item.key, "status": "ok", "result": disc_document(discs)}
        analysis = analyse(polygon, include_stretching=options.stretching)  # type: ignore[arg-type]
        return {"key": item.key, "status": "ok", "result": analysis_document(analysis)}
    except (ExactcapError, OSError) as error:
        message = str(error) if isinstance(error, ExactcapError) else f"cannot read: {error}"
        return {"key": item.key, "status": "error", "error": " ".join(message.split())}
    except (MemoryError, RecursionError) as error:
        return {
            "key": item.key,
            "status": "error",
            "error": f"resources exhausted: {type(error).__name__}",
        }


def _record_line(record: dict[str, Any]) -> bytes:
    text = json.dumps(record, separators=(",", ":"), ensure_ascii=False, allow_nan=False)
    return (text + "\n").encode("utf-8")


class _Output:
    """The output file: an ordered prefix of records, appended one whole line at a time."""

    def __init__(self, path: Path, items: list[Item]) -> None:
        self.path = path
        self.failed_before = 0
        self.done = self._resume(items)
        self.fd = os.open(path, os.O_WRONLY | os.O_APPEND | os.O_CREAT, 0o644)

    def _resume(self, items: list[Item]) -> int:
        """How many inputs the existing file already holds; drops a torn last line."""
        if not self.path.exists():
            return 0
        data = self.path.read_bytes()
        keep = data.rfind(b"\n") + 1  # a torn last line (a hard kill mid-write) is dropped
        lines = data[:keep].split(b"\n")[:-1]
        for position, line in enumerate(lines):
            try:
                record = json.loads(line)
                key = record["key"]
            except (ValueError, KeyError, TypeError):
                raise InputError(
                    f"{self.path}: line {position + 1} is not a batch record"
                ) from None
            self.failed_before += record.get("status") == "error"
            if position >= len(items) or key != items[position].key:
                raise InputError(
                    f"{self.path}: record {position + 1} is for {key!r}, not for this input "
                    "(a different input or options? remove the file to start again)"
                )
        if keep != len(data):
            with self.path.open("r+b") as handle:
                handle.truncate(keep)
        return len(lines)

    def append(self, record: dict[str, Any]) -> None:
        line = _record_line(record)
        written = 0
        while written < len(line):
            written += os.write(self.fd, line[written:])

    def close(self) -> None:
        os.fsync(self.fd)
        os.close(self.fd)


def _progress(total: int, initial: int, enabled: bool | None) -> Any:
    show = sys.stderr.isatty() if enabled is None else enabled
    try:
        from tqdm import tqdm
    except ImportError:  # pragma: no cover - tqdm is a dependency of the batch extra
        return None
    return tqdm(total=total, initial=initial, disable=not show, unit="polygon", file=sys.stderr)


def run_batch(
    source: str | Path,
    output: str | Path,
    options: BatchOptions = BatchOptions(),
    *,
    engine: str = "process",
    workers: int | None = None,
    scheduler: str | None = None,
    progress: bool | None = None,
) -> Summary:
    """Analyse every input of ``source`` into ``output`` (see the module docstring)."""
    items = iter_items(source)
    out = _Output(Path(output), items)
    summary = Summary(skipped=out.done, skipped_failed=out.failed_before)
    todo = items[out.done :]
    bar = _progress(len(items), out.done, progress)
    try:
        if engine == "process":
            results = _process_pool(todo, options, workers)
        elif engine == "dask":
            results = _dask(todo, options, workers, scheduler)
        else:
            raise InputError(f"unknown engine {engine!r} (process or dask)")
        for record in results:
            out.append(record)
            if record["status"] == "ok":
                summary.done += 1
            else:
                summary.failed += 1
            if bar is not None:
                bar.update(1)
    finally:
        out.close()
        if bar is not None:
            bar.close()
    return summary


def _in_order(
    todo: list[Item], submit: Callable[[Item], Any], wait_any: Callable[[set[Any]], set[Any]],
    result_of: Callable[[Any], dict[str, Any]], window: int,
) -> Iterator[dict[str, Any]]:  # fmt: skip
    """Run tasks with at most ``window`` in flight and yield records in input order."""
    pending: dict[Any, int] = {}
    finished: dict[int, dict[str, Any]] = {}
    next_submit = next_yield = 0
    while next_yield < len(todo):
        while next_submit < len(todo) and len(pending) + len(finished) < window:
            pending[submit(todo[next_submit])] = next_submit
            next_submit += 1
        if next_yield not in finished:
            for future in wait_any(set(pending)):
                finished[pending.pop(future)] = result_of(future)
        while next_yield in finished:
            yield finished.pop(next_yield)
            next_yield += 1


def _process_pool(
    todo: list[Item], options: BatchOptions, workers: int | None
) -> Iterator[dict[str, Any]]:
    """A local process pool; a pool broken by a dying worker is replaced, its tasks retried.

    Every task that was in the broken pool is resubmitted once to a fresh pool; a task that
    breaks a pool twice is recorded as an error, so one poisonous polygon cannot stop the
    batch (nor is it ever run in this process).
    """
    count = workers or os.cpu_count() or 1
    pool = [concurrent.futures.ProcessPoolExecutor(max_workers=count)]
    owner: dict[Any, tuple[Item, Any]] = {}
    attempts: dict[str, int] = {}

    def fresh_pool(broken: Any) -> Any:
        if pool[0] is broken:
            broken.shutdown(wait=False, cancel_futures=True)
            pool[0] = concurrent.futures.ProcessPoolExecutor(max_workers=count)
        return pool[0]

    def submit(item: Item) -> Any:
        executor = pool[0]
        try:
            future = executor.submit(analyse_item, item, options)
        except concurrent.futures.process.BrokenProcessPool:
            executor = fresh_pool(executor)
            future = executor.submit(analyse_item, item, options)
        owner[future] = (item, executor)
        return future

    def wait_any(futures: set[Any]) -> set[Any]:
        done, _ = concurrent.futures.wait(futures, return_when=concurrent.futures.FIRST_COMPLETED)
        return done

    def result_of(future: Any) -> dict[str, Any]:
        item, executor = owner.pop(future)
        while True:
            try:
                record: dict[str, Any] = future.result()
                return record
            except concurrent.futures.process.BrokenProcessPool:
                attempts[item.key] = attempts.get(item.key, 0) + 1
                if attempts[item.key] >= 2:
                    return {
                        "key": item.key,
                        "status": "error",
                        "error": "the worker analysing it died twice (memory or a crash)",
                    }
                executor = fresh_pool(executor)
                future = executor.submit(analyse_item, item, options)

    try:
        yield from _in_order(todo, submit, wait_any, result_of, window=4 * count)
    finally:
        pool[0].shutdown(wait=True, cancel_futures=True)


def _dask(
    todo: list[Item], options: BatchOptions, workers: int | None, scheduler: str | None
) -> Iterator[dict[str, Any]]:
    try:
        from dask.distributed import Client, LocalCluster, wait
    except ImportError:
        raise InputError("--engine dask needs dask: pip install 'exactcap[dask]'") from None
    count = workers or os.cpu_count() or 1
    cluster = None
    if scheduler is None:
        cluster = LocalCluster(
            n_workers=count, threads_per_worker=1, processes=True, dashboard_address=None
        )
        client = Client(cluster)
    else:
        client = Client(scheduler)

    def submit(item: Item) -> Any:
        return client.submit(analyse_item, item, options, pure=False)

    def wait_any(futures: set[Any]) -> set[Any]:
        return set(wait(list(futures), return_when="FIRST_COMPLETED").done)

    try:
        yield from _in_order(todo, submit, wait_any, lambda f: f.result(), window=4 * count)
    finally:
        client.close()
        if cluster is not None:
            cluster.close()
