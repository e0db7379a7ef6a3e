"""Uniaxial stretch tests (paper section 4.1; MODEL.md section 6, scene 1) from Python.

The protocol lives in the LAMMPS decks ``inputs/stretch_circ.in`` and ``inputs/stretch_axial.in``
(and their include files in ``inputs/include/``); this module only runs them through the
``lammps`` module and reads what they write. A deck run and :func:`run_stretch` with the same
settings therefore give the same curve::

    lmp -in inputs/stretch_circ.in -var ftol 1 -var out results/c       # from the shell
    run_stretch(StretchConfig(ftol=1, out="results/c"))                  # the same, in Python

Any model file of ``inputs/params/`` works with the same decks, with or without wlc bonds; e.g.
the paper's section 4.1 JKR model (adhesive contact alone), stretched until it ruptures::

    lmp -in inputs/stretch_circ.in -var model inputs/params/jkr_sec41.in -var outdir results/jkr
    res = run_stretch(StretchConfig(model="inputs/params/jkr_sec41.in", outdir="results/jkr"))
    res.status, res.lambda_rupture, res.lambda_peak, res.sigma_peak, res.n_broken

Every field of :class:`StretchConfig` left at ``None`` keeps the deck's default (documented in
the decks), so ``StretchConfig()`` is exactly ``lmp -in inputs/stretch_circ.in``; a field that is
set is passed to the deck as ``-var NAME VALUE``.

Where the decks are found (:func:`find_inputs`): ``StretchConfig.inputs_dir`` if given, else the
environment variable ``TUNICA_INPUTS``, else an ``inputs/`` directory holding ``stretch_circ.in``
in the current working directory or one of its parents, else the ``inputs/`` of the source tree
this module was imported from (``PYTHONPATH=python`` in a checkout). The decks are not installed
with the package.

Outputs (paths relative to the current working directory, as for a deck run): ``<out>.dat``
(one line per increment, written by the deck as it goes), ``<out>.log`` (the LAMMPS log). The
minimiser's stopping criterion ("force tolerance", "linesearch alpha is zero", ...) is not
accessible to a deck; :func:`parse_log` reads it from the log, where the deck marks every
minimize with a line ``@minimize <label> try <n>``. :func:`load_result` reads both files, so it
also works for deck runs made from the shell.
"""

from __future__ import annotations

import csv
import math
import os
import sys
import threading
import time
from dataclasses import asdict, dataclass, field, fields
from pathlib import Path
from typing import Any, Callable

import numpy as np

DECKS = {"circumferential": "stretch_circ.in", "axial": "stretch_axial.in"}
DIRECTIONS = tuple(DECKS)
SAMPLES = ("paper", "long")
PREDICTORS = ("affine", "secant")

#: columns of ``<out>.dat`` (see inputs/include/uniaxial_stretch.in) -> StretchResult fields
COLUMNS = ("k", "lam", "force", "area", "sigma", "sigma_nom", "lambda_c", "lambda_x",
           "lambda_r", "J", "n_beyond", "z_max", "iters", "tries", "fmax", "converged",
           "wall", "wall_total", "n_contacts", "n_broken")
DAT_NAMES = ("k", "lambda", "F_nN", "A_um2", "sigma_kPa", "sigma_nom_kPa", "lambda_c",
             "lambda_x", "lambda_r", "J", "n_beyond", "z_max", "iters", "tries", "fmax_nN",
             "converged", "wall_s", "wall_total_s", "n_contacts", "n_broken")
INT_COLUMNS = ("k", "n_beyond", "iters", "tries", "converged", "n_contacts", "n_broken")
#: the columns of .dat files written before n_contacts and n_broken were appended; such rows are
#: read with n_contacts = n_broken = -1 (unknown)
LEGACY_NCOLUMNS = 18
STATUSES = ("finished", "locked", "ruptured", "not_converged", "running")
MARKER = "@minimize "
CRITERION = "Stopping criterion = "


# --------------------------------------------------------------------------------------------
# configuration
# --------------------------------------------------------------------------------------------
@dataclass
class StretchConfig:
    """Settings of one stretch test. ``None`` = the deck's default (given in brackets).

    Each field maps to the deck variable of the same name, except ``inputs_dir`` (-> ``inputs``)
    and ``extra`` (any further ``{name: value}`` deck variables, e.g. ``{"frame": ...}``).

    Attributes
    ----------
    direction : str
        'circumferential' (pull along y, ``stretch_circ.in``) or 'axial' (pull along x,
        ``stretch_axial.in``).
    sample : str
        'paper' (7.21 mm along x, 2.81 mm along y: circumferential pulls across the width, as in
        the paper) or 'long' (circumferential only: 2.81 mm along x, 7.21 mm along y, the long
        side along the pull). [paper]
    length, width, thickness, radius : float
        Sample extents along x, y, z and cell radius [um]; override ``sample``. [7210, 2810, 320,
        36]
    model : str
        Interaction include file. [inputs/params/table3_wmlc_neohookean.in]
    data, datadir : str
        Data file (generated if missing) and the directory of generated data files.
        [<datadir>/strip_<L>x<W>x<T>_R<R>.data, results/data]
    lattice_cmd : str
        Lattice generator command. [tunica-lattice; run_stretch passes
        "<python> -m tunica.cli_lattice" when tunica-lattice is not on PATH]
    dlambda, lambda_max : float
        Stretch increment and last stretch. [see inputs/include/uniaxial_stretch.in; the JKR
        model files set lambda_max 2.0]
    grip, slab : float
        Grip depth and thickness of the mid-length slab [um]. [100, 4R]
    predictor : str
        'affine' or 'secant' start of each increment's minimisation. [secant; affine with the
        JKR model files]
    zstop : float
        Stop once a bond has z = x / lmax above this (models with wlc bonds).
    rupture_drop : float
        Stop as ruptured once the reaction force falls below this fraction of its largest value
        so far (0 <= rupture_drop < 1; 0: never). [0.5]
    wlc_bonds : bool
        Whether the model has wlc bonds (compute tunica/wlc, locking). [detected from the
        model's bond style: tunica/wlc or hybrid]
    min_style, linesearch, dmax, etol, ftol, maxiter, maxeval, retries :
        Minimiser settings (inputs/include/minimizer.in); ftol in nN on the largest force
        component.
    prescale : str
        'auto' (affine pre-relaxation before relaxing) or 'none'.
    relaxed_data : str
        If given, write_data of the relaxed sample.
    out, outdir : str
        Output prefix (files <out>.dat, <out>.log) and its default directory.
        [<outdir>/stretch_<direction>_<sample>, results]
    dump : bool
        Dump the cells after every increment.
    inputs_dir : str or Path
        Directory holding the decks (see :func:`find_inputs`).
    extra : dict
        Further deck variables.
    """

    direction: str = "circumferential"
    sample: str | None = None
    length: float | None = None
    width: float | None = None
    thickness: float | None = None
    radius: float | None = None
    model: str | None = None
    data: str | None = None
    datadir: str | None = None
    lattice_cmd: str | None = None
    dlambda: float | None = None
    lambda_max: float | None = None
    grip: float | None = None
    slab: float | None = None
    predictor: str | None = None
    zstop: float | None = None
    rupture_drop: float | None = None
    wlc_bonds: bool | None = None
    min_style: str | None = None
    linesearch: str | None = None
    dmax: float | None = None
    etol: float | None = None
    ftol: float | None = None
    maxiter: int | None = None
    maxeval: int | None = None
    retries: int | None = None
    prescale: str | None = None
    relaxed_data: str | None = None
    out: str | None = None
    outdir: str | None = None
    dump: bool | None = None
    inputs_dir: str | os.PathLike | None = None
    extra: dict[str, Any] = field(default_factory=dict)

    def validate(self) -> None:
        """Raise ValueError for settings the deck would reject."""
        if self.direction not in DIRECTIONS:
            raise ValueError(f"direction = {self.direction!r} must be one of {DIRECTIONS}")
        if self.sample is not None and self.sample not in SAMPLES:
            raise ValueError(f"sample = {self.sample!r} must be one of {SAMPLES}")
        if self.predictor is not None and self.predictor not in PREDICTORS:
            raise ValueError(f"predictor = {self.predictor!r} must be one of {PREDICTORS}")
        if self.prescale is not None and self.prescale not in ("auto", "none"):
            raise ValueError(f"prescale = {self.prescale!r} must be 'auto' or 'none'")
        for name in ("length", "width", "thickness", "radius", "dlambda", "grip", "slab",
                     "dmax", "ftol", "zstop"):
            v = getattr(self, name)
            if v is not None and not (math.isfinite(float(v)) and float(v) > 0.0):
                raise ValueError(f"{name} = {v!r} must be a positive number")
        if self.lambda_max is not None and not float(self.lambda_max) >= 1.0:
            raise ValueError(f"lambda_max = {self.lambda_max!r} must be >= 1")
        if self.rupture_drop is not None and not 0.0 <= float(self.rupture_drop) < 1.0:
            raise ValueError(f"rupture_drop = {self.rupture_drop!r} must be in [0, 1)")

    def deck(self) -> Path:
        """The deck this configuration runs."""
        return find_inputs(self.inputs_dir) / DECKS[self.direction]

    def variables(self) -> dict[str, str]:
        """The deck variables to set: ``{name: value}`` for every field that is not None, plus
        ``inputs`` and ``out`` (always given, so that Python knows where the results go)."""
        out: dict[str, str] = {}
        for f in fields(self):
            if f.name in ("direction", "inputs_dir", "extra", "out"):
                continue
            v = getattr(self, f.name)
            if v is None:
                continue
            if isinstance(v, bool):
                v = ("1" if v else "0") if f.name == "wlc_bonds" else ("yes" if v else "no")
            out[f.name] = _format(v)
        out["inputs"] = str(find_inputs(self.inputs_dir))
        out["out"] = str(self.output_prefix())
        out.update({str(k): _format(v) for k, v in self.extra.items()})
        return out

    def output_prefix(self) -> Path:
        """``<out>``: where the deck writes ``<out>.dat`` and ``<out>.log``."""
        if self.out is not None:
            return Path(self.out)
        sample = self.sample or "paper"
        return Path(self.outdir or "results") / f"stretch_{self.direction}_{sample}"

    def cmdargs(self) -> list[str]:
        """``-var NAME VALUE`` arguments for lmp or lammps.lammps(cmdargs=...)."""
        args: list[str] = []
        for k, v in self.variables().items():
            args += ["-var", k, v]
        return args


def _format(v: Any) -> str:
    """A deck variable value: floats with repr precision (integral ones as integers, so that
    generated data file names match those of a deck run with -var length 600), others str."""
    if isinstance(v, float):
        return str(int(v)) if v.is_integer() and abs(v) < 1e15 else repr(v)
    return str(v)


def find_inputs(inputs_dir: str | os.PathLike | None = None) -> Path:
    """The directory holding the stretch decks (``stretch_circ.in``), made absolute.

    Looks at, in order: `inputs_dir`; the environment variable ``TUNICA_INPUTS``; ``inputs/`` in
    the current working directory and its parents; ``inputs/`` next to the ``python/`` directory
    this module was imported from (a source checkout). Raises FileNotFoundError otherwise.
    """
    tried: list[Path] = []
    if inputs_dir is not None:
        candidates = [Path(inputs_dir)]
    else:
        candidates = []
        if os.environ.get("TUNICA_INPUTS"):
            candidates.append(Path(os.environ["TUNICA_INPUTS"]))
        cwd = Path.cwd().resolve()
        candidates += [p / "inputs" for p in (cwd, *cwd.parents)]
        candidates.append(Path(__file__).resolve().parents[2] / "inputs")
    for c in candidates:
        tried.append(c)
        if (c / DECKS["circumferential"]).is_file():
            return c.resolve()
    raise FileNotFoundError(
        "cannot find the stretch decks (inputs/stretch_circ.in); run from the repository, or "
        "set StretchConfig.inputs_dir or the environment variable TUNICA_INPUTS. Tried: "
        + ", ".join(str(t) for t in tried[:6]) + (" ..." if len(tried) > 6 else ""))


# --------------------------------------------------------------------------------------------
# results
# --------------------------------------------------------------------------------------------
@dataclass
class StretchResult:
    """The curve of one stretch test: one array entry per increment (k = 0: relaxed sample).

    Attributes (units: um, nN, kPa, s)
    ----------
    k : increment index
    lam : stretch lambda = L / L0 (grip centroid distance)
    force : reaction force F on a grip along the pull [nN]
    area : deformed mid-length cross-section A [um^2]
    sigma : F / A [kPa];  sigma_nom : F / A0 [kPa]
    lambda_c, lambda_x, lambda_r : circumferential (y), axial (x), radial (z) stretches; the
        one along the pull equals lam
    J : lambda_c lambda_x lambda_r
    n_beyond : bonds past the wlc continuation threshold zcont;  z_max : largest x / lmax
        (0 and nan for a model without wlc bonds, e.g. JKR)
    iters, tries : minimiser iterations (all tries) and minimize calls of the increment
    fmax : largest force component at the end [nN];  converged : fmax <= ftol
    wall, wall_total : wall time of the increment and since the deck started [s]
    n_contacts : pairs in contact (compute pair tunica [1]: repulsive contacts, or JKR adhesive
        contacts); n_broken : JKR contacts that separated since increment 0 (0 for the other
        models). Both -1 when unknown (pair style not tunica, or a .dat file from before these
        columns existed)
    criterion : the minimiser's stopping criterion of the increment's last try (from the log;
        '' if unknown)
    relax_criterion : stopping criterion of the relaxation's last try
    status : 'finished', 'locked', 'ruptured', 'not_converged', or 'running' (interrupted / in
        progress)
    header : the comment lines of the .dat file
    out : output prefix
    """

    k: np.ndarray
    lam: np.ndarray
    force: np.ndarray
    area: np.ndarray
    sigma: np.ndarray
    sigma_nom: np.ndarray
    lambda_c: np.ndarray
    lambda_x: np.ndarray
    lambda_r: np.ndarray
    J: np.ndarray
    n_beyond: np.ndarray
    z_max: np.ndarray
    iters: np.ndarray
    tries: np.ndarray
    fmax: np.ndarray
    converged: np.ndarray
    wall: np.ndarray
    wall_total: np.ndarray
    n_contacts: np.ndarray
    n_broken: np.ndarray
    criterion: np.ndarray
    relax_criterion: str = ""
    status: str = "running"
    header: list[str] = field(default_factory=list)
    out: str = ""

    def __len__(self) -> int:
        return len(self.k)

    @property
    def direction(self) -> str:
        """'circumferential' or 'axial', from the header."""
        for line in self.header:
            if "direction " in line:
                return line.split("direction ", 1)[1].split()[0]
        return ""

    def stress_at(self, lam: float | np.ndarray) -> float | np.ndarray:
        """sigma [kPa] at stretch `lam`, linearly interpolated (nan outside the curve)."""
        return np.interp(lam, self.lam, self.sigma, left=np.nan, right=np.nan)

    def lambda_at_z(self, z: float = 0.95) -> float:
        """Stretch at which the most stretched bond first reaches z = x / lmax (linear
        interpolation of z_max between increments); nan if it never does."""
        hit = np.nonzero(self.z_max >= z)[0]
        if not len(hit):
            return math.nan
        i = hit[0]
        if i == 0:
            return float(self.lam[0])
        z0, z1 = self.z_max[i - 1], self.z_max[i]
        return float(self.lam[i - 1] + (z - z0) / (z1 - z0) * (self.lam[i] - self.lam[i - 1]))

    @property
    def has_wlc_bonds(self) -> bool:
        """Whether the model had wlc bonds (z_max is nan throughout without them)."""
        return bool(len(self.z_max)) and bool(np.all(np.isfinite(self.z_max)))

    @property
    def k_peak(self) -> int:
        """Index of the increment with the largest reaction force (0 for an empty curve)."""
        return int(np.argmax(self.force)) if len(self) else 0

    @property
    def lambda_peak(self) -> float:
        """Stretch at the largest reaction force (the ultimate stretch of a sample that
        ruptured)."""
        return float(self.lam[self.k_peak]) if len(self) else math.nan

    @property
    def sigma_peak(self) -> float:
        """Stress sigma = F / A at the largest reaction force [kPa] (the deck's "peak" in its
        rupture message). Past the peak of a JKR strip sigma can rise again while F falls (the
        mid-length section narrows); ``sigma.max()`` is then larger."""
        return float(self.sigma[self.k_peak]) if len(self) else math.nan

    @property
    def lambda_rupture(self) -> float:
        """Stretch at rupture: that of the last increment of a run that stopped as 'ruptured'
        (the first increment whose force fell below rupture_drop times the peak force, see
        inputs/include/uniaxial_stretch.in); nan for any other status."""
        return float(self.lam[-1]) if self.status == "ruptured" and len(self) else math.nan

    @property
    def lambda_lock(self) -> float:
        """Locking stretch: where the most stretched bond reaches the wlc continuation
        threshold z = 0.95 (bond_style tunica/wlc's default zcont, also the deck's default
        zstop), interpolated between increments; nan if it never does."""
        return self.lambda_at_z(0.95)

    def as_dict(self) -> dict[str, np.ndarray]:
        """The per-increment columns (numpy arrays), in file order, plus 'criterion'."""
        d = {name: getattr(self, name) for name in COLUMNS}
        d["criterion"] = self.criterion
        return d

    def to_csv(self, path: str | os.PathLike) -> None:
        """Write the per-increment columns as CSV (header row with the .dat column names)."""
        d = self.as_dict()
        names = list(DAT_NAMES) + ["criterion"]
        with open(path, "w", newline="") as f:
            w = csv.writer(f)
            w.writerow(names)
            for i in range(len(self)):
                w.writerow([_csv_value(d[c][i]) for c in list(COLUMNS) + ["criterion"]])


def _csv_value(v: Any) -> Any:
    if isinstance(v, (np.floating, float)):
        return repr(float(v))
    if isinstance(v, np.integer):
        return int(v)
    return v


def parse_log(path: str | os.PathLike) -> dict[str, list[str]]:
    """Stopping criteria per minimize label in a deck's LAMMPS log.

    Returns ``{label: [criterion of try 1, try 2, ...]}`` with label 'relax' or 'k=<k>' (the
    text after ``@minimize`` up to `` try``). A marker without a following criterion (the run
    was interrupted) gives ''.
    """
    out: dict[str, list[str]] = {}
    label = None
    with open(path, errors="replace") as f:
        for line in f:
            if line.startswith(MARKER):
                label = line[len(MARKER):].rsplit(" try ", 1)[0].strip()
                out.setdefault(label, []).append("")
            elif label is not None and CRITERION in line:
                out[label][-1] = line.split(CRITERION, 1)[1].strip()
                label = None
    return out


def read_dat(path: str | os.PathLike) -> tuple[list[str], np.ndarray, str]:
    """Header lines, data table (rows x len(COLUMNS)) and status of a deck's ``.dat`` file.

    Rows of the older 18-column layout (before n_contacts and n_broken) get -1 in those."""
    header, rows, status = [], [], "running"
    with open(path) as f:
        for line in f:
            line = line.strip()
            if not line:
                continue
            if line.startswith("#"):
                header.append(line)
                if line.startswith("# status "):
                    status = line.split()[2]
                continue
            vals = line.split()
            if len(vals) == len(COLUMNS):
                rows.append([float(v) for v in vals])
            elif len(vals) == LEGACY_NCOLUMNS:
                rows.append([float(v) for v in vals] + [-1.0] * (len(COLUMNS) - len(vals)))
    table = np.array(rows, dtype=float).reshape(-1, len(COLUMNS))
    return header, table, status


def load_result(out: str | os.PathLike) -> StretchResult:
    """Read ``<out>.dat`` (and the stopping criteria from ``<out>.log`` if it exists)."""
    out = Path(out)
    header, table, status = read_dat(out.with_name(out.name + ".dat"))
    cols = {}
    for i, name in enumerate(COLUMNS):
        cols[name] = table[:, i].astype(np.int64) if name in INT_COLUMNS else table[:, i]
    log = out.with_name(out.name + ".log")
    crit = parse_log(log) if log.is_file() else {}
    criterion = np.array([(crit.get(f"k={int(k)}") or [""])[-1] for k in cols["k"]],
                         dtype=object)
    return StretchResult(**cols, criterion=criterion,
                         relax_criterion=(crit.get("relax") or [""])[-1], status=status,
                         header=header, out=str(out))


# --------------------------------------------------------------------------------------------
# running
# --------------------------------------------------------------------------------------------
def _default_lattice_cmd() -> str | None:
    """'<python> -m tunica.cli_lattice' when tunica-lattice is not on PATH, else None."""
    import shutil

    if shutil.which("tunica-lattice"):
        return None
    return f"{sys.executable} -m tunica.cli_lattice"


def _print_row(row: dict[str, float]) -> None:
    print(f"  k={int(row['k']):3d}  lambda={row['lam']:.4f}  sigma={row['sigma']:.6g} kPa  "
          f"J={row['J']:.4f}  z_max={row['z_max']:.4f}  contacts={int(row['n_contacts'])}  "
          f"broken={int(row['n_broken'])}  iters={int(row['iters'])}  tries={int(row['tries'])}  "
          f"wall={row['wall']:.1f} s", flush=True)


class _Tail(threading.Thread):
    """Background thread: report the rows the deck appends to <out>.dat."""

    def __init__(self, path: Path, callback: Callable[[dict[str, float]], None]):
        super().__init__(daemon=True)
        self.path, self.callback = path, callback
        self.stop = threading.Event()
        self.seen = 0

    def poll(self) -> None:
        try:
            _, table, _ = read_dat(self.path)
        except (OSError, ValueError):
            return
        for row in table[self.seen:]:
            self.callback(dict(zip(COLUMNS, row)))
        self.seen = max(self.seen, len(table))

    def run(self) -> None:
        while not self.stop.wait(0.5):
            self.poll()


def run_stretch(config: StretchConfig | None = None, lmp: Any = None,
                progress: bool | Callable[[dict[str, float]], None] = True) -> StretchResult:
    """Run the stretch deck of `config` through the lammps module and return its curve.

    Parameters
    ----------
    config : StretchConfig, optional
        Settings (default: the deck's defaults, circumferential).
    lmp : lammps.lammps, optional
        A fresh LAMMPS instance (no simulation box yet) with the tunica plugin loaded, e.g.
        ``tunica.lammps(cmdargs=["-screen", "none"])``; the deck variables are then defined with
        ``variable NAME index VALUE`` commands before the deck runs. By default a new instance is
        made with ``-var`` command-line arguments, ``-log none -screen none``, and closed at the
        end. Under MPI (mpi4py) every rank must call this function.
    progress : bool or callable
        True: print one line per finished increment (read from <out>.dat as the deck writes it);
        a callable gets each row as a dict instead; False: silent.

    Returns
    -------
    StretchResult
        Read from <out>.dat and <out>.log after the deck has finished.
    """
    config = StretchConfig() if config is None else config
    config.validate()
    if config.lattice_cmd is None and _default_lattice_cmd() is not None:
        config = StretchConfig(**{**asdict(config), "lattice_cmd": _default_lattice_cmd()})
    deck = config.deck()
    prefix = config.output_prefix()
    prefix.parent.mkdir(parents=True, exist_ok=True)
    dat = prefix.with_name(prefix.name + ".dat")
    if dat.exists():
        dat.unlink()  # so that progress does not report an older run's rows
    own = lmp is None
    if own:
        import tunica

        lmp = tunica.lammps(cmdargs=["-log", "none", "-screen", "none", "-nocite"]
                            + config.cmdargs())
    else:
        for name, value in config.variables().items():
            lmp.command(f'variable {name} index "{value}"' if " " in value
                        else f"variable {name} index {value}")
    tail = None
    if progress:
        tail = _Tail(dat, progress if callable(progress) else _print_row)
        tail.start()
    t0 = time.perf_counter()
    try:
        lmp.file(str(deck))
    finally:
        if tail is not None:
            tail.stop.set()
            tail.join()
            tail.poll()
        if own:
            lmp.close()
        else:
            lmp.flush_buffers()
    result = load_result(prefix)
    if progress and not callable(progress):
        print(f"  {config.direction}: {result.status}, {len(result)} increments, "
              f"{time.perf_counter() - t0:.1f} s, results in {dat}", flush=True)
    return result
