"""The cage certificate's proof module holds, and fails when its claim is altered."""

from __future__ import annotations

import pytest

from proofs import MODULES, cage_certificate
from proofs.support import ProofFailure, dot


def test_cage_proof_holds_and_runs_with_the_others() -> None:
    steps = cage_certificate.verify()
    assert [step[:2] for step in steps] == ["1.", "2.", "3."]
    assert cage_certificate in MODULES


def test_cage_proof_fails_with_a_wrong_gram_determinant() -> None:
    with pytest.raises(ProofFailure, match=r"1\. Lagrange identity"):
        cage_certificate.verify(gram=lambda u, v: dot(u, v) ** 2)
