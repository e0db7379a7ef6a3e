"""The stretch decks with the paper's section 4.1 JKR model (inputs/models/jkr_sec41.in: JKR
adhesive contact alone, no wlc bonds), stretched until the sample ruptures; on the small sample
of test_stretch.py (600 x 400 x 150 um, 90 cells: well under a second per run)."""

from __future__ import annotations

import math
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest
from support import INPUTS, SMALL
from support import run_stretch_deck as run_deck
from support import run_stretch_python as run_python
from tunica.scenes.stretch.result import COLUMNS

JKR = "jkr_sec41"
# ftol 1e-2 nN: tight against the JKR forces (F_cr = 3 pi gamma Rt = 1.3e5 nN), still fast
SETTINGS = dict(model=JKR, ftol=1e-2, dlambda=0.02, lambda_max=1.4)


@pytest.fixture(scope="module")
def tmp(tmp_path_factory) -> Path:
    return tmp_path_factory.mktemp("stretch_jkr")


@pytest.fixture(scope="module")
def jkr(tmp):
    return run_deck(tmp, "jkr", **SMALL, **SETTINGS)


@pytest.fixture(scope="module")
def jkr_py(tmp, jkr):
    return run_python(tmp, "jkr_py", **SMALL, **SETTINGS)


# --------------------------------------------------------------------------------------------
def test_relaxed_jkr_lattice(tmp, jkr):
    """relaxation contracts the lattice (JKR equilibrium at d = 2.57 |d_cr| > 0) and keeps every
    contact of the generated lattice; the relaxed sample is stress free"""
    assert jkr.relax_criterion == "force tolerance"
    assert abs(jkr.sigma[0]) < 0.1
    assert jkr.n_contacts[0] > 0 and jkr.n_broken[0] == 0
    text = (tmp / "jkr.log").read_text()
    assert "wlc bonds 0, pair tunica 1" in text
    assert "0 separated)" in text  # relax: no contact lost
    # the model file's stretch defaults: affine predictor (lambda_max is given here)
    assert any("predictor affine" in h for h in jkr.header), jkr.header


def test_ruptures(tmp, jkr):
    """status ruptured, with the STOP line, the stretch at rupture, and the force criterion"""
    assert jkr.status == "ruptured"
    text = (tmp / "jkr.log").read_text()
    assert f"STOP: ruptured at lambda = {jkr.lam[-1]:.4f}" in text
    assert 1.1 < jkr.lambda_rupture < 1.4
    assert jkr.lambda_rupture == jkr.lam[-1]
    # the criterion: the last force is below rupture_drop (0.5) x the largest one before it,
    # and no earlier increment met it
    assert jkr.force[-1] < 0.5 * jkr.force[:-1].max()
    for i in range(2, len(jkr) - 1):
        assert jkr.force[i] >= 0.5 * jkr.force[1:i].max()
    assert jkr.k_peak < len(jkr) - 1
    assert jkr.lambda_peak < jkr.lambda_rupture
    assert jkr.sigma_peak == jkr.sigma[jkr.k_peak] == pytest.approx(jkr.sigma.max())
    # the stress rises up to the peak
    assert np.all(np.diff(jkr.sigma[: jkr.k_peak + 1]) > 0)


def test_contacts_break(jkr):
    """n_broken starts at 0, never decreases, and has risen by the rupture"""
    assert jkr.n_broken[0] == 0
    assert np.all(np.diff(jkr.n_broken) >= 0)
    assert jkr.n_broken[-1] > jkr.n_broken[jkr.k_peak] >= 0
    assert np.all(jkr.n_contacts > 0)


def test_no_nan_and_no_wlc_columns(jkr):
    """same column layout as the wmlc models: n_beyond 0 and z_max nan (no wlc bonds)"""
    for name in COLUMNS.values():
        if name == "z_max":
            continue
        assert np.all(np.isfinite(getattr(jkr, name))), name
    assert np.all(jkr.n_beyond == 0)
    assert np.all(np.isnan(jkr.z_max))
    assert not jkr.has_wlc_bonds
    assert math.isnan(jkr.lambda_lock)
    np.testing.assert_allclose(jkr.sigma, jkr.force / jkr.area, rtol=1e-12)
    np.testing.assert_allclose(jkr.lambda_c, jkr.lam, rtol=1e-12)


def test_every_increment_converges(jkr, jkr_py):
    """the deck's check (fmax <= ftol after at most 1 + retries minimize calls) holds at every
    increment, including those where contacts separate"""
    for res in (jkr, jkr_py):
        assert np.all(res.converged == 1)
        assert np.all(res.fmax <= 1e-2)


def test_python_run_identical(jkr, jkr_py):
    assert jkr_py.status == "ruptured" and len(jkr_py) == len(jkr)
    for name in COLUMNS.values():
        if name in ("wall", "wall_total"):
            continue
        a, b = getattr(jkr, name), getattr(jkr_py, name)
        scale = np.abs(a[np.isfinite(a)]).max(initial=0.0)
        np.testing.assert_allclose(b, a, rtol=1e-10, atol=1e-10 * max(scale, 1e-300),
                                   err_msg=name)  # z_max: nan in both


@pytest.mark.mpi
def test_mpi_matches_serial(tmp, jkr):
    """mpiexec -n 2: the contact state lives with the atoms across ranks; the same rupture"""
    par = run_deck(tmp, "jkr_mpi", nprocs=2, **SMALL, **SETTINGS)
    assert par.status == "ruptured" and len(par) == len(jkr)
    assert par.lambda_rupture == pytest.approx(jkr.lambda_rupture, abs=1e-9)
    np.testing.assert_array_equal(par.n_broken, jkr.n_broken)
    np.testing.assert_array_equal(par.n_contacts, jkr.n_contacts)
    np.testing.assert_allclose(par.sigma[1:], jkr.sigma[1:], rtol=1e-6)


def test_axial_ruptures(tmp):
    ax = run_deck(tmp, "jkr_axial", direction="axial", **SMALL, **SETTINGS)
    assert ax.status == "ruptured" and ax.direction == "axial"
    assert 1.0 < ax.lambda_rupture < 1.4
    assert ax.n_broken[-1] > 0
    assert np.all(ax.converged == 1)
    np.testing.assert_allclose(ax.lambda_x, ax.lam, rtol=1e-12)


def test_rupture_check_off_runs_to_lambda_max(tmp):
    """rupture_drop 0: no rupture stop; the run goes on past the force drop to lambda_max, along
    the same path up to it"""
    res = run_deck(tmp, "jkr_nodrop", **SMALL, **{**SETTINGS, "lambda_max": 1.3},
                   rupture_drop=0.0)
    assert res.status == "finished"
    assert res.lam[-1] == pytest.approx(1.3)
    after = res.force[res.k_peak + 1:]
    assert len(after) and after.min() < 0.5 * res.force.max()


def test_wmlc_columns(tmp):
    """the wmlc model keeps its wlc columns; n_contacts counts repulsive contacts and n_broken
    stays 0"""
    res = run_python(tmp, "wmlc", **SMALL, ftol=1e-2, lambda_max=1.06)
    assert res.status == "finished" and res.has_wlc_bonds
    assert np.all(np.isfinite(res.z_max)) and res.z_max[-1] > 0.7
    assert np.all(res.n_broken == 0) and np.all(res.n_contacts > 0)
    assert math.isnan(res.lambda_rupture)


def test_rupture_drop_is_checked(tmp):
    with pytest.raises(ValueError, match=r"rupture_drop = 1.0 must lie in \[0,1\)"):
        run_python(tmp, "bad_py", **SMALL, model=JKR, rupture_drop=1.0)


def test_deck_rejects_bad_rupture_drop(tmp):
    proc = subprocess.run([shutil.which("lmp"), "-in", str(INPUTS / "stretch_circ.in"), "-log",
                           "none", "-nocite", "-var", "out", str(tmp / "bad"), "-var", "model",
                           JKR, "-var", "rupture_drop", "1.5"],
                          capture_output=True, text=True, cwd=tmp, timeout=120)
    assert proc.returncode != 0
    assert "deck variable rupture_drop = 1.5 must lie in [0,1)" in proc.stdout


def test_contacts_change_on_accepted_configurations_only(tmp, jkr):
    """the contact state follows accepted configurations (fix_tunica_contacts.h), so the line
    search and its largest step do not decide which contacts break: the same peak and
    rupture for dmax 0.5 to 2 um and every line search; between them the multistable JKR
    network may settle in other local minima, within 5 % of the peak stress"""
    for dmax, line in [(0.5, "quadratic"), (2.0, "backtrack"), (1.0, "forcezero")]:
        other = run_python(tmp, f"jkr_{dmax}_{line}", **SMALL, **SETTINGS, dmax=dmax,
                           linesearch=line)
        assert other.status == "ruptured"
        assert other.lambda_rupture == pytest.approx(jkr.lambda_rupture, abs=1e-9)
        assert other.lambda_peak == pytest.approx(jkr.lambda_peak, abs=1e-9)
        assert other.sigma_peak == pytest.approx(jkr.sigma_peak, rel=1e-3)
        n = min(len(other), len(jkr))
        assert np.max(np.abs(other.sigma[:n] - jkr.sigma[:n])) < 0.05 * jkr.sigma_peak
