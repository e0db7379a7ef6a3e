"""The cost model of tunica.scaling: its log parser against a real LAMMPS log, and its fit
against synthetic data made from known coefficients."""

from __future__ import annotations

import numpy as np
import pytest

from support import SMALL
from tunica import scaling
from tunica.scenes import stretch


def test_minimize_stats_of_a_stretch_log(tmp_path):
    res = stretch.run("axial", lambda_max=1.04, out=str(tmp_path / "s"),
                      datadir=str(tmp_path / "data"), final_dump=False, **SMALL)
    stats = scaling.minimize_stats(tmp_path / "s.log")
    # the relaxation, then at least one minimize per increment
    assert len(stats) >= len(res)
    assert sum(s.iterations for s in stats[1:]) >= res.iters[1:].sum()
    for s in stats:
        assert s.evaluations >= s.iterations >= 0
        assert s.loop_s >= 0 and s.ranks == 1 and 0 < s.memory_mb < 1e4


def test_fit_recovers_known_coefficients():
    true = scaling.CostModel(a=2e-7, b=3e-6, c=1e-4, e=5.0, q=0.4, m0=20.0, m1=1e-3)
    cells = np.array([5e3, 1e4, 2e4, 4e4] * 2)
    ranks = np.array([1] * 4 + [2] * 4)
    extent = np.array([2810, 3600, 7210, 14420] * 2, float)
    t = np.array([true.time_per_evaluation(n, p) for n, p in zip(cells, ranks)])
    ev = true.evaluations_per_increment(extent)
    mem = np.array([true.memory_per_rank(n, p) for n, p in zip(cells, ranks)])
    fit = scaling.fit_cost_model(cells, ranks, t, extent, ev, mem)
    for name in ("a", "b", "c", "e", "q", "m0", "m1"):
        assert np.isclose(getattr(fit, name), getattr(true, name), rtol=1e-6), name


def test_network_time_closed_form():
    assert scaling.network_time(1, 5e-6) == 0.0
    # 2 exchanges x 6 neighbours + 3 all-reduces of log2(256) = 8 steps: 36 messages
    assert np.isclose(scaling.network_time(256, 5e-6), 36 * 5e-6)
    assert np.isclose(scaling.network_time(2, 1e-5), 15 * 1e-5)
    with pytest.raises(ValueError, match="ranks = 0"):
        scaling.network_time(0, 1e-6)
