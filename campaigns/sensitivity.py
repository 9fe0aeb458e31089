"""Variance-based (Sobol) sensitivity of F_L to design fields over user-given ranges, with SALib.

Sampling: SALib's scrambled Sobol sequence with Saltelli's cross-sampling (``SALib.sample.sobol``),
``N * (D + 2)`` runs for D inputs (``N * (2 D + 2)`` with second-order indices); N must be a power of 2.
Analysis: ``SALib.analyze.sobol`` (Saltelli 2010 / Jansen estimators) gives first-order S1 and total ST
indices with bootstrap confidence intervals. The runs go through the same campaign store and executors as
a sweep, so a study is resumable and can run on a Dask cluster. Inputs are uniform over their ranges.

Python API::

    campaigns.sobol({"coil_radius_m": (0.07, 0.08), "batten_pitch_m": (0.09, 0.10)}, samples=256, out="out/sobol")
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Callable, Mapping

import numpy as np

from analytic.errors import DesignError, SolverError
from campaigns.campaign import Campaign, plain
from campaigns.executors import check_execution
from campaigns.engine import CampaignResult, run_campaign
from campaigns.parameters import resolve
from campaigns.plots import plot_sobol
from campaigns.runner import build_model
from campaigns.sweep import mode_of


@dataclass
class SobolResult:
    """Indices per input: ``S1``, ``S1_conf``, ``ST``, ``ST_conf`` (and ``S2`` pairs when asked)."""

    indices: dict[str, dict[str, float]]
    second_order: dict[str, float]
    campaign: CampaignResult
    folder: Path

    def to_dict(self) -> dict[str, Any]:
        return plain({"indices": self.indices, "second_order": self.second_order,
                      "runs": len(self.campaign.rows), "failed": len(self.campaign.failed),
                      "wall_time_s": self.campaign.wall_time_s})


def parse_range(text: str, nominal: float | None) -> tuple[float, float]:
    """``LO:HI``, or ``P%`` (nominal +- P percent) -> (lo, hi) with lo < hi."""
    text = text.strip()
    if text.endswith("%"):
        if nominal is None:
            raise DesignError(f"range {text!r}: a percentage needs a design field with a nominal value")
        try:
            pct = float(text[:-1])
        except ValueError:
            raise DesignError(f"range {text!r} is invalid: allowed LO:HI or P%") from None
        lo, hi = sorted((nominal * (1 - pct / 100), nominal * (1 + pct / 100)))
    else:
        parts = text.split(":")
        try:
            lo, hi = (float(p) for p in parts)
        except ValueError:
            raise DesignError(f"range {text!r} is invalid: allowed LO:HI or P%") from None
    if not (math.isfinite(lo) and math.isfinite(hi) and lo < hi):
        raise DesignError(f"range {text!r} is invalid: allowed LO:HI with LO < HI")
    return float(lo), float(hi)


def problem_of(ranges: Mapping[str, tuple[float, float]]) -> dict[str, Any]:
    return {"num_vars": len(ranges), "names": list(ranges), "bounds": [list(map(float, b)) for b in ranges.values()]}


def sobol_campaign(ranges: Mapping[str, tuple[float, float]], *, samples: int, second_order: bool = False,
                   seed: int = 0, design: Any = None, options: Mapping[str, str] | None = None,
                   simulate: bool = False, config: Mapping[str, Any] | None = None,
                   model: Callable[..., Any] | str | None = None) -> tuple[Campaign, dict[str, Any]]:
    """The campaign of a Sobol study (not run) and its SALib problem."""
    from SALib.sample import sobol as sobol_sample

    if not ranges:
        raise DesignError("nothing to vary: give at least one --range FIELD=LO:HI")
    if samples < 2 or samples & (samples - 1):
        raise DesignError(f"--samples {samples} is invalid: allowed a power of 2 (e.g. 256, 1024)")
    mode = mode_of(simulate, model)
    for name in ranges:
        parameter = resolve(name, mode)
        if parameter.type != "float":
            raise DesignError(f"--range {name}: allowed only real-valued fields (it is {parameter.type})")
    runner_model = build_model(mode, design, dict(options or {}), dict(config or {}), model)
    problem = problem_of(ranges)
    x = sobol_sample.sample(problem, samples, calc_second_order=second_order, seed=seed)
    points = tuple(dict(zip(problem["names"], map(float, row))) for row in x)
    study = {"problem": problem, "samples": samples, "second_order": second_order, "seed": seed,
             "sampler": "SALib.sample.sobol"}
    return Campaign("sobol", runner_model, tuple(problem["names"]), points, study), problem


def analyze(problem: dict[str, Any], y: np.ndarray, second_order: bool, seed: int,
            failed: list[dict[str, Any]]) -> tuple[dict[str, dict[str, float]], dict[str, float]]:
    from SALib.analyze import sobol as sobol_analyze

    if failed or not np.all(np.isfinite(y)):
        first = failed[0]["error"] if failed else "non-finite F_L"
        raise SolverError(f"{len(failed)} of {len(y)} runs failed, so the Sobol estimators (which need every "
                          f"run of the Saltelli sample) cannot be formed; first error: {first}. Narrow the "
                          "ranges; the finished runs are kept in the store")
    si = sobol_analyze.analyze(problem, y, calc_second_order=second_order, seed=seed)
    indices = {name: {k: float(si[k][i]) for k in ("S1", "S1_conf", "ST", "ST_conf")}
               for i, name in enumerate(problem["names"])}
    pairs: dict[str, float] = {}
    if second_order:
        names = problem["names"]
        for i in range(len(names)):
            for j in range(i + 1, len(names)):
                pairs[f"{names[i]}*{names[j]}"] = float(si["S2"][i, j])
    return indices, pairs


def sobol(ranges: Mapping[str, tuple[float, float]], *, out: str | Path, samples: int = 256,
          second_order: bool = False, seed: int = 0, design: Any = None, options: Mapping[str, str] | None = None,
          simulate: bool = False, config: Mapping[str, Any] | None = None,
          model: Callable[..., Any] | str | None = None, workers: int | None = None, scheduler: Any = None,
          progress: bool = True) -> SobolResult:
    """Run (or resume) a Sobol study of F_L into ``out``: ``sobol.json``, ``sobol.csv``, ``sobol.png``."""
    check_execution(workers, scheduler)
    campaign, problem = sobol_campaign(ranges, samples=samples, second_order=second_order, seed=seed,
                                       design=design, options=options, simulate=simulate, config=config,
                                       model=model)
    result = run_campaign(campaign, out, workers=workers, scheduler=scheduler, progress=progress)
    indices, pairs = analyze(problem, result.values(), second_order, seed, result.failed)
    sobol_result = SobolResult(indices, pairs, result, Path(out))
    folder = Path(out)
    (folder / "sobol.json").write_text(json.dumps(sobol_result.to_dict(), indent=1) + "\n", encoding="utf-8")
    lines = ["input,S1,S1_conf,ST,ST_conf"]
    lines += [f"{n},{v['S1']},{v['S1_conf']},{v['ST']},{v['ST_conf']}" for n, v in indices.items()]
    (folder / "sobol.csv").write_text("\n".join(lines) + "\n", encoding="utf-8")
    plot_sobol(indices, folder / "sobol.png")
    return sobol_result
