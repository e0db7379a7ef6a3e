"""Stent deployment (paper section 4.4, Fig. 10; MODEL.md section 6, scene 5) from Python.

The deck ``inputs/stent.in`` and its layers (``samples/tube.in``, ``protocols/stent/``) do the
simulation; this package draws the strut pattern (:mod:`.pattern`, also the ``tunica-stent
struts`` tool the deck calls), runs the deck (:func:`run`), and reads and analyses what it
writes (:func:`load`, :mod:`.result`; figures in :mod:`.report`)::

    res = stent.run(length=600, rings=1, ring_height=300, out="results/s")   # a short tube
    res.table["stt_max_kPa"], res.stages[2].hoop, res.profile(2)

Every keyword argument is a deck variable (``-var NAME VALUE``), checked against the deck's
declarations before anything runs (``stent.variables()`` lists them).
"""

from __future__ import annotations

import os
import shutil
import sys
from pathlib import Path
from typing import Any, Callable

from ... import decks, inputs_dir, runner
from .pattern import RingLinkPattern, strut_cells
from .result import StentResult, StageState, load

__all__ = ["DECKS", "RingLinkPattern", "StageState", "StentResult", "deck", "load", "run",
           "strut_cells", "variables"]

DECKS = {"stent": "stent.in"}
PROGRESS_PREFIXES = ("stent", "relax:", "samples/tube: generating", "tunica-stent")


def deck(inputs: str | os.PathLike | None = None) -> Path:
    """The deck of the scene."""
    return Path(inputs or inputs_dir()) / DECKS["stent"]


def variables(model: str | None = None, inputs: str | os.PathLike | None = None
              ) -> dict[str, decks.Param]:
    """The deck variables of the stent scene (with those of `model`, default the deck's)."""
    return decks.deck_params(deck(inputs), model=model)


def _print_progress(line: str) -> None:
    if line.startswith(PROGRESS_PREFIXES):
        print("  " + line, flush=True)


def tool_variables(values: dict[str, str]) -> dict[str, str]:
    """Fill in the commands of the tools the deck shells out to when their console scripts
    are not on PATH (tests run from a source tree)."""
    out = dict(values)
    if "lattice_cmd" not in out and shutil.which("tunica-lattice") is None:
        out["lattice_cmd"] = f"{sys.executable} -m tunica.cli_lattice"
    if "stent_cmd" not in out and shutil.which("tunica-stent") is None:
        out["stent_cmd"] = f"{sys.executable} -m tunica.scenes.stent.cli"
    return out


def run(*, nprocs: int = 1, progress: bool | Callable[[str], None] = True,
        inputs: str | os.PathLike | None = None, in_process: bool | None = None,
        lmp: Any = None, cwd: str | os.PathLike | None = None,
        **deck_variables: Any) -> StentResult:
    """Run the stent deployment and return its result.

    Parameters
    ----------
    nprocs : int
        MPI ranks (more than one: an ``mpiexec -n N`` subprocess).
    progress : bool or callable
        True: print the deck's progress lines; a callable gets every line; False: silent.
    inputs : path, optional
        The folder of the decks (default :func:`tunica.inputs_dir`).
    in_process, lmp, cwd
        See :func:`tunica.runner.run_deck`.
    **deck_variables
        Deck variables, e.g. ``length=600, rings=1, out="results/s"``.

    Raises
    ------
    ValueError
        For an unknown variable or a value outside its declared range.
    tunica.runner.LammpsError
        When the deck stops with an ERROR.
    """
    path = deck(inputs)
    params = decks.deck_params(path, model=deck_variables.get("model"))
    values = tool_variables(decks.check_variables(params, deck_variables, path.name))
    on_line = progress if callable(progress) else (_print_progress if progress else None)
    done = runner.run_deck(path, values, nprocs=nprocs, in_process=in_process, lmp=lmp,
                           on_line=on_line, cwd=cwd)
    if done.output is None:
        raise RuntimeError(f"{path.name} did not announce its output prefix")
    out = done.output if cwd is None or done.output.is_absolute() else Path(cwd) / done.output
    result = load(out)
    result.wall = done.wall
    if progress is True:
        print(f"  stent: {result.status}, {done.wall:.1f} s, results in {out}.dat", flush=True)
    return result
