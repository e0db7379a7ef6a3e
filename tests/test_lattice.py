"""Tests of tunica.lattice (HCP strips, rings, tubes; LAMMPS data files) and tunica-lattice.

Pure numpy/scipy except the LAMMPS read tests, which are skipped without the lammps module.
Units um.
"""

from __future__ import annotations

import gzip
import math

import numpy as np
import pytest
from support import INPUTS
from tunica import formats
from tunica import lattice as lat
from tunica.cli_lattice import main as cli_main

R = 36.0
D = 2.0 * R
DZ = D * math.sqrt(2.0 / 3.0)


@pytest.fixture(scope="module")
def paper_strip():
    return lat.hcp_strip()


@pytest.fixture(scope="module")
def small_strip():
    return lat.hcp_strip(length=600.0, width=500.0, thickness=320.0)


@pytest.fixture(scope="module")
def cut_ring():
    return lat.ring(length=600.0)


@pytest.fixture(scope="module")
def closed_tube():
    return lat.tube(length=600.0)


def bond_vectors(lattice):
    p = lattice.positions
    return p[lattice.bonds[:, 1]] - p[lattice.bonds[:, 0]]


def layer_step(lattice):
    return np.diff(lattice.layer[lattice.bonds], axis=1).ravel()


# --------------------------------------------------------------------------------------------
# strip
# --------------------------------------------------------------------------------------------
def test_paper_strip_counts(paper_strip):
    # The brief quoted "about 22,311 cells and 118,146 bonds" (source not given; the paper
    # states no count). With the rule used here -- every cell fully inside 7210 x 2810 x 320 um
    # -- we get 22,137 cells and 117,398 bonds (0.8 % / 0.6 % fewer). Per layer: 115 rows along
    # x (114 * sqrt(3) R + 2R = 7180 um, also with the R/sqrt(3) shift of odd layers); along y a
    # row holds floor(w) or floor(w - 1/2) cells, w = 2810 / 72 = 39.03, i.e. 39 or 38: the
    # rows staggered by R lose their last cell. Counts like 22,311 arise when edge rows are
    # treated differently (e.g. staggered rows allowed to stick out by R).
    s = paper_strip
    assert s.n_layers == 5
    rows_a, rows_b = 115, 115
    per_layer = [58 * 38 + 57 * 39, 58 * 39 + 57 * 38]  # even rows first: A has c=0, B c=1/2
    assert rows_a * 38 < per_layer[0] < rows_b * 39
    assert s.n_atoms == 3 * per_layer[0] + 2 * per_layer[1] == 22137
    assert s.n_bonds == 117398
    assert abs(s.n_atoms / 22311 - 1) < 0.01 and abs(s.n_bonds / 118146 - 1) < 0.01


def test_strip_fits_and_is_centred(paper_strip):
    s = paper_strip
    p = s.positions
    extent = p.max(axis=0) - p.min(axis=0) + D
    assert np.all(extent <= np.array([7210.0, 2810.0, 320.0]) + 1e-9)
    assert extent[2] + DZ > 320.0  # a sixth layer would not fit
    np.testing.assert_allclose(p.min(axis=0), -p.max(axis=0), atol=1e-9)
    # box: every sphere inside, at least half the extent of padding on each side
    lo, hi = s.box[:, 0], s.box[:, 1]
    assert np.all(p.min(axis=0) - R - lo >= 0.5 * extent - 1e-9)
    assert np.all(hi - p.max(axis=0) - R >= 0.5 * extent - 1e-9)


def test_strip_layers_along_z(paper_strip):
    s = paper_strip
    z_of_layer = np.array([s.positions[s.layer == k, 2] for k in range(5)], dtype=object)
    for k, z in enumerate(z_of_layer):
        np.testing.assert_allclose(z, z_of_layer[0][0] + k * DZ, atol=1e-9)


def test_strip_bulk_coordination_is_12(paper_strip):
    s = paper_strip
    bulk = lat.bulk_mask(s)
    assert bulk.sum() > 10000
    same, up, down = lat.neighbour_counts(s)
    assert np.all(same[bulk] == 6) and np.all(up[bulk] == 3) and np.all(down[bulk] == 3)
    assert np.all(lat.coordination(s) <= 12)
    assert np.all(lat.coordination(s)[bulk] == 12)


def test_strip_bond_lengths_are_2R(paper_strip):
    np.testing.assert_allclose(lat.bond_lengths(paper_strip), D, rtol=1e-12)
    assert np.all(paper_strip.bonds[:, 0] < paper_strip.bonds[:, 1])


def test_strip_bond_directions(small_strip):
    v = bond_vectors(small_strip)
    u = v / np.linalg.norm(v, axis=1)[:, None]
    along_y = (np.abs(u[:, 1]) == 1.0) & (v[:, 0] == 0.0) & (v[:, 2] == 0.0)
    assert along_y.sum() > 0
    assert np.max(np.abs(u[:, 0])) < math.cos(math.radians(30.0)) + 1e-12  # none along x
    # in-layer bonds at 0, 60, 120 degrees from +y (bonds are unordered: modulo 180)
    inl = layer_step(small_strip) == 0
    ang = np.degrees(np.arctan2(u[inl, 0], u[inl, 1])) % 180.0
    nearest = np.round(ang / 60.0) * 60.0
    np.testing.assert_allclose(ang, nearest, atol=1e-9)
    assert set(np.unique(nearest % 180.0)) == {0.0, 60.0, 120.0}


def test_strip_abab_stacking(small_strip):
    s = small_strip

    def xy(k):
        p = s.positions[s.layer == k, :2]
        return p[np.lexsort((p[:, 1], p[:, 0]))]

    np.testing.assert_allclose(xy(2), xy(0), atol=1e-9)  # hcp, not fcc
    np.testing.assert_allclose(xy(3), xy(1), atol=1e-9)
    # layer 1 sits on the hollow sites of layer 0: in-plane distance 2R/sqrt(3) to 3 sites
    a, b = xy(0), xy(1)
    d = np.linalg.norm(b[:, None, :] - a[None, :, :], axis=2)
    assert d.min() == pytest.approx(D / math.sqrt(3.0), rel=1e-12)


def test_find_bonds_matches_brute_force(small_strip):
    p = small_strip.positions
    d = np.linalg.norm(p[:, None] - p[None], axis=2)
    i, j = np.nonzero(np.triu(d <= D * (1 + lat.STRIP_TOL), k=1))
    np.testing.assert_array_equal(small_strip.bonds, np.column_stack([i, j]))


@pytest.mark.parametrize("axis", ["x", "y"])
def test_periodic_strip_is_a_perfect_lattice_across_its_boundary(axis):
    """bonds cross the periodic boundary with length 2R (minimum image, brute force), every
    inner-layer cell away from the free edges has 12, and the period is a whole number of rows
    (x: even, to keep the row stagger) or of cells (y)"""
    s = lat.hcp_strip(length=600.0 if axis == "y" else 280.0, width=290.0 if axis == "y"
                      else 600.0, thickness=320.0, periodic=axis)
    a = "xy".index(axis)
    period = s.box[a, 1] - s.box[a, 0]
    step = lat.row_spacing(R) if axis == "x" else D
    n = period / step
    assert n == pytest.approx(round(n), abs=1e-9) and (axis == "y" or round(n) % 2 == 0)
    p = s.positions
    delta = p[:, None] - p[None]
    delta[..., a] -= period * np.round(delta[..., a] / period)
    d = np.linalg.norm(delta, axis=2)
    i, j = np.nonzero(np.triu(d <= D * (1 + lat.STRIP_TOL), k=1))
    np.testing.assert_array_equal(s.bonds, np.column_stack([i, j]))
    np.testing.assert_allclose(d[i, j], D, rtol=1e-9)
    crossing = np.abs(p[i, a] - p[j, a]) > 2 * D
    assert crossing.sum() > 0
    bulk = lat.bulk_mask(s)
    assert bulk.sum() > 0
    assert np.all(lat.coordination(s)[bulk] == 12)


# --------------------------------------------------------------------------------------------
# ring and tube
# --------------------------------------------------------------------------------------------
def test_ring_layers_and_rows(cut_ring):
    r = cut_ring
    rad = np.hypot(r.positions[:, 1], r.positions[:, 2])
    expected = 1400.0 + R + DZ * np.arange(r.n_layers)
    np.testing.assert_allclose(rad, expected[r.layer], rtol=1e-12)
    assert r.n_layers == 5 and r.cut
    # rows follow e_theta: bonds within a row (same x) point along e_theta at their midpoint
    v = bond_vectors(r)
    in_row = (layer_step(r) == 0) & (np.abs(v[:, 0]) < 1e-9)
    assert in_row.sum() > 0
    mid = 0.5 * (r.positions[r.bonds[in_row, 0]] + r.positions[r.bonds[in_row, 1]])
    theta = np.arctan2(mid[:, 2], mid[:, 1])
    e_theta = np.column_stack([np.zeros_like(theta), -np.sin(theta), np.cos(theta)])
    cosang = np.abs(np.sum(v[in_row] * e_theta, axis=1)) / np.linalg.norm(v[in_row], axis=1)
    np.testing.assert_allclose(cosang, 1.0, atol=1e-12)


def test_ring_no_bond_crosses_cut(cut_ring, closed_tube):
    assert not lat.crosses_cut(cut_ring.positions, cut_ring.bonds).any()
    theta = lat.polar_angle(cut_ring.positions)
    rad = np.hypot(cut_ring.positions[:, 1], cut_ring.positions[:, 2])
    # cells stay on their side of the cut plane (to within the 0.5 % chord adjustment)
    m = np.minimum(theta, 2 * np.pi - theta)
    gap = np.where(m < np.pi / 2, rad * np.sin(m), rad)  # distance to the cut half-plane
    assert np.all(gap >= R * (1 - 0.005))
    assert lat.crosses_cut(closed_tube.positions, closed_tube.bonds).sum() > 0
    closed = lat.ring(length=600.0, cut=False)
    assert closed.n_atoms == closed_tube.n_atoms and closed.n_bonds == closed_tube.n_bonds


def test_ring_neighbour_distance_spread(cut_ring, closed_tube):
    for r in (cut_ring, closed_tube):
        d = lat.bond_lengths(r) / D
        inl = layer_step(r) == 0
        assert 0.995 < d[inl].min() and d[inl].max() < 1.005  # in-layer within 0.5 %
        # between layers the stacking registry slips: down to sqrt(3) R (near on-top)
        assert d[~inl].min() == pytest.approx(math.sqrt(3.0) / 2.0, rel=1e-9)
        assert d[~inl].max() <= 1.0 + r.tol
        assert np.all(np.abs(layer_step(r)) <= 1)


def test_tube_bulk_coordination(closed_tube):
    t = closed_tube
    bulk = lat.bulk_mask(t)
    same, up, down = lat.neighbour_counts(t)
    c = lat.coordination(t)[bulk]
    assert np.all(same[bulk] == 6)
    assert np.all((up[bulk] >= 1) & (up[bulk] <= 3) & (down[bulk] >= 1) & (down[bulk] <= 3))
    assert 8 <= c.min() and c.max() == 12 and 9.0 < c.mean() < 10.0


def test_tube_equal_counts_keeps_12():
    t = lat.tube(length=600.0, equal_counts=True)
    bulk = lat.bulk_mask(t)
    assert np.all(lat.coordination(t)[bulk] == 12)
    d = lat.bond_lengths(t) / D
    assert d.max() <= 1.0 + t.tol and d.min() > 0.9


def test_ring_segment_inside_wedge():
    seg = lat.ring(angle=60.0, length=400.0)
    theta = lat.polar_angle(seg.positions)
    rad = np.hypot(seg.positions[:, 1], seg.positions[:, 2])
    assert np.all(rad * np.sin(theta) >= R * (1 - 1e-9))
    assert np.all(rad * np.sin(math.radians(60.0) - theta) >= R * (1 - 1e-9))
    inl = layer_step(seg) == 0
    np.testing.assert_allclose(lat.bond_lengths(seg)[inl], D, rtol=2e-4)  # exact chord 2R


# --------------------------------------------------------------------------------------------
# validation
# --------------------------------------------------------------------------------------------
@pytest.mark.parametrize("build, kwargs, text", [
    (lat.hcp_strip, dict(thickness=50.0), "thickness = 50 um is smaller than one cell diameter"),
    (lat.hcp_strip, dict(thickness=100.0), "thickness = 100 um fits only one layer"),
    (lat.hcp_strip, dict(width=60.0), "width = 60 um"),
    (lat.hcp_strip, dict(length=80.0), "length = 80 um"),
    (lat.hcp_strip, dict(length=-1.0), "length = -1.0"),
    (lat.hcp_strip, dict(width=float("nan")), "width = nan"),
    (lat.hcp_strip, dict(radius=0.0), "radius = 0.0"),
    (lat.hcp_strip, dict(radius=float("inf")), "radius = inf"),
    (lat.ring, dict(inner_radius=0.0), "inner_radius = 0.0"),
    (lat.ring, dict(inner_radius=-5.0), "inner_radius = -5.0"),
    (lat.ring, dict(angle=0.0), "angle = 0 deg"),
    (lat.ring, dict(angle=400.0), "angle = 400 deg"),
    (lat.ring, dict(angle=float("nan")), "angle = nan deg"),
    (lat.ring, dict(angle=1.0), "angle = 1 deg is too small"),
    (lat.ring, dict(tol=-0.1), "tol = -0.1"),
    (lat.tube, dict(length=10.0), "length = 10 um is smaller than one cell diameter"),
    (lat.tube, dict(thickness=0.0), "thickness = 0.0"),
])
def test_bad_input_raises(build, kwargs, text):
    with pytest.raises(ValueError) as err:
        build(**kwargs)
    assert text in str(err.value)


# --------------------------------------------------------------------------------------------
# data files
# --------------------------------------------------------------------------------------------
def parse_data(path):
    """Minimal LAMMPS data-file parser: header counts, box, and numeric sections."""
    opener = gzip.open if str(path).endswith(".gz") else open
    with opener(path, "rt") as f:
        lines = [ln.split("#")[0].strip() for ln in f.read().splitlines()[1:]]
    head, box, sections, name = {}, {}, {}, None
    for ln in lines:
        if not ln:
            continue
        words = ln.split()
        if ln in ("Atoms", "Bonds", "Reference"):
            name = ln
            sections[name] = []
        elif name is not None:
            sections[name].append([float(w) for w in words])
        elif words[-1].endswith("hi"):
            box[words[-1][0]] = (float(words[0]), float(words[1]))
        else:
            head[" ".join(words[1:])] = int(words[0])
    return head, box, {k: np.array(v) for k, v in sections.items()}


@pytest.mark.parametrize("name", ["strip.data", "strip.data.gz"])
def test_data_file_round_trip(tmp_path, small_strip, name):
    s = small_strip
    path = tmp_path / name
    formats.write_data(s, path, comment="test\nstrip")
    if name.endswith(".gz"):
        with open(path, "rb") as f:
            assert f.read(2) == b"\x1f\x8b"
    head, box, sec = parse_data(path)
    assert head == {"atoms": s.n_atoms, "bonds": s.n_bonds, "atom types": 1, "bond types": 1}
    np.testing.assert_array_equal([box[a] for a in "xyz"], s.box)
    atoms, bonds, ref = sec["Atoms"], sec["Bonds"], sec["Reference"]
    np.testing.assert_array_equal(atoms[:, 0], np.arange(1, s.n_atoms + 1))
    np.testing.assert_array_equal(atoms[:, 1:5], [[1, 1, D, 1.0]] * s.n_atoms)
    np.testing.assert_array_equal(atoms[:, 5:8], s.positions)  # exact: 17 digits
    np.testing.assert_array_equal(bonds[:, 0], np.arange(1, s.n_bonds + 1))
    np.testing.assert_array_equal(bonds[:, 1], 1)
    np.testing.assert_array_equal(bonds[:, 2:4] - 1, s.bonds)
    np.testing.assert_array_equal(ref[:, 0], atoms[:, 0])
    np.testing.assert_array_equal(ref[:, 1:4], s.positions)
    np.testing.assert_array_equal(ref[:, 4], s.layer)


def test_data_file_types(tmp_path, small_strip):
    s = lat.Lattice(**{**small_strip.__dict__, "atom_type": 1 + small_strip.layer,
                       "bond_type": None})
    formats.write_data(s, tmp_path / "t.data")
    head, _, sec = parse_data(tmp_path / "t.data")
    assert head["atom types"] == s.n_layers
    np.testing.assert_array_equal(sec["Atoms"][:, 2], 1 + s.layer)


# --------------------------------------------------------------------------------------------
# command line
# --------------------------------------------------------------------------------------------
def test_cli_writes_file(tmp_path, capsys):
    out = tmp_path / "s.data"
    rc = cli_main(["strip", "--length", "600", "--width", "500", "-o", str(out)])
    assert rc == 0
    line = capsys.readouterr().out.strip()
    s = lat.hcp_strip(length=600.0, width=500.0)
    assert f"{s.n_atoms} cells, {s.n_bonds} bonds, 5 layers" in line
    assert "bulk coordination 12-12" in line and "\n" not in line
    assert parse_data(out)[0]["atoms"] == s.n_atoms


def test_cli_ring_and_tube(tmp_path, capsys):
    assert cli_main(["ring", "--angle", "90", "--length", "400", "-o",
                     str(tmp_path / "r.data.gz")]) == 0
    assert cli_main(["tube", "--length", "400", "--tol", "0.05", "-o",
                     str(tmp_path / "t.data")]) == 0
    out = capsys.readouterr().out.splitlines()
    assert out[0].startswith("ring:") and out[1].startswith("tube:")


def test_cli_error(tmp_path, capsys):
    rc = cli_main(["strip", "--thickness", "50", "-o", str(tmp_path / "x.data")])
    assert rc == 2
    err = capsys.readouterr().err
    assert err.startswith("ERROR: thickness = 50 um")
    assert not (tmp_path / "x.data").exists()


# --------------------------------------------------------------------------------------------
# LAMMPS
# --------------------------------------------------------------------------------------------
@pytest.fixture
def lmp(lmp_factory):
    return lmp_factory()


def check_in_lammps(lmp, lattice):
    """Counts, radii, density, molecule IDs, positions and Reference data in LAMMPS."""
    lmp.command("bond_style zero")
    lmp.command("bond_coeff *")
    assert lmp.get_natoms() == lattice.n_atoms
    assert lmp.extract_global("nbonds") == lattice.n_bonds
    ids = np.array(lmp.numpy.extract_atom("id"))
    order = np.argsort(ids)
    get = {k: np.array(lmp.numpy.extract_atom(k))[order]
           for k in ("x", "radius", "rmass", "molecule", "type", "d2_xref", "i_layer")}
    np.testing.assert_array_equal(get["radius"], lattice.radius)
    np.testing.assert_allclose(get["rmass"], 4.0 / 3.0 * np.pi * R**3, rtol=1e-12)  # density 1
    np.testing.assert_array_equal(get["molecule"], 1)
    np.testing.assert_array_equal(get["type"], 1)
    np.testing.assert_array_equal(get["x"], lattice.positions)
    np.testing.assert_array_equal(get["d2_xref"], lattice.positions)
    np.testing.assert_array_equal(get["i_layer"], lattice.layer)
    boxlo, boxhi = lmp.extract_box()[:2]
    np.testing.assert_array_equal(np.column_stack([boxlo, boxhi]), lattice.box)


@pytest.mark.parametrize("name", ["s.data", "s.data.gz"])
def test_lammps_reads_data_file(tmp_path, lmp, small_strip, name):
    path = tmp_path / name
    formats.write_data(small_strip, path)
    lmp.file(str(INPUTS / "system" / "cells.in"))  # the decks' cell system
    lmp.command("boundary f f f")
    lmp.command(f"read_data {path} fix Reference NULL Reference")
    check_in_lammps(lmp, small_strip)


def test_create_in_lammps(lmp, cut_ring):
    lat.create_in_lammps(lmp, cut_ring, boundary="f f f")
    assert lmp.extract_global("units") == "micro"
    assert lmp.extract_global("atom_style") == "bpm/sphere"
    check_in_lammps(lmp, cut_ring)


def test_create_in_lammps_appends(lmp, small_strip):
    lat.create_in_lammps(lmp, small_strip)
    lat.create_in_lammps(lmp, small_strip)
    assert lmp.get_natoms() == 2 * small_strip.n_atoms
    assert lmp.extract_global("nbonds") == 2 * small_strip.n_bonds


# --------------------------------------------------------------------------------------------
# outer-layer bond type (residual stress scenes, paper section 4.3)
# --------------------------------------------------------------------------------------------
def _outermost(values):
    """True where `values` (z of a strip, radius of a ring) is that of the outermost layer."""
    return values > values.max() - 0.5 * DZ


@pytest.mark.parametrize("geometry", ["strip", "periodic", "ring", "segment", "tube"])
def test_outer_bond_type(geometry):
    build = {"strip": lambda **k: lat.hcp_strip(600.0, 500.0, 320.0, **k),
             "periodic": lambda **k: lat.hcp_strip(600.0, 500.0, 320.0, periodic="x", **k),
             "ring": lambda **k: lat.ring(length=200.0, **k),
             "segment": lambda **k: lat.ring(length=200.0, angle=60.0, **k),
             "tube": lambda **k: lat.tube(length=200.0, **k)}[geometry]
    plain, typed = build(), build(outer_bond_type=3)
    # the same cells and bonds; only the types differ
    np.testing.assert_array_equal(plain.positions, typed.positions)
    np.testing.assert_array_equal(plain.bonds, typed.bonds)
    assert set(plain.bond_type) == {1}
    p = typed.positions
    # outermost: by position (largest z for a strip, largest radius for a bent lattice), not by
    # the layer index the generator assigned
    where = p[:, 2] if typed.geometry == "strip" else np.hypot(p[:, 1], p[:, 2])
    out = _outermost(where)
    expected = np.where(out[typed.bonds[:, 0]] & out[typed.bonds[:, 1]], 3, 1)
    np.testing.assert_array_equal(typed.bond_type, expected)
    # every outer cell has bonds of type 3, and they are in-layer bonds (6 per cell in the bulk)
    n3 = np.bincount(typed.bonds[typed.bond_type == 3].ravel(), minlength=typed.n_atoms)
    assert np.all(n3[out] >= 2) and np.all(n3[~out] == 0) and n3.max() == 6


def test_outer_bond_type_in_data_file_and_cli(tmp_path, capsys):
    path = tmp_path / "r.data"
    assert cli_main(["ring", "--angle", "60", "--length", "200", "--outer-bond-type", "2",
                     "-o", str(path)]) == 0
    head, _, sec = parse_data(path)
    assert head["bond types"] == 2
    ring = lat.ring(length=200.0, angle=60.0, outer_bond_type=2)
    np.testing.assert_array_equal(sec["Bonds"][:, 1], ring.bond_type)
    back = formats.read_data(path)
    np.testing.assert_array_equal(back.bond_types, ring.bond_type)


@pytest.mark.parametrize("value", [0, 1, -2, 2.5, True, "2"])
def test_outer_bond_type_bad(value):
    with pytest.raises(ValueError, match="outer_bond_type = .* must be an integer >= 2"):
        lat.hcp_strip(600.0, 500.0, 320.0, outer_bond_type=value)
    with pytest.raises(ValueError, match="outer_bond_type"):
        lat.ring(length=200.0, outer_bond_type=value)
