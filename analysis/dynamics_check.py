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

Writes <out>.json and prints markdown tables. About two minutes on one core (CPU seconds are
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


def stage(inputs, datadir, size, steps: int, **variables) -> dict:
    import tunica

    lmp = tunica.lammps(cmdargs=QUIET)
    try:
        lmp.commands_string(strip_commands(inputs, datadir, size) + EQUILIBRATE)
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


def stability(inputs, datadir, size, lam: float, factors, steps=3000, damping=5400.0) -> list:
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
            r = stage(inputs, datadir, size, steps, integrator=integrator, damping=damping,
                      dt=repr(f * limit))
            rows.append(dict(integrator=integrator, factor=f, dt=f * limit, limit=limit,
                             diverged=int(r["dyn_diverged"]), steps=int(r["dyn_nsteps"]),
                             fmax=r["dyn_fmax"]))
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
    stab = stability(inputs, datadir, sizes[0], lam, (0.9, 0.95, 0.99, 1.01, 1.05, 1.1))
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
