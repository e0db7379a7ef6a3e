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


def launcher_plugin_dir() -> str:
    """The ``lammps.plugins`` entry point: called by the ``lmp`` launcher of the LAMMPS wheel
    (a Python process that starts the LAMMPS executable as its child) before it starts it.

    It records the launcher's pid, so that the plugin in the child stops the run when the
    launcher is killed (tunica_plugin.cpp, follow_the_launcher), and makes the launcher pass
    SIGINT and SIGTERM on to the child instead of dying (or killing it) at once: the child
    then stops at its next step, writes its status, and the launcher exits with its status.
    """
    import signal
    import sys
    import threading

    # `import lammps` calls the entry points too, in any Python process: only the launcher
    # (the console script lmp) is changed
    launcher = os.path.basename(sys.argv[0] if sys.argv else "") in ("lmp", "lmp.exe")
    if launcher and threading.current_thread() is threading.main_thread():
        os.environ["TUNICA_LAUNCHER_PID"] = str(os.getpid())
        for sig in (signal.SIGINT, signal.SIGTERM):
            signal.signal(sig, _forward_to_children)
    return plugin_dir()


def _forward_to_children(signum, frame) -> None:  # noqa: ARG001 (signal handler signature)
    """Send `signum` to the child processes of this process (the LAMMPS executable)."""
    me = os.getpid()
    for entry in os.listdir("/proc"):
        if not entry.isdigit():
            continue
        try:
            with open(f"/proc/{entry}/stat") as f:
                ppid = int(f.read().rsplit(")", 1)[1].split()[1])
        except (OSError, ValueError, IndexError):
            continue
        if ppid == me:
            try:
                os.kill(int(entry), signum)
            except OSError:
                pass


def plugin_path() -> Path:
    """Full path of the compiled LAMMPS plugin."""
    return Path(plugin_dir()) / PLUGIN_NAME


def mpi_library() -> Path | None:
    """The MPICH wheel's libmpi.so.<N>, or None without that wheel (a LAMMPS built without
    MPI, or a system MPI already on the loader path)."""
    import importlib.metadata as md

    try:
        files = md.files("mpich") or []
    except md.PackageNotFoundError:
        return None
    # the versioned library: the wheel's plain libmpi.so is a linker stub, not loadable
    for f in files:
        if f.name.startswith("libmpi.so.") and f.name[len("libmpi.so."):].isdigit():
            return Path(f.locate()).resolve()
    return None


def mpi_libdir() -> str | None:
    """The folder of :func:`mpi_library`, for LD_LIBRARY_PATH."""
    lib = mpi_library()
    return str(lib.parent) if lib else None


def load_mpi() -> None:
    """Load the MPICH wheel's libmpi globally, so liblammps can resolve its MPI symbols.

    The LAMMPS wheel links libmpi.so.12 but carries no path to it; without this,
    ``lammps.lammps()`` fails with "libmpi.so.12: cannot open shared object file".
    """
    lib = mpi_library()
    if lib is not None:
        ctypes.CDLL(str(lib), mode=ctypes.RTLD_GLOBAL)


def inputs_dir() -> Path:
    """The decks and include files installed with the package (what the plugin's LAMMPS
    variable ``tunica_inputs`` names when the deck being run is not in such a folder)."""
    return Path(plugin_dir()) / "inputs"


def add_to_plugin_path() -> None:
    """Put the plugin directory on LAMMPS_PLUGIN_PATH, which LAMMPS scans when it starts."""
    here = plugin_dir()
    paths = [p for p in os.environ.get("LAMMPS_PLUGIN_PATH", "").split(":") if p]
    if here not in paths:
        os.environ["LAMMPS_PLUGIN_PATH"] = ":".join([here] + paths)


def _plugin_library():
    """The loaded plugin library (LAMMPS has loaded it: the same file gives the same handle)."""
    return ctypes.CDLL(str(plugin_path()))


def request_stop() -> None:
    """Ask a LAMMPS run of this process (in another thread) to stop at its next step."""
    _plugin_library().tunica_request_stop()


def clear_stop() -> None:
    """Forget a stop request (before a new run)."""
    _plugin_library().tunica_clear_stop()


def release_guards() -> None:
    """Release the output locks of the runs of this process (after their LAMMPS instance)."""
    _plugin_library().tunica_release_guards()
