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
    done = runner.run_scene(deck(inputs), deck_variables, progress_prefixes=PROGRESS_PREFIXES,
                            nprocs=nprocs, progress=progress, in_process=in_process, lmp=lmp,
                            cwd=cwd)
    out = done.output
    result = load(out)
    result.wall = done.wall
    if progress is True:
        print(f"  stent: {result.status}, {done.wall:.1f} s, results in {out}.dat", flush=True)
    return result
