"""What the protocols measure, as numpy functions of the cell positions.

These are the definitions the decks use (``inputs/protocols/uniaxial/grips.in`` and
``measure.in``), written once more in numpy so that an analysis of a trajectory
(:class:`tunica.trajectory.StretchAnalysis`) measures exactly what the deck reported; the tests
compare the two on the same run. Lengths in um.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

AXES = {"x": 0, "y": 1, "z": 2}
#: the axis each pull direction runs along, and the lateral in-plane axis (doc/conventions.md)
PULL = {"circumferential": ("y", "x"), "axial": ("x", "y")}


def grips(positions: np.ndarray, pull: str, grip: float) -> tuple[np.ndarray, np.ndarray]:
    """The grips of a uniaxial stretch (grips.in): the cells whose centre lies within `grip`
    of the outermost cell centre at each end along the `pull` axis.

    Returns
    -------
    low, high : (N,) bool arrays
    """
    p = np.asarray(positions, float)[:, AXES[pull]]
    return p <= p.min() + grip, p >= p.max() - grip


@dataclass
class Uniaxial:
    """The measured state of a uniaxially stretched strip (measure.in).

    Attributes (um, um^2)
    ----------
    length : distance L between the grips' centroids along the pull
    mid : the mid-plane between them (position along the pull)
    slab : (N,) bool, the cells within slab/2 of the mid-plane
    extent_lateral : extent of the slab's centres along the lateral in-plane axis + 2R
    extent_radial : extent of the slab's centres along z + 2R
    area : extent_lateral x extent_radial, the deformed cross-section A
    """

    length: float
    mid: float
    slab: np.ndarray
    extent_lateral: float
    extent_radial: float
    area: float


def uniaxial(positions: np.ndarray, pull: str, lateral: str, grip_low: np.ndarray,
             grip_high: np.ndarray, slab: float, radius: float,
             mass: np.ndarray | None = None) -> Uniaxial:
    """Measure a strip as measure.in does.

    Parameters
    ----------
    positions : (N, 3) array
        Cell centres [um].
    pull, lateral : {"x", "y"}
        The pull axis and the lateral in-plane axis.
    grip_low, grip_high : (N,) bool arrays
        The grips (fixed at the relaxed state: :func:`grips`).
    slab : float
        Thickness of the mid-length slab [um].
    radius : float
        Cell radius R [um] (the extents add 2R).
    mass : (N,) array, optional
        Cell masses: the grip centroids are centres of mass (LAMMPS xcm()); equal masses by
        default.
    """
    x = np.asarray(positions, float)
    p, q = AXES[pull], AXES[lateral]
    w = np.ones(len(x)) if mass is None else np.asarray(mass, float)
    c_lo = np.average(x[grip_low, p], weights=w[grip_low])
    c_hi = np.average(x[grip_high, p], weights=w[grip_high])
    mid = 0.5 * (c_lo + c_hi)
    in_slab = np.abs(x[:, p] - mid) <= 0.5 * slab
    if not in_slab.any():
        raise ValueError(f"slab = {slab} um holds no cell")
    ext_q = float(np.ptp(x[in_slab, q]) + 2.0 * radius)
    ext_z = float(np.ptp(x[in_slab, 2]) + 2.0 * radius)
    return Uniaxial(length=float(c_hi - c_lo), mid=float(mid), slab=in_slab,
                    extent_lateral=ext_q, extent_radial=ext_z, area=ext_q * ext_z)
