"""What every subcommand shares: the parser class, exit statuses and option parsing.

Exit status: 0 on success, 1 for a finding (a fragile float decision, a disagreement, a
claim that fails, an error record), 2 on bad input or usage (one line on stderr, no
traceback), 3 on an internal error (a bug; ``EXACTCAP_DEBUG=1`` shows the traceback).
"""

from __future__ import annotations

import argparse
from fractions import Fraction
from typing import NoReturn, TypeAlias

from exactcap.arithmetic.rationals import parse_rational_text
from exactcap.errors import InputError

__all__ = [
    "EXIT_BAD_INPUT",
    "EXIT_INTERNAL",
    "EXIT_OK",
    "Commands",
    "Parser",
    "radius_option",
    "type_list",
]

EXIT_OK = 0
EXIT_BAD_INPUT = 2
EXIT_INTERNAL = 3

#: The subcommands of the ``exactcap`` parser, as each command module receives them.
Commands: TypeAlias = "argparse._SubParsersAction[argparse.ArgumentParser]"


class Parser(argparse.ArgumentParser):
    """An argument parser whose usage errors are one line and exit with status 2."""

    def error(self, message: str) -> NoReturn:
        self.exit(EXIT_BAD_INPUT, f"{self.prog}: error: {message} (see --help)\n")


def type_list(text: str) -> list[int]:
    """``--types``: a comma-separated list of grasp types 1..6."""
    try:
        types = [int(t) for t in text.split(",")]
    except ValueError:
        types = []
    if not types or not set(types) <= set(range(1, 7)):
        raise InputError(f"--types must be a comma-separated list of 1..6, got {text!r}")
    return types


def radius_option(text: str) -> Fraction:
    """``--radius``: an exact rational >= 0."""
    try:
        radius = parse_rational_text(text)
    except InputError as error:
        raise InputError(f"--radius: {error}") from None
    if radius < 0:
        raise InputError(f"--radius must be >= 0, not {text}")
    return radius
