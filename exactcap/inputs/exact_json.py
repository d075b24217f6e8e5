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

from exactcap.errors import InputError
from exactcap.inputs.limits import DEFAULT_LIMITS, Limits

__all__ = ["JsonNumber", "json_integer", "parse_json"]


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
        raise InputError(
            f"invalid JSON at line {error.lineno} column {error.colno}: {error.msg}"
        ) from None
    except RecursionError:
        raise InputError("invalid JSON: nested too deeply") from None


def json_integer(value: Any, where: str) -> int:
    """An integer field of a parsed document: a JSON integer literal, nothing else."""
    if isinstance(value, JsonNumber) and value.lstrip("-").isdigit() and len(value) <= 20:
        return int(value)
    if isinstance(value, int) and not isinstance(value, bool):
        return value  # a document built in Python
    raise InputError(f"{where}: expected an integer, got {value!r}")
