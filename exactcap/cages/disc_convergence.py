"""A certified exact bracket of the convergence opening of disc-finger grasps (issue 19).

Setting of :mod:`exactcap.cages.disc_capture`: ``F_G`` the closed free space of a disc
centre, ``F_O subset F_G subset F_I`` for the certified outer and inner rational polygons.
The *convergence opening* ``conv(g)`` of an immobilizing squeezing grasp ``g`` is the least
``c`` at which ``g``'s component of ``{d <= c}`` (``d`` the centres' distance) meets another
component that existed below ``c``: below it, squeezing from anywhere in the component ends
in ``g``. With ``conn_X(x, y)`` the least, over paths from ``x`` to ``y`` in ``F_X x F_X``,
of the largest opening along the path (``proofs/disc_convergence.py``):

* ``conv_G(g) = min_m conn_G(g, m)`` over the local minima ``m != g`` of ``d`` and the
  diagonal (where ``conn`` is the capture opening ``d+``): every component holds a local
  minimum, and a strict one is never reached at its own level.
* **lower** ``= min_m conn_I(g, m)`` over the candidates of
  :func:`~exactcap.cages.disc_minima.local_minima` (a superset of the local minima): a path
  in ``F_G`` is one in ``F_I``, so ``conn_I <= conn_G``, and more candidates only lower the
  minimum. For a piece ``P_x`` of ``F_I``'s cover holding ``x``, ``conn_I(g, m) = max(|g|,
  |m|, L)`` exactly, with ``L`` the level at which the exact sweep first joins ``P_g``'s and
  ``P_m``'s classes (a convex piece's sublevel set above ``|x|`` holds ``x`` and is
  connected, and paths change pieces only through links). The diagonal's term is the
  capture bracket's lower end, so ``lower <= lower_capture``.
* **upper** ``= min_m max(|g|, |g'|, |m|, |m'|, L')`` over the immobilizing grasps ``m != g``
  (strict local minima) whose straight moves onto the outer polygon's marks ``m'`` are
  checked to stay in ``F_G``, and the diagonal: the moves ``g -> g'`` and ``m' -> m`` keep
  the opening within their ends' (convexity), and ``L'`` is the level joining ``P_g'`` and
  ``P_m'`` in ``F_O``'s cover, a path in ``F_O subset F_G``. So it bounds ``conn_G(g, m)``
  and ``conv_G(g)`` from above; the diagonal's term is the capture bracket's upper end.

Both minima over candidates are taken for all grasps at once by one Kruskal sweep per
polygon (:func:`first_meetings`): candidates enter at their own level, and a grasp's answer
is the first level at which its class holds another candidate. Refinement is the capture
bracket's, on the bottleneck links of both brackets, sharing its rounds and covers.

Cost per round, beyond the capture bracket's: O(L) for the sweeps over the sorted links,
O(k log L) exact comparisons to place ``k`` candidates among them, O(k m) to locate them.
"""

from __future__ import annotations

import functools
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from fractions import Fraction

from exactcap.arithmetic.surds import SqrtTower, Surd
from exactcap.cages.capture import FreeSpaceCover
from exactcap.cages.disc_capture import (
    DEFAULT_ROUNDS,
    DEFAULT_SAMPLES,
    DEFAULT_TOLERANCE,
    NO_MOVE,
    BracketRound,
    CaptureEnd,
    DiscCapture,
    GraspMarks,
    bracket_result,
    capture_results,
    refinement_rounds,
    squeezing_grasps,
)
from exactcap.cages.disc_chains import ArcSamples
from exactcap.cages.disc_minima import DiscMinimum, local_minima
from exactcap.cages.merge_tree import root_finder
from exactcap.discs.grasps import DiscAnalysis
from exactcap.errors import InvariantError
from exactcap.geometry.polygon import Point

__all__ = ["DiscBrackets", "Meeting", "disc_brackets", "first_meetings"]


@dataclass(frozen=True)
class Meeting:
    """Where a target's class first holds another candidate.

    ``squared`` is the level (user units); ``reached`` is ``"own"`` (the target entered a
    class already holding ``other``), ``"other"`` (``other`` entered the target's class) or
    ``"link"`` (the classes joined at link ``link``); ``other`` is the candidate's index, None
    for the diagonal. ``link`` is the bottleneck link: the joining link, or for an entry the
    link below it that first joined the two candidates' pieces (None when they share one).
    """

    squared: Surd
    reached: str
    other: int | None
    link: int | None


@dataclass(frozen=True)
class DiscBrackets:
    """The capture and convergence brackets of the same grasps, in the same order."""

    captures: list[DiscCapture]
    convergences: list[DiscCapture]


def disc_brackets(
    analysis: DiscAnalysis,
    *,
    minima: Sequence[DiscMinimum] | None = None,
    tolerance: Fraction = DEFAULT_TOLERANCE,
    max_rounds: int = DEFAULT_ROUNDS,
    max_samples: int = DEFAULT_SAMPLES,
) -> DiscBrackets:
    """Capture and convergence brackets of :func:`squeezing_grasps` of ``analysis``, refined
    together as :func:`~exactcap.cages.disc_capture.disc_captures` refines capture brackets.

    ``minima`` are the candidate minima (module docstring); by default
    :func:`~exactcap.cages.disc_minima.local_minima` of ``analysis``. When ``analysis`` was
    narrowed by ``select_grasps``, pass the minima of the analysis it was narrowed from: a
    grasp left out of the listing still has a basin. Raises ValueError when a grasp to
    bracket is not among the minima's grasps."""
    targets = squeezing_grasps(analysis)
    if not targets:
        return DiscBrackets([], [])
    minima = list(local_minima(analysis) if minima is None else minima)
    strict = [k for k, m in enumerate(minima) if m.grasp is not None]
    marks = GraspMarks(analysis.boundary, [minima[k].grasp for k in strict])  # type: ignore[misc]
    position = {id(minima[k].grasp): i for i, k in enumerate(strict)}
    try:
        indices = [position[id(g)] for g in targets]
    except KeyError:
        raise ValueError("a grasp to bracket is not among the minima's grasps") from None

    def one_round(samples: ArcSamples, round_number: int) -> list[DiscCapture]:
        bracket_round = BracketRound(marks, samples)
        captures = capture_results(bracket_round, indices, tolerance, round_number)
        lowers = _lower_ends(bracket_round, minima, [strict[i] for i in indices])
        uppers = _upper_ends(bracket_round, minima, strict, indices)
        convergences = []
        for grasp, capture, lower, upper in zip(targets, captures, lowers, uppers, strict=True):
            reason = None if upper is not None else (bracket_round.reason or NO_MOVE)
            convergences.append(
                bracket_result(grasp, lower, upper, tolerance, round_number, samples, reason)
            )
            _require_below(capture, convergences[-1])
        return captures + convergences

    results = refinement_rounds(
        analysis.boundary, one_round, "disc capture and convergence", tolerance,
        max_rounds=max_rounds, max_samples=max_samples,
    )  # fmt: skip
    return DiscBrackets(results[: len(targets)], results[len(targets) :])


def _require_below(capture: DiscCapture, convergence: DiscCapture) -> None:
    """Each end of the convergence bracket is at most the capture bracket's (by construction:
    the diagonal is one of the candidates); anything else is a bug."""
    if (convergence.lower.squared - capture.lower.squared).sign() > 0 or (
        capture.upper is not None
        and convergence.upper is not None
        and (convergence.upper.squared - capture.upper.squared).sign() > 0
    ):
        raise InvariantError("a disc convergence bracket above its capture bracket")


# -- the two ends ------------------------------------------------------------------------------
def _lower_ends(
    bracket_round: BracketRound, minima: Sequence[DiscMinimum], targets: Sequence[int]
) -> list[CaptureEnd]:
    """``min_m conn_I(g, m)`` for the minima ``targets`` (module docstring)."""
    if bracket_round.inner is None:  # |g|, always a lower bound
        return [CaptureEnd(minima[t].distance2, "grasp", None) for t in targets]
    cover = bracket_round.inner_cover
    pieces = [bracket_round.inner_piece(m.fingers) for m in minima]
    levels = [m.distance2 for m in minima]
    tower = bracket_round.marks.boundary.tower
    meetings = first_meetings(cover, bracket_round.inner_order, pieces, levels, targets, tower)
    labels = [m.label for m in minima]
    return [_end(cover, meetings[t], labels, "grasp", "equilibrium") for t in targets]


def _upper_ends(
    bracket_round: BracketRound,
    minima: Sequence[DiscMinimum],
    strict: Sequence[int],
    indices: Sequence[int],
) -> list[CaptureEnd | None]:
    """``min_m max(|g|, |g'|, |m|, |m'|, L')`` for the marked grasps ``indices`` (module
    docstring); None where a grasp's own moves are not clear or there is no outer polygon."""
    if bracket_round.outer is None:
        return [None] * len(indices)
    clear = bracket_round.marks.clear or []
    tower = bracket_round.marks.boundary.tower
    usable = [i for i in range(len(strict)) if clear[i]]
    slot = {i: k for k, i in enumerate(usable)}
    levels, moved_more = [], []
    for i in usable:
        opening, moved_opening = minima[strict[i]].distance2, bracket_round.moved_openings[i]
        moved_more.append((moved_opening - opening).sign() > 0)
        levels.append(moved_opening if moved_more[-1] else opening)
    cover = bracket_round.outer_cover
    pieces = [bracket_round.outer_pieces[i] for i in usable]
    targets = [slot[i] for i in indices if i in slot]
    meetings = first_meetings(cover, bracket_round.outer_order, pieces, levels, targets, tower)
    labels = [minima[strict[i]].label for i in usable]
    out: list[CaptureEnd | None] = []
    for i in indices:
        if i not in slot:
            out.append(None)
            continue
        meeting = meetings[slot[i]]
        entered = slot[i] if meeting.reached == "own" else meeting.other
        moved = entered is not None and meeting.reached != "link" and moved_more[entered]
        own, other = ("moved grasp", "moved equilibrium") if moved else ("grasp", "equilibrium")
        out.append(_end(cover, meeting, labels, own, other))
    return out


def _end(
    cover: FreeSpaceCover, meeting: Meeting, labels: Sequence[str], own: str, other: str
) -> CaptureEnd:
    """A bracket end from a meeting: its value, what attains it and what the basin meets."""
    meets = "escape" if meeting.other is None else labels[meeting.other]
    witness = None if meeting.link is None else _witness(cover, meeting.link)
    if meeting.reached == "link":
        attained = "escape" if meeting.other is None else "meeting"
        return CaptureEnd(meeting.squared, attained, witness, meets)
    attained = own if meeting.reached == "own" else other
    return CaptureEnd(meeting.squared, attained, None, meets, witness)


def _witness(cover: FreeSpaceCover, link: int) -> tuple[Point, Point]:
    ring = cover.ring
    first, second = cover.link_witness(link)
    return ring.user_point(*first), ring.user_point(*second)


# -- the sweep ---------------------------------------------------------------------------------
def first_meetings(
    cover: FreeSpaceCover,
    order: Sequence[int],
    pieces: Sequence[int],
    levels: Sequence[Surd],
    targets: Sequence[int],
    tower: SqrtTower,
) -> dict[int, Meeting]:
    """For each candidate index in ``targets``, the least level ``c >= levels[t]`` at which
    its piece's class (links ``<= c`` of ``cover``, in the exact ``order``) holds another
    candidate entered by ``c`` (candidate ``k`` enters at ``levels[k]``, user units), or the
    diagonal's root piece (entered at 0). Equals ``min_k max(levels[t], levels[k], L(t, k))``
    with ``L`` the joining level of the two pieces, the diagonal's term included.

    A Kruskal sweep: links and entries in one exact order (entries placed among the links by
    binary search, ties in either order give the same levels); a class keeps at most two of
    its candidates and at most one waiting target (a class with a waiting target holds no
    other candidate). The bottleneck below an entry comes from a merge tree of the
    candidates' pieces (at most ``2 k`` nodes). O(L + k log L) exact comparisons."""
    diagonal = len(pieces)
    pieces = [*pieces, cover.root]
    levels = [*levels, tower(0)]
    entries = sorted(range(len(levels)), key=functools.cmp_to_key(_by_level(levels)))
    placed = _placed(cover, order, [levels[k] for k in entries])
    parent = list(range(len(cover.node_values)))

    find = root_finder(parent)

    tree = _MergeTree(pieces)
    active: dict[int, list[int]] = {}  # class root -> up to two candidates, the diagonal first
    waiting: dict[int, int] = {}  # class root -> its one waiting target
    wanted = set(targets)
    out: dict[int, Meeting] = {}

    def answer(target: int, level: Surd, reached: str, other: int, link: int | None) -> None:
        out[target] = Meeting(level, reached, None if other == diagonal else other, link)

    def enter(k: int) -> None:
        root = find(pieces[k])
        held = waiting.pop(root, None)
        if held is not None:
            answer(held, levels[k], "other", k, tree.join(pieces[held], pieces[k]))
        present = active.setdefault(root, [])
        if k in wanted:
            if present:
                answer(k, levels[k], "own", present[0], tree.join(pieces[k], pieces[present[0]]))
            else:
                waiting[root] = k
        if len(present) < 2:
            present.append(k)

    upcoming = 0
    for position, link in enumerate(order):
        while upcoming < len(entries) and placed[upcoming] <= position:
            enter(entries[upcoming])
            upcoming += 1
        if len(out) == len(wanted):
            return out
        a, b = (find(end) for end in cover.link_ends[link])
        if a == b:
            continue
        first, second = active.pop(a, []), active.pop(b, [])
        if (a in waiting and second) or (b in waiting and first):
            value = cover.ring.frame.squared_length(Fraction(*cover.link_values[link]))
            for mine, theirs in ((a, second), (b, first)):
                if theirs and mine in waiting:
                    answer(waiting.pop(mine), tower(value), "link", theirs[0], link)
        parent[b] = a
        merged = sorted([*first, *second], key=lambda k: k != diagonal)[:2]
        if merged:
            active[a] = merged
        if b in waiting:
            waiting[a] = waiting.pop(b)
        tree.union(a, b, link)
    for k in entries[upcoming:]:
        enter(k)
    if len(out) != len(wanted):
        raise InvariantError("a grasp's class never holds another candidate")
    return out


def _by_level(levels: Sequence[Surd]) -> Callable[[int, int], int]:
    """Compare candidates by level, exactly; ties by index."""

    def compare(i: int, j: int) -> int:
        return (levels[i] - levels[j]).sign() or (i > j) - (i < j)

    return compare


def _placed(cover: FreeSpaceCover, order: Sequence[int], levels: Sequence[Surd]) -> list[int]:
    """For increasing ``levels``, how many links (in ``order``) are strictly below each: the
    position before which it enters. Binary search from the previous one. O(k log L)."""
    frame = cover.ring.frame
    out, low = [], 0
    for level in levels:
        tower = level.tower
        high = len(order)
        while low < high:
            middle = (low + high) // 2
            value = frame.squared_length(Fraction(*cover.link_values[order[middle]]))
            if (tower(value) - level).sign() < 0:
                low = middle + 1
            else:
                high = middle
        out.append(low)
    return out


class _MergeTree:
    """The merges among the candidates' pieces, as a binary tree: a leaf per piece, a node
    per link that joined two classes each holding some of them. The bottleneck between two
    pieces is the link of their lowest common ancestor. O(k) nodes."""

    def __init__(self, pieces: Sequence[int]) -> None:
        self.parent: list[int] = []
        self.link: list[int | None] = []
        self.leaf: dict[int, int] = {}
        self.top: dict[int, int] = {}  # union-find root -> tree node
        for piece in pieces:
            if piece not in self.leaf:
                self.leaf[piece] = self.top[piece] = self._node(None)

    def _node(self, link: int | None) -> int:
        self.parent.append(-1)
        self.link.append(link)
        return len(self.parent) - 1

    def union(self, kept: int, joined: int, link: int) -> None:
        """Class ``joined`` merged into ``kept`` at ``link`` (both union-find roots)."""
        second = self.top.pop(joined, None)
        if second is None:
            return
        first = self.top.get(kept)
        if first is None:
            self.top[kept] = second
            return
        node = self._node(link)
        self.parent[first] = self.parent[second] = node
        self.top[kept] = node

    def join(self, first: int, second: int) -> int | None:
        """The link that first joined two candidates' pieces (None: one piece)."""
        seen = set()
        node = self.leaf[first]
        while node != -1:
            seen.add(node)
            node = self.parent[node]
        node = self.leaf[second]
        while node not in seen:
            node = self.parent[node]
        return self.link[node]
