"""One float decision of the twin, judged against the exact decision: the checker's unit.

A :class:`DecisionRecord` holds what was tested, on which features, the float value with
its error bound, the exact value of the same expression on the exact input, and the
status: ``certified`` (the float sign is proven), ``fragile`` (it agrees by luck) or
``flipped`` (it differs). :func:`certified_signs` proves signs elementwise: a value beyond
its static bound (:func:`exactcap.geometry.float_kernel.static_bound`), or one evaluated
exactly (error-free transformations) on inputs that are exactly the user's numbers.
Everything here is O(1) per decision.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from fractions import Fraction
from typing import Any, Literal

import numpy as np

from exactcap.grasps.policies import UNCERTIFIED

__all__ = ["DecisionRecord", "Status", "certified_signs", "decision_record", "is_exactly"]

Status = Literal["certified", "fragile", "flipped"]


@dataclass(frozen=True, slots=True)
class DecisionRecord:
    """One float decision: what was tested, on which features, and how it stands.

    ``required`` is the sign the tested outcome needs: +1 ``value > 0``, -1 ``value < 0``,
    0 ``value == 0`` (the twin applies its ``eps``). For a turn decision the outcome is
    "concave"; for the orientation decision, "counter-clockwise as the twin ordered it".
    ``status`` compares the twin's outcome with the exact outcome of the same expression on
    the exact input: ``flipped`` if they differ, else ``certified`` if the float sign is
    proven, ``fragile`` if not.
    """

    name: str
    subject: str
    required: int
    float_value: float
    bound: float
    exact_value: Fraction
    status: Status


def is_exactly(double: float, exact: Fraction) -> bool:
    """Whether a double is exactly the given rational (infinities never are)."""
    return math.isfinite(double) and Fraction(double) == exact


def certified_signs(values: Any, bounds: Any, exact_eval: Any, inputs_exact: Any) -> Any:
    """The sign each decision provably has, or ``UNCERTIFIED`` (elementwise int array)."""
    with np.errstate(invalid="ignore"):
        signs = np.sign(values)
        beyond = np.abs(values) > bounds
    proven = (exact_eval & inputs_exact) | beyond
    return np.where(proven & np.isfinite(values), signs, UNCERTIFIED).astype(np.int8)


def _exact_outcome(value_exact: Fraction, required: int) -> bool:
    if required > 0:
        return value_exact > 0
    if required < 0:
        return value_exact < 0
    return value_exact == 0


def _float_outcome(value_float: float, required: int, eps: float) -> bool:
    if required > 0:
        return value_float > eps
    if required < 0:
        return value_float < -eps
    return abs(value_float) <= eps


def decision_record(
    name: str,
    subject: str,
    required: int,
    float_value: float,
    bound: float,
    exact_value: Fraction,
    certified_sign: int,
    eps: float,
) -> DecisionRecord:
    """The record of one decision, its status judged from both outcomes and the proof."""
    if _float_outcome(float_value, required, eps) != _exact_outcome(exact_value, required):
        status: Status = "flipped"
    else:
        status = "certified" if certified_sign != UNCERTIFIED else "fragile"
    return DecisionRecord(name, subject, required, float_value, bound, exact_value, status)
