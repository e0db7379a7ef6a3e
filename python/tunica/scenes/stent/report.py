"""Figures and numbers of a stent deployment run (paper Fig. 10).

Command line (``tunica-stent report OUT [--figures DIR]``), OUT the run's output prefix:

- ``<figures>/stent_struts.png``: the relaxed tube, the cells under the struts in red
  (paper Fig. 10a; the far half seen from the lumen), and the strut pattern on the unrolled
  inner surface;
- ``<figures>/stent_hoop.png``: the per-cell circumferential stress sigma_theta_theta at the
  ends of stage 1 (5 %) and stage 2 (10 %) (paper Fig. 10b,c), on the deformed tube (the
  far half, seen from the lumen) and unrolled (inner layer);
- ``<figures>/stent_profiles.png``: along the axis, the mean radial displacement of the inner
  layer and of the whole wall, and the mean and largest circumferential stress per bin;
- the numbers (:func:`summary`) printed as text.

Stresses in kPa (tension positive), lengths in um.
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np

from .result import StentResult, StageState, load

STAGE_LABEL = {0: "relaxed", 1: "stage 1", 2: "stage 2"}


def _plt():
    import matplotlib

    matplotlib.use("Agg", force=False)
    import matplotlib.pyplot as plt

    return plt


def summary(res: StentResult) -> dict:
    """The numbers of a run: cells, strut cells, and per stage the strut u_r, the largest,
    mean and smallest circumferential stress (with the cell where the largest is: layer,
    under a strut or not, axial position), the free cells' u_r range and the mean u_r of the
    tube's end rows [um].

    Returns
    -------
    dict
        ``{"cells", "strut_cells", "stages": {k: {...}}, "table": ...}``.
    """
    out: dict = {"cells": None, "strut_cells": int(len(res.strut_ids)), "stages": {}}
    rows = res.stage_rows()
    t = res.table
    for k, st in sorted(res.stages.items()):
        out["cells"] = int(len(st.ids))
        hoop, ur = st.hoop, st.ur
        i = int(np.argmax(hoop))
        x = st.relaxed[:, 0]
        ends = (x < x.min() + 40.0) | (x > x.max() - 40.0)
        inner = st.layer == 0
        outer = st.layer == st.layer.max()
        row = rows[k] if k < len(rows) else None
        out["stages"][k] = {
            "delta_um": float(t["delta_um"][row]) if row is not None else float("nan"),
            "ur_strut_um": (float(ur[st.strut].min()), float(ur[st.strut].max()))
            if st.strut.any() else (float("nan"),) * 2,
            "ur_free_um": (float(ur[~st.strut].min()), float(ur[~st.strut].max())),
            "ur_ends_mean_um": float(ur[ends].mean()),
            "ur_outer_max_um": float(ur[outer].max()),
            "hoop_max_kPa": float(hoop[i]),
            "hoop_max_cell": {"id": int(st.ids[i]), "layer": int(st.layer[i]),
                              "strut": bool(st.strut[i]), "x_um": float(x[i])},
            "hoop_mean_kPa": float(hoop.mean()),
            "hoop_min_kPa": float(hoop.min()),
            "hoop_inner_mean_kPa": float(hoop[inner].mean()),
            "hoop_outer_mean_kPa": float(hoop[outer].mean()),
            "fmax_nN": float(t["fmax_nN"][row]) if row is not None else float("nan"),
            "wall_s": float(t["wall_total_s"][row]) if row is not None else float("nan"),
        }
    out["iterations"] = int(np.sum(t["iters"][1:])) if len(t) else 0
    out["drive"] = "dynamics" if res.check is not None or "drive dynamics" in " ".join(
        t.header) else "minimize"
    out["unit"] = "dynamics steps" if out["drive"] == "dynamics" else "minimizer iterations"
    out["check"] = {}
    if res.check is not None:
        c = res.check
        for i, k in enumerate(c["stage"].astype(int)):
            out["check"][int(k)] = {name: float(c[name][i]) for name in c.names if name != "stage"}
    return out


def summary_lines(res: StentResult) -> list[str]:
    """:func:`summary` as text lines."""
    s = summary(res)
    lines = [f"stent run {res.out}: status {res.status}, {s['cells']} cells, "
             f"{s['strut_cells']} under the struts, {s['iterations']} {s['unit']} "
             f"(drive {s['drive']})"]
    for k, v in s["stages"].items():
        c = v["hoop_max_cell"]
        lines.append(
            f"  {STAGE_LABEL[k]} (struts u_r target {v['delta_um']:.4g} um): struts u_r "
            f"{v['ur_strut_um'][0]:.4g}..{v['ur_strut_um'][1]:.4g} um, free u_r "
            f"{v['ur_free_um'][0]:.3g}..{v['ur_free_um'][1]:.3g} um, ends mean u_r "
            f"{v['ur_ends_mean_um']:.3g} um, outer layer max u_r {v['ur_outer_max_um']:.3g} um")
        lines.append(
            f"    sigma_tt max {v['hoop_max_kPa']:.4g} kPa (cell {c['id']}, layer {c['layer']}, "
            f"{'strut' if c['strut'] else 'free'}, x {c['x_um']:.0f} um), mean "
            f"{v['hoop_mean_kPa']:.4g}, min {v['hoop_min_kPa']:.4g}, inner-layer mean "
            f"{v['hoop_inner_mean_kPa']:.4g}, outer-layer mean {v['hoop_outer_mean_kPa']:.4g} kPa;"
            f" fmax {v['fmax_nN']:.3g} nN, wall clock {v['wall_s']:.0f} s")
        if k in s["check"]:
            c = s["check"][k]
            lines.append(
                f"    minimize check: {c['iters']:.0f} iterations to fmax {c['fmax_min_nN']:.3g} "
                f"nN; cells moved by at most {c['dx_max_um']:.3g} um (rms {c['dx_rms_um']:.3g}),"
                f" sigma_tt by at most {c['dstt_max_kPa']:.3g} kPa; largest sigma_tt "
                f"{c['stt_max_min_kPa']:.5g} kPa")
    return lines


def _unrolled(st: StageState, positions: np.ndarray, radius: float):
    theta = np.mod(np.arctan2(positions[:, 2], positions[:, 1]), 2 * np.pi)
    return positions[:, 0], radius * theta


def _marker(ax, span_x: float, span_y: float, radius: float) -> float:
    fig = ax.get_figure()
    bbox = ax.get_position()
    w = fig.get_size_inches()[0] * bbox.width * 72
    h = fig.get_size_inches()[1] * bbox.height * 72
    scale = min(w / span_x, h / span_y)
    return (2 * radius * scale * 0.9) ** 2


def _unrolled_panel(ax, res: StentResult, st: StageState, values, **scatter):
    """The inner layer on the unrolled inner surface: arc length R_in theta across, the
    relaxed axial position up (one marker per cell, about its diameter)."""
    inner = st.layer == 0
    x, s = _unrolled(st, st.relaxed[inner], res.inner_radius)
    radius = float(np.median(st.radius))
    size = _marker(ax, np.ptp(s) + 2 * radius, np.ptp(x) + 2 * radius, radius)
    sc = ax.scatter(s, x, s=size, c=values[inner] if scatter.get("cmap") else values,
                    linewidths=0, **scatter)
    ax.set_aspect("equal")
    ax.set_xlim(s.min() - radius, s.max() + radius)
    ax.set_ylim(x.min() - radius, x.max() + radius)
    ax.set_xlabel(r"arc length $R_{in}\,\theta$ [um]")
    ax.set_ylabel("axial x [um]")
    return sc


def _tube3d(fig, spec, st: StageState, pos: np.ndarray, values, **scatter):
    """The far half (y > 0 in the relaxed tube) seen from the side (from -y, slightly from
    above), the axis horizontal: the inner surface, where the struts push, faces the viewer
    (the near half is left out)."""
    ax = fig.add_subplot(spec, projection="3d")
    half = st.relaxed[:, 1] > 0
    p = pos[half]
    v = values[half] if scatter.get("cmap") else np.asarray(values)[half]
    order = np.argsort(-p[:, 1])  # far cells first
    p, v = p[order], v[order]
    span = np.ptp(st.relaxed, axis=0)
    ax.set_box_aspect((span[0], 0.5 * span[1], span[2]))
    ax.view_init(elev=20, azim=-90)
    radius = float(np.median(st.radius))
    bbox = ax.get_position()
    width_pt = fig.get_size_inches()[0] * bbox.width * 72
    size = (2 * radius / max(span[0], span[2]) * width_pt * 0.7) ** 2
    sc = ax.scatter(p[:, 0], p[:, 1], p[:, 2], c=v, s=size, linewidths=0, depthshade=False,
                    **scatter)
    ax.set_axis_off()
    return ax, sc


def plot_struts(res: StentResult, path: str | Path) -> Path:
    """Fig. 10a: the relaxed tube with the strut cells in red (the far half seen from the
    lumen, and the inner layer unrolled)."""
    plt = _plt()
    st = res.stages[0]
    fig = plt.figure(figsize=(12, 4))
    gs = fig.add_gridspec(1, 2, width_ratios=[1, 2])
    colors = np.where(st.strut, "tab:red", "0.8")
    ax, _ = _tube3d(fig, gs[0, 0], st, st.position, colors)
    ax.set_title("relaxed tube, far half seen from the lumen", fontsize=9)
    ax2 = fig.add_subplot(gs[0, 1])
    _unrolled_panel(ax2, res, st, colors[st.layer == 0])
    ax2.set_title(f"inner layer unrolled: {int(st.strut.sum())} cells under the struts (red)",
                  fontsize=9)
    fig.tight_layout()
    path = Path(path)
    fig.savefig(path, dpi=130)
    plt.close(fig)
    return path


def plot_hoop(res: StentResult, path: str | Path, stages=(1, 2)) -> Path:
    """Fig. 10b,c: per-cell circumferential stress at the end of each stage: the deformed
    tube (far half seen from the lumen) and the inner layer unrolled, one colour scale for all
    panels (0.2 and 99.8 percentiles of the cells)."""
    plt = _plt()
    stages = [k for k in stages if k in res.stages]
    hi = max(float(np.percentile(res.stages[k].hoop, 99.8)) for k in stages)
    lo = min(min(float(np.percentile(res.stages[k].hoop, 0.2)) for k in stages), 0.0)
    fig = plt.figure(figsize=(12, 3.8 * len(stages)))
    gs = fig.add_gridspec(len(stages), 3, width_ratios=[1, 2, 0.05])
    sc = None
    for row, k in enumerate(stages):
        st = res.stages[k]
        delta = float(res.table["delta_um"][res.stage_rows()[k]])
        kw = dict(cmap="viridis", vmin=lo, vmax=hi)
        ax, _ = _tube3d(fig, gs[row, 0], st, st.position, st.hoop, **kw)
        ax.set_title(f"{STAGE_LABEL[k]}: struts at u_r = {delta:.4g} um = "
                     f"{100 * delta / res.inner_radius:.3g} % of R_in", fontsize=9)
        ax2 = fig.add_subplot(gs[row, 1])
        sc = _unrolled_panel(ax2, res, st, st.hoop, **kw)
        ax2.set_title(f"inner layer unrolled; largest sigma_tt of all cells "
                      f"{st.hoop.max():.3g} kPa", fontsize=9)
        fig.colorbar(sc, cax=fig.add_subplot(gs[row, 2]),
                     label=r"$\sigma_{\theta\theta}$ [kPa]")
    fig.tight_layout()
    path = Path(path)
    fig.savefig(path, dpi=130)
    plt.close(fig)
    return path


def plot_profiles(res: StentResult, path: str | Path, stages=(1, 2)) -> Path:
    """Axial profiles (bins of two lattice row spacings of the relaxed x): mean u_r of the
    inner layer and of the wall; mean and largest sigma_tt of the cells in a bin."""
    plt = _plt()
    fig, (a, b) = plt.subplots(2, 1, figsize=(7, 6), sharex=True)
    for k, color in zip(stages, ("tab:blue", "tab:red")):
        if k not in res.stages:
            continue
        p = res.profile(k)
        a.plot(p.x, p.ur_inner, "-", color=color, label=f"{STAGE_LABEL[k]}: inner layer")
        a.plot(p.x, p.ur_all, "--", color=color, label=f"{STAGE_LABEL[k]}: whole wall")
        b.plot(p.x, p.hoop_mean, "-", color=color, label=f"{STAGE_LABEL[k]}: mean")
        b.plot(p.x, p.hoop_max, ":", color=color, label=f"{STAGE_LABEL[k]}: largest")
        delta = float(res.table["delta_um"][res.stage_rows()[k]])
        a.axhline(delta, color=color, lw=0.6, alpha=0.5)
    a.set_ylabel("radial displacement $u_r$ [um]")
    b.set_ylabel(r"$\sigma_{\theta\theta}$ [kPa]")
    b.set_xlabel("axial position x (relaxed) [um]")
    a.set_title("per bin of the relaxed x; thin lines: the struts' prescribed u_r", fontsize=9)
    for ax in (a, b):
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7)
    fig.tight_layout()
    path = Path(path)
    fig.savefig(path, dpi=130)
    plt.close(fig)
    return path


def report(out: str | Path, figures: str | Path | None = None) -> tuple[list[str], list[Path]]:
    """Figures and summary lines of the run with output prefix `out` (figures next to it
    unless `figures` names a folder)."""
    res = load(out)
    if 0 not in res.stages:
        raise ValueError(f"run {out} has no stage dump {Path(str(out) + '_stage0.dump')}")
    folder = Path(figures) if figures else Path(out).parent
    folder.mkdir(parents=True, exist_ok=True)
    made = [plot_struts(res, folder / "stent_struts.png")]
    if 1 in res.stages:
        made += [plot_hoop(res, folder / "stent_hoop.png"),
                 plot_profiles(res, folder / "stent_profiles.png")]
    return summary_lines(res), made


def report_main(args: argparse.Namespace) -> int:
    """``tunica-stent report``."""
    lines, made = report(args.out, args.figures)
    print("\n".join(lines))
    for p in made:
        print(f"figure: {p}")
    return 0
