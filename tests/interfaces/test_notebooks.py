"""The notebooks run top to bottom and print exactly what is stored in them.

Each notebook in ``notebooks/`` is executed afresh with nbclient (a Jupyter kernel in this
environment) from the ``notebooks`` folder. Every cell must run without error, every
figure cell must still produce an image, and the text a cell prints (streams and plain-text
results) must equal the text stored in the committed notebook: the outputs are
deterministic, so a change in any count, interval or verdict the notebooks show fails here
until the notebook is re-executed and the change is looked at. Images are not compared
byte for byte (they depend on the matplotlib and FreeType versions).

To refresh the stored outputs after a deliberate change::

    python -m tests.interfaces.test_notebooks
"""

from __future__ import annotations

import sys
from pathlib import Path
from typing import Any

import nbformat
import pytest
from nbclient import NotebookClient

from tests.helpers import ROOT

FOLDER = ROOT / "notebooks"
NOTEBOOKS = sorted(FOLDER.glob("*.ipynb"))


def executed(path: Path) -> Any:
    notebook = nbformat.read(path, as_version=4)
    client = NotebookClient(
        notebook,
        timeout=600,
        kernel_name="python3",
        record_timing=False,
        resources={"metadata": {"path": str(FOLDER)}},
    )
    client.execute()
    return notebook


def texts(cell: Any) -> list[str]:
    """The text a code cell showed: streams and plain-text results, images left out."""
    shown = []
    for output in cell.get("outputs", []):
        if output.output_type == "stream":
            shown.append(f"{output.name}: {output.text}")
        elif output.output_type in ("execute_result", "display_data"):
            data = output.get("data", {})
            if "image/png" not in data and "text/plain" in data:
                shown.append(f"result: {data['text/plain']}")
        elif output.output_type == "error":
            shown.append(f"error: {output.ename}: {output.evalue}")
    # consecutive stream chunks are split arbitrarily by the kernel: join them
    joined: list[str] = []
    for text in shown:
        if joined and text.startswith("stdout: ") and joined[-1].startswith("stdout: "):
            joined[-1] += text.removeprefix("stdout: ")
        else:
            joined.append(text)
    return joined


def images(cell: Any) -> int:
    return sum("image/png" in o.get("data", {}) for o in cell.get("outputs", []))


def test_there_are_the_notebooks() -> None:
    names = {p.stem for p in NOTEBOOKS}
    assert {"section-v", "float-vs-exact", "glyph-gallery", "discs", "whole-polygon"} <= names


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.stem)
def test_notebook_runs_and_reproduces_its_outputs(path: Path) -> None:
    stored = nbformat.read(path, as_version=4)
    fresh = executed(path)
    code = [(s, f) for s, f in zip(stored.cells, fresh.cells, strict=True) if s.cell_type == "code"]
    assert code, "a notebook without code"
    for index, (old, new) in enumerate(code):
        assert not any(o.output_type == "error" for o in new.get("outputs", [])), texts(new)
        assert texts(new) == texts(old), f"code cell {index} of {path.name} shows different text"
        assert images(new) == images(old), (
            f"code cell {index} of {path.name} lost or gained a figure"
        )
    assert sum(images(cell) for _, cell in code) >= 1


def stored_form(notebook: Any) -> Any:
    """The notebook as committed: no run timestamps, no interpreter version."""
    for cell in notebook.cells:
        cell.metadata.pop("execution", None)
    notebook.metadata.get("language_info", {}).pop("version", None)
    return notebook


if __name__ == "__main__":  # re-execute and store every notebook's outputs
    for notebook_path in NOTEBOOKS if len(sys.argv) < 2 else [Path(a) for a in sys.argv[1:]]:
        nbformat.write(stored_form(executed(notebook_path)), notebook_path)
        print(f"executed {notebook_path}")
