"""How exactcap writes files: whole or not at all, with the user's permissions, never over
an input (low in the layers, beside :mod:`exactcap.arithmetic`, since every layer above may
write a file).

:func:`write_atomically` writes into a temporary file in the destination's own folder,
flushes and ``fsync``\\ s it, gives it the permissions a plain ``open(path, "w")`` would
(the user's umask for a new file, the old mode for a file it replaces), renames it over the
destination (atomic on POSIX) and ``fsync``\\ s the folder. A reader, a crash or a
``SIGKILL`` at any moment sees either no file, the old file, or the complete new one; a
failure (a full disk, a missing folder, no permission) removes the temporary file and
raises :class:`~exactcap.errors.OutputError` naming the path and the reason.

:func:`refuse_inputs` refuses an output path that is one of the command's inputs (the same
file, by inode when both exist), before anything is computed. Both are O(size written).

A long job that commits results as it goes (``exactcap batch``) writes through a
:class:`LineJournal`: whole lines appended to ``PATH.partial``, which a rerun resumes, and a
rename to ``PATH`` once the last line is in. ``PATH`` itself is again absent, old or
complete.
"""

from __future__ import annotations

import contextlib
import os
import stat
import tempfile
from collections.abc import Callable, Iterable
from pathlib import Path

from exactcap.errors import InputError, OutputError

__all__ = [
    "LineJournal",
    "check_writable_target",
    "default_mode",
    "refuse_inputs",
    "write_atomically",
]


def default_mode() -> int:
    """The permissions of a new file under the process's umask (``0o666 & ~umask``)."""
    mask = os.umask(0o022)
    os.umask(mask)
    return 0o666 & ~mask


def _same_file(a: Path, b: Path) -> bool:
    try:
        return os.path.samefile(a, b)
    except OSError:  # one of them does not exist: compare where they would be
        return a.resolve() == b.resolve()


def refuse_inputs(output: str | Path, inputs: Iterable[str | Path], what: str = "output") -> None:
    """Raise :class:`InputError` when ``output`` is one of ``inputs``."""
    target = Path(output)
    for source in inputs:
        if _same_file(target, Path(source)):
            raise InputError(f"{target}: the {what} would overwrite the input {source}")


def check_writable_target(path: str | Path) -> Path:
    """The destination as a :class:`Path`, refused unless it is absent or a regular file.

    A folder, a device (``/dev/null``, ``/dev/full``) or a pipe is not a place to commit a
    result to; the message says which it is.
    """
    target = Path(path)
    try:
        mode = target.stat().st_mode
    except FileNotFoundError:
        return target
    except OSError as error:
        raise OutputError(f"{target}: cannot write: {error.strerror or error}") from None
    if stat.S_ISDIR(mode):
        raise OutputError(f"{target}: is a folder, not a file")
    if not stat.S_ISREG(mode):
        raise OutputError(f"{target}: is not a regular file (a device or a pipe)")
    return target


def write_atomically(path: str | Path, content: bytes | str | Callable[[Path], None]) -> None:
    """Write ``content`` (bytes, text as UTF-8, or a function that writes the file at the
    path it is given) to ``path`` atomically (see the module docstring)."""
    target = check_writable_target(path)
    folder = target.parent if str(target.parent) else Path(".")
    try:
        mode = target.stat().st_mode & 0o7777
    except OSError:
        mode = default_mode()
    try:
        descriptor, name = tempfile.mkstemp(
            dir=folder, prefix=f".{target.name}.", suffix=target.suffix
        )
    except OSError as error:
        raise OutputError(f"{target}: cannot write: {error.strerror or error}") from None
    temporary = Path(name)
    try:
        with os.fdopen(descriptor, "wb") as handle:
            if isinstance(content, str | bytes):
                handle.write(content.encode("utf-8") if isinstance(content, str) else content)
        if callable(content):
            content(temporary)
        with temporary.open("rb+") as handle:
            os.fsync(handle.fileno())
        os.chmod(temporary, mode)
        os.replace(temporary, target)
        _sync_folder(folder)
    except OSError as error:
        raise OutputError(f"{target}: cannot write: {error.strerror or error}") from None
    finally:
        temporary.unlink(missing_ok=True)


def _sync_folder(folder: Path) -> None:
    """Make a rename in ``folder`` durable (where the platform can open a folder)."""
    with contextlib.suppress(OSError):
        descriptor = os.open(folder, os.O_RDONLY)
        try:
            os.fsync(descriptor)
        finally:
            os.close(descriptor)


#: Bytes of each line :meth:`LineJournal.line_heads` keeps (a line can be far longer).
HEAD_BYTES = 64 * 1024
_CHUNK_BYTES = 1 << 20


class LineJournal:
    """An output written one whole line at a time through ``PATH.partial``.

    :meth:`line_heads` reads what an interrupted run committed (the first bytes of every
    complete line, in bounded memory however long the lines) and drops a torn last line;
    :meth:`append` commits a line with one ``write`` in append mode (the journal is created
    with the first line); :meth:`finish` syncs and renames the journal to ``PATH``. Only
    regular files are read or written.
    """

    def __init__(self, path: str | Path) -> None:
        self.path = check_writable_target(path)
        self.partial = check_writable_target(self.path.with_name(self.path.name + ".partial"))
        self._descriptor: int | None = None

    def line_heads(self, source: Path) -> list[bytes]:
        """The heads of the complete lines of ``source`` (the journal or a finished output),
        truncating a torn last line. O(size of the file) time, O(lines + 1 MiB) memory."""
        heads: list[bytes] = []
        head = b""
        offset = complete = 0
        try:
            with source.open("rb") as handle:
                while chunk := handle.read(_CHUNK_BYTES):
                    start = 0
                    while (end := chunk.find(b"\n", start)) >= 0:
                        heads.append((head + chunk[start:end])[:HEAD_BYTES])
                        head = b""
                        start = end + 1
                        complete = offset + end + 1
                    if len(head) < HEAD_BYTES:
                        head += chunk[start : start + HEAD_BYTES - len(head)]
                    offset += len(chunk)
            if complete != offset:  # a torn last line, from a hard kill mid-write
                with source.open("r+b") as handle:
                    handle.truncate(complete)
        except OSError as error:
            raise OutputError(f"{source}: cannot read: {error.strerror or error}") from None
        return heads

    def _open(self) -> int:
        """The journal, opened for appending the first time a line is committed (so that a
        run that fails before its first record leaves no file behind)."""
        if self._descriptor is None:
            try:
                self._descriptor = os.open(
                    self.partial, os.O_WRONLY | os.O_APPEND | os.O_CREAT, default_mode()
                )
            except OSError as error:
                raise OutputError(f"{self.path}: cannot write: {error.strerror or error}") from None
        return self._descriptor

    def append(self, line: bytes) -> None:
        """Commit one whole line (it ends with a newline)."""
        assert line.endswith(b"\n")
        descriptor = self._open()
        written = 0
        try:
            while written < len(line):
                written += os.write(descriptor, line[written:])
        except OSError as error:
            raise OutputError(f"{self.partial}: cannot write: {error.strerror or error}") from None

    def close(self) -> None:
        """Sync and close the journal (an interrupted run: a rerun resumes it)."""
        if self._descriptor is None:
            return
        descriptor, self._descriptor = self._descriptor, None
        try:
            os.fsync(descriptor)
        except OSError as error:
            raise OutputError(f"{self.partial}: cannot write: {error.strerror or error}") from None
        finally:
            os.close(descriptor)

    def finish(self) -> None:
        """Close the journal and rename it to the output: the output appears complete (an
        empty one if no line was ever committed)."""
        self.close()
        if not self.partial.exists():
            write_atomically(self.path, b"")
            return
        try:
            os.replace(self.partial, self.path)
        except OSError as error:
            raise OutputError(f"{self.path}: cannot write: {error.strerror or error}") from None
        _sync_folder(self.path.parent if str(self.path.parent) else Path("."))
