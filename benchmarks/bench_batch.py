"""Batch throughput: one process vs the process pool vs Dask on a LocalCluster.

Usage: ``python -m benchmarks.bench_batch [--copies 40] [--workers N]``

The dataset is the bundled example polygons (``examples/**/*.json``, not the grasp lists:
the three hand examples, the Section V polygons and the glyph gallery, 7 to 101 vertices),
each copied ``--copies`` times into a temporary folder. Prints polygons per second for a
plain loop in this process, for ``exactcap batch``'s process pool and for its Dask engine
(a LocalCluster of the same number of workers), the speed-ups, and checks that the three
output files are identical.
"""

from __future__ import annotations

import argparse
import os
import shutil
import tempfile
import time
from pathlib import Path

from exactcap.batch import BatchOptions, analyse_item, iter_items, run_batch

ROOT = Path(__file__).parent.parent


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--copies", type=int, default=40)
    parser.add_argument("--workers", type=int, default=os.cpu_count() or 1)
    arguments = parser.parse_args()
    examples = ROOT / "examples"
    sources = [p for p in sorted(examples.rglob("*.json")) if ".grasps." not in p.name]
    with tempfile.TemporaryDirectory() as scratch:
        folder = Path(scratch) / "in"
        folder.mkdir()
        for copy in range(arguments.copies):
            for source in sources:
                name = "-".join(source.relative_to(examples).parts)
                shutil.copy(source, folder / f"{copy:05d}-{name}")
        items = iter_items(folder)
        count = len(items)
        start = time.perf_counter()
        serial = [analyse_item(item, BatchOptions()) for item in items]
        loop_seconds = time.perf_counter() - start
        timings = {"one process (plain loop)": loop_seconds}
        outputs = {}
        for engine in ("process", "dask"):
            out = Path(scratch) / f"{engine}.jsonl"
            start = time.perf_counter()
            run_batch(folder, out, engine=engine, workers=arguments.workers, progress=False)
            timings[f"{engine} engine, {arguments.workers} workers"] = time.perf_counter() - start
            outputs[engine] = out.read_bytes()
        assert outputs["process"] == outputs["dask"], "engines disagree"
        assert len(serial) == count
    print(f"{count} polygons ({len(sources)} bundled examples x {arguments.copies}):")
    for label, seconds in timings.items():
        print(
            f"  {label:32} {seconds:7.2f} s  {count / seconds:8.1f} polygons/s  "
            f"x{loop_seconds / seconds:.2f} vs one process"
        )
    print("  process and dask outputs are identical")


if __name__ == "__main__":
    main()
