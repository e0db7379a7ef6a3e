"""What an effect a scene does not use costs (issue 10, part 4): the same over-damped run of a
small strip, with and without each effect, side by side in one process, a few repeats.

    python analysis/bench_unused.py [--size 1200x800x150] [--steps 3000] [--repeats 12]
                                    [--out results/bench_unused]

The model is the paper's isotropic Table 1 (wmlc + Hertz, as neo-Hookean C = E / 6,
inputs/models/table1_wmlc_hertz.in); the run is `--steps` steps of fix brownian (rng none,
b = 5400 nN us/um, dt half the Euler bound 2 b / lambda_G of compute tunica/stiffness) from the generated lattice, thermo every 10 steps. Cases:

* baseline: Table 1 without the `frame` keyword, no compute tunica/wlc, no contact-state fix;
* frame on an isotropic model: `frame axis 0 1 0` on both styles, as the model file has it
  (the styles see that the coefficients are isotropic and skip the orientation weights);
* wlc diagnostics: compute tunica/wlc read by the thermo output (its counts are gathered in the
  bond loop in any case; the compute adds a reduction on thermo steps);
* JKR state fix unused: the contact-state fix of the JKR model (`TUNICA/CONTACTS`, which
  pair_style tunica jkr creates) defined on the Table 1 model, which never reads it;
* for scale, what using two of them costs: the Table 3 model (anisotropic, the frame's weights
  computed) and the JKR model of Table 1 (E = 170 kPa, gamma = 1200 nN/um, its state updated at
  every evaluation; other forces, so another trajectory).

The cases run in turn within each repeat (every case sees the same machine load); each run is
a fresh LAMMPS instance in this process and only the `run` command is timed, in CPU seconds of
this process. The order of the cases rotates from repeat to repeat. Reported: the median CPU seconds over the
repeats, the median and the spread (min, max) of the ratios case / baseline of each repeat,
and whether the end energy equals the baseline's bit for bit (the effect really unused).
Writes <out>.json and prints a markdown table.
"""

from __future__ import annotations

import argparse
import json
import statistics
import time
from pathlib import Path

QUIET = ["-log", "none", "-screen", "none", "-nocite"]
FRAME = "frame axis 0 1 0"


def table1(frame: str) -> list[str]:
    from tunica import models

    t = models.parameters("table1_wmlc_hertz")
    return [f"bond_style tunica/wlc {frame} zcont {t['zcont']!r}",
            f"bond_coeff 1 {t['kBT']!r} {t['kBT']!r} {t['lmax']!r} {t['lmax']!r}",
            f"pair_style tunica neohookean {frame} zcont {t['zcont']!r}",
            f"pair_coeff * * {t['C']!r} {t['C']!r}"]


def table3() -> list[str]:
    from tunica import models

    t = models.parameters("table3_wmlc_neohookean")
    return [f"bond_style tunica/wlc {FRAME} zcont {t['zcont']!r}",
            f"bond_coeff 1 {t['kBT_c']!r} {t['kBT_x']!r} {t['lmax_c']!r} {t['lmax_x']!r}",
            f"pair_style tunica neohookean {FRAME} zcont {t['zcont']!r}",
            f"pair_coeff * * {t['C_c']!r} {t['C_x']!r}"]


def jkr() -> list[str]:
    from tunica import models

    t = models.parameters("jkr_table1")
    return ["bond_style zero", "bond_coeff *",
            f"pair_style tunica jkr {FRAME}",
            f"pair_coeff * * {t['E']!r} {t['E']!r} {t['gamma']!r} {t['gamma']!r}"]


#: label -> (model commands, extra commands, extra thermo keywords, compared to the baseline)
CASES = {
    "baseline": (lambda: table1(""), [], "", True),
    "frame on an isotropic model": (lambda: table1(FRAME), [], "", True),
    "wlc diagnostics compute": (lambda: table1(""), ["compute Wlc all tunica/wlc"],
                                "c_Wlc[1] c_Wlc[2]", True),
    "JKR state fix, unused": (lambda: table1(""), ["fix State all TUNICA/CONTACTS"], "", True),
    "used: Table 3 (frame weights)": (table3, [], "", False),
    "used: JKR (state updated)": (jkr, [], "", False),
}


def one_run(inputs: Path, datadir: Path, size, steps: int, case: str) -> tuple[float, float]:
    """CPU seconds of the `run` and the final potential energy of one case."""
    import tunica

    model, extra, thermo, _ = CASES[case]
    length, width, thickness = size
    lmp = tunica.lammps(cmdargs=QUIET)
    try:
        lmp.commands_string(f"""
variable inputs index {inputs}
variable datadir index {datadir}
variable length index {length:g}
variable width index {width:g}
variable thickness index {thickness:g}
include ${{inputs}}/system/cells.in
include ${{inputs}}/samples/strip.in
""")
        for c in model():
            lmp.command(c)
        lmp.commands_string(f"""
include {inputs}/system/neighbors.in
{chr(10).join(extra)}
fix Move all brownian 1.0 1 rng none gamma_t 5400
compute Stiff all tunica/stiffness
thermo_style custom step pe c_Stiff
run 0 post no
variable dt equal $(0.5*2*5400/c_Stiff:%.17g)
uncompute Stiff
timestep ${{dt}}
thermo_style custom step pe fmax {thermo}
thermo 10
run 0 post no
""")
        t0 = time.process_time()
        lmp.command(f"run {steps} post no")
        cpu = time.process_time() - t0
        pe = lmp.get_thermo("pe")
    finally:
        lmp.close()
    return cpu, pe


def main(argv=None) -> None:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--size", default="1200x800x150", help="strip LxWxT [um]")
    p.add_argument("--steps", type=int, default=3000, help="steps of each run")
    p.add_argument("--repeats", type=int, default=12, help="repeats of every case")
    p.add_argument("--out", default="results/bench_unused", help="output prefix")
    args = p.parse_args(argv)
    from tunica import inputs_dir

    inputs = Path(inputs_dir())
    out = Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    datadir = out.parent / "data"
    size = tuple(float(v) for v in args.size.split("x"))
    cpu: dict[str, list[float]] = {c: [] for c in CASES}
    energy: dict[str, float] = {}
    one_run(inputs, datadir, size, 10, "baseline")   # makes the data file, warms the caches
    names = list(CASES)
    for rep in range(args.repeats):
        k = rep % len(names)   # the order rotates: no case always first after a fresh start
        for case in names[k:] + names[:k]:
            t, pe = one_run(inputs, datadir, size, args.steps, case)
            cpu[case].append(t)
            energy[case] = pe
    base = cpu["baseline"]
    rows = []
    for case, (_, _, _, same) in CASES.items():
        ratios = [a / b for a, b in zip(cpu[case], base)]
        rows.append(dict(case=case, median_cpu_s=statistics.median(cpu[case]),
                         ratio=statistics.median(ratios),
                         ratio_min=min(ratios), ratio_max=max(ratios),
                         same_energy=(energy[case] == energy["baseline"]) if same else None,
                         cpu_s=cpu[case], pe=energy[case]))
    print(f"strip {args.size} um, {args.steps} steps of fix brownian, {args.repeats} repeats "
          "(CPU seconds of the run command, one process)")
    print("| case | median CPU s | median ratio to baseline | ratio min - max | end energy = baseline |")
    print("|---|---|---|---|---|")
    for r in rows:
        same = "-" if r["same_energy"] is None else ("yes" if r["same_energy"] else "no")
        print(f"| {r['case']} | {r['median_cpu_s']:.3f} | {r['ratio']:.3f} | "
              f"{r['ratio_min']:.3f} - {r['ratio_max']:.3f} | {same} |")
    Path(f"{out}.json").write_text(json.dumps(dict(size=args.size, steps=args.steps,
                                                   repeats=args.repeats, rows=rows), indent=1))


if __name__ == "__main__":
    main()
