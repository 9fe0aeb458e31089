"""Stowed start: bring the coiled mast to rest before the slider moves (issue 3, item 2).

The static solver cannot start from the coiled state, so the stowed mast is held (slider at rest, top
plate free to turn about the axis) for ``relax_time_s`` with a light viscous drag on every hinge,
near-critical for the 2-5 Hz swing of the coil about the mast axis; then the drag is removed and the
mast is held ``relax_free_time_s`` longer. This stage is left out of the reported series.
"""

from __future__ import annotations

from exudyn_mast.assembly import MastModel
from exudyn_mast.solver_settings import dynamic_settings


def set_drag(model: MastModel, active: bool) -> None:
    for d in model.drags:
        model.mbs.SetObjectParameter(d, "activeConnector", bool(active))


def relax(model: MastModel) -> float:
    """Run the damped hold and the free hold; returns the time at which the slider may start."""
    from analytic.errors import SolverError

    cfg, t = model.config, 0.0
    for duration, drag in ((cfg.relax_time_s, True), (cfg.relax_free_time_s, False)):
        if duration <= 0:
            continue
        set_drag(model, drag)
        ok = model.mbs.SolveDynamic(dynamic_settings(cfg, t, t + duration), updateInitialValues=True)
        if not ok:
            raise SolverError(f"stowed relaxation failed before t = {t + duration:g} s (solver did not converge)")
        t += duration
    set_drag(model, False)
    return t
