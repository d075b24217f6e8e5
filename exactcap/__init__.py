"""exactcap: exact two-finger squeezing grasps and capturing intervals of simple polygons.

An implementation of Sudsang et al., "Capturing a Concave Polygon with Two Disc-Shaped
Fingers", for point fingers in exact rational arithmetic, and for disc fingers of any
rational radius in exact square-root arithmetic::

    >>> from exactcap import Polygon, analyse, analyse_disc, global_results
    >>> notched = Polygon([(0, 0), (4, 0), (5, 1), (6, 0), (10, 0),
    ...                    (10, 6), (6, 6), (5, 5), (4, 6), (0, 6)])
    >>> best = analyse(notched).ranked[0]
    >>> best.type, [f.index for f in best.features]
    (<GraspType.CONCAVE_CONCAVE: 1>, [2, 7])
    >>> str(best.interval.lo_squared), str(best.interval.hi_squared)
    ('16', '26')
    >>> discs = analyse_disc(notched, "1/10")
    >>> str(discs.grasps[0].interval.lo)
    '4 + sqrt(2)/5'

The package is layered; every import points down (a test reads them all)::

    8  interfaces     cli/ (one module per subcommand)
    7  services       batch, interop, glyphs
    6  output         reports/ (text and JSON, one module per subject), plotting/
    5  certificates/  certify (point and whole-polygon claims); verify is stdlib-only
    4  on top         cages/ (whole-polygon openings)   robustness/ (float twins,
                      checkers, fuzzing)
    3  subjects       grasps/ (point fingers)   discs/ (disc fingers)   inputs/ (files)
    2  geometry/      polygon model, predicates, constructions, float kernel
    1  arithmetic/    rationals, integer frame, radicals, surds, bounded floats;   files,
                      progress
    0  errors, _version

Packages on one level do not import each other. This module, and the public paths
:mod:`exactcap.analysis`, :mod:`exactcap.fuzz`, :mod:`exactcap.strategies` and
:mod:`exactcap.verify`, are thin re-exports that nothing inside exactcap imports. Names are
imported when first used, so ``import exactcap`` costs what the names you use cost (a plain
point-finger analysis loads neither the disc-finger nor the whole-polygon code). The whole
polygon (capture, convergence and release openings)::

    >>> str(global_results(analyse(notched)).squeezing[0].capture.squared)
    '36'
"""

from __future__ import annotations

import importlib
from typing import TYPE_CHECKING, Any

from exactcap._version import __version__

if TYPE_CHECKING:
    from exactcap.arithmetic.rationals import from_float, to_rational
    from exactcap.arithmetic.surds import SqrtTower, Surd
    from exactcap.cages.analysis import GlobalResults, global_results
    from exactcap.discs.grasps import DiscAnalysis, analyse_disc
    from exactcap.discs.grown import GrownBoundary, grow
    from exactcap.errors import (
        ExactcapError,
        InputError,
        InvariantError,
        NumberError,
        OutputError,
        PolygonError,
    )
    from exactcap.geometry.polygon import Orientation, Polygon
    from exactcap.grasps.analysis import Analysis, analyse
    from exactcap.grasps.equilibrium import GraspKind
    from exactcap.grasps.intervals import CapturingInterval, DStarWitness
    from exactcap.grasps.model import EdgeFeature, Grasp, GraspType, VertexFeature
    from exactcap.grasps.reference import find_grasps

#: Where each public name lives: imported on first use (PEP 562).
_HOMES = {
    "from_float": "exactcap.arithmetic.rationals",
    "to_rational": "exactcap.arithmetic.rationals",
    "SqrtTower": "exactcap.arithmetic.surds",
    "Surd": "exactcap.arithmetic.surds",
    "GlobalResults": "exactcap.cages.analysis",
    "global_results": "exactcap.cages.analysis",
    "DiscAnalysis": "exactcap.discs.grasps",
    "analyse_disc": "exactcap.discs.grasps",
    "GrownBoundary": "exactcap.discs.grown",
    "grow": "exactcap.discs.grown",
    "ExactcapError": "exactcap.errors",
    "InputError": "exactcap.errors",
    "InvariantError": "exactcap.errors",
    "NumberError": "exactcap.errors",
    "OutputError": "exactcap.errors",
    "PolygonError": "exactcap.errors",
    "Orientation": "exactcap.geometry.polygon",
    "Polygon": "exactcap.geometry.polygon",
    "Analysis": "exactcap.grasps.analysis",
    "analyse": "exactcap.grasps.analysis",
    "GraspKind": "exactcap.grasps.equilibrium",
    "CapturingInterval": "exactcap.grasps.intervals",
    "DStarWitness": "exactcap.grasps.intervals",
    "EdgeFeature": "exactcap.grasps.model",
    "Grasp": "exactcap.grasps.model",
    "GraspType": "exactcap.grasps.model",
    "VertexFeature": "exactcap.grasps.model",
    "find_grasps": "exactcap.grasps.reference",
}

__all__ = [
    "Analysis",
    "CapturingInterval",
    "DStarWitness",
    "DiscAnalysis",
    "EdgeFeature",
    "ExactcapError",
    "GlobalResults",
    "Grasp",
    "GraspKind",
    "GraspType",
    "GrownBoundary",
    "InputError",
    "InvariantError",
    "NumberError",
    "Orientation",
    "OutputError",
    "Polygon",
    "PolygonError",
    "SqrtTower",
    "Surd",
    "VertexFeature",
    "__version__",
    "analyse",
    "analyse_disc",
    "find_grasps",
    "from_float",
    "global_results",
    "grow",
    "to_rational",
]


def __getattr__(name: str) -> Any:
    home = _HOMES.get(name)
    if home is None:
        raise AttributeError(f"module 'exactcap' has no attribute {name!r}")
    value = getattr(importlib.import_module(home), name)
    globals()[name] = value
    return value


def __dir__() -> list[str]:
    return sorted(set(globals()) | set(__all__))
