"""Parameter sweeps: a grid over design fields and solver options (or simulation settings), run and plotted.

Python API, the same as ``exudyn-mast sweep``::

    import campaigns
    result = campaigns.sweep(["coil_radius_m=0.06:0.09:7", "twist_rule=per_rod,zero"], out="out/sweep")
    result.values()          # F_L per grid point, NaN where a run failed

Results: ``out/results.csv`` (one row per run), ``out/fl_vs_<field>.png``, ``out/runs/``.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any, Callable, Mapping, Sequence

from analytic.errors import DesignError
from campaigns.campaign import Campaign
from campaigns.executors import check_execution
from campaigns.engine import CampaignResult, run_campaign
from campaigns.grid import Axis, axis_from_values, parse_axis, product
from campaigns.plots import plot_sweep
from campaigns.runner import build_model, check_options


def mode_of(simulate: bool, model: Any) -> str:
    if model is not None and simulate:
        raise DesignError("give either simulate=True or a model function, not both")
    return "function" if model is not None else ("simulate" if simulate else "analytic")


def parse_axes(vary: Sequence[str] | Mapping[str, Sequence[Any]], mode: str) -> list[Axis]:
    """``--vary`` texts, or a mapping name -> values, as grid axes."""
    if isinstance(vary, Mapping):
        axes = [axis_from_values(name, values, mode) for name, values in vary.items()]
    else:
        axes = [parse_axis(text, mode) for text in vary]
    if not axes:
        raise DesignError("nothing to vary: give at least one --vary NAME=START:STOP:N or NAME=V1,V2")
    return axes


def _check_option_values(axes: list[Axis], options: Mapping[str, str] | None) -> None:
    for axis in axes:
        if axis.parameter.kind == "option":
            for value in axis.values:
                check_options({**(options or {}), axis.name: str(value)})


def sweep_campaign(vary: Sequence[str] | Mapping[str, Sequence[Any]], *, design: Any = None,
                   options: Mapping[str, str] | None = None, simulate: bool = False,
                   config: Mapping[str, Any] | None = None,
                   model: Callable[..., Any] | str | None = None) -> tuple[Campaign, list[Axis]]:
    """The campaign of a grid sweep (not run); see :func:`sweep`."""
    mode = mode_of(simulate, model)
    axes = parse_axes(vary, mode)
    runner_model = build_model(mode, design, dict(options or {}), dict(config or {}), model)
    _check_option_values(axes, options)
    points = product(axes)
    study = {"axes": [{"name": a.name, "kind": a.parameter.kind, "values": list(a.values)} for a in axes]}
    return Campaign("sweep", runner_model, tuple(a.name for a in axes), tuple(points), study), axes


def sweep(vary: Sequence[str] | Mapping[str, Sequence[Any]], *, out: str | Path, design: Any = None,
          options: Mapping[str, str] | None = None, simulate: bool = False, config: Mapping[str, Any] | None = None,
          model: Callable[..., Any] | str | None = None, workers: int | None = None, scheduler: Any = None,
          progress: bool = True, plots: bool = True) -> CampaignResult:
    """Run (or resume) a grid sweep into ``out``.

    ``vary``: ``["FIELD=START:STOP:N", "OPTION=A,B", ...]`` or ``{"FIELD": [v1, v2], ...}`` (Cartesian
    product). ``design``: a ``MastDesign`` or preset name (default SSS-1). ``options``: base solver options
    (text, as ``--option``). ``simulate``: run the Exudyn model per point with ``config`` settings.
    ``model``: instead, an importable Python function ``f(inputs: dict) -> float``.
    ``workers``/``scheduler``: see :func:`campaigns.executors.make_executor`.
    """
    check_execution(workers, scheduler)
    campaign, axes = sweep_campaign(vary, design=design, options=options, simulate=simulate, config=config,
                                    model=model)
    result = run_campaign(campaign, out, workers=workers, scheduler=scheduler, progress=progress)
    if plots:
        plot_sweep(result.rows, axes, out)
    return result
