"""Experimental reference curves: the shared table and the Demiray closed form."""

from __future__ import annotations

import numpy as np
import pytest

from tunica import experiment

SHARED = experiment.default_csv_path()


def test_demiray_values_quoted_with_the_data():
    # shared/data/README.md: 22.6 kPa at 1.2 and 82.6 kPa at 1.3. With a and b rounded as
    # printed (17.15 kPa, 7.26) the form gives 22.57 and 82.94 kPa: 0.4 % off at 1.3
    assert experiment.demiray_stress(1.2) == pytest.approx(22.6, rel=0.005)
    assert experiment.demiray_stress(1.3) == pytest.approx(82.6, rel=0.005)
    assert experiment.demiray_stress(1.0) == 0.0


@pytest.mark.skipif(SHARED is None, reason="shared experimental table not present")
def test_shared_table_and_fit_agree():
    curve = experiment.load_curve()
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
