"""``exudyn-mast simulate``: Exudyn deployment of the whole mast in local coil mode (issue 3).

Prints a one-line result (or the summary with ``--json``); writes the results folder with ``--out``.
A solver failure writes what was computed, then ends with a one-line error (time reached, cause).
"""

from __future__ import annotations

import argparse
import json
import shlex
import sys

from analytic.errors import DesignError, SolverError
from exudyn_mast.cli import common


def register(subparsers, name: str) -> None:
    p = subparsers.add_parser(name, help="Exudyn deployment simulation (lanyard tension over time)",
                              description=__doc__.splitlines()[0])
    common.add_design_arguments(p)
    p.add_argument("--bays", type=int, help="number of bays (sets number_of_bays)")
    p.add_argument("--speed", type=float, metavar="M_PER_S", help="slider speed (default 0.03)")
    p.add_argument("--elements-per-bay", type=int, metavar="N", help="beam elements per longeron bay (default 4)")
    p.add_argument("--step", type=float, metavar="S", help="maximum time step h (default 0.002)")
    p.add_argument("--duration", type=float, metavar="S", help="simulated time after the slider starts")
    p.add_argument("--sim-set", dest="config_fields", action="append", default=[], metavar="FIELD=VALUE",
                   help="change one SimulationConfig field (repeatable), e.g. spectral_radius=0.6")
    p.add_argument("--out", metavar="DIR", help="write summary.json, timeseries.csv, transition_profile.csv here")
    p.add_argument("--json", action="store_true", help="print the summary as JSON")
    p.add_argument("--no-progress", action="store_true", help="no progress bar")
    p.add_argument("--progress", action="store_true", help="progress bar even if stderr is not a terminal")
    p.set_defaults(run=run)


def design_from_args(args: argparse.Namespace):
    design = common.design_from_args(args)
    if args.bays is not None:
        design = design.with_field_text("number_of_bays", str(args.bays))
    return design


def config_from_args(args: argparse.Namespace):
    from exudyn_mast.config import SimulationConfig, parse_config_value
    from exudyn_mast.presets import preset_config_overrides

    changes = {} if args.design else preset_config_overrides(args.preset)
    for item in args.config_fields:
        name, text = common.split_assignment(item, "--sim-set")
        changes[name] = parse_config_value(name, text)
    for flag, name in (("speed", "speed_m_per_s"), ("elements_per_bay", "elements_per_bay"), ("step", "step_s"),
                       ("duration", "duration_s")):
        value = getattr(args, flag)
        if value is not None:
            changes[name] = value
    changes.setdefault("progress", not args.no_progress and (args.progress or sys.stderr.isatty()))
    if "step_s" in changes and "output_period_s" not in changes:
        changes["output_period_s"] = max(SimulationConfig().output_period_s, changes["step_s"])
    try:
        return SimulationConfig(**changes)
    except TypeError as exc:
        raise DesignError(f"invalid simulation option: {exc}") from None


def run(args: argparse.Namespace) -> int:
    design = design_from_args(args)
    config = config_from_args(args)
    from exudyn_mast import simulate

    command = "exudyn-mast " + " ".join(shlex.quote(a) for a in sys.argv[1:]) if sys.argv[1:] else "exudyn-mast simulate"
    try:
        result = simulate(design, config, command=command)
    except SolverError as exc:
        partial = getattr(exc, "result", None)
        if partial is not None and args.out:
            partial.write(args.out)
        raise
    if args.out:
        result.write(args.out)
    s = result.summary
    if args.json:
        print(json.dumps(_printable(s), indent=2))
    elif s["phase_b_mean_N"] is None:
        print(f"{design.name}: phase B not reached in {s['simulated_time_s']:.2f} s simulated "
              f"({s['provenance']['wall_time_s']:.1f} s wall)")
    else:
        print(f"{design.name}: phase B lanyard tension {s['phase_b_min_N']:.3f}-{s['phase_b_max_N']:.3f} N, "
              f"mean {s['phase_b_mean_N']:.3f} N (energy bound {design.energy_bound_N:.2f} N); "
              f"{s['provenance']['wall_time_s']:.1f} s wall")
    return 0


def _printable(summary: dict) -> dict:
    from exudyn_mast.results import _jsonable

    return _jsonable(summary)
