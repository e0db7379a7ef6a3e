"""The curves of the baseline fixtures (tests/fixtures/baseline, written at c33be4f before the
deck and plugin restructure) are reproduced to 1e-9: every column but the wall times."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from support import run_stretch_deck
from tunica import formats

FIXTURES = Path(__file__).parent / "fixtures" / "baseline"
#: the numerical settings the fixtures were made with (the defaults at c33be4f)
AT_C33BE4F = dict(linesearch="quadratic", dmax=2.0, predictor="secant", dlambda=0.02)
SMALL = dict(length=600, width=400, thickness=150, **AT_C33BE4F)
MEDIUM = dict(length=1200, width=800, thickness=320, **AT_C33BE4F)
CASES = {
    "circ_small": ("circumferential", dict(SMALL, ftol=1e-3, lambda_max=1.2)),
    "axial_small": ("axial", dict(SMALL, ftol=1e-3, lambda_max=1.2)),
    # the JKR model file sets its own predictor (affine)
    "jkr_small": ("circumferential", dict({k: v for k, v in SMALL.items() if k != "predictor"},
                                          ftol=1e-2, lambda_max=1.4, model="jkr_sec41")),
    "circ_medium": ("circumferential", dict(MEDIUM, ftol=1e-3, lambda_max=1.3)),
    "axial_medium": ("axial", dict(MEDIUM, ftol=1e-3, lambda_max=1.3)),
}


@pytest.mark.parametrize("name", list(CASES))
def test_baseline_curve_unchanged(tmp_path, name):
    direction, variables = CASES[name]
    run_stretch_deck(tmp_path, name, direction, **variables)
    old = formats.read_table(FIXTURES / f"{name}.dat")
    new = formats.read_table(tmp_path / f"{name}.dat")
    assert new.status == old.status
    for col in old.names:
        if col in ("wall_s", "wall_total_s"):
            continue
        a, b = old[col], new[col]
        scale = np.abs(a[np.isfinite(a)]).max(initial=0.0)
        np.testing.assert_allclose(b, a, rtol=1e-9, atol=1e-9 * max(scale, 1e-300), err_msg=col)
