"""The comparison of Section 4 of the paper: Table 2 regenerated, Eq. (11) errors, figures like 17, 18, 20.

Modules, one concept each:

- :mod:`comparison.paper_data`: the paper's Table 2 figures (``data/paper_table2.json``, cited);
- :mod:`comparison.errors`: Eq. (11) relative error and the 5 % criterion;
- :mod:`comparison.results_reader`: read and validate a simulation results folder;
- :mod:`comparison.table`: the Table 2 rows (paper, analytic, simulation) and their Eq. (11) errors;
- :mod:`comparison.figures`: force against time (like Figure 20), helical angle profile (like 17(a), 18);
- :mod:`comparison.report`: ``table2.md``, ``table2.csv``, ``table2.json`` with provenance;
- :mod:`comparison.run`: all of it end to end (what ``exudyn-mast table2`` runs).
"""

from comparison.errors import CRITERION_PERCENT, relative_error_percent, within_criterion
from comparison.paper_data import load_paper_table2
from comparison.results_reader import SimulationResults, read_results

__all__ = ["CRITERION_PERCENT", "relative_error_percent", "within_criterion", "load_paper_table2",
           "SimulationResults", "read_results"]
