"""The ``exudyn-mast`` command line: one module per subcommand, each with ``register`` and ``run``.

Every user error (bad field, option, file) ends as one line on stderr and exit code 2, never a traceback.
"""

from __future__ import annotations

import argparse
import os
import sys
from importlib import import_module

from analytic.errors import MastError

#: subcommand -> module under exudyn_mast.cli that defines ``register(subparsers)`` and ``run(args)``
SUBCOMMANDS = {
    "solve": "solve",
    "simulate": "simulate",
    "table2": "table2",
    "sweep": "sweep",
    "sensitivity": "sensitivity",
    "uncertainty": "uncertainty",
    "design": "design_inversion",
}


class OneLineParser(argparse.ArgumentParser):
    """argparse whose usage errors are one line on stderr with exit code 2."""

    def error(self, message: str) -> None:  # type: ignore[override]
        sys.stderr.write(f"{self.prog}: error: {message}\n")
        raise SystemExit(2)


def build_parser() -> OneLineParser:
    parser = OneLineParser(prog="exudyn-mast", description=__doc__.splitlines()[0])
    subparsers = parser.add_subparsers(dest="command", required=True, parser_class=OneLineParser)
    for name, module in SUBCOMMANDS.items():
        try:
            mod = import_module(f"exudyn_mast.cli.{module}")
        except ModuleNotFoundError as exc:
            if exc.name != f"exudyn_mast.cli.{module}":
                raise
            continue  # subcommand not built yet
        mod.register(subparsers, name)
    return parser


def main(argv: list[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    try:
        return int(args.run(args) or 0)
    except MastError as exc:
        sys.stderr.write(f"exudyn-mast {args.command}: error: {exc}\n")
        return 2
    except KeyboardInterrupt:
        sys.stderr.write(f"exudyn-mast {args.command}: interrupted\n")
        return 130
    except BrokenPipeError:  # output piped into `head` and the like: stop quietly (Python docs, signal)
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return 0
