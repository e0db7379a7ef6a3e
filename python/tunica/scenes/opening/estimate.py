"""An estimate of the residual-stress scenes without simulating them (paper section 4.3): the
wall as a stack of layers (a multilayer beam, as a bimetal strip) whose outermost layer wants
to be shorter.

1. Eigenstrain of the outer layer. Along a bond, an isolated pair sits where the contact
   repulsion balances the wlc attraction (MODEL.md 2, closed forms below, written here in
   numpy from MODEL.md, not taken from the plugin). A larger kBT pulls the pair closer: the
   bond's natural length shrinks by e = x_eq(stronger) / x_eq(base) - 1 < 0. In a layer the
   bonds run circumferentially (|cos alpha| = 1) and at +-60 deg to that (|cos alpha| = 1/2,
   the anisotropic parameters interpolated as MODEL.md 3). A free hexagonal layer with
   central bonds takes the strains for which every bond is at its natural length: along the
   circumference e_c = e(0 deg), and as the 60 deg bonds see e_c/4 + 3 e_x/4, along the axis
   e_x = (4 e(60 deg) - e_c) / 3.
2. Bending. Layers k = 0 .. n-1 at the spacing d, of equal in-plane stiffness, strained
   e_m + kappa (z_k - z_mean) with no net force and no net moment: the eigenstrain e* of the
   outer layer alone gives kappa = e* (z_outer - z_mean) / sum (z_k - z_mean)^2 = 6 e* / (n
   (n + 1) d). e* < 0: the wall bends towards its outer side (centre of curvature outside, the
   outer face concave): the curvature counted positive towards the lumen decreases, a cut ring
   opens and a flat strip curls with its outer face inside.
3. Opening angle of a cut ring (Chuong & Fung, see :mod:`.measure`): alpha = pi - Phi / 2 with
   Phi = kappa L the central angle of the mid-surface of arc length L; if L stays the same the
   opening grows by -L delta_kappa / 2.

What the estimate leaves out: the bonds and contacts between the layers (only their
continuity enters), the outer layer's larger stiffness, the free edges, the pre-compression
of the lattice and its defects. The scenes agree with it to a factor of about 1.5 (tests,
doc/scenes_opening.md).

Units: um, nN, nN um, kPa; curvatures returned in 1/mm.
"""

from __future__ import annotations

import math

import numpy as np
from scipy.optimize import brentq

from ... import models

#: the layer spacing of HCP layers of cells at centre distance x: x sqrt(2/3)
LAYER_FACTOR = math.sqrt(2.0 / 3.0)


def neohookean_force(x: float, radius: float, C: float) -> float:
    """Exact neo-Hookean Hertz repulsion (paper eq. 2.1, MODEL.md 2) of two equal cells [nN]
    at centre distance x [um], radius [um], C [kPa]; 0 without overlap."""
    rt = 0.5 * radius
    d = 2.0 * radius - x
    if d <= 0.0:
        return 0.0
    a = math.sqrt(rt * d)
    return (8.0 * a ** 3 * C * (16 * a * a - 36 * math.pi * a * rt + 27 * math.pi ** 2 * rt ** 2)
            / (3.0 * rt * (4 * a - 3 * math.pi * rt) ** 2))


def wlc_force(x: float, lmax: float, kBT: float) -> float:
    """Wormlike-chain bond force (paper eq. 2.5, MODEL.md 2; < 0: attractive) [nN] at length
    x < lmax [um], kBT [nN um]."""
    z = x / lmax
    return -(kBT / lmax) * (6.0 * z + (3.0 * z * z - 2.0 * z ** 3) / (1.0 - z) ** 2)


def pair_length(kBT: float, lmax_ratio: float, C: float, radius: float = 36.0) -> float:
    """Equilibrium centre distance [um] of an isolated bonded pair of equal cells (neo-Hookean
    repulsion = wlc attraction); lmax = lmax_ratio x 2 radius."""
    lmax = 2.0 * lmax_ratio * radius

    def net(x: float) -> float:
        return neohookean_force(x, radius, C) + wlc_force(x, lmax, kBT)

    return brentq(net, radius, 2.0 * radius * (1.0 - 1e-12), xtol=1e-13)


def _blend(p_c: float, p_x: float, cos_alpha: float) -> float:
    """MODEL.md 3: p = p_x + (p_c - p_x) |cos alpha|."""
    return p_x + (p_c - p_x) * abs(cos_alpha)


def base_parameters(model: str = "table3_wmlc_neohookean") -> dict[str, float]:
    """kBT_c, kBT_x [nN um], lmax_c, lmax_x (ratios), C_c, C_x [kPa] of a model file."""
    p = models.parameters(model)
    return {k: float(p[k]) for k in ("kBT_c", "kBT_x", "lmax_c", "lmax_x", "C_c", "C_x")}


def bond_strain(increase_c: float, increase_x: float, cos_alpha: float,
                params: dict[str, float] | None = None, radius: float = 36.0) -> float:
    """Change of an isolated pair's equilibrium length (dimensionless, < 0 shorter) when kBT_c
    and kBT_x rise by increase_c, increase_x [%], for a bond at |cos alpha| to the
    circumference."""
    p = params or base_parameters()
    lm = _blend(p["lmax_c"], p["lmax_x"], cos_alpha)
    C = _blend(p["C_c"], p["C_x"], cos_alpha)
    k0 = _blend(p["kBT_c"], p["kBT_x"], cos_alpha)
    k1 = _blend(p["kBT_c"] * (1 + increase_c / 100.0), p["kBT_x"] * (1 + increase_x / 100.0),
                cos_alpha)
    return pair_length(k1, lm, C, radius) / pair_length(k0, lm, C, radius) - 1.0


def layer_eigenstrain(increase_c: float, increase_x: float, direction: str = "c",
                      params: dict[str, float] | None = None, radius: float = 36.0) -> float:
    """In-plane eigenstrain of a free hexagonal layer with the stronger bonds (module text,
    step 1): direction "c" (circumferential) or "x" (axial)."""
    e_c = bond_strain(increase_c, increase_x, 1.0, params, radius)
    if direction == "c":
        return e_c
    if direction == "x":
        e_60 = bond_strain(increase_c, increase_x, 0.5, params, radius)
        return (4.0 * e_60 - e_c) / 3.0
    raise ValueError(f"direction = {direction!r} must be 'c' or 'x'")


def multilayer_curvature(eigenstrain: float, n_layers: int, spacing: float) -> float:
    """Curvature [1/um] (positive: centre on the inner side) of n equal layers at the given
    spacing [um] when the outermost one alone has the eigenstrain (module text, step 2)."""
    if n_layers < 2:
        raise ValueError(f"n_layers = {n_layers} must be >= 2 to bend")
    z = np.arange(n_layers) * spacing
    zc = z - z.mean()
    return float(eigenstrain * zc[-1] / (zc ** 2).sum())


def curvature_change(geometry: str, increase_c: float, increase_x: float, n_layers: int = 5,
                     model: str = "table3_wmlc_neohookean", radius: float = 36.0) -> float:
    """Estimated curvature change [1/mm] of a scene's mid-surface: the ring bends
    circumferentially ("ring"), the axial strip axially ("strip"). Layer spacing: that of
    cells at the circumferential pair length, x_eq sqrt(2/3)."""
    if geometry not in ("ring", "strip"):
        raise ValueError(f"geometry = {geometry!r} must be 'ring' or 'strip'")
    p = base_parameters(model)
    eig = layer_eigenstrain(increase_c, increase_x, "c" if geometry == "ring" else "x", p,
                            radius)
    spacing = LAYER_FACTOR * pair_length(p["kBT_c"], p["lmax_c"], p["C_c"], radius)
    return 1e3 * multilayer_curvature(eig, n_layers, spacing)


def opening_change(delta_curvature: float, arc_length: float) -> float:
    """Opening angle gained [deg] by a cut ring whose mid-surface of arc length [um] (kept)
    changes its curvature by delta_curvature [1/mm] (module text, step 3)."""
    return math.degrees(-0.5 * arc_length * delta_curvature * 1e-3)
