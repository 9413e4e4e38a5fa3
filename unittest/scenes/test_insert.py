# PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
# Copyright (2026) the PKG-EXADEM developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
"""fix exadem/insert: a box filled to a volume fraction (reached, no overlap at insertion:
spheres from their distances, polyhedra by an independent convex-hull distance),
orientations uniform and sizes as asked (Kolmogorov-Smirnov), the same particles on
1 and 2 ranks (brick and tiled) and after a restart, a rate, walls kept clear, scaled
bodies' mass, inertia and contacts; bad input."""
import math

import numpy as np
import pytest

from conftest import commands, error_of, new_lammps, read_dump, report, run_lmp
import convex

A_CUBE, A_OCTA, R = 1.0, 1.2, 0.1
V_CUBE = convex.rounded_cube_volume(A_CUBE, R)
V_OCTA = convex.rounded_octahedron_volume(A_OCTA, R)
L = 13.0    # the box region's edge
DUMP_COLS = "id type x y z c_p[1] c_p[2] c_p[3] c_p[4] c_p[5] mass radius"


def polyhedra_scene(insert, run="run 1", box=L, extra="", boundary="p p p"):
    """Cubes (type 1) and octahedra (type 2) of radius R inserted into the block 0..box,
    no pair style, no motion: the particles as the fix placed them. The simulation box
    is the block along periodic dimensions, one wider on each side along fixed ones."""
    lo_hi = " ".join(f"0 {box}" if b == "p" else f"-1 {box + 1}" for b in boundary.split())
    return f"""
units lj
atom_style polyhedron
atom_modify map array
boundary {boundary}
comm_modify vel yes
region box block {lo_hi}
create_box 2 box
exadem/shape 1 cube {A_CUBE} radius {R} density 2.0
exadem/shape 2 octahedron {A_OCTA} radius {R} density 3.0
region fill block 0 {box} 0 {box} 0 {box}
{extra}
fix ins all exadem/insert {insert}
compute p all property/atom qw qi qj qk scale
thermo_style custom step atoms f_ins[1] f_ins[2] f_ins[3]
dump d all custom 1 final.dump {DUMP_COLS}
dump_modify d sort id format float %.17g
{run}
"""


def bodies(frame):
    """(type, x, quat, scale) of a dumped frame."""
    x = np.stack([frame["x"], frame["y"], frame["z"]], axis=1)
    q = np.stack([frame[f"c_p[{k}]"] for k in range(1, 5)], axis=1)
    return frame["type"].astype(int), x, q, frame["c_p[5]"]


def core_vertices(t, x, q, s):
    base = convex.regular_cube(A_CUBE) if t == 1 else convex.regular_octahedron(A_OCTA)
    return x + (s * base) @ convex.quat_to_matrix(q).T


def assert_no_overlap(types, x, q, s, period):
    """Every pair whose bounding spheres meet (nearest periodic images in a box of edge
    period) is certified apart by a separating plane at least the sum of the radii away
    (the gap); returns the pairs tested and the smallest gap."""
    bound = {1: math.sqrt(3) / 2 * A_CUBE + R, 2: A_OCTA / math.sqrt(2) + R}
    rb = np.array([bound[t] for t in types]) * s
    tested, smallest = 0, math.inf
    for i in range(len(x)):
        sep = x[i + 1:] - x[i]
        sep -= period * np.round(sep / period)
        d = np.linalg.norm(sep, axis=1)
        for j in np.nonzero(d < rb[i + 1:] + rb[i])[0] + i + 1:
            xj = x[i] + sep[j - i - 1]
            reach = R * (s[i] + s[j])
            lower, upper = convex.hull_distance_bounds(core_vertices(types[i], x[i], q[i], s[i]),
                                                       core_vertices(types[j], xj, q[j], s[j]),
                                                       threshold=reach)
            gap = lower - reach
            assert gap > -1e-9, f"bodies {i + 1} and {j + 1} overlap: cores {lower:.6g}..{upper:.6g} apart"
            tested += 1
            smallest = min(smallest, gap)
    return tested, smallest


@pytest.fixture(scope="module")
def filled(tmp_path_factory):
    """Cubes and octahedra filling a periodic box to 0.3 (near the end, random
    sequential insertion needs many attempts: the jamming fraction of cubes is 0.36)."""
    work = tmp_path_factory.mktemp("filled")
    log = run_lmp(polyhedra_scene("1 100000 region fill volume_fraction 0.3 types 1 0.5 2 0.5 "
                                  "orient random 77 seed 4321 attempts 100000"), work)
    return read_dump(work / "final.dump"), log


@pytest.fixture(scope="module")
def sized(tmp_path_factory):
    """Sizes uniform within 0.8..1.2, to a fraction of 0.2."""
    work = tmp_path_factory.mktemp("sized")
    log = run_lmp(polyhedra_scene("1 100000 region fill volume_fraction 0.2 types 1 0.5 2 0.5 "
                                  "scale uniform 0.8 1.2 orient random 78 seed 1234 attempts 20000"),
                  work)
    return read_dump(work / "final.dump"), log


def test_volume_fraction_reached_without_overlap(filled):
    frame, log = filled
    types, x, q, s = bodies(frame)
    volume = np.where(types == 1, V_CUBE, V_OCTA) * s**3
    phi = volume.sum() / L**3
    tested, gap = assert_no_overlap(types, x, q, s, L)
    report(f"exadem/insert: {len(x)} cubes and octahedra, volume fraction {phi:.4f} (asked 0.3), "
           f"{tested} pairs within bounding spheres certified apart, smallest gap {gap:.3g}")
    assert abs(phi - 0.3) < 0.01
    assert tested > len(x)    # the test saw close pairs
    assert np.all(x >= 0) and np.all(x < L)


def test_orientations_uniform(filled):
    """For uniform rotations each turned axis is uniform on the sphere (its z component
    uniform in -1..1) and the rotation angle has the cdf (t - sin t) / pi."""
    frame, _ = filled
    _, _, q, _ = bodies(frame)
    n = len(q)
    assert np.allclose(np.linalg.norm(q, axis=1), 1.0, atol=1e-12)
    for axis in range(3):
        z = np.array([convex.quat_to_matrix(qi)[2, axis] for qi in q])
        d = convex.ks_statistic(z, lambda v: (v + 1) / 2)
        assert d < convex.ks_critical(n), f"axis {axis}: KS distance {d:.4f} of {n}"
    angle = 2 * np.arccos(np.clip(np.abs(q[:, 0]), 0, 1))
    d = convex.ks_statistic(angle, lambda t: (t - math.sin(t)) / math.pi)
    report(f"exadem/insert orientations: KS distance of the rotation angle {d:.4f} "
           f"(refused beyond {convex.ks_critical(n):.4f}, n = {n})")
    assert d < convex.ks_critical(n)


def test_sizes_and_types_as_asked(sized):
    frame, _ = sized
    types, x, q, s = bodies(frame)
    volume = np.where(types == 1, V_CUBE, V_OCTA) * s**3
    assert abs(volume.sum() / L**3 - 0.2) < 0.01
    assert np.allclose(frame["mass"], np.where(types == 1, 2.0, 3.0) * volume, rtol=1e-12)
    tested, gap = assert_no_overlap(types, x, q, s, L)
    assert tested > 0.5 * len(x)
    d = convex.ks_statistic(s, lambda v: (v - 0.8) / 0.4)
    assert d < convex.ks_critical(len(s)), f"KS distance {d:.4f}"
    assert s.min() >= 0.8 and s.max() <= 1.2
    # number fractions 0.5 / 0.5 within 3.3 standard deviations
    n = len(types)
    assert abs((types == 1).sum() - n / 2) < 3.3 * math.sqrt(n / 4)


def test_a_wrong_distribution_is_refused():
    """The statistical tests can fail: naive quaternions (uniform components, normalized)
    and a wrong size range are refused."""
    rng = np.random.default_rng(5)
    q = rng.uniform(-1, 1, (600, 4))
    q /= np.linalg.norm(q, axis=1)[:, None]
    angle = 2 * np.arccos(np.abs(q[:, 0]))
    assert convex.ks_statistic(angle, lambda t: (t - math.sin(t)) / math.pi) > convex.ks_critical(600)
    s = rng.uniform(0.8, 1.25, 600)
    assert convex.ks_statistic(s, lambda v: min(1.0, (v - 0.8) / 0.4)) > convex.ks_critical(600)


def test_gaussian_sizes_for_spheres(tmp_path):
    log = run_lmp(f"""
units lj
atom_style sphere
atom_modify map array
boundary f f f
region box block 0 30 0 30 0 30
create_box 2 box
region fill block 1 29 1 29 1 29
fix ins all exadem/insert 1 1500 region fill types 1 0.3 2 0.7 diameter 1.0 2.0 density 2.0 1.0 \
    scale gaussian 1.0 0.1 seed 99 attempts 2000
dump d all custom 1 final.dump id type x y z radius mass
dump_modify d sort id format float %.17g
run 1
""", tmp_path)
    f = read_dump(tmp_path / "final.dump")
    t = f["type"].astype(int)
    s = np.where(t == 1, 2 * f["radius"] / 1.0, 2 * f["radius"] / 2.0)
    assert len(t) == 1500
    cdf0 = 0.5 * (1 + math.erf(-3 / math.sqrt(2)))
    norm = 1 - 2 * cdf0
    d = convex.ks_statistic(s, lambda v: (0.5 * (1 + math.erf((v - 1.0) / (0.1 * math.sqrt(2)))) - cdf0) / norm)
    assert d < convex.ks_critical(len(s)), f"KS distance {d:.4f}"
    assert np.allclose(f["mass"], np.where(t == 1, 2.0, 1.0) * 4 / 3 * math.pi * f["radius"]**3, rtol=1e-12)
    x = np.stack([f["x"], f["y"], f["z"]], axis=1)
    for i in range(len(x)):
        d = np.linalg.norm(x[i + 1:] - x[i], axis=1)
        assert np.all(d >= f["radius"][i + 1:] + f["radius"][i])


RANKS_RUN = "run 1\nrun 3\nrun 2\n"


def three_events(work, nprocs, extra=""):
    """Three insertion events 2 steps apart into a box already holding some particles."""
    text = polyhedra_scene("2 120 region fill types 1 0.4 2 0.6 scale uniform 0.9 1.1 orient random 5 seed 11",
                           run=RANKS_RUN, box=8.0, boundary="p p f",
                           extra="create_atoms 1 single 4 4 4\ncreate_atoms 2 single 1.5 6.5 2\n" + extra)
    run_lmp(text, work, nprocs)
    frame = read_dump(work / "final.dump")
    # inside the region along z (fixed), bounding spheres included; across x and y
    types, x, q, s = bodies(frame)
    bound = np.where(types == 1, math.sqrt(3) / 2 * A_CUBE + R, A_OCTA / math.sqrt(2) + R) * s
    assert np.all(x[:, 2] - bound >= 0) and np.all(x[:, 2] + bound <= 8.0)
    assert_no_overlap(types, x, q, s, np.array([8.0, 8.0, 1e9]))
    return frame


@pytest.mark.parametrize("layout", ["brick", "tiled"])
def test_the_same_particles_on_one_and_two_ranks(tmp_path, layout):
    for name in ("one", "two"):
        (tmp_path / name).mkdir()
    one = three_events(tmp_path / "one", 1)
    extra = "comm_style tiled\nbalance 1.0 rcb\n" if layout == "tiled" else ""
    two = three_events(tmp_path / "two", 2, extra)
    assert len(one["id"]) > 60
    for key in ("id", "type", "x", "y", "z", "c_p[1]", "c_p[2]", "c_p[3]", "c_p[4]", "c_p[5]", "mass"):
        assert np.array_equal(one[key], two[key]), key


def test_restart_continues_the_feed(tmp_path):
    (tmp_path / "whole").mkdir()
    whole = three_events(tmp_path / "whole", 1)
    split = tmp_path / "split"
    split.mkdir()
    text = polyhedra_scene("2 120 region fill types 1 0.4 2 0.6 scale uniform 0.9 1.1 orient random 5 seed 11",
                           run="run 1\nrun 3\nwrite_restart half.restart\n", box=8.0, boundary="p p f",
                           extra="create_atoms 1 single 4 4 4\ncreate_atoms 2 single 1.5 6.5 2\n")
    log = run_lmp(text, split)
    run_lmp(f"""
read_restart half.restart
region fill block 0 8.0 0 8.0 0 8.0
fix ins all exadem/insert 2 120 region fill types 1 0.4 2 0.6 scale uniform 0.9 1.1 orient random 5 seed 11
compute p all property/atom qw qi qj qk scale
dump d all custom 1 final.dump {DUMP_COLS}
dump_modify d sort id format float %.17g
run 2
""", split)
    cont = read_dump(split / "final.dump")
    assert len(cont["id"]) == len(whole["id"])
    for key in ("id", "type", "x", "y", "z", "c_p[4]", "c_p[5]"):
        assert np.array_equal(whole[key], cont[key]), key


def test_rate_inserts_particles_per_time(tmp_path):
    """rate P: P dt N particles per event, the fraction carried over: 35 particles per
    time unit, dt 0.1, every 3 steps (10.5 per event), 30 events in 90 steps: 315."""
    log = run_lmp("""
units lj
atom_style sphere
boundary f f f
region box block 0 20 0 20 0 20
create_box 1 box
region fill block 1 19 1 19 1 19
fix ins all exadem/insert 3 50 region fill rate 35 diameter 1 seed 7
timestep 0.1
thermo_style custom step atoms f_ins[1] f_ins[2]
thermo 30
run 90
""", tmp_path)
    rows = [l.split() for l in log.splitlines() if l.split()[:1] == ["90"]]
    assert rows and int(rows[-1][1]) == int(35 * 9.0 + 1e-9), rows


def test_walls_kept_clear(tmp_path):
    """Spheres inserted in a drum region reaching beyond the drum: none touches the
    mantle or the caps (the region alone would allow it)."""
    run_lmp("""
units lj
atom_style sphere
boundary f f f
comm_modify vel yes
region box block -6 6 -1 5 -6 6
create_box 1 box
region fill block -5.5 5.5 0 4 -5.5 5.5
fix drum all exadem/wall/cylinder axis y center 0 0 0 radius 5 caps 0.2 3.8 kn 1e4 kt 2e3 mu 0.5 damp 0.3
fix ins all exadem/insert 1 2000 region fill volume_fraction 0.25 diameter 0.6 seed 3
dump d all custom 1 final.dump id x y z radius
dump_modify d sort id format float %.17g
run 1
""", tmp_path)
    f = read_dump(tmp_path / "final.dump")
    rho = np.hypot(f["x"], f["z"])
    assert len(rho) > 300
    assert np.all(rho + f["radius"] <= 5.0)
    assert np.all(f["y"] - f["radius"] >= 0.2) and np.all(f["y"] + f["radius"] <= 3.8)


def test_scaled_bodies_mass_inertia_and_contact(lmp):
    """A one-vertex shape (a ball of radius 0.5) inserted at scale 1.6: mass rho 4/3 pi
    (0.8)^3, its spin from an angular momentum L is L / (2/5 m 0.8^2), and it rests on a
    plane at the height 0.8 - m g / kn."""
    kn, g = 1e5, 1.0
    commands(lmp, """
units lj
atom_style polyhedron
atom_modify map array
boundary p p f
comm_modify vel yes
region box block -3 3 -3 3 -1 5
create_box 1 box
exadem/shape 1 sphere radius 0.5 density 2.0
region fill block -0.85 0.85 -0.85 0.85 0.0 1.7
fix ins all exadem/insert 1 1 region fill total 1 scale uniform 1.6 1.6 seed 1 attempts 1000000
fix wall all exadem/wall/plane point 0 0 0 normal 0 0 1 kn 1e5 kt 2e4 mu 0.5 damp 0.7
fix nve all nve/polyhedron
timestep 2e-3
run 1
""")
    m = 2.0 * 4 / 3 * math.pi * 0.8**3
    assert lmp.get_natoms() == 1
    assert abs(lmp.numpy.extract_atom("rmass")[0] / m - 1) < 1e-12
    assert abs(lmp.numpy.extract_atom("radius")[0] - 0.8) < 1e-12
    commands(lmp, f"""
set atom 1 angmom 0 0 {2 / 5 * m * 0.64 * 3.0}
fix g all gravity {g} vector 0 0 -1
run 6000
""")
    w = lmp.numpy.extract_atom("omega")[0]
    assert abs(w[2] / 3.0 - 1) < 1e-9
    z = lmp.numpy.extract_atom("x")[0][2]
    assert abs((0.8 - z) / (m * g / kn) - 1) < 1e-5


BAD = [
    ("1 10 region nowhere seed 1", "region nowhere does not exist"),
    ("1 10 region fill", "missing keyword seed"),
    ("1 10 seed 1", "missing keyword region"),
    ("0 10 region fill seed 1", "N (steps between insertions) must be >= 1, got 0"),
    ("1 0 region fill seed 1", "M (particles per insertion) must be >= 1, got 0"),
    ("1 10 region fill seed -3", "seed must be > 0, got -3"),
    ("1 10 region fill seed 1 types 1 0.5 2 0.4", "sum to 0.9, expected 1"),
    ("1 10 region fill seed 1 types 1 0.5 3 0.5", "type 3 does not exist (types are 1 to 2)"),
    ("1 10 region fill seed 1 types 1 0.5 1 0.5", "type 1 listed twice"),
    ("1 10 region fill seed 1", "with 2 atom types, 'types T1 F1 ...' must say which"),
    ("1 10 region fill seed 1 types 1 1 volume_fraction 1.5", "volume_fraction must be < 1, got 1.5"),
    ("1 10 region fill seed 1 types 1 1 rate -2", "rate (particles per time unit) must be a finite number > 0, got -2"),
    ("1 10 region fill seed 1 types 1 1 rate 1 volume_fraction 0.2", "give one of rate or volume_fraction"),
    ("1 10 region fill seed 1 types 1 1 scale uniform 1.2 0.8", "needs SMIN <= SMAX, got 1.2 0.8"),
    ("1 10 region fill seed 1 types 1 1 scale gaussian 1 0.5", "needs 0 <= SD < MEAN/3"),
    ("1 10 region fill seed 1 types 1 1 scale cubic 1 2", "scale expects 'uniform SMIN SMAX' or 'gaussian MEAN SD', got 'cubic'"),
    ("1 10 region fill seed 1 types 1 1 velocity 0 0 1e999", "velocity 1e999 is not a finite number"),
    ("1 10 region fill seed 1 types 1 1 orient fixed 3", "orient expects 'random SEED', got 'fixed'"),
    ("1 10 region fill seed 1 types 1 1 diameter 1", "diameter is for atom_style sphere"),
    ("1 10 region fill seed 1 types 1 1 attempts 0", "attempts must be >= 1, got 0"),
    ("1 10 region fill seed 1 types 1 1 colour red", "unknown keyword 'colour'"),
    ("1 10 region fill seed 1 types 2 1", "type 2 has no shape"),
    ("1 10 region tiny seed 1 types 1 1", "region tiny cannot hold a particle of type 1"),
    ("1 10 region open seed 1 types 1 1", "region open is unbounded"),
]


@pytest.mark.parametrize("args, expected", BAD)
def test_bad_input_names_the_argument(args, expected):
    err = error_of(f"""
units lj
atom_style polyhedron
region box block 0 10 0 10 0 10
create_box 2 box
exadem/shape 1 cube 1 radius 0.1
region fill block 1 9 1 9 1 9
region tiny block 1 1.5 1 9 1 9
region open plane 0 0 5 0 0 1
fix ins all exadem/insert {args}
""")
    assert err is not None and expected in err, err


def test_spheres_need_a_diameter():
    err = error_of("""
units lj
atom_style sphere
region box block 0 10 0 10 0 10
create_box 1 box
fix ins all exadem/insert 1 10 region box seed 1
""")
    assert "atom_style sphere needs 'diameter D ...'" in err
    err = error_of("""
units lj
atom_style sphere
region box block 0 10 0 10 0 10
create_box 2 box
fix ins all exadem/insert 1 10 region box seed 1 types 1 0.5 2 0.5 diameter 1 2 3
""")
    assert "diameter has 3 values for 2 types" in err


@pytest.mark.kokkos
def test_kokkos_inserts_the_same_particles(tmp_path):
    """Spheres fed into a box with a floor while they fall: exadem/sphere/kk and the /kk
    wall give the plain styles' trajectories to round-off."""
    script = """
units lj
atom_style sphere
boundary p p f
comm_modify vel yes
newton off
region box block 0 6 0 6 0 20
create_box 2 box
pair_style exadem/sphere
pair_coeff * * kn 3e5 kt 8.571e4 mu 0.5 gamman 200
fix floor all exadem/wall/plane point 0 0 0 normal 0 0 1 kn 3e5 kt 8.571e4 mu 0.5 gamman 200
neighbor 0.2 bin
region feed block 0 6 0 6 4 18
fix ins all exadem/insert 1500 60 region feed volume_fraction 0.2 total 300 types 1 0.5 2 0.5 \
    diameter 0.9 1.1 scale uniform 0.95 1.05 velocity 0 0 -1 seed 42
fix g all gravity 1.0 vector 0 0 -1
fix 1 all nve/sphere
timestep 1e-4
dump d all custom 6000 final.dump id x y z vx vy vz radius
dump_modify d sort id format float %.17g
run 6000
"""
    runs = {}
    for name, extra in (("plain", ()), ("kk", ("-k", "on", "t", "1", "-sf", "kk", "-pk", "kokkos",
                                               "neigh", "half", "newton", "off"))):
        (tmp_path / name).mkdir()
        run_lmp(script, tmp_path / name, extra=extra)
        runs[name] = read_dump(tmp_path / name / "final.dump")
    assert len(runs["plain"]["id"]) == len(runs["kk"]["id"]) > 150
    for key in ("x", "y", "z", "vx", "vy", "vz", "radius"):
        assert np.max(np.abs(runs["plain"][key] - runs["kk"][key])) < 1e-10, key
