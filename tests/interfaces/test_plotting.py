"""Pictures: ``exactcap plot`` writes valid images of the requested size showing the grasp.

"Showing the grasp" is checked on the pixels: at the exact finger positions of the best
grasp the image carries the type's colour (the finger circles), and along the grasp axis
at the ends of the ``D*`` segment too, while a point of the polygon far from any grasp is
the fill grey. The pixel positions come from matplotlib's own data-to-display transform.
"""

from __future__ import annotations

import io
import xml.etree.ElementTree as ET
from pathlib import Path

import matplotlib

matplotlib.use("Agg")  # headless: the figure drawn for display below goes nowhere

import matplotlib.pyplot as plt
import pytest
from PIL import Image as PIL_Image

from exactcap import Polygon, analyse
from exactcap.arithmetic.radicals import nearest_float, nearest_float_sqrt
from exactcap.cli import main
from exactcap.grasps.model import GraspType
from exactcap.inputs.polygon_files import load_polygon
from exactcap.plotting import TYPE_COLOURS, GraspDrawing, gallery, plot_analysis, plot_check
from exactcap.robustness.checker import check
from tests.helpers import NOTCHED_RECTANGLE, ROOT

EXAMPLES = ROOT / "examples"


def rgb(hex_colour: str) -> tuple[int, int, int]:
    return tuple(int(hex_colour[i : i + 2], 16) for i in (1, 3, 5))  # type: ignore[return-value]


def close(a: tuple[int, ...], b: tuple[int, ...], tolerance: int = 60) -> bool:
    return all(abs(x - y) <= tolerance for x, y in zip(a[:3], b[:3], strict=True))


def rendered(figure: object, dpi: int = 100) -> object:
    """The figure as an RGB image, drawn as it would be written to a PNG file."""
    figure.canvas.draw()  # type: ignore[attr-defined]
    buffer = io.BytesIO()
    figure.savefig(buffer, format="png", dpi=dpi)  # type: ignore[attr-defined]
    buffer.seek(0)
    return PIL_Image.open(buffer).convert("RGB")


def pixel_near(image: object, x: float, y: float, colour: tuple[int, int, int]) -> bool:
    """Whether some pixel within 2 of display point (x, y) has ``colour`` (antialiasing)."""
    width, height = image.size  # type: ignore[attr-defined]
    row = height - y  # display y grows upwards, image rows downwards
    return any(
        close(image.getpixel((int(x) + dx, int(row) + dy)), colour)  # type: ignore[attr-defined]
        for dx in range(-2, 3)
        for dy in range(-2, 3)
        if 0 <= int(x) + dx < width and 0 <= int(row) + dy < height
    )


def test_cli_plot_notched_rectangle_png(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    figure_path = tmp_path / "grasp.png"
    code = main(
        [
            "plot",
            str(EXAMPLES / "notched-rectangle.json"),
            "-o",
            str(figure_path),
            "--size",
            "640x480",
        ]
    )
    assert code == 0
    assert "wrote" in capsys.readouterr().err
    with PIL_Image.open(figure_path) as image:
        image.verify()
    with PIL_Image.open(figure_path) as image:
        assert image.format == "PNG"
        assert image.size == (640, 480)
    assert not [p for p in tmp_path.iterdir() if p.name.startswith(".")]  # no temporary left


def test_the_picture_shows_both_fingers_and_the_interval(tmp_path: Path) -> None:
    analysis = analyse(load_polygon(EXAMPLES / "notched-rectangle.json"))
    best = analysis.ranked[0]
    assert best.type is GraspType.CONCAVE_CONCAVE
    figure = plot_analysis(analysis, None, top=1, size=(800, 600), dpi=100)
    ax = figure.axes[0]
    image = rendered(figure)
    assert image.size == (800, 600)
    red = rgb(TYPE_COLOURS[GraspType.CONCAVE_CONCAVE])
    assert best.fingers is not None
    for finger in best.fingers:  # the circles are centred on the fingers: look on the circle
        x, y = ax.transData.transform((nearest_float(finger[0]), nearest_float(finger[1])))
        radius_px = ax.transData.transform((0.2, 0))[0] - ax.transData.transform((0, 0))[0]
        assert pixel_near(image, x + radius_px, y, red)
    opening = GraspDrawing.of_grasp(best).opening_segment()
    assert opening is not None
    for end in opening:  # just inside each end of the D* segment
        centre = (
            nearest_float(best.fingers[0][0]),
            sum(nearest_float(f[1]) for f in best.fingers) / 2,
        )
        inside = (end[0], end[1] + (centre[1] - end[1]) * 0.02)
        x, y = ax.transData.transform(inside)
        assert pixel_near(image, x, y, red)
    # the D* segment is longer than the fingers' distance: fingers at y=1 and y=5 (D = 4)
    half = nearest_float_sqrt(best.interval.hi_squared) / 2  # type: ignore[union-attr]
    assert half > 2.0
    x, y = ax.transData.transform((2.0, 3.0))  # inside the polygon, away from the grasp
    assert close(image.getpixel((int(x), int(600 - y))), rgb("#eeeeee"), tolerance=8)
    plt.close(figure)


@pytest.mark.parametrize("suffix", [".svg", ".pdf"])
def test_cli_plot_vector_formats(tmp_path: Path, suffix: str) -> None:
    figure_path = tmp_path / f"grasp{suffix}"
    assert main(["plot", str(EXAMPLES / "notched-rectangle.json"), "-o", str(figure_path)]) == 0
    data = figure_path.read_bytes()
    if suffix == ".svg":
        root = ET.fromstring(data)
        assert root.attrib["width"] == "576pt" and root.attrib["height"] == "432pt"  # 8x6 in
    else:
        assert data.startswith(b"%PDF-")
        assert b"/MediaBox [ 0 0 576 432 ]" in data


def test_plots_are_deterministic(tmp_path: Path) -> None:
    for suffix in (".png", ".svg", ".pdf"):
        first, second = tmp_path / f"a{suffix}", tmp_path / f"b{suffix}"
        for path in (first, second):
            assert main(["plot", str(EXAMPLES / "t-shape.json"), "-o", str(path)]) == 0
        assert first.read_bytes() == second.read_bytes(), suffix


def test_cli_plot_options(tmp_path: Path) -> None:
    out = tmp_path / "all.png"
    arguments = ["plot", str(EXAMPLES / "t-shape.json"), "-o", str(out), "--grasps", "all"]
    assert main([*arguments, "--top", "0", "--types", "3,6", "--stretching", "all"]) == 0
    assert main([*arguments, "--colour-by", "verdict", "--size", "300x200", "--dpi", "50"]) == 0
    with PIL_Image.open(out) as image:
        assert image.size == (300, 200)


@pytest.mark.parametrize(
    ("extra", "message"),
    [
        (["-o", "figure.gif"], ".png, .svg or .pdf"),
        (["-o", "f.png", "--size", "800"], "WIDTHxHEIGHT"),
        (["-o", "f.png", "--size", "0x10"], "WIDTHxHEIGHT"),
        (["-o", "f.png", "--dpi", "0"], "--dpi"),
        (["-o", "f.png", "--top", "-1"], "--top"),
        (["-o", "f.png", "--types", "1,9"], "--types"),
        (["-o", "no/such/folder/f.png"], "cannot write"),
    ],
)
def test_cli_plot_bad_options_are_one_line_errors(
    tmp_path: Path,
    capsys: pytest.CaptureFixture[str],
    monkeypatch: pytest.MonkeyPatch,
    extra: list[str],
    message: str,
) -> None:
    monkeypatch.chdir(tmp_path)
    code = main(["plot", str(EXAMPLES / "notched-rectangle.json"), *extra])
    err = capsys.readouterr().err
    assert code == 2
    assert message in err and err.count("\n") == 1
    assert list(tmp_path.iterdir()) == []  # nothing written


def test_cli_plot_bad_polygon(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    bad = tmp_path / "bow.json"
    bad.write_text('{"vertices": [[0,0],[2,2],[2,0],[0,2]]}')
    assert main(["plot", str(bad), "-o", str(tmp_path / "f.png")]) == 2
    assert "cross" in capsys.readouterr().err
    assert not (tmp_path / "f.png").exists()


def test_plot_check_and_gallery(tmp_path: Path) -> None:
    report = check(load_polygon(EXAMPLES / "t-shape.json"))
    plot_check(report, tmp_path / "check.png", size=(400, 300))
    polygons = [
        Polygon(NOTCHED_RECTANGLE, name="notched"),
        load_polygon(EXAMPLES / "lambda-notch.json"),
    ]
    gallery(
        [analyse(p) for p in polygons],
        tmp_path / "gallery.png",
        columns=2,
        size_per_panel=(200, 150),
    )
    for name, size in (("check.png", (400, 300)), ("gallery.png", (400, 150))):
        with PIL_Image.open(tmp_path / name) as image:
            assert image.size == size


def test_plot_rejects_nonsense_sizes() -> None:
    analysis = analyse(Polygon(NOTCHED_RECTANGLE))
    with pytest.raises(ValueError, match="positive"):
        plot_analysis(analysis, None, size=(0, 100))
    with pytest.raises(ValueError, match="columns"):
        gallery([analysis], None, columns=0)


def test_disc_picture_shows_the_discs_and_the_grown_boundary(tmp_path: Path) -> None:
    from exactcap.discs.grasps import analyse_disc
    from exactcap.plotting.discs import plot_disc_analysis

    analysis = analyse_disc(load_polygon(EXAMPLES / "notched-rectangle.json"), 2)
    figure = plot_disc_analysis(analysis, None, top=1, size=(800, 600), dpi=100)
    ax = figure.axes[0]
    image = rendered(figure)
    assert image.size == (800, 600)
    (grasp,) = analysis.grasps
    for finger in grasp.fingers:  # a disc of radius 2 at (5, -sqrt(3)) and (5, 6 + sqrt(3))
        for dx in (-1.5, 1.5):  # inside the disc, off its axis: tinted, not white or grey
            x, y = ax.transData.transform((float(finger[0]) + dx, float(finger[1])))
            red, green, blue = image.getpixel((int(x), int(600 - y)))
            assert red > green + 40 and red > blue + 40
    # The grown boundary passes 2 below the bottom-left corner (0, 0): grey line at (0, -2).
    x, y = ax.transData.transform((0.0, -2.0))
    assert pixel_near(image, x, y, rgb("#777777"))
    path = tmp_path / "disc.png"
    assert main(["plot", str(EXAMPLES / "notched-rectangle.json"), "--radius", "2",
                 "-o", str(path), "--size", "400x300"]) == 0  # fmt: skip
    assert PIL_Image.open(path).size == (400, 300)
    plt.close(figure)
