"""Self-consistency and paper checks of tests/reference.py (pure numpy/scipy, seconds).

Paper: Melnikova et al., J. R. Soc. Interface 2017; specification: the project specification shared/MODEL.md.
Units micro (um, nN, nN um, kPa).
"""

import math
import os
import sys

import numpy as np
import pytest
from scipy.optimize import brentq

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import reference as ref  # noqa: E402

R = 36.0
T3 = ref.PARAMS["table3"]


# --------------------------------------------------------------------------------------------
# helpers
# --------------------------------------------------------------------------------------------
def central_fd(law, x, h, *args, **kw):
    """-dU/dx by central differences, using the exactly representable step (x+h)-(x-h)."""
    x = np.asarray(x, dtype=float)
    xp = x + h
    xm = x - h
    _, Up = law(xp, *args, **kw)
    _, Um = law(xm, *args, **kw)
    return -(Up - Um) / (xp - xm)


def assert_rel(a, b, rtol, atol=0.0):
    a = np.asarray(a, dtype=float)
    b = np.asarray(b, dtype=float)
    err = np.abs(a - b)
    bad = err > rtol * np.abs(b) + atol
    assert not np.any(bad), (
        f"max rel err {np.max(err / np.maximum(np.abs(b), 1e-300)):.3e}; first bad at "
        f"{np.argwhere(bad)[0]}: {a[bad][0]!r} vs {b[bad][0]!r}")


def g_taylor_relerr(dRt):
    """Relative error of the Taylor force against the exact one, at d = dRt * Rt."""
    Rt = R / 2.0
    x = 2.0 * R - dRt * Rt
    Fe = ref.neohookean_force(x, R, R, 1.0)
    Ft, _ = ref.neohookean_taylor(x, R, R, 1.0)
    return np.abs(Ft - Fe) / Fe


# --------------------------------------------------------------------------------------------
# 1. F = -dU/dx for every law
# --------------------------------------------------------------------------------------------
RADII = [(36.0, 36.0), (36.0, 20.0), (10.0, 50.0)]


@pytest.mark.parametrize("Ri,Rj", RADII)
def test_fd_hertz(Ri, Rj):
    Rt = Ri * Rj / (Ri + Rj)
    d = np.linspace(0.01, 1.5, 40) * Rt
    x = Ri + Rj - d
    F, _ = ref.hertz(x, Ri, Rj, 170.0)
    assert_rel(central_fd(ref.hertz, x, 1e-4 * d, Ri, Rj, 170.0), F, 1e-8)
    # zero outside contact
    F0, U0 = ref.hertz(Ri + Rj + np.array([0.0, 1.0, 10.0]), Ri, Rj, 170.0)
    assert np.all(F0 == 0) and np.all(U0 == 0)


@pytest.mark.parametrize("Ri,Rj", RADII)
def test_fd_neohookean_exact(Ri, Rj):
    Rt = Ri * Rj / (Ri + Rj)
    # up to 3.5 Rt (well below the pole at 5.55 Rt) and inside x > 0
    dmax = min(3.5 * Rt, 0.9 * (Ri + Rj))
    d = np.linspace(0.02 * Rt, dmax, 25)
    x = Ri + Rj - d
    F, U = ref.neohookean(x, Ri, Rj, 23.35)
    assert np.all(F > 0) and np.all(U > 0)
    # h = 1e-4 d: truncation error ~1e-8 (larger near the pole), quadrature noise ~1e-11
    assert_rel(central_fd(ref.neohookean, x, 1e-4 * d, Ri, Rj, 23.35), F, 1e-7)


def test_neohookean_small_d_is_hertz_and_pole_guard():
    Rt = R / 2.0
    C = 5.0
    d = 1e-6 * Rt
    F, U = ref.neohookean(2 * R - d, R, R, C)
    Fh, Uh = ref.hertz(2 * R - d, R, R, 6.0 * C)  # C = E / 6
    assert_rel(F, Fh, 2e-3)
    assert_rel(U, Uh, 2e-3)
    # beyond the pole (strongly unequal radii): nan, not garbage
    Ri, Rj = 5.0, 500.0
    dpole = ref.neohookean_pole_indentation(Ri, Rj)
    assert dpole < Ri + Rj
    F, U = ref.neohookean(Ri + Rj - 1.01 * dpole, Ri, Rj, C)
    assert np.isnan(F) and np.isnan(U)
    F, U = ref.neohookean(Ri + Rj + 1.0, Ri, Rj, C)
    assert F == 0 and U == 0


@pytest.mark.parametrize("Ri,Rj", RADII)
def test_fd_neohookean_taylor(Ri, Rj):
    Rt = Ri * Rj / (Ri + Rj)
    d = np.linspace(0.01, 2.0, 40) * Rt
    x = Ri + Rj - d
    F, _ = ref.neohookean_taylor(x, Ri, Rj, 0.24)
    assert_rel(central_fd(ref.neohookean_taylor, x, 1e-4 * d, Ri, Rj, 0.24), F, 1e-8)


def test_fd_pow_law_and_cutoff():
    k2 = ref.PARAMS["wmlc_pow"]["k2"]
    for cut in (1.0, 1.2):
        xc = cut * 2 * R
        x = np.linspace(0.2, 0.98, 40) * xc
        F, U = ref.pow_law(x, R, R, k2, cut_ratio=cut)
        assert_rel(central_fd(ref.pow_law, x, 1e-5 * x, R, R, k2, cut_ratio=cut), F, 1e-8)
        assert np.all(U > 0)
        # energy continuous at the cutoff, force steps by k2/xc^2 (documented)
        Fm, Um = ref.pow_law(xc * (1 - 1e-13), R, R, k2, cut_ratio=cut)
        Fp, Up = ref.pow_law(xc, R, R, k2, cut_ratio=cut)
        assert abs(Um - Up) < 1e-9 * k2 / xc
        assert Up == 0 and Fp == 0
        assert_rel(Fm - Fp, k2 / xc ** 2, 1e-9)


@pytest.mark.parametrize("lmax_ratio,kBT", [(T3["lmax_ratio_c"], T3["kBT_c"]),
                                            (T3["lmax_ratio_x"], T3["kBT_x"])])
@pytest.mark.parametrize("zcont", [0.95, 0.9])
def test_fd_wlc_including_continuation(lmax_ratio, kBT, zcont):
    lmax = lmax_ratio * 2 * R
    z = np.concatenate([np.linspace(0.05, zcont - 1e-3, 60),
                        np.linspace(zcont + 1e-3, 1.5, 40)])
    x = z * lmax
    F, U = ref.wlc(x, R, R, kBT, lmax_ratio, zcont=zcont)
    h = 1e-4 * (1 - zcont) * lmax
    assert_rel(central_fd(ref.wlc, x, h, R, R, kBT, lmax_ratio, zcont=zcont), F, 1e-7)
    assert np.all(F < 0) and np.all(U >= 0)
    assert np.all(np.isfinite(F)) and np.all(np.isfinite(U))
    # analytic dF/dx against finite differences of F
    Fp, _ = ref.wlc(x + h, R, R, kBT, lmax_ratio, zcont=zcont)
    Fm, _ = ref.wlc(x - h, R, R, kBT, lmax_ratio, zcont=zcont)
    dF = ref.wlc_dFdx(x, R, R, kBT, lmax_ratio, zcont=zcont)
    assert_rel((Fp - Fm) / ((x + h) - (x - h)), dF, 1e-6)
    # below zcont it is the raw law
    inside = z <= zcont
    Fr, Ur = ref.wlc_raw(x[inside], R, R, kBT, lmax_ratio)
    assert_rel(F[inside], Fr, 1e-14)
    assert_rel(U[inside], Ur, 1e-14)


@pytest.mark.parametrize("zcont", [0.95, 0.9])
def test_wlc_c1_across_zcont(zcont):
    kBT, lr = T3["kBT_c"], T3["lmax_ratio_c"]
    lmax = lr * 2 * R
    xc = zcont * lmax
    eps = 1e-9 * lmax
    Fl, Ul = ref.wlc(xc - eps, R, R, kBT, lr, zcont=zcont)
    Fr, Ur = ref.wlc(xc + eps, R, R, kBT, lr, zcont=zcont)
    dFl = ref.wlc_dFdx(xc - eps, R, R, kBT, lr, zcont=zcont)
    dFr = ref.wlc_dFdx(xc + eps, R, R, kBT, lr, zcont=zcont)
    scale_dF = abs(dFl)
    assert abs(Fl - Fr) < 1e-6 * abs(Fl)         # |jump| <= 2 eps |F'|
    assert abs(Ul - Ur) < 1e-6 * Ul
    assert abs(dFl - dFr) < 1e-6 * scale_dF
    # one-sided finite differences of F from each side give the same slope
    h = 1e-5 * (1 - zcont) * lmax
    F0, _ = ref.wlc(xc, R, R, kBT, lr, zcont=zcont)
    Fh, _ = ref.wlc(xc + h, R, R, kBT, lr, zcont=zcont)
    Fmh, _ = ref.wlc(xc - h, R, R, kBT, lr, zcont=zcont)
    right = (Fh - F0) / h
    left = (F0 - Fmh) / h
    assert abs(right - left) < 1e-3 * scale_dF
    assert abs(right - dFr) < 1e-3 * scale_dF
    # FD of the energy straddling xc
    xs = xc + np.linspace(-5, 5, 11) * h
    Fs, _ = ref.wlc(xs, R, R, kBT, lr, zcont=zcont)
    assert_rel(central_fd(ref.wlc, xs, 10 * h, R, R, kBT, lr, zcont=zcont), Fs, 1e-8)
    # never nan, energy >= 0, even far beyond z = 1
    F, U = ref.wlc(np.array([0.0, lmax, 2 * lmax, 10 * lmax]), R, R, kBT, lr, zcont=zcont)
    assert np.all(np.isfinite(F)) and np.all(U >= 0)


@pytest.mark.parametrize("pset", ["jkr_table1", "jkr_sec41"])
def test_fd_jkr(pset):
    p = ref.PARAMS[pset]
    E, g = p["E"], p["gamma"]
    dcr = ref.jkr_dcr(R, R, E, g)
    d = np.linspace(dcr, 6 * abs(dcr), 60)[1:]
    x = 2 * R - d
    F, U = ref.jkr(x, R, R, E, g)
    h = 1e-4 * abs(dcr)
    assert_rel(central_fd(ref.jkr, x, h, R, R, E, g), F, 1e-7, atol=1e-9 * ref.jkr_fcr(R, R, E, g))
    # analytic sign check F = dU/dd (dd = -dx) done again explicitly in d
    Fd, Ud = ref.jkr(2 * R - (d + h), R, R, E, g)
    Fm, Um = ref.jkr(2 * R - (d - h), R, R, E, g)
    dUdd = (Ud - Um) / (2 * h)
    assert_rel(dUdd, F, 1e-6, atol=1e-9 * ref.jkr_fcr(R, R, E, g))
    # energy zero at d_cr, separated branch (d < d_cr) is zero
    _, U0 = ref.jkr(2 * R - dcr, R, R, E, g)
    assert abs(U0) < 1e-12 * ref.jkr_fcr(R, R, E, g) * abs(dcr)
    F1, U1 = ref.jkr(2 * R - 1.01 * dcr, R, R, E, g)
    assert F1 == 0 and U1 == 0


# --------------------------------------------------------------------------------------------
# 2. Taylor vs exact neo-Hookean: max relative force error 2.40 % at d = 0.6 Rt
# --------------------------------------------------------------------------------------------
def test_taylor_error_2p40_percent_at_0p6Rt():
    dRt = np.linspace(1e-4, 0.6, 6001)
    err = g_taylor_relerr(dRt)
    i = int(np.argmax(err))
    assert i == len(dRt) - 1               # attained at the end of the range, d = 0.6 Rt
    assert np.all(np.diff(err) > 0)        # monotone in d
    assert abs(100 * err[i] - 2.40) < 0.01, 100 * err[i]


# --------------------------------------------------------------------------------------------
# 3. Two-cell equilibrium, Table 3: d = 0.160 R (circumferential), 0.30 R (axial)
# --------------------------------------------------------------------------------------------
def equilibrium_d(C, kBT, lmax_ratio, repulsion="exact"):
    def ftot(x):
        if repulsion == "exact":
            Fr = ref.neohookean_force(x, R, R, C)
        else:
            Fr, _ = ref.neohookean_taylor(x, R, R, C)
        Fa, _ = ref.wlc(x, R, R, kBT, lmax_ratio)
        return float(Fr + Fa)

    x0 = brentq(ftot, 1.0 * R, 2.0 * R, xtol=1e-13, rtol=1e-15, maxiter=200)
    return (2 * R - x0) / R


@pytest.mark.parametrize("direction,target,tol", [("c", 0.160, 0.005), ("x", 0.30, 0.01)])
@pytest.mark.parametrize("repulsion", ["exact", "taylor"])
def test_two_cell_equilibrium_table3(direction, target, tol, repulsion):
    dR = equilibrium_d(T3["C_" + direction], T3["kBT_" + direction],
                       T3["lmax_ratio_" + direction], repulsion)
    assert abs(dR - target) <= tol, dR


def test_two_cell_equilibrium_is_energy_minimum():
    """The root is a minimum of the pair energy (exact neo-Hookean via quadrature + wlc)."""
    C, kBT, lr = T3["C_c"], T3["kBT_c"], T3["lmax_ratio_c"]
    dR = equilibrium_d(C, kBT, lr)
    x0 = 2 * R - dR * R
    xs = x0 + np.array([-0.5, 0.0, 0.5])
    U = ref.neohookean(xs, R, R, C)[1] + ref.wlc(xs, R, R, kBT, lr)[1]
    assert U[1] < U[0] and U[1] < U[2]


# --------------------------------------------------------------------------------------------
# 4. JKR: |d_cr| = 7.46 um (Table 1), F(d_cr) = -F_cr, zero force at 2.57 |d_cr|
# --------------------------------------------------------------------------------------------
def test_jkr_table1_numbers():
    p = ref.PARAMS["jkr_table1"]
    E, g = p["E"], p["gamma"]
    dcr = ref.jkr_dcr(R, R, E, g)
    Fcr = ref.jkr_fcr(R, R, E, g)
    assert dcr < 0
    assert round(abs(float(dcr)), 2) == 7.46
    assert round(abs(float(dcr)), 1) == p["dcr_abs_paper"]
    assert_rel(Fcr, 3 * g * math.pi * R / 2, 1e-15)
    x_cr = np.nextafter(2 * R - dcr, 0.0)   # just inside (2R - x rounds)
    assert 2 * R - x_cr >= dcr
    F, _ = ref.jkr(x_cr, R, R, E, g)
    assert_rel(F, -Fcr, 1e-12)
    # maximal pull at d_cr: the force increases monotonically with d on the contact branch
    d = np.linspace(dcr * (1 - 1e-12), 4 * abs(dcr), 2001)
    Fd, _ = ref.jkr(2 * R - d, R, R, E, g)
    assert np.all(np.diff(Fd) > 0) and np.all(Fd >= -Fcr * (1 + 1e-15))
    # zero force
    d0 = brentq(lambda dd: float(ref.jkr(2 * R - dd, R, R, E, g)[0]), 0.0, 5 * abs(dcr),
                xtol=1e-14, rtol=1e-15)
    assert_rel(d0 / abs(dcr), (1 / 0.12) ** 0.6 - 1, 1e-12)
    assert round(d0 / abs(dcr), 2) == 2.57
    assert_rel(d0, ref.jkr_zero_force_indentation(R, R, E, g), 1e-12)


def test_jkr_polynomial_against_exact_jkr_documents_factor_2():
    """Documents a paper-level discrepancy (not a sign error): with gamma as printed in the
    exact JKR (2.6)/(2.7), d = a^2/Rt - sqrt(2 pi gamma a/E), F_rep = (4/3) E a^3/Rt
    - sqrt(8 pi gamma E a^3), the largest pull is (3/2) pi gamma Rt = F_cr / 2, attained at
    d = d_cr of (2.8); the displacement-controlled separation point is 9^(1/3) d_cr.
    So (2.8)'s d_cr matches the exact curve but its F_cr is twice the exact pull-off force.
    MODEL.md follows (2.8) as printed; this test only records the fact."""
    p = ref.PARAMS["jkr_table1"]
    E, g = p["E"], p["gamma"]
    Rt = R / 2
    a = np.linspace(1e-6, 40.0, 400001)
    d = a ** 2 / Rt - np.sqrt(2 * np.pi * g * a / E)
    F = (4.0 / 3.0) * E * a ** 3 / Rt - np.sqrt(8 * np.pi * g * E * a ** 3)
    i = int(np.argmin(F))
    dcr = float(ref.jkr_dcr(R, R, E, g))
    Fcr = float(ref.jkr_fcr(R, R, E, g))
    assert abs(F[i] / (-Fcr / 2) - 1) < 1e-8
    assert abs(d[i] / dcr - 1) < 1e-4
    assert abs(d.min() / (9 ** (1 / 3) * dcr) - 1) < 1e-8


# --------------------------------------------------------------------------------------------
# 5. Closed-form neo-Hookean energy (to be used by the plugin) against quadrature
# --------------------------------------------------------------------------------------------
def test_nh_force_in_t_form_equals_2p1():
    # Unequal radii so that t up to 0.95 is reachable with x > 0.
    Ri, Rj, C = 36.0, 360.0, 23.35
    Rt = Ri * Rj / (Ri + Rj)
    b = 0.75 * math.pi * Rt
    t0 = np.linspace(1e-3, 0.95, 300)
    x = Ri + Rj - (t0 * b) ** 2 / Rt
    d = (Ri + Rj) - x          # the indentation the law actually sees (x is rounded)
    a = np.sqrt(Rt * d)
    t = a / b
    F21 = ref.neohookean_force(x, Ri, Rj, C)
    Ft = 8 * C * a ** 3 / (3 * Rt) * (1 + 1 / (1 - t) + 1 / (1 - t) ** 2)
    assert_rel(Ft, F21, 1e-12)


T_GRID = np.concatenate([np.geomspace(1e-3, 0.1, 12), np.linspace(0.12, 0.85, 20)])


def _quad_energy_at_t(t0, Ri=36.0, Rj=360.0, C=23.35):
    """Quadrature energy near t0 = a / b; returns (U, prefactor, x, exact t seen by the law)."""
    Rt = Ri * Rj / (Ri + Rj)
    b = 0.75 * math.pi * Rt
    x = Ri + Rj - (t0 * b) ** 2 / Rt
    t = np.sqrt(Rt * ((Ri + Rj) - x)) / b   # x is rounded: use the t the law actually sees
    _, U = ref.neohookean(x, Ri, Rj, C)
    pref = 16 * C * b ** 5 / (3 * Rt ** 2)
    return U, pref, x, t


def test_nh_energy_series_matches_quadrature():
    Uq, pref, _, t = _quad_energy_at_t(T_GRID)
    assert_rel(pref * ref.nh_g_series(t), Uq, 1e-12)


def test_nh_energy_closed_forms_match_quadrature_where_well_conditioned():
    Uq, pref, x, t = _quad_energy_at_t(T_GRID)
    # Closed forms: cancellation ~ eps/t^5 (brief's form) and ~ eps/t^4 (collected form), so
    # they meet 1e-12 only above t ~ 0.3 and t ~ 0.25 respectively.
    m = t >= 0.3
    assert_rel(pref * ref.nh_g_closed(t[m]), Uq[m], 1e-12)
    m = t >= 0.25
    assert_rel(pref * ref.nh_g_simplified(t[m]), Uq[m], 1e-12)
    # the two closed forms are the same function
    tt = np.linspace(0.45, 0.95, 50)
    assert_rel(ref.nh_g_closed(tt), ref.nh_g_simplified(tt), 1e-13)
    # switched form (series below 0.3, closed above) over the whole range
    Ri, Rj, C = 36.0, 360.0, 23.35
    for form in ("closed", "simplified"):
        Uc = ref.nh_energy_closed(x, Ri, Rj, C, t_switch=0.45, form=form)
        assert_rel(Uc, Uq, 1e-12)


def closed_form_switch_points(rtol=1e-13, n=20001):
    """Largest t in a fine grid where each closed form differs from the series by > rtol."""
    t = np.linspace(0.05, 0.8, n)
    gs = ref.nh_g_series(t)
    out = {}
    for name, fun in (("closed", ref.nh_g_closed), ("simplified", ref.nh_g_simplified)):
        err = np.abs(fun(t) - gs) / gs
        bad = np.nonzero(err > rtol)[0]
        out[name] = float(t[bad[-1]]) if bad.size else float(t[0])
    return out


def test_closed_form_switch_point():
    sw = closed_form_switch_points()
    # found (grid step 3.75e-5): closed 0.4054, simplified 0.3528 (errors are rounding noise,
    # so the exact point moves a little with the grid)
    assert 0.38 < sw["closed"] < 0.43, sw
    assert 0.32 < sw["simplified"] < 0.38, sw
    assert sw["simplified"] < sw["closed"]


def test_nh_series_against_mpmath():
    mp = pytest.importorskip("mpmath")
    with mp.workdps(60):   # the closed forms lose ~15 digits to cancellation at t = 1e-3
        for t in (1e-3, 0.05, 0.2, 0.4, 0.6, 0.85, 0.95):
            tm = mp.mpf(t)
            exact = (tm / (1 - tm) + 2 * tm + tm ** 2 / 2 - tm ** 4 / 4 + tm ** 5 / 5
                     + 3 * mp.log(1 - tm))
            # also the brief's three-bracket form, in 60 digits
            s = 1 - tm
            brief = (tm ** 5 / 5 + (-(tm ** 4 / 4 + tm ** 3 / 3 + tm ** 2 / 2 + tm) - mp.log(s))
                     + (mp.mpf(10) / 3 + 1 / s + 4 * mp.log(s) - 6 * s + 2 * s ** 2 - s ** 3 / 3))
            quad = mp.quad(lambda u: u ** 4 * (1 + 1 / (1 - u) + 1 / (1 - u) ** 2), [0, tm])
            assert abs(brief - exact) < mp.mpf(10) ** -30 * exact
            assert abs(quad - exact) < mp.mpf(10) ** -25 * exact
            assert abs(float(ref.nh_g_series(t)) - float(exact)) < 1e-15 * float(exact)


def test_taylor_energy_is_series_of_exact():
    """Leading terms: (2.3)'s energy equals the exact energy to O(a^9)."""
    Ri, Rj, C = 36.0, 36.0, 1.0
    Rt = R / 2.0
    d = np.array([1e-3, 3e-3]) * Rt
    _, Ut = ref.neohookean_taylor(2 * R - d, Ri, Rj, C)
    _, Ue = ref.neohookean(2 * R - d, Ri, Rj, C)
    # relative difference ~ c t^4 (first omitted term), t = a/(pi Rt) = sqrt(d/Rt)/pi
    t = np.sqrt(d / Rt) / np.pi
    rel = np.abs(Ut - Ue) / Ue
    assert np.all(rel < 10 * t ** 4) and np.all(rel > 0.1 * t ** 4)
    assert 5 < rel[1] / rel[0] < 13    # ratio 3^2 = 9 expected for t^4


# --------------------------------------------------------------------------------------------
# anisotropy helpers
# --------------------------------------------------------------------------------------------
def test_anisotropic_and_fixed_axis():
    assert ref.anisotropic(10.0, 2.0, 0.0) == 2.0
    assert ref.anisotropic(10.0, 2.0, -1.0) == 10.0
    assert ref.anisotropic(10.0, 2.0, 0.5) == 6.0
    ey = np.array([0.0, 1.0, 0.0])
    # in-layer neighbours at 0, 60, 120 degrees from +y (doc/conventions.md)
    ang = np.deg2rad([0, 60, 120, 180, 240, 300])
    dref = 2 * R * np.stack([np.sin(ang), np.cos(ang), np.zeros_like(ang)], axis=-1)
    c = ref.cos_alpha_fixed_axis(dref, ey)
    assert_rel(c, np.abs(np.cos(ang)), 1e-15, atol=1e-15)
    assert ref.cos_alpha_fixed_axis([0.0, 0.0, 5.0], ey) == 0.0   # radial -> axial values
    assert ref.cos_alpha_fixed_axis([0.0, 0.0, 0.0], ey) == 0.0   # degenerate


def test_cylinder_weight():
    n = [1.0, 0.0, 0.0]           # vessel axis = x through origin (doc/conventions.md)
    p0 = [0.0, 0.0, 0.0]
    Rin = 1400.0
    # a pair along e_theta at angle phi on a ring: weight 1
    phi = 0.3
    m = np.array([5.0, Rin * math.cos(phi), Rin * math.sin(phi)])
    et = np.array([0.0, -math.sin(phi), math.cos(phi)])
    c = ref.cos_alpha_cylinder(m - 36 * et, m + 36 * et, n, p0)
    assert abs(c - 1.0) < 1e-12
    # axial pair: 0; radial pair: 0
    ex = np.array([1.0, 0.0, 0.0])
    er = np.array([0.0, math.cos(phi), math.sin(phi)])
    assert ref.cos_alpha_cylinder(m - 36 * ex, m + 36 * ex, n, p0) < 1e-15
    assert ref.cos_alpha_cylinder(m - 36 * er, m + 36 * er, n, p0) < 1e-12
    # 60 degrees from e_theta in the tangent plane
    v = math.cos(math.pi / 3) * et + math.sin(math.pi / 3) * ex
    assert abs(ref.cos_alpha_cylinder(m - 36 * v, m + 36 * v, n, p0) - 0.5) < 1e-12
    # the axis point and direction sign/length do not matter
    c2 = ref.cos_alpha_cylinder(m - 36 * v, m + 36 * v, [-3.0, 0, 0], [777.0, 0, 0])
    assert abs(c2 - 0.5) < 1e-12
    # vectorised
    xi = np.stack([m - 36 * et, m - 36 * ex])
    xj = np.stack([m + 36 * et, m + 36 * ex])
    assert_rel(ref.cos_alpha_cylinder(xi, xj, n, p0), [1.0, 0.0], 1e-12, atol=1e-15)
    # midpoint on the axis: guard -> 0 (axial values)
    assert ref.cos_alpha_cylinder([-36.0, 0, 0], [36.0, 0, 0], n, p0) == 0.0
    assert ref.cos_alpha_cylinder([0, -36.0, 0], [0, 36.0, 0], n, p0) == 0.0


def test_params_units():
    assert T3["kBT_c"] == pytest.approx(8.93e4)
    assert T3["kBT_x"] == pytest.approx(1.64e3)
    assert ref.PARAMS["wmlc_pow"]["k2"] == pytest.approx(7e7)
    assert ref.PARAMS["jkr_table1"]["gamma"] == pytest.approx(1.2e3)
    assert ref.PARAMS["jkr_sec41"]["gamma"] == pytest.approx(750.0)
    assert ref.PARAMS["residual_outer_layer"]["kBT_c"] == pytest.approx(9.38e4)
    assert ref.scale_kBT(T3["kBT_c"], 18.0) == pytest.approx(T3["kBT_c"] / 8)


def test_model_files_hold_the_papers_values():
    """inputs/models/*.in (the files the decks, tests and benchmarks use) carry the paper's
    numbers as transcribed independently in reference.PARAMS (paper units x the conversions)"""
    from tunica import models

    t3 = models.parameters("table3_wmlc_neohookean")
    assert {k: t3[k] for k in ("kBT_c", "kBT_x", "C_c", "C_x", "lmax_c", "lmax_x")} == \
        pytest.approx({k: T3[k] for k in ("kBT_c", "kBT_x", "C_c", "C_x")}
                      | {"lmax_c": T3["lmax_ratio_c"], "lmax_x": T3["lmax_ratio_x"]}, rel=1e-15)
    assert models.parameters("table3_wmlc_taylor") == t3
    t1 = models.parameters("table1_wmlc_hertz")
    p1 = ref.PARAMS["table1_wmlc_hertz"]
    assert (t1["kBT"], t1["lmax"], t1["C"]) == pytest.approx((p1["kBT"], p1["lmax_ratio"],
                                                             p1["C"]), rel=1e-15)
    pw = models.parameters("wmlc_pow")
    pp = ref.PARAMS["wmlc_pow"]
    assert (pw["kBT"], pw["lmax"], pw["k2"]) == pytest.approx((pp["kBT"], pp["lmax_ratio"],
                                                              pp["k2"]), rel=1e-15)
    for name in ("jkr_table1", "jkr_sec41"):
        m = models.parameters(name)
        assert (m["E"], m["gamma"]) == pytest.approx((ref.PARAMS[name]["E"],
                                                      ref.PARAMS[name]["gamma"]), rel=1e-15)
    # the outer layer as increases in percent over Table 3 (their defaults: the paper's values)
    outer = models.parameters("residual_outer_layer")
    t3 = models.parameters("table3_wmlc_neohookean")
    assert (t3["kBT_c"] * (1 + outer["outer_increase_c"] / 100),
            t3["kBT_x"] * (1 + outer["outer_increase_x"] / 100)) == pytest.approx(
        (ref.PARAMS["residual_outer_layer"]["kBT_c"], ref.PARAMS["residual_outer_layer"]["kBT_x"]),
        rel=1e-14)
