"""Bad input stops with an error that names the bad value.

The lammps Python module raises ``Exception`` with the LAMMPS ERROR text (the wheel is built with
exceptions, and ``lmp.has_exceptions`` is true), so every case is a ``pytest.raises(..., match=)``
around the offending command. Also: the model files of ``inputs/models`` load, and the
multi-word ``frame`` variable they use substitutes into the style lines.
"""

from __future__ import annotations

import math
import re

import pytest
from support import (
    INPUTS,
    T3,
    T3_BOND_COEFF,
    T3_PAIR_COEFF,
    T3_PAIR_COEFF_ISO,
    forces_energy,
)

R = 36.0
MODELS = INPUTS / "models"


def raises(text):
    """pytest.raises for an error whose message contains `text` literally."""
    return pytest.raises(Exception, match=re.escape(text))


def box(lmp, style="bpm/sphere", ntypes=1, extra=""):
    """A box without atoms, for errors raised by the style commands themselves."""
    for c in ["units micro", f"atom_style {style}",
              "region box block -200 200 -200 200 -200 200",
              f"create_box {ntypes} box {extra}"]:
        lmp.command(c)


def two_cells(lmp, cells, sep=2 * R, bonds=((0, 1),), **kw):
    cells(lmp, [[0.0, 0.0, 0.0], [0.0, sep, 0.0]], R, bonds=bonds, **kw)


def test_exceptions_enabled(lmp_factory):
    lmp = lmp_factory()
    assert lmp.has_exceptions


# ---------------------------------------------------------------- pair_style / bond_style


@pytest.mark.parametrize("line,text", [
    ("pair_style tunica", "expected a model"),
    ("pair_style tunica hertzian", "unknown model 'hertzian'"),
    ("pair_style tunica neohookean tgaurd 0.5", "unknown keyword 'tgaurd'"),
    ("pair_style tunica neohookean wlc", "'wlc' needs yes or no"),
    ("pair_style tunica neohookean wlc maybe", "'maybe'"),
    ("pair_style tunica neohookean zcont", "'zcont' needs a value"),
    ("pair_style tunica neohookean tguard abc", "'abc'"),
    ("bond_style tunica/wlc wlc yes", "unknown keyword 'wlc'"),
    ("bond_style tunica/wlc zerror", "'zerror' needs a value"),
    # thresholds outside their range
    ("pair_style tunica neohookean wlc yes zcont 0", "zcont = 0 must lie in (0, 1)"),
    ("pair_style tunica neohookean wlc yes zcont 1", "zcont = 1 must lie in (0, 1)"),
    ("pair_style tunica neohookean zcont 1.5", "zcont = 1.5 must lie in (0, 1)"),
    ("pair_style tunica neohookean tguard 0", "tguard = 0 must lie in (0, 1)"),
    ("pair_style tunica neohookean tguard 1", "tguard = 1 must lie in (0, 1)"),
    ("pair_style tunica neohookean tguard -0.2", "tguard = -0.2 must lie in (0, 1)"),
    ("bond_style tunica/wlc zcont 0", "zcont = 0 must lie in (0, 1)"),
    ("bond_style tunica/wlc zcont 1.01", "zcont = 1.01 must lie in (0, 1)"),
    ("bond_style tunica/wlc zerror 0", "zerror = 0 must be positive"),
    ("bond_style tunica/wlc zerror -1", "zerror = -1 must be positive"),
])
def test_style_syntax(lmp_factory, line, text):
    lmp = lmp_factory()
    box(lmp)
    with raises(text):
        lmp.command(line)


def test_jkr_needs_four_coefficients(lmp_factory):
    lmp = lmp_factory()
    box(lmp)
    lmp.command("pair_style tunica jkr")
    with pytest.raises(Exception, match=r"got 4 arguments, expected: I J E_c E_x gamma_c gamma_x"):
        lmp.command("pair_coeff * * 127.0 127.0")
    with pytest.raises(Exception, match=r"gamma_x = -750 must be positive"):
        lmp.command("pair_coeff * * 127.0 127.0 750.0 -750")


def test_jkr_refuses_dynamic_wlc(lmp_factory, cells):
    lmp = lmp_factory()
    cells(lmp, [[0, 0, 0], [0, 70.0, 0]], [36.0, 36.0])
    lmp.command("pair_style tunica jkr wlc yes")
    lmp.command("pair_coeff * * 127 127 750 750 8.93e4 8.93e4 1.27 1.27")
    with pytest.raises(Exception, match=r"'wlc yes' is not available with the JKR model"):
        lmp.command("run 0 post no")


@pytest.mark.parametrize("style", ["pair_style tunica neohookean", "bond_style tunica/wlc"])
@pytest.mark.parametrize("frame,text", [
    ("frame", "'frame' needs 'axis ex ey ez' or 'cylinder nx ny nz px py pz'"),
    ("frame disk 0 1 0", "unknown frame kind 'disk'"),
    ("frame axis 0 0 0", "frame axis direction (0 0 0) has zero length"),
    ("frame cylinder 0 0 0 5 5 5", "frame cylinder direction (0 0 0) has zero length"),
    ("frame axis 0 1", "frame axis needs 3 numbers"),
    ("frame cylinder 1 0 0 0 0", "frame cylinder needs 6 numbers"),
    ("frame axis 0 one 0", "'one'"),
])
def test_bad_frame(lmp_factory, style, frame, text):
    lmp = lmp_factory()
    box(lmp)
    prefix = " ".join(style.split()[:2]) + ": "  # "pair_style tunica: ", "bond_style tunica/wlc: "
    with raises(text if text == "'one'" else prefix + text):
        lmp.command(f"{style} {frame}")


# ---------------------------------------------------------------- pair_coeff / bond_coeff


@pytest.mark.parametrize("style,coeff,text", [
    ("neohookean", "* * 1", "got 3 arguments, expected: I J C_c C_x"),
    ("neohookean", "* * 1 1 1", "got 5 arguments, expected: I J C_c C_x"),
    ("hertz", "* * 170", "expected: I J E_c E_x"),
    ("pow", "* * 7e7 7e7 cut", "got 5 arguments, expected: I J k2_c k2_x [cut ratio]"),
    ("neohookean wlc yes", "* * 1 1",
     "pair tunica neohookean wlc yes: got 4 arguments, expected: I J C_c C_x kBT_c kBT_x "
     "lmax_c lmax_x"),
])
def test_pair_coeff_count(lmp_factory, style, coeff, text):
    lmp = lmp_factory()
    box(lmp)
    lmp.command(f"pair_style tunica {style}")
    with raises(text):
        lmp.command(f"pair_coeff {coeff}")


@pytest.mark.parametrize("coeff,text", [
    ("1 1 1 1.1", "got 4 arguments, expected: N kBT_c kBT_x lmax_c lmax_x"),
    ("1 1 1 1.1 1.1 1.1", "got 6 arguments"),
])
def test_bond_coeff_count(lmp_factory, coeff, text):
    lmp = lmp_factory()
    box(lmp, extra="bond/types 1")
    lmp.command("bond_style tunica/wlc")
    with raises(text):
        lmp.command(f"bond_coeff {coeff}")


@pytest.mark.parametrize("style,coeff,text", [
    ("neohookean", "* * 1 -1", "C_x = -1 must be positive"),
    ("neohookean", "* * 0 1", "C_c = 0 must be positive"),
    ("neohookean/taylor", "* * -23.35 0.24", "C_c = -23.35 must be positive"),
    ("hertz", "* * 170 0", "E_x = 0 must be positive"),
    ("pow", "* * -7e7 7e7", "k2_c = -7e7 must be positive"),
    ("pow", "* * 7e7 7e7 cut 0", "cut = 0 must be positive"),
    ("pow", "* * 7e7 7e7 cut -1", "cut = -1 must be positive"),
    ("neohookean wlc yes", "* * 1 1 0 1 1.1 1.1", "kBT_c = 0 must be positive"),
    ("neohookean wlc yes", "* * 1 1 1 -5 1.1 1.1", "kBT_x = -5 must be positive"),
    ("neohookean wlc yes", "* * 1 1 1 1 -1.1 1.1", "lmax_c = -1.1 must be positive"),
])
def test_pair_coeff_nonpositive(lmp_factory, style, coeff, text):
    lmp = lmp_factory()
    box(lmp)
    lmp.command(f"pair_style tunica {style}")
    with raises(f"pair_coeff * *: {text}"):
        lmp.command(f"pair_coeff {coeff}")


@pytest.mark.parametrize("coeff,text", [
    ("1 0 1 1.1 1.1", "kBT_c = 0 must be positive"),
    ("1 1 -1 1.1 1.1", "kBT_x = -1 must be positive"),
    ("1 1 1 -1.2 1.1", "lmax_c = -1.2 must be positive"),
    ("1 1 1 1.1 1", "lmax_x = 1 must exceed 1"),
    ("1 1 1 0.5 1.1", "lmax_c = 0.5 must exceed 1"),
    ("1 1 1 1.0 1.0", "lmax_c = 1 must exceed 1"),
])
def test_bond_coeff_values(lmp_factory, coeff, text):
    lmp = lmp_factory()
    box(lmp, extra="bond/types 1")
    lmp.command("bond_style tunica/wlc")
    with raises(f"bond_coeff 1: {text}"):
        lmp.command(f"bond_coeff {coeff}")


def test_pair_wlc_lmax_ratio(lmp_factory):
    lmp = lmp_factory()
    box(lmp)
    lmp.command("pair_style tunica neohookean wlc yes")
    with raises("lmax ratios 1.1 0.9 must exceed 1"):
        lmp.command("pair_coeff * * 1 1 1 1 1.1 0.9")


@pytest.mark.parametrize("model", ["hertz", "neohookean", "neohookean/taylor"])
def test_cut_with_contact_model(lmp_factory, model):
    lmp = lmp_factory()
    box(lmp)
    lmp.command(f"pair_style tunica {model}")
    with raises("'cut' applies to model pow only"):
        lmp.command("pair_coeff * * 1 1 cut 1.2")


def test_pow_unknown_coeff_keyword(lmp_factory):
    lmp = lmp_factory()
    box(lmp)
    lmp.command("pair_style tunica pow")
    with raises("unknown keyword 'cutoff' (expected cut)"):
        lmp.command("pair_coeff * * 7e7 7e7 cutoff 1.0")


# ---------------------------------------------------------------- checks at init / first run


@pytest.mark.parametrize("reference", [
    None,   # reference = positions, 1.2 (Ri + Rj) apart
    "far",  # touching now, 1.2 (Ri + Rj) apart in the reference: the reference counts
])
def test_bond_longer_than_lmax(lmp_factory, cells, reference):
    lmp = lmp_factory()
    far = [[0.0, 0.0, 0.0], [0.0, 1.2 * 2 * R, 0.0]]
    if reference is None:
        cells(lmp, far, R, bonds=[(0, 1)])
    else:
        cells(lmp, [[0.0, 0.0, 0.0], [0.0, 2 * R, 0.0]], R, bonds=[(0, 1)], reference=far)
    lmp.command("pair_style tunica neohookean")
    lmp.command(T3_PAIR_COEFF_ISO)
    lmp.command("bond_style tunica/wlc")
    lmp.command("bond_coeff 1 8.93e4 8.93e4 1.05 1.05")
    with pytest.raises(Exception, match=r"bond type 1 between atoms 1 and 2 is 86\.(4|39)\d* long "
                       r"in the reference configuration, not shorter than its lmax = 75\.6\d*"):
        lmp.command("run 0 post no")


def test_bond_longer_than_lmax_without_reference(lmp_factory):
    """Without the Reference property the check uses the positions at the start of the run."""
    lmp = lmp_factory()
    box(lmp, extra="bond/types 1 extra/bond/per/atom 2 extra/special/per/atom 4")
    for c in ["create_atoms 1 single 0 0 0", f"create_atoms 1 single 0 {1.2 * 2 * R} 0",
              f"set group all diameter {2 * R} density 1.0",
              "special_bonds lj/coul 1 1 1", "create_bonds single/bond 1 1 2",
              "bond_style tunica/wlc", "bond_coeff 1 1 1 1.05 1.05"]:
        lmp.command(c)
    with pytest.raises(Exception, match=r"between atoms 1 and 2 is 86\.(4|39)\d* long at the "
                       r"start of the run, not shorter than its lmax = 75\.6"):
        lmp.command("run 0 post no")


def no_reference_system(lmp, bonds):
    """Two touching cells, bpm/sphere, without the d2_xref property."""
    box(lmp, extra="bond/types 1 extra/bond/per/atom 2 extra/special/per/atom 4")
    for c in ["create_atoms 1 single 0 0 0", f"create_atoms 1 single 0 {2 * R} 0",
              f"set group all diameter {2 * R} density 1.0", "special_bonds lj/coul 1 1 1"]:
        lmp.command(c)
    if bonds:
        lmp.command("create_bonds single/bond 1 1 2")


def test_aniso_pair_without_reference(lmp_factory):
    lmp = lmp_factory()
    no_reference_system(lmp, bonds=False)
    lmp.command("pair_style tunica neohookean")
    lmp.command(T3_PAIR_COEFF)
    with raises("pair tunica: anisotropic coefficients need the reference configuration: "
                "define 'fix Reference all property/atom d2_xref 3"):
        lmp.command("run 0 post no")


def test_aniso_bond_without_reference(lmp_factory):
    lmp = lmp_factory()
    no_reference_system(lmp, bonds=True)
    lmp.command("pair_style tunica neohookean")
    lmp.command(T3_PAIR_COEFF_ISO)  # isotropic pair: the bond must complain
    lmp.command("bond_style tunica/wlc")
    lmp.command(T3_BOND_COEFF)
    with raises("bond tunica/wlc: anisotropic coefficients need the reference configuration"):
        lmp.command("run 0 post no")


def test_isotropic_needs_no_reference(lmp_factory):
    lmp = lmp_factory()
    no_reference_system(lmp, bonds=True)
    lmp.command("pair_style tunica neohookean")
    lmp.command(T3_PAIR_COEFF_ISO)
    lmp.command("bond_style tunica/wlc")
    lmp.command("bond_coeff 1 8.93e4 8.93e4 1.1 1.1")
    _, pe = forces_energy(lmp)
    assert math.isfinite(pe)


def test_reference_wrong_shape(lmp_factory):
    lmp = lmp_factory()
    lmp.command("units micro")
    lmp.command("atom_style bpm/sphere")
    lmp.command("fix Reference all property/atom d_xref")  # a scalar, not d2_xref 3
    lmp.command("region box block -200 200 -200 200 -200 200")
    lmp.command("create_box 1 box")
    lmp.command("create_atoms 1 single 0 0 0")
    lmp.command("set group all diameter 72 density 1.0")
    lmp.command("special_bonds lj/coul 1 1 1")
    lmp.command("pair_style tunica neohookean")
    lmp.command(T3_PAIR_COEFF)
    with raises("per-atom property xref must be a double array with 3 columns (d2_xref 3)"):
        lmp.command("run 0 post no")


def test_atomic_style_has_no_radius(lmp_factory):
    lmp = lmp_factory()
    box(lmp, style="atomic")
    lmp.command("create_atoms 1 single 0 0 0")
    lmp.command("mass 1 1.0")
    lmp.command("pair_style tunica neohookean")
    lmp.command("pair_coeff * * 1 1")
    with raises("pair tunica needs a per-atom radius: use an atom style with radius"):
        lmp.command("run 0 post no")


def test_bond_style_has_no_radius(lmp_factory):
    lmp = lmp_factory()
    box(lmp, style="bond", extra="bond/types 1 extra/bond/per/atom 2 extra/special/per/atom 4")
    for c in ["create_atoms 1 single 0 0 0", f"create_atoms 1 single 0 {2 * R} 0",
              "mass 1 1.0", "special_bonds lj/coul 1 1 1", "pair_style zero 100",
              "pair_coeff * *", "create_bonds single/bond 1 1 2",
              "bond_style tunica/wlc", "bond_coeff 1 1 1 1.1 1.1"]:
        lmp.command(c)
    with raises("bond tunica/wlc needs a per-atom radius"):
        lmp.command("run 0 post no")
    # the same for the pair style in that atom style
    lmp.command("pair_style tunica neohookean")
    lmp.command("pair_coeff * * 1 1")
    with raises("pair tunica needs a per-atom radius"):
        lmp.command("run 0 post no")


@pytest.mark.parametrize("special,shown", [("0 1 1", "0 1 1"), ("1 0 1", "1 0 1"),
                                           ("1 1 0.5", "1 1 0.5")])
def test_special_bonds(lmp_factory, cells, special, shown):
    lmp = lmp_factory()
    two_cells(lmp, cells)
    lmp.command(f"special_bonds lj/coul {special}")
    lmp.command("pair_style tunica neohookean")
    lmp.command(T3_PAIR_COEFF)
    lmp.command("bond_style tunica/wlc")
    lmp.command(T3_BOND_COEFF)
    with raises(f"use special_bonds lj/coul 1 1 1 (now special lj = {shown})"):
        lmp.command("run 0 post no")


def test_zero_radius(lmp_factory, cells):
    lmp = lmp_factory()
    two_cells(lmp, cells, bonds=())
    lmp.command("set atom 2 diameter 0")  # bpm/sphere accepts 0 (a point particle)
    lmp.command("pair_style tunica neohookean")
    lmp.command(T3_PAIR_COEFF)
    with raises("pair tunica: atom 2 has radius 0; cell radii must be positive"):
        lmp.command("run 0 post no")


def test_negative_diameter_refused_by_lammps(lmp_factory, cells):
    """LAMMPS itself refuses a negative diameter, before our check can see it."""
    lmp = lmp_factory()
    two_cells(lmp, cells, bonds=())
    with pytest.raises(Exception, match="Invalid diameter value"):
        lmp.command("set atom 1 diameter -1")


@pytest.mark.parametrize("bond", [None, "harmonic"])
def test_compute_wlc_needs_bond_style(lmp_factory, cells, bond):
    lmp = lmp_factory()
    two_cells(lmp, cells, bonds=() if bond is None else ((0, 1),))
    lmp.command("pair_style tunica neohookean")
    lmp.command(T3_PAIR_COEFF)
    if bond:
        lmp.command(f"bond_style {bond}")
        lmp.command(f"bond_coeff 1 1.0 {2 * R}")
    lmp.command("compute W all tunica/wlc")
    lmp.command("thermo_style custom step pe c_W[1] c_W[2]")
    with raises("compute tunica/wlc needs bond_style tunica/wlc"):
        lmp.command("run 0 post no")


def test_compute_wlc_takes_no_arguments(lmp_factory, cells):
    lmp = lmp_factory()
    two_cells(lmp, cells)
    with raises("compute tunica/wlc takes no arguments"):
        lmp.command("compute W all tunica/wlc zcont")


def test_missing_cross_coefficients(lmp_factory, cells):
    """pair tunica does not mix: every I J must be set."""
    lmp = lmp_factory()
    two_cells(lmp, cells, bonds=(), atom_types=[1, 2])
    lmp.command("pair_style tunica neohookean")
    lmp.command("pair_coeff 1 1 23.35 0.24")
    # 2 2 unset: LAMMPS's own check (before ours) lists the status of every type pair
    with pytest.raises(Exception, match=r"(?s)All pair coeffs are not set.*2\s+2: is not set"):
        lmp.command("run 0 post no")
    lmp.command("pair_coeff 2 2 23.35 0.24")
    with raises("pair tunica: coefficients for atom types 1 2 are not set (pair tunica does "
                "not mix coefficients)"):
        lmp.command("run 0 post no")
    lmp.command("pair_coeff 1 2 23.35 0.24")
    _, pe = forces_energy(lmp)
    assert math.isfinite(pe)


def test_model_change_unsets_coefficients(lmp_factory, cells):
    lmp = lmp_factory()
    two_cells(lmp, cells, bonds=())
    lmp.command("pair_style tunica neohookean")
    lmp.command(T3_PAIR_COEFF)
    lmp.command("pair_style tunica neohookean wlc yes")  # new coefficient layout
    with pytest.raises(Exception, match="All pair coeffs are not set"):
        lmp.command("run 0 post no")


def test_pair_write_needs_two_atoms(lmp_factory, cells, tmp_path):
    lmp = lmp_factory()
    cells(lmp, [[0.0, 0.0, 0.0]], R)
    lmp.command("pair_style tunica neohookean")
    lmp.command(T3_PAIR_COEFF_ISO)
    with raises("pair tunica: single() needs the radii of atoms 0 and 1, but only 1 atoms"):
        lmp.command(f"pair_write 1 1 10 r 40 80 {tmp_path / 'p.table'} NH")


def test_bond_write_needs_an_atom(lmp_factory, tmp_path):
    lmp = lmp_factory()
    box(lmp, extra="bond/types 1")
    lmp.command("bond_style tunica/wlc")
    lmp.command("bond_coeff 1 1 1 1.1 1.1")
    with raises("bond tunica/wlc: single() needs the radii of atoms 0 and 0, but only 0 atoms"):
        lmp.command(f"bond_write 1 10 40 80 {tmp_path / 'b.table'} WLC")


# ---------------------------------------------------------------- recovery after an error


def healthy_energy(lmp, cells):
    two_cells(lmp, cells, sep=1.8 * R)
    lmp.command("pair_style tunica neohookean")
    lmp.command(T3_PAIR_COEFF)
    lmp.command("bond_style tunica/wlc")
    lmp.command(T3_BOND_COEFF)
    f, pe = forces_energy(lmp)
    assert math.isfinite(pe) and abs(f[0, 1]) > 0
    return pe


def test_next_instance_works_after_errors(lmp_factory, cells):
    lmp = lmp_factory()
    with pytest.raises(Exception):
        lmp.command("pair_style tunica nonsense")
    lmp.close()
    pe0 = healthy_energy(lmp_factory(), cells)
    # an error raised on one rank (error->one) in the middle of a force computation
    lmp = lmp_factory()
    cells(lmp, [[0.0, 0.0, 0.0], [0.0, 3 * R, 0.0]], R, bonds=[(0, 1)])
    lmp.command("pair_style tunica neohookean")
    lmp.command(T3_PAIR_COEFF)
    lmp.command("bond_style tunica/wlc")
    lmp.command(T3_BOND_COEFF)
    with raises("between atoms 1 and 2"):
        lmp.command("run 0 post no")
    lmp.close()
    assert healthy_energy(lmp_factory(), cells) == pe0


def test_same_instance_recovers_after_errors(lmp_factory, cells):
    lmp = lmp_factory()
    box(lmp)
    for bad in ["pair_style tunica jkr2", "pair_style tunica neohookean frame axis 0 0 0",
                "bond_style tunica/wlc zcont 2"]:
        with pytest.raises(Exception):
            lmp.command(bad)
    lmp.command("clear")
    pe = healthy_energy(lmp, cells)
    lmp2 = lmp_factory()
    assert healthy_energy(lmp2, cells) == pe


# ---------------------------------------------------------------- parameter include files


INCLUDES = ["table3_wmlc_neohookean.in", "table3_wmlc_taylor.in", "table1_wmlc_hertz.in",
            "wmlc_pow.in"]


def include_system(lmp, cells, nbondtypes=1):
    """Two cells along y, overlapping by 0.1 (Ri + Rj), bond types 1 and 2, no bonds (the
    residual file needs a second bond type, which setup_cells does not make)."""
    cmds = ["units micro", "atom_style bpm/sphere", "atom_modify map array",
            "fix Reference all property/atom d2_xref 3 i_layer ghost yes",
            "region box block -200 200 -200 200 -200 200",
            f"create_box 1 box bond/types {nbondtypes} extra/bond/per/atom 4 "
            "extra/special/per/atom 8",
            "special_bonds lj/coul 1 1 1",
            "create_atoms 1 single 0 0 0", f"create_atoms 1 single 0 {1.8 * R} 0",
            f"set group all diameter {2 * R} density 1.0",
            "set atom 1 d2_xref[1] 0 d2_xref[2] 0 d2_xref[3] 0",
            f"set atom 2 d2_xref[1] 0 d2_xref[2] {1.8 * R} d2_xref[3] 0"]
    for c in cmds:
        lmp.command(c)


@pytest.mark.parametrize("name", INCLUDES)
def test_param_include_loads(lmp_factory, cells, name):
    lmp = lmp_factory()
    include_system(lmp, cells, nbondtypes=2 if name.startswith("table3") else 1)
    lmp.command(f"include {MODELS / name}")
    if name.startswith("table3"):
        lmp.command(f"include {MODELS / 'residual_outer_layer.in'}")
    _, pe = forces_energy(lmp)
    assert math.isfinite(pe) and pe > 0


@pytest.mark.parametrize("name", ["jkr_sec41.in", "jkr_table1.in"])
def test_jkr_include_loads(lmp_factory, cells, name):
    lmp = lmp_factory()
    include_system(lmp, cells)
    lmp.command(f"include {MODELS / name}")
    _, pe = forces_energy(lmp)
    assert math.isfinite(pe) and pe < 0  # touching cells start in adhesive contact


def test_frame_variable_substitution(lmp_factory, cells):
    """A multi-word string variable expands into several words of the style line.

    The pair lies along y. Default frame (axis 0 1 0): circumferential, C = C_c. With the
    deck's `variable frame string "frame axis 1 0 0"` defined first (the include's
    declaration then keeps it), the pair is axial, C = C_x; the energy scales with C.
    """
    energies = {}
    for label, pre in [("default", None), ("x", 'variable frame string "frame axis 1 0 0"'),
                       ("cyl", f'variable frame string "frame cylinder 0 0 1 1000 {0.9 * R} 0"')]:
        lmp = lmp_factory()
        include_system(lmp, cells)
        if pre:
            lmp.command(pre)
        lmp.command(f"include {MODELS / 'table3_wmlc_neohookean.in'}")
        _, energies[label] = forces_energy(lmp)
    assert energies["x"] == pytest.approx(energies["default"] * T3["C_x"] / T3["C_c"], rel=1e-12)
    # cylinder about z through (1000, yc, 0) with yc the pair's reference midpoint: there
    # e_theta = -y, the pair is circumferential again
    assert energies["cyl"] == pytest.approx(energies["default"], rel=1e-12)


def test_frame_from_command_line(lmp_factory, cells):
    """-var frame must be one argument; split into words it becomes an index variable."""
    ok = lmp_factory("-var", "frame", "frame axis 1 0 0")
    include_system(ok, cells)
    ok.command(f"include {MODELS / 'table3_wmlc_neohookean.in'}")
    assert ok.extract_variable("frame") == "frame axis 1 0 0"
    split = lmp_factory("-var", "frame", "frame", "axis", "1", "0", "0")
    include_system(split, cells)
    # the style line then reads "frame zcont 0.95": the frame kind is what is wrong
    with raises("unknown frame kind 'zcont' (expected axis or cylinder)"):
        split.command(f"include {MODELS / 'table3_wmlc_neohookean.in'}")


def test_reference_without_ghost_yes(lmp_factory):
    lmp = lmp_factory()
    for c in ["units micro", "atom_style bpm/sphere", "boundary f f f",
              "fix Reference all property/atom d2_xref 3", "region b block -100 100 -100 100 -100 100",
              "create_box 1 b", "create_atoms 1 single 0 0 0", "create_atoms 1 single 0 70 0",
              "set group all diameter 72 density 1", "pair_style tunica neohookean",
              T3_PAIR_COEFF]:
        lmp.command(c)
    with raises("the reference positions must reach ghost atoms"):
        lmp.command("run 0 post no")
