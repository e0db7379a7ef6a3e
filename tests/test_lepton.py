"""Independent check with stock LAMMPS styles: the same isotropic lattice computed with
pair_style lepton/sphere and bond_style lepton (the expressions of tunica.stock, written from
MODEL.md) must give the same forces, energies and virial as pair tunica and bond tunica/wlc."""

from __future__ import annotations

import numpy as np
import pytest
from support import T3, T3_PAIR_COEFF_ISO, perturbed_lattice
from tunica import stock

R = 36.0
KBT, LMAX_RATIO = T3["kBT_c"], T3["lmax_c"]
LEPTON = {
    "hertz": ("pair_coeff * * 170.0 170.0", stock.hertz_energy(170.0)),
    "neohookean/taylor": (T3_PAIR_COEFF_ISO, stock.neohookean_taylor_energy(T3["C_c"])),
    "pow": ("pair_coeff * * 7e7 7e7 cut 1.0", stock.power_law_energy(7e7, 2 * R)),
}


def wlc_bond_expression(lmax):
    return stock.wlc_bond_energy(KBT, lmax, 2 * R)


@pytest.mark.parametrize("model", list(LEPTON))
def test_same_as_lepton(lmp_factory, model):
    results = []
    for style in ("tunica", "lepton"):
        lmp = lmp_factory()
        perturbed_lattice(lmp)
        coeff, expr = LEPTON[model]
        if style == "tunica":
            lmp.command(f"pair_style tunica {model}")
            lmp.command(coeff)
            lmp.command("bond_style tunica/wlc")
            lmp.command(f"bond_coeff 1 {KBT} {KBT} {LMAX_RATIO} {LMAX_RATIO}")
        else:
            pair = "lepton" if model == "pow" else "lepton/sphere"
            lmp.command(f"pair_style {pair} {2 * R}")
            lmp.command(f"pair_coeff * * \"{expr}\"")
            lmp.command("bond_style lepton")
            lmp.command(f"bond_coeff 1 {2 * R} \"{wlc_bond_expression(LMAX_RATIO * 2 * R)}\"")
        lmp.command("neighbor 10.0 bin")
        lmp.command("run 0 post no")
        ids = np.asarray(lmp.numpy.extract_atom("id"))
        f = np.array(lmp.numpy.extract_atom("f"), copy=True)[np.argsort(ids)]
        results.append((f, lmp.get_thermo("evdwl"), lmp.get_thermo("ebond"),
                        lmp.get_thermo("press")))
    (f1, ep1, eb1, p1), (f2, ep2, eb2, p2) = results
    assert ep1 > 0 and abs(eb1) > 0
    np.testing.assert_allclose(f1, f2, rtol=1e-10, atol=1e-10 * np.abs(f2).max())
    np.testing.assert_allclose([ep1, eb1], [ep2, eb2], rtol=1e-10)
    np.testing.assert_allclose(p1, p2, rtol=1e-9)  # virial


def test_stock_bond_with_contact_as_plugin(lmp_factory):
    """The stock deck's split (analysis/stretch_stock.in): the Taylor Hertz contact of bonded
    pairs inside the bond lepton expression (stock.neohookean_taylor_bond_energy) with
    special_bonds lj 0 1 1, pair lepton/sphere only for the others, equals pair tunica
    neohookean/taylor on every pair + bond tunica/wlc (special_bonds lj 1 1 1)."""
    c = T3["C_c"]
    results = []
    for style in ("tunica", "stock"):
        lmp = lmp_factory()
        perturbed_lattice(lmp)
        if style == "tunica":
            lmp.command("pair_style tunica neohookean/taylor")
            lmp.command(T3_PAIR_COEFF_ISO)
            lmp.command("bond_style tunica/wlc")
            lmp.command(f"bond_coeff 1 {KBT} {KBT} {LMAX_RATIO} {LMAX_RATIO}")
        else:
            lmp.command("special_bonds lj 0 1 1")
            lmp.command(f"pair_style lepton/sphere {2 * R}")
            lmp.command(f"pair_coeff * * \"{stock.neohookean_taylor_energy(c)}\"")
            wlc, wdefs = wlc_bond_expression(LMAX_RATIO * 2 * R).split(";", 1)
            hertz, hdefs = stock.neohookean_taylor_bond_energy(c, R, R, 2 * R).split(";", 1)
            lmp.command("bond_style lepton")
            lmp.command(f"bond_coeff 1 {2 * R} \"{wlc}+{hertz};{wdefs};{hdefs}\"")
        lmp.command("neighbor 10.0 bin")
        lmp.command("run 0 post no")
        ids = np.asarray(lmp.numpy.extract_atom("id"))
        f = np.array(lmp.numpy.extract_atom("f"), copy=True)[np.argsort(ids)]
        results.append((f, lmp.get_thermo("pe")))
    (f1, e1), (f2, e2) = results
    assert np.abs(f1).max() > 0
    np.testing.assert_allclose(f1, f2, rtol=1e-9, atol=1e-9 * np.abs(f2).max())
    np.testing.assert_allclose(e1, e2, rtol=1e-9)
