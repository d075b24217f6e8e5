"""The grasp-list format a fuzzed function returns, read strictly: what was claimed, or why not.

A grasp is a mapping ``{"type": 1, "kind": "squeezing", "features": [F1, F2]}`` (``"kind"``
defaults to ``"squeezing"``). A feature is ``{"vertex": i}`` or ``{"edge": j}`` (or the pair
``["vertex", i]``), indices into the list the function was given; edge ``j`` runs from
vertex ``j`` to vertex ``j + 1``. Disc fingers (a radius > 0) name features of the grown
boundary: ``{"vertex": i}`` the offset vertex of concave vertex ``i``, ``{"edge": j}`` the
offset of edge ``j``, ``{"arc": i}`` the arc of convex vertex ``i``, and
``{"corner": [P, Q]}`` any other corner, where piece ``P`` (an edge or arc feature) runs
into piece ``Q`` counter-clockwise. Indices may be any integer type (numpy's included);
types are 1 to 6 and must fit the features (type 2 is a vertex and an edge, and so on).

Whatever does not fit is a :class:`MalformedOutputError`, which the harness reports as the
function's finding, never as an error of exactcap. Parsing is O(number of grasps).
"""

from __future__ import annotations

import operator
from collections.abc import Iterable, Mapping
from typing import Any

from exactcap.grasps.equilibrium import GraspKind

__all__ = [
    "FeatureName",
    "Key",
    "MalformedOutputError",
    "feature_text",
    "features_of",
    "key_sort",
    "parse_grasps",
    "type_fits",
]

#: A feature as the harness names it: ``("vertex", 2)``, ``("edge", 5)``, ``("arc", 3)`` or
#: ``("corner", (("arc", 1), ("edge", 3)))``.
FeatureName = tuple[str, Any]
#: A claimed or exact grasp, without its type: its kind and its two features.
Key = tuple[GraspKind, frozenset[FeatureName]]

_POINT_NAMES = ("vertex", "edge")
_DISC_NAMES = ("vertex", "edge", "arc", "corner")
#: Which pairs of feature kinds each type joins (``corner`` stands for vertex or corner).
_POINT_SHAPES = {
    1: ("vertex", "vertex"),
    2: ("edge", "vertex"),
    3: ("edge", "edge"),
    4: ("edge", "vertex"),
    5: ("vertex", "vertex"),
    6: ("vertex", "vertex"),
}
_DISC_SHAPES = {
    1: ("corner", "corner"),
    2: ("corner", "edge"),
    3: ("edge", "edge"),
    4: ("arc", "edge"),
    5: ("arc", "corner"),
    6: ("arc", "arc"),
}


class MalformedOutputError(ValueError):
    """The function's return value is not a grasp list in the documented format."""


def _index(value: Any, what: str, size: int) -> int:
    if isinstance(value, bool):
        raise MalformedOutputError(f"{what} must be an integer index, not {value!r}")
    try:
        index = operator.index(value)
    except TypeError:
        raise MalformedOutputError(
            f"{what} must be an integer index, not {type(value).__name__} {value!r}"
        ) from None
    if not 0 <= index < size:
        raise MalformedOutputError(f"{what} {index} does not exist in a {size}-vertex polygon")
    return index


def _grasp_type(value: Any, where: str) -> int:
    if isinstance(value, bool):
        raise MalformedOutputError(f"{where}: type must be an integer 1 to 6, not {value!r}")
    try:
        grasp_type = operator.index(value)
    except TypeError:
        raise MalformedOutputError(
            f"{where}: type must be an integer 1 to 6, not {type(value).__name__} {value!r}"
        ) from None
    if not 1 <= grasp_type <= 6:
        raise MalformedOutputError(f"{where}: type must be 1 to 6, not {grasp_type}")
    return grasp_type


def _feature(raw: Any, size: int, disc: bool) -> FeatureName:
    names = _DISC_NAMES if disc else _POINT_NAMES
    if isinstance(raw, Mapping) and len(raw) == 1:
        ((name, payload),) = raw.items()
    elif isinstance(raw, list | tuple) and len(raw) == 2 and isinstance(raw[0], str):
        name, payload = raw
    else:
        raise MalformedOutputError(
            f"a feature must be {{'vertex': i}} or {{'edge': j}}, got {raw!r}"[:300]
        )
    if name not in names:
        listed = ", ".join(repr(n) for n in names)
        raise MalformedOutputError(f"a feature names one of {listed}, not {name!r}"[:300])
    if name != "corner":
        return (str(name), _index(payload, str(name), size))
    if not isinstance(payload, list | tuple) or len(payload) != 2:
        raise MalformedOutputError(f"a corner lists its two pieces, got {payload!r}"[:300])
    pieces = tuple(_feature(piece, size, disc) for piece in payload)
    if any(piece[0] not in ("edge", "arc") for piece in pieces):
        raise MalformedOutputError(f"a corner's pieces are edges or arcs, got {payload!r}"[:300])
    return ("corner", pieces)


def _shape_name(feature: FeatureName, disc: bool) -> str:
    if disc and feature[0] in ("vertex", "corner"):
        return "corner"
    return feature[0]


def type_fits(grasp_type: int, features: Iterable[FeatureName], disc: bool) -> bool:
    """Whether a grasp type joins these kinds of feature (type 2: a vertex and an edge...)."""
    shapes = _DISC_SHAPES if disc else _POINT_SHAPES
    return tuple(sorted(_shape_name(f, disc) for f in features)) == tuple(
        sorted(shapes[grasp_type])
    )


def parse_grasps(output: Any, size: int, *, disc: bool = False) -> dict[Key, int]:
    """The claims in a function's output: each grasp's key and its type.

    ``size`` is the vertex count (indices must lie below it); ``disc`` selects the
    grown-boundary feature names. The same grasp listed twice with the same type counts
    once; with two types it is malformed. Raises :class:`MalformedOutputError`.
    """
    if output is None:
        raise MalformedOutputError("the function returned None, not a list of grasps")
    if isinstance(output, str | bytes | Mapping) or not isinstance(output, Iterable):
        raise MalformedOutputError(
            f"the function must return a list of grasps, not {type(output).__name__}"
        )
    found: dict[Key, int] = {}
    for position, raw in enumerate(output):
        where = f"grasp {position}"
        if not isinstance(raw, Mapping) or "type" not in raw or "features" not in raw:
            raise MalformedOutputError(
                f"{where} must be a mapping with 'type' and 'features', got {raw!r}"[:300]
            )
        unknown = sorted(set(map(str, raw)) - {"type", "kind", "features"})
        if unknown:
            raise MalformedOutputError(f"{where} has an unknown key {unknown[0]!r}")
        grasp_type = _grasp_type(raw["type"], where)
        kind_text = raw.get("kind", "squeezing")
        if isinstance(kind_text, GraspKind):
            kind_text = kind_text.value
        if kind_text not in ("squeezing", "stretching"):
            raise MalformedOutputError(
                f"{where}: kind must be 'squeezing' or 'stretching', not {kind_text!r}"
            )
        raw_features = raw["features"]
        if not isinstance(raw_features, list | tuple) or len(raw_features) != 2:
            raise MalformedOutputError(
                f"{where} must have two features, got {raw_features!r}"[:300]
            )
        features = [_feature(f, size, disc) for f in raw_features]
        if features[0] == features[1]:
            raise MalformedOutputError(f"{where} names the same feature twice: {features[0]}")
        if not type_fits(grasp_type, features, disc):
            raise MalformedOutputError(
                f"{where}: a type-{grasp_type} grasp cannot join "
                f"{feature_text(features[0])} and {feature_text(features[1])}"
            )
        key = (GraspKind(kind_text), frozenset(features))
        if found.get(key, grasp_type) != grasp_type:
            raise MalformedOutputError(
                f"{where}: {kind_text} grasp at {feature_text(features[0])}, "
                f"{feature_text(features[1])} listed with types {found[key]} and {grasp_type}"
            )
        found[key] = grasp_type
    return found


def feature_text(feature: FeatureName) -> str:
    """``"vertex 2"``, ``"edge 5"``, ``"arc 3"``, ``"corner arc 1 -> edge 3"``."""
    name, payload = feature
    if name == "corner":
        return f"corner {feature_text(payload[0])} -> {feature_text(payload[1])}"
    return f"{name} {payload}"


def _order(feature: FeatureName) -> tuple[int, str]:
    return ({"vertex": 0, "corner": 1, "arc": 2, "edge": 3}[feature[0]], repr(feature))


def features_of(key: Key) -> tuple[FeatureName, FeatureName]:
    """A key's two features in a fixed order: vertices and corners first, then arcs, edges."""
    first, second = sorted(key[1], key=_order)
    return first, second


def key_sort(key: Key) -> tuple[str, tuple[tuple[int, str], ...]]:
    """A deterministic order of keys (frozensets have none)."""
    return (key[0].value, tuple(_order(f) for f in features_of(key)))
