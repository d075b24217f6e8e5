"""Columns of doubles spelled as ``repr`` spells them (and so ``json.dumps``), fast.

``repr`` of a double writes the shortest decimal that reads back as it, the nearest such
decimal, halfway ties to even (David Gay's ``dtoa``, mode 0), positional when the decimal
exponent is in ``[-4, 16)`` (always with a fraction: ``100.0``) and ``d.ddde+XX`` otherwise.
For the 16-17 digits that a grasp table's distances, ``D*`` values and widths nearly all
need, ``dtoa`` falls back to big-integer arithmetic: about 1 us a value in CPython on the
benchmark machine, the largest single cost of ``analyse --json`` at n = 600.

orjson writes a whole float64 column in C (``OPT_SERIALIZE_NUMPY``) at about 0.17 us a
value with the same digits: it, too, writes the shortest digits that read back, the
nearest of them, halfway ties to even. Its notation differs from ``repr``'s outside
``[1e-4, 1e16)`` (``0.00001`` against ``1e-05``), and it writes ``null`` for non-finite
values, so there (and at zero, ``-0.0`` included) each value is spelled by ``repr``.
The tests compare :func:`float_reprs` with ``repr`` on random bit patterns of every
exponent in that range, on constructed halfway ties, at both ends of the range and on the
square roots the tables hold.
"""

from __future__ import annotations

import numpy as np
import orjson

__all__ = ["float_reprs"]

#: The magnitudes that ``repr`` writes positionally; orjson writes them with the same text.
POSITIONAL = (1e-4, 1e16)


def float_reprs(values: np.ndarray) -> list[str]:
    """``[repr(float(v)) for v in values]`` for a 1-d float64 array, the same texts.

    O(n): one orjson call for the column, ``repr`` for the values outside
    :data:`POSITIONAL` (rare in a grasp table).
    """
    column = np.ascontiguousarray(values, dtype=np.float64)
    if not len(column):
        return []
    texts = orjson.dumps(column, option=orjson.OPT_SERIALIZE_NUMPY).decode("ascii")
    spelled = texts[1:-1].split(",")
    magnitude = np.abs(column)
    low, high = POSITIONAL
    outside = np.flatnonzero(~((magnitude >= low) & (magnitude < high)))
    if len(outside):
        for i, value in zip(outside.tolist(), column[outside].tolist(), strict=True):
            spelled[i] = repr(value)
    return spelled
