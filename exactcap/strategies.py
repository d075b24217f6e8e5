"""Public path of the polygon strategies: :mod:`exactcap.robustness.strategies`.

``from exactcap.strategies import star_polygons`` works as documented; the code lives in
:mod:`exactcap.robustness.strategies` (hypothesis needed: ``pip install '.[fuzz]'``).
"""

from exactcap.robustness.strategies import (
    ORIENTATIONS,
    Orientation,
    collinear_decimal_polygons,
    cone_ray_polygons,
    feet_at_edge_ends,
    kettner_polygons,
    near_degenerate_polygons,
    notched_rectangles,
    scaled_polygons,
    simple_polygons,
    staircase_polygons,
    star_polygons,
)

__all__ = [
    "ORIENTATIONS",
    "Orientation",
    "collinear_decimal_polygons",
    "cone_ray_polygons",
    "feet_at_edge_ends",
    "kettner_polygons",
    "near_degenerate_polygons",
    "notched_rectangles",
    "scaled_polygons",
    "simple_polygons",
    "staircase_polygons",
    "star_polygons",
]
