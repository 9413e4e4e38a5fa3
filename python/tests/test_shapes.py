# PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
# Copyright (2026) the PKG-EXADEM developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
"""Tests of exadem.shapes: the .shp format, the generators and the mass properties of rounded
bodies, checked against closed forms and integrations that the module does not perform.

    cd python && /usr/bin/python3 -m pytest -q -p no:cacheprovider tests

The reference shape files are ExaDEM's, as the repository carries them in examples/shapes.
"""
import math
import os
import pathlib
import subprocess
import sys

import numpy as np
import pytest

HERE = pathlib.Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parent))

from exadem import shapes as S  # noqa: E402

SHAPES_DIR = HERE.parents[1] / "examples" / "shapes"
FILES = ("octahedron.shp", "alpha3.shp", "mixed_shapes.shp")
PHI = (1 + math.sqrt(5)) / 2


def shape_file(name):
    path = SHAPES_DIR / name
    assert path.exists(), f"reference shape file {path} not found"
    return path


def gauss(f, a, b, n=48):
    """Gauss-Legendre quadrature of f on [a, b]."""
    x, w = np.polynomial.legendre.leggauss(n)
    x = 0.5 * (b - a) * x + 0.5 * (a + b)
    return 0.5 * (b - a) * float(np.sum(w * f(x)))


def rel(a, b):
    return abs(a - b) / abs(b)


# ------------------------------------------------------------------------------------------
# the .shp format
# ------------------------------------------------------------------------------------------

def test_reference_files_read():
    octa = S.read_shp(shape_file("octahedron.shp"))
    assert len(octa) == 1
    o = octa[0]
    assert (o.name, o.r, o.nv, o.ne, o.nf) == ("Octahedron", 0.1, 6, 12, 8)
    assert o.precomp_done is True and o.volume == 0.16666666666666666
    assert o.faces[0] == [0, 1, 2]                      # trailing blanks on face lines
    np.testing.assert_array_equal(o.orientation, [1, 0, 0, 0])

    alpha = S.read_shp(shape_file("alpha3.shp"))        # leading blank line, nf 0
    assert len(alpha) == 1
    a = alpha[0]
    assert (a.name, a.nv, a.ne, a.nf) == ("alpha3", 6, 3, 0)
    assert a.radius == 0.237770037899799
    assert a.position is None and a.mc_nstep is None   # absent fields stay absent

    mixed = S.read_shp(shape_file("mixed_shapes.shp"))
    assert [s.name for s in mixed] == ["Octahedron", "Hexahedron", "PolyType1", "PolyType2"]
    assert [(s.nv, s.ne, s.nf) for s in mixed] == [(6, 12, 8), (6, 3, 0), (8, 15, 9),
                                                   (20, 30, 12)]
    p1 = mixed[2]
    assert p1.radius == 0.01 and p1.mc_nstep == 10000 and p1.obb_tree_level == 0
    assert [len(f) for f in p1.faces] == [3, 3, 3, 3, 3, 3, 4, 4, 4]
    assert p1.orientation[0] == 9.9507095813262136e-01
    assert p1.position[2] == -1.9053683887545149e-04
    assert all(len(f) == 5 for f in mixed[3].faces)


@pytest.mark.parametrize("name", FILES)
def test_round_trip_keeps_every_value(name, tmp_path):
    first = S.read_shp(shape_file(name))
    out = tmp_path / "copy.shp"
    S.write_shp(first, out)
    second = S.read_shp(out)
    assert len(second) == len(first)
    for a, b in zip(first, second):
        assert a.equals(b), a.name
        assert a.key_order == b.key_order              # every field written back, same order
    S.write_shp(second, tmp_path / "copy2.shp")
    assert (tmp_path / "copy2.shp").read_text() == out.read_text()


def test_round_trip_exact_floats_and_generated_shapes(tmp_path):
    s = S.cube(0.1 + 0.2, radius=1e-300)
    s.vertices[0] = [1 / 3, -2.0 ** -1074, 123456789.123456789]
    s.volume = math.pi * 1e-17
    s.inertia_per_mass = [0.1, 1e22, 2.5e-8]
    s.mc_nstep = 12
    back = S.read_shp(S.format_shp([s, S.sphere(0.7), S.spherocylinder(1.0, 0.2)]))
    assert back[0].equals(s) and back[0].radius == 1e-300
    assert back[1].equals(S.sphere(0.7)) and back[1].nv == 1 and back[1].nf == 0
    full = S.with_mass_properties(S.icosahedron(0.5, 0.05))
    path = tmp_path / "ico.shp"
    S.write_shp(full, path)
    again = S.read_shp(path)[0]
    assert again.equals(full) and again.precomp_done
    assert again.volume == full.volume


GOOD = """<
name t
radius 0.1
nv 4
0 0 0
1 0 0
0 1 0
0 0 1
ne 6
0 1
0 2
0 3
1 2
1 3
2 3
nf 4
3 0 2 1
3 0 1 3
3 0 3 2
3 1 2 3
>
"""


def test_good_text_reads_and_keys_in_any_order():
    (s,) = S.read_shp(GOOD)
    assert (s.nv, s.ne, s.nf) == (4, 6, 4)
    lines = GOOD.splitlines()
    shuffled = "\n".join(["", "<  "] + lines[15:20] + lines[8:15] + ["radius 0.1  ", "",
                         "name t"] + lines[3:8] + [">", ""])
    (t,) = S.read_shp(shuffled)
    assert t.equals(s)


def _bad(old, new):
    assert old in GOOD
    return GOOD.replace(old, new, 1)


# (text, line named in the message, field named in the message)
MALFORMED = [
    ("missing nv", "<\nname x\nradius 0.1\n>\n", 1, "nv"),
    ("nv count too large", _bad("nv 4", "nv 5"), 4, "nv"),
    ("nv count too small", _bad("nv 4", "nv 3"), 8, "nv"),
    ("ne count too large", _bad("ne 6", "ne 7"), 9, "ne"),
    ("nf count too large", _bad("nf 4", "nf 5"), 16, "nf"),
    ("file ends inside nf", GOOD.replace("3 1 2 3\n>\n", ""), 16, "nf"),
    ("edge index out of range", _bad("1 3\n", "1 4\n"), 14, "ne"),
    ("face index out of range", _bad("3 1 2 3", "3 1 2 9"), 20, "nf"),
    ("face with two vertices", _bad("3 1 2 3", "2 1 2"), 20, "nf"),
    ("face count and indices disagree", _bad("3 1 2 3", "3 1 2"), 20, "nf"),
    ("repeated vertex in a face", _bad("3 1 2 3", "3 1 2 2"), 20, "nf"),
    ("negative radius", _bad("radius 0.1", "radius -0.1"), 3, "radius"),
    ("unknown key", _bad("radius 0.1", "radius 0.1\ncolour red"), 4, "colour"),
    ("non-numeric coordinate", _bad("1 0 0", "1 zero 0"), 6, "nv"),
    ("non-numeric radius", _bad("radius 0.1", "radius abc"), 3, "radius"),
    ("non-finite radius", _bad("radius 0.1", "radius nan"), 3, "radius"),
    ("non-numeric count", _bad("nv 4", "nv four"), 4, "nv"),
    ("coordinate line too short", _bad("0 0 1\n", "0 0\n"), 8, "nv"),
    ("repeated key", _bad("radius 0.1", "radius 0.1\nradius 0.2"), 4, "radius"),
    ("I/m with two values", _bad(">", "I/m 0.1 0.2\n>"), 21, "I/m"),
    ("bad preCompDone", _bad(">", "preCompDone maybe\n>"), 21, "preCompDone"),
    ("negative volume", _bad(">", "volume -1\n>"), 21, "volume"),
    ("duplicate edge", _bad("1 3\n", "3 1\n").replace("2 3\nnf", "1 3\nnf"), 15, "ne"),
]


@pytest.mark.parametrize("text,line,fieldname", [m[1:] for m in MALFORMED],
                         ids=[m[0] for m in MALFORMED])
def test_malformed_inputs_name_line_and_field(text, line, fieldname):
    with pytest.raises(ValueError) as info:
        S.read_shp(text)
    msg = str(info.value)
    assert f"<text>:{line}:" in msg, msg
    assert f"field '{fieldname}'" in msg, msg
    assert info.value.line == line and info.value.field == fieldname


def test_structural_errors():
    with pytest.raises(ValueError, match="not closed by '>'"):
        S.read_shp(GOOD.replace(">\n", ""))
    with pytest.raises(ValueError, match=r"<text>:1: .*expected '<'"):
        S.read_shp("name x\n" + GOOD)
    with pytest.raises(ValueError, match=r"<text>:21: '<' inside"):
        S.read_shp(GOOD.replace(">\n", "") + GOOD)


def test_error_names_the_file(tmp_path):
    path = tmp_path / "bad.shp"
    path.write_text(_bad("radius 0.1", "radius -1"))
    with pytest.raises(ValueError, match=rf"{path}:3: field 'radius'"):
        S.read_shp(path)


# ------------------------------------------------------------------------------------------
# generators
# ------------------------------------------------------------------------------------------

SOLIDS = [  # generator, vertices, edges, faces, vertices per face
    (S.tetrahedron, 4, 6, 4, 3), (S.cube, 8, 12, 6, 4), (S.octahedron, 6, 12, 8, 3),
    (S.dodecahedron, 20, 30, 12, 5), (S.icosahedron, 12, 30, 20, 3)]


@pytest.mark.parametrize("gen,nv,ne,nf,k", SOLIDS, ids=[g[0].__name__ for g in SOLIDS])
def test_generators(gen, nv, ne, nf, k):
    a = 0.7
    s = gen(a, radius=0.05)
    assert (s.nv, s.ne, s.nf, s.r) == (nv, ne, nf, 0.05)
    assert all(len(f) == k for f in s.faces)
    np.testing.assert_allclose(s.vertices.mean(0), 0, atol=1e-15)
    # every edge listed once, has length a, and the edges are those of the faces
    keys = {(min(i, j), max(i, j)) for i, j in s.edges}
    assert len(keys) == ne
    assert keys == {(min(f[i], f[(i + 1) % len(f)]), max(f[i], f[(i + 1) % len(f)]))
                    for f in s.faces for i in range(len(f))}
    L = np.linalg.norm(s.vertices[s.edges[:, 0]] - s.vertices[s.edges[:, 1]], axis=1)
    np.testing.assert_allclose(L, a, rtol=1e-14)
    # counter-clockwise seen from outside: the right-hand normal points away from the centre
    for f in s.faces:
        P = s.vertices[f]
        n = np.cross(P[1] - P[0], P[2] - P[0])
        assert n @ P.mean(0) > 0
    assert nv - ne + nf == 2


def test_box_sphere_spherocylinder_generators():
    b = S.box(1.0, 2.0, 3.0, radius=0.1)
    assert (b.nv, b.ne, b.nf) == (8, 12, 6)
    np.testing.assert_allclose(np.abs(b.vertices), np.tile([0.5, 1.0, 1.5], (8, 1)))
    sp = S.sphere(0.3)
    assert (sp.nv, sp.ne, sp.nf, sp.r) == (1, 0, 0, 0.3)
    c = S.spherocylinder(2.0, 0.5)
    assert (c.nv, c.ne, c.nf) == (2, 1, 0)
    with pytest.raises(ValueError):
        S.cube(-1.0)
    with pytest.raises(ValueError):
        S.sphere(0.0)


# ------------------------------------------------------------------------------------------
# mass properties against closed forms
# ------------------------------------------------------------------------------------------

# Regular solids, uniform density, r = 0: volume and the (isotropic) moment of inertia per
# unit mass about the centroid, from the standard tables (e.g. Wikipedia, "List of moments
# of inertia", solid Platonic solids; volumes from "Platonic solid"):
#   tetrahedron a^3/(6 sqrt2), a^2/20;      cube a^3, a^2/6;     octahedron sqrt2/3 a^3, a^2/10;
#   dodecahedron (15+7 sqrt5)/4 a^3, (95+39 sqrt5)/300 a^2 (= (39 phi + 28)/150 a^2);
#   icosahedron 5(3+sqrt5)/12 a^3, phi^2/10 a^2 = (3+sqrt5)/20 a^2.
REGULAR = [
    (S.tetrahedron, 1 / (6 * math.sqrt(2)), 1 / 20),
    (S.cube, 1.0, 1 / 6),
    (S.octahedron, math.sqrt(2) / 3, 1 / 10),
    (S.dodecahedron, (15 + 7 * math.sqrt(5)) / 4, (95 + 39 * math.sqrt(5)) / 300),
    (S.icosahedron, 5 * (3 + math.sqrt(5)) / 12, (3 + math.sqrt(5)) / 20),
]


@pytest.mark.parametrize("gen,vol,inertia", REGULAR, ids=[g[0].__name__ for g in REGULAR])
def test_regular_solids_sharp(gen, vol, inertia):
    a = 1.7
    p = S.mass_properties(gen(a))
    assert p.method == "exact"
    assert rel(p.volume, vol * a ** 3) < 1e-13
    np.testing.assert_allclose(p.principal_moments, inertia * a * a, rtol=1e-13)
    np.testing.assert_allclose(p.inertia, inertia * a * a * np.eye(3), atol=1e-13 * a * a)
    np.testing.assert_allclose(p.centroid, 0, atol=1e-14)


def rounded_cube_closed_form(a, r):
    """Volume and I/m of a cube of edge a swept by r, derived by hand from the pieces.

    Cube [-h, h]^3, h = a/2; by symmetry I/m = 2 Sx / V with Sx = int x^2 dV, the sum of:
      core                                a^5/12
      2 slabs normal to x                 2 a^2 ((h+r)^3 - h^3)/3
      4 slabs normal to y, z              4 (a^3/12) a r
      4 quarter cylinders along x         4 (a^3/12) pi r^2/4
      8 quarter cylinders along y or z    8 a (pi h^2 r^2/4 + 2 h r^3/3 + pi r^4/16)
      8 octants of a ball                 8 (pi h^2 r^3/6 + 2 h (r^4/4)(pi/4) + (r^5/5)(pi/6))
    using, over a quarter disk, int cos = 1 and int cos^2 = pi/4; over an octant of the unit
    sphere, int |u_x| = pi/4 and int u_x^2 = pi/6.
    """
    h = a / 2
    V = a ** 3 + 6 * a * a * r + 3 * math.pi * a * r * r + 4 / 3 * math.pi * r ** 3
    sx = (a ** 5 / 12 + 2 * a * a * ((h + r) ** 3 - h ** 3) / 3 + a ** 4 * r / 3
          + math.pi * a ** 3 * r * r / 12
          + 8 * a * (math.pi * h * h * r * r / 4 + 2 * h * r ** 3 / 3 + math.pi * r ** 4 / 16)
          + 8 * (math.pi * h * h * r ** 3 / 6 + math.pi * h * r ** 4 / 8 + math.pi * r ** 5 / 30))
    return V, 2 * sx / V


def rounded_cube_by_slices(a, r):
    """Same quantities by an independent route: horizontal slices are rounded squares (side a,
    corner radius rho(z)), whose area and int x^2 dA are elementary; integrate over z with
    Gauss-Legendre (z = h + r sin t on the caps). Returns V, I_zz/m, I_xx/m."""
    h = a / 2

    def area(rho):
        return a * a + 4 * a * rho + math.pi * rho * rho

    def x2(rho):
        return (a ** 4 / 12 + 2 * a * ((h + rho) ** 3 - h ** 3) / 3 + a ** 3 * rho / 6
                + 4 * (math.pi * h * h * rho * rho / 4 + 2 * h * rho ** 3 / 3
                       + math.pi * rho ** 4 / 16))

    def integrate(g):   # int over z of g(z, rho(z)), both halves
        mid = gauss(lambda z: g(z, r + 0 * z), 0.0, h)
        cap = gauss(lambda t: g(h + r * np.sin(t), r * np.cos(t)) * r * np.cos(t),
                    0.0, math.pi / 2)
        return 2 * (mid + cap)
    V = integrate(lambda z, rho: area(rho))
    X2 = integrate(lambda z, rho: x2(rho))
    Z2 = integrate(lambda z, rho: z * z * area(rho))
    return V, 2 * X2 / V, (X2 + Z2) / V


@pytest.mark.parametrize("a,r", [(1.0, 0.0), (1.0, 0.1), (0.4, 0.7), (2.0, 0.25)])
def test_rounded_cube(a, r):
    V, I = rounded_cube_closed_form(a, r)
    Vs, Izz, Ixx = rounded_cube_by_slices(a, r)
    assert rel(Vs, V) < 1e-13 and rel(Izz, I) < 1e-13 and rel(Ixx, I) < 1e-13
    p = S.mass_properties(S.cube(a, r))
    assert rel(p.volume, V) < 1e-13
    np.testing.assert_allclose(p.principal_moments, I, rtol=1e-13)
    if r == 0:
        assert rel(p.volume, a ** 3) < 1e-14 and rel(p.principal_moments[0], a * a / 6) < 1e-14


def test_rounded_box_steiner_and_sharp_inertia():
    lx, ly, lz, r = 1.0, 2.0, 0.5, 0.2
    p = S.mass_properties(S.box(lx, ly, lz, r))
    V = (lx * ly * lz + 2 * (lx * ly + ly * lz + lz * lx) * r + math.pi * (lx + ly + lz) * r * r
         + 4 / 3 * math.pi * r ** 3)
    assert rel(p.volume, V) < 1e-13
    q = S.mass_properties(S.box(lx, ly, lz))
    np.testing.assert_allclose(np.diag(q.inertia), [(ly ** 2 + lz ** 2) / 12,
                                                    (lx ** 2 + lz ** 2) / 12,
                                                    (lx ** 2 + ly ** 2) / 12], rtol=1e-13)


def test_sphere_closed_form():
    for r in (0.1, 2.5):
        p = S.mass_properties(S.sphere(r))
        assert rel(p.volume, 4 / 3 * math.pi * r ** 3) < 1e-15
        np.testing.assert_allclose(p.principal_moments, 0.4 * r * r, rtol=1e-15)


def capsule_by_slices(L, r):
    """Spherocylinder along z by disk slices: V, I_axis/m, I_perp/m (Gauss-Legendre)."""
    def integrate(g):
        mid = gauss(lambda z: g(z, r + 0 * z), 0.0, L / 2)
        cap = gauss(lambda t: g(L / 2 + r * np.sin(t), r * np.cos(t)) * r * np.cos(t),
                    0.0, math.pi / 2)
        return 2 * (mid + cap)
    V = integrate(lambda z, rho: math.pi * rho ** 2)
    X2 = integrate(lambda z, rho: math.pi * rho ** 4 / 4)          # int x^2 over a disk
    Z2 = integrate(lambda z, rho: z * z * math.pi * rho ** 2)
    return V, 2 * X2 / V, (X2 + Z2) / V


@pytest.mark.parametrize("L,r", [(2.0, 0.5), (0.1, 1.0), (5.0, 0.01)])
def test_spherocylinder(L, r):
    V, Iax, Iperp = capsule_by_slices(L, r)
    assert rel(V, math.pi * r * r * L + 4 / 3 * math.pi * r ** 3) < 1e-13
    s = S.spherocylinder(L, r)
    R = S.matrix_from_quaternion([0.9, 0.1, -0.3, 0.2])
    s.vertices = s.vertices @ R.T + [0.3, -1.0, 2.0]
    p = S.mass_properties(s)
    assert p.method.startswith("closed")
    assert rel(p.volume, V) < 1e-13
    np.testing.assert_allclose(p.principal_moments, sorted([Iax, Iperp, Iperp]), rtol=1e-12)
    np.testing.assert_allclose(p.centroid, [0.3, -1.0, 2.0], atol=1e-14)
    axis = p.principal_axes[:, 0] if Iax < Iperp else p.principal_axes[:, 2]
    assert abs(abs(axis @ R[:, 0]) - 1) < 1e-12


# ------------------------------------------------------------------------------------------
# exact decomposition against the surface-mesh integration
# ------------------------------------------------------------------------------------------

def random_hull(n=24, radius=0.1, seed=7):
    rng = np.random.default_rng(seed)
    P = rng.normal(size=(n, 3)) * [1.0, 0.7, 0.4]
    return S.hull_shape(P + [0.5, -0.2, 1.0], radius=radius, name="random hull")


def mesh_cases():
    cases = [("tetrahedron", S.tetrahedron(1.0, 0.2)), ("cube", S.cube(1.0, 0.15)),
             ("octahedron", S.octahedron(1.0, 0.1)), ("dodecahedron", S.dodecahedron(0.6, 0.1)),
             ("icosahedron", S.icosahedron(1.0, 0.3)), ("box", S.box(1.0, 2.0, 0.5, 0.2)),
             ("random hull", random_hull())]
    return cases


def file_shapes():
    octa = S.read_shp(shape_file("octahedron.shp"))[0]
    mixed = S.read_shp(shape_file("mixed_shapes.shp"))
    return [("file octahedron", octa), ("PolyType1", mixed[2]), ("PolyType2", mixed[3])]


RESOLUTIONS = (2, 4, 8, 16)


def convergence(shape):
    exact = S.mass_properties(shape)
    errs = []
    for res in RESOLUTIONS:
        m = S.mass_properties(shape, method="mesh", resolution=res)
        ev = rel(m.volume, exact.volume)
        ei = float(np.max(np.abs(m.inertia - exact.inertia)) / exact.principal_moments.max())
        ec = float(np.linalg.norm(m.centroid - exact.centroid))
        errs.append((ev, ei, ec))
    return exact, errs


def check_convergence(label, shape):
    _, errs = convergence(shape)
    size = np.linalg.norm(np.ptp(shape.vertices, axis=0)) + 2 * shape.r
    for res, (ev, ei, ec) in zip(RESOLUTIONS, errs):
        print(f"{label:16s} resolution {res:2d}: volume {ev:.2e}  inertia {ei:.2e}  "
              f"centroid {ec / size:.1e}")
    ev = [e[0] for e in errs]
    ei = [e[1] for e in errs]
    assert all(b < a for a, b in zip(ev, ev[1:])), ev       # the error falls ...
    assert all(b < a for a, b in zip(ei, ei[1:])), ei
    assert ev[-2] / ev[-1] > 3.0 and ei[-2] / ei[-1] > 3.0  # ... as resolution^-2
    assert ev[-1] < 1e-3 and ei[-1] < 1e-3
    assert errs[-1][2] < 1e-4 * size


@pytest.mark.parametrize("label,shape", mesh_cases(), ids=[c[0] for c in mesh_cases()])
def test_exact_against_mesh(label, shape):
    check_convergence(label, shape)


def test_exact_against_mesh_file_shapes():
    for label, shape in file_shapes():
        check_convergence(label, shape)


def test_mesh_is_clean():
    for label, shape in mesh_cases() + [("sphere", S.sphere(0.4)),
                                        ("capsule", S.spherocylinder(1.0, 0.3))]:
        pts, tris = S.rounded_surface_mesh(shape, 5)
        assert S.mesh_is_closed(tris), label
        assert len(np.unique(tris, axis=0)) == len(tris)
        assert np.all((tris[:, 0] != tris[:, 1]) & (tris[:, 1] != tris[:, 2])
                      & (tris[:, 2] != tris[:, 0]))
        assert len(np.unique(tris)) == len(pts)                  # every point used
        vol, _, _ = S.mesh_moments(pts, tris)
        assert vol > 0                                           # outward
        d = np.linalg.norm(pts[:, None] - pts[None], axis=2) + np.eye(len(pts))
        assert d.min() > 1e-9                                    # no duplicated points
        # every triangle's normal points away from the core's centre
        A, B, C = pts[tris[:, 0]], pts[tris[:, 1]], pts[tris[:, 2]]
        c = shape.vertices.mean(0)
        assert np.all(np.einsum("ij,ij->i", np.cross(B - A, C - A), (A + B + C) / 3 - c) > 0)


def test_mesh_points_lie_on_the_rounded_box():
    h = np.array([0.5, 1.0, 0.25])
    r = 0.2
    pts, _ = S.rounded_surface_mesh(S.box(*(2 * h), r), 6)
    dist = np.linalg.norm(np.maximum(np.abs(pts) - h, 0.0), axis=1)   # distance to the box
    np.testing.assert_allclose(dist, r, rtol=1e-12)


def test_mesh_of_sharp_core_is_the_core():
    pts, tris = S.rounded_surface_mesh(S.dodecahedron(1.0), 8)
    assert len(pts) == 20 and S.mesh_is_closed(tris) and len(tris) == 36
    vol, _, _ = S.mesh_moments(pts, tris)
    assert rel(vol, (15 + 7 * math.sqrt(5)) / 4) < 1e-13


def test_sphere_and_capsule_meshes_converge():
    for shape in (S.sphere(0.5), S.spherocylinder(2.0, 0.4)):
        exact = S.mass_properties(shape)
        errs = [rel(S.mass_properties(shape, method="mesh", resolution=k).volume, exact.volume)
                for k in (4, 8, 16)]
        assert errs[0] > errs[1] > errs[2] and errs[1] / errs[2] > 3.5 and errs[2] < 5e-3


def test_mesh_moments_of_a_unit_cube():
    pts, tris = S.rounded_surface_mesh(S.box(1.0, 1.0, 1.0), 1)
    pts = pts + 0.5                           # the cube [0, 1]^3
    vol, m1, m2 = S.mesh_moments(pts, tris)
    assert rel(vol, 1.0) < 1e-14
    np.testing.assert_allclose(m1, 0.5, rtol=1e-14)
    np.testing.assert_allclose(m2, np.full((3, 3), 0.25) + np.eye(3) / 12, rtol=1e-13)


# ------------------------------------------------------------------------------------------
# the reference files' shapes
# ------------------------------------------------------------------------------------------

def steiner_volume(vertices, faces, r):
    """V + A r + (sum over edges of L * exterior angle / 2) r^2 + 4/3 pi r^3 for a convex
    polyhedron, from its vertices and faces only (orientation of the faces ignored)."""
    V = np.asarray(vertices)
    c = V.mean(0)
    normals, area, vol = [], 0.0, 0.0
    for f in faces:
        P = V[f]
        n = sum(np.cross(P[i] - P[0], P[i + 1] - P[0]) for i in range(1, len(f) - 1)) / 2
        A = np.linalg.norm(n)
        n = n / A
        if n @ (P.mean(0) - c) < 0:
            n = -n
        normals.append(n)
        area += A
        vol += A * (n @ (P[0] - c)) / 3            # pyramid from the centre
    mean_breadth = 0.0
    for i, j in {(min(f[k], f[(k + 1) % len(f)]), max(f[k], f[(k + 1) % len(f)]))
                 for f in faces for k in range(len(f))}:
        fl = [k for k, f in enumerate(faces) if i in f and j in f]
        assert len(fl) == 2
        angle = math.acos(np.clip(normals[fl[0]] @ normals[fl[1]], -1, 1))
        mean_breadth += np.linalg.norm(V[i] - V[j]) * angle / 2
    return vol + area * r + mean_breadth * r * r + 4 / 3 * math.pi * r ** 3


def test_file_octahedron_steiner():
    o = S.read_shp(shape_file("octahedron.shp"))[0]
    p = S.mass_properties(o)
    steiner = steiner_volume(o.vertices, o.faces, o.r)
    # the file's octahedron is regular: the same from the regular-solid formulas
    a = np.linalg.norm(o.vertices[0] - o.vertices[1])
    regular = (math.sqrt(2) / 3 * a ** 3 + 2 * math.sqrt(3) * a * a * o.r
               + 12 * a * (math.pi - math.acos(-1 / 3)) / 2 * o.r ** 2
               + 4 / 3 * math.pi * o.r ** 3)
    print(f"octahedron.shp: file volume {o.volume!r}, exact rounded volume {p.volume!r} "
          f"(Steiner {steiner!r}), file/exact - 1 = {o.volume / p.volume - 1:+.4f}")
    assert rel(p.volume, steiner) < 1e-13 and rel(regular, steiner) < 1e-13
    assert abs(p.volume - 0.159) < 5e-4
    assert rel(p.details["steiner_volume"], p.volume) < 1e-13
    assert any("reversed" in n for n in p.notes)     # the file mixes face orientations


def test_mixed_file_polyhedra_steiner():
    # PolyType1's quadrilaterals are planar only to 2.2e-7 (size 0.7): its volume is defined
    # to about (area x 2e-7) / volume = 3e-6, whichever way the faces are split; PolyType2's
    # coordinates have 6 digits, so its pentagons are planar to about 1e-7
    bound = {"Octahedron": 1e-12, "PolyType1": 1e-5, "PolyType2": 1e-7}
    for s in S.read_shp(shape_file("mixed_shapes.shp")):
        if s.nf:
            p = S.mass_properties(s)
            assert rel(p.volume, steiner_volume(s.vertices, s.faces, s.r)) < bound[s.name]


def three_capsule_cross(r, h):
    """Volume and isotropic I/m of three orthogonal capsules (half-length h >= r, radius r)
    crossing at their centres, by inclusion-exclusion: two capsules meet in a Steinmetz
    bicylinder, all three in the tricylinder; the tricylinder's int x^2 by slicing it into
    squares clipped by a disk (1D Gauss-Legendre on smooth pieces)."""
    assert h >= r
    vcap = math.pi * r * r * 2 * h + 4 / 3 * math.pi * r ** 3
    axial = (math.pi * r * r * 2 * h ** 3 / 3
             + 2 * gauss(lambda u: (h + u) ** 2 * math.pi * (r * r - u * u), 0, r))
    transverse = math.pi * r ** 4 / 4 * 2 * h + 2 * gauss(
        lambda u: math.pi * (r * r - u * u) ** 2 / 4, 0, r)
    # unit tricylinder: slice at height z is the square |x|, |y| <= s = sqrt(1 - z^2)
    # clipped by the unit disk (clipping only for z < 1/sqrt 2)
    c = 1 / math.sqrt(2)

    def F(x):   # antiderivative of x^2 sqrt(1 - x^2)
        return (np.arcsin(x) - x * np.sqrt(1 - x * x) * (1 - 2 * x * x)) / 8

    def G(x):   # antiderivative of sqrt(1 - x^2)
        return (x * np.sqrt(1 - x * x) + np.arcsin(x)) / 2

    def s(z):
        return np.sqrt(1 - z * z)
    tri_vol = 2 * (gauss(lambda z: 4 * (s(z) * z + G(s(z)) - G(z)), 0, c)
                   + gauss(lambda z: 4 * s(z) ** 2, c, 1))
    tri_x2 = 2 * (gauss(lambda z: 4 * (s(z) * z ** 3 / 3 + F(s(z)) - F(z)), 0, c)
                  + gauss(lambda z: 4 * s(z) ** 4 / 3, c, 1))
    assert abs(tri_vol - 8 * (2 - math.sqrt(2))) < 1e-12
    V = 3 * vcap - 3 * (16 / 3) * r ** 3 + tri_vol * r ** 3
    # int x^2: capsule along x (axial) + two across; bicylinders: 64/45 r^5 for the two pairs
    # containing the x axis, 16/15 r^5 for the pair (y, z)
    X2 = axial + 2 * transverse - (2 * 64 / 45 + 16 / 15) * r ** 5 + tri_x2 * r ** 5
    return V, 2 * X2 / V


def test_alpha3_qmc_against_inclusion_exclusion():
    a = S.read_shp(shape_file("alpha3.shp"))[0]
    h = float(np.max(np.abs(a.vertices)))
    V, I = three_capsule_cross(a.r, h)
    assert rel(V, (16 * math.pi - 8 * math.sqrt(2)) * a.r ** 3) < 1e-13
    p = S.mass_properties(a)
    assert p.method == "qmc"
    print(f"alpha3: exact V {V!r} I/m {I!r}; qmc V {p.volume!r} +- {p.volume_error:.2g}, "
          f"mean I/m {np.trace(p.inertia) / 3!r}; file V {a.volume!r} I/m "
          f"{a.inertia_per_mass[0]!r}")
    assert p.volume_error < 2e-3 * V
    assert abs(p.volume - V) < 5 * p.volume_error
    mean_err = float(np.mean(p.moments_error))
    assert abs(np.trace(p.inertia) / 3 - I) < 5 * mean_err
    assert np.max(np.abs(p.inertia - I * np.eye(3))) < 10 * mean_err
    # the file's values: the volume is the exact one (pi/6), I/m within 1e-4
    assert rel(a.volume, V) < 1e-13 and rel(a.inertia_per_mass[0], I) < 1e-4
    # deterministic
    assert S.mass_properties(a).volume == p.volume


def test_qmc_against_closed_forms():
    cap = S.spherocylinder(1.5, 0.3)
    ref = S.mass_properties(cap)
    q = S.mass_properties(cap, method="qmc")
    assert abs(q.volume - ref.volume) < 5 * q.volume_error < 0.01 * ref.volume
    assert np.all(np.abs(q.principal_moments - ref.principal_moments)
                  < 5 * q.moments_error + 1e-12)
    # two disjoint balls 1 apart: I/m = 2/5 r^2 along the line, 2/5 r^2 + 1/4 across
    r = 0.3
    two = S.Shape(name="two balls", radius=r, vertices=[[0, 0, -0.5], [0, 0, 0.5]])
    q = S.mass_properties(two)
    assert q.method == "qmc"
    assert abs(q.volume - 8 / 3 * math.pi * r ** 3) < 5 * q.volume_error
    expect = np.array([0.4 * r * r, 0.4 * r * r + 0.25, 0.4 * r * r + 0.25])
    assert np.all(np.abs(q.principal_moments - expect) < 5 * q.moments_error + 1e-12)


def test_file_values_against_exact(capsys):
    """ExaDEM's stored volume and I/m against ours: printed, loosely bounded."""
    rows = []
    for name in FILES:
        for s in S.read_shp(shape_file(name)):
            p = S.mass_properties(s)
            dv = s.volume / p.volume - 1
            di = np.sort(s.inertia_per_mass) / p.principal_moments - 1
            rows.append((name, s.name, dv, di))
            assert abs(dv) < 0.1 and np.all(np.abs(di) < 0.1)
    with capsys.disabled():
        for name, sname, dv, di in rows:
            print(f"\n  {name:17s} {sname:11s} file/ours-1: volume {dv:+.2e}  "
                  f"I/m {' '.join(f'{x:+.2e}' for x in di)}", end="")
        print()


# ------------------------------------------------------------------------------------------
# validation of the core
# ------------------------------------------------------------------------------------------

def triangulated_cube():
    c = S.cube(2.0)
    tris = [[f[0], f[i], f[i + 1]] for f in c.faces for i in (1, 2)]
    return S.Shape(name="tricube", radius=0.1, vertices=c.vertices, faces=tris,
                   edges=S.Shape(faces=tris).face_edges())


def test_validation_errors():
    cube = S.cube(1.0, 0.1)
    open_cube = cube.copy()
    open_cube.faces = open_cube.faces[1:]
    with pytest.raises(ValueError, match="faces not closed"):
        S.mass_properties(open_cube)
    dented = triangulated_cube()
    k = int(np.argmax(dented.vertices.sum(1)))
    dented.vertices[k] *= 0.3                               # pushed inwards: non-convex
    with pytest.raises(ValueError, match="not convex"):
        S.mass_properties(dented)
    warped = cube.copy()
    warped.vertices[0] *= 1.2                               # quads around it no longer planar
    with pytest.raises(ValueError, match="not planar"):
        S.mass_properties(warped)
    flat = S.Shape(name="flat", radius=0.1, vertices=[[0, 0, 0], [1, 0, 0], [1, 1, 0],
                                                      [0, 1, 0]],
                   faces=[[0, 1, 2, 3], [3, 2, 1, 0]])
    with pytest.raises(ValueError, match="zero volume"):
        S.mass_properties(flat)
    missing_edge = cube.copy()
    missing_edge.edges = missing_edge.edges[1:]
    with pytest.raises(ValueError, match="edge list differs"):
        S.mass_properties(missing_edge)
    stray = cube.copy()
    stray.vertices = np.vstack([stray.vertices, [0, 0, 0]])
    with pytest.raises(ValueError, match="belong to no face"):
        S.mass_properties(stray)
    with pytest.raises(ValueError, match="unknown method"):
        S.mass_properties(cube, method="magic")
    with pytest.raises(ValueError, match="positive radius"):
        S.mass_properties(S.Shape(radius=0.0, vertices=[[0, 0, 0]]))


def test_coplanar_faces_split_into_triangles():
    """A cube whose squares are split into triangles: zero-angle edges and flat vertices
    change nothing, and the mesh stays clean (merged points, no zero-area triangles)."""
    quads = S.cube(2.0, 0.1)
    tris = triangulated_cube()
    a, b = S.mass_properties(quads), S.mass_properties(tris)
    assert rel(b.volume, a.volume) < 1e-14
    np.testing.assert_allclose(b.inertia, a.inertia, rtol=1e-13, atol=1e-15)
    for res in (2, 7):
        P, T = S.rounded_surface_mesh(tris, res)
        P2, T2 = S.rounded_surface_mesh(quads, res)
        assert S.mesh_is_closed(T) and len(P) == len(P2) and len(T) == len(T2)
        A, B, C = P[T[:, 0]], P[T[:, 1]], P[T[:, 2]]
        assert np.linalg.norm(np.cross(B - A, C - A), axis=1).min() > 1e-6
        assert rel(S.mesh_moments(P, T)[0], S.mesh_moments(P2, T2)[0]) < 1e-13


def test_validate_core_returns_outward_faces():
    o = S.read_shp(shape_file("octahedron.shp"))[0]
    faces, notes = S.validate_core(o)
    assert "5 of 8 faces" in notes[0]
    for f in faces:
        P = o.vertices[f]
        assert np.cross(P[1] - P[0], P[2] - P[0]) @ P.mean(0) > 0
    assert sorted(map(sorted, faces)) == sorted(map(sorted, o.faces))


def test_orientation_is_repaired():
    ref = S.mass_properties(S.cube(1.0, 0.2))
    rev = S.cube(1.0, 0.2)
    rev.faces = [f[::-1] for f in rev.faces]
    p = S.mass_properties(rev)
    assert any("all faces" in n for n in p.notes)
    assert p.volume == pytest.approx(ref.volume, rel=1e-14)
    mixed = S.cube(1.0, 0.2)
    mixed.faces = [f[::-1] if k % 2 else f for k, f in enumerate(mixed.faces)]
    q = S.mass_properties(mixed)
    assert any("3 of 6" in n for n in q.notes)
    np.testing.assert_allclose(q.inertia, ref.inertia, rtol=1e-13)
    assert S.mesh_is_closed(S.rounded_surface_mesh(mixed, 3)[1])


def test_hull_rebuilds_faces():
    s = S.dodecahedron(1.0, 0.1)
    broken = s.copy()
    broken.faces = broken.faces[:8]
    with pytest.raises(ValueError, match="hull=True"):
        S.mass_properties(broken)
    p = S.mass_properties(broken, hull=True)
    assert rel(p.volume, S.mass_properties(s).volume) < 1e-13


def test_convex_hull():
    shape = random_hull()
    V, E, F = shape.nv, shape.ne, shape.nf
    assert V - E + F == 2
    p = S.mass_properties(S.Shape(radius=0.0, vertices=shape.vertices, faces=shape.faces))
    # the volume as the signed tetrahedra from a point far outside (another fan than the
    # module's): the same for a closed, outward surface
    apex = np.array([10.0, -7.0, 3.0])
    vol = 0.0
    for f in shape.faces:
        a = shape.vertices[f[0]]
        for k in range(1, len(f) - 1):
            b, c = shape.vertices[f[k]], shape.vertices[f[k + 1]]
            vol += np.dot(a - apex, np.cross(b - apex, c - apex)) / 6.0
    assert rel(p.volume, vol) < 1e-12
    # every point of a random cloud is on or inside every face plane of its hull
    rng = np.random.default_rng(3)
    pts = rng.random((40, 3))
    faces = S.convex_hull(pts)
    for f in faces:
        a, b, c = pts[f[0]], pts[f[1]], pts[f[2]]
        n = np.cross(b - a, c - a)
        assert np.max((pts - a) @ n) < 1e-12 * np.linalg.norm(n)


# ------------------------------------------------------------------------------------------
# oriented bounding box
# ------------------------------------------------------------------------------------------

def test_obb():
    b = S.obb(S.cube(1.0, 0.1))
    np.testing.assert_allclose(b.extent, 0.6)
    np.testing.assert_allclose(b.center, 0, atol=1e-15)
    R = S.matrix_from_quaternion([0.8, 0.3, -0.4, 0.2])
    box = S.box(1.0, 3.0, 0.5, 0.05)
    box.vertices = box.vertices @ R.T + [1.0, 2.0, 3.0]
    b = S.obb(box)
    np.testing.assert_allclose(np.sort(b.extent), np.sort([0.55, 1.55, 0.3]), rtol=1e-12)
    np.testing.assert_allclose(b.center, [1.0, 2.0, 3.0], atol=1e-12)
    np.testing.assert_allclose(b.axes.T @ b.axes, np.eye(3), atol=1e-12)


def test_obb_of_file_shapes_bounds_the_body():
    for name in FILES:
        for s in S.read_shp(shape_file(name)):
            b = S.obb(s)
            proj = (s.vertices - b.center) @ b.axes
            # the rounded body touches every face of the box
            np.testing.assert_allclose(proj.max(0) + s.r, b.extent, rtol=1e-12)
            np.testing.assert_allclose(-proj.min(0) + s.r, b.extent, rtol=1e-12)
            assert b.volume <= 8 * np.prod(s.obb_extent) * 1.01, s.name
    mixed_octa = S.read_shp(shape_file("mixed_shapes.shp"))[0]
    np.testing.assert_allclose(np.sort(S.obb(mixed_octa).extent), np.sort(mixed_octa.obb_extent),
                               rtol=1e-6)


def test_with_mass_properties():
    s = S.with_mass_properties(S.box(1.0, 2.0, 3.0, 0.1))
    p = S.mass_properties(s)
    assert s.precomp_done and s.volume == p.volume
    np.testing.assert_array_equal(s.inertia_per_mass, p.principal_moments)
    np.testing.assert_allclose(S.matrix_from_quaternion(s.orientation), p.principal_axes,
                               atol=1e-12)


# ------------------------------------------------------------------------------------------
# command line
# ------------------------------------------------------------------------------------------

def test_cli_info(capsys):
    assert S.main(["info", str(shape_file("mixed_shapes.shp"))]) == 0
    out = capsys.readouterr().out
    for name in ("Octahedron", "Hexahedron", "PolyType1", "PolyType2"):
        assert name in out
    assert "rel.diff" in out and "file 0.166667" in out and "method qmc" in out


def test_cli_module_entry_point():
    env = dict(os.environ, PYTHONPATH=str(HERE.parent))
    res = subprocess.run([sys.executable, "-m", "exadem.shapes", "info",
                          str(shape_file("octahedron.shp"))], capture_output=True, text=True,
                         env=env, timeout=120)
    assert res.returncode == 0, res.stderr
    assert "volume    computed 0.15884" in res.stdout
    bad = subprocess.run([sys.executable, "-m", "exadem.shapes", "info", "/nonexistent.shp"],
                         capture_output=True, text=True, env=env, timeout=60)
    assert bad.returncode == 1 and "error" in bad.stderr
