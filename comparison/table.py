"""The rows of Table 2 (phase-B deployment force) and their Eq. (11) errors.

Rows: the paper's three (numerical, simulation, test; Section 4.3), this project's numerical F_L from
:func:`analytic.solve` (default options, then each option combination asked for), and this project's
simulation (phase-B range and mean from a results folder). Every row's mean is compared by Eq. (11) with
every numerical row other than itself, and marked against the paper's 5 % criterion.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

from analytic.design import MastDesign
from comparison.errors import CRITERION_PERCENT, relative_error_percent, within_criterion
from comparison.paper_data import PaperTable2
from comparison.results_reader import SimulationResults

if TYPE_CHECKING:
    from analytic.solver import TransitionZoneSolution


@dataclass(frozen=True)
class Table2Row:
    """One method's phase-B force: range (None for a numerical value) and average, and where it came from."""

    id: str
    method: str
    origin: str  # "paper" or "this project"
    source: str  # where the numbers came from, in words
    mean_N: float
    range_min_N: float | None = None
    range_max_N: float | None = None
    numerical: bool = False  # a reference of Eq. (11)
    options: dict[str, Any] | None = None  # solver options of a project numerical row

    @property
    def label(self) -> str:
        return f"{self.method} ({self.origin})"


@dataclass(frozen=True)
class ErrorCell:
    """Eq. (11) error of ``row_id``'s mean against the numerical row ``reference_id``."""

    row_id: str
    reference_id: str
    percent: float
    within_criterion: bool


@dataclass(frozen=True)
class NumericalRun:
    """One call of the analytic solver: the option text asked for and the solution it returned, or the
    one-line reason why it has none (``analytic.NoRootError`` for an option combination)."""

    option_text: dict[str, str]
    solution: TransitionZoneSolution | None  # None when not solved
    failure: str | None = None

    @property
    def name(self) -> str:
        return ", ".join(f"{k}={v}" for k, v in self.option_text.items()) or "default options"


@dataclass(frozen=True)
class Table2:
    rows: tuple[Table2Row, ...]
    errors: tuple[ErrorCell, ...]
    criterion_percent: float = CRITERION_PERCENT
    notes: tuple[str, ...] = field(default_factory=tuple)

    @property
    def references(self) -> tuple[Table2Row, ...]:
        return tuple(r for r in self.rows if r.numerical)

    def row(self, row_id: str) -> Table2Row:
        return next(r for r in self.rows if r.id == row_id)

    def error(self, row_id: str, reference_id: str) -> ErrorCell | None:
        return next((e for e in self.errors if e.row_id == row_id and e.reference_id == reference_id), None)


def solve_numerical(design: MastDesign, option_sets: list[dict[str, str]]) -> list[NumericalRun]:
    """F_L of the analytic method for the default options and each option combination (CLI text)."""
    import analytic

    runs = [NumericalRun({}, analytic.solve(design))]  # the default must solve: its error stops the report
    for text in option_sets:
        options = analytic.SolverOptions.from_strings(dict(text))
        try:
            runs.append(NumericalRun(dict(text), analytic.solve(design, options)))
        except analytic.NoRootError as exc:  # reported beside the table, not a row
            runs.append(NumericalRun(dict(text), None, str(exc)))
    return runs


def paper_rows(paper: PaperTable2) -> list[Table2Row]:
    return [Table2Row(id=r.id, method=r.method, origin="paper", source=f"paper (comparison/data/paper_table2.json), {r.where}",
                      mean_N=r.mean_N, range_min_N=r.range_min_N, range_max_N=r.range_max_N,
                      numerical=r.id == "paper_numerical") for r in paper.rows]


def numerical_rows(runs: list[NumericalRun], design: MastDesign) -> list[Table2Row]:
    rows = []
    for i, run in enumerate(runs):
        if run.solution is None:
            continue
        row_id = "project_numerical" if i == 0 else f"project_numerical_{i}"
        method = "Numerical" if i == 0 else f"Numerical [{run.name}]"
        options = run.solution.to_dict().get("options")
        rows.append(Table2Row(id=row_id, method=method, origin="this project", numerical=True,
                              source=f"analytic.solve(design {design.name!r}, {run.name})",
                              mean_N=float(run.solution.lanyard_tension_N), options=options))
    return rows


def simulation_row(sim: SimulationResults, where: str) -> Table2Row:
    return Table2Row(id="project_simulation", method="Simulation (Exudyn)", origin="this project",
                     source=f"{where}: summary.json phase_b_min_N, phase_b_max_N, phase_b_mean_N",
                     mean_N=sim.phase_b_mean_N, range_min_N=sim.phase_b_min_N, range_max_N=sim.phase_b_max_N)


def eq11_errors(rows: list[Table2Row], criterion_percent: float = CRITERION_PERCENT) -> list[ErrorCell]:
    """Eq. (11) for every row against every numerical row other than itself."""
    cells = []
    for ref in (r for r in rows if r.numerical):
        for row in rows:
            if row.id != ref.id:
                pct = relative_error_percent(row.mean_N, ref.mean_N)
                cells.append(ErrorCell(row.id, ref.id, pct, within_criterion(pct, criterion_percent)))
    return cells


def build_table2(paper: PaperTable2, runs: list[NumericalRun], design: MastDesign,
                 sim: SimulationResults | None = None, sim_where: str = "") -> Table2:
    """Table 2 with the paper's rows, this project's numerical rows and (if given) its simulation row."""
    rows = paper_rows(paper) + numerical_rows(runs, design)
    if sim is not None:
        rows.append(simulation_row(sim, sim_where or str(sim.folder)))
    crit = paper.criterion_percent
    notes = tuple(f"Numerical [{r.name}]: not solved: {r.failure}" for r in runs if r.solution is None)
    return Table2(rows=tuple(rows), errors=tuple(eq11_errors(rows, crit)), criterion_percent=crit, notes=notes)
