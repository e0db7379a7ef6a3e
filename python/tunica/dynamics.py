"""Over-damped dynamics, b dX/dt + grad U(X) = 0 (paper eq. 2.9): the stable time step and its
references (inputs/protocols/dynamics, doc/scenes_dynamics.md).

Linearised about a configuration, every mode of stiffness lambda (an eigenvalue of the Hessian
H of the potential energy) obeys b dq/dt = -lambda q. The two integrators of the protocol are
stable for

* explicit Euler (``fix brownian ... rng none gamma_t b``): dt < 2 b / lambda_max,
  :func:`euler_dt_limit`;
* velocity Verlet with a linear drag (``fix nve`` + ``fix viscous b``, mass m): the drag is
  applied with the half-step velocity, so each mode is the leapfrog map
  u' = (1 - dt b / m) u - (dt lambda / m) q, q' = q + dt u', stable for
  lambda dt^2 + 2 b dt - 4 m < 0, i.e. dt < (sqrt(b^2 + 4 m lambda) - b) / lambda,
  :func:`viscous_dt_limit` (-> 2 m / b when m lambda << b^2, -> 2 sqrt(m / lambda) when
  m lambda >> b^2: a drag integrated explicitly cannot have m / b << dt).

lambda_max is bounded from above by Gershgorin's theorem (:func:`gershgorin_rows`, the same
sum as ``compute tunica/stiffness``), and computed exactly from a finite-difference Hessian of
the forces (:func:`hessian_fd`) for the tests.

Units are those of the decks (units micro): um, us, nN; stiffness nN/um, damping b nN us/um,
mass pg.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any, Callable

import numpy as np


def euler_dt_limit(lam: float, damping: float) -> float:
    """Largest stable time step of explicit Euler, b dX/dt = F: 2 b / lambda.

    Parameters
    ----------
    lam : float
        Largest stiffness eigenvalue (or a bound of it) [nN/um].
    damping : float
        b [nN us/um].

    Returns
    -------
    float
        The time step [us] above which the stiffest mode grows.
    """
    return 2.0 * damping / lam


def viscous_dt_limit(lam: float, damping: float, mass: float) -> float:
    """Largest stable time step of velocity Verlet with the drag -b v (fix nve + fix viscous):
    (sqrt(b^2 + 4 m lambda) - b) / lambda (module docstring).

    Parameters
    ----------
    lam : float
        Stiffness eigenvalue [nN/um]; the limit decreases with it, so a bound on lambda_max
        gives a safe step (and lam -> 0 gives 2 m / b, the limit of the drag alone).
    damping : float
        b [nN us/um].
    mass : float
        m [pg].

    Returns
    -------
    float
        The time step [us] above which the mode grows.
    """
    return (math.sqrt(damping * damping + 4.0 * mass * lam) - damping) / lam


def viscous_mass(lam: float, damping: float, inertia: float) -> float:
    """Mass [pg] for fix nve + fix viscous with inertia number m lambda / b^2 = `inertia` at the
    stiffness `lam` [nN/um] (0.25: the stiffest mode critically damped, every softer mode
    over-damped)."""
    return inertia * damping * damping / lam


def viscous_dt_factor(inertia: float) -> float:
    """The viscous time-step limit in units of the Euler one, 2 b / lambda, at inertia number
    c = m lambda / b^2: (sqrt(1 + 4 c) - 1) / 2 (0.207 at c = 0.25, 1 at c = 2)."""
    return 0.5 * (math.sqrt(1.0 + 4.0 * inertia) - 1.0)


def amplification(lam: float, dt: float, damping: float, mass: float | None = None) -> float:
    """Spectral radius of one step for a mode of stiffness `lam`: Euler (mass None) |1 - dt
    lambda / b|; Verlet + drag the largest |root| of z^2 - T z + D, T = 2 - k - beta,
    D = 1 - beta, k = lambda dt^2 / m, beta = b dt / m. Above 1 the mode grows."""
    if mass is None:
        return abs(1.0 - dt * lam / damping)
    k, beta = lam * dt * dt / mass, damping * dt / mass
    return float(max(abs(np.roots([1.0, -(2.0 - k - beta), 1.0 - beta]))))


# ------------------------------------------------------------------ Gershgorin bound
def blocks(delta: np.ndarray, force: np.ndarray, dfdr: np.ndarray) -> np.ndarray:
    """3 x 3 stiffness blocks K = k e e^T + g (I - e e^T) of central interactions, k = -dF/dr,
    g = -F/r, e = delta / r (F > 0 repulsive, delta = x_i - x_j [um]): (n, 3, 3) [nN/um]."""
    delta = np.asarray(delta, float).reshape(-1, 3)
    r = np.linalg.norm(delta, axis=1)
    e = delta / r[:, None]
    k = -np.asarray(dfdr, float)
    g = -np.asarray(force, float) / r
    eye = np.eye(3)[None]
    return (k - g)[:, None, None] * e[:, :, None] * e[:, None, :] + g[:, None, None] * eye


def gershgorin_rows(n_atoms: int, i: np.ndarray, j: np.ndarray, delta: np.ndarray,
                    force: np.ndarray, dfdr: np.ndarray) -> np.ndarray:
    """Per-atom Gershgorin bound [nN/um] of the Hessian assembled from central interactions
    (i, j) (each interaction its own block, as ``compute tunica/stiffness`` sums them): for
    every atom the largest over its three rows of sum_b |H_ii,ab| + sum_j sum_b |K_ij,ab|."""
    K = blocks(delta, force, dfdr)
    i, j = np.asarray(i, int), np.asarray(j, int)
    diag = np.zeros((n_atoms, 3, 3))
    off = np.zeros((n_atoms, 3))
    np.add.at(diag, i, K)
    np.add.at(diag, j, K)
    rows = np.abs(K).sum(axis=2)
    np.add.at(off, i, rows)
    np.add.at(off, j, rows)
    return (np.abs(diag).sum(axis=2) + off).max(axis=1)


def gershgorin_matrix(H: np.ndarray) -> float:
    """Gershgorin bound of a symmetric matrix: the largest absolute row sum."""
    return float(np.abs(H).sum(axis=1).max())


def central_difference(fun: Callable[[float], float], r: float, rel: float = 1e-6) -> float:
    """dF/dr by a central difference at r (1 +- rel), as compute tunica/stiffness takes it."""
    return (fun(r * (1.0 + rel)) - fun(r * (1.0 - rel))) / (2.0 * rel * r)


@dataclass
class Interactions:
    """Central interactions of a configuration: atom indices i, j (0-based), delta = x_i - x_j
    [um], force F (> 0 repulsive) [nN] and dF/dr [nN/um] at the current distance."""

    i: np.ndarray
    j: np.ndarray
    delta: np.ndarray
    force: np.ndarray
    dfdr: np.ndarray

    def rows(self, n_atoms: int) -> np.ndarray:
        """Per-atom Gershgorin bounds (:func:`gershgorin_rows`)."""
        return gershgorin_rows(n_atoms, self.i, self.j, self.delta, self.force, self.dfdr)


def tunica_interactions(x: np.ndarray, radius: np.ndarray, xref: np.ndarray, bonds: np.ndarray,
                        params: dict[str, float], contact: str = "neohookean",
                        circumferential: tuple[float, float, float] = (0.0, 1.0, 0.0),
                        zcont: float = 0.95) -> Interactions:
    """The interactions of a flat strip with a wmlc + contact model (Table 3 names: C_c, C_x,
    kBT_c, kBT_x, lmax_c, lmax_x), from the plugin's force laws (tunica.laws): every pair of
    overlapping cells (contact) and every bond (wlc), each coefficient interpolated by
    |cos alpha| of the reference pair vector to the fixed circumferential axis. An independent
    assembly of what compute tunica/stiffness sums (used by the tests)."""
    from scipy.spatial import cKDTree

    from . import laws

    x = np.asarray(x, float)
    xref = np.asarray(xref, float)
    radius = np.asarray(radius, float)
    axis = np.asarray(circumferential, float) / np.linalg.norm(circumferential)

    def weight(a: int, b: int) -> float:
        d = xref[b] - xref[a]
        return abs(d @ axis) / np.linalg.norm(d)

    def interp(name: str, w: float) -> float:
        return params[f"{name}_x"] + (params[f"{name}_c"] - params[f"{name}_x"]) * w

    out: list[tuple[int, int, float, float]] = []
    pairs = cKDTree(x).query_pairs(2.0 * radius.max() * 1.0001, output_type="ndarray")
    for a, b in pairs:
        ra, rb = radius[a], radius[b]
        r = np.linalg.norm(x[a] - x[b])
        if r >= ra + rb:
            continue
        c = interp("C", weight(a, b))

        def f(s: float) -> float:
            return laws.contact(contact, s, ra, rb, c)[0]

        out.append((a, b, f(r), central_difference(f, r)))
    for a, b in np.asarray(bonds, int).reshape(-1, 2):
        w = weight(a, b)
        lmax = interp("lmax", w) * (radius[a] + radius[b])
        kbt = interp("kBT", w)
        r = np.linalg.norm(x[a] - x[b])

        def f(s: float) -> float:
            return laws.wlc(s, lmax, kbt, zcont)[0]

        out.append((a, b, f(r), central_difference(f, r)))
    arr = np.array(out, dtype=float).reshape(-1, 4)
    i, j = arr[:, 0].astype(int), arr[:, 1].astype(int)
    return Interactions(i, j, x[i] - x[j], arr[:, 2], arr[:, 3])


# ------------------------------------------------------------------ exact lambda_max
def _by_id(lmp: Any, name: str) -> np.ndarray:
    ids = np.asarray(lmp.numpy.extract_atom("id")).copy()
    n = lmp.extract_setting("nlocal")
    arr = np.asarray(lmp.numpy.extract_atom(name))[:n]
    out = np.empty_like(arr)
    out[ids[:n] - 1] = arr
    return out


def hessian_fd(lmp: Any, h: float = 1e-4, atoms: np.ndarray | None = None) -> np.ndarray:
    """Hessian of the potential energy [nN/um] of a LAMMPS instance by central differences of
    its forces, each coordinate of each atom moved by +-h [um] (``set atom``); symmetrised.
    `atoms` (0-based, atom ID - 1) restricts it to those rows and columns (default: all)."""
    n = lmp.get_natoms()
    atoms = np.arange(n) if atoms is None else np.asarray(atoms, int)
    lmp.command("run 0 post no")
    x0 = _by_id(lmp, "x")
    m = len(atoms)
    H = np.zeros((3 * m, 3 * m))
    for col, a in enumerate(atoms):
        for k, name in enumerate("xyz"):
            fs = []
            for s in (+h, -h):
                lmp.command(f"set atom {a + 1} {name} {float(x0[a, k] + s)!r}")
                lmp.command("run 0 post no")
                fs.append(_by_id(lmp, "f")[atoms].reshape(-1))
            lmp.command(f"set atom {a + 1} {name} {float(x0[a, k])!r}")
            H[:, 3 * col + k] = -(fs[0] - fs[1]) / (2.0 * h)
    lmp.command("run 0 post no")
    return 0.5 * (H + H.T)


def lambda_max(H: np.ndarray) -> float:
    """Largest eigenvalue of a symmetric matrix."""
    return float(np.linalg.eigvalsh(H)[-1])
