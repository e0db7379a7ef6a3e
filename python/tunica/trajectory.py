"""MDAnalysis support: tunica data files and LAMMPS dump trajectories as a ``Universe``, and an
analysis of how a stretched sample deforms.

The data files that ``tunica-lattice`` and ``write_data`` produce have a ``Reference`` section
that MDAnalysis's LAMMPS parser does not know; :func:`universe` hands it a copy without that
section, and :func:`read_cells` reads radii, reference positions and layers directly.
"""

from __future__ import annotations

import os
import tempfile
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from MDAnalysis.analysis.base import AnalysisBase

from .lattice import _open_text

ATOM_STYLE = "id resid type diameter density x y z"  # bpm/sphere, for MDAnalysis
AXES = {"x": 0, "y": 1, "z": 2}
# paper names of the sample axes of a flat strip (doc/conventions.md)
PAPER_NAMES = {0: "axial", 1: "circumferential", 2: "radial"}


def _sections(path: str | os.PathLike) -> dict[str, list[str]]:
    """Body lines of each section of a LAMMPS data file, keyed by the section title."""
    sections: dict[str, list[str]] = {"header": []}
    current = "header"
    with _open_text(path, "r") as f:
        for line in f:
            text = line.split("#")[0].strip()
            if not text:
                continue
            words = text.split()
            if words[0][0].isalpha():
                current = line.split("#")[0].strip()
                sections[current] = []
            else:
                sections[current].append(text)
    return sections


@dataclass
class Cells:
    """Per-cell data of a tunica data file, ordered by atom ID."""

    ids: np.ndarray        # atom IDs
    radius: np.ndarray     # [um]
    position: np.ndarray   # (N, 3) [um]
    reference: np.ndarray  # (N, 3) reference positions [um]
    layer: np.ndarray      # radial layer index
    bonds: np.ndarray      # (M, 2) 0-based indices into the arrays above


def read_cells(path: str | os.PathLike) -> Cells:
    """Read cells, reference configuration and bonds from a tunica data file
    (``atom_style bpm/sphere`` with a ``Reference`` section)."""
    sec = _sections(path)
    if "Atoms" not in sec:
        raise ValueError(f"{path}: no Atoms section")
    atoms = np.array([row.split()[:8] for row in sec["Atoms"]], dtype=float)
    order = np.argsort(atoms[:, 0])
    atoms = atoms[order]
    ids = atoms[:, 0].astype(np.int64)
    index = {int(t): k for k, t in enumerate(ids)}
    ref_lines = sec.get("Reference")
    if ref_lines is None:
        raise ValueError(f"{path}: no Reference section (written by tunica-lattice and by "
                         f"write_data with fix Reference)")
    ref = np.array([row.split()[:5] for row in ref_lines], dtype=float)
    ref = ref[np.argsort(ref[:, 0])]
    if not np.array_equal(ref[:, 0].astype(np.int64), ids):
        raise ValueError(f"{path}: Reference section does not list the same atoms as Atoms")
    bonds = np.array([[index[int(r.split()[2])], index[int(r.split()[3])]]
                      for r in sec.get("Bonds", [])], dtype=np.int64).reshape(-1, 2)
    return Cells(ids=ids, radius=atoms[:, 3] / 2.0, position=atoms[:, 5:8],
                 reference=ref[:, 1:4], layer=ref[:, 4].astype(np.int64), bonds=bonds)


def universe(data: str | os.PathLike, trajectory=None, **kwargs):
    """An MDAnalysis Universe of a tunica data file, with an optional LAMMPS dump trajectory
    (one file, or a list of files read one after another). The dump needs the columns
    ``id type x y z`` (e.g. ``write_dump all custom FILE id type x y z``).

    Extra keyword arguments go to ``MDAnalysis.Universe``.
    """
    import MDAnalysis as mda

    kwargs.setdefault("to_guess", ())  # bpm/sphere data files carry densities, no masses
    text = []
    skip = False
    with _open_text(data, "r") as f:
        for line in f:
            title = line.split("#")[0].strip()
            if title and title[0].isalpha():
                skip = title == "Reference"
            if not skip:
                text.append(line)
    with tempfile.TemporaryDirectory(prefix="tunica_mda_") as tmp:
        path = Path(tmp) / "topology.data"
        path.write_text("".join(text))
        if trajectory is None:
            u = mda.Universe(str(path), format="DATA", atom_style=ATOM_STYLE, **kwargs)
        else:
            traj = [str(t) for t in trajectory] if isinstance(trajectory, (list, tuple)) \
                else str(trajectory)
            kwargs.setdefault("dt", 1.0)  # a frame per saved increment, not a time
            u = mda.Universe(str(path), traj, topology_format="DATA", format="LAMMPSDUMP",
                             atom_style=ATOM_STYLE, **kwargs)
        u.atoms.positions  # noqa: B018  (read the topology's coordinates before cleanup)
    return u


class StretchAnalysis(AnalysisBase):
    """Per-frame deformation of a stretched strip.

    Results (``.results``, one entry per frame):

    - ``lambda_axial``, ``lambda_circumferential``, ``lambda_radial``: stretches of the
      mid-length slab (extent of the cell centres + 2R) along x, y, z, relative to the first
      analysed frame (along the pull: the slab is replaced by the whole sample);
    - ``J``: their product;
    - ``cross_section``: deformed cross-section of the mid-length slab [um^2];
    - ``bond_length_mean``, ``bond_length_max``: static bond lengths [um].

    Parameters
    ----------
    atomgroup : AtomGroup
        The cells (with bonds, e.g. ``universe(...).atoms``).
    pull : {"x", "y", "z"}
        Axis of the pull.
    radius : float
        Cell radius R [um].
    slab : float, optional
        Thickness of the mid-length slab [um]; default 4R.
    """

    def __init__(self, atomgroup, pull: str = "y", radius: float = 36.0,
                 slab: float | None = None, **kwargs):
        super().__init__(atomgroup.universe.trajectory, **kwargs)
        if pull not in AXES:
            raise ValueError(f"pull = {pull!r} must be one of x, y, z")
        if not radius > 0:
            raise ValueError(f"radius = {radius} um must be positive")
        self.atoms = atomgroup
        self.pull = AXES[pull]
        self.radius = float(radius)
        self.slab = 4.0 * self.radius if slab is None else float(slab)

    def _prepare(self):
        n = self.n_frames
        for name in ("lambda_axial", "lambda_circumferential", "lambda_radial", "J",
                     "cross_section", "bond_length_mean", "bond_length_max"):
            self.results[name] = np.full(n, np.nan)
        self._extent = np.full((n, 3), np.nan)

    def _single_frame(self):
        x = self.atoms.positions.astype(float)
        p = self.pull
        mid = 0.5 * (x[:, p].min() + x[:, p].max())
        in_slab = np.abs(x[:, p] - mid) <= 0.5 * self.slab
        extent = np.empty(3)
        for k in range(3):
            sel = x[:, k] if k == p else x[in_slab, k]
            extent[k] = np.ptp(sel) + 2.0 * self.radius
        self._extent[self._frame_index] = extent
        lateral = [k for k in range(3) if k != p]
        self.results.cross_section[self._frame_index] = extent[lateral[0]] * extent[lateral[1]]
        if len(self.atoms.bonds):
            lengths = self.atoms.bonds.values()
            self.results.bond_length_mean[self._frame_index] = lengths.mean()
            self.results.bond_length_max[self._frame_index] = lengths.max()

    def _conclude(self):
        lam = self._extent / self._extent[0]
        self.results.lambda_axial = lam[:, 0]
        self.results.lambda_circumferential = lam[:, 1]
        self.results.lambda_radial = lam[:, 2]
        self.results.J = lam.prod(axis=1)


def read_dump(path: str | os.PathLike) -> dict[str, np.ndarray]:
    """The last snapshot of a LAMMPS text dump (``dump custom`` / ``write_dump``) as columns
    keyed by their names in the ``ITEM: ATOMS`` line, sorted by atom ID when ``id`` is one."""
    with _open_text(path, "r") as f:
        lines = f.read().splitlines()
    starts = [k for k, line in enumerate(lines) if line.startswith("ITEM: ATOMS")]
    if not starts:
        raise ValueError(f"{path}: no 'ITEM: ATOMS' section (not a LAMMPS text dump)")
    k = starts[-1]
    names = lines[k].split()[2:]
    n = int(lines[lines.index("ITEM: NUMBER OF ATOMS", max(0, k - 10)) + 1])
    table = np.loadtxt(lines[k + 1:k + 1 + n], ndmin=2)
    if "id" in names:
        table = table[np.argsort(table[:, names.index("id")])]
    return {name: table[:, i] for i, name in enumerate(names)}
