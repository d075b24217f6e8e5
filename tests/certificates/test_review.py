"""The review document (``certify --report``): what it says, and that a real browser draws it.

The screenshot check renders the page in headless Chromium (Debian's ``chromium``; ``.ci/run``
installs it) and reads the pixels back: the polygon's fill colour forms a first figure whose
width-to-height ratio is the notched rectangle's 10 : 6, and the verdict badges' green and red
both appear (the example has holding and failing claims).
"""

from __future__ import annotations

import re
import shutil
import subprocess
from html.parser import HTMLParser
from pathlib import Path

import pytest
from PIL import Image

from exactcap.cli import main

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"
POLYGON = str(EXAMPLES / "notched-rectangle.json")
CAGES = str(EXAMPLES / "notched-rectangle.cage.grasps.json")
DISCS = str(EXAMPLES / "notched-rectangle.disc.grasps.json")
FILL, GREEN, RED = (143, 179, 217), (46, 125, 50), (198, 40, 40)


def write_review(tmp_path: Path, grasps: str, *extra: str) -> tuple[Path, Path]:
    cert, review = tmp_path / "cert.json", tmp_path / "review.html"
    main(["certify", POLYGON, grasps, "-o", str(cert), "--report", str(review), *extra])
    return cert, review


class Tags(HTMLParser):
    """Every start tag and attribute, and the text."""

    def __init__(self) -> None:
        super().__init__()
        self.tags: list[tuple[str, dict[str, str | None]]] = []
        self.text: list[str] = []

    def handle_starttag(self, tag: str, attrs: list[tuple[str, str | None]]) -> None:
        self.tags.append((tag, dict(attrs)))

    def handle_data(self, data: str) -> None:
        self.text.append(data)


def test_the_page_says_what_the_certificate_says(tmp_path: Path) -> None:
    import json

    cert, review = write_review(tmp_path, CAGES, "--global")
    certificate = json.loads(cert.read_text())
    page = review.read_text()
    parser = Tags()
    parser.feed(page)
    text = " ".join(" ".join(parser.text).split())
    assert certificate["certificate_sha256"] in text
    assert f"exactcap verify {cert}" in text
    assert "2 of 5 claims hold" in text
    sections = [attrs for tag, attrs in parser.tags if tag == "section"]
    assert [s["class"] for s in sections] == [
        f"claim {c['verdict']}" for c in certificate["claims"]
    ]
    for claim in certificate["claims"]:
        for reason in claim["reasons"]:
            assert reason in text
    assert "d+ = 6" in text and "bottleneck in yellow" in text
    # self-contained: no script, no fetched resource
    assert not any(tag == "script" or {"src", "href"} & set(attrs) for tag, attrs in parser.tags)
    assert "url(" not in page
    (tmp_path / "again").mkdir()  # deterministic: the same bytes but for the path named
    _, again = write_review(tmp_path / "again", CAGES, "--global")
    assert again.read_text() == page.replace(str(tmp_path), str(tmp_path / "again"))


def test_disc_claims_are_drawn_at_their_radius(tmp_path: Path) -> None:
    _, review = write_review(tmp_path, DISCS)
    page = review.read_text()
    radii = {float(r) for r in re.findall(r'<circle [^>]*r="([0-9.]+)"', page)}
    scale = 560 / (1.7 * 10)  # the canvas: 560 px for 1.7 times the polygon's span of 10
    assert round(2 * scale, 3) in {round(r, 3) for r in radii}  # the r = 2 claim's discs
    assert "offset vertices" in page


def test_the_report_is_never_an_input(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    cert = tmp_path / "cert.json"
    code = main(["certify", POLYGON, DISCS, "-o", str(cert), "--report", str(cert)])
    assert code == 2 and "review document would overwrite the input" in capsys.readouterr().err
    assert main(["certify", POLYGON, DISCS, "-o", str(cert), "--report", DISCS]) == 2
    assert not cert.exists()


@pytest.mark.browser
def test_chromium_draws_the_page(tmp_path: Path) -> None:
    browser = shutil.which("chromium")
    if browser is None:
        pytest.fail("the review test needs Debian's chromium: apt-get install chromium")
    _, review = write_review(tmp_path, CAGES, "--global")
    shot = tmp_path / "shot.png"
    subprocess.run(
        [browser, "--headless", "--no-sandbox", "--disable-gpu", "--hide-scrollbars",
         f"--user-data-dir={tmp_path / 'profile'}", "--window-size=1000,1400",
         f"--screenshot={shot}", review.as_uri()],
        check=True, capture_output=True, timeout=120,
    )  # fmt: skip
    image = Image.open(shot).convert("RGB")
    assert image.size == (1000, 1400)
    width, height = image.size
    pixels = image.load()
    rows = [y for y in range(height) if any(pixels[x, y] == FILL for x in range(0, width, 2))]
    assert rows, "no polygon drawn"
    first = [rows[0]]
    for y in rows[1:]:
        if y != first[-1] + 1:
            break
        first.append(y)
    sample = first[:: max(1, len(first) // 20)]
    columns = [x for x in range(width) for y in sample if pixels[x, y] == FILL]
    ratio = (max(columns) - min(columns) + 1) / len(first)
    assert abs(ratio - 10 / 6) < 0.05, ratio
    colours = {colour for _, colour in image.getcolors(maxcolors=1 << 24) or []}
    assert GREEN in colours and RED in colours


def test_convergence_is_said_in_words(tmp_path: Path) -> None:
    import json

    grasps = tmp_path / "conv.json"
    claims = [{"type": 2, "features": [{"vertex": 7}, {"edge": 2}], "converges": 17}]
    grasps.write_text(json.dumps({"grasps": claims}))
    cert, review = tmp_path / "cert.json", tmp_path / "review.html"
    overhang = str(EXAMPLES / "overhang-notch.json")
    assert main(["certify", overhang, str(grasps), "--global", "-o", str(cert),
                 "--report", str(review)]) == 0  # fmt: skip
    page = review.read_text()
    assert "Squeezing ends in this grasp from any opening below sqrt(290)" in page
    assert "Question: converges from 17." in page
