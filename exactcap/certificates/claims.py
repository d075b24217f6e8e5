"""The grasp list (``exactcap/certificates/schemas/grasps.schema.json``), read and checked.

:func:`parse_claims` turns the parsed JSON into claims for
:func:`exactcap.certificates.certify.certify`: each with its type, kind, features or exact
finger coordinates, opening, radius and whole-polygon question (``capture`` / ``caged`` /
``converges`` of a squeezing grasp, ``release`` / ``held`` of a stretching one). Every
number is read exactly (JSON numbers as the decimals they spell) and bounded like a
coordinate. Bad input raises :class:`~exactcap.errors.InputError` naming the claim. O(claims).
"""

from __future__ import annotations

from fractions import Fraction
from typing import Any

from exactcap.arithmetic.rationals import to_rational
from exactcap.certificates.cages import parse_question
from exactcap.errors import InputError, NumberError
from exactcap.inputs.exact_json import json_integer, json_number
from exactcap.inputs.limits import DEFAULT_LIMITS

__all__ = ["TYPES", "parse_claims"]

#: The grasp types a claim may name (paper Section II, plus convex-convex).
TYPES = {
    1: "concave vertex, concave vertex",
    2: "concave vertex, edge",
    3: "parallel edges",
    4: "convex vertex, edge",
    5: "convex vertex, concave vertex",
    6: "convex vertex, convex vertex",
}
#: Grasp-list formats read: 1 (point-finger claims) and 2 (adds whole-polygon questions).
FORMATS = (1, 2)


def _feature(raw: Any, where: str) -> tuple[str, int]:
    if isinstance(raw, dict) and len(raw) == 1:
        ((name, index),) = raw.items()
        if name in ("vertex", "edge"):
            return name, json_integer(index, f"{where}: {name}")
    raise InputError(f'{where}: a feature is {{"vertex": i}} or {{"edge": j}}, got {raw!r}')


def _exact(raw: Any, where: str) -> Fraction:
    """An exact number of the grasp list, within the size limit of a coordinate."""
    try:
        value = to_rational(json_number(raw))
    except NumberError as error:
        raise InputError(f"{where}: {error}") from None
    DEFAULT_LIMITS.check_number(value, where)
    return value


def parse_claims(document: Any) -> tuple[list[dict[str, Any]], Fraction | None]:
    """Check a GRASPS document against the schema's rules; returns claims and tolerance."""
    if not isinstance(document, dict) or not isinstance(document.get("grasps"), list):
        raise InputError("a grasp list is a JSON object with a 'grasps' list")
    unknown = sorted(set(document) - {"format", "grasps", "polygon", "radius", "tolerance"})
    if unknown:
        raise InputError(f"unknown key {unknown[0]!r} in the grasp list")
    form = json_integer(document.get("format", 2), "format")
    if form not in FORMATS:
        raise InputError(f"'format' of a grasp list is 1 or 2, got {form!r}")
    tolerance = None
    if document.get("tolerance") is not None:
        tolerance = _exact(document["tolerance"], "tolerance")
        if tolerance < 0:
            raise InputError("tolerance must not be negative")
    default_radius = document.get("radius", 0)
    claims = []
    for index, raw in enumerate(document["grasps"]):
        where = f"grasp {index}"
        if not isinstance(raw, dict):
            raise InputError(f"{where}: a claimed grasp is a JSON object")
        allowed = {"id", "type", "kind", "features", "fingers", "opening", "radius"}
        if form == 2:
            allowed |= {"capture", "caged", "converges", "release", "held"}  # format 2
        extra = sorted(set(raw) - allowed)
        if extra:
            raise InputError(f"{where}: unknown key {extra[0]!r}")
        grasp_type = json_integer(raw.get("type"), f"{where}: type")
        if grasp_type not in TYPES:
            raise InputError(f"{where}: 'type' must be an integer 1..6, got {grasp_type!r}")
        kind = raw.get("kind", "squeezing")
        if kind not in ("squeezing", "stretching"):
            raise InputError(f"{where}: 'kind' must be 'squeezing' or 'stretching'")
        if ("features" in raw) == ("fingers" in raw):
            raise InputError(f"{where}: give exactly one of 'features' and 'fingers'")
        claim: dict[str, Any] = {
            "index": index,
            "id": raw.get("id"),
            "type": grasp_type,
            "kind": kind,
        }
        if "features" in raw:
            if not isinstance(raw["features"], list) or len(raw["features"]) != 2:
                raise InputError(f"{where}: 'features' is a list of two features")
            claim["features"] = [_feature(f, where) for f in raw["features"]]
        else:
            fingers = raw["fingers"]
            if (
                not isinstance(fingers, list)
                or len(fingers) != 2
                or not all(isinstance(p, list) and len(p) == 2 for p in fingers)
            ):
                raise InputError(f"{where}: 'fingers' is a list of two [x, y] points")
            claim["fingers"] = [(_exact(x, where), _exact(y, where)) for x, y in fingers]
            claim["fingers_given"] = fingers
        if raw.get("opening") is not None:
            opening = raw["opening"]
            if not isinstance(opening, list) or len(opening) != 2:
                raise InputError(f"{where}: 'opening' is [lo, hi]")
            claim["opening"] = (_exact(opening[0], where), _exact(opening[1], where))
        claim["radius"] = _exact(raw.get("radius", default_radius), where)
        claim["question"] = parse_question(raw, where, _exact, kind)
        claims.append(claim)
    return claims, tolerance
