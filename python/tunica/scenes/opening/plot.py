"""Pictures of the residual-stress scenes (paper Fig. 9) and of the opening-angle study. Every
function takes an optional matplotlib ``ax`` (or ``axes``) and returns it."""

from __future__ import annotations

from pathlib import Path
from typing import Sequence

import numpy as np

from ... import formats
from .result import OpeningResult, arc_coordinate, load_frame


def cell_stress(frame: formats.DumpFrame, geometry: str) -> np.ndarray:
    """Each cell's stress along the wall in its plane of bending [kPa] (tension > 0): the
    circumferential component e_theta.S.e_theta about the x axis for a ring (theta from the
    cell's current position), the axial S_xx for a strip; S is the per-cell stress of the
    pair and bond forces (compute stress/atom, nN um) divided by the cell volume."""
    s = [frame[f"c_CellStress[{k}]"] for k in range(1, 7)]  # xx yy zz xy xz yz
    volume = 4.0 / 3.0 * np.pi * frame["radius"] ** 3
    if geometry == "ring":
        theta = np.arctan2(frame["z"], frame["y"])
        sn, cs = np.sin(theta), np.cos(theta)
        comp = s[1] * sn ** 2 - 2.0 * s[5] * sn * cs + s[2] * cs ** 2
    else:
        comp = s[0]
    return comp / volume


def plot_state(frame: formats.DumpFrame, geometry: str, ax=None, colour: str = "stress",
               limit: float | None = None, title: str = "",
               outline: formats.DumpFrame | None = None, magnify: float = 1.0):
    """One state of a scene in its plane of bending (y-z for a ring, x-z for a strip), each
    cell a disc of its diameter coloured by :func:`cell_stress` (``colour="stress"``, symmetric
    scale up to `limit` kPa), by its change from the `outline` state (``"change"``) or by its
    layer (``"layer"``); `outline`: another state drawn as grey circles
    underneath (the reference, to see the change), and with it `magnify`: the cells drawn at
    outline + magnify x (displacement from the outline less that of the wall's middle, the
    cells within 5 % of its length of the middle: the free wall's drift removed), both dumps
    sorted by id as the decks write them."""
    from ...plotting import _axes

    from matplotlib.collections import EllipseCollection

    ax = _axes(ax)
    a, b = (1, 2) if geometry == "ring" else (0, 2)
    p = frame.positions
    if outline is not None and magnify != 1.0:
        ref = np.column_stack([frame[f"d2_xref[{k}]"] for k in (1, 2, 3)])
        s = arc_coordinate(ref, geometry)
        middle = np.abs(s - 0.5 * (s.min() + s.max())) <= 0.05 * (s.max() - s.min())
        disp = p - outline.positions
        p = outline.positions + magnify * (disp - disp[middle].mean(axis=0))
    order = np.argsort(p[:, 3 - a - b])  # the nearest cells drawn last
    d = 2.0 * frame["radius"][order]
    if colour == "layer":
        values, cmap, label = frame["i_layer"], "viridis", "layer (0 = inner)"
        vmin, vmax = 0, frame["i_layer"].max()
    elif colour in ("stress", "change"):
        values = cell_stress(frame, geometry)
        label = ("circumferential" if geometry == "ring" else "axial") + " stress [kPa]"
        if colour == "change":
            if outline is None:
                raise ValueError("colour = 'change' needs the outline state to subtract")
            values = values - cell_stress(outline, geometry)
            label = label.replace("stress", "stress change")
        lim = limit or float(np.nanmax(np.abs(values))) or 1.0
        values, cmap, vmin, vmax = values, "coolwarm", -lim, lim
    else:
        raise ValueError(f"colour = {colour!r} must be 'stress', 'change' or 'layer'")
    if outline is not None:
        ax.add_collection(EllipseCollection(
            2.0 * outline["radius"], 2.0 * outline["radius"], np.zeros(len(outline["radius"])),
            units="xy", offsets=outline.positions[:, [a, b]], offset_transform=ax.transData,
            facecolors="none", edgecolors="0.75", linewidths=0.3))
    cells = EllipseCollection(d, d, np.zeros(len(d)), units="xy", offsets=p[order][:, [a, b]],
                              offset_transform=ax.transData, cmap=cmap, linewidths=0)
    cells.set_array(np.asarray(values, dtype=float)[order])
    cells.set_clim(vmin, vmax)
    ax.add_collection(cells)
    ax.autoscale_view()
    sc = cells
    ax.set_aspect("equal")
    ax.set_xlabel(f"{'xyz'[a]} [um]")
    ax.set_ylabel(f"{'xyz'[b]} [um]")
    ax.set_title(title, fontsize=8)
    ax.get_figure().colorbar(sc, ax=ax, label=label, shrink=0.7)
    return ax


def state_figure(result: OpeningResult, path: str | Path, colour: str = "stress",
                 magnify: float | None = None) -> Path:
    """Before (the homogeneous wall) and after (the stronger outer layer), side by side, with
    the measured angles and curvatures in the titles; written to `path`. `colour`: "stress"
    (both states on one scale), "change" (the reference's stress, and the final state
    coloured by its stress change from the reference: the residual stress the stronger layer
    adds) or "layer". `magnify`: the
    displacement from the reference state enlarged in the second picture (default 5 for a
    ring, 20 for a strip, whose bending is a few um over mm; said in its title)."""
    if magnify is None:
        magnify = 5.0 if result.geometry == "ring" else 20.0
    import matplotlib

    matplotlib.use("Agg", force=False)
    import matplotlib.pyplot as plt

    frames = [load_frame(f"{result.out}_{k}.dump") for k in ("reference", "final")]
    fig, axes = plt.subplots(1, 2, figsize=(10, 4.5) if result.geometry == "ring" else (11, 3),
                             layout="constrained")
    lim = None
    if colour == "stress":
        lim = max(float(np.nanmax(np.abs(cell_stress(f, result.geometry)))) for f in frames)
    if result.geometry == "strip":  # a long thin strip: one above the other
        plt.close(fig)
        fig, axes = plt.subplots(2, 1, figsize=(10, 4.5), layout="constrained")
    for ax, frame, state, name in zip(axes, frames, (result.reference, result.final),
                                      ("homogeneous wall (reference)", "stronger outer layer")):
        text = f"{name}: curvature {state.curvature:.3g} 1/mm"
        if result.geometry == "ring":
            text += f", opening angle {state.opening_angle:.2f} deg"
        final = frame is frames[1]
        if final and magnify != 1.0:
            text += f"\n(displacement from the reference x {magnify:g}; grey: the reference)"
        how = colour if final or colour != "change" else "stress"
        plot_state(frame, result.geometry, ax=ax, colour=how,
                   limit=None if colour == "change" else lim, title=text,
                   outline=frames[0] if final else None, magnify=magnify if final else 1.0)
    fig.suptitle(f"{result.geometry}: outer layer kBT_c +{result.increase_c:.3g} %, kBT_x "
                 f"+{result.increase_x:.3g} % (paper section 4.3, Fig. 9)", fontsize=9)
    path = Path(path)
    fig.savefig(path, dpi=150)
    plt.close(fig)
    return path


def plot_study(increase: Sequence[float], ring_opening: Sequence[float],
               strip_curvature: Sequence[float], axes=None):
    """The opening-angle study: the ring's opening angle gained [deg] and the strip's
    curvature change [1/mm] against the outer layer's increase [%]."""
    import matplotlib

    matplotlib.use("Agg", force=False)
    import matplotlib.pyplot as plt

    if axes is None:
        _, axes = plt.subplots(1, 2, figsize=(9, 3.6), layout="constrained")
    axes[0].plot(increase, ring_opening, "o-")
    axes[0].set_xlabel("outer layer kBT increase [%]")
    axes[0].set_ylabel("ring: opening angle gained [deg]")
    axes[1].plot(increase, strip_curvature, "s-", color="C1")
    axes[1].set_xlabel("outer layer kBT increase [%]")
    axes[1].set_ylabel("strip: curvature change [1/mm]")
    for ax in axes:
        ax.grid(alpha=0.3)
    return axes
