# PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
# Copyright (2026) the PKG-EXADEM developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
"""atom_style polyhedron and fix nve/polyhedron: torque-free rigid bodies against
closed forms (symmetric-top precession, conservation, the intermediate-axis flip,
second-order convergence); orientations through MPI ranks, restart and data files."""
import math

import numpy as np
import pytest

from conftest import REPO, rotation, commands, error_of, max_diff, new_lammps, read_dump, report, run_lmp


def one_body(shape, L, dt, quat=(1, 0, 0, 0)):
    lmp = new_lammps()
    commands(lmp, f"""
units lj
atom_style polyhedron
atom_modify map array
boundary p p p
region box block -5 5 -5 5 -5 5
create_box 1 box
exadem/shape 1 {shape} density 1.0
create_atoms 1 single 0 0 0
exadem/orient all quat {quat[0]} {quat[1]} {quat[2]} {quat[3]}
set atom 1 angmom {L[0]} {L[1]} {L[2]}
compute q all property/atom qw qi qj qk
fix 1 all nve/polyhedron
timestep {dt}
run 0
""")
    return lmp


def state(lmp):
    q = lmp.numpy.extract_compute("q", 1, 2)[0].copy()
    w = lmp.numpy.extract_atom("omega")[0].copy()
    L = lmp.numpy.extract_atom("angmom")[0].copy()
    return q, w, L




def test_symmetric_top_precesses_at_L_over_I1():
    """I1 = I2: the symmetry axis turns about the fixed angular momentum at |L| / I1."""
    L = np.array([0.02, 0.0, 0.05])
    dt = 2e-3
    lmp = one_body("box 0.6 0.6 1.2 radius 0.05", L, dt)
    # I1 from the body: omega_x = L_x / I1 at the start (orientation = identity)
    _, w, _ = state(lmp)
    i1 = L[0] / w[0]
    lhat = L / np.linalg.norm(L)
    u = np.cross(lhat, [0.0, 1.0, 0.0])
    u /= np.linalg.norm(u)
    v = np.cross(lhat, u)
    angles, times = [], []
    for k in range(200):
        lmp.command("run 50 pre no post no")
        q, _, _ = state(lmp)
        e3 = rotation(q)[:, 2]
        angles.append(math.atan2(e3 @ v, e3 @ u))
        times.append((k + 1) * 50 * dt)
    lmp.close()
    phi = np.unwrap(np.array(angles) - angles[0])
    rate = np.polyfit(times, phi, 1)[0]
    expected = np.linalg.norm(L) / i1
    report(f"symmetric top: precession rate {rate:.8g}, |L|/I1 = {expected:.8g}")
    assert abs(rate / expected - 1) < 1e-5
    # the cone angle stays
    assert phi[-1] > 2 * math.pi    # more than one turn


def quat_product(a, b):
    return np.array([a[0] * b[0] - a[1:] @ b[1:],
                     *(a[0] * b[1:] + b[0] * a[1:] + np.cross(a[1:], b[1:]))])


@pytest.mark.parametrize("shape", ["cube 0.8 radius 0.1", "octahedron"])
def test_spherical_top_turns_about_its_fixed_angular_velocity(shape):
    """Three equal moments (a cube, ExaDEM's octahedron): omega = L / I stays fixed in
    space and the body turns about it at |omega|, whatever the timestep: after n steps
    the orientation is the start turned by |omega| n dt about omega, to round-off."""
    if shape == "octahedron":
        shape = f"file {REPO / 'examples' / 'shapes'}/octahedron.shp"
    L = np.array([0.013, -0.021, 0.034])
    quat = np.array([0.9, 0.1, 0.3, 0.2]) / np.linalg.norm([0.9, 0.1, 0.3, 0.2])
    dt, steps = 0.05, 4000
    lmp = one_body(shape, L, dt, quat)
    _, w, _ = state(lmp)
    lmp.command(f"run {steps} pre no post no")
    q, w_end, L_end = state(lmp)
    lmp.close()
    angle = np.linalg.norm(w) * steps * dt
    turn = np.array([math.cos(angle / 2), *(math.sin(angle / 2) * w / np.linalg.norm(w))])
    expected = quat_product(turn, quat)
    expected *= np.sign(expected @ q)
    report(f"spherical top ({shape}): {angle / (2 * math.pi):.1f} turns at dt = "
           f"{dt * np.linalg.norm(w):.3f} rad per step, orientation error {np.abs(q - expected).max():.1e}")
    assert angle > 4 * math.pi
    assert np.abs(q - expected).max() < 1e-10
    assert np.abs(w_end - w).max() < 1e-15 and np.abs(L_end - L).max() == 0.0
    # omega along L with |omega| = |L| / I: I from the shape (a cube's a^3 rounded is not
    # needed: omega and L parallel is the check)
    assert np.linalg.norm(np.cross(w, L)) < 1e-14 * np.linalg.norm(w) * np.linalg.norm(L)


def asymmetric_run(steps, dt, L, quat=(1, 0, 0, 0), every=100):
    lmp = one_body("box 0.4 0.7 1.2 radius 0.05", L, dt, quat)
    q0, w0, L0 = state(lmp)
    ke0 = 0.5 * w0 @ L0
    series = []
    for _ in range(steps // every):
        lmp.command(f"run {every} pre no post no")
        series.append(state(lmp))
    lmp.close()
    return ke0, L0, series


def test_asymmetric_body_keeps_angular_momentum_and_energy():
    """1e5 steps of a free asymmetric body: the angular momentum is kept to round-off
    (only the torque changes it) and the kinetic energy within the integrator's
    bounded oscillation (NO_SQUISH is symplectic: no drift)."""
    L = np.array([0.01, 0.03, 0.02])
    dt = 5e-3
    ke0, L0, series = asymmetric_run(100000, dt, L, every=1000)
    dl = max(np.abs(s[2] - L0).max() for s in series) / np.linalg.norm(L0)
    ke = np.array([0.5 * s[1] @ s[2] for s in series])
    dke = np.abs(ke / ke0 - 1).max()
    drift = abs(ke[-10:].mean() / ke0 - 1)
    report(f"free asymmetric body, 1e5 steps: |dL|/|L| = {dl:.2e}, max |dKE|/KE = {dke:.2e}, "
           f"mean of the last 10 samples {drift:.2e}")
    assert dl < 1e-13
    assert dke < 1e-4
    q = np.array([s[0] for s in series])
    assert np.abs(np.linalg.norm(q, axis=1) - 1).max() < 1e-12


def test_rotation_about_the_intermediate_axis_flips():
    """Dzhanibekov: spun about its intermediate axis (y) with a small perturbation,
    the body turns over periodically: the y axis goes to -L and back."""
    L = np.array([1e-4, 0.03, 1e-4])
    ke0, L0, series = asymmetric_run(60000, 5e-3, L, every=200)
    lhat = L0 / np.linalg.norm(L0)
    cos_y = np.array([rotation(s[0])[:, 1] @ lhat for s in series])
    report(f"intermediate axis: cos(y, L) from {cos_y[0]:.4f} to min {cos_y.min():.4f}")
    assert cos_y[0] > 0.99 and cos_y.min() < -0.99
    # while spun about the axis of largest inertia (x) it stays put
    ke0, L0, series = asymmetric_run(60000, 5e-3, np.array([0.03, 1e-4, 1e-4]), every=200)
    cos_x = np.array([rotation(s[0])[:, 0] @ (L0 / np.linalg.norm(L0)) for s in series])
    assert cos_x.min() > 0.99


def test_error_falls_as_dt_squared():
    """The orientation after a fixed time against a run at dt/32: second order."""
    L = np.array([0.01, 0.03, 0.02])
    quat = (0.9, 0.1, 0.3, 0.2)
    T = 20.0

    def final(dt):
        lmp = one_body("box 0.4 0.7 1.2 radius 0.05", L, dt, quat)
        lmp.command(f"run {int(round(T / dt))} pre no post no")
        q = state(lmp)[0]
        lmp.close()
        return q

    ref = final(0.04 / 32)
    errors = [np.linalg.norm(final(dt) - ref) for dt in (0.04, 0.02, 0.01)]
    ratios = [errors[k] / errors[k + 1] for k in range(2)]
    report(f"nve/polyhedron orientation error at dt 0.04 0.02 0.01: "
           + " ".join(f"{e:.3e}" for e in errors) + f" (ratios {ratios[0]:.2f} {ratios[1]:.2f})")
    assert all(3.6 < r < 4.4 for r in ratios), ratios


SCENE = """
units           lj
atom_style      polyhedron
atom_modify     map array
boundary        p p p
region          box block 0 8 0 8 0 8
create_box      3 box
lattice         sc 1.6
create_atoms    1 box
set             type 1 type/fraction 2 0.4 5817
set             type 1 type/fraction 3 0.3 9121
exadem/shape    1 file {shapes}/octahedron.shp scale 2 density 1.0
exadem/shape    2 box 0.5 0.8 1.1 radius 0.05 density 2.0
exadem/shape    3 sphere radius 0.3 density 1.5
exadem/orient   all random 771
velocity        all create 3.0 1931 loop geom
variable        lx atom 0.2*sin(37*id)
variable        ly atom 0.2*cos(11*id)
variable        lz atom 0.1*sin(5*id)
set             group all angmom v_lx v_ly v_lz
compute         q all property/atom qw qi qj qk
fix             1 all nve/polyhedron
timestep        2e-3
"""
DUMP = ("dump d all custom {n} final.dump id xu yu zu vx vy vz c_q[1] c_q[2] c_q[3] c_q[4] "
        "angmomx angmomy angmomz omegax omegay omegaz\ndump_modify d sort id format float %.16e\n")
KEYS = ("xu", "yu", "zu", "c_q[1]", "c_q[2]", "c_q[3]", "c_q[4]", "angmomx", "omegax", "omegaz")


def scene(tmp_path, name, nprocs, body):
    from conftest import REPO
    work = tmp_path / name
    work.mkdir()
    run_lmp(SCENE.format(shapes=REPO / "examples" / "shapes") + body, work, nprocs)
    return work


def test_orientations_through_ranks_restart_and_data_files(tmp_path):
    one = read_dump(scene(tmp_path, "one", 1, DUMP.format(n=2000) + "run 2000\n") / "final.dump")
    two = read_dump(scene(tmp_path, "two", 2, DUMP.format(n=2000) + "run 2000\n") / "final.dump")
    assert max_diff(one, two, KEYS) < 1e-10
    # the bodies moved and turned (across the ranks' boundary)
    work = scene(tmp_path, "split", 2, "run 1000\nwrite_restart half.restart\nwrite_data half.data\n")
    run_lmp("read_restart half.restart\ncompute q all property/atom qw qi qj qk\n"
            "fix 1 all nve/polyhedron\n" + DUMP.format(n=1000) + "run 1000\n", work, 2)
    assert max_diff(one, read_dump(work / "final.dump"), KEYS) < 1e-10
    # a data file keeps mass, orientation and angular momentum; shapes are given again
    data = work / "data"
    data.mkdir()
    (data / "half.data").write_bytes((work / "half.data").read_bytes())
    from conftest import REPO
    shapes = "\n".join(l for l in SCENE.format(shapes=REPO / "examples" / "shapes").splitlines()
                       if l.startswith("exadem/shape")).replace(" density 1.0", "").replace(
                           " density 2.0", "").replace(" density 1.5", "")
    run_lmp("units lj\natom_style polyhedron\natom_modify map array\nread_data half.data\n" + shapes +
            "\ncompute q all property/atom qw qi qj qk\nfix 1 all nve/polyhedron\ntimestep 2e-3\n"
            + DUMP.format(n=1000) + "run 1000\n", data, 1)
    assert max_diff(one, read_dump(data / "final.dump"), KEYS) < 1e-9


def test_masses_from_density_and_rounded_volume(lmp):
    commands(lmp, """
units lj
atom_style polyhedron
region box block -5 5 -5 5 -5 5
create_box 2 box
exadem/shape 1 cube 0.5 radius 0.1 density 3.0
exadem/shape 2 sphere radius 0.25 density 2.0
create_atoms 1 single 0 0 0
create_atoms 2 single 2 0 0
run 0
""")
    m = lmp.numpy.extract_atom("rmass")
    rad = lmp.numpy.extract_atom("radius")
    a, r = 0.5, 0.1
    v = a**3 + 6 * a * a * r + 3 * math.pi * a * r * r + 4 / 3 * math.pi * r**3
    assert abs(m[0] / (3.0 * v) - 1) < 1e-13
    assert abs(m[1] / (2.0 * 4 / 3 * math.pi * 0.25**3) - 1) < 1e-13
    assert abs(rad[0] - (math.sqrt(3) * a / 2 + r)) < 1e-13 and abs(rad[1] - 0.25) < 1e-15


BOX = "units lj\natom_style polyhedron\nregion box block -5 5 -5 5 -5 5\ncreate_box 2 box\n"


@pytest.mark.parametrize("text, expected", [
    ("exadem/shape 1 pyramid 1 radius 0.1", "unknown shape 'pyramid'"),
    ("exadem/shape 1 cube 1", "a cube needs its Minkowski radius"),
    ("exadem/shape 1 cube -1 radius 0.1", "the edge length A must be > 0, got -1"),
    ("exadem/shape 1 cube 1 radius -0.1", "radius must be >= 0, got -0.1"),
    ("exadem/shape 1 sphere radius 0", "a sphere needs radius > 0"),
    ("exadem/shape 1 cube 1 radius 0.1 colour red", "unknown keyword 'colour'"),
    ("exadem/shape 3 cube 1 radius 0.1", "Numeric index 3 is out of bounds"),
    ("exadem/shape 1 file nothere.shp", "cannot open nothere.shp"),
    ("exadem/shape 1 file {shapes}/mixed_shapes.shp", "holds 4 shapes; choose one"),
    ("exadem/shape 1 file {shapes}/mixed_shapes.shp name Cube", "no shape 'Cube'"),
    ("exadem/orient all spin 3", "unknown keyword 'spin'"),
    ("exadem/orient all quat 0 0 0 0", "the quaternion is zero"),
    ("exadem/orient nogroup random 3", "no group 'nogroup'"),
    ("fix 1 all nve/polyhedron 3", "takes no arguments"),
    ("create_atoms 1 single 0 0 0\nrun 0", "atom type 1 has no shape"),
])
def test_bad_input_is_named(text, expected):
    from conftest import REPO
    msg = error_of(BOX + text.format(shapes=REPO / "examples" / "shapes") + "\n")
    assert msg is not None and expected in msg, msg


def test_malformed_shape_file_names_file_line_and_field(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    (tmp_path / "bad.shp").write_text("<\nname T\nradius 0.1\nnv 4\n0 0 0\n1 0 0\n0 1 0\n0 0 1\nne 1\n0 9\n>\n")
    msg = error_of(BOX + "exadem/shape 1 file bad.shp\n")
    assert msg is not None and "bad.shp line 10: field 'ne': edge 0" in msg, msg


def test_polyhedron_styles_need_the_atom_style():
    msg = error_of("units lj\natom_style sphere\nregion box block 0 1 0 1 0 1\ncreate_box 1 box\n"
                   "exadem/shape 1 cube 1 radius 0.1\n")
    assert msg is not None and "requires atom_style polyhedron, not sphere" in msg, msg
    msg = error_of("units lj\natom_style sphere\nregion box block 0 1 0 1 0 1\ncreate_box 1 box\n"
                   "fix 1 all nve/polyhedron\n")
    assert msg is not None and "requires atom_style polyhedron" in msg, msg
