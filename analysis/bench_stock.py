"""The main job against the same model written with stock LAMMPS styles, side by side in one run.

Both runs start from the same generated lattice (the paper sample by default: 7.21 x 2.81 x
0.32 mm, R = 36 um), relax it and stretch it circumferentially in increments of ``--dlambda``,
serially (``--nprocs``):

- main job: ``lmp -in inputs/stretch_circ.in`` with its defaults (pair tunica neohookean +
  bond tunica/wlc, anisotropic; the default accuracy preset: cg with the forcezero line
  search, dmax 0.5, ftol 10 nN as the largest force component; quadratic predictor), until it
  stops at the lock (a bond at z = 0.95);
- stock: ``analysis/stretch_stock.in`` (bond lepton: wormlike chain + Taylor neo-Hookean
  Hertz with one bond type per orientation class; pair lepton/sphere for new contacts; cg with
  the forcezero line search, dmax 1, ftol ``--stock-ftol`` 50 nN as the default 2-norm; the
  affine predictor), to the main job's last stretch;
- reference: the main job again with ``-var ftol --ref-ftol`` (tight), for the accuracy of
  both (not part of the ratios); with ``--stock-ref-ftol`` also the stock deck at that
  tolerance (what the stock run's error is made of: the minimiser or the model).

Reported: wall time (since the deck started) to lambda 1.2 and to the last stretch, CPU time of
each whole run (all processes) and of the minimisations to each stretch (loop time x %CPU of
the log), force evaluations (from the log, relaxation included), and the
relative error of the grip force at lambda 1.1, 1.2 and the last stretch against the reference.
Wall times are disturbed by other jobs on the machine; CPU seconds and evaluation counts less.

Usage::

    python analysis/bench_stock.py [--workdir results/bench_stock] [--out results/bench_stock.json]
        [--dlambda 0.02] [--stock-ftol 50] [--ref-ftol 0.05] [--stock-ref-ftol 0.5]
        [--length 7210 --width 2810 --thickness 320 --radius 36] [--nprocs 1]
    python analysis/bench_stock.py --report results/bench_stock.json    # print it again
"""

from __future__ import annotations

import argparse
import json
import os
import re
import resource
import subprocess
import sys
import time
from pathlib import Path

import numpy as np

from tunica import formats, inputs_dir, models, runner, stock

HERE = Path(__file__).resolve().parent
STOCK_DECK = HERE / "stretch_stock.in"
CIRC = np.array([0.0, 1.0, 0.0])  # the circumferential direction of the flat strip (frame axis)
EVALS = re.compile(r"Iterations, force evaluations\s*=\s*(\d+)\s+(\d+)")
LOOP = re.compile(r"^Loop time of (\S+) on")
CPU_USE = re.compile(r"^\s*(\S+)% CPU use with")


# --------------------------------------------------------------------------------------------
# the stock model's files
# --------------------------------------------------------------------------------------------
def orientation_classes(df: formats.DataFile, digits: int = 9) -> tuple[np.ndarray, np.ndarray]:
    """Bond type (1-based) of every bond by its reference orientation weight w = |cos alpha|
    to the circumferential direction, and the w of each type (an HCP sample has a few)."""
    i, j = df.bonds[:, 0], df.bonds[:, 1]
    dr = df.reference[j] - df.reference[i]
    w = np.abs(dr @ CIRC) / np.linalg.norm(dr, axis=1)
    values, types = np.unique(np.round(w, digits), return_inverse=True)
    return types + 1, values


def interp(pc: float, px: float, w: float) -> float:
    """A coefficient between its axial (w = 0) and circumferential (w = 1) values, as the
    plugin interpolates it (TunicaLaws::interpolate)."""
    return px + (pc - px) * w


def stock_files(df: formats.DataFile, workdir: Path, model: str) -> tuple[Path, Path, dict]:
    """Write the stock data file (bond types by orientation class, no Reference section) and
    the coefficient file of analysis/stretch_stock.in; return their paths and a summary."""
    radii = np.unique(df.radius)
    if len(radii) != 1:
        raise SystemExit(f"bench_stock: the stock deck assumes one cell radius; the sample has "
                         f"{len(radii)} ({radii.min():g} to {radii.max():g} um)")
    r = float(radii[0])
    p = models.parameters(model)
    btype, wvals = orientation_classes(df)
    lines = ["bond_style lepton"]
    classes = []
    for t, w in enumerate(map(float, wvals), 1):
        kbt = interp(p["kBT_c"], p["kBT_x"], w)
        lmax = interp(p["lmax_c"], p["lmax_x"], w) * 2 * r
        c = interp(p["C_c"], p["C_x"], w)
        wlc, wlc_defs = stock.wlc_bond_energy(kbt, lmax, 2 * r).split(";", 1)
        hertz, hertz_defs = stock.neohookean_taylor_bond_energy(c, r, r, 2 * r).split(";", 1)
        lines.append(f'bond_coeff {t} {2 * r!r} "{wlc}+{hertz};{wlc_defs};{hertz_defs}"')
        classes.append(dict(type=t, w=w, bonds=int((btype == t).sum()), kBT=kbt,
                            lmax=lmax, C=c))
    lines += [f"pair_style lepton/sphere {2 * r!r}",
              f'pair_coeff * * "{stock.neohookean_taylor_energy(p["C_x"])}"']
    coeffs = workdir / "stock_coeffs.in"
    coeffs.write_text("\n".join(lines) + "\n")

    n, m = len(df.ids), len(df.bonds)
    g = "%.17g"
    head = [f"stock copy of a tunica sample: {n} cells, {m} bonds in {len(wvals)} orientation "
            f"classes (atom_style bpm/sphere, units micro)", "", f"{n} atoms", f"{m} bonds",
            f"{int(df.types.max())} atom types", f"{len(wvals)} bond types", ""]
    head += [f"{g % lo} {g % hi} {a}lo {a}hi" for (lo, hi), a in zip(df.box, "xyz")]
    atoms = "\n".join(f"{i} 1 {t} {g % (2 * rad)} {g % formats.DENSITY} {g % x} {g % y} {g % z}"
                      for i, t, rad, (x, y, z) in zip(df.ids, df.types, df.radius, df.position))
    bonds = "\n".join(f"{k} {t} {df.ids[a]} {df.ids[b]}"
                      for k, (t, (a, b)) in enumerate(zip(btype, df.bonds), 1))
    data = workdir / "stock.data"
    data.write_text("\n".join(head) + "\n\nAtoms # bpm/sphere\n\n" + atoms + "\n\nBonds\n\n"
                    + bonds + "\n")
    return data, coeffs, dict(radius=r, classes=classes)


# --------------------------------------------------------------------------------------------
# running and reading
# --------------------------------------------------------------------------------------------
def run_timed(cmd: list[str], cwd: Path, label: str) -> dict:
    """Run a LAMMPS command line; its wall time and the CPU time of all its processes."""
    print(f"[{label}] {' '.join(Path(c).name if i == 0 else c for i, c in enumerate(cmd))}",
          flush=True)
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.perf_counter()
    proc = subprocess.Popen(cmd, cwd=cwd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                            text=True, env=runner.lmp_environment())
    tail: list[str] = []
    assert proc.stdout is not None
    for line in proc.stdout:
        tail = (tail + [line])[-30:]
        if line.startswith(("stretch ", "stock k=", "relax:")):
            print(f"  {line.rstrip()}", flush=True)
    rc = proc.wait()
    wall = time.perf_counter() - t0
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    if rc != 0:
        sys.exit(f"[{label}] LAMMPS failed (exit {rc}):\n{''.join(tail)}")
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return dict(wall_s=wall, cpu_s=cpu)


def evaluations(log: Path) -> tuple[dict[str, int], dict[str, float]]:
    """Force evaluations and CPU seconds (loop time x its %CPU) per minimize label of a log
    (the text after '@minimize ' up to ' try'), summed over the tries of a label."""
    evals: dict[str, int] = {}
    cpu: dict[str, float] = {}
    label, loop = None, 0.0
    for line in log.read_text(errors="replace").splitlines():
        if line.startswith("@minimize "):
            label = line[len("@minimize "):].rsplit(" try ", 1)[0].strip()
        elif label is None:
            continue
        elif m := LOOP.match(line):
            loop = float(m[1])
        elif m := CPU_USE.match(line):
            cpu[label] = cpu.get(label, 0.0) + loop * float(m[1]) / 100.0
        elif m := EVALS.search(line):
            evals[label] = evals.get(label, 0) + int(m[2])
    return evals, cpu


def curve(dat: Path, log: Path) -> dict:
    """lambda, F, and cumulative wall time, force evaluations and CPU seconds of the
    minimisations per increment."""
    t = formats.read_table(dat)
    ev, cpu = evaluations(log)
    k = t.columns["k"].astype(int)
    labels = [f"k={i}" for i in k]
    return dict(lam=t.columns["lambda"], F=t.columns["F_nN"], wall=t.columns["wall_total_s"],
                evals=ev.get("relax", 0) + np.cumsum([ev.get(x, 0) for x in labels]),
                cpu=cpu.get("relax", 0.0) + np.cumsum([cpu.get(x, 0.0) for x in labels]),
                status=t.status)


def at_stretch(c: dict, lam: float) -> int | None:
    """Index of the first increment at or past `lam` (None if the curve ends before)."""
    idx = np.nonzero(c["lam"] >= lam - 1e-6)[0]
    return int(idx[0]) if len(idx) else None


def force_error(c: dict, ref: dict, lam: float) -> float:
    """Relative error of the grip force at `lam` (interpolated in lambda) against `ref`."""
    f = np.interp(lam, c["lam"], c["F"], left=np.nan, right=np.nan)
    fr = np.interp(lam, ref["lam"], ref["F"], left=np.nan, right=np.nan)
    return float(f / fr - 1.0)


# --------------------------------------------------------------------------------------------
def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--workdir", type=Path, default=Path("results/bench_stock"))
    p.add_argument("--out", type=Path, default=Path("results/bench_stock.json"))
    p.add_argument("--length", type=float, default=7210.0)
    p.add_argument("--width", type=float, default=2810.0)
    p.add_argument("--thickness", type=float, default=320.0)
    p.add_argument("--radius", type=float, default=36.0)
    p.add_argument("--dlambda", type=float, default=0.02)
    p.add_argument("--model", default="table3_wmlc_neohookean")
    p.add_argument("--stock-ftol", type=float, default=50.0,
                   help="force tolerance of the stock deck, 2-norm over all cells [nN] (50)")
    p.add_argument("--ref-ftol", type=float, default=0.05,
                   help="force tolerance of the reference main job, largest component [nN]")
    p.add_argument("--stock-ref-ftol", type=float, default=None,
                   help="also run the stock deck at this 2-norm tolerance [nN] (its own "
                        "reference: the stock model's error without the minimiser's)")
    p.add_argument("--main-var", action="append", default=[], metavar="NAME=VALUE",
                   help="extra -var of the main job (and of its reference), repeatable")
    p.add_argument("--nprocs", type=int, default=1)
    p.add_argument("--report", type=Path, default=None,
                   help="print the ratios and errors of an earlier --out file (no runs)")
    a = p.parse_args(argv)
    if a.report is not None:
        report(json.loads(a.report.read_text()))
        return 0

    wd = a.workdir.resolve()
    wd.mkdir(parents=True, exist_ok=True)
    lmp = runner.lmp_command(a.nprocs)
    data = wd / f"strip_{a.length:g}x{a.width:g}x{a.thickness:g}_R{a.radius:g}.data"
    if not data.exists():
        subprocess.run(["tunica-lattice", "strip", "--length", f"{a.length:g}", "--width",
                        f"{a.width:g}", "--thickness", f"{a.thickness:g}", "--radius",
                        f"{a.radius:g}", "-o", str(data)], check=True)
    df = formats.read_data(data)
    sdata, scoeffs, sinfo = stock_files(df, wd, a.model)
    print(f"{len(df.ids)} cells, {len(df.bonds)} bonds; stock: {len(sinfo['classes'])} "
          f"orientation classes (w = {', '.join('%.4f' % c['w'] for c in sinfo['classes'])})",
          flush=True)
    load0 = os.getloadavg()[0]

    def main_job(tag: str, extra: dict) -> tuple[dict, dict]:
        out = wd / tag / "stretch"
        values = dict(data=data, out=out, dlambda=a.dlambda, final_dump="no", model=a.model,
                      **extra)
        for kv in a.main_var:
            name, _, value = kv.partition("=")
            values[name] = value
        cmd = lmp + ["-in", str(inputs_dir() / "stretch_circ.in"), "-nocite"]
        for k, v in values.items():
            cmd += ["-var", k, str(v)]
        (wd / tag).mkdir(exist_ok=True)
        t = run_timed(cmd, wd / tag, tag)
        return t, curve(out.with_suffix(".dat"), out.with_suffix(".log"))

    def stock_job(tag: str, lam_max: float, ftol: float) -> tuple[dict, dict]:
        out = wd / tag / "stretch"
        (wd / tag).mkdir(exist_ok=True)
        cmd = lmp + ["-in", str(STOCK_DECK), "-nocite", "-var", "data", str(sdata),
                     "-var", "coeffs", str(scoeffs), "-var", "out", str(out),
                     "-var", "dlambda", f"{a.dlambda!r}", "-var", "lambda_max", f"{lam_max!r}",
                     "-var", "ftol", f"{ftol!r}", "-log", "none"]
        t = run_timed(cmd, wd / tag, tag)
        return t, curve(out.with_suffix(".dat"), out.with_suffix(".log"))

    t_main, c_main = main_job("main", {})
    lam_last = float(c_main["lam"][-1])
    lam_max = 1.0 + round((lam_last - 1.0) / a.dlambda) * a.dlambda
    t_stock, c_stock = stock_job("stock", lam_max, a.stock_ftol)
    load1 = os.getloadavg()[0]
    t_ref, c_ref = main_job("reference", dict(ftol=a.ref_ftol, lambda_max=lam_max,
                                              zstop=1.0))
    c_sref = None
    if a.stock_ref_ftol is not None:
        _, c_sref = stock_job("stock_reference", lam_max, a.stock_ref_ftol)

    res = dict(
        sample=dict(length=a.length, width=a.width, thickness=a.thickness, radius=a.radius,
                    cells=len(df.ids), bonds=len(df.bonds)),
        dlambda=a.dlambda, nprocs=a.nprocs, lam_max=lam_max, main_status=c_main["status"],
        stock=dict(ftol_2norm_nN=a.stock_ftol, **sinfo), ref_ftol_nN=a.ref_ftol,
        stock_ref_ftol_nN=a.stock_ref_ftol, main_vars=a.main_var,
        runs=dict(main=t_main, stock=t_stock, reference=t_ref),
        load_average=[load0, load1],
        curves={k: {kk: np.asarray(vv).tolist() for kk, vv in c.items() if kk != "status"}
                for k, c in dict(main=c_main, stock=c_stock, reference=c_ref,
                                 stock_reference=c_sref).items() if c is not None})
    res = report(res)
    a.out.parent.mkdir(parents=True, exist_ok=True)
    a.out.write_text(json.dumps(res, indent=1))
    print(f"wrote {a.out}")
    return 0


def report(res: dict) -> dict:
    """Ratios and errors from the runs and curves of `res` (what main() measured, or a
    --report file); print them and return `res` with them added."""
    cv = {k: {kk: np.asarray(vv) for kk, vv in c.items()} for k, c in res["curves"].items()}
    c_main, c_stock, c_ref = cv["main"], cv["stock"], cv["reference"]
    c_sref = cv.get("stock_reference")
    t_main, t_stock = res["runs"]["main"], res["runs"]["stock"]
    lam_max = res["lam_max"]
    # whole runs (relaxation included) and the stretch alone (from the relaxed, gripped sample
    # at k = 0: both runs then start from an equilibrium of their model)
    rows = {}
    for name, lam, start in (("1.2", 1.2, False), ("last", lam_max, False),
                             ("stretch 1.2", 1.2, True), ("stretch last", lam_max, True)):
        im, is_ = at_stretch(c_main, lam), at_stretch(c_stock, lam)
        if im is None or is_ is None:
            rows[name] = None
            continue

        def since(c: dict, key: str, i: int) -> float:
            return float(c[key][i] - (c[key][0] if start else 0.0))

        wm, ws = since(c_main, "wall", im), since(c_stock, "wall", is_)
        em, es = since(c_main, "evals", im), since(c_stock, "evals", is_)
        if "cpu" in c_main and "cpu" in c_stock:
            cm, cs = since(c_main, "cpu", im), since(c_stock, "cpu", is_)
        else:
            cm = cs = float("nan")
        rows[name] = dict(lam=lam, from_k0=start, wall_main_s=wm, wall_stock_s=ws,
                          wall_ratio=ws / wm, cpu_main_s=cm, cpu_stock_s=cs, cpu_ratio=cs / cm,
                          evals_main=int(em), evals_stock=int(es),
                          evals_ratio=es / em, wall_per_eval_main_ms=1e3 * wm / em,
                          wall_per_eval_stock_ms=1e3 * ws / es)
    errors = {}
    for lam in (1.1, 1.2, lam_max):
        e = dict(main=force_error(c_main, c_ref, lam), stock=force_error(c_stock, c_ref, lam))
        if c_sref is not None:
            e["stock_vs_stock_reference"] = force_error(c_stock, c_sref, lam)
            e["stock_reference"] = force_error(c_sref, c_ref, lam)
        errors[f"{lam:.4g}"] = e
    res.update(to=rows, force_errors=errors, cpu_ratio=t_stock["cpu_s"] / t_main["cpu_s"])

    smp = res["sample"]
    print()
    print(f"sample {smp['length']:g} x {smp['width']:g} x {smp['thickness']:g} um, "
          f"{smp['cells']} cells, circumferential, dlambda {res['dlambda']:g}, "
          f"{res['nprocs']} rank(s); main job to lambda {float(c_main['lam'][-1]):.4f} "
          f"({res['main_status']}), stock to {lam_max:.4f}")
    print("wall times since the deck started (relaxation included), or since the relaxed "
          "sample at k = 0 ('stretch'); evaluations likewise")
    print(f"{'':<28} {'main':>10} {'stock':>10} {'stock/main':>11}")
    for name, r in rows.items():
        if r is None:
            print(f"to {name}: not reached by both")
            continue
        to = ("stretch " if r["from_k0"] else "") + "to %.2f" % r["lam"]
        print(f"{'wall ' + to:<28} {r['wall_main_s']:9.1f}s {r['wall_stock_s']:9.1f}s "
              f"{r['wall_ratio']:10.2f}x")
        print(f"{'CPU (minimize) ' + to:<28} {r['cpu_main_s']:9.1f}s {r['cpu_stock_s']:9.1f}s "
              f"{r['cpu_ratio']:10.2f}x")
        print(f"{'evals ' + to:<28} {r['evals_main']:10d} {r['evals_stock']:10d} "
              f"{r['evals_ratio']:10.2f}x")
        print(f"{'wall per eval ' + to:<28} {r['wall_per_eval_main_ms']:8.1f}ms "
              f"{r['wall_per_eval_stock_ms']:8.1f}ms "
              f"{r['wall_per_eval_stock_ms'] / r['wall_per_eval_main_ms']:10.2f}x")
    print(f"{'CPU, whole run':<28} {t_main['cpu_s']:9.1f}s {t_stock['cpu_s']:9.1f}s "
          f"{res['cpu_ratio']:10.2f}x")
    print(f"grip force error against the reference (main job, ftol {res['ref_ftol_nN']:g} nN):")
    for lam, e in errors.items():
        extra = ""
        if "stock_reference" in e:
            extra = (f"; stock vs its own reference (ftol {res['stock_ref_ftol_nN']:g}) "
                     f"{e['stock_vs_stock_reference']:+.2e}, stock model "
                     f"{e['stock_reference']:+.2e}")
        print(f"  lambda {lam}: main {e['main']:+.2e}, stock {e['stock']:+.2e}{extra}")
    l0, l1 = res["load_average"]
    print(f"load average {l0:.1f} / {l1:.1f} on {os.cpu_count()} cores"
          + (" (other jobs ran: wall times are inflated)" if max(l0, l1) > 1.5 else ""))
    return res


if __name__ == "__main__":
    sys.exit(main())
