"""Flags shared by the campaign subcommands (``sweep``, ``sensitivity``, ``uncertainty``): the model to run
(analytic with ``--option``, or ``--simulate`` with ``--sim-set``), where to store results, and where to run."""

from __future__ import annotations

import argparse
import json
import sys
from typing import Any

from exudyn_mast.cli.common import add_design_arguments, design_from_args, split_assignment


def add_model_arguments(parser: argparse.ArgumentParser) -> None:
    add_design_arguments(parser)
    parser.add_argument("--option", dest="options", action="append", default=[], metavar="NAME=VALUE",
                        help="analytic solver option for every run (repeatable)")
    parser.add_argument("--simulate", action="store_true", help="run the Exudyn simulation per point "
                        "(F_L = phase-B mean) instead of the analytic solve")
    parser.add_argument("--sim-set", dest="sim_settings", action="append", default=[], metavar="NAME=VALUE",
                        help="with --simulate: one exudyn_mast.SimulationConfig field for every run (repeatable)")


def add_execution_arguments(parser: argparse.ArgumentParser, default_out: str) -> None:
    parser.add_argument("--out", default=default_out, metavar="DIR",
                        help=f"campaign folder; rerunning into it resumes (default {default_out})")
    parser.add_argument("--workers", type=int, default=None, metavar="N",
                        help="local worker processes (default: all cores; 1 runs in this process)")
    parser.add_argument("--scheduler", default=None, metavar="ADDRESS",
                        help="run on an existing Dask cluster, e.g. tcp://HOST:8786")
    parser.add_argument("--no-progress", action="store_true", help="no progress bar")
    parser.add_argument("--json", action="store_true", help="print the result as one JSON object")


def model_kwargs(args: argparse.Namespace) -> dict[str, Any]:
    """design, options, simulate and config for the campaigns API."""
    from campaigns.parameters import resolve

    options = dict(split_assignment(item, "--option") for item in args.options)
    from exudyn_mast.presets import preset_config_overrides  # no Exudyn import

    config: dict[str, Any] = {} if (args.design or not args.simulate) else preset_config_overrides(args.preset)
    if args.sim_settings and not args.simulate:
        from analytic.errors import DesignError

        raise DesignError("--sim-set needs --simulate")
    for item in args.sim_settings:
        name, text = split_assignment(item, "--sim-set")
        parameter = resolve(name, "simulate")
        if parameter.kind != "config":
            from analytic.errors import DesignError

            raise DesignError(f"--sim-set {name}: a design field; set it with --set {name}=VALUE")
        config[name] = parameter.parse(text)
    return {"design": design_from_args(args), "options": options, "simulate": args.simulate, "config": config}


def execution_kwargs(args: argparse.Namespace) -> dict[str, Any]:
    return {"out": args.out, "workers": args.workers, "scheduler": args.scheduler, "progress": not args.no_progress}


def print_json(data: dict[str, Any]) -> None:
    sys.stdout.write(json.dumps(data, indent=1) + "\n")


def campaign_summary(result: Any) -> dict[str, Any]:
    failed = result.failed
    return {"folder": str(result.folder), "runs": len(result.campaign), "computed": result.computed,
            "skipped": result.skipped, "failed": len(failed), "first_error": failed[0]["error"] if failed else "",
            "campaign_hash": result.campaign.hash, "wall_time_s": result.wall_time_s}


def print_campaign_summary(result: Any) -> None:
    s = campaign_summary(result)
    print(f"{s['runs']} runs in {s['folder']} (hash {s['campaign_hash'][:12]}): {s['computed']} computed now, "
          f"{s['skipped']} already stored, {s['failed']} failed; {s['wall_time_s']:.1f} s")
    if failed := result.failed:
        print(f"first failure ({failed[0]['run_id']}): {failed[0]['error']}")
