"""tunica: a LAMMPS plugin and workflow for the cell-based model of coronary artery tunica media
(Melnikova, Svitenkov, Hose, Hoekstra, J. R. Soc. Interface 2017).

``tunica.lammps()`` returns a ``lammps.lammps`` instance with the tunica styles loaded;
``tunica.inputs_dir()`` is the folder of the decks (``stretch_circ.in``, ...) and their layers.
The modules: ``lattice`` (HCP samples), ``formats`` (data files, dumps, result tables),
``decks`` (the variables a deck declares), ``runner`` (running a deck), ``models`` (the
parameter sets of the model files), ``measure`` (what the protocols measure), ``trajectory``
(MDAnalysis), ``experiment`` (reference curves), ``plotting``, and one package per scene in
``tunica.scenes``.
"""

from __future__ import annotations

import os
from pathlib import Path

from ._plugin import add_to_plugin_path, load_mpi, plugin_path

__all__ = ["lammps", "plugin_path", "inputs_dir"]
__version__ = "0.1.0"


def lammps(*args, **kwargs):
    """Create a ``lammps.lammps`` instance with the tunica styles available.

    Loads the MPI library the LAMMPS wheel needs and points LAMMPS at the plugin, then passes
    all arguments to ``lammps.lammps`` (e.g. ``cmdargs=["-log", "none", "-screen", "none"]``).
    """
    load_mpi()
    add_to_plugin_path()
    import lammps as _lammps

    return _lammps.lammps(*args, **kwargs)


def inputs_dir() -> Path:
    """The folder of the decks and their include files: ``$TUNICA_INPUTS`` if set, else the copy
    installed with the package (``tunica-inputs`` prints it, ``tunica-inputs --copy DIR``
    copies it)."""
    from ._plugin import inputs_dir as installed

    env = os.environ.get("TUNICA_INPUTS")
    return Path(env).resolve() if env else installed()
