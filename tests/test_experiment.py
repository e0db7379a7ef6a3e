"""Experimental reference curves: the shared table and the Demiray closed form."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from support import REPO
from tunica import experiment

#: the project's shared copy of the table, beside the checkout (not part of an install)
SHARED = REPO.parent / "shared" / "data" / experiment.DEFAULT_CSV


def test_demiray_values_quoted_with_the_data():
    # shared/data/README.md: 22.6 kPa at 1.2 and 82.6 kPa at 1.3. With a and b rounded as
    # printed (17.15 kPa, 7.26) the form gives 22.57 and 82.94 kPa: 0.4 % off at 1.3
    assert experiment.demiray_stress(1.2) == pytest.approx(22.6, rel=0.005)
    assert experiment.demiray_stress(1.3) == pytest.approx(82.6, rel=0.005)
    assert experiment.demiray_stress(1.0) == 0.0


def test_packaged_table_and_fit_agree():
    curve = experiment.load_curve()  # the table shipped with the package
    assert len(curve.stretch) == 43
    lam = curve.stretch[(curve.stretch >= 1.2) & (curve.stretch <= 1.33)]
    err = np.abs(experiment.demiray_stress(lam) / curve.at(lam) - 1)
    assert err.max() < 0.10  # "within 10 % for stretch 1.2-1.33"


def test_bad_tables_are_refused(tmp_path):
    bad = tmp_path / "bad.csv"
    bad.write_text("stretch,stress\n1.0,1\n0.9,2\n")
    with pytest.raises(ValueError, match="stretch must start at >= 1 and increase"):
        experiment.load_curve(bad)
    with pytest.raises(FileNotFoundError):
        experiment.load_curve(tmp_path / "missing.csv")


def test_packaged_table_is_the_shared_one():
    """the package data equal the project's shared copy byte for byte, and carry the citation"""
    packaged = experiment.default_csv_path()
    assert packaged.is_file() and Path(experiment.__file__).parent in packaged.parents
    readme = (packaged.parent / "README.md").read_text()
    assert "Holzapfel" in readme and "H2048-H2058" in readme and "digitis" in readme
    if not SHARED.is_file():
        pytest.skip(f"no shared copy at {SHARED} (an install outside the project)")
    assert packaged.read_bytes() == SHARED.read_bytes()


def test_default_reference_is_the_measured_table():
    """a report compares against the measured points on any install, not the Demiray fit"""
    ref = experiment.reference_curve()
    assert "Holzapfel" in ref.label and len(ref.stretch) == 43
