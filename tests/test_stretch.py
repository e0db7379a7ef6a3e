"""Uniaxial stretch decks (inputs/stretch_*.in) and their Python runner (tunica.stretch), on a
small sample (600 x 400 x 150 um, 90 cells: seconds per run)."""

from __future__ import annotations

import os
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest

from tunica import stretch
from tunica.stretch import StretchConfig, load_result, run_stretch

REPO = Path(__file__).resolve().parents[1]
INPUTS = REPO / "inputs"
SMALL = dict(length=600.0, width=400.0, thickness=150.0)
# tight enough for serial/MPI agreement; the small sample's energy (~1e7 nN um) allows it
TIGHT = dict(ftol=1e-3, lambda_max=1.16, dlambda=0.02)


def lmp_command(nprocs: int = 1) -> list[str]:
    lmp = shutil.which("lmp")
    assert lmp, "lmp (from the lammps wheel) must be on PATH"
    return ["mpiexec", "-n", str(nprocs), lmp] if nprocs > 1 else [lmp]


def run_deck(tmp: Path, name: str, direction: str = "circumferential", nprocs: int = 1,
             **variables) -> stretch.StretchResult:
    """Run a stretch deck with lmp in a subprocess (cwd = tmp) and load its results."""
    cfg = StretchConfig(direction=direction, out=str(tmp / name), datadir=str(tmp / "data"),
                        inputs_dir=INPUTS, **variables)
    cmd = lmp_command(nprocs) + ["-in", str(cfg.deck()), "-log", "none", "-nocite",
                                 "-screen", "none"] + cfg.cmdargs()
    proc = subprocess.run(cmd, capture_output=True, text=True, cwd=tmp, timeout=600)
    assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-3000:]
    return load_result(tmp / name)


def run_python(tmp: Path, name: str, direction: str = "circumferential", **variables):
    cfg = StretchConfig(direction=direction, out=str(tmp / name), datadir=str(tmp / "data"),
                        inputs_dir=INPUTS, **variables)
    return run_stretch(cfg, progress=False)


@pytest.fixture(scope="module")
def tmp(tmp_path_factory) -> Path:
    return tmp_path_factory.mktemp("stretch")


@pytest.fixture(scope="module")
def circ(tmp):
    return run_deck(tmp, "circ", **SMALL, **TIGHT)


@pytest.fixture(scope="module")
def circ_py(tmp, circ):
    return run_python(tmp, "circ_py", **SMALL, **TIGHT)


# --------------------------------------------------------------------------------------------
def test_generates_data_file(tmp, circ):
    data = tmp / "data" / "strip_600x400x150_R36.data"
    assert data.is_file(), sorted(p.name for p in (tmp / "data").iterdir())
    assert "Reference" in data.read_text()


def test_relaxed_sample_is_stress_free(circ):
    """(a) before stretching, the grip reaction is below 0.1 kPa"""
    assert circ.k[0] == 0 and circ.lam[0] == 1.0
    assert abs(circ.sigma[0]) < 0.1
    assert circ.relax_criterion == "force tolerance"


def test_stress_rises_monotonically(circ):
    """(b)"""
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
    """(e) the deck's own check (fmax <= ftol) and the minimiser's stopping criterion, read from
    the log by the Python side, for the deck run and the Python run"""
    for res in (circ, circ_py):
        assert np.all(res.converged == 1)
        assert np.all(res.fmax <= 1e-3)
        assert list(res.criterion) == ["force tolerance"] * len(res)


def test_deck_and_python_identical(circ, circ_py):
    """(c) same deck through lmp and through the lammps module: the same numbers"""
    assert len(circ) == len(circ_py)
    for name in stretch.COLUMNS:
        if name in ("wall", "wall_total"):
            continue
        a, b = getattr(circ, name), getattr(circ_py, name)
        np.testing.assert_allclose(b, a, rtol=1e-10, atol=1e-10 * max(np.abs(a).max(), 1e-300),
                                   err_msg=name)


@pytest.mark.mpi
def test_mpi_matches_serial(tmp, circ):
    """(d) mpiexec -n 2: stresses agree to 1e-6 relative"""
    par = run_deck(tmp, "circ_mpi", nprocs=2, **SMALL, **TIGHT)
    assert par.status == "finished" and len(par) == len(circ)
    assert np.all(par.converged == 1)
    np.testing.assert_allclose(par.sigma[1:], circ.sigma[1:], rtol=1e-6)
    np.testing.assert_allclose(par.lambda_x, circ.lambda_x, rtol=1e-6)
    np.testing.assert_allclose(par.lambda_r, circ.lambda_r, rtol=1e-6)


def test_axial(tmp, circ):
    ax = run_deck(tmp, "axial", direction="axial", **SMALL, **TIGHT)
    assert ax.status == "finished" and ax.direction == "axial"
    assert abs(ax.sigma[0]) < 0.1
    assert np.all(np.diff(ax.sigma) > 0) and np.all(ax.converged == 1)
    np.testing.assert_allclose(ax.lambda_x, ax.lam, rtol=1e-12)
    # circumferential is the stiffer direction (paper: about three times)
    assert circ.sigma[5] > ax.sigma[5]


def test_secant_predictor_same_curve(tmp, circ):
    sec = run_deck(tmp, "circ_secant", predictor="secant", **SMALL, **TIGHT)
    assert np.all(sec.converged == 1)
    np.testing.assert_allclose(sec.sigma[1:], circ.sigma[1:], rtol=1e-5)


def test_stops_cleanly_when_locked(tmp):
    """past the locking stretch the deck stops with a status line, keeping every increment"""
    res = run_python(tmp, "lock", **SMALL, ftol=1e-2, lambda_max=1.4, dlambda=0.02)
    assert res.status in ("locked", "not_converged")
    assert 1.1 < res.lambda_lock <= res.lam[-1]
    assert res.lam[-2] < res.lambda_lock or res.status == "not_converged"
    assert res.lam[-1] < 1.4 - 1e-9
    assert res.z_max[-1] > 0.9
    ok = res.converged[:-1] == 1
    assert np.all(ok), "every increment before the last one converged"
    assert np.all(np.diff(res.sigma) > 0)
    text = (tmp / "lock.log").read_text()
    assert "STOP:" in text


def test_sample_long_swaps_the_strip(tmp):
    """-var sample long: the circumferential strip with its long side (7.21 mm) along the pull
    (y); relaxation only, on two layers"""
    res = run_python(tmp, "long", sample="long", thickness=150.0, lambda_max=1.0, ftol=5.0)
    assert res.status == "finished" and len(res) == 1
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


def test_config_validation_and_variables():
    with pytest.raises(ValueError, match="direction"):
        StretchConfig(direction="radial").validate()
    with pytest.raises(ValueError, match="sample"):
        StretchConfig(sample="short").validate()
    with pytest.raises(ValueError, match="ftol"):
        StretchConfig(ftol=0).validate()
    v = StretchConfig(ftol=0.5, dump=True, inputs_dir=INPUTS, extra={"frame": "frame axis 0 1 0"}
                      ).variables()
    assert v["ftol"] == "0.5" and v["dump"] == "yes" and v["frame"] == "frame axis 0 1 0"
    assert v["inputs"] == str(INPUTS) and "grip" not in v  # unset: the deck's default


def test_find_inputs(tmp, monkeypatch):
    assert stretch.find_inputs(INPUTS) == INPUTS
    monkeypatch.chdir(tmp)
    monkeypatch.setenv("TUNICA_INPUTS", str(INPUTS))
    assert stretch.find_inputs() == INPUTS
    monkeypatch.delenv("TUNICA_INPUTS")
    monkeypatch.chdir(REPO / "tests")
    assert stretch.find_inputs() == INPUTS  # found in a parent of the cwd
    with pytest.raises(FileNotFoundError, match="TUNICA_INPUTS"):
        stretch.find_inputs(tmp)


def test_deck_rejects_bad_direction_with_an_error(tmp):
    proc = subprocess.run(lmp_command() + ["-in", str(INPUTS / "stretch_circ.in"), "-log", "none",
                                           "-var", "inputs", str(INPUTS), "-var", "sample", "x",
                                           "-var", "outdir", str(tmp)],
                          capture_output=True, text=True, cwd=tmp, timeout=60)
    assert proc.returncode != 0
    assert "sample = x must be paper or long" in proc.stdout
