# PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
# Copyright (2026) the PKG-EXADEM developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
"""fix exadem/wall/mesh: a triangulated plane against exadem/wall/plane (spheres and cubes,
any triangulation, over shared edges and corners), a concave crease and a convex edge
against the closed-form force, facets of a meshed cylinder against their geometry,
moving meshes, 1 vs 2 ranks and restart of a turning mesh drum, bad input."""
import math
import re
import struct
import sys

import numpy as np
import pytest

from conftest import REPO, commands, error_of, lmp_error, max_diff, new_lammps, read_dump, report, run_lmp

sys.path.insert(0, str(REPO / "python"))
from exadem import stl    # noqa: E402

R, RHO = 0.5, 1.0
MASS = RHO * 4.0 / 3.0 * math.pi * R**3
KN = 1e4
LAW = f"kn {KN} kt 2857.142857142857 mu 0.5 damp 0.5"

# (wider than the periodic box, which an atom leaves by up to a skin between wraps)
FLOORS = {
    "two triangles": dict(size=(8, 8), cells=(1, 1)),
    "grid": dict(size=(8, 8), cells=(8, 8)),    # corners at whole coordinates
    "irregular": dict(size=(8, 8), cells=(9, 11), jitter=0.3),
    "fine": dict(size=(8, 8), cells=(50, 50)),
}


def floor_file(tmp_path, name, binary=False):
    path = tmp_path / f"floor_{name.replace(' ', '_')}{'_bin' if binary else ''}.stl"
    stl.write(path, stl.plane(origin=(-4, -4, 0), **FLOORS[name]), binary=binary)
    return path


def sphere_scene(wall, x0, v=(0, 0, 0), w=(0, 0, 0), dt=0.002, gravity=1.0):
    lmp = new_lammps()
    commands(lmp, f"""
units lj
atom_style sphere
atom_modify map array
boundary p p f
comm_modify vel yes
region box block -3 3 -3 3 -1 5
create_box 1 box
create_atoms 1 single {x0[0]!r} {x0[1]!r} {x0[2]!r}
set atom * diameter {2 * R} density {RHO}
velocity all set {v[0]} {v[1]} {v[2]}
set atom 1 omega {w[0]} {w[1]} {w[2]}
fix 1 all nve/sphere
{wall}
fix_modify wall energy yes
timestep {dt}
""")
    if gravity:
        lmp.command(f"fix g all gravity {gravity} vector 0 0 -1")
    return lmp


def sample(lmp):
    out = [lmp.numpy.extract_atom(k)[0].copy() for k in ("x", "v", "omega")]
    out.append(np.array([lmp.numpy.extract_fix("wall", 0, 1, k) for k in range(6)]))
    out.append(np.array([lmp.numpy.extract_fix("wall", 0, 0)]))
    return out


def history_of(wall, x0, v, w, steps, chunk=50):
    lmp = sphere_scene(wall, x0, v, w)
    states = []
    for _ in range(steps // chunk):
        lmp.command(f"run {chunk}")
        states.append(sample(lmp))
    lmp.close()
    return states


def relative_gap(a, b):
    worst = 0.0
    for sa, sb in zip(a, b):
        for p, q in zip(sa, sb):
            scale = max(float(np.max(np.abs(p))), 1e-3)
            worst = max(worst, float(np.max(np.abs(p - q))) / scale)
    return worst


MOTIONS = {
    # sliding then rolling across many edges and corners, from rest over a grid corner,
    # along a grid line (over shared edges all the way), and an oblique impact
    "slide and roll": ((-2.1, -1.3, R - 1e-3), (1.2, 0.7, 0), (0, 0, 0), 3000),
    "over a corner": ((0.0, 0.0, R + 0.2), (0, 0, 0), (0, 0, 0), 2000),
    "along a grid line": ((-2.5, 1.0, R - 1e-3), (1.5, 0, 0), (0, 0, 0), 2000),
    "oblique impact": ((-1.0, 0.4, R + 0.05), (0.6, -0.2, -1.5), (0, 3.0, 0), 1500),
}


@pytest.mark.parametrize("floor", FLOORS)
@pytest.mark.parametrize("motion", MOTIONS)
def test_sphere_on_a_meshed_plane_is_the_plane_wall(tmp_path, floor, motion):
    x0, v, w, steps = MOTIONS[motion]
    plane = history_of(f"fix wall all exadem/wall/plane point 0 0 0 normal 0 0 1 {LAW}", x0, v, w, steps)
    mesh = history_of(f"fix wall all exadem/wall/mesh file {floor_file(tmp_path, floor)} {LAW}",
                      x0, v, w, steps)
    assert relative_gap(plane, mesh) < 1e-10


def test_rolling_over_edges_keeps_weight_and_rolling_spin(tmp_path):
    """A sphere rolling across the 50 x 50 grid (about 4 edges per diameter): the mesh
    carries its weight to 1e-10 at every sample, and its spin is the plane wall's to 1e-10;
    both roll at v / r, to the oscillation of the undamped tangential spring."""
    spins = []
    for wall in (f"fix wall all exadem/wall/mesh file {floor_file(tmp_path, 'fine')} {LAW}",
                 f"fix wall all exadem/wall/plane point 0 0 0 normal 0 0 1 {LAW}"):
        lmp = sphere_scene(wall, (-2.5, -2.2, R - MASS / KN), v=(0.9, 0.8, 0.0))
        lmp.command("run 1500")    # slips, then rolls
        worst_weight = worst_rolling = 0.0
        samples = []
        for _ in range(60):
            lmp.command("run 25")
            load_z = lmp.numpy.extract_fix("wall", 0, 1, 2)
            worst_weight = max(worst_weight, abs(load_z / -MASS - 1.0))
            v = lmp.numpy.extract_atom("v")[0]
            w = lmp.numpy.extract_atom("omega")[0].copy()
            x = lmp.numpy.extract_atom("x")[0]
            rolling = np.array([-v[1] / x[2], v[0] / x[2], 0.0])
            worst_rolling = max(worst_rolling, float(np.max(np.abs(w - rolling))) / np.linalg.norm(rolling))
            samples.append(w)
        spins.append(np.array(samples))
        x = lmp.numpy.extract_atom("x")[0].copy()
        lmp.close()
        assert x[0] > 0.0 and x[1] > 0.0    # it crossed the middle of the floor
        assert worst_weight < 1e-10
        assert worst_rolling < 0.02
    gap = float(np.max(np.abs(spins[0] - spins[1]))) / float(np.max(np.abs(spins[1])))
    report(f"mesh floor, rolling sphere: spin against the plane wall's to {gap:.1e}, "
           f"against v / r to {worst_rolling:.1e}")
    assert gap < 1e-10


def test_ascii_and_binary_files_give_the_same_wall(tmp_path):
    x0, v, w, steps = MOTIONS["slide and roll"]
    ascii_run = history_of(f"fix wall all exadem/wall/mesh file {floor_file(tmp_path, 'grid')} {LAW}",
                           x0, v, w, 500)
    binary_run = history_of(f"fix wall all exadem/wall/mesh file {floor_file(tmp_path, 'grid', True)} {LAW}",
                            x0, v, w, 500)
    assert relative_gap(ascii_run, binary_run) == 0.0


def force_at_rest(tmp_path, triangles, x, law=f"kn {KN} kt 3000 mu 0.5 damp 0.5", radius=R):
    path = tmp_path / "shape.stl"
    stl.write(path, triangles)
    lmp = new_lammps()
    commands(lmp, f"""
units lj
atom_style sphere
atom_modify map array
boundary f f f
region box block -7 7 -7 7 -7 7
create_box 1 box
create_atoms 1 single {x[0]!r} {x[1]!r} {x[2]!r}
set atom * diameter {2 * radius} density {RHO}
fix wall all exadem/wall/mesh file {path} {law}
run 0
""")
    f = lmp.numpy.extract_atom("f")[0].copy()
    lmp.close()
    return f


def test_concave_crease_gives_one_contact_per_face(tmp_path):
    # a floor (z = 0, x > 0) and a wall (x = 0, z > 0), two triangles each
    tris = [((0, -3, 0), (3, -3, 0), (3, 3, 0)), ((0, -3, 0), (3, 3, 0), (0, 3, 0)),
            ((0, -3, 0), (0, 3, 0), (0, 3, 3)), ((0, -3, 0), (0, 3, 3), (0, -3, 3))]
    x = (R - 0.01, 0.3, R - 0.02)
    f = force_at_rest(tmp_path, tris, x)
    assert np.allclose(f, [KN * 0.01, 0.0, KN * 0.02], rtol=1e-12, atol=0)
    # near the crease but off the wall: the floor alone (the wall's closest point, on
    # the crease, is farther than the floor's)
    f = force_at_rest(tmp_path, tris, (R + 0.2, 0.3, R - 0.02))
    assert np.allclose(f, [0.0, 0.0, KN * 0.02], rtol=1e-12, atol=1e-12)


def test_convex_edge_gives_one_contact_along_its_normal(tmp_path):
    # a roof: two faces meeting at the ridge y = 0, z = 0, sloping down at 45 degrees
    h = 3.0
    tris = [((-3, 0, 0), (3, 0, 0), (3, -h, -h)), ((-3, 0, 0), (3, -h, -h), (-3, -h, -h)),
            ((-3, 0, 0), (-3, h, -h), (3, h, -h)), ((-3, 0, 0), (3, h, -h), (3, 0, 0))]
    for direction in ((0.0, 1.0), (0.3, 1.0), (-0.5, 1.0)):    # within the edge's wedge
        d = np.array([0.0, direction[0], direction[1]])
        d /= np.linalg.norm(d)
        gap = R - 0.015
        f = force_at_rest(tmp_path, tris, tuple(gap * d))
        assert np.allclose(f, KN * 0.015 * d, rtol=1e-10, atol=1e-12), direction
    # over a face: the face alone, along its normal
    n = np.array([0.0, 1.0, 1.0]) / math.sqrt(2)
    at = np.array([0.0, 1.0, -1.0]) + (R - 0.01) * n
    assert np.allclose(force_at_rest(tmp_path, tris, tuple(at)), KN * 0.01 * n, rtol=1e-10, atol=1e-12)


def facet_force(center, triangles, radius, kn):
    """The closed-form force on a ball at rest inside a faceted tube, whose edges are all
    smooth: one contact, with the facet it overlaps most among those whose plane it
    overlaps with its foot inside the facet."""
    f, deepest = np.zeros(3), 0.0
    for a, b, c in triangles:
        n = np.cross(b - a, c - a)
        n /= np.linalg.norm(n)
        h = np.dot(center - a, n)
        foot = center - h * n
        # the foot inside the triangle (barycentric)
        v0, v1, v2 = b - a, c - a, foot - a
        d00, d01, d11, d20, d21 = v0 @ v0, v0 @ v1, v1 @ v1, v2 @ v0, v2 @ v1
        den = d00 * d11 - d01 * d01
        s, t = (d11 * d20 - d01 * d21) / den, (d00 * d21 - d01 * d20) / den
        if s >= 0 and t >= 0 and s + t <= 1 and radius - abs(h) > deepest:
            deepest = radius - abs(h)
            f = kn * deepest * np.sign(h) * n
    return f


def test_meshed_cylinder_force_follows_its_facets(tmp_path):
    """A ball pressed into the inside of a 360-facet tube at angles around it, overlapping
    two or three facets: one contact, that of the facet it overlaps most (the closed form
    above); its ripple over a facet, what the facets' geometry gives, is bounded by the
    facets' sagitta and reported against the smooth cylinder's force."""
    rd, r = 5.0, 0.5
    tris = stl.drum(rd, 4.0, facets=360, axis="z", caps=False)
    depth = 0.01
    rho = rd - r + depth
    forces = []
    for k in range(12):
        phi = 2 * math.pi / 360 * k / 11 * 1.0 + 0.3    # across one facet and its edges
        x = np.array([rho * math.cos(phi), rho * math.sin(phi), 0.1])
        f = force_at_rest(tmp_path, tris, tuple(x), radius=r)
        expected = facet_force(x, tris, r, KN)
        assert np.allclose(f, expected, rtol=1e-9, atol=1e-9), (k, f, expected)
        forces.append(np.linalg.norm(f))
    smooth = KN * depth
    ripple = (max(forces) - min(forces)) / smooth
    report(f"360-facet tube, ball at depth {depth}: |F| from {min(forces) / smooth:.4f} to "
           f"{max(forces) / smooth:.4f} of the smooth cylinder's (ripple {ripple:.3f})")
    # the deepest facet's overlap, r + rho cos(a) - rd cos(pi/360) for the ball at angle a
    # from its middle, is between depth (over an edge) and depth + the sagitta (its middle)
    sagitta = rd * (1 - math.cos(math.pi / 360))
    assert KN * depth * (1 - 1e-9) <= min(forces) and max(forces) <= KN * (depth + sagitta) * (1 + 1e-9)


def cube_scene(wall, quat, v, dt=1e-3):
    lmp = new_lammps()
    commands(lmp, f"""
units lj
atom_style polyhedron
atom_modify map array
boundary p p f
comm_modify vel yes
region box block -3 3 -3 3 -1 5
create_box 1 box
exadem/shape 1 cube 0.8 radius 0.05 density 1.0
create_atoms 1 single -1.1 0.3 0.7
exadem/orient all quat {quat[0]!r} {quat[1]!r} {quat[2]!r} {quat[3]!r}
velocity all set {v[0]} {v[1]} {v[2]}
fix 1 all nve/polyhedron
fix g all gravity 1.0 vector 0 0 -1
{wall}
timestep {dt}
""")
    return lmp


@pytest.mark.parametrize("floor", ["two triangles", "irregular"])
@pytest.mark.parametrize("quat, v", [((1, 0, 0, 0), (0.8, 0.3, -0.5)),
                                     ((0.9, 0.3, 0.2, 0.1), (0.4, 0.0, -1.0))])
def test_cube_on_a_meshed_plane_is_the_plane_wall(tmp_path, floor, quat, v):
    q = np.array(quat, dtype=float)
    q /= np.linalg.norm(q)
    law = "kn 2e4 kt 5e3 mu 0.4 damp 0.3"
    runs = []
    for wall in (f"fix wall all exadem/wall/plane point 0 0 0 normal 0 0 1 {law}",
                 f"fix wall all exadem/wall/mesh file {floor_file(tmp_path, floor)} {law}"):
        lmp = cube_scene(wall, q, v)
        states = []
        for _ in range(30):
            lmp.command("run 100")
            states.append([lmp.numpy.extract_atom(k)[0].copy() for k in ("x", "v", "omega")] +
                          [np.array([lmp.numpy.extract_fix("wall", 0, 1, k) for k in range(6)])])
        runs.append(states)
        lmp.close()
    assert relative_gap(*runs) < 1e-10
    assert runs[0][-1][0][2] < 0.5    # it came down onto the floor


def cube_force_at_rest(tmp_path, triangles, z, quat, a=0.8, rc=0.05, kn=2e4):
    path = tmp_path / "shape.stl"
    stl.write(path, triangles)
    lmp = new_lammps()
    commands(lmp, f"""
units lj
atom_style polyhedron
atom_modify map array
boundary f f f
region box block -4 4 -4 4 -4 4
create_box 1 box
exadem/shape 1 cube {a} radius {rc} density 1.0
create_atoms 1 single 0 0 {z!r}
exadem/orient all quat {quat[0]!r} {quat[1]!r} {quat[2]!r} {quat[3]!r}
fix wall all exadem/wall/mesh file {path} kn {kn} kt 5e3 mu 0.4 damp 0.3
run 0
""")
    f = lmp.numpy.extract_atom("f")[0].copy()
    t = lmp.numpy.extract_atom("torque")[0].copy()
    lmp.close()
    return f, t


def test_cube_edge_across_a_ridge_and_a_cone_tip_under_a_face(tmp_path):
    """A cube edge-down across a convex ridge touches it at one point, edge against edge;
    a cube face-down over the tip of a pyramid touches it corner against face: each one
    contact, the closed-form force, no torque (the contact is under the center)."""
    a, rc, kn, gap = 0.8, 0.05, 2e4, 0.03
    h = 3.0
    ridge = [((0, -3, 0), (0, 3, 0), (h, 3, -h)), ((0, -3, 0), (h, 3, -h), (h, -3, -h)),
             ((0, -3, 0), (-h, -3, -h), (-h, 3, -h)), ((0, -3, 0), (-h, 3, -h), (0, 3, 0))]
    c, s = math.cos(math.pi / 8), math.sin(math.pi / 8)    # 45 degrees about x: an edge along x down
    f, t = cube_force_at_rest(tmp_path, ridge, a / math.sqrt(2) + gap, (c, s, 0, 0))
    assert np.allclose(f, [0, 0, kn * (rc - gap)], rtol=1e-9, atol=1e-9), f
    assert np.allclose(t, 0, atol=1e-9), t
    pyramid = [((0, 0, 0), (1, -1, -1), (1, 1, -1)), ((0, 0, 0), (1, 1, -1), (-1, 1, -1)),
               ((0, 0, 0), (-1, 1, -1), (-1, -1, -1)), ((0, 0, 0), (-1, -1, -1), (1, -1, -1))]
    f, t = cube_force_at_rest(tmp_path, pyramid, a / 2 + gap, (1, 0, 0, 0))
    assert np.allclose(f, [0, 0, kn * (rc - gap)], rtol=1e-9, atol=1e-9), f
    assert np.allclose(t, 0, atol=1e-9), t
    # off the tip's axis the face still rests on the tip: the force stays vertical, with
    # the torque of its arm
    path = tmp_path / "pyramid.stl"
    stl.write(path, pyramid)
    f, t = cube_force_at_rest(tmp_path, [np.array(tr) + [0.1, 0.05, 0] for tr in pyramid],
                              a / 2 + gap, (1, 0, 0, 0))
    assert np.allclose(f, [0, 0, kn * (rc - gap)], rtol=1e-9, atol=1e-9), f
    arm = np.array([0.1, 0.05, -(a / 2 + gap) + rc - 0.5 * (rc - gap)])
    assert np.allclose(t, np.cross(arm, f), rtol=1e-9, atol=1e-9), t


def test_moving_mesh_is_the_moving_plane(tmp_path):
    """A floor translating with a variable velocity, and one turning about its normal
    (no effect on a plane but on the contact's velocity) against exadem/wall/plane."""
    floor = floor_file(tmp_path, "irregular")
    x0, v, w = (-1.0, 0.2, R - 1e-3), (0.3, 0.0, 0.0), (0, 0, 0)
    ramp = "variable vz equal 0.05*sin(2*PI*step/800)\n"
    plane = history_of(ramp + f"fix wall all exadem/wall/plane point 0 0 0 normal 0 0 1 "
                       f"velocity 0.2 0 v_vz {LAW}", x0, v, w, 1200)
    mesh = history_of(ramp + f"fix wall all exadem/wall/mesh file {floor} velocity 0.2 0 v_vz {LAW}",
                      x0, v, w, 1200)
    assert relative_gap(plane, mesh) < 1e-10
    # a turntable: the sphere at rest on it is carried round (friction) and pushed out
    lmp = sphere_scene(f"fix wall all exadem/wall/mesh file {floor} rotate axis 0 0 1 point 0 0 0 "
                       f"omega 0.5 {LAW}", (1.0, 0.0, R - MASS / KN), dt=0.002)
    lmp.command("run 1")
    # the first step's friction drags the sphere along the table's motion, +y, capped
    f = lmp.numpy.extract_atom("f")[0].copy()
    # the table moved under the sphere (omega r dt kt is beyond the Coulomb cap mu m g)
    assert 2857.142857142857 * 0.5 * 1.0 * 0.002 > 0.5 * MASS
    assert abs(f[1] / (0.5 * MASS) - 1.0) < 1e-9
    lmp.command("run 2000")
    x = lmp.numpy.extract_atom("x")[0].copy()
    lmp.close()
    assert math.atan2(x[1], x[0]) > 0.05    # carried round


DRUM_SCENE = """
units           lj
atom_style      {style}
atom_modify     map array
boundary        f f f
newton          {newton}
comm_modify     vel yes
region          box block -4.5 4.5 -2 2 -4.5 4.5
create_box      1 box
lattice         sc 1.0
region          fill cylinder y 0 0 2.6 -1 1 units box
{particles}
velocity        all create 3.0 5821 loop geom
neighbor        0.15 bin
neigh_modify    every 1 delay 0
"""
PARTICLES = {
    "spheres": dict(style="sphere", particles="create_atoms 1 region fill\n"
                    "set type 1 diameter 0.5 density 1.0\npair_style exadem/sphere\n"
                    "pair_coeff 1 1 kn 2e4 kt 6e3 mu 0.5 restitution 0.5", integrator="nve/sphere"),
    "octahedra": dict(style="polyhedron", particles="exadem/shape 1 octahedron 0.5 radius 0.04 density 1.0\n"
                      "create_atoms 1 region fill\nexadem/orient all random 20261222\n"
                      "pair_style exadem/polyhedron\npair_coeff * * kn 2e4 kt 6e3 mu 0.5 restitution 0.5",
                      integrator="nve/polyhedron"),
}
DRUM_RUN = """
fix             1 all {integrator}
fix             g all gravity 10.0 vector 0 0 -1
fix             drum all exadem/wall/mesh file {stl} rotate axis 0 1 0 point 0 0 0 omega 1.0 kn 2e4 kt 6e3 mu 0.6 damp 0.3
timestep        2e-4
"""
DUMP = "dump d all custom {n} final.dump id xu yu zu vx vy vz omegax omegay omegaz\n" \
       "dump_modify d sort id format float %.16e\n"


def mesh_drum_state(tmp_path, particles, name, nprocs, newton="off", split=False, tiled=False):
    work = tmp_path / name
    work.mkdir()
    path = tmp_path / "drum.stl"
    if not path.exists():
        stl.write(path, stl.drum(3.0, 3.0, facets=72, axis="y"))
    scene = DRUM_SCENE.format(newton=newton, **PARTICLES[particles])
    run = DRUM_RUN.format(stl=path, **PARTICLES[particles])
    if tiled:    # recursive-bisection balancing every 100 steps
        scene = scene.replace("comm_modify     vel yes\n", "comm_modify     vel yes\ncomm_style      tiled\n")
        run += "fix             lb all balance 100 1.0 rcb\n"
    if not split:
        run_lmp(scene + run + DUMP.format(n=1500) + "run 1500\n", work, nprocs)
    else:
        run_lmp(scene + run + "run 700\nwrite_restart half.restart\n", work, nprocs)
        shapes = PARTICLES[particles]["particles"].splitlines()[0] if particles == "octahedra" else ""
        run_lmp("read_restart half.restart\n" + shapes.replace(" density 1.0", "") +
                "\ncomm_modify vel yes\nneighbor 0.15 bin\n"
                "neigh_modify every 1 delay 0\n" + run + DUMP.format(n=100) + "run 800\n", work, nprocs)
    return read_dump(work / "final.dump"), (work / "log.lammps").read_text()


@pytest.mark.parametrize("particles", PARTICLES)
def test_mesh_drum_ranks_and_restart(tmp_path, particles):
    """1 and 2 ranks, newton on, a restart: the same trajectories to round-off, grown by
    the chaos of the tumbling bed. For the octahedra the 1 vs 2 rank difference, measured,
    grows from 2e-13 at step 300 and 2e-11 at 900 to 3e-9 at 1200 and 5e-8 at 1500 (the
    NO_SQUISH rotation of before gave 3e-10 and 3e-9 at 1200 and 1500), hence 1e-6 at
    1500 steps; a missing share of a force or a history across ranks parts them at once."""
    one, log = mesh_drum_state(tmp_path, particles, "one", 1)
    assert "triangles" in log
    size = 0.25 if particles == "spheres" else 0.5 / math.sqrt(2) + 0.04
    assert np.max(np.hypot(one["xu"], one["zu"])) > 3.0 * math.cos(math.pi / 72) - size - 0.01
    assert one["yu"].min() < -1.5 + size + 0.01 and one["yu"].max() > 1.5 - size - 0.01
    tol = 1e-8 if particles == "spheres" else 1e-6
    assert max_diff(one, mesh_drum_state(tmp_path, particles, "two", 2)[0]) < tol
    assert max_diff(one, mesh_drum_state(tmp_path, particles, "newton", 2, newton="on")[0]) < tol
    assert max_diff(one, mesh_drum_state(tmp_path, particles, "split", 2, split=True)[0]) < tol
    if particles == "spheres":
        assert max_diff(one, mesh_drum_state(tmp_path, particles, "tiled", 2, tiled=True)[0]) < 1e-8


@pytest.mark.kokkos
def test_mesh_drum_among_kokkos_styles_is_the_plain_run(tmp_path):
    """Under -sf kk (exadem/sphere/kk, nve/sphere/kk, gravity/kk, exadem/wall/mesh/kk) the
    turning mesh drum of the rank and restart tests: the same trajectories (more /kk
    cases: test_kokkos_walls.py)."""
    from test_kokkos import kokkos_args
    plain = mesh_drum_state(tmp_path, "spheres", "plain", 1)[0]
    work = tmp_path / "kk"
    work.mkdir()
    scene = DRUM_SCENE.format(newton="off", **PARTICLES["spheres"])
    run = DRUM_RUN.format(stl=tmp_path / "drum.stl", **PARTICLES["spheres"])
    log = run_lmp(scene + run + DUMP.format(n=1500) + "run 1500\n", work, 1, kokkos_args(2))
    assert "fix drum exadem/wall/mesh/kk:" in log
    assert max_diff(plain, read_dump(work / "final.dump")) < 1e-8


def test_per_triangle_load_sums_to_the_wall_load(tmp_path):
    floor = floor_file(tmp_path, "grid")
    lmp = sphere_scene(f"fix wall all exadem/wall/mesh file {floor} {LAW}", (0.2, 0.3, R - 1e-3),
                       v=(0.5, 0, 0))
    lmp.command("run 300")
    total = np.array([lmp.numpy.extract_fix("wall", 0, 1, k) for k in range(3)])
    ntri = 128
    per = np.array([[lmp.extract_fix("wall", 0, 2, t, k) for k in range(3)] for t in range(ntri)])
    lmp.close()
    assert np.count_nonzero(np.abs(per).sum(axis=1)) == 1
    assert np.allclose(per.sum(axis=0), total, rtol=1e-14, atol=0)


def test_mesh_dump_writes_the_placed_triangles_and_their_loads(tmp_path):
    """dump exadem/mesh/vtk: the triangles where a turning mesh stands, each with its
    load; the loads sum to the fix's, the pressure is the normal load per area."""
    floor = floor_file(tmp_path, "grid")
    lmp = sphere_scene(f"fix wall all exadem/wall/mesh file {floor} rotate axis 0 0 1 point 0 0 0 "
                       f"omega 0.5 {LAW}", (0.2, 0.3, R - 1e-3))
    lmp.command(f"dump m all exadem/mesh/vtk 100 {tmp_path / 'mesh.pvd'} fix wall")
    lmp.command("run 300")
    total = np.array([lmp.numpy.extract_fix("wall", 0, 1, k) for k in range(3)])
    lmp.close()
    series = (tmp_path / "mesh.pvd").read_text()
    assert series.count("<DataSet") == 4 and "mesh_300.vtp" in series
    text = (tmp_path / "mesh_300.vtp").read_text()
    assert 'NumberOfPolys="128"' in text and 'NumberOfPoints="384"' in text

    def array(name):
        body = text.split(f'Name="{name}"')[1].split(">", 1)[1].split("</DataArray>")[0]
        return np.array(body.split(), dtype=float)
    points = np.array(text.split("<Points>")[1].split(">", 1)[1].split("</DataArray>")[0].split(),
                      dtype=float).reshape(-1, 3, 3)
    # the floor turned by 0.5 * 300 * 0.002 = 0.3 rad about z
    c, s = math.cos(0.3), math.sin(0.3)
    first = stl.plane(origin=(-4, -4, 0), **FLOORS["grid"])[0]
    assert np.allclose(points[0], first @ np.array([[c, s, 0], [-s, c, 0], [0, 0, 1]]), atol=1e-8)
    force = array("force").reshape(-1, 3)
    assert np.allclose(force.sum(axis=0), total, rtol=1e-7, atol=1e-12)
    loaded = np.flatnonzero(np.abs(force).sum(axis=1))
    assert len(loaded) == 1
    area = array("area")
    assert np.allclose(area, 0.5)
    assert array("pressure")[loaded[0]] == pytest.approx(abs(force[loaded[0], 2]) / 0.5, rel=1e-7)


ONE = """
units lj
atom_style sphere
boundary f f f
region box block -5 5 -5 5 -5 5
create_box 1 box
create_atoms 1 single 0 0 2
set atom * diameter 1.0 density 1.0
"""


def bad_files(tmp_path):
    good = tmp_path / "good.stl"
    stl.write(good, stl.plane((2, 2), (1, 1)))
    short = tmp_path / "short.stl"
    stl.write(short, stl.plane((2, 2), (2, 2)), binary=True)
    short.write_bytes(short.read_bytes()[:-30])
    nan = tmp_path / "nan.stl"
    nan.write_text(good.read_text().replace("vertex 2 0 0", "vertex nan 0 0", 1))
    words = tmp_path / "words.stl"
    words.write_text(good.read_text().replace("outer loop", "outer lop", 1))
    empty = tmp_path / "empty.stl"
    empty.write_text("solid nothing\nendsolid nothing\n")
    flat = tmp_path / "flat.stl"
    stl.write(flat, [((0, 0, 0), (1, 0, 0), (2, 0, 0))])
    inf_bin = tmp_path / "inf.stl"
    inf_bin.write_bytes(b" " * 80 + struct.pack("<I", 1) + struct.pack("<12fH", 0, 0, 1, 0, 0, 0,
                                                                        float("inf"), 0, 0, 0, 1, 0, 0))
    return dict(good=good, short=short, nan=nan, words=words, empty=empty, flat=flat, inf=inf_bin)


@pytest.mark.parametrize("named, args, expected", [
    ("missing", "file {missing} " + LAW, "cannot open it"),
    ("short", "file {short} " + LAW, "binary file cut short: its header announces 8 triangles"),
    ("nan", "file {nan} " + LAW, "line 5: vertex coordinate 'nan' is not a finite number"),
    ("words", "file {words} " + LAW, "line 3: expected 'loop', got 'lop'"),
    ("empty", "file {empty} " + LAW, "the file holds no triangle"),
    ("flat", "file {flat} " + LAW, "none of its 1 triangles has a nonzero area"),
    ("inf", "file {inf} " + LAW, "triangle 1 (of 1): corner 2 has a coordinate that is not finite"),
    (None, LAW, "missing keyword file"),
    (None, "file {good} scale 0 " + LAW, "scale must be > 0, got 0"),
    (None, "file {good} radius -1 " + LAW, "radius must be >= 0, got -1"),
    (None, "file {good} rotate axis 0 0 1 omega 2 " + LAW, "keyword 'rotate' expects: axis AX AY AZ"),
    (None, "file {good} rotate axis 0 0 0 point 0 0 0 omega 1 " + LAW, "rotate axis 0 0 0"),
    (None, "file {good} spin 2 " + LAW, "unknown keyword 'spin'"),
    (None, "file {good} kn 1e4 kt 3e3 damp 0.1", "missing keyword mu"),
    (None, "file {good} velocity 0 0 v_none " + LAW, "variable none does not exist"),
])
def test_bad_mesh_input_is_named(tmp_path, named, args, expected):
    files = bad_files(tmp_path)
    files["missing"] = tmp_path / "missing.stl"
    message = lmp_error(ONE + f"fix w all exadem/wall/mesh {args.format(**files)}\nrun 0\n", tmp_path)
    assert message is not None and "fix w exadem/wall/mesh" in message and expected in message, message
    if named:    # the file is named
        assert f"STL file {files[named]}" in message, message


def test_degenerate_triangles_are_dropped_and_counted(tmp_path):
    path = tmp_path / "some_flat.stl"
    tris = list(stl.plane((2, 2), (2, 2))) + [((0, 0, 0), (1, 0, 0), (2, 0, 0))] * 3
    stl.write(path, tris)
    work = tmp_path / "run"
    work.mkdir()
    run_lmp(ONE + f"fix w all exadem/wall/mesh file {path} {LAW}\nrun 0\n", work)
    log = (work / "log.lammps").read_text()
    assert "3 of its 11 triangles have zero area and are left out" in log
    assert "8 triangles" in log


def test_particle_inside_the_shell_is_named(tmp_path):
    path = tmp_path / "floor.stl"
    stl.write(path, stl.plane((4, 4), (2, 2), origin=(-2, -2, 1.9)))
    message = lmp_error(ONE + f"fix w all exadem/wall/mesh file {path} radius 0.2 {LAW}\nrun 0\n", tmp_path)
    assert message is not None and "atom 1" in message, message


def test_restart_with_another_mesh_is_refused(tmp_path):
    a, b = tmp_path / "a.stl", tmp_path / "b.stl"
    stl.write(a, stl.plane((4, 4), (2, 2), origin=(-2, -2, 0)))
    stl.write(b, stl.plane((4, 4), (3, 3), origin=(-2, -2, 0)))
    work = tmp_path / "run"
    work.mkdir()
    run_lmp(ONE + f"fix w all exadem/wall/mesh file {a} {LAW}\nrun 0\nwrite_restart w.restart\n", work)
    message = lmp_error(f"read_restart w.restart\nfix w all exadem/wall/mesh file {b} {LAW}\nrun 0\n", work)
    assert message is not None and "the restart file's mesh had 8 triangles" in message, message


# A sliding floor much longer than either rank's part of the box: each rank keeps the
# triangles near its subdomain, and chooses them again as the floor moves on (fast, and
# without friction, so that the spheres stay on it).
LONG_FLOOR = """
units           lj
atom_style      sphere
atom_modify     map array
comm_modify     vel yes
boundary        p p f
region          box block 0 40 0 4 -1 5 units box
create_box      1 box
{atoms}set             type 1 diameter 0.5 density 1.0
velocity        all set 0.3 0.2 -0.5
pair_style      exadem/sphere
pair_coeff      1 1 kn 2e4 kt 6e3 mu 0.5 restitution 0.5
neighbor        0.1 bin
neigh_modify    every 1 delay 0
fix             1 all nve/sphere
fix             g all gravity 10.0 vector 0 0 -1
fix             floor all exadem/wall/mesh file {stl} velocity 16.0 0 0 kn 2e4 kt 6e3 mu 0.0 damp 0.3
timestep        5e-4
run             1500
"""


@pytest.mark.parametrize("style", ["plain", pytest.param("kk", marks=pytest.mark.kokkos)])
def test_ranks_keep_the_triangles_near_them(tmp_path, style):
    """On 2 ranks each keeps the triangles near its half of the box (rank 0 the whole
    mesh), chooses them again as the floor slides 12 units along x, and the run is the
    one-rank run, with the plain fix and with exadem/wall/mesh/kk."""
    path = tmp_path / "floor.stl"
    stl.write(path, stl.plane((80.0, 4.0), (160, 8), origin=(-30.0, 0.0, 0.0)))
    # (atom by atom: create_atoms region numbers them rank by rank)
    atoms = "".join(f"create_atoms 1 single {x + 0.5} {y + 0.5} {z} units box\n"
                    for z in (1.0, 2.0) for y in range(4) for x in range(40))
    from test_kokkos import kokkos_args
    states, logs, loads = [], [], []
    for n, extra in ((1, ()), (2, kokkos_args(1) if style == "kk" else ())):
        work = tmp_path / f"ranks{n}{'kk' if extra else ''}"
        work.mkdir()
        run_lmp(LONG_FLOOR.format(stl=path, atoms=atoms) + DUMP.format(n=1500) +
                "dump m all exadem/mesh/vtk 1500 floor.pvd fix floor\nrun 0\n", work, n, extra)
        states.append(read_dump(work / "final.dump"))
        logs.append((work / "log.lammps").read_text())
        text = (work / "floor_1500.vtp").read_text()
        body = text.split('Name="force"')[1].split(">", 1)[1].split("</DataArray>")[0]
        loads.append(np.array(body.split(), dtype=float).reshape(-1, 3))
    assert ("fix floor exadem/wall/mesh/kk:" in logs[1]) == (style == "kk")
    for state, log, load in zip(states[1:], logs[1:], loads[1:]):
        assert max_diff(states[0], state) < 1e-8
        kept = re.findall(r"the ranks keep (\d+) to (\d+) of the 2560 triangles \(chosen (\d+) times\)", log)
        assert kept, log[-2000:]
        fewest, most, chosen = map(int, kept[-1])
        assert most == 2560 and fewest < 0.7 * 2560    # (rank 0's whole mesh; rank 1's part)
        assert chosen >= 2
        # the per-triangle loads, each at its triangle of the whole mesh
        assert np.count_nonzero(np.abs(loads[0]).sum(axis=1)) > 100
        assert np.abs(load - loads[0]).max() <= 1e-8 * np.abs(loads[0]).max()


def test_insertion_beside_a_mesh_the_same_on_two_ranks(tmp_path):
    """fix exadem/insert tests its candidates against the mesh on every rank: each rank
    keeps the triangles near the insertion region as well, and both place the same
    spheres, none of them in the floor."""
    path = tmp_path / "floor.stl"
    stl.write(path, stl.plane((80.0, 4.0), (160, 8), origin=(-30.0, 0.0, 0.0)))
    frames = []
    for n in (1, 2):
        work = tmp_path / f"ranks{n}"
        work.mkdir()
        run_lmp(f"""units lj
atom_style sphere
atom_modify map array
comm_modify vel yes
boundary p p f
region box block 0 40 0 4 -1 5 units box
create_box 1 box
pair_style exadem/sphere
pair_coeff 1 1 kn 2e4 kt 6e3 mu 0.5 restitution 0.5
fix floor all exadem/wall/mesh file {path} kn 2e4 kt 6e3 mu 0.5 restitution 0.5
region feed block 2 12 0 4 -0.6 0.6 units box
fix feed all exadem/insert 1 200 region feed volume_fraction 0.3 types 1 1.0 diameter 0.5 density 1.0 seed 7
dump d all custom 1 final.dump id x y z radius
dump_modify d sort id format float %.17g
run 1
""", work, n)
        frames.append(read_dump(work / "final.dump"))
        if n == 2:
            kept = re.findall(r"the ranks keep (\d+) to (\d+)", (work / "log.lammps").read_text())
            assert kept and int(kept[-1][0]) < 2560
    assert len(frames[0]["id"]) > 50
    for key in ("id", "x", "y", "z"):
        assert np.array_equal(frames[0][key], frames[1][key]), key
    assert (np.abs(frames[0]["z"]) >= frames[0]["radius"] - 1e-12).all()
