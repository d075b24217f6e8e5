"""Reports of the whole-polygon openings (``analyse --global``): text table and JSON.

Capture and convergence openings of the ranked grasps, release openings of the
immobilizing stretching ones (:mod:`exactcap.cages`), each an exact square with its
correctly rounded value and the bottleneck finger pair that attains it.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import TYPE_CHECKING, Any

from exactcap.arithmetic.radicals import nearest_float_sqrt
from exactcap.arithmetic.rationals import format_rational
from exactcap.grasps.analysis import Analysis
from exactcap.grasps.model import Grasp, features_label
from exactcap.reports.formatting import (
    exact,
    feature_document,
    point_document,
    short_float,
    text_table,
)

if TYPE_CHECKING:
    from exactcap.cages.analysis import GlobalResults
    from exactcap.cages.capture import GlobalOpenings, Opening

__all__ = [
    "add_openings",
    "convergence_document",
    "global_table",
    "opening_document",
    "opening_keys",
    "opening_rows",
]


def global_table(analysis: Analysis, results: GlobalResults) -> list[str]:
    """Capture and convergence openings of the ranked grasps, release of stretching ones."""
    lines: list[str] = []
    ranked = analysis.ranked
    if results.squeezing:
        lines += ["", "Whole polygon (exact; hi is the paper's D*, convergence <= capture):"]
        rows = []
        for rank, (grasp, openings) in enumerate(zip(ranked, results.squeezing, strict=True), 1):
            assert grasp.interval is not None
            meets: str = openings.meets
            if openings.meets == "grasp" and openings.other_grasp is not None:
                meets = f"grasp #{openings.other_grasp + 1}"
            rows.append(
                [
                    str(rank),
                    features_label(grasp.features),
                    short_float(grasp.interval.hi),
                    short_float(openings.convergence.value),
                    short_float(openings.capture.value),
                    format_rational(openings.convergence.squared),
                    format_rational(openings.capture.squared),
                    meets,
                ]
            )
        header = ["#", "features", "hi", "convergence", "capture", "conv^2", "capture^2", "meets"]
        lines += text_table(header, rows)
    if results.release:
        lines += ["", "Immobilizing stretching grasps, release opening (fingers held apart):"]
        grasps = analysis.grasps
        rows = [
            [
                features_label(grasps[row].features),
                short_float(nearest_float_sqrt(grasps[row].distance_squared)),
                short_float(opening.value),
                format_rational(opening.squared),
            ]
            for row, opening in sorted(results.release.items())
        ]
        lines += text_table(["features", "d", "release", "release^2"], rows)
    return lines


def opening_document(opening: Opening) -> dict[str, Any]:
    return {
        "squared": exact(opening.squared),
        "value": opening.value,
        "bottleneck": [point_document(p) for p in opening.fingers],
    }


def convergence_document(openings: GlobalOpenings, ranked: Sequence[Grasp]) -> dict[str, Any]:
    document = opening_document(openings.convergence)
    document["meets"] = openings.meets
    if openings.other_grasp is not None:
        other = ranked[openings.other_grasp]
        document["other_grasp"] = [feature_document(feature) for feature in other.features]
    if openings.meets == "minimum":
        minimum = openings.other_minimum
        document["other_minimum"] = {
            "squared": exact(minimum.squared),
            "fingers": [point_document(p) for p in minimum.fingers],
        }
    return document


def opening_rows(results: GlobalResults) -> list[int]:
    """The rows whose documents :func:`opening_keys` adds to, ascending: the ranked
    grasps (the first rows) and the immobilizing stretching ones. O(g log g)."""
    return sorted(set(range(len(results.squeezing))) | set(results.release))


def opening_keys(results: GlobalResults, ranked: Sequence[Grasp], row: int) -> dict[str, Any]:
    """The keys ``--global`` adds to row ``row``'s grasp document, in document order:
    ``capture`` and ``convergence`` for a ranked grasp, ``release`` for an immobilizing
    stretching one (none for the others). O(1)."""
    keys: dict[str, Any] = {}
    if row < len(results.squeezing):
        openings = results.squeezing[row]
        keys["capture"] = opening_document(openings.capture)
        keys["convergence"] = convergence_document(openings, ranked)
    release = results.release.get(row)
    if release is not None:
        keys["release"] = opening_document(release)
    return keys


def add_openings(
    documents: list[dict[str, Any]], results: GlobalResults, ranked: Sequence[Grasp]
) -> None:
    """Add ``capture`` and ``convergence`` to the ranked grasps' documents (the first ones)
    and ``release`` to the immobilizing stretching ones' (:func:`opening_keys`). O(g)."""
    for row in opening_rows(results):
        documents[row].update(opening_keys(results, ranked, row))
