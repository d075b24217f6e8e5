"""Exception hierarchy of exactcap.

Every error a user can cause by bad input, or by an output path exactcap cannot write, is
an :class:`InputError`; its message is one line that names the problem and where it is,
so the command-line tool can print it as is and exit with status 2. Anything else that
escapes is a bug in exactcap (exit status 3).
"""

from __future__ import annotations


class ExactcapError(Exception):
    """Base class of every error exactcap raises on purpose."""


class InputError(ExactcapError, ValueError):
    """Bad input: a number, a file or a polygon that exactcap must refuse.

    The message is a single line naming the problem and its place (a vertex, an edge,
    a JSON path), in the user's own indices.
    """

    def at(self, where: str) -> InputError:
        """The same error (same class, same attributes), its message prefixed by a place
        such as a file's path; unchanged if it already starts with it."""
        message = str(self)
        if message.startswith(f"{where}: "):
            return self
        error = type(self).__new__(type(self))
        error.__dict__.update(self.__dict__)
        error.args = (f"{where}: {message}",)
        return error


class NumberError(InputError):
    """A value that is not an exact rational number in a form exactcap accepts."""


class PolygonError(InputError):
    """A vertex list that is not a valid simple polygon."""


class OutputError(InputError):
    """An output path exactcap cannot write: a missing folder, no permission, a full disk,
    a device or a folder where a file was expected. Nothing is left half written."""


class InvariantError(ExactcapError, AssertionError):
    """An internal guarantee failed (for example ``D* <= |mn|``): always a bug in exactcap."""
