"""The ``exactcap`` command-line tool: one module per subcommand, one place for exit codes.

``exactcap analyse POLYGON.json [--json]`` prints every equilibrium grasp of the polygon
with the capturing intervals of the immobilizing squeezing ones. ``exactcap check
POLYGON.json`` compares the float twin with the exact core (:mod:`exactcap.robustness.checker`);
``exactcap fuzz MODULE:FUNCTION`` fuzzes a user's float function (:mod:`exactcap.fuzz`).
``exactcap plot POLYGON.json -o FIG.png`` draws the best grasps (:mod:`exactcap.plotting`).
Exit status: 0 on success (for ``check``: every float decision certified; for ``fuzz``:
no disagreement found), 1 when ``check`` finds a fragile or wrong float decision or
``fuzz`` a disagreement, 2 on bad input or usage (one line on stderr, no traceback), 3 on
an internal error (a bug; set ``EXACTCAP_DEBUG=1`` for the traceback).
"""

from __future__ import annotations

import os
import sys
from collections.abc import Sequence

from exactcap._version import __version__
from exactcap.cli import analyse, batch, certify, check, fuzz, plot, verify
from exactcap.cli.common import EXIT_BAD_INPUT, EXIT_INTERNAL, EXIT_OK, Parser
from exactcap.errors import InputError

__all__ = ["main"]

#: The subcommands, in the order ``exactcap --help`` lists them.
COMMANDS = (analyse, check, fuzz, certify, verify, plot, batch)


def _parser() -> Parser:
    parser = Parser(
        prog="exactcap",
        description="Exact two-finger grasps and capturing intervals of simple polygons.",
    )
    parser.add_argument("--version", action="version", version=f"exactcap {__version__}")
    commands = parser.add_subparsers(dest="command", required=True, parser_class=Parser)
    for command in COMMANDS:
        command.add_parser(commands).set_defaults(run=command.run)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    """Run the command line; returns the exit status."""
    arguments = _parser().parse_args(argv)
    try:
        status: int = arguments.run(arguments)
        return status
    except InputError as error:
        print(f"exactcap: error: {error}", file=sys.stderr)
        return EXIT_BAD_INPUT
    except BrokenPipeError:
        return EXIT_OK
    except Exception as error:  # a bug: report it in one line unless debugging
        if os.environ.get("EXACTCAP_DEBUG"):
            raise
        print(
            f"exactcap: internal error: {type(error).__name__}: {error} "
            "(a bug; rerun with EXACTCAP_DEBUG=1 for details)",
            file=sys.stderr,
        )
        return EXIT_INTERNAL
