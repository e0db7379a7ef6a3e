"""The model written with stock LAMMPS styles: Lepton energy expressions of the force laws
(MODEL.md section 2), for ``pair_style lepton/sphere`` (per-atom radii ``radi``, ``radj``),
``pair_style lepton`` and ``bond_style lepton``. They are an implementation of the physics
independent of the plugin's C++ (the tests compare the two), and what a user would write without
the plugin (the benchmarks time it).

Lepton resolves a sub-expression only from definitions that follow it, hence the order of the
definitions after the first ";". Isotropic only: Lepton has no reference frame. Units are the
caller's (the decks use units micro).
"""

from __future__ import annotations

#: indentation d, effective radius rt and contact radius a of a pair, for lepton/sphere
GEOMETRY = "a=sqrt(rt*d); d=max(radi+radj-r,0); rt=radi*radj/(radi+radj)"
PI = "pi=3.14159265358979323846"


def hertz_energy(e: float) -> str:
    """Linear elastic Hertz, U = (8/15) E a d^2 (lepton/sphere)."""
    return f"(8/15)*{e!r}*a*d^2; {GEOMETRY}"


def neohookean_taylor_energy(c: float) -> str:
    """Neo-Hookean Hertz, Taylor form (paper eq. 2.3): U = 16 C / Rt^2 [a^5/5 + ...]
    (lepton/sphere)."""
    return (f"16*{c!r}/rt^2*(a^5/5+(2/9)*a^6/(pi*rt)+(64/189)*a^7/(pi*rt)^2"
            f"+(40/81)*a^8/(pi*rt)^3); {PI}; {GEOMETRY}")


def power_law_energy(k2: float, cutoff: float) -> str:
    """Power law U = k2 / x, shifted to zero at the cutoff (plain lepton: lepton/sphere
    evaluates its energy offset at the cutoff with zero radii, where 1/(radi+radj) is
    infinite)."""
    return f"{k2!r}/r-{k2!r}/{cutoff!r}"


def wlc_bond_energy(kbt: float, lmax: float, r0: float) -> str:
    """Wormlike chain U = kBT z^2 (3 - 2z) / (1 - z), z = x / lmax, for bond_style lepton,
    which passes r - r0 as r; with its default auto_offset the energy is zero at x = r0 (bond
    tunica/wlc puts its zero at x = Ri + Rj: use r0 = Ri + Rj)."""
    return f"{kbt!r}*z^2*(3-2*z)/(1-z); z=(r+{r0!r})/{lmax!r}"


def neohookean_taylor_bond_energy(c: float, ri: float, rj: float, r0: float) -> str:
    """The Taylor neo-Hookean Hertz repulsion of a bonded pair of radii `ri`, `rj`, for
    bond_style lepton (which passes x - r0 as r): zero while the cells do not overlap. Written
    with powers of Rt d instead of a = sqrt(Rt d), whose derivative is infinite at d = 0: the
    bonds are mostly stretched (d = 0), where Lepton's derivative of a^5 would be 0 x inf."""
    rt = ri * rj / (ri + rj)
    s = f"{rt!r}*d"
    return (f"16*{c!r}/{rt!r}^2*(({s})^2.5/5+(2/9)*({s})^3/(pi*{rt!r})"
            f"+(64/189)*({s})^3.5/(pi*{rt!r})^2+(40/81)*({s})^4/(pi*{rt!r})^3); {PI}; "
            f"d=max({ri + rj!r}-(r+{r0!r}),0)")
