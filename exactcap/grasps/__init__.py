"""Layer 3, point-finger grasps: the paper's Sections II to V on the polygon itself.

The model and the exact path, bottom up:

- :mod:`~exactcap.grasps.equilibrium`: the equilibrium conditions (Section II), exact
  predicates returning a :class:`~exactcap.grasps.equilibrium.GraspKind` or ``None``.
- :mod:`~exactcap.grasps.intervals`: capturing intervals (Section IV-B), exactly.
- :mod:`~exactcap.grasps.model`: grasp types, features and the exact :class:`Grasp`.
- :mod:`~exactcap.grasps.construction`: exact grasps from ring indices.
- :mod:`~exactcap.grasps.reference`: the per-pair reference search (``find_grasps``).

The vectorised, filtered engine that :func:`~exactcap.grasps.analysis.analyse` runs:

- :mod:`~exactcap.grasps.decisions`: the conditions as float-kernel forms, for any engine.
- :mod:`~exactcap.grasps.policies`: float values into decisions (the twin's, the exact one).
- :mod:`~exactcap.grasps.enumeration`: every candidate pair, row by row.
- :mod:`~exactcap.grasps.certified_intervals`: intervals of a block, certified in floats.
- :mod:`~exactcap.grasps.table`: results as columns, exact grasps on demand.
- :mod:`~exactcap.grasps.ranking`: the exact output order, for tables and for grasps.
- :mod:`~exactcap.grasps.analysis`: the main job.
- :mod:`~exactcap.grasps.explain`: exact reasons why a pair is, or is not, a grasp.

A new grasp type starts in :mod:`~exactcap.grasps.model` and
:mod:`~exactcap.grasps.equilibrium`, with its conditions in
:mod:`~exactcap.grasps.decisions` so that every engine decides it.
"""
