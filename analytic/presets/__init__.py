"""Named parameter sets, one module each, citing their source (see :mod:`analytic.presets.sss1`)."""

from importlib import import_module

from analytic.design import MastDesign
from analytic.errors import DesignError

PRESETS = ("sss1", "smoke")


def load_preset(name: str) -> MastDesign:
    """The design of a named preset, e.g. ``load_preset("sss1")``."""
    if name not in PRESETS:
        raise DesignError(f"unknown preset {name!r}: allowed {', '.join(PRESETS)}")
    return import_module(f"analytic.presets.{name}").design()


def preset_sources(name: str) -> dict[str, str]:
    """Field -> source text of a preset (paper table, or ASSUMPTION with its reason)."""
    load_preset(name)
    return {k: src for k, (_, src) in import_module(f"analytic.presets.{name}").PARAMETERS.items()}
