"""Read and validate a simulation results folder (format fixed in CONTRIBUTING.md, "Simulation").

A folder holds ``summary.json``, a tension history (``timeseries.csv`` as written by
``SimulationResult.write``, or ``tension_downsampled.csv`` in the committed run
``experiments/results/sss1/``) and ``transition_profile.csv``. Anything missing or malformed raises
:class:`analytic.errors.DesignError` with a one-line message naming the file, the key and what is allowed.
"""

from __future__ import annotations

import csv
import json
import math
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from analytic.design import MastDesign, from_dict
from analytic.errors import DesignError

#: the committed SSS-1 run, relative to the repository root
COMMITTED_RUN = Path("experiments") / "results" / "sss1"
SUMMARY_FILE = "summary.json"
TENSION_FILES = ("timeseries.csv", "tension_downsampled.csv")  # first one present is read
PROFILE_FILE = "transition_profile.csv"
TENSION_COLUMNS = ("time_s", "lanyard_tension_N")
ENVELOPE_COLUMNS = ("lanyard_tension_min_N", "lanyard_tension_max_N")  # optional (downsampled history)
PROFILE_COLUMNS = ("arc_length_m", "helical_angle_deg")
SUMMARY_NUMBERS = ("speed_m_per_s", "phase_a_end_s", "phase_c_start_s", "phase_b_min_N", "phase_b_max_N",
                   "phase_b_mean_N", "period_per_bay_s")
ENERGY_NUMBERS = ("lanyard_work_J", "strain_energy_released_J", "dissipated_J", "kinetic_J", "residual_J",
                  "relative_residual")
PROVENANCE_KEYS = ("command", "versions", "wall_time_s", "date")


@dataclass(frozen=True)
class SimulationResults:
    """A validated results folder: the summary as read, the tension history and the phase-B profile."""

    folder: Path
    summary: dict[str, Any]
    design: MastDesign
    tension_file: str
    time_s: np.ndarray
    lanyard_tension_N: np.ndarray
    profile_arc_length_m: np.ndarray
    profile_helical_angle_deg: np.ndarray
    tension_min_N: np.ndarray | None = None  # per-sample min/max of a downsampled history, if given
    tension_max_N: np.ndarray | None = None

    @property
    def phase_a_end_s(self) -> float:
        return float(self.summary["phase_a_end_s"])

    @property
    def phase_c_start_s(self) -> float:
        return float(self.summary["phase_c_start_s"])

    @property
    def phase_b_stats_end_s(self) -> float:
        """End of the window the phase-B statistics use (whole bay periods from phase_a_end_s, optional key
        ``phase_b_stats_end_s``; phase_c_start_s when the summary does not give it)."""
        value = self.summary.get("phase_b_stats_end_s")
        return self.phase_c_start_s if value is None else float(value)

    @property
    def phase_b_min_N(self) -> float:
        return float(self.summary["phase_b_min_N"])

    @property
    def phase_b_max_N(self) -> float:
        return float(self.summary["phase_b_max_N"])

    @property
    def phase_b_mean_N(self) -> float:
        return float(self.summary["phase_b_mean_N"])

    @property
    def has_profile(self) -> bool:
        """False when the simulation wrote transition_profile.csv without rows (no profile in phase B)."""
        return self.profile_arc_length_m.size > 0

    @property
    def files(self) -> tuple[str, ...]:
        return (SUMMARY_FILE, self.tension_file, PROFILE_FILE)

    def phase_b_mean_from_history_N(self) -> float:
        """Time-averaged tension over the phase-B statistics window recomputed from the history file
        (a consistency check of summary.json; a downsampled history gives a slightly different value)."""
        t, f = self.time_s, self.lanyard_tension_N
        inside = (t >= self.phase_a_end_s) & (t <= self.phase_b_stats_end_s)
        tb, fb = t[inside], f[inside]
        if tb.size < 2 or tb[-1] <= tb[0]:
            return float(np.mean(fb))
        return float(np.trapezoid(fb, tb) / (tb[-1] - tb[0]))


# --- errors -----------------------------------------------------------------------------------
def _fail(where: Path | str, message: str) -> None:
    raise DesignError(f"simulation results {str(where)!r}: {message}")


def _number(where: Path, mapping: dict[str, Any], key: str, prefix: str = "") -> float:
    value = mapping.get(key)
    if key not in mapping:
        _fail(where, f"key {prefix + key!r} is missing: allowed a finite number")
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        _fail(where, f"key {prefix + key!r} = {value!r} is invalid: allowed a finite number")
    return float(value)


# --- summary.json -----------------------------------------------------------------------------
def _read_json(path: Path) -> dict[str, Any]:
    if not path.is_file():
        _fail(path, "file is missing (a results folder has summary.json, a tension history and transition_profile.csv)")
    try:
        data = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, UnicodeDecodeError) as exc:
        _fail(path, f"cannot be read: {exc}")
    except json.JSONDecodeError as exc:
        _fail(path, f"is not valid JSON: {exc}")
    if not isinstance(data, dict):
        _fail(path, "is not a JSON object: allowed {\"bays\": ..., \"phase_b_mean_N\": ..., ...}")
    return data


def _check_summary(path: Path, s: dict[str, Any]) -> None:
    bays = s.get("bays")
    if isinstance(bays, bool) or not isinstance(bays, int) or bays < 1:
        _fail(path, f"key 'bays' = {bays!r} is invalid: allowed an integer >= 1")
    if s.get("phase_a_end_s", 0.0) is None or s.get("phase_b_mean_N", 0.0) is None:
        _fail(path, f"phase B was not reached in this run (phase_a_end_s/phase_b_mean_N are null; failure: "
                    f"{s.get('failure')!r}): allowed a run whose transition zone formed")
    values = {k: _number(path, s, k) for k in SUMMARY_NUMBERS}
    if values["speed_m_per_s"] <= 0.0:
        _fail(path, f"key 'speed_m_per_s' = {values['speed_m_per_s']!r} is out of range: allowed > 0")
    if not values["phase_a_end_s"] < values["phase_c_start_s"]:
        _fail(path, f"key 'phase_a_end_s' = {values['phase_a_end_s']!r} is out of range: "
                    f"allowed < phase_c_start_s = {values['phase_c_start_s']!r}")
    end = s.get("phase_b_stats_end_s")
    if end is not None:
        end = _number(path, s, "phase_b_stats_end_s")
        if not values["phase_a_end_s"] < end <= values["phase_c_start_s"] + 1e-9:
            _fail(path, f"key 'phase_b_stats_end_s' = {end!r} is out of range: allowed phase_a_end_s < "
                        f"phase_b_stats_end_s <= phase_c_start_s = {values['phase_c_start_s']!r}")
    lo, mean, hi = values["phase_b_min_N"], values["phase_b_mean_N"], values["phase_b_max_N"]
    if not lo <= mean <= hi:
        _fail(path, f"key 'phase_b_mean_N' = {mean!r} is out of range: allowed phase_b_min_N = {lo!r} "
                    f"<= phase_b_mean_N <= phase_b_max_N = {hi!r}")
    for table, keys in (("energy_balance", ENERGY_NUMBERS), ("provenance", PROVENANCE_KEYS)):
        if not isinstance(s.get(table), dict):
            _fail(path, f"key {table!r} is missing or not an object: allowed {{{', '.join(keys)}}}")
    for key in ENERGY_NUMBERS:
        _number(path, s["energy_balance"], key, prefix="energy_balance.")
    for key in PROVENANCE_KEYS:
        if key not in s["provenance"]:
            _fail(path, f"key 'provenance.{key}' is missing: allowed {{{', '.join(PROVENANCE_KEYS)}}}")
    for table in ("design", "config"):
        if not isinstance(s.get(table), dict):
            _fail(path, f"key {table!r} is missing or not an object: allowed a JSON object")


def _design(path: Path, s: dict[str, Any]) -> MastDesign:
    try:
        return from_dict(s["design"])
    except DesignError as exc:
        _fail(path, f"key 'design' is invalid: {exc}")
        raise  # pragma: no cover  (for type checkers)


# --- CSV files --------------------------------------------------------------------------------
def _read_columns(path: Path, columns: tuple[str, ...], min_rows: int = 2) -> dict[str, np.ndarray]:
    """The named numeric columns of a CSV file with a header row; at least ``min_rows`` finite rows."""
    try:
        with path.open(newline="", encoding="utf-8") as handle:
            rows = list(csv.reader(handle))
    except (OSError, UnicodeDecodeError) as exc:
        _fail(path, f"cannot be read: {exc}")
    if not rows:
        _fail(path, f"is empty: allowed a header with columns {', '.join(columns)} and numeric rows")
    header = [name.strip() for name in rows[0]]
    missing = [c for c in columns if c not in header]
    if missing:
        _fail(path, f"column(s) {', '.join(missing)} missing: allowed a header with {', '.join(columns)}")
    index = [header.index(c) for c in columns]
    body = [r for r in rows[1:] if any(cell.strip() for cell in r)]
    if len(body) < min_rows:
        _fail(path, f"has {len(body)} data row(s): allowed at least {min_rows}")
    out = np.empty((len(body), len(columns)))
    if not body:
        return {c: out[:, j] for j, c in enumerate(columns)}
    for i, row in enumerate(body, start=2):
        for j, k in enumerate(index):
            try:
                out[i - 2, j] = float(row[k])
            except (ValueError, IndexError):
                cell = row[k] if k < len(row) else ""
                _fail(path, f"line {i}, column {columns[j]!r} = {cell!r} is invalid: allowed a finite number")
            if not math.isfinite(out[i - 2, j]):
                _fail(path, f"line {i}, column {columns[j]!r} = {row[k]!r} is invalid: allowed a finite number")
    return {c: out[:, j] for j, c in enumerate(columns)}


def _header(path: Path) -> list[str]:
    with path.open(newline="", encoding="utf-8") as handle:
        return [name.strip() for name in next(csv.reader(handle), [])]


def _envelope(path: Path) -> tuple[np.ndarray | None, np.ndarray | None]:
    if not all(c in _header(path) for c in ENVELOPE_COLUMNS):
        return None, None
    cols = _read_columns(path, ENVELOPE_COLUMNS)
    return cols[ENVELOPE_COLUMNS[0]], cols[ENVELOPE_COLUMNS[1]]


def _tension(folder: Path, s: dict[str, Any]) -> tuple[str, np.ndarray, np.ndarray]:
    name = next((n for n in TENSION_FILES if (folder / n).is_file()), None)
    if name is None:
        _fail(folder, f"no tension history: allowed {' or '.join(TENSION_FILES)} in the folder")
    path = folder / name
    cols = _read_columns(path, TENSION_COLUMNS)
    t, f = cols["time_s"], cols["lanyard_tension_N"]
    if np.any(np.diff(t) < 0.0):
        _fail(path, "column 'time_s' decreases: allowed non-decreasing times")
    inside = (t >= float(s["phase_a_end_s"])) & (t <= float(s["phase_c_start_s"]))
    if not inside.any():
        _fail(path, f"no sample in phase B [{s['phase_a_end_s']}, {s['phase_c_start_s']}] s of summary.json: "
                    f"allowed times overlapping phase B (file covers {t[0]:g}..{t[-1]:g} s)")
    return name, t, f


def read_results(folder: str | Path) -> SimulationResults:
    """Read and validate a simulation results folder; one-line :class:`DesignError` when it is not one."""
    folder = Path(folder)
    if not folder.is_dir():
        _fail(folder, "folder does not exist: allowed a folder written by `exudyn-mast simulate` "
                      "(summary.json, timeseries.csv, transition_profile.csv)")
    summary_path = folder / SUMMARY_FILE
    summary = _read_json(summary_path)
    _check_summary(summary_path, summary)
    design = _design(summary_path, summary)
    tension_file, t, f = _tension(folder, summary)
    profile_path = folder / PROFILE_FILE
    if not profile_path.is_file():
        _fail(profile_path, f"file is missing: allowed columns {', '.join(PROFILE_COLUMNS)}")
    profile = _read_columns(profile_path, PROFILE_COLUMNS, min_rows=0)  # header only: no profile sampled
    low, high = _envelope(folder / tension_file)
    return SimulationResults(folder=folder, summary=summary, design=design, tension_file=tension_file,
                             time_s=t, lanyard_tension_N=f, profile_arc_length_m=profile["arc_length_m"],
                             profile_helical_angle_deg=profile["helical_angle_deg"], tension_min_N=low,
                             tension_max_N=high)


def committed_run_folder() -> Path:
    """Where the committed SSS-1 run is: beside this package (repository root), else the working folder."""
    candidates = [Path(__file__).resolve().parents[1] / COMMITTED_RUN, Path.cwd() / COMMITTED_RUN]
    return next((c for c in candidates if c.is_dir()), candidates[0])


def read_committed_run() -> SimulationResults:
    """The committed SSS-1 run, or a one-line error saying it is absent and what to give instead."""
    folder = committed_run_folder()
    if not folder.is_dir():
        raise DesignError(f"the committed SSS-1 run {str(COMMITTED_RUN)!r} is absent (looked in {str(folder)!r}): "
                          "give --sim-results DIR or --simulate PRESET")
    try:
        return read_results(folder)
    except DesignError as exc:  # e.g. the run is still being written
        raise DesignError(f"the committed SSS-1 run is not usable: {exc} "
                          "(or give --sim-results DIR or --simulate PRESET)") from None
