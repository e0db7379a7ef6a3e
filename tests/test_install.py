"""The installed package: lmp loads the plugin by itself, and tunica.lammps() works."""

from __future__ import annotations

import shutil
import subprocess

import tunica


def lmp_output(script: str) -> str:
    lmp = shutil.which("lmp")
    assert lmp
    proc = subprocess.run([lmp, "-log", "none"], input=script, capture_output=True, text=True,
                          timeout=120)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    return proc.stdout


def test_lmp_autoloads_the_plugin():
    """No `plugin load` line: the lammps.plugins entry point puts the plugin on the path."""
    out = lmp_output("plugin list\n")
    for line in ["pair style plugin tunica", "bond style plugin tunica/wlc",
                 "compute style plugin tunica/wlc"]:
        assert line in out


def test_lmp_lists_the_styles():
    """`lmp -h` prints its help before LAMMPS loads plugins; `info styles` lists them."""
    out = lmp_output("info styles pair\ninfo styles bond\n")
    words = out.split()
    assert "tunica" in words and "tunica/wlc" in words


def test_python_instance_has_the_styles():
    lmp = tunica.lammps(cmdargs=["-log", "none", "-screen", "none"])
    assert lmp.has_style("pair", "tunica") and lmp.has_style("bond", "tunica/wlc")
    lmp.close()
