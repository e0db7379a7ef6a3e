"""Stent strut patterns on the inner surface of a tube, and the cells they touch.

A pattern lives on the unrolled inner surface: x is the axial coordinate [um], s = R_in theta
the arc length along the lumen [um] (theta = atan2(z, y) about the x axis, as in
:mod:`tunica.lattice`), periodic with the circumference C = 2 pi R_in. A strut is a straight
band of width ``strut_width`` around a centreline segment; a pattern is a list of segments.

The default pattern, :class:`RingLinkPattern`, is a generic ring-and-link balloon-expandable
coronary stent (the paper gives no design; these numbers are typical of thin-strut coronary
stents, strut width 80-100 um):

- ``rings`` zig-zag rings, each with ``crowns`` peaks around the circumference (2 crowns
  straight struts per ring) and an axial height ``ring_height`` from valley to peak (strut
  centrelines);
- ring k + 1 is shifted by half a crown period, so that the peaks of ring k face the valleys
  of ring k + 1 across an axial gap ``link_length``; ``links`` straight axial links per gap
  join such a peak to the valley it faces;
- the pattern is centred axially on ``centre`` (the tube's mid-length); its total axial extent
  is ``rings * ring_height + (rings - 1) * link_length`` plus the strut width.

A cell touches a strut (:func:`strut_cells`) when it is in the inner layer (layer 0) and the
projection of its centre onto the inner surface, (x, R_in theta), lies within
``strut_width / 2 + reach`` of a strut centreline: a flat strut pressed on a layer of spheres
first touches each sphere at the foot of its centre, so ``reach = 0`` (the default) selects
the cells whose innermost point lies under the strut.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class RingLinkPattern:
    """A ring-and-link stent on the unrolled inner surface (lengths in um).

    Attributes
    ----------
    circumference : float
        Length of the unrolled surface along s, 2 pi R_in [um].
    rings : int
        Number of zig-zag rings (>= 1).
    crowns : int
        Peaks per ring around the circumference (>= 2).
    ring_height : float
        Axial distance from a valley to a peak of a ring (strut centrelines) [um].
    link_length : float
        Axial gap between neighbouring rings, bridged by the links [um].
    links : int
        Links per gap, 0 <= links <= crowns, spread evenly over the peaks.
    strut_width : float
        Width of every strut and link [um].
    centre : float
        Axial position of the pattern's middle [um].
    phase : float
        Shift of the whole pattern along s [um].
    """

    circumference: float
    rings: int = 2
    crowns: int = 8
    ring_height: float = 800.0
    link_length: float = 300.0
    links: int = 3
    strut_width: float = 90.0
    centre: float = 0.0
    phase: float = 0.0

    def __post_init__(self) -> None:
        for name in ("circumference", "ring_height", "link_length", "strut_width"):
            value = getattr(self, name)
            if not (isinstance(value, (int, float)) and math.isfinite(value) and value > 0):
                raise ValueError(f"{name} = {value!r} must be a positive length [um]")
        for name, lo in (("rings", 1), ("crowns", 2), ("links", 0)):
            value = getattr(self, name)
            if not isinstance(value, (int, np.integer)) or value < lo:
                raise ValueError(f"{name} = {value!r} must be an integer >= {lo}")
        if self.links > self.crowns:
            raise ValueError(f"links = {self.links} must not exceed crowns = {self.crowns}")
        period = self.circumference / self.crowns
        if self.strut_width >= 0.5 * period:
            raise ValueError(f"strut_width = {self.strut_width:g} um must be below half the crown "
                             f"period ({0.5 * period:.4g} um): the struts of a ring would merge")

    @property
    def period(self) -> float:
        """Circumferential period of one crown, C / crowns [um]."""
        return self.circumference / self.crowns

    @property
    def length(self) -> float:
        """Axial extent of the strut centrelines [um]."""
        return self.rings * self.ring_height + (self.rings - 1) * self.link_length

    def ring_start(self, k: int) -> float:
        """Axial position of the valleys of ring k [um]."""
        return self.centre - 0.5 * self.length + k * (self.ring_height + self.link_length)

    def segments(self) -> np.ndarray:
        """Strut centrelines as segments, (M, 2, 2): [segment, end, (x, s)] [um].

        s runs over [phase, phase + C] plus the wrap-around segment ends (s is periodic).
        """
        p, h = self.period, self.ring_height
        segs = []
        for k in range(self.rings):
            x0 = self.ring_start(k)
            shift = self.phase + 0.5 * p * (k % 2)
            # vertices j = 0 .. 2 crowns: valleys (even j) and peaks (odd j)
            j = np.arange(2 * self.crowns + 1)
            xs = x0 + h * (j % 2)
            ss = shift + 0.5 * p * j
            for a in range(2 * self.crowns):
                segs.append([[xs[a], ss[a]], [xs[a + 1], ss[a + 1]]])
            if k + 1 < self.rings and self.links:
                peaks = np.unique(np.rint(np.arange(self.links) * self.crowns / self.links))
                for m in peaks.astype(int):
                    s_peak = shift + 0.5 * p * (2 * m + 1)
                    segs.append([[x0 + h, s_peak], [x0 + h + self.link_length, s_peak]])
        return np.asarray(segs, dtype=float)

    def distance(self, x: np.ndarray, s: np.ndarray) -> np.ndarray:
        """Distance [um] from points (x, s) of the unrolled surface to the nearest strut
        centreline, with s periodic (C)."""
        return distance_to_segments(x, s, self.segments(), self.circumference)


def distance_to_segments(x: np.ndarray, s: np.ndarray, segments: np.ndarray,
                         period: float | None = None) -> np.ndarray:
    """Distance from points (x, s) to the nearest of `segments` (M, 2, 2) [um].

    With a `period`, s is periodic: each point is also tried at s - period and s + period
    (segments must lie within one period of [min s, max s] of the points).
    """
    x = np.asarray(x, dtype=float).ravel()
    s = np.asarray(s, dtype=float).ravel()
    a = segments[:, 0, :]  # (M, 2)
    d = segments[:, 1, :] - a
    dd = np.maximum(np.einsum("mi,mi->m", d, d), 1e-300)
    best = np.full(len(x), np.inf)
    shifts = [0.0] if period is None else [-period, 0.0, period]
    for shift in shifts:
        p = np.column_stack([x, s + shift])  # (N, 2)
        rel = p[:, None, :] - a[None, :, :]  # (N, M, 2)
        t = np.clip(np.einsum("nmi,mi->nm", rel, d) / dd, 0.0, 1.0)
        foot = rel - t[..., None] * d[None, :, :]
        best = np.minimum(best, np.sqrt(np.einsum("nmi,nmi->nm", foot, foot)).min(axis=1))
    return best


def unrolled(positions: np.ndarray, inner_radius: float) -> tuple[np.ndarray, np.ndarray]:
    """Axial x and arc length s = R_in theta, theta = atan2(z, y) in [0, 2 pi), of cell
    centres about the x axis [um]."""
    pos = np.asarray(positions, dtype=float).reshape(-1, 3)
    theta = np.mod(np.arctan2(pos[:, 2], pos[:, 1]), 2.0 * np.pi)
    return pos[:, 0], inner_radius * theta


def strut_cells(positions: np.ndarray, layer: np.ndarray, inner_radius: float,
                pattern: RingLinkPattern, reach: float = 0.0) -> np.ndarray:
    """Mask of the cells that touch a strut: inner layer (layer 0) and the centre's projection
    on the inner surface within ``strut_width / 2 + reach`` of a strut centreline.

    Parameters
    ----------
    positions : (N, 3) array
        Cell centres [um] (the reference configuration), tube about the x axis.
    layer : (N,) int array
        Radial layer index (0 = inner).
    inner_radius : float
        Radius of the inner surface the pattern is drawn on [um].
    pattern : RingLinkPattern
    reach : float
        Extra distance beyond the strut edge [um] (may be negative, > -strut_width / 2).
    """
    if not reach > -0.5 * pattern.strut_width:
        raise ValueError(f"reach = {reach!r} um must exceed -strut_width / 2 = "
                         f"{-0.5 * pattern.strut_width:g} um")
    layer = np.asarray(layer).ravel()
    mask = np.zeros(len(layer), dtype=bool)
    inner = np.flatnonzero(layer == 0)
    x, s = unrolled(np.asarray(positions)[inner], inner_radius)
    mask[inner] = pattern.distance(x, s) <= 0.5 * pattern.strut_width + reach
    return mask
