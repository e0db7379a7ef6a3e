"""Stent deployment (paper 4.4): strut pattern geometry, the cylindrical stress rotation against
numpy, and the scene on a short thin tube: strut cells end at the prescribed radius, the ends
are free, the deck's per-cell hoop stress is the package's, serial = MPI."""

from __future__ import annotations

import math

import numpy as np
import pytest

from tunica import lattice, runner, stress
from tunica.scenes import stent
from tunica.scenes.stent import pattern as pat
from tunica.scenes.stent.cli import group_lines
from tunica.scenes.stent.result import read_struts

#: a short thin tube (2 layers, 200 um lumen, 520 um long, 350 cells) with a 2-ring stent of
#: 3 crowns; the strut cells end about 55 um (1.5 rows) before the last cells of the tube;
#: the struts go to u_r = 10 and 20 um
SHORT = dict(inner_radius=200, thickness=140, length=520, rings=2, crowns=3, ring_height=120,
             link_length=80, links=2, strut_width=90)
#: the tolerances of the short runs: dynamics to a largest force component of 0.5 nN (time
#: step 0.9 x the Gershgorin bound), the minimize check and the minimize drive to 0.05 nN
TOL = dict(ftol=0.05, dyn_ftol=0.5, check_ftol=0.05, dt_safety=0.9)


# ---------------------------------------------------------------------------------------------
# cylindrical components against numpy rotation matrices
# ---------------------------------------------------------------------------------------------
def _rotation_reference(t: np.ndarray, pos: np.ndarray, axis: np.ndarray, centre: np.ndarray
                        ) -> np.ndarray:
    """Q T Q^T with Q built by rotating the x axis onto `axis` (Rodrigues) and the polar angle
    taken in that frame: an independent construction of the cylindrical basis."""
    n = axis / np.linalg.norm(axis)
    ex = np.array([1.0, 0.0, 0.0])
    v, c = np.cross(ex, n), float(ex @ n)
    vx = np.array([[0, -v[2], v[1]], [v[2], 0, -v[0]], [-v[1], v[0], 0]])
    rot = np.eye(3) + vx + vx @ vx / (1.0 + c)  # maps ex to n (c != -1 here)
    out = []
    for ti, p in zip(t, pos):
        q = rot.T @ (p - centre)  # the point in the frame whose x axis is the cylinder axis
        th = math.atan2(q[2], q[1])
        local = np.array([[0, math.cos(th), math.sin(th)],      # e_r
                          [0, -math.sin(th), math.cos(th)],     # e_theta
                          [1.0, 0, 0]])                         # e_z (axis)
        qmat = local @ rot.T  # rows: e_r, e_theta, e_z in lab coordinates
        m = qmat @ ti @ qmat.T
        out.append([m[0, 0], m[1, 1], m[2, 2], m[0, 1], m[0, 2], m[1, 2]])
    return np.array(out)


def test_cylindrical_rotation_matches_numpy():
    rng = np.random.default_rng(7)
    n = 200
    a = rng.normal(size=(n, 3, 3))
    t = a + a.transpose(0, 2, 1)
    voigt = np.column_stack([t[:, 0, 0], t[:, 1, 1], t[:, 2, 2], t[:, 0, 1], t[:, 0, 2],
                             t[:, 1, 2]])
    for axis, centre in [((1.0, 0, 0), (0, 0, 0)), ((0.3, -0.5, 0.8), (10.0, -3.0, 2.0))]:
        axis, centre = np.array(axis), np.array(centre)
        pos = rng.normal(scale=100.0, size=(n, 3))
        got = stress.cylindrical(voigt, pos, axis, centre)
        want = _rotation_reference(t, pos, axis, centre)
        np.testing.assert_allclose(got, want, rtol=1e-12, atol=1e-12)
        # invariants: the trace does not change
        np.testing.assert_allclose(got[:, :3].sum(1), voigt[:, :3].sum(1), rtol=1e-12,
                                   atol=1e-12)


def test_hoop_of_a_pure_hoop_field():
    """sigma = s e_theta e_theta^T about the x axis has sigma_tt = s and nothing else."""
    th = np.linspace(0, 2 * np.pi, 13)
    pos = np.column_stack([np.linspace(-5, 5, 13), 3 * np.cos(th), 3 * np.sin(th)])
    et = np.column_stack([0 * th, -np.sin(th), np.cos(th)])
    t = 2.5 * np.einsum("ni,nj->nij", et, et)
    voigt = np.column_stack([t[:, 0, 0], t[:, 1, 1], t[:, 2, 2], t[:, 0, 1], t[:, 0, 2],
                             t[:, 1, 2]])
    cyl = stress.cylindrical(voigt, pos)
    np.testing.assert_allclose(cyl[:, 1], 2.5, rtol=1e-14)
    np.testing.assert_allclose(np.delete(cyl, 1, axis=1), 0.0, atol=1e-14)


def test_per_cell_stress_sign_and_volume():
    s_atom = np.array([[-2.0, 0, 0, 0, 0, 0]])  # compute stress/atom: V sigma, here compression
    v = stress.cell_volume(36.0)
    assert v == pytest.approx(4 * math.sqrt(2) * 36.0 ** 3)
    # the hcp volume per site: in-row spacing x row spacing x layer spacing
    assert v == pytest.approx(2 * 36.0 * lattice.row_spacing(36.0) * lattice.layer_spacing(36.0))
    assert stress.per_cell_stress(s_atom, v)[0, 0] == pytest.approx(-2.0 / v)
    with pytest.raises(ValueError, match="on the axis"):
        stress.cylindrical(np.zeros((1, 6)), np.array([[1.0, 0, 0]]))


# ---------------------------------------------------------------------------------------------
# the strut pattern
# ---------------------------------------------------------------------------------------------
def test_ring_link_pattern_geometry():
    c = 2 * np.pi * 1400.0
    p = pat.RingLinkPattern(circumference=c, rings=3, crowns=8, ring_height=800,
                            link_length=300, links=3, strut_width=90, centre=50.0)
    segs = p.segments()
    assert len(segs) == 3 * 2 * 8 + 2 * 3
    assert p.length == 3 * 800 + 2 * 300
    assert segs[..., 0].min() == pytest.approx(50.0 - 0.5 * p.length)
    assert segs[..., 0].max() == pytest.approx(50.0 + 0.5 * p.length)
    # every ring vertex is on a strut; the middle of a ring gap between links is not
    x0 = p.ring_start(0)
    assert p.distance(np.array([x0]), np.array([0.0]))[0] == pytest.approx(0.0, abs=1e-9)
    # periodic in s
    xs, ss = np.array([x0 + 300.0, x0 + 300.0]), np.array([123.0, 123.0 + c])
    d = p.distance(xs, ss)
    assert d[0] == pytest.approx(d[1], abs=1e-9)
    # links join a peak of ring k to a valley of ring k + 1 at the same s
    links = segs[2 * 8:2 * 8 + 3]  # ring 0's 16 struts, then the links of gap 0
    assert np.allclose(links[:, 0, 1], links[:, 1, 1])
    assert np.allclose(links[:, 1, 0] - links[:, 0, 0], 300.0)
    # brute force distance on one point against the segment formula
    rng = np.random.default_rng(3)
    pts = rng.uniform([x0 - 200, 0], [x0 + 2000, c], size=(50, 2))
    dense = np.concatenate([a + np.linspace(0, 1, 2001)[:, None] * (b - a) for a, b in segs])
    for q in pts:
        dd = np.hypot(dense[:, 0] - q[0],
                      np.minimum.reduce([abs(dense[:, 1] - q[1] - k * c) for k in (-1, 0, 1)]))
        assert p.distance(q[:1], q[1:])[0] == pytest.approx(dd.min(), abs=0.3)


def test_pattern_bad_input():
    with pytest.raises(ValueError, match="strut_width"):
        pat.RingLinkPattern(circumference=1000.0, crowns=8, strut_width=70.0)
    with pytest.raises(ValueError, match="links = 5"):
        pat.RingLinkPattern(circumference=9000.0, crowns=4, links=5)
    with pytest.raises(ValueError, match="ring_height"):
        pat.RingLinkPattern(circumference=9000.0, ring_height=-1.0)


def test_strut_cells_are_inner_cells_under_the_struts():
    tube = lattice.tube(inner_radius=600, thickness=140, length=1200)
    p = pat.RingLinkPattern(circumference=2 * np.pi * 600, rings=1, crowns=4, ring_height=500,
                            strut_width=90)
    mask = pat.strut_cells(tube.positions, tube.layer, 600.0, p)
    assert mask.any() and np.all(tube.layer[mask] == 0)
    x, s = pat.unrolled(tube.positions, 600.0)
    d = p.distance(x, s)
    assert np.all(d[mask] <= 45.0 + 1e-9)
    assert not np.any(mask & (tube.layer == 0) & (d > 45.0))
    # each strut is covered: every point of a centreline has a strut cell within a cell
    # spacing (so the pattern is not broken into islands)
    inner = np.column_stack([x[mask], s[mask]])
    for a, b in p.segments():
        for u in np.linspace(0, 1, 9):
            q = a + u * (b - a)
            ds = np.minimum.reduce([abs(inner[:, 1] - q[1] - k * 2 * np.pi * 600)
                                    for k in (-1, 0, 1)])
            assert np.hypot(inner[:, 0] - q[0], ds).min() < 72.0
    # wider reach, more cells
    assert pat.strut_cells(tube.positions, tube.layer, 600.0, p, reach=20).sum() > mask.sum()


def test_group_lines_round_trip(tmp_path):
    ids = np.arange(1, 200, 3)
    f = tmp_path / "s.in"
    f.write_text(group_lines(ids))
    assert np.array_equal(read_struts(f), ids)
    assert group_lines([]).strip() == "group struts empty"


# ---------------------------------------------------------------------------------------------
# the scene on a short thin tube
# ---------------------------------------------------------------------------------------------
def _run(tmp_path, name, nprocs=1, **kw):
    values = {**SHORT, **TOL, "out": tmp_path / name, "datadir": tmp_path / "data",
              "relaxed": "no", **kw}
    return stent.run(nprocs=nprocs, progress=False, in_process=nprocs == 1, **values)


@pytest.fixture(scope="module")
def short_run(tmp_path_factory):
    """The default drive: over-damped dynamics, checked by minimize."""
    return _run(tmp_path_factory.mktemp("stent"), "serial")


def test_struts_end_at_the_prescribed_radius(short_run):
    res = short_run
    assert res.status == "finished"
    assert sorted(res.stages) == [0, 1, 2]
    for k, frac in ((1, 0.05), (2, 0.10)):
        st = res.stages[k]
        delta = frac * SHORT["inner_radius"]
        np.testing.assert_allclose(st.ur[st.strut], delta, rtol=0, atol=1e-9)
        # and along their own radial line (no sliding): the polar angle is the relaxed one
        th = np.arctan2(st.position[:, 2], st.position[:, 1])
        th0 = np.arctan2(st.relaxed[:, 2], st.relaxed[:, 1])
        np.testing.assert_allclose(th[st.strut], th0[st.strut], atol=1e-12)
        np.testing.assert_allclose(st.position[st.strut, 0], st.relaxed[st.strut, 0],
                                   atol=1e-9)
    rows = res.stage_rows()
    assert list(res.table["sub"][rows]) == [0, 1, 1]  # one row per dynamics stage
    np.testing.assert_allclose(res.table["ur_strut_min_um"][rows], [0, 10, 20], atol=1e-9)
    np.testing.assert_allclose(res.table["ur_strut_max_um"][rows], [0, 10, 20], atol=1e-9)
    assert np.all(res.table["converged"] == 1)
    assert res.table["fmax_nN"][0] <= TOL["ftol"]        # the relaxation (minimize)
    assert np.all(res.table["fmax_nN"][1:] <= TOL["dyn_ftol"])
    # a ramp and a hold: more steps than ramp_time / dt alone
    assert np.all(res.table["iters"][1:] > 200 / 0.25)


def test_ends_are_free_and_follow(short_run):
    res = short_run
    st = res.stages[2]
    assert 0 < st.strut.sum() < (st.layer == 0).sum()
    x = st.relaxed[:, 0]
    ends = (x < x.min() + 40) | (x > x.max() - 40)  # the last two rows of cells at either end
    assert ends.sum() > 0 and not np.any(st.strut & ends)
    # the end cells moved (they are free): on average outward, but not as a rigid ring (a
    # few crowns make the free end polygonal)
    disp = np.linalg.norm(st.position[ends] - st.relaxed[ends], axis=1)
    assert disp.min() > 0.1 and st.ur[ends].mean() > 0
    assert st.ur[ends].std() > 0.1
    # and no force holds them: the minimize check from the dynamics end state (all cells but
    # the struts free) moves no cell by more than a small fraction of the 20 um deployment
    chk = res.check
    assert list(chk["stage"]) == [1, 2] and np.all(chk["converged"] == 1)
    assert np.all(chk["fmax_min_nN"] <= TOL["ftol"])
    assert np.all(chk["dx_max_um"] < 0.1) and np.all(chk["dx_rms_um"] < 0.01)
    np.testing.assert_allclose(chk["stt_max_min_kPa"], chk["stt_max_dyn_kPa"], rtol=1e-3)
    np.testing.assert_allclose(chk["stt_max_dyn_kPa"], res.table["stt_max_kPa"][1:], rtol=1e-12)


def test_dynamics_end_states_are_the_minimize_equilibria(short_run, tmp_path):
    """The drive minimize (a static equilibrium after every sub-step) reaches the same stage
    end states as the dynamics: an independent path to the same equilibria."""
    res = _run(tmp_path, "minimize", drive="minimize")
    assert np.all(res.table["converged"] == 1)
    for k in (1, 2):
        a, b = short_run.stages[k], res.stages[k]
        assert np.array_equal(a.ids, b.ids)
        np.testing.assert_allclose(b.position, a.position, atol=0.1)
        np.testing.assert_allclose(b.hoop, a.hoop, atol=2e-3 * np.abs(a.hoop).max())


def test_deck_and_package_agree_on_the_stress(short_run):
    for st in short_run.stages.values():
        np.testing.assert_allclose(st.ur, st.ur_deck, atol=1e-9)
        np.testing.assert_allclose(st.hoop, st.hoop_deck, rtol=1e-9, atol=1e-9)
    rows = short_run.stage_rows()
    for k, row in zip((0, 1, 2), rows):
        assert short_run.max_hoop(k) == pytest.approx(short_run.table["stt_max_kPa"][row],
                                                      rel=1e-8)
    # the wall is stretched circumferentially: the mean hoop stress rises with the stage
    mean = [short_run.stages[k].hoop.mean() for k in (0, 1, 2)]
    assert mean[0] < mean[1] < mean[2]
    # the axial profile: bins of the relaxed x that hold every cell once; the largest mean
    # u_r of the inner layer is in the stented part, about the struts' 20 um
    st = short_run.stages[2]
    prof = short_run.profile(2, width=100.0)
    assert prof.count.sum() == len(st.ids)
    x = st.relaxed[:, 0]
    first = x < x.min() + 100.0
    assert prof.hoop_mean[0] == pytest.approx(st.hoop[first].mean(), rel=1e-12)
    assert prof.hoop_max[0] == pytest.approx(st.hoop[first].max(), rel=1e-12)
    assert prof.ur_inner[0] == pytest.approx(st.ur[first & (st.layer == 0)].mean(), rel=1e-12)
    peak = np.nanargmax(prof.ur_inner)
    assert 10.0 < prof.ur_inner[peak] <= 22.0 and abs(prof.x[peak]) < 200.0


def test_per_cell_stresses_sum_to_the_stock_virial(short_run, tmp_path):
    """sum_i S_i of compute stress/atom (what the per-cell stresses are made of) equals
    -V_box x the virial part of the stock compute pressure, on the deployed short tube (all six
    components; both from the same pair and bond forces, the same state)."""
    import tunica

    values = runner.tool_commands(
        {**{k: str(v) for k, v in SHORT.items()}, "out": str(tmp_path / "v"),
         "datadir": str(short_run.out.parent / "data"), "ramp": "1", "drive": "minimize",
         "stent_dump": "no", "ftol": "0.05", "relaxed": "no",
         "inputs": str(tunica.inputs_dir())}, stent.variables())
    lmp = tunica.lammps(cmdargs=["-nocite", "-log", "none", "-screen", "none"])
    try:
        for name, value in values.items():
            lmp.command(runner.variable_command(name, value))
        lmp.file(str(stent.deck()))
        lmp.command("compute VirP all pressure NULL virial")
        lmp.command("run 0 post no")
        p = np.array(lmp.numpy.extract_compute("VirP", 0, 1), dtype=float)
        s = np.array(lmp.numpy.extract_compute("StentS", 1, 2), dtype=float)
        lo, hi = lmp.extract_box()[:2]
        volume = float(np.prod(np.subtract(hi, lo)))
    finally:
        lmp.close()
    total = s.sum(axis=0)
    assert np.abs(total).max() > 0
    np.testing.assert_allclose(total, -p * volume, rtol=1e-9, atol=1e-9 * np.abs(total).max())


@pytest.mark.mpi
def test_serial_equals_mpi(short_run, tmp_path):
    mpi = _run(tmp_path, "mpi", nprocs=2)
    for k in (0, 1, 2):
        a, b = short_run.stages[k], mpi.stages[k]
        assert np.array_equal(a.ids, b.ids) and np.array_equal(a.strut, b.strut)
        np.testing.assert_allclose(b.position, a.position, atol=2e-2)
        scale = np.abs(a.hoop).max()
        np.testing.assert_allclose(b.hoop, a.hoop, atol=2e-3 * scale)


def test_bad_pattern_is_an_error(tmp_path):
    with pytest.raises(runner.LammpsError, match="struts did not write"):
        _run(tmp_path, "bad", strut_width=400)
    with pytest.raises(ValueError, match="stage1"):
        _run(tmp_path, "bad2", stage1=1.5)
    with pytest.raises(runner.LammpsError, match="check_ftol = 0.5 nN must be below"):
        _run(tmp_path, "bad3", check_ftol=0.5)


def test_report_numbers_and_figures(short_run, tmp_path):
    from tunica.scenes.stent import report

    assert short_run.inner_radius == SHORT["inner_radius"]
    s = report.summary(short_run)
    assert s["cells"] == len(short_run.stages[2].ids)
    assert s["strut_cells"] == short_run.stages[2].strut.sum()
    for k in (1, 2):
        v = s["stages"][k]
        assert v["hoop_max_kPa"] == pytest.approx(short_run.max_hoop(k))
        assert v["ur_strut_um"] == pytest.approx((v["delta_um"], v["delta_um"]), abs=1e-9)
    lines, made = report.report(short_run.out, tmp_path / "fig")
    assert len(made) == 3 and all(p.stat().st_size > 10000 for p in made)
    assert "sigma_tt max" in "\n".join(lines)
