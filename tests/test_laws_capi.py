"""The C++ force laws themselves (through their C interface) against the numpy reference."""

from __future__ import annotations

import ctypes

import numpy as np
import pytest
import reference as ref
from support import Laws
from tunica import laws as tunica_laws

T3 = ref.PARAMS["table3"]


@pytest.fixture(scope="module")
def laws():
    return Laws()


def test_registry_lists_the_models(laws):
    assert laws.models() == {"hertz": ["E"], "neohookean": ["C"], "neohookean/taylor": ["C"],
                             "pow": ["k2"], "jkr": ["E", "gamma"], "hooke": ["k"]}


RADII = [(36.0, 36.0), (36.0, 20.0), (50.0, 30.0)]


@pytest.mark.parametrize("ri,rj", RADII)
@pytest.mark.parametrize("model", ["hertz", "neohookean", "neohookean/taylor"])
def test_repulsion_laws(laws, model, ri, rj):
    rt = ri * rj / (ri + rj)
    p = 23.35
    d = np.linspace(1e-6, 3.0, 301) * rt
    if model == "neohookean":  # reference has no pole guard: stay below t = 0.9
        d = d[d < 0.81 * (0.75 * np.pi) ** 2 * rt]
    x = ri + rj - d
    fref, uref = {"hertz": ref.hertz, "neohookean": ref.neohookean,
                  "neohookean/taylor": ref.neohookean_taylor}[model](x, ri, rj, p)
    got = np.array([laws(model, xx, ri, rj, p) for xx in x])
    np.testing.assert_allclose(got[:, 0], fref, rtol=1e-10, atol=0)
    np.testing.assert_allclose(got[:, 1], uref, rtol=1e-10, atol=0)


def test_open_contact_is_zero(laws):
    for model in ["hertz", "neohookean", "neohookean/taylor", "hooke"]:
        for x in [72.0, 72.0 + 1e-12, 80.0, 1e6]:
            assert laws(model, x, 36.0, 36.0, 23.35) == (0.0, 0.0)


@pytest.mark.parametrize("ratio", [1.1, 1.27])
def test_wlc_law(laws, ratio):
    ri = rj = 36.0
    lmax = ratio * (ri + rj)
    x = np.linspace(0.05, 1.3, 400) * lmax  # through the continuation past zcont = 0.95
    fref, uref = ref.wlc(x, ri, rj, 8.93e4, ratio, zcont=0.95)
    got = np.array([laws.wlc(xx, lmax, 8.93e4, 0.95) for xx in x])
    np.testing.assert_allclose(got[:, 0], fref, rtol=1e-10)
    np.testing.assert_allclose(got[:, 1], uref, rtol=1e-10)


def test_pow_law(laws):
    x = np.linspace(30.0, 71.9, 100)
    fref, uref = ref.pow_law(x, 36.0, 36.0, 7e7, cut_ratio=1.0)
    got = np.array([laws("pow", xx, 36.0, 36.0, 7e7, cut=1.0) for xx in x])
    np.testing.assert_allclose(got[:, 0], fref, rtol=1e-10)
    np.testing.assert_allclose(got[:, 1], uref, rtol=1e-10, atol=1e-9 * 7e7 / 72)


def test_jkr_law(laws):
    e, gamma = 170.0, 1.2e3
    dcr = ref.jkr_dcr(36.0, 36.0, e, gamma)
    d = np.linspace(dcr, 20.0, 200)
    fref, uref = ref.jkr(72.0 - d, 36.0, 36.0, e, gamma)
    got = np.array([laws("jkr", 72.0 - dd, 36.0, 36.0, e, gamma, was=1) for dd in d])
    np.testing.assert_allclose(got[:, 0], fref, rtol=1e-10)
    scale = np.abs(uref).max()
    np.testing.assert_allclose(got[:, 1], uref, rtol=1e-10, atol=1e-12 * scale)


def test_jkr_contact_rule(laws):
    """in contact from d >= 0 when out of contact, down to d >= d_cr when in contact"""
    e, gamma = 170.0, 1.2e3
    dcr = ref.jkr_dcr(36.0, 36.0, e, gamma)
    assert laws("jkr", 72.0 + 0.5 * abs(dcr), 36.0, 36.0, e, gamma, was=0) == (0.0, 0.0)
    assert laws("jkr", 72.0 + 0.5 * abs(dcr), 36.0, 36.0, e, gamma, was=1)[0] < 0.0
    assert laws("jkr", 72.0 + 1.01 * abs(dcr), 36.0, 36.0, e, gamma, was=1) == (0.0, 0.0)
    assert laws("jkr", 72.0 - 1e-3, 36.0, 36.0, e, gamma, was=0)[0] < 0.0
    # the first evaluation: touching pairs (to 1e-9 of the radii sum) start in contact
    assert laws("jkr", 72.0 * (1 + 1e-10), 36.0, 36.0, e, gamma, was=2)[0] < 0.0
    assert laws("jkr", 72.0 * (1 + 1e-8), 36.0, 36.0, e, gamma, was=2) == (0.0, 0.0)


def test_hooke_law(laws):
    """the example model: F = k d, U = k d^2 / 2"""
    for d in [1e-6, 0.5, 3.0, 20.0]:
        f, u = laws("hooke", 72.0 - d, 36.0, 36.0, 250.0)
        assert f == pytest.approx(250.0 * d, rel=1e-14)
        assert u == pytest.approx(0.5 * 250.0 * d * d, rel=1e-14)


def test_wrong_parameter_count_is_refused(laws):
    f, u = ctypes.c_double(), ctypes.c_double()
    p = (ctypes.c_double * 1)(170.0)
    lib = tunica_laws._lib()
    assert lib.tunica_contact(b"jkr", 70.0, 36.0, 36.0, p, 1, 1.0, 0.9, 0,
                              ctypes.byref(f), ctypes.byref(u)) == -1
    assert lib.tunica_contact(b"nosuch", 70.0, 36.0, 36.0, p, 1, 1.0, 0.9, 0,
                              ctypes.byref(f), ctypes.byref(u)) == -1
    with pytest.raises(ValueError, match="contact model 'jkr' with 1 parameters"):
        tunica_laws.contact("jkr", 70.0, 36.0, 36.0, 170.0)


def test_pair_indentation_of_table3():
    """tunica.laws.pair_indentation: paper section 4.1's 0.16 R and 0.3 R (MODEL.md), and
    against the independent numpy reference of tests/reference.py"""
    from test_reference import equilibrium_d

    for d, target, tol in (("c", 0.160, 0.005), ("x", 0.30, 0.01)):
        got = tunica_laws.pair_indentation(T3["kBT_" + d], T3["lmax_ratio_" + d], T3["C_" + d])
        assert got == pytest.approx(target, abs=tol)
        assert got == pytest.approx(equilibrium_d(T3["C_" + d], T3["kBT_" + d],
                                                  T3["lmax_ratio_" + d]), rel=1e-9)
