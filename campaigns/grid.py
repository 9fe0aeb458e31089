"""Sweep grids: ``--vary NAME=START:STOP:N``, ``--vary NAME=V1,V2,...``; several axes make a Cartesian product.

``START:STOP:N`` gives N evenly spaced values including both ends (``numpy.linspace``, rounded to 12 significant digits); a list gives its
values in order. Integer design fields must land on whole numbers. Text-valued solver options take lists
(``--vary twist_rule=per_rod,zero``). The product varies the last ``--vary`` fastest.
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass
from typing import Any, Iterable

import numpy as np

from analytic.errors import DesignError
from campaigns.parameters import Parameter, resolve


@dataclass(frozen=True)
class Axis:
    """One varied name and the values it takes."""

    parameter: Parameter
    values: tuple[Any, ...]

    @property
    def name(self) -> str:
        return self.parameter.name


def _split_spec(text: str) -> tuple[str, str]:
    name, sep, spec = text.partition("=")
    if not sep or not name.strip() or not spec.strip():
        raise DesignError(f"--vary {text!r} is invalid: allowed NAME=START:STOP:N or NAME=V1,V2,...")
    return name.strip(), spec.strip()


def _linspace(parameter: Parameter, spec: str) -> tuple[Any, ...]:
    parts = spec.split(":")
    if len(parts) != 3:
        raise DesignError(f"--vary {parameter.name}={spec} is invalid: allowed START:STOP:N")
    if not parameter.numeric:
        raise DesignError(f"--vary {parameter.name}={spec} is invalid: {parameter.name} takes text values, "
                          "allowed V1,V2,...")
    start, stop = (parameter.parse_number(p) for p in parts[:2])
    try:
        count = int(parts[2])
    except ValueError:
        count = 0
    if count < 1 or str(count) != parts[2].strip():
        raise DesignError(f"--vary {parameter.name}={spec} is invalid: N = {parts[2]!r}, allowed an integer >= 1")
    if count == 1 and start != stop:
        raise DesignError(f"--vary {parameter.name}={spec} is invalid: N = 1 needs START = STOP")
    # 12 significant digits: 0.06:0.09:4 gives 0.07, not linspace's 0.06999999999999999
    values = (parameter.coerce(float(f"{v:.12g}")) for v in np.linspace(start, stop, count))
    return tuple(repr(v) if parameter.kind == "option" else v for v in values)  # options travel as text


def parse_axis(text: str, mode: str) -> Axis:
    """One ``--vary`` spec for a campaign of ``mode`` (see :func:`campaigns.parameters.resolve`)."""
    name, spec = _split_spec(text)
    parameter = resolve(name, mode)
    if ":" in spec:
        values = _linspace(parameter, spec)
    else:
        items = [item for item in spec.split(",")]
        if any(not item.strip() for item in items):
            raise DesignError(f"--vary {text!r} is invalid: an empty value in the list")
        values = tuple(parameter.parse(item) for item in items)
    if len(set(values)) != len(values):
        raise DesignError(f"--vary {text!r} is invalid: repeated values")
    return Axis(parameter, values)


def axis_from_values(name: str, values: Iterable[Any], mode: str) -> Axis:
    """An axis from Python values (the scripting API); text items are parsed like the command line."""
    parameter = resolve(name, mode)
    parsed = tuple(parameter.parse(v) if isinstance(v, str) else
                   (parameter.coerce(float(v)) if parameter.numeric else v) for v in values)
    if not parsed:
        raise DesignError(f"{name}: no values to vary")
    if len(set(parsed)) != len(parsed):
        raise DesignError(f"{name}: repeated values {list(parsed)}")
    return Axis(parameter, parsed)


def product(axes: list[Axis]) -> list[dict[str, Any]]:
    """Every combination of the axes' values, the last axis varying fastest."""
    names = [a.name for a in axes]
    duplicates = sorted({n for n in names if names.count(n) > 1})
    if duplicates:
        raise DesignError(f"--vary names {', '.join(duplicates)} more than once")
    return [dict(zip(names, combo)) for combo in itertools.product(*(a.values for a in axes))]
