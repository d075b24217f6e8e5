"""Layer 6, what exactcap writes: one module per subject, text and JSON side by side.

- :mod:`~exactcap.reports.formatting`: exact numbers, points, features, tables, ``dumps``.
- :mod:`~exactcap.reports.grasps`: a point-finger analysis.
- :mod:`~exactcap.reports.cages`: the whole-polygon openings.
- :mod:`~exactcap.reports.discs`: a disc-finger analysis.
- :mod:`~exactcap.reports.twin`: the float twin's analysis.
- :mod:`~exactcap.reports.check` and :mod:`~exactcap.reports.disc_check`: the checkers.
"""
