"""MDAnalysis support: a tunica data file and a dump trajectory load as a Universe, and the
stretch analysis recovers an imposed affine deformation."""

from __future__ import annotations

import numpy as np
import pytest

from tunica import lattice, trajectory


def write_dump(path, ids, positions, box, step):
    with open(path, "a") as f:
        f.write(f"ITEM: TIMESTEP\n{step}\nITEM: NUMBER OF ATOMS\n{len(ids)}\n")
        f.write("ITEM: BOX BOUNDS ff ff ff\n")
        for lo, hi in box:
            f.write(f"{lo} {hi}\n")
        f.write("ITEM: ATOMS id type x y z\n")
        for i, (x, y, z) in zip(ids, positions):
            f.write(f"{i} 1 {x:.17g} {y:.17g} {z:.17g}\n")


@pytest.fixture
def strip(tmp_path):
    lat = lattice.hcp_strip(600.0, 400.0, 150.0)
    path = tmp_path / "strip.data"
    lattice.write_data(lat, path)
    return lat, path


def test_read_cells(strip):
    lat, path = strip
    cells = trajectory.read_cells(path)
    np.testing.assert_array_equal(cells.reference, lat.positions)
    np.testing.assert_array_equal(cells.layer, lat.layer)
    np.testing.assert_array_equal(np.sort(cells.bonds, axis=1), lat.bonds)
    assert np.all(cells.radius == 36.0)


def test_universe_and_stretch_analysis(strip, tmp_path):
    lat, path = strip
    ids = np.arange(1, lat.n_atoms + 1)
    dump = tmp_path / "traj.dump"
    stretches = [1.0, 1.1, 1.2]
    for k, lam in enumerate(stretches):
        # affine: stretch along y, contract laterally as an incompressible solid would
        scale = np.array([lam**-0.5, lam, lam**-0.5])
        write_dump(dump, ids, lat.positions * scale, lat.box * scale[:, None] * 2, k)
    u = trajectory.universe(path, dump)
    assert u.atoms.n_atoms == lat.n_atoms and len(u.bonds) == lat.n_bonds
    assert u.trajectory.n_frames == 3
    ana = trajectory.StretchAnalysis(u.atoms, pull="y", radius=36.0).run()
    # extents of centres + 2R scale affinely only for the centre part: compare with numpy
    for k, lam in enumerate(stretches):
        scale = np.array([lam**-0.5, lam, lam**-0.5])
        x = lat.positions * scale
        ext = np.ptp(x, axis=0) + 72.0
        ext0 = np.ptp(lat.positions, axis=0) + 72.0
        assert ana.results.lambda_circumferential[k] == pytest.approx(ext[1] / ext0[1])
        assert ana.results.lambda_axial[k] == pytest.approx(ext[0] / ext0[0], rel=1e-6)
        assert ana.results.bond_length_max[k] == pytest.approx(72.0 * lam, rel=1e-6)
    assert ana.results.J[0] == pytest.approx(1.0)
    assert np.all(np.diff(ana.results.cross_section) < 0)


def test_bad_pull_axis(strip):
    _, path = strip
    u = trajectory.universe(path)
    with pytest.raises(ValueError, match="pull = 'w' must be one of x, y, z"):
        trajectory.StretchAnalysis(u.atoms, pull="w")


def test_plots_render(tmp_path):
    from tunica import experiment, plotting

    lam = np.linspace(1.0, 1.3, 10)
    ax = plotting.plot_stress_stretch(
        [experiment.Curve(lam, experiment.demiray_stress(lam), "model")],
        experiment.demiray_curve())
    assert len(ax.lines) == 2
    lat = lattice.hcp_strip(600.0, 400.0, 150.0)
    ax = plotting.plot_sample(lat.positions, lat.positions[:, 0], label="x [um]")
    ax.get_figure().savefig(tmp_path / "sample.png")
    assert (tmp_path / "sample.png").stat().st_size > 1000


def test_read_dump_last_snapshot(strip, tmp_path):
    lat, _ = strip
    ids = np.arange(1, lat.n_atoms + 1)
    dump = tmp_path / "two.dump"
    write_dump(dump, ids, lat.positions, lat.box, 0)
    write_dump(dump, ids[::-1], 2 * lat.positions[::-1], lat.box, 1)
    cols = trajectory.read_dump(dump)
    np.testing.assert_array_equal(cols["id"], ids)
    np.testing.assert_allclose(cols["x"], 2 * lat.positions[:, 0])
