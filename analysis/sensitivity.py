"""Sensitivity of the stress-stretch curves to the six wmlc + neo-Hookean parameters (paper
Fig. 8): curves with lmax_c, lmax_x varied by -2, -1, +1, +2 % and kBT_c, kBT_x, C_c, C_x by
-20, -10, +10, +20 % around Table 3, both directions, on the representative sample; a figure of
panels and a table of d ln(sigma) / d ln(p) at lambda 1.1, 1.2, 1.25.

    python analysis/sensitivity.py [--out results/sensitivity] [--sample representative]

Slow study (48 + 2 stretch curves; about 2 minutes on the representative sample). Writes
<figures>/sensitivity.png, <out>.json and prints the table (the README's).
"""

from __future__ import annotations

import argparse
import json
import time
from pathlib import Path

import numpy as np

from tunica import calibration, plotting

AT = (1.1, 1.2, 1.25)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--out", default="results/sensitivity")
    parser.add_argument("--figures", default="doc/figures",
                        help="folder of the figure (the README's; made if missing)")
    parser.add_argument("--sample", default="representative", choices=("representative", "paper"))
    args = parser.parse_args()
    out = Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    t0 = time.perf_counter()

    def progress(ev: calibration.Evaluation) -> None:
        changed = {k: v for k, v in ev.values.items()
                   if v != calibration.models.parameters(calibration.BASE_MODEL)[k]}
        print(f"  {ev.direction[:5]} {changed or 'Table 3'}: {ev.result.status} at "
              f"{ev.result.lam[-1]:.3f} ({'cached' if ev.cached else f'{ev.wall:.1f} s'})",
              flush=True)

    model = calibration.Model(f"{out}_cache", {"sample": args.sample}, progress)
    curves = calibration.sensitivity(model)
    deriv = calibration.log_derivatives(curves, AT)
    fig, _ = plotting.sensitivity_panels(curves)
    png = Path(args.figures) / "sensitivity.png"
    png.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(png, dpi=130)
    rows = [f"{'parameter':8s} {'direction':16s} " + " ".join(f"{f'lambda {a}':>11s}" for a in AT)]
    table = {}
    for (direction, name), d in sorted(deriv.items(), key=lambda kv: (kv[0][1], kv[0][0])):
        rows.append(f"{name:8s} {direction:16s} " + " ".join(f"{v:11.3f}" for v in d))
        table[f"{name} {direction}"] = [None if not np.isfinite(v) else float(v) for v in d]
    print("\nd ln(sigma) / d ln(p):\n" + "\n".join(rows))
    Path(f"{out}.json").write_text(json.dumps({"at": AT, "log_derivatives": table,
                                               "sample": args.sample,
                                               "wall_s": time.perf_counter() - t0}, indent=1))
    print(f"wrote {png}, {out}.json ({time.perf_counter() - t0:.0f} s)")


if __name__ == "__main__":
    main()
