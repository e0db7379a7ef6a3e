"""Figures for the README from finished stretch runs (paper Figs. 4 and 5).

    python analysis/paper_figures.py [--results results] [--out doc/figures]

Reads results/stretch_{circumferential,axial}_paper (wmlc + neo-Hookean, Table 3) and
results/jkr/stretch_{circumferential,axial}_paper (JKR, section 4.1) where present.
"""

from __future__ import annotations

import argparse
from pathlib import Path

from tunica import experiment
from tunica.scenes.stretch import load as load_result
from tunica.scenes.stretch import report


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--results", default="results")
    parser.add_argument("--out", default="doc/figures")
    args = parser.parse_args()
    res, out = Path(args.results), Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    runs = []
    for sub, model in [("", "wmlc + neo-Hookean"), ("jkr", "JKR")]:
        for direction in ("circumferential", "axial"):
            prefix = res / sub / f"stretch_{direction}_paper"
            if prefix.with_name(prefix.name + ".dat").is_file():
                runs.append((load_result(prefix), f"{model}, {direction}"))
    curves = [experiment.Curve(r.lam, r.sigma, label) for r, label in runs]
    path = report.stress_stretch_figure_of(curves, experiment.reference_curve(),
                                           out / "stress_stretch.png",
                                           "paper sample, Table 3 wmlc + neo-Hookean and JKR")
    print(f"wrote {path}")
    dump = res / "stretch_circumferential_paper_final.dump"
    if dump.is_file():
        print(f"wrote {report.sample_figure(dump, 'circumferential', out / 'strip_cells.png')}")


if __name__ == "__main__":
    main()
