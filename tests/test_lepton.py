"""Independent check with stock LAMMPS styles: the same isotropic lattice computed with
pair_style lepton/sphere and bond_style lepton (expressions written from MODEL.md) must give the
same forces, energies and virial as pair tunica and bond tunica/wlc.

Lepton resolves a sub-expression only from definitions that follow it, hence the order of the
definitions after the first ";"."""

from __future__ import annotations

import numpy as np
import pytest

from test_numdiff import perturbed_lattice

R = 36.0
KBT, LMAX_RATIO = 8.93e4, 1.27
# contact radius, indentation and effective radius of a pair (radi, radj per atom)
GEOM = "a=sqrt(rt*d); d=max(radi+radj-r,0); rt=radi*radj/(radi+radj)"
LEPTON = {
    "hertz": ("pair_coeff * * 170.0 170.0", f"(8/15)*170.0*a*d^2; {GEOM}"),
    "neohookean/taylor": (
        "pair_coeff * * 23.35 23.35",
        "16*23.35/rt^2*(a^5/5+(2/9)*a^6/(pi*rt)+(64/189)*a^7/(pi*rt)^2+(40/81)*a^8/(pi*rt)^3);"
        f" pi=3.14159265358979323846; {GEOM}"),
    # plain lepton: lepton/sphere evaluates its energy offset at the cutoff with zero radii,
    # which makes 1/(radi+radj) infinite
    "pow": ("pair_coeff * * 7e7 7e7 cut 1.0", f"7e7/r-7e7/{2 * R}"),
}


def wlc_bond_expression(lmax):
    # bond lepton passes r - r0; r0 = 2R and its default auto_offset makes U(2R) = 0,
    # which is where bond tunica/wlc puts its zero too
    return f"{KBT}*z^2*(3-2*z)/(1-z); z=(r+{2 * R})/{lmax}"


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
