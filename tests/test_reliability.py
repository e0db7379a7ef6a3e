"""Scene-level reliability (issue 8): every case a new user ran into, on the small strip
(600 x 400 x 150 um, 90 cells) or the medium one (1200 x 800 x 320 um, 975 cells)."""

from __future__ import annotations

import os
import shutil
import signal
import subprocess
import time
from pathlib import Path

import numpy as np
import pytest

from support import INPUTS, SMALL, T3_PAIR_COEFF, run_lammps, run_stretch_python, setup_cells
from tunica import formats, lattice, runner, trajectory
from tunica.scenes import stretch
from tunica.scenes.stretch import report

MEDIUM = dict(length=1200.0, width=800.0, thickness=320.0)
DECK = INPUTS / "stretch_circ.in"


def lmp_deck(tmp: Path, out: str, *args: str, deck: Path = DECK, timeout: float = 120):
    """lmp -in DECK -var out OUT -var datadir tmp/data ARGS... (the documented command line)"""
    cmd = [shutil.which("lmp"), "-in", str(deck), "-log", "none", "-var", "out",
           str(tmp / out), "-var", "datadir", str(tmp / "data"), *args]
    return subprocess.run(cmd, capture_output=True, text=True, cwd=tmp, timeout=timeout)


def small(*extra: str) -> list[str]:
    out = []
    for k, v in SMALL.items():
        out += ["-var", k, f"{v:g}"]
    return out + list(extra)


def log_of(tmp: Path, out: str) -> str:
    return (tmp / f"{out}.log").read_text()


# ------------------------------------------------------------------ 1. silent wrong physics
def test_data_file_without_reference_section_is_an_error(tmp_path):
    """the reference positions would all be 0 and every pair axial: an ERROR instead"""
    good = tmp_path / "good.data"
    formats.write_data(lattice.hcp_strip(**SMALL), good)
    bad = tmp_path / "noref.data"
    bad.write_text(formats.data_without_sections(good))
    proc = lmp_deck(tmp_path, "noref", *small("-var", "data", str(bad)))
    assert proc.returncode != 0
    log = log_of(tmp_path, "noref")
    assert "have the same reference position (0 0 0): the reference configuration is not set" \
        in log
    assert "relax:" not in log  # before any relaxation step
    table = formats.read_table(tmp_path / "noref.dat")
    assert table.status == "error" and "reference configuration is not set" in \
        table.status_line


@pytest.mark.parametrize("style", ["pair", "bond"])
def test_unset_reference_is_an_error_for_the_styles(lmp_factory, style):
    """direct use: fix Reference defined but never filled, anisotropic coefficients"""
    lmp = lmp_factory()
    setup_cells(lmp, [[0, 0, 0], [0, 70.0, 0]], [36.0, 36.0], bonds=[(0, 1)],
                reference=[[0, 0, 0], [0, 0, 0]])
    if style == "pair":
        lmp.command("pair_style tunica neohookean")
        lmp.command(T3_PAIR_COEFF)
        lmp.command("bond_style zero")
        lmp.command("bond_coeff *")
    else:
        lmp.command("pair_style tunica neohookean")
        lmp.command("pair_coeff * * 23.35 23.35")
        lmp.command("bond_style tunica/wlc")
        lmp.command("bond_coeff 1 8.93e4 1.64e3 1.27 1.10")
    with pytest.raises(Exception, match=r"atoms \d and \d have the same reference position"):
        lmp.command("run 0 post no")


def test_reference_outside_the_periodic_box_is_an_error(lmp_factory):
    lmp = lmp_factory()
    setup_cells(lmp, [[0, 0, 0], [0, 70.0, 0]], [36.0, 36.0], boundary="p p f",
                box=([-300, -300, -300], [300, 300, 300]),
                reference=[[0, 0, 0], [0, 700.0, 0]])
    lmp.command("pair_style tunica neohookean")
    lmp.command(T3_PAIR_COEFF)
    with pytest.raises(Exception, match=r"atom 2 has its reference position y = 700 outside "
                                        r"the periodic reference box \[-300, 300\]"):
        lmp.command("run 0 post no")


# ------------------------------------------------------------------ 2. nonsense deck values
@pytest.mark.parametrize("args,text", [
    (["-var", "lambda_max", "0.9"], "deck variable lambda_max = 0.9 must lie in [1,inf)"),
    (["-var", "dlambda", "0.5"], "lambda_max = 1.4 allows no increment of dlambda = 0.5"),
    (["-var", "dlambda", "0"], "deck variable dlambda = 0 must lie in (0,1]"),
    (["-var", "zstop", "-1"], "deck variable zstop = -1 must lie in (0,inf)"),
    (["-var", "slab", "1"], "slab = 1 um holds no cell"),
    (["-var", "grip", "1000"], "grip = 1000 um leaves no free cell between the grips"),
    (["-var", "ftol", "abc"], "deck variable ftol = 'abc' is not a finite number"),
    (["-var", "predictor", "linear"], "deck variable predictor = 'linear' must be one of "
                                      "affine, secant"),
    (["-var", "maxiter", "2.5"], "deck variable maxiter = 2.5 is not an integer"),
    (["-var", "model", "nosuch"], "model = nosuch is neither a file nor a model"),
    (["-var", "kBT_c", "-3"], "deck variable kBT_c = -3 must lie in (0,inf)"),
])
def test_nonsense_values_stop_before_the_relaxation(tmp_path, args, text):
    proc = lmp_deck(tmp_path, "bad", *small(*args))
    assert proc.returncode != 0
    log = log_of(tmp_path, "bad")
    assert text in log, log[-1500:]
    assert "relax:" not in log and "@minimize" not in log


# ------------------------------------------------------------------ 3. results lost or mixed
def test_two_runs_on_one_prefix(tmp_path):
    """the second run stops with an ERROR naming the first; the first's table is intact"""
    first = subprocess.Popen([shutil.which("lmp"), "-in", str(DECK), "-log", "none", "-screen",
                              "none", "-var", "out", str(tmp_path / "same"), "-var", "datadir",
                              str(tmp_path / "data"), "-var", "length", "2000", "-var", "width",
                              "1200", "-var", "ftol", "1e-3"], cwd=tmp_path)
    try:
        for _ in range(600):
            if (tmp_path / "same.lock").is_file():
                break
            time.sleep(0.05)
        second = lmp_deck(tmp_path, "same", *small())
        assert second.returncode != 0
        assert "the output prefix" in second.stdout and "is in use by process" in second.stdout
    finally:
        assert first.wait(timeout=300) == 0
    table = formats.read_table(tmp_path / "same.dat")
    assert table.status in ("locked", "finished")
    np.testing.assert_array_equal(table["k"], np.arange(len(table)))
    assert not (tmp_path / "same.lock").exists()


def test_an_earlier_table_is_moved_aside_not_lost(tmp_path):
    ok = run_stretch_python(tmp_path, "prev", **SMALL, lambda_max=1.04)
    text = (tmp_path / "prev.dat").read_text()
    with pytest.raises(runner.LammpsError, match="model = nosuch"):
        run_stretch_python(tmp_path, "prev", **SMALL, model="nosuch")
    assert (tmp_path / "prev.prev.dat").read_text() == text
    assert "moved prev.dat" in (tmp_path / "prev.log").read_text() or \
        "moved" in (tmp_path / "prev.log").read_text()
    assert ok.status == "finished" and not (tmp_path / "prev.lock").exists()


def test_data_files_are_written_through_a_temporary_name(tmp_path, monkeypatch):
    """a write that dies half way leaves no file under the real name"""
    lat = lattice.hcp_strip(**SMALL)
    target = tmp_path / "s.data.gz"
    monkeypatch.setattr(formats, "data_text", lambda *a, **k: "x" * 1000)
    monkeypatch.setattr(formats.gzip, "open", lambda *a, **k: (_ for _ in ()).throw(
        KeyboardInterrupt()))
    with pytest.raises(KeyboardInterrupt):
        formats.write_data(lat, target)
    monkeypatch.undo()
    assert not target.exists() and not list(tmp_path.glob("*.part"))
    formats.write_data(lat, target)
    assert formats.read_data(target).ids.size == lat.n_atoms


# ------------------------------------------------------------------ 4. interrupts
def _interrupt_after(k: int):
    """a progress callback that sends this process SIGINT (Ctrl-C) once increment k is done"""
    def callback(line: str) -> None:
        if line.startswith(f"stretch circumferential k={k} "):
            os.kill(os.getpid(), signal.SIGINT)
    return callback


def test_ctrl_c_in_python_stops_the_run(tmp_path):
    t0 = time.perf_counter()
    with pytest.raises(KeyboardInterrupt):
        stretch.run(out=str(tmp_path / "c"), datadir=str(tmp_path / "data"), **MEDIUM,
                    ftol=1e-3, progress=_interrupt_after(2))
    res = stretch.load(tmp_path / "c")
    assert res.status == "interrupted"
    assert list(res.k[:3]) == [0, 1, 2] and len(res) < 11  # stopped early, rows readable
    assert time.perf_counter() - t0 < 60
    assert not (tmp_path / "c.lock").exists()


@pytest.mark.parametrize("how", [
    "SIGTERM to lmp", "SIGINT to lmp", "Ctrl-C in the terminal",
    pytest.param("SIGTERM to mpiexec -n 2", marks=pytest.mark.mpi)])
def test_signals_stop_the_simulation(tmp_path, how):
    """kill -TERM / -INT of the lmp command (the wheel's Python launcher), Ctrl-C (SIGINT to
    the whole process group) and a batch system's SIGTERM to mpiexec: the simulation stops at
    its next step, the table says so, nothing is left running, the exit status is 1"""
    mpi = "mpiexec" in how
    cmd = (["mpiexec", "-n", "2"] if mpi else []) + [
        shutil.which("lmp"), "-in", str(DECK), "-log", "none", "-var", "out", str(tmp_path / "t"),
        "-var", "datadir", str(tmp_path / "data"), "-var", "length", "1200", "-var", "width",
        "800", "-var", "ftol", "1e-4", "-var", "dlambda", "0.01"]
    proc = subprocess.Popen(cmd, cwd=tmp_path, stdout=subprocess.PIPE, text=True,
                            start_new_session=True)
    for line in proc.stdout:
        if line.startswith("stretch circumferential k=2 "):
            if how == "Ctrl-C in the terminal":
                os.killpg(proc.pid, signal.SIGINT)
            else:
                proc.send_signal(signal.SIGINT if "SIGINT" in how else signal.SIGTERM)
            break
    proc.stdout.read()
    assert proc.wait(timeout=60) == 1
    res = stretch.load(tmp_path / "t")
    assert res.status == "interrupted" and 3 <= len(res) < 40
    ps = subprocess.run(["ps", "-eo", "args"], capture_output=True, text=True).stdout
    assert str(tmp_path / "t") not in ps  # no simulation left running
    assert not (tmp_path / "t.lock").exists()


@pytest.mark.parametrize("in_process", [True, False], ids=["in process", "subprocess"])
def test_timeout_stops_the_run_and_keeps_its_table(tmp_path, in_process):
    """runner timeout (what the accuracy study's budget uses): the run is stopped as by
    Ctrl-C, in this process or as a subprocess; LammpsError names the timeout, the table
    ends with the status the deck wrote, and the output lock is released"""
    t0 = time.monotonic()
    with pytest.raises(runner.LammpsError, match=r"timeout after 3 s"):
        stretch.run(out=str(tmp_path / "t"), progress=False, in_process=in_process,
                    timeout=3, datadir=str(tmp_path / "data"), length=2400, width=1600,
                    thickness=320, ftol=1e-4, dlambda=0.002)   # ~45 s unstopped
    assert time.monotonic() - t0 < 60
    res = stretch.load(tmp_path / "t")
    assert res.status == "interrupted"
    assert not (tmp_path / "t.lock").exists()


# ------------------------------------------------------------------ 5. resume
def test_resume_gives_the_uninterrupted_curve(tmp_path):
    kw = dict(**MEDIUM, ftol=1e-3, lambda_max=1.2, datadir=str(tmp_path / "data"))
    with pytest.raises(KeyboardInterrupt):
        stretch.run(out=str(tmp_path / "r"), progress=_interrupt_after(3), **kw)
    assert stretch.load(tmp_path / "r").status == "interrupted"
    resumed = stretch.run(out=str(tmp_path / "r"), resume=True, progress=False, **kw)
    whole = stretch.run(out=str(tmp_path / "w"), progress=False, **kw)
    assert resumed.status == whole.status == "finished"
    for attr in ("lam", "force", "area", "sigma", "lambda_x", "lambda_r", "J", "z_max",
                 "iters", "n_contacts"):
        np.testing.assert_allclose(getattr(resumed, attr), getattr(whole, attr), rtol=1e-10,
                                   err_msg=attr)
    table = (tmp_path / "r.dat").read_text()
    assert table.count("# status ") == 1


def test_resume_goes_on_past_a_finished_run(tmp_path):
    kw = dict(**SMALL, ftol=1e-3, dlambda=0.02, datadir=str(tmp_path / "data"))
    short = stretch.run(out=str(tmp_path / "x"), lambda_max=1.06, progress=False, **kw)
    longer = stretch.run(out=str(tmp_path / "x"), lambda_max=1.1, resume=True, progress=False,
                         **kw)
    whole = stretch.run(out=str(tmp_path / "y"), lambda_max=1.1, progress=False, **kw)
    assert len(short) == 4 and len(longer) == len(whole) == 6
    np.testing.assert_allclose(longer.sigma, whole.sigma, rtol=1e-10)
    with pytest.raises(runner.LammpsError, match="already reached lambda_max"):
        stretch.run(out=str(tmp_path / "x"), lambda_max=1.1, resume=True, progress=False, **kw)
    with pytest.raises(runner.LammpsError, match="nothing to resume"):
        stretch.run(out=str(tmp_path / "none"), resume=True, progress=False, **kw)


# ------------------------------------------------------------------ 6. zcont close to 1
def test_zcont_close_to_one_stops_cleanly(tmp_path):
    proc = lmp_deck(tmp_path, "z", *small("-var", "zcont", "0.999", "-var", "zstop", "2"))
    assert proc.returncode == 0, proc.stdout[-2000:]
    res = stretch.load(tmp_path / "z")
    assert res.status == "overstretched"
    assert "a wlc bond is stretched past its lmax" in log_of(tmp_path, "z")
    assert np.all(np.isfinite(res.sigma)) and np.all(res.converged[:-1] == 1)


# ------------------------------------------------------------------ 8. tunica-lattice sizes
@pytest.mark.parametrize("args,text", [
    (["--length", "1e7", "--width", "1e7"], "above max_cells"),
    (["--length", "1e300"], "above max_cells"),
    (["--length", "nan"], "length = nan um must be a positive finite number"),
    (["--length", "600", "--width", "400", "--max-cells", "10"], "above max_cells = 10"),
    (["--length", "600", "--max-cells", "0"], "max_cells = 0 must be a positive integer"),
])
def test_lattice_sizes_are_checked_first(tmp_path, args, text):
    proc = subprocess.run(["tunica-lattice", "strip", *args, "-o", str(tmp_path / "x.data")],
                          capture_output=True, text=True, timeout=60)
    assert proc.returncode == 2 and text in proc.stderr and "Traceback" not in proc.stderr
    assert not (tmp_path / "x.data").exists()


# ------------------------------------------------------------------ 9. the Python API
def test_python_arguments_are_checked(tmp_path):
    with pytest.raises(TypeError, match="equal_counts = 'false' must be True or False"):
        lattice.ring(equal_counts="false")
    with pytest.raises(TypeError, match="cut = 1 must be True or False"):
        lattice.ring(cut=1)
    with pytest.raises(ValueError, match="length = 'abc' is not a number"):
        stretch.run(length="abc")
    data = tmp_path / "s.data"
    formats.write_data(lattice.hcp_strip(**SMALL), data)
    with pytest.raises(ValueError, match="trajectory is an empty list"):
        trajectory.universe(data, [])
    with pytest.raises(ValueError, match="radius = -1 um must be a positive number"):
        trajectory.StretchAnalysis(trajectory.universe(data).atoms, radius=-1)
    # the data-only Universe outlives its temporary topology file
    ana = trajectory.StretchAnalysis(trajectory.universe(data).atoms).run()
    assert ana.results.lam[0] == 1.0


def test_a_dump_of_another_system_is_refused(tmp_path):
    data = tmp_path / "s.data"
    formats.write_data(lattice.hcp_strip(**SMALL), data)
    other = lattice.hcp_strip(length=600.0, width=400.0, thickness=150.0)
    other.positions[:, 1] *= 7.0  # same atom count and IDs, another configuration
    dump = tmp_path / "other.dump"
    with open(dump, "w") as f:
        f.write(f"ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n{other.n_atoms}\n"
                "ITEM: BOX BOUNDS ff ff ff\n-5000 5000\n-5000 5000\n-5000 5000\n"
                "ITEM: ATOMS id type x y z\n")
        for i, (x, y, z) in enumerate(other.positions, 1):
            f.write(f"{i} 1 {x} {y} {z}\n")
    with pytest.raises(ValueError, match="does not belong to this data file"):
        trajectory.universe(data, dump)
    lines = dump.read_text().splitlines()
    (tmp_path / "cut.dump").write_text("\n".join(lines[:30]) + "\n")
    with pytest.raises(formats.FormatError, match=r"cut.dump, line \d+: the snapshot of step 0 "
                                                  r"has 21 of 90 atoms \(truncated\?\)"):
        formats.read_dump(tmp_path / "cut.dump")


def test_a_truncated_data_file_names_file_and_line(tmp_path):
    data = tmp_path / "s.data"
    formats.write_data(lattice.hcp_strip(**SMALL), data)
    text = data.read_text().splitlines()
    (tmp_path / "cut.data").write_text("\n".join(text[:40]) + "\n")
    with pytest.raises(formats.FormatError, match="the header announces 90 atoms, the Atoms "
                                                  "section has"):
        formats.read_data(tmp_path / "cut.data")
    bad = [ln if not ln.startswith("5 1 1") else "5 1 1 72 x 0 0 0" for ln in text]
    (tmp_path / "bad.data").write_text("\n".join(bad) + "\n")
    with pytest.raises(formats.FormatError, match=r"bad.data, line \d+: a Atoms .*row needs 8 "
                                                  r"numbers"):
        formats.read_data(tmp_path / "bad.data")


# ------------------------------------------------------------------ 10. the report
@pytest.fixture(scope="module")
def small_run(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("report_bad")
    res = run_stretch_python(tmp, "r", **SMALL, lambda_max=1.06)
    return tmp, res


def test_report_warns_about_nan_rows(small_run, capsys):
    tmp, _ = small_run
    rows = (tmp / "r.dat").read_text().splitlines()
    k = next(i for i, ln in enumerate(rows) if ln.startswith("2 "))
    words = rows[k].split()
    words[4] = "nan"
    rows[k] = " ".join(words)
    (tmp / "nan.dat").write_text("\n".join(rows) + "\n")
    assert report.main([str(tmp / "nan"), "--png", str(tmp / "nan.png")]) == 0
    err = capsys.readouterr().err
    assert "WARNING:" in err and "sigma_kPa is nan or inf at increment(s) k = 2" in err


@pytest.mark.parametrize("png,text", [("nodir/fig.png", "no folder"),
                                      ("fig.xyz", "unknown figure format '.xyz'")])
def test_report_refuses_bad_figure_paths(small_run, capsys, png, text):
    tmp, _ = small_run
    assert report.main([str(tmp / "r"), "--png", str(tmp / png)]) == 2
    assert text in capsys.readouterr().err


def test_report_names_a_malformed_row(small_run, capsys):
    tmp, _ = small_run
    rows = (tmp / "r.dat").read_text().splitlines()
    rows.insert(6, "1 2 3")
    (tmp / "short.dat").write_text("\n".join(rows) + "\n")
    assert report.main([str(tmp / "short"), "--png", str(tmp / "s.png")]) == 2
    assert "short.dat, line 7: 3 values for the 20 columns" in capsys.readouterr().err


def test_runner_error_carries_the_error_line_and_log(tmp_path):
    with pytest.raises(runner.LammpsError) as info:
        run_stretch_python(tmp_path, "e", **SMALL, model="nosuch")
    err = info.value
    assert err.error.startswith("ERROR: model = nosuch")
    assert err.log == tmp_path / "e.log"


def test_output_without_watch_ends_cleanly(tmp_path):
    """A deck that takes an output prefix but never calls tunica watch: the process still
    ends cleanly (its LAMMPS instance is gone when the exit handler runs), on a normal end and
    after an ERROR, and the lock is released."""
    body = ("units micro\nregion b block 0 10 0 10 0 10\ncreate_box 1 b\n"
            "tunica output {out}\nprint \"# status finished\" append {out}.dat screen no\n")
    run_lammps(tmp_path, "ok", body.format(out="ok"))     # raises if the process crashed
    assert not (tmp_path / "ok.lock").exists()
    with pytest.raises(runner.LammpsError, match="no_such_command"):
        run_lammps(tmp_path, "bad", body.format(out="bad") + "no_such_command\n")
    assert not (tmp_path / "bad.lock").exists()
    assert (tmp_path / "bad.dat").read_text().splitlines()[-1].startswith("# status")


def test_relaxed_data_path_is_written(tmp_path):
    """-var relaxed_data with a path (slashes, dots: words the if command cannot compare)
    writes the relaxed sample there, and tunica same compares such words."""
    path = tmp_path / "sub.dir" / "relaxed.data"
    path.parent.mkdir()
    stretch.run("axial", lambda_max=1.02, out=str(tmp_path / "s"), datadir=str(tmp_path / "d"),
                relaxed_data=str(path), final_dump=False, **SMALL)
    assert path.is_file() and "Atoms" in path.read_text()
    run_lammps(tmp_path, "same", "tunica same a results/x.data results/x.data\n"
               "tunica same b results/x.data none\n"
               "tunica check \"${a} == 1 && ${b} == 0\" \"tunica same: a = ${a}, b = ${b}\"\n")
    with pytest.raises(runner.LammpsError, match="tunica same: expected VAR A B"):
        run_lammps(tmp_path, "same2", "tunica same a b\n")
