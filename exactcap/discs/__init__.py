"""Layer 3, disc fingers: the polygon grown by the radius, and grasps of its boundary.

- :mod:`~exactcap.discs.grown`: the grown boundary (offset edges, arcs, reflex corners) in
  exact square-root arithmetic, or in any context with the same interface.
- :mod:`~exactcap.discs.grasps`: the immobilizing grasps (types 1 and 2) on it and their
  intervals (``analyse_disc``), over :mod:`~exactcap.discs.predicates` (cone and side
  tests); :mod:`~exactcap.discs.equilibria`: the other squeezing equilibria (types 3-6).
- :mod:`~exactcap.discs.clearance`: whether a point of the raw offset curve keeps its
  distance ``r`` from every edge (on the grown boundary).
- :mod:`~exactcap.discs.boxes`, :mod:`~exactcap.discs.candidates`,
  :mod:`~exactcap.discs.dstar_filter`: certified float filters that skip the exact tests
  certain to fail (crossings and distances of the grown boundary, feature pairs, IV-B
  candidates); they decide nothing else.

Beside :mod:`exactcap.grasps`, not above it: nothing here uses the point-finger engine.
"""
