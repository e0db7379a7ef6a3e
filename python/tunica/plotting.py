"""Figures: stress-stretch curves against experiment (paper Fig. 5) and the stretched sample
coloured by a per-cell force measure (paper Fig. 4). Every function takes an optional
matplotlib ``ax`` and returns it."""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from .experiment import Curve


def _axes(ax):
    if ax is None:
        import matplotlib

        matplotlib.use("Agg", force=False)
        import matplotlib.pyplot as plt

        _, ax = plt.subplots(figsize=(5.5, 4.0), layout="constrained")
    return ax


def plot_stress_stretch(curves: Sequence[Curve], reference: Curve | Sequence[Curve] | None = None,
                        ax=None, marker: str = "o"):
    """Cauchy stress [kPa] against stretch for model curves, with reference curves as lines.

    Parameters
    ----------
    curves : sequence of Curve
        Model results (plotted with markers, one per increment).
    reference : Curve or sequence of Curve, optional
        Experimental or closed-form curves (plotted as lines).
    ax : matplotlib Axes, optional
    """
    ax = _axes(ax)
    refs = [] if reference is None else ([reference] if isinstance(reference, Curve)
                                         else list(reference))
    for ref, style in zip(refs, ["-", "--", ":", "-."] * len(refs)):
        ax.plot(ref.stretch, ref.stress_kpa, style, color="0.3", lw=1.5, label=ref.label)
    for curve in curves:
        ax.plot(curve.stretch, curve.stress_kpa, marker=marker, ms=3, lw=1, label=curve.label)
    ax.set_xlabel("stretch $\\lambda = L / l$")
    ax.set_ylabel("Cauchy stress $\\sigma = F / A$ [kPa]")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    return ax


def plot_sample(positions: np.ndarray, values: np.ndarray, ax=None, plane: str = "xy",
                label: str = "", cmap: str = "coolwarm", radius: float = 36.0):
    """The cells of a sample seen along the remaining axis, coloured by a per-cell value
    (e.g. the circumferential projection of the cell-cell forces on each cell).

    Parameters
    ----------
    positions : (N, 3) array
        Cell centres [um].
    values : (N,) array
        The per-cell value to colour by.
    plane : str
        The two axes shown, e.g. "xy" (axial, circumferential) for a flat strip.
    label : str
        Colour-bar label, with units.
    radius : float
        Cell radius [um], sets the marker size.
    """
    ax = _axes(ax)
    a, b = ("xyz".index(plane[0]), "xyz".index(plane[1]))
    order = np.argsort(positions[:, 3 - a - b])  # draw the top layer last
    x, y, v = positions[order, a], positions[order, b], np.asarray(values)[order]
    lim = np.nanmax(np.abs(v)) or 1.0
    # marker area in points^2 for a circle of the cell's diameter, at the figure's scale
    span = max(np.ptp(x), np.ptp(y)) + 2 * radius
    width_pt = ax.get_figure().get_size_inches()[0] * 72
    size = (2 * radius / span * width_pt * 0.55) ** 2  # the axes take ~70 % of the width
    sc = ax.scatter(x, y, c=v, s=size, cmap=cmap, vmin=-lim, vmax=lim, linewidths=0)
    ax.set_aspect("equal")
    ax.set_xlabel(f"{plane[0]} [um]")
    ax.set_ylabel(f"{plane[1]} [um]")
    ax.get_figure().colorbar(sc, ax=ax, label=label, shrink=0.8)
    return ax
