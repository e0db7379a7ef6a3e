"""tunica: a LAMMPS plugin and workflow for the cell-based model of coronary artery tunica media
(Melnikova, Svitenkov, Hose, Hoekstra, J. R. Soc. Interface 2017).

``tunica.lammps()`` returns a ``lammps.lammps`` instance with the tunica styles loaded.
"""

from __future__ import annotations

from ._plugin import add_to_plugin_path, load_mpi, plugin_path

__all__ = ["lammps", "plugin_path"]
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
