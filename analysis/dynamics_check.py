"""The numbers of doc/scenes_dynamics.md (issue 10, part 1): the stable time step of the
over-damped dynamics protocol (inputs/protocols/dynamics) on small strips, and its end states
against minimize.

    python analysis/dynamics_check.py [--out results/dynamics_check] [--sizes 600x400x150 ...]

1. Stiffness: lambda_G (compute tunica/stiffness, Gershgorin) and the exact lambda_max of a
   finite-difference Hessian, at the minimize equilibrium and at a perturbed configuration.
2. Stability: from the equilibrium, runs of 3000 steps at dt = f x the exact limit (2 b /
   lambda_max for brownian, the Verlet + drag limit for viscous), f = 0.9 ... 1.1: diverged or
   not, and after how many steps; the printed bound as a fraction of the exact limit.
3. End states: the relax + 5 % pull scene (tests/scenes/relax_dynamics.in) by minimize and by
   both integrators, at force tolerances 1 and 0.01 nN: steps, CPU seconds, the largest
   position difference to minimize, the stress and grip force differences; b x 0.1 and x 10.

Writes <out>.json, <figures>/dynamics_stability.png (the largest force against the step just
below and above the limit; the relaxation of the generated lattice against time by both
integrators and a fine Euler path) and prints markdown tables. About two minutes on one core (CPU seconds are
quoted: wall times depend on the machine's load).
"""

from __future__ import annotations

import argparse
import json
import resource
import time
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[1]
SCENE = REPO / "tests" / "scenes" / "relax_dynamics.in"
QUIET = ["-log", "none", "-screen", "none", "-nocite"]


def strip_commands(inputs: Path, datadir: Path, size: tuple[float, float, float],
                   perturb: float = 0.0) -> str:
    length, width, thickness = size
    move = (f"displace_atoms all random {perturb} {perturb} {perturb} 8765 units box"
            if perturb else "")
    return f"""
variable inputs index {inputs}
variable datadir index {datadir}
variable length index {length:g}
variable width index {width:g}
variable thickness index {thickness:g}
include ${{inputs}}/system/cells.in
include ${{inputs}}/samples/strip.in
include ${{inputs}}/models/select.in
include ${{inputs}}/system/neighbors.in
{move}
"""


EQUILIBRATE = "min_style cg\nminimize 0 1e-6 20000 200000\n"


def stiffness(inputs, datadir, size, equilibrate: bool) -> dict:
    import tunica
    from tunica import dynamics

    lmp = tunica.lammps(cmdargs=QUIET)
    try:
        lmp.commands_string(strip_commands(inputs, datadir, size, 0.0 if equilibrate else 3.0)
                            + (EQUILIBRATE if equilibrate else ""))
        lmp.command("compute S all tunica/stiffness")
        lmp.command("run 0 post no")
        lam_g = lmp.extract_compute("S", 0, 0)
        t0 = time.process_time()
        H = dynamics.hessian_fd(lmp, h=1e-4)
        t_h = time.process_time() - t0
        ev = np.linalg.eigvalsh(H)
        n = lmp.get_natoms()
    finally:
        lmp.close()
    return dict(cells=n, lambda_G=lam_g, lambda_max=float(ev[-1]),
                gershgorin_of_H=dynamics.gershgorin_matrix(H), ratio=lam_g / float(ev[-1]),
                hessian_cpu_s=t_h)


def stage(inputs, datadir, size, steps: int, log: Path | None = None, equilibrate: bool = True,
          thermo: int = 5, **variables) -> dict:
    """One stage of protocols/dynamics (fixed steps) on the strip, from its minimize equilibrium
    or its generated lattice; with `log`, thermo every `thermo` steps goes there."""
    import tunica

    args = QUIET if log is None else ["-log", str(log), "-screen", "none", "-nocite"]
    lmp = tunica.lammps(cmdargs=args)
    try:
        lmp.commands_string(strip_commands(inputs, datadir, size)
                            + (EQUILIBRATE if equilibrate else ""))
        if log is not None:
            lmp.command(f"variable dyn_thermo index {thermo}")
        for k, v in variables.items():
            lmp.command(f"variable {k} index {v}")
        lmp.command(f"variable dyn_steps index {steps}")
        lmp.command("variable dyn_ftol index 0")
        lmp.command("variable dyn_require index no")
        lmp.command("variable dyn_thermo index 0")
        lmp.command("variable dt_check index warn")
        for part in ("settings", "timestep", "run"):
            lmp.command(f"include {inputs}/protocols/dynamics/{part}.in")
        return {k: lmp.extract_variable(k) for k in
                ("dyn_lambda", "dyn_dt_bound", "dyn_dt", "dyn_mass", "dyn_nsteps", "dyn_fmax",
                 "dyn_diverged")}
    finally:
        lmp.close()


def thermo_series(log: Path) -> dict:
    """Step, Time and v_dyn_f of the last run in a LAMMPS log."""
    from lammps.formats import LogFile

    run = LogFile(str(log)).runs[-1]
    return {k: np.asarray(run[k], float) for k in ("Step", "Time", "v_dyn_f")}


def stability(inputs, datadir, size, lam: float, factors, steps=3000, damping=5400.0,
              logdir: Path | None = None) -> list:
    from tunica import dynamics

    rows = []
    for integrator in ("brownian", "viscous"):
        auto = stage(inputs, datadir, size, 1, integrator=integrator, damping=damping, dt=0,
                     dt_safety=1)
        mass = auto["dyn_mass"]
        limit = (dynamics.euler_dt_limit(lam, damping) if integrator == "brownian"
                 else dynamics.viscous_dt_limit(lam, damping, mass))
        rows.append(dict(integrator=integrator, factor="bound", dt=auto["dyn_dt_bound"],
                         bound_over_limit=auto["dyn_dt_bound"] / limit, limit=limit))
        for f in factors:
            log = (logdir / f"stab_{integrator}_{f:g}.log"
                   if logdir is not None and f in (0.99, 1.01) else None)
            r = stage(inputs, datadir, size, steps, log=log, integrator=integrator,
                      damping=damping, dt=repr(f * limit))
            rows.append(dict(integrator=integrator, factor=f, dt=f * limit, limit=limit,
                             diverged=int(r["dyn_diverged"]), steps=int(r["dyn_nsteps"]),
                             fmax=r["dyn_fmax"], log=str(log) if log else None))
    return rows


def relax(tmp: Path, name: str, size, **variables) -> dict:
    from tunica import formats, runner

    out = tmp / name
    length, width, thickness = size
    values = dict(length=f"{length:g}", width=f"{width:g}", thickness=f"{thickness:g}",
                  out=out, datadir=tmp / "data", stretch=1.05, dyn_thermo=0)
    values.update(variables)
    c0 = resource.getrusage(resource.RUSAGE_CHILDREN)
    run = runner.run_deck(SCENE, values, in_process=False, cwd=tmp, timeout=1800)
    c1 = resource.getrusage(resource.RUSAGE_CHILDREN)
    table = np.loadtxt(f"{out}.dat", usecols=range(1, 9), ndmin=2)
    x = formats.read_dump(f"{out}.dump")[-1].positions
    return dict(table=table, x=x, cpu=(c1.ru_utime - c0.ru_utime) + (c1.ru_stime - c0.ru_stime),
                wall=run.wall)


def end_states(tmp: Path, size) -> list:
    rows = []
    for ftol in (1.0, 0.01):
        ref = relax(tmp, f"min_{ftol:g}", size, relax_by="minimize", ftol=ftol)
        cases = [("minimize", {}, ref)]
        for integrator in ("brownian", "viscous"):
            for damping in (5400, 540, 54000) if ftol == 1.0 else (5400,):
                res = relax(tmp, f"{integrator}_{ftol:g}_{damping}", size, integrator=integrator,
                            dyn_ftol=ftol, damping=damping)
                cases.append((f"{integrator} b {damping}", {}, res))
        for label, _, res in cases:
            t, tm = res["table"], ref["table"]
            rows.append(dict(
                ftol=ftol, run=label, steps_relax=int(t[0, 1]), steps_pull=int(t[1, 1]),
                dt_relax=t[0, 7], dt_pull=t[1, 7], lambda_relax=t[0, 6], lambda_pull=t[1, 6],
                cpu_s=res["cpu"], wall_s=res["wall"],
                dx_max=float(np.abs(res["x"] - ref["x"]).max()),
                pyy=t[1, 4], pyy_rel=abs(t[1, 4] / tm[1, 4] - 1),
                fgrip_rel=abs(t[1, 5] / tm[1, 5] - 1)))
    return rows


def relaxation_paths(inputs, datadir, size, logdir: Path, t_end: float = 200.0) -> dict:
    """fmax against time relaxing the generated lattice: both integrators at their auto dt and
    Euler at dt = 0.01 us (the reference path)"""
    out = {}
    for label, integrator, dt in (("brownian, auto dt", "brownian", 0),
                                  ("viscous, auto dt", "viscous", 0),
                                  ("Euler, dt = 0.01 us", "brownian", 0.01)):
        if dt == 0:
            dt = stage(inputs, datadir, size, 1, equilibrate=False, integrator=integrator,
                       dt=0, dyn_recheck=0)["dyn_dt"]
        log = logdir / f"path_{integrator}_{dt:g}.log"
        stage(inputs, datadir, size, int(round(t_end / dt)), log=log, equilibrate=False,
              thermo=1, integrator=integrator, dt=repr(dt), dyn_recheck=0)
        out[label] = thermo_series(log)
    return out


def figure(stab: list, paths: dict, png: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, (a, b) = plt.subplots(1, 2, figsize=(10, 3.8))
    styles = {"brownian": "C0", "viscous": "C3"}
    for r in stab:
        if not r.get("log"):
            continue
        d = thermo_series(Path(r["log"]))
        a.semilogy(d["Step"] - d["Step"][0], d["v_dyn_f"], color=styles[r["integrator"]],
                   ls="-" if r["factor"] < 1 else "--",
                   label=f"{r['integrator']}, dt = {r['factor']:g} x limit")
    a.set_xlabel("step (from the minimize equilibrium)")
    a.set_ylabel("largest force component [nN]")
    a.set_title("(a) just below and just above the stable limit")
    a.legend(fontsize=8)
    for (label, d), c in zip(paths.items(), ("C0", "C3", "k")):
        b.loglog(d["Time"] - d["Time"][0] + 1e-3, d["v_dyn_f"], color=c,
                 ls=":" if c == "k" else "-", label=label)
    b.set_xlabel("time t [us] (1 us = b / k of a bonded pair)")
    b.set_ylabel("largest force component [nN]")
    b.set_title("(b) relaxation of the generated lattice")
    b.legend(fontsize=8)
    fig.tight_layout()
    png.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(png, dpi=120)


def table(rows: list, keys: list, fmt: dict | None = None) -> str:
    fmt = fmt or {}
    lines = ["| " + " | ".join(keys) + " |", "|" + "---|" * len(keys)]
    for r in rows:
        cells = []
        for k in keys:
            v = r.get(k, "")
            cells.append(format(v, fmt[k]) if k in fmt and v != "" else str(v))
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines)


def main(argv=None) -> None:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--out", default="results/dynamics_check", help="output prefix")
    p.add_argument("--figures", default="doc/figures",
                   help="folder of dynamics_stability.png")
    p.add_argument("--sizes", nargs="+", default=["600x400x150", "1200x800x150"],
                   help="strips LxWxT [um] for the stiffness table (the first one for the rest)")
    args = p.parse_args(argv)
    from tunica import inputs_dir

    inputs = Path(inputs_dir())
    out = Path(args.out)
    tmp = out.parent / (out.name + "_runs")
    tmp.mkdir(parents=True, exist_ok=True)
    datadir = tmp / "data"
    sizes = [tuple(float(v) for v in s.split("x")) for s in args.sizes]

    stiff = []
    for size in sizes:
        for eq in (True, False):
            r = stiffness(inputs, datadir, size, eq)
            r.update(size="x".join(f"{v:g}" for v in size),
                     state="equilibrium" if eq else "perturbed 3 um")
            stiff.append(r)
    print(table(stiff, ["size", "cells", "state", "lambda_G", "lambda_max", "ratio",
                        "gershgorin_of_H"],
                {"lambda_G": ".6g", "lambda_max": ".6g", "ratio": ".3f",
                 "gershgorin_of_H": ".6g"}))
    lam = stiff[0]["lambda_max"]
    stab = stability(inputs, datadir, sizes[0], lam, (0.9, 0.95, 0.99, 1.01, 1.05, 1.1),
                     logdir=tmp)
    figure(stab, relaxation_paths(inputs, datadir, sizes[0], tmp),
           Path(args.figures) / "dynamics_stability.png")
    print()
    print(table(stab, ["integrator", "factor", "dt", "limit", "bound_over_limit", "diverged",
                       "steps", "fmax"],
                {"dt": ".5g", "limit": ".5g", "bound_over_limit": ".3f", "fmax": ".3g"}))
    ends = end_states(tmp, sizes[0])
    print()
    print(table(ends, ["ftol", "run", "steps_relax", "steps_pull", "dt_relax", "dt_pull",
                       "cpu_s", "dx_max", "pyy", "pyy_rel", "fgrip_rel"],
                {"dt_relax": ".4g", "dt_pull": ".4g", "cpu_s": ".2f", "dx_max": ".2e",
                 "pyy": ".6g", "pyy_rel": ".1e", "fgrip_rel": ".1e"}))
    out.parent.mkdir(parents=True, exist_ok=True)
    Path(f"{out}.json").write_text(json.dumps(dict(stiffness=stiff, stability=stab,
                                                   end_states=ends), indent=1, default=float))


if __name__ == "__main__":
    main()
