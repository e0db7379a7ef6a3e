"""Calibration of the wmlc + neo-Hookean parameters against stress-stretch curves (paper sections
4.1-4.2: how Table 3 was made), and the sensitivity of the curves to each parameter (Fig. 8).

A model curve is one uniaxial stretch test (:mod:`tunica.scenes.stretch`) with the chosen
parameters as deck variables, by default on the representative sample (``sample
representative``: the paper sample made short across the pull, which keeps its stresses, see
the README). Every evaluation is kept in a cache folder (its stretch run's table, under a name
made from the settings), so a fit that is interrupted and started again replays what it has and
goes on where it stopped.

Residuals: for each target curve (direction, data) and each data point with lo <= lambda <= hi,
``log(sigma_model / sigma_data)``, divided by the square root of the number of points of that
curve (so each curve weighs the same). The model is interpolated linearly between its
increments. A model that locks before a data point (its most stretched bond reaches zcont, where
the wlc law ends) cannot carry that stretch: its stress there is taken as growing e-fold per
``dlambda`` past the locking stretch, ``sigma_lock exp((lambda - lambda_lock) / dlambda)``, with
lambda_lock and sigma_lock interpolated where z_max crosses zcont. The penalty is continuous in
the parameters and grows with the distance to the lock, so the fit is pushed to reach the data
rather than ignoring the points it cannot reach.

The representative sample is periodic across the pull and has no free lateral edges, so its
curve is not quite the paper sample's (README: a few % in stress, and it locks later, because
the paper sample's most stretched bonds sit at its free edges). A fit made only on it would fit
the wrong sample; a fit made only on the paper sample costs a minute per evaluation. So the fit
runs on the representative sample *corrected* to the paper sample (a corrected surrogate, or
output space mapping): a :class:`SampleCorrection` measured with one paper and one
representative run at the start values multiplies the representative stress by the ratio
sigma_paper / sigma_rep of that pair, and moves its locking stretch by the ratio of the two
locking strains. Measured on Table 3 +- 10-20 %, the correction carries to other parameters
within 0.5 % in stress (circumferential; 1.7 % axial) and 0.002 in the locking stretch. After
the fit the correction is measured again at the fitted values and the fit repeated from there
until the corrected curve and the paper sample's agree (``tolerance``); the reported error is
the paper sample's own.

Parameters are fitted in log space (they are positive); bounds are given in the parameters'
own units. The uncertainties are those of a least-squares fit with the residuals' scatter as
the noise: covariance = s^2 (J^T J)^-1 in log space, s^2 = 2 cost / (m - n), carried to relative
standard errors of the parameters.
"""

from __future__ import annotations

import hashlib
import json
import math
import os
import time
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any, Callable, Sequence

import numpy as np

from . import decks, experiment, models
from .scenes import stretch

#: the six parameters of the calibrated model (paper Table 3), deck variables of its model file
PARAMETERS = ("lmax_c", "lmax_x", "kBT_c", "kBT_x", "C_c", "C_x")
BASE_MODEL = "table3_wmlc_neohookean"
#: default bounds [deck units]: lmax above the relaxed bond length ratio, the others positive
DEFAULT_BOUNDS = {"lmax_c": (1.02, 2.0), "lmax_x": (1.02, 2.0), "kBT_c": (1e2, 1e7),
                  "kBT_x": (1e1, 1e7), "C_c": (1e-3, 1e3), "C_x": (1e-4, 1e3)}


@dataclass
class Target:
    """A curve to fit: a pull direction and its stress-stretch data."""

    direction: str
    curve: experiment.Curve
    weight: float = 1.0


@dataclass
class Evaluation:
    """One model curve: the settings and the stretch run's result."""

    direction: str
    values: dict[str, float]
    result: stretch.StretchResult
    cached: bool
    wall: float
    sample: str = ""


class Model:
    """Model curves of a stretch test with some deck variables set, cached on disk.

    Parameters
    ----------
    cache : path
        Folder of the evaluations (stretch runs); made if missing.
    base : dict
        Deck variables of every run (sample, model, ftol, ...); the default is the
        representative sample with the Table 3 model.
    progress : callable, optional
        Called with each Evaluation.
    nprocs : int
        MPI ranks of each run.
    """

    def __init__(self, cache: str | os.PathLike, base: dict[str, Any] | None = None,
                 progress: Callable[[Evaluation], None] | None = None, nprocs: int = 1):
        self.cache = Path(cache)
        self.cache.mkdir(parents=True, exist_ok=True)
        self.base = {"sample": "representative", "model": BASE_MODEL, "final_dump": False,
                     "restart_every": 0, **(base or {})}
        self.progress = progress
        self.nprocs = nprocs
        self.evaluations: list[Evaluation] = []
        #: {direction: SampleCorrection} applied by :meth:`stress`
        self.corrections: dict[str, SampleCorrection] = {}

    def key(self, direction: str, values: dict[str, float]) -> str:
        """The cache name of a run: direction and a hash of every setting."""
        settings = {"direction": direction, **{k: decks.format_value(v) for k, v in
                                               sorted({**self.base, **values}.items())}}
        digest = hashlib.sha1(json.dumps(settings, sort_keys=True).encode()).hexdigest()[:16]
        return f"{direction}_{digest}"

    def curve(self, direction: str, values: dict[str, float]) -> stretch.StretchResult:
        """The stretch curve with these deck variables (from the cache if it has it).
        Floats are rounded to 12 significant digits (far below what the curves resolve), so
        that exp(log(p)) and p are the same evaluation."""
        values = {k: (float(f"{v:.12g}") if isinstance(v, (float, np.floating)) else v)
                  for k, v in values.items()}
        out = self.cache / self.key(direction, values)
        t0 = time.perf_counter()
        done = out.with_name(out.name + ".dat")
        cached = False
        if done.is_file():
            result = stretch.load(out)
            cached = result.status in stretch.ENDED
        if not cached:
            result = stretch.run(direction, progress=False, nprocs=self.nprocs, out=str(out),
                                 datadir=str(self.cache / "data"), **{**self.base, **values})
            (out.parent / f"{out.name}.json").write_text(json.dumps(
                {"direction": direction, **{k: decks.format_value(v) for k, v in
                                            {**self.base, **values}.items()}}, indent=1))
        ev = Evaluation(direction, dict(values), result, cached, time.perf_counter() - t0,
                        str(self.base.get("sample", "")))
        self.evaluations.append(ev)
        if self.progress is not None:
            self.progress(ev)
        return result

    def stress(self, direction: str, values: dict[str, float],
               stretches: np.ndarray) -> np.ndarray:
        """:func:`model_stress` of the curve with these variables, corrected to the paper
        sample where :attr:`corrections` has this direction."""
        return model_stress(self.curve(direction, values), stretches,
                            self.corrections.get(direction))


@dataclass
class SampleCorrection:
    """The paper sample's curve from the representative sample's, for one pull direction.

    Measured from a pair of curves with the same parameters (`values`): `factor` is
    sigma_paper / sigma_rep on the stretches `stretch` (1 to the paper sample's lock), and
    `lock_scale` = (lambda_lock_rep - 1) / (lambda_lock_paper - 1). Applied to another
    representative curve: sigma = factor(lambda) sigma_rep(lambda) (the factor held at its end
    values outside its range), locking at 1 + (lambda_lock_rep - 1) / lock_scale.
    """

    direction: str
    values: dict[str, float]
    stretch: np.ndarray
    factor: np.ndarray
    lock_scale: float
    lock_paper: float
    lock_rep: float

    @classmethod
    def measure(cls, paper: stretch.StretchResult, rep: stretch.StretchResult,
                values: dict[str, float] | None = None, points: int = 200) -> "SampleCorrection":
        """The correction from a paper-sample and a representative curve of the same model."""
        lp, sp = _converged(paper)
        lr, sr = _converged(rep)
        top = min(paper.lambda_lock if math.isfinite(paper.lambda_lock) else lp[-1], lr[-1])
        lam = np.linspace(1.0, top, points)[1:]
        if len(lp) < 2 or len(lr) < 2 or top <= 1.0:
            raise ValueError(f"{paper.out}, {rep.out}: too few converged increments for a "
                             f"sample correction")
        factor = np.interp(lam, lp, sp) / np.interp(lam, lr, sr)
        if not np.all(np.isfinite(factor) & (factor > 0)):
            raise ValueError(f"{paper.out}, {rep.out}: the stresses are not positive on "
                             f"1 < lambda <= {top:.4g}, no sample correction")
        scale = 1.0
        if math.isfinite(paper.lambda_lock) and math.isfinite(rep.lambda_lock):
            scale = (rep.lambda_lock - 1.0) / (paper.lambda_lock - 1.0)
        return cls(paper.direction or rep.direction, dict(values or {}), lam, factor, scale,
                   paper.lambda_lock, rep.lambda_lock)

    def lock(self, rep_lock: float) -> float:
        """The paper sample's locking stretch predicted from a representative one."""
        return 1.0 + (rep_lock - 1.0) / self.lock_scale

    def to_dict(self) -> dict[str, Any]:
        return {"direction": self.direction, "values": self.values,
                "stretch": self.stretch.tolist(), "factor": self.factor.tolist(),
                "lock_scale": self.lock_scale, "lock_paper": self.lock_paper,
                "lock_rep": self.lock_rep}


def _converged(result: stretch.StretchResult) -> tuple[np.ndarray, np.ndarray]:
    ok = np.isfinite(result.lam) & np.isfinite(result.sigma) & (result.converged == 1)
    return result.lam[ok], result.sigma[ok]


def model_stress(result: stretch.StretchResult, stretches: np.ndarray,
                 correction: SampleCorrection | None = None) -> np.ndarray:
    """The model's Cauchy stress [kPa] at `stretches`, with the locking penalty past the
    locking stretch (see the module's description), corrected to the paper sample if a
    `correction` is given; nan below the first increment."""
    lam, sig = _converged(result)
    lock = result.lambda_lock
    if correction is not None:
        sig = sig * np.interp(lam, correction.stretch, correction.factor)
        if math.isfinite(lock):
            lock = min(correction.lock(lock), lock)
    if math.isfinite(lock):
        keep = lam < lock
        sig_lock = float(np.interp(lock, lam, sig))
        lam, sig = np.append(lam[keep], lock), np.append(sig[keep], sig_lock)
    stretches = np.asarray(stretches, float)
    out = np.interp(stretches, lam, sig, left=np.nan, right=np.nan)
    beyond = stretches > lam[-1]
    if np.any(beyond):
        dlam = _dlambda(result)
        out[beyond] = sig[-1] * np.exp((stretches[beyond] - lam[-1]) / dlam)
    return out


def _dlambda(result: stretch.StretchResult) -> float:
    steps = np.diff(result.lam)
    return float(steps[steps > 0].min()) if np.any(steps > 0) else 0.02


#: scale of the indentation limit's residual: an excess of 0.01 R weighs as much as a factor e
#: in the stress of a whole curve (the limit is kept to a few 0.001 R)
INDENTATION_SCALE = 0.01


def pair_indentations(model: Model, values: dict[str, float],
                      directions: Sequence[str]) -> dict[str, float]:
    """Equilibrium indentation d / R of an isolated bonded pair (tunica.laws.pair_indentation)
    with the model's parameters of each direction: `values` over the model file's defaults."""
    from . import laws

    defaults = models.parameters(str(model.base["model"]))
    every = {**defaults, **{k: float(v) for k, v in model.base.items()
                            if k in defaults and not isinstance(v, str)}, **values}
    law = "neohookean/taylor" if "taylor" in str(model.base["model"]) else "neohookean"
    radius = float(model.base.get("radius", 36.0))
    out = {}
    for direction in directions:
        s = "c" if direction == "circumferential" else "x"
        out[direction] = laws.pair_indentation(every[f"kBT_{s}"], every[f"lmax_{s}"],
                                               every[f"C_{s}"], radius, law)
    return out


def residuals(model: Model, names: Sequence[str], log_values: np.ndarray,
              targets: Sequence[Target], lo: float, hi: float,
              max_indentation: float | None = None) -> np.ndarray:
    """The fit's residuals for parameters exp(log_values) (see the module's description);
    with `max_indentation`, one more per direction: max(0, d/R - max_indentation) /
    INDENTATION_SCALE, d the pair's equilibrium indentation."""
    values = dict(zip(names, np.exp(log_values)))
    out = []
    if max_indentation is not None:
        dirs = sorted({t.direction for t in targets})
        d = pair_indentations(model, values, dirs)
        out.append(np.array([max(0.0, d[k] - max_indentation) / INDENTATION_SCALE
                             if math.isfinite(d[k]) else 1e3 for k in dirs]))
    for t in targets:
        pts = (t.curve.stretch >= lo) & (t.curve.stretch <= hi)
        lam, data = t.curve.stretch[pts], t.curve.stress_kpa[pts]
        sigma = model.stress(t.direction, values, lam)
        if not np.all(np.isfinite(sigma) & (sigma > 0)):
            raise ValueError(f"{t.direction} model curve with {values} has no positive stress "
                             f"at every data stretch in [{lo}, {hi}]")
        out.append(t.weight * np.log(sigma / data) / math.sqrt(len(lam)))
    return np.concatenate(out)


def jacobian_at(model: Model, names: Sequence[str], values: dict[str, float],
                targets: Sequence[Target], lo: float, hi: float,
                step: float = 1e-3) -> np.ndarray:
    """Forward-difference Jacobian of :func:`residuals` with respect to ln p at `values`
    (one curve per target and parameter beyond the base ones)."""
    x0 = np.log([values[n] for n in names])
    r0 = residuals(model, names, x0, targets, lo, hi)
    return np.column_stack([(residuals(model, names, x0 + step * e, targets, lo, hi) - r0)
                            / step for e in np.eye(len(names))])


def identifiable_combinations(jac: np.ndarray, names: Sequence[str]
                              ) -> list[tuple[float, dict[str, float]]]:
    """The singular values of a Jacobian in ln p, largest first, each with its right singular
    vector as {name: weight}: a combination sum(weight ln p) with a small singular value hardly
    changes the residuals, so the curves do not determine it."""
    _, sv, vt = np.linalg.svd(jac, full_matrices=False)
    return [(float(s), {n: float(c) for n, c in zip(names, v)}) for s, v in zip(sv, vt)]


@dataclass
class FitResult:
    """The outcome of :func:`calibrate` (parameters in deck units)."""

    names: list[str]
    values: dict[str, float]
    start: dict[str, float]
    fixed: dict[str, float]
    relative_stderr: dict[str, float]
    correlation: list[list[float]]
    singular_values: list[float]
    cost: float
    residuals: list[float]
    n_evaluations: int
    n_cached: int
    wall_s: float
    success: bool
    message: str
    lo: float
    hi: float
    targets: list[str] = field(default_factory=list)
    #: the rounds of the corrected fit: values, cost, evaluations, and how far the corrected
    #: curve was from the paper sample's at the round's values (empty without correction)
    rounds: list[dict[str, Any]] = field(default_factory=list)
    #: cost of the paper sample's own residuals at `values` (nan without correction)
    paper_cost: float = math.nan
    #: paper-sample runs (evaluations of the correction)
    n_paper_evaluations: int = 0
    #: stretch runs made (not from the cache) and their wall time [s], per sample
    runs: dict[str, int] = field(default_factory=dict)
    runs_wall_s: dict[str, float] = field(default_factory=dict)
    #: equilibrium indentation d / R of an isolated bonded pair at the fit, per direction fitted
    indentation: dict[str, float] = field(default_factory=dict)
    max_indentation: float | None = None

    def to_json(self, path: str | os.PathLike) -> None:
        Path(path).write_text(json.dumps(asdict(self), indent=1) + "\n")


def covariance_summary(jac: np.ndarray, res: np.ndarray) -> tuple[np.ndarray, np.ndarray,
                                                                  np.ndarray]:
    """Relative standard errors, correlation matrix and singular values of the Jacobian of
    log-space residuals (nan where J^T J is singular)."""
    m, n = jac.shape
    sv = np.linalg.svd(jac, compute_uv=False)
    dof = max(m - n, 1)
    s2 = float(res @ res) / dof
    try:
        cov = s2 * np.linalg.inv(jac.T @ jac)
    except np.linalg.LinAlgError:
        return np.full(n, np.nan), np.full((n, n), np.nan), sv
    sd = np.sqrt(np.clip(np.diag(cov), 0.0, None))
    corr = cov / np.outer(sd, sd)
    # log-space standard error sd -> relative error of the parameter (small sd: ~ sd)
    return np.expm1(sd), corr, sv


def calibrate(names: Sequence[str], targets: Sequence[Target] | None = None,
              start: dict[str, float] | None = None,
              bounds: dict[str, tuple[float, float]] | None = None,
              fixed: dict[str, float] | None = None, lo: float = 1.1, hi: float = 1.33,
              cache: str | os.PathLike = "results/calibration/cache",
              base: dict[str, Any] | None = None, progress: bool | Callable = True,
              diff_step: float = 1e-3, max_nfev: int = 200, nprocs: int = 1,
              correct: bool | None = None, tolerance: float = 0.01,
              max_rounds: int = 6, xtol: float = 1e-3, cost_tol: float = 1e-4,
              paper_base: dict[str, Any] | None = None,
              max_indentation: float | None = None) -> FitResult:
    """Fit a subset `names` of PARAMETERS to the target curves by least squares
    (scipy.optimize.least_squares, trust region reflective, in log space).

    Parameters
    ----------
    names : sequence of str
        The parameters to fit (the others keep their Table 3 values, or `fixed`).
    targets : sequence of Target, optional
        Default: the human circumferential table shipped with the package.
    start : dict, optional
        Start values [deck units]; default Table 3.
    bounds : dict, optional
        {name: (low, high)} [deck units]; default DEFAULT_BOUNDS.
    fixed : dict, optional
        Values of parameters that are not fitted (default Table 3's).
    lo, hi : float
        The stretch range of the data that enters the fit.
    cache : path
        Folder of the evaluations (a fit started again reuses them).
    base : dict, optional
        Deck variables of every run (default: representative sample, Table 3 model file).
    progress : bool or callable
        True: one line per evaluation; a callable gets each Evaluation.
    diff_step : float
        Step of the finite-difference Jacobian in ln p (1e-3, i.e. 0.1 % in every parameter:
        well above the minimiser's noise in the stresses, ~1e-6).
    max_nfev : int
        Largest number of Jacobian-free evaluations of least_squares.
    nprocs : int
        MPI ranks of each stretch run.
    correct : bool, optional
        Fit the representative sample corrected to the paper sample (module description);
        default: when the runs' sample is the representative one.
    tolerance : float
        The corrected fit is repeated, with the correction measured at the last fit, until
        no parameter changes by more than this fraction (or `max_rounds`).
    xtol, cost_tol : float
        least_squares' tolerances: on the step in ln p (1e-3: the parameters to about 0.1 %,
        inside what the curves determine) and on the relative change of the cost (1e-4).
    paper_base : dict, optional
        Deck variables of the sample the fit is corrected to (default: `base` with the paper
        sample).
    max_indentation : float, optional
        Keep the equilibrium indentation of an isolated bonded pair, d / R, at or below this
        (e.g. 0.3: Table 3's axial set, and the range where the contact law is meant to hold,
        d <= 0.6 Rt); a penalty residual, see :func:`residuals`.
    """
    from scipy.optimize import least_squares

    names = list(names)
    unknown = [n for n in names if n not in PARAMETERS]
    if unknown or not names or len(set(names)) != len(names):
        raise ValueError(f"names = {names!r}: give distinct parameters out of {PARAMETERS}")
    table3 = models.parameters(BASE_MODEL)
    start = {n: float(table3[n]) for n in names} | dict(start or {})
    bounds = {**DEFAULT_BOUNDS, **(bounds or {})}
    fixed = dict(fixed or {})
    for n in names:
        low, high = bounds[n]
        if not (0 < low < start[n] < high):
            raise ValueError(f"start {n} = {start[n]} must lie inside its bounds ({low}, {high})")
    if targets is None:
        targets = [Target("circumferential", experiment.reference_curve())]
    t0 = time.perf_counter()

    def report(ev: Evaluation) -> None:
        if callable(progress):
            progress(ev)
        elif progress:
            vals = ", ".join(f"{k} {v:.6g}" for k, v in ev.values.items() if k in names)
            tag = "paper" if ev.sample == "paper" else f"{len(model.evaluations):5d}"
            print(f"  eval {tag} {ev.direction[:5]} {vals}: "
                  f"{ev.result.status} at {ev.result.lam[-1]:.3f}, "
                  f"{'cached' if ev.cached else f'{ev.wall:.1f} s'}", flush=True)

    model = Model(cache, base, report, nprocs)
    fixed_names = [f for f in fixed if f not in names]
    log_fixed = np.log([fixed[f] for f in fixed_names])

    # x = ln(p / p_start), and a forward-difference Jacobian with the same step diff_step in
    # every ln p (least_squares' own relative step would scale with |x|: zero at the start)
    x_ref = np.log([start[n] for n in names])

    def fun(x: np.ndarray) -> np.ndarray:
        return residuals(model, names + fixed_names, np.concatenate([x + x_ref, log_fixed]),
                         targets, lo, hi, max_indentation)

    def jac(x: np.ndarray) -> np.ndarray:
        f0 = fun(x)  # cached: least_squares has just evaluated it
        cols = []
        for i in range(len(x)):
            step = np.zeros_like(x)
            # step away from a bound it would cross
            step[i] = diff_step if x[i] + diff_step <= ub[i] else -diff_step
            cols.append((fun(x + step) - f0) / step[i])
        return np.column_stack(cols)

    x0 = np.zeros(len(names))
    lb = np.log([bounds[n][0] for n in names]) - x_ref
    ub = np.log([bounds[n][1] for n in names]) - x_ref
    if correct is None:
        correct = model.base.get("sample") == "representative"
    paper = Model(Path(cache) / "paper", {**model.base, "sample": "paper", **(paper_base or {})},
                  report, nprocs)

    def all_values(x: np.ndarray) -> dict[str, float]:
        return dict(zip(names + fixed_names, np.exp(np.concatenate([x + x_ref, log_fixed]))))

    rounds: list[dict[str, Any]] = []
    x = x0
    for _ in range(max_rounds if correct else 1):
        if correct:
            vals = all_values(x)
            model.corrections = {t.direction: SampleCorrection.measure(
                paper.curve(t.direction, vals), model.curve(t.direction, vals), vals)
                for t in targets}
        n_before = len(model.evaluations)
        sol = least_squares(fun, x, jac=jac, bounds=(lb, ub), method="trf", x_scale=1.0,
                            max_nfev=max_nfev, xtol=xtol, ftol=cost_tol)
        change = float(np.max(np.abs(np.expm1(sol.x - x))))
        x = sol.x
        rounds.append({"values": {n: float(v) for n, v in zip(names, np.exp(x + x_ref))},
                       "cost": float(sol.cost), "evaluations": len(model.evaluations) - n_before,
                       "largest_change": change})
        if correct and change <= tolerance and len(rounds) > 1:
            break
    paper_cost = math.nan
    if correct:
        # the paper sample at the fit, against the corrected curve it stood for
        vals = all_values(x)
        paper_res = residuals(paper, names + fixed_names, np.log(list(vals.values())), targets,
                              lo, hi)
        paper_cost = 0.5 * float(paper_res @ paper_res)
        for t in targets:
            got, want = paper.curve(t.direction, vals), model.corrections[t.direction]
            rep = model.curve(t.direction, vals)
            top = min(got.lambda_lock, want.lock(rep.lambda_lock))
            lam = np.linspace(1.01, top if math.isfinite(top) else got.lam[-1], 100)
            diff = model_stress(rep, lam, want) / model_stress(got, lam) - 1
            rounds[-1][f"{t.direction}_check"] = {
                "largest_stress_difference": float(np.nanmax(np.abs(diff))),
                "lock_paper": float(got.lambda_lock),
                "lock_predicted": float(want.lock(rep.lambda_lock))}
    rel, corr, sv = covariance_summary(sol.jac, sol.fun)
    indentation = pair_indentations(model, all_values(x), sorted({t.direction for t in targets}))
    return FitResult(
        names=names, values={n: float(v) for n, v in zip(names, np.exp(x + x_ref))},
        start=start, fixed=fixed, relative_stderr={n: float(r) for n, r in zip(names, rel)},
        correlation=corr.tolist(), singular_values=sv.tolist(), cost=float(sol.cost),
        residuals=sol.fun.tolist(), n_evaluations=len(model.evaluations),
        n_cached=sum(ev.cached for ev in model.evaluations + paper.evaluations),
        wall_s=time.perf_counter() - t0, success=bool(sol.success), message=str(sol.message),
        lo=lo, hi=hi, targets=[t.direction for t in targets], rounds=rounds,
        paper_cost=paper_cost, n_paper_evaluations=len(paper.evaluations),
        runs={m.base["sample"]: sum(not ev.cached for ev in m.evaluations)
              for m in (model, paper) if m.evaluations},
        runs_wall_s={m.base["sample"]: sum(ev.wall for ev in m.evaluations if not ev.cached)
                     for m in (model, paper) if m.evaluations},
        indentation=indentation, max_indentation=max_indentation)


def write_model(values: dict[str, float], path: str | os.PathLike, note: str = "",
                base: str = BASE_MODEL) -> Path:
    """A model file usable with ``-var model PATH``: the base model file with the defaults of
    the given parameters replaced (and a note at its top)."""
    src = models.path(base).read_text().splitlines()
    out, seen = [], set()
    for line in src:
        words = line.split()
        if words[:2] == ["tunica", "param"] and len(words) > 3 and words[2] in values:
            name = words[2]
            rest = line.split(None, 4)[4]
            line = f"tunica param {name} {values[name]!r} {rest}"
            seen.add(name)
        out.append(line)
    missing = set(values) - seen
    if missing:
        raise ValueError(f"{base}: no declarations of {sorted(missing)}")
    header = [f"# Calibrated model (tunica.calibration), from {base}.in: "
              + ", ".join(f"{k} = {v:.6g}" for k, v in values.items())]
    if note:
        header += [f"# {ln}" for ln in note.splitlines()]
    path = Path(path)
    path.write_text("\n".join(header + out) + "\n")
    return path


# --------------------------------------------------------------------------------------------
# sensitivity (paper Fig. 8)
# --------------------------------------------------------------------------------------------
#: the paper's variations: lmax by 1 % steps, the others by 10 % steps (relative changes)
DEFAULT_VARIATIONS = {n: ((-0.02, -0.01, 0.01, 0.02) if n.startswith("lmax")
                          else (-0.2, -0.1, 0.1, 0.2)) for n in PARAMETERS}


def sensitivity(model: Model, directions: Sequence[str] = stretch.DIRECTIONS,
                variations: dict[str, Sequence[float]] | None = None,
                values: dict[str, float] | None = None
                ) -> dict[tuple[str, str, float], stretch.StretchResult]:
    """Stretch curves with one parameter changed at a time.

    Returns {(direction, name, relative change): result}, with (direction, "", 0.0) the
    unchanged curve; `values` are the unchanged parameters (default Table 3).
    """
    variations = DEFAULT_VARIATIONS if variations is None else variations
    base = dict(values or {n: models.parameters(BASE_MODEL)[n] for n in PARAMETERS})
    out = {}
    for direction in directions:
        out[(direction, "", 0.0)] = model.curve(direction, base)
        for name, changes in variations.items():
            for rel in changes:
                out[(direction, name, rel)] = model.curve(direction,
                                                          {**base, name: base[name] * (1 + rel)})
    return out


def log_derivatives(curves: dict[tuple[str, str, float], stretch.StretchResult],
                    at: Sequence[float] = (1.1, 1.2, 1.25)) -> dict[tuple[str, str], np.ndarray]:
    """d ln(sigma) / d ln(p) at the stretches `at`, by central differences over the smallest
    symmetric pair of variations of each parameter (nan where a curve does not reach)."""
    at = np.asarray(at, float)
    out = {}
    names = sorted({k[1] for k in curves if k[1]})
    for direction in sorted({k[0] for k in curves}):
        for name in names:
            rels = sorted(r for d, n, r in curves if d == direction and n == name and r > 0)
            if not rels or (direction, name, -rels[0]) not in curves:
                continue
            h = rels[0]
            up = model_curve_at(curves[(direction, name, h)], at)
            down = model_curve_at(curves[(direction, name, -h)], at)
            out[(direction, name)] = (np.log(up) - np.log(down)) / (np.log1p(h) - np.log1p(-h))
    return out


def model_curve_at(result: stretch.StretchResult, at: np.ndarray) -> np.ndarray:
    """sigma at `at`, interpolated between converged increments (nan beyond the lock)."""
    ok = result.converged == 1
    return np.interp(at, result.lam[ok], result.sigma[ok], left=np.nan, right=np.nan)
