"""Machine-checked (sympy) derivations of the facts exactcap's code relies on.

Each module states its claims in its docstring and exposes ``verify(...)``, which checks
every step and raises :class:`proofs.support.ProofFailure` naming the step that fails.
The claimed right-hand sides are parameters with the true values as defaults, so the
tests can pass altered claims and see the proof fail (``tests/test_proofs.py``).
Run all of them with ``python -m proofs``.
"""

from __future__ import annotations

from proofs import (
    cage_certificate,
    capture_pieces,
    cone,
    convex_convex,
    convex_escape,
    disc_bracket,
    disc_convergence,
    disc_release,
    dstar_bound,
    endpoints,
    grown_boundary,
    lemma1,
    release_certificate,
    rounding_test,
    type2_reduction,
)

#: Every proof module, in the order ``python -m proofs`` runs them.
MODULES = (
    cone,
    lemma1,
    type2_reduction,
    dstar_bound,
    endpoints,
    convex_escape,
    convex_convex,
    grown_boundary,
    capture_pieces,
    cage_certificate,
    release_certificate,
    disc_bracket,
    disc_release,
    disc_convergence,
    rounding_test,
)
