"""Time and memory of a quasi-static run against its size and MPI ranks: what the LAMMPS log
of a run says (iterations, force evaluations, loop time and memory per ``minimize``), a cost
model fitted to measured runs, and its prediction for a larger system on more ranks (issue 11,
part 4: a whole coronary segment on a cluster).

The model (README "Past this machine"), for N cells on P ranks:

- time per force evaluation ``t_eval = a N / P + b (N / P)^(2/3) + c``: the pair and bond loops
  over the rank's own cells, the ghost exchange through the surface of its subdomain, and a
  constant part (latency, minimiser bookkeeping);
- force evaluations per quasi-static increment grow with the sample's largest in-plane extent
  ``L`` (the slowest mode of an elastic body of size L has an eigenvalue ~1/L^2, so CG needs up
  to ~sqrt(condition) ~ L iterations; measured, they grow more slowly): ``n_eval = e L^q``
  with e and q fitted;
- memory per rank ``m = m0 + m1 N / P`` [MB];
- on a cluster, what runs on one node cannot measure: the network. Every force evaluation
  exchanges ghost positions and reverse forces with the neighbouring subdomains (up to 6 each
  way for a 3-d decomposition) and CG reduces a few dot products over all ranks (a tree of
  log2 P steps); each message costs a latency ``t_msg`` (about 2-5 us on InfiniBand, 30-100 us
  on Ethernet): ``t_net = t_msg (2 * 6 + 3 log2 P)`` for P > 1 (:func:`network_time`). The data
  volume (a few thousand ghost cells of 48 bytes) is negligible against the latency.
"""

from __future__ import annotations

import math
import os
import re
from dataclasses import dataclass

import numpy as np

_ITERS = re.compile(r"Iterations, force evaluations\s*=\s*(\d+)\s+(\d+)")
_LOOP = re.compile(r"Loop time of (\S+) on (\d+) procs")
_MEMORY = re.compile(r"Per MPI rank memory allocation \(min/avg/max\) = (\S+) \| (\S+) \| (\S+)")


@dataclass
class MinimizeStats:
    """One ``minimize`` of a LAMMPS log."""

    iterations: int
    evaluations: int
    loop_s: float
    ranks: int
    memory_mb: float  # largest per-rank allocation announced before it [MB]


def minimize_stats(log: str | os.PathLike) -> list[MinimizeStats]:
    """Every ``minimize`` of a LAMMPS log, in order: its iterations, force evaluations, loop
    time [s], ranks and the per-rank memory LAMMPS announced for it (max over ranks) [MB]."""
    out: list[MinimizeStats] = []
    memory, pending = float("nan"), None
    with open(log, errors="replace") as f:
        for line in f:
            m = _MEMORY.search(line)
            if m:
                memory = float(m.group(3))
                continue
            m = _LOOP.search(line)
            if m:
                pending = (float(m.group(1)), int(m.group(2)))
                continue
            m = _ITERS.search(line)
            if m and pending is not None:
                out.append(MinimizeStats(int(m.group(1)), int(m.group(2)), pending[0],
                                         pending[1], memory))
                pending = None
    return out


@dataclass
class CostModel:
    """Fitted coefficients of the model in the module docstring (times in s, memory in MB)."""

    a: float
    b: float
    c: float
    e: float
    q: float
    m0: float
    m1: float

    def time_per_evaluation(self, cells: float, ranks: int) -> float:
        """Seconds per force evaluation of `cells` cells on `ranks` ranks."""
        n = cells / ranks
        return self.a * n + self.b * n ** (2.0 / 3.0) + self.c

    def evaluations_per_increment(self, extent: float) -> float:
        """Force evaluations of one increment; `extent`: largest in-plane extent [um]."""
        return self.e * extent ** self.q

    def memory_per_rank(self, cells: float, ranks: int) -> float:
        """MB per rank."""
        return self.m0 + self.m1 * cells / ranks


def network_time(ranks: int, latency_s: float, neighbours: int = 6,
                 reductions: int = 3) -> float:
    """Seconds of network latency per force evaluation on `ranks` ranks (module docstring):
    a forward and a reverse exchange with `neighbours` subdomains and `reductions`
    all-reduces of log2(ranks) steps, each message `latency_s`; 0 on one rank."""
    if ranks < 1 or latency_s < 0:
        raise ValueError(f"ranks = {ranks} must be >= 1 and latency_s = {latency_s} >= 0")
    if ranks == 1:
        return 0.0
    return latency_s * (2 * neighbours + reductions * math.log2(ranks))


def fit_cost_model(cells: np.ndarray, ranks: np.ndarray, t_eval: np.ndarray,
                   extent: np.ndarray, evals_per_increment: np.ndarray,
                   memory_mb: np.ndarray) -> CostModel:
    """Least-squares fit of :class:`CostModel` to measured runs.

    t_eval is fitted with relative weights (each run's time counts by its relative error),
    the coefficients kept non-negative (scipy's nnls); the evaluations as a power law in log
    space over the runs' extents; memory as a straight line in N / P.
    """
    from scipy.optimize import nnls

    cells, ranks = np.asarray(cells, float), np.asarray(ranks, float)
    t_eval = np.asarray(t_eval, float)
    n = cells / ranks
    design = np.column_stack([n, n ** (2.0 / 3.0), np.ones_like(n)]) / t_eval[:, None]
    (a, b, c), _ = nnls(design, np.ones_like(n))
    q, log_e = np.polyfit(np.log(extent), np.log(evals_per_increment), 1)
    m1, m0 = np.polyfit(n, np.asarray(memory_mb, float), 1)
    return CostModel(float(a), float(b), float(c), float(np.exp(log_e)), float(q), float(m0),
                     float(m1))
