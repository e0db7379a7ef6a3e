"""Residual stress and opening angles (paper section 4.3, Fig. 9; MODEL.md section 6, scene 4)
from Python.

Two decks: ``inputs/opening_ring.in`` (a ring of media with one axial cut) and
``inputs/opening_strip.in`` (a flat strip, long along the vessel axis), both with the bonds of
the outermost layer (the adventitial side) stronger (``models/residual_outer_layer.in``). Each
relaxes the homogeneous wall (the reference state) and then the wall with the stronger outer
layer, and dumps both states; :func:`load` measures them::

    res = opening.run("ring", outer_increase_c=20, outer_increase_x=20, out="results/r20")
    res.opening                 # opening angle gained [deg] (Chuong & Fung's definition)
    res.final.opening_angle     # the opening angle of the relaxed cut ring [deg]
    res.curvature_change        # of the mid-surface [1/mm]; < 0: bent towards the outer side
    res.estimated()             # the multilayer estimate of both (tunica.scenes.opening.estimate)
    opening.run("strip", relax_by="dynamics", integrator="brownian")   # over-damped dynamics

    python -m tunica.scenes.opening results/opening_ring   # the same numbers from a deck run

doc/scenes_opening.md has the definitions, the numbers and the pictures. Every keyword argument
of :func:`run` is a deck variable (``-var NAME VALUE``), checked
against the declarations of the deck's layers before anything runs.
"""

from __future__ import annotations

import os
from pathlib import Path
from typing import Any, Callable

from ... import decks, inputs_dir, runner
from .measure import fit_circle, opening_angle, signed_curvature
from . import estimate
from .result import (OpeningResult, WallState, energy_trace, load, measure_frame,
                     measure_state)

__all__ = ["DECKS", "GEOMETRIES", "OpeningResult", "WallState", "deck", "energy_trace",
           "estimate", "fit_circle", "load",
           "measure_frame", "measure_state", "opening_angle", "run", "signed_curvature",
           "variables"]

DECKS = {"ring": "opening_ring.in", "strip": "opening_strip.in"}
GEOMETRIES = tuple(DECKS)
PROGRESS_PREFIXES = ("opening", "relax:", "models/residual", "samples/", "STOP:")


def deck(geometry: str = "ring", inputs: str | os.PathLike | None = None) -> Path:
    """The deck of a geometry ("ring" or "strip")."""
    if geometry not in DECKS:
        raise ValueError(f"geometry = {geometry!r} must be one of {GEOMETRIES}")
    return Path(inputs or inputs_dir()) / DECKS[geometry]


def variables(geometry: str = "ring", model: str | None = None,
              inputs: str | os.PathLike | None = None) -> dict[str, decks.Param]:
    """The deck variables of a scene (with those of `model`, default the deck's)."""
    return decks.deck_params(deck(geometry, inputs), model=model)


def run(geometry: str = "ring", *, nprocs: int = 1,
        progress: bool | Callable[[str], None] = True, inputs: str | os.PathLike | None = None,
        in_process: bool | None = None, lmp: Any = None, **deck_variables: Any
        ) -> OpeningResult:
    """Run a residual-stress scene and measure it.

    Parameters
    ----------
    geometry : {"ring", "strip"}
        The deck: opening_ring.in or opening_strip.in.
    nprocs : int
        MPI ranks (more than one: an ``mpiexec -n N`` subprocess).
    progress : bool or callable
        True: print the deck's progress lines; a callable gets every line; False: silent.
    inputs : path, optional
        The folder of the decks (default :func:`tunica.inputs_dir`).
    in_process, lmp
        See :func:`tunica.runner.run_deck`.
    **deck_variables
        Deck variables, e.g. ``outer_increase_c=20, angle=90, out="results/r"``.

    Raises
    ------
    ValueError
        For an unknown variable or a value outside its declared range.
    tunica.runner.LammpsError
        When the deck stops with an ERROR (e.g. a relaxation that does not converge).
    """
    done = runner.run_scene(deck(geometry, inputs), deck_variables,
                            progress_prefixes=PROGRESS_PREFIXES, nprocs=nprocs,
                            progress=progress, in_process=in_process, lmp=lmp)
    result = load(done.output)
    if progress is True:
        print(f"  {geometry}: {summary(result)}; {done.wall:.1f} s", flush=True)
    return result


def summary(result: OpeningResult) -> str:
    """One line: the increases, the angles and curvatures of a run."""
    unit = "steps" if result.relax_by == "dynamics" else "iterations"
    text = (f"outer layer +{result.increase_c:.3g} % kBT_c, +{result.increase_x:.3g} % kBT_x, "
            f"{result.cells} cells: curvature {result.reference.curvature:.4g} -> "
            f"{result.final.curvature:.4g} 1/mm (relaxed by {result.relax_by}, "
            f"{int(result.iterations.sum())} {unit})")
    if result.geometry == "ring":
        text += (f", opening angle {result.reference.opening_angle:.3f} -> "
                 f"{result.final.opening_angle:.3f} deg (opening {result.opening:+.3f} deg)")
    return text
