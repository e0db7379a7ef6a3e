"""Uniaxial stretch decks (inputs/stretch_*.in) and their Python runner (tunica.scenes.stretch),
on a small sample (600 x 400 x 150 um, 90 cells: well under a second per run)."""

from __future__ import annotations

import os
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest
from support import INPUTS, SMALL, run_stretch_deck, run_stretch_python
from tunica import formats, inputs_dir, measure, trajectory
from tunica.scenes import stretch
from tunica.scenes.stretch.result import COLUMNS

# tight enough for serial/MPI agreement; the small sample's energy (~1e7 nN um) allows it
TIGHT = dict(ftol=1e-3, lambda_max=1.16, dlambda=0.02)


@pytest.fixture(scope="module")
def tmp(tmp_path_factory) -> Path:
    return tmp_path_factory.mktemp("stretch")


@pytest.fixture(scope="module")
def circ(tmp):
    return run_stretch_deck(tmp, "circ", **SMALL, **TIGHT, dump=True)


@pytest.fixture(scope="module")
def circ_py(tmp, circ):
    return run_stretch_python(tmp, "circ_py", **SMALL, **TIGHT)


def assert_same_curve(a, b, rtol=1e-10):
    assert len(a) == len(b)
    for attr in COLUMNS.values():
        if attr in ("wall", "wall_total"):
            continue
        x, y = getattr(a, attr), getattr(b, attr)
        scale = np.abs(x[np.isfinite(x)]).max(initial=0.0)
        np.testing.assert_allclose(y, x, rtol=rtol, atol=rtol * max(scale, 1e-300), err_msg=attr)


# --------------------------------------------------------------------------------------------
def test_generates_data_file(tmp, circ):
    data = tmp / "data" / "strip_600x400x150_R36.data"
    assert data.is_file(), sorted(p.name for p in (tmp / "data").iterdir())
    assert "Reference" in data.read_text()


def test_relaxed_sample_is_stress_free(circ):
    """before stretching, the grip reaction is below 0.1 kPa"""
    assert circ.k[0] == 0 and circ.lam[0] == 1.0
    assert abs(circ.sigma[0]) < 0.1
    assert circ.relax_criterion == "force tolerance"


def test_stress_rises_monotonically(circ):
    assert circ.status == "finished"
    np.testing.assert_allclose(circ.lam, 1.0 + 0.02 * circ.k, rtol=0, atol=1e-9)
    assert len(circ) == 9
    assert np.all(np.diff(circ.sigma) > 0)
    assert circ.sigma[-1] > 10.0
    # the force balance of the grips and the definitions of the columns
    np.testing.assert_allclose(circ.sigma, circ.force / circ.area, rtol=1e-12)
    np.testing.assert_allclose(circ.lambda_c, circ.lam, rtol=1e-12)
    np.testing.assert_allclose(circ.J, circ.lambda_c * circ.lambda_x * circ.lambda_r,
                               rtol=1e-12)


def test_every_increment_ends_on_force_tolerance(circ, circ_py):
    """the deck's own check (fmax <= ftol) and the minimiser's stopping criterion, read from
    the log by the Python side, for the deck run and the Python run"""
    for res in (circ, circ_py):
        assert np.all(res.converged == 1)
        assert np.all(res.fmax <= 1e-3)
        assert list(res.criterion) == ["force tolerance"] * len(res)


def test_deck_and_python_identical(circ, circ_py):
    """the same deck through lmp and through the lammps module: the same numbers"""
    assert_same_curve(circ, circ_py)


def test_measure_is_what_the_deck_measures(tmp, circ):
    """tunica.measure on the deck's own dumps (17 digits) reproduces the deck's stretch,
    cross-section and lateral stretches to round-off: one definition of each quantity"""
    frames = [formats.read_dump(tmp / f"circ_{k}.dump")[0] for k in circ.k]
    lo, hi = measure.grips(frames[0].positions, "y", 100.0)
    m = [measure.uniaxial(f.positions, "y", "x", lo, hi, 4 * 36.0, 36.0) for f in frames]
    np.testing.assert_allclose([x.length / m[0].length for x in m], circ.lam, rtol=1e-12)
    np.testing.assert_allclose([x.area for x in m], circ.area, rtol=1e-12)
    np.testing.assert_allclose([x.extent_lateral / m[0].extent_lateral for x in m],
                               circ.lambda_x, rtol=1e-12)
    np.testing.assert_allclose([x.extent_radial / m[0].extent_radial for x in m],
                               circ.lambda_r, rtol=1e-12)
    assert circ.lambda_r.min() < 1.0  # the strip contracts: not a trivial match


def test_analysis_measures_what_the_deck_measures(tmp, circ):
    """StretchAnalysis (MDAnalysis, single-precision positions) on the deck's dumps gives the
    deck's columns to the precision of float32"""
    data = tmp / "data" / "strip_600x400x150_R36.data"
    u = trajectory.universe(data, [tmp / f"circ_{k}.dump" for k in circ.k])
    ana = trajectory.StretchAnalysis(u.atoms, "circumferential", radius=36.0).run()
    for name, col in [("lam", circ.lam), ("lambda_axial", circ.lambda_x),
                      ("lambda_radial", circ.lambda_r), ("J", circ.J), ("area", circ.area)]:
        np.testing.assert_allclose(ana.results[name], col, rtol=2e-6, err_msg=name)


@pytest.mark.mpi
def test_mpi_matches_serial(tmp, circ):
    """mpiexec -n 2: stresses agree to 1e-6 relative"""
    par = run_stretch_deck(tmp, "circ_mpi", nprocs=2, **SMALL, **TIGHT)
    assert par.status == "finished" and len(par) == len(circ)
    assert np.all(par.converged == 1)
    np.testing.assert_allclose(par.sigma[1:], circ.sigma[1:], rtol=1e-6)
    np.testing.assert_allclose(par.lambda_x, circ.lambda_x, rtol=1e-6)
    np.testing.assert_allclose(par.lambda_r, circ.lambda_r, rtol=1e-6)


def test_axial(tmp, circ):
    ax = run_stretch_deck(tmp, "axial", direction="axial", **SMALL, **TIGHT)
    assert ax.status == "finished" and ax.direction == "axial"
    assert abs(ax.sigma[0]) < 0.1
    assert np.all(np.diff(ax.sigma) > 0) and np.all(ax.converged == 1)
    np.testing.assert_allclose(ax.lambda_x, ax.lam, rtol=1e-12)
    # circumferential is the stiffer direction (paper: about three times)
    assert circ.sigma[5] > ax.sigma[5]


@pytest.mark.parametrize("predictor", ["affine", "secant"])
def test_predictors_same_curve(tmp, circ, predictor):
    """the predictor only changes where the minimiser starts (circ: the default, quadratic),
    not the equilibrium it finds; the quadratic one needs fewer iterations than affine"""
    other = run_stretch_python(tmp, f"circ_{predictor}", predictor=predictor, **SMALL, **TIGHT)
    assert np.all(other.converged == 1)
    np.testing.assert_allclose(other.sigma[1:], circ.sigma[1:], rtol=1e-5)
    assert "predictor quadratic" in " ".join(circ.header)
    if predictor == "affine":
        assert circ.iters[3:].sum() < other.iters[3:].sum()


def test_stops_cleanly_when_locked(tmp):
    """past the locking stretch the deck stops with a status line, keeping every increment"""
    res = run_stretch_python(tmp, "lock", **SMALL, ftol=1e-2, lambda_max=1.4, dlambda=0.02)
    assert res.status in ("locked", "not_converged")
    assert res.zstop == 0.95 and res.zcont == 0.95  # from the header
    assert 1.1 < res.lambda_lock <= res.lam[-1]
    assert res.lam[-2] < res.lambda_lock or res.status == "not_converged"
    assert res.lam[-1] < 1.4 - 1e-9
    assert res.z_max[-1] > 0.9
    ok = res.converged[:-1] == 1
    assert np.all(ok), "every increment before the last one converged"
    assert np.all(np.diff(res.sigma) > 0)
    text = (tmp / "lock.log").read_text()
    assert "STOP:" in text


def test_locking_stretch_follows_the_runs_zcont(tmp):
    """lambda_lock is where z_max reaches the run's zcont, not a fixed 0.95"""
    res = run_stretch_python(tmp, "zcont", **SMALL, ftol=1e-2, lambda_max=1.4, zcont=0.9,
                             zstop=0.9)
    assert res.zcont == 0.9 and res.status in ("locked", "not_converged")
    assert res.lambda_lock == pytest.approx(res.lambda_at_z(0.9))
    assert res.lambda_lock < res.lambda_at_z(res.z_max.max())


def test_a_model_coefficient_as_deck_variable(tmp, circ):
    """-var kBT_c changes the model's coefficient: a stiffer circumferential wlc, a stiffer
    curve; the header names the same model file"""
    stiff = run_stretch_python(tmp, "kbt", **SMALL, **{**TIGHT, "lambda_max": 1.06},
                               kBT_c=1.5 * 8.93e4)
    assert stiff.model == circ.model == "table3_wmlc_neohookean"
    assert np.all(stiff.sigma[1:] > circ.sigma[1:len(stiff)])


def test_sample_long_swaps_the_strip(tmp):
    """-var sample long: the circumferential strip with its long side (7.21 mm) along the pull
    (y); one small increment, on two layers"""
    res = run_stretch_python(tmp, "long", sample="long", thickness=150.0, lambda_max=1.005,
                             dlambda=0.005, ftol=5.0)
    assert res.status == "finished" and len(res) == 2
    assert any("strip_2810x7210x150_R36.data" in h for h in res.header), res.header
    assert abs(res.sigma[0]) < 0.1


def test_csv_round_trip(tmp, circ):
    path = tmp / "circ.csv"
    circ.to_csv(path)
    rows = path.read_text().splitlines()
    assert rows[0].startswith("k,lambda,F_nN,A_um2,sigma_kPa")
    assert len(rows) == len(circ) + 1
    last = rows[-1].split(",")
    assert float(last[4]) == circ.sigma[-1]
    assert last[-1] == "force tolerance"


def test_stress_at(circ):
    assert circ.stress_at(1.1) == pytest.approx(circ.sigma[5], rel=1e-12)
    assert np.isnan(circ.stress_at(1.3))


def test_python_checks_variables_before_running(tmp):
    with pytest.raises(ValueError, match="direction = 'radial'"):
        stretch.run("radial")
    with pytest.raises(ValueError, match="sample = 'short' must be one of paper, long"):
        stretch.run(sample="short")
    with pytest.raises(ValueError, match=r"ftol = 0 must lie in \(0,inf\)"):
        stretch.run(ftol=0)
    with pytest.raises(ValueError, match=r"ftoll is not a variable of stretch_circ.in "
                                         r"\(did you mean ftol"):
        stretch.run(ftoll=1.0)
    with pytest.raises(ValueError, match=r"kBT_c = -1 must lie in \(0,inf\)"):
        stretch.run(kBT_c=-1)
    with pytest.raises(ValueError, match=r"gamma = 'abc' is not a number"):
        stretch.run("axial", model="jkr_sec41", gamma="abc")


def test_variables_come_from_the_decks():
    """names and defaults from the declarations, the model's coefficients included"""
    v = stretch.variables("circumferential")
    assert v["ftol"].default == "1.0" and v["ftol"].file == "protocols/minimize/settings.in"
    assert v["kBT_c"].default == "8.93e4" and v["C_x"].kind == "real"
    jkr = stretch.variables("axial", model="jkr_sec41")
    assert "gamma" in jkr and "kBT_c" not in jkr
    assert jkr["lambda_max"].default == "2.0"  # the model file's protocol default


def test_deck_rejects_a_bad_value_with_an_error(tmp):
    proc = subprocess.run([shutil.which("lmp"), "-in", str(INPUTS / "stretch_circ.in"), "-log",
                           "none", "-var", "sample", "x", "-var", "outdir", str(tmp)],
                          capture_output=True, text=True, cwd=tmp, timeout=60)
    assert proc.returncode != 0
    assert "ERROR: deck variable sample = 'x' must be one of paper, long" in proc.stdout


@pytest.mark.parametrize("where", ["inputs", "elsewhere"])
def test_decks_run_from_any_directory(tmp, where):
    """cd inputs && lmp -in stretch_circ.in, or lmp -in /path/to/stretch_circ.in from another
    folder: the deck finds its layers next to itself (the plugin's tunica_inputs)"""
    out = tmp / f"from_{where}"
    cwd = INPUTS if where == "inputs" else tmp
    deck = "stretch_circ.in" if where == "inputs" else str(INPUTS / "stretch_circ.in")
    proc = subprocess.run([shutil.which("lmp"), "-in", deck, "-log", "none", "-screen", "none",
                           "-var", "length", "600", "-var", "width", "400", "-var", "thickness",
                           "150", "-var", "lambda_max", "1.02", "-var", "out", str(out), "-var",
                           "datadir", str(tmp / "data")], capture_output=True, text=True,
                          cwd=cwd, timeout=120)
    assert proc.returncode == 0, proc.stdout[-2000:]
    assert stretch.load(out).status == "finished"
    assert not (INPUTS / "results").exists()  # nothing written next to the decks


def test_installed_decks_equal_the_checkout():
    """pip install ships the decks (tunica-inputs prints where); they are this checkout's"""
    installed = Path(subprocess.run(["tunica-inputs"], capture_output=True, text=True,
                                    env={k: v for k, v in os.environ.items()
                                         if k != "TUNICA_INPUTS"}).stdout.strip())
    assert installed != INPUTS and (installed / "stretch_circ.in").is_file()
    for path in INPUTS.rglob("*.in"):
        rel = path.relative_to(INPUTS)
        assert (installed / rel).read_text() == path.read_text(), rel
    assert inputs_dir() == INPUTS  # the tests use the checkout's (TUNICA_INPUTS)


def test_every_fire_retry_starts_below_the_stability_limit(tmp):
    """ftol out of reach and 30 iterations per minimize: the relaxation uses all 1 + 3 tries,
    the retries with FIRE, and then stops with its ERROR; each FIRE try starts from
    min(timestep, limit / 10) with the limit of that try's configuration (FIRE leaves its grown
    step behind, so try 3 must not start from where try 2 ended)"""
    import re

    from tunica import runner

    with pytest.raises(runner.LammpsError, match="relaxation did not reach fmax"):
        run_stretch_python(tmp, "fire_retries", **SMALL, ftol=1e-9, maxiter=30)
    log = (tmp / "fire_retries.log").read_text()
    starts = re.findall(r"minimize retry: FIRE from time step (\S+) \(stability limit (\S+) / 10",
                        log)
    assert len(starts) == 3                       # tries 2, 3 and 4
    for dt, limit in starts:
        assert float(dt) == pytest.approx(min(0.05, float(limit) / 10), rel=1e-12)
