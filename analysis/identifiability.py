"""Identifiability of the six wmlc + neo-Hookean parameters from stress-stretch curves (issue 9,
part 3): synthetic curves made from Table 3 (both directions, on the representative sample) are
fitted from starts at +-20 % of Table 3; the recovered parameters, and the singular values and
right singular vectors of the Jacobian of the log-residuals at the solution (a combination of
parameters with a small singular value is not determined by the curves).

    python analysis/identifiability.py [--out results/identifiability] [--starts 4]

Slow study (each fit up to 7 x --max-evaluations pairs of curves of a few seconds; the
Jacobian at Table 3 alone is 7 pairs). Writes <out>.json and prints
the table (the README's).
"""

from __future__ import annotations

import argparse
import itertools
import json
import time
from pathlib import Path

import numpy as np

from tunica import calibration, experiment, models

NAMES = list(calibration.PARAMETERS)


def synthetic_targets(model: calibration.Model) -> list[calibration.Target]:
    """The Table 3 curves of both directions as data (increments before the lock)."""
    out = []
    for direction in ("circumferential", "axial"):
        res = model.curve(direction, {})
        keep = (res.lam > 1.0) & (res.lam < res.lambda_lock) & (res.converged == 1)
        out.append(calibration.Target(direction, experiment.Curve(res.lam[keep], res.sigma[keep],
                                                                  f"Table 3, {direction}")))
    return out


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--out", default="results/identifiability")
    parser.add_argument("--starts", type=int, default=2, help="number of +-20 %% starts")
    parser.add_argument("--max-evaluations", type=int, default=30, dest="max_nfev",
                        help="least_squares evaluations per fit (each one a curve per "
                             "direction, plus 6 per Jacobian)")
    parser.add_argument("--sample", default="representative", choices=("representative", "paper"))
    args = parser.parse_args()
    out = Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    t3 = models.parameters(calibration.BASE_MODEL)
    base = {"sample": args.sample}
    cache = f"{out}_cache"
    targets = synthetic_targets(calibration.Model(cache, base))
    hi = min(t.curve.stretch.max() for t in targets)
    # the Jacobian at Table 3 itself: which combinations the curves determine
    model = calibration.Model(cache, base)
    jac = calibration.jacobian_at(model, NAMES, {k: t3[k] for k in NAMES}, targets, 1.02,
                                  float(hi))
    combos = calibration.identifiable_combinations(jac, NAMES)
    print("\nsingular values of the Jacobian at Table 3 (ln p), with their combinations:")
    for s, v in combos:
        terms = sorted(v.items(), key=lambda kv: -abs(kv[1]))
        print(f"  {s:10.3g}   " + " ".join(f"{c:+.2f} ln {k}" for k, c in terms if abs(c) >= 0.1))
    summary = {"names": NAMES, "sample": args.sample, "combinations_at_table3": combos,
               "fits": []}
    Path(f"{out}.json").write_text(json.dumps(summary, indent=1))
    rng = np.random.default_rng(20261215)
    signs = list(itertools.product((-1, 1), repeat=len(NAMES)))
    picks = rng.choice(len(signs), size=args.starts, replace=False)
    for n, pick in enumerate(picks, 1):
        start = {k: t3[k] * (1 + 0.2 * s) for k, s in zip(NAMES, signs[pick])}
        # lmax_c - 20 % (1.016) lies below the fit's bound (a chain shorter than the relaxed
        # bond): such a start is moved just inside its bounds, and the table says so
        for k in NAMES:
            low, high = calibration.DEFAULT_BOUNDS[k]
            start[k] = min(max(start[k], low * 1.001), high / 1.001)
        print(f"start {n}: " + ", ".join(f"{k} {100 * (start[k] / t3[k] - 1):+.0f} %"
                                         for k in NAMES), flush=True)
        t0 = time.perf_counter()
        fit = calibration.calibrate(NAMES, targets, start=start, lo=1.02, hi=float(hi),
                                    cache=cache, base=base, progress=False, correct=False,
                                    max_nfev=args.max_nfev)
        err = {k: fit.values[k] / t3[k] - 1 for k in NAMES}
        print("  recovered: " + ", ".join(f"{k} {100 * e:+.2f} %" for k, e in err.items())
              + f"; cost {fit.cost:.3g}, {fit.n_evaluations} evaluations, "
              f"{time.perf_counter() - t0:.0f} s", flush=True)
        summary["fits"].append({"start": start, "values": fit.values, "relative_error": err,
                                "cost": fit.cost, "evaluations": fit.n_evaluations,
                                "singular_values": fit.singular_values})
        Path(f"{out}.json").write_text(json.dumps(summary, indent=1))
    print(f"wrote {out}.json")


if __name__ == "__main__":
    main()
