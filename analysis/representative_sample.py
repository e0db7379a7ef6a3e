"""Validation of the representative sample (issue 9, part 1): its stretch curves against the
paper sample's, both directions, with Table 3 and with one parameter changed at a time; and how
well the sample correction of tunica.calibration (measured at Table 3) carries to the changed
parameters.

    python analysis/representative_sample.py [--out results/representative_sample]

Slow study (7 paper-sample and 7 representative curves per direction; ~15 minutes on 2 cores).
Prints the table (the README's) and writes <out>.json and <figures>/representative_sample.png. Runs are cached in
<out>_cache: a second call only reads them.
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import numpy as np

from tunica import calibration, models
from tunica.scenes.stretch.report import stress_stretch_figure_of
from tunica import experiment

#: one change per parameter: kBT and C by +-20 %, lmax by +2 % (Fig. 8's largest changes)
CHANGES = {"circumferential": {"kBT_c": 1.2, "lmax_c": 1.02, "C_c": 0.8},
           "axial": {"kBT_x": 1.2, "lmax_x": 1.02, "C_x": 0.8}}
AT = (1.05, 1.1, 1.15, 1.2, 1.25)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--out", default="results/representative_sample")
    parser.add_argument("--figures", default="doc/figures",
                        help="folder of the figure (the README's; made if missing)")
    args = parser.parse_args()
    out = Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    t3 = models.parameters(calibration.BASE_MODEL)

    def progress(ev: calibration.Evaluation) -> None:
        print(f"  {ev.sample:14s} {ev.direction:15s} {ev.values or 'Table 3'}: "
              f"{ev.result.cells} cells, {ev.result.status} at {ev.result.lam[-1]:.3f}, "
              f"{'cached' if ev.cached else f'{ev.wall:.1f} s'}", flush=True)

    paper = calibration.Model(f"{out}_cache/paper", {"sample": "paper"}, progress)
    rep = calibration.Model(f"{out}_cache/representative", {"sample": "representative"},
                            progress)
    summary, curves = {}, []
    for direction, changes in CHANGES.items():
        p0, r0 = paper.curve(direction, {}), rep.curve(direction, {})
        corr = calibration.SampleCorrection.measure(p0, r0)
        lam = np.linspace(1.01, p0.lambda_lock - 0.002, 300)
        plain = calibration.model_stress(r0, lam) / calibration.model_stress(p0, lam) - 1
        i = int(np.abs(plain).argmax())
        row = {"cells_paper": p0.cells, "cells_representative": r0.cells,
               "wall_paper_s": float(p0.wall_total[-1]),
               "wall_representative_s": float(r0.wall_total[-1]),
               "lock_paper": p0.lambda_lock, "lock_representative": r0.lambda_lock,
               "difference_at": {str(a): float(calibration.model_stress(r0, np.array([a]))[0]
                                               / calibration.model_stress(p0, np.array([a]))[0]
                                               - 1) for a in AT if a < p0.lambda_lock},
               "largest_difference": float(plain[i]), "largest_difference_at": float(lam[i]),
               "mean_abs_difference": float(np.abs(plain).mean()), "transfer": {}}
        curves += [experiment.Curve(p0.lam, p0.sigma, f"paper sample, {direction}"),
                   experiment.Curve(r0.lam, r0.sigma, f"representative, {direction}")]
        for name, factor in changes.items():
            vals = {name: t3[name] * factor}
            p, r = paper.curve(direction, vals), rep.curve(direction, vals)
            top = min(p.lambda_lock, corr.lock(r.lambda_lock))
            lam = np.linspace(1.01, top - 0.002, 300)
            err = calibration.model_stress(r, lam, corr) / calibration.model_stress(p, lam) - 1
            j = int(np.abs(err).argmax())
            row["transfer"][f"{name} x {factor:g}"] = {
                "largest_stress_error": float(err[j]), "at": float(lam[j]),
                "lock_paper": p.lambda_lock, "lock_predicted": corr.lock(r.lambda_lock)}
        summary[direction] = row

    print("\nrepresentative sample against the paper sample (Table 3):")
    print(f"{'direction':16s} {'cells':>13s} {'wall [s]':>13s} "
          + " ".join(f"{f'd@{a}':>7s}" for a in AT) + f" {'largest':>16s} {'locks':>15s}")
    for d, r in summary.items():
        diffs = " ".join(f"{100 * r['difference_at'][str(a)]:+6.1f}%" if str(a) in
                         r["difference_at"] else f"{'-':>7s}" for a in AT)
        print(f"{d:16s} {r['cells_paper']:6d}/{r['cells_representative']:<6d} "
              f"{r['wall_paper_s']:6.1f}/{r['wall_representative_s']:<6.1f} {diffs} "
              f"{100 * r['largest_difference']:+6.1f}% at {r['largest_difference_at']:.3f} "
              f"{r['lock_paper']:.3f}/{r['lock_representative']:.3f}")
    print("\nthe correction measured at Table 3, applied to changed parameters:")
    for d, r in summary.items():
        for change, t in r["transfer"].items():
            print(f"  {d:16s} {change:14s} largest stress error {100 * t['largest_stress_error']:+.2f}"
                  f" % at {t['at']:.3f}; lock {t['lock_predicted']:.4f} predicted, "
                  f"{t['lock_paper']:.4f} run")
    png = Path(args.figures) / "representative_sample.png"
    png.parent.mkdir(parents=True, exist_ok=True)
    stress_stretch_figure_of(curves, experiment.reference_curve(), png,
                             "paper sample and representative sample, Table 3")
    Path(f"{out}.json").write_text(json.dumps(summary, indent=1))
    print(f"wrote {out}.json, {png}")


if __name__ == "__main__":
    main()
