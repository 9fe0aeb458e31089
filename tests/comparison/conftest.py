"""Fixtures of the comparison tests (the synthetic results folder is described in synthetic.py)."""

from pathlib import Path

import pytest

from tests.comparison.synthetic import write_synthetic_results


@pytest.fixture
def synthetic_results(tmp_path: Path) -> Path:
    """A SYNTHETIC results folder (test input, not a physics result) in tmp_path."""
    folder = tmp_path / "synthetic_results"
    write_synthetic_results(folder)
    return folder
