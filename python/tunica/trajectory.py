"""MDAnalysis support: tunica data files and LAMMPS dump trajectories as a ``Universe``, and an
analysis of how a stretched sample deforms.

The data files that ``tunica-lattice`` and ``write_data`` produce have a ``Reference`` section
that MDAnalysis's LAMMPS parser does not know; :func:`universe` hands it the file without that
section (:mod:`tunica.formats` reads and writes the format).
"""

from __future__ import annotations

import os
import tempfile
from pathlib import Path
from typing import Sequence

import numpy as np
from MDAnalysis.analysis.base import AnalysisBase

from . import formats, measure

ATOM_STYLE = "id resid type diameter density x y z"  # bpm/sphere, for MDAnalysis
# paper names of the sample axes of a flat strip (doc/conventions.md)
PAPER_NAMES = {0: "axial", 1: "circumferential", 2: "radial"}


def _check_dump_matches(data: formats.DataFile, dump: Path) -> None:
    """Refuse a dump of another system: same atom IDs, and no bond stretched past what any cell
    model allows (3 x the radii sum) in its first snapshot."""
    frame = formats.read_dump(dump)[0]
    if "id" not in frame:
        raise ValueError(f"{dump}: the dump has no 'id' column, so its atoms cannot be matched "
                         f"to the data file")
    ids = frame["id"].astype(np.int64)
    if len(ids) != len(data.ids) or not np.array_equal(ids, data.ids):
        raise ValueError(f"{dump}: its {len(ids)} atoms are not the {len(data.ids)} atoms of the "
                         f"data file (different atom IDs): a dump of another system?")
    if len(data.bonds) and all(k in frame for k in "xyz"):
        x = frame.positions
        i, j = data.bonds.T
        stretch = np.linalg.norm(x[i] - x[j], axis=1) / (data.radius[i] + data.radius[j])
        worst = int(np.argmax(stretch))
        if stretch[worst] > 3.0:
            raise ValueError(
                f"{dump}: bond {data.ids[i[worst]]}-{data.ids[j[worst]]} is "
                f"{stretch[worst]:.3g} x the radii sum long in the first snapshot: the dump "
                f"does not belong to this data file")


def universe(data: str | os.PathLike, trajectory: str | os.PathLike |
             Sequence[str | os.PathLike] | None = None, **kwargs):
    """An MDAnalysis Universe of a tunica data file, with an optional LAMMPS dump trajectory
    (one file, or a list of files read one after another). The dump needs the columns
    ``id type x y z`` (e.g. ``write_dump all custom FILE id type x y z``), for the same atoms.

    Extra keyword arguments go to ``MDAnalysis.Universe``.

    Raises
    ------
    ValueError
        For an empty list of dumps, or a dump whose atoms are not those of the data file.
    FileNotFoundError, tunica.formats.FormatError
        For a missing or malformed file (naming it).
    """
    import MDAnalysis as mda

    data = Path(data)
    cells = formats.read_data(data)
    dumps: list[Path] | None = None
    if trajectory is not None:
        dumps = [Path(t) for t in trajectory] if isinstance(trajectory, (list, tuple)) \
            else [Path(trajectory)]
        if not dumps:
            raise ValueError("trajectory is an empty list: give dump files, or None")
        for dump in dumps:
            if not dump.is_file():
                raise FileNotFoundError(f"no dump file {dump}")
            _check_dump_matches(cells, dump)
    kwargs.setdefault("to_guess", ())  # bpm/sphere data files carry densities, no masses
    with tempfile.TemporaryDirectory(prefix="tunica_mda_") as tmp:
        path = Path(tmp) / "topology.data"
        path.write_text(formats.data_without_sections(data))
        if dumps is None:
            u = mda.Universe(str(path), format="DATA", atom_style=ATOM_STYLE, **kwargs)
            u.transfer_to_memory()  # the topology file is temporary
        else:
            kwargs.setdefault("dt", 1.0)  # a frame per saved increment, not a time
            u = mda.Universe(str(path), [str(d) for d in dumps], topology_format="DATA",
                             format="LAMMPSDUMP", atom_style=ATOM_STYLE, **kwargs)
    return u


class StretchAnalysis(AnalysisBase):
    """Per-frame deformation of a uniaxially stretched strip, measured as the stretch decks do
    (:func:`tunica.measure.uniaxial`; ``inputs/protocols/uniaxial/measure.in``): the grips
    are taken from the first analysed frame (the relaxed sample), and every quantity is the
    deck's column of the same name.

    Results (``.results``, one entry per frame):

    - ``lam``: L / L0, L the distance between the grips' centroids along the pull;
    - ``lambda_axial``, ``lambda_circumferential``, ``lambda_radial``: along the pull ``lam``;
      laterally the mid-length slab's extent (+ 2R) relative to the first frame;
    - ``J``: their product;
    - ``area``: the deformed cross-section of the mid-length slab [um^2];
    - ``bond_length_mean``, ``bond_length_max``: static bond lengths [um].

    Parameters
    ----------
    atomgroup : AtomGroup
        The cells (with bonds, e.g. ``universe(...).atoms``).
    direction : {"circumferential", "axial"}
        The pull: along y (circumferential) or x (axial).
    radius : float
        Cell radius R [um].
    grip : float
        Grip depth [um] (the deck's ``grip``, default 100).
    slab : float, optional
        Thickness of the mid-length slab [um]; default 4R (the deck's default).
    """

    def __init__(self, atomgroup, direction: str = "circumferential", radius: float = 36.0,
                 grip: float = 100.0, slab: float | None = None, **kwargs):
        super().__init__(atomgroup.universe.trajectory, **kwargs)
        if direction not in measure.PULL:
            raise ValueError(f"direction = {direction!r} must be one of {tuple(measure.PULL)}")
        for name, value in (("radius", radius), ("grip", grip)):
            if not (isinstance(value, (int, float)) and value > 0 and np.isfinite(value)):
                raise ValueError(f"{name} = {value!r} um must be a positive number")
        if slab is not None and not (isinstance(slab, (int, float)) and slab > 0
                                     and np.isfinite(slab)):
            raise ValueError(f"slab = {slab!r} um must be a positive number")
        self.atoms = atomgroup
        self.direction = direction
        self.pull, self.lateral = measure.PULL[direction]
        self.radius, self.grip = float(radius), float(grip)
        self.slab = 4.0 * self.radius if slab is None else float(slab)

    def _prepare(self):
        n = self.n_frames
        for name in ("lam", "lambda_axial", "lambda_circumferential", "lambda_radial", "J",
                     "area", "bond_length_mean", "bond_length_max"):
            self.results[name] = np.full(n, np.nan)
        self._m = []
        self._grips = None

    def _single_frame(self):
        x = self.atoms.positions.astype(float)
        if self._grips is None:
            self._grips = measure.grips(x, self.pull, self.grip)
        m = measure.uniaxial(x, self.pull, self.lateral, *self._grips, self.slab, self.radius)
        self._m.append(m)
        self.results.area[self._frame_index] = m.area
        if len(self.atoms.bonds):
            lengths = self.atoms.bonds.values()
            self.results.bond_length_mean[self._frame_index] = lengths.mean()
            self.results.bond_length_max[self._frame_index] = lengths.max()

    def _conclude(self):
        m0 = self._m[0]
        lam = np.array([m.length for m in self._m]) / m0.length
        lat = np.array([m.extent_lateral for m in self._m]) / m0.extent_lateral
        rad = np.array([m.extent_radial for m in self._m]) / m0.extent_radial
        self.results.lam = lam
        if self.direction == "circumferential":
            self.results.lambda_circumferential, self.results.lambda_axial = lam, lat
        else:
            self.results.lambda_axial, self.results.lambda_circumferential = lam, lat
        self.results.lambda_radial = rad
        self.results.J = lam * lat * rad
