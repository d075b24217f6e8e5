"""Layer 3, disc fingers: the polygon grown by the radius, and grasps of its boundary.

- :mod:`~exactcap.discs.grown`: the grown boundary (offset edges, arcs, reflex corners) in
  exact square-root arithmetic, or in any context with the same interface.
- :mod:`~exactcap.discs.grasps`: grasps of types 1 to 6 on it and their intervals
  (``analyse_disc``).

Beside :mod:`exactcap.grasps`, not above it: nothing here uses the point-finger engine.
"""
