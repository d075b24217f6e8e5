"""Release witnesses: why a stretching grasp's release opening ``d-`` is what the sweep says.

``exactcap certify ... --global`` adds, for every immobilizing stretching point-finger claim
(type 1: two concave vertices, fingers pushing apart), a *release witness* on the vertex-pair
graph of :mod:`exactcap.cages.release`, over the free-space triangulation the certificate
records (its vertex indices):

* ``d2`` -- ``d-^2``, from the sweep;
* ``node`` -- the grasp's node ``[a, b]`` (``a < b``): the triangulation vertices of its fingers;
* ``component`` -- the class ``K`` of nodes ``[a, b]`` (``a < b``, sorted) reached from ``node``
  by links of level ``> d2`` (strictly), none with a vertex on the box, and ``leaving`` --
  every link from a node of ``K`` to a node outside it (sorted by ``moved``, then ``fixed``),
  with its exact level, each ``<= d2``. Then held at least ``c > d-`` apart, the fingers
  never reach the box: they cannot let the part go;
* ``escape`` -- a chain of links from ``node`` to a node with a vertex on the box (from
  where that finger leaves straight away from the other), each link's level ``>= d2``: at
  ``d-`` the fingers can let the part go.

A link ``{"moved": [a, a2], "fixed": b, "d2": ...}`` leads from the node ``{a, b}`` to
``{a2, b}`` along the triangulation edge ``a a2``; its level is the least squared distance
between ``b`` and that edge (the finger at ``a`` slides to ``a2`` while the one at ``b``
waits). Why these facts are enough is :mod:`proofs.release_certificate`.

Here ``K`` is read from the cover's exact link values (frame units, converted to the
user's); :mod:`exactcap.certificates.verify` recomputes every level in the user's
coordinates and enumerates the links out of ``K`` on its own.

Cost: one descending sweep for all the claims' grasps, O(L log L) for the ``L ~ 2 V^2``
links of ``V ~ n`` triangulation vertices; then O(|K| V) per witness.
"""

from __future__ import annotations

import functools
from collections.abc import Iterator, Sequence
from fractions import Fraction
from typing import Any

from exactcap.arithmetic.rationals import format_rational
from exactcap.cages.free_space import Triangulation
from exactcap.cages.merge_tree import sweep_merges
from exactcap.cages.release import StretchingSink, VertexPairCover
from exactcap.certificates.cages import Step, chain, reach, slide
from exactcap.errors import InvariantError
from exactcap.geometry.polygon import Ring

__all__ = ["ReleaseWitnesses"]

Feature = tuple[str, int]


class ReleaseWitnesses:
    """The vertex-pair graph of one polygon's free space and release witnesses on it."""

    def __init__(self, ring: Ring, triangulation: Triangulation) -> None:
        """The graph on ``triangulation`` (the one the certificate records), built on first
        use (O(n^2)): most certificates name no stretching grasp."""
        self.ring = ring
        self.triangulation = triangulation
        self._ring_of_user = {u: k for k, u in enumerate(ring.user_vertex)}
        self._levels: dict[int, Fraction] = {}

    @functools.cached_property
    def cover(self) -> VertexPairCover:
        return VertexPairCover(self.ring, self.triangulation)

    @functools.cached_property
    def _adjacent(self) -> list[list[int]]:
        adjacent: list[list[int]] = [[] for _ in self.cover.node_values]
        for link, (a, b) in enumerate(self.cover.link_ends):
            adjacent[a].append(link)
            adjacent[b].append(link)
        return adjacent

    @functools.cached_property
    def _box(self) -> set[int]:
        """The triangulation's vertices on the box: those the release sweep links to its
        root (:class:`~exactcap.cages.release.VertexPairCover`; the ring's own vertices lie
        inside the box's margin)."""
        tri = self.triangulation
        return {v for v in range(tri.polygon_vertex_count, len(tri.xs)) if tri.on_box(v)}

    def _node(self, features: Sequence[Feature]) -> int:
        """The grasp's node, checked to be a strict local maximum (the caller has checked
        that the features are two vertices of an immobilizing stretching grasp)."""
        (_, m), (_, k) = features
        sink = StretchingSink(self._ring_of_user[m], self._ring_of_user[k])
        return self.cover.sink_node(sink)

    def prepare(self, claims: Sequence[Sequence[Feature]]) -> None:
        """Sweep once for every grasp named (each distinct node once). O(L log L)."""
        nodes = sorted({self._node(features) for features in claims} - set(self._levels))
        if not nodes:
            return
        cover = self.cover
        events = sweep_merges(
            cover.node_values, cover.link_ends, cover.link_values, cover.root, nodes,
            descending=True,
        )  # fmt: skip
        for node, event in zip(nodes, events, strict=True):
            if event.escape is None:
                raise InvariantError("a stretching grasp's component never reaches the box")
            value = Fraction(*event.escape.value)
            self._levels[node] = self.ring.frame.squared_length(value)

    def witness(self, features: Sequence[Feature]) -> dict[str, Any]:
        """The release witness of a grasp at two vertices (user indices)."""
        start = self._node(features)
        if start not in self._levels:
            self.prepare([features])
        d2 = self._levels[start]
        frame_d2 = d2 * self.ring.frame.scale**2
        values = self.cover.link_values

        def above(link: int, strict: bool) -> bool:
            num, den = values[link]
            return num > frame_d2 * den if strict else num >= frame_d2 * den

        component = reach(start, self._steps, lambda link: above(link, True))
        size, box = self.cover.size, self._box

        def on_box(node: int) -> bool:
            return not box.isdisjoint(divmod(node, size))

        if any(on_box(node) for node in component):
            raise InvariantError("the release sweep's level leaves the grasp's class at the box")
        leaving = [
            record
            for node in sorted(component)
            for _, end, record in self._steps(node)
            if end not in component
        ]
        leaving.sort(key=lambda record: (record["moved"], record["fixed"]))
        return {
            "d2": format_rational(d2),
            "node": self._pair(start),
            "component": [self._pair(node) for node in sorted(component)],
            "leaving": leaving,
            "escape": chain(start, self._steps, lambda link: above(link, False), on_box),
        }

    def _pair(self, node: int) -> list[int]:
        return list(divmod(node, self.cover.size))

    def _link(self, link: int, start: int) -> tuple[int, dict[str, Any]]:
        """The node a link leads to from ``start``, and its record (empty for a link to the
        root)."""
        size = self.cover.size
        a, b = self.cover.link_ends[link]
        end = b if a == start else a
        if end == self.cover.root:
            return end, {}
        fixed, moved = slide(start, end, size)
        value = self.ring.frame.squared_length(Fraction(*self.cover.link_values[link]))
        return end, {"moved": moved, "fixed": fixed, "d2": format_rational(value)}

    def _steps(self, node: int) -> Iterator[Step]:
        """The vertex links at ``node`` in id order, each with the node it leads to and its
        record; the links to the root are left out (a chain ends at the root's neighbours)."""
        for link in sorted(self._adjacent[node]):
            end, record = self._link(link, node)
            if end != self.cover.root:
                yield link, end, record
