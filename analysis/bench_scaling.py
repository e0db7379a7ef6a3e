"""Time and memory against size and MPI ranks, and a plan past this machine (issue 11, part 4).

Stretch runs (circumferential pull, Table 3, default accuracy preset, to lambda 1.1: five
increments) of strips of the paper's width and thickness and four lengths (about 5k to 44k
cells), on 1 and 2 ranks; the paper-size strip once more, serially, to the lock, for how much
dearer the increments near the lock are than the first five (the lock factor: CG iterations per
increment over the whole stretch against those of increments 1-5). From
each run's LAMMPS log (tunica.scaling.minimize_stats): force evaluations per increment, time
per force evaluation, memory per rank. The cost model of tunica.scaling is fitted to them and
predicts a whole coronary segment: the left anterior descending media, 30 mm long (about
350,000 cells), on 1 to 256 ranks.

    python analysis/bench_scaling.py [--out results/scaling]

Benchmark (~2 minutes on 2 idle cores). Rows are written to <out>.jsonl as they come (a
second call only adds the missing ones); prints the README's tables.
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import numpy as np

from tunica import scaling
from tunica.scenes import stretch

LENGTHS = (1800.0, 3600.0, 7210.0, 14420.0)   # across the pull [um]
PAPER_LENGTH = 7210.0
RANKS = (1, 2, 16, 64, 256)
#: network latency per message of the plan [s]: an InfiniBand-class cluster (tunica.scaling)
LATENCY_S = 5e-6
WIDTH, THICKNESS = 2810.0, 320.0               # along the pull and radial [um] (Table 2)
#: the left anterior descending media: 30 mm long, 350k cells (issue 11)
LAD_CELLS, LAD_EXTENT = 350_000, 30_000.0


def measure(length: float, ranks: int, folder: Path, lambda_max: float = 1.1) -> dict:
    """One run; its cells, evaluations per increment, time per evaluation, memory."""
    out = folder / (f"L{length:g}_n{ranks}" + ("" if lambda_max == 1.1 else "_lock"))
    res = stretch.run("circumferential", nprocs=ranks, length=length, width=WIDTH,
                      thickness=THICKNESS, lambda_max=lambda_max, restart_every=0,
                      final_dump=False, progress=False, out=str(out),
                      datadir=str(folder / "data"))
    stats = scaling.minimize_stats(f"{out}.log")
    relax, steps = stats[0], stats[1:]     # the relaxation, then one or more per increment
    evals = sum(s.evaluations for s in steps)
    loop = sum(s.loop_s for s in steps)
    return {"length": length, "ranks": ranks, "cells": res.cells, "status": res.status,
            "increments": int(len(res) - 1), "evaluations": evals,
            "evals_per_increment": evals / max(len(res) - 1, 1),
            "t_eval_s": loop / evals, "memory_mb": max(s.memory_mb for s in stats),
            "relax_evaluations": relax.evaluations, "wall_s": float(res.wall_total[-1]),
            # from the relaxed sample at k = 0: without the lattice generation (a serial run
            # may have made the data file) and the relaxation
            "stretch_wall_s": float(res.wall_total[-1] - res.wall_total[0]),
            "iterations": [int(i) for i in res.iters], "lambda_max": lambda_max,
            "status": res.status}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--out", default="results/scaling")
    args = parser.parse_args()
    out = Path(args.out)
    folder = out.parent / f"{out.name}_runs"
    folder.mkdir(parents=True, exist_ok=True)
    rows_path = Path(f"{out}.jsonl")
    rows = [json.loads(s) for s in rows_path.read_text().splitlines()] if rows_path.is_file() \
        else []
    done = {(r["length"], r["ranks"], r.get("lambda_max", 1.1)) for r in rows}
    runs = [(length, ranks, 1.1) for length in LENGTHS for ranks in (1, 2)]
    runs.append((PAPER_LENGTH, 1, 1.4))        # to the lock (it stops there)
    for length, ranks, lambda_max in runs:
        if (length, ranks, lambda_max) in done:
            continue
        row = measure(length, ranks, folder, lambda_max)
        print(f"L {length:g} um, {ranks} rank(s): {row['cells']} cells, "
              f"{row['evals_per_increment']:.0f} evaluations per increment, "
              f"{1e3 * row['t_eval_s']:.2f} ms per evaluation, {row['memory_mb']:.1f} MB "
              f"per rank", flush=True)
        with open(rows_path, "a") as f:
            f.write(json.dumps(row) + "\n")
        rows.append(row)
    lock_run = next(r for r in rows if r.get("lambda_max", 1.1) != 1.1)
    rows = [r for r in rows if r.get("lambda_max", 1.1) == 1.1]
    iters = np.array(lock_run["iterations"][1:], float)    # increments 1, 2, ...
    n_first = next(r["increments"] for r in rows
                   if r["length"] == PAPER_LENGTH and r["ranks"] == 1)   # those to 1.1
    lock_factor = float(iters.mean() / iters[:n_first].mean())
    increments_to_lock = len(iters)
    print(f"\nto the lock ({lock_run['status']}, {len(iters)} increments, "
          f"{lock_run['wall_s']:.1f} s): {iters.sum():.0f} CG iterations, "
          f"{iters.mean():.0f} per increment against {iters[:n_first].mean():.0f} in the "
          f"{n_first} to lambda 1.1: lock factor {lock_factor:.2f}")
    col = {k: np.array([r[k] for r in rows], float)
           for k in ("cells", "ranks", "t_eval_s", "length", "evals_per_increment",
                     "memory_mb")}
    extent = np.maximum(col["length"], WIDTH)
    model = scaling.fit_cost_model(col["cells"], col["ranks"], col["t_eval_s"], extent,
                                   col["evals_per_increment"], col["memory_mb"])
    print("\n| cells | ranks | evaluations per increment | ms per evaluation (model) | "
          "MB per rank (model) | speed-up 1 -> 2 ranks (per evaluation / the stretch) |")
    print("|---|---|---|---|---|---|")
    by = {(r["length"], r["ranks"]): r for r in rows}
    for r in sorted(rows, key=lambda r: (r["cells"], r["ranks"])):
        one = by.get((r["length"], 1))
        speed = (f"{one['t_eval_s'] / r['t_eval_s']:.2f} / "
                 f"{one['stretch_wall_s'] / r['stretch_wall_s']:.2f}"
                 if r["ranks"] == 2 and one else "")
        print(f"| {r['cells']} | {r['ranks']} | {r['evals_per_increment']:.0f} | "
              f"{1e3 * r['t_eval_s']:.2f} ({1e3 * model.time_per_evaluation(r['cells'], r['ranks']):.2f})"
              f" | {r['memory_mb']:.1f} ({model.memory_per_rank(r['cells'], r['ranks']):.1f}) | "
              f"{speed} |")
    print(f"\nmodel: t_eval = {model.a:.3g} N/P + {model.b:.3g} (N/P)^(2/3) + {model.c:.3g} s; "
          f"evaluations per increment = {model.e:.3g} L^{model.q:.2f}; "
          f"memory = {model.m0:.1f} + {model.m1:.3g} N/P MB")
    n_eval = model.evaluations_per_increment(LAD_EXTENT) * lock_factor
    print(f"\nLAD media, {LAD_CELLS} cells, {LAD_EXTENT / 1000:g} mm: {n_eval:.0f} evaluations "
          f"per increment (the fitted law at its extent x the lock factor), "
          f"{increments_to_lock} increments (the paper sample's to its lock)")
    print(f"| ranks | cells per rank | ms per evaluation, compute | + network at "
          f"{1e6 * LATENCY_S:g} us per message | one increment | whole stretch | MB per rank |")
    print("|---|---|---|---|---|---|---|")
    plan = []
    for ranks in RANKS:
        t = model.time_per_evaluation(LAD_CELLS, ranks)
        net = scaling.network_time(ranks, LATENCY_S)
        inc = (t + net) * n_eval
        plan.append({"ranks": ranks, "t_eval_s": t, "t_network_s": net, "increment_s": inc,
                     "stretch_s": inc * increments_to_lock,
                     "memory_mb": model.memory_per_rank(LAD_CELLS, ranks)})
        print(f"| {ranks} | {LAD_CELLS // ranks} | {1e3 * t:.3g} | {1e3 * (t + net):.3g} | "
              f"{inc:.3g} s | {inc * increments_to_lock / 60:.3g} min | "
              f"{model.memory_per_rank(LAD_CELLS, ranks):.0f} |")
    Path(f"{out}.json").write_text(json.dumps({"model": model.__dict__, "plan": plan,
                                               "lock_factor": lock_factor,
                                               "latency_s": LATENCY_S, "rows": rows,
                                               "lock_run": lock_run}, indent=1))
    print(f"wrote {out}.json")


if __name__ == "__main__":
    main()
