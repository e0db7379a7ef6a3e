"""Bounded fuzzing (seeded, so every CI run tries the same cases): odd values for every
variable the stretch deck declares, and for the public Python arguments. Each case either works
(a table that ends with its status line, finite numbers) or stops with an ERROR (or a Python
exception) that names the variable or the value; never a traceback, a NaN or nonsense."""

from __future__ import annotations

import math
import random

import numpy as np
import pytest

from support import INPUTS, SMALL
from tunica import decks, lattice, runner, trajectory
from tunica.scenes import stretch

SEED = 20261215
DECK = INPUTS / "stretch_circ.in"
PARAMS = decks.deck_params(DECK)
# a small, short run: a case that works takes well under a second
BASE = {"length": "600", "width": "400", "thickness": "150", "lambda_max": "1.06",
        "ftol": "0.01"}


def bad_value(p: decks.Param, rng: random.Random) -> str:
    """A value the declaration of `p` does not allow."""
    if p.kind in ("real", "int"):
        lo, hi, lo_closed, _ = p.interval()
        options = ["abc", "nan", "inf", "1e999"]
        if math.isfinite(lo):
            options.append(repr(lo - 1.0 if lo_closed else lo))
        if math.isfinite(hi):
            options.append(repr(hi + 1.0))
        if p.kind == "int":
            options.append("2.5")
        return rng.choice(options)
    if p.kind == "choice":
        return "nosuch"
    if p.kind == "yesno":
        return rng.choice(["maybe", "1"])
    if p.kind == "word":
        return rng.choice(["", "two words"])
    if p.kind == "file":
        return "/no/such/file"
    return ""


def good_value(p: decks.Param, rng: random.Random) -> str | None:
    """A value the declaration allows, near the default (None: no such case)."""
    if p.kind in ("real", "int"):
        try:
            default = float(p.default)
        except ValueError:
            return None
        lo, hi, lo_closed, hi_closed = p.interval()
        v = default * 10 ** rng.uniform(-0.3, 0.3) if default != 0 else rng.uniform(0, 0.01)
        if p.kind == "int":
            v = float(round(v))
        inside = (v >= lo if lo_closed else v > lo) and (v <= hi if hi_closed else v < hi)
        return decks.format_value(int(v) if p.kind == "int" else v) if inside else None
    if p.kind in ("choice", "yesno"):
        return rng.choice(p.choices)
    return None


def run(tmp, name: str, values: dict[str, str]):
    values = {**BASE, "out": str(tmp / name), "datadir": str(tmp / "data"), **values}
    try:
        runner.run_deck(DECK, values, in_process=False, cwd=tmp, timeout=300)
    except runner.LammpsError as err:
        return err
    return stretch.load(tmp / name)


def cases():
    rng = random.Random(SEED)
    out = []
    for name, p in PARAMS.items():
        if name in ("out", "outdir", "datadir", "inputs"):
            continue  # where the files go: their bad values are tested by test_reliability
        out.append(pytest.param(name, bad_value(p, rng), False, id=f"{name}-bad"))
        good = good_value(p, rng)
        if good is not None and name not in BASE:
            out.append(pytest.param(name, good, True, id=f"{name}-ok"))
    return out


@pytest.mark.parametrize("name,value,allowed", cases())
def test_deck_variable(tmp_path, name, value, allowed):
    result = run(tmp_path, "f", {name: value})
    if isinstance(result, runner.LammpsError):
        text = result.error
        assert text.startswith("ERROR"), text
        assert "Traceback" not in text
        if not allowed:
            assert name in text or (value and value in text), text
        else:  # an allowed value may still be refused by a physical check: it says why
            assert name in text or value in text or "lmax" in text or "grip" in text, text
        return
    assert allowed, f"{name} = {value!r} ran without an ERROR"
    assert result.status in ("finished", "locked", "ruptured", "not_converged", "overstretched")
    for attr in ("lam", "force", "area", "sigma", "J"):
        assert np.all(np.isfinite(getattr(result, attr))), attr


# ------------------------------------------------------------------ Python arguments
ODD = [None, "abc", "", -1.0, 0.0, float("nan"), float("inf"), 1e300, True, [1, 2], "false"]


@pytest.mark.parametrize("builder,arguments", [
    (lattice.hcp_strip, ["length", "width", "thickness", "radius", "pad", "max_cells"]),
    (lattice.ring, ["inner_radius", "thickness", "length", "radius", "angle", "cut", "tol",
                    "pad", "equal_counts", "max_cells"]),
    (lattice.tube, ["inner_radius", "thickness", "length", "radius", "tol", "pad",
                    "equal_counts", "max_cells"]),
])
def test_lattice_arguments(builder, arguments):
    rng = random.Random(SEED)
    small = {"length": 300.0, "width": 300.0, "thickness": 150.0}
    for _ in range(25):
        name = rng.choice(arguments)
        value = rng.choice(ODD)
        kwargs = {k: v for k, v in small.items() if k in arguments}
        kwargs[name] = value
        try:
            lat = builder(**kwargs)
        except (ValueError, TypeError) as err:
            assert name in str(err) or "cells" in str(err), (name, value, str(err))
            continue
        assert lat.n_atoms > 0 and np.all(np.isfinite(lat.positions)), (name, value)


def test_stretch_run_arguments(tmp_path):
    """stretch.run refuses odd values before anything runs, naming the variable"""
    rng = random.Random(SEED)
    names = [n for n, p in stretch.variables().items() if p.kind in ("real", "int", "choice",
                                                                      "yesno", "word")]
    for _ in range(30):
        name = rng.choice(names)
        value = rng.choice(["abc", -1.0, float("nan"), float("inf"), "two words", [1]])
        try:
            decks.check_variables(stretch.variables(), {name: value})
        except ValueError as err:
            assert str(err).startswith(f"{name} = "), str(err)
            continue
        # accepted: it must be a value the declaration allows
        assert stretch.variables()[name].check(value)


def test_analysis_arguments(tmp_path):
    from tunica import formats

    data = tmp_path / "s.data"
    formats.write_data(lattice.hcp_strip(**SMALL), data)
    u = trajectory.universe(data)
    for name in ("radius", "grip", "slab"):
        for value in (-1.0, 0.0, float("nan"), "abc"):
            with pytest.raises((ValueError, TypeError), match=name):
                trajectory.StretchAnalysis(u.atoms, **{name: value})
