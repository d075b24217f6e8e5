"""Layer 4, float code next to exact code: the float twins, the checkers, fuzzing.

- :mod:`~exactcap.robustness.float_twin`: the point-finger algorithm in float64.
- :mod:`~exactcap.robustness.checker`: the twin against the exact core, every decision
  judged (:mod:`~exactcap.robustness.twin_ring`, :mod:`~exactcap.robustness.decision_records`,
  :mod:`~exactcap.robustness.verdicts`, :mod:`~exactcap.robustness.census`,
  :mod:`~exactcap.robustness.inversions`).
- :mod:`~exactcap.robustness.disc_checker`: the disc-finger twin against the exact analysis.
- :mod:`~exactcap.robustness.strategies` and :mod:`~exactcap.robustness.fuzz`: hypothesis
  strategies and the harness for users' own float code (public as :mod:`exactcap.strategies`
  and :mod:`exactcap.fuzz`).
"""
