"""Results of one deployment run: the series, the phase-B statistics, the energy balance and the
results folder of CONTRIBUTING.md (``summary.json``, ``timeseries.csv``, ``transition_profile.csv``).
"""

from __future__ import annotations

import csv
import datetime
import json
import math
import platform
from dataclasses import dataclass, field
from functools import cached_property
from pathlib import Path
from typing import Any

import numpy as np

from analytic.design import MastDesign, to_dict
from exudyn_mast.config import SimulationConfig
from exudyn_mast.phases import detect_phases, window_stats


class Series:
    """Samples taken every output period (time 0 = slider start)."""

    def __init__(self, n_hinges: int):
        self.n_hinges = n_hinges
        self.cols: dict[str, list] = {k: [] for k in ("time_s", "lanyard_tension_N", "top_plate_position_m",
                                                      "deployed_length_m", "strain_energy_J", "kinetic_energy_J",
                                                      "dissipated_energy_J", "coiled_bays", "deployed_bays")}
        self.theta: list[list[float]] = []
        self.node_angles: list[np.ndarray] = []
        self.first_level: list[list[int] | None] = []

    def append(self, *, time_s, lanyard_tension_N, top_plate_position_m, deployed_length_m, theta, strain, kinetic,
               dissipated, coiled_bays, deployed_bays, node_angles, first_level) -> None:
        for k, v in (("time_s", time_s), ("lanyard_tension_N", lanyard_tension_N),
                     ("top_plate_position_m", top_plate_position_m), ("deployed_length_m", deployed_length_m),
                     ("strain_energy_J", strain), ("kinetic_energy_J", kinetic), ("dissipated_energy_J", dissipated),
                     ("coiled_bays", coiled_bays), ("deployed_bays", deployed_bays)):
            self.cols[k].append(v)
        self.theta.append(list(theta))
        self.node_angles.append(node_angles)
        self.first_level.append(first_level)

    def array(self, name: str) -> np.ndarray:
        return np.asarray(self.cols[name], dtype=float)

    def __len__(self) -> int:
        return len(self.cols["time_s"])


def _versions() -> dict[str, str]:
    import exudyn
    import scipy

    return {"exudyn": exudyn.__version__, "numpy": np.__version__, "scipy": scipy.__version__,
            "python": platform.python_version()}


@dataclass
class SimulationResult:
    design: MastDesign
    config: SimulationConfig
    series: Series
    monitor: Any
    t0: float
    wall_time_s: float
    command: str = ""
    failure: str | None = None
    extra: dict = field(default_factory=dict)

    # --- per-step series (time 0 = slider start) -----------------------------------------------
    @cached_property
    def step_time_s(self) -> np.ndarray:
        return np.asarray(self.monitor.times) - self.t0

    @cached_property
    def step_tension_N(self) -> np.ndarray:
        return np.asarray(self.monitor.tension)

    @cached_property
    def step_plate_m(self) -> np.ndarray:
        return np.asarray(self.monitor.plate)

    @property
    def nominal_period_s(self) -> float:
        """(t - h1)/v: the bay period if every bay deployed fully (local coil mode)."""
        return self.design.travel_per_bay_m / self.config.speed_m_per_s

    @cached_property
    def phases(self) -> dict | None:
        s = self.series
        return detect_phases(s.array("time_s"), s.array("coiled_bays"), self.design.transition_segments,
                             self.nominal_period_s)

    def _lanyard_work_until(self, t: float) -> float:
        ts, f, z = self.step_time_s, self.step_tension_N, self.step_plate_m
        sel = ts <= t
        if sel.sum() < 2:
            return 0.0
        return float(np.sum(0.5 * (f[sel][1:] + f[sel][:-1]) * np.diff(z[sel])))

    def energy_balance(self, start: float, end: float) -> dict[str, float]:
        """Balance over [start, end]: lanyard work = released strain energy - dissipated - kinetic gain."""
        s = self.series
        t = s.array("time_s")
        i0, i1 = int(np.argmin(abs(t - start))), int(np.argmin(abs(t - end)))
        E, K, D = s.array("strain_energy_J"), s.array("kinetic_energy_J"), s.array("dissipated_energy_J")
        work = self._lanyard_work_until(t[i1]) - self._lanyard_work_until(t[i0])
        released = float(E[i0] - E[i1])
        dissipated = float(D[i1] - D[i0])
        kinetic = float(K[i1] - K[i0])
        residual = released - dissipated - kinetic - work
        return {"lanyard_work_J": work, "strain_energy_released_J": released, "dissipated_J": dissipated,
                "kinetic_J": kinetic, "residual_J": residual,
                "relative_residual": residual / released if released else math.nan,
                "start_s": float(t[i0]), "end_s": float(t[i1])}

    @cached_property
    def summary(self) -> dict[str, Any]:
        ph = self.phases
        t = self.series.array("time_s")
        out: dict[str, Any] = {"bays": self.design.number_of_bays, "speed_m_per_s": self.config.speed_m_per_s}
        if ph is None:
            out.update(phase_a_end_s=None, phase_c_start_s=None, phase_b_min_N=None, phase_b_max_N=None,
                       phase_b_mean_N=None, period_per_bay_s=None)
            balance = self.energy_balance(float(t[0]), float(t[-1]))
        else:
            lo, hi, mean = window_stats(self.step_time_s, self.step_tension_N, ph["stats_start_s"], ph["stats_end_s"])
            out.update(phase_a_end_s=ph["phase_a_end_s"], phase_c_start_s=ph["phase_c_start_s"], phase_b_min_N=lo,
                       phase_b_max_N=hi, phase_b_mean_N=mean, period_per_bay_s=ph["period_per_bay_s"])
            balance = self.energy_balance(ph["stats_start_s"], ph["stats_end_s"])
        out["energy_balance"] = balance
        out["energy_balance_whole_run"] = self.energy_balance(float(t[0]), float(t[-1]))
        out["energy_bound_N"] = self.design.energy_bound_N
        out["nominal_period_per_bay_s"] = self.nominal_period_s
        out["phase_b_window_s"] = None if ph is None else [ph["stats_start_s"], ph["stats_end_s"]]
        out["phase_b_whole_periods"] = None if ph is None else ph["whole_periods"]
        out["phase_c_reached"] = False if ph is None else ph["phase_c_reached"]
        if ph is not None:
            bal = balance
            travel = float(np.interp(ph["stats_end_s"], self.step_time_s, self.step_plate_m)
                           - np.interp(ph["stats_start_s"], self.step_time_s, self.step_plate_m))
            out["phase_b_travel_m"] = travel
            out["phase_b_released_per_travel_N"] = bal["strain_energy_released_J"] / travel if travel else None
        deployed = self.series.array("deployed_bays")
        out["fully_deployed_bays_at_phase_c"] = None if ph is None else int(
            deployed[int(np.argmin(abs(t - ph["phase_c_start_s"])))])
        out["top_hinge_angle_phase_b_deg"] = self._top_hinge_angle(ph)
        out["simulated_time_s"] = float(t[-1])
        out["steps"] = int(len(self.step_time_s))
        out["failure"] = self.failure
        out["provenance"] = {"command": self.command, "versions": _versions(), "wall_time_s": self.wall_time_s,
                             "date": datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds")}
        out["design"] = to_dict(self.design)
        out["config"] = self.config.to_dict()
        out.update(self.extra)
        return out

    def _top_hinge_angle(self, ph) -> float | None:
        """Mean helical angle at the top-plate hinge of longeron 0 in phase B (0 deg if fully deployed)."""
        if ph is None:
            return None
        t = self.series.array("time_s")
        sel = np.nonzero((t >= ph["stats_start_s"]) & (t <= ph["stats_end_s"]))[0]
        return float(np.mean([self.series.node_angles[i][-1] for i in sel])) if sel.size else None

    # --- transition-zone profile (paper Figure 18) -----------------------------------------------
    def transition_profile(self) -> tuple[np.ndarray, np.ndarray]:
        """Helical angle against arc length over the transition zone, averaged over phase-B samples."""
        ph = self.phases
        if ph is None:
            return np.array([]), np.array([])
        ne, segs, pitch = self.config.elements_per_bay, self.design.transition_segments, self.design.batten_pitch_m
        t = self.series.array("time_s")
        picks = np.nonzero((t >= ph["stats_start_s"]) & (t <= ph["stats_end_s"]))[0]
        picks = picks[np.linspace(0, len(picks) - 1, min(len(picks), self.config.profile_samples)).astype(int)]
        profiles = []
        for i in picks:
            lv = self.series.first_level[i]
            if lv is None or min(lv) < 0:
                continue
            step = 1 if lv[1] > lv[0] else -1
            idx = lv[0] * ne + step * np.arange(segs * ne + 1)
            profiles.append(self.series.node_angles[i][idx])
        if not profiles:
            return np.array([]), np.array([])
        s = np.arange(segs * ne + 1) * pitch / ne
        return s, np.mean(profiles, axis=0)

    # --- results folder --------------------------------------------------------------------------
    def write(self, out_dir: str | Path) -> Path:
        out = Path(out_dir)
        out.mkdir(parents=True, exist_ok=True)
        (out / "summary.json").write_text(json.dumps(_jsonable(self.summary), indent=2) + "\n", encoding="utf-8")
        s = self.series
        names = ["time_s", "lanyard_tension_N", "top_plate_position_m", "deployed_length_m"]
        hinge_cols = [f"theta_hinge_{i + 1}_deg" for i in range(s.n_hinges)]
        with open(out / "timeseries.csv", "w", newline="", encoding="utf-8") as fh:
            w = csv.writer(fh)
            w.writerow(names + hinge_cols + ["strain_energy_J", "kinetic_energy_J", "dissipated_energy_J"])
            for i in range(len(s)):
                w.writerow([_fmt(s.cols[n][i]) for n in names] + [_fmt(x) for x in s.theta[i]]
                           + [_fmt(s.cols[n][i]) for n in ("strain_energy_J", "kinetic_energy_J", "dissipated_energy_J")])
        arc, theta = self.transition_profile()
        with open(out / "transition_profile.csv", "w", newline="", encoding="utf-8") as fh:
            w = csv.writer(fh)
            w.writerow(["arc_length_m", "helical_angle_deg"])
            for a, b in zip(arc, theta):
                w.writerow([_fmt(a), _fmt(b)])
        return out


def _fmt(x: float) -> str:
    return "nan" if x is None or (isinstance(x, float) and math.isnan(x)) else f"{x:.7g}"


def _jsonable(obj: Any) -> Any:
    if isinstance(obj, dict):
        return {k: _jsonable(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [_jsonable(v) for v in obj]
    if isinstance(obj, (np.floating, float)):
        return None if not math.isfinite(float(obj)) else float(obj)
    if isinstance(obj, np.integer):
        return int(obj)
    return obj
