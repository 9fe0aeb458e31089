"""``exudyn-mast table2``: the paper's Table 2 regenerated beside this project's numbers, with figures.

Writes ``table2.md``, ``table2.csv``, ``table2.json``, ``force.png`` and ``profile.png`` into ``--out``.
The simulation numbers come from ``--sim-results DIR``, from a fresh run (``--simulate PRESET``), or by
default from the committed SSS-1 run ``experiments/results/sss1/``.
"""

from __future__ import annotations

import argparse
import shlex

from exudyn_mast.cli.common import split_assignment


def parse_option_set(text: str) -> dict[str, str]:
    """``--option NAME=VALUE[,NAME=VALUE...]`` -> one option combination (one extra numerical row)."""
    pairs = [split_assignment(part, "--option") for part in text.split(",")]
    return dict(pairs)


def register(subparsers: argparse._SubParsersAction, name: str) -> None:
    parser = subparsers.add_parser(name, help="Table 2 of the paper with this project's numbers, Eq. (11), figures",
                                   description="The paper's Table 2 regenerated beside this project's numbers: "
                                               "table2.md/.csv/.json, force.png (like Figure 20), profile.png "
                                               "(like Figures 17(a), 18).")
    source = parser.add_mutually_exclusive_group()
    source.add_argument("--sim-results", metavar="DIR",
                        help="simulation results folder (default: the committed run experiments/results/sss1)")
    source.add_argument("--simulate", metavar="PRESET",
                        help="run the Exudyn simulation of PRESET first (sss1: slow; smoke: 6 bays)")
    parser.add_argument("--option", dest="option_sets", action="append", default=[], metavar="NAME=VALUE",
                        help="an extra numerical row with these solver options; NAME=VALUE[,NAME=VALUE...] "
                             "(repeatable, one row each)")
    parser.add_argument("--sim-set", dest="sim_settings", action="append", default=[], metavar="NAME=VALUE",
                        help="with --simulate: change one exudyn_mast.SimulationConfig field (repeatable)")
    parser.add_argument("--out", default="out/table2", metavar="DIR", help="output folder (default out/table2)")
    parser.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    from comparison.run import table2_report  # heavy imports only when the subcommand runs

    option_sets = [parse_option_set(text) for text in args.option_sets]
    command = _command(args)
    sim_settings = dict(split_assignment(text, "--sim-set") for text in args.sim_settings)
    report = table2_report(args.out, command, sim_results=args.sim_results, simulate=args.simulate,
                           option_sets=option_sets, sim_settings=sim_settings)
    for row in report.table.rows:
        print(f"{row.label:40s} {row.mean_N:8.3f} N")
    print(f"wrote {', '.join(str(p) for p in report.paths.values())}")
    return 0


def _command(args: argparse.Namespace) -> str:
    """The command text, rebuilt from the parsed arguments (defaults included)."""
    parts = ["exudyn-mast", "table2"]
    if args.sim_results:
        parts += ["--sim-results", args.sim_results]
    if args.simulate:
        parts += ["--simulate", args.simulate]
    for text in args.sim_settings:
        parts += ["--sim-set", text]
    for text in args.option_sets:
        parts += ["--option", text]
    parts += ["--out", args.out]
    return shlex.join(parts)
