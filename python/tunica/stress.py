"""Per-cell stress: from LAMMPS ``compute stress/atom`` to cylindrical components.

``compute stress/atom`` gives, per atom, S_ab = -W_ab (minus the per-atom virial
W_ab = 1/2 sum over its pairs and bonds of r_a F_b; no kinetic term with ``NULL virial``) in
units of pressure x volume (kPa um^3 in ``units micro``), as six components xx yy zz xy xz yz.
That is the negative of the per-atom pressure tensor times a volume, i.e. a stress x volume
with tension positive (a stretched bond pulls its ends together: W_xx = -f L / 2 < 0, S_xx > 0).
The per-cell stress is therefore ``sigma_i = S_i / V_i`` with V_i a volume per cell; summed over
a region of the tissue, ``sum_i S_i / V`` is the mean virial stress of the region.

Volume per cell: the hexagonal close-packed lattice has ``4 sqrt(2) R^3`` per site (packing
fraction 0.74), the default of :func:`cell_volume`: the tissue volume each cell stands for in
the generated lattice.

Cylindrical components about an axis n through a point p, per cell at position x:
e_r = the unit vector of (x - p) without its component along n, e_theta = n x e_r, e_z = n,
and ``sigma_ab = e_a . sigma . e_b`` (:func:`cylindrical`).
"""

from __future__ import annotations

import math

import numpy as np

#: order of the six components of compute stress/atom (and of the tensors here)
VOIGT = ("xx", "yy", "zz", "xy", "xz", "yz")
#: order of the six cylindrical components returned by :func:`cylindrical`
CYLINDRICAL = ("rr", "tt", "zz", "rt", "rz", "tz")


def cell_volume(radius: float | np.ndarray) -> float | np.ndarray:
    """Volume per cell of an HCP lattice of spheres of radius R touching at 2R: 4 sqrt(2) R^3
    [um^3]."""
    return 4.0 * math.sqrt(2.0) * np.asarray(radius, dtype=float) ** 3


def per_cell_stress(stress_atom: np.ndarray, volume: float | np.ndarray) -> np.ndarray:
    """Per-cell stress [kPa] (tension positive), (N, 6) in ``VOIGT`` order, from compute
    stress/atom (N, 6) [kPa um^3] and the cell volume(s) [um^3]: sigma = S / V."""
    s = np.asarray(stress_atom, dtype=float).reshape(-1, 6)
    v = np.asarray(volume, dtype=float)
    if np.any(~(v > 0)):
        raise ValueError("cell volume must be positive")
    return s / (v[:, None] if v.ndim else v)


def tensor(voigt: np.ndarray) -> np.ndarray:
    """(N, 6) components in ``VOIGT`` order -> (N, 3, 3) symmetric tensors."""
    v = np.asarray(voigt, dtype=float).reshape(-1, 6)
    t = np.empty((len(v), 3, 3))
    for a, (i, j) in enumerate(((0, 0), (1, 1), (2, 2), (0, 1), (0, 2), (1, 2))):
        t[:, i, j] = t[:, j, i] = v[:, a]
    return t


def cylindrical_basis(positions: np.ndarray, axis=(1.0, 0.0, 0.0), centre=(0.0, 0.0, 0.0)
                      ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Unit vectors e_r, e_theta, e_z (each (N, 3)) at `positions` about the line through
    `centre` along `axis`. A point on the axis has no e_r: ValueError."""
    n = np.asarray(axis, dtype=float)
    norm = np.linalg.norm(n)
    if not norm > 0:
        raise ValueError(f"axis = {axis!r} must be a non-zero vector")
    n = n / norm
    rel = np.asarray(positions, dtype=float).reshape(-1, 3) - np.asarray(centre, dtype=float)
    radial = rel - np.outer(rel @ n, n)
    r = np.linalg.norm(radial, axis=1)
    if np.any(r <= 1e-12 * max(1.0, float(np.abs(rel).max(initial=0.0)))):
        raise ValueError("a position lies on the axis: its radial direction is undefined")
    e_r = radial / r[:, None]
    e_t = np.cross(np.broadcast_to(n, e_r.shape), e_r)
    return e_r, e_t, np.broadcast_to(n, e_r.shape).copy()


def cylindrical(voigt: np.ndarray, positions: np.ndarray, axis=(1.0, 0.0, 0.0),
                centre=(0.0, 0.0, 0.0)) -> np.ndarray:
    """Cylindrical components of symmetric tensors at `positions`.

    Parameters
    ----------
    voigt : (N, 6) array
        Cartesian components in ``VOIGT`` order (xx yy zz xy xz yz), any unit.
    positions : (N, 3) array
        Where each tensor sits [um].
    axis, centre : 3-vectors
        The cylinder axis direction and a point on it (default: the x axis, as for
        :func:`tunica.lattice.tube`).

    Returns
    -------
    (N, 6) array
        rr, tt (circumferential), zz (axial), rt, rz, tz, same unit as `voigt`.
    """
    t = tensor(voigt)
    e_r, e_t, e_z = cylindrical_basis(positions, axis, centre)
    if len(e_r) != len(t):
        raise ValueError(f"{len(t)} tensors but {len(e_r)} positions")

    def comp(a: np.ndarray, b: np.ndarray) -> np.ndarray:
        return np.einsum("ni,nij,nj->n", a, t, b)

    return np.column_stack([comp(e_r, e_r), comp(e_t, e_t), comp(e_z, e_z),
                            comp(e_r, e_t), comp(e_r, e_z), comp(e_t, e_z)])


def hoop(voigt: np.ndarray, positions: np.ndarray, axis=(1.0, 0.0, 0.0),
         centre=(0.0, 0.0, 0.0)) -> np.ndarray:
    """Circumferential component sigma_theta_theta only, (N,) (see :func:`cylindrical`)."""
    return cylindrical(voigt, positions, axis, centre)[:, 1]
