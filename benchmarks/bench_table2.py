"""Wall time and peak memory of ``exudyn-mast table2`` (the README's first Quick start command).

Runs the command in fresh processes (import time included, as a user sees it) and prints the median,
min and max wall time and the peak resident memory. Default: the committed SSS-1 run.

    python benchmarks/bench_table2.py [--repeat 5] [table2 arguments...]
"""

from __future__ import annotations

import argparse
import resource
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def one_run(extra: list[str], out: Path) -> tuple[float, float]:
    """(wall time s, peak RSS MiB) of one ``python -m exudyn_mast.cli table2 ...`` process."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss
    start = time.perf_counter()
    subprocess.run([sys.executable, "-m", "exudyn_mast.cli", "table2", *extra, "--out", str(out)], cwd=ROOT,
                   check=True, stdout=subprocess.DEVNULL)
    wall = time.perf_counter() - start
    peak = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss
    return wall, max(peak, before) / 1024.0


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=5)
    args, extra = parser.parse_known_args()
    walls, peaks = [], []
    with tempfile.TemporaryDirectory() as tmp:
        for i in range(args.repeat):
            wall, peak = one_run(extra, Path(tmp) / f"run{i}")
            walls.append(wall)
            peaks.append(peak)
    print(f"exudyn-mast table2 {' '.join(extra)}: median {statistics.median(walls):.2f} s "
          f"(min {min(walls):.2f}, max {max(walls):.2f}, n={len(walls)}), peak RSS {max(peaks):.0f} MiB")


if __name__ == "__main__":
    main()
