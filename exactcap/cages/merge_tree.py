"""Sublevel-set merges of a function given on a cover by pieces: a Kruskal sweep, exactly.

The input describes a space covered by finitely many closed pieces, each with connected
sublevel sets: piece ``u`` has minimum value ``node_values[u]``; a *link* ``(u, v)`` with
value ``c`` says the two pieces' common part has minimum ``c`` (so at every opening
``>= c`` their sublevel sets meet). Then the sublevel set at level ``c`` has one component
per class of pieces with minimum ``<= c`` under the links with value ``<= c``: a finite union
of closed connected sets is connected exactly when its pieces chain through meeting pairs.
Links with value ``c`` are processed in increasing order (exact), classes kept in a
union-find, and for each marked *sink* (a piece holding a strict local minimum) two events
are recorded:

* **escape** -- the first level at which the sink's class joins the class of ``root``
  (the pieces holding the global minimum set; for the capture sweep, the diagonal);
* **first merge** -- the first level ``c`` at which the sink's class joins a class whose
  minimum is ``< c``. Such a class existed below ``c`` as a separate component, and every
  component holds a local-minimum set of its own, so this is where the sink's basin merges
  with another one. A class whose minimum is exactly ``c`` is not a basin yet: its
  minimum at ``c`` is not an isolated component (an isolated one cannot meet anything at its
  own level), so joining it changes nothing. Links of one level are applied together:
  what a merge meets is read once the level is done, so it does not depend on the order
  in which equal values come (which differs, for example, between rotated copies).

Values are non-negative rationals as ``(numerator, denominator)`` pairs of ints (``Ratio``),
denominator positive; the order is exact (a correctly rounded float key, equal keys
resolved with ``Fraction``).

Cost: O(L log L) to sort L links, O(L alpha(N)) for the union-find, O(s log s) to carry s
sinks' pending events (smaller lists are merged into larger ones).
"""

from __future__ import annotations

from array import array
from collections.abc import Callable, Iterator, MutableSequence, Sequence
from dataclasses import dataclass
from fractions import Fraction
from typing import Any, overload

from exactcap.errors import InvariantError
from exactcap.progress import task

__all__ = [
    "IntPairs",
    "MergeEvent",
    "Ratio",
    "SinkEvents",
    "exact_order",
    "ratio_less",
    "ratio_min",
    "root_finder",
    "sweep_merges",
]

#: A non-negative rational ``numerator / denominator``, denominator positive.
Ratio = tuple[int, int]
#: Links swept between two progress steps.
_LINKS_PER_STEP = 1 << 14


class IntPairs(Sequence[tuple[int, int]]):
    """A growing list of pairs of machine integers, 16 bytes a pair (a list of tuples
    takes about 120): the links' ends and sources of a cover, a million at n = 800."""

    def __init__(self) -> None:
        self._first = array("q")
        self._second = array("q")

    def append(self, pair: tuple[int, int]) -> None:
        self._first.append(pair[0])
        self._second.append(pair[1])

    def __len__(self) -> int:
        return len(self._first)

    @overload
    def __getitem__(self, index: int) -> tuple[int, int]: ...
    @overload
    def __getitem__(self, index: slice) -> list[tuple[int, int]]: ...
    def __getitem__(self, index: int | slice) -> tuple[int, int] | list[tuple[int, int]]:
        if isinstance(index, slice):
            return list(zip(self._first[index], self._second[index], strict=True))
        return self._first[index], self._second[index]

    def __iter__(self) -> Iterator[tuple[int, int]]:
        return zip(self._first, self._second, strict=True)


@dataclass(frozen=True, slots=True)
class MergeEvent:
    """A level at which a sink's class joined others: what it met, independent of the order.

    ``link`` is the first link of that level that joined the sink's class to another basin
    (a witness). Everything else describes the class once the whole level is done, so it
    does not depend on the order of equal-valued links: ``other_extreme`` is the piece holding
    the deepest extreme (minimum, or maximum when descending) of the basins met;
    ``with_root`` whether the root's class is among them; ``other_sink`` the deepest other
    sink met (ties to the lower index), ``None`` if none.
    """

    value: Ratio
    link: int
    other_extreme: int
    with_root: bool
    other_sink: int | None


@dataclass(frozen=True, slots=True)
class SinkEvents:
    """A sink's two events; ``escape`` is ``None`` when the root is never reached."""

    first_merge: MergeEvent | None
    escape: MergeEvent | None


def exact_order(values: Sequence[Ratio]) -> list[int]:
    """Indices of ``values`` in increasing exact order, ties in index order.

    Python's ``int / int`` is correctly rounded, hence monotone: distinct float keys are in
    the exact order, and only runs of equal keys are sorted again, exactly. O(L log L).
    """
    try:
        keys = [num / den for num, den in values]
    except OverflowError:
        return sorted(range(len(values)), key=lambda i: Fraction(*values[i]))
    order = sorted(range(len(values)), key=keys.__getitem__)
    start = 0
    while start < len(order):
        stop = start + 1
        while stop < len(order) and keys[order[stop]] == keys[order[start]]:
            stop += 1
        if stop - start > 1:
            num, den = values[order[start]]
            run = order[start:stop]
            if any(values[i][0] * den != num * values[i][1] for i in run):
                order[start:stop] = sorted(run, key=lambda i: Fraction(*values[i]))
        start = stop  # (a run of exact ties stays in index order, as a stable sort leaves it)
    return order


def root_finder(parent: MutableSequence[int]) -> Callable[[int], int]:
    """``find`` of a union-find forest kept in ``parent`` (a root is its own parent), with
    path halving: amortised almost O(1) a call. The callers link roots themselves."""

    def find(x: int) -> int:
        while parent[x] != x:
            parent[x] = parent[parent[x]]
            x = parent[x]
        return x

    return find


def ratio_less(a: Ratio, b: Ratio) -> bool:
    """Exact ``a < b`` by cross-multiplication (denominators are positive)."""
    return a[0] * b[1] < b[0] * a[1]


def ratio_min(a: Ratio, b: Ratio) -> Ratio:
    """The smaller of ``a`` and ``b``, exactly (``a`` on a tie)."""
    return b if ratio_less(b, a) else a


def sweep_merges(
    node_values: Sequence[Ratio],
    link_ends: Sequence[tuple[int, int]],
    link_values: Sequence[Ratio],
    root: int,
    sinks: Sequence[int],
    *,
    descending: bool = False,
) -> list[SinkEvents]:
    """Each sink's first merge and escape (module docstring), in the order of ``sinks``.

    With ``descending=True`` the same sweep runs on superlevel sets (links in decreasing
    order, a class's extreme is its maximum, sinks are strict local maxima): the mirror
    image used for stretching grasps. Two sinks may not share a piece
    (:class:`~exactcap.errors.InvariantError`): strict local extrema of a function whose
    sublevel (superlevel) sets in a piece are connected lie in different pieces.
    """

    def beyond(a: Ratio, b: Ratio) -> bool:
        """Whether ``a`` comes strictly before ``b`` in the sweep's order."""
        return ratio_less(b, a) if descending else ratio_less(a, b)

    # Machine-integer arrays: a million pieces at n = 800, 8 bytes each instead of ~36.
    parent = array("q", range(len(node_values)))
    size = array("q", [1]) * len(node_values)
    extreme = array("q", range(len(node_values)))  # the piece holding each class's extreme
    has_root = bytearray(len(node_values))
    has_root[root] = True
    # Per class, its two deepest basins (pieces) and its two deepest sinks: enough to name
    # the deepest *other* one for any sink, in O(1) per union.
    basins: dict[int, list[int]] = {}
    deepest_sinks: dict[int, list[int]] = {}
    waiting_merge: dict[int, list[int]] = {}
    waiting_escape: dict[int, list[int]] = {}
    for s, piece in enumerate(sinks):
        if piece in deepest_sinks:
            raise InvariantError(f"two strict local extrema share piece {piece}")
        deepest_sinks[piece] = [s]
        waiting_merge[piece] = [s]
        waiting_escape[piece] = [s]
    first_merge: list[MergeEvent | None] = [None] * len(sinks)
    escape: list[MergeEvent | None] = [None] * len(sinks)
    merging: dict[int, list[tuple[int, int]]] = {}  # first merges at this level: (sink, link)

    def deeper(p: int, q: int) -> bool:
        """Whether piece ``p`` is deeper than ``q`` (ties to the lower id)."""
        vp, vq = node_values[p], node_values[q]
        return beyond(vp, vq) or (vp[0] * vq[1] == vq[0] * vp[1] and p < q)

    def deepest_two(items: list[int], is_deeper: Callable[[int, int], bool]) -> list[int]:
        best: list[int] = []
        for item in items:
            if not best or is_deeper(item, best[0]):
                best = [item, *best[:1]]
            elif len(best) == 1 or is_deeper(item, best[1]):
                best = [best[0], item]
        return best

    def deeper_sink(s: int, t: int) -> bool:
        return deeper(sinks[s], sinks[t]) if sinks[s] != sinks[t] else s < t

    find = root_finder(parent)

    def settle(level: Ratio) -> None:
        for entries in merging.values():
            for s, link in entries:
                final = find(sinks[s])
                other_basin = next(p for p in basins[final] if p != sinks[s])
                other_sink = next((t for t in deepest_sinks.get(final, ()) if t != s), None)
                first_merge[s] = MergeEvent(
                    level, link, other_basin, bool(has_root[final]), other_sink
                )
        merging.clear()

    def carry(table: dict[int, list[Any]], source: int, target: int) -> None:
        moved = table.pop(source, None)
        if moved is not None:
            kept = table.setdefault(target, [])
            if len(kept) < len(moved):
                kept, moved = moved, kept
                table[target] = kept
            kept.extend(moved)

    order = exact_order(link_values)
    if descending:
        order.reverse()
    level: Ratio | None = None
    with task("whole polygon: sweep (links)", len(order)) as advance:
        for count, link in enumerate(order, start=1):
            if count % _LINKS_PER_STEP == 0:
                advance(_LINKS_PER_STEP)
            value = link_values[link]
            if merging and level is not None and value[0] * level[1] != level[0] * value[1]:
                settle(level)
            level = value
            a, b = (find(end) for end in link_ends[link])
            if a == b:
                continue
            is_basin = []
            for mine, other in ((a, b), (b, a)):
                if mine in waiting_escape and has_root[other]:
                    event = MergeEvent(value, link, extreme[other], True, None)
                    for s in waiting_escape.pop(mine):
                        escape[s] = event
                # Not a basin yet when its extreme is at this very level.
                is_basin.append(beyond(node_values[extreme[other]], value))
                if is_basin[-1] and mine in waiting_merge:
                    merging.setdefault(mine, []).extend((s, link) for s in waiting_merge.pop(mine))
            b_is_basin, a_is_basin = is_basin  # is_basin[0] was about b (other of a)
            kept_basins = basins.get(a, [extreme[a]]) if a_is_basin else []
            if b_is_basin:
                kept_basins = kept_basins + basins.get(b, [extreme[b]])
            if not kept_basins:  # neither existed below this level: one new class
                kept_basins = [extreme[a]]
            if size[a] < size[b]:
                a, b = b, a
            parent[b] = a
            size[a] += size[b]
            has_root[a] = has_root[a] or has_root[b]
            if beyond(node_values[extreme[b]], node_values[extreme[a]]):
                extreme[a] = extreme[b]
            basins.pop(b, None)
            basins[a] = deepest_two(kept_basins, deeper)
            together = deepest_sinks.pop(b, []) + deepest_sinks.get(a, [])
            if together:
                deepest_sinks[a] = deepest_two(together, deeper_sink)
            for table in (waiting_merge, waiting_escape, merging):
                carry(table, b, a)
    if level is not None:
        settle(level)
    return [SinkEvents(m, e) for m, e in zip(first_merge, escape, strict=True)]
