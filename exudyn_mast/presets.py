"""Designs for the simulation that are not paper presets: ``smoke``, a few-bay SSS-1 for CI.

``smoke`` is SSS-1 (paper Table 1) with 6 bays: enough for a transition zone of about 4 bays to form
between the top plate and a coiled zone, and for at least one bay period of phase B.
"""

from __future__ import annotations

from analytic.design import MastDesign
from analytic.errors import DesignError
from analytic.presets import PRESETS, load_preset

SIMULATION_PRESETS = PRESETS + ("smoke",)
SMOKE_BAYS = 6


def smoke_config_overrides() -> dict:
    """SimulationConfig changes that make ``--preset smoke`` CI-sized (reach phase B in < 60 s wall).

    A faster slider (0.15 m/s: 0.6 s per bay) and a coarser mesh (2 elements per bay) than the SSS-1 run;
    the smoke run checks the machinery (phases, energy balance, files), not the SSS-1 numbers.
    """
    return {"speed_m_per_s": 0.15, "elements_per_bay": 2, "relax_time_s": 0.2, "relax_free_time_s": 0.05}


def load_simulation_preset(name: str) -> MastDesign:
    """A paper preset, or ``smoke``."""
    if name == "smoke":
        return load_preset("sss1").replace(name="SSS-1 smoke (6 bays)", number_of_bays=SMOKE_BAYS)
    if name not in PRESETS:
        raise DesignError(f"unknown preset {name!r}: allowed {', '.join(SIMULATION_PRESETS)}")
    return load_preset(name)
