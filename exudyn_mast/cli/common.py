"""Arguments shared by subcommands: which design (``--preset``, ``--design``, ``--set``) and solver options."""

from __future__ import annotations

import argparse

from analytic.design import MastDesign, load_toml
from analytic.errors import DesignError
from analytic.presets import PRESETS, load_preset


def add_design_arguments(parser: argparse.ArgumentParser, presets: tuple[str, ...] = PRESETS) -> None:
    parser.add_argument("--preset", default=presets[0], help=f"named design ({', '.join(presets)}); default {presets[0]}")
    parser.add_argument("--design", metavar="FILE.toml", help="design file (overrides --preset)")
    parser.add_argument("--set", dest="set_fields", action="append", default=[], metavar="FIELD=VALUE",
                        help="change one design field (repeatable)")


def split_assignment(text: str, what: str) -> tuple[str, str]:
    """'NAME=VALUE' -> (NAME, VALUE), or a one-line error naming the flag."""
    name, sep, value = text.partition("=")
    if not sep or not name.strip():
        raise DesignError(f"{what} {text!r} is invalid: allowed NAME=VALUE")
    return name.strip(), value.strip()


def design_from_args(args: argparse.Namespace) -> MastDesign:
    """The design the user named: a TOML file, else a preset; then every ``--set`` in order."""
    design = load_toml(args.design) if args.design else load_preset(args.preset)
    for item in args.set_fields:
        design = design.with_field_text(*split_assignment(item, "--set"))
    return design
