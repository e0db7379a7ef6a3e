"""Accuracy presets (inputs/lib/accuracy.in): one variable sets the numerical settings of a
scene, and a variable the user sets wins over the preset."""

from __future__ import annotations

import re

import numpy as np
import pytest

from support import SMALL
from tunica import decks, formats
from tunica.scenes import stretch

#: preset -> (ftol [nN], dlambda), as lib/accuracy.in documents them
PRESETS = {"fast": (30.0, 0.02), "default": (10.0, 0.01), "accurate": (1.0, 0.01)}


def _settings(out) -> tuple[float, float]:
    header = "\n".join(formats.read_table(f"{out}.dat").header)
    ftol = float(re.search(r"ftol (\S+) nN", header).group(1))
    dlambda = float(re.search(r"dlambda (\S+),", header).group(1))
    # every preset: the force-only line search with small steps
    assert "line forcezero dmax 0.5 " in header, header
    return ftol, dlambda


def test_accuracy_is_declared_by_every_stretch_deck():
    for direction in stretch.DIRECTIONS:
        params = decks.deck_params(stretch.deck(direction))
        assert params["accuracy"].default == "default"
        assert params["accuracy"].spec == "fast|default|accurate"


@pytest.mark.parametrize("preset", ["fast", "default", "accurate"])
def test_preset_sets_tolerance_and_increment(tmp_path, preset):
    kw = {} if preset == "default" else {"accuracy": preset}   # default: no variable given
    res = stretch.run("axial", **kw, lambda_max=1.08, out=str(tmp_path / preset),
                      datadir=str(tmp_path / "data"), final_dump=False, **SMALL)
    ftol, dlambda = PRESETS[preset]
    assert _settings(tmp_path / preset) == (ftol, dlambda)
    assert np.allclose(np.diff(res.lam[: 3]), dlambda)
    assert res.status == "finished"


def test_user_variable_wins_over_preset(tmp_path):
    stretch.run("axial", accuracy="fast", ftol=0.5, lambda_max=1.04, out=str(tmp_path / "f"),
                datadir=str(tmp_path / "data"), final_dump=False, **SMALL)
    assert _settings(tmp_path / "f") == (0.5, PRESETS["fast"][1])


def test_unknown_preset_is_an_error_naming_it(tmp_path):
    with pytest.raises(ValueError, match="accuracy"):
        stretch.run("axial", accuracy="quick", out=str(tmp_path / "q"), **SMALL)
