"""What every subcommand shares: the parser class, exit statuses and option parsing.

Exit status: 0 on success, 1 for a finding (a fragile float decision, a disagreement, a
claim that fails, an error record), 2 on bad input or usage (one line on stderr, no
traceback), 3 on an internal error (a bug; ``EXACTCAP_DEBUG=1`` shows the traceback), 130
when interrupted.
"""

from __future__ import annotations

import argparse
from collections.abc import Callable
from fractions import Fraction
from typing import TYPE_CHECKING, NoReturn, TypeAlias

from exactcap.arithmetic.rationals import parse_rational_text
from exactcap.errors import InputError
from exactcap.inputs.limits import DEFAULT_LIMITS, Limits
from exactcap.reports.formatting import printable

if TYPE_CHECKING:
    from exactcap.grasps.model import StretchingChoice

__all__ = [
    "EXIT_BAD_INPUT",
    "EXIT_INTERNAL",
    "EXIT_INTERRUPTED",
    "EXIT_OK",
    "MAX_VERTICES_CEILING",
    "Commands",
    "Parser",
    "add_max_vertices_option",
    "add_polygon_options",
    "add_radius_option",
    "add_selection_options",
    "add_stretching_option",
    "bounded_int",
    "exact_number",
    "limits_of",
    "seconds",
    "selection_of",
    "type_list",
]

EXIT_OK = 0
EXIT_BAD_INPUT = 2
EXIT_INTERNAL = 3
EXIT_INTERRUPTED = 130

#: The subcommands of the ``exactcap`` parser, as each command module receives them.
Commands: TypeAlias = "argparse._SubParsersAction[argparse.ArgumentParser]"


class Parser(argparse.ArgumentParser):
    """An argument parser whose usage errors are one line and exit with status 2."""

    def error(self, message: str) -> NoReturn:
        self.exit(EXIT_BAD_INPUT, f"{self.prog}: error: {printable(message)} (see --help)\n")


def bounded_int(low: int, high: int) -> Callable[[str], int]:
    """An argparse type: a whole number from ``low`` to ``high``."""

    def parse(text: str) -> int:
        try:
            value = int(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"expected a whole number, got {text!r}") from None
        if not low <= value <= high:
            raise argparse.ArgumentTypeError(f"must be from {low} to {high}, got {value}")
        return value

    parse.__name__ = "whole number"
    return parse


def seconds(text: str) -> float:
    """An argparse type: a time in seconds, from 0.1 to 3600."""
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected seconds, got {text!r}") from None
    if not 0.1 <= value <= 3600:
        raise argparse.ArgumentTypeError(f"must be from 0.1 to 3600 seconds, got {text}")
    return value


def exact_number(option: str) -> Callable[[str], Fraction]:
    """An argparse type: an exact rational >= 0 (``1/10``, ``0.25``, ``1e-3``) within the
    size limit of a coordinate (:meth:`~exactcap.inputs.limits.Limits.check_number`)."""

    def parse(text: str) -> Fraction:
        try:
            value = parse_rational_text(text)
            DEFAULT_LIMITS.check_number(value, option)
        except InputError as error:
            raise argparse.ArgumentTypeError(str(error).removeprefix(f"{option}: ")) from None
        if value < 0:
            raise argparse.ArgumentTypeError(f"must be >= 0, not {text}")
        return value

    parse.__name__ = "exact number"
    return parse


#: The largest ``--max-vertices`` anybody may set: beyond it one polygon's O(n^2) analysis
#: and its output would not fit a machine.
MAX_VERTICES_CEILING = 10_000_000


def add_polygon_options(parser: argparse.ArgumentParser, help: str = "polygon file") -> None:
    """The polygon file and how it is read, the same for every subcommand that reads one."""
    parser.add_argument("polygon", help=help)
    parser.add_argument(
        "--merge-collinear",
        action="store_true",
        help="merge straight (collinear) vertices instead of refusing them",
    )
    add_max_vertices_option(parser)
    add_quiet_option(parser)


def add_quiet_option(parser: argparse.ArgumentParser) -> None:
    parser.add_argument(
        "--quiet",
        action="store_true",
        help="no progress on stderr (shown on a terminal for work longer than a second)",
    )


def add_max_vertices_option(parser: argparse.ArgumentParser) -> None:
    parser.add_argument(
        "--max-vertices",
        type=bounded_int(3, MAX_VERTICES_CEILING),
        default=DEFAULT_LIMITS.max_vertices,
        help=f"refuse polygons with more vertices (default {DEFAULT_LIMITS.max_vertices})",
    )


def add_selection_options(parser: argparse.ArgumentParser) -> None:
    """``--types``, ``--immobilizing`` and ``--top``: which grasps to look for and list,
    the same on every subcommand that lists grasps (``plot`` draws with the same words)."""
    parser.add_argument(
        "--types", help="only these grasp types, e.g. 1,2 (default: all six; searched less)"
    )
    parser.add_argument(
        "--immobilizing",
        action="store_true",
        help="only the immobilizing grasps (squeezing types 1 and 2, stretching type 1)",
    )
    parser.add_argument(
        "--top",
        type=bounded_int(0, 10**9),
        default=0,
        help="list only the first K grasps of the output order (default 0: all)",
    )


def selection_of(
    arguments: argparse.Namespace,
) -> tuple[frozenset[int] | None, StretchingChoice]:
    """The types to search (None: all) and the stretching choice the options select."""
    types = None if arguments.types is None else frozenset(type_list(arguments.types))
    stretching: StretchingChoice = arguments.stretching
    if arguments.immobilizing:
        types = frozenset({1, 2}) if types is None else types & {1, 2}
        if not types:
            raise InputError("--immobilizing keeps types 1 and 2: --types leaves none of them")
        stretching = "none" if stretching == "none" else "immobilizing"
    return types, stretching


def limits_of(arguments: argparse.Namespace) -> Limits:
    """The input limits the options set (``--max-vertices``)."""
    return Limits(max_vertices=arguments.max_vertices)


def add_stretching_option(parser: argparse.ArgumentParser) -> None:
    parser.add_argument(
        "--stretching",
        choices=["immobilizing", "all", "none"],
        default="immobilizing",
        help="which stretching grasps to report (default: the immobilizing type 1)",
    )


def add_radius_option(parser: argparse.ArgumentParser, help: str) -> None:
    parser.add_argument("--radius", type=exact_number("--radius"), default=Fraction(0), help=help)


def type_list(text: str) -> list[int]:
    """``--types``: a comma-separated list of grasp types 1..6."""
    try:
        types = [int(t) for t in text.split(",")]
    except ValueError:
        types = []
    if not types or not set(types) <= set(range(1, 7)):
        raise InputError(f"--types must be a comma-separated list of 1..6, got {text!r}")
    return types
