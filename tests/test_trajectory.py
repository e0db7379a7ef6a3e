"""MDAnalysis support: a tunica data file and a dump trajectory load as a Universe, and the
stretch analysis recovers an imposed affine deformation; the file formats (tunica.formats)."""

from __future__ import annotations

import numpy as np
import pytest
from tunica import formats, lattice, measure, trajectory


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
    formats.write_data(lat, path)
    return lat, path


def test_read_data(strip):
    lat, path = strip
    cells = formats.read_data(path)
    np.testing.assert_array_equal(cells.reference, lat.positions)
    np.testing.assert_array_equal(cells.position, lat.positions)
    np.testing.assert_array_equal(cells.layer, lat.layer)
    np.testing.assert_array_equal(np.sort(cells.bonds, axis=1), lat.bonds)
    np.testing.assert_array_equal(cells.box, lat.box)
    assert np.all(cells.radius == 36.0)


def test_universe_and_stretch_analysis(strip, tmp_path):
    """An affine stretch along y with incompressible lateral contraction: the analysis gives the
    imposed stretch, and lateral stretches equal to a numpy computation of the deck's
    definitions (grips from frame 0, slab of 4R about the grips' mid-plane, extent + 2R)"""
    lat, path = strip
    ids = np.arange(1, lat.n_atoms + 1)
    dump = tmp_path / "traj.dump"
    stretches = [1.0, 1.1, 1.2]
    for k, lam in enumerate(stretches):
        scale = np.array([lam**-0.5, lam, lam**-0.5])
        write_dump(dump, ids, lat.positions * scale, lat.box * scale[:, None] * 2, k)
    u = trajectory.universe(path, dump)
    assert u.atoms.n_atoms == lat.n_atoms and len(u.bonds) == lat.n_bonds
    assert u.trajectory.n_frames == 3
    ana = trajectory.StretchAnalysis(u.atoms, "circumferential", radius=36.0).run()
    p0 = lat.positions
    lo, hi = p0[:, 1] <= p0[:, 1].min() + 100.0, p0[:, 1] >= p0[:, 1].max() - 100.0
    L0 = p0[hi, 1].mean() - p0[lo, 1].mean()
    ext0 = None
    for k, lam in enumerate(stretches):
        x = p0 * np.array([lam**-0.5, lam, lam**-0.5])
        mid = 0.5 * (x[lo, 1].mean() + x[hi, 1].mean())
        slab = np.abs(x[:, 1] - mid) <= 72.0
        ext = np.ptp(x[slab], axis=0) + 72.0
        ext0 = ext if ext0 is None else ext0
        assert ana.results.lam[k] == pytest.approx((x[hi, 1].mean() - x[lo, 1].mean()) / L0,
                                                   rel=1e-6)
        assert ana.results.lam[k] == pytest.approx(lam, rel=1e-6)
        assert ana.results.lambda_axial[k] == pytest.approx(ext[0] / ext0[0], rel=1e-6)
        assert ana.results.lambda_radial[k] == pytest.approx(ext[2] / ext0[2], rel=1e-6)
        assert ana.results.area[k] == pytest.approx(ext[0] * ext[2], rel=1e-6)
        assert ana.results.bond_length_max[k] == pytest.approx(72.0 * lam, rel=1e-6)
    assert ana.results.J[0] == pytest.approx(1.0)
    assert np.all(np.diff(ana.results.area) < 0)


def test_bad_direction(strip):
    _, path = strip
    u = trajectory.universe(path)
    with pytest.raises(ValueError, match="direction = 'w' must be one of"):
        trajectory.StretchAnalysis(u.atoms, "w")
    # the data-only Universe lives in memory: it outlives the temporary topology file
    assert len(u.atoms.positions) == 90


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


def test_read_dump_frames(strip, tmp_path):
    lat, _ = strip
    ids = np.arange(1, lat.n_atoms + 1)
    dump = tmp_path / "two.dump"
    write_dump(dump, ids, lat.positions, lat.box, 0)
    write_dump(dump, ids[::-1], 2 * lat.positions[::-1], lat.box, 1)
    frames = formats.read_dump(dump)
    assert [f.timestep for f in frames] == [0, 1]
    np.testing.assert_array_equal(frames[1]["id"], ids)  # sorted by id
    np.testing.assert_allclose(frames[1]["x"], 2 * lat.positions[:, 0])


def test_measure_grips():
    x = np.array([[0, 0.0, 0], [0, 50.0, 0], [0, 120.0, 0], [0, 300.0, 0], [0, 390.0, 0]])
    lo, hi = measure.grips(x, "y", 100.0)
    np.testing.assert_array_equal(lo, [True, True, False, False, False])
    np.testing.assert_array_equal(hi, [False, False, False, True, True])
