"""The two JSON layouts of a grasp that the table writer fills: indented and compact.

:data:`INDENTED` is the layout of ``json.dumps(document, indent=2)`` for a grasp in the
``"grasps"`` list, :data:`COMPACT` that of ``separators=(",", ":")``. The per-ring pieces
(``vertex``, ``edge``, ``point``, ``head``, and where ``D*`` is attained: ``ray_from``,
``ray_through``, ``line``) are ``%`` templates, filled once per ring vertex or edge;
the per-row parts are functions built on f-strings, which CPython lays out two to three
times faster than ``%`` (a measured 0.43 us against 1.05 us for a grasp's first part), for
the millions of rows of a large analysis. A grasp with an interval is one f-string too:
laid out as its first part, its interval and their sum it took 1.7-1.8 us, as one 0.9-1.3
us. The tests compare both layouts with ``json.dumps`` of the grasp documents byte for
byte.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

__all__ = ["COMPACT", "INDENTED", "JsonLayout"]


@dataclass(frozen=True, slots=True)
class JsonLayout:
    """One JSON layout of a grasp: per-ring ``%`` templates and per-row functions."""

    vertex: str  # a vertex feature: %d its user index
    edge: str  # an edge feature: %d its user index
    point: str  # an exact point: %s x, %s y
    foot: Callable[[str, str], str]  # (x, y): ``point`` laid out per row, for feet on edges
    head: str  # %d type, %s kind, %s immobilizing, up to the first feature
    #: (head, first feature, second feature, first finger, second finger, distance_squared,
    #: distance): a whole grasp without interval
    whole_pair: Callable[[str, str, str, str, str, str, str], str]
    #: the same arguments, then (hi2, hi, width, endpoint, where, where_end, nearest): a
    #: whole grasp with its interval (``lo_squared`` is ``distance_squared``, ``lo`` is
    #: ``distance``); ``where + where_end`` says where ``D*`` is attained: ``ray_from``
    #: and ``ray_through`` filled, or ``line`` filled and ``""``
    whole_interval: Callable[
        [str, str, str, str, str, str, str, str, str, str, int, str, str, str], str
    ]
    ray_from: str  # where D* is attained, a ray: %d its first vertex, up to the second
    ray_through: str  # the rest of the ray: %d its second vertex
    line: str  # where D* is attained, a line: %d its edge


def _indented_foot(x: str, y: str) -> str:
    return f'        [\n          "{x}",\n          "{y}"\n        ]'


def _indented_whole_pair(
    head: str, first: str, second: str, p: str, q: str, squared: str, distance: str
) -> str:
    return (
        f'{head}{first},\n{second}\n      ],\n      "fingers": [\n{p},\n{q}\n      ],\n'
        f'      "distance_squared": "{squared}",\n      "distance": {distance}\n    }}'
    )


def _indented_whole_interval(
    head: str,
    first: str,
    second: str,
    p: str,
    q: str,
    squared: str,
    distance: str,
    hi2: str,
    hi: str,
    width: str,
    endpoint: int,
    where: str,
    where_end: str,
    nearest: str,
) -> str:
    return (
        f'{head}{first},\n{second}\n      ],\n      "fingers": [\n{p},\n{q}\n      ],\n'
        f'      "distance_squared": "{squared}",\n      "distance": {distance},\n'
        f'      "interval": {{\n        "lo_squared": "{squared}",\n'
        f'        "hi_squared": "{hi2}",\n        "lo": {distance},\n        "hi": {hi},\n'
        f'        "width": {width},\n        "attained": {{\n          "endpoint": {{\n'
        f'            "vertex": {endpoint}\n          }},\n{where}{where_end}'
        f'          "nearest": "{nearest}"\n        }}\n      }}\n    }}'
    )


def _compact_foot(x: str, y: str) -> str:
    return f'["{x}","{y}"]'


def _compact_whole_pair(
    head: str, first: str, second: str, p: str, q: str, squared: str, distance: str
) -> str:
    return (
        f'{head}{first},{second}],"fingers":[{p},{q}],"distance_squared":"{squared}",'
        f'"distance":{distance}}}'
    )


def _compact_whole_interval(
    head: str,
    first: str,
    second: str,
    p: str,
    q: str,
    squared: str,
    distance: str,
    hi2: str,
    hi: str,
    width: str,
    endpoint: int,
    where: str,
    where_end: str,
    nearest: str,
) -> str:
    return (
        f'{head}{first},{second}],"fingers":[{p},{q}],"distance_squared":"{squared}",'
        f'"distance":{distance},"interval":{{"lo_squared":"{squared}","hi_squared":"{hi2}",'
        f'"lo":{distance},"hi":{hi},"width":{width},"attained":{{"endpoint":{{"vertex":'
        f'{endpoint}}},{where}{where_end}"nearest":"{nearest}"}}}}}}'
    )


INDENTED = JsonLayout(
    vertex='        {\n          "vertex": %d\n        }',
    edge='        {\n          "edge": %d\n        }',
    point='        [\n          "%s",\n          "%s"\n        ]',
    foot=_indented_foot,
    head='    {\n      "type": %d,\n      "kind": "%s",\n      "immobilizing": %s,\n'
    '      "features": [\n',
    whole_pair=_indented_whole_pair,
    whole_interval=_indented_whole_interval,
    ray_from='          "ray": {\n            "from": {\n              "vertex": %d\n'
    '            },\n            "through": {\n              "vertex": ',
    ray_through="%d\n            }\n          },\n",
    line='          "line": {\n            "edge": %d\n          },\n',
)
COMPACT = JsonLayout(
    vertex='{"vertex":%d}',
    edge='{"edge":%d}',
    point='["%s","%s"]',
    foot=_compact_foot,
    head='{"type":%d,"kind":"%s","immobilizing":%s,"features":[',
    whole_pair=_compact_whole_pair,
    whole_interval=_compact_whole_interval,
    ray_from='"ray":{"from":{"vertex":%d},"through":{"vertex":',
    ray_through="%d}},",
    line='"line":{"edge":%d},',
)
