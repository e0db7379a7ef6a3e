"""Two cells in LAMMPS: the plugin's force and energy against the numpy reference, scanned over
indentation or distance, for every model, isotropic and anisotropic, equal and unequal radii."""

from __future__ import annotations

import numpy as np
import pytest
import reference as ref
from support import T3, T3_PAIR_COEFF, scan, setup_cells

RADII = [(36.0, 36.0), (36.0, 22.0)]
# (pair_style model, reference function, p_c, p_x)
REPULSION = {
    "hertz": (ref.hertz, 170.0, 17.0),
    "neohookean": (ref.neohookean, T3["C_c"], T3["C_x"]),
    "neohookean/taylor": (ref.neohookean_taylor, T3["C_c"], T3["C_x"]),
    # the example model (tunica_models.h), not in MODEL.md: F = k d, U = k d^2 / 2
    "hooke": (lambda x, ri, rj, k: (k * (ri + rj - x), 0.5 * k * (ri + rj - x) ** 2), 400.0,
              150.0),
    "pow": (ref.pow_law, 7e7, 2e7),
}
ANGLES = [0.0, 35.0, 90.0]  # degrees between the reference pair vector and circumferential y


def direction(alpha_deg):
    a = np.radians(alpha_deg)
    return np.array([np.sin(a), np.cos(a), 0.0])


@pytest.mark.parametrize("ri,rj", RADII)
@pytest.mark.parametrize("model", list(REPULSION))
@pytest.mark.parametrize("aniso", [False, True])
def test_pair_scan(lmp_factory, model, ri, rj, aniso):
    law, pc, px = REPULSION[model]
    if not aniso:
        px = pc
    lmp = lmp_factory()
    alphas = ANGLES if aniso else [0.0]
    for alpha in alphas:
        lmp.command("clear")
        e_ref = direction(alpha)
        # the current pair axis differs from the reference one: orientation must come from
        # the reference configuration only
        e_cur = direction(alpha + 20.0)
        setup_cells(lmp, [[0, 0, 0], (ri + rj) * e_cur], [ri, rj],
                    reference=[[0, 0, 0], (ri + rj) * e_ref])
        lmp.command(f"pair_style tunica {model}")
        lmp.command(f"pair_coeff * * {float(pc)!r} {float(px)!r}")
        w = abs(np.cos(np.radians(alpha)))
        p = px + (pc - px) * w
        rt = ri * rj / (ri + rj)
        # indentations from 1e-4 Rt: below that, d = Ri + Rj - x is dominated by the rounding
        # of x from coordinates (the laws at tiny d are checked in test_laws_capi)
        d = np.linspace(1e-4, 0.8, 60) * rt if model != "pow" else np.linspace(0.05, 0.8, 60) * rt
        x = ri + rj - d
        fr, pe = scan(lmp, x, e_cur)
        fref, uref = law(x, ri, rj, p)
        np.testing.assert_allclose(fr, fref, rtol=1e-10)
        np.testing.assert_allclose(pe, uref, rtol=1e-10, atol=1e-12 * np.abs(uref).max())


@pytest.mark.parametrize("ri,rj", RADII)
@pytest.mark.parametrize("aniso", [False, True])
def test_bond_scan(lmp_factory, ri, rj, aniso):
    kc, kx, lc, lx = T3["kBT_c"], T3["kBT_x"], T3["lmax_c"], T3["lmax_x"]
    if not aniso:
        kx, lx = kc, lc
    lmp = lmp_factory()
    for alpha in (ANGLES if aniso else [0.0]):
        lmp.command("clear")
        e_ref = direction(alpha)
        setup_cells(lmp, [[0, 0, 0], (ri + rj) * e_ref], [ri, rj], bonds=[(0, 1)])
        lmp.command("pair_style zero 100.0 nocoeff")
        lmp.command("pair_coeff * *")
        lmp.command("bond_style tunica/wlc")
        lmp.command(f"bond_coeff 1 {float(kc)!r} {float(kx)!r} {float(lc)!r} {float(lx)!r}")
        w = abs(np.cos(np.radians(alpha)))
        kbt, ratio = kx + (kc - kx) * w, lx + (lc - lx) * w
        lmax = ratio * (ri + rj)
        x = np.linspace(0.3, 1.2, 70) * lmax  # compressed, stretched, past zcont and lmax
        fr, pe = scan(lmp, x, e_ref)
        fref, uref = ref.wlc(x, ri, rj, kbt, ratio, zcont=0.95)
        _, u0 = ref.wlc(np.array([ri + rj]), ri, rj, kbt, ratio, zcont=0.95)
        np.testing.assert_allclose(fr, fref, rtol=1e-10)
        # bond energy is zero at contact, x = Ri + Rj
        np.testing.assert_allclose(pe, uref - u0[0], rtol=1e-9, atol=1e-12 * np.abs(uref).max())


def test_dynamic_wlc_pair_scan(lmp_factory):
    """The plastic variant: wlc attraction between current neighbours, energy zero at lmax."""
    ri = rj = 36.0
    lmp = lmp_factory()
    setup_cells(lmp, [[0, 0, 0], [0, 72.0, 0]], [ri, rj])
    lmp.command("pair_style tunica neohookean wlc yes")
    c, kbt, ratio = T3["C_c"], T3["kBT_c"], T3["lmax_c"]
    lmp.command(f"pair_coeff * * {c} {c} {kbt} {kbt} {ratio} {ratio}")
    lmax = ratio * 72.0
    x = np.linspace(0.5, 0.999, 60) * lmax
    fr, pe = scan(lmp, x, np.array([0.0, 1.0, 0.0]))
    fn, un = ref.neohookean(x, ri, rj, c)
    fw, uw = ref.wlc(x, ri, rj, kbt, ratio, zcont=0.95)
    _, ucut = ref.wlc(np.array([lmax]), ri, rj, kbt, ratio, zcont=0.95)
    np.testing.assert_allclose(fr, fn + fw, rtol=1e-9)
    np.testing.assert_allclose(pe, un + uw - ucut[0], rtol=1e-9, atol=1e-10 * abs(ucut[0]))


def test_cylinder_frame(lmp_factory):
    """frame cylinder: e_theta about the vessel axis at the reference midpoint."""
    lmp = lmp_factory()
    # a pair on a ring of radius 1400 about the x axis, at polar angle 50 degrees, pointing
    # along e_theta there: fully circumferential
    phi = np.radians(50.0)
    m = 1400.0 * np.array([0.0, np.cos(phi), np.sin(phi)])
    et = np.array([0.0, -np.sin(phi), np.cos(phi)])
    p1, p2 = m - 36.0 * et, m + 36.0 * et
    c, x_ = T3["C_c"], T3["C_x"]
    for frame, p_expected in [("frame cylinder 1 0 0 0 0 0", c),
                              ("frame axis 0 1 0", x_ + (c - x_) * abs(et[1]))]:
        lmp.command("clear")
        setup_cells(lmp, [p1, p2], [36.0, 36.0])
        lmp.command(f"pair_style tunica neohookean {frame}")
        lmp.command(T3_PAIR_COEFF)
        x = np.array([60.0, 66.0])
        fr, _ = scan(lmp, x, et)
        np.testing.assert_allclose(fr, ref.neohookean(x, 36.0, 36.0, p_expected)[0], rtol=1e-10)
