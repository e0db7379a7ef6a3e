"""Over-damped dynamics (inputs/protocols/dynamics, compute tunica/stiffness, tunica.dynamics) on
the small strip (600 x 400 x 150 um, 90 cells, 337 bonds): seconds per test.

* compute tunica/stiffness = the numpy Gershgorin sum of tunica.dynamics over the force laws of
  tunica.laws (per atom, 1e-8), >= the largest eigenvalue of a finite-difference Hessian of the
  forces, serial = mpiexec -n 2;
* the time-step limit is real: from an equilibrium, a run at 0.95 x the exact limit (from the
  largest Hessian eigenvalue) is stable and one at 1.05 x diverges, for both integrators; the
  printed (Gershgorin) bound is below the exact limit, and a given dt above it is refused
  (ERROR naming dt and the bound) or warned about;
* the end state of a relaxation by dynamics is the minimize equilibrium (positions, stress,
  grip force), and it does not depend on the damping b (the time unit).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import tunica
from support import INPUTS, SMALL, TABLE3, run_lammps
from tunica import dynamics, formats, runner

QUIET = ["-log", "none", "-screen", "none", "-nocite"]
SCENE = Path(__file__).parent / "scenes" / "relax_dynamics.in"
#: random displacement of the cells [um] for the configurations away from equilibrium
PERTURB = 3.0


def strip_deck(datadir: Path, perturb: float = 0.0) -> str:
    """Commands that build the small strip with the default model (Table 3, wmlc +
    neo-Hookean) through the decks' own include files; `perturb` > 0 moves every cell by a
    uniform random vector of that amplitude [um] (same on any number of ranks)."""
    size = "\n".join(f"variable {k} index {v:g}" for k, v in SMALL.items())
    move = (f"displace_atoms all random {perturb} {perturb} {perturb} 8765 units box"
            if perturb else "")
    return f"""
variable inputs  index {INPUTS}
variable datadir index {datadir}
{size}
include ${{inputs}}/system/cells.in
include ${{inputs}}/samples/strip.in
include ${{inputs}}/models/select.in
include ${{inputs}}/system/neighbors.in
{move}
"""


def data_file(datadir: Path) -> Path:
    return datadir / "strip_{length:g}x{width:g}x{thickness:g}_R36.data".format(**SMALL)


def new_lmp():
    return tunica.lammps(cmdargs=QUIET)


def by_id(lmp, name: str) -> np.ndarray:
    return dynamics._by_id(lmp, name)


@pytest.fixture(scope="module")
def tmp(tmp_path_factory) -> Path:
    return tmp_path_factory.mktemp("dynamics")


# ------------------------------------------------------------------ compute tunica/stiffness
STIFF_DECK = """
{strip}
compute S all tunica/stiffness
thermo_style custom step pe c_S
thermo_modify format float %.17g
run 0 post no
print "$(c_S:%.17g)" file {out}.scalar
write_dump all custom {out}.dump id x y z c_S modify sort id format float %.17g
"""


def run_stiffness(tmp: Path, name: str, nprocs: int) -> tuple[float, np.ndarray, np.ndarray]:
    """(scalar, per-atom bounds by ID, positions by ID) of compute tunica/stiffness on the
    perturbed strip."""
    out = tmp / name
    run_lammps(tmp, name, STIFF_DECK.format(strip=strip_deck(tmp / "data", PERTURB), out=out),
               nprocs=nprocs)
    frame = formats.read_dump(f"{out}.dump")[-1]
    return (float(Path(f"{out}.scalar").read_text()), frame.columns["c_S"],
            frame.positions)


@pytest.fixture(scope="module")
def stiffness(tmp):
    return run_stiffness(tmp, "stiff1", 1)


def test_stiffness_matches_numpy_gershgorin(tmp, stiffness):
    """per-atom row bounds = tunica.dynamics.gershgorin_rows over the interactions assembled
    from tunica.laws (contacts of overlapping cells and bonds, the Table 3 coefficients
    interpolated by the reference direction), at the same perturbed positions"""
    scalar, rows, x = stiffness
    data = formats.read_data(data_file(tmp / "data"))
    inter = dynamics.tunica_interactions(x, data.radius, data.reference, data.bonds, TABLE3,
                                         zcont=TABLE3["zcont"])
    # the perturbation makes both kinds of terms matter: stretched bonds and overlapping pairs
    assert len(inter.i) > len(data.bonds) + 50
    assert np.any(inter.force > 0) and np.any(inter.force < 0)
    ref = inter.rows(len(x))
    np.testing.assert_allclose(rows, ref, rtol=1e-8)
    assert scalar == rows.max()


def test_stiffness_bounds_hessian_eigenvalue(tmp, stiffness):
    """lambda_G >= the largest eigenvalue of the finite-difference Hessian of the forces, and
    not by more than the loose factor documented (< 3)"""
    scalar = stiffness[0]
    lmp = new_lmp()
    try:
        lmp.commands_string(strip_deck(tmp / "data", PERTURB))
        H = dynamics.hessian_fd(lmp, h=1e-4)
    finally:
        lmp.close()
    lam = dynamics.lambda_max(H)
    assert dynamics.gershgorin_matrix(H) <= scalar * (1 + 1e-6)
    assert lam <= scalar
    assert scalar / lam < 3.0, (scalar, lam)


@pytest.mark.mpi
def test_stiffness_mpi_matches_serial(tmp, stiffness):
    scalar, rows, x = stiffness
    s2, rows2, x2 = run_stiffness(tmp, "stiff2", 2)
    np.testing.assert_allclose(x2, x, rtol=0, atol=1e-12)
    np.testing.assert_allclose(rows2, rows, rtol=1e-12)
    assert s2 == pytest.approx(scalar, rel=1e-12)


def test_stiffness_rejects_bad_keyword(tmp):
    lmp = new_lmp()
    try:
        lmp.commands_string(strip_deck(tmp / "data"))
        with pytest.raises(Exception, match="delta = 0.5"):
            lmp.command("compute S all tunica/stiffness delta 0.5")
    finally:
        lmp.close()


def test_stable_dt_from_the_row_bounds_and_masses(tmp, stiffness):
    """`tunica stable_dt VAR COMPUTE` = 2 / sqrt(max_i rows_i / m_i), with the rows of the
    compute (checked against numpy above) and each cell's mass; named errors for a missing
    compute, a compute of another style, and one that no run has initialised yet"""
    lmp = new_lmp()
    try:
        lmp.commands_string(strip_deck(tmp / "data", PERTURB))
        lmp.commands_string("compute S all tunica/stiffness\ncompute K all ke\n"
                            "thermo_style custom step pe c_S\nrun 0 post no")
        lmp.command("tunica stable_dt dtlim S")
        dt = lmp.extract_variable("dtlim")
        mass = by_id(lmp, "rmass")
    finally:
        lmp.close()
    rows = stiffness[1]
    assert dt == pytest.approx(2.0 / np.sqrt(np.max(rows / mass)), rel=1e-12)
    lmp = new_lmp()
    try:
        lmp.commands_string(strip_deck(tmp / "data"))
        lmp.command("compute K all ke")
        with pytest.raises(Exception, match="no compute with ID nope"):
            lmp.command("tunica stable_dt v nope")
        with pytest.raises(Exception, match="compute K is ke, not tunica/stiffness"):
            lmp.command("tunica stable_dt v K")
        lmp.command("compute S all tunica/stiffness")
        with pytest.raises(Exception, match="compute tunica/stiffness S: no run since"):
            lmp.command("tunica stable_dt v S")
    finally:
        lmp.close()


# ------------------------------------------------------------------ the time-step limit
EQUILIBRATE = """
min_style cg
minimize 0 1e-6 20000 200000
"""


def dynamics_stage(tmp: Path, equilibrate: bool = True, **variables):
    """One stage of protocols/dynamics with `variables` on the strip (minimized first, or from
    its generated lattice); returns the protocol's output variables and the initial and final
    positions by atom ID [um]."""
    lmp = new_lmp()
    try:
        lmp.commands_string(strip_deck(tmp / "data") + (EQUILIBRATE if equilibrate else ""))
        x0 = by_id(lmp, "x").copy()
        for k, v in variables.items():
            lmp.command(f"variable {k} index {v}")
        for part in ("settings", "timestep", "run"):
            lmp.command(f"include {INPUTS}/protocols/dynamics/{part}.in")
        names = ("dyn_lambda", "dyn_dt_bound", "dyn_dt", "dyn_mass", "dyn_nsteps", "dyn_fmax",
                 "dyn_diverged", "dyn_conv")
        return {k: lmp.extract_variable(k) for k in names}, x0, by_id(lmp, "x").copy()
    finally:
        lmp.close()


def dynamics_from_equilibrium(tmp: Path, **variables) -> dict[str, float]:
    """Minimize the strip, then one stage of protocols/dynamics with `variables`; returns the
    protocol's output variables."""
    return dynamics_stage(tmp, True, **variables)[0]


@pytest.fixture(scope="module")
def equilibrium(tmp):
    """lambda_G and the exact lambda_max (finite-difference Hessian) at the minimize
    equilibrium of the strip"""
    lmp = new_lmp()
    try:
        lmp.commands_string(strip_deck(tmp / "data") + EQUILIBRATE)
        lmp.command("compute S all tunica/stiffness")
        lmp.command("run 0 post no")
        lam_g = lmp.extract_compute("S", 0, 0)   # global scalar
        lam = dynamics.lambda_max(dynamics.hessian_fd(lmp, h=1e-4))
    finally:
        lmp.close()
    return lam_g, lam


STEPS = 3000
B = 5400.0


def exact_limit(integrator: str, lam: float, mass: float) -> float:
    if integrator == "brownian":
        return dynamics.euler_dt_limit(lam, B)
    return dynamics.viscous_dt_limit(lam, B, mass)


@pytest.mark.parametrize("integrator", ["brownian", "viscous"])
def test_bound_is_real(tmp, equilibrium, integrator):
    """from the equilibrium, 0.95 x the exact limit is stable (no growth in STEPS steps) and
    1.05 x diverges; the printed bound (Gershgorin) lies below the exact limit and is stable"""
    lam_g, lam = equilibrium
    common = dict(integrator=integrator, damping=B, dyn_ftol=0, dyn_steps=STEPS, dyn_thermo=0,
                  dt_check="warn", dyn_require="no")
    auto = dynamics_from_equilibrium(tmp, **common, dt=0, dt_safety=1)
    assert auto["dyn_lambda"] == pytest.approx(lam_g, rel=1e-9)
    mass = auto["dyn_mass"]
    limit = exact_limit(integrator, lam, mass)
    assert auto["dyn_dt"] == pytest.approx(auto["dyn_dt_bound"], rel=1e-12)
    assert auto["dyn_dt_bound"] == pytest.approx(exact_limit(integrator, lam_g, mass), rel=1e-9)
    assert auto["dyn_dt_bound"] < limit
    assert auto["dyn_diverged"] == 0 and auto["dyn_nsteps"] == STEPS
    below = dynamics_from_equilibrium(tmp, **common, dt=repr(0.95 * limit))
    assert below["dyn_diverged"] == 0 and below["dyn_nsteps"] == STEPS
    assert below["dyn_fmax"] < 1.0
    above = dynamics_from_equilibrium(tmp, **common, dt=repr(1.05 * limit))
    assert above["dyn_diverged"] == 1 and above["dyn_nsteps"] < STEPS


def test_both_integrators_follow_the_overdamped_path(tmp):
    """the relaxation of the generated lattice over 5 us (5 pair relaxation times) by either
    integrator at its auto time step = the path of b dX/dt = F by Euler at dt = 0.002 us, to
    1 % of the displacement (viscous: the inertia m / b = 0.04 us is negligible)"""
    fixed = dict(dyn_ftol=0, dyn_thermo=0, dyn_require="no", dyn_recheck=0)
    t_end = 5.0
    _, x0, ref = dynamics_stage(tmp, False, integrator="brownian", dt=0.002,
                                dyn_steps=int(t_end / 0.002), **fixed)
    scale = np.linalg.norm(ref - x0)
    assert np.abs(ref - x0).max() > 10.0   # um: the lattice moves
    for integrator in ("brownian", "viscous"):
        auto, _, _ = dynamics_stage(tmp, False, integrator=integrator, dyn_steps=1, **fixed)
        steps = int(round(t_end / auto["dyn_dt"]))
        out, _, x = dynamics_stage(tmp, False, integrator=integrator,
                                   dt=repr(t_end / steps), dyn_steps=steps, **fixed)
        assert out["dyn_nsteps"] == steps and out["dyn_diverged"] == 0
        assert np.linalg.norm(x - ref) / scale < 1e-2, integrator


def test_dt_above_bound_is_refused_or_warned(tmp):
    deck = tmp / "refuse.in"
    deck.write_text(strip_deck(tmp / "data") + "\n".join(
        f"include {INPUTS}/protocols/dynamics/{p}.in" for p in ("settings", "timestep")) + "\n")
    with pytest.raises(runner.LammpsError, match=r"dt = 1 us exceeds the stable time step "
                       r"bound [0-9.e-]+ us of integrator viscous"):
        runner.run_deck(deck, {"dt": 1}, in_process=False, cwd=tmp, timeout=120)
    run = runner.run_deck(deck, {"dt": 1, "dt_check": "warn"}, in_process=False, cwd=tmp,
                          timeout=120)
    text = "\n".join(run.lines)
    assert "WARNING: dynamics: dt = 1 us is" in text
    assert "x the stable bound" in text


# ------------------------------------------------------------------ end state = minimize
def relax(tmp: Path, name: str, nprocs: int = 1, **variables):
    out = tmp / name
    values = dict(SMALL, out=out, datadir=tmp / "data", stretch=1.05, dyn_thermo=0,
                  dyn_ftol=0.01, ftol=0.01)
    values.update(variables)
    runner.run_deck(SCENE, values, nprocs=nprocs, in_process=False, cwd=tmp, timeout=300)
    table = np.loadtxt(f"{out}.dat", usecols=range(1, 10))
    x = formats.read_dump(f"{out}.dump")[-1].positions
    return table, x


@pytest.fixture(scope="module")
def by_minimize(tmp):
    return relax(tmp, "min", relax_by="minimize")


#: end-state tolerance of the positions [um] for force tolerances of 0.01 nN (R = 36 um)
POS_TOL = 2e-3


@pytest.mark.parametrize("integrator", ["brownian", "viscous"])
def test_dynamics_end_state_is_minimize_equilibrium(tmp, by_minimize, integrator):
    """relax + clamp + 5 % pull: positions within POS_TOL um, stress pyy and grip force to
    1e-5 of the minimize result"""
    table_m, x_m = by_minimize
    table, x = relax(tmp, f"dyn_{integrator}", integrator=integrator)
    assert np.all(table[:, 2] <= 0.01)   # fmax [nN]
    np.testing.assert_allclose(x, x_m, rtol=0, atol=POS_TOL)
    pull, pull_m = table[1], table_m[1]
    assert pull[4] == pytest.approx(pull_m[4], rel=1e-5)   # pyy [kPa]
    assert pull[5] == pytest.approx(pull_m[5], rel=1e-5)   # grip force [nN]


@pytest.mark.mpi
def test_dynamics_mpi_matches_serial(tmp):
    """relax + 5 % pull on 2 ranks (brownian, force tolerance 1 nN): the same steps, positions
    and stress as on one (fix nve + viscous are stock LAMMPS fixes as well; the viscous run
    takes 5 x the steps, too long for CI under mpiexec)"""
    runs = [relax(tmp, f"np{n}", nprocs=n, integrator="brownian", dyn_ftol=1.0)
            for n in (1, 2)]
    (t1, x1), (t2, x2) = runs
    np.testing.assert_allclose(t2[:, 1], t1[:, 1], rtol=0, atol=0)   # steps
    np.testing.assert_allclose(x2, x1, rtol=0, atol=1e-6)
    np.testing.assert_allclose(t2[:, 4], t1[:, 4], rtol=0, atol=1e-9 * abs(t1[1, 4]))


def test_new_time_step_when_the_stiffness_rises(tmp, by_minimize):
    """dt auto at 0.8 x the bound of the generated lattice: relaxing it stiffens the strip
    (lambda_G 33460 -> 42700 nN/um), the check every 100 steps takes a new time step, the stage
    goes on to the same end state"""
    table_m, x_m = by_minimize
    table, x = relax(tmp, "recheck", integrator="brownian", dt_safety=0.8, dyn_recheck=100)
    assert table[0, 8] >= 1                      # new time steps in the relax stage
    assert np.all(table[:, 2] <= 0.01)
    np.testing.assert_allclose(x, x_m, rtol=0, atol=POS_TOL)
    assert table[1, 4] == pytest.approx(table_m[1, 4], rel=1e-5)


@pytest.mark.parametrize("integrator", ["brownian", "viscous"])
def test_end_state_does_not_depend_on_the_time_unit(tmp, integrator):
    """b x 10 (relaxation of the free strip): the same steps and end state, as dt scales with
    b (and the viscous mass with b^2); 10 x the physical time"""
    runs = [relax(tmp, f"b{b:g}_{integrator}", integrator=integrator, damping=b, stretch=1.0,
                  dyn_ftol=1.0) for b in (B, 10 * B)]
    (t1, x1), (t2, x2) = runs
    np.testing.assert_allclose(x2, x1, rtol=0, atol=1e-8)
    assert t2[1] == t1[1]                                 # steps
    assert t2[7] == pytest.approx(10 * t1[7], rel=1e-9)   # dt [us]
    assert t2[3] == pytest.approx(t1[3], rel=1e-12)       # energy [nN um]
