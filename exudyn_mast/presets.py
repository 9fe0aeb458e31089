"""Simulation settings that go with a named design preset (the designs live in :mod:`analytic.presets`).

``smoke`` (SSS-1 cut to 6 bays, :mod:`analytic.presets.smoke`) runs with a faster slider and a coarser
mesh so that it reaches phase B in CI time.
"""

from __future__ import annotations


def smoke_config_overrides() -> dict:
    """SimulationConfig changes that make ``--preset smoke`` CI-sized (reach phase B in < 60 s wall).

    A faster slider (0.15 m/s: 0.6 s per bay) and a coarser mesh (2 elements per bay) than the SSS-1 run;
    the smoke run checks the machinery (phases, energy balance, files), not the SSS-1 numbers.
    """
    return {"speed_m_per_s": 0.15, "elements_per_bay": 2, "relax_time_s": 0.2, "relax_free_time_s": 0.05}


def preset_config_overrides(preset: str | None) -> dict:
    """The SimulationConfig changes that go with a design preset ({} for presets run as they are).

    Every command that simulates a named preset (``simulate``, ``table2 --simulate``, ``sweep --simulate``)
    starts from these, so ``--preset smoke`` means the same run everywhere.
    """
    return smoke_config_overrides() if preset == "smoke" else {}
