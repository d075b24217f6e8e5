"""Polygon files: reading and validating a polygon document exactly.

Input format (``examples/*.json``)::

    {"name": "notched rectangle", "vertices": [[0, 0], [4, 0], ["5", "1"], ...]}

``"vertices"`` is required, ``"name"`` optional, and no other key is accepted. Coordinates
are JSON numbers or strings; a JSON number is read from its literal text as an exact decimal
(``0.1`` is 1/10), never through ``float`` (:mod:`exactcap.inputs.exact_json`). ``NaN``/
``Infinity``, booleans, ``null``, duplicate keys and malformed JSON are refused, each with a
one-line :class:`~exactcap.errors.InputError`; so is anything beyond the limits of
:mod:`exactcap.inputs.limits`, before any geometry is done. O(size of the file) plus the
polygon's validation.
"""

from __future__ import annotations

import math
import os
from fractions import Fraction
from pathlib import Path
from typing import Any

from exactcap.arithmetic.rationals import to_rational
from exactcap.errors import InputError, NumberError, PolygonError
from exactcap.geometry.polygon import Polygon
from exactcap.inputs.exact_json import JsonNumber, json_number, parse_json
from exactcap.inputs.limits import DEFAULT_LIMITS, Limits

__all__ = [
    "decode_text",
    "load_polygon",
    "polygon_from_bytes",
    "polygon_from_document",
    "read_input",
]


def polygon_from_document(
    document: Any,
    *,
    merge_collinear: bool = False,
    default_name: str | None = None,
    limits: Limits = DEFAULT_LIMITS,
) -> Polygon:
    """Build a :class:`Polygon` from a parsed polygon document (see the module docstring).

    ``default_name`` names a polygon whose document has no ``"name"``. The vertex count,
    each coordinate's size and the common denominator are checked against ``limits``
    before any geometry is done.
    """
    if not isinstance(document, dict):
        raise InputError("a polygon file must hold a JSON object with a 'vertices' list")
    unknown = sorted(set(document) - {"vertices", "name"})
    if unknown:
        raise InputError(
            f"unknown key {unknown[0]!r} (a polygon has 'vertices' and optionally 'name')"
        )
    if "vertices" not in document:
        raise InputError("missing key 'vertices'")
    vertices = document["vertices"]
    if not isinstance(vertices, list):
        raise InputError("'vertices' must be a list of [x, y] pairs")
    name = document.get("name")
    if name is not None and (not isinstance(name, str) or isinstance(name, JsonNumber)):
        raise InputError("'name' must be a string")
    if name is None:
        name = default_name
    limits.check_vertices(len(vertices))
    return Polygon(_checked_vertices(vertices, limits), name=name, merge_collinear=merge_collinear)


def _checked_vertices(vertices: list[Any], limits: Limits) -> list[tuple[Fraction, Fraction]]:
    """Exact vertices, each coordinate and the growing common denominator within limits."""
    checked = []
    scale = 1
    for index, vertex in enumerate(vertices):
        if not isinstance(vertex, list) or len(vertex) != 2:
            raise PolygonError(f"vertex {index} must be a pair [x, y], got {vertex!r}"[:200])
        pair = []
        for axis, raw in zip("xy", vertex, strict=True):
            try:
                value = to_rational(json_number(raw))
            except NumberError as error:
                raise NumberError(f"vertex {index}: {axis}: {error}") from None
            limits.check_coordinate(value, f"vertex {index}: {axis}")
            scale = math.lcm(scale, value.denominator)
            limits.check_denominator(scale)
            pair.append(value)
        checked.append((pair[0], pair[1]))
    return checked


def read_input(path: str | Path, limits: Limits = DEFAULT_LIMITS) -> bytes:
    """The bytes of an input file, refused beyond ``limits.max_file_bytes`` before reading
    (and never more than that read, whatever the file claims to be: a device, a pipe).
    Errors are :class:`InputError` prefixed by the path. O(size)."""
    path = Path(path)
    try:
        with path.open("rb") as handle:
            limits.check_size(os.fstat(handle.fileno()).st_size)
            data = handle.read(limits.max_file_bytes + 1)
    except IsADirectoryError:
        raise InputError(f"{path}: is a folder, not a file") from None
    except OSError as error:
        raise InputError(f"{path}: cannot read: {error.strerror or error}") from None
    except InputError as error:
        raise InputError(f"{path}: {error}") from None
    try:
        limits.check_size(len(data))
    except InputError as error:
        raise InputError(f"{path}: {error}") from None
    return data


def decode_text(data: bytes, where: str) -> str:
    """UTF-8 text of an input's bytes; a one-line error naming the byte otherwise."""
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError as error:
        raise InputError(f"{where}: not UTF-8 text (byte {error.start})") from None


def polygon_from_bytes(
    data: bytes,
    path: str | Path,
    *,
    merge_collinear: bool = False,
    limits: Limits = DEFAULT_LIMITS,
) -> Polygon:
    """The polygon of a file's bytes (named ``path`` in messages and by default)."""
    path = Path(path)
    text = decode_text(data, str(path))
    try:
        document = parse_json(text, limits)
        return polygon_from_document(
            document, merge_collinear=merge_collinear, default_name=path.stem, limits=limits
        )
    except InputError as error:
        raise error.at(str(path)) from None


def load_polygon(
    path: str | Path, *, merge_collinear: bool = False, limits: Limits = DEFAULT_LIMITS
) -> Polygon:
    """Read and validate a polygon file. Errors are :class:`InputError` prefixed by the path."""
    data = read_input(path, limits)
    return polygon_from_bytes(data, path, merge_collinear=merge_collinear, limits=limits)
