"""Benchmark of the calibration (issue 9, Speed): a fit of kBT_c, lmax_c and C_c to the human
circumferential curve from Table 3, with an empty cache, on the representative sample corrected
to the paper sample. Reports the evaluations, the stretch runs per sample, the time per run and
the total, against the target of 15 minutes on 2 cores; and, side by side, what the same
evaluations would cost on the paper sample alone (its runs' measured time per run times the
number of evaluations: an estimate, the fit itself is not repeated there unless --paper-only).

    python analysis/bench_calibration.py [--out results/bench_calibration] [--paper-only]

Slow (several minutes). Writes <out>.json and prints the summary (the README's).
"""

from __future__ import annotations

import argparse
import json
import shutil
import time
from pathlib import Path

from tunica import calibration

NAMES = ("kBT_c", "lmax_c", "C_c")
TARGET_S = 15 * 60


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--out", default="results/bench_calibration")
    parser.add_argument("--paper-only", action="store_true",
                        help="also run the fit on the paper sample alone (slow: ~40 minutes)")
    args = parser.parse_args()
    out = Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    rows = {}
    setups = [("corrected representative", {"sample": "representative"})]
    if args.paper_only:
        setups.append(("paper sample", {"sample": "paper"}))
    for label, base in setups:
        cache = Path(f"{out}_cache_{base['sample']}")
        shutil.rmtree(cache, ignore_errors=True)  # a benchmark starts from nothing
        t0 = time.perf_counter()
        fit = calibration.calibrate(NAMES, cache=cache, base=base)
        total = time.perf_counter() - t0
        rows[label] = {"values": fit.values, "cost": fit.cost, "paper_cost": fit.paper_cost,
                       "evaluations": fit.n_evaluations, "cached": fit.n_cached,
                       "runs": fit.runs, "runs_wall_s": fit.runs_wall_s,
                       "rounds": len(fit.rounds), "total_s": total}
    print()
    for label, r in rows.items():
        per = {s: r["runs_wall_s"][s] / max(n, 1) for s, n in r["runs"].items()}
        print(f"{label}: {r['evaluations']} evaluations in {r['rounds']} round(s), runs "
              + ", ".join(f"{s} {n} x {per[s]:.1f} s" for s, n in r["runs"].items())
              + f"; total {r['total_s']:.0f} s ({r['total_s'] / TARGET_S:.2f} of the 15-minute "
              f"target)")
    rep = rows["corrected representative"]
    if "paper" in rep["runs"]:
        paper_per_run = rep["runs_wall_s"]["paper"] / rep["runs"]["paper"]
        estimate = paper_per_run * rep["runs"]["representative"]
        rep["paper_only_estimate_s"] = estimate
        print(f"the same {rep['runs']['representative']} runs on the paper sample: ~{estimate:.0f} s"
              f" (estimate), {estimate / rep['total_s']:.1f} times the corrected fit")
    Path(f"{out}.json").write_text(json.dumps(rows, indent=1))
    print(f"wrote {out}.json")


if __name__ == "__main__":
    main()
