"""A new scene is new files only: tests/scenes/relax_strip.in is built from the layers of
inputs/ without touching them, runs through the same runner, and Python knows its variables
from the declarations of those layers."""

from __future__ import annotations

from pathlib import Path

import pytest

from support import SMALL
from tunica import decks, formats, runner

SCENE = Path(__file__).parent / "scenes" / "relax_strip.in"


@pytest.mark.parametrize("model", ["table3_wmlc_neohookean", "jkr_sec41"])
def test_minimal_scene_runs(tmp_path, model):
    params = decks.deck_params(SCENE, model=model)
    assert {"out", "length", "model", "ftol", "prescale", "skin"} <= set(params)
    assert "dlambda" not in params  # no stretch protocol in this scene
    values = decks.check_variables(params, {**SMALL, "model": model, "ftol": 0.01,
                                            "out": tmp_path / "relax",
                                            "datadir": tmp_path / "data"})
    run = runner.run_deck(SCENE, values)
    assert run.output == tmp_path / "relax" and run.log is not None
    table = formats.read_table(tmp_path / "relax.dat")
    assert table.status == "finished" and len(table) == 1
    assert table["cells"][0] == 90
    assert 0 < table["fmax_nN"][0] <= 0.01


def test_minimal_scene_errors_name_the_variable(tmp_path):
    with pytest.raises(runner.LammpsError, match=r"deck variable skin = -1 must lie in "
                                                 r"\(0,inf\)"):
        runner.run_deck(SCENE, {**SMALL, "skin": -1, "out": tmp_path / "bad",
                                "datadir": tmp_path / "data"})
