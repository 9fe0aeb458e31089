"""Table 2 regenerated for SSS-1 from the committed full run (docs/comparison.md).

    python experiments/table2_sss1.py [--out experiments/results/table2_sss1] [--option NAME=VALUE ...]

The same report as ``exudyn-mast table2`` (table2.md/.csv/.json, force.png, profile.png), written into the
committed results so that the table can be read without running anything.
"""

from __future__ import annotations

import argparse
import shlex
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from analytic.errors import MastError  # noqa: E402
from comparison.run import table2_report  # noqa: E402
from exudyn_mast.cli.table2 import parse_option_set  # noqa: E402


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default=str(ROOT / "experiments" / "results" / "table2_sss1"))
    parser.add_argument("--option", action="append", default=[], metavar="NAME=VALUE[,NAME=VALUE]")
    args = parser.parse_args()
    command = "python " + shlex.join(["experiments/table2_sss1.py", *sys.argv[1:]])
    try:
        report = table2_report(args.out, command, option_sets=[parse_option_set(t) for t in args.option])
    except MastError as exc:
        sys.exit(f"table2_sss1: error: {exc}")
    print((Path(args.out) / "table2.md").read_text(encoding="utf-8"))
    print("wrote", ", ".join(str(p) for p in report.paths.values()))


if __name__ == "__main__":
    main()
