"""``exactcap plot``: the polygon with its grasps and capturing intervals (PNG, SVG, PDF)."""

from __future__ import annotations

import argparse
import os
import sys

from exactcap.cli.common import EXIT_OK, Commands, radius_option, type_list
from exactcap.errors import InputError
from exactcap.grasps.analysis import analyse
from exactcap.inputs.polygon_files import load_polygon

__all__ = ["add_parser", "run"]


def add_parser(commands: Commands) -> argparse.ArgumentParser:
    """Add ``exactcap plot`` and its options to the subcommands."""
    plot_parser = commands.add_parser(
        "plot",
        help="draw the polygon with its grasps and capturing intervals (PNG, SVG or PDF)",
        description=(
            "Draw the polygon with its best grasps as in the paper's Fig. 8: the fingers of "
            "the immobilizing configuration as circles, the largest opening D* as a solid "
            "segment on the grasp axis. Colours are grasp types, or the float checker's "
            "verdicts with --colour-by verdict."
        ),
    )
    plot_parser.add_argument("polygon", help="polygon file")
    plot_parser.add_argument("-o", "--output", required=True, help="figure: .png, .svg or .pdf")
    plot_parser.add_argument(
        "--grasps",
        choices=["ranked", "all"],
        default="ranked",
        help="ranked: immobilizing squeezing grasps, widest interval first (default); "
        "all: every grasp in output order",
    )
    plot_parser.add_argument(
        "--top", type=int, default=3, help="how many grasps to draw (default 3; 0 for all)"
    )
    plot_parser.add_argument("--types", help="only these grasp types, e.g. 1 or 1,2")
    plot_parser.add_argument(
        "--colour-by",
        "--color-by",
        choices=["type", "verdict"],
        default="type",
        help="type (default), or verdict: run the checker and draw every grasp it judged, "
        "coloured certified, fragile or wrong (--grasps, --top and --types do not apply)",
    )
    plot_parser.add_argument("--size", default="800x600", help="WIDTHxHEIGHT pixels (800x600)")
    plot_parser.add_argument("--dpi", type=int, default=100)
    plot_parser.add_argument("--label-vertices", action="store_true", help="number the vertices")
    plot_parser.add_argument(
        "--radius",
        default="0",
        help="finger radius (default 0); r > 0 draws the grown boundary and the finger discs",
    )
    plot_parser.add_argument("--merge-collinear", action="store_true")
    plot_parser.add_argument(
        "--stretching", choices=["immobilizing", "all", "none"], default="immobilizing"
    )
    return plot_parser


def _size(text: str) -> tuple[int, int]:
    """``--size WxH`` in pixels."""
    width, _, height = text.lower().partition("x")
    if not (width.isdigit() and height.isdigit() and int(width) > 0 and int(height) > 0):
        raise InputError(f"--size must be WIDTHxHEIGHT in pixels, such as 800x600, got {text!r}")
    if int(width) > 20000 or int(height) > 20000:
        raise InputError(f"--size {text} is too large (at most 20000 pixels a side)")
    return int(width), int(height)


def run(arguments: argparse.Namespace) -> int:
    """Draw the figure into a temporary file beside the output, then rename it."""
    import tempfile
    from pathlib import Path

    output = Path(arguments.output)
    if output.suffix.lower() not in {".png", ".svg", ".pdf"}:
        raise InputError(f"{output}: the figure must be a .png, .svg or .pdf file")
    size = _size(arguments.size)
    if not 1 <= arguments.dpi <= 2400:
        raise InputError(f"--dpi must be between 1 and 2400, got {arguments.dpi}")
    if arguments.top < 0:
        raise InputError(f"--top must be 0 (every grasp) or more, got {arguments.top}")
    types = None if arguments.types is None else set(type_list(arguments.types))
    try:
        import matplotlib  # noqa: F401  (plotting imports it lazily: check it is there)

        from exactcap.plotting.grasps import plot_analysis, plot_check
    except ImportError as error:
        raise InputError(
            f"exactcap plot needs matplotlib: pip install 'exactcap[plot]' ({error})"
        ) from None
    radius = radius_option(arguments.radius)
    polygon = load_polygon(arguments.polygon, merge_collinear=arguments.merge_collinear)
    if radius > 0:
        if arguments.colour_by == "verdict" or arguments.grasps == "all":
            raise InputError("with --radius, plot draws the immobilizing grasps coloured by type")
        from exactcap.discs.grasps import analyse_disc
        from exactcap.plotting.discs import plot_disc_analysis

        discs = analyse_disc(polygon, radius, include_stretching=arguments.stretching != "none")

        def draw(path: Path) -> None:
            plot_disc_analysis(
                discs,
                path,
                top=arguments.top or None,
                types=types,
                size=size,
                dpi=arguments.dpi,
                label_vertices=arguments.label_vertices,
            )

    elif arguments.colour_by == "verdict":
        from exactcap.robustness.checker import check

        report = check(polygon, include_stretching=arguments.stretching)

        def draw(path: Path) -> None:
            plot_check(report, path, size=size, dpi=arguments.dpi)

    else:
        analysis = analyse(polygon, include_stretching=arguments.stretching)

        def draw(path: Path) -> None:
            plot_analysis(
                analysis,
                path,
                grasps=arguments.grasps,
                top=arguments.top or None,
                types=types,
                size=size,
                dpi=arguments.dpi,
                label_vertices=arguments.label_vertices,
            )

    # draw into a temporary file beside the output, then rename: a failure leaves no half figure
    directory = output.parent if str(output.parent) else Path(".")
    try:
        descriptor, name = tempfile.mkstemp(
            dir=directory, prefix=f".{output.name}.", suffix=output.suffix
        )
    except OSError as error:
        raise InputError(f"{output}: cannot write: {error.strerror or error}") from None
    os.close(descriptor)
    temporary = Path(name)
    try:
        draw(temporary)
        temporary.replace(output)
    except OSError as error:
        raise InputError(f"{output}: cannot write: {error.strerror or error}") from None
    finally:
        temporary.unlink(missing_ok=True)
    print(f"exactcap plot: wrote {output}", file=sys.stderr)
    return EXIT_OK
