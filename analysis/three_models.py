"""The paper's three-model comparison (Fig. 5): wmlc + neo-Hookean with Table 3 and with the
fitted parameters, wmlc + pow and JKR (section 4.1 values), both directions, on the paper sample;
one figure per direction with the human data where there is some (circumferential), and the
error of each model over 1.1-1.33.

    python analysis/three_models.py [--fitted results/calibration/circ3_model.in]
                                    [--out results/three_models]

Slow study (up to 8 paper-sample curves, ~1 minute each on 2 cores; cached in <out>_cache).
Writes <figures>/three_models_{circumferential,axial}.png and <out>.json; prints the table (the
README's).
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import numpy as np

from tunica import calibration, experiment
from tunica.cli_calibrate import errors_over
from tunica.scenes.stretch.report import stress_stretch_figure_of

MODELS = [("wmlc + neo-Hookean, Table 3", "table3_wmlc_neohookean"),
          ("wmlc + pow, section 4.1", "wmlc_pow"),
          ("JKR, section 4.1", "jkr_sec41")]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--fitted", default="results/calibration/circ3_model.in",
                        help="model file of the fitted parameters (tunica-calibrate's "
                             "<out>_model.in); skipped if missing")
    parser.add_argument("--out", default="results/three_models")
    parser.add_argument("--figures", default="doc/figures",
                        help="folder of the figure (the README's; made if missing)")
    parser.add_argument("--lo", type=float, default=1.1)
    parser.add_argument("--hi", type=float, default=1.33)
    parser.add_argument("--lambda-max", type=float, default=1.36,
                        help="last stretch of every run (1.36: past the data's 1.33; the JKR "
                             "runs would otherwise go on to rupture, ~1.5, for minutes more)")
    parser.add_argument("--nprocs", type=int, default=1, help="MPI ranks per run")
    parser.add_argument("--directions", nargs="+", default=["circumferential", "axial"],
                        choices=("circumferential", "axial"))
    parser.add_argument("--skip", nargs="+", default=[], metavar="MODEL",
                        help="model files to leave out (e.g. wmlc_pow, whose axial run finds "
                             "no equilibrium past lambda 1.16 and runs for more than half an hour)")
    args = parser.parse_args()
    out = Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    runs = [(label, f) for label, f in MODELS if f not in args.skip]
    if Path(args.fitted).is_file():
        runs.insert(1, ("wmlc + neo-Hookean, fitted", str(Path(args.fitted).resolve())))
    else:
        print(f"no fitted model file {args.fitted}: run tunica-calibrate first to include it")
    data = experiment.reference_curve()
    Path(args.figures).mkdir(parents=True, exist_ok=True)
    table = []
    for direction in args.directions:
        curves = []
        for label, model_file in runs:
            def progress(ev: calibration.Evaluation, label=label) -> None:
                print(f"  {direction:15s} {label:28s}: {ev.result.status} at "
                      f"{ev.result.lam[-1]:.3f}, "
                      f"{'cached' if ev.cached else f'{ev.wall:.1f} s'}", flush=True)

            res = calibration.Model(f"{out}_cache", {"sample": "paper", "model": model_file,
                                                     "lambda_max": args.lambda_max},
                                    progress, nprocs=args.nprocs).curve(direction, {})
            curves.append(experiment.Curve(res.lam, res.sigma, label))
            row = {"direction": direction, "model": label, "status": res.status,
                   "lock": float(res.lambda_lock), "last_stretch": float(res.lam[-1]),
                   "sigma_1_1": float(res.stress_at(1.1)),
                   "sigma_1_2": float(res.stress_at(1.2))}
            if direction == "circumferential":
                mean, worst, reach = errors_over(res, data, args.lo, args.hi)
                row.update(mean_abs_error=mean, largest_abs_error=worst, reaches=reach)
            table.append(row)
        png = stress_stretch_figure_of(
            curves, data if direction == "circumferential" else None,
            Path(args.figures) / f"three_models_{direction}.png", f"paper sample, {direction} pull: the paper's three models"
            + ("" if direction == "circumferential" else " (no human axial data)"))
        print(f"wrote {png}")
    print(f"\n{'direction':16s} {'model':30s} {'status':10s} {'lock':>6s} {'s(1.1)':>8s} "
          f"{'s(1.2)':>8s} {'mean|e|':>8s} {'max|e|':>8s} {'reaches':>8s}")
    for r in table:
        err = (f"{100 * r['mean_abs_error']:7.1f}% {100 * r['largest_abs_error']:7.1f}% "
               f"{r['reaches']:8.3f}" if "mean_abs_error" in r else "")
        print(f"{r['direction']:16s} {r['model']:30s} {r['status']:10s} {r['lock']:6.3f} "
              f"{r['sigma_1_1']:8.2f} {r['sigma_1_2']:8.2f} {err}")
    Path(f"{out}.json").write_text(json.dumps(table, indent=1, default=float))
    print(f"wrote {out}.json")


if __name__ == "__main__":
    main()
