"""A lattice that is periodic in x and y, bonded across the boundaries: every cell of a
homogeneously strained perfect lattice is equivalent, so per-cell energies and forces must be
equal (HCP is not a Bravais lattice: a strained layer feels a uniform net force), also for cells whose bonds and contacts cross a periodic boundary, and also
under MPI. This needs the reference box (recorded at the first run) to undo the periodic
images of the reference positions that ghost atoms carry."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.spatial import cKDTree
from support import run_lammps, table3_bond, table3_pair
from tunica import formats, lattice

R = 36.0


def periodic_hcp(nrows=8, ncols=6, nlayers=3):
    """HCP with rows along y, periodic in x (nrows even) and y; layers along z (free)."""
    dz = 2 * R * np.sqrt(2.0 / 3.0)
    k, m, layer = np.meshgrid(np.arange(nrows), np.arange(ncols), np.arange(nlayers),
                              indexing="ij")
    k, m, layer = k.ravel(), m.ravel(), layer.ravel()
    x = k * np.sqrt(3) * R + (layer % 2) * np.sqrt(3) * R / 3
    y = 2 * R * m + (k % 2) * R + (layer % 2) * R
    z = layer * dz
    lx, ly = nrows * np.sqrt(3) * R, ncols * 2 * R
    pos = np.column_stack([x % lx, y % ly, z])
    tree = cKDTree(pos, boxsize=[lx, ly, 1e9])
    bonds = np.array(sorted(tree.query_pairs(2 * R * (1 + 1e-9))))
    box = np.array([[0, lx], [0, ly], [-4 * R, z.max() + 4 * R]])
    return lattice.Lattice(positions=pos, radius=np.full(len(pos), R), layer=layer, bonds=bonds,
                           box=box, geometry="strip", n_layers=nlayers)


DECK = """
units micro
atom_style bpm/sphere
boundary p p f
processors {grid}
fix Reference all property/atom d2_xref 3 i_layer ghost yes
read_data {data} fix Reference NULL Reference
special_bonds lj/coul 1 1 1
{model}
neighbor 10.0 bin
run 0 post no
# homogeneous strain after the reference box was recorded: compress y, stretch x
change_box all x scale 1.05 y scale 0.9 remap
displace_atoms all move {shift} {shift} 0 units box
compute pe all pe/atom
compute l all property/atom i_layer
run 0 post no
write_dump all custom {out} id c_l c_pe fx fy fz modify sort id format float %.17g
"""


@pytest.mark.parametrize("nprocs,grid", [(1, "* * *"), pytest.param(2, "2 1 1",
                                                                      marks=pytest.mark.mpi),
                                         pytest.param(2, "1 2 1", marks=pytest.mark.mpi)])
@pytest.mark.parametrize("shift", [0.0, 100.0])
def test_periodic_lattice_is_homogeneous(tmp_path, nprocs, grid, shift):
    lat = periodic_hcp()
    nb = np.bincount(lat.bonds.ravel(), minlength=lat.n_atoms)
    inner = lat.layer == 1
    assert np.all(nb[inner] == 12)
    formats.write_data(lat, tmp_path / "p.data")
    run_lammps(tmp_path, "p", DECK.format(grid=grid, data=tmp_path / "p.data", shift=shift,
                                          out=tmp_path / "p.dump",
                                          model="\n".join(table3_pair() + table3_bond())),
               nprocs)
    d = np.loadtxt(tmp_path / "p.dump", skiprows=9)
    middle = d[d[:, 1] == 1]  # the middle layer: 12 neighbours, all cells equivalent
    pe = middle[:, 2]
    assert np.ptp(pe) <= 1e-9 * np.abs(pe).max()
    f = middle[:, 3:]
    np.testing.assert_allclose(f, np.broadcast_to(f.mean(axis=0), f.shape),
                               atol=1e-9 * np.abs(f).max())
    assert np.abs(pe).max() > 0
