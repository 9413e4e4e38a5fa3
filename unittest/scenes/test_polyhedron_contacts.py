# PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
# Copyright (2026) the PKG-EXADEM developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
"""pair exadem/polyhedron against closed forms: a cube at rest on a face (overlap
m g / (4 kn) at its 4 corners, no rotation), sticking and sliding on an incline,
elastic impacts on an edge and a corner conserving energy, damped ones losing it;
1 vs 2 MPI ranks and restart; bad input."""
import math
import sys

import numpy as np
import pytest

from conftest import REPO, commands, error_of, max_diff, new_lammps, read_dump, report, run_lmp

A, R, RHO = 1.0, 0.1, 1.0
VOLUME = A**3 + 6 * A * A * R + 3 * math.pi * A * R * R + 4 / 3 * math.pi * R**3
MASS = RHO * VOLUME
KN = 1e4


def cube_input(z0, law, dt, quat=(1, 0, 0, 0), v=(0, 0, 0), zhi=6, radius=R):
    """A unit cube (type 1) above a frozen 6 x 6 x 1 slab (type 2) whose top is at
    z = 0.5 + radius, both of Minkowski radius radius."""
    return f"""
units lj
atom_style polyhedron
atom_modify map array
boundary p p f
comm_modify vel yes
region box block -4 4 -4 4 -2 {zhi}
create_box 2 box
create_atoms 2 single 0 0 0
create_atoms 1 single 0.3 0.2 {z0}
exadem/shape 1 cube {A} radius {radius} density {RHO}
exadem/shape 2 box 6 6 1 radius {radius} density 1.0
exadem/orient all quat 1 0 0 0
group floor type 2
group cube type 1
exadem/orient cube quat {quat[0]} {quat[1]} {quat[2]} {quat[3]}
velocity cube set {v[0]} {v[1]} {v[2]}
pair_style exadem/polyhedron
pair_coeff * * {law}
neighbor 0.2 bin
fix frz floor freeze
fix 1 cube nve/polyhedron
compute q all property/atom qw qi qj qk
thermo_modify norm no
timestep {dt}
"""


def cube_on_floor(z0, law, dt, quat=(1, 0, 0, 0), v=(0, 0, 0), w=(0, 0, 0), gravity=None, zhi=6,
                  radius=R):
    """cube_input's scene in this process, with a spin w and a gravity (g, direction)."""
    lmp = new_lammps()
    commands(lmp, cube_input(z0, law, dt, quat, v, zhi, radius))
    if any(w):
        inertia = MASS * (A**2 / 6)  # only used to set a spin; the value need not be exact
        lmp.command(f"set atom 2 angmom {w[0] * inertia} {w[1] * inertia} {w[2] * inertia}")
    if gravity is not None:
        lmp.command(f"fix g cube gravity {gravity[0]} vector {gravity[1]} {gravity[2]} {gravity[3]}")
    return lmp


def tc_of(kn=KN):
    return math.pi / math.sqrt(kn / MASS)


def test_cube_rests_on_its_face_with_the_analytic_overlap():
    g = 1.0
    top = 0.5 + R    # of the slab's rounded body
    lmp = cube_on_floor(top + R + A / 2 + 0.005, f"kn {KN} kt {KN * 2 / 7} mu 0.5 damp 0.5",
                        tc_of() / 50, gravity=(g, 0, 0, -1))
    lmp.command("compute fc all exadem/feature/counts")
    lmp.command("thermo_style custom step c_fc[1] c_fc[2] c_fc[3] c_fc[4] c_fc[5] c_fc[6]")
    lmp.command("run 30000")
    counts = [lmp.numpy.extract_compute("fc", 0, 1)[k] for k in range(5)]
    deepest = lmp.numpy.extract_compute("fc", 0, 1)[5]
    x = lmp.numpy.extract_atom("x")[1].copy()
    v = lmp.numpy.extract_atom("v")[1].copy()
    w = lmp.numpy.extract_atom("omega")[1].copy()
    q = lmp.numpy.extract_compute("q", 1, 2)[1].copy()
    lmp.close()
    overlap = (top + R + A / 2) - x[2]
    expected = MASS * g / (4 * KN)
    report(f"cube on a face: overlap {overlap:.6e}, m g / (4 kn) = {expected:.6e}")
    assert abs(overlap / expected - 1) < 1e-6
    assert np.abs(v).max() < 1e-9 and np.abs(w).max() < 1e-9
    assert abs(x[0] - 0.3) < 1e-9 and abs(x[1] - 0.2) < 1e-9
    assert abs(abs(q[0]) - 1) < 1e-12    # no spurious rotation
    assert counts == [0, 0, 4, 0, 1]    # its 4 bottom corners over the slab's face: one pair
    assert abs(deepest / (expected / (2 * R)) - 1) < 1e-6    # of the two roundings


@pytest.mark.parametrize("fraction", [0.5, 0.95])
def test_contacts_deeper_than_the_rounding_allows_are_warned_of(tmp_path, fraction):
    """The cube at rest under a gravity that presses it in by the given fraction of the
    two roundings (m g / (4 kn) = fraction 2 R): beyond 0.9 the pair style warns, once,
    with the fraction reached."""
    g = fraction * 2 * R * 4 * KN / MASS
    top = 0.5 + R
    script = cube_input(top + R + A / 2, f"kn {KN} kt {KN * 2 / 7} mu 0.5 damp 0.5", tc_of() / 50)
    script += (f"fix g cube gravity {g} vector 0 0 -1\n"
               "neigh_modify every 200 delay 0 check no\n"    # (the check is at the builds)
               "run 20000\n")
    log = run_lmp(script, tmp_path)
    warnings = [line for line in log.splitlines() if "roundings" in line]
    report(f"cube pressed in by {fraction} of the roundings: {warnings}")
    if fraction < 0.9:
        assert not warnings
    else:
        assert len(warnings) == 1 and "WARNING" in warnings[0]
        reached = float(warnings[0].split("overlapped by ")[1].split()[0])
        assert 0.9 < reached < 1.0    # (the fall overshoots the rest a little)


def incline(theta_deg, mu):
    """Mean downslope acceleration of the cube on the slab, gravity tilted by theta."""
    th = math.radians(theta_deg)
    top = 0.5 + R
    dt = tc_of() / 50
    z0 = top + R + A / 2 - MASS * math.cos(th) / (4 * KN)
    lmp = cube_on_floor(z0, f"kn {KN} kt {KN * 2 / 7} mu {mu} damp 0.5", dt,
                        gravity=(1.0, math.sin(th), 0, -math.cos(th)))
    n = int(round(0.5 / dt))
    lmp.command(f"run {n}")
    v1 = lmp.numpy.extract_atom("v")[1][0]
    lmp.command(f"run {n}")
    v2 = lmp.numpy.extract_atom("v")[1][0]
    w = lmp.numpy.extract_atom("omega")[1].copy()
    lmp.close()
    return (v2 - v1) / (n * dt), math.sin(th), math.cos(th), w


@pytest.mark.parametrize("theta", [20, 35])
def test_cube_sticks_below_atan_mu_and_slides_above(theta):
    mu = 0.5    # atan(0.5) = 26.6 degrees
    a, s, c, w = incline(theta, mu)
    if s / c <= mu:
        assert abs(a) < 1e-4, a
    else:
        assert abs(a / (s - mu * c) - 1) < 5e-3, (a, s - mu * c)
    report(f"cube on an incline at {theta} deg (mu {mu}): a = {a:.5g}, "
           f"expected {0 if s / c <= mu else s - mu * c:.5g}")


def drop(quat, e_law, v=1.0, steps_per_tc=60):
    """A cube dropped at speed v onto the slab in a given orientation; returns the
    energies before and after the impact (no gravity)."""
    top = 0.5 + R
    dt = tc_of() / steps_per_tc
    lmp = cube_on_floor(top + 1.2, e_law, dt, quat=quat, v=(0, 0, -v))
    lmp.command("variable e equal ke")
    lmp.command("run 0")
    e0 = lmp.extract_variable("e")
    lmp.command(f"run {int(round(3.0 / v / dt))}")
    e1 = lmp.extract_variable("e")
    x = lmp.numpy.extract_atom("x")[1].copy()
    lmp.close()
    return e0, e1, x


# the corner down: the body diagonal along z; the edge down: 45 degrees about x
CORNER = (0.8880738339771153, 0.3250575836718682, -0.3250575836718682, 0.0)
EDGE = (math.cos(math.pi / 8), math.sin(math.pi / 8), 0.0, 0.0)


@pytest.mark.parametrize("name, quat", [("edge", EDGE), ("corner", CORNER)])
def test_impacts_on_an_edge_or_a_corner(name, quat):
    """No damping, no friction: kinetic energy (translation and rotation) is the
    same after the impact; damped and frictional, it falls, and the cube rebounds."""
    e0, e1, x = drop(quat, f"kn {KN} kt 0 mu 0 damp 0")
    report(f"elastic impact on a cube's {name}: KE after/before = {e1 / e0:.6f}")
    assert abs(e1 / e0 - 1) < 2e-3
    e0, e1, x = drop(quat, f"kn {KN} kt {KN * 2 / 7} mu 0.5 restitution 0.5")
    assert 0.02 < e1 / e0 < 0.9, e1 / e0
    assert x[2] > 0.5 + R + A    # rebounded and left


SCENE = """
units           lj
atom_style      polyhedron
atom_modify     map array
boundary        p p f
newton          {newton}
comm_modify     vel yes
comm_style      {comm_style}
region          box block 0 6 0 6 -1 9
create_box      3 box
lattice         sc 0.2962962962962963
region          bed block 0 6 0 6 0.95 8.5 units box
create_atoms    1 region bed
set             type 1 type/fraction 2 0.5 4021
exadem/shape    1 octahedron 0.8 radius 0.08 density 1.0
exadem/shape    2 {grain2}
exadem/shape    3 box 6 6 0.4 radius 0.05 density 1.0
create_atoms    3 single 3 3 0 units box
group           floor type 3
group           grains subtract all floor
exadem/orient   grains random 991
velocity        grains create 1.0 4112 loop geom
pair_style      exadem/polyhedron max_contacts 12 {margin}
{coeffs}neighbor        0.2 bin
neigh_modify    every 1 delay 0
fix             frz floor freeze
fix             1 grains nve/polyhedron
fix             g grains gravity 5.0 vector 0 0 -1
compute         q all property/atom qw qi qj qk
timestep        5e-4
{balance}
"""
DUMP = ("dump d all custom {n} final.dump id xu yu zu vx vy vz c_q[1] c_q[2] c_q[3] c_q[4] "
        "omegax omegay omegaz\ndump_modify d sort id format float %.16e\n")
KEYS = ("xu", "yu", "zu", "vx", "vz", "c_q[1]", "c_q[2]", "c_q[4]", "omegax", "omegaz")


LINEAR = """pair_coeff      * * kn 2e4 kt 6e3 mu 0.5 restitution 0.5
pair_coeff      1 2 kn 3e4 kt 8e3 mu 0.4 damp 0.3
"""
# Hertz-Mindlin of about the linear stiffness at the bed's overlaps, two materials
HERTZ = """pair_coeff      * * hertz E 3e6 nu 0.3 mu 0.5 restitution 0.5
pair_coeff      1 2 hertz E 3e6 5e6 nu 0.3 0.25 mu 0.4 damp 0.3 tangential incremental
"""


def bed(tmp_path, name, nprocs, newton="off", split=False, tiled=False, margin="",
        grain2="cube 0.6 radius 0.06 density 2.0", coeffs=LINEAR):
    work = tmp_path / name
    work.mkdir()
    scene = SCENE.format(newton=newton, comm_style="tiled" if tiled else "brick",
                         balance="fix lb all balance 100 1.0 rcb" if tiled else "", margin=margin,
                         grain2=grain2, coeffs=coeffs)
    if not split:
        run_lmp(scene + DUMP.format(n=900) + "run 900\n", work, nprocs)
    else:
        run_lmp(scene + "run 450\nwrite_restart half.restart\n", work, nprocs)
        run_lmp("read_restart half.restart\ncomm_modify vel yes\nneighbor 0.2 bin\n"
                "neigh_modify every 1 delay 0\ngroup floor type 3\ngroup grains subtract all floor\n"
                "fix frz floor freeze\nfix 1 grains nve/polyhedron\nfix g grains gravity 5.0 vector 0 0 -1\n"
                "compute q all property/atom qw qi qj qk\n" + DUMP.format(n=450) + "run 450\n",
                work, nprocs)
    return read_dump(work / "final.dump")


def test_bed_ranks_newton_and_restart(tmp_path):
    """Over 900 steps. The bed is chaotic, and a feature contact that changes kind
    (a vertex leaving a face for its edge) starts a new tangential spring, so a
    round-off difference decides a step earlier or later: longer runs part at the
    1e-5 level for that reason alone (measured: identical to round-off up to step
    1000, 2e-5 apart at 1200)."""
    one = bed(tmp_path, "one", 1)
    assert one["zu"].min() < 0.2 + 0.05 + 0.6    # grains reached the floor: contacts in use
    assert max_diff(one, bed(tmp_path, "two", 2), KEYS) < 1e-8
    assert max_diff(one, bed(tmp_path, "newton", 2, newton="on"), KEYS) < 1e-8
    assert max_diff(one, bed(tmp_path, "rcb", 2, tiled=True), KEYS) < 1e-8
    assert max_diff(one, bed(tmp_path, "split", 2, split=True), KEYS) < 1e-8


def test_hertz_bed_ranks_newton_and_restart(tmp_path):
    """The bed with Hertz-Mindlin feature contacts: 1 and 2 ranks, newton on, tiled with
    RCB and a restart give the same trajectories (the linear law's bed differs: the law
    is in use)."""
    one = bed(tmp_path, "one", 1, coeffs=HERTZ)
    assert one["zu"].min() < 0.2 + 0.05 + 0.6
    assert max_diff(one, bed(tmp_path, "two", 2, coeffs=HERTZ), KEYS) < 1e-8
    assert max_diff(one, bed(tmp_path, "newton", 2, newton="on", coeffs=HERTZ), KEYS) < 1e-8
    assert max_diff(one, bed(tmp_path, "rcb", 2, tiled=True, coeffs=HERTZ), KEYS) < 1e-8
    assert max_diff(one, bed(tmp_path, "split", 2, split=True, coeffs=HERTZ), KEYS) < 1e-8
    assert max_diff(one, bed(tmp_path, "linear", 1), KEYS) > 1e-4    # (the law is in use)


# ExaDEM's own law between the grains, the package's on the floor
EXADEM_LAW = """pair_coeff      * * kn 2e4 kt 6e3 mu 0.5 damp 0.5 exadem_law
pair_coeff      1 2 kn 3e4 kt 8e3 mu 0.4 damp 0.3 exadem_law
pair_coeff      * 3 kn 2e4 kt 6e3 mu 0.5 restitution 0.5
"""


def test_exadem_law_bed_ranks_and_restart(tmp_path):
    """The bed with ExaDEM's law on the grains' feature contacts: 1 and 2 ranks and a
    restart give the same trajectories, other than the package's law's."""
    one = bed(tmp_path, "one", 1, coeffs=EXADEM_LAW)
    assert one["zu"].min() < 0.2 + 0.05 + 0.6
    assert max_diff(one, bed(tmp_path, "two", 2, newton="on", coeffs=EXADEM_LAW), KEYS) < 1e-8
    assert max_diff(one, bed(tmp_path, "split", 2, split=True, coeffs=EXADEM_LAW), KEYS) < 1e-8
    assert max_diff(one, bed(tmp_path, "linear", 1), KEYS) > 1e-4    # (the law is in use)


def test_exadem_features_bed_ranks_and_restart(tmp_path):
    """The bed with ExaDEM's feature pairs (features exadem): 1 and 2 ranks and a restart
    (which keeps the rule: the continued run gives no pair_style) give the same
    trajectories, other than the default rule's."""
    rule = "max_contacts 32 features exadem"
    one = bed(tmp_path, "one", 1, margin=rule)
    assert one["zu"].min() < 0.2 + 0.05 + 0.6
    assert max_diff(one, bed(tmp_path, "two", 2, newton="on", margin=rule), KEYS) < 1e-8
    assert max_diff(one, bed(tmp_path, "split", 2, split=True, margin=rule), KEYS) < 1e-8
    assert max_diff(one, bed(tmp_path, "closest", 1), KEYS) > 1e-4    # (the rule is in use)


def test_bed_with_candidates_kept_or_not(tmp_path):
    """Feature pairs kept between steps within a margin of motion (the default: a tenth
    of the skin, 0.02 here) find the contacts that testing every feature pair at every
    step finds: the same trajectories to round-off, on 1 and 2 ranks (ghost images
    across the periodic sides), with a margin of 0.1 (half the skin) too."""
    full = bed(tmp_path, "full", 1, margin="feature_margin 0")
    assert full["zu"].min() < 0.2 + 0.05 + 0.6
    assert max_diff(full, bed(tmp_path, "kept", 1), KEYS) < 1e-8
    assert max_diff(full, bed(tmp_path, "kept2", 2, newton="on"), KEYS) < 1e-8
    assert max_diff(full, bed(tmp_path, "wide", 2, margin="feature_margin 0.1"), KEYS) < 1e-8


def test_bed_of_spheres_and_octahedra_with_candidates_kept_or_not(tmp_path):
    """Two spheres (one-vertex shapes) are tested without a list, a sphere and an
    octahedron or the floor with one: the same trajectories as testing every feature
    pair, on 1 and 2 ranks."""
    spheres = "sphere radius 0.35 density 2.0"
    full = bed(tmp_path, "full", 1, margin="feature_margin 0", grain2=spheres)
    assert full["zu"].min() < 0.2 + 0.05 + 0.6
    assert max_diff(full, bed(tmp_path, "kept", 1, grain2=spheres), KEYS) < 1e-8
    assert max_diff(full, bed(tmp_path, "kept2", 2, newton="on", grain2=spheres), KEYS) < 1e-8


def hull_of_50_points(tmp_path):
    """A rounded grain of 50 vertices on a sphere, 144 edges and 96 faces: more than
    the one-word candidate lists name (64)."""
    sys.path.insert(0, str(REPO / "python"))
    from exadem.polyhedron_bulk import sphere_points
    from exadem.shapes import hull_shape, write_shp

    s = hull_shape(0.32 * sphere_points(50), 0.05, name="hull50")
    assert (s.nv, s.ne, s.nf) == (50, 144, 96)
    write_shp([s], tmp_path / "hull50.shp")
    return f"file {tmp_path / 'hull50.shp'} density 2.0"


def test_bed_of_many_vertex_grains_with_candidates_kept_or_not(tmp_path):
    """Grains of 50 vertices among the octahedra: their pairs' candidate lists take two
    words a candidate and lack the screens of bits; they find what testing every feature
    pair at every step finds, on 1 and 2 ranks."""
    grain = hull_of_50_points(tmp_path)
    full = bed(tmp_path, "full", 1, margin="feature_margin 0", grain2=grain)
    assert full["zu"].min() < 0.2 + 0.05 + 0.6
    assert max_diff(full, bed(tmp_path, "kept", 1, grain2=grain), KEYS) < 1e-8
    assert max_diff(full, bed(tmp_path, "kept2", 2, newton="on", grain2=grain), KEYS) < 1e-8
    assert max_diff(full, bed(tmp_path, "cubes", 1), KEYS) > 1e-4    # (the grains are in use)


BOX = "units lj\natom_style polyhedron\nregion box block -5 5 -5 5 -5 5\ncreate_box 1 box\n"


@pytest.mark.parametrize("text, expected", [
    ("exadem/shape 1 cube 1 radius 0\ncreate_atoms 1 single 0 0 0\npair_style exadem/polyhedron\n"
     "pair_coeff * * kn 1e4 kt 1e3 mu 0.5 damp 0.1\ncomm_modify vel yes\nrun 0", "has Minkowski radius 0"),
    ("exadem/shape 1 cube 1 radius 0.1\ncreate_atoms 1 single 0 0 0\npair_style exadem/polyhedron\n"
     "pair_coeff * * kn 1e4 kt 1e3 mu 0.5 damp 0.1 rolling 1 0.1\ncomm_modify vel yes\nrun 0",
     "rolling resistance (types 1 1) is for spheres"),
    ("pair_style exadem/polyhedron max_contacts 0", "max_contacts must be in [1, 256]"),
    ("pair_style exadem/polyhedron feature_margin -0.1", "feature_margin must be >= 0"),
    ("pair_style exadem/polyhedron 3", "unknown argument '3'"),
    ("pair_style exadem/polyhedron features all", "features must be 'closest'"),
    ("pair_style exadem/polyhedron features", "unknown argument 'features'"),
])
def test_bad_polyhedron_input_is_named(text, expected):
    msg = error_of(BOX + text + "\n")
    assert msg is not None and expected in msg, msg


def test_polyhedron_pair_needs_the_atom_style():
    msg = error_of("units lj\natom_style sphere\nregion box block 0 1 0 1 0 1\ncreate_box 1 box\n"
                   "pair_style exadem/polyhedron\n")
    assert msg is not None and "requires atom_style polyhedron, not sphere" in msg, msg


def test_too_many_feature_contacts_is_an_error():
    """Two cubes face on face, offset: more feature contacts than max_contacts 2 allows."""
    msg = error_of(BOX + "exadem/shape 1 cube 1 radius 0.1\ncreate_atoms 1 single 0 0 0\n"
                   "create_atoms 1 single 0.3 0.2 1.19\ncomm_modify vel yes\n"
                   "pair_style exadem/polyhedron max_contacts 2\n"
                   "pair_coeff * * kn 1e4 kt 1e3 mu 0.5 damp 0.1\nfix 1 all nve/polyhedron\nrun 1\n")
    assert msg is not None and "4 feature contacts > max_contacts 2" in msg, msg


def test_cube_rests_on_a_plane_wall():
    """The walls touch polyhedra with the balls at their vertices: a cube on the
    plane z = 0 rests on its 4 corners, overlap m g / (4 kn), and weighs m g on it."""
    lmp = new_lammps()
    commands(lmp, f"""
units lj
atom_style polyhedron
atom_modify map array
boundary p p f
region box block -3 3 -3 3 -1 5
create_box 1 box
create_atoms 1 single 0 0 {A / 2 + R + 0.003}
exadem/shape 1 cube {A} radius {R} density {RHO}
exadem/orient all quat 1 0 0 0
fix 1 all nve/polyhedron
fix g all gravity 1.0 vector 0 0 -1
fix w all exadem/wall/plane point 0 0 0 normal 0 0 1 kn {KN} kt {KN * 2 / 7} mu 0.5 damp 0.5
timestep {tc_of() / 50}
run 30000
""")
    z = lmp.numpy.extract_atom("x")[0][2]
    w = lmp.numpy.extract_atom("omega")[0].copy()
    load = lmp.numpy.extract_fix("w", 0, 1, 2)
    lmp.close()
    expected = MASS * 1.0 / (4 * KN)
    assert abs((A / 2 + R - z) / expected - 1) < 1e-6
    assert np.abs(w).max() < 1e-9
    assert abs(load / -MASS - 1) < 1e-9


DRUM = """
units           lj
atom_style      polyhedron
atom_modify     map array
boundary        f f f
newton          {newton}
comm_modify     vel yes
region          box block -3.5 3.5 -0.5 5 -3.5 3.5
create_box      1 box
lattice         sc 0.2962962962962963
region          fill cylinder y 0 0 2.4 0.7 3.8 units box
create_atoms    1 region fill
exadem/shape    1 file {shapes}/octahedron.shp scale 1.5 recompute density 1.0
exadem/orient   all random 313
velocity        all create 1.0 871 loop geom
pair_style      exadem/polyhedron
pair_coeff      1 1 kn 2e4 kt 6e3 mu 0.5 restitution 0.5
neighbor        0.2 bin
neigh_modify    every 1 delay 0
"""
DRUM_RUN = """
fix             1 all nve/polyhedron
fix             g all gravity 20.0 vector 0 0 -1
fix             drum all exadem/wall/cylinder axis y center 0 0 0 radius 3.2 omega 1.0 caps 0.8 3.7 kn 2e4 kt 6e3 mu 0.6 damp 0.3
compute         q all property/atom qw qi qj qk
timestep        4e-4
"""


def drum(tmp_path, name, nprocs, newton="off", split=False):
    work = tmp_path / name
    work.mkdir()
    head = DRUM.format(newton=newton, shapes=REPO / "examples" / "shapes")
    if not split:
        run_lmp(head + DRUM_RUN + DUMP.format(n=1000) + "run 1000\n", work, nprocs)
    else:
        run_lmp(head + DRUM_RUN + "run 500\nwrite_restart half.restart\n", work, nprocs)
        run_lmp("read_restart half.restart\ncomm_modify vel yes\nneighbor 0.2 bin\n"
                "neigh_modify every 1 delay 0\n" + DRUM_RUN + DUMP.format(n=500) + "run 500\n", work, nprocs)
    return read_dump(work / "final.dump")


def test_octahedra_drum_ranks_and_restart(tmp_path):
    one = drum(tmp_path, "one", 1)
    # octahedra on the mantle (bounding radius 0.43 x 1.5 = 0.64) and on the caps
    assert len(one["xu"]) == 18
    assert np.hypot(one["xu"], one["zu"]).max() > 3.2 - 0.65
    assert one["yu"].min() < 0.8 + 0.64 and one["yu"].max() > 3.7 - 0.64
    assert max_diff(one, drum(tmp_path, "two", 2), KEYS) < 1e-8
    assert max_diff(one, drum(tmp_path, "newton", 2, newton="on"), KEYS) < 1e-8
    assert max_diff(one, drum(tmp_path, "split", 2, split=True), KEYS) < 1e-8


@pytest.mark.parametrize("pull", [0.0, 0.9, 1.1])
def test_cohesive_cube_holds_with_four_corners(pull):
    """Cohesion FC at each feature contact: a cube on a cohesive slab sits at the
    overlap (4 FC - F) / (4 kn) at its 4 corners under a pull F away from the slab
    (here F = pull x 4 FC, ramped), and comes off when F > 4 FC."""
    fc, dncut = 2.0, 0.05
    top = 0.5 + R
    lmp = cube_on_floor(top + R + A / 2, f"kn {KN} kt {KN * 2 / 7} mu 0.5 damp 0.7 cohesion {fc} {dncut}",
                        tc_of() / 50, zhi=1000)
    force = pull * 4 * fc
    commands(lmp, f"""
variable f equal {force}*ramp(0,1)
fix up cube addforce 0 0 v_f
run 30000 start 0 stop 30000
unfix up
fix up cube addforce 0 0 {force}
run {10000 if pull < 1 else 300}
""")
    z = lmp.numpy.extract_atom("x")[1][2]
    w = lmp.numpy.extract_atom("omega")[1].copy()
    lmp.close()
    gap = z - (top + R + A / 2)
    if pull < 1:
        assert abs(-gap / ((4 * fc - force) / (4 * KN)) - 1) < 1e-4, gap
        assert np.abs(w).max() < 1e-8
    else:
        assert gap > dncut, gap


def test_sphere_pair_refuses_polyhedra():
    msg = error_of(BOX + "pair_style exadem/sphere\n")
    assert msg is not None and "for atom_style polyhedron use pair_style exadem/polyhedron" in msg, msg


def test_post_refuses_polyhedra():
    msg = error_of(BOX + "exadem/shape 1 cube 1 radius 0.1\ncreate_atoms 1 single 3 0 0\n"
                   "fix d all exadem/wall/cylinder axis z center 0 0 0 radius 1 outside "
                   "kn 1e4 kt 1e3 mu 0.5 damp 0.1\nrun 0\n")
    assert msg is not None and "outside (a post) is for spheres" in msg, msg


def test_a_rank_without_atoms(tmp_path):
    """Two ranks, all the particles in one's half of the box: the empty rank takes part
    in every collective call (feature counts, walls, dump)."""
    run_lmp("units lj\natom_style polyhedron\natom_modify map array\nboundary f f f\n"
            "comm_modify vel yes\nprocessors 2 1 1\nregion box block -4 4 -2 2 -2 4\ncreate_box 1 box\n"
            "exadem/shape 1 cube 1 radius 0.1 density 1.0\ncreate_atoms 1 single -2 0 0\n"
            "create_atoms 1 single -2 0 1.19\npair_style exadem/polyhedron\n"
            "pair_coeff * * kn 1e4 kt 2857 mu 0.5 damp 0.5\nfix 1 all nve/polyhedron\n"
            "fix g all gravity 1.0 vector 0 0 -1\n"
            "fix w all exadem/wall/plane point 0 0 -0.61 normal 0 0 1 kn 1e4 kt 2857 mu 0.5 damp 0.5\n"
            "compute fc all exadem/feature/counts\nthermo_style custom step c_fc[3] f_w[3]\nthermo 10\n"
            "dump v all exadem/vtk 50 cubes.pvd\ntimestep 1e-3\nrun 100\n", tmp_path, 2)
    assert (tmp_path / "cubes_100.vtp").exists()


def octahedron_pairs(n, seed):
    """n pairs of ExaDEM's octahedron (radius 0.1, bounding radius 0.43), each far from
    the others, at random orientations and center distances where the rounded shells
    may overlap: positions and quaternions (w x y z)."""
    rng = np.random.default_rng(seed)
    x, q = [], []
    for k in range(n):
        origin = np.array([3.0 * (k % 10), 3.0 * (k // 10), 0.0])
        u = rng.normal(size=3)
        d = rng.uniform(0.45, 0.85)
        x += [origin, origin + d * u / np.linalg.norm(u)]
        for _ in range(2):
            r = rng.normal(size=4)
            q.append(r / np.linalg.norm(r))
    return np.array(x), np.array(q)


@pytest.mark.parametrize("rule", ["closest", "exadem"])
def test_feature_counts_match_an_independent_census(rule):
    """200 pairs of octahedra at random: the feature contacts the pair style counts by
    kind, under each rule, equal those of python/exadem/contact_census.py (numpy, its
    own geometry, closest points found by trying every feature): the default rule each
    vertex against its closest point of the other core and the edge pairs at a local
    minimum of their distance, features exadem ExaDEM 1.2's feature pairs. ExaDEM's rule
    counts more; the census says how many of its contacts are no local minimum of the
    distance between the two core surfaces."""
    sys.path.insert(0, str(REPO / "python"))
    from exadem.contact_census import census
    from exadem.shapes import read_shp

    shape_file = REPO / "examples" / "shapes" / "octahedron.shp"
    x, q = octahedron_pairs(200, 2026)
    lmp = new_lammps()
    commands(lmp, f"""
units lj
atom_style polyhedron
atom_modify map array
boundary f f f
comm_modify vel yes
region box block -2 31 -2 61 -3 3
create_box 1 box
exadem/shape 1 file {shape_file} density 1.0
pair_style exadem/polyhedron max_contacts 64 features {rule}
pair_coeff * * kn 1e4 kt 1e4 mu 0.3 damp 0.5
compute fc all exadem/feature/counts
timestep 1e-4
""")
    for k, (xk, qk) in enumerate(zip(x, q)):
        lmp.command(f"create_atoms 1 single {xk[0]:.17g} {xk[1]:.17g} {xk[2]:.17g} units box")
        lmp.command(f"group one id {k + 1}")
        lmp.command(f"exadem/orient one quat {qk[0]:.17g} {qk[1]:.17g} {qk[2]:.17g} {qk[3]:.17g}")
        lmp.command("group one delete")
    lmp.command("run 0")
    counts = np.array([lmp.numpy.extract_compute("fc", 0, 1)[k] for k in range(4)])
    bodies_in_contact = lmp.numpy.extract_compute("fc", 0, 1)[4]
    lmp.close()
    ref = census(x, q, read_shp(shape_file)[0])
    expected = ref["closest"] if rule == "closest" else ref["exadem"]
    report(f"features {rule}: pair style {counts.astype(int).tolist()}, census {expected.tolist()} "
           f"(VV VE VF EE); ExaDEM's not surface minima {ref['spurious'].tolist()}, "
           f"{ref['pairs']} pairs in contact")
    assert ref["pairs"] > 100 and expected.sum() > ref["pairs"]
    assert counts.tolist() == expected.tolist()
    # one pair of bodies however many feature contacts (a pair whose cores cross deeply
    # may have contacts by one rule only)
    assert bodies_in_contact == ref[f"pairs_{rule}"]
    # every local minimum is a contact under both rules: ExaDEM's adds the pairs that
    # are none, the vertices' rule the corners of overlapping faces
    assert (ref["exadem"] - ref["spurious"] == ref["minima"]).all()
    assert (ref["minima"] <= ref["closest"]).all() and (ref["closest"] <= ref["exadem"]).all()
