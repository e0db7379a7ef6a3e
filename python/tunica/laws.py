"""The plugin's force laws from Python, through its small C interface (libtunicalaws.so, built
with the plugin from the same ``tunica_laws.h`` / ``tunica_models.h`` that ``pair_style tunica``
and ``bond_style tunica/wlc`` call): contact force and energy of a pair of cells by model name,
the wlc bond law, and the equilibrium of an isolated bonded pair.

Units are those of the decks (``units micro``): um, nN, nN um, kPa.
"""

from __future__ import annotations

import ctypes
import functools
import math

from ._plugin import plugin_path


@functools.lru_cache(maxsize=1)
def _lib() -> ctypes.CDLL:
    lib = ctypes.CDLL(str(plugin_path().with_name("libtunicalaws.so")))
    dbl, ptr = ctypes.c_double, ctypes.POINTER(ctypes.c_double)
    lib.tunica_contact.restype = ctypes.c_int
    lib.tunica_contact.argtypes = [ctypes.c_char_p, dbl, dbl, dbl, ptr, ctypes.c_int, dbl, dbl,
                                   ctypes.c_int, ptr, ptr]
    lib.tunica_wlc.restype = ctypes.c_int
    lib.tunica_wlc.argtypes = [dbl] * 4 + [ptr] * 2
    lib.tunica_model_name.restype = ctypes.c_char_p
    lib.tunica_model_param.restype = ctypes.c_char_p
    return lib


def models() -> dict[str, list[str]]:
    """{contact model name: its parameter names}, from the plugin's registry."""
    lib = _lib()
    return {lib.tunica_model_name(m).decode(): [lib.tunica_model_param(m, k).decode()
                                                for k in range(lib.tunica_model_nparam(m))]
            for m in range(lib.tunica_model_count())}


def contact(model: str, x: float, ri: float, rj: float, *params: float, cut: float = 1.0,
            tguard: float = 0.9, was: int = 0) -> tuple[float, float]:
    """Contact force (> 0 repulsive) [nN] and energy [nN um] of cells of radii ri, rj [um] at
    centre distance x [um] with a model's parameters in its coefficient order (``models()``);
    `cut`, `tguard` and `was` (JKR: the pair was in contact) as in pair_style tunica."""
    f, u = ctypes.c_double(), ctypes.c_double()
    p = (ctypes.c_double * len(params))(*params)
    flags = _lib().tunica_contact(model.encode(), x, ri, rj, p, len(params), cut, tguard, was,
                                  ctypes.byref(f), ctypes.byref(u))
    if flags < 0:
        raise ValueError(f"contact model {model!r} with {len(params)} parameters: unknown model "
                         f"or wrong number of parameters (models: {models()})")
    return f.value, u.value


def wlc(x: float, lmax: float, kBT: float, zcont: float = 0.95) -> tuple[float, float]:
    """Wormlike-chain bond force (< 0: attractive, the pair's sign convention) [nN] and energy [nN um] at length x [um],
    contour length lmax [um], kBT [nN um], continued linearly past z = x / lmax = zcont."""
    f, u = ctypes.c_double(), ctypes.c_double()
    _lib().tunica_wlc(x, lmax, kBT, zcont, ctypes.byref(f), ctypes.byref(u))
    return f.value, u.value


def pair_indentation(kBT: float, lmax_ratio: float, C: float, radius: float = 36.0,
                     model: str = "neohookean") -> float:
    """Equilibrium indentation d / R of an isolated bonded pair of equal cells: the contact
    repulsion balances the wlc attraction (paper section 4.1: 0.16 R and 0.3 R with Table 3).

    kBT [nN um], lmax_ratio = lmax / 2R, C [kPa] (the contact model's one parameter)."""
    from scipy.optimize import brentq

    lmax = 2.0 * radius * lmax_ratio

    def net(x: float) -> float:
        return contact(model, x, radius, radius, C)[0] + wlc(x, lmax, kBT)[0]

    lo, hi = radius, 2.0 * radius * (1.0 - 1e-12)
    if net(hi) >= 0.0 or net(lo) <= 0.0:
        return math.nan
    return (2.0 * radius - brentq(net, lo, hi, xtol=1e-12)) / radius
