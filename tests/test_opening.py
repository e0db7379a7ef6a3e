"""Residual stress and opening angles (paper section 4.3): the measurement functions against
closed forms, and the two scenes on small samples (sign and size of the opening and the
bending; a homogeneous wall does not bend)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from support import INPUTS
from tunica import runner
from tunica.scenes import SCENES
from tunica.scenes import opening


# --------------------------------------------------------------------------------------------
# measurement functions against closed forms
# --------------------------------------------------------------------------------------------
def arc(radius, phi, n=41, centre=(0.0, 0.0), start=0.0):
    """n points on an arc of a circle, central angle phi [rad], from angle `start`."""
    t = start + np.linspace(0.0, phi, n)
    return np.column_stack([centre[0] + radius * np.cos(t), centre[1] + radius * np.sin(t)])


@pytest.mark.parametrize("radius, phi", [(1.0, 0.3), (1500.0, 2.0), (7.0, 6.0), (1e4, 1e-3)])
def test_fit_circle_on_arc(radius, phi):
    rng = np.random.default_rng(3)
    centre = rng.normal(size=2) * 100
    pts = arc(radius, phi, centre=centre, start=rng.uniform(0, 6))
    kappa, coef, grad = opening.fit_circle(pts)
    assert abs(kappa) == pytest.approx(1.0 / radius, rel=1e-8)
    # centre of the fitted circle
    assert -coef[1:3] / (2 * coef[0]) == pytest.approx(centre, abs=1e-6 * radius)
    # unit gradient on the circle
    np.testing.assert_allclose(np.linalg.norm(grad, axis=1), 1.0, rtol=1e-8)


def test_fit_circle_straight_line_and_bad_input():
    x = np.linspace(-5, 5, 11)
    kappa, _, _ = opening.fit_circle(np.column_stack([x, 0.3 * x + 2]))
    assert abs(kappa) < 1e-10
    with pytest.raises(ValueError, match="at least 3 points"):
        opening.fit_circle(np.zeros((2, 2)))
    with pytest.raises(ValueError, match="not all the same"):
        opening.fit_circle(np.ones((5, 2)))


@pytest.mark.parametrize("sign", [1, -1])
def test_signed_curvature(sign):
    # an arc about the origin, seen from its middle at angle pi/2: inward = towards the centre
    pts = arc(50.0, 1.0, start=math.pi / 2 - 0.5)
    inward = np.array([0.0, -1.0]) * sign
    assert opening.signed_curvature(pts, inward) == pytest.approx(sign / 50.0, rel=1e-8)


@pytest.mark.parametrize("phi_deg", [359.0, 300.0, 180.0, 90.0, 10.0, -40.0])
def test_opening_angle_of_a_circular_arc(phi_deg):
    """Chuong & Fung's angle AMB on a circular arc of central angle Phi is pi - Phi/2 (the
    inscribed-angle theorem): 0 closed, pi/2 a half ring, pi flat, past pi inverted."""
    phi = math.radians(phi_deg)
    r = 100.0
    if phi_deg > 0:
        # arc centred on the origin, its midpoint at the bottom (angle -pi/2), inner side up
        t = -math.pi / 2 + np.array([-phi / 2, 0.0, phi / 2])
        a, m, b = (np.array([r * math.cos(v), r * math.sin(v)]) for v in t)
    else:
        # curved the other way: centre below the midpoint
        t = math.pi / 2 + np.array([-phi / 2, 0.0, phi / 2])
        a, m, b = (np.array([r * math.cos(v), r * math.sin(v) - 2 * r]) for v in t)
    tangent, inward = np.array([1.0, 0.0]), np.array([0.0, 1.0])
    alpha = opening.opening_angle(a, m, b, tangent, inward)
    assert alpha == pytest.approx(math.pi - phi / 2, abs=1e-12)


def test_opening_angle_flat_and_closed():
    t, n = np.array([1.0, 0.0]), np.array([0.0, 1.0])
    assert opening.opening_angle(np.array([-3.0, 0]), np.zeros(2), np.array([5.0, 0]), t, n) \
        == pytest.approx(math.pi)
    # tips meet opposite the midpoint
    tip = np.array([0.0, 10.0])
    assert opening.opening_angle(tip, np.zeros(2), tip, t, n) == pytest.approx(0.0, abs=1e-12)


def test_measure_state_of_an_ideal_ring():
    """measure_state on cells placed exactly on concentric arcs (no simulation): the curvature
    of the middle arc and the opening angle pi - Phi/2 of the segment."""
    R, r0, phi = 36.0, 1400.0, math.radians(200.0)
    pos, layer = [], []
    for k in range(5):
        r = r0 + R + k * 60.0
        n = int(round(phi * r / (2 * R))) + 1
        for x in (0.0, 60.0):
            for t in np.linspace(0, phi, n):
                pos.append([x, r * math.cos(t), r * math.sin(t)])
                layer.append(k)
    pos = np.array(pos)
    state = opening.measure_state(pos, pos, np.array(layer), R, "ring")
    assert state.curvature == pytest.approx(1e3 / (r0 + R + 120.0), rel=1e-9)
    assert state.opening_angle == pytest.approx(180.0 - 100.0, abs=1e-9)
    assert state.sector_angle == pytest.approx(200.0, rel=2e-3)  # polyline vs arc length


def test_scene_registered():
    assert SCENES["opening"] == "tunica.scenes.opening"
    assert set(opening.DECKS) == {"ring", "strip"}
    for name in opening.DECKS.values():
        assert (INPUTS / name).is_file()
    params = opening.variables("ring")
    assert {"outer_increase_c", "outer_increase_x", "angle", "inner_radius", "ftol"} <= set(params)


# --------------------------------------------------------------------------------------------
# the multilayer estimate against the paper's and MODEL.md's checked numbers
# --------------------------------------------------------------------------------------------
def test_pair_length_is_models_checked_indentation():
    """MODEL.md 4 (checked): an isolated Table 3 pair sits at d = 0.160 R (circumferential)
    and 0.30 R (axial); the numpy closed forms of the estimate agree with the plugin's laws."""
    from tunica import laws

    est = opening.estimate
    p = est.base_parameters()
    d_c = 2.0 - est.pair_length(p["kBT_c"], p["lmax_c"], p["C_c"]) / 36.0
    d_x = 2.0 - est.pair_length(p["kBT_x"], p["lmax_x"], p["C_x"]) / 36.0
    assert (round(d_c, 3), round(d_x, 2)) == (0.160, 0.30)
    assert d_c == pytest.approx(laws.pair_indentation(p["kBT_c"], p["lmax_c"], p["C_c"]),
                                rel=1e-9)
    assert d_x == pytest.approx(laws.pair_indentation(p["kBT_x"], p["lmax_x"], p["C_x"]),
                                rel=1e-9)


def test_estimate_signs_and_limits():
    est = opening.estimate
    # a stronger bond is a shorter bond; no increase, no strain
    assert est.bond_strain(20, 20, 1.0) < 0 and est.bond_strain(20, 20, 0.5) < 0
    assert est.layer_eigenstrain(0, 0, "c") == 0.0 and est.layer_eigenstrain(0, 0, "x") == 0.0
    # only kBT_x up: the circumferential bonds keep their length, the layer shortens axially
    assert est.layer_eigenstrain(0, 450, "c") == 0.0 and est.layer_eigenstrain(0, 450, "x") < 0
    # two layers, one of them strained: the bimetal strip, kappa = e / d
    assert est.multilayer_curvature(-1e-3, 2, 50.0) == pytest.approx(-1e-3 / 50.0, rel=1e-14)
    # n layers: 6 e / (n (n + 1) d)
    assert est.multilayer_curvature(-1e-3, 5, 50.0) == pytest.approx(-6e-3 / (30 * 50.0))
    # the arc of a cut ring: alpha = pi - kappa L / 2
    assert est.opening_change(-0.01, 1000.0) == pytest.approx(math.degrees(0.005))
    with pytest.raises(ValueError, match="geometry = 'tube'"):
        est.curvature_change("tube", 5, 5)
    with pytest.raises(ValueError, match="direction = 'r'"):
        est.layer_eigenstrain(5, 5, "r")


# --------------------------------------------------------------------------------------------
# the scenes on small samples
# --------------------------------------------------------------------------------------------
#: a full ring of inner radius 0.5 mm (733 cells, 5 layers), an axial strip of 2 x 0.25 mm
#: (387 cells); both increases 20 % for a clear signal (the paper's +5 % is 4 x weaker)
SMALL_RING = dict(inner_radius=500.0, length=200.0)
INCREASE = dict(outer_increase_c=20.0, outer_increase_x=20.0)
NONE = dict(outer_increase_c=0.0, outer_increase_x=0.0)


@pytest.fixture(scope="module")
def tmp(tmp_path_factory):
    return tmp_path_factory.mktemp("opening")


def _run(tmp, geometry, name, **kw):
    return opening.run(geometry, progress=False, out=str(tmp / name), datadir=str(tmp / "data"),
                       **kw)


@pytest.fixture(scope="module")
def ring(tmp):
    return _run(tmp, "ring", "ring", **SMALL_RING, **INCREASE, trace=20)


@pytest.fixture(scope="module")
def strip(tmp):
    return _run(tmp, "strip", "strip", **INCREASE)


def test_ring_opens_as_estimated(ring):
    """The cut ring opens (curvature towards the lumen down, opening angle up), by the
    multilayer estimate's amount to a factor 2 (measured: 1.25 x the curvature change,
    1.4 x the opening)."""
    assert ring.status == "finished" and ring.n_layers == 5
    dk, da = ring.estimated()
    assert ring.curvature_change < 0 and ring.opening > 0
    assert 0.5 < ring.curvature_change / dk < 2.0
    assert 0.5 < ring.opening / da < 2.0
    # the measured opening is the arc's: alpha = pi - Phi / 2 of the mid-surface, to 20 %
    arc = opening.estimate.opening_change(ring.curvature_change, ring.reference.arc_length)
    assert ring.opening == pytest.approx(arc, rel=0.2)


def test_strip_bends_towards_its_outer_face(strip):
    """The outer layer (largest z) wants to be shorter, the layers under it hold it: like a
    bimetal strip the wall curls towards the shorter layer. Its ends rise towards +z above
    its middle (outer face concave, centre of curvature on the outer side: negative
    curvature), by the estimate's amount to a factor 2 (measured: 1.1 x)."""
    assert strip.reference.curvature == pytest.approx(0.0, abs=1e-6)
    assert strip.curvature_change < 0
    dk, _ = strip.estimated()
    assert 0.5 < strip.curvature_change / dk < 2.0
    frame = opening.result.load_frame(f"{strip.out}_final.dump")
    mid = frame["i_layer"] == 2
    x, z = frame["x"][mid], frame["z"][mid]
    ends = np.abs(x) > 0.8 * np.abs(x).max()
    centre = np.abs(x) < 0.1 * np.abs(x).max()
    assert z[ends].mean() > z[centre].mean()


@pytest.mark.parametrize("geometry", ["ring", "strip"])
def test_homogeneous_wall_does_not_open(tmp, geometry):
    kw = SMALL_RING if geometry == "ring" else {}
    res = _run(tmp, geometry, f"{geometry}_0", **kw, **NONE)
    assert abs(res.curvature_change) < 1e-6
    if geometry == "ring":
        assert abs(res.opening) < 1e-4
    else:
        assert abs(res.final.curvature) < 1e-6


def test_energy_decreases_monotonically_under_minimize(ring):
    """The relaxation with the stronger outer layer (cg, one try): the energy every 20
    iterations never rises (round-off of 1e-13 relative allowed)."""
    trace = opening.energy_trace(ring.out)
    pe = trace["PotEng"]
    assert len(pe) > 10
    assert ring.iterations[1] > 0
    rise = np.diff(pe)
    assert np.all(rise <= 1e-13 * np.abs(pe[:-1])), rise.max()
    assert pe[-1] < pe[0]


#: a short strip (600 x 250 um, 112 cells) for the dynamics: the bending mode relaxes in
#: thousands of steps (brownian: 7.8e3, viscous: 3.7e4), seconds
SHORT_STRIP = dict(length=600.0, ftol=0.2, **INCREASE)


@pytest.fixture(scope="module")
def short_strip_min(tmp):
    return _run(tmp, "strip", "short_min", **SHORT_STRIP)


@pytest.mark.parametrize("integrator", ["brownian", "viscous"])
def test_energy_decreases_monotonically_under_dynamics(tmp, short_strip_min, integrator):
    """Both stages by over-damped dynamics (protocols/dynamics, its automatic time step): the
    energy of the bending stage, every 100 steps, never rises, and the strip ends where
    minimize puts it (curvature to 3 %: both stop at fmax <= 0.2 nN, on a soft mode;
    measured 1.4 %)."""
    res = _run(tmp, "strip", f"short_{integrator}", relax_by="dynamics",
               integrator=integrator, trace=100, **SHORT_STRIP)
    assert res.relax_by == "dynamics" and np.all(res.dt > 0)
    pe = opening.energy_trace(res.out)["PotEng"]
    assert len(pe) > 20
    assert np.all(np.diff(pe) <= 1e-13 * np.abs(pe[:-1]))
    assert pe[-1] < pe[0]
    assert res.curvature_change < 0
    assert res.curvature_change == pytest.approx(short_strip_min.curvature_change, rel=0.03)


def test_pictures_and_command_line(tmp, strip, capsys):
    """python -m tunica.scenes.opening prints the run and draws it (Fig. 9 style)."""
    from tunica.scenes.opening.__main__ import main

    png = tmp / "strip.png"
    assert main([str(strip.out), "--figure", str(png)]) == 0
    assert png.stat().st_size > 10_000
    text = capsys.readouterr().out
    assert "strip" in text and "curvature" in text and "relaxed by minimize" in text
    assert main([str(tmp / "missing")]) == 2


def test_picture_of_the_stress_change(tmp, strip):
    from tunica.scenes.opening.plot import state_figure

    png = state_figure(strip, tmp / "change.png", colour="change")
    assert png.stat().st_size > 10_000
    with pytest.raises(ValueError, match="colour = 'force'"):
        state_figure(strip, tmp / "bad.png", colour="force")
