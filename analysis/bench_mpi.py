"""The main job serial against ``mpiexec -n 2``, side by side (issue 11: two ranks at least 1.8
times faster than one).

Both directions of the paper sample with the decks' defaults, each run as the README runs it
(``lmp -in inputs/stretch_<direction>.in``, or under ``mpiexec -n 2``), from the same generated
lattice (made once before the timed runs), alternating serial and parallel runs ``--repeat``
times so that a change of the machine's load hits both alike; the best wall time of each.

    python analysis/bench_mpi.py [--out results/bench_mpi] [--repeat 2] [--ranks 2]
                                 [--directions circumferential axial]

Benchmark (~5 minutes on 2 idle cores; on a loaded machine MPICH's ranks poll while they wait
and two ranks can be slower than one: run it idle). Writes <out>.json, prints the README's
table: wall time of the deck (lattice read, relaxation, stretch to the lock), the ratio, and
the largest relative difference of sigma between the serial and the parallel curve.
"""

from __future__ import annotations

import argparse
import json
import time
from pathlib import Path

import numpy as np

from tunica.scenes import stretch


def timed(direction: str, ranks: int, out: Path, datadir: Path) -> tuple[float, stretch.StretchResult]:
    """One run of the main job as a subprocess; its wall time [s] and curve."""
    t0 = time.perf_counter()
    res = stretch.run(direction, nprocs=ranks, in_process=False, progress=False,
                      out=str(out), datadir=str(datadir))
    return time.perf_counter() - t0, res


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--out", default="results/bench_mpi")
    parser.add_argument("--repeat", type=int, default=2, help="runs of each, best wall time")
    parser.add_argument("--ranks", type=int, default=2, help="MPI ranks of the parallel runs")
    parser.add_argument("--directions", nargs="+", default=list(stretch.DIRECTIONS),
                        choices=stretch.DIRECTIONS)
    args = parser.parse_args()
    if args.repeat < 1 or args.ranks < 2:
        parser.error(f"--repeat {args.repeat} must be >= 1 and --ranks {args.ranks} >= 2")
    out = Path(args.out)
    folder = out.parent / f"{out.name}_runs"
    folder.mkdir(parents=True, exist_ok=True)
    datadir = folder / "data"
    report = {}
    for direction in args.directions:
        # the lattice once, untimed (a run that stops after the relaxation would do as well)
        stretch.run(direction, progress=False, lambda_max=1.02, out=str(folder / "warmup"),
                    datadir=str(datadir), final_dump=False)
        walls: dict[int, list[float]] = {1: [], args.ranks: []}
        curves = {}
        for i in range(args.repeat):
            for ranks in (1, args.ranks):
                wall, res = timed(direction, ranks, folder / f"{direction}_n{ranks}_{i}", datadir)
                walls[ranks].append(wall)
                curves[ranks] = res
                print(f"{direction}, {ranks} rank(s), run {i + 1}: {wall:.1f} s, "
                      f"{res.status} at {res.lam[-1]:.2f}", flush=True)
        a, b = curves[1], curves[args.ranks]
        n = min(len(a), len(b))
        diff = float(np.max(np.abs(b.sigma[1:n] / a.sigma[1:n] - 1.0))) if n > 1 else float("nan")
        report[direction] = {"serial_s": min(walls[1]), "parallel_s": min(walls[args.ranks]),
                             "walls": {str(k): v for k, v in walls.items()},
                             "ratio": min(walls[1]) / min(walls[args.ranks]),
                             "sigma_max_rel_diff": diff, "increments": [len(a), len(b)],
                             "status": [a.status, b.status]}
    Path(f"{out}.json").write_text(json.dumps({"ranks": args.ranks, "repeat": args.repeat,
                                               "runs": report}, indent=1))
    print(f"\n| direction | serial | mpiexec -n {args.ranks} | speed-up | sigma, largest relative "
          "difference |")
    print("|---|---|---|---|---|")
    for direction, r in report.items():
        print(f"| {direction} | {r['serial_s']:.1f} s | {r['parallel_s']:.1f} s | "
              f"**{r['ratio']:.2f}x** | {r['sigma_max_rel_diff']:.1e} |")
    print(f"wrote {out}.json")


if __name__ == "__main__":
    main()
