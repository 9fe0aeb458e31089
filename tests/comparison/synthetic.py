"""``write_synthetic_results`` writes a SYNTHETIC simulation results folder in the CONTRIBUTING.md format: test
input for the reader and the report, made up here, NOT a physics result. Its summary's phase-B range and
mean are computed from the synthetic tension history it writes, so summary and history agree.
"""

from __future__ import annotations

import csv
import json
from pathlib import Path

import numpy as np

from analytic.design import to_dict
from analytic.presets import load_preset

PHASE_A_END_S, PHASE_C_START_S, END_S = 6.0, 40.0, 46.0


def write_synthetic_results(folder: Path, tension_file: str = "timeseries.csv") -> dict:
    """A made-up results folder (labelled synthetic in its provenance); returns the summary written."""
    design = load_preset("sss1")
    speed = 0.03
    period = design.travel_per_bay_m / speed
    t = np.linspace(0.0, END_S, 921)
    tension = 10.5 + 1.2 * np.sin(2 * np.pi * t / period) + 0.4 * np.sin(6 * np.pi * t / period)
    tension[t < PHASE_A_END_S] *= t[t < PHASE_A_END_S] / PHASE_A_END_S
    stats_end = PHASE_A_END_S + np.floor((PHASE_C_START_S - PHASE_A_END_S) / period) * period  # whole bays
    inside = (t >= PHASE_A_END_S) & (t <= stats_end)
    tb, fb = t[inside], tension[inside]
    summary = {
        "bays": design.number_of_bays, "speed_m_per_s": speed,
        "phase_a_end_s": PHASE_A_END_S, "phase_c_start_s": PHASE_C_START_S,
        "phase_b_min_N": float(fb.min()), "phase_b_max_N": float(fb.max()),
        "phase_b_mean_N": float(np.trapezoid(fb, tb) / (tb[-1] - tb[0])),
        "period_per_bay_s": period, "phase_b_stats_end_s": float(stats_end),
        "energy_balance": {"lanyard_work_J": 4.1, "strain_energy_released_J": 4.3, "dissipated_J": 0.15,
                           "kinetic_J": 0.01, "residual_J": 0.04, "relative_residual": 0.0093},
        "provenance": {"command": "SYNTHETIC test fixture (not a simulation)", "versions": {"exudyn": "none"},
                       "wall_time_s": 0.0, "date": "2026-01-01T00:00:00+00:00"},
        "design": to_dict(design), "config": {"synthetic": True},
    }
    folder.mkdir(parents=True, exist_ok=True)
    (folder / "summary.json").write_text(json.dumps(summary, indent=2), encoding="utf-8")
    with (folder / tension_file).open("w", newline="") as handle:
        w = csv.writer(handle)
        if tension_file == "timeseries.csv":  # as SimulationResult.write
            cols = ["time_s", "lanyard_tension_N", "top_plate_position_m", "deployed_length_m"]
            cols += [f"theta_hinge_{k}_deg" for k in range(1, 6)]
            cols += ["strain_energy_J", "kinetic_energy_J", "dissipated_energy_J"]
            w.writerow(cols)
            for ti, fi in zip(t, tension):
                w.writerow([repr(float(ti)), repr(float(fi)), speed * ti, speed * ti] + [0.0] * 8)
        else:  # as the committed run's tension_downsampled.csv (block mean, min, max)
            w.writerow(["time_s", "lanyard_tension_N", "lanyard_tension_min_N", "lanyard_tension_max_N",
                        "top_plate_position_m"])
            for ti, fi in zip(t, tension):
                w.writerow([repr(float(ti)), repr(float(fi)), repr(float(fi) - 0.3), repr(float(fi) + 0.3), speed * ti])
    s = np.linspace(0.0, 4 * design.batten_pitch_m, 41)
    theta = design.theta_coil_deg * np.clip(1.0 - s / (3.2 * design.batten_pitch_m), 0.0, 1.0)
    with (folder / "transition_profile.csv").open("w", newline="") as handle:
        w = csv.writer(handle)
        w.writerow(["arc_length_m", "helical_angle_deg"])
        w.writerows([[repr(float(a)), repr(float(b))] for a, b in zip(s, theta)])
    return summary
