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
  same approximations.

A row any of these leaves undecided (a rounding within the test's margin, an edge of a
merged chain, an interval the engine computed exactly) is left to the one-row path, which
gives the same values; the tests compare both on every example and on random polygons.

Complexity: O(1) numpy operations per block plus O(1) Python work per row to lay out texts.
"""

from __future__ import annotations

from itertools import compress, repeat
from typing import Any

import numpy as np

from exactcap.arithmetic.rounded_roots import (
    EXTENDED,
    quotient_roots,
    refined_differences,
    rounded,
    rounded_differences,
)
from exactcap.grasps.intervals import candidate_plan
from exactcap.grasps.table import SHAPES
from exactcap.reports.table_rows import Row, TableRows

__all__ = ["computed_rows"]

_E = np.longdouble(2.0) ** -64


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


def _entries(size: int, shape: int, m: np.ndarray, other: np.ndarray, witness: np.ndarray):  # type: ignore[no-untyped-def]
    """``(endpoint, apex, through, line)`` of each row's witness candidate (IV-B's plan)."""
    plan = candidate_plan(size, SHAPES[shape], m, other)
    stacked = np.stack([np.stack(np.broadcast_arrays(*entry)) for entry in plan])
    picked = stacked[witness, :, np.arange(len(m))]
    return picked[:, 0], picked[:, 1], picked[:, 2], picked[:, 3]


def computed_rows(rows: TableRows, block: int, end: int) -> tuple[list[int], list[Row]]:
    """Positions (in the block, ascending) and values of the rows of ``block..end`` computed
    here: rows with an interval and vertex-edge rows whose values are all decided (see the
    module);
    empty unless the frame is small and extended precision is available."""
    table = rows.table
    if not (rows.vectorised and EXTENDED):
        return [], []
    shape = table.shape[block:end]
    witness = table.witness[block:end]
    chosen = np.flatnonzero(((shape == 0) & (witness >= 0)) | (shape == 1))
    if table.exact:
        chosen = np.array([p for p in chosen.tolist() if block + p not in table.exact], int)
    positions: list[int] = []
    values: list[Row] = []
    for code in (0, 1):
        part = chosen[shape[chosen] == code]
        if len(part):
            found = _shape_rows(rows, code, block + part)
            positions += part[found[0]].tolist()
            values += found[1]
    order = sorted(range(len(positions)), key=positions.__getitem__)
    return [positions[k] for k in order], [values[k] for k in order]


def _shape_rows(rows: TableRows, code: int, index: np.ndarray) -> tuple[np.ndarray, list[Row]]:
    """The decided rows among ``index`` (all of shape ``code``), as positions into it."""
    table, texts = rows.table, rows.texts
    xs, ys, size = texts.xs, texts.ys, len(texts.xs)
    m, other = table.first[index], table.second[index]
    witness = table.witness[index]
    user_edge = texts.user_edge_array
    if code == 0:
        dx, dy = xs[other] - xs[m], ys[other] - ys[m]
        low_c = low_l = dx * dx + dy * dy
        distance = np.sqrt(low_c.astype(np.float64))  # an exact double's square root
        ok = np.ones(len(index), dtype=bool)
        low_texts = list(map(str, low_c.tolist()))
        feet: list[Any] = [None] * len(index)
    else:
        ax, ay = xs[other], ys[other]
        ex, ey = xs[(other + 1) % size] - ax, ys[(other + 1) % size] - ay
        wx, wy = xs[m] - ax, ys[m] - ay
        low_c, low_l = np.abs(ex * wy - ey * wx), ex * ex + ey * ey
        distance, ok = rounded(low_c, low_l)
        ok &= user_edge[other] >= 0
        low_texts = _square_texts(low_c, low_l)
        along = wx * ex + wy * ey
        feet = list(
            zip(_foot_texts(ax, ex, along, low_l), _foot_texts(ay, ey, along, low_l), strict=True)
        )
    intervals: list[Any] = [None] * len(index)
    with_interval = np.flatnonzero(witness >= 0)
    if len(with_interval):
        found, decided = _intervals(rows, code, index[with_interval], low_c, low_l, with_interval)
        ok[with_interval] &= decided
        for position, interval in zip(with_interval.tolist(), found, strict=True):
            intervals[position] = interval
    kinds, types = table.kind[index].tolist(), table.type[index].tolist()
    firsts, seconds = m.tolist(), other.tolist()
    distances = distance.tolist()
    values = zip(repeat(code), types, kinds, firsts, seconds, feet, low_texts, distances, intervals)
    return np.flatnonzero(ok), list(compress(values, ok.tolist()))


def _intervals(
    rows: TableRows,
    code: int,
    index: np.ndarray,
    low_c: np.ndarray,
    low_l: np.ndarray,
    within: np.ndarray,
) -> tuple[list[tuple[Any, ...]], np.ndarray]:
    """``(hi2, hi, width, endpoint, attained, nearest)`` per row of ``index`` from its
    witness, and whether all its floats and Lemma 1 are decided. ``low_c[within]``,
    ``low_l[within]`` give ``|mn| = c / sqrt(L)``."""
    table, texts = rows.table, rows.texts
    xs, ys, size = texts.xs, texts.ys, len(texts.xs)
    m, other = table.first[index], table.second[index]
    endpoint, apex, through, line = _entries(size, code, m, other, table.witness[index])
    on_ray = apex >= 0
    apex_, through_, line_ = np.where(on_ray, apex, 0), np.where(on_ray, through, 0), line
    wx, wy = xs[endpoint] - xs[apex_], ys[endpoint] - ys[apex_]
    ux, uy = xs[through_] - xs[apex_], ys[through_] - ys[apex_]
    at_apex = on_ray & (wx * ux + wy * uy <= 0)
    start = np.where(on_ray, 0, line_)
    ax, ay = xs[start], ys[start]
    ex, ey = xs[(start + 1) % size] - ax, ys[(start + 1) % size] - ay
    line_cross = ex * (ys[endpoint] - ay) - ey * (xs[endpoint] - ax)
    apex_square = wx * wx + wy * wy
    high_c = np.where(at_apex, apex_square, np.abs(np.where(on_ray, ux * wy - uy * wx, line_cross)))
    high_l = np.where(at_apex, apex_square, np.where(on_ray, ux * ux + uy * uy, ex * ex + ey * ey))
    high_roots = quotient_roots(high_c, high_l)
    low_roots = quotient_roots(low_c[within], low_l[within])
    hi, hi_ok = rounded(high_c, high_l)
    width, width_ok = rounded_differences(high_roots, low_roots)
    close = np.flatnonzero(~width_ok)
    if len(close):
        low_c, low_l = low_c[within], low_l[within]
        width[close], width_ok[close] = refined_differences(
            high_c[close], high_l[close], low_c[close], low_l[close],
            high_roots[close], low_roots[close],
        )  # fmt: skip
    # Lemma 1 (D* > |mn|), proved from the approximations (each within 3e relatively):
    # rounded, the comparison below still gives y_h (1 - 7e) > y_l (1 + 7e).
    separated = high_roots * (1 - 8 * _E) > low_roots * (1 + 8 * _E)
    user_edge = texts.user_edge_array[np.where(on_ray, 0, line_)]
    decided = hi_ok & width_ok & separated & (on_ray | (user_edge >= 0)) & (high_c > 0)
    hi_texts = _square_texts(high_c, high_l)  # c = L = |w|^2 at an apex: the text of L
    user = texts.user_array
    ends = user[endpoint].tolist()
    rays = zip(user[apex_].tolist(), user[through_].tolist(), strict=True)
    attained = [ray if is_ray else (edge,) for ray, is_ray, edge in zip(
        rays, on_ray.tolist(), user_edge.tolist(), strict=True)]  # fmt: skip
    nearest = ["apex" if a else "perpendicular" for a in at_apex.tolist()]
    found = list(zip(hi_texts, hi.tolist(), width.tolist(), ends, attained, nearest, strict=True))
    return found, decided
