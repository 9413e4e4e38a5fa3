# PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
# Copyright (2026) the PKG-EXADEM developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
"""The C++ shape library (exadem/shape in LAMMPS) against the Python one
(python/exadem/shapes.py), written independently: volumes and principal moments of
the rounded bodies of the real .shp files and of generated shapes."""
import sys

import numpy as np
import pytest

from conftest import REPO, commands, new_lammps

sys.path.insert(0, str(REPO / "python"))
from exadem import shapes as S  # noqa: E402

SHAPES = REPO / "examples" / "shapes"
CASES = [
    (f"file {SHAPES}/octahedron.shp recompute", lambda: S.read_shp(SHAPES / "octahedron.shp")[0]),
    (f"file {SHAPES}/mixed_shapes.shp name PolyType1 recompute",
     lambda: S.read_shp(SHAPES / "mixed_shapes.shp")[2]),
    (f"file {SHAPES}/mixed_shapes.shp name PolyType2 recompute",
     lambda: S.read_shp(SHAPES / "mixed_shapes.shp")[3]),
    ("cube 0.7 radius 0.1", lambda: S.cube(0.7, 0.1)),
    ("tetrahedron 1.1 radius 0.2", lambda: S.tetrahedron(1.1, 0.2)),
    ("dodecahedron 0.5 radius 0.05", lambda: S.dodecahedron(0.5, 0.05)),
    ("icosahedron 0.8 radius 0.3", lambda: S.icosahedron(0.8, 0.3)),
    ("box 0.4 0.9 1.6 radius 0.05", lambda: S.box(0.4, 0.9, 1.6, 0.05)),
    ("sphere radius 0.35", lambda: S.sphere(0.35)),
]


def cpp_mass_properties(spec):
    """Volume (the mass at density 1) and principal moments per mass (from the
    angular velocity under a unit angular momentum, body frame = space frame)."""
    lmp = new_lammps()
    commands(lmp, f"""
units lj
atom_style polyhedron
region box block -5 5 -5 5 -5 5
create_box 1 box
create_atoms 1 single 0 0 0
exadem/shape 1 {spec} density 1.0
set atom 1 angmom 1 1 1
fix 1 all nve/polyhedron
run 0
""")
    m = lmp.numpy.extract_atom("rmass")[0]
    w = lmp.numpy.extract_atom("omega")[0].copy()
    lmp.close()
    return m, np.sort(1.0 / (m * w))


@pytest.mark.parametrize("spec, make", CASES, ids=[c[0].split("/")[-1] for c in CASES])
def test_cpp_and_python_mass_properties_agree(spec, make):
    volume, moments = cpp_mass_properties(spec)
    p = S.mass_properties(make(), method="exact" if "sphere" not in spec else "auto")
    assert abs(volume / p.volume - 1) < 1e-12
    assert np.abs(moments / p.principal_moments - 1).max() < 1e-10
