"""The result of a stretch test: the deck's table ``<out>.dat`` read by its column names, and
the minimiser's stopping criteria from ``<out>.log``."""

from __future__ import annotations

import csv
import math
import os
import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from ... import formats

#: the columns of <out>.dat (protocols/uniaxial/run.in) -> StretchResult attributes
COLUMNS = {"k": "k", "lambda": "lam", "F_nN": "force", "A_um2": "area", "sigma_kPa": "sigma",
           "sigma_nom_kPa": "sigma_nom", "lambda_c": "lambda_c", "lambda_x": "lambda_x",
           "lambda_r": "lambda_r", "J": "J", "n_beyond": "n_beyond", "z_max": "z_max",
           "iters": "iters", "tries": "tries", "fmax_nN": "fmax", "converged": "converged",
           "wall_s": "wall", "wall_total_s": "wall_total", "n_contacts": "n_contacts",
           "n_broken": "n_broken"}
INT_COLUMNS = ("k", "n_beyond", "iters", "tries", "converged", "n_contacts", "n_broken")
#: statuses of a run that ended on one of its stop rules (protocols/uniaxial/stop.in): a whole
#: curve, as far as the model goes
ENDED = ("finished", "locked", "ruptured", "not_converged", "overstretched")
#: every status of a result table ('running': no status line yet, the run goes on or was
#: killed; 'interrupted' and 'error' end a run early)
STATUSES = ENDED + ("interrupted", "error", "running")
MARKER = "@minimize "
CRITERION = "Stopping criterion = "


@dataclass
class StretchResult:
    """The curve of one stretch test: one array entry per increment (k = 0: relaxed sample).

    Attributes (units: um, nN, kPa, s); each is the .dat column named in ``COLUMNS``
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
    n_contacts : pairs in contact (compute pair tunica [1]); n_broken : JKR contacts that
        separated since increment 0 (0 for the other models); both -1 without pair tunica
    criterion : the minimiser's stopping criterion of the increment's last try (from the log;
        '' if unknown)
    relax_criterion : stopping criterion of the relaxation's last try
    status : one of :data:`STATUSES`: 'finished', 'locked', 'ruptured', 'not_converged',
        'overstretched', 'interrupted', 'error' or 'running' (interrupted / in
        progress)
    zstop, zcont : the run's stop threshold and the wlc continuation threshold (nan without
        wlc bonds), from the header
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
    zstop: float = math.nan
    zcont: float = math.nan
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

    @property
    def cells(self) -> int:
        """The number of cells of the sample (from the header; 0 if unknown)."""
        for line in self.header:
            m = re.search(r"\((\d+) cells\)", line)
            if m:
                return int(m.group(1))
        return 0

    @property
    def model(self) -> str:
        """The model file of the run (from the header), without folder and extension."""
        for line in self.header:
            if " model " in line:
                return Path(line.rsplit(" model ", 1)[1].strip()).stem
        return "?"

    def stress_at(self, lam: float | np.ndarray) -> float | np.ndarray:
        """sigma [kPa] at stretch `lam`, linearly interpolated (nan outside the curve)."""
        return _on_curve(lam, self.lam, self.sigma)

    def volume_ratio_at(self, lam: float | np.ndarray) -> float | np.ndarray:
        """J = lambda_c lambda_x lambda_r at stretch `lam`, linearly interpolated (nan outside
        the curve)."""
        return _on_curve(lam, self.lam, self.J)

    def lambda_at_z(self, z: float) -> float:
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
        """Stretch at the largest reaction force."""
        return float(self.lam[self.k_peak]) if len(self) else math.nan

    @property
    def sigma_peak(self) -> float:
        """Stress sigma = F / A at the largest reaction force [kPa] (the deck's "peak" in its
        rupture message). Past the peak of a JKR strip sigma can rise again while F falls (the
        mid-length section narrows); ``sigma.max()`` is then larger."""
        return float(self.sigma[self.k_peak]) if len(self) else math.nan

    @property
    def lambda_rupture(self) -> float:
        """Stretch at rupture: that of the last increment of a run that stopped as 'ruptured';
        nan for any other status."""
        return float(self.lam[-1]) if self.status == "ruptured" and len(self) else math.nan

    @property
    def lambda_lock(self) -> float:
        """Locking stretch: where the most stretched bond reaches the run's wlc continuation
        threshold zcont (the end of the wlc law; 0.95 by default, also the default zstop),
        interpolated between increments; nan without wlc bonds or if it never does."""
        return self.lambda_at_z(self.zcont) if math.isfinite(self.zcont) else math.nan

    def as_dict(self) -> dict[str, np.ndarray]:
        """The per-increment columns by their .dat names, in file order, plus 'criterion'."""
        d = {name: getattr(self, attr) for name, attr in COLUMNS.items()}
        d["criterion"] = self.criterion
        return d

    def to_csv(self, path: str | os.PathLike) -> None:
        """Write the per-increment columns as CSV (header row with the .dat column names)."""
        d = self.as_dict()
        with open(path, "w", newline="") as f:
            w = csv.writer(f)
            w.writerow(list(d))
            for i in range(len(self)):
                w.writerow([_csv_value(col[i]) for col in d.values()])


def _on_curve(x: float | np.ndarray, xp: np.ndarray, fp: np.ndarray) -> float | np.ndarray:
    """np.interp, nan outside the curve and everywhere on a curve without rows (a run stopped
    before its first increment)."""
    if len(xp) == 0:
        return np.full(np.shape(x), np.nan) if np.ndim(x) else math.nan
    return np.interp(x, xp, fp, left=np.nan, right=np.nan)


def accuracy_errors(result: StretchResult, reference: StretchResult,
                    at: tuple[float, ...] = (1.1, 1.2, 1.25)) -> dict[str, float]:
    """How far a curve is from a (tighter) reference run of the same scene.

    Returns ``sigma_<lambda>``: relative error of sigma at each stretch in `at`; ``J_<lambda>``:
    absolute error of the volume ratio J there; ``lock``: absolute error of the locking stretch;
    ``sigma_max``: the largest of the sigma errors (absolute value). Errors are nan where either
    curve does not reach.
    """
    out: dict[str, float] = {}
    for a in at:
        s, r = result.stress_at(a), reference.stress_at(a)
        out[f"sigma_{a:g}"] = float(s / r - 1.0)
        out[f"J_{a:g}"] = float(result.volume_ratio_at(a) - reference.volume_ratio_at(a))
    out["lock"] = float(result.lambda_lock - reference.lambda_lock)
    errs = [abs(out[f"sigma_{a:g}"]) for a in at]
    out["sigma_max"] = float(max(errs)) if all(map(math.isfinite, errs)) else math.nan
    return out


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


def _header_number(header: list[str], key: str) -> float:
    for line in header:
        m = re.search(rf"\b{key} (\S+?)[,\s]", line + " ")
        if m:
            try:
                return float(m.group(1))
            except ValueError:
                return math.nan
    return math.nan


def load(out: str | os.PathLike) -> StretchResult:
    """Read ``<out>.dat`` (and the stopping criteria from ``<out>.log`` if it exists).

    Raises
    ------
    FileNotFoundError
        Without ``<out>.dat``.
    tunica.formats.FormatError
        For a malformed table or one without the stretch columns (naming the file).
    """
    out = Path(out)
    dat = out.with_name(out.name + ".dat")
    table = formats.read_table(dat)
    missing = [name for name in COLUMNS if name not in table.columns]
    if missing:
        raise formats.FormatError(f"{dat}: not a stretch table, no column(s) {', '.join(missing)}")
    for name, attr in COLUMNS.items():
        if attr in INT_COLUMNS and not np.all(np.isfinite(table[name])):
            row = int(np.nonzero(~np.isfinite(table[name]))[0][0])
            raise formats.FormatError(f"{dat}: column {name} of row {row + 1} is not a number "
                                      f"({table[name][row]})")
    cols = {attr: (table[name].astype(np.int64) if attr in INT_COLUMNS else table[name])
            for name, attr in COLUMNS.items()}
    log = out.with_name(out.name + ".log")
    crit = parse_log(log) if log.is_file() else {}
    criterion = np.array([(crit.get(f"k={int(k)}") or [""])[-1] for k in cols["k"]],
                         dtype=object)
    return StretchResult(**cols, criterion=criterion,
                         relax_criterion=(crit.get("relax") or [""])[-1], status=table.status,
                         zstop=_header_number(table.header, "zstop"),
                         zcont=_header_number(table.header, "zcont"), header=table.header,
                         out=str(out))
