"""Cost of the tunica pair + bond styles per force evaluation, against the cheapest stock
pair + bond physics on the same topology and against what a user would write with Lepton.

One LAMMPS run (``lmp``, or ``mpiexec -n N lmp``) on an HCP strip of about ``--cells`` cells
(R = 36 um, 5 layers, every touching pair bonded), uniformly compressed by ``--compress`` and
randomly displaced by up to ``--amplitude`` um per coordinate so that about half the
neighbour-list pairs overlap. The atoms never move (no integrator fix), so after the setup of
each ``run`` there are no neighbour-list rebuilds and every step is one force evaluation on
exactly the same configuration, topology and neighbour list (``neighbor 10.0 bin``,
``neigh_modify every 1 delay 0 check yes``, ``special_bonds lj/coul 1 1 1``, cut-off 2R).

Set-ups (each ``run --steps`` is timed ``--repeats`` times, interleaved, best kept):

- plugin: ``pair_style tunica neohookean`` + ``bond_style tunica/wlc``, anisotropic
  (reference orientations from fix Reference), energy at the last step only (thermo N);
  also with the energy every step as ``minimize`` asks for it (the set-ups "..., energy every
  step" run ``minimize 0 0 N`` with FIRE and a time step of 1e-6 us: one evaluation per
  iteration, energy at each, virial at the first and last only, cells moving by far less than
  the skin), with the energy + virial every step (thermo 1 with press), isotropic, and
  isotropic Taylor;
- floor: ``pair_style soft`` (cut-off 2R) + ``bond_style harmonic``; and floor':
  ``pair_style harmonic/cut`` + ``bond_style harmonic`` (soft calls sin() per pair, so
  harmonic/cut is the cheaper stock repulsion);
- lepton: ``pair_style lepton/sphere`` with the Taylor neo-Hookean Hertz expression +
  ``bond_style lepton`` with the wormlike chain (isotropic: Lepton has no reference frame).

The Pair and Bond times come from the MPI task timing breakdown of the log (``timer full``;
the timed steps only, setup excluded). By default the CPU time of each section (wall time x
its %CPU) is used, which leaves out the time the process waited for a core taken by other
jobs; ``--clock wall`` uses the elapsed time. The potential energies of the lepton set-up and
the isotropic Taylor plugin set-up are compared as a check that both compute the same physics.

Usage::

    python analysis/bench_styles.py [--cells 50000] [--steps 50] [--out results/bench_styles.json]
        [--repeats 3] [--nprocs 1] [--clock cpu|wall]
"""

from __future__ import annotations

import argparse
import datetime as _dt
import json
import math
import os
import platform
import re
import shutil
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass
from pathlib import Path
from types import SimpleNamespace

import numpy as np

import tunica
from tunica import formats, inputs_dir, lattice, models, runner, stock

R = 36.0  # cell radius [um]
THICKNESS = 320.0  # wall thickness [um] (5 HCP layers)
ASPECT = 7210.0 / 2810.0  # length / width of the default strip
SKIN = 10.0  # neighbour skin [um]

# the physics: Table 3 of the decks' model file (units micro)
T3 = models.parameters("table3_wmlc_neohookean")
C_C, C_X = T3["C_c"], T3["C_x"]  # neo-Hookean C [kPa], circumferential / axial
KBT_C, KBT_X = T3["kBT_c"], T3["kBT_x"]  # wormlike-chain kBT [nN um]
LMAX_C, LMAX_X = T3["lmax_c"], T3["lmax_x"]  # lmax / (Ri + Rj)
SOFT_A = 10.0  # pair soft prefactor [nN um] (any value: only the cost matters)
HARMONIC_K = 100.0  # bond harmonic K [nN / um] (ditto)


# --------------------------------------------------------------------------------------------
# set-ups
# --------------------------------------------------------------------------------------------
@dataclass
class Setup:
    key: str
    label: str
    commands: list[str]
    energy_every_step: bool = False
    virial_every_step: bool = False


def plugin(key: str, label: str, model: str = "neohookean", aniso: bool = True,
           energy: bool = False, virial: bool = False) -> Setup:
    pc, px = (C_C, C_X) if aniso else (C_C, C_C)
    kc, kx = (KBT_C, KBT_X) if aniso else (KBT_C, KBT_C)
    lc, lx = (LMAX_C, LMAX_X) if aniso else (LMAX_C, LMAX_C)
    return Setup(key, label, [f"pair_style tunica {model}", f"pair_coeff * * {pc} {px}",
                              "bond_style tunica/wlc", f"bond_coeff 1 {kc} {kx} {lc} {lx}"],
                 energy, virial)


def setups() -> list[Setup]:
    d = 2.0 * R
    soft = [f"pair_style soft {d}", f"pair_coeff * * {SOFT_A}"]
    harmonic = ["bond_style harmonic", f"bond_coeff 1 {HARMONIC_K} {d}"]
    return [
        plugin("plugin", "plugin aniso (neohookean + tunica/wlc)"),
        plugin("plugin_E", "plugin aniso, energy every step", energy=True),
        plugin("plugin_EV", "plugin aniso, energy+virial every step", energy=True,
               virial=True),
        plugin("plugin_iso", "plugin iso", aniso=False),
        plugin("plugin_iso_E", "plugin iso, energy every step", aniso=False, energy=True),
        plugin("plugin_iso_taylor", "plugin iso neohookean/taylor", "neohookean/taylor",
               aniso=False),
        plugin("plugin_iso_taylor_E", "plugin iso neohookean/taylor, energy every step",
               "neohookean/taylor", aniso=False, energy=True),
        Setup("floor", "floor: soft + harmonic", soft + harmonic),
        Setup("floor_E", "floor, energy every step", soft + harmonic, True),
        # pair soft calls sin() per contact; harmonic/cut is a plain polynomial repulsion
        Setup("floor_hc", "floor': harmonic/cut + harmonic",
              ["pair_style harmonic/cut", f"pair_coeff * * {HARMONIC_K} {d}"] + harmonic),
        Setup("lepton", "lepton/sphere Taylor + lepton wlc (iso)",
              [f"pair_style lepton/sphere {d}",
               f'pair_coeff * * "{stock.neohookean_taylor_energy(C_C)}"',
               "bond_style lepton",
               f'bond_coeff 1 {d} "{stock.wlc_bond_energy(KBT_C, LMAX_C * d, d)}"']),
    ]


SETUPS = {s.key: s for s in setups()}


# --------------------------------------------------------------------------------------------
# lattice and deck
# --------------------------------------------------------------------------------------------
def make_strip(cells: int) -> lattice.Lattice:
    """HCP strip with about `cells` cells: 320 um thick, aspect ratio of the default strip."""
    d = 2.0 * R
    n_layers = lattice.fit_count(THICKNESS, lattice.layer_spacing(R), d)
    area = cells / n_layers * (math.sqrt(3.0) / 2.0) * d * d  # in-layer area per cell
    width = math.sqrt(area / ASPECT)
    lat = lattice.hcp_strip(length=ASPECT * width, width=width, thickness=THICKNESS, radius=R,
                            pad=0.0)
    s = math.sqrt(cells / lat.n_atoms)  # one correction for the free-surface losses
    return lattice.hcp_strip(length=ASPECT * width * s, width=width * s, thickness=THICKNESS,
                             radius=R, pad=0.0)


def dump_step(dump: Path) -> int:
    """The timestep of the first frame of a LAMMPS text dump."""
    with open(dump) as f:
        if f.readline().strip() != "ITEM: TIMESTEP":
            raise ValueError(f"{dump}: not a LAMMPS text dump")
        return int(f.readline())


def deck(data: Path, runs: list[tuple[Setup, int]], steps: int, compress: float,
         amplitude: float, seed: int, dump: Path | None = None) -> str:
    """LAMMPS input: read the strip, perturb it (or take the positions of `dump`), count
    contacts, then the timed runs."""
    if dump is None:
        place = [
            # uniform compression about the origin (the strip is centred there), then noise
            f"variable sx atom x*{compress}",
            f"variable sy atom y*{compress}",
            f"variable sz atom z*{compress}",
            "set group all x v_sx y v_sy z v_sz",
            f"displace_atoms all random {amplitude} {amplitude} {amplitude} {seed} units box"]
    else:
        # a configuration of a stretch run (its -var dump yes files): positions and box
        place = [f'read_dump "{dump}" {dump_step(dump)} x y z box yes']
    lines = [
        f'include "{inputs_dir() / "system" / "cells.in"}"',
        "boundary f f f",
        f'read_data "{data}" fix {lattice.REFERENCE_FIX} NULL Reference',
        # per-section CPU time (%CPU column) as well as wall time
        "timer full",
        f"neighbor {SKIN} bin",
        "neigh_modify every 1 delay 0 check yes",
        *place,
        # contacts (overlapping pairs) of this configuration
        *SETUPS["plugin"].commands,
        "compute contacts all pair tunica",
        "thermo_style custom step pe c_contacts[1]",
        "run 0",
        'print "BENCH-CONTACTS $(c_contacts[1]:%.0f)"',
        "uncompute contacts",
        # warm-up (not recorded)
        *SETUPS["floor"].commands,
        "thermo_style custom step pe",
        f"thermo {steps}",
        f"run {steps}",
        'print "BENCH-WARMUP"',
    ]
    for s, rep in runs:
        lines += s.commands
        energy_only = s.energy_every_step and not s.virial_every_step
        lines.append("thermo_style custom step pe press" if s.virial_every_step
                     else "thermo_style custom step pe")
        lines.append(f"thermo {1 if s.virial_every_step else steps}")
        if energy_only:
            # the force evaluation as minimize calls it: the energy at every evaluation, the
            # virial at the first and last only (a run with the energy every step gets the
            # virial too). FIRE: one evaluation per iteration, never stops on etol = ftol = 0;
            # with its time step of 1e-6 us the cells move by far less than the skin
            lines += ["min_style fire", "timestep 1e-6", f"minimize 0 0 {steps} {10 * steps}"]
        else:
            lines.append(f"run {steps}")
        lines.append(f'print "BENCH-END {s.key} {rep} $(pe:%.17g)"')
    return "\n".join(lines) + "\n"


# --------------------------------------------------------------------------------------------
# log parsing
# --------------------------------------------------------------------------------------------
SECTION = re.compile(r"^(Pair|Bond|Neigh|Comm|Output|Modify|Other)\s*\|(.*)$")


def _num(s: str) -> float | None:
    s = s.strip()
    return float(s) if s else None


def parse_log(text: str) -> tuple[dict, list[dict]]:
    """Contacts and, per timed block, the timing breakdown, neighbour count and energy."""
    info: dict = {}
    blocks: list[dict] = []
    cur: dict = {}
    for line in text.splitlines():
        if line.startswith("LAMMPS (") and "lammps_version" not in info:
            info["lammps_version"] = line.strip()
        elif line.startswith("BENCH-CONTACTS"):
            info["contacts"] = int(float(line.split()[1]))
            info["neighbors"] = cur.get("neighbors")
            cur = {}
        elif line.startswith("BENCH-WARMUP"):
            cur = {}
        elif line.startswith("BENCH-END"):
            _, key, rep, pe = line.split()
            cur.update(key=key, rep=int(rep), pe=float(pe))
            for need in ("Pair", "Bond", "loop", "neighbors", "builds"):
                if need not in cur:
                    raise RuntimeError(f"log block {key} {rep}: no {need} in the run summary")
            blocks.append(cur)
            cur = {}
        elif m := re.match(r"^Loop time of (\S+) on (\d+) procs for (\d+) steps", line):
            cur.update(loop=float(m[1]), procs=int(m[2]), steps=int(m[3]))
        elif m := SECTION.match(line):
            # min | avg | max | %varavg [| %CPU] | %total (%CPU with timer full)
            f = [_num(v) for v in m[2].split("|")]
            cur[m[1]] = dict(min=f[0], avg=f[1], max=f[2], cpu=f[4] if len(f) == 6 else None)
        elif m := re.match(r"^Total # of neighbors = (\d+)", line):
            cur["neighbors"] = int(m[1])
        elif m := re.match(r"^Neighbor list builds = (\d+)", line):
            cur["builds"] = int(m[1])
    return info, blocks


# --------------------------------------------------------------------------------------------
# running
# --------------------------------------------------------------------------------------------
def run_lammps(cmd: list[str], deck_path: Path, log_path: Path, total: int) -> None:
    """Run the deck, echoing a progress line per finished timed block."""
    proc = subprocess.Popen(cmd + ["-in", str(deck_path), "-log", str(log_path), "-nocite"],
                            stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                            cwd=deck_path.parent, env=runner.lmp_environment())
    tail: list[str] = []
    done, t0 = 0, time.time()
    assert proc.stdout is not None
    for line in proc.stdout:
        tail = (tail + [line])[-40:]
        if line.startswith("BENCH-CONTACTS"):
            print(f"  configuration ready ({time.time() - t0:.0f} s): {line.split()[1]} "
                  f"overlapping pairs", flush=True)
        elif line.startswith("BENCH-WARMUP"):
            print(f"  warm-up done ({time.time() - t0:.0f} s)", flush=True)
        elif line.startswith("BENCH-END"):
            done += 1
            _, key, rep, _ = line.split()
            print(f"  [{done:2d}/{total}] {key} (repeat {rep}) ({time.time() - t0:.0f} s)",
                  flush=True)
    if proc.wait() != 0:
        sys.exit(f"LAMMPS failed (exit {proc.returncode}):\n{''.join(tail)}")


# --------------------------------------------------------------------------------------------
# analysis and report
# --------------------------------------------------------------------------------------------
def section_time(block: dict, name: str, which: str, clock: str) -> float:
    """Time of one section of a timed block [s]: wall, or CPU = wall x %CPU."""
    sec = block[name]
    t = sec[which]
    if clock == "cpu" and sec["cpu"] is not None:
        t *= sec["cpu"] / 100.0
    return t


def summarise(blocks: list[dict], sets: list[Setup], n_bonds: int, contacts: int,
              nprocs: int, clock: str) -> dict:
    """Best (minimum over repeats) Pair and Bond time per evaluation of every set-up.

    Times of the slowest rank (max) per evaluation; the costs per pair-list entry, overlapping
    pair and bond use the core time (avg x ranks). `clock` "cpu" counts only the time the
    process was running (robust against other jobs on the cores), "wall" the elapsed time.
    """
    out = {}
    for s in sets:
        mine = [b for b in blocks if b["key"] == s.key]
        steps = mine[0]["steps"]

        def per_eval(name: str, which: str, clk: str) -> list[float]:
            return [section_time(b, name, which, clk) / steps for b in mine]

        pair, bond = per_eval("Pair", "max", clock), per_eval("Bond", "max", clock)
        both = [p + q for p, q in zip(pair, bond)]
        wall = [p + q for p, q in zip(per_eval("Pair", "max", "wall"),
                                      per_eval("Bond", "max", "wall"))]
        pair_core = min(per_eval("Pair", "avg", clock)) * nprocs
        bond_core = min(per_eval("Bond", "avg", clock)) * nprocs
        neigh = mine[0]["neighbors"]
        out[s.key] = dict(
            label=s.label, commands=s.commands,
            energy_every_step=s.energy_every_step, virial_every_step=s.virial_every_step,
            pair_s_per_eval=min(pair), bond_s_per_eval=min(bond),
            pair_bond_s_per_eval=min(both), pair_bond_wall_s_per_eval=min(wall),
            pair_s_per_eval_all=pair, bond_s_per_eval_all=bond, pair_bond_wall_s_per_eval_all=wall,
            pair_cpu_percent_all=[b["Pair"]["cpu"] for b in mine],
            bond_cpu_percent_all=[b["Bond"]["cpu"] for b in mine],
            ns_per_pair_entry=1e9 * pair_core / neigh,
            ns_per_contact=1e9 * pair_core / contacts,
            ns_per_bond=1e9 * bond_core / n_bonds,
            loop_s_all=[b["loop"] for b in mine], neighbors=neigh,
            neighbor_builds=[b["builds"] for b in mine],
            pe=mine[0]["pe"], pe_all=[b["pe"] for b in mine])
    return out


def ratios(res: dict) -> dict:
    def r(a: str, b: str) -> dict:
        return {k: res[a][f"{k}_s_per_eval"] / res[b][f"{k}_s_per_eval"]
                for k in ("pair", "bond", "pair_bond")}
    return {
        "plugin/floor": r("plugin", "floor"),
        "plugin_E/floor_E (energy every step, as minimize)": r("plugin_E", "floor_E"),
        "plugin_E/floor (energy every step vs floor without)": r("plugin_E", "floor"),
        "plugin_iso/floor": r("plugin_iso", "floor"),
        "plugin/floor' (harmonic/cut)": r("plugin", "floor_hc"),
        "plugin_iso/floor' (harmonic/cut)": r("plugin_iso", "floor_hc"),
        "lepton/plugin": r("lepton", "plugin"),
        "lepton/plugin_iso_taylor": r("lepton", "plugin_iso_taylor"),
        "plugin_E/plugin (energy every step)": r("plugin_E", "plugin"),
        "plugin_EV/plugin (energy + virial every step)": r("plugin_EV", "plugin"),
        "plugin_iso_E/plugin_iso (energy every step, isotropic)": r("plugin_iso_E", "plugin_iso"),
        "plugin_iso_taylor_E/plugin_iso_taylor (energy every step)":
            r("plugin_iso_taylor_E", "plugin_iso_taylor"),
        "floor_E/floor (energy every step)": r("floor_E", "floor"),
        "plugin/plugin_iso (anisotropy)": r("plugin", "plugin_iso"),
        "plugin_iso/plugin_iso_taylor (exact vs Taylor neo-Hookean)":
            r("plugin_iso", "plugin_iso_taylor"),
    }


def table(res: dict, rat: dict) -> str:
    floor = res["floor"]["pair_bond_s_per_eval"]
    head = (f"{'set-up':<46} {'Pair':>8} {'Bond':>8} {'P+B':>8} {'ns/pair':>8} "
            f"{'ns/cont':>8} {'ns/bond':>8} {'P+B/floor':>9} {'wall P+B':>9}")
    units = (f"{'':<46} {'ms/eval':>8} {'ms/eval':>8} {'ms/eval':>8} {'entry':>8} {'':>8} "
             f"{'':>8} {'':>9} {'ms/eval':>9}")
    rows = [head, units, "-" * len(head)]
    for v in res.values():
        rows.append(f"{v['label']:<46} {1e3 * v['pair_s_per_eval']:8.3f} "
                    f"{1e3 * v['bond_s_per_eval']:8.3f} {1e3 * v['pair_bond_s_per_eval']:8.3f} "
                    f"{v['ns_per_pair_entry']:8.2f} {v['ns_per_contact']:8.2f} "
                    f"{v['ns_per_bond']:8.2f} {v['pair_bond_s_per_eval'] / floor:9.2f} "
                    f"{1e3 * v['pair_bond_wall_s_per_eval']:9.3f}")
    rows += ["", f"{'ratio':<62} {'Pair':>7} {'Bond':>7} {'P+B':>7}", "-" * 86]
    for name, v in rat.items():
        rows.append(f"{name:<62} {v['pair']:7.2f} {v['bond']:7.2f} {v['pair_bond']:7.2f}")
    return "\n".join(rows)


def environment(nprocs: int) -> dict:
    env = dict(python=platform.python_version(), machine=platform.machine(),
               cpus=os.cpu_count(), nprocs=nprocs, tunica=tunica.__version__,
               plugin=str(tunica.plugin_path()),
               date=_dt.datetime.now().isoformat(timespec="seconds"))
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                env["cpu"] = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    try:
        env["plugin_mtime"] = _dt.datetime.fromtimestamp(
            tunica.plugin_path().stat().st_mtime).isoformat(timespec="seconds")
        root = Path(__file__).resolve().parents[1]
        env["git_head"] = subprocess.run(["git", "rev-parse", "HEAD"], cwd=root, text=True,
                                         capture_output=True).stdout.strip()
    except OSError:
        pass
    return env


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--cells", type=int, default=50000, help="about this many cells (50000)")
    p.add_argument("--steps", type=int, default=50, help="force evaluations per timed run (50)")
    p.add_argument("--repeats", type=int, default=3, help="timed runs per set-up, best kept (3)")
    p.add_argument("--nprocs", type=int, default=1, help="MPI ranks (1; >1 runs mpiexec -n N lmp)")
    p.add_argument("--compress", type=float, default=0.998,
                   help="uniform compression factor of the positions (0.998)")
    p.add_argument("--amplitude", type=float, default=3.0,
                   help="random displacement per coordinate, um (3.0)")
    p.add_argument("--seed", type=int, default=4321, help="seed of displace_atoms random")
    p.add_argument("--data", type=Path, default=None,
                   help="a data file with its Reference section (a stretch run's sample) instead "
                        "of the generated strip; with --dump, the positions of a stretch run")
    p.add_argument("--dump", type=Path, default=None,
                   help="positions from this dump of a stretch run (-var dump yes) on --data, "
                        "instead of --compress and --amplitude: the kernel on the stretched, "
                        "relaxed configuration of the main job")
    p.add_argument("--clock", choices=("cpu", "wall"), default="cpu",
                   help="CPU time of each section (wall x %%CPU of 'timer full': robust against "
                        "other jobs on the cores; default) or elapsed wall time")
    p.add_argument("--out", type=Path, default=Path("results/bench_styles.json"))
    p.add_argument("--keep", action="store_true", help="keep the temporary deck, data and log")
    a = p.parse_args(argv)
    if a.cells < 100 or a.steps < 2 or a.repeats < 1 or a.nprocs < 1:
        p.error("need --cells >= 100, --steps >= 2, --repeats >= 1, --nprocs >= 1")

    load_before = os.getloadavg()[0]
    sets = setups()
    runs = [(s, rep) for rep in range(1, a.repeats + 1) for s in sets]  # interleaved
    t0 = time.time()
    if a.dump is not None and a.data is None:
        p.error("--dump needs the --data file of the run that wrote it")
    if a.data is not None:
        df = formats.read_data(a.data)
        layers = len(np.unique(df.layer)) if df.layer is not None else 0
        lat = SimpleNamespace(n_atoms=len(df.radius), n_bonds=len(df.bonds), n_layers=layers)
        print(f"  {a.data}: {lat.n_atoms} cells, {lat.n_bonds} bonds"
              + (f", positions of {a.dump}" if a.dump else ""), flush=True)
    else:
        print(f"building an HCP strip of about {a.cells} cells (R = {R} um) ...", flush=True)
        lat = make_strip(a.cells)
        print(f"  {lattice.summary(lat)}", flush=True)
    tmp = Path(tempfile.mkdtemp(prefix="bench_styles_"))
    try:
        data, deck_path, log = tmp / "strip.data", tmp / "bench.in", tmp / "bench.log"
        if a.data is not None:
            data = a.data.resolve()
        else:
            formats.write_data(lat, data)
        dump = a.dump.resolve() if a.dump is not None else None
        deck_path.write_text(deck(data, runs, a.steps, a.compress, a.amplitude, a.seed, dump))
        cmd = runner.lmp_command(a.nprocs)
        print(f"running {len(sets)} set-ups x {a.repeats} repeats x {a.steps} evaluations "
              f"({' '.join(Path(c).name for c in cmd)}; log {log}) ...", flush=True)
        run_lammps(cmd, deck_path, log, len(runs))
        info, blocks = parse_log(log.read_text())
    finally:
        if a.keep:
            print(f"kept {tmp}")
        else:
            shutil.rmtree(tmp, ignore_errors=True)

    load_after = os.getloadavg()[0]
    neigh = {b["neighbors"] for b in blocks}
    if len(neigh) != 1 or info.get("neighbors") not in neigh:
        raise RuntimeError(f"the set-ups do not share one neighbour list: {neigh}")
    if any(b["builds"] for b in blocks):
        print("WARNING: neighbour lists were rebuilt during a timed run", flush=True)
    n_pairs = neigh.pop()
    res = summarise(blocks, sets, lat.n_bonds, info["contacts"], a.nprocs, a.clock)
    rat = ratios(res)
    # the lepton set-up must compute the same physics as the isotropic Taylor plugin
    pe_l, pe_t = res["lepton"]["pe"], res["plugin_iso_taylor"]["pe"]
    pe_rel = abs(pe_l - pe_t) / abs(pe_t)

    print()
    print(f"{lat.n_atoms} cells, {lat.n_bonds} bonds, {n_pairs} pair-list entries (half list, "
          f"cut-off {2 * R:g} + skin {SKIN:g} um), {info['contacts']} overlapping "
          f"({info['contacts'] / n_pairs:.0%}); {a.nprocs} MPI rank(s); best of {a.repeats} "
          f"runs of {a.steps} evaluations; {info.get('lammps_version', '')}")
    print(f"Pair/Bond: slowest rank's {a.clock.upper()} time per evaluation (wall P+B: elapsed); "
          f"ns per pair-list entry, per overlapping pair and per bond: core time\n")
    print(table(res, rat))
    print(f"\ncheck: potential energy lepton {pe_l:.10g} vs plugin isotropic Taylor "
          f"{pe_t:.10g} (relative difference {pe_rel:.1e})")
    spare = (os.cpu_count() or 1) - a.nprocs
    print(f"machine load average before / after: {load_before:.1f} / {load_after:.1f} on "
          f"{os.cpu_count()} cores")
    if max(load_before, load_after) > spare + 0.5:
        print("WARNING: other processes competed for the cores: wall times are inflated; CPU "
              "times less so (shared caches and memory bandwidth still are)")
    if pe_rel > 1e-8:
        print("WARNING: lepton and plugin energies differ: the set-ups do not compute the same "
              "physics")

    result = dict(
        description="pair + bond time per force evaluation (analysis/bench_styles.py)",
        command=" ".join([Path(sys.executable).name] + sys.argv),
        environment=environment(a.nprocs) | {"lammps": info.get("lammps_version"),
                                             "load_average_before": load_before,
                                             "load_average_after": load_after},
        system=dict(cells=lat.n_atoms, bonds=lat.n_bonds, pair_list_entries=n_pairs,
                    overlapping_pairs=info["contacts"], radius=R, thickness=THICKNESS,
                    n_layers=lat.n_layers, compress=a.compress, amplitude=a.amplitude,
                    seed=a.seed, skin=SKIN, cutoff=2 * R, steps=a.steps, repeats=a.repeats,
                    clock=a.clock),
        setups=res, ratios=rat,
        check=dict(pe_lepton=pe_l, pe_plugin_iso_taylor=pe_t, relative_difference=pe_rel),
        wall_time_s=time.time() - t0)
    a.out.parent.mkdir(parents=True, exist_ok=True)
    a.out.write_text(json.dumps(result, indent=2) + "\n")
    print(f"\nwrote {a.out} ({time.time() - t0:.0f} s in all)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
