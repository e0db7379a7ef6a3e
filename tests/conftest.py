"""Shared fixtures: LAMMPS instances with the tunica plugin, and small systems of cells."""

from __future__ import annotations

import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).parent))  # tests/reference.py, tests/support.py

import support  # noqa: E402,F401  (points TUNICA_INPUTS at this checkout's inputs/)
import tunica  # noqa: E402

QUIET = ["-log", "none", "-screen", "none", "-nocite"]


@pytest.fixture
def lmp_factory():
    """Make LAMMPS instances with the plugin loaded; all are closed after the test."""
    made = []

    def make(*extra):
        lmp = tunica.lammps(cmdargs=QUIET + list(extra))
        made.append(lmp)
        return lmp

    yield make
    for lmp in made:
        lmp.close()


from support import setup_cells  # noqa: E402


@pytest.fixture
def cells():
    return setup_cells
