"""Calibration (tunica.calibration) on a tiny representative sample: a synthetic curve made by
the model itself is recovered from perturbed starts, the locking penalty is continuous and
grows, the written model file is what the decks run, and an interrupted fit resumes from its
cache."""

from __future__ import annotations

import math

import numpy as np
import pytest

from tunica import calibration, experiment, models
from tunica.scenes import stretch

# the representative circumferential slice on two layers: ~300 cells, under a second a curve
TINY = {"sample": "representative", "thickness": 150, "ftol": 0.01, "dlambda": 0.02}
T3 = models.parameters("table3_wmlc_neohookean")


@pytest.fixture(scope="module")
def cache(tmp_path_factory):
    return tmp_path_factory.mktemp("calibration")


@pytest.fixture(scope="module")
def truth(cache):
    """the Table 3 curve of the tiny sample, as data"""
    model = calibration.Model(cache / "truth", TINY)
    res = model.curve("circumferential", {})
    assert res.status == "locked"
    keep = (res.lam > 1.0) & (res.lam < res.lambda_lock)
    return experiment.Curve(res.lam[keep], res.sigma[keep], "synthetic")


def test_recovers_the_parameters_of_a_synthetic_curve(cache, truth):
    start = {"kBT_c": 1.15 * T3["kBT_c"], "C_c": 0.85 * T3["C_c"]}
    fit = calibration.calibrate(["kBT_c", "C_c"], [calibration.Target("circumferential", truth)],
                                start=start, lo=1.02, hi=float(truth.stretch.max()),
                                cache=cache / "fit", base=TINY, progress=False, correct=False)
    assert fit.success
    for name in ("kBT_c", "C_c"):
        assert fit.values[name] == pytest.approx(T3[name], rel=0.02), name
    assert fit.cost < 1e-6
    assert len(fit.correlation) == 2 and len(fit.singular_values) == 2
    # a second identical fit replays its cache
    again = calibration.calibrate(["kBT_c", "C_c"], [calibration.Target("circumferential", truth)],
                                  start=start, lo=1.02, hi=float(truth.stretch.max()),
                                  cache=cache / "fit", base=TINY, progress=False, correct=False)
    assert again.n_cached == again.n_evaluations and again.values == fit.values


def test_locking_penalty_is_continuous_and_grows(cache):
    res = calibration.Model(cache / "truth", TINY).curve("circumferential", {})
    lock = res.lambda_lock
    lam = np.array([lock - 1e-6, lock + 1e-6, lock + 0.02, lock + 0.04])
    sigma = calibration.model_stress(res, lam)
    assert sigma[1] == pytest.approx(sigma[0], rel=1e-4)
    assert sigma[2] == pytest.approx(math.e * sigma[1], rel=1e-3)  # e-fold per dlambda
    assert sigma[3] > sigma[2] > sigma[1]


def test_written_model_file_runs_the_fitted_values(cache, tmp_path):
    values = {"kBT_c": 1.1 * T3["kBT_c"], "lmax_c": 1.29}
    path = calibration.write_model(values, tmp_path / "fit_model.in", note="test")
    assert models.parameters(str(path))["kBT_c"] == pytest.approx(values["kBT_c"], rel=1e-15)
    by_file = stretch.run(progress=False, model=str(path), out=str(tmp_path / "f"),
                          datadir=str(cache / "data"), **{**TINY, "lambda_max": 1.1})
    by_vars = stretch.run(progress=False, out=str(tmp_path / "v"), datadir=str(cache / "data"),
                          **{**TINY, "lambda_max": 1.1}, **values)
    np.testing.assert_allclose(by_file.sigma, by_vars.sigma, rtol=1e-12)


def test_bad_requests_are_refused():
    with pytest.raises(ValueError, match="give distinct parameters"):
        calibration.calibrate(["kBT"], progress=False)
    with pytest.raises(ValueError, match="must lie inside its bounds"):
        calibration.calibrate(["C_c"], start={"C_c": 1e6}, progress=False)


def _fake_curve(lam: np.ndarray, sigma: np.ndarray) -> stretch.StretchResult:
    n = len(lam)
    cols = {f: np.zeros(n) for f in stretch.StretchResult.__dataclass_fields__
            if f not in ("relax_criterion", "status", "zstop", "zcont", "header", "out")}
    cols.update(lam=lam, sigma=sigma, converged=np.ones(n, int))
    return stretch.StretchResult(**cols)


def test_log_derivatives_of_a_power_law():
    """sigma = p^k lambda^2 has d ln(sigma) / d ln(p) = k exactly, whatever the step"""
    lam = np.linspace(1.0, 1.3, 31)
    k, p = 2.5, 3.0
    curves = {("circumferential", "kBT_c", r): _fake_curve(lam, (p * (1 + r)) ** k * lam ** 2)
              for r in (-0.2, -0.1, 0.1, 0.2)}
    d = calibration.log_derivatives(curves, at=(1.1, 1.2, 1.35))
    assert d[("circumferential", "kBT_c")][:2] == pytest.approx([k, k], rel=1e-12)
    assert math.isnan(d[("circumferential", "kBT_c")][2])  # beyond the curve


def test_sensitivity_signs_on_the_tiny_sample(cache):
    """stiffer parameters give higher stress: kBT_c up raises sigma, lmax_c up lowers it"""
    model = calibration.Model(cache / "truth", TINY)
    curves = calibration.sensitivity(model, ("circumferential",),
                                     {"kBT_c": (-0.1, 0.1), "lmax_c": (-0.01, 0.01)})
    assert len(curves) == 5
    d = calibration.log_derivatives(curves, at=(1.1,))
    assert d[("circumferential", "kBT_c")][0] > 0.3
    assert d[("circumferential", "lmax_c")][0] < -1.0


def test_sample_correction_maps_the_pair_it_was_measured_on():
    """applied to the representative curve it came from, the correction gives the paper curve
    (stress to interpolation accuracy, and the paper's locking stretch exactly)"""
    lam = np.linspace(1.0, 1.3, 61)
    rep = _fake_curve(lam, 10 * (lam ** 4 - 1) + 1e-3)
    paper = _fake_curve(lam, 10 * (lam ** 4 - 1) * (1.1 - 0.3 * (lam - 1)) + 1e-3)
    rep.zcont = paper.zcont = 0.95
    rep.z_max, paper.z_max = 0.95 * (lam - 1) / 0.29, 0.95 * (lam - 1) / 0.27
    corr = calibration.SampleCorrection.measure(paper, rep)
    assert corr.lock(rep.lambda_lock) == pytest.approx(paper.lambda_lock, abs=1e-12)
    at = np.linspace(1.02, paper.lambda_lock - 0.01, 25)
    np.testing.assert_allclose(calibration.model_stress(rep, at, corr),
                               calibration.model_stress(paper, at), rtol=2e-3)


def test_corrected_fit_recovers_the_parameters_of_another_sample(cache):
    """data made on a small strip with free edges is fitted on the (periodic, cheaper) tiny
    representative sample corrected to that strip: the parameters come back, and the strip's own
    residuals at the fit are as small as the corrected surrogate's"""
    strip = {**TINY, "sample": "paper", "length": 600, "width": 1200}
    res = calibration.Model(cache / "strip_truth", strip).curve("circumferential", {})
    keep = (res.lam > 1.0) & (res.lam < res.lambda_lock)
    truth = experiment.Curve(res.lam[keep], res.sigma[keep], "synthetic, small strip")
    start = {"kBT_c": 1.15 * T3["kBT_c"], "C_c": 0.85 * T3["C_c"]}
    fit = calibration.calibrate(["kBT_c", "C_c"], [calibration.Target("circumferential", truth)],
                                start=start, lo=1.02, hi=float(truth.stretch.max()),
                                cache=cache / "corrected", base=TINY, paper_base=strip,
                                progress=False)
    assert len(fit.rounds) >= 2 and fit.n_paper_evaluations >= 2
    for name in ("kBT_c", "C_c"):
        assert fit.values[name] == pytest.approx(T3[name], rel=0.02), name
    assert fit.paper_cost < 1e-4


def test_indentation_limit_holds_the_fit_at_its_boundary(cache):
    """a curve made with C_c x 0.6 (pair indentation 0.202 R) fitted with d / R <= 0.18: the
    fit ends on the limit, between Table 3 and the truth, not at the truth"""
    model = calibration.Model(cache / "soft", TINY)
    res = model.curve("circumferential", {"C_c": 0.6 * T3["C_c"]})
    keep = (res.lam > 1.0) & (res.lam < res.lambda_lock)
    soft = experiment.Curve(res.lam[keep], res.sigma[keep], "synthetic, C_c x 0.6")
    free = calibration.pair_indentations(model, {"C_c": 0.6 * T3["C_c"]}, ["circumferential"])
    assert free["circumferential"] == pytest.approx(0.202, abs=0.001)
    fit = calibration.calibrate(["C_c"], [calibration.Target("circumferential", soft)],
                                lo=1.02, hi=float(soft.stretch.max()), cache=cache / "soft",
                                base=TINY, progress=False, correct=False, max_indentation=0.18)
    assert fit.indentation["circumferential"] == pytest.approx(0.18, abs=0.002)
    assert 0.6 * T3["C_c"] < fit.values["C_c"] < T3["C_c"]


def test_identifiable_combinations_find_a_compensating_pair():
    """residuals that depend on ln a + ln b only: the combination ln a - ln b is not determined
    (singular value 0), ln a + ln b is"""
    rng = np.random.default_rng(1)
    col = rng.normal(size=20)
    other = rng.normal(size=20)
    jac = np.column_stack([col, col, other])
    combos = calibration.identifiable_combinations(jac, ["a", "b", "c"])
    assert [s for s, _ in combos] == sorted((s for s, _ in combos), reverse=True)
    s_min, v_min = combos[-1]
    assert s_min < 1e-12
    assert abs(v_min["a"] + v_min["b"]) < 1e-12 and abs(abs(v_min["a"]) - 2 ** -0.5) < 1e-12
    assert abs(v_min["c"]) < 1e-12
