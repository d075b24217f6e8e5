"""Layer 1, the arithmetic: what exactcap computes with, apart from any geometry.

- :mod:`~exactcap.arithmetic.rationals`: the number policy (what enters as an exact
  rational, how one prints); the only gate through which user numbers come in.
- :mod:`~exactcap.arithmetic.frame`: rationals as integers over one common denominator.
- :mod:`~exactcap.arithmetic.radicals`: exact signs of sums of square roots of rationals,
  correctly rounded floats of them.
- :mod:`~exactcap.arithmetic.ordering`: comparisons from one sign, and where each was taken.
- :mod:`~exactcap.arithmetic.surds`: towers of square roots (disc fingers), exact.
- :mod:`~exactcap.arithmetic.bounded_floats`: float64 numbers with a proven error bound
  (the disc-finger float twin).
- :mod:`~exactcap.arithmetic.float_filter`: whole numpy arrays of such floats, to skip
  exact work whose outcome is certain.

Imports nothing of exactcap but :mod:`exactcap.errors`.
"""
