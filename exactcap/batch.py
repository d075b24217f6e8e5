"""Batches: analyse a folder or a JSON Lines file of polygons, resumably, on every core.

``exactcap batch INPUT -o OUTPUT``: INPUT is a folder of polygon files (``*.json``, in
name order) or a JSON Lines file (one polygon document a line). OUTPUT is a JSON Lines
file with exactly one record per input, in input order::

    {"key": "notched-rectangle.json", "status": "ok", "result": {... as analyse --json ...}}
    {"key": "line 17", "status": "error", "error": "edges 3 and 7 cross at (2, 5/3)"}

Crash safety: records are committed to ``OUTPUT.partial`` with a single ``write`` of each
whole line, and only in input order (results that finish early wait in memory, for at most
the window of tasks in flight); when the last one is in, ``OUTPUT.partial`` is renamed to
``OUTPUT``. So ``OUTPUT`` is absent, the old file or complete, and the journal an ordered
prefix apart from at most one torn last line after a hard kill; rerunning the same command
checks that prefix against the input, drops a torn line, skips what is done and appends the
rest, never duplicating a record. Records hold no timestamps: an interrupted and resumed
run writes the same bytes as an uninterrupted one. Resuming reads the first 64 KiB of each
committed line, so its memory does not grow with the records' size; only regular files are
read or written.

Executors: a local process pool over all cores (default), or Dask (``executor="dask"``,
``pip install '.[dask]'``) on a ``LocalCluster`` or the scheduler given. A bad polygon
becomes an error record; a worker that dies (out of memory, a crash) is replaced and its
task retried once before it is recorded as an error. JSON Lines input is read a line at a
time when its task is submitted, so memory holds the tasks in flight, not the file.
"""

from __future__ import annotations

import concurrent.futures
import json
import os
import re
import stat
import sys
from collections.abc import Callable, Iterator
from dataclasses import dataclass
from fractions import Fraction
from pathlib import Path
from typing import Any

from exactcap.errors import ExactcapError, InputError
from exactcap.files import LineJournal, refuse_inputs
from exactcap.grasps.analysis import analyse
from exactcap.inputs.exact_json import JsonSyntaxError, parse_json
from exactcap.inputs.limits import DEFAULT_LIMITS, Limits
from exactcap.inputs.polygon_files import polygon_from_document
from exactcap.reports.formatting import compact_dumps
from exactcap.reports.grasps import compact_analysis

__all__ = [
    "BatchOptions",
    "Item",
    "Record",
    "Summary",
    "analyse_item",
    "iter_items",
    "record_of",
    "run_batch",
]


@dataclass(frozen=True, slots=True)
class BatchOptions:
    """The analysis options applied to every polygon (as for ``exactcap analyse``):
    ``types`` searched (None: all), ``immobilizing`` only, the first ``top`` listed."""

    merge_collinear: bool = False
    stretching: str = "immobilizing"
    limits: Limits = DEFAULT_LIMITS
    radius: Fraction = Fraction(0)  # > 0: disc fingers (the record holds the radius)
    types: frozenset[int] | None = None
    immobilizing: bool = False
    top: int | None = None


@dataclass(frozen=True, slots=True)
class Record:
    """One output record: its key, its status and the JSON Lines line that holds it."""

    key: str
    status: str
    line: bytes


@dataclass(frozen=True, slots=True)
class Item:
    """One input: its key in the output, and a file path or the text of a JSON line.

    A line of a JSON Lines file is first known by its place (``path``, ``offset`` and
    ``length``, with ``text`` None and ``line`` True) and read just before it is analysed.
    """

    key: str
    path: str | None
    text: str | None
    offset: int = 0
    length: int = 0
    line: bool = False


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


def iter_items(source: str | Path, limits: Limits = DEFAULT_LIMITS) -> list[Item]:
    """The inputs of a folder (``*.json`` by name) or of a JSON Lines file (by line).

    A JSON Lines file is scanned for line ends in bounded memory (a line longer than
    ``limits.max_file_bytes`` is refused); each line is read when it is analysed. A file
    that is one pretty-printed JSON document rather than JSON Lines is refused.
    """
    source = Path(source)
    try:
        mode = source.stat().st_mode
    except OSError as error:
        raise InputError(f"{source}: cannot read: {error.strerror or error}") from None
    if stat.S_ISDIR(mode):
        return [
            Item(path.name, str(path), None)
            for path in sorted(source.glob("*.json"), key=lambda p: p.name)
        ]
    if not stat.S_ISREG(mode):
        raise InputError(f"{source}: is not a folder or a regular file (a device or a pipe)")
    items = []
    try:
        with source.open("rb") as handle:
            number = offset = 0
            while True:
                raw = handle.readline(limits.max_file_bytes + 2)
                if not raw:
                    break
                number += 1
                if len(raw) > limits.max_file_bytes + 1:
                    raise InputError(
                        f"{source}: line {number} is longer than the limit of "
                        f"{limits.max_file_bytes} bytes"
                    )
                if raw.strip():
                    items.append(
                        Item(f"line {number}", str(source), None, offset, len(raw), line=True)
                    )
                offset += len(raw)
    except OSError as error:
        raise InputError(f"{source}: cannot read: {error.strerror or error}") from None
    if items:
        _refuse_one_document(source, _read_line(items[0]), limits)
    return items


_OPENING = re.compile(r"\s*[\[{]")


def _refuse_one_document(source: Path, first_line: str, limits: Limits) -> None:
    """Refuse a pretty-printed JSON file given as JSON Lines (its first line is not JSON,
    the whole file is): every line would become a bogus error record."""
    if not _OPENING.match(first_line):
        return
    try:
        parse_json(first_line, limits)
        return
    except InputError:
        pass
    if source.stat().st_size > limits.max_file_bytes:
        return
    try:
        parse_json(source.read_bytes().decode("utf-8"), limits)
    except (InputError, UnicodeDecodeError):
        return
    raise InputError(
        f"{source}: holds one JSON document over several lines, not JSON Lines (one polygon "
        "a line): give batch the folder it is in, or analyse it with exactcap analyse"
    )


def _read_line(item: Item) -> str:
    """The text of a JSON Lines item (its line, read now)."""
    assert item.path is not None
    with open(item.path, "rb") as handle:
        handle.seek(item.offset)
        raw = handle.read(item.length)
    return raw.decode("utf-8", errors="surrogateescape")


def _loaded(item: Item) -> Item:
    """The item with its text in memory (JSON Lines), ready to send to a worker."""
    if not item.line or item.text is not None:
        return item
    return Item(item.key, None, _read_line(item), line=True)


def analyse_item(item: Item, options: BatchOptions) -> dict[str, Any]:
    """The output record of one input as a dict; never raises for bad input (an error
    record). The batch itself writes :func:`record_of`'s line, which holds this record."""
    loaded: dict[str, Any] = json.loads(record_of(item, options).line)
    return loaded


def record_of(item: Item, options: BatchOptions) -> Record:
    """The output record of one input, laid out as its line; never raises for bad input.

    An ``"ok"`` record's result is written from the grasp table (the text of ``analyse
    --json`` on one line, :func:`exactcap.reports.grasps.compact_analysis`).
    """
    key = json.dumps(item.key, ensure_ascii=False)
    try:
        result = _result(item, options)
    except (ExactcapError, OSError) as error:
        message = str(error) if isinstance(error, ExactcapError) else f"cannot read: {error}"
        return _error_record(item.key, " ".join(message.split()))
    except (MemoryError, RecursionError) as error:
        return _error_record(item.key, f"resources exhausted: {type(error).__name__}")
    line = f'{{"key":{key},"status":"ok","result":{result}}}\n'
    return Record(item.key, "ok", line.encode("utf-8", errors="surrogateescape"))


def _error_record(key: str, message: str) -> Record:
    document = {"key": key, "status": "error", "error": message}
    return Record(key, "error", _record_line(document))


def _result(item: Item, options: BatchOptions) -> str:
    """The result of one input as one line of JSON; raises for bad input."""
    if item.path is not None:
        path = Path(item.path)
        options.limits.check_size(path.stat().st_size)
        raw = path.read_bytes()
        try:
            text = raw.decode("utf-8")
        except UnicodeDecodeError as error:
            raise InputError(f"not UTF-8 text (byte {error.start})") from None
    else:
        item = _loaded(item)
        assert item.text is not None
        options.limits.check_size(len(item.text))
        try:
            text = item.text.encode("utf-8").decode("utf-8")
        except UnicodeEncodeError:
            raise InputError("not UTF-8 text") from None
    try:
        document = parse_json(text, options.limits)
    except JsonSyntaxError as error:
        if item.path is None:  # one line of a JSON Lines file: the key names the line
            raise InputError(error.in_one_line()) from None
        raise
    polygon = polygon_from_document(
        document,
        merge_collinear=options.merge_collinear,
        default_name=Path(item.key).stem if item.path else None,
        limits=options.limits,
    )
    if options.radius > 0:
        from exactcap.discs.grasps import analyse_disc, select_grasps
        from exactcap.reports.discs import disc_document

        discs = analyse_disc(
            polygon, options.radius, include_stretching=options.stretching != "none"
        )
        if options.types is not None or options.immobilizing or options.top:
            discs = select_grasps(discs, options.types, options.immobilizing, options.top)
        return compact_dumps(disc_document(discs))
    analysis = analyse(polygon, include_stretching=options.stretching, types=options.types)  # type: ignore[arg-type]
    return compact_analysis(analysis, options.top)


def _record_line(record: dict[str, Any]) -> bytes:
    return (compact_dumps(record) + "\n").encode("utf-8")


#: The start of every record line this module writes: its key (a JSON string) and status.
_HEAD = re.compile(rb'\{"key":("(?:[^"\\]|\\.)*"),"status":"(ok|error)"')


class _Output:
    """The output: records appended in input order through a journal (``OUTPUT.partial``)
    that is renamed to ``OUTPUT`` when the last record is in."""

    def __init__(self, path: Path, items: list[Item]) -> None:
        self.journal = LineJournal(path)
        self.failed_before = 0
        self.done = self._resume(items)
        self.complete = self.done == len(items) and self.journal.path.exists()

    def _resume(self, items: list[Item]) -> int:
        """How many inputs are committed already (journal, or a finished or older output),
        checked against the input; a torn last line is dropped."""
        journal = self.journal
        source = journal.partial if journal.partial.exists() else journal.path
        if not source.exists():
            return 0
        if source == journal.partial and journal.path.exists():
            raise InputError(
                f"{journal.path}: both it and {journal.partial.name} exist; "
                "remove the one you do not want"
            )
        heads = journal.line_heads(source)
        for position, head in enumerate(heads):
            match = _HEAD.match(head)
            if match is None:
                raise InputError(f"{source}: line {position + 1} is not a batch record")
            key = json.loads(match.group(1))
            self.failed_before += match.group(2) == b"error"
            if position >= len(items) or key != items[position].key:
                raise InputError(
                    f"{source}: record {position + 1} is for {key!r}, not for this input "
                    "(a different input or options? remove the file to start again)"
                )
        if source == journal.path and len(heads) < len(items):  # an unfinished older output
            os.replace(journal.path, journal.partial)
        return len(heads)

    def append(self, record: Record) -> None:
        self.journal.append(record.line)

    def close(self, finished: bool) -> None:
        """Sync the journal; rename it to the output when every record is in."""
        if self.complete:
            return
        if finished:
            self.journal.finish()
        else:
            self.journal.close()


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
    executor: str = "process",
    workers: int | None = None,
    scheduler: str | None = None,
    scheduler_timeout: float = 10.0,
    progress: bool | None = None,
    engine: str | None = None,
) -> Summary:
    """Analyse every input of ``source`` into ``output`` (see the module docstring).

    ``executor`` is ``"process"`` or ``"dask"`` (``engine`` is its old name, still taken).
    The output may not be an input: not ``source`` itself, nor a ``*.json`` file in the
    ``source`` folder (the next run would read it as a polygon).
    """
    if engine is not None:
        executor = engine
    if executor not in ("process", "dask"):
        raise InputError(f"unknown executor {executor!r} (process or dask)")
    source, output = Path(source), Path(output)
    refuse_inputs(output, [source], "output")
    if source.is_dir() and output.suffix == ".json" and output.resolve().parent == source.resolve():
        raise InputError(f"{output}: a .json file in the input folder would be read as a polygon")
    items = iter_items(source, options.limits)
    out = _Output(output, items)
    summary = Summary(skipped=out.done, skipped_failed=out.failed_before)
    todo = items[out.done :]
    bar = _progress(len(items), out.done, progress)
    finished = False
    try:
        if executor == "process":
            results = _process_pool(todo, options, workers)
        else:
            results = _dask(todo, options, workers, scheduler, scheduler_timeout)
        for record in results:
            out.append(record)
            if record.status == "ok":
                summary.done += 1
            else:
                summary.failed += 1
            if bar is not None:
                bar.update(1)
        finished = True
    finally:
        out.close(finished)
        if bar is not None:
            bar.close()
    return summary


def _in_order(
    todo: list[Item], submit: Callable[[Item], Any], wait_any: Callable[[set[Any]], set[Any]],
    result_of: Callable[[Any], Record], window: int,
) -> Iterator[Record]:  # fmt: skip
    """Run tasks with at most ``window`` in flight and yield records in input order."""
    pending: dict[Any, int] = {}
    finished: dict[int, Record] = {}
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


def _process_pool(todo: list[Item], options: BatchOptions, workers: int | None) -> Iterator[Record]:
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
            future = executor.submit(record_of, _loaded(item), options)
        except concurrent.futures.process.BrokenProcessPool:
            executor = fresh_pool(executor)
            future = executor.submit(record_of, _loaded(item), options)
        owner[future] = (item, executor)
        return future

    def wait_any(futures: set[Any]) -> set[Any]:
        done, _ = concurrent.futures.wait(futures, return_when=concurrent.futures.FIRST_COMPLETED)
        return done

    def result_of(future: Any) -> Record:
        item, executor = owner.pop(future)
        while True:
            try:
                record: Record = future.result()
                return record
            except concurrent.futures.process.BrokenProcessPool:
                attempts[item.key] = attempts.get(item.key, 0) + 1
                if attempts[item.key] >= 2:
                    return _error_record(
                        item.key, "the worker analysing it died twice (memory or a crash)"
                    )
                executor = fresh_pool(executor)
                future = executor.submit(record_of, _loaded(item), options)

    try:
        yield from _in_order(todo, submit, wait_any, result_of, window=4 * count)
    finally:
        pool[0].shutdown(wait=True, cancel_futures=True)


def _dask(
    todo: list[Item],
    options: BatchOptions,
    workers: int | None,
    scheduler: str | None,
    timeout: float,
) -> Iterator[Record]:
    try:
        from dask.distributed import Client, LocalCluster, wait
    except ImportError:
        raise InputError(
            "--executor dask needs dask: pip install '.[dask]' in exactcap's folder"
        ) from None
    count = workers or os.cpu_count() or 1
    cluster = None
    if scheduler is None:
        cluster = LocalCluster(
            n_workers=count, threads_per_worker=1, processes=True, dashboard_address=None
        )
        client = Client(cluster)
    else:
        try:
            client = Client(scheduler, timeout=timeout)
        except (OSError, TimeoutError, ValueError, TypeError) as error:
            reason = " ".join(str(error).split()) or type(error).__name__
            raise InputError(
                f"--scheduler {scheduler}: cannot connect within {timeout:g} s: {reason}"
            ) from None

    def submit(item: Item) -> Any:
        return client.submit(record_of, _loaded(item), options, pure=False)

    def wait_any(futures: set[Any]) -> set[Any]:
        return set(wait(list(futures), return_when="FIRST_COMPLETED").done)

    try:
        yield from _in_order(todo, submit, wait_any, lambda f: f.result(), window=4 * count)
    finally:
        client.close()
        if cluster is not None:
            cluster.close()
