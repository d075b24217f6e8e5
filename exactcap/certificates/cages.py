"""Cage witnesses: why a grasp's capture opening ``d+`` is exactly what the sweep says.

``exactcap certify ... --global`` adds, for the whole polygon, the free-space triangulation
the sweep of :mod:`exactcap.cages.capture` works on, and for every immobilizing squeezing
point-finger claim a *cage witness*:

* ``d2`` -- ``d+^2``, from the sweep;
* ``piece`` -- the piece ``{T_a, T_b}`` holding the grasp (``fingers``, exact);
* ``component`` -- a set ``K`` of pieces ``[i, j]`` (``i <= j``, sorted), every one made of
  two disjoint triangles, and ``leaving`` -- every link from a piece of ``K`` to a piece
  outside it (sorted by ``moved``, then ``fixed``), with its exact level, each ``>= d2``.
  Then below ``d+`` the grasp's component of the sublevel set stays in ``K`` and never
  reaches the diagonal: the part cannot escape;
* ``escape`` -- a chain of links from ``piece`` to a piece whose triangles touch (where the
  fingers can meet), each link's level ``<= d2``: at ``d+`` the part can escape.

A link ``{"moved": [i, k], "fixed": t, "across": [u, v], "d2": ...}`` leads from the piece
``{T_i, T_t}`` to ``{T_k, T_t}`` through the edge ``uv`` that ``T_i`` and ``T_k`` share; its
level is the least squared distance between that edge and ``T_t``. Why these facts are enough
is :mod:`proofs.cage_certificate` (the argument of :mod:`exactcap.cages.capture`, step 3,
read as a separation).

Here ``K`` is the class of the grasp's piece under the links below ``d+`` and the chain a
breadth-first path under the links up to ``d+``, both read from the cover's exact link
values (frame units, converted to the user's); :mod:`exactcap.certificates.verify`
recomputes every level in the user's coordinates on its own.

Cost: one sweep for all the claims' grasps (:meth:`CageWitnesses.prepare`), then O(L) per
claim for the L links of the cover (``L ~ m^2`` for ``m = n + 6`` triangles), after the
cover's O(n^2 log n); the witness holds O(|K|) pieces and links.
"""

from __future__ import annotations

import math
from collections import deque
from collections.abc import Callable, Iterator, Sequence
from fractions import Fraction
from typing import Any

from exactcap.arithmetic.rationals import format_rational
from exactcap.cages.capture import (
    FreeSpaceCover,
    GlobalOpenings,
    GraspSink,
    grasp_sinks,
    sweep_cover,
)
from exactcap.cages.merge_tree import Ratio
from exactcap.errors import InputError, InvariantError
from exactcap.geometry.polygon import Polygon

__all__ = [
    "QUESTIONS",
    "CageWitnesses",
    "Step",
    "chain",
    "judge",
    "parse_question",
    "reach",
    "slide",
]

Feature = tuple[str, int]
#: A link at a node: its id, the node it leads to and its record.
Step = tuple[int, int, dict[str, Any]]


class CageWitnesses:
    """The free space of one polygon and the cage witness of any of its grasps."""

    def __init__(self, polygon: Polygon) -> None:
        """Triangulate and build the sweep's cover once. O(n^2 log n)."""
        self.ring = polygon.ring
        self.cover = FreeSpaceCover(self.ring)
        self._ring_of_user = {u: k for k, u in enumerate(self.ring.user_vertex)}
        self._ring_edge_of_user = {chain[0]: k for k, chain in enumerate(self.ring.user_chain)}
        ends = self.cover.link_ends
        self._adjacent: list[list[int]] = [[] for _ in self.cover.node_values]
        for link, (a, b) in enumerate(ends):
            self._adjacent[a].append(link)
            self._adjacent[b].append(link)
        self._openings: dict[int, GlobalOpenings] = {}

    def free_space(self) -> dict[str, Any]:
        """The triangulation in the user's coordinates; ``polygon_vertices[i]`` is the
        triangulation vertex at user vertex ``i``."""
        tri, frame = self.cover.triangulation, self.ring.frame
        return {
            "vertices": [
                [format_rational(frame.coordinate(x)), format_rational(frame.coordinate(y))]
                for x, y in zip(tri.xs, tri.ys, strict=True)
            ],
            "polygon_vertices": [self._ring_of_user[i] for i in range(len(self.ring))],
            "triangles": [list(t) for t in tri.triangles],
        }

    def _sink(self, features: Sequence[Feature]) -> GraspSink:
        (_, m), (kind, other) = features
        ring_other = (
            self._ring_of_user[other] if kind == "vertex" else self._ring_edge_of_user[other]
        )
        shape = 0 if kind == "vertex" else 1
        return grasp_sinks(self.ring, [shape], [self._ring_of_user[m]], [ring_other])[0]

    def _user(self, value: Ratio) -> Fraction:
        return self.ring.frame.squared_length(Fraction(*value))

    def _link(self, link: int, start: int) -> tuple[int, dict[str, Any]]:
        """The piece a link leads to from ``start``, and its record."""
        m = self.cover.size
        a, b = self.cover.link_ends[link]
        end = b if a == start else a
        fixed, moved = slide(start, end, m)
        tri = self.cover.triangulation
        across = sorted(set(tri.triangles[moved[0]]) & set(tri.triangles[moved[1]]))
        record = {
            "moved": list(moved),
            "fixed": fixed,
            "across": across,
            "d2": format_rational(self._user(self.cover.link_values[link])),
        }
        return end, record

    def prepare(self, claims: Sequence[Sequence[Feature]]) -> None:
        """One sweep for the grasps of all ``claims`` not swept yet (each piece once: a strict
        local minimum is its piece's only one). O(L log L)."""
        sinks: dict[int, GraspSink] = {}
        for features in claims:
            sink = self._sink(features)
            sinks.setdefault(self.cover.sink_piece(sink), sink)
        fresh = sorted(set(sinks) - set(self._openings))
        if fresh:
            openings = sweep_cover(self.ring, self.cover, [sinks[p] for p in fresh])
            self._openings.update(zip(fresh, openings, strict=True))

    def witness(self, features: Sequence[Feature], convergence: bool = False) -> dict[str, Any]:
        """The cage witness of a vertex-vertex or vertex-edge grasp (user indices, vertex
        first) that is an immobilizing squeezing grasp (the caller has checked); with
        ``convergence``, also the witness of its convergence opening (``"convergence"``)."""
        cover, m = self.cover, self.cover.size
        sink = self._sink(features)
        start = cover.sink_piece(sink)
        if start not in self._openings:
            self.prepare([features])
        opening = self._openings[start]
        out = {
            "piece": _pair(start, m),
            "fingers": [
                [format_rational(c) for c in self.ring.user_point(*point)]
                for point in (sink.first, sink.second)
            ],
            **self._level(start, opening.capture.squared, capture=True),
        }
        if convergence:
            out["convergence"] = self._level(start, opening.convergence.squared, capture=False)
        return out

    def _level(self, start: int, d2: Fraction, capture: bool) -> dict[str, Any]:
        """The component below ``d2`` with its leaving links, and the chain at ``d2``: to
        touching triangles (``capture``), else to a piece outside the component whose
        minimum is below ``d2`` (another basin)."""
        cover, m = self.cover, self.cover.size
        frame_d2 = d2 * self.ring.frame.scale**2

        def below(link: int, strict: bool) -> bool:
            num, den = cover.link_values[link]
            return num < frame_d2 * den if strict else num <= frame_d2 * den

        component = reach(start, self._steps, lambda link: below(link, True))
        leaving = [
            record
            for piece in sorted(component)
            for _, end, record in self._steps(piece)
            if end not in component
        ]
        leaving.sort(key=lambda record: (record["moved"], record["fixed"]))
        values = cover.node_values

        def target(piece: int) -> bool:
            num, den = values[piece]
            return num == 0 if capture else piece not in component and num < frame_d2 * den

        return {
            "d2": format_rational(d2),
            "component": [_pair(p, m) for p in sorted(component)],
            "leaving": leaving,
            ("escape" if capture else "meet"): chain(
                start, self._steps, lambda link: below(link, False), target
            ),
        }

    def _steps(self, piece: int) -> Iterator[Step]:
        """The links at ``piece`` in id order, each with the piece it leads to and its record."""
        for link in sorted(self._adjacent[piece]):
            yield (link, *self._link(link, piece))


def slide(start: int, end: int, size: int) -> tuple[int, list[int]]:
    """``(fixed, [from, to])`` of a link between the nodes ``start`` and ``end`` that are
    pairs ``(i, j)`` numbered ``i * size + j`` and share one member: the one that stays, and
    the other one's move. O(1)."""
    (i, j), (k, o) = divmod(start, size), divmod(end, size)
    if i == k:
        return i, [j, o]
    if i == o:
        return i, [j, k]
    if j == k:
        return j, [i, o]
    return j, [i, k]


def reach(
    start: int, steps: Callable[[int], Iterator[Step]], usable: Callable[[int], bool]
) -> set[int]:
    """The nodes reached from ``start`` by usable links (breadth first). O(links seen)."""
    seen = {start}
    queue = deque([start])
    while queue:
        for link, end, _ in steps(queue.popleft()):
            if end not in seen and usable(link):
                seen.add(end)
                queue.append(end)
    return seen


def chain(
    start: int,
    steps: Callable[[int], Iterator[Step]],
    usable: Callable[[int], bool],
    target: Callable[[int], bool],
) -> list[dict[str, Any]]:
    """The records of a shortest chain of usable links from ``start`` to a target node (the
    first found breadth first, links in id order). O(links seen)."""
    parent: dict[int, tuple[int, dict[str, Any]] | None] = {start: None}
    queue = deque([start])
    while queue:
        node = queue.popleft()
        if target(node):
            records = []
            while (came := parent[node]) is not None:
                node, record = came
                records.append(record)
            return records[::-1]
        for link, end, record in steps(node):
            if end not in parent and usable(link):
                parent[end] = (node, record)
                queue.append(end)
    raise InvariantError("the sweep's level admits no chain to its target")


def _pair(piece: int, m: int) -> list[int]:
    return list(divmod(piece, m))


#: The questions a claim may ask of each kind of grasp.
QUESTIONS = {"squeezing": ("capture", "caged", "converges"), "stretching": ("release", "held")}


def parse_question(
    raw: dict[str, Any], where: str, exact: Any, kind: str = "squeezing"
) -> dict[str, Fraction] | None:
    """A claim's whole-polygon question, at most one, ``>= 0``. Squeezing claims may ask
    ``{"capture": d}`` (``d+`` is exactly ``d``), ``{"caged": c}`` (the part cannot escape at
    opening ``c``, that is ``c < d+``) or ``{"converges": c}`` (squeezing from opening ``c``
    ends in this grasp: ``c`` below the convergence opening); stretching claims
    ``{"release": d}`` (``d-`` is exactly ``d``) or ``{"held": c}`` (held at least ``c``
    apart the fingers cannot let the part go: ``c > d-``)."""
    keys = QUESTIONS["squeezing"] + QUESTIONS["stretching"]
    asked = [key for key in keys if raw.get(key) is not None]
    if not asked:
        return None
    if len(asked) > 1:
        raise InputError(f"{where}: give at most one of {', '.join(map(repr, keys))}")
    (key,) = asked
    if key not in QUESTIONS[kind]:
        other = "stretching" if kind == "squeezing" else "squeezing"
        raise InputError(f"{where}: {key!r} asks about a {other} grasp, not a {kind} one")
    value = exact(raw[key], f"{where}: {key}")
    if value < 0:
        raise InputError(f"{where}: {key!r} must not be negative")
    return {key: value}


def opening_text(squared: Fraction) -> str:
    """``sqrt(squared)`` exactly: a rational when it is one, else ``sqrt(...)``."""
    num, den = squared.numerator, squared.denominator
    root_num, root_den = math.isqrt(num), math.isqrt(den)
    if root_num * root_num == num and root_den * root_den == den:
        return format_rational(Fraction(root_num, root_den))
    return f"sqrt({format_rational(squared)})"


def judge(question: dict[str, Fraction], witness: dict[str, Any]) -> list[str]:
    """Why the question fails on the cage witness's ``d+`` or the release witness's ``d-``
    (empty when it holds)."""
    d2 = Fraction(witness["d2"])
    ((key, value),) = question.items()
    plus = opening_text(d2)
    if key == "release" and value * value != d2:
        return [f"the release opening d- is {plus}, not {format_rational(value)}"]
    if key == "held" and value * value <= d2:
        return [
            f"not held at {format_rational(value)}: the fingers can let the part go at "
            f"d- = {plus} (opening^2 = {format_rational(value * value)} <= {format_rational(d2)})"
        ]
    if key == "capture" and value * value != d2:
        return [f"the capture opening d+ is {plus}, not {format_rational(value)}"]
    if key == "caged" and value * value >= d2:
        return [
            f"not caged at {format_rational(value)}: the part can escape at d+ = {plus} "
            f"(opening^2 = {format_rational(value * value)} >= {format_rational(d2)})"
        ]
    if key == "converges":
        c2 = Fraction(witness["convergence"]["d2"])
        if value * value >= c2:
            return [
                f"squeezing from {format_rational(value)} may end elsewhere: the grasp's basin "
                f"meets another at {opening_text(c2)} (opening^2 = "
                f"{format_rational(value * value)} >= {format_rational(c2)})"
            ]
    return []
