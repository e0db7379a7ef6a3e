"""Hexagonal close-packed (HCP) lattices of spherical cells and LAMMPS data files.

Geometries (axes as in ``doc/conventions.md``; lengths in um):

- ``strip``: flat sample, x axial, y circumferential, z radial (layers stacked along z).
- ``ring``: ring or ring segment about the x axis, made by bending planar HCP layers around it.
- ``tube``: closed tube about the x axis (a ring without cut, of a given axial length).

All lattices are built from the same planar layer: a triangular lattice with nearest-neighbour
distance 2R and one lattice row along the circumferential direction, so in-layer neighbours sit
at 0, 60, 120, ... degrees from the circumferential axis; layers are ``layer_spacing(R)`` =
2R sqrt(2/3) apart with ABAB (hcp, not fcc) stacking: odd layers are shifted by
(R/sqrt(3) axially, R circumferentially) onto the hollow sites of the even layers.

Static bonds join every pair of touching cells (centre distance <= (Ri + Rj)(1 + tol)).

Data files of lattices are written by :func:`tunica.formats.write_data`, for
``atom_style bpm/sphere``, ``units micro``, with the reference configuration and layer index in
a ``Reference`` section read into ``fix Reference`` (``inputs/system/cells.in``).
"""

from __future__ import annotations

import math
import os
import tempfile
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from scipy.spatial import cKDTree

GEOMETRIES = ("strip", "ring", "tube")
STRIP_TOL = 1e-6  # relative bond tolerance of the exact planar lattice
BENT_TOL = 0.03  # default relative bond tolerance of bent lattices (ring, tube)
DEFAULT_PAD = 0.5  # box padding on each side, as a fraction of the sample extent
MIN_PAD_RADII = 4.0  # ... but at least this many cell radii
FIT_EPS = 1e-9  # relative slack when deciding whether cells fit in a length
REFERENCE_FIX = "Reference"
#: largest lattice made without asking (cells); about 1 KiB of memory per cell while building
MAX_CELLS = 2_000_000
BYTES_PER_CELL = 1024


# --------------------------------------------------------------------------------------------
# the lattice container
# --------------------------------------------------------------------------------------------
@dataclass
class Lattice:
    """Cells of a generated sample and their static bonds.

    Attributes
    ----------
    positions : (N, 3) float array
        Cell centres [um]; also the reference configuration.
    radius : (N,) float array
        Cell radii [um].
    layer : (N,) int array
        Radial layer index, 0 = inner (smallest z for a strip, smallest radius for ring/tube).
    bonds : (M, 2) int array
        0-based atom indices of bonded pairs, i < j, sorted.
    box : (3, 2) float array
        lo/hi of the simulation box per axis [um].
    geometry : str
        'strip', 'ring' or 'tube'.
    n_layers : int
        Number of radial layers.
    atom_type, bond_type : (N,), (M,) int arrays
        LAMMPS types, default 1.
    axis, centre : (3,) float arrays or None
        Vessel axis direction and a point on it (ring/tube only; x axis through the origin).
    layer_radii : (n_layers,) float array or None
        Radius of each layer's cell centres [um] (ring/tube only).
    angle : float or None
        Angular extent [deg] (ring/tube only).
    cut : bool
        True if the lattice is open circumferentially (ring segment, or full ring with a cut
        at angle 0); no bond crosses the cut.
    tol : float
        Relative bond tolerance used by :func:`find_bonds`.
    params : dict
        Generation parameters.
    """

    positions: np.ndarray
    radius: np.ndarray
    layer: np.ndarray
    bonds: np.ndarray
    box: np.ndarray
    geometry: str
    n_layers: int
    atom_type: np.ndarray | None = None
    bond_type: np.ndarray | None = None
    axis: np.ndarray | None = None
    centre: np.ndarray | None = None
    layer_radii: np.ndarray | None = None
    angle: float | None = None
    cut: bool = False
    tol: float = STRIP_TOL
    params: dict[str, Any] = field(default_factory=dict)

    def __post_init__(self) -> None:
        self.positions = np.asarray(self.positions, dtype=float).reshape(-1, 3)
        n = len(self.positions)
        self.radius = np.broadcast_to(np.asarray(self.radius, dtype=float), (n,)).copy()
        self.layer = np.asarray(self.layer, dtype=np.int64).reshape(n)
        self.bonds = np.asarray(self.bonds, dtype=np.int64).reshape(-1, 2)
        self.box = np.asarray(self.box, dtype=float).reshape(3, 2)
        self.atom_type = _types(self.atom_type, n)
        self.bond_type = _types(self.bond_type, len(self.bonds))
        if self.geometry not in GEOMETRIES:
            raise ValueError(f"geometry = {self.geometry!r} is not one of {GEOMETRIES}")

    @property
    def n_atoms(self) -> int:
        """Number of cells."""
        return len(self.positions)

    @property
    def n_bonds(self) -> int:
        """Number of static bonds."""
        return len(self.bonds)


def _types(values: np.ndarray | None, n: int) -> np.ndarray:
    """Type array of length n (default all 1), checked to be >= 1."""
    if values is None:
        return np.ones(n, dtype=np.int64)
    out = np.asarray(values, dtype=np.int64).reshape(n)
    if n and out.min() < 1:
        raise ValueError(f"types must be >= 1, got {out.min()}")
    return out


# --------------------------------------------------------------------------------------------
# validation and counting
# --------------------------------------------------------------------------------------------
def _as_float(name: str, value: Any) -> float:
    """float(value), or ValueError naming the parameter."""
    try:
        return float(value)
    except (TypeError, ValueError):
        raise ValueError(f"{name} = {value!r} is not a number") from None


def _check_positive(name: str, value: Any, unit: str = "um") -> float:
    """Return value as float if finite and > 0, else raise ValueError naming it."""
    v = _as_float(name, value)
    if not math.isfinite(v) or v <= 0.0:
        raise ValueError(f"{name} = {value} {unit} must be a positive finite number")
    return v


def _check_bool(name: str, value: Any) -> bool:
    """A flag given as True or False; anything else (e.g. the string "false") is an error."""
    if isinstance(value, (bool, np.bool_)):
        return bool(value)
    raise TypeError(f"{name} = {value!r} must be True or False")


def _check_size(count: float, max_cells: int | None) -> None:
    """Refuse a lattice of about `count` cells above `max_cells` (default MAX_CELLS) before it
    is built, with its memory estimate."""
    limit = MAX_CELLS if max_cells is None else max_cells
    if not (isinstance(limit, (int, np.integer)) and not isinstance(limit, bool) and limit > 0):
        raise ValueError(f"max_cells = {max_cells!r} must be a positive integer")
    if not count <= limit:
        gib = count * BYTES_PER_CELL / 2**30
        raise ValueError(f"the sample would have about {count:.3g} cells ({gib:.3g} GiB to "
                         f"build), above max_cells = {limit}; raise max_cells "
                         f"(--max-cells) if this machine has the memory")


def _check_range(name: str, value: Any, lo: float, hi: float) -> float:
    """Return value as float if finite and lo <= value < hi, else raise ValueError."""
    v = _as_float(name, value)
    if not (math.isfinite(v) and lo <= v < hi):
        raise ValueError(f"{name} = {value} must be finite and in [{lo}, {hi})")
    return v


def layer_spacing(radius: float) -> float:
    """Distance between HCP layers, 2R sqrt(2/3) [um]."""
    return 2.0 * radius * math.sqrt(2.0 / 3.0)


def row_spacing(radius: float) -> float:
    """Distance between neighbouring in-layer lattice rows, sqrt(3) R [um]."""
    return math.sqrt(3.0) * radius


def fit_count(extent: float, spacing: float, diameter: float) -> int:
    """Number n of cells with centre spacing `spacing` that fit fully in `extent`.

    n is the largest integer with (n - 1) * spacing + diameter <= extent (relative slack
    ``FIT_EPS``); 0 if not even one cell fits. All arguments in um.
    """
    free = (extent * (1.0 + FIT_EPS) - diameter) / spacing
    return int(math.floor(free)) + 1 if free >= 0.0 else 0


def _n_layers(thickness: float, radius: float) -> int:
    """Number of HCP layers fitting in `thickness` (at least two, else ValueError)."""
    d = 2.0 * radius
    dz = layer_spacing(radius)
    n = fit_count(thickness, dz, d)
    if n < 1:
        raise ValueError(
            f"thickness = {thickness:g} um is smaller than one cell diameter ({d:g} um, "
            f"radius = {radius:g} um)")
    if n < 2:
        raise ValueError(f"thickness = {thickness:g} um fits only one layer of cells; two "
                         f"layers need at least {d + dz:.4g} um (radius = {radius:g} um)")
    return n


def _check_length(name: str, value: float, radius: float, needed: float) -> None:
    """Raise ValueError if `value` [um] is below one cell diameter or below `needed`."""
    d = 2.0 * radius
    if value < d * (1.0 - FIT_EPS):
        raise ValueError(f"{name} = {value:g} um is smaller than one cell diameter ({d:g} um, "
                         f"radius = {radius:g} um)")
    if value < needed * (1.0 - FIT_EPS):
        raise ValueError(f"{name} = {value:g} um is too small for one cell in every lattice row"
                         f" of every layer (needs at least {needed:.4g} um for radius = "
                         f"{radius:g} um)")


# --------------------------------------------------------------------------------------------
# the planar HCP lattice in lattice coordinates
# --------------------------------------------------------------------------------------------
def _planar_sites(length: float, radius: float, u_lo: np.ndarray, u_hi: np.ndarray
                  ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Sites of stacked planar HCP layers in lattice coordinates.

    Rows run along the circumferential coordinate u (in units of the in-row spacing) and are
    sqrt(3) R apart along x. Row i of layer k sits at x = R + b_k R/sqrt(3) + i sqrt(3) R
    (b_k = k mod 2) and holds the sites u = j + c with c = ((i + b_k) / 2) mod 1, j integer,
    u_lo[k] <= u <= u_hi[k]; rows are kept while the cell fits in [0, length].

    Parameters
    ----------
    length : float
        Axial extent the cells must fit in [um].
    radius : float
        Cell radius R [um].
    u_lo, u_hi : (n_layers,) float arrays
        Inclusive bounds of u per layer.

    Returns
    -------
    x : (N,) float array
        Axial coordinate [um].
    u : (N,) float array
        Circumferential lattice coordinate (multiples of 1/2).
    k : (N,) int array
        Layer index.
    """
    n_layers = len(u_lo)
    hx = row_spacing(radius)
    layers = np.arange(n_layers)
    b = layers % 2
    dx = b * radius / math.sqrt(3.0)
    n_rows = np.array([fit_count(length - s, hx, 2.0 * radius) for s in dx])
    k = np.repeat(layers, n_rows)
    i = np.concatenate([np.arange(n) for n in n_rows])
    c = 0.5 * ((i + b[k]) % 2)
    eps = 1e-9
    j_lo = np.ceil(u_lo[k] - c - eps).astype(np.int64)
    j_hi = np.floor(u_hi[k] - c + eps).astype(np.int64)
    per_row = np.maximum(j_hi - j_lo + 1, 0)
    row = np.repeat(np.arange(len(k)), per_row)
    first = np.cumsum(per_row) - per_row
    j = j_lo[row] + np.arange(len(row)) - first[row]
    x = radius + dx[k[row]] + i[row] * hx
    return x, j + c[row], k[row]


def _box(positions: np.ndarray, radius: np.ndarray, pad: float) -> np.ndarray:
    """Box around the spheres, padded on each side by max(pad * extent, MIN_PAD_RADII * R)."""
    lo = (positions - radius[:, None]).min(axis=0)
    hi = (positions + radius[:, None]).max(axis=0)
    margin = np.maximum(pad * (hi - lo), MIN_PAD_RADII * radius.max())
    return np.column_stack([lo - margin, hi + margin])


def _centre_bbox(positions: np.ndarray, axes: list[int]) -> np.ndarray:
    """Shift positions so the bounding box of the centres is centred on 0 along `axes`."""
    out = positions.copy()
    mid = 0.5 * (out.min(axis=0) + out.max(axis=0))
    out[:, axes] -= mid[axes]
    return out


# --------------------------------------------------------------------------------------------
# bonds
# --------------------------------------------------------------------------------------------
def find_bonds(positions: np.ndarray, radius: np.ndarray | float, tol: float,
               period: np.ndarray | None = None) -> np.ndarray:
    """Pairs of touching cells.

    Parameters
    ----------
    positions : (N, 3) float array
        Cell centres [um].
    radius : (N,) float array or float
        Cell radii [um].
    tol : float
        Relative tolerance: a pair is bonded if its centre distance is <= (Ri + Rj)(1 + tol).
    period : (3,) float array, optional
        Periodic box lengths, 0 for a non-periodic axis: pairs across a periodic boundary count
        (minimum image).

    Returns
    -------
    (M, 2) int array
        0-based indices i < j, sorted lexicographically.
    """
    positions = np.asarray(positions, dtype=float).reshape(-1, 3)
    radius = np.broadcast_to(np.asarray(radius, dtype=float), (len(positions),))
    if len(positions) < 2:
        return np.zeros((0, 2), dtype=np.int64)
    reach = 2.0 * radius.max() * (1.0 + tol)
    period = np.zeros(3) if period is None else np.asarray(period, dtype=float)
    if np.any(period > 0):
        # the tree wraps every axis: the non-periodic ones get a period far beyond the sample
        span = np.ptp(positions, axis=0) + 4.0 * reach
        box = np.where(period > 0, period, 1e3 * span.max())
        lo = positions.min(axis=0)
        tree = cKDTree(np.mod(positions - lo, box), boxsize=box)
    else:
        tree = cKDTree(positions)
    pairs = tree.query_pairs(reach, output_type="ndarray").astype(np.int64)
    pairs = np.sort(pairs.reshape(-1, 2), axis=1)
    delta = positions[pairs[:, 0]] - positions[pairs[:, 1]]
    periodic = period > 0
    delta[:, periodic] -= period[periodic] * np.round(delta[:, periodic] / period[periodic])
    dist = np.linalg.norm(delta, axis=1)
    pairs = pairs[dist <= (radius[pairs[:, 0]] + radius[pairs[:, 1]]) * (1.0 + tol)]
    return pairs[np.lexsort((pairs[:, 1], pairs[:, 0]))]


def bond_lengths(lattice: Lattice) -> np.ndarray:
    """Centre distance of every bond [um]."""
    p = lattice.positions
    return np.linalg.norm(p[lattice.bonds[:, 1]] - p[lattice.bonds[:, 0]], axis=1)


def neighbour_counts(lattice: Lattice) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Bonded neighbours of each cell in its own layer, the layer above and the layer below.

    Returns
    -------
    same, up, down : (N,) int arrays
        up counts neighbours in layer + 1 (outward), down in layer - 1.
    """
    n = lattice.n_atoms
    i, j = lattice.bonds.T
    dl = lattice.layer[j] - lattice.layer[i]

    def count(mask_i: np.ndarray, mask_j: np.ndarray) -> np.ndarray:
        return (np.bincount(i[mask_i], minlength=n) + np.bincount(j[mask_j], minlength=n))

    return count(dl == 0, dl == 0), count(dl == 1, dl == -1), count(dl == -1, dl == 1)


def coordination(lattice: Lattice) -> np.ndarray:
    """Number of bonds of each cell."""
    return np.bincount(lattice.bonds.ravel(), minlength=lattice.n_atoms)


def polar_angle(positions: np.ndarray) -> np.ndarray:
    """Angle about the x axis, atan2(z, y), in [0, 2 pi) [rad]."""
    return np.mod(np.arctan2(positions[:, 2], positions[:, 1]), 2.0 * np.pi)


def crosses_cut(positions: np.ndarray, bonds: np.ndarray) -> np.ndarray:
    """True for bonds that cross the cut half-plane at angle 0 about the x axis."""
    theta = polar_angle(positions)
    return np.abs(theta[bonds[:, 0]] - theta[bonds[:, 1]]) > np.pi


def bulk_mask(lattice: Lattice, margin: float | None = None) -> np.ndarray:
    """Cells away from every free surface.

    A cell is in the bulk if it is not in the first or last layer and its centre is at least
    `margin` (default 2R) from the outermost cell centres of its own layer along the axial
    and (unless the lattice is closed circumferentially) the circumferential direction,
    measured as arc length on a ring or tube (a periodic strip has no surface along its
    periodic axis).
    """
    margin = 2.0 * lattice.radius.max() if margin is None else margin
    p, k = lattice.positions, lattice.layer
    inner = (k > 0) & (k < lattice.n_layers - 1)
    periodic = lattice.params.get("periodic") if lattice.geometry == "strip" else None
    surface = [p[:, 0]] if periodic != "x" else []  # a periodic axis has no free surface
    if lattice.geometry == "strip":
        if periodic != "y":
            surface.append(p[:, 1])
    elif lattice.cut:
        surface.append(np.hypot(p[:, 1], p[:, 2]) * polar_angle(p))
    slack = margin * (1.0 - FIT_EPS)
    for s in surface:
        lo = np.full(lattice.n_layers, np.inf)
        hi = np.full(lattice.n_layers, -np.inf)
        np.minimum.at(lo, k, s)
        np.maximum.at(hi, k, s)
        inner &= (s >= lo[k] + slack) & (s <= hi[k] - slack)
    return inner


def outer_layer_bonds(lattice: Lattice) -> np.ndarray:
    """True for the bonds within the outermost radial layer (both cells in layer
    ``n_layers - 1``: the largest z of a strip, the largest radius of a ring or tube; the
    adventitial side, doc/conventions.md)."""
    outer = lattice.layer == lattice.n_layers - 1
    return outer[lattice.bonds[:, 0]] & outer[lattice.bonds[:, 1]]


def _check_outer_bond_type(bond_type: Any) -> int | None:
    """None, or an integer >= 2; anything else is a ValueError naming the value."""
    if bond_type is None:
        return None
    if isinstance(bond_type, bool) or not isinstance(bond_type, (int, np.integer)) \
            or bond_type < 2:
        raise ValueError(f"outer_bond_type = {bond_type!r} must be an integer >= 2 (type 1 is "
                         f"the bonds of the other layers)")
    return int(bond_type)


def set_outer_bond_type(lattice: Lattice, bond_type: int | None) -> Lattice:
    """Give the bonds within the outermost layer their own bond type, in place.

    Parameters
    ----------
    lattice : Lattice
    bond_type : int or None
        The type of the outer-layer bonds (>= 2; the other bonds keep theirs, type 1 by
        default); None leaves the lattice as it is.

    Returns
    -------
    Lattice
        The same object.
    """
    if _check_outer_bond_type(bond_type) is None:
        return lattice
    lattice.bond_type = lattice.bond_type.copy()
    lattice.bond_type[outer_layer_bonds(lattice)] = int(bond_type)
    lattice.params["outer_bond_type"] = int(bond_type)
    return lattice


# --------------------------------------------------------------------------------------------
# geometries
# --------------------------------------------------------------------------------------------
def hcp_strip(length: float = 7210.0, width: float = 2810.0, thickness: float = 320.0,
              radius: float = 36.0, pad: float = DEFAULT_PAD,
              max_cells: int | None = None, periodic: str | None = None,
              outer_bond_type: int | None = None) -> Lattice:
    """Flat HCP strip: x axial (length), y circumferential (width), z radial (thickness).

    Every cell lies fully inside length x width x thickness: the layer count n is the largest
    with (n - 1) 2R sqrt(2/3) + 2R <= thickness (5 for the paper's 320 um and R = 36 um), and
    likewise for the rows along x and the cells of each row along y (rows alternate between
    two cell counts). The bounding box of the cell centres is centred on the origin. The box
    adds max(pad * extent, 4R) on each side of the spheres' extent along every axis, so with
    the default pad = 0.5 a stretch to 1 + 2 pad = 2 fits in a fixed (``f f f``) box. Bulk
    cells have exactly 12 bonds (6 in-layer, 3 up, 3 down), all of length 2R; bonds are found
    with tolerance ``STRIP_TOL``.

    Parameters
    ----------
    length, width, thickness : float
        Sample size [um].
    radius : float
        Cell radius R [um].
    pad : float
        Box padding as a fraction of the sample extent per side.
    max_cells : int, optional
        Refuse (ValueError, with the memory estimate) a sample of more cells than this
        (default ``MAX_CELLS``), before anything is allocated.
    periodic : {None, "x", "y"}
        An axis along which the strip is periodic (the representative sample of the stretch
        tests: a slice of an infinitely wide strip). Along x the lattice has an even number of
        rows, round(length / (2 sqrt(3) R)) x 2 (at least 2), and the box length is that
        number x sqrt(3) R; along y every row holds round(width / 2R) cells (at least 2) and
        the box is that number x 2R. Bonds cross the periodic boundary; the box is exact along
        the periodic axis, padded along the others.
    outer_bond_type : int, optional
        Bond type (>= 2) of the bonds within the outermost layer (the largest z, the
        adventitial face; :func:`set_outer_bond_type`), e.g. for the stronger outer layer of
        the residual-stress scenes (paper section 4.3). Default: every bond type 1.

    Returns
    -------
    Lattice
    """
    if periodic not in (None, "x", "y"):
        raise ValueError(f"periodic = {periodic!r} must be None, 'x' or 'y'")
    length = _check_positive("length", length)
    width = _check_positive("width", width)
    thickness = _check_positive("thickness", thickness)
    radius = _check_positive("radius", radius)
    pad = _check_range("pad", pad, 0.0, math.inf)
    _check_size(thickness / layer_spacing(radius) * length / row_spacing(radius)
                * width / (2 * radius), max_cells)
    _check_outer_bond_type(outer_bond_type)  # before building
    if periodic is not None:
        return set_outer_bond_type(_periodic_strip(periodic, length, width, thickness, radius,
                                                   pad), outer_bond_type)
    n_layers = _n_layers(thickness, radius)
    _check_length("length", length, radius, 2.0 * radius + radius / math.sqrt(3.0))
    _check_length("width", width, radius, 3.0 * radius)
    d = 2.0 * radius
    u_hi = np.full(n_layers, width / d - 0.5)
    x, u, k = _planar_sites(length, radius, np.full(n_layers, 0.5), u_hi)
    pos = _centre_bbox(np.column_stack([x, u * d, k * layer_spacing(radius)]), [0, 1, 2])
    radii = np.full(len(pos), radius)
    out = Lattice(positions=pos, radius=radii, layer=k, bonds=find_bonds(pos, radii, STRIP_TOL),
                  box=_box(pos, radii, pad), geometry="strip", n_layers=n_layers,
                  tol=STRIP_TOL,
                  params=dict(length=length, width=width, thickness=thickness, radius=radius,
                              pad=pad))
    return set_outer_bond_type(out, outer_bond_type)


def _periodic_strip(axis: str, length: float, width: float, thickness: float, radius: float,
                    pad: float) -> Lattice:
    """hcp_strip(periodic=axis) with checked arguments: see there."""
    n_layers = _n_layers(thickness, radius)
    d, hx = 2.0 * radius, row_spacing(radius)
    if axis == "x":
        n_rows = max(2, 2 * round(length / (2.0 * hx)))
        _check_length("width", width, radius, 3.0 * radius)
        u_hi = np.full(n_layers, width / d - 0.5)
        x, u, k = _planar_sites((n_rows + 2) * hx + d, radius, np.full(n_layers, 0.5), u_hi)
        row = np.rint((x - radius - (k % 2) * radius / math.sqrt(3.0)) / hx).astype(np.int64)
        keep = row < n_rows
        x, u, k = x[keep], u[keep], k[keep]
        period = np.array([n_rows * hx, 0.0, 0.0])
    else:
        n_cells = max(2, round(width / d))
        _check_length("length", length, radius, 2.0 * radius + radius / math.sqrt(3.0))
        x, u, k = _planar_sites(length, radius, np.zeros(n_layers),
                                np.full(n_layers, n_cells - 0.5))
        period = np.array([0.0, n_cells * d, 0.0])
    pos = np.column_stack([x, u * d, k * layer_spacing(radius)])
    pos = _centre_bbox(pos, [a for a in range(3) if period[a] == 0.0])
    radii = np.full(len(pos), radius)
    box = _box(pos, radii, pad)
    p = 0 if axis == "x" else 1
    # the box along the periodic axis: its period, around the sites (which span less)
    centre = 0.5 * (pos[:, p].min() + pos[:, p].max())
    box[p] = [centre - 0.5 * period[p], centre + 0.5 * period[p]]
    return Lattice(positions=pos, radius=radii, layer=k,
                   bonds=find_bonds(pos, radii, STRIP_TOL, period), box=box, geometry="strip",
                   n_layers=n_layers, tol=STRIP_TOL,
                   params=dict(length=length, width=width, thickness=thickness, radius=radius,
                               pad=pad, periodic=axis))


def ring(inner_radius: float = 1400.0, thickness: float = 320.0, length: float = 320.0,
         radius: float = 36.0, angle: float = 360.0, cut: bool = True,
         tol: float | None = None, pad: float = DEFAULT_PAD, equal_counts: bool = False,
         max_cells: int | None = None, outer_bond_type: int | None = None) -> Lattice:
    """Ring or ring segment about the x axis, made by bending planar HCP layers.

    Layer k has its cell centres at radius r_k = inner_radius + R + k 2R sqrt(2/3); its lattice
    rows follow e_theta, with polar angle theta = atan2(z, y) (theta = 0 on +y, 90 deg on +z).
    For a full ring (angle = 360) each layer holds an integer number
    n_k = round(pi / asin(R / r_k)) of cells per row, so its in-row chord 2 r_k sin(pi / n_k)
    is within 0.5 / n_k of 2R. For a segment (angle < 360) the in-row chord is exactly 2R and
    the cells lie fully inside the wedge 0 <= theta <= angle. A cut ring (angle = 360,
    cut=True) keeps the cells with dtheta_k / 2 <= theta <= 2 pi - dtheta_k / 2: the cut is the
    half-plane theta = 0 and no bond crosses it (the cells next to it reach across it by at
    most 0.12 um, from the adjusted spacing). With cut=False the ring is closed (a short
    tube). Axially the lattice is the planar one (see :func:`hcp_strip`), centred on x = 0.
    Bonds are found by distance on the bent geometry, d <= 2R (1 + tol).

    What bending does to the neighbour distances (defaults, R = 36 um, tol = 0.03): in-layer
    distances are 0.9968-1.0033 x 2R. Between layers the hcp registry is exact at theta = 0
    (and, for a full ring, again at 360 deg) but slips circumferentially in between, because
    layer k + 1 holds about 2 pi 2R sqrt(2/3) / 2R = 5.1 more cells per row than layer k (the
    axial registry stays exact). Adjacent layers therefore pass through hollow, bridge and
    near-on-top stacking around the ring: inter-layer centre distances range from
    sqrt(3) R = 0.866 x 2R (9.6 um overlap) to the bond cut-off, and a bulk cell has 6
    in-layer bonds and 1-3 bonds to each adjacent layer, 8-12 in total (mean 9.2 for the
    default tube; 9.7 with tol = 0.05). Relax the lattice before loading it.

    With ``equal_counts=True`` the planar slab is bent as a whole instead: every layer has the
    angular spacing of a chord of 2R at the mean layer radius, the stacking registry is exact
    everywhere and bulk cells keep 12 bonds, but in-row distances scale with r_k / r_mean
    (0.921-1.072 x 2R for the defaults; inter-layer 0.985-1.014 x 2R), so the default
    tolerance becomes the largest in-row stretch + 0.01; the cut faces and wedge edges are
    then exact only at the mean radius (inner-layer cells reach across by up to 2.8 um).

    Parameters
    ----------
    inner_radius : float
        Radius of the lumen (inner surface of layer 0) [um].
    thickness, length : float
        Wall thickness and axial length [um].
    radius : float
        Cell radius R [um].
    angle : float
        Angular extent in degrees, 0 < angle <= 360.
    cut : bool
        For angle = 360: True for an axial cut at theta = 0, False for a closed ring.
        Segments (angle < 360) are always open.
    tol : float, optional
        Relative bond tolerance, 0 <= tol < 0.25 (default ``BENT_TOL`` = 0.03, see above).
    pad : float
        Box padding per side as a fraction of the sample extent (at least 4R).
    equal_counts : bool
        Same number of cells per row in every layer (bent slab), see above.
    max_cells : int, optional
        Refuse a sample of more cells than this (default ``MAX_CELLS``), see
        :func:`hcp_strip`.
    outer_bond_type : int, optional
        Bond type (>= 2) of the bonds within the outermost layer (the largest radius, the
        adventitial side), see :func:`set_outer_bond_type`. Default: every bond type 1.

    Returns
    -------
    Lattice
    """
    return _bent_lattice("ring", inner_radius, thickness, length, radius, angle, cut, tol, pad,
                         equal_counts, max_cells, outer_bond_type)


def tube(inner_radius: float = 1400.0, thickness: float = 320.0, length: float = 3000.0,
         radius: float = 36.0, tol: float | None = None, pad: float = DEFAULT_PAD,
         equal_counts: bool = False, max_cells: int | None = None,
         outer_bond_type: int | None = None) -> Lattice:
    """Closed tube about the x axis: a full ring without cut of the given axial length.

    See :func:`ring` for the construction and for what bending does to the neighbour
    distances (in-layer 0.9968-1.0033 x 2R; 1-3 bonds to each adjacent layer, bulk
    coordination 8-12; or exactly 12 with ``equal_counts=True`` at the price of in-row
    distances 0.921-1.072 x 2R).

    Parameters
    ----------
    inner_radius : float
        Radius of the lumen (inner surface of layer 0) [um].
    thickness, length : float
        Wall thickness and axial length [um].
    radius : float
        Cell radius R [um].
    tol : float, optional
        Relative bond tolerance, 0 <= tol < 0.25 (default as in :func:`ring`).
    pad : float
        Box padding per side as a fraction of the sample extent (at least 4R).
    equal_counts : bool
        Same number of cells per row in every layer (bent slab).
    max_cells : int, optional
        Refuse a sample of more cells than this (default ``MAX_CELLS``).
    outer_bond_type : int, optional
        Bond type (>= 2) of the bonds within the outermost layer, see
        :func:`set_outer_bond_type`. Default: every bond type 1.

    Returns
    -------
    Lattice
    """
    return _bent_lattice("tube", inner_radius, thickness, length, radius, 360.0, False, tol, pad,
                         equal_counts, max_cells, outer_bond_type)


def _bent_lattice(geometry: str, inner_radius: float, thickness: float, length: float,
                  radius: float, angle: float, cut: bool, tol: float | None, pad: float,
                  equal_counts: bool, max_cells: int | None,
                  outer_bond_type: int | None = None) -> Lattice:
    """Shared builder of :func:`ring` and :func:`tube` (arguments as there)."""
    _check_outer_bond_type(outer_bond_type)  # before building
    inner_radius = _check_positive("inner_radius", inner_radius)
    thickness = _check_positive("thickness", thickness)
    length = _check_positive("length", length)
    radius = _check_positive("radius", radius)
    angle = _as_float("angle", angle)
    if not (math.isfinite(angle) and 0.0 < angle <= 360.0):
        raise ValueError(f"angle = {angle:g} deg must be in (0, 360]")
    pad = _check_range("pad", pad, 0.0, math.inf)
    cut = _check_bool("cut", cut)
    equal_counts = _check_bool("equal_counts", equal_counts)
    mean_radius = inner_radius + 0.5 * thickness
    _check_size(thickness / layer_spacing(radius) * length / row_spacing(radius)
                * math.radians(angle) * mean_radius / (2 * radius), max_cells)
    n_layers = _n_layers(thickness, radius)
    _check_length("length", length, radius, 2.0 * radius + radius / math.sqrt(3.0))

    r_k = inner_radius + radius + layer_spacing(radius) * np.arange(n_layers)
    r_chord = np.full(n_layers, r_k.mean()) if equal_counts else r_k
    half_chord = np.arcsin(radius / r_chord)  # half the angle of a chord of 2R
    full = angle == 360.0
    if full:
        n_k = np.rint(np.pi / half_chord)
        if n_k.min() < 6:
            raise ValueError(f"inner_radius = {inner_radius:g} um is too small: the inner layer "
                             f"holds only {int(n_k.min())} cells around")
        dtheta, span = 2.0 * np.pi / n_k, n_k
    else:
        dtheta = 2.0 * half_chord
        span = np.radians(angle) / dtheta
        if span.min() < 1.5:
            raise ValueError(f"angle = {angle:g} deg is too small for one cell in every lattice "
                             f"row (needs at least {np.degrees(1.5 * dtheta.max()):.4g} deg)")
    if tol is None:
        stretch = np.max(r_k * np.sin(0.5 * dtheta)) / radius - 1.0
        tol = BENT_TOL if not equal_counts else max(stretch, 0.0) + 0.01
    tol = _check_range("tol", tol, 0.0, 0.25)
    is_open = cut or not full
    u_lo = np.full(n_layers, 0.5 if is_open else 0.0)
    x, u, k = _planar_sites(length, radius, u_lo, span - 0.5)
    theta, r = u * dtheta[k], r_k[k]
    pos = _centre_bbox(np.column_stack([x, r * np.cos(theta), r * np.sin(theta)]), [0])
    radii = np.full(len(pos), radius)
    bonds = find_bonds(pos, radii, tol)
    if is_open:
        bonds = bonds[~crosses_cut(pos, bonds)]
    out = Lattice(positions=pos, radius=radii, layer=k, bonds=bonds, box=_box(pos, radii, pad),
                  geometry=geometry, n_layers=n_layers, axis=np.array([1.0, 0.0, 0.0]),
                  centre=np.zeros(3), layer_radii=r_k, angle=angle, cut=is_open, tol=tol,
                  params=dict(inner_radius=inner_radius, thickness=thickness, length=length,
                              radius=radius, angle=angle, cut=cut, tol=tol, pad=pad,
                              equal_counts=equal_counts))
    return set_outer_bond_type(out, outer_bond_type)


# --------------------------------------------------------------------------------------------
# into LAMMPS (the data file format itself is tunica.formats)
# --------------------------------------------------------------------------------------------
def create_in_lammps(lmp: Any, lattice: Lattice, boundary: str | None = None) -> None:
    """Create the lattice's cells, bonds and reference data in a running LAMMPS instance.

    If no simulation box exists yet, the deck layer ``system/cells.in`` sets up the cell system
    (units micro, atom_style bpm/sphere, newton on, special_bonds lj/coul 1 1 1, fix
    Reference), the `boundary` is set if given, and ``read_data`` creates the box of the
    lattice. If a box exists, the cells are appended (``read_data ... add append``): the box is
    not changed, so the cells must lie inside it, and fix Reference must already exist. The
    data go through a temporary file that is always removed.

    Parameters
    ----------
    lmp : lammps.lammps
        The LAMMPS instance.
    lattice : Lattice
    boundary : str, optional
        Boundary command arguments to issue before the box is created (default: LAMMPS'
        current setting).
    """
    from . import formats, inputs_dir

    if not lmp.extract_setting("box_exist"):
        lmp.file(str(inputs_dir() / "system" / "cells.in"))
        if boundary is not None:
            lmp.command(f"boundary {boundary}")
        extra = ""
    elif not lmp.has_id("fix", REFERENCE_FIX):
        raise RuntimeError(f"the simulation box exists but fix {REFERENCE_FIX} does not; define "
                           f"it before the box (see inputs/system/cells.in)")
    else:
        extra = " add append"
    with tempfile.TemporaryDirectory(prefix="tunica_lattice_") as tmp:
        path = os.path.join(tmp, "lattice.data")
        formats.write_data(lattice, path)
        lmp.command(f'read_data "{path}"{extra} fix {REFERENCE_FIX} NULL Reference')


def summary(lattice: Lattice) -> str:
    """One-line description: cells, bonds, layers and bulk coordination."""
    c = coordination(lattice)[bulk_mask(lattice)]
    if len(c):
        bulk = (f"bulk coordination {c.min()}-{c.max()} (mean {c.mean():.2f}, "
                f"{len(c)} bulk cells)")
    else:
        bulk = "no bulk cells"
    return (f"{lattice.geometry}: {lattice.n_atoms} cells, {lattice.n_bonds} bonds, "
            f"{lattice.n_layers} layers, {bulk}")
