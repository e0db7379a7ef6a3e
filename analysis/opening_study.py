"""Opening angle against the outer layer's increase (issue 10, part 2; paper section 4.3): the
ring of 1.4 mm with one axial cut and the axial strip (the scene defaults), their outer layer's
kBT_c and kBT_x both raised by 0, 5, 10, 20, 50 % (and 2.5, 7.5 %: the ring's scatter), and
the paper's values (kBT_c +5.04 %, kBT_x +450 %: 9.38e-2 and 9.02e-3 mN um). For each: the opening angle gained by the ring (Chuong &
Fung's angle), the curvature changes of both, the multilayer estimate
(tunica.scenes.opening.estimate), iterations, wall and CPU seconds. A table (<out>.md), a
figure (<figures>/opening_study.png) and the pictures of the paper's values (Fig. 9:
<figures>/opening_ring.png, opening_strip.png, coloured by the stress; *_change.png by the
stress change from the homogeneous wall).

    python analysis/opening_study.py [--out results/opening_study] [--figures doc/figures]
                                     [--only LABEL ...] [--relax-by minimize]

Some 16 runs, about 13 minutes on a loaded 2-core machine. Each run's row is appended to
<out>.jsonl as soon as it is done, and rows already there are not run again: an interrupted
study started again goes on.
"""

from __future__ import annotations

import argparse
import json
import math
import resource
import time
from pathlib import Path
from typing import Any

from tunica.scenes import opening
from tunica.scenes.opening.plot import plot_study, state_figure

#: label -> (outer_increase_c, outer_increase_x) [%]
INCREASES: dict[str, tuple[float, float]] = {
    "0 %": (0.0, 0.0), "2.5 %": (2.5, 2.5), "5 %": (5.0, 5.0), "7.5 %": (7.5, 7.5),
    "10 %": (10.0, 10.0), "20 %": (20.0, 20.0), "50 %": (50.0, 50.0),
    "paper": (100.0 * (9.38e-2 / 8.93e-2 - 1.0), 450.0),
}


def _cpu_seconds() -> float:
    """CPU seconds of this process and its finished children (in-process LAMMPS runs count
    here): a cost that hardly depends on the machine's other load, unlike the wall time."""
    own = resource.getrusage(resource.RUSAGE_SELF)
    children = resource.getrusage(resource.RUSAGE_CHILDREN)
    return own.ru_utime + own.ru_stime + children.ru_utime + children.ru_stime


def run_one(label: str, geometry: str, folder: Path, relax_by: str) -> dict[str, Any]:
    """One scene run at one increase, measured."""
    inc_c, inc_x = INCREASES[label]
    t0, c0 = time.perf_counter(), _cpu_seconds()
    name = f"{geometry}_{label.replace(' %', 'pc')}"
    res = opening.run(geometry, progress=False, out=str(folder / name),
                      datadir=str(folder / "data"), outer_increase_c=inc_c,
                      outer_increase_x=inc_x, relax_by=relax_by)
    wall, cpu = time.perf_counter() - t0, _cpu_seconds() - c0
    dk_est, da_est = res.estimated()
    return {"label": label, "geometry": geometry, "increase_c": inc_c, "increase_x": inc_x,
            "relax_by": relax_by, "cells": res.cells,
            "curvature_reference": res.reference.curvature,
            "curvature_final": res.final.curvature, "curvature_change": res.curvature_change,
            "opening_reference": res.reference.opening_angle,
            "opening_final": res.final.opening_angle, "opening": res.opening,
            "estimate_curvature_change": dk_est, "estimate_opening": da_est,
            "iterations": [int(i) for i in res.iterations],
            "stage_seconds": [float(s) for s in res.seconds], "wall_s": wall, "cpu_s": cpu,
            "out": str(res.out)}


def _num(x: float, fmt: str) -> str:
    """x formatted, "" for None or nan, no "-0.00" for a round-off below the last digit."""
    if x is None or (isinstance(x, float) and math.isnan(x)):
        return ""
    text = format(x, fmt)
    return text[1:] if text.startswith("-") and float(text) == 0.0 else text


def table(rows: list[dict[str, Any]]) -> str:
    """The README's table: one line per increase, ring and strip side by side."""
    by = {(r["label"], r["geometry"]): r for r in rows}
    lines = ["| outer layer kBT_c, kBT_x | ring: opening gained [deg] (estimate) | ring: "
             "opening angle [deg] | ring: curvature change [1/mm] (estimate) | strip: "
             "curvature change [1/mm] (estimate) | iterations ring, strip | wall s ring, "
             "strip |",
             "|---|---|---|---|---|---|---|"]
    for label, (inc_c, inc_x) in INCREASES.items():
        ring, strip = by.get((label, "ring")), by.get((label, "strip"))
        if ring is None and strip is None:
            continue
        cells = [f"+{inc_c:.3g} %, +{inc_x:.3g} %"]
        if ring:
            cells += [f"{_num(ring['opening'], '.2f')} ({_num(ring['estimate_opening'], '.2f')})",
                      f"{ring['opening_reference']:.2f} -> {ring['opening_final']:.2f}",
                      f"{_num(ring['curvature_change'], '.4f')} "
                      f"({_num(ring['estimate_curvature_change'], '.4f')})"]
        else:
            cells += ["", "", ""]
        cells.append(f"{_num(strip['curvature_change'], '.4f')} "
                     f"({_num(strip['estimate_curvature_change'], '.4f')})" if strip else "")
        cells.append(", ".join(str(sum(r["iterations"])) if r else "" for r in (ring, strip)))
        cells.append(", ".join(_num(r["wall_s"], ".0f") if r else "" for r in (ring, strip)))
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"


def figure(rows: list[dict[str, Any]], path: Path) -> None:
    """Opening gained and strip curvature change against the (equal) increase, with the
    estimate; the paper's values as a separate marker."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    even = [lab for lab in INCREASES if lab != "paper"]
    by = {(r["label"], r["geometry"]): r for r in rows}
    inc = [INCREASES[lab][0] for lab in even if (lab, "ring") in by and (lab, "strip") in by]
    pick = [lab for lab in even if (lab, "ring") in by and (lab, "strip") in by]
    fig, axes = plt.subplots(1, 2, figsize=(9.5, 3.8), layout="constrained")
    plot_study(inc, [by[(lab, "ring")]["opening"] for lab in pick],
               [by[(lab, "strip")]["curvature_change"] for lab in pick], axes=axes)
    axes[0].plot(inc, [by[(lab, "ring")]["estimate_opening"] for lab in pick], "k--", lw=0.8,
                 label="multilayer estimate")
    axes[1].plot(inc, [by[(lab, "strip")]["estimate_curvature_change"] for lab in pick], "k--",
                 lw=0.8, label="multilayer estimate")
    for ax, geometry, key in ((axes[0], "ring", "opening"),
                              (axes[1], "strip", "curvature_change")):
        if ("paper", geometry) in by:
            r = by[("paper", geometry)]
            ax.axhline(r[key], color="C3", lw=0.8, ls=":",
                       label=f"paper values (+{r['increase_c']:.3g} %, +{r['increase_x']:.0f} %)")
        ax.legend(fontsize=7)
    axes[0].set_title("ring, inner radius 1.4 mm, one axial cut (Chuong & Fung angle)",
                      fontsize=8)
    axes[1].set_title("axial strip 2 x 0.25 x 0.32 mm (< 0: outer face concave)", fontsize=8)
    axes[0].set_xlabel("outer layer kBT_c and kBT_x increase [%]")
    axes[1].set_xlabel("outer layer kBT_c and kBT_x increase [%]")
    fig.savefig(path, dpi=150)
    plt.close(fig)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--out", default="results/opening_study")
    parser.add_argument("--figures", default="doc/figures",
                        help="folder of the figures (the README's; made if missing)")
    parser.add_argument("--only", nargs="+", metavar="LABEL", choices=list(INCREASES),
                        help="run only these increases")
    parser.add_argument("--relax-by", default="minimize", choices=("minimize", "dynamics"))
    args = parser.parse_args()
    out = Path(args.out)
    folder = out.with_name(out.name + "_runs")
    folder.mkdir(parents=True, exist_ok=True)
    rows_path = Path(f"{out}.jsonl")
    rows = [json.loads(line) for line in rows_path.read_text().splitlines() if line.strip()] \
        if rows_path.exists() else []
    done = {(r["label"], r["geometry"]) for r in rows}
    for label in args.only or INCREASES:
        for geometry in ("strip", "ring"):
            if (label, geometry) in done:
                continue
            row = run_one(label, geometry, folder, args.relax_by)
            rows.append(row)
            with rows_path.open("a") as f:
                f.write(json.dumps(row) + "\n")
            print(f"{label:6s} {geometry:5s}: opening {_num(row['opening'], '.3f')} deg "
                  f"(estimate {_num(row['estimate_opening'], '.3f')}), curvature change "
                  f"{row['curvature_change']:.5f} 1/mm (estimate "
                  f"{row['estimate_curvature_change']:.5f}), {sum(row['iterations'])} "
                  f"iterations, {row['wall_s']:.1f} s wall, {row['cpu_s']:.1f} s CPU",
                  flush=True)
    text = table(rows)
    Path(f"{out}.md").write_text(text)
    print(text)
    figures = Path(args.figures)
    figures.mkdir(parents=True, exist_ok=True)
    figure(rows, figures / "opening_study.png")
    by = {(r["label"], r["geometry"]): r for r in rows}
    for geometry in ("ring", "strip"):
        if ("paper", geometry) in by:
            res = opening.load(by[("paper", geometry)]["out"])
            state_figure(res, figures / f"opening_{geometry}.png")
            state_figure(res, figures / f"opening_{geometry}_change.png", colour="change")
    print(f"figures in {figures}: opening_study.png, opening_ring[_change].png, "
          f"opening_strip[_change].png")


if __name__ == "__main__":
    main()
