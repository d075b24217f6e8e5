"""The error bounds behind :mod:`exactcap.arithmetic.rounded_roots` (correct rounding of
``c / sqrt(L)`` and of differences of such roots, from IEEE extended precision).

Model: every operation is correctly rounded with a 64-bit significand, ``fl(a op b) =
(a op b)(1 + d)``, ``|d| <= e = 2**-64``; int64 inputs convert exactly; the top 63 bits of
an integer ``N`` (``N`` truncated) are ``N (1 + d_N)`` with ``-2**-62 < d_N <= 0``. Each
quantity below is a product and quotient of positive factors ``1 + d``, each monotone in
its own ``d``, so its extremes over the box of the ``d``'s lie at the box's corners; the
corners are evaluated exactly (Fractions).

1. *One root.* ``y = fl(c / fl(sqrt(L)))``: ``y / v = (1 + d2) / (1 + d1)``, so
   ``|y - v| <= 3e v`` and ``|v - y| <= 4e y``.
2. *A difference without cancellation.* ``w = N / fl(L_h L_l) / S``, rounded twice, with
   ``S = fl(y_h + y_l)``: ``S / (v_h + v_l) = (1 + c)(1 + d5)``, ``c`` within claim 1's range
   (a sum of two numbers each within it), so ``w / v = (1 + d_N)(1 + d3)(1 + d4) /
   ((1 + d_L)(1 + c)(1 + d5))`` and ``|v - w| <= 12e |w|``.
3. *The rounding test.* With ``B`` the bound of the approximation relative to the test's
   scale ``S`` (``4e y`` with ``S = y``; ``5e (y_h + y_l) <= 5e S / (1 - e)`` with ``S =
   fl(y_h + y_l)``; ``12e |w| <= 4e S / (1 - e)`` with ``S = fl(3 |w|)``) and the margin
   ``E = 8e S``, ``fl(y - E) > m-`` gives ``y > m- + E - e (|y| + E)``, ``|y| <= S (1 + e) /
   (1 - e)``, so ``v >= y - B > m- + e S (8 - 8e - (1 + e) / (1 - e) - 5 / (1 - e)) > m-``;
   the same above ``m+``.
4. *Lemma 1 from the approximations.* ``fl(y_h (1 - 8e)) > fl(y_l (1 + 8e))`` gives
   ``y_h / y_l > (1 + 8e)(1 - e) / ((1 - 8e)(1 + e))``, at least ``(1 + 3e) / (1 - 3e)``,
   and with claim 1 ``v_h >= y_h / (1 + 3e) > y_l / (1 - 3e) >= v_l``.
"""

from __future__ import annotations

from fractions import Fraction
from itertools import product

from proofs.support import ProofFailure

E = Fraction(1, 2**64)


def _range(values: list[Fraction]) -> tuple[Fraction, Fraction]:
    return min(values), max(values)


def _corners(*boxes: tuple[Fraction, Fraction]) -> list[tuple[Fraction, ...]]:
    return list(product(*boxes))


def verify(
    root_bound: int = 3, root_bound_by_y: int = 4, refined_bound: int = 12, margin: int = 8
) -> list[str]:
    """Check claims 1-4 (the module docstring) with the stated constants; returns the
    steps checked. Altered constants that are too small make a step fail."""
    unit = (-E, E)
    steps = []
    ratios = [(1 + d2) / (1 + d1) for d1, d2 in _corners(unit, unit)]
    low, high = _range(ratios)
    if max(1 - low, high - 1) > root_bound * E:
        raise ProofFailure(f"one root: |y - v| <= {root_bound}e v fails")
    if max(abs(1 - 1 / r) for r in ratios) > root_bound_by_y * E:
        raise ProofFailure(f"one root: |v - y| <= {root_bound_by_y}e y fails")
    steps.append("one root within 3e of v, 4e of y")

    c_box = (low - 1, high - 1)
    truncation = (Fraction(-1, 2**62), Fraction(0))
    quotients = [
        (1 + dn) * (1 + d3) * (1 + d4) / ((1 + dl) * (1 + c) * (1 + d5))
        for dn, d3, d4, dl, c, d5 in _corners(truncation, unit, unit, unit, c_box, unit)
    ]
    if max(abs(1 - 1 / q) for q in quotients) > refined_bound * E:
        raise ProofFailure(f"difference of squares: |v - w| <= {refined_bound}e |w| fails")
    steps.append("difference of squares within 12e of |w|")

    scale_bound = max(Fraction(4), Fraction(5) / (1 - E), Fraction(refined_bound, 3) / (1 - E))
    slack = margin - margin * E - (1 + E) / (1 - E) - scale_bound
    if slack <= 0:
        raise ProofFailure(f"rounding test: the margin {margin}e S does not cover the bounds")
    steps.append("the margin 8e S proves the nearest double")

    separated = (1 + 8 * E) * (1 - E) / ((1 - 8 * E) * (1 + E))
    if separated < (1 + root_bound * E) / (1 - root_bound * E):
        raise ProofFailure("Lemma 1 test: y_h (1 - 8e) > y_l (1 + 8e) does not give v_h > v_l")
    steps.append("Lemma 1 from the approximations")
    return steps
