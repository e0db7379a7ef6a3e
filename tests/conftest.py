"""Shared fixtures: LAMMPS instances with the tunica plugin, and small systems of cells."""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import pytest

sys.path.insert(0, str(Path(__file__).parent))  # tests/reference.py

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


def setup_cells(lmp, positions, radii, bonds=(), reference=None, box=None, boundary="f f f",
                atom_types=None, newton="on"):
    """Create cells (bpm/sphere) at `positions` [um] with `radii` [um] in a running instance.

    `bonds` are (i, j) 0-based pairs of bond type 1; `reference` [um] defaults to `positions`.
    """
    positions = np.asarray(positions, float)
    n = len(positions)
    radii = np.broadcast_to(np.asarray(radii, float), (n,))
    reference = positions if reference is None else np.asarray(reference, float)
    types = np.ones(n, int) if atom_types is None else np.asarray(atom_types, int)
    if box is None:
        lo = positions.min(axis=0) - 4 * radii.max()
        hi = positions.max(axis=0) + 4 * radii.max()
    else:
        lo, hi = np.asarray(box[0], float), np.asarray(box[1], float)
    cmds = [
        "units micro",
        "atom_style bpm/sphere",
        f"boundary {boundary}",
        f"newton {newton}",
        "atom_modify map array",
        "fix Reference all property/atom d2_xref 3 i_layer ghost yes",
        f"region box block {lo[0]} {hi[0]} {lo[1]} {hi[1]} {lo[2]} {hi[2]}",
        f"create_box {types.max()} box bond/types 1 extra/bond/per/atom 16 "
        "extra/special/per/atom 64",
        "special_bonds lj/coul 1 1 1",
        "comm_modify cutoff 400",
    ]
    for c in cmds:
        lmp.command(c)
    for k in range(n):
        x, y, z = positions[k]
        lmp.command(f"create_atoms {types[k]} single {float(x)!r} {float(y)!r} {float(z)!r} units box")
    for k in range(n):
        xr, yr, zr = reference[k]
        lmp.command(f"set atom {k + 1} diameter {float(2 * radii[k])!r} density 1.0 "
                    f"d2_xref[1] {float(xr)!r} d2_xref[2] {float(yr)!r} d2_xref[3] {float(zr)!r}")
    for i, j in bonds:
        lmp.command(f"create_bonds single/bond 1 {i + 1} {j + 1} special no")
    if len(bonds):
        lmp.command("special_bonds lj/coul 1 1 1")


def forces_energy(lmp):
    """Run 0 and return per-atom forces (N,3) ordered by atom ID and the potential energy."""
    lmp.command("run 0 post no")
    ids = np.array(lmp.numpy.extract_atom("id"), copy=True)
    f = np.array(lmp.numpy.extract_atom("f"), copy=True)
    order = np.argsort(ids)
    pe = lmp.get_thermo("pe")
    return f[order], pe


@pytest.fixture
def cells():
    return setup_cells
