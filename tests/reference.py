"""Independent numpy/scipy reference implementation of the tunica media force laws.

Written directly from the project specification shared/MODEL.md (sections 2-4), which specifies the model of
Melnikova, Svitenkov, Hose, Hoekstra, "A cell-based mechanical model of coronary artery tunica
media", J. R. Soc. Interface 2017. This module does not import or share code with the LAMMPS
plugin (lammps_plugin/) or the `tunica` package. Tests use it to check the plugin.

Conventions (MODEL.md section 2)
--------------------------------
For a pair i, j:

    x  = distance between the centres
    Rt = Ri Rj / (Ri + Rj)          effective radius
    d  = Ri + Rj - x                indentation, > 0 when the spheres overlap
    a  = sqrt(Rt d)                 contact radius

F > 0 is repulsive and F = -dU/dx = dU/dd. Every public force law returns ``(F, U)`` as numpy
arrays (0-d arrays for scalar input). Where the inputs broadcast, the functions are vectorised.

Units: LAMMPS ``units micro``, i.e. length um, force nN, energy nN um, pressure kPa
(1 nN/um^2 = 1 kPa). Conversions from the paper's units:
    mN um    -> nN um    : x 1e6   (kBT)
    mN um^2  -> nN um^2  : x 1e6   (k2)
    mN / um  -> nN / um  : x 1e6   (gamma)
    kPa      -> kPa      : x 1     (C, E)

The exact neo-Hookean energy is computed here by adaptive quadrature of the force (never by a
closed form), so that the plugin's closed form is checked against something independent. The
closed form and its small-t series are provided separately (`nh_g_closed`, `nh_g_simplified`,
`nh_g_series`) so they can be checked here before the C++ is tested.
"""

from __future__ import annotations

import math

import numpy as np
from scipy import integrate

__all__ = [
    "PARAMS",
    "effective_radius",
    "hertz",
    "neohookean",
    "neohookean_force",
    "neohookean_pole_indentation",
    "neohookean_taylor",
    "nh_g_closed",
    "nh_g_simplified",
    "nh_g_series",
    "nh_energy_closed",
    "pow_law",
    "wlc",
    "wlc_dFdx",
    "wlc_raw",
    "jkr",
    "jkr_dcr",
    "jkr_fcr",
    "jkr_zero_force_indentation",
    "anisotropic",
    "cos_alpha_fixed_axis",
    "cos_alpha_cylinder",
    "circumferential_weight_fixed",
    "circumferential_weight_cylinder",
]

# --------------------------------------------------------------------------------------------
# Parameters (MODEL.md section 4), converted to units micro.
# --------------------------------------------------------------------------------------------
MN_UM_TO_NN_UM = 1.0e6     # mN um   -> nN um
MN_UM2_TO_NN_UM2 = 1.0e6   # mN um^2 -> nN um^2
MN_PER_UM_TO_NN_PER_UM = 1.0e6  # mN/um -> nN/um

#: Parameter sets from the paper, in units micro. "_c" = circumferential, "_x" = axial (the
#: radial direction uses the axial values). ``lmax_ratio`` is lmax / (Ri + Rj) = lmax / (2R).
PARAMS = {
    # Table 3, calibrated 'wmlc + hertz' (neo-Hookean Hertz repulsion + wlc bonds).
    "table3": {
        "R": 36.0,
        "lmax_ratio_c": 1.27, "lmax_ratio_x": 1.10,
        "kBT_c": 8.93e-2 * MN_UM_TO_NN_UM, "kBT_x": 1.64e-3 * MN_UM_TO_NN_UM,   # nN um
        "C_c": 23.35, "C_x": 0.24,                                               # kPa
    },
    # Table 1, 'wmlc + hertz', isotropic, for illustration. C = E / 6.
    "table1_wmlc_hertz": {
        "R": 36.0,
        "lmax_ratio": 1.1,
        "kBT": 8.93e-2 * MN_UM_TO_NN_UM,   # nN um
        "E": 170.0,                        # kPa
        "C": 170.0 / 6.0,                  # kPa
    },
    # 'wmlc + pow', Table 1 and section 4.1 (same values in both; the "mN um^-1" unit printed
    # for kBT in section 4.1 is a typo for mN um, see MODEL.md section 4).
    "wmlc_pow": {
        "R": 36.0,
        "lmax_ratio": 1.1,
        "kBT": 7e-2 * MN_UM_TO_NN_UM,      # nN um
        "k2": 70.0 * MN_UM2_TO_NN_UM2,     # nN um^2
    },
    # JKR, Table 1 (the paper prints |d_cr| = 7.5 um; the formula gives 7.46 um).
    "jkr_table1": {
        "R": 36.0,
        "E": 170.0,                                 # kPa
        "gamma": 1.2e-3 * MN_PER_UM_TO_NN_PER_UM,   # nN/um
        "dcr_abs_paper": 7.5,                       # um
    },
    # JKR, section 4.1 stretch tests.
    "jkr_sec41": {
        "R": 36.0,
        "E": 127.0,                                 # kPa
        "gamma": 0.75e-3 * MN_PER_UM_TO_NN_PER_UM,  # nN/um
    },
    # Residual stress (section 4.3): kBT of the outermost layer only; everything else Table 3.
    # The paper calls the circumferential change "20 %", but 8.93e-2 -> 9.38e-2 mN um is +5 %;
    # the values are used as printed (MODEL.md section 4). Axial: 1.64e-3 -> 9.02e-3 (x 5.5).
    "residual_outer_layer": {
        "kBT_c": 9.38e-2 * MN_UM_TO_NN_UM, "kBT_x": 9.02e-3 * MN_UM_TO_NN_UM,   # nN um
    },
}


def scale_kBT(kBT_36, R):
    """Cell-size scaling (paper section 4.5): kBT(R) = kBT(36 um) * (R / 36 um)^3."""
    return kBT_36 * (np.asarray(R, dtype=float) / 36.0) ** 3


# --------------------------------------------------------------------------------------------
# Geometry helpers
# --------------------------------------------------------------------------------------------
def effective_radius(Ri, Rj):
    Ri = np.asarray(Ri, dtype=float)
    Rj = np.asarray(Rj, dtype=float)
    return Ri * Rj / (Ri + Rj)


def _geom(x, Ri, Rj):
    """Return (x, Rt, d) as float arrays broadcast together."""
    x, Ri, Rj = np.broadcast_arrays(*(np.asarray(v, dtype=float) for v in (x, Ri, Rj)))
    Rt = Ri * Rj / (Ri + Rj)
    d = (Ri + Rj) - x
    return x, Rt, d


# --------------------------------------------------------------------------------------------
# Linear elastic Hertz
# --------------------------------------------------------------------------------------------
def hertz(x, Ri, Rj, E):
    """Linear elastic Hertz: F = (4/3) E sqrt(Rt) d^1.5, U = (8/15) E sqrt(Rt) d^2.5 (d > 0).

    dU/dd = (8/15)(5/2) E sqrt(Rt) d^1.5 = (4/3) E sqrt(Rt) d^1.5 = F.
    """
    x, Rt, d = _geom(x, Ri, Rj)
    E = np.asarray(E, dtype=float)
    dp = np.where(d > 0.0, d, 0.0)
    s = E * np.sqrt(Rt)
    F = (4.0 / 3.0) * s * dp ** 1.5
    U = (8.0 / 15.0) * s * dp ** 2.5
    return F, U


# --------------------------------------------------------------------------------------------
# Neo-Hookean Hertz, exact (paper (2.1), sign as in MODEL.md: repulsive > 0)
# --------------------------------------------------------------------------------------------
def neohookean_pole_indentation(Ri, Rj):
    """Indentation of the pole of (2.1): a = 3 pi Rt / 4, i.e. d = (3 pi / 4)^2 Rt ~ 5.55 Rt."""
    return (3.0 * math.pi / 4.0) ** 2 * effective_radius(Ri, Rj)


def _nh_force_scalar(d, Rt, C):
    """Exact (2.1) as printed, F(d) for scalar d (> 0 gives repulsion), no pole guard."""
    if d <= 0.0:
        return 0.0
    a = math.sqrt(Rt * d)
    num = 8.0 * a ** 3 * C * (16.0 * a * a - 36.0 * math.pi * a * Rt
                              + 27.0 * math.pi ** 2 * Rt * Rt)
    den = 3.0 * Rt * (4.0 * a - 3.0 * math.pi * Rt) ** 2
    return num / den


def neohookean_force(x, Ri, Rj, C):
    """Exact neo-Hookean Hertz force (2.1), vectorised; nan at or beyond the pole."""
    x, Rt, d = _geom(x, Ri, Rj)
    C = np.broadcast_to(np.asarray(C, dtype=float), x.shape)
    dp = np.where(d > 0.0, d, 0.0)
    a = np.sqrt(Rt * dp)
    num = 8.0 * a ** 3 * C * (16.0 * a * a - 36.0 * np.pi * a * Rt + 27.0 * np.pi ** 2 * Rt * Rt)
    with np.errstate(divide="ignore", invalid="ignore"):
        F = num / (3.0 * Rt * (4.0 * a - 3.0 * np.pi * Rt) ** 2)
    F = np.where(a >= 0.75 * np.pi * Rt, np.nan, F)
    return F


def neohookean(x, Ri, Rj, C, epsrel=1e-13):
    """Exact neo-Hookean Hertz (paper (2.1)); energy by quadrature of the force.

    F = 8 a^3 C (16 a^2 - 36 pi a Rt + 27 pi^2 Rt^2) / (3 Rt (4 a - 3 pi Rt)^2)   (d > 0)
    U(d) = int_0^d F(d') dd'   (scipy.integrate.quad, epsabs = 0, epsrel = 1e-13)

    Only valid below the pole a < 3 pi Rt / 4 (d < (3 pi/4)^2 Rt ~ 5.55 Rt). At or beyond the
    pole both F and U are returned as nan (the plugin has its own guard there; the reference does
    not model it). d <= 0 gives (0, 0).
    """
    x, Rt, d = _geom(x, Ri, Rj)
    C = np.broadcast_to(np.asarray(C, dtype=float), x.shape)
    F = neohookean_force(x, Ri, Rj, C)
    U = np.empty(x.shape)
    for idx in np.ndindex(x.shape):
        di, Rti, Ci = float(d[idx]), float(Rt[idx]), float(C[idx])
        if di <= 0.0:
            U[idx] = 0.0
        elif di >= (0.75 * math.pi) ** 2 * Rti:
            U[idx] = np.nan
        else:
            val, _err = integrate.quad(_nh_force_scalar, 0.0, di, args=(Rti, Ci),
                                       epsabs=0.0, epsrel=epsrel, limit=200)
            U[idx] = val
    return F, U


# --- closed form of the exact energy (what the plugin is meant to use), checked in tests ----
#
# With b = 3 pi Rt / 4 and t = a / b, (2.1) becomes
#     F = (8 C a^3 / (3 Rt)) h(t),   h(t) = 1 + 1/(1-t) + 1/(1-t)^2 = (t^2 - 3 t + 3)/(1-t)^2,
# and with dd = 2 a da / Rt,
#     U = (16 C / (3 Rt^2)) int_0^a a'^4 h(a'/b) da' = (16 C b^5 / (3 Rt^2)) g(t),
#     g(t) = int_0^t tau^4 h(tau) dtau.
def nh_g_closed(t):
    """g(t), three-bracket closed form (one bracket per term of h; cancels badly at small t).

    g = t^5/5 + [-(t^4/4 + t^3/3 + t^2/2 + t) - ln(1-t)]
          + [10/3 + 1/(1-t) + 4 ln(1-t) - 6(1-t) + 2(1-t)^2 - (1-t)^3/3]
    """
    t = np.asarray(t, dtype=float)
    s = 1.0 - t
    L = np.log1p(-t)
    return (t ** 5 / 5.0
            + (-(t ** 4 / 4.0 + t ** 3 / 3.0 + t ** 2 / 2.0 + t) - L)
            + (10.0 / 3.0 + 1.0 / s + 4.0 * L - 6.0 * s + 2.0 * s ** 2 - s ** 3 / 3.0))


def nh_g_simplified(t):
    """Same g(t), algebraically collected: t/(1-t) + 2t + t^2/2 - t^4/4 + t^5/5 + 3 ln(1-t).

    (The constants and the t^3 terms cancel exactly; -1 + 1/(1-t) = t/(1-t).) Still a
    cancellation of O(t) terms down to 3 t^5 / 5, but one power of t milder than nh_g_closed.
    """
    t = np.asarray(t, dtype=float)
    return (t / (1.0 - t) + 2.0 * t + 0.5 * t ** 2 - 0.25 * t ** 4 + 0.2 * t ** 5
            + 3.0 * np.log1p(-t))


def nh_g_series(t, tol=1e-18, nmax=100000):
    """g(t) = 3 t^5 / 5 + sum_{n>=1} (n+2) t^(n+5) / (n+5), summed until terms < tol * sum."""
    t = np.asarray(t, dtype=float)
    out = np.empty(t.shape)
    for idx in np.ndindex(t.shape):
        ti = float(t[idx])
        if not 0.0 <= ti < 1.0:
            out[idx] = np.nan
            continue
        # With p = t^n, the tail after term n is below p t / (1 - t) <= 2 term t / (1 - t)
        # (since (n+2)/(n+5) >= 1/2 for n >= 1). Collect, then add from the smallest up.
        terms = []
        partial = 0.6
        p = 1.0
        for n in range(1, nmax):
            p *= ti
            term = (n + 2) * p / (n + 5)
            terms.append(term)
            partial += term
            if term < tol * (1.0 - ti) * partial:
                break
        total = 0.0
        for term in reversed(terms):
            total += term
        out[idx] = ti ** 5 * (0.6 + total)
    return out


def nh_energy_closed(x, Ri, Rj, C, t_switch=0.3, form="simplified"):
    """Neo-Hookean energy from the closed form of g (series below t_switch). For tests only."""
    x, Rt, d = _geom(x, Ri, Rj)
    C = np.asarray(C, dtype=float)
    dp = np.where(d > 0.0, d, 0.0)
    a = np.sqrt(Rt * dp)
    b = 0.75 * np.pi * Rt
    t = a / b
    gfun = nh_g_simplified if form == "simplified" else nh_g_closed
    with np.errstate(divide="ignore", invalid="ignore"):
        g = np.where(t < t_switch, nh_g_series(np.minimum(t, t_switch)), gfun(np.minimum(t, 0.999)))
    U = 16.0 * C * b ** 5 / (3.0 * Rt ** 2) * g
    return np.where(t >= 1.0, np.nan, U)


# --------------------------------------------------------------------------------------------
# Neo-Hookean Hertz, Taylor form (paper (2.3))
# --------------------------------------------------------------------------------------------
def neohookean_taylor(x, Ri, Rj, C):
    """Taylor form (2.3), t = a / (pi Rt):

    F = 8 a^3 C / Rt [1 + (4/3) t + (64/27) t^2 + (320/81) t^3]
    U = 16 C / Rt^2 [a^5/5 + (2/9) a^6/(pi Rt) + (64/189) a^7/(pi Rt)^2 + (40/81) a^8/(pi Rt)^3]

    dU/dd = dU/da * Rt / (2a) = (8 C a^3 / Rt) [1 + (4/3) t + (64/27) t^2 + (320/81) t^3] = F.
    """
    x, Rt, d = _geom(x, Ri, Rj)
    C = np.asarray(C, dtype=float)
    dp = np.where(d > 0.0, d, 0.0)
    a = np.sqrt(Rt * dp)
    pR = np.pi * Rt
    t = a / pR
    F = 8.0 * a ** 3 * C / Rt * (1.0 + (4.0 / 3.0) * t + (64.0 / 27.0) * t ** 2
                                 + (320.0 / 81.0) * t ** 3)
    U = 16.0 * C / Rt ** 2 * (a ** 5 / 5.0 + (2.0 / 9.0) * a ** 6 / pR
                              + (64.0 / 189.0) * a ** 7 / pR ** 2
                              + (40.0 / 81.0) * a ** 8 / pR ** 3)
    return F, U


# --------------------------------------------------------------------------------------------
# Power law (paper (2.4)), with a cutoff and a shifted energy
# --------------------------------------------------------------------------------------------
def pow_law(x, Ri, Rj, k2, cut_ratio=1.0):
    """Power-law repulsion: for x < xc = cut_ratio (Ri + Rj),
    F = k2 / x^2,  U = k2 / x - k2 / xc; (0, 0) for x >= xc.

    The energy is continuous at xc; the force jumps there by k2 / xc^2 (documented step).
    """
    x, Ri, Rj = np.broadcast_arrays(*(np.asarray(v, dtype=float) for v in (x, Ri, Rj)))
    k2 = np.asarray(k2, dtype=float)
    xc = cut_ratio * (Ri + Rj)
    inside = x < xc
    with np.errstate(divide="ignore", invalid="ignore"):
        F = np.where(inside, k2 / x ** 2, 0.0)
        U = np.where(inside, k2 / x - k2 / xc, 0.0)
    return F, U


# --------------------------------------------------------------------------------------------
# Wormlike chain (paper (2.5)), with a C1 linear continuation of the force beyond zcont
# --------------------------------------------------------------------------------------------
def _wlc_f(z):
    """f(z) = 6 z + (3 z^2 - 2 z^3) / (1 - z)^2, so that F = -(kBT/lmax) f(z)."""
    return 6.0 * z + (3.0 * z ** 2 - 2.0 * z ** 3) / (1.0 - z) ** 2


def _wlc_df(z):
    """f'(z) = 6 + (6 z - 6 z^2 + 2 z^3) / (1 - z)^3.

    Derivation: d/dz [(3z^2 - 2z^3)(1-z)^-2]
      = [(6z - 6z^2)(1-z) + 2(3z^2 - 2z^3)] / (1-z)^3 = (6z - 6z^2 + 2z^3) / (1-z)^3.
    """
    return 6.0 + (6.0 * z - 6.0 * z ** 2 + 2.0 * z ** 3) / (1.0 - z) ** 3


def _wlc_u(z):
    """u(z) = (3 z^2 - 2 z^3) / (1 - z), so that U = kBT u(z); u'(z) = f(z)."""
    return (3.0 * z ** 2 - 2.0 * z ** 3) / (1.0 - z)


def wlc_raw(x, Ri, Rj, kBT, lmax_ratio):
    """Uncontinued (2.5): F = -(kBT/lmax) f(z), U = kBT u(z), z = x / lmax (nan for z >= 1)."""
    x, Ri, Rj = np.broadcast_arrays(*(np.asarray(v, dtype=float) for v in (x, Ri, Rj)))
    kBT = np.asarray(kBT, dtype=float)
    lmax = lmax_ratio * (Ri + Rj)
    z = x / lmax
    with np.errstate(divide="ignore", invalid="ignore"):
        F = np.where(z < 1.0, -(kBT / lmax) * _wlc_f(z), np.nan)
        U = np.where(z < 1.0, kBT * _wlc_u(z), np.nan)
    return F, U


def wlc(x, Ri, Rj, kBT, lmax_ratio, zcont=0.95):
    """Wormlike chain attraction, lmax = lmax_ratio (Ri + Rj), z = x / lmax.

    z <= zcont:  F = -(kBT/lmax) [6 z + (3 z^2 - 2 z^3)/(1 - z)^2],
                 U = kBT (3 z^2 - 2 z^3)/(1 - z)                         (>= 0 for 0 <= z < 1)
    z >  zcont:  C1 linear continuation in x about xc = zcont lmax,
                 F(x) = Fc + Fc' (x - xc),              Fc = F(xc), Fc' = dF/dx(xc) < 0,
                 U(x) = Uc - Fc (x - xc) - Fc' (x - xc)^2 / 2
                 (U(x) = U(xc) - int_xc^x F dx'); Fc < 0 and Fc' < 0, so U keeps rising: U >= 0.

    dF/dx = -(kBT / lmax^2) f'(z), f'(z) = 6 + (6 z - 6 z^2 + 2 z^3)/(1 - z)^3 (see wlc_dFdx).
    """
    x, Ri, Rj = np.broadcast_arrays(*(np.asarray(v, dtype=float) for v in (x, Ri, Rj)))
    kBT = np.asarray(kBT, dtype=float)
    lmax = lmax_ratio * (Ri + Rj)
    z = x / lmax
    zin = np.minimum(z, zcont)
    F_in = -(kBT / lmax) * _wlc_f(zin)
    U_in = kBT * _wlc_u(zin)
    xc = zcont * lmax
    Fc = -(kBT / lmax) * _wlc_f(zcont)
    dFc = -(kBT / lmax ** 2) * _wlc_df(zcont)
    Uc = kBT * _wlc_u(zcont)
    s = x - xc
    F_out = Fc + dFc * s
    U_out = Uc - Fc * s - 0.5 * dFc * s * s
    out = z > zcont
    return np.where(out, F_out, F_in), np.where(out, U_out, U_in)


def wlc_dFdx(x, Ri, Rj, kBT, lmax_ratio, zcont=0.95):
    """Analytic dF/dx of `wlc` (constant dF/dx(xc) in the continuation region)."""
    x, Ri, Rj = np.broadcast_arrays(*(np.asarray(v, dtype=float) for v in (x, Ri, Rj)))
    kBT = np.asarray(kBT, dtype=float)
    lmax = lmax_ratio * (Ri + Rj)
    z = np.minimum(x / lmax, zcont)
    return -(kBT / lmax ** 2) * _wlc_df(z)


# --------------------------------------------------------------------------------------------
# JKR, polynomial form (paper (2.8) with the sign convention of MODEL.md)
# --------------------------------------------------------------------------------------------
def jkr_dcr(Ri, Rj, E, gamma):
    """Critical indentation d_cr = -(3 gamma^2 pi^2 Rt / (64 E^2))^(1/3) (< 0)."""
    Rt = effective_radius(Ri, Rj)
    E = np.asarray(E, dtype=float)
    gamma = np.asarray(gamma, dtype=float)
    return -np.cbrt(3.0 * gamma ** 2 * np.pi ** 2 * Rt / (64.0 * E ** 2))


def jkr_fcr(Ri, Rj, E, gamma):
    """Critical tension F_cr = 3 gamma pi Rt (E does not enter; kept for a uniform signature)."""
    Rt = effective_radius(Ri, Rj)
    return 3.0 * np.asarray(gamma, dtype=float) * np.pi * Rt


#: 1 - d/d_cr at zero force: 0.12 s^(5/3) = 1  ->  s = (1/0.12)^(3/5); d0 = (s - 1) |d_cr|.
JKR_ZERO_FORCE_RATIO = (1.0 / 0.12) ** 0.6 - 1.0


def jkr_zero_force_indentation(Ri, Rj, E, gamma):
    """Indentation at which the polynomial JKR force vanishes: ((1/0.12)^(3/5) - 1) |d_cr|."""
    return JKR_ZERO_FORCE_RATIO * np.abs(jkr_dcr(Ri, Rj, E, gamma))


def jkr(x, Ri, Rj, E, gamma):
    """JKR adhesive contact, in-contact branch only (the caller decides the contact state).

    For d >= d_cr (with s = 1 - d/d_cr >= 0, note d_cr < 0):
        F = -F_cr [1 - 0.12 s^(5/3)]                          (F = -F_cr at d = d_cr)
        U = -F_cr [d + 0.045 d_cr s^(8/3)] + F_cr d_cr       (so U(d_cr) = 0)
    For d < d_cr the pair has separated whatever its history: (0, 0), continuous in U.

    Sign check (F = dU/dd): ds/dd = -1/d_cr, so
        dU/dd = -F_cr [1 + 0.045 d_cr (8/3) s^(5/3) (-1/d_cr)] = -F_cr [1 - 0.12 s^(5/3)] = F,
    because 0.045 * 8/3 = 0.12 exactly. MODEL.md's pair (F, U) is consistent; the paper's printed
    (2.8) U is the negative of this one (MODEL.md says so).
    """
    x, Rt, d = _geom(x, Ri, Rj)
    dcr = jkr_dcr(Ri, Rj, E, gamma)
    Fcr = jkr_fcr(Ri, Rj, E, gamma)
    dcr, Fcr = np.broadcast_arrays(dcr, Fcr)
    dcr = np.broadcast_to(dcr, x.shape)
    Fcr = np.broadcast_to(Fcr, x.shape)
    inside = d >= dcr
    s = np.where(inside, 1.0 - d / dcr, 0.0)
    F = -Fcr * (1.0 - 0.12 * s ** (5.0 / 3.0))
    U = -Fcr * (d + 0.045 * dcr * s ** (8.0 / 3.0)) + Fcr * dcr
    return np.where(inside, F, 0.0), np.where(inside, U, 0.0)


# --------------------------------------------------------------------------------------------
# Anisotropy (MODEL.md section 3)
# --------------------------------------------------------------------------------------------
def anisotropic(p_c, p_x, cos_alpha):
    """p = p_x + (p_c - p_x) |cos alpha|."""
    p_c = np.asarray(p_c, dtype=float)
    p_x = np.asarray(p_x, dtype=float)
    return p_x + (p_c - p_x) * np.abs(np.asarray(cos_alpha, dtype=float))


def _norm(v):
    return np.sqrt(np.sum(v * v, axis=-1))


def cos_alpha_fixed_axis(dref, e_c):
    """|cos alpha| = |dref . e_c| / |dref| for a fixed circumferential direction e_c.

    dref: (..., 3) reference-configuration pair vectors xref_j - xref_i (the sign does not
    matter). e_c need not be normalised. A zero-length dref returns 0 (axial values).
    """
    dref = np.asarray(dref, dtype=float)
    e = np.asarray(e_c, dtype=float)
    e = e / np.linalg.norm(e)
    n = _norm(dref)
    with np.errstate(divide="ignore", invalid="ignore"):
        c = np.abs(np.sum(dref * e, axis=-1)) / n
    return np.where(n > 0.0, np.minimum(c, 1.0), 0.0)


def cos_alpha_cylinder(xref_i, xref_j, axis_dir, axis_point, eps=1e-12):
    """|cos alpha| about a cylinder axis (ring / tube geometry).

    m = (xref_i + xref_j)/2 is the reference midpoint; r = m - p0 with its component along the
    unit axis n removed (the radial vector); e_theta = n x r / |n x r| (n x r already has no
    axial or radial component); |cos alpha| = |dref . e_theta| / |dref|, dref = xref_j - xref_i.

    Guard: if the midpoint lies on the axis (|r| <= eps * max(1, |dref|, |m - p0|)), e_theta is
    undefined and 0 is returned, i.e. the pair takes the axial values (the same convention as
    for radial pairs). A zero-length dref also returns 0.
    """
    xi = np.asarray(xref_i, dtype=float)
    xj = np.asarray(xref_j, dtype=float)
    n = np.asarray(axis_dir, dtype=float)
    n = n / np.linalg.norm(n)
    p0 = np.asarray(axis_point, dtype=float)
    dref = xj - xi
    m = 0.5 * (xi + xj)
    w = m - p0
    r = w - np.sum(w * n, axis=-1)[..., None] * n
    et = np.cross(n, r)
    ent = _norm(et)
    dn = _norm(dref)
    scale = np.maximum(np.maximum(1.0, dn), _norm(w))
    ok = (ent > eps * scale) & (dn > 0.0)
    with np.errstate(divide="ignore", invalid="ignore"):
        c = np.abs(np.sum(dref * et, axis=-1)) / (ent * dn)
    return np.where(ok, np.minimum(c, 1.0), 0.0)


# Names used in the brief ("circumferential_weight helpers").
circumferential_weight_fixed = cos_alpha_fixed_axis
circumferential_weight_cylinder = cos_alpha_cylinder
