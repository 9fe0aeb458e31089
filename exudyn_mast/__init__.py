"""Exudyn flexible-multibody model of the whole coilable mast deploying in local coil mode.

``exudyn_mast.simulate(design, exudyn_mast.SimulationConfig(...))`` runs a deployment (see
``docs/simulation.md``). The command-line interface lives in :mod:`exudyn_mast.cli`; importing this
package does not import Exudyn (``simulate`` and ``SimulationConfig`` are loaded on first use).
"""

from __future__ import annotations

from typing import Any

__all__ = ["simulate", "SimulationConfig", "SimulationResult"]


def __getattr__(name: str) -> Any:
    if name == "simulate":
        from exudyn_mast.run import simulate

        return simulate
    if name == "SimulationConfig":
        from exudyn_mast.config import SimulationConfig

        return SimulationConfig
    if name == "SimulationResult":
        from exudyn_mast.results import SimulationResult

        return SimulationResult
    raise AttributeError(f"module 'exudyn_mast' has no attribute {name!r}")
