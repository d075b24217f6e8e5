"""JSON with exact numbers: what every exactcap input file is parsed with.

A JSON number is read from its literal text (a :class:`JsonNumber`), so ``0.1`` can become
exactly 1/10 (:func:`exactcap.arithmetic.rationals.to_rational`), never the nearest double.
``NaN``/``Infinity``, duplicate keys, malformed JSON and nesting beyond the limits
(:mod:`exactcap.inputs.limits`) are refused, each with a one-line
:class:`~exactcap.errors.InputError`. O(size of the text).
"""

from __future__ import annotations

import json
from typing import Any

from exactcap.errors import InputError, NumberError
from exactcap.inputs.limits import DEFAULT_LIMITS, Limits

__all__ = ["JsonNumber", "JsonSyntaxError", "json_integer", "json_number", "parse_json"]


class JsonSyntaxError(InputError):
    """Text that is not JSON; ``line``, ``column`` and ``reason`` say where and why."""

    def __init__(self, line: int, column: int, reason: str) -> None:
        super().__init__(f"invalid JSON at line {line} column {column}: {reason}")
        self.line, self.column, self.reason = line, column, reason

    def in_one_line(self) -> str:
        """The message for text that is one line of a JSON Lines file (no line number)."""
        return f"invalid JSON at column {self.column}: {self.reason}"


class JsonNumber(str):
    """The literal text of a JSON number, kept for exact parsing (see :func:`parse_json`)."""

    __slots__ = ()


def _refuse_constant(name: str) -> Any:
    raise InputError(f"{name} is not an exact number")


def _unique_keys(pairs: list[tuple[str, Any]]) -> dict[str, Any]:
    document: dict[str, Any] = {}
    for key, value in pairs:
        if key in document:
            raise InputError(f"duplicate key {key!r}")
        document[key] = value
    return document


def parse_json(text: str, limits: Limits = DEFAULT_LIMITS) -> Any:
    """Parse JSON text, keeping numbers as their literal text; refuse NaN and duplicates.

    Every JSON number comes back as a :class:`JsonNumber` (a ``str`` of its literal), so
    ``0.1`` can be read as exactly 1/10; use :func:`json_integer` for integer fields.
    Nesting beyond ``limits.max_nesting`` is refused before parsing.
    """
    limits.check_nesting(text)
    try:
        return json.loads(
            text,
            parse_float=JsonNumber,
            parse_int=JsonNumber,
            parse_constant=_refuse_constant,
            object_pairs_hook=_unique_keys,
        )
    except json.JSONDecodeError as error:
        raise JsonSyntaxError(error.lineno, error.colno, error.msg) from None
    except RecursionError:
        raise InputError("invalid JSON: nested too deeply") from None


def json_integer(value: Any, where: str) -> int:
    """An integer field of a parsed document: a JSON integer literal, nothing else."""
    if isinstance(value, JsonNumber) and value.lstrip("-").isdigit() and len(value) <= 20:
        return int(value)
    if isinstance(value, int) and not isinstance(value, bool):
        return value  # a document built in Python
    raise InputError(f"{where}: expected an integer, got {value!r}")


#: How a JSON value that is not a number reads in a message, by its Python type.
_JSON_TYPES = {type(None): "null", list: "a list", dict: "an object"}


def json_number(raw: Any) -> Any:
    """``raw`` unchanged if it can be a number; a JSON ``null``, list or object is refused
    in JSON's words (``null is not a number``), with the forms a coordinate may take."""
    kind = _JSON_TYPES.get(type(raw))
    if kind is None:
        return raw
    raise NumberError(
        f"{kind} is not a number (give an integer, a decimal such as 0.1 or "
        "'2.5e-3', or a fraction such as '1/3')"
    )
