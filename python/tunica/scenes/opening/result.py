"""What the residual-stress decks write, read back and measured (paper section 4.3)."""

from __future__ import annotations

import math
import os
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ... import formats
from .measure import opening_angle, signed_curvature

#: per-atom stress columns of the dumps (compute stress/atom, nN um): xx yy zz xy xz yz
STRESS_COLUMNS = tuple(f"c_CellStress[{k}]" for k in range(1, 7))


@dataclass
class WallState:
    """One relaxed state of a scene, measured.

    Attributes (lengths um, angles deg, curvature 1/mm)
    ----------
    curvature : float
        Signed curvature of the mid-surface in the plane of bending (positive: centre of
        curvature on the inner side), from a circle fit to the middle layer's cell centres.
    opening_angle : float
        Opening angle (ring only, nan for a strip): Chuong & Fung's angle A M B from the
        midpoint M of the inner wall (the inner layer's cell centres) to its tips A, B.
    sector_angle : float
        Central angle Phi [deg] of the mid-surface arc: its arc length (along the middle
        layer's cells in reference order) times the curvature.
    arc_length : float
        That arc length [um].
    """

    curvature: float
    opening_angle: float
    sector_angle: float
    arc_length: float = math.nan


@dataclass
class OpeningResult:
    """A residual-stress scene run: its two states and the change between them.

    Attributes
    ----------
    out : Path
        Output prefix.
    geometry : str
        "ring" or "strip".
    status : str
        Status word of the table ("finished" when both stages converged).
    increase_c, increase_x : float
        The outer layer's kBT increases [%].
    reference, final : WallState
        The homogeneous wall and the wall with the stronger outer layer.
    iterations, seconds : (2,) arrays
        Minimiser iterations (dynamics: steps) and wall time [s] of the two stages.
    relax_by : str
        "minimize" or "dynamics".
    dt : (2,) array
        Time step of the two stages [us] (dynamics; 0 for minimize).
    cells : int
    n_layers : int
        Radial layers of the wall.
    """

    out: Path
    geometry: str
    status: str
    increase_c: float
    increase_x: float
    reference: WallState
    final: WallState
    iterations: np.ndarray = field(default_factory=lambda: np.zeros(2))
    seconds: np.ndarray = field(default_factory=lambda: np.zeros(2))
    cells: int = 0
    n_layers: int = 0
    relax_by: str = "minimize"
    dt: np.ndarray = field(default_factory=lambda: np.zeros(2))

    @property
    def opening(self) -> float:
        """Opening angle gained by the stronger outer layer [deg] (final - reference)."""
        return self.final.opening_angle - self.reference.opening_angle

    @property
    def curvature_change(self) -> float:
        """Curvature change of the mid-surface [1/mm] (final - reference; < 0: bent towards
        the outer side)."""
        return self.final.curvature - self.reference.curvature

    def estimated(self, model: str = "table3_wmlc_neohookean") -> tuple[float, float]:
        """The multilayer estimate (:mod:`.estimate`) of this run's curvature change [1/mm]
        and, for a ring, of its opening angle gained [deg] (nan for a strip), from the
        increases, the layer count and the reference arc length of the mid-surface."""
        from . import estimate

        dk = estimate.curvature_change(self.geometry, self.increase_c, self.increase_x,
                                       self.n_layers, model=model)
        da = (estimate.opening_change(dk, self.reference.arc_length)
              if self.geometry == "ring" else math.nan)
        return dk, da


def _middle_layers(layer: np.ndarray) -> np.ndarray:
    """Cells of the middle layer (both middle layers for an even count)."""
    n = int(layer.max()) + 1
    return np.isin(layer, [(n - 1) // 2, n // 2])


def _plane(geometry: str) -> tuple[int, int]:
    """The plane of bending: y-z for a ring (about the x axis), x-z (axial) for a strip."""
    return (1, 2) if geometry == "ring" else (0, 2)


def arc_coordinate(reference: np.ndarray, geometry: str) -> np.ndarray:
    """Where each cell sits along the wall in the reference (generated) configuration: polar
    angle atan2(z, y) in [0, 2 pi) about the x axis for a ring [rad], x for a strip [um]."""
    if geometry == "ring":
        return np.mod(np.arctan2(reference[:, 2], reference[:, 1]), 2 * np.pi)
    return reference[:, 0].copy()


def measure_state(positions: np.ndarray, reference: np.ndarray, layer: np.ndarray,
                  radius: float, geometry: str) -> WallState:
    """Curvature, opening angle and sector angle of one state (see :class:`WallState`).

    Parameters
    ----------
    positions, reference : (N, 3) float arrays
        Current and reference (generated) cell centres [um].
    layer : (N,) int array
        Radial layer, 0 = inner.
    radius : float
        Cell radius R [um] (sets the windows that pick the tips and the midpoint).
    geometry : {"ring", "strip"}
    """
    a, b = _plane(geometry)
    p2 = positions[:, [a, b]]
    s = arc_coordinate(reference, geometry)
    inner, outer = layer == 0, layer == layer.max()
    # one cell spacing along the wall, in units of s
    if geometry == "ring":
        r_inner = np.hypot(reference[inner, 1], reference[inner, 2]).mean()
        step = 2.0 * math.asin(min(1.0, radius / r_inner))
    else:
        step = 2.0 * radius
    lo, hi = s[inner].min(), s[inner].max()
    mid = 0.5 * (lo + hi)

    def centre(mask: np.ndarray) -> np.ndarray:
        if not mask.any():
            raise ValueError("no cell in a measuring window (sample too small?)")
        return p2[mask].mean(axis=0)

    near = np.abs(s - mid) <= 1.5 * step
    inward = centre(inner & near) - centre(outer & near)
    middle = _middle_layers(layer)
    kappa = signed_curvature(p2[middle], inward)
    # arc length of the mid-surface: along the middle layer's cells in reference order
    order = np.argsort(s[middle])
    pts = p2[middle][order]
    # per reference column (cells at about the same s), their mean, then the polyline length
    cols = np.rint((s[middle][order] - s[middle].min()) / (0.5 * step)).astype(int)
    uniq, inv = np.unique(cols, return_inverse=True)
    col_pts = np.zeros((len(uniq), 2))
    np.add.at(col_pts, inv, pts)
    col_pts /= np.bincount(inv)[:, None]
    arc = np.linalg.norm(np.diff(col_pts, axis=0), axis=1).sum()
    sector = math.degrees(kappa * arc)
    alpha = math.nan
    if geometry == "ring":
        tip_a = centre(inner & (s <= lo + 0.6 * step))
        tip_b = centre(inner & (s >= hi - 0.6 * step))
        m = centre(inner & (np.abs(s - mid) <= 0.6 * step))
        ahead = centre(inner & (s > mid) & (s <= mid + 3 * step))
        behind = centre(inner & (s < mid) & (s >= mid - 3 * step))
        alpha = math.degrees(opening_angle(tip_a, m, tip_b, ahead - behind, inward))
    return WallState(curvature=kappa * 1e3, opening_angle=alpha, sector_angle=sector,
                     arc_length=float(arc))


def _header_value(header: list[str], key: str) -> float:
    for line in header:
        words = line.lstrip("#").split()
        if len(words) >= 2 and words[0] == key:
            return float(words[1])
    raise formats.FormatError(f"no '# {key}' line in the table header")


def _header_word(header: list[str], key: str, default: str) -> str:
    for line in header:
        words = line.lstrip("#").split()
        if len(words) >= 2 and words[0] == key:
            return words[1]
    return default


def load_frame(path: str | os.PathLike) -> formats.DumpFrame:
    """The last snapshot of a scene dump, checked for the columns the measurements need."""
    frame = formats.read_dump(path)[-1]
    need = ("x", "y", "z", "i_layer", "d2_xref[1]", "d2_xref[2]", "d2_xref[3]", "radius")
    missing = [c for c in need if c not in frame]
    if missing:
        raise formats.FormatError(f"{path}: the dump has no column(s) {', '.join(missing)}")
    return frame


def measure_frame(frame: formats.DumpFrame, geometry: str) -> WallState:
    """:func:`measure_state` of a dump snapshot."""
    ref = np.column_stack([frame[f"d2_xref[{k}]"] for k in (1, 2, 3)])
    return measure_state(frame.positions, ref, frame["i_layer"].astype(int),
                         float(frame["radius"].max()), geometry)


def load(out: str | os.PathLike) -> OpeningResult:
    """Read and measure the results of an opening-angle deck run with output prefix `out`
    (``<out>.dat``, ``<out>_reference.dump``, ``<out>_final.dump``)."""
    out = Path(out)
    table = formats.read_table(out.with_name(out.name + ".dat"))
    first = table.header[0] if table.header else ""
    geometry = "ring" if ": ring," in first else "strip"
    if table.status != "finished":
        raise RuntimeError(f"{out}.dat: the run did not finish ({table.status_line or 'no status line: running or killed'})")
    ref_frame = load_frame(f"{out}_reference.dump")
    ref = measure_frame(ref_frame, geometry)
    fin = measure_frame(load_frame(f"{out}_final.dump"), geometry)
    return OpeningResult(out=out, geometry=geometry, status=table.status,
                         increase_c=_header_value(table.header, "outer_increase_c"),
                         increase_x=_header_value(table.header, "outer_increase_x"),
                         reference=ref, final=fin, iterations=table["iters"],
                         seconds=table["seconds"], cells=int(table["cells"][0]),
                         n_layers=int(ref_frame["i_layer"].max()) + 1,
                         relax_by=_header_word(table.header, "relax_by", "minimize"),
                         dt=table["dt_us"] if "dt_us" in table.columns else np.zeros(2))


def energy_trace(out: str | os.PathLike) -> dict[str, np.ndarray]:
    """The thermo lines of the final stage of a run with ``-var trace N`` (N > 0), from
    ``<out>.log`` between "opening: trace start" and "opening: trace end": {column name
    (Step, PotEng, Fmax, ...): values}, the rows of every minimize call or dynamics run of the
    stage in order (a retry's first row repeats the previous call's last). Tables of other
    columns (the ``run 0`` of the dynamics time-step bound) are left out: only those with the
    columns of the last table are kept."""
    path = Path(f"{out}.log")
    tables: list[tuple[list[str], list[list[float]]]] = []
    inside = in_table = False
    for line in formats.open_text(path):
        if line.startswith("opening: trace start"):
            inside = True
        elif line.startswith("opening: trace end"):
            break
        elif inside:
            words = line.split()
            if words[:1] == ["Step"]:
                tables.append((words, []))
                in_table = True
            elif line.startswith("Loop time"):
                in_table = False
            elif in_table and len(words) == len(tables[-1][0]):
                try:
                    tables[-1][1].append([float(w) for w in words])
                except ValueError:
                    in_table = False
    rows = [r for names, block in tables if tables and names == tables[-1][0] for r in block]
    if not rows:
        raise formats.FormatError(f"{path}: no thermo lines between 'opening: trace start' and "
                                  f"'opening: trace end' (run the deck with -var trace N > 0)")
    data = np.array(rows)
    return {name: data[:, k] for k, name in enumerate(tables[-1][0])}
