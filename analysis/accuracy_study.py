"""What accuracy costs in time (issue 11, part 1): every knob of the stretch scene varied one at
a time from the defaults, and in the combinations that matter, each run against a tight
reference run (ftol 0.01 nN, increments of 0.005) of the same scene: the relative error of sigma
at lambda 1.1, 1.2, 1.25, the error of J there and of the locking stretch, and the wall time to
lambda 1.2 and to the lock. A Pareto figure (largest sigma error against time) and the table.

    python analysis/accuracy_study.py [--direction circumferential] [--out results/accuracy]
                                      [--only LABEL ...] [--repeat 1]
                                      [--sample paper|representative] [--cost cpu|wall]
                                      [--budget 1]

Slow study (some 28 runs of the paper sample, ~25 minutes on an idle machine; a setting still
running after the reference run's wall time (--budget) is stopped there: it is dominated by the
reference). Each run's row is appended to <out>.jsonl as soon as it is done, and rows already there are not run again: an
interrupted study started again goes on. Writes <figures>/accuracy_<direction>.png and <out>.md (the README's table).
"""

from __future__ import annotations

import argparse
import json
import math
import resource
import time
from pathlib import Path
from typing import Any

import numpy as np

from tunica import models, plotting, runner
from tunica.scenes import stretch

#: the tight reference: ftol 0.01 nN, increments of 0.005, the minimiser settings of the
#: layers (quadratic line search, dmax 2) and the secant predictor
REFERENCE = {"ftol": 0.01, "dlambda": 0.005, "linesearch": "quadratic", "dmax": 2.0,
             "predictor": "secant"}
T3 = models.parameters("table3_wmlc_neohookean")
SCALE_24 = (24 / 36) ** 3

#: label -> deck variables changed from the defaults (the default accuracy preset: ftol 10 nN,
#: dlambda 0.01, cg with the forcezero line search, dmax 0.5 um; quadratic predictor, exact
#: neo-Hookean, paper sample, R 36 um, skin 10 um, 1 rank)
SETTINGS: dict[str, dict[str, Any]] = {
    "default": {},
    "ftol 30": {"ftol": 30},
    "ftol 3": {"ftol": 3},
    "ftol 1 (preset accurate)": {"accuracy": "accurate"},
    "ftol 0.3": {"ftol": 0.3},
    "dlambda 0.02": {"dlambda": 0.02},
    "dlambda 0.04": {"dlambda": 0.04},
    "dlambda 0.005": {"dlambda": 0.005},
    "predictor secant": {"predictor": "secant"},
    "predictor affine": {"predictor": "affine"},
    "cg quadratic": {"linesearch": "quadratic"},
    "cg backtrack": {"linesearch": "backtrack"},
    "dmax 0.25": {"dmax": 0.25},
    "dmax 2": {"dmax": 2.0},
    "sd": {"min_style": "sd"},
    "fire": {"min_style": "fire"},
    "hftn": {"min_style": "hftn"},
    "Taylor neo-Hookean": {"model": "table3_wmlc_taylor"},
    "representative sample": {"sample": "representative"},
    "R 24 um": {"radius": 24, "kBT_c": T3["kBT_c"] * SCALE_24, "kBT_x": T3["kBT_x"] * SCALE_24},
    "skin 5": {"skin": 5},
    "skin 20": {"skin": 20},
    "2 MPI ranks": {"nprocs": 2},
    # combinations along the front, the other preset, and the settings before issue 11
    "preset fast (ftol 30, dlambda 0.02)": {"accuracy": "fast"},
    "ftol 30, dlambda 0.04": {"ftol": 30, "dlambda": 0.04},
    "before issue 11 (ftol 1, dlambda 0.02, cg quadratic, dmax 2, secant)": {
        "ftol": 1, "dlambda": 0.02, "linesearch": "quadratic", "dmax": 2.0,
        "predictor": "secant"},
    "representative, ftol 30, dlambda 0.04": {"sample": "representative", "ftol": 30,
                                              "dlambda": 0.04},
}
AT = (1.1, 1.2, 1.25)


def _cpu_seconds() -> float:
    """CPU seconds of this process (in-process runs) and its finished children (mpiexec
    runs): a cost that, unlike the wall time, hardly depends on what else the machine runs."""
    own = resource.getrusage(resource.RUSAGE_SELF)
    children = resource.getrusage(resource.RUSAGE_CHILDREN)
    return own.ru_utime + own.ru_stime + children.ru_utime + children.ru_stime


def run_one(label: str, settings: dict[str, Any], direction: str, folder: Path,
            repeat: int, budget_s: float | None = None) -> dict[str, Any]:
    """One setting: the run (best wall time of `repeat`) and its numbers.

    budget_s : wall seconds after which the run is stopped (`timeout` of the runner; the
    table keeps its finished increments): a setting slower than the tight reference run is
    dominated by it, so its curve past that point buys nothing. Its row has status
    'over budget' and the errors where it reached.
    """
    settings = dict(settings)
    nprocs = settings.pop("nprocs", 1)
    best = None
    for _ in range(repeat):
        out = folder / label.replace(" ", "_").replace(",", "")
        t0 = time.perf_counter()
        c0 = _cpu_seconds()
        try:
            res = stretch.run(direction, progress=False, nprocs=nprocs, final_dump=False,
                              restart_every=0, out=str(out), datadir=str(folder / "data"),
                              timeout=budget_s, **settings)
        except runner.LammpsError as err:
            if not err.error.startswith("ERROR: timeout after"):
                raise                   # a setting the scene refuses
            res = stretch.load(out)     # stopped at the budget: the increments it finished
            res.status = "over budget"
        wall = time.perf_counter() - t0
        cpu = _cpu_seconds() - c0
        if best is None or wall < best[1]:
            best = (res, wall, cpu)
    res, wall, cpu = best
    ok = res.converged == 1     # none: stopped over budget before its first increment
    return {"label": label, "settings": {**settings, "nprocs": nprocs}, "status": res.status,
            "cells": res.cells, "increments": max(len(res) - 1, 0),
            "iterations": int(res.iters.sum()),
            "wall_to_1.2_s": (float(np.interp(1.2, res.lam[ok], res.wall_total[ok],
                                              right=np.nan)) if ok.any() else math.nan),
            "wall_to_lock_s": (float(res.wall_total[-1]) if res.status != "over budget"
                               else math.nan), "wall_process_s": wall,
            "cpu_s": cpu,
            "lock": float(res.lambda_lock),
            "sigma": {f"{a:g}": float(res.stress_at(a)) for a in AT},
            "J": {f"{a:g}": (float(np.interp(a, res.lam, res.J)) if len(res) else math.nan)
                  for a in AT}, "out": res.out}


def _seconds(t: float) -> str:
    return f"{t:.1f} s" if math.isfinite(t) else "stopped (over budget)"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--direction", default="circumferential", choices=stretch.DIRECTIONS)
    parser.add_argument("--out", default="results/accuracy")
    parser.add_argument("--figures", default="doc/figures",
                        help="folder of the figure (the README's; made if missing)")
    parser.add_argument("--only", nargs="+", metavar="LABEL", help="run only these settings")
    parser.add_argument("--repeat", type=int, default=1, help="runs per setting, best time")
    parser.add_argument("--sample", default="paper", choices=("paper", "representative"),
                        help="sample of every run (representative: the periodic slice of the "
                             "calibration, seconds instead of the paper sample's ~25 minutes)")
    parser.add_argument("--cost", default="cpu", choices=("cpu", "wall"),
                        help="time axis of the Pareto figure: CPU seconds (default: hardly "
                             "disturbed by other load; an MPI run counts every rank) or wall "
                             "seconds to the lock")
    parser.add_argument("--budget", type=float, default=1.0,
                        help="stop a setting's run after this many times the wall time of the "
                             "reference run (it is dominated by the reference past that; its "
                             "row says 'over budget'); 0: no limit")
    args = parser.parse_args()
    out = Path(args.out)
    folder = out.parent / f"{out.name}_runs"
    folder.mkdir(parents=True, exist_ok=True)
    rows_path = Path(f"{out}.jsonl")
    done = {}
    if rows_path.is_file():
        for line in rows_path.read_text().splitlines():
            if line.strip():
                row = json.loads(line)
                done[row["label"]] = row
    base = {} if args.sample == "paper" else {"sample": args.sample}
    todo = [("reference", {**base, **REFERENCE})] + [
        (k, {**base, **v}) for k, v in SETTINGS.items()
        if (not args.only or k in args.only) and not (base and "sample" in v)]
    for label, settings in todo:
        if label in done:
            continue
        print(f"{label}: {settings} ...", flush=True)
        budget = None
        if label != "reference" and args.budget > 0 and "reference" in done:
            budget = args.budget * done["reference"]["wall_process_s"]
        try:
            row = run_one(label, settings, args.direction, folder, args.repeat, budget)
        except runner.LammpsError as err:      # a setting the scene refuses: say so, go on
            print(f"  {err}", flush=True)
            with open(rows_path, "a") as f:
                f.write(json.dumps({"label": label, "error": str(err)}) + "\n")
            done[label] = {"label": label, "error": str(err)}
            continue
        print(f"  {row['status']}, {row['cells']} cells, lock {row['lock']:.4f}, "
              f"{row['wall_to_1.2_s']:.1f} s to 1.2, {row['wall_to_lock_s']:.1f} s to the lock, "
              f"{row['iterations']} iterations", flush=True)
        with open(rows_path, "a") as f:
            f.write(json.dumps(row) + "\n")
        done[label] = row
    ref = stretch.load(done["reference"]["out"])
    table = []
    for label, _ in todo[1:]:
        row = done[label]
        if "error" in row:
            print(f"{label}: not run ({row['error']})")
            continue
        err = stretch.accuracy_errors(stretch.load(row["out"]), ref, AT)
        table.append((label, row, err))
    # the Markdown table of the README
    lines = ["| setting | cells | sigma error at 1.1 / 1.2 / 1.25 | J error at 1.2 | lock error "
             "| time to 1.2 | time to the lock | CPU time | CG iterations |",
             "|---|---|---|---|---|---|---|---|---|"]
    for label, row, err in table:
        sig = " / ".join(f"{100 * err[f'sigma_{a:g}']:+.2f} %" for a in AT)
        lines.append(f"| {label} | {row['cells']} | {sig} | {err['J_1.2']:+.1e} | "
                     f"{err['lock']:+.4f} | {_seconds(row['wall_to_1.2_s'])} | "
                     f"{_seconds(row['wall_to_lock_s'])} | {row.get('cpu_s', math.nan):.1f} s | "
                     f"{row['iterations']} |")
    r = done["reference"]
    lines.append(f"| reference (ftol 0.01, dlambda 0.005) | {r['cells']} | sigma "
                 + " / ".join(f"{r['sigma'][f'{a:g}']:.2f}" for a in AT)
                 + f" kPa | J {r['J']['1.2']:.4f} | lock {r['lock']:.4f} | "
                   f"{r['wall_to_1.2_s']:.1f} s | {r['wall_to_lock_s']:.1f} s | "
                   f"{r.get('cpu_s', math.nan):.1f} s | {r['iterations']} |")
    Path(f"{out}.md").write_text("\n".join(lines) + "\n")
    print("\n".join(lines))
    # Pareto figure: largest sigma error (floored at 1e-5 so exact-looking runs still show)
    key = "cpu_s" if args.cost == "cpu" else "wall_to_lock_s"
    cost = [row.get(key, math.nan) for _, row, _ in table]
    error = [max(e["sigma_max"], 1e-5) if math.isfinite(e["sigma_max"]) else math.nan
             for _, _, e in table]
    ax = plotting.plot_pareto(cost, error, [lab for lab, _, _ in table],
                              xlabel=("CPU time of the run [s]" if args.cost == "cpu"
                                      else "wall time to the lock [s]"),
                              ylabel="largest |sigma error| at 1.1, 1.2, 1.25")
    ax.set_title(f"{args.direction} pull, {args.sample} sample: error against a tight "
                 "reference run", fontsize=8)
    png = Path(args.figures) / (f"accuracy_{args.direction}.png" if args.sample == "paper"
                                else f"accuracy_{args.direction}_{args.sample}.png")
    png.parent.mkdir(parents=True, exist_ok=True)
    fig = ax.get_figure()
    fig.set_size_inches(10.5, 5.0)
    fig.subplots_adjust(left=0.08, right=0.52, bottom=0.11, top=0.92)
    fig.savefig(png, dpi=150)
    front = plotting.pareto_front(cost, error)
    print("Pareto front: " + ", ".join(table[i][0] for i in front))
    print(f"wrote {out}.md, {png}, {rows_path}")


if __name__ == "__main__":
    main()
