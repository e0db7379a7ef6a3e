"""Helpers shared by the tests: one place for the things several test modules need.

The decks and include files are those of this checkout (TUNICA_INPUTS, set in conftest.py), and
the paper's parameter sets are read from its model files (tunica.models), the files the decks
use; tests/reference.py keeps an independent transcription of the paper's values, and
test_reference.py checks that the model files hold them.
"""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np
import tunica
from tunica import lattice, laws, models, runner

REPO = Path(__file__).resolve().parents[1]
INPUTS = REPO / "inputs"
os.environ["TUNICA_INPUTS"] = str(INPUTS)

#: Table 3 (calibrated wmlc + neo-Hookean), units micro, from inputs/models/
TABLE3 = models.parameters("table3_wmlc_neohookean")
#: a small strip for the deck tests (600 x 400 x 150 um, 90 cells, 2 layers: well under a
#: second per run)
SMALL = dict(length=600.0, width=400.0, thickness=150.0)


T3 = TABLE3
#: the coefficient lines of Table 3, anisotropic and isotropic (circumferential values)
T3_PAIR_COEFF = f"pair_coeff * * {T3['C_c']!r} {T3['C_x']!r}"
T3_PAIR_COEFF_ISO = f"pair_coeff * * {T3['C_c']!r} {T3['C_c']!r}"
T3_BOND_COEFF = f"bond_coeff 1 {T3['kBT_c']!r} {T3['kBT_x']!r} {T3['lmax_c']!r} {T3['lmax_x']!r}"


def table3_pair(style: str = "neohookean", iso: bool = False, wlc: bool = False) -> list[str]:
    """pair_style / pair_coeff commands of Table 3 (isotropic: the circumferential values);
    `wlc` adds the dynamic wlc attraction with Table 3's bond values."""
    t = TABLE3
    c = (t["C_c"], t["C_c"] if iso else t["C_x"])
    line = f"pair_coeff * * {c[0]!r} {c[1]!r}"
    if wlc:
        line += " " + " ".join(repr(v) for v in _wlc_values(iso))
    return [f"pair_style tunica {style}" + (" wlc yes" if wlc else ""), line]


def _wlc_values(iso: bool) -> tuple[float, float, float, float]:
    t = TABLE3
    if iso:
        return t["kBT_c"], t["kBT_c"], t["lmax_c"], t["lmax_c"]
    return t["kBT_c"], t["kBT_x"], t["lmax_c"], t["lmax_x"]


def table3_bond(iso: bool = False) -> list[str]:
    """bond_style / bond_coeff commands of Table 3."""
    return ["bond_style tunica/wlc",
            "bond_coeff 1 " + " ".join(repr(v) for v in _wlc_values(iso))]


def lmp_command(nprocs: int = 1) -> list[str]:
    """The command line that starts LAMMPS on `nprocs` ranks (tunica.runner.lmp_command)."""
    return runner.lmp_command(nprocs)


def run_lammps(tmp: Path, name: str, text: str, nprocs: int = 1) -> runner.DeckRun:
    """Write the deck `text` to tmp/<name>.in and run it as a subprocess in `tmp`."""
    deck = tmp / f"{name}.in"
    deck.write_text(text)
    return runner.run_deck(deck, nprocs=nprocs, in_process=False, cwd=tmp, timeout=600)


class Laws:
    """The plugin's contact models and wlc law through its C interface (tunica.laws), by model
    name; calling it asserts what tunica.laws.contact raises."""

    models = staticmethod(laws.models)
    wlc = staticmethod(laws.wlc)

    def __call__(self, model, x, ri, rj, *params, cut=1.0, tguard=0.9, was=0):
        return laws.contact(model, x, ri, rj, *params, cut=cut, tguard=tguard, was=was)


# ------------------------------------------------------------------ small systems in LAMMPS
def setup_cells(lmp, positions, radii, bonds=(), reference=None, box=None, boundary="f f f",
                atom_types=None, newton="on"):
    """Create cells (bpm/sphere) at `positions` [um] with `radii` [um] in a running instance.

    `bonds` are (i, j) 0-based pairs of bond type 1; `reference` [um] defaults to `positions`.
    """
    positions = np.asarray(positions, float)
    n = len(positions)
    radii = np.broadcast_to(np.asarray(radii, float), (n,))
    reference = positions if reference is None else np.asarray(reference, float)
    types = np.ones(n, int) if atom_types is None else np.asarray(atom_types, int)
    if box is None:
        lo = positions.min(axis=0) - 4 * radii.max()
        hi = positions.max(axis=0) + 4 * radii.max()
    else:
        lo, hi = np.asarray(box[0], float), np.asarray(box[1], float)
    cmds = [
        "units micro",
        "atom_style bpm/sphere",
        f"boundary {boundary}",
        f"newton {newton}",
        "atom_modify map array",
        "fix Reference all property/atom d2_xref 3 i_layer ghost yes",
        f"region box block {lo[0]} {hi[0]} {lo[1]} {hi[1]} {lo[2]} {hi[2]}",
        f"create_box {types.max()} box bond/types 1 extra/bond/per/atom 16 "
        "extra/special/per/atom 64",
        "special_bonds lj/coul 1 1 1",
        "comm_modify cutoff 400",
    ]
    for c in cmds:
        lmp.command(c)
    for k in range(n):
        x, y, z = positions[k]
        lmp.command(f"create_atoms {types[k]} single {float(x)!r} {float(y)!r} {float(z)!r} units box")
    for k in range(n):
        xr, yr, zr = reference[k]
        lmp.command(f"set atom {k + 1} diameter {float(2 * radii[k])!r} density 1.0 "
                    f"d2_xref[1] {float(xr)!r} d2_xref[2] {float(yr)!r} d2_xref[3] {float(zr)!r}")
    for i, j in bonds:
        lmp.command(f"create_bonds single/bond 1 {i + 1} {j + 1} special no")
    if len(bonds):
        lmp.command("special_bonds lj/coul 1 1 1")


def forces_energy(lmp):
    """Run 0 and return per-atom forces (N,3) ordered by atom ID and the potential energy."""
    lmp.command("run 0 post no")
    ids = np.array(lmp.numpy.extract_atom("id"), copy=True)
    f = np.array(lmp.numpy.extract_atom("f"), copy=True)
    order = np.argsort(ids)
    pe = lmp.get_thermo("pe")
    return f[order], pe


def scan(lmp, distances, e_dir):
    """Place cell 2 at each distance from cell 1 along e_dir; return (F along e_dir on 2, pe)."""
    out = []
    ids = np.asarray(lmp.numpy.extract_atom("id"))
    x1 = np.array(lmp.numpy.extract_atom("x")[np.argsort(ids)][0], copy=True)
    for r in distances:
        x2 = x1 + r * e_dir
        lmp.command(f"set atom 2 x {float(x2[0])!r} y {float(x2[1])!r} z {float(x2[2])!r}")
        lmp.command("run 0 post no")
        ids = np.asarray(lmp.numpy.extract_atom("id"))
        f = np.asarray(lmp.numpy.extract_atom("f"))[np.argsort(ids)]
        out.append((f[1] @ e_dir, lmp.get_thermo("pe"), f[0] + f[1]))
    fr = np.array([o[0] for o in out])
    pe = np.array([o[1] for o in out])
    net = np.array([o[2] for o in out])
    np.testing.assert_allclose(net, 0.0, atol=1e-9 * max(np.abs(fr).max(), 1.0))
    return fr, pe


def perturbed_lattice(lmp, amplitude=3.0, seed=4321, compress=0.93):
    """A small strip, compressed so that most pairs overlap, then randomly perturbed [um]."""
    lat = lattice.hcp_strip(length=400.0, width=400.0, thickness=200.0)
    lattice.create_in_lammps(lmp, lat, boundary="f f f")
    lmp.command("special_bonds lj/coul 1 1 1")
    # scale positions about the origin (the strip is centred there)
    lmp.command(f"variable sx atom x*{compress}")
    lmp.command(f"variable sy atom y*{compress}")
    lmp.command(f"variable sz atom z*{compress}")
    lmp.command("set group all x v_sx y v_sy z v_sz")
    lmp.command(f"displace_atoms all random {amplitude} {amplitude} {amplitude} {seed} units box")
    return lat


# ------------------------------------------------------------------ stretch decks
def run_stretch_deck(tmp: Path, name: str, direction: str = "circumferential", nprocs: int = 1,
                     **variables):
    """Run a stretch deck as a user does, ``[mpiexec -n N] lmp -in DECK -var NAME VALUE ...``
    (cwd = tmp, output tmp/<name>, data files in tmp/data), and load its result."""
    import shutil
    import subprocess

    from tunica import decks
    from tunica.scenes import stretch

    deck = stretch.deck(direction, INPUTS)
    values = {"out": str(tmp / name), "datadir": str(tmp / "data"), **variables}
    values = decks.check_variables(stretch.variables(direction, variables.get("model"), INPUTS),
                                   values)
    lmp = shutil.which("lmp")
    assert lmp, "lmp (from the lammps wheel) must be on PATH"
    cmd = (["mpiexec", "-n", str(nprocs)] if nprocs > 1 else []) + [lmp, "-in", str(deck),
                                                                    "-log", "none", "-nocite"]
    for k, v in values.items():
        cmd += ["-var", k, v]
    proc = subprocess.run(cmd, capture_output=True, text=True, cwd=tmp, timeout=600)
    assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-3000:]
    return stretch.load(tmp / name)


def run_stretch_python(tmp: Path, name: str, direction: str = "circumferential", **variables):
    """The same through tunica.scenes.stretch.run (in this process)."""
    from tunica.scenes import stretch

    return stretch.run(direction, progress=False, out=str(tmp / name),
                       datadir=str(tmp / "data"), **variables)
