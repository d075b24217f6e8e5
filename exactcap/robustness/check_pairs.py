"""The checker's grasps as columns: the exact analysis's and the twin's rows, matched.

A grasp of either side is identified by its kind and its features in the user's indices
(a vertex by its index, an edge by its chain), whichever side found it and in whichever
order it named them (:func:`~exactcap.robustness.twin_ring.feature_identity`, here as an
integer key). :func:`match_pairs` matches the exact grasp table with the twin's rows by
that key and orders the result as the checker reports it: found by both, then by the
exact core only, then by the twin only, each by features (the exact grasp's, or the
twin's when only the twin found it), ties in the order found. Each pair also carries the
twin-ring indices its deciding decisions are built on
(:mod:`~exactcap.robustness.verdict_table`). No grasp object is built, except for the
features of exact grasps on a merged chain of collinear edges (the user edge holding the
finger depends on the foot).

Complexity: O(g log g) for g grasps of both sides, vectorised.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from exactcap.grasps.analysis import Analysis
from exactcap.grasps.model import EdgeFeature, Feature, VertexFeature
from exactcap.robustness.float_twin import FloatAnalysis
from exactcap.robustness.twin_ring import TwinRing

__all__ = ["BOTH", "EXACT_ONLY", "FLOAT_ONLY", "CheckPairs", "match_pairs"]

#: Codes of the ``found_by`` column, in report order.
BOTH, EXACT_ONLY, FLOAT_ONLY = 0, 1, 2


@dataclass(frozen=True)
class CheckPairs:
    """The matched grasps in report order, one entry per grasp found by either side.

    ``exact_row``/``twin_row`` index the exact table and the twin's rows (-1: not found by
    that side); ``shape`` is 0 (two vertices), 1 (vertex, edge) or 2 (two edges); ``kind``
    0 squeezing, 1 stretching; ``exact_type``/``float_type`` are 0 where that side did not
    find the grasp. ``features`` holds ``(is_edge, index, chain)`` of both features in
    report order, ``chain`` indexing ``chains`` (the exact ring's chains, then the twin
    ring's); exact grasps on merged chains have their features in ``feature_objects``.
    ``rows``/``columns`` are the twin-ring indices the deciding decisions are built on:
    the two ring vertices in ring order, the vertex and the ring edge, or the two ring
    edges in ring order.
    """

    found_by: np.ndarray
    exact_row: np.ndarray
    twin_row: np.ndarray
    shape: np.ndarray
    kind: np.ndarray
    exact_type: np.ndarray
    float_type: np.ndarray
    features: np.ndarray
    rows: np.ndarray
    columns: np.ndarray
    feature_objects: dict[int, tuple[Feature, Feature]]
    chains: tuple[tuple[int, ...], ...]

    def __len__(self) -> int:
        return len(self.found_by)

    def take(self, positions: np.ndarray) -> CheckPairs:
        """The pairs at ``positions`` (ascending), in that order."""
        new_position = {int(p): k for k, p in enumerate(positions)}
        columns = {name: getattr(self, name)[positions] for name in _COLUMNS}
        objects = {
            new_position[p]: named for p, named in self.feature_objects.items() if p in new_position
        }
        return CheckPairs(**columns, feature_objects=objects, chains=self.chains)

    def features_at(self, position: int) -> tuple[Feature, Feature]:
        """The grasp's two features as the report names them (user indices)."""
        known = self.feature_objects.get(position)
        if known is not None:
            return known
        return (self._feature(position, 0), self._feature(position, 1))

    def _feature(self, position: int, which: int) -> Feature:
        is_edge, index, chain = (int(v) for v in self.features[position, 3 * which : 3 * which + 3])
        if not is_edge:
            return VertexFeature(index)
        return EdgeFeature(index, self.chains[chain])


_COLUMNS = (
    "found_by",
    "exact_row",
    "twin_row",
    "shape",
    "kind",
    "exact_type",
    "float_type",
    "features",
    "rows",
    "columns",
)


def match_pairs(ring: TwinRing, exact: Analysis, twin: FloatAnalysis, top: int = 0) -> CheckPairs:
    """Match both sides' grasps and order them for the report (module docstring).

    ``top > 0`` keeps the grasps among the first ``top`` of either side's output order.
    """
    exact_chains = tuple(exact.polygon.ring.user_chain)
    exact_side = _exact_columns(ring, exact)
    twin_side = _twin_columns(ring, twin, len(exact_chains))
    exact_keys, twin_keys = exact_side["key"], twin_side["key"]
    count_exact = len(exact_keys)
    twin_of_exact = np.full(count_exact, -1, dtype=np.int64)
    matched = np.zeros(len(twin_keys), dtype=bool)
    if count_exact and len(twin_keys):
        order = np.argsort(exact_keys, kind="stable")
        place = np.minimum(np.searchsorted(exact_keys[order], twin_keys), count_exact - 1)
        matched = exact_keys[order][place] == twin_keys
        twin_of_exact[order[place[matched]]] = np.flatnonzero(matched)
    float_only = np.flatnonzero(~matched)

    found_by = np.concatenate(
        [np.where(twin_of_exact >= 0, BOTH, EXACT_ONLY), np.full(len(float_only), FLOAT_ONLY)]
    )
    exact_row = np.concatenate([np.arange(count_exact), np.full(len(float_only), -1)])
    twin_row = np.concatenate([twin_of_exact, float_only])

    def column(name: str) -> np.ndarray:
        return np.concatenate(
            [exact_side[name].astype(np.int64), twin_side[name][float_only].astype(np.int64)]
        )

    float_type = np.zeros(len(exact_row), dtype=np.int64)
    has_twin = twin_row >= 0
    float_type[has_twin] = twin_side["type"][twin_row[has_twin]]
    exact_type = np.zeros(len(exact_row), dtype=np.int64)
    exact_type[:count_exact] = exact_side["type"]
    features = np.concatenate([exact_side["features"], twin_side["features"][float_only]])
    by_row = {int(row): exact.grasps[int(row)].features for row in exact_side["merged"]}
    for row, named in by_row.items():  # the user edge at the finger, not the chain's first
        for which, feature in enumerate(named):
            features[row, 3 * which + 1] = feature.index
    report = np.lexsort(
        (
            np.arange(len(exact_row)),
            features[:, 4],
            features[:, 3],
            features[:, 1],
            features[:, 0],
            found_by,
        )
    )
    exact_row, features = exact_row[report], features[report]
    merged = np.flatnonzero(np.isin(exact_row, exact_side["merged"]))
    objects = {int(p): by_row[int(exact_row[p])] for p in merged}
    pairs = CheckPairs(
        found_by[report].astype(np.int8),
        exact_row,
        twin_row[report],
        column("shape")[report].astype(np.int8),
        column("kind")[report].astype(np.int8),
        exact_type[report],
        float_type[report],
        features,
        column("rows")[report],
        column("columns")[report],
        objects,
        exact_chains + tuple(ring.chains),
    )
    if top <= 0:
        return pairs
    near_top = ((pairs.exact_row >= 0) & (pairs.exact_row < top)) | (
        (pairs.twin_row >= 0) & (pairs.twin_row < top)
    )
    return pairs.take(np.flatnonzero(near_top))


def _identity_key(kind: np.ndarray, first: np.ndarray, second: np.ndarray, n: int) -> np.ndarray:
    """One integer per kind and unordered pair of feature codes (codes below ``2n``)."""
    span = 2 * n + 2
    low, high = np.minimum(first, second), np.maximum(first, second)
    key: np.ndarray = (kind.astype(np.int64) * span + low) * span + high
    return key


def _side_columns(
    ring: TwinRing,
    kind: np.ndarray,
    shape: np.ndarray,
    first: np.ndarray,
    second: np.ndarray,
    user: np.ndarray,
    chain_start: np.ndarray,
    chain_offset: int,
) -> dict[str, np.ndarray]:
    """Keys, features and decision indices of one side's rows.

    ``first``/``second`` index that side's ring (vertex, vertex; vertex, edge; edge, edge
    in the side's output order); ``user`` and ``chain_start`` map its ring vertices and
    edges to user indices. Two edges are named in the order of their indices.
    """
    ve, ee = shape == 1, shape == 2
    first_edge, second_edge = ee, ve | ee
    first_index = np.where(first_edge, chain_start[first], user[first])
    second_index = np.where(second_edge, chain_start[second], user[second])
    first_code = 2 * first_index + first_edge
    second_code = 2 * second_index + second_edge
    swap = ee & (second_index < first_index)
    features = np.stack(
        [
            np.where(swap, second_edge, first_edge),
            np.where(swap, second_index, first_index),
            np.where(swap, second, first) + chain_offset,
            np.where(swap, first_edge, second_edge),
            np.where(swap, first_index, second_index),
            np.where(swap, first, second) + chain_offset,
        ],
        axis=1,
    ).astype(np.int64)
    # The twin-ring indices of the decisions: vertices by position, edges by chain.
    position, edge = ring.position_of_user, ring.edge_of_chain_start
    rows = np.where(ee, edge[first_index], position[first_index])
    columns = np.where(second_edge, edge[second_index], position[second_index])
    low, high = np.minimum(rows, columns), np.maximum(rows, columns)
    return {
        "key": _identity_key(kind, first_code, second_code, len(ring.polygon)),
        "kind": kind,
        "shape": shape,
        "features": features,
        "rows": np.where(ve, rows, low),
        "columns": np.where(ve, columns, high),
    }


def _exact_columns(ring: TwinRing, exact: Analysis) -> dict[str, np.ndarray]:
    """The exact table's rows (see :func:`_side_columns`); ``merged``: rows on merged chains."""
    table, exact_ring = exact.table, exact.polygon.ring
    chains = exact_ring.user_chain
    chain_start = np.array([chain[0] for chain in chains], dtype=np.int64)
    merged_edge = np.array([len(chain) > 1 for chain in chains], dtype=bool)
    columns = _side_columns(
        ring,
        table.kind,
        table.shape,
        table.first,
        table.second,
        np.asarray(exact_ring.user_vertex, dtype=np.int64),
        chain_start,
        0,
    )
    shape = table.shape
    on_merged = ((shape == 2) & merged_edge[table.first]) | (
        (shape >= 1) & merged_edge[table.second]
    )
    columns["type"] = table.type.astype(np.int64)
    columns["merged"] = np.flatnonzero(on_merged)
    return columns


def _twin_columns(ring: TwinRing, twin: FloatAnalysis, chain_offset: int) -> dict[str, np.ndarray]:
    """The twin's rows (see :func:`_side_columns`), in the user's indices."""
    rows = twin.rows
    names = np.array(rows.shape, dtype=object)
    shape = np.zeros(len(names), dtype=np.int8)
    shape[names == "vertex-edge"] = 1
    shape[names == "edge-edge"] = 2
    columns = _side_columns(
        ring,
        rows.kind,
        shape,
        rows.first,
        rows.second,
        np.asarray(ring.user_vertices, dtype=np.int64),
        np.array([chain[0] for chain in ring.chains], dtype=np.int64),
        chain_offset,
    )
    columns["type"] = rows.type.astype(np.int64)
    return columns
