"""JKR adhesive contact with hysteresis (pair_style tunica jkr): two-cell approach/retract
traces against the closed forms, and the per-pair contact state across MPI ranks, neighbour
list rebuilds and restarts."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import reference as ref
from support import run_lammps
from tunica import lattice

R = 36.0
E, GAMMA = 170.0, 1.2e3  # Table 1, units micro (kPa, nN/um)
RT = R / 2
DCR = ref.jkr_dcr(R, R, E, GAMMA)
FCR = ref.jkr_fcr(R, R, E, GAMMA)

SETUP = """
units micro
atom_style bpm/sphere
boundary f f f
processors {grid}
atom_modify map array
fix Reference all property/atom d2_xref 3 i_layer ghost yes
region box block -200 200 -200 200 -200 200
create_box 1 box
create_atoms 1 single 0 -100 0 units box
create_atoms 1 single 0 100 0 units box
set group all diameter {diam} density 1.0
pair_style tunica jkr
pair_coeff * * {E} {E} {G} {G}
neighbor {skin} bin
neigh_modify every 1 delay 0 check yes
compute c all pair tunica
"""


def trace_lines(gaps, out, skin_change_at=None):
    """Move cell 2 so the centre distance is 2R - d for each indentation d, recording the
    force on cell 2 along the pair axis, the energy and the contact counters."""
    lines = []
    for k, d in enumerate(gaps):
        if skin_change_at is not None and k == skin_change_at:
            # a huge skin change mid-contact: every list is rebuilt from scratch
            lines += ["neighbor 60.0 bin", "neigh_modify every 1 delay 0 check no"]
        y = float(-100.0 + 2 * R - d)
        lines += [f"set atom 2 y {y!r}", "run 0 post no",
                  f'print "{float(d)!r} $(fy[2]:%.17g) $(pe:%.17g) $(c_c[1]) $(c_c[3])" append {out}']
    return lines


def run_trace(tmp: Path, name: str, gaps, nprocs=1, grid="* * *", skin=5.0,
              skin_change_at=None, pre="", post=""):
    out = tmp / f"{name}.trace"
    deck = SETUP.format(grid=grid, diam=2 * R, E=E, G=GAMMA, skin=skin) + pre + "\n"
    deck += "\n".join(trace_lines(gaps, out, skin_change_at)) + "\n" + post
    run_lammps(tmp, name, deck, nprocs)
    return np.loadtxt(out, ndmin=2)


def loop_gaps():
    approach = np.linspace(-12.0, 4.0, 33)           # from apart into compression
    retract = np.linspace(4.0, 1.3 * DCR, 60)         # back out past d_cr
    again = np.linspace(1.3 * DCR, 1.0, 20)           # and in again
    return np.concatenate([approach, retract, again])


def expected_trace(gaps):
    """The hysteresis loop of MODEL.md: force on cell 2 along +y is F (repulsive > 0)."""
    f, u, contact = [], [], False
    for d in gaps:
        contact = (d >= DCR) if contact else (d >= 0.0)
        if contact:
            fd, ud = ref.jkr(2 * R - d, R, R, E, GAMMA)
            f.append(float(fd))
            u.append(float(ud))
        else:
            f.append(0.0)
            u.append(0.0)
    return np.array(f), np.array(u)


def test_closed_forms():
    assert abs(DCR) == pytest.approx(7.46, abs=0.005)  # MODEL.md, Table 1
    assert FCR == pytest.approx(3 * GAMMA * np.pi * RT)


def test_approach_retract_loop(tmp_path):
    gaps = loop_gaps()
    t = run_trace(tmp_path, "loop", gaps)
    f_exp, u_exp = expected_trace(gaps)
    np.testing.assert_allclose(t[:, 1], f_exp, rtol=1e-10, atol=1e-9 * FCR)
    np.testing.assert_allclose(t[:, 2], u_exp, rtol=1e-10, atol=1e-9 * FCR * abs(DCR))
    # zero force on approach until d = 0
    approach = gaps[:33]
    assert np.all(t[:33][approach < 0, 1] == 0.0)
    # maximal pull F_cr at d = d_cr: the strongest attraction on the retraction branch
    retract = slice(33, 93)
    k = np.argmin(t[retract, 1])
    assert -t[retract, 1][k] <= FCR * (1 + 1e-12)
    assert gaps[retract][k] == pytest.approx(DCR, abs=abs(DCR) * 0.05)
    # separated once, then in contact again
    assert t[-1, 4] == 1 and t[-1, 3] == 1 and t[92, 3] == 0


@pytest.mark.mpi
def test_loop_across_mpi_ranks(tmp_path):
    """The two cells sit on different ranks (processors 1 2 1 splits at y = 0): each rank
    evaluates the pair and keeps its own atom's contact state; the trace is identical."""
    gaps = loop_gaps()
    serial = run_trace(tmp_path, "serial", gaps)
    split = run_trace(tmp_path, "split", gaps, nprocs=2, grid="1 2 1")
    np.testing.assert_allclose(split, serial, rtol=1e-12, atol=1e-9 * FCR)


def test_loop_with_list_rebuilds_and_skin_change(tmp_path):
    gaps = loop_gaps()
    serial = run_trace(tmp_path, "serial", gaps)
    rebuilt = run_trace(tmp_path, "rebuilt", gaps, skin=1.0, skin_change_at=70)
    np.testing.assert_allclose(rebuilt, serial, rtol=1e-12, atol=1e-9 * FCR)


def test_restart_on_the_separation_branch(tmp_path):
    """Stop in the middle of separation (in contact at d < 0), restart, continue: the pair
    still holds on until d_cr, exactly as in the uninterrupted run."""
    gaps = loop_gaps()
    cut = 33 + 40  # on the retraction branch, d < 0, still in contact
    assert DCR < gaps[cut - 1] < 0
    whole = run_trace(tmp_path, "whole", gaps)
    first = run_trace(tmp_path, "first", gaps[:cut], post="write_restart first.restart\n")
    out = tmp_path / "second.trace"
    deck = "read_restart first.restart\nfix Reference all property/atom d2_xref 3 i_layer " \
           "ghost yes\nneighbor 5.0 bin\ncompute c all pair tunica\n"
    deck += "\n".join(trace_lines(gaps[cut:], out)) + "\n"
    run_lammps(tmp_path, "second", deck)
    second = np.loadtxt(out, ndmin=2)
    joined = np.vstack([first, second])
    # the cumulative broken-contact counter restarts at 0 with the new pair style instance
    np.testing.assert_allclose(joined[:, :4], whole[:, :4], rtol=1e-12, atol=1e-9 * FCR)
    assert second[0, 1] < 0  # still attracting right after the restart


@pytest.mark.parametrize("aniso", [False, True])
def test_forces_are_minus_energy_gradient_in_contact(lmp_factory, aniso):
    """Within a branch (every pair stays in contact) the forces are -grad of the energy."""
    lmp = lmp_factory()
    lat = lattice.hcp_strip(400.0, 400.0, 200.0)
    lattice.create_in_lammps(lmp, lat, boundary="f f f")
    lmp.command("pair_style tunica jkr")
    ex, gx = (127.0, 750.0) if not aniso else (60.0, 300.0)
    lmp.command(f"pair_coeff * * 127.0 {ex} 750.0 {gx}")
    lmp.command("bond_style zero")
    lmp.command("bond_coeff *")
    lmp.command("special_bonds lj/coul 1 1 1")
    lmp.command("neighbor 10.0 bin")
    lmp.command("run 0 post no")  # every touching pair starts in contact
    lmp.command("displace_atoms all random 1.0 1.0 1.0 2468 units box")
    lmp.command("fix nd all numdiff 1 1e-4")
    lmp.command("run 0 post no")
    f = np.asarray(lmp.numpy.extract_atom("f"))
    fnum = np.asarray(lmp.numpy.extract_fix("nd", 1, 2))
    np.testing.assert_allclose(fnum, f, rtol=1e-6, atol=1e-6 * np.abs(f).max())


def test_strip_pulled_apart(lmp_factory):
    """A small JKR strip pulled by its ends ruptures: contacts break, no NaN, clean end."""
    lmp = lmp_factory()
    lat = lattice.hcp_strip(500.0, 300.0, 150.0)
    lattice.create_in_lammps(lmp, lat, boundary="f f f")
    xmin, xmax = lat.positions[:, 0].min(), lat.positions[:, 0].max()
    for c in ["special_bonds lj/coul 1 1 1", "bond_style zero", "bond_coeff *",
              "pair_style tunica jkr", "pair_coeff * * 127.0 127.0 750.0 750.0",
              "neighbor 10.0 bin", "compute c all pair tunica",
              f"region left block INF {xmin + 40.0} INF INF INF INF",
              f"region right block {xmax - 40.0} INF INF INF INF INF",
              "group left region left", "group right region right",
              "fix hold left setforce 0 0 0", "fix pull right setforce 0 0 0",
              "thermo_style custom step pe c_c[1] c_c[3]"]:
        lmp.command(c)
    lmp.command("minimize 0 1e-6 1000 10000")
    broken = []
    for step in range(30):
        lmp.command("displace_atoms right move 4.0 0 0 units box")
        lmp.command("minimize 0 1e-6 200 2000")
        assert np.isfinite(lmp.get_thermo("pe"))
        broken.append(lmp.numpy.extract_compute("c", 0, 1)[2])
    assert broken[-1] > broken[0] and broken[-1] > 10
    assert np.all(np.isfinite(np.asarray(lmp.numpy.extract_atom("f"))))


def test_created_atoms_start_without_contacts(lmp_factory, cells):
    """An atom created after the contact state exists (here into the slot of a deleted one)
    inherits nothing: apart from its neighbours it feels no force."""
    lmp = lmp_factory()
    cells(lmp, [[0, 0, 0], [0, 2 * R, 0], [0, 4 * R, 0], [0, 6 * R, 0]], [R] * 4,
          box=([-300] * 3, [300] * 3))
    lmp.command("pair_style tunica jkr")
    lmp.command(f"pair_coeff * * {E} {E} {GAMMA} {GAMMA}")
    lmp.command("compute c all pair tunica")
    lmp.command("run 0 post no")
    assert lmp.numpy.extract_compute("c", 0, 1)[0] == 3
    lmp.command("group first id 1")
    lmp.command("delete_atoms group first")
    # a new cell 5 um away from cell 3 (never in contact)
    lmp.command(f"create_atoms 1 single 0 {4 * R} {2 * R + 5.0} units box")
    lmp.command(f"set atom 5 diameter {2 * R} density 1.0")
    lmp.command("run 0 post no")
    assert lmp.numpy.extract_compute("c", 0, 1)[0] == 2
    ids = np.asarray(lmp.numpy.extract_atom("id"))
    f = np.asarray(lmp.numpy.extract_atom("f"))
    assert np.all(f[ids == 5] == 0.0)


def test_single_follows_the_contact_rule(lmp_factory, cells, tmp_path):
    """pair_write (single) of two separated cells: no force while apart, the JKR force once
    they overlap (a pair not in contact snaps in at d >= 0)."""
    lmp = lmp_factory()
    cells(lmp, [[0, 0, 0], [0, 150.0, 0]], [R, R])
    lmp.command("pair_style tunica jkr")
    lmp.command(f"pair_coeff * * {E} {E} {GAMMA} {GAMMA}")
    lmp.command("run 0 post no")
    table = tmp_path / "jkr.table"
    lmp.command(f"pair_write 1 1 40 r 40.0 79.0 {table} JKR")
    rows = np.loadtxt(table, skiprows=5)
    x, u, f = rows[:, 1], rows[:, 2], rows[:, 3]
    inside = x <= 2 * R
    fref, uref = ref.jkr(x[inside], R, R, E, GAMMA)
    np.testing.assert_allclose(f[inside], fref, rtol=1e-8)  # pair_write writes the force
    assert np.all(f[~inside] == 0.0)
