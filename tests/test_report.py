"""Stretch post-processing: CSV, figure and the comparison with the experiment."""

from __future__ import annotations

import numpy as np
import pytest
from support import SMALL
from support import run_stretch_deck as run_deck
from tunica import experiment
from tunica.scenes.stretch import report


@pytest.fixture(scope="module")
def run(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("report")
    res = run_deck(tmp, "circ", **SMALL)
    return tmp, res


def test_report_writes_csv_png_and_summary(run, capsys):
    tmp, res = run
    prefix = res.out
    assert report.main([prefix, "--png", str(tmp / "fig.png")]) == 0
    out = capsys.readouterr().out
    assert "sigma [kPa] at lambda 1.1" in out and "relative error vs reference" in out
    assert (tmp / "fig.png").stat().st_size > 10_000
    table = np.genfromtxt(f"{prefix}.csv", delimiter=",", names=True, dtype=None,
                          encoding=None)
    np.testing.assert_allclose(table["sigma_kPa"], res.sigma, rtol=1e-12)


def test_summary_against_a_known_reference(run):
    """A reference equal to the model curve scaled by 1.25 gives -20 % everywhere."""
    _, res = run
    ref = experiment.Curve(res.lam, 1.25 * res.sigma, "scaled")
    s = report.summarize(res, ref, lo=1.02, hi=float(res.lam.max()))
    assert s.mean_abs_error == pytest.approx(0.2, rel=1e-9)
    assert s.error_at[1.1] == pytest.approx(-0.2, rel=1e-9)


def test_missing_run_is_an_error(tmp_path, capsys):
    assert report.main([str(tmp_path / "nothing")]) == 2
    assert "ERROR:" in capsys.readouterr().err
