"""Uniaxial stretch tests (paper section 4.1; MODEL.md section 6, scene 1) from Python.

The protocol lives in the decks ``inputs/stretch_circ.in`` and ``inputs/stretch_axial.in`` and
their layers; this package runs them (:func:`run`) and reads what they write (:func:`load`). A
deck run and :func:`run` with the same variables give the same curve::

    lmp -in inputs/stretch_circ.in -var ftol 1 -var out results/c        # from the shell
    stretch.run("circumferential", ftol=1, out="results/c")               # the same, in Python

Every keyword argument is a deck variable (``-var NAME VALUE``); the names, defaults and
ranges are those the decks declare (``stretch.variables("axial")`` lists them), and a value
outside its range raises ValueError before anything runs. Any model works, with its own
coefficients as variables::

    res = stretch.run("axial", model="jkr_sec41", outdir="results/jkr")
    res.status, res.lambda_rupture, res.lambda_peak, res.sigma_peak, res.n_broken
    stretch.run("circumferential", kBT_c=9.0e4, out="results/kbt")

Outputs (paths relative to the working directory, as for a deck run): ``<out>.dat`` (one row
per increment, written as it goes), ``<out>.log`` (the LAMMPS log).
"""

from __future__ import annotations

import os
from pathlib import Path
from typing import Any, Callable

from ... import decks, inputs_dir, runner
from .result import ENDED, StretchResult, accuracy_errors, load, parse_log

__all__ = ["DECKS", "DIRECTIONS", "ENDED", "StretchResult", "deck", "load", "parse_log", "run",
           "variables"]

DECKS = {"circumferential": "stretch_circ.in", "axial": "stretch_axial.in"}
DIRECTIONS = tuple(DECKS)
PROGRESS_PREFIXES = ("stretch ", "relax:", "STOP:", "samples/strip: generating")


def deck(direction: str = "circumferential", inputs: str | os.PathLike | None = None) -> Path:
    """The deck of a pull direction."""
    if direction not in DECKS:
        raise ValueError(f"direction = {direction!r} must be one of {DIRECTIONS}")
    return Path(inputs or inputs_dir()) / DECKS[direction]


def variables(direction: str = "circumferential", model: str | None = None,
              inputs: str | os.PathLike | None = None) -> dict[str, decks.Param]:
    """The deck variables of a stretch test (with those of `model`, default the deck's)."""
    return decks.deck_params(deck(direction, inputs), model=model)


def run(direction: str = "circumferential", *, nprocs: int = 1,
        progress: bool | Callable[[str], None] = True, inputs: str | os.PathLike | None = None,
        in_process: bool | None = None, lmp: Any = None, timeout: float | None = None,
        **deck_variables: Any) -> StretchResult:
    """Run a stretch test and return its curve.

    Parameters
    ----------
    direction : {"circumferential", "axial"}
        The pull (deck stretch_circ.in or stretch_axial.in).
    nprocs : int
        MPI ranks (more than one: an ``mpiexec -n N`` subprocess).
    progress : bool or callable
        True: print the deck's progress lines (relaxation, one per increment, the stop); a
        callable gets every line LAMMPS prints instead; False: silent.
    inputs : path, optional
        The folder of the decks (default :func:`tunica.inputs_dir`).
    in_process, lmp, timeout
        See :func:`tunica.runner.run_deck` (timeout [s]: the run is stopped as by Ctrl-C, its
        table keeps the finished increments, then LammpsError).
    **deck_variables
        Deck variables, e.g. ``length=600, ftol=0.5, model="jkr_sec41", out="results/c"``.

    Raises
    ------
    ValueError
        For an unknown variable or a value outside its declared range.
    tunica.runner.LammpsError
        When the deck stops with an ERROR.
    """
    done = runner.run_scene(deck(direction, inputs), deck_variables,
                            progress_prefixes=PROGRESS_PREFIXES, nprocs=nprocs,
                            progress=progress, in_process=in_process, lmp=lmp,
                            timeout=timeout)
    result = load(done.output)
    if progress is True:
        print(f"  {direction}: {result.status}, {len(result)} increments, {done.wall:.1f} s, "
              f"results in {done.output}.dat", flush=True)
    return result
