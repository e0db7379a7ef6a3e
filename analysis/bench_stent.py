"""Benchmark of the stent scene (issue 10, Speed): the default deployment (both stages) under
``mpiexec -n 2``, against the target of 10 minutes on 2 cores. Reports per stage the dynamics
steps (ramp and hold), the time step, the minimize check, and the wall time; the CPU seconds
of the LAMMPS processes (children of this one); and the relaxation of the generated tube
separately (it runs once per tube and model: the deck caches it in <data>.relaxed).

    python analysis/bench_stent.py [--out results/bench_stent] [--nprocs 2] [--fresh]
        [-var NAME VALUE ...]

--fresh relaxes the tube again (its own data folder) instead of reusing a cached relaxation.
Extra ``-var`` pairs go to the deck (e.g. ``-var length 1200 -var rings 1`` for a fraction
of the tube). Slow (minutes). Writes <out>.json and prints the summary (doc/scenes_stent.md).
"""

from __future__ import annotations

import argparse
import json
import re
import resource
import time
from pathlib import Path

from tunica.scenes import stent

TARGET_S = 10 * 60
RAMP = re.compile(r"stent: stage (\d) ramp: .* in (\d+) steps of ([0-9.eE+-]+) us")
STAGE = re.compile(r"stent: stage (\d) step \d+: .*fmax ([0-9.eE+-]+) nN, (\d+) steps, ([0-9.]+) s")
CHECK = re.compile(r"stent: check of stage (\d) by minimize \((\d+) iterations.*; ([0-9.]+) s$")
RELAX = re.compile(r"relax: (\d+) cells, (\d+) iterations, .* ([0-9.]+) s$")


def parse_log(log: Path) -> dict:
    """Per-stage numbers from the deck's log (the stent: and relax: progress lines)."""
    out: dict = {"stages": {}, "relax": None}
    for line in log.read_text(errors="replace").splitlines():
        if m := RAMP.search(line):
            out["stages"].setdefault(int(m[1]), {}).update(ramp_steps=int(m[2]), dt_us=float(m[3]))
        elif (m := STAGE.search(line)) and int(m[1]) > 0:
            out["stages"].setdefault(int(m[1]), {}).update(
                fmax_nN=float(m[2]), steps=int(m[3]), wall_at_end_s=float(m[4]))
        elif m := CHECK.search(line):
            out["stages"].setdefault(int(m[1]), {}).update(check_iterations=int(m[2]),
                                                           check_wall_s=float(m[3]))
        elif m := RELAX.search(line):
            out["relax"] = {"cells": int(m[1]), "iterations": int(m[2]), "wall_s": float(m[3])}
    return out


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--out", default="results/bench_stent")
    parser.add_argument("--nprocs", type=int, default=2)
    parser.add_argument("--fresh", action="store_true", help="relax the tube again")
    parser.add_argument("-var", nargs=2, action="append", default=[], metavar=("NAME", "VALUE"))
    args = parser.parse_args()
    out = Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    values = dict(args.var)
    values["out"] = str(out)
    if args.fresh:
        values.setdefault("datadir", f"{out}_data")
        values["relaxed"] = "no"
    cpu0 = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.perf_counter()
    res = stent.run(nprocs=args.nprocs, in_process=False, **values)
    wall = time.perf_counter() - t0
    cpu1 = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (cpu1.ru_utime - cpu0.ru_utime) + (cpu1.ru_stime - cpu0.ru_stime)
    info = parse_log(out.with_name(out.name + ".log"))
    rows = res.table
    wall_stage0 = float(rows["wall_total_s"][0])
    stages_wall = float(rows["wall_total_s"][-1]) - wall_stage0
    checks_wall = sum(s.get("check_wall_s", 0.0) for s in info["stages"].values())
    summary = {"variables": values, "nprocs": args.nprocs, "cells": int(len(res.stages[0].ids)),
               "wall_s": wall, "cpu_s": cpu, "wall_before_stages_s": wall_stage0,
               "stages_wall_s": stages_wall, "checks_wall_s": checks_wall, "relax": info["relax"], "stages": info["stages"],
               "max_hoop_kPa": {k: res.max_hoop(k) for k in sorted(res.stages)},
               "check": None if res.check is None else {
                   int(s): {"dx_max_um": float(dx), "dstt_max_kPa": float(ds)}
                   for s, dx, ds in zip(res.check["stage"], res.check["dx_max_um"],
                                        res.check["dstt_max_kPa"])}}
    Path(f"{out}.json").write_text(json.dumps(summary, indent=1))
    print(f"\nstent benchmark, {summary['cells']} cells, mpiexec -n {args.nprocs}: "
          f"{wall:.0f} s wall, {cpu:.0f} CPU s (all ranks); before the stages "
          f"{wall_stage0:.0f} s, the two stages {stages_wall:.0f} s "
          f"({stages_wall / TARGET_S:.2f} of the 10-minute target), of which the minimize "
          f"checks {checks_wall:.0f} s")
    if info["relax"]:
        r = info["relax"]
        print(f"  relaxation: {r['iterations']} minimizer iterations, {r['wall_s']:.0f} s")
    for k, s in sorted(info["stages"].items()):
        hold = s.get("steps", 0) - s.get("ramp_steps", 0)
        print(f"  stage {k}: dt {s.get('dt_us', float('nan')):.4g} us, ramp "
              f"{s.get('ramp_steps', 0)} + hold {hold} steps, fmax {s.get('fmax_nN', 0):.3g} nN; "
              f"minimize check {s.get('check_iterations', 0)} iterations "
              f"{s.get('check_wall_s', 0):.0f} s; largest sigma_tt "
              f"{summary['max_hoop_kPa'].get(k, float('nan')):.4g} kPa")
    if summary["check"]:
        for k, c in summary["check"].items():
            print(f"  check of stage {k}: cells moved by at most {c['dx_max_um']:.3g} um, "
                  f"sigma_tt by at most {c['dstt_max_kPa']:.3g} kPa")


if __name__ == "__main__":
    main()
