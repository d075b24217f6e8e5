"""Layer 2, the geometry: the polygon model and the predicates every algorithm decides with.

- :mod:`~exactcap.geometry.validation` and :mod:`~exactcap.geometry.polygon`: a validated
  simple polygon, and the counter-clockwise integer ring exactcap computes on.
- :mod:`~exactcap.geometry.predicates`: exact signs on integer coordinates (booleans and
  enums, never a construction).
- :mod:`~exactcap.geometry.constructions`: exact squared distances and feet.
- :mod:`~exactcap.geometry.float_kernel`: the same predicates as difference-product forms
  over arrays of any arithmetic, with certified error bounds (the filters and the twin).
"""
