"""Where the compiled plugin lives, and how to make LAMMPS find it.

Kept free of heavy imports: the ``lmp`` launcher of the LAMMPS wheel imports this module
through the ``lammps.plugins`` entry point at every start.
"""

from __future__ import annotations

import ctypes
import os
from pathlib import Path

PLUGIN_NAME = "tunicaplugin.so"
LAWS_NAME = "libtunicalaws.so"


def plugin_dir() -> str:
    """Directory holding ``tunicaplugin.so`` (the ``lammps.plugins`` entry point)."""
    return str(Path(__file__).resolve().parent)


def plugin_path() -> Path:
    """Full path of the compiled LAMMPS plugin."""
    return Path(plugin_dir()) / PLUGIN_NAME


def load_mpi() -> None:
    """Load the MPICH wheel's libmpi globally, so liblammps can resolve its MPI symbols.

    The LAMMPS wheel links libmpi.so.12 but carries no path to it; without this,
    ``lammps.lammps()`` fails with "libmpi.so.12: cannot open shared object file".
    """
    import importlib.metadata as md

    try:
        files = md.files("mpich") or []
    except md.PackageNotFoundError:
        return  # a LAMMPS built without MPI, or a system MPI already on the loader path
    # the versioned library: the wheel's plain libmpi.so is a linker stub, not loadable
    for f in files:
        if f.name.startswith("libmpi.so.") and f.name[len("libmpi.so."):].isdigit():
            ctypes.CDLL(str(f.locate()), mode=ctypes.RTLD_GLOBAL)
            return


def add_to_plugin_path() -> None:
    """Put the plugin directory on LAMMPS_PLUGIN_PATH, which LAMMPS scans when it starts."""
    here = plugin_dir()
    paths = [p for p in os.environ.get("LAMMPS_PLUGIN_PATH", "").split(":") if p]
    if here not in paths:
        os.environ["LAMMPS_PLUGIN_PATH"] = ":".join([here] + paths)
