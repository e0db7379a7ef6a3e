"""The file formats of the project, written and read in one place.

- LAMMPS data files for ``atom_style bpm/sphere`` in ``units micro`` with the project's
  ``Reference`` section (reference positions and radial layer of every cell, read by
  ``read_data FILE fix Reference NULL Reference``): :func:`write_data`, :func:`read_data`.
- LAMMPS text dumps (``dump custom`` / ``write_dump``): :func:`read_dump`.
- The result tables of the decks (``<out>.dat``: comment lines, a column-name line, rows, a
  status line): :func:`read_table`, read by column name.

Files whose name ends with ``.gz`` are read and written through gzip. Files are written through
a temporary name and renamed, so that an interrupted write never leaves a partial file under
the real name. Malformed files raise :class:`FormatError` naming the file and line.
"""

from __future__ import annotations

import gzip
import os
import tempfile
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Iterator

import numpy as np

DENSITY = 1.0  # pg/um^3, the density written for every cell (inertia only matters in dynamics)
REFERENCE_SECTION = "Reference"


class FormatError(ValueError):
    """A file that does not have the expected format; the message names file and line."""


def open_text(path: str | os.PathLike, mode: str = "r"):
    """Open a text file, through gzip if the name ends with .gz."""
    if str(path).endswith(".gz"):
        return gzip.open(path, mode + "t", compresslevel=6)
    return open(path, mode)


def write_text_atomic(path: str | os.PathLike, text: str) -> None:
    """Write `text` to `path` through a temporary file in the same folder and a rename."""
    path = Path(path)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".part", dir=path.parent or ".")
    os.close(fd)
    try:
        if path.name.endswith(".gz"):
            with gzip.open(tmp, "wt", compresslevel=6) as f:
                f.write(text)
        else:
            with open(tmp, "w") as f:
                f.write(text)
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise


# --------------------------------------------------------------------------------------------
# data files
# --------------------------------------------------------------------------------------------
def _rows(fmt: str, columns: list[np.ndarray]) -> str:
    """Format equal-length columns into text lines, one row per line."""
    if not len(columns[0]):
        return ""
    table = np.empty((len(columns[0]), len(columns)), dtype=object)
    for c, col in enumerate(columns):
        table[:, c] = col.tolist()
    return ((fmt + "\n") * len(table)) % tuple(table.ravel())


def data_text(lattice: Any, comment: str | None = None) -> str:
    """The text of a data file for `lattice` (a :class:`tunica.lattice.Lattice`).

    Sections: header (counts, types, box), ``Atoms # bpm/sphere`` with columns
    ``atom-ID molecule-ID atom-type diameter density x y z`` (molecule 1, density ``DENSITY``
    pg/um^3), ``Bonds`` (``bond-ID bond-type atom1 atom2``) and ``Reference``
    (``atom-ID xref yref zref layer``, xref = the generated positions). Floats with 17
    significant digits (exact round trip).
    """
    lat = lattice
    n, m = lat.n_atoms, lat.n_bonds
    ids = np.arange(1, n + 1)
    if comment is None:
        comment = (f"tunica {lat.geometry} lattice: {n} cells, {m} bonds, {lat.n_layers} layers"
                   f" (atom_style bpm/sphere, units micro)")
    g = "%.17g"
    head = [" ".join(comment.split()), "", f"{n} atoms", f"{m} bonds",
            f"{int(lat.atom_type.max(initial=1))} atom types",
            f"{int(lat.bond_type.max(initial=1))} bond types", ""]
    head += [f"{g % lo} {g % hi} {a}lo {a}hi" for (lo, hi), a in zip(lat.box, "xyz")]
    x, y, z = lat.positions.T
    parts = ["\n".join(head), "\n\nAtoms # bpm/sphere\n\n",
             _rows(f"%d 1 %d {g} {g} {g} {g} {g}",
                   [ids, lat.atom_type, 2.0 * lat.radius, np.full(n, DENSITY), x, y, z])]
    if m:
        parts += ["\nBonds\n\n", _rows("%d %d %d %d", [np.arange(1, m + 1), lat.bond_type,
                                                       lat.bonds[:, 0] + 1, lat.bonds[:, 1] + 1])]
    parts += [f"\n{REFERENCE_SECTION}\n\n", _rows(f"%d {g} {g} {g} %d", [ids, x, y, z, lat.layer])]
    return "".join(parts)


def write_data(lattice: Any, path: str | os.PathLike, comment: str | None = None) -> None:
    """Write `lattice` as a LAMMPS data file (:func:`data_text`), gzipped if `path` ends with
    .gz, through a temporary file and a rename."""
    write_text_atomic(path, data_text(lattice, comment))


@dataclass
class DataFile:
    """The cells of a data file, ordered by atom ID.

    Attributes (lengths in um)
    ----------
    ids, types : (N,) int arrays
    radius : (N,) float array
    position : (N, 3) float array
    reference : (N, 3) float array or None
        Reference positions (None without a Reference section).
    layer : (N,) int array or None
    bonds : (M, 2) int array
        0-based indices into the arrays above.
    bond_types : (M,) int array
    box : (3, 2) float array
        lo, hi per axis.
    """

    ids: np.ndarray
    types: np.ndarray
    radius: np.ndarray
    position: np.ndarray
    reference: np.ndarray | None
    layer: np.ndarray | None
    bonds: np.ndarray
    bond_types: np.ndarray
    box: np.ndarray


def _section_lines(path: str | os.PathLike) -> Iterator[tuple[int, str, str]]:
    """(line number, section title, text) of every non-empty body line of a data file; the
    title is 'header' before the first section (the first line is the file's title)."""
    section = "header"
    with open_text(path, "r") as f:
        for number, line in enumerate(f, 1):
            if number == 1:
                continue
            text = line.split("#")[0].strip()
            if not text:
                continue
            if text[0].isalpha():
                section = text
                continue
            yield number, section, text


def read_data(path: str | os.PathLike) -> DataFile:
    """Read a tunica data file (``atom_style bpm/sphere``, optional Reference section).

    Raises
    ------
    FormatError
        For a file without an Atoms section, a row that is too short or not numeric, a
        Reference or Bonds section naming atoms that are not in Atoms, or counts that differ
        from the header's.
    """
    rows: dict[str, list[tuple[int, list[str]]]] = {}
    counts: dict[str, int] = {}
    box = np.zeros((3, 2))
    for number, section, text in _section_lines(path):
        words = text.split()
        if section == "header":
            if len(words) == 2 and words[1] in ("atoms", "bonds"):
                counts[words[1]] = int(words[0])
            elif len(words) == 4 and words[2] in ("xlo", "ylo", "zlo"):
                box["xyz".index(words[2][0])] = [float(words[0]), float(words[1])]
            continue
        rows.setdefault(section, []).append((number, words))

    def table(section: str, ncols: int) -> np.ndarray:
        out = []
        for number, words in rows.get(section, []):
            try:
                if len(words) < ncols:
                    raise ValueError
                out.append([float(w) for w in words[:ncols]])
            except ValueError:
                raise FormatError(f"{path}, line {number}: a {section} row needs {ncols} numbers, "
                                  f"got '{' '.join(words)}'") from None
        return np.array(out, dtype=float).reshape(-1, ncols)

    atoms_key = next((k for k in rows if k.split()[0] == "Atoms"), None)
    if atoms_key is None:
        raise FormatError(f"{path}: no Atoms section (not a LAMMPS data file?)")
    atoms = table(atoms_key, 8)
    if "atoms" in counts and counts["atoms"] != len(atoms):
        raise FormatError(f"{path}: the header announces {counts['atoms']} atoms, the Atoms "
                          f"section has {len(atoms)} (truncated file?)")
    atoms = atoms[np.argsort(atoms[:, 0], kind="stable")]
    ids = atoms[:, 0].astype(np.int64)
    index = {int(t): k for k, t in enumerate(ids)}
    reference = layer = None
    if REFERENCE_SECTION in rows:
        ref = table(REFERENCE_SECTION, 5)
        ref = ref[np.argsort(ref[:, 0], kind="stable")]
        if not np.array_equal(ref[:, 0].astype(np.int64), ids):
            raise FormatError(f"{path}: the Reference section does not list the same atoms as "
                              f"Atoms ({len(ref)} rows for {len(ids)} atoms)")
        reference, layer = ref[:, 1:4], ref[:, 4].astype(np.int64)
    bonds_raw = table("Bonds", 4)
    if "bonds" in counts and counts["bonds"] != len(bonds_raw):
        raise FormatError(f"{path}: the header announces {counts['bonds']} bonds, the Bonds "
                          f"section has {len(bonds_raw)} (truncated file?)")
    try:
        bonds = np.array([[index[int(a)], index[int(b)]] for a, b in bonds_raw[:, 2:4]],
                         dtype=np.int64).reshape(-1, 2)
    except KeyError as missing:
        raise FormatError(f"{path}: a bond names atom {missing}, which is not in Atoms") from None
    return DataFile(ids=ids, types=atoms[:, 2].astype(np.int64), radius=atoms[:, 3] / 2.0,
                    position=atoms[:, 5:8], reference=reference, layer=layer, bonds=bonds,
                    bond_types=bonds_raw[:, 1].astype(np.int64), box=box)


def data_without_sections(path: str | os.PathLike, drop: tuple[str, ...] = (REFERENCE_SECTION,)
                          ) -> str:
    """The text of a data file without the named sections (MDAnalysis's LAMMPS parser does
    not know the Reference section)."""
    out, skip = [], False
    with open_text(path, "r") as f:
        for line in f:
            title = line.split("#")[0].strip()
            if title and title[0].isalpha():
                skip = title in drop
            if not skip:
                out.append(line)
    return "".join(out)


# --------------------------------------------------------------------------------------------
# dumps
# --------------------------------------------------------------------------------------------
@dataclass
class DumpFrame:
    """One snapshot of a text dump: its time step, box (3, 2) and columns by name (sorted by
    atom ID when ``id`` is a column)."""

    timestep: int
    box: np.ndarray
    columns: dict[str, np.ndarray]

    def __getitem__(self, name: str) -> np.ndarray:
        return self.columns[name]

    def __contains__(self, name: str) -> bool:
        return name in self.columns

    @property
    def positions(self) -> np.ndarray:
        """(N, 3) x y z [um]."""
        return np.column_stack([self.columns[k] for k in ("x", "y", "z")])


def read_dump(path: str | os.PathLike) -> list[DumpFrame]:
    """All snapshots of a LAMMPS text dump.

    Raises
    ------
    FormatError
        For a file that is not a text dump or ends inside a snapshot, naming the line.
    """
    with open_text(path, "r") as f:
        lines = f.read().splitlines()
    frames, i = [], 0

    def need(k: int, what: str) -> str:
        if k >= len(lines):
            raise FormatError(f"{path}, line {k + 1}: the file ends before {what} (truncated?)")
        return lines[k]

    while i < len(lines):
        if not lines[i].strip():
            i += 1
            continue
        if lines[i].strip() != "ITEM: TIMESTEP":
            raise FormatError(f"{path}, line {i + 1}: expected 'ITEM: TIMESTEP', got "
                              f"'{lines[i][:60]}' (not a LAMMPS text dump?)")
        try:
            step = int(need(i + 1, "the time step"))
            if not need(i + 2, "the atom count").startswith("ITEM: NUMBER OF ATOMS"):
                raise ValueError
            n = int(need(i + 3, "the atom count"))
            if not need(i + 4, "the box").startswith("ITEM: BOX BOUNDS"):
                raise ValueError
            box = np.array([[float(v) for v in need(i + 5 + k, "the box").split()[:2]]
                            for k in range(3)])
            header = need(i + 8, "the column names")
            if not header.startswith("ITEM: ATOMS"):
                raise ValueError
        except ValueError:
            raise FormatError(f"{path}, near line {i + 1}: malformed snapshot header") from None
        names = header.split()[2:]
        body = lines[i + 9:i + 9 + n]
        if len(body) < n:
            raise FormatError(f"{path}, line {i + 10 + len(body)}: the snapshot of step {step} "
                              f"has {len(body)} of {n} atoms (truncated?)")
        try:
            table = np.array([[float(v) for v in row.split()] for row in body]).reshape(n, -1)
        except ValueError:
            raise FormatError(f"{path}: a row of the snapshot of step {step} (from line "
                              f"{i + 10}) is not numeric or has the wrong length") from None
        if table.shape[1] != len(names):
            raise FormatError(f"{path}: the snapshot of step {step} has {table.shape[1]} columns "
                              f"for the names {names}")
        if "id" in names:
            table = table[np.argsort(table[:, names.index("id")], kind="stable")]
        frames.append(DumpFrame(step, box, {nm: table[:, k] for k, nm in enumerate(names)}))
        i += 9 + n
    if not frames:
        raise FormatError(f"{path}: no snapshot (empty file?)")
    return frames


# --------------------------------------------------------------------------------------------
# result tables
# --------------------------------------------------------------------------------------------
@dataclass
class Table:
    """A deck's result table: its comment lines, columns by name, and its status.

    ``status`` is the word of the line ``# status WORD ...`` ('running' while there is none:
    the run is going on or was killed) and ``status_line`` that whole line.
    """

    header: list[str]
    columns: dict[str, np.ndarray]
    status: str = "running"
    status_line: str = ""
    names: list[str] = field(default_factory=list)

    def __len__(self) -> int:
        return len(next(iter(self.columns.values()))) if self.columns else 0

    def __getitem__(self, name: str) -> np.ndarray:
        return self.columns[name]


def end_table(path: str | os.PathLike, status: str) -> bool:
    """Append ``# status <status>`` to the result table `path` unless it already ends with a
    status line (or does not exist). Returns whether it appended."""
    path = Path(path)
    if not path.is_file():
        return False
    lines = [ln for ln in path.read_text(errors="replace").splitlines() if ln.strip()]
    if lines and lines[-1].startswith("# status "):
        return False
    with open(path, "a") as f:
        f.write(f"# status {' '.join(status.split())}\n")
    return True


def read_table(path: str | os.PathLike) -> Table:
    """Read a result table: comment lines ('#'), the column names (the last comment line
    before the first row), rows of numbers, and the status line.

    Raises
    ------
    FormatError
        For a row whose length differs from the column names', or a value that is not a
        number (nan and inf are numbers), naming the line.
    """
    header, rows, names, status, status_line = [], [], None, "running", ""
    with open_text(path, "r") as f:
        for number, raw in enumerate(f, 1):
            line = raw.strip()
            if not line:
                continue
            if line.startswith("#"):
                if line.startswith("# status "):
                    status_line = line
                    status = line.split()[2].rstrip(":")
                else:
                    header.append(line)
                continue
            if names is None:
                if not header:
                    raise FormatError(f"{path}, line {number}: a row before any column names")
                names = header[-1].lstrip("#").split()
            words = line.split()
            if len(words) != len(names):
                raise FormatError(f"{path}, line {number}: {len(words)} values for the "
                                  f"{len(names)} columns {' '.join(names)}")
            try:
                rows.append([float(w) for w in words])
            except ValueError:
                raise FormatError(f"{path}, line {number}: a value is not a number: "
                                  f"'{line[:80]}'") from None
    if names is None:
        names = header[-1].lstrip("#").split() if header else []
    data = np.array(rows, dtype=float).reshape(-1, len(names))
    return Table(header=header, columns={n: data[:, k] for k, n in enumerate(names)},
                 status=status, status_line=status_line, names=names)
