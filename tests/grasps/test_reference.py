"""Cross-check: exactcap against the independent Fraction brute force in tests/reference.py."""

from __future__ import annotations

from hypothesis import given, settings
from hypothesis import strategies as st

from exactcap import Polygon, analyse
from exactcap.strategies import (
    notched_rectangles,
    simple_polygons,
    staircase_polygons,
    star_polygons,
)
from tests.helpers import NOTCHED_RECTANGLE, canonical
from tests.reference import reference_grasps

FIXED = {
    "notched rectangle": NOTCHED_RECTANGLE,
    "lambda notch": [[0, 0], [4, 0], [5, 1], [6, 0], [10, 0], [10, 6], [0, 6]],
    "square": [[0, 0], [1, 0], [1, 1], [0, 1]],
    "T": [
        ["-1.65", "-7.15"], ["1.65", "-7.15"], ["1.65", "1.1"], ["5.15", "1.1"],
        ["5.15", "4.65"], ["-5.15", "4.65"], ["-5.15", "1.1"], ["-1.65", "1.1"],
    ],
    "C": [[0, 0], [6, 0], [6, 2], [2, 2], [2, 4], [6, 4], [6, 6], [0, 6]],
    "sliver": [[0, 0], [10, 0], [5, 1]],
}  # fmt: skip


def agree(vertices: list) -> None:
    core = canonical(analyse(Polygon(vertices), include_stretching="all"))
    reference = canonical_reference(vertices)
    assert core == reference, (core - reference, reference - core)


def canonical_reference(vertices: list):
    from collections import Counter

    return Counter(reference_grasps(vertices))


def test_fixed_examples_agree() -> None:
    for vertices in FIXED.values():
        agree(vertices)
        agree(list(reversed(vertices)))


polygons = st.one_of(
    star_polygons(max_vertices=12),
    star_polygons(max_vertices=10, max_denominator=9),
    notched_rectangles(),
    staircase_polygons(),
    simple_polygons(),
)


@settings(max_examples=300, deadline=None)
@given(polygons)
def test_random_polygons_agree(vertices: list) -> None:
    agree(vertices)
