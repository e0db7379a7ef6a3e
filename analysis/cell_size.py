"""Cell-size invariance (paper section 4.5): the stretch curves with R = 36, 24, 18 and 12 um,
kBT scaled by (R / 36 um)^3 and nothing else changed, both directions, on the representative
sample (its periodic slice has 4 rows of cells whatever R: the curve of a periodic slice does
not depend on its width). The largest relative deviation from R = 36 over lambda 1.02 to the
lock, the locking stretches, and the cost (cells, time) per R.

    python analysis/cell_size.py [--out results/cell_size] [--radii 36 24 18 12]

Slow study. Writes <out>.json and <figures>/cell_size.png and prints the table (the README's).
"""

from __future__ import annotations

import argparse
import json
import math
from pathlib import Path

import numpy as np

from tunica import experiment, lattice, models
from tunica.scenes import stretch


def slice_size(direction: str, radius: float) -> dict[str, float]:
    """The representative slice for cell radius R: 4 rows (circumferential pull, periodic x)
    or 4 cells (axial pull, periodic y) across the pull, the paper's extent along it."""
    if direction == "circumferential":
        return {"periodic": "x", "length": 4 * lattice.row_spacing(radius), "width": 2810}
    return {"periodic": "y", "width": 8 * radius, "length": 7210}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--out", default="results/cell_size")
    parser.add_argument("--figures", default="doc/figures",
                        help="folder of the figure (the README's; made if missing)")
    parser.add_argument("--radii", type=float, nargs="+", default=[36, 24, 18, 12])
    args = parser.parse_args()
    out = Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    t3 = models.parameters("table3_wmlc_neohookean")
    results, rows = {}, []
    for direction in ("circumferential", "axial"):
        for radius in args.radii:
            scale = (radius / 36.0) ** 3
            res = stretch.run(direction, progress=False, radius=radius, kBT_c=t3["kBT_c"] * scale,
                              kBT_x=t3["kBT_x"] * scale, final_dump=False, restart_every=0,
                              out=str(out.parent / f"{out.name}_{direction}_R{radius:g}"),
                              datadir=str(out.parent / "data"), **slice_size(direction, radius))
            results[(direction, radius)] = res
            print(f"{direction} R = {radius:g} um: {res.cells} cells, {res.status}, lock "
                  f"{res.lambda_lock:.4f}, {res.wall_total[-1]:.1f} s", flush=True)
    for direction in ("circumferential", "axial"):
        ref = results[(direction, args.radii[0])]
        for radius in args.radii:
            res = results[(direction, radius)]
            top = min(ref.lambda_lock, res.lambda_lock)
            lam = ref.lam[(ref.lam >= 1.02) & (ref.lam < top)]
            dev = (np.interp(lam, res.lam, res.sigma) - np.interp(lam, ref.lam, ref.sigma)) \
                / np.interp(lam, ref.lam, ref.sigma)
            worst = float(np.abs(dev).max()) if len(dev) else math.nan
            where = float(lam[np.abs(dev).argmax()]) if len(dev) else math.nan
            rows.append({"direction": direction, "radius": radius, "cells": res.cells,
                         "lock": res.lambda_lock,
                         "max_rel_deviation": worst, "at": where,
                         "wall_s": float(res.wall_total[-1]), "sigma_1_2": float(
                             res.stress_at(1.2))})
    print(f"\n{'direction':16s} {'R':>5s} {'cells':>7s} {'lock':>7s} {'max |dev|':>10s} "
          f"{'at':>6s} {'sigma(1.2)':>10s} {'wall':>7s}")
    for r in rows:
        print(f"{r['direction']:16s} {r['radius']:5g} {r['cells']:7d} {r['lock']:7.4f} "
              f"{100 * r['max_rel_deviation']:9.2f}% {r['at']:6.3f} {r['sigma_1_2']:10.3f} "
              f"{r['wall_s']:6.1f}s")
    from tunica.scenes.stretch.report import stress_stretch_figure_of

    curves = [experiment.Curve(res.lam, res.sigma, f"{d[:4]}. R = {rad:g} um")
              for (d, rad), res in results.items()]
    png = Path(args.figures) / "cell_size.png"
    png.parent.mkdir(parents=True, exist_ok=True)
    stress_stretch_figure_of(curves, None, png, "cell-size scaling, kBT ~ R^3")
    Path(f"{out}.json").write_text(json.dumps(rows, indent=1))
    print(f"wrote {out}.json, {png}")


if __name__ == "__main__":
    main()
