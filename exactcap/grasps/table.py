"""Grasps as columns: compact, certified results that become exact objects on demand.

A :class:`GraspTable` holds one row per grasp: its shape (vertex-vertex, vertex-edge,
edge-edge), ring indices in output order, kind, type and, for squeezing types 1 and 2,
the certified witness of ``D*`` with float enclosures of both squared ends. Every row is
exactly determined (its decisions were certified or computed exactly by the engine); the
exact :class:`~exactcap.grasps.model.Grasp`, with its rationals, is built only when asked for,
by :class:`GraspList`. About 60 bytes a grasp instead of a kilobyte of Python objects.
"""

from __future__ import annotations

from collections.abc import Iterator, Sequence
from dataclasses import dataclass, field
from typing import overload

import numpy as np

from exactcap.geometry.polygon import Ring
from exactcap.grasps.construction import parallel_family, vertex_edge_grasp, vertex_vertex_grasp
from exactcap.grasps.equilibrium import GraspKind
from exactcap.grasps.intervals import CapturingInterval, interval_from_witness
from exactcap.grasps.model import Grasp, GraspType

__all__ = ["SHAPES", "STRETCHING_CODE", "GraspList", "GraspTable"]

#: Shape codes of the ``shape`` column.
SHAPES = ("vertex-vertex", "vertex-edge", "edge-edge")
_KINDS = (GraspKind.SQUEEZING, GraspKind.STRETCHING)
#: The ``kind`` column's code of stretching grasps.
STRETCHING_CODE = _KINDS.index(GraspKind.STRETCHING)


@dataclass
class GraspTable:
    """Columns of grasps (see the module docstring); ``exact`` maps rows to exact intervals.

    ``first``/``second`` are ring indices: the two vertices in output order, the vertex and
    the edge, or the two edges. ``witness`` is -1 for rows without an interval; ``lo2`` and
    ``hi2`` are ``[low, high]`` enclosures (NaN without an interval), in frame units.
    """

    shape: np.ndarray
    first: np.ndarray
    second: np.ndarray
    kind: np.ndarray
    type: np.ndarray
    witness: np.ndarray
    lo2: np.ndarray
    hi2: np.ndarray
    exact: dict[int, CapturingInterval] = field(default_factory=dict)
    #: intervals built from witnesses on demand (:meth:`interval`), kept apart from
    #: ``exact``: the writers and the ranking read ``exact`` as the rows the engine's
    #: fallback computed, which carry no proven float values
    built: dict[int, CapturingInterval] = field(
        default_factory=dict, init=False, repr=False, compare=False
    )

    def __len__(self) -> int:
        return len(self.shape)

    @classmethod
    def empty(cls) -> GraspTable:
        return cls(
            np.zeros(0, np.int8),
            np.zeros(0, np.int64),
            np.zeros(0, np.int64),
            np.zeros(0, np.int8),
            np.zeros(0, np.int8),
            np.zeros(0, np.int8),
            np.zeros((0, 2)),
            np.zeros((0, 2)),
        )

    @classmethod
    def concatenate(cls, tables: Sequence[GraspTable]) -> GraspTable:
        """The rows of all tables, in order."""
        if not tables:
            return cls.empty()
        exact: dict[int, CapturingInterval] = {}
        offset = 0
        for table in tables:
            exact.update({offset + row: interval for row, interval in table.exact.items()})
            offset += len(table)
        columns = {name: np.concatenate([getattr(t, name) for t in tables]) for name in _COLUMNS}
        return cls(**columns, exact=exact)

    def take(self, rows: np.ndarray) -> GraspTable:
        """The given rows, in the given order."""
        exact: dict[int, CapturingInterval] = {}
        if self.exact:
            position = np.full(len(self), -1, dtype=np.int64)
            position[rows] = np.arange(len(rows))
            exact = {
                int(position[row]): value for row, value in self.exact.items() if position[row] >= 0
            }
        columns = {name: getattr(self, name)[rows] for name in _COLUMNS}
        return GraspTable(**columns, exact=exact)

    def interval(self, ring: Ring, row: int) -> CapturingInterval | None:
        """The exact capturing interval of a row, from its certified witness."""
        if self.witness[row] < 0:
            return None
        cached = self.exact.get(row)
        if cached is None:
            cached = self.built.get(row)
        if cached is None:
            cached = interval_from_witness(
                ring,
                SHAPES[int(self.shape[row])],
                int(self.first[row]),
                int(self.second[row]),
                int(self.witness[row]),
            )
            self.built[row] = cached
        return cached

    def grasp(self, ring: Ring, row: int) -> Grasp:
        """The exact grasp of a row."""
        shape = SHAPES[int(self.shape[row])]
        first, second = int(self.first[row]), int(self.second[row])
        kind = _KINDS[int(self.kind[row])]
        if shape == "vertex-vertex":
            grasp_type = GraspType(int(self.type[row]))
            return vertex_vertex_grasp(
                ring, first, second, grasp_type, kind, self.interval(ring, row)
            )
        if shape == "vertex-edge":
            return vertex_edge_grasp(ring, first, second, kind, self.interval(ring, row))
        return parallel_family(ring, first, second, kind)


_COLUMNS = ("shape", "first", "second", "kind", "type", "witness", "lo2", "hi2")


class GraspList(Sequence[Grasp]):
    """A read-only sequence of exact grasps built lazily from a table (cached)."""

    def __init__(self, ring: Ring, table: GraspTable, rows: range | None = None) -> None:
        self._ring, self._table = ring, table
        self._rows = rows if rows is not None else range(len(table))
        self._cache: dict[int, Grasp] = {}

    def __len__(self) -> int:
        return len(self._rows)

    @overload
    def __getitem__(self, index: int) -> Grasp: ...
    @overload
    def __getitem__(self, index: slice) -> GraspList: ...
    def __getitem__(self, index: int | slice) -> Grasp | GraspList:
        if isinstance(index, slice):
            return GraspList(self._ring, self._table, self._rows[index])
        row = self._rows[index]
        grasp = self._cache.get(row)
        if grasp is None:
            grasp = self._table.grasp(self._ring, row)
            self._cache[row] = grasp
        return grasp

    def __iter__(self) -> Iterator[Grasp]:
        for position in range(len(self._rows)):
            yield self[position]

    def __eq__(self, other: object) -> bool:
        if not isinstance(other, Sequence) or isinstance(other, str):
            return NotImplemented
        return len(self) == len(other) and all(a == b for a, b in zip(self, other, strict=True))

    __hash__ = None  # type: ignore[assignment]

    def __repr__(self) -> str:
        return f"<{len(self)} grasps>"

    @property
    def table(self) -> GraspTable:
        return self._table

    @property
    def rows(self) -> range:
        return self._rows
