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

# No command does linear algebra worth threads, and starting OpenBLAS's thread pool costs
# every command about 60 ms of CPU when numpy loads (benchmarks/bench_cli.py measures the
# commands). A user's own setting is kept; this must run before numpy is first imported.
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

from exactcap._version import __version__
from exactcap.cli import analyse, batch, certify, check, fuzz, plot, verify
from exactcap.cli.common import EXIT_BAD_INPUT, EXIT_INTERNAL, EXIT_INTERRUPTED, EXIT_OK, Parser
from exactcap.errors import InputError
from exactcap.progress import TerminalBar, showing
from exactcap.reports.formatting import printable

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
    """Run the command line; returns the exit status.

    The one place where an exception becomes an exit status and one line on stderr: bad
    input or an unwritable output (:class:`~exactcap.errors.InputError`, any
    :class:`OSError` on a file) exit 2, an interrupt 130, a closed pipe 0; anything else
    is a bug, exit 3 (``EXACTCAP_DEBUG=1`` shows the traceback).
    """
    try:
        arguments = _parser().parse_args(argv)
    except SystemExit as stop:  # --help, --version, or a usage error already printed
        return stop.code if isinstance(stop.code, int) else EXIT_BAD_INPUT
    try:
        with showing(_progress_display(arguments)):
            status: int = arguments.run(arguments)
        return status
    except InputError as error:
        return _fail(EXIT_BAD_INPUT, f"exactcap: error: {error}")
    except BrokenPipeError:
        return EXIT_OK
    except OSError as error:  # a file the command reads or writes: the environment's doing
        where = f"{error.filename}: " if error.filename is not None else ""
        return _fail(EXIT_BAD_INPUT, f"exactcap: error: {where}{error.strerror or error}")
    except KeyboardInterrupt:
        return _fail(EXIT_INTERRUPTED, "exactcap: interrupted")
    except MemoryError:
        return _fail(EXIT_BAD_INPUT, "exactcap: error: out of memory (the input is too large)")
    except Exception as error:  # a bug: report it in one line unless debugging
        if os.environ.get("EXACTCAP_DEBUG"):
            raise
        return _fail(
            EXIT_INTERNAL,
            f"exactcap: internal error: {type(error).__name__}: {error} "
            "(a bug; rerun with EXACTCAP_DEBUG=1 for details)",
        )


def _progress_display(arguments: object) -> TerminalBar | None:
    """Progress bars on stderr when it is a terminal, unless ``--quiet`` (``batch`` shows
    its own bar of polygons)."""
    if getattr(arguments, "quiet", False) or getattr(arguments, "command", None) == "batch":
        return None
    return TerminalBar(sys.stderr) if sys.stderr.isatty() else None


def _fail(status: int, message: str) -> int:
    """Print ``message`` as one safe line on stderr; return ``status``."""
    print(" ".join(printable(message).split()), file=sys.stderr)
    return status
