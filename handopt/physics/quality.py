"""Analytic grasp quality from contacts and friction cones.

:func:`epsilon` is the Ferrari-Canny quality (C. Ferrari & J. Canny, "Planning optimal grasps",
IEEE ICRA 1992, pp. 2290-2295), the L1 variant also called Q1 (the grasp's contact forces sum to at
most one unit of normal force): the radius of the largest ball about the origin of wrench space
inside the convex hull of the primitive contact wrenches.  Each contact's Coulomb friction cone is
linearised by ``EDGES`` edges ``f = n + mu (cos a t1 + sin a t2)`` (unit normal force); a wrench
is ``(f, (p - c) x f / rho)`` with ``c`` the object's centre and ``rho`` its largest half dimension
(the torque scale that makes forces and torques commensurable).  Positive means force closure: the
contacts can resist any wrench, and epsilon is the smallest over directions of the largest wrench
resisted per unit of total normal force; 0: the hull does not contain the origin (no force
closure) or is degenerate (fewer than seven wrenches in general position).
"""
from __future__ import annotations

import math

import numpy as np
from scipy.spatial import ConvexHull, QhullError

EDGES = 8          # friction-cone edges of the linearised cone


def _tangents(n):
    a = np.array([1.0, 0.0, 0.0]) if abs(n[0]) < 0.9 else np.array([0.0, 1.0, 0.0])
    t1 = np.cross(n, a)
    t1 /= np.linalg.norm(t1)
    return t1, np.cross(n, t1)


def primitive_wrenches(points, normals, centre, mu: float, rho: float, edges: int = EDGES) -> np.ndarray:
    """The (contacts x edges, 6) primitive wrenches: ``normals`` are the directions of the normal
    forces the hand applies to the object (into the object)."""
    P = np.atleast_2d(np.asarray(points, float))
    N = np.atleast_2d(np.asarray(normals, float))
    c = np.asarray(centre, float)
    if len(P) == 0:
        return np.zeros((0, 6))
    N = N / np.linalg.norm(N, axis=1, keepdims=True)
    T = np.array([_tangents(n) for n in N])                      # (contacts, 2, 3)
    a = np.array([2 * math.pi * k / edges for k in range(edges)])
    cs, sn = np.array([math.cos(v) for v in a]), np.array([math.sin(v) for v in a])
    # f[i, k] = n_i + mu (cos a_k t1_i + sin a_k t2_i), contact-major as the wrenches are listed
    F = N[:, None, :] + mu * (cs[None, :, None] * T[:, None, 0, :] + sn[None, :, None] * T[:, None, 1, :])
    tau = np.cross(np.broadcast_to((P - c)[:, None, :], F.shape), F) / rho
    return np.concatenate([F, tau], axis=2).reshape(-1, 6)


def epsilon(points, normals, centre, mu: float, rho: float, edges: int = EDGES) -> float:
    """Ferrari-Canny epsilon (L1, Q1) of point contacts with friction (module docstring); 0 when
    there is no force closure."""
    if len(points) == 0:
        return 0.0
    W = primitive_wrenches(points, normals, centre, mu, rho, edges)
    if len(W) < 7 or np.linalg.matrix_rank(W - W.mean(0), tol=1e-9) < 6:
        return 0.0
    try:
        hull = ConvexHull(W)
    except QhullError:
        return 0.0
    offs = hull.equations[:, -1]          # n . x + off <= 0 inside; |n| = 1
    if np.any(offs >= 0):
        return 0.0
    return float(np.min(-offs))
