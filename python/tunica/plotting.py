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


def sensitivity_panels(curves: dict, directions: Sequence[str] = ("circumferential", "axial"),
                       names: Sequence[str] = ("lmax_c", "lmax_x", "kBT_c", "kBT_x", "C_c",
                                               "C_x")):
    """Paper Fig. 8: one panel per parameter and direction, the curves of its variations
    around the unchanged one. `curves` as tunica.calibration.sensitivity returns them
    ({(direction, name, relative change): StretchResult}). Returns (figure, axes)."""
    import matplotlib

    matplotlib.use("Agg", force=False)
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(len(directions), len(names), figsize=(2.6 * len(names),
                                                                    2.4 * len(directions)),
                             sharex=True, sharey="row", layout="constrained", squeeze=False)
    cmap = plt.get_cmap("coolwarm")
    for r, direction in enumerate(directions):
        base = curves.get((direction, "", 0.0))
        for c, name in enumerate(names):
            ax = axes[r][c]
            rels = sorted(k[2] for k in curves if k[0] == direction and k[1] == name)
            for rel in rels:
                res = curves[(direction, name, rel)]
                ax.plot(res.lam, res.sigma, color=cmap(0.5 + rel / (2 * max(map(abs, rels)))),
                        lw=1, label=f"{100 * rel:+.0f} %")
            if base is not None:
                ax.plot(base.lam, base.sigma, color="k", lw=1.5, label="Table 3")
            ax.set_title(f"{name}, {direction} pull", fontsize=8)
            if base is not None:  # the curves end steeply at their locks: show up to ~3x
                top = np.nanmax(base.sigma[base.lam <= base.lambda_lock]) if np.isfinite(
                    base.lambda_lock) else np.nanmax(base.sigma)
                ax.set_ylim(0, 1.5 * top)
            ax.grid(alpha=0.3)
            ax.tick_params(labelsize=7)
            if c == 0:
                ax.set_ylabel("sigma [kPa]", fontsize=8)
            if r == len(directions) - 1:
                ax.set_xlabel("stretch", fontsize=8)
            if r == 0:
                ax.legend(fontsize=6)
    return fig, axes


def pareto_front(cost: Sequence[float], error: Sequence[float]) -> np.ndarray:
    """Indices of the points no other point beats in both cost and error (both smaller is
    better; nan points are never on the front), ordered by cost."""
    cost, error = np.asarray(cost, float), np.asarray(error, float)
    ok = np.flatnonzero(np.isfinite(cost) & np.isfinite(error))
    front, best = [], np.inf
    for i in ok[np.lexsort((error[ok], cost[ok]))]:
        if error[i] < best:
            front.append(i)
            best = error[i]
    return np.array(front, int)


def plot_pareto(cost: Sequence[float], error: Sequence[float], labels: Sequence[str], ax=None,
                xlabel: str = "wall time [s]", ylabel: str = "error"):
    """Error against cost, log-log, the Pareto front joined. Every point carries its number
    and a key to the right of the axes names it (labels written next to the points overlap
    where many settings cost about the same); the key marks front points with *."""
    ax = _axes(ax)
    cost, error = np.asarray(cost, float), np.asarray(error, float)
    front = pareto_front(cost, error)
    ax.scatter(cost, error, s=14, color="0.5", zorder=2)
    ax.plot(cost[front], error[front], "-o", color="C3", ms=4, lw=1, zorder=3,
            label="Pareto front")
    key = []
    for n, (x, y, text) in enumerate(zip(cost, error, labels), start=1):
        shown = np.isfinite(x) and np.isfinite(y)
        if shown:
            ax.annotate(str(n), (x, y), fontsize=6, xytext=(2, 2), textcoords="offset points")
        key.append(f"{n:2d}{'*' if n - 1 in front else ' '} {text}"
                   + ("" if shown else " (not shown)"))
    ax.text(1.03, 1.0, "\n".join(key), transform=ax.transAxes, va="top", ha="left",
            fontsize=6, family="monospace")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize=8)
    return ax
