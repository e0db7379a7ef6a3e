"""The Pareto front of the accuracy study (tunica.plotting.pareto_front) against a brute-force
check of every pair, and its figure (one numbered point and one key line per setting)."""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")

import numpy as np  # noqa: E402
from tunica import plotting  # noqa: E402


def brute_front(cost: np.ndarray, error: np.ndarray) -> set[int]:
    """Points no other point beats or equals in both, and that are at least as good as any
    point with the same cost and error (ties: the first)."""
    out = set()
    for i in range(len(cost)):
        if not (np.isfinite(cost[i]) and np.isfinite(error[i])):
            continue
        beaten = any(j != i and cost[j] <= cost[i] and error[j] <= error[i]
                     and (cost[j] < cost[i] or error[j] < error[i] or j < i)
                     for j in range(len(cost)) if np.isfinite(cost[j]) and np.isfinite(error[j]))
        if not beaten:
            out.add(i)
    return out


def test_front_matches_brute_force():
    rng = np.random.default_rng(7)
    for _ in range(50):
        n = int(rng.integers(1, 25))
        cost = rng.choice([1.0, 2.0, 3.0, 5.0, 8.0], n) * rng.choice([1, 1, 1.5], n)
        error = rng.choice([1e-5, 1e-4, 1e-3, 1e-2], n)
        cost[rng.random(n) < 0.1] = np.nan
        front = plotting.pareto_front(cost, error)
        assert set(front.tolist()) == brute_front(cost, error)
        assert np.all(np.diff(cost[front]) > 0) and np.all(np.diff(error[front]) < 0)


def test_pareto_figure_numbers_every_point_and_keys_them():
    cost = [1.0, 2.0, 3.0, np.nan]
    error = [1e-2, 1e-3, 1e-2, 1e-4]
    ax = plotting.plot_pareto(cost, error, ["a", "b", "c", "d"])
    numbers = [t.get_text() for t in ax.texts if t.get_text().isdigit()]
    assert numbers == ["1", "2", "3"]                    # the nan point is not drawn
    key = [t.get_text() for t in ax.texts if "\n" in t.get_text()][0].splitlines()
    assert key == [" 1* a", " 2* b", " 3  c", " 4  d (not shown)"]
