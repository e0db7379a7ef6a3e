"""Post-processing of stretch runs: CSV, stress-stretch figure against experiment (paper
Fig. 5), the numbers to judge a curve by, and a picture of the stretched sample (paper Fig. 4).

Command line (console script ``tunica-stretch-report``)::

    tunica-stretch-report results/stretch_circumferential_paper [more prefixes ...]
        [--experiment CSV] [--png FILE]

Each prefix is a deck's output prefix (``<prefix>.dat`` and ``<prefix>.log``).
"""

from __future__ import annotations

import argparse
import math
import os
import sys
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ... import experiment, formats
from .result import COLUMNS, StretchResult, load

CHECK_STRETCHES = (1.1, 1.2, 1.3)


@dataclass
class CurveSummary:
    """Figures of one stretch curve (stresses in kPa)."""

    label: str
    sigma_at: dict[float, float]
    lambda_max: float
    lambda_lock: float
    J_range: tuple[float, float]
    error_at: dict[float, float]          # relative error against the reference
    error_range: tuple[float, float]      # stretch range the mean error covers
    mean_abs_error: float
    max_abs_error: float
    converged: bool
    status: str

    def lines(self) -> list[str]:
        fmt = lambda v: "n/a" if not np.isfinite(v) else f"{v:.4g}"  # noqa: E731
        out = [f"{self.label}: status {self.status}, every increment converged: {self.converged}",
               "  sigma [kPa] at lambda " + ", ".join(f"{k}: {fmt(v)}"
                                                   for k, v in self.sigma_at.items()),
               f"  last stretch {self.lambda_max:.4f}, locking stretch (z_max = zcont) "
               f"{fmt(self.lambda_lock)}, J in [{self.J_range[0]:.3f}, {self.J_range[1]:.3f}]"]
        if self.error_at:
            out.append("  relative error vs reference at lambda " + ", ".join(
                f"{k}: {fmt(100 * v)} %" for k, v in self.error_at.items()))
            out.append(f"  over lambda {self.error_range[0]:.3f}-{self.error_range[1]:.3f}: mean "
                       f"|error| {fmt(100 * self.mean_abs_error)} %, max "
                       f"{fmt(100 * self.max_abs_error)} %")
        return out


def summarize(result: StretchResult, reference: experiment.Curve | None = None,
              lo: float = 1.1, hi: float = 1.33) -> CurveSummary:
    """Stresses at lambda = 1.1, 1.2, 1.3 and, with a reference curve, the relative errors
    there and over the reference points with lo <= lambda <= min(hi, last model stretch).
    Increments with a non-finite stretch or stress are left out."""
    ok = np.isfinite(result.lam) & np.isfinite(result.sigma)
    lam, sigma = result.lam[ok], result.sigma[ok]
    sigma_at = {x: float(np.interp(x, lam, sigma, left=np.nan, right=np.nan)) if len(lam)
                else math.nan for x in CHECK_STRETCHES}
    err_at, mean_err, max_err, span = {}, math.nan, math.nan, (lo, hi)
    if reference is not None and len(lam):
        err_at = {x: float(experiment.relative_error(lam, sigma, reference, np.array([x]))[0])
                  for x in CHECK_STRETCHES}
        top = min(hi, float(lam.max()))
        pts = reference.stretch[(reference.stretch >= lo) & (reference.stretch <= top)]
        if len(pts):
            err = experiment.relative_error(lam, sigma, reference, pts)
            mean_err, max_err = float(np.nanmean(np.abs(err))), float(np.nanmax(np.abs(err)))
        span = (lo, top)
    return CurveSummary(
        label=f"{result.direction} ({Path(result.out).name})", sigma_at=sigma_at,
        lambda_max=float(np.nanmax(result.lam)), lambda_lock=result.lambda_lock,
        J_range=(float(np.nanmin(result.J)), float(np.nanmax(result.J))), error_at=err_at,
        error_range=span, mean_abs_error=mean_err, max_abs_error=max_err,
        converged=bool(np.all(result.converged == 1)), status=result.status)


def curve_of(result: StretchResult) -> experiment.Curve:
    """The model curve (sigma against lambda) of a stretch run."""
    return experiment.Curve(result.lam, result.sigma, f"model, {result.direction}")


def stress_stretch_figure_of(curves: list[experiment.Curve], reference: experiment.Curve | None,
                             path: str | Path, title: str = "") -> Path:
    """Write a stress-stretch figure of model curves, the reference and the Demiray fit."""
    from ...plotting import plot_stress_stretch

    refs = [reference] if reference is not None else []
    if reference is None or "Demiray" not in reference.label:
        refs.append(experiment.demiray_curve())
    ax = plot_stress_stretch(curves, refs)
    ax.set_title(title, fontsize=8)
    path = Path(path)
    ax.get_figure().savefig(path, dpi=150)
    return path


def stress_stretch_figure(results: list[StretchResult], reference: experiment.Curve | None,
                          path: str | Path) -> Path:
    """Write the stress-stretch figure of stretch runs to `path`."""
    models = sorted({r.model for r in results})
    return stress_stretch_figure_of([curve_of(r) for r in results], reference, path,
                                    "uniaxial stretch, model " + ", ".join(models))


PULL_COLUMN = {"circumferential": "c_stress[2]", "axial": "c_stress[1]"}


def sample_figure(dump: str | Path, direction: str, path: str | Path) -> Path:
    """Picture of the stretched strip (x-y plane, paper Fig. 4) coloured by each cell's
    stress along the pull, S_pull / V_cell [kPa] (tension > 0; LAMMPS's per-atom stress is
    the negative of the per-atom pressure times volume), from a dump with the columns
    ``id radius x y z c_stress[1] c_stress[2] c_stress[3]`` (compute stress/atom of the pair
    and bond forces: the projection of the cell-cell forces on the pull direction)."""
    from ...plotting import plot_sample

    frame = formats.read_dump(dump)[-1]
    key = PULL_COLUMN[direction]
    if key not in frame:
        raise ValueError(f"{dump}: no column {key} (needs compute stress/atom as c_stress)")
    volume = 4.0 / 3.0 * np.pi * frame["radius"] ** 3
    stress = frame[key] / volume
    ax = plot_sample(frame.positions, stress, plane="xy", radius=float(frame["radius"].max()),
                     label="stress along the pull [kPa]")
    ax.set_title(f"{direction} stretch, last increment (tension > 0): x axial, y circumferential",
                 fontsize=8)
    path = Path(path)
    ax.get_figure().savefig(path, dpi=150)
    return path


def non_finite_rows(result: StretchResult) -> dict[str, list[int]]:
    """{column: increments k} of the .dat columns that hold nan or inf (z_max of a model
    without wlc bonds is nan by definition and left out)."""
    bad = {}
    for name, attr in COLUMNS.items():
        if attr == "z_max" and not np.any(np.isfinite(result.z_max)):
            continue
        values = getattr(result, attr)
        if values.dtype.kind == "f" and not np.all(np.isfinite(values)):
            bad[name] = [int(k) for k in result.k[~np.isfinite(values)]]
    return bad


def _check_figure_path(path: str | Path) -> str | None:
    """Why matplotlib could not write a figure to `path` (None if it can)."""
    import matplotlib

    matplotlib.use("Agg", force=False)
    from matplotlib.backend_bases import FigureCanvasBase

    path = Path(path)
    ext = path.suffix.lstrip(".").lower()
    if ext not in FigureCanvasBase.get_supported_filetypes():
        return (f"{path}: unknown figure format '.{ext}' (use one of "
                f"{', '.join(sorted(FigureCanvasBase.get_supported_filetypes()))})")
    folder = path.parent if str(path.parent) else Path(".")
    if not folder.is_dir():
        return f"{path}: no folder {folder}"
    if not os.access(folder, os.W_OK):
        return f"{path}: the folder {folder} is not writable"
    return None


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="tunica-stretch-report", description=__doc__.split(
        "\n\n")[0], formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("prefix", nargs="+", help="output prefix of a stretch deck run")
    parser.add_argument("--experiment", default=None,
                        help="CSV of stretch, Cauchy stress [kPa] (default: the Holzapfel 2005 "
                             "table shipped with the package)")
    parser.add_argument("--png", default=None, help="figure path (default <first prefix>.png)")
    args = parser.parse_args(argv)
    png = args.png or f"{args.prefix[0]}.png"
    problem = _check_figure_path(png)
    if problem:
        print(f"ERROR: {problem}", file=sys.stderr)
        return 2
    try:
        results = [load(p) for p in args.prefix]
        reference = experiment.reference_curve(args.experiment)
    except (OSError, ValueError) as exc:  # FormatError is a ValueError
        print(f"ERROR: {exc}", file=sys.stderr)
        return 2
    for prefix, result in zip(args.prefix, results):
        if len(result) == 0:
            print(f"ERROR: {prefix}.dat holds no increment yet (status {result.status})",
                  file=sys.stderr)
            return 2
        for column, ks in non_finite_rows(result).items():
            print(f"WARNING: {prefix}.dat: {column} is nan or inf at increment(s) k = "
                  f"{', '.join(map(str, ks))}; those points are left out of the errors",
                  file=sys.stderr)
        if result.status not in ("finished", "locked", "ruptured"):
            print(f"WARNING: {prefix}.dat: the run ended with status '{result.status}'",
                  file=sys.stderr)
        result.to_csv(f"{prefix}.csv")
        print(f"wrote {prefix}.csv")
        # only the circumferential experiment exists: compare circumferential curves only
        ref = reference if result.direction == "circumferential" else None
        print("\n".join(summarize(result, ref).lines()))
        dump = Path(f"{prefix}_final.dump")
        if dump.is_file():
            print(f"wrote {sample_figure(dump, result.direction, f'{prefix}_cells.png')}")
    written = stress_stretch_figure(results, reference, png)
    print(f"wrote {written} (reference: {reference.label})")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
