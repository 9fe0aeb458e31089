"""Full SSS-1 deployment with the project's own command, and its committed summary (issue 3, item 6).

Runs ``exudyn-mast simulate --preset sss1 ...`` (as ``python -m exudyn_mast.cli``), writing the results
folder to ``<out>/run/``, then copies ``summary.json`` and ``transition_profile.csv`` to ``<out>/`` and
writes ``<out>/tension_downsampled.csv`` (block means of the sampled tension, 0.05 s).

    python experiments/simulate_sss1.py                      # 21 bays -> experiments/results/sss1
    python experiments/simulate_sss1.py --bays 8 --elements-per-bay 8 --out experiments/results/sss1_conv/n8
    python experiments/simulate_sss1.py --set diagonal_youngs_modulus_Pa=112e9 --out experiments/results/sss1_aramid_diagonals
"""

from __future__ import annotations

import argparse
import csv
import shutil
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def downsample(timeseries: Path, out: Path, period_s: float = 0.05) -> None:
    with open(timeseries, encoding="utf-8") as fh:
        rows = list(csv.DictReader(fh))
    with open(out, "w", newline="", encoding="utf-8") as fh:
        w = csv.writer(fh)
        w.writerow(["time_s", "lanyard_tension_N", "lanyard_tension_min_N", "lanyard_tension_max_N",
                    "top_plate_position_m"])
        block: list[dict] = []
        edge = period_s
        for r in rows + [None]:
            if r is not None and float(r["time_s"]) < edge - 1e-12:
                block.append(r)
                continue
            if block:
                f = [float(b["lanyard_tension_N"]) for b in block]
                w.writerow([f"{edge - period_s / 2:.4f}", f"{sum(f) / len(f):.5f}", f"{min(f):.5f}", f"{max(f):.5f}",
                            f"{sum(float(b['top_plate_position_m']) for b in block) / len(block):.6f}"])
            if r is None:
                break
            while float(r["time_s"]) >= edge - 1e-12:
                edge += period_s
            block = [r]


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", default=str(ROOT / "experiments" / "results" / "sss1"))
    ap.add_argument("--bays", type=int)
    ap.add_argument("--elements-per-bay", type=int)
    ap.add_argument("--step", type=float)
    ap.add_argument("--set", action="append", default=[], metavar="FIELD=VALUE", help="design field")
    ap.add_argument("--sim-set", action="append", default=[], metavar="FIELD=VALUE")
    args = ap.parse_args(argv)
    out = Path(args.out)
    run_dir = out / "run"
    cmd = [sys.executable, "-m", "exudyn_mast.cli", "simulate", "--preset", "sss1", "--speed", "0.03",
           "--out", str(run_dir), "--json", "--progress"]
    if args.bays:
        cmd += ["--bays", str(args.bays)]
    if args.elements_per_bay:
        cmd += ["--elements-per-bay", str(args.elements_per_bay)]
    if args.step:
        cmd += ["--step", str(args.step)]
    for item in args.set:
        cmd += ["--set", item]
    for item in args.sim_set:
        cmd += ["--sim-set", item]
    print("running:", " ".join(cmd), flush=True)
    rc = subprocess.call(cmd, cwd=ROOT)
    if (run_dir / "summary.json").exists():
        out.mkdir(parents=True, exist_ok=True)
        shutil.copy(run_dir / "summary.json", out / "summary.json")
        shutil.copy(run_dir / "transition_profile.csv", out / "transition_profile.csv")
        downsample(run_dir / "timeseries.csv", out / "tension_downsampled.csv")
    return rc


if __name__ == "__main__":
    sys.exit(main())
