"""The shipped Table 2 figures are the ones printed in the paper (checked against the article's text)."""

import re
from pathlib import Path

import pytest

from comparison.paper_data import load_paper_table2

PAPER = Path(__file__).resolve().parents[2].parent / "shared" / "paper" / "coilable_mast_deployment_force.txt"


@pytest.fixture(scope="module")
def table2_text() -> str:
    if not PAPER.is_file():
        pytest.skip(f"paper text not found at {PAPER}")
    text = PAPER.read_text(encoding="utf-8")
    start = text.index("TABLE 2")
    return text[start:start + 400]


def test_every_shipped_figure_is_printed_in_the_papers_table_2(table2_text):
    paper = load_paper_table2()
    for row in paper.rows:
        line = next(ln for ln in table2_text.splitlines() if ln.startswith(row.method))
        numbers = [float(x) for x in re.findall(r"\d+\.\d+", line)]
        if row.range_min_N is None:
            assert numbers == [row.mean_N]
        else:
            assert numbers == [row.range_min_N, row.range_max_N, row.mean_N]


def test_data_file_cites_the_paper_and_has_the_three_methods():
    paper = load_paper_table2()
    assert [r.method for r in paper.rows] == ["Numerical", "Simulation", "Test"]
    assert "Table 2" in paper.citation() and "Coilable Mast" in paper.citation()
    assert paper.numerical.mean_N == 11.808
    assert paper.criterion_percent == 5.0
