"""Forces equal minus the energy gradient: the plugin's forces against fix numdiff (central
differences of the total energy) on a randomly perturbed HCP lattice, for every model."""

from __future__ import annotations

import numpy as np
import pytest

from tunica import lattice

STYLES = {
    "hertz": ("pair_style tunica hertz", "pair_coeff * * 170.0 17.0"),
    "neohookean": ("pair_style tunica neohookean", "pair_coeff * * 23.35 0.24"),
    "neohookean/taylor": ("pair_style tunica neohookean/taylor", "pair_coeff * * 23.35 0.24"),
    "pow": ("pair_style tunica pow", "pair_coeff * * 7e7 2e7 cut 1.0"),
    "wlc dynamic": ("pair_style tunica neohookean wlc yes",
                    "pair_coeff * * 23.35 0.24 8.93e4 1.64e3 1.27 1.10"),
}
BOND = ("bond_style tunica/wlc", "bond_coeff 1 8.93e4 1.64e3 1.27 1.10")


def perturbed_lattice(lmp, amplitude=3.0, seed=4321, compress=0.93):
    """A small strip, compressed so that most pairs overlap, then randomly perturbed [um]."""
    lat = lattice.hcp_strip(length=400.0, width=400.0, thickness=200.0)
    lattice.create_in_lammps(lmp, lat, boundary="f f f")
    lmp.command("special_bonds lj/coul 1 1 1")
    # scale positions about the origin (the strip is centred there)
    lmp.command(f"variable sx atom x*{compress}")
    lmp.command(f"variable sy atom y*{compress}")
    lmp.command(f"variable sz atom z*{compress}")
    lmp.command("set group all x v_sx y v_sy z v_sz")
    lmp.command(f"displace_atoms all random {amplitude} {amplitude} {amplitude} {seed} units box")
    return lat


@pytest.mark.parametrize("name", list(STYLES))
@pytest.mark.parametrize("with_bonds", [False, True])
def test_forces_are_minus_energy_gradient(lmp_factory, name, with_bonds):
    lmp = lmp_factory()
    perturbed_lattice(lmp)
    pair, coeff = STYLES[name]
    lmp.command(pair)
    lmp.command(coeff)
    if with_bonds:
        lmp.command(BOND[0])
        lmp.command(BOND[1])
    else:
        lmp.command("bond_style zero")
        lmp.command("bond_coeff *")
    lmp.command("neighbor 10.0 bin")
    lmp.command("fix nd all numdiff 1 1e-4")
    lmp.command("compute contacts all pair tunica")
    lmp.command("thermo_style custom step pe c_contacts[1]")
    lmp.command("run 0 post no")
    assert lmp.numpy.extract_compute("contacts", 0, 1)[0] > 2 * lmp.get_natoms()  # most pairs overlap
    f = np.array(lmp.numpy.extract_atom("f"), copy=True)
    fnum = np.array(lmp.numpy.extract_fix("nd", 1, 2), copy=True)
    scale = np.abs(f).max()
    assert scale > 0
    assert np.isfinite(lmp.get_thermo("pe"))
    np.testing.assert_allclose(fnum, f, rtol=1e-6, atol=1e-6 * scale)
