# PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
# Copyright (2026) the PKG-EXADEM developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
"""Independent geometry for the scene tests: rotations and the distance between
convex hulls (numpy only, no code of the package).

hull_distance_bounds() runs Gilbert's algorithm (the distance sub-problem of GJK, as
a Frank-Wolfe iteration with exact line search) on the Minkowski difference of two
vertex sets: each iterate z of conv(A - B) bounds the distance from above by |z|, and
the support of conv(A - B) along z bounds it from below (a separating plane).
"""
import math

import numpy as np


def quat_to_matrix(q):
    """Rotation matrix of a unit quaternion (w, x, y, z), body to space."""
    w, x, y, z = q
    return np.array([
        [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
        [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
        [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]])


def hull_distance_bounds(a, b, iterations=4000, rtol=1e-9, threshold=None):
    """(lower, upper) bounds on the distance between conv(a) and conv(b), arrays of
    points (n, 3). lower <= 0 when the hulls may intersect. With a threshold, stops as
    soon as the bounds put the distance on one side of it."""
    diff = (a[:, None, :] - b[None, :, :]).reshape(-1, 3)
    z = diff[np.argmin(np.einsum("ij,ij->i", diff, diff))].copy()
    lower = -math.inf
    for _ in range(iterations):
        zz = float(z @ z)
        if zz == 0.0:
            return -math.inf, 0.0
        w = diff[np.argmin(diff @ z)]
        lower = max(lower, float(w @ z) / math.sqrt(zz))
        upper = math.sqrt(zz)
        if upper - lower <= rtol * (1.0 + upper):
            break
        if threshold is not None and (lower > threshold or upper < threshold):
            break
        d = z - w
        dd = float(d @ d)
        if dd == 0.0:
            break
        t = min(1.0, max(0.0, float(z @ d) / dd))
        z = z - t * d
    return lower, math.sqrt(float(z @ z))


def regular_cube(a):
    """Vertices of a cube of edge a about the origin."""
    h = 0.5 * a
    return np.array([[sx * h, sy * h, sz * h] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)])


def regular_octahedron(a):
    """Vertices of a regular octahedron of edge a about the origin."""
    h = a / math.sqrt(2.0)
    return np.array([[h, 0, 0], [-h, 0, 0], [0, h, 0], [0, -h, 0], [0, 0, h], [0, 0, -h]])


def rounded_cube_volume(a, r):
    """Steiner's formula: core a^3, face slabs 6 a^2 r, edge quarter cylinders
    12 a (pi r^2 / 4), corner eighth balls 8 (pi r^3 / 6)."""
    return a**3 + 6 * a * a * r + 3 * math.pi * a * r * r + 4 / 3 * math.pi * r**3


def rounded_octahedron_volume(a, r):
    """Steiner's formula for the regular octahedron of edge a: volume sqrt(2)/3 a^3,
    area 2 sqrt(3) a^2, edges 12 a at the dihedral angle acos(-1/3) (the exterior
    angle pi - that), and a full ball at the vertices."""
    exterior = math.pi - math.acos(-1.0 / 3.0)
    return (math.sqrt(2) / 3 * a**3 + 2 * math.sqrt(3) * a * a * r
            + 12 * a * exterior / 2 * r * r + 4 / 3 * math.pi * r**3)


def ks_statistic(samples, cdf):
    """Kolmogorov-Smirnov distance between the samples and a continuous cdf."""
    x = np.sort(np.asarray(samples, dtype=float))
    n = len(x)
    f = np.array([cdf(v) for v in x])
    return float(max(np.max(np.arange(1, n + 1) / n - f), np.max(f - np.arange(n) / n)))


def ks_critical(n, alpha=1e-3):
    """The one-sample KS distance beyond which the fit is refused at level alpha
    (asymptotic: sqrt(-ln(alpha / 2) / 2) / sqrt(n))."""
    return math.sqrt(-0.5 * math.log(alpha / 2.0)) / math.sqrt(n)
