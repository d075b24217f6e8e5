"""Progress of long computations: announced where the work is, shown only where asked.

A long loop announces itself with :func:`task`::

    with task("exact search", total=rows) as advance:
        for row in rows:
            ...
            advance(1)

By default nothing is shown and ``advance`` does nothing (one context-variable lookup per
task, one empty call per step). A front end that wants a display installs a
:class:`Sink` for a block of code with :func:`showing`: the command line installs a
:class:`TerminalBar` on stderr when stderr is a terminal and ``--quiet`` was not given.
What a computation returns or writes never depends on whether progress is shown. Nested
tasks nest their bars.
"""

from __future__ import annotations

import os
import sys
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from contextvars import ContextVar
from typing import Any, Protocol, TextIO

__all__ = ["Sink", "TerminalBar", "showing", "task"]

#: Seconds a task runs before its bar appears (short commands show nothing); the
#: environment variable ``EXACTCAP_PROGRESS_DELAY`` overrides it (the tests set 0).
DEFAULT_DELAY = 1.0


class Sink(Protocol):
    """Where progress goes: a task starts, advances by some steps, stops."""

    def start(self, label: str, total: int | None) -> None: ...
    def advance(self, steps: int) -> None: ...
    def stop(self) -> None: ...


_SINK: ContextVar[Sink | None] = ContextVar("exactcap_progress", default=None)


def _ignore(steps: int) -> None:
    """The step function when nothing is shown."""


@contextmanager
def task(label: str, total: int | None = None) -> Iterator[Callable[[int], None]]:
    """A unit of long work with ``total`` steps (None: unknown); yields the step function."""
    sink = _SINK.get()
    if sink is None:
        yield _ignore
        return
    sink.start(label, total)
    try:
        yield sink.advance
    finally:
        sink.stop()


@contextmanager
def showing(sink: Sink | None) -> Iterator[None]:
    """Send the progress of the tasks run in this block to ``sink`` (None: nowhere)."""
    token = _SINK.set(sink)
    try:
        yield
    finally:
        _SINK.reset(token)


class TerminalBar:
    """Progress bars on a terminal stream (tqdm), each shown once its task has run for
    ``delay`` seconds and cleared when it stops."""

    def __init__(self, stream: TextIO | None = None, delay: float | None = None) -> None:
        self.stream = stream if stream is not None else sys.stderr
        self.delay = _delay_from_environment() if delay is None else delay
        self._bars: list[Any] = []

    def start(self, label: str, total: int | None) -> None:
        from tqdm import tqdm

        columns, rows = _size(self.stream)
        self._bars.append(
            tqdm(
                total=total,
                desc=label,
                file=self.stream,
                delay=self.delay,
                leave=False,
                position=len(self._bars),
                # A terminal that reports no size (a fresh pseudo-terminal) gets 80 x 24:
                # tqdm would hide every bar below a height of 0.
                ncols=columns or 80,
                nrows=rows or 24,
                dynamic_ncols=bool(columns),
            )
        )

    def advance(self, steps: int) -> None:
        if self._bars:
            self._bars[-1].update(steps)

    def stop(self) -> None:
        if self._bars:
            self._bars.pop().close()


def _size(stream: TextIO) -> tuple[int, int]:
    """The terminal's columns and lines (0 when unknown)."""
    try:
        size = os.get_terminal_size(stream.fileno())
    except (OSError, ValueError, AttributeError):
        return 0, 0
    return size.columns, size.lines


def _delay_from_environment() -> float:
    text = os.environ.get("EXACTCAP_PROGRESS_DELAY")
    if text is None:
        return DEFAULT_DELAY
    try:
        value = float(text)
    except ValueError:
        return DEFAULT_DELAY
    return value if 0 <= value <= 3600 else DEFAULT_DELAY
