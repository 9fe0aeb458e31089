"""The Table 2 report end to end: pick the simulation results, solve the analytic F_L, build, draw, write.

This is what ``exudyn-mast table2`` runs (:mod:`exudyn_mast.cli.table2` only parses the command line).
"""

from __future__ import annotations

import inspect
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from analytic.design import MastDesign, to_dict
from analytic.errors import DesignError, MastError, SolverError
from analytic.presets import load_preset
from comparison import figures
from comparison.paper_data import load_paper_table2
from comparison.report import Provenance, paper_check, simulation_extra, write_report
from comparison.results_reader import SimulationResults, committed_run_folder, read_committed_run, read_results
from comparison.table import Table2, build_table2, solve_numerical

FIGURE_FILES = {
    "force.png": "lanyard tension against time, phases A/B/C shaded, numerical F_L lines, paper phase-B "
                 "bands, energy bound (like paper Figure 20)",
    "profile.png": "helical angle against arc length over the transition zone, analytic beside the "
                   "simulation's phase-B profile (like paper Figures 17(a) and 18)",
}


@dataclass(frozen=True)
class SimulationChoice:
    results: SimulationResults
    how: str  # "committed run" | "--sim-results" | "--simulate PRESET"
    is_default: bool


@dataclass(frozen=True)
class Table2Report:
    table: Table2
    provenance: Provenance
    paths: dict[str, Path]
    simulation: SimulationResults
    solutions: list[Any]


def simulate_preset(preset: str, out_dir: Path, settings: dict[str, str] | None = None,
                    command: str = "") -> SimulationResults:
    """Run the Exudyn simulation of a preset (imported lazily), write it under ``out_dir`` and read it back.

    ``settings`` (``--sim-set NAME=VALUE``) change fields of the default ``exudyn_mast.SimulationConfig``.
    """
    design = load_preset(preset)
    try:
        import exudyn_mast
        from exudyn_mast.config import parse_config_value
        from exudyn_mast.presets import preset_config_overrides
        simulate, config_class = exudyn_mast.simulate, exudyn_mast.SimulationConfig
    except (ImportError, AttributeError) as exc:
        raise MastError(f"--simulate {preset}: the Exudyn simulation is not available ({exc})") from None
    changes = {**preset_config_overrides(preset),
               **{k: parse_config_value(k, v) for k, v in (settings or {}).items()}}
    config = config_class(**changes)
    folder = Path(out_dir) / f"simulation_{preset}"
    takes_command = "command" in inspect.signature(simulate).parameters
    try:
        result = simulate(design, config, command=command) if takes_command else simulate(design, config)
    except SolverError as exc:  # keep what was computed, then report in one line
        partial = getattr(exc, "result", None)
        if partial is not None:
            partial.write(folder)
            raise SolverError(f"{exc} (partial run written to {folder})") from None
        raise
    result.write(folder)
    return read_results(folder)


def choose_simulation(sim_results: str | Path | None, simulate: str | None, out_dir: Path,
                      sim_settings: dict[str, str] | None = None, command: str = "") -> SimulationChoice:
    if sim_results is not None and simulate is not None:
        raise MastError("give either --sim-results DIR or --simulate PRESET, not both")
    if sim_settings and simulate is None:
        raise DesignError("--sim-set is allowed only with --simulate PRESET")
    if simulate is not None:
        how = " ".join([f"--simulate {simulate}"] + [f"--sim-set {k}={v}" for k, v in (sim_settings or {}).items()])
        return SimulationChoice(simulate_preset(simulate, out_dir, sim_settings, command), how, False)
    if sim_results is not None:
        return SimulationChoice(read_results(sim_results), "--sim-results", False)
    return SimulationChoice(read_committed_run(), "committed run", True)


def _display(path: Path) -> str:
    """A path as the user would type it: relative to the working folder when inside it."""
    try:
        return str(Path(path).resolve().relative_to(Path.cwd().resolve()))
    except ValueError:
        return str(path)


def _end_note(summary: dict) -> str:
    """One sentence if the simulation ended before phase C (stopped or failed), else ''."""
    if summary.get("phase_c_reached", True) and not summary.get("failure"):
        return ""
    why = summary.get("failure") or "it ended before its coil was used up"
    window = summary.get("phase_b_window_s") or [None, float("nan")]
    return (f"The run ended before phase C ({why}); its phase-B figures cover "
            f"{summary.get('phase_b_whole_periods')} whole bay periods up to {window[1]:.2f} s")


def _design_note(design: MastDesign) -> str:
    same = to_dict(design) == to_dict(load_preset("sss1"))
    tail = "identical to the embedded preset sss1" if same else "differs from the embedded preset sss1"
    return f"{design.name!r} as stored in the simulation's summary.json ({tail}); the numerical rows solve it"


def table2_report(out_dir: str | Path, command: str, sim_results: str | Path | None = None,
                  simulate: str | None = None, option_sets: list[dict[str, str]] | None = None,
                  sim_settings: dict[str, str] | None = None) -> Table2Report:
    """Build Table 2 and write the report files and figures into ``out_dir``."""
    out = Path(out_dir)
    from analytic import SolverOptions

    for text in option_sets or []:  # bad --option text fails before a (slow) --simulate run
        SolverOptions.from_strings(dict(text))
    choice = choose_simulation(sim_results, simulate, out, sim_settings, command)
    sim, design, paper = choice.results, choice.results.design, load_paper_table2()
    runs = solve_numerical(design, list(option_sets or []))
    folder = _display(committed_run_folder() if choice.is_default else sim.folder)
    table = build_table2(paper, runs, design, sim, sim_where=f"simulation results {folder}")
    default = runs[0].solution
    out.mkdir(parents=True, exist_ok=True)
    figures.save(figures.force_figure(sim, table, paper, design.energy_bound_N), out / "force.png")
    figures.save(figures.profile_figure(default, sim, design), out / "profile.png")
    prov = Provenance(command=command, sim_folder=folder, sim_is_default=choice.is_default, sim_how=choice.how,
                      sim_summary_provenance=dict(sim.summary.get("provenance", {})), design_name=design.name,
                      design_note=_design_note(design), sim_end_note=_end_note(sim.summary))
    extra = {
        "design": to_dict(design),
        "numerical": [{"options_asked": r.option_text, "failure": r.failure,
                       "solution": None if r.solution is None else r.solution.to_dict()} for r in runs],
        "energy": {"bound_N": design.energy_bound_N, "bound_from_solve_N": float(default.energy_bound_N),
                   "strain_energy_per_bay_J": design.strain_energy_released_per_bay_J,
                   "travel_per_bay_m": design.travel_per_bay_m,
                   "simulation": dict(sim.summary["energy_balance"])},
        "paper_check": paper_check(paper),
        "paper_source": paper.source,
        "figures": FIGURE_FILES,
        **simulation_extra(sim),
    }
    paths = write_report(out, table, prov, extra)
    paths.update({name: out / name for name in FIGURE_FILES})
    return Table2Report(table=table, provenance=prov, paths=paths, simulation=sim,
                        solutions=[r.solution for r in runs if r.solution is not None])
