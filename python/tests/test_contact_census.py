# PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
# Copyright (2026) the PKG-EXADEM developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
"""exadem.contact_census on pairs of octahedra whose contacts are known by construction."""
import pathlib
import sys

import numpy as np
import pytest

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[1]))

from exadem.contact_census import Core, pair_census  # noqa: E402
from exadem.shapes import read_shp  # noqa: E402

SHAPE = read_shp(pathlib.Path(__file__).resolve().parents[2] / "examples" / "shapes" / "octahedron.shp")[0]
IDENTITY = [1.0, 0.0, 0.0, 0.0]
REACH = 2 * SHAPE.radius
TIP = 0.32679491924311227    # the octahedron's vertex on z


def census_of(x2, q2=IDENTITY):
    minima, closest, exadem, spurious = pair_census(Core(SHAPE, [0, 0, 0], IDENTITY), Core(SHAPE, x2, q2), REACH)
    return minima, closest, exadem, spurious


def test_tip_on_tip_is_one_vertex_contact_by_every_rule():
    for rule in census_of([0, 0, 2 * TIP + 0.15])[:3]:
        assert rule == [1, 0, 0, 0]
    assert census_of([0, 0, 2 * TIP + 0.25])[2] == [0, 0, 0, 0]    # apart


def face_to_face(tilt):
    """The second octahedron face to face with the first across face 0 (its opposite
    face, a triangle turned half a turn: they overlap in a hexagon), tilted about an
    axis in the face's plane, its center 0.17 beyond touching cores."""
    core = Core(SHAPE, [0, 0, 0], IDENTITY)
    n = core.normal[0]
    h = core.v[core.faces[0][0]] @ n
    axis = np.cross(n, [0.0, 1.0, 0.0])
    axis /= np.linalg.norm(axis)
    q = [np.cos(tilt / 2), *(np.sin(tilt / 2) * axis)]
    return census_of((2 * h + 0.17) * n, q)


def test_faces_flat_on_each_other_touch_at_the_six_corners_of_their_overlap():
    """Parallel faces: the distance is least over the whole hexagon, its six corners
    being edge crossings (each triangle's vertices lie outside the other): six contacts
    by every rule, all of them minima."""
    minima, closest, exadem, spurious = face_to_face(0.0)
    assert minima == closest == exadem == [0, 0, 0, 6]
    assert spurious == [0, 0, 0, 0]


@pytest.mark.parametrize("tilt", [0.02, -0.05])
def test_tilted_faces_touch_at_one_place_that_exadem_counts_six_times(tilt):
    """Tilted, the faces come closest at one crossing: one minimum, one contact by the
    package's rule; ExaDEM's keeps the six crossings within the radii."""
    minima, closest, exadem, spurious = face_to_face(tilt)
    assert minima == closest == [0, 0, 0, 1]
    assert exadem == [0, 0, 0, 6] and spurious == [0, 0, 0, 5]
