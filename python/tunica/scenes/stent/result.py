"""The result of a stent deployment run: the deck's table ``<out>.dat`` (one row per sub-step)
and the cells at the end of every stage (``<out>_stage<k>.dump``, k = 0 relaxed, 1, 2), with
per-cell cylindrical stresses (:mod:`tunica.stress`) and axial profiles."""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ... import formats, stress
from ...lattice import row_spacing

STRESS_COLUMNS = [f"c_StentS[{k}]" for k in range(1, 7)]


@dataclass
class StageState:
    """The cells at the end of one stage (sorted by atom ID; lengths um, stresses kPa).

    Attributes
    ----------
    stage : int
        0 relaxed, 1, 2.
    ids, types, layer : (N,) int arrays
    strut : (N,) bool array
        The cells the struts prescribe (from the ``struts`` include file).
    radius : (N,) float array
    position, relaxed : (N, 3) float arrays
        Positions now and in the relaxed tube (stage 0).
    stress_atom : (N, 6) float array
        compute stress/atom (pair + bond virial) [kPa um^3].
    ur_deck, hoop_deck : (N,) float arrays
        The deck's u_r and sigma_theta_theta (protocols/stent/measure.in), for checking.
    """

    stage: int
    ids: np.ndarray
    types: np.ndarray
    layer: np.ndarray
    strut: np.ndarray
    radius: np.ndarray
    position: np.ndarray
    relaxed: np.ndarray
    stress_atom: np.ndarray
    ur_deck: np.ndarray
    hoop_deck: np.ndarray

    @property
    def stress(self) -> np.ndarray:
        """Per-cell Cartesian stress S / V [kPa] (tension positive), (N, 6) xx yy zz xy xz yz, V = 4 sqrt(2) R^3."""
        return stress.per_cell_stress(self.stress_atom, stress.cell_volume(self.radius))

    @property
    def cylindrical(self) -> np.ndarray:
        """Per-cell rr, tt, xx(axial), rt, rx, tx stress [kPa] about the tube axis (x)."""
        return stress.cylindrical(self.stress, self.position)

    @property
    def hoop(self) -> np.ndarray:
        """Per-cell circumferential stress sigma_theta_theta [kPa]."""
        return self.cylindrical[:, 1]

    @property
    def ur(self) -> np.ndarray:
        """Radial displacement from the relaxed tube [um]."""
        r = np.hypot(self.position[:, 1], self.position[:, 2])
        return r - np.hypot(self.relaxed[:, 1], self.relaxed[:, 2])


@dataclass
class Profile:
    """Axial profiles of one stage: per axial bin (centre x [um]) the mean radial displacement
    of the inner-layer cells and of all cells [um], and the mean and largest circumferential
    stress of the cells in the bin [kPa]."""

    x: np.ndarray
    ur_inner: np.ndarray
    ur_all: np.ndarray
    hoop_mean: np.ndarray
    hoop_max: np.ndarray
    hoop_inner: np.ndarray
    count: np.ndarray


def axial_profile(state: StageState, width: float | None = None) -> Profile:
    """Bin the cells of `state` along the tube axis by their relaxed x: bins
    [x_min + k w, x_min + (k + 1) w) of width w = `width` [um] (default two lattice row
    spacings, 2 sqrt(3) R: every bin holds the same rows of both layer registries)."""
    x = state.relaxed[:, 0]
    width = width or 2.0 * row_spacing(float(np.median(state.radius)))
    k = np.floor((x - x.min()) / width).astype(np.int64)
    nb = int(k.max()) + 1
    edges = x.min() + width * np.arange(nb + 1)
    ur, hoop, inner = state.ur, state.hoop, state.layer == 0

    def mean(values: np.ndarray, mask: np.ndarray) -> np.ndarray:
        n = np.bincount(k[mask], minlength=nb)
        s = np.bincount(k[mask], weights=values[mask], minlength=nb)
        with np.errstate(invalid="ignore", divide="ignore"):
            return np.where(n > 0, s / np.maximum(n, 1), np.nan)

    everything = np.ones(len(x), dtype=bool)
    hmax = np.full(nb, -np.inf)
    np.maximum.at(hmax, k, hoop)
    count = np.bincount(k, minlength=nb)
    keep = count > 0
    return Profile(x=(0.5 * (edges[:-1] + edges[1:]))[keep], ur_inner=mean(ur, inner)[keep],
                   ur_all=mean(ur, everything)[keep], hoop_mean=mean(hoop, everything)[keep],
                   hoop_max=hmax[keep], hoop_inner=mean(hoop, inner)[keep], count=count[keep])


def read_struts(path: str | Path) -> np.ndarray:
    """The atom IDs of the ``group struts id ...`` lines of a struts include file."""
    ids: list[int] = []
    for line in Path(path).read_text().splitlines():
        words = line.split()
        if words[:3] == ["group", "struts", "id"]:
            ids.extend(int(w) for w in words[3:])
    return np.asarray(sorted(ids), dtype=np.int64)


def read_stage(path: str | Path, stage: int, strut_ids: np.ndarray) -> StageState:
    """One stage dump of the deck (protocols/stent/row.in)."""
    f = formats.read_dump(path)[-1]
    ids = f["id"].astype(np.int64)
    return StageState(
        stage=stage, ids=ids, types=f["type"].astype(np.int64),
        layer=f["i_layer"].astype(np.int64), strut=np.isin(ids, strut_ids),
        radius=f["radius"], position=f.positions,
        relaxed=np.column_stack([f[f"f_StentR0[{k}]"] for k in (1, 2, 3)]),
        stress_atom=np.column_stack([f[c] for c in STRESS_COLUMNS]),
        ur_deck=f["v_stent_ur"], hoop_deck=f["v_stent_stt"])


@dataclass
class StentResult:
    """A stent run: the table (columns as in protocols/stent/row.in), the stage states, the
    minimize check of the dynamics end states (``<out>_check.dat``, protocols/stent/check.in;
    None without), the strut cell IDs, status and wall time [s]."""

    out: Path
    table: formats.Table
    stages: dict[int, StageState] = field(default_factory=dict)
    check: formats.Table | None = None
    strut_ids: np.ndarray = field(default_factory=lambda: np.zeros(0, dtype=np.int64))
    wall: float = float("nan")

    @property
    def status(self) -> str:
        return self.table.status

    @property
    def inner_radius(self) -> float:
        """The tube's lumen radius R_in [um] (from the table header; nan if absent)."""
        for line in self.table.header:
            words = line.replace(";", " ").replace(",", " ").split()
            if "inner_radius" in words:
                return float(words[words.index("inner_radius") + 1])
        return float("nan")

    def stage_rows(self) -> np.ndarray:
        """Indices of the table rows that end a stage (stage 0 included)."""
        st, sub = self.table["stage"], self.table["sub"]
        last = {int(s): i for i, s in enumerate(st)}
        return np.array([last[s] for s in sorted(last)], dtype=int)

    def profile(self, stage: int, width: float | None = None) -> Profile:
        """Axial profiles of a stage (:func:`axial_profile`)."""
        return axial_profile(self.stages[stage], width)

    def max_hoop(self, stage: int) -> float:
        """Largest circumferential stress of any cell at the end of `stage` [kPa]."""
        return float(self.stages[stage].hoop.max())


def load(out: str | Path) -> StentResult:
    """Read the results of the run with output prefix `out`."""
    out = Path(out)
    table = formats.read_table(out.with_name(out.name + ".dat"))
    struts_file = out.with_name(out.name + "_struts.in")
    strut_ids = read_struts(struts_file) if struts_file.is_file() else np.zeros(0, np.int64)
    check_file = out.with_name(out.name + "_check.dat")
    check = formats.read_table(check_file) if check_file.is_file() else None
    result = StentResult(out=out, table=table, strut_ids=strut_ids, check=check)
    for k in (0, 1, 2):
        dump = out.with_name(f"{out.name}_stage{k}.dump")
        if dump.is_file():
            result.stages[k] = read_stage(dump, k, strut_ids)
    return result
