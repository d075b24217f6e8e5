"""Layer 4, float code next to exact code: the float twins, the checkers, fuzzing.

- :mod:`~exactcap.robustness.float_twin`: the point-finger algorithm in float64.
- :mod:`~exactcap.robustness.checker`: the twin against the exact core, every decision
  judged (:mod:`~exactcap.robustness.twin_ring`, :mod:`~exactcap.robustness.decision_records`,
  :mod:`~exactcap.robustness.verdicts`, :mod:`~exactcap.robustness.census`,
  :mod:`~exactcap.robustness.inversions`).
- :mod:`~exactcap.robustness.disc_checker`: the disc-finger twin against the exact analysis.
- :mod:`~exactcap.robustness.strategies` (over :mod:`~exactcap.robustness.random_polygons`,
  :mod:`~exactcap.robustness.degenerate_polygons` and
  :mod:`~exactcap.robustness.strategy_tools`) and :mod:`~exactcap.robustness.fuzz`: hypothesis
  strategies and the harness for users' own float code (public as :mod:`exactcap.strategies`
  and :mod:`exactcap.fuzz`). The harness: :mod:`~exactcap.robustness.fuzz_format` (what a
  function returns), :mod:`~exactcap.robustness.fuzz_compare` (one polygon),
  :mod:`~exactcap.robustness.fuzz_point` and :mod:`~exactcap.robustness.fuzz_discs` (the
  exact side and its verdicts), :mod:`~exactcap.robustness.fuzz_evidence` (a disagreement),
  :mod:`~exactcap.robustness.fuzz_report` (what a run found) and
  :mod:`~exactcap.robustness.fuzz_search` (the hypothesis search).
"""
