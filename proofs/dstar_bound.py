"""``D* > |mn|`` for every immobilizing squeezing grasp (type 1 and type 2).

Notation as in ``proofs/lemma1.py``: ``w = n - m`` (type 1) or ``w = p - m`` (type 2, ``p`` the
foot on edge ``j``). By Lemma 1 each ray of ``M'`` lies in the closed half-plane
``H_m = {y : (y - m) . w <= 0}`` and meets ``K_m`` only at ``m``.

Type 1, endpoint ``n_i`` of ``N`` against a point ``y`` of ``M'``. Identity:
``(n_i - y) . w = |w|^2 + (n_i - n) . w - (y - m) . w``. Lemma 1 at ``n`` gives
``(n_i - n) . w > 0`` and ``y`` in ``H_m`` gives ``-(y - m) . w >= 0``; so
``(n_i - y) . w > |w|^2`` and by Cauchy-Schwarz ``|n_i - y| |w| >= (n_i - y) . w > |w|^2``:
``|n_i - y| > |w| = |mn|``. Symmetrically for ``m_i`` against ``N'``.

Type 2, endpoint ``a`` of edge ``j`` against ``y`` in ``M'``: ``a`` lies on ``K_n``, the line of
edge ``j`` (``(a - m) . w = |w|^2``, an identity once ``p`` is the foot), so
``(a - y) . w = |w|^2 - (y - m) . w >= |w|^2``. Equality throughout would need ``y`` on ``K_m``,
i.e. ``y = m``, and ``a - m`` parallel to ``w``, i.e. ``a = p``: impossible, the foot is strictly
inside the edge. Neighbour ``m_i`` against the line of edge ``j``: its distance to that line is
``(|w|^2 - (m_i - m) . w) / |w|`` (identity) and ``(m_i - m) . w < 0``, so it exceeds ``|w|``.

Every term of the IV-B minimum exceeds ``|mn|``, hence ``D* > |mn|``. The identities and
the sign steps are checked below with sympy.
"""

from __future__ import annotations

from collections.abc import Callable

import sympy

from proofs.support import (
    Vec,
    cross,
    dot,
    require_identity,
    require_sign,
    sub,
    vector,
)

#: The claimed expansion of (n_i - y).w; tests alter it to see the proof fail.
Expansion = Callable[[Vec, Vec, Vec, Vec, Vec], sympy.Expr]


def _expansion(n_i: Vec, y: Vec, m: Vec, n: Vec, w: Vec) -> sympy.Expr:
    return dot(w, w) + dot(sub(n_i, n), w) - dot(sub(y, m), w)


def verify(expansion: Expansion = _expansion) -> list[str]:
    """Check the identities and sign steps of both cases; returns the steps checked."""
    m, w, n_i, y = vector("m"), vector("w"), vector("ni"), vector("y")
    n: Vec = (m[0] + w[0], m[1] + w[1])
    require_identity(dot(sub(n_i, y), w), expansion(n_i, y, m, n, w), "(n_i - y).w expansion")
    beyond = sympy.Symbol("beyond", positive=True)  # (n_i - n).w > 0 by Lemma 1 at n
    behind = sympy.Symbol("behind", nonnegative=True)  # -(y - m).w >= 0, y in H_m
    require_sign(beyond + behind, positive=True, step="(n_i - y).w - |w|^2 > 0")
    # Type 2: with p the foot of m on the line through a along d, w = p - m.
    a, d = vector("a"), vector("d")
    t = dot(sub(m, a), d) / dot(d, d)
    p: Vec = (a[0] + t * d[0], a[1] + t * d[1])
    w2 = sub(p, m)
    require_identity(dot(sub(a, m), w2), dot(w2, w2), "edge end a lies on K_n")
    m_i = vector("mi")
    # Squared distance of m_i to the line of edge j against the claimed signed distance
    # (|w|^2 - (m_i - m).w) / |w|, squared so that no square root appears.
    distance2 = cross(d, sub(m_i, a)) ** 2 / dot(d, d)
    claim2 = (dot(w2, w2) - dot(sub(m_i, m), w2)) ** 2 / dot(w2, w2)
    require_identity(distance2, claim2, "squared distance of m_i to line j")
    ahead = sympy.Symbol("ahead", positive=True)  # -(m_i - m).w > 0 by Lemma 1
    require_sign(ahead, positive=True, step="dist(m_i, line j) - |w| > 0")
    return [
        "type 1: (n_i - y).w > |w|^2, so |n_i - y| > |mn|",
        "type 2: edge ends on K_n; neighbours farther than |mp| from the line",
    ]
