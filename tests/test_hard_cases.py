"""Numerically hard cases stay finite and well scaled: zero indentation, bonds at and past
lmax, coincident cells, the neo-Hookean pole for unequal radii, extreme anisotropy."""

from __future__ import annotations

import numpy as np
import pytest
import reference as ref
from support import (
    T3,
    T3_BOND_COEFF,
    T3_PAIR_COEFF,
    T3_PAIR_COEFF_ISO,
    scan,
    setup_cells,
)
from tunica import lattice

R = 36.0


def finite_state(lmp):
    lmp.command("run 0 post no")
    f = np.asarray(lmp.numpy.extract_atom("f"))
    pe = lmp.get_thermo("pe")
    assert np.all(np.isfinite(f)) and np.isfinite(pe)
    return f, pe


@pytest.mark.parametrize("model", ["hertz", "neohookean", "neohookean/taylor"])
def test_fresh_lattice_zero_indentation(lmp_factory, model):
    """Every bonded pair of a fresh lattice sits exactly at d = 0: no NaN from sqrt(d), zero
    energy (pair zero at contact, bond zero at x = Ri + Rj), and only wlc forces."""
    lmp = lmp_factory()
    lattice.create_in_lammps(lmp, lattice.hcp_strip(400.0, 400.0, 200.0), boundary="f f f")
    lmp.command("special_bonds lj/coul 1 1 1")
    lmp.command(f"pair_style tunica {model}")
    lmp.command(T3_PAIR_COEFF)
    lmp.command("bond_style tunica/wlc")
    lmp.command(T3_BOND_COEFF)
    lmp.command("compute c all pair tunica")
    f, pe = finite_state(lmp)
    # overlaps only from the rounding of the lattice positions (d ~ 1e-14 um)
    assert 0.0 <= lmp.get_thermo("evdwl") < 1e-20
    assert abs(pe) < 1e-6  # bonds at x = 2R, same rounding
    assert np.abs(f).max() > 0  # wlc pulls the touching cells together


def test_bond_at_and_beyond_lmax(lmp_factory):
    """z = 0.999, 1, 1.5, 3: finite forces growing linearly past zcont, positive increasing
    energy, bonds past zcont counted."""
    lmp = lmp_factory()
    setup_cells(lmp, [[0, 0, 0], [0, 2 * R, 0]], [R, R], bonds=[(0, 1)],
                box=([-400, -400, -400], [400, 400, 400]))
    lmp.command("pair_style tunica neohookean")
    lmp.command(T3_PAIR_COEFF)
    lmp.command("bond_style tunica/wlc zcont 0.95")
    lmp.command(T3_BOND_COEFF)
    lmp.command("compute w all tunica/wlc")
    lmax = T3["lmax_c"] * 2 * R
    z = np.array([0.9, 0.949999, 0.950001, 0.999, 1.0, 1.000001, 1.5, 3.0])
    fr, pe = scan(lmp, z * lmax, np.array([0.0, 1.0, 0.0]))
    assert np.all(np.isfinite(fr)) and np.all(np.isfinite(pe))
    assert np.all(fr < 0) and np.all(np.diff(fr) < 0)  # ever stronger pull
    assert np.all(pe > 0) and np.all(np.diff(pe) > 0)
    fref, _ = ref.wlc(z * lmax, R, R, T3["kBT_c"], T3["lmax_c"], zcont=0.95)
    np.testing.assert_allclose(fr, fref, rtol=1e-10)
    # the last configuration (z = 3) is past zcont: counted, and max z reported
    stats = lmp.numpy.extract_compute("w", 0, 1)
    assert stats[0] == 1 and stats[1] == pytest.approx(3.0)


def test_zerror_stops_the_run_when_asked(lmp_factory):
    lmp = lmp_factory()
    setup_cells(lmp, [[0, 0, 0], [0, 2 * R, 0]], [R, R], bonds=[(0, 1)])
    lmp.command("pair_style tunica neohookean")
    lmp.command(T3_PAIR_COEFF)
    lmp.command("bond_style tunica/wlc zerror 1.2")
    lmp.command(T3_BOND_COEFF)
    lmp.command("run 0 post no")
    lmp.command(f"set atom 2 y {1.3 * 1.27 * 2 * R}")
    with pytest.raises(Exception, match=r"stretched to z = x/lmax = 1\.3.* beyond zerror = 1\.2"):
        lmp.command("run 0 post no")


@pytest.mark.parametrize("model", ["hertz", "neohookean", "neohookean/taylor", "pow"])
@pytest.mark.parametrize("separation", [0.0, 1e-12, 1e-6, 0.5])
def test_nearly_coincident_cells(lmp_factory, model, separation):
    lmp = lmp_factory()
    setup_cells(lmp, [[0, 0, 0], [0, separation, 0]], [R, R],
                reference=[[0, 0, 0], [0, 2 * R, 0]])
    lmp.command(f"pair_style tunica {model}")
    lmp.command(T3_PAIR_COEFF if model != "pow" else "pair_coeff * * 7e7 7e6")
    f, pe = finite_state(lmp)
    if separation == 0.0:
        assert np.all(f == 0.0)  # no direction: no force, but a finite energy
    assert pe > 0


def test_neohookean_pole_with_unequal_radii(lmp_factory):
    """Radii 36 and 8 um: t = a / (3 pi Rt / 4) passes 1 well before the cells coincide. Past
    tguard the force continues linearly (C1): finite, monotone, counted, and still -dU/dx."""
    ri, rj = 36.0, 8.0
    lmp = lmp_factory()
    setup_cells(lmp, [[0, 0, 0], [0, ri + rj, 0]], [ri, rj])
    lmp.command("pair_style tunica neohookean tguard 0.9")
    lmp.command(T3_PAIR_COEFF_ISO)
    lmp.command("compute c all pair tunica")
    rt = ri * rj / (ri + rj)
    d_pole = (0.75 * np.pi) ** 2 * rt
    assert d_pole < ri + rj  # the pole is reachable
    d = np.linspace(0.5 * d_pole, 0.98 * (ri + rj), 400)  # up to nearly coincident centres
    x = ri + rj - d
    fr, pe = scan(lmp, x, np.array([0.0, 1.0, 0.0]))
    assert np.all(np.isfinite(fr)) and np.all(np.isfinite(pe))
    assert np.all(np.diff(fr) > 0)  # the push on cell 2 grows as x shrinks
    # energy consistent with the force along the scan (trapezoid rule)
    work = -np.cumsum(0.5 * (fr[1:] + fr[:-1]) * np.diff(x))
    np.testing.assert_allclose(pe[1:] - pe[0], work, rtol=1e-4)
    assert lmp.numpy.extract_compute("c", 0, 1)[1] == 1  # the last point is past the guard


def test_anisotropy_ratio_1000(lmp_factory):
    """C_c / C_x = 1000 and kBT_c / kBT_x = 1000: still finite, and forces = -grad energy."""
    lmp = lmp_factory()
    from support import perturbed_lattice

    perturbed_lattice(lmp)
    lmp.command("pair_style tunica neohookean")
    lmp.command("pair_coeff * * 240.0 0.24")
    lmp.command("bond_style tunica/wlc")
    lmp.command("bond_coeff 1 1.64e6 1.64e3 1.27 1.10")
    lmp.command("neighbor 10.0 bin")
    lmp.command("fix nd all numdiff 1 1e-4")
    f, _ = finite_state(lmp)
    fnum = np.asarray(lmp.numpy.extract_fix("nd", 1, 2))
    np.testing.assert_allclose(fnum, f, rtol=1e-6, atol=1e-6 * np.abs(f).max())
