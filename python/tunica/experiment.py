"""Experimental reference curves for the uniaxial stretch tests.

Holzapfel, Sommer, Gasser, Regitnig (2005), Am J Physiol Heart Circ Physiol 289:H2048-H2058:
Cauchy stress against stretch of the media of a human left anterior descending coronary
artery, circumferential strip (loading branch). The table ships with the package
(``tunica/data/``, with its citation and digitisation note); any other table can be given by
path. The Demiray fit of the table is built in as a closed form.
"""

from __future__ import annotations

import os
from dataclasses import dataclass
from pathlib import Path

import numpy as np

DEFAULT_CSV = "holzapfel2005_media_circumferential.csv"
# Demiray fit of the table (shared/data/README.md): sigma = a (l^2 - 1/l) exp(b (l^2 + 2/l - 3))
DEMIRAY_A_KPA = 17.15
DEMIRAY_B = 7.26


@dataclass
class Curve:
    """A stress-stretch curve: stretch [-] and Cauchy stress [kPa]."""

    stretch: np.ndarray
    stress_kpa: np.ndarray
    label: str

    def at(self, stretch: float | np.ndarray) -> np.ndarray:
        """Stress [kPa] interpolated linearly at `stretch` (nan outside the measured range)."""
        return np.interp(stretch, self.stretch, self.stress_kpa, left=np.nan, right=np.nan)


def demiray_stress(stretch: float | np.ndarray, a_kpa: float = DEMIRAY_A_KPA,
                   b: float = DEMIRAY_B) -> np.ndarray:
    """Cauchy stress [kPa] of the incompressible Demiray fit at `stretch`."""
    lam = np.asarray(stretch, dtype=float)
    return a_kpa * (lam**2 - 1.0 / lam) * np.exp(b * (lam**2 + 2.0 / lam - 3.0))


def demiray_curve(stretch_max: float = 1.33, n: int = 200) -> Curve:
    """The built-in reference: the Demiray closed form over stretch 1 to `stretch_max`."""
    lam = np.linspace(1.0, stretch_max, n)
    return Curve(lam, demiray_stress(lam), "Demiray fit (a = 17.15 kPa, b = 7.26)")


def default_csv_path() -> Path:
    """The experimental table shipped with the package (tunica/data/)."""
    return Path(__file__).resolve().parent / "data" / DEFAULT_CSV


def load_curve(path: str | os.PathLike | None = None, label: str | None = None) -> Curve:
    """Read a stress-stretch table: a CSV with a header line and columns stretch, Cauchy stress
    [kPa]. `path` None reads the table shipped with the package.

    Raises
    ------
    FileNotFoundError
        If `path` does not exist.
    ValueError
        If the file does not hold two numeric columns with stretch >= 1 increasing.
    """
    path = default_csv_path() if path is None else Path(path)
    if not path.is_file():
        raise FileNotFoundError(f"no experimental table {path}")
    data = np.genfromtxt(path, delimiter=",", skip_header=1)
    if data.ndim != 2 or data.shape[1] < 2 or not np.all(np.isfinite(data[:, :2])):
        raise ValueError(f"{path}: expected a header line and two numeric columns "
                         f"(stretch, Cauchy stress in kPa)")
    stretch, stress = data[:, 0], data[:, 1]
    if np.any(np.diff(stretch) <= 0) or stretch[0] < 1.0 - 1e-9:
        raise ValueError(f"{path}: stretch must start at >= 1 and increase")
    return Curve(stretch, stress, label or f"experiment ({path.name})")


def reference_curve(path: str | os.PathLike | None = None) -> Curve:
    """The experimental table `path`, else the one shipped with the package (Holzapfel et al.
    2005, media, circumferential)."""
    if path is not None:
        return load_curve(path)
    return load_curve(None, "Holzapfel et al. 2005, media, circumferential")


def relative_error(model_stretch: np.ndarray, model_stress: np.ndarray, reference: Curve,
                   at: np.ndarray) -> np.ndarray:
    """Relative error (model - reference) / reference of the model curve at stretches `at`,
    both curves interpolated linearly (nan where either is undefined)."""
    model = np.interp(at, model_stretch, model_stress, left=np.nan, right=np.nan)
    ref = reference.at(at)
    return (model - ref) / ref
