"""MPI domain decomposition, newton on/off, periodic images, restart and write_data round trips:
all must reproduce the serial energies and forces of the same perturbed lattice (1e-10)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from support import run_lammps, table3_bond, table3_pair
from tunica import formats, lattice

MODEL = "\n".join(["special_bonds lj/coul 1 1 1"] + table3_pair() + table3_bond())

DECK = """
units micro
atom_style bpm/sphere
boundary {boundary}
newton {newton}
processors {grid}
fix Reference all property/atom d2_xref 3 i_layer ghost yes
read_data {data} fix Reference NULL Reference
{model}
neighbor 10.0 bin
displace_atoms all random 3.0 3.0 3.0 8765 units box
{shift}
{before}
thermo_style custom step pe evdwl ebond press pxx pyy pzz pxy pxz pyz
thermo_modify format float %.17g
run 0 post no
print "$(pe:%.17g) $(evdwl:%.17g) $(ebond:%.17g) $(pxx:%.17g) $(pyy:%.17g) $(pzz:%.17g) $(pxy:%.17g)" file {out}.thermo
write_dump all custom {out}.dump id fx fy fz modify sort id format float %.17g
{after}
"""


def run_deck(tmp: Path, name: str, nprocs: int = 1, **kw) -> tuple[np.ndarray, np.ndarray]:
    opts = dict(boundary="f f f", newton="on", grid="* * *", data=tmp / "strip.data",
                model=MODEL, shift="", before="", after="", out=tmp / name)
    opts.update(kw)
    run_lammps(tmp, name, DECK.format(**opts), nprocs)
    thermo = np.array((tmp / f"{name}.thermo").read_text().split(), float)
    dump = np.loadtxt(tmp / f"{name}.dump", skiprows=9)
    return thermo, dump


@pytest.fixture(scope="module")
def strip(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("parallel")
    lat = lattice.hcp_strip(length=2000.0, width=1200.0, thickness=320.0)
    assert 2000 < lat.n_atoms < 5000
    formats.write_data(lat, tmp / "strip.data")
    serial = run_deck(tmp, "serial")
    return tmp, serial


def assert_same(a, b):
    (ta, da), (tb, db) = a, b
    np.testing.assert_array_equal(da[:, 0], db[:, 0])
    scale = np.abs(da[:, 1:]).max()
    np.testing.assert_allclose(db[:, 1:], da[:, 1:], rtol=1e-10, atol=1e-10 * scale)
    np.testing.assert_allclose(tb, ta, rtol=1e-10, atol=1e-10 * np.abs(ta).max())


@pytest.mark.mpi
@pytest.mark.parametrize("grid", ["2 1 1", "1 2 1", "1 1 2"])
def test_mpi_matches_serial(strip, grid):
    tmp, serial = strip
    assert_same(serial, run_deck(tmp, f"mpi{grid.replace(' ', '')}", nprocs=2, grid=grid))


@pytest.mark.parametrize("nprocs", [1, pytest.param(2, marks=pytest.mark.mpi)])
def test_newton_off_matches(strip, nprocs):
    tmp, serial = strip
    assert_same(serial, run_deck(tmp, f"newtonoff{nprocs}", nprocs=nprocs, newton="off"))


@pytest.mark.parametrize("nprocs", [1, pytest.param(2, marks=pytest.mark.mpi)])
def test_periodic_images(strip, nprocs):
    """The sample shifted so it straddles periodic boundaries in x and y: ghost atoms carry
    their owner's reference position, and anisotropy must not notice the wrap."""
    tmp, serial = strip
    shifted = run_deck(tmp, f"periodic{nprocs}", nprocs=nprocs, boundary="p p f",
                       shift="displace_atoms all move 2500.0 1600.0 0.0 units box")
    assert_same(serial, shifted)


def run_followup(tmp: Path, name: str, head: str):
    """Run a deck that builds the system its own way (`head`), then evaluates and records it
    like DECK does; returns (thermo, dump)."""
    deck = head + f"""
neighbor 10.0 bin
run 0 post no
print "$(pe:%.17g) $(evdwl:%.17g) $(ebond:%.17g) $(pxx:%.17g) $(pyy:%.17g) $(pzz:%.17g) $(pxy:%.17g)" file {tmp / name}.thermo
write_dump all custom {tmp / name}.dump id fx fy fz modify sort id format float %.17g
"""
    run_lammps(tmp, name, deck)
    return (np.array((tmp / f"{name}.thermo").read_text().split(), float),
            np.loadtxt(tmp / f"{name}.dump", skiprows=9))


def test_restart_round_trip(strip):
    tmp, serial = strip
    run_deck(tmp, "torestart", after=f"write_restart {tmp / 'state.restart'}")
    restarted = run_followup(tmp, "restarted", f"""
read_restart {tmp / 'state.restart'}
fix Reference all property/atom d2_xref 3 i_layer ghost yes
""")
    assert_same(serial, restarted)


def test_write_data_round_trip(strip):
    """write_data keeps positions, Reference section and coefficients: re-reading it without
    any pair_coeff/bond_coeff command reproduces energies and forces."""
    tmp, serial = strip
    run_deck(tmp, "todata", after=f"write_data {tmp / 'state.data'}")
    text = (tmp / "state.data").read_text()
    assert "Reference" in text and "Pair Coeffs # tunica" in text and "Bond Coeffs" in text
    reread = run_followup(tmp, "reread", f"""
units micro
atom_style bpm/sphere
boundary f f f
fix Reference all property/atom d2_xref 3 i_layer ghost yes
special_bonds lj/coul 1 1 1
pair_style tunica neohookean
bond_style tunica/wlc
read_data {tmp / 'state.data'} fix Reference NULL Reference
""")
    assert_same(serial, reread)
