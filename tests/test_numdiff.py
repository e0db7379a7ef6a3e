"""Forces equal minus the energy gradient: the plugin's forces against fix numdiff (central
differences of the total energy) on a randomly perturbed HCP lattice, for every model."""

from __future__ import annotations

import numpy as np
import pytest
from support import perturbed_lattice, table3_bond, table3_pair

STYLES = {
    "hertz": ("pair_style tunica hertz", "pair_coeff * * 170.0 17.0"),
    "neohookean": tuple(table3_pair("neohookean")),
    "neohookean/taylor": tuple(table3_pair("neohookean/taylor")),
    "pow": ("pair_style tunica pow", "pair_coeff * * 7e7 2e7 cut 1.0"),
    "hooke": ("pair_style tunica hooke", "pair_coeff * * 400.0 150.0"),
    "wlc dynamic": tuple(table3_pair("neohookean", wlc=True)),
}
BOND = tuple(table3_bond())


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
