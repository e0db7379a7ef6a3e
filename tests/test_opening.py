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
