"""Numbers of the paper (MODEL.md 'Checked'), reproduced through the plugin."""

from __future__ import annotations

import numpy as np
import pytest
import reference as ref
from support import (
    T3,
    T3_BOND_COEFF,
    T3_PAIR_COEFF,
    T3_PAIR_COEFF_ISO,
    Laws,
    setup_cells,
)

R = 36.0


def test_taylor_error_at_most_2_4_percent():
    laws = Laws()
    rt = R / 2
    d = np.linspace(1e-4, 0.6, 2001) * rt
    exact = np.array([laws("neohookean", 2 * R - dd, R, R, 1.0)[0] for dd in d])
    taylor = np.array([laws("neohookean/taylor", 2 * R - dd, R, R, 1.0)[0] for dd in d])
    err = np.abs(taylor - exact) / exact
    assert err.max() <= 0.0240 + 1e-6
    assert err.argmax() == len(d) - 1  # largest at d = 0.6 Rt
    assert err.max() > 0.0239


@pytest.mark.parametrize("model", ["neohookean", "neohookean/taylor"])
@pytest.mark.parametrize("direction,expected,tol", [("circumferential", 0.160, 0.005),
                                                     ("axial", 0.30, 0.01)])
def test_two_cell_equilibrium_table3(lmp_factory, model, direction, expected, tol):
    """Two bonded cells relaxed by minimize cg end at d = 0.160 R (circumferential pair) and
    d = 0.30 R (axial pair) with the calibrated Table 3 parameters."""
    lmp = lmp_factory()
    e = np.array([0.0, 1.0, 0.0]) if direction == "circumferential" else np.array([1.0, 0, 0])
    setup_cells(lmp, [[0, 0, 0], 2 * R * e], [R, R], bonds=[(0, 1)])
    lmp.command(f"pair_style tunica {model}")
    lmp.command(T3_PAIR_COEFF)
    lmp.command("bond_style tunica/wlc")
    lmp.command(T3_BOND_COEFF)
    lmp.command("neighbor 5.0 bin")
    lmp.command("min_style cg")
    lmp.command("minimize 0 1e-9 10000 100000")
    x = np.asarray(lmp.numpy.extract_atom("x"))
    d = 2 * R - np.linalg.norm(x[1] - x[0])
    assert d / R == pytest.approx(expected, abs=tol)
    # the same root from the numpy reference
    s = "c" if direction == "circumferential" else "x"
    pc = (T3[f"C_{s}"], T3[f"kBT_{s}"], T3[f"lmax_{s}"])
    from scipy.optimize import brentq

    repulsion = ref.neohookean if model == "neohookean" else ref.neohookean_taylor

    def total(xx):
        return repulsion(xx, R, R, pc[0])[0] + ref.wlc(xx, R, R, pc[1], pc[2])[0]

    x_eq = brentq(total, 40.0, 2 * R - 1e-9)
    assert np.linalg.norm(x[1] - x[0]) == pytest.approx(x_eq, rel=1e-6)


def test_cell_size_scaling_of_pair_equilibrium(lmp_factory):
    """kBT(R) = kBT(36) (R/36)^3 (section 4.5) keeps the relative equilibrium indentation d/R of
    a pair the same: a necessary condition for size-independent stress-stretch curves."""
    ratios = []
    for radius in (36.0, 18.0):
        lmp = lmp_factory()
        setup_cells(lmp, [[0, 0, 0], [0, 2 * radius, 0]], [radius, radius], bonds=[(0, 1)])
        lmp.command("pair_style tunica neohookean")
        lmp.command(T3_PAIR_COEFF_ISO)
        lmp.command("bond_style tunica/wlc")
        kbt = T3["kBT_c"] * (radius / 36.0) ** 3
        lmp.command(f"bond_coeff 1 {kbt} {kbt} {T3['lmax_c']} {T3['lmax_c']}")
        lmp.command("neighbor 2.0 bin")
        lmp.command("minimize 0 1e-10 10000 100000")
        x = np.asarray(lmp.numpy.extract_atom("x"))
        ratios.append((2 * radius - np.linalg.norm(x[1] - x[0])) / radius)
    assert ratios[0] == pytest.approx(ratios[1], rel=1e-6)
