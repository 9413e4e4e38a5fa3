# PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
# Copyright (2026) the PKG-EXADEM developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
"""fix exadem/wall/plane against closed forms: resting overlap, impacts, moving wall;
1 vs 2 ranks and restart; bad input."""
import math

import pytest

from conftest import commands, error_of, max_diff, new_lammps, read_dump, run_lmp

R, RHO = 0.5, 1.0
MASS = RHO * 4.0 / 3.0 * math.pi * R**3


def sphere_on_wall(extra_wall="", z0=R + 1e-3, v=(0, 0, 0), law="kn 1e4 kt 2857.142857142857 mu 0.5 damp 0.5",
                   gravity=None, dt=None, nz=1, zlo=-1, zhi=5):
    """A sphere near the plane z = 0 (normal 0 0 nz: the sphere's side)."""
    lmp = new_lammps()
    commands(lmp, f"""
units lj
atom_style sphere
atom_modify map array
boundary p p f
comm_modify vel yes
region box block -3 3 -3 3 {zlo} {zhi}
create_box 1 box
create_atoms 1 single 0 0 {z0}
set atom * diameter {2 * R} density {RHO}
velocity all set {v[0]} {v[1]} {v[2]}
fix 1 all nve/sphere
fix wall all exadem/wall/plane point 0 0 0 normal 0 0 {nz} {extra_wall} {law}
fix_modify wall energy yes
""")
    if gravity:
        lmp.command(f"fix g all gravity {gravity} vector 0 0 -1")
    lmp.command(f"timestep {dt}")
    return lmp


def test_resting_overlap_is_mg_over_kn():
    kn, g = 1e4, 1.0
    tc = math.pi / math.sqrt(kn / MASS)
    lmp = sphere_on_wall(gravity=g, dt=tc / 50)
    lmp.command("run 6000")
    x = lmp.numpy.extract_atom("x")[0]
    v = lmp.numpy.extract_atom("v")[0]
    overlap = R - x[2]
    assert abs(overlap / (MASS * g / kn) - 1) < 1e-6
    assert max(abs(c) for c in v) < 1e-9
    # the particle pushes the wall down with its weight
    assert abs(lmp.numpy.extract_fix("wall", 0, 1, 2) + MASS * g) < 1e-9
    assert abs(lmp.numpy.extract_fix("wall", 0, 1, 0)) < 1e-12
    lmp.close()


def impact(e, steps_per_tc, vn=1.0, vt=0.0, law=None, wall_v=0.0, kn=1e5):
    z = 1.0 - 1.0 / math.pi**2 if False else None
    zeta = -math.log(e) / math.sqrt(math.pi**2 + math.log(e) ** 2) if e < 1 else 0.0
    tc = math.pi / (math.sqrt(kn / MASS) * math.sqrt(1 - zeta**2))
    dt = tc / steps_per_tc
    law = law or f"kn {kn} kt {kn * 2 / 7} mu 0.5 restitution {e}"
    approach = vn + wall_v
    lmp = sphere_on_wall(extra_wall=f"velocity 0 0 {wall_v}", z0=R + 20.37 * approach * dt,
                         v=(vt, 0, -vn), law=law, dt=dt)
    lmp.command("run 0")
    t, t_in, t_out, gap_prev = 0.0, None, None, None
    for _ in range(100000):
        lmp.command("run 1 pre no post no")
        t += dt
        gap = lmp.numpy.extract_atom("x")[0][2] - R - wall_v * t
        if t_in is None and gap < 0:
            t_in = t - dt * gap / (gap - gap_prev)
        elif t_in is not None and gap >= 0:
            t_out = t - dt * gap / (gap - gap_prev)
            break
        gap_prev = gap
    lmp.command("run 1 pre no post no")
    v = lmp.numpy.extract_atom("v")[0].copy()
    w = lmp.numpy.extract_atom("omega")[0].copy()
    lmp.close()
    return dict(tc_ratio=(t_out - t_in) / tc, e=(v[2] - wall_v) / approach, v=v, omega=w)


@pytest.mark.parametrize("e", [0.9, 0.5])
def test_normal_impact_restitution_and_contact_time(e):
    res = impact(e, 50)
    assert abs(res["tc_ratio"] - 1) < 0.01
    assert abs(res["e"] / e - 1) < 0.01


def test_moving_wall_hits_a_resting_sphere():
    """A plane moving at 1 hits a sphere at rest: rebound at (1 + e) in the lab frame."""
    res = impact(0.7, 50, vn=0.0, wall_v=1.0)
    assert abs(res["e"] / 0.7 - 1) < 0.01
    assert abs(res["v"][2] - 1.7) < 0.01 * 1.7


def test_wall_from_afar_meets_a_sphere_between_neighbor_builds():
    """A plane starting 4 skins away moves onto a sphere at rest within one run: the
    sphere never moves before, so no neighbor build comes; the wall lists the atoms
    near it again as it moves, and the sphere rebounds at (1 + e) times its speed."""
    e, kn, wall_v = 0.7, 1e5, 1.0
    zeta = -math.log(e) / math.sqrt(math.pi**2 + math.log(e) ** 2)
    tc = math.pi / (math.sqrt(kn / MASS) * math.sqrt(1 - zeta**2))
    gap = 4 * 0.3    # (the skin of units lj)
    lmp = sphere_on_wall(extra_wall=f"velocity 0 0 {wall_v}", z0=R + gap, dt=tc / 50,
                         law=f"kn {kn} kt {kn * 2 / 7} mu 0.5 restitution {e}")
    lmp.command(f"run {int((gap / wall_v + 3 * tc) / (tc / 50))}")
    assert abs(lmp.numpy.extract_atom("v")[0][2] / ((1 + e) * wall_v) - 1) < 0.01
    lmp.close()


def test_oblique_impact_on_wall_sticks_below_psi_star():
    """Sphere on a wall: tangential effective mass (2/7) m, so with kt = (2/7) kn the
    contact point's slip reverses (no slip) while vt/vn <= mu kn/kt; above, it slides
    throughout and the spin follows from J_t = mu J_n: omega = 5 J_t / (2 m R)."""
    mu, kn = 0.3, 1e9
    psi_star = mu * 3.5
    for f in (0.5, 2.0):
        res = impact(1.0, 100, vn=1.0, vt=f * psi_star, kn=kn,
                     law=f"kn {kn} kt {kn * 2 / 7} mu {mu} damp 0")
        jn = MASS * (res["v"][2] + 1.0)
        jt = MASS * (res["v"][0] - f * psi_star)
        assert abs(abs(jt) / (mu * jn) - min(f, 1.0)) < 2e-3, (f, jt, jn)
        # the spin is that of the tangential impulse applied at the contact point
        assert abs(res["omega"][1] - (-jt) * R / (0.4 * MASS * R * R)) < 1e-3 * abs(res["omega"][1])


BOX = """
units           lj
atom_style      sphere
atom_modify     map array
boundary        f f f
newton          {newton}
comm_modify     vel yes
region          box block -0.1 6.1 -0.1 6.1 -0.1 8.1
create_box      1 box
lattice         sc 0.5
region          fill block 0.6 5.4 0.6 5.4 0.6 7 units box
create_atoms    1 region fill
set             type 1 diameter 1.0 density 1.0
velocity        all create 5.0 4243 loop geom
pair_style      exadem/sphere
pair_coeff      1 1 kn 2e4 kt 6e3 mu 0.5 restitution 0.7
neighbor        0.2 bin
neigh_modify    every 1 delay 0
fix             1 all nve/sphere
fix             g all gravity 5.0 vector 0 0 -1
"""
WALLS = "".join(f"fix w{k} all exadem/wall/plane point {p} normal {n} kn 2e4 kt 6e3 mu 0.4 damp 0.2\n"
                for k, (p, n) in enumerate([("0 0 0", "0 0 1"), ("0 0 0", "1 0 0"), ("0 0 0", "0 1 0"),
                                            ("6 6 8", "0 0 -1"), ("6 6 8", "-1 0 0"), ("6 6 8", "0 -1 0")]))
DUMP = "dump d all custom {n} final.dump id xu yu zu vx vy vz omegax omegay omegaz\n" \
       "dump_modify d sort id format float %.16e\n"


def final_state(tmp_path, name, nprocs, newton="off", split=False):
    work = tmp_path / name
    work.mkdir()
    head = BOX.format(newton=newton) + WALLS + "timestep 2e-4\n"
    if not split:
        run_lmp(head + DUMP.format(n=1000) + "run 1000\n", work, nprocs)
    else:
        run_lmp(head + "run 500\nwrite_restart half.restart\n", work, nprocs)
        run_lmp("read_restart half.restart\ncomm_modify vel yes\nneighbor 0.2 bin\n"
                "neigh_modify every 1 delay 0\nfix 1 all nve/sphere\n"
                "fix g all gravity 5.0 vector 0 0 -1\n" + WALLS + "timestep 2e-4\n"
                + DUMP.format(n=500) + "run 500\n", work, nprocs)
    return read_dump(work / "final.dump")


def test_walled_box_ranks_and_restart(tmp_path):
    one = final_state(tmp_path, "one", 1)
    assert min(one["zu"]) < 0.6    # the bed reached the floor: walls were in use
    assert max_diff(one, final_state(tmp_path, "two", 2)) < 1e-8
    assert max_diff(one, final_state(tmp_path, "newton", 2, newton="on")) < 1e-8
    assert max_diff(one, final_state(tmp_path, "split", 2, split=True)) < 1e-8


ONE = """
units lj
atom_style sphere
region box block -3 3 -3 3 -3 3
create_box 1 box
create_atoms 1 single 0 0 1
"""
LAW = "kn 1e4 kt 3e3 mu 0.5 damp 0.1"


@pytest.mark.parametrize("args, expected", [
    (f"point 0 0 0 normal 0 0 0 {LAW}", "normal 0 0 0 must be a finite vector of nonzero length"),
    (f"normal 0 0 1 {LAW}", "missing keyword point"),
    (f"point 0 0 0 {LAW}", "missing keyword normal"),
    (f"point 0 0 0 normal 0 0 1 {LAW} sticky 1", "unknown keyword 'sticky'"),
    ("point 0 0 0 normal 0 0 1 kn 0 kt 3e3 mu 0.5 damp 0.1", "kn must be > 0, got 0"),
    ("point 0 0 0 normal 0 0 1 kn 1e4 kt 3e3 mu 0.5", "missing keyword damp, restitution or gamman"),
    (f"point 0 0 normal 0 0 1 {LAW}", "point expects a number, got 'normal'"),
    (f"normal 0 0 1 {LAW} point 0 0", "expects 3 values"),
])
def test_bad_wall_arguments_are_named(args, expected):
    msg = error_of(ONE + f"fix w all exadem/wall/plane {args}\n")
    assert msg is not None and expected in msg, msg


def test_particle_behind_the_wall_is_named():
    msg = error_of(ONE + f"fix w all exadem/wall/plane point 0 0 2 normal 0 0 1 {LAW}\nrun 0\n")
    assert msg is not None and "atom 1 is behind the wall" in msg, msg


def incline_acceleration(theta_deg, mu, g=1.0, kn=1e6, extra_law=""):
    """Sphere on the plane z = 0 under gravity tilted by theta: mean downslope
    acceleration between t = 1 and t = 2 (after the tangential spring has loaded)."""
    th = math.radians(theta_deg)
    tc = math.pi / math.sqrt(kn / MASS)
    dt = tc / 50
    z0 = R - MASS * g * math.cos(th) / kn
    lmp = sphere_on_wall(z0=z0, law=f"kn {kn} kt {kn * 2 / 7} mu {mu} damp 0.5 {extra_law}", dt=dt)
    lmp.command(f"fix g all gravity {g} vector {math.sin(th)} 0 {-math.cos(th)}")
    lmp.command(f"run {int(round(1.0 / dt))}")
    v1 = lmp.numpy.extract_atom("v")[0][0]
    lmp.command(f"run {int(round(1.0 / dt))}")
    v2 = lmp.numpy.extract_atom("v")[0][0]
    lmp.close()
    return (v2 - v1) / (int(round(1.0 / dt)) * dt), math.sin(th), math.cos(th)


@pytest.mark.parametrize("theta, mu", [(20, 0.3), (40, 0.2)])
def test_incline_rolls_or_slides_as_predicted(theta, mu):
    """Rolling without slip, a = (5/7) g sin(theta), while tan(theta) <= (7/2) mu;
    sliding, a = g (sin(theta) - mu cos(theta)), above."""
    a, s, c = incline_acceleration(theta, mu)
    rolls = s / c <= 3.5 * mu
    expected = 5.0 / 7.0 * s if rolls else s - mu * c
    assert (theta, rolls) in ((20, True), (40, False))
    assert abs(a / expected - 1) < 5e-3, (a, expected)


@pytest.mark.parametrize("theta", [10, 25])
def test_rolling_resistance_holds_below_its_angle(theta):
    """Rolling resistance mur: the rolling moment balances the friction torque while
    tan(theta) <= mur (at rest); above, the sphere rolls against the capped moment
    mur R N, a = (5/7) g (sin(theta) - mur cos(theta))."""
    mur, kn = 0.3, 1e6
    kr = kn * 2 / 7 * R**2
    a, s, c = incline_acceleration(theta, 0.8, kn=kn, extra_law=f"rolling {kr} {mur}")
    if s / c <= mur:
        # at rest but for the undamped oscillation of the springs
        assert abs(a) < 1e-3 * 5.0 / 7.0 * s, a
    else:
        expected = 5.0 / 7.0 * (s - mur * c)
        assert abs(a / expected - 1) < 5e-3, (a, expected)


def test_cohesive_wall_holds_a_sphere_upside_down():
    """A cohesive ceiling (normal -z, gravity -z): the sphere hangs at overlap
    (fc - m g) / kn while m g < fc, and falls when m g > fc."""
    kn, g, dncut = 1e4, 1.0, 0.05
    tc = math.pi / math.sqrt(kn / MASS)
    for fc, holds in ((1.2 * MASS * g, True), (0.8 * MASS * g, False)):
        lmp = sphere_on_wall(z0=-R, law=f"kn {kn} kt {kn * 2 / 7} mu 0.5 damp 0.7 cohesion {fc} {dncut}",
                             gravity=g, dt=tc / 50, nz=-1, zlo=-100, zhi=1)
        lmp.command("run 20000")
        z = lmp.numpy.extract_atom("x")[0][2]
        lmp.close()
        if holds:
            assert abs((z + R) / ((fc - MASS * g) / kn) - 1) < 1e-6, z
        else:
            assert z < -R - 1.0, z


def test_spinning_sphere_reaches_rolling_at_the_analytic_time():
    """Released spinning at w0 with no speed: friction mu m g accelerates it until
    v = w R, reached at t* = (2/7) w0 R / (mu g) with v* = (2/7) w0 R."""
    mu, g, w0, kn = 0.4, 1.0, 2.0, 1e6
    tc = math.pi / math.sqrt(kn / MASS)
    dt = tc / 50
    lmp = sphere_on_wall(z0=R - MASS * g / kn, law=f"kn {kn} kt {kn * 2 / 7} mu {mu} damp 0.5",
                         gravity=g, dt=dt)
    lmp.command(f"set atom 1 omega 0 {w0} 0")    # spin about +y: the contact point moves -x
    t_star = 2.0 / 7.0 * w0 * R / (mu * g)
    lmp.command(f"run {int(round(1.5 * t_star / dt))}")
    v = lmp.numpy.extract_atom("v")[0][0]
    w = lmp.numpy.extract_atom("omega")[0][1]
    lmp.close()
    assert abs(v / (2.0 / 7.0 * w0 * R) - 1) < 5e-3
    # rolling: the contact point at rest, but for the elastic oscillation the tangential
    # spring is left with when slip stops (amplitude mu g / omega_t, omega_t^2 = 3.5 kt / m)
    assert abs(v - w * R) < 2.0 * mu * g / math.sqrt(3.5 * (kn * 2 / 7) / MASS)
    # halfway to t*, still sliding: v = mu g t exactly
    lmp = sphere_on_wall(z0=R - MASS * g / kn, law=f"kn {kn} kt {kn * 2 / 7} mu {mu} damp 0.5",
                         gravity=g, dt=dt)
    lmp.command(f"set atom 1 omega 0 {w0} 0")
    n_half = int(round(0.5 * t_star / dt))
    lmp.command(f"run {n_half}")
    v_half = lmp.numpy.extract_atom("v")[0][0]
    lmp.close()
    assert abs(v_half / (mu * g * n_half * dt) - 1) < 5e-3


def test_plane_velocity_from_variables():
    """velocity v_ variables: a constant one moves the plane as the number does, and a
    plane accelerating upwards at a carries a resting sphere with overlap m (g + a)/kn."""
    kn, g, acc = 1e5, 1.0, 2.0
    tc = math.pi / math.sqrt(kn / MASS)
    law = f"kn {kn} kt {kn * 2 / 7} mu 0.5 damp 0.5"
    runs = []
    for vel in ("velocity 0 0 0.3", "velocity 0 0 v_vz"):
        lmp = sphere_on_wall(extra_wall=vel, z0=R - MASS * g / kn, law=law, gravity=g, dt=tc / 50)
        lmp.command("variable vz equal 0.3")
        lmp.command("run 3000")
        runs.append(lmp.numpy.extract_atom("x")[0].copy())
        lmp.close()
    assert abs(runs[0][2] - runs[1][2]) < 1e-12
    lmp = new_lammps()
    commands(lmp, f"""
units lj
atom_style sphere
atom_modify map array
boundary p p f
comm_modify vel yes
region box block -3 3 -3 3 -1 50
create_box 1 box
create_atoms 1 single 0 0 {R - MASS * g / kn}
set atom * diameter {2 * R} density {RHO}
variable vz equal {acc}*time
fix 1 all nve/sphere
fix wall all exadem/wall/plane point 0 0 0 normal 0 0 1 velocity 0 0 v_vz {law}
fix g all gravity {g} vector 0 0 -1
timestep {tc / 50}
run 20000
""")
    t = 20000 * tc / 50
    z = lmp.numpy.extract_atom("x")[0][2]
    lmp.close()
    plane = 0.5 * acc * t * t
    overlap = R - (z - plane)
    assert abs(overlap / (MASS * (g + acc) / kn) - 1) < 0.01


def test_missing_velocity_variable_is_named():
    msg = error_of(ONE + f"fix w all exadem/wall/plane point 0 0 0 normal 0 0 1 velocity 0 0 v_up {LAW}\n"
                   "run 0\n")
    assert msg is not None and "velocity variable up does not exist" in msg, msg
    msg = error_of(ONE + "variable up atom z\n"
                   f"fix w all exadem/wall/plane point 0 0 0 normal 0 0 1 velocity 0 0 v_up {LAW}\n"
                   "run 0\n")
    assert msg is not None and "velocity variable up is not equal-style" in msg, msg


def test_wall_needs_rotating_spheres():
    msg = error_of("units lj\natom_style atomic\nregion box block 0 1 0 1 0 1\ncreate_box 1 box\n"
                   f"fix w all exadem/wall/plane point 0 0 0 normal 0 0 1 {LAW}\n")
    assert msg is not None and "atom_style atomic lacks radius/rmass/omega/torque" in msg, msg


def test_minimize_finds_the_static_overlap():
    """Energy minimization sees the wall: a sphere pressed on it by a constant force F
    (fix addforce, with its potential energy) ends at the overlap F / kn."""
    kn, push = 1e4, 20.0
    lmp = sphere_on_wall(z0=R - 0.03, dt=1e-3, law=f"kn {kn} kt 3e3 mu 0.5 damp 0.5")
    commands(lmp, f"""
fix push all addforce 0 0 {-push}
fix_modify push energy yes
min_style cg
min_modify dmax 0.001
minimize 0.0 1e-10 1000 10000
""")
    overlap = R - lmp.extract_atom("x")[0][2]
    lmp.close()
    assert abs(overlap - push / kn) < 1e-6 * push / kn
