"""The C++ force laws themselves (through their C interface) against the numpy reference."""

from __future__ import annotations

import ctypes

import numpy as np
import pytest

import reference as ref
import tunica

LAW = {"hertz": 0, "neohookean": 1, "taylor": 2, "pow": 3, "jkr": 4, "wlc": 5}


@pytest.fixture(scope="module")
def laws():
    lib = ctypes.CDLL(str(tunica.plugin_path().with_name("libtunicalaws.so")))
    lib.tunica_law.restype = ctypes.c_int
    lib.tunica_law.argtypes = [ctypes.c_int] + [ctypes.c_double] * 6 + [
        ctypes.POINTER(ctypes.c_double)] * 2

    def call(model, x, ri, rj, p, extra=0.0, extra2=0.0):
        f, u = ctypes.c_double(), ctypes.c_double()
        lib.tunica_law(LAW[model], x, ri, rj, p, extra, extra2, ctypes.byref(f), ctypes.byref(u))
        return f.value, u.value

    return call


RADII = [(36.0, 36.0), (36.0, 20.0), (50.0, 30.0)]


@pytest.mark.parametrize("ri,rj", RADII)
@pytest.mark.parametrize("model", ["hertz", "neohookean", "taylor"])
def test_repulsion_laws(laws, model, ri, rj):
    rt = ri * rj / (ri + rj)
    p = 23.35
    d = np.linspace(1e-6, 3.0, 301) * rt
    if model == "neohookean":  # reference has no pole guard: stay below t = 0.9
        d = d[d < 0.81 * (0.75 * np.pi) ** 2 * rt]
    x = ri + rj - d
    fref, uref = {"hertz": ref.hertz, "neohookean": ref.neohookean,
                  "taylor": ref.neohookean_taylor}[model](x, ri, rj, p)
    got = np.array([laws(model, xx, ri, rj, p, 0.9) for xx in x])
    np.testing.assert_allclose(got[:, 0], fref, rtol=1e-10, atol=0)
    np.testing.assert_allclose(got[:, 1], uref, rtol=1e-10, atol=0)


def test_open_contact_is_zero(laws):
    for model in ["hertz", "neohookean", "taylor"]:
        for x in [72.0, 72.0 + 1e-12, 80.0, 1e6]:
            assert laws(model, x, 36.0, 36.0, 23.35, 0.9) == (0.0, 0.0)


@pytest.mark.parametrize("ratio", [1.1, 1.27])
def test_wlc_law(laws, ratio):
    ri = rj = 36.0
    lmax = ratio * (ri + rj)
    x = np.linspace(0.05, 1.3, 400) * lmax  # through the continuation past zcont = 0.95
    fref, uref = ref.wlc(x, ri, rj, 8.93e4, ratio, zcont=0.95)
    got = np.array([laws("wlc", xx, ri, rj, 8.93e4, lmax, 0.95) for xx in x])
    np.testing.assert_allclose(got[:, 0], fref, rtol=1e-10)
    np.testing.assert_allclose(got[:, 1], uref, rtol=1e-10)


def test_pow_law(laws):
    x = np.linspace(30.0, 71.9, 100)
    fref, uref = ref.pow_law(x, 36.0, 36.0, 7e7, cut_ratio=1.0)
    got = np.array([laws("pow", xx, 36.0, 36.0, 7e7, 72.0) for xx in x])
    np.testing.assert_allclose(got[:, 0], fref, rtol=1e-10)
    np.testing.assert_allclose(got[:, 1], uref, rtol=1e-10, atol=1e-9 * 7e7 / 72)


def test_jkr_law(laws):
    e, gamma = 170.0, 1.2e3
    dcr = ref.jkr_dcr(36.0, 36.0, e, gamma)
    d = np.linspace(dcr, 20.0, 200)
    fref, uref = ref.jkr(72.0 - d, 36.0, 36.0, e, gamma)
    got = np.array([laws("jkr", 72.0 - dd, 36.0, 36.0, e, gamma) for dd in d])
    np.testing.assert_allclose(got[:, 0], fref, rtol=1e-10)
    scale = np.abs(uref).max()
    np.testing.assert_allclose(got[:, 1], uref, rtol=1e-10, atol=1e-12 * scale)
