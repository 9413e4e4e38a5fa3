# PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
# Copyright (2026) the PKG-EXADEM developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
"""fix exadem/wall/cylinder: friction with a spinning drum against the impulse balance,
normal impact on the inner wall, 1 vs 2 ranks and restart in a drum under gravity, bad input."""
import math

import numpy as np
import pytest

from conftest import commands, error_of, max_diff, new_lammps, read_dump, run_lmp

R, RHO = 0.5, 1.0
MASS = RHO * 4.0 / 3.0 * math.pi * R**3
DRUM = 3.0


def one_sphere(x, v, omega, law, dt, steps, gravity=None, extra=""):
    """One sphere in the drum of radius DRUM about y; extra: input lines before the wall."""
    lmp = new_lammps()
    commands(lmp, f"""
units lj
atom_style sphere
atom_modify map array
boundary f p f
comm_modify vel yes
region box block -4 4 -1 1 -4 4
create_box 1 box
create_atoms 1 single {x[0]} {x[1]} {x[2]}
set atom * diameter {2 * R} density {RHO}
velocity all set {v[0]} {v[1]} {v[2]}
fix 1 all nve/sphere
{f"fix g all gravity {gravity} vector 0 0 -1" if gravity else ""}
{extra}
fix drum all exadem/wall/cylinder axis y center 0 0 0 radius {DRUM} omega {omega} inside {law}
timestep {dt}
run {steps}
""")
    out = (lmp.numpy.extract_atom("x")[0].copy(), lmp.numpy.extract_atom("v")[0].copy(),
           lmp.numpy.extract_atom("omega")[0].copy(), lmp.numpy.extract_fix("drum", 0, 1, 4))
    lmp.close()
    return out


def test_friction_with_a_spinning_drum_stops_the_slip():
    """A sphere sliding along the inside of a drum spinning at w (no gravity): the normal
    force keeps it on its circle, friction changes only its speed and spin, by
    dv = J/m and r dw_s = (5/2) J/m, until the contact point moves with the wall:
    slip s = v + w_s r - w R_d -> 0, so J = -(2/7) m s0."""
    w, v0, kn = 0.5, 3.0, 1e6
    dt = math.pi / math.sqrt(kn / MASS) / 50
    x0 = DRUM - R
    # speed along +theta at (x0, 0, 0) for a rotation about +y: theta direction is -z
    x, v, spin, _ = one_sphere((x0, 0, 0), (0, 0, -v0), w,
                                         f"kn {kn} kt {kn * 2 / 7} mu 0.3 damp 0.3", dt, 40000)
    rho = math.hypot(x[0], x[2])
    speed = math.hypot(v[0], v[2])
    s0 = v0 - w * DRUM
    assert abs(speed - (v0 - 2.0 / 7.0 * s0)) < 2e-3 * v0
    # spin about +y (the drum's sense) after J < 0 along +theta
    assert abs(spin[1] - (-5.0 / 7.0 * s0 / R)) < 2e-3 * abs(5.0 / 7.0 * s0 / R)
    assert abs(rho - x0) < 1e-2    # stays on the wall


def test_radial_impact_on_the_inner_wall():
    e, kn = 0.6, 1e5
    z = -math.log(e) / math.sqrt(math.pi**2 + math.log(e) ** 2)
    tc = math.pi / (math.sqrt(kn / MASS) * math.sqrt(1 - z * z))
    dt = tc / 50
    gap = 0.0137
    steps = int((gap + 2.0) / 1.0 / dt)    # out, back, well separated again
    x, v, spin, _ = one_sphere((DRUM - R - gap, 0, 0), (1.0, 0, 0), 0.0,
                               f"kn {kn} kt {kn * 2 / 7} mu 0.5 restitution {e}", dt, steps)
    assert abs(-v[0] / e - 1) < 0.01
    assert abs(v[2]) < 1e-12 and abs(spin[1]) < 1e-12


SCENE = """
units           lj
atom_style      sphere
atom_modify     map array
boundary        f {yb} f
newton          {newton}
comm_modify     vel yes
region          box block -4.5 4.5 {ylo} {yhi} -4.5 4.5
create_box      1 box
lattice         sc 0.6
region          fill cylinder y 0 0 3.6 {fill} units box
create_atoms    1 region fill
set             type 1 diameter 1.0 density 1.0
velocity        all create 3.0 5821 loop geom
pair_style      exadem/sphere
pair_coeff      1 1 kn 2e4 kt 6e3 mu 0.5 restitution 0.5 {law}
neighbor        0.2 bin
neigh_modify    every 1 delay 0
"""
RUN = """
fix             1 all nve/sphere
fix             g all gravity 10.0 vector 0 0 -1
fix             drum all exadem/wall/cylinder axis y center 0 0 0 radius 4.2 omega 1.0 kn 2e4 kt 6e3 mu 0.6 damp 0.3 {wall}
timestep        2e-4
"""
DUMP = "dump d all custom {n} final.dump id xu yu zu vx vy vz omegax omegay omegaz\n" \
       "dump_modify d sort id format float %.16e\n"


# a periodic slice of a drum, or a closed one (end caps) with cohesion and rolling
# resistance between the spheres and with the walls
VARIANTS = {
    "slice": dict(yb="p", ylo=0, yhi=3, fill="0 3", law="", wall=""),
    "closed": dict(yb="f", ylo=-1, yhi=4, fill="0.6 2.4", law="cohesion 20 0.05 rolling 20 0.2",
                   wall="caps 0 3 cohesion 10 0.05 rolling 20 0.2"),
}


def drum_state(tmp_path, name, nprocs, variant, newton="off", split=False):
    work = tmp_path / name
    work.mkdir()
    scene = SCENE.format(newton=newton, **variant)
    run = RUN.format(**variant)
    if not split:
        run_lmp(scene + run + DUMP.format(n=1500) + "run 1500\n", work, nprocs)
    else:
        run_lmp(scene + run + "run 700\nwrite_restart half.restart\n", work, nprocs)
        run_lmp("read_restart half.restart\ncomm_modify vel yes\nneighbor 0.2 bin\n"
                "neigh_modify every 1 delay 0\n" + run + DUMP.format(n=100) + "run 800\n", work, nprocs)
    return read_dump(work / "final.dump")


@pytest.mark.parametrize("name", VARIANTS)
def test_drum_ranks_and_restart(tmp_path, name):
    variant = VARIANTS[name]
    one = drum_state(tmp_path, "one", 1, variant)
    assert np.max(np.hypot(one["xu"], one["zu"])) > 4.2 - 0.5 - 0.01    # the bed is on the wall
    if name == "closed":    # and on the caps
        assert one["yu"].min() < 0.5 + 0.01 and one["yu"].max() > 3 - 0.5 - 0.01
    assert max_diff(one, drum_state(tmp_path, "two", 2, variant)) < 1e-8
    assert max_diff(one, drum_state(tmp_path, "newton", 2, variant, newton="on")) < 1e-8
    assert max_diff(one, drum_state(tmp_path, "split", 2, variant, split=True)) < 1e-8


ONE = """
units lj
atom_style sphere
region box block -5 5 -5 5 -5 5
create_box 1 box
create_atoms 1 single 0 0 1
"""
LAW = "kn 1e4 kt 3e3 mu 0.5 damp 0.1"


@pytest.mark.parametrize("args, expected", [
    (f"axis 0 0 0 center 0 0 0 radius 3 {LAW}", "axis 0 0 0 must be a finite vector of nonzero length"),
    (f"axis z center 0 0 0 radius 0 {LAW}", "radius must be > 0, got 0"),
    (f"axis z center 0 0 0 radius -2 {LAW}", "radius must be > 0, got -2"),
    (f"center 0 0 0 radius 3 {LAW}", "missing keyword axis"),
    (f"axis z radius 3 {LAW}", "missing keyword center"),
    (f"axis z center 0 0 0 {LAW}", "missing keyword radius"),
    (f"axis z center 0 0 0 radius 3 {LAW} spin 2", "unknown keyword 'spin'"),
    (f"axis z center 0 0 0 radius 3 caps 1 -1 {LAW}", "caps LO HI must have LO < HI, got 1 -1"),
    (f"axis z center 0 0 0 radius 3 caps 1 {LAW}", "caps HI expects a number, got 'kn'"),
    (f"axis z center 0 0 0 radius 3 outside caps -1 1 {LAW}", "caps require inside"),
    ("axis z center 0 0 0 radius 3 kn 1e4 kt 3e3 damp 0.1", "missing keyword mu"),
])
def test_bad_cylinder_arguments_are_named(args, expected):
    msg = error_of(ONE + f"fix d all exadem/wall/cylinder {args}\n")
    assert msg is not None and expected in msg, msg


def test_particle_outside_the_drum_is_named():
    msg = error_of(ONE + f"fix d all exadem/wall/cylinder axis x center 0 0 0 radius 0.5 {LAW}\nrun 0\n")
    assert msg is not None and "atom 1 is behind the wall" in msg, msg
    msg = error_of(ONE + f"fix d all exadem/wall/cylinder axis x center 0 0 0 radius 2 outside {LAW}\nrun 0\n")
    assert msg is not None and "atom 1 is behind the wall" in msg, msg
    msg = error_of(ONE + f"fix d all exadem/wall/cylinder axis z center 0 0 0 radius 3 caps -1 0.8 {LAW}\nrun 0\n")
    assert msg is not None and "atom 1 is behind the wall" in msg, msg


def test_omega_from_a_variable():
    """omega v_name: an equal-style variable constant in time drives the drum exactly as
    the number does; one that switches the drum on halfway leaves the sphere at rest
    until then."""
    law = "kn 1e5 kt 2.857e4 mu 0.5 damp 0.5"
    at_bottom = (0.0, 0.0, -(DRUM - R) + 1e-4)

    def run(omega, extra=""):
        half = one_sphere(at_bottom, (0, 0, 0), omega, law, 1e-4, 5000, gravity=1.0, extra=extra)[0]
        full = one_sphere(at_bottom, (0, 0, 0), omega, law, 1e-4, 10000, gravity=1.0, extra=extra)[0]
        return half, full

    const = run("0.5")
    var = run("v_w", "variable w equal 0.5")
    assert np.array_equal(const[0], var[0]) and np.array_equal(const[1], var[1])
    late = run("v_w", "variable w equal 0.5*(step>5000)")
    assert abs(late[0][0]) < 1e-9 and abs(late[1][0]) > 1e-3    # still, then dragged along


def test_bad_omega_variables_are_named():
    msg = error_of(ONE + f"fix d all exadem/wall/cylinder axis z center 0 0 1 radius 3 omega v_nope {LAW}\nrun 0\n")
    assert msg is not None and "omega variable nope does not exist" in msg, msg
    msg = error_of(ONE + f"variable a atom x\nfix d all exadem/wall/cylinder axis z center 0 0 1 radius 3 "
                   f"omega v_a {LAW}\nrun 0\n")
    assert msg is not None and "omega variable a is not equal-style" in msg, msg


def test_stiff_wall_warns_with_its_collision_time(tmp_path):
    log = run_lmp(ONE + "set atom * diameter 1.0 density 1.0\ncomm_modify vel yes\n"
                  "fix d all exadem/wall/cylinder axis z center 0 0 1 radius 3 kn 1e8 kt 1e7 mu 0.5 damp 0.1\n"
                  "timestep 1e-4\nrun 0\n", tmp_path)
    # m = pi/6: t_c = pi / sqrt(kn/m (1 - z^2)) = 2.28e-4 (stable up to 2 / sqrt(kn/m) = 1.45e-4)
    assert "collision time with the wall t_c = 0.00022" in log, log
    assert "WARNING: fix d exadem/wall/cylinder: timestep 0.0001 > t_c/10" in log, log
