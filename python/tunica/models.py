"""The parameter sets of the model files (``inputs/models/*.in``), read from their
declarations, so that tests, benchmarks and analyses use the very numbers the decks use::

    models.parameters("table3_wmlc_neohookean")
    # {'kBT_c': 89300.0, 'kBT_x': 1640.0, 'lmax_c': 1.27, 'lmax_x': 1.1, 'C_c': 23.35, ...}

Values are in LAMMPS ``units micro`` (nN, um, kPa), as in the files.
"""

from __future__ import annotations

import os
from pathlib import Path

from . import decks, inputs_dir


def names(inputs: str | os.PathLike | None = None) -> list[str]:
    """The models of the decks (file names in ``inputs/models/`` without ``.in``, except the
    selector itself)."""
    folder = Path(inputs or inputs_dir()) / "models"
    return sorted(p.stem for p in folder.glob("*.in") if p.stem != "select")


def path(model: str, inputs: str | os.PathLike | None = None) -> Path:
    """The file of `model` (a name in models/ or a path), as ``models/select.in`` finds it."""
    file = decks.model_file(model, Path(inputs or inputs_dir()))
    if not file.is_file():
        raise FileNotFoundError(f"model = {model!r}: no file {file} (models: "
                                f"{', '.join(names(inputs))})")
    return file


def declarations(model: str, inputs: str | os.PathLike | None = None) -> dict[str, decks.Param]:
    """The variables the model file declares (coefficients, zcont, frame)."""
    return decks.deck_params(path(model, inputs), inputs=inputs or inputs_dir())


def parameters(model: str, inputs: str | os.PathLike | None = None) -> dict[str, float]:
    """The numeric defaults of a model file: {name: value}."""
    return {name: float(p.default) for name, p in declarations(model, inputs).items()
            if p.kind in ("real", "int")}
