"""Measurements of the residual-stress scenes (paper section 4.3): the opening angle of a cut
ring and the curvature of a wall's mid-surface, from cell positions (lengths in um, angles in
rad unless a name says deg).

Opening angle (Chuong & Fung 1986, J. Biomech. Eng. 108:189; Liu & Fung 1988, J. Biomech.
Eng. 110:82): the angle between the two lines drawn from the midpoint M of the inner wall to
the tips A, B of the inner wall of the cut ring. A closed ring has 0, a segment opened to a
straight strip 180 deg, one turned inside out more than 180 deg. For a circular arc whose
central angle is Phi the inscribed-angle theorem gives alpha = pi - Phi / 2 (the "sector"
form), which :func:`opening_angle` reproduces on points of a circle (tests).

Curvature: a circle fitted to the mid-surface points in the plane of bending (the algebraic
fit of Pratt 1987, Comput. Graph. 21:145, which also fits a straight line), signed positive when
the centre of curvature lies on the inner (luminal) side of the wall, as for an intact ring;
the paper's "negative curvature" is a wall bent the other way (its outer face concave).
"""

from __future__ import annotations

import math

import numpy as np


def fit_circle(points: np.ndarray) -> tuple[float, np.ndarray, np.ndarray]:
    """Algebraic circle fit (Pratt) of 2-D points, straight lines included.

    Finds A (x^2 + y^2) + B x + C y + D = 0 minimising the algebraic distances under
    B^2 + C^2 - 4 A D = 1, so that curvature 1/r = 2 |A| is finite and continuous through a
    straight line (A = 0).

    Parameters
    ----------
    points : (N, 2) float array
        Points [um], N >= 3, not all on one point.

    Returns
    -------
    kappa : float
        2 A [1/um] (sign as the coefficients came out; see :func:`signed_curvature`).
    coef : (4,) float array
        A, B, C, D (normalised as above).
    grad_at : (N, 2) float array
        The gradient 2 A p + (B, C) of the fitted function at each point (the unit normal of
        the fitted circle there, pointing away from its centre when A > 0).
    """
    p = np.asarray(points, dtype=float).reshape(-1, 2)
    if len(p) < 3:
        raise ValueError(f"a circle fit needs at least 3 points, got {len(p)}")
    shift = p.mean(axis=0)
    scale = np.sqrt(((p - shift) ** 2).sum(axis=1).mean())
    if not scale > 0:
        raise ValueError("a circle fit needs points that are not all the same")
    q = (p - shift) / scale
    z = (q ** 2).sum(axis=1)
    design = np.column_stack([z, q[:, 0], q[:, 1], np.ones(len(q))])
    moments = design.T @ design / len(q)
    constraint = np.array([[0, 0, 0, -2], [0, 1, 0, 0], [0, 0, 1, 0], [-2, 0, 0, 0]], float)
    # generalized eigenproblem M a = eta N a: the smallest non-negative eta
    vals, vecs = np.linalg.eig(np.linalg.solve(constraint, moments))
    vals, vecs = vals.real, vecs.real
    norms = np.einsum("ij,ik,kj->j", vecs, constraint, vecs)
    ok = norms > 0
    k = np.flatnonzero(ok)[np.argmin(np.abs(vals[ok]))]
    a = vecs[:, k] / math.sqrt(norms[k])
    # back to the original coordinates: q = (p - s) / scale
    A, B, C, D = a
    A2 = A / scale ** 2
    B2, C2 = B / scale - 2 * A2 * shift[0], C / scale - 2 * A2 * shift[1]
    D2 = A2 * (shift ** 2).sum() - (B * shift[0] + C * shift[1]) / scale + D
    coef = np.array([A2, B2, C2, D2])
    norm = math.sqrt(B2 ** 2 + C2 ** 2 - 4 * A2 * D2)
    coef /= norm
    grad = 2 * coef[0] * p + coef[1:3]
    return 2 * coef[0], coef, grad


def signed_curvature(points: np.ndarray, inward: np.ndarray) -> float:
    """Curvature of the circle fitted to `points` [1/um], positive when its centre lies on the
    side `inward` points to (at the points' middle).

    Parameters
    ----------
    points : (N, 2) float array
        Mid-surface points in the plane of bending [um].
    inward : (2,) float array
        A direction from the wall towards its inner (luminal) side.
    """
    kappa, _, grad = fit_circle(points)
    middle = np.argmin(((points - points.mean(axis=0)) ** 2).sum(axis=1))
    side = float(np.dot(grad[middle], inward))
    # the centre is at p - grad / (2 A): on the inward side when -grad . inward / A > 0
    return -kappa * (1.0 if side > 0 else -1.0) if kappa != 0 else 0.0


def opening_angle(tip_a: np.ndarray, midpoint: np.ndarray, tip_b: np.ndarray,
                  tangent: np.ndarray, inward: np.ndarray) -> float:
    """Opening angle [rad] of Chuong & Fung: the angle A M B between the lines from the
    midpoint M of the inner wall to its tips A and B, continued past pi for a wall turned
    inside out.

    Parameters
    ----------
    tip_a, midpoint, tip_b : (2,) float arrays
        The inner wall's tips and midpoint in the ring's plane [um]; A is the tip the
        `tangent` points away from.
    tangent : (2,) float array
        The inner wall's direction at M, from A's side towards B's.
    inward : (2,) float array
        The direction at M towards the inner (luminal) side of the wall.

    Returns
    -------
    float
        pi - phi_A - phi_B, phi the angle of MA (from -tangent) and MB (from +tangent) towards
        the inner side: 0 for a closed ring, pi for a flat strip.
    """
    t = np.asarray(tangent, float) / np.linalg.norm(tangent)
    n = np.asarray(inward, float)
    n = n - np.dot(n, t) * t
    n /= np.linalg.norm(n)
    ma = np.asarray(tip_a, float) - midpoint
    mb = np.asarray(tip_b, float) - midpoint
    phi_a = math.atan2(np.dot(ma, n), -np.dot(ma, t))
    phi_b = math.atan2(np.dot(mb, n), np.dot(mb, t))
    return math.pi - phi_a - phi_b
