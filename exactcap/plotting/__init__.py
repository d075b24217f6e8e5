"""Pictures (matplotlib, ``pip install '.[plot]'``): the public plotting API.

:mod:`exactcap.plotting.grasps` draws point-finger grasps, their cones and the checker's
verdicts as in the paper's Fig. 8; :mod:`exactcap.plotting.discs` draws the grown boundary
and the finger discs at their true size. matplotlib is imported only when a figure is made.
"""

from exactcap.plotting.discs import draw_grown_boundary, plot_disc_analysis
from exactcap.plotting.grasps import (
    TYPE_COLOURS,
    VERDICT_COLOURS,
    GraspDrawing,
    draw_cone,
    draw_decisions,
    draw_grasp,
    draw_polygon,
    gallery,
    plot_analysis,
    plot_check,
)

__all__ = [
    "TYPE_COLOURS",
    "VERDICT_COLOURS",
    "GraspDrawing",
    "draw_cone",
    "draw_decisions",
    "draw_grasp",
    "draw_grown_boundary",
    "draw_polygon",
    "gallery",
    "plot_analysis",
    "plot_check",
    "plot_disc_analysis",
]
