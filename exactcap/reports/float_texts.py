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
values, so there (and at zero, ``-0.0`` included) each value is spelled by ``repr``. At
import a few probes (a halfway tie, the ends of the range, 17 digits) check that the
installed orjson makes ``repr``'s choices; if not, ``repr`` spells every value.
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

#: Doubles whose spelling shows a formatter's choices: integral values (``.0``), the ends
#: of :data:`POSITIONAL`, 17 significant digits, a halfway tie of the shortest digits
#: (``...255.125`` is spelled ``...255.12``) and the largest positional double.
_PROBES = (
    1.0, 123.0, 0.1, 0.0001, 0.00012345678901234567, 9999999999999998.0, 1e15,
    629737.2776467977, 101065508335255.125, -101065508335255.375, 2.0**0.5, -3.25,
)  # fmt: skip


def _orjson_texts(column: np.ndarray) -> list[str]:
    texts = orjson.dumps(column, option=orjson.OPT_SERIALIZE_NUMPY).decode("ascii")
    return texts[1:-1].split(",")


#: Whether the installed orjson spells the probes as ``repr`` does (checked at import, so
#: that another orjson release with other choices falls back to ``repr``, same text).
ORJSON_AGREES = _orjson_texts(np.array(_PROBES)) == [repr(probe) for probe in _PROBES]


def float_reprs(values: np.ndarray) -> list[str]:
    """``[repr(float(v)) for v in values]`` for a 1-d float array, the same texts.

    O(n): one orjson call for the column, ``repr`` for the values outside
    :data:`POSITIONAL` (rare in a grasp table), or for all of them if not
    :data:`ORJSON_AGREES`.
    """
    column = np.ascontiguousarray(values, dtype=np.float64)
    if not ORJSON_AGREES:
        return [repr(value) for value in column.tolist()]
    if not len(column):
        return []
    spelled = _orjson_texts(column)
    magnitude = np.abs(column)
    low, high = POSITIONAL
    outside = np.flatnonzero(~((magnitude >= low) & (magnitude < high)))
    for i, value in zip(outside.tolist(), column[outside].tolist(), strict=True):
        spelled[i] = repr(value)
    return spelled
