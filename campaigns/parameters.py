"""The names a campaign can vary: design fields, solver options, simulation settings, or free inputs.

A campaign point is a flat mapping ``name -> value``. Each name is resolved once, when the campaign is
defined, to a :class:`Parameter` that knows what it sets and how to read its text form, so a bad name is a
one-line :class:`~analytic.errors.DesignError` before anything runs.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass
from typing import Any, Literal

from analytic.design import MastDesign, field_names, parse_field_value
from analytic.errors import DesignError

Kind = Literal["design", "option", "config", "input"]

#: columns of every results row, so never input names
RESERVED = ("run_id", "lanyard_tension_N", "status", "error", "wall_time_s")

#: solver option names of CONTRIBUTING.md, used only while ``analytic.SolverOptions`` is not importable
_FALLBACK_OPTIONS = {"twist_rule": ("str", False), "torque_rule": ("str", False), "slope_rule": ("str", False),
                     "exit_slope": ("str", False), "diagonal": ("str", False),
                     "diagonal_stiffness_N_per_m": ("float", False)}


@dataclass(frozen=True)
class Parameter:
    """One varied name: what it sets (``kind``), its value type (float, int, str, bool), None allowed?"""

    name: str
    kind: Kind
    type: str
    optional: bool = False

    @property
    def numeric(self) -> bool:
        return self.type in ("float", "int")

    def parse(self, text: str) -> Any:
        """The value of one text item (``--vary NAME=TEXT``)."""
        text = text.strip()
        if self.kind == "design":
            return parse_field_value(self.name, text)
        if self.kind == "option":  # kept as text: analytic.SolverOptions.from_strings reads it
            if not text:
                raise DesignError(f"option {self.name} has an empty value")
            return text
        if self.optional and text.lower() == "none":
            return None
        if self.type == "bool":
            if text.lower() not in ("true", "false", "1", "0", "yes", "no"):
                raise DesignError(f"{self.name} = {text!r} is invalid: allowed true or false")
            return text.lower() in ("true", "1", "yes")
        if not self.numeric:
            if not text:
                raise DesignError(f"{self.name} has an empty value")
            return text
        try:
            value = float(text)
        except ValueError:
            raise DesignError(f"{self.name} = {text!r} is invalid: allowed a number") from None
        return self.coerce(value)

    def parse_number(self, text: str) -> Any:
        """A numeric value of this parameter (the ends of ``START:STOP:N``)."""
        if self.kind == "design":
            return parse_field_value(self.name, text.strip())
        try:
            return self.coerce(float(text))
        except ValueError:
            raise DesignError(f"{self.name} = {text!r} is invalid: allowed a number") from None

    def coerce(self, value: float) -> Any:
        """A number of this parameter's type (integers must be whole)."""
        if not math.isfinite(value):
            raise DesignError(f"{self.name} = {value!r} is invalid: allowed a finite number")
        if self.type == "int":
            if value != round(value):
                raise DesignError(f"{self.name} = {value!r} is invalid: allowed an integer")
            return int(round(value))
        return float(value)


def _type_name(annotation: Any) -> tuple[str, bool]:
    """(value type, None allowed) of a dataclass field annotation such as ``"float | None"``."""
    text = annotation if isinstance(annotation, str) else getattr(annotation, "__name__", str(annotation))
    parts = [p.strip() for p in text.replace("Optional[", "").rstrip("]").split("|")]
    optional = "None" in parts
    base = next((p for p in parts if p != "None"), "str")
    return ({"float": "float", "int": "int", "bool": "bool"}.get(base, "str"), optional)


def solver_option_types() -> dict[str, tuple[str, bool]]:
    """Solver option name -> (value type, None allowed), read from ``analytic.SolverOptions``."""
    try:
        from analytic.options import SolverOptions
    except ImportError:
        return dict(_FALLBACK_OPTIONS)
    return {f.name: _type_name(f.type) for f in dataclasses.fields(SolverOptions)}


def simulation_config_types() -> dict[str, tuple[str, bool]]:
    """Simulation setting name -> (value type, None allowed), read from ``exudyn_mast.SimulationConfig``."""
    config = simulation_config_class()
    return {f.name: _type_name(f.type) for f in dataclasses.fields(config)}


def simulation_config_class() -> type:
    try:
        from exudyn_mast import SimulationConfig  # type: ignore[attr-defined]
    except ImportError:
        raise DesignError("--simulate is not available: exudyn_mast.SimulationConfig is not built yet") from None
    return SimulationConfig


def resolve(name: str, mode: str) -> Parameter:
    """The parameter called ``name`` for a campaign of ``mode`` (``analytic``, ``simulate``, ``function``).

    Design fields come first; then solver options (analytic) or simulation settings (simulate). A
    ``function`` campaign (a user's own Python model) takes any name as a float input.
    """
    design_types = {f.name: _type_name(f.type)[0] for f in dataclasses.fields(MastDesign)}
    if name in RESERVED:
        raise DesignError(f"{name!r} is a results column and cannot be an input name")
    if mode == "function":
        return Parameter(name, "input", "float")
    if name in design_types:
        if name == "name":
            raise DesignError("the design field 'name' is a label and cannot be varied")
        return Parameter(name, "design", design_types[name])
    # mode -> (parameter kind, what one is called, what they are called, their types)
    models = {"analytic": ("option", "option", "solver options", solver_option_types),
              "simulate": ("config", "simulation setting", "simulation settings", simulation_config_types)}
    if mode not in models:
        raise DesignError(f"unknown campaign mode {mode!r}: allowed analytic, simulate, function")
    kind, one, many, types = models[mode]
    table = types()
    if name in table:
        return Parameter(name, kind, *table[name])
    raise DesignError(f"unknown field or {one} {name!r}: allowed design fields "
                      f"{', '.join(n for n in field_names() if n != 'name')} or {many} {', '.join(table)}")
