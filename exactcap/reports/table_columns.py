"""Output values of a block of grasp-table rows, computed a whole column at a time.

:mod:`exactcap.reports.table_rows` computes a row's values with Python integers, one row at
a time. For a small-integer frame (``RingTexts.vectorised``: frame scale 1, coordinates below
``2**25``, so every difference, dot and cross product is exact in int64 and below ``2**53``)
the rows with an interval and the vertex-edge rows are computed here for a whole block in
numpy instead:

* squares ``c**2 / L`` in lowest terms from int64 ``gcd``: with ``g1 = gcd(c, L)`` and
  ``g2 = gcd(c, L / g1)``, ``gcd(c**2, L) = g1 * g2`` (``c / g1`` is prime to ``L / g1``),
  so the text is ``(c / g1) * (c / g2)`` over ``L / (g1 * g2)``, the product formed in
  Python (it may pass ``2**63``);
* feet of perpendiculars ``a + t d`` with ``t = along / L`` reduced to ``p / q``: the
  coordinate ``(a q' + p d') / q'`` with ``g = gcd(d, q)``, ``d' = d / g``, ``q' = q / g``
  is in lowest terms (``p`` and ``d'`` are both prime to ``q'``);
* every float correctly rounded by :mod:`exactcap.arithmetic.rounded_roots` (extended
  precision with a proved rounding test), and ``D*^2 > |mn|^2`` (Lemma 1) proved from the
  same approximations; a float the test leaves undecided (within its margin, about 1 in
  100) is rounded from its exact value by integer square roots, by the functions of
  :mod:`exactcap.arithmetic.radicals` the one-row path uses, so the row stays here.

A row these leave undecided (Lemma 1 not proved by the approximations, an edge of a merged
chain, an interval the engine computed exactly) is left to the one-row path, which gives
the same values; the tests compare both on every example and on random polygons.

The values come in :class:`ColumnGroup` s (rows of one shape, with or without interval),
so that a writer can lay out a whole column with ``map`` (:mod:`~exactcap.reports.
table_writer`); :func:`computed_rows` gives the same values as one-row tuples.

Complexity: O(1) numpy operations per block plus O(1) Python work per row to lay out texts,
and a few microseconds of integer work per undecided float.
"""

from __future__ import annotations

from dataclasses import dataclass
from itertools import repeat
from typing import Any

import numpy as np

from exactcap.arithmetic.radicals import (
    nearest_float_sqrt_difference_ratio,
    nearest_float_sqrt_ratio,
)
from exactcap.arithmetic.rounded_roots import (
    EXTENDED,
    nearest_doubles,
    quotient_roots,
    refined_differences,
    rounded_differences,
)
from exactcap.grasps.intervals import candidate_plan
from exactcap.grasps.table import SHAPES
from exactcap.reports.table_rows import Row, TableRows

__all__ = ["ColumnGroup", "IntervalColumns", "computed_groups", "computed_rows"]

_E = np.longdouble(2.0) ** -64


def _settle_roots(
    values: np.ndarray, decided: np.ndarray, numerators: np.ndarray, squares: np.ndarray
) -> None:
    """Round ``c / sqrt(L)`` exactly (integer square roots) into ``values`` where not
    ``decided``, in place: the double :func:`nearest_float_sqrt_ratio` gives ``c**2 / L``,
    as the one-row path does. O(1) integer work per undecided entry."""
    for i in np.flatnonzero(~decided).tolist():
        c = int(numerators[i])
        values[i] = nearest_float_sqrt_ratio(c * c, int(squares[i]))


def _settle_differences(
    values: np.ndarray,
    decided: np.ndarray,
    high_c: np.ndarray,
    high_l: np.ndarray,
    low_c: np.ndarray,
    low_l: np.ndarray,
) -> None:
    """Round ``c_h / sqrt(L_h) - c_l / sqrt(L_l)`` exactly into ``values`` where not
    ``decided``, in place (:func:`nearest_float_sqrt_difference_ratio`, as the one-row path
    does). O(1) integer work per undecided entry."""
    for i in np.flatnonzero(~decided).tolist():
        ch, cl = int(high_c[i]), int(low_c[i])
        values[i] = nearest_float_sqrt_difference_ratio(
            ch * ch, int(high_l[i]), cl * cl, int(low_l[i])
        )


def _square_texts(numerators: np.ndarray, squares: np.ndarray) -> list[str]:
    """``c**2 / L`` in lowest terms per entry (``c >= 0``, ``L > 0``; see the module)."""
    first = np.gcd(numerators, squares)
    rest = squares // first
    second = np.gcd(numerators, rest)
    return [
        str(a * b) if q == 1 else f"{a * b}/{q}"
        for a, b, q in zip(
            (numerators // first).tolist(),
            (numerators // second).tolist(),
            (rest // second).tolist(),
            strict=True,
        )
    ]


def _foot_texts(
    start: np.ndarray, direction: np.ndarray, along: np.ndarray, square: np.ndarray
) -> list[str]:
    """The coordinate ``start + (along / square) direction`` in lowest terms per entry."""
    common = np.gcd(along, square)
    p, q = along // common, square // common
    shared = np.gcd(direction, q)
    d, q = direction // shared, q // shared
    return [
        str(a * r + t * e) if r == 1 else f"{a * r + t * e}/{r}"
        for a, r, t, e in zip(start.tolist(), q.tolist(), p.tolist(), d.tolist(), strict=True)
    ]


def _entries(
    size: int, shape: int, m: np.ndarray, other: np.ndarray, witness: np.ndarray
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """``(endpoint, apex, through, line)`` of each row's witness candidate (IV-B's plan)."""
    plan = candidate_plan(size, SHAPES[shape], m, other)
    stacked = np.stack([np.stack(np.broadcast_arrays(*entry)) for entry in plan])
    picked = stacked[witness, :, np.arange(len(m))]
    return picked[:, 0], picked[:, 1], picked[:, 2], picked[:, 3]


@dataclass(frozen=True, slots=True)
class IntervalColumns:
    """The intervals of a :class:`ColumnGroup`'s rows (paper IV-B, from their witnesses):
    ``D*^2`` texts, correctly rounded ``D*`` and widths, the endpoint (user vertex), where
    ``D*`` is attained (``ray_from >= 0``: the ray from ``ray_from`` through
    ``ray_through``; else the line of user edge ``line``), and the nearest point's name."""

    hi2: list[str]
    hi: np.ndarray
    width: np.ndarray
    endpoint: np.ndarray
    ray_from: np.ndarray
    ray_through: np.ndarray
    line: np.ndarray
    at_apex: np.ndarray

    def attained(self) -> list[tuple[int, ...]]:
        """``(from, through)`` of a ray or ``(edge,)`` of a line, per row."""
        return [
            (start, through) if start >= 0 else (edge,)
            for start, through, edge in zip(
                self.ray_from.tolist(), self.ray_through.tolist(), self.line.tolist(), strict=True
            )
        ]

    def nearest(self) -> list[str]:
        return ["apex" if apex else "perpendicular" for apex in self.at_apex.tolist()]


@dataclass(frozen=True, slots=True)
class ColumnGroup:
    """Decided rows of one shape (0: two vertices, 1: vertex ``first``, edge ``second``;
    ring indices), by column: positions in the block, types, kinds, exact texts of the
    squared distance (and of the foot on the edge, shape 1: its x texts and its y texts),
    the correctly rounded distance, and the intervals (None: no row of the group has one)."""

    shape: int
    positions: np.ndarray
    types: np.ndarray
    kinds: np.ndarray
    firsts: np.ndarray
    seconds: np.ndarray
    squared: list[str]
    distances: np.ndarray
    feet: tuple[list[str], list[str]] | None
    intervals: IntervalColumns | None

    def rows(self) -> list[Row]:
        """The group's rows as :data:`~exactcap.reports.table_rows.Row` tuples."""
        count = len(self.positions)
        intervals: Any = repeat(None, count)
        if self.intervals is not None:
            columns = self.intervals
            intervals = zip(
                columns.hi2, columns.hi.tolist(), columns.width.tolist(),
                columns.endpoint.tolist(), columns.attained(), columns.nearest(), strict=True,
            )  # fmt: skip
        feet: Any = repeat(None, count) if self.feet is None else zip(*self.feet, strict=True)
        return list(
            zip(
                repeat(self.shape, count), self.types.tolist(), self.kinds.tolist(),
                self.firsts.tolist(), self.seconds.tolist(), feet, self.squared,
                self.distances.tolist(), intervals, strict=True,
            )
        )  # fmt: skip


def computed_rows(rows: TableRows, block: int, end: int) -> tuple[list[int], list[Row]]:
    """Positions (in the block) and values of the rows :func:`computed_groups` decides."""
    positions: list[int] = []
    values: list[Row] = []
    for group in computed_groups(rows, block, end):
        positions += group.positions.tolist()
        values += group.rows()
    return positions, values


def computed_groups(rows: TableRows, block: int, end: int) -> list[ColumnGroup]:
    """The rows of ``block..end`` with an interval and the vertex-edge rows, by group, less
    the rows any value of which is undecided (see the module); none unless the frame is
    small and extended precision is available."""
    table = rows.table
    if not (rows.vectorised and EXTENDED):
        return []
    shape = table.shape[block:end]
    witness = table.witness[block:end]
    chosen = np.flatnonzero(((shape == 0) & (witness >= 0)) | (shape == 1))
    if table.exact:
        chosen = np.array([p for p in chosen.tolist() if block + p not in table.exact], int)
    groups = []
    for code, with_interval in ((0, True), (1, False), (1, True)):
        part = chosen[(shape[chosen] == code) & ((witness[chosen] >= 0) == with_interval)]
        if len(part):
            group = _group(rows, code, block, part, with_interval)
            if len(group.positions):
                groups.append(group)
    return groups


def _group(
    rows: TableRows, code: int, block: int, part: np.ndarray, with_interval: bool
) -> ColumnGroup:
    """The decided rows among positions ``part`` of the block (all of shape ``code``)."""
    table, texts = rows.table, rows.texts
    xs, ys, size = texts.xs, texts.ys, len(texts.xs)
    index = block + part
    m, other = table.first[index], table.second[index]
    low_roots = None
    if code == 0:
        dx, dy = xs[other] - xs[m], ys[other] - ys[m]
        low_c = low_l = dx * dx + dy * dy
        distance = np.sqrt(low_c.astype(np.float64))  # an exact double's square root
        ok = np.ones(len(index), dtype=bool)
    else:
        ax, ay = xs[other], ys[other]
        ex, ey = xs[(other + 1) % size] - ax, ys[(other + 1) % size] - ay
        wx, wy = xs[m] - ax, ys[m] - ay
        low_c, low_l = np.abs(ex * wy - ey * wx), ex * ex + ey * ey
        low_roots = quotient_roots(low_c, low_l)
        distance, rounded = nearest_doubles(low_roots)
        ok = texts.user_edge_array[other] >= 0
        _settle_roots(distance, ~ok | rounded, low_c, low_l)
    intervals = None
    if with_interval:
        if low_roots is None:
            low_roots = quotient_roots(low_c, low_l)
        values, decided = _intervals(rows, code, index, m, other, low_c, low_l, low_roots)
        ok &= decided
        intervals = _kept(values, ok)
    kept = np.flatnonzero(ok)
    low_c, low_l = low_c[kept], low_l[kept]
    feet = None
    if code == 0:
        squared = list(map(str, low_c.tolist()))
    else:
        squared = _square_texts(low_c, low_l)
        along = (wx * ex + wy * ey)[kept]
        feet = (
            _foot_texts(ax[kept], ex[kept], along, low_l),
            _foot_texts(ay[kept], ey[kept], along, low_l),
        )
    return ColumnGroup(
        code, part[kept], table.type[index[kept]], table.kind[index[kept]], m[kept],
        other[kept], squared, distance[kept], feet, intervals,
    )  # fmt: skip


def _kept(values: dict[str, Any], ok: np.ndarray) -> IntervalColumns:
    """The interval columns of the rows where ``ok``; ``D*^2`` texts only for those."""
    kept = np.flatnonzero(ok)
    picked = {name: column[kept] for name, column in values.items()}
    high_c, high_l = picked.pop("high_c"), picked.pop("high_l")
    # at an apex c = L = |w|^2, and the text of c^2 / L is that of L
    return IntervalColumns(hi2=_square_texts(high_c, high_l), **picked)


def _intervals(
    rows: TableRows,
    code: int,
    index: np.ndarray,
    m: np.ndarray,
    other: np.ndarray,
    low_c: np.ndarray,
    low_l: np.ndarray,
    low_roots: np.ndarray,
) -> tuple[dict[str, Any], np.ndarray]:
    """The interval columns of rows ``index`` (features ``m``, ``other``) from their
    witnesses (``|mn| = low_c / sqrt(low_l)``, approximated by ``low_roots``), and whether
    a row's Lemma 1 and witness are decided (its floats always are: the ones the rounding
    test leaves undecided are rounded exactly)."""
    table, texts = rows.table, rows.texts
    xs, ys, size = texts.xs, texts.ys, len(texts.xs)
    endpoint, apex, through, line = _entries(size, code, m, other, table.witness[index])
    on_ray = apex >= 0
    apex_, through_ = np.where(on_ray, apex, 0), np.where(on_ray, through, 0)
    wx, wy = xs[endpoint] - xs[apex_], ys[endpoint] - ys[apex_]
    ux, uy = xs[through_] - xs[apex_], ys[through_] - ys[apex_]
    at_apex = on_ray & (wx * ux + wy * uy <= 0)
    start = np.where(on_ray, 0, line)
    ax, ay = xs[start], ys[start]
    ex, ey = xs[(start + 1) % size] - ax, ys[(start + 1) % size] - ay
    line_cross = ex * (ys[endpoint] - ay) - ey * (xs[endpoint] - ax)
    apex_square = wx * wx + wy * wy
    high_c = np.where(at_apex, apex_square, np.abs(np.where(on_ray, ux * wy - uy * wx, line_cross)))
    high_l = np.where(at_apex, apex_square, np.where(on_ray, ux * ux + uy * uy, ex * ex + ey * ey))
    high_roots = quotient_roots(high_c, high_l)
    hi, hi_ok = nearest_doubles(high_roots)
    width, width_ok = rounded_differences(high_roots, low_roots)
    close = np.flatnonzero(~width_ok)
    if len(close):
        width[close], width_ok[close] = refined_differences(
            high_c[close], high_l[close], low_c[close], low_l[close],
            high_roots[close], low_roots[close],
        )  # fmt: skip
    # Lemma 1 (D* > |mn|), proved from the approximations (each within 3e relatively):
    # rounded, the comparison below still gives y_h (1 - 7e) > y_l (1 + 7e).
    separated = high_roots * (1 - 8 * _E) > low_roots * (1 + 8 * _E)
    line_edge = np.where(on_ray, -1, texts.user_edge_array[start])
    decided = separated & (on_ray | (line_edge >= 0)) & (high_c > 0)
    _settle_roots(hi, ~decided | hi_ok, high_c, high_l)
    _settle_differences(width, ~decided | width_ok, high_c, high_l, low_c, low_l)
    user = texts.user_array
    values = {
        "high_c": high_c,
        "high_l": high_l,
        "hi": hi,
        "width": width,
        "endpoint": user[endpoint],
        "ray_from": np.where(on_ray, user[apex_], -1),
        "ray_through": np.where(on_ray, user[through_], -1),
        "line": line_edge,
        "at_apex": at_apex,
    }
    return values, decided
