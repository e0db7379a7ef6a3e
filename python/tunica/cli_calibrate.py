"""Command line tool ``tunica-calibrate``: fit wmlc + neo-Hookean parameters to stress-stretch
data (paper sections 4.1-4.2), and report the fit.

Examples::

    tunica-calibrate kBT_c lmax_c C_c                     # the human circumferential table
    tunica-calibrate kBT_c lmax_c C_c kBT_x lmax_x C_x --data circumferential=my_circ.csv \\
        --data axial=my_axial.csv --out results/fit6
    tunica-calibrate kBT_c lmax_c C_c --no-paper          # skip the check on the paper sample

Outputs (prefix --out, default results/calibration/fit): ``.json`` (parameters, relative
standard errors, correlation matrix, singular values, cost, evaluations), ``_model.in`` (a
model file: ``lmp -in inputs/stretch_circ.in -var model results/calibration/fit_model.in``),
``.png`` (the data, the Table 3 curve and the fitted curve on the paper sample), and a summary
on the screen with the error over the data range. Evaluations are cached in ``--cache``: an
interrupted fit started again goes on where it stopped.
"""

from __future__ import annotations

import argparse
import math
import sys
from pathlib import Path

import numpy as np

from . import calibration, experiment
from .scenes import stretch


def _targets(specs: list[str] | None) -> list[calibration.Target]:
    if not specs:
        return [calibration.Target("circumferential", experiment.reference_curve())]
    out = []
    for spec in specs:
        direction, sep, path = spec.partition("=")
        if not sep or direction not in stretch.DIRECTIONS:
            raise ValueError(f"--data {spec!r}: expected DIRECTION=CSV with DIRECTION one of "
                             f"{', '.join(stretch.DIRECTIONS)}")
        out.append(calibration.Target(direction, experiment.load_curve(path)))
    return out


def errors_over(result: stretch.StretchResult, data: experiment.Curve, lo: float,
                hi: float) -> tuple[float, float, float]:
    """Mean and largest relative error of a curve against data over [lo, hi] (nan where the
    model has no point: beyond its lock), and the last data stretch it reaches."""
    pts = data.stretch[(data.stretch >= lo) & (data.stretch <= hi)]
    err = experiment.relative_error(result.lam, result.sigma, data, pts)
    reach = float(pts[np.isfinite(err)].max()) if np.any(np.isfinite(err)) else math.nan
    return float(np.nanmean(np.abs(err))), float(np.nanmax(np.abs(err))), reach


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="tunica-calibrate", description=__doc__.split(
        "\n\n")[0], formatter_class=argparse.RawDescriptionHelpFormatter,
        epilog=__doc__.split("\n\n", 1)[1])
    parser.add_argument("parameters", nargs="+", choices=calibration.PARAMETERS,
                        metavar="PARAMETER", help=f"to fit, of {', '.join(calibration.PARAMETERS)}")
    parser.add_argument("--data", action="append", metavar="DIRECTION=CSV",
                        help="a curve to fit (repeatable); default the human circumferential "
                             "table shipped with the package")
    parser.add_argument("--lo", type=float, default=1.1, help="lowest data stretch (1.1)")
    parser.add_argument("--hi", type=float, default=1.33, help="highest data stretch (1.33)")
    parser.add_argument("--sample", default="representative", choices=("representative",
                                                                      "paper"),
                        help="sample of the fit's stretch runs (representative)")
    parser.add_argument("--out", default="results/calibration/fit", help="output prefix")
    parser.add_argument("--cache", default=None, help="evaluation cache (<out>_cache)")
    parser.add_argument("--figure", default=None, help="the report's figure (<out>.png)")
    parser.add_argument("--max-evaluations", type=int, default=200, dest="max_nfev")
    parser.add_argument("--nprocs", type=int, default=1, help="MPI ranks per stretch run")
    parser.add_argument("--max-indentation", type=float, default=None, metavar="D_OVER_R",
                        help="keep the equilibrium indentation of a bonded pair at or below "
                             "D_OVER_R x R (e.g. 0.3; default: no limit)")
    parser.add_argument("--no-paper", action="store_true",
                        help="do not run the fitted and Table 3 models on the paper sample")
    args = parser.parse_args(argv)
    out = Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    try:
        targets = _targets(args.data)
        print(f"fitting {', '.join(args.parameters)} to "
              f"{', '.join(t.direction for t in targets)} data over {args.lo}-{args.hi}, "
              f"{args.sample} sample", flush=True)
        fit = calibration.calibrate(args.parameters, targets, lo=args.lo, hi=args.hi,
                                    cache=args.cache or f"{out}_cache",
                                    base={"sample": args.sample}, max_nfev=args.max_nfev,
                                    nprocs=args.nprocs, max_indentation=args.max_indentation)
    except (OSError, ValueError) as err:
        print(f"ERROR: {err}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("interrupted: the evaluations so far are cached; run the same command to go on",
              file=sys.stderr)
        return 130
    fit.to_json(f"{out}.json")
    model = calibration.write_model(fit.values, f"{out}_model.in",
                                    note=f"fitted to {', '.join(fit.targets)} data over "
                                         f"{fit.lo}-{fit.hi} ({args.sample} sample)")
    print(f"\n{fit.message} after {fit.n_evaluations} evaluations of the {args.sample} sample "
          f"and {fit.n_paper_evaluations} of the paper sample ({fit.n_cached} cached), "
          f"{fit.wall_s:.0f} s")
    for k, r in enumerate(fit.rounds, 1):
        checks = "; ".join(
            f"{d}: corrected curve within {100 * c['largest_stress_difference']:.1f} % of the "
            f"paper sample's, lock {c['lock_predicted']:.4f} predicted, {c['lock_paper']:.4f} run"
            for d, c in ((key[:-6], v) for key, v in r.items() if key.endswith("_check")))
        print(f"  round {k}: cost {r['cost']:.4g}, {r['evaluations']} evaluations, largest "
              f"parameter change {100 * r['largest_change']:.2g} %" + (f"; {checks}" if checks
                                                                      else ""))
    for sample, n in fit.runs.items():
        print(f"  {sample} sample: {n} runs, {fit.runs_wall_s[sample]:.0f} s "
              f"({fit.runs_wall_s[sample] / max(n, 1):.1f} s per run)")
    if math.isfinite(fit.paper_cost):
        print(f"  cost of the paper sample at the fit: {fit.paper_cost:.4g}")
    table3 = calibration.models.parameters(calibration.BASE_MODEL)
    for n in fit.names:
        print(f"  {n:7s} {fit.values[n]:12.6g}  +- {100 * fit.relative_stderr[n]:.2g} %   "
              f"(Table 3: {table3[n]:.6g})")
    print("  equilibrium indentation of a bonded pair: " + ", ".join(
        f"{d} {v:.3f} R" for d, v in fit.indentation.items())
        + (f" (limit {fit.max_indentation} R)" if fit.max_indentation is not None else ""))
    print("  correlation:")
    for n, row in zip(fit.names, fit.correlation):
        print(f"    {n:7s} " + " ".join(f"{c:6.2f}" for c in row))
    print(f"  singular values of the Jacobian: {', '.join(f'{v:.3g}' for v in fit.singular_values)}")
    print(f"wrote {out}.json and {model}")
    if not args.no_paper:
        curves = []
        # the paper-sample runs of the corrected fit's cache (the fit's last correction was
        # measured at the fitted values, its first at the start: usually Table 3)
        cache = Path(args.cache or f"{out}_cache")
        paper = calibration.Model(cache / "paper" if args.sample == "representative" else cache,
                                  {"sample": "paper"})
        for t in targets:
            table3 = calibration.models.parameters(calibration.BASE_MODEL)
            for label, values in [("Table 3", {**{n: table3[n] for n in fit.names}, **fit.fixed}),
                                  ("fitted", {**fit.fixed, **fit.values})]:
                res = paper.curve(t.direction, values)
                mean, worst, reach = errors_over(res, t.curve, args.lo, args.hi)
                print(f"  paper sample, {t.direction}, {label}: mean |error| {100 * mean:.1f} %, "
                      f"largest {100 * worst:.1f} % over {args.lo}-{reach:.3g} "
                      f"(locks at {res.lambda_lock:.3f})")
                curves.append(experiment.Curve(res.lam, res.sigma, f"{label}, {t.direction}"))
        from .scenes.stretch.report import stress_stretch_figure_of

        figure = Path(args.figure or f"{out}.png")
        figure.parent.mkdir(parents=True, exist_ok=True)
        png = stress_stretch_figure_of(curves, targets[0].curve, figure,
                                       "paper sample: Table 3 and the fitted parameters")
        print(f"wrote {png}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
