# PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
# Copyright (2026) the PKG-EXADEM developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
"""exadem.stl: the generated equipment closes as it should (areas against closed forms,
every edge shared by two triangles where the surface is closed), and files read back."""
import math

import numpy as np
import pytest

from exadem import stl


def areas(tris):
    return 0.5 * np.linalg.norm(np.cross(tris[:, 1] - tris[:, 0], tris[:, 2] - tris[:, 0]), axis=1)


def edge_counts(tris):
    counts = {}
    for t in tris:
        keys = [tuple(np.round(c, 12)) for c in t]
        for k in range(3):
            e = tuple(sorted((keys[k], keys[(k + 1) % 3])))
            counts[e] = counts.get(e, 0) + 1
    return counts


def test_drum_with_caps_is_closed_and_has_the_polygon_areas():
    n, r, length = 60, 2.0, 3.0
    tris = stl.drum(r, length, facets=n, axis="y")
    side = 2 * r * math.sin(math.pi / n)
    polygon = 0.5 * n * r * r * math.sin(2 * math.pi / n)
    assert areas(tris).sum() == pytest.approx(n * side * length + 2 * polygon, rel=1e-12)
    assert set(edge_counts(tris).values()) == {2}    # closed
    ys = tris[:, :, 1]
    assert ys.min() == pytest.approx(-1.5) and ys.max() == pytest.approx(1.5)


def test_hopper_and_funnel_are_open_cones_of_the_given_sizes():
    tris = stl.hopper(2.0, 0.5, 3.0, facets=72)
    slant = math.hypot(3.0, 1.5)
    # the frustum of the inscribed polygons: n trapezia
    n = 72
    s2, s1 = 2 * 2.0 * math.sin(math.pi / n), 2 * 0.5 * math.sin(math.pi / n)
    height = math.hypot(3.0, (2.0 - 0.5) * math.cos(math.pi / n))
    assert areas(tris).sum() == pytest.approx(n * 0.5 * (s1 + s2) * height, rel=1e-12)
    assert slant > 0
    counts = edge_counts(tris)
    assert sorted(set(counts.values())) == [1, 2] and list(counts.values()).count(1) == 2 * n
    f = stl.funnel(2.0, 0.5, 3.0, 1.0, facets=36)
    assert f[:, :, 2].min() == pytest.approx(0.0) and f[:, :, 2].max() == pytest.approx(4.0)


def test_silo_bottom_is_an_annulus_below_the_mantle():
    n, r, h, ro = 48, 0.03, 0.06, 0.01
    tris = stl.silo(r, h, ro, facets=n)
    z = tris[:, :, 2]
    bottom = tris[np.all(z == 0.0, axis=1)]
    polygon = lambda rad: 0.5 * n * rad * rad * math.sin(2 * math.pi / n)
    assert areas(bottom).sum() == pytest.approx(polygon(r) - polygon(ro), rel=1e-12)
    side = 2 * r * math.sin(math.pi / n)
    assert areas(tris).sum() - areas(bottom).sum() == pytest.approx(n * side * h, rel=1e-12)
    counts = edge_counts(tris)
    assert list(counts.values()).count(1) == 2 * n    # the outlet's rim and the mantle's top


@pytest.mark.parametrize("binary", [False, True])
def test_files_read_back(tmp_path, binary):
    tris = stl.plane((2.0, 1.0), (3, 2), origin=(0.5, -0.25, 0.125), jitter=0.2)
    path = tmp_path / "p.stl"
    stl.write(path, tris, binary=binary)
    back = stl.read(path)
    assert back.shape == tris.shape
    assert np.allclose(back, tris, rtol=0, atol=1e-6 if binary else 0)
    assert areas(back).sum() == pytest.approx(2.0, rel=1e-6)
