"""Public path of the point-finger analysis: :mod:`exactcap.grasps.analysis`.

Kept so that ``from exactcap.analysis import iter_tables`` (and ``Analysis``,
``analyse``) works as documented; the code lives in :mod:`exactcap.grasps.analysis`.
"""

from exactcap.grasps.analysis import Analysis, analyse, iter_tables

__all__ = ["Analysis", "analyse", "iter_tables"]
