# PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
# Copyright (2026) the PKG-EXADEM developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
"""The timestep against the contacts: the accuracy stated at init, and the stability
limit, refused unless 'stability warn' insists; the limit checked against the
integration itself (a sphere oscillating on a wall is stable just below it and blows up
just above it)."""
import math

import pytest

from conftest import error_of, new_lammps, commands, run_lmp

R, RHO, KN, G = 0.5, 1.0, 1e4, 1.0
MASS = RHO * 4.0 / 3.0 * math.pi * R**3
LIMIT = 2.0 / math.sqrt(KN / MASS)    # velocity Verlet on the normal spring (kt < kn / 3.5)
STATIC = MASS * G / KN

WALL = f"""
units lj
atom_style sphere
atom_modify map array
boundary p p f
comm_modify vel yes
region box block -3 3 -3 3 -1 5
create_box 1 box
create_atoms 1 single 0 0 {{z0}}
set atom * diameter {2 * R} density {RHO}
fix 1 all nve/sphere
fix g all gravity {G} vector 0 0 -1
fix wall all exadem/wall/plane point 0 0 0 normal 0 0 1 kn {KN} kt {0.2 * KN} mu 0.5 damp 0 {{stability}}
timestep {{dt}}
"""


def oscillation(dt, stability="", steps=3000):
    """Largest distance from the static overlap over the run, for a sphere released 10%
    of the static overlap below its rest position (undamped: it oscillates for ever)."""
    lmp = new_lammps()
    commands(lmp, WALL.format(z0=R - 1.1 * STATIC, dt=dt, stability=stability))
    worst = 0.0
    for _ in range(steps // 10):
        lmp.command("run 10 pre no post no")
        worst = max(worst, abs(lmp.extract_atom("x")[0][2] - (R - STATIC)))
        if worst > 10 * STATIC:
            break
    lmp.close()
    return worst


def test_the_stability_limit_is_where_the_integration_blows_up():
    below = oscillation(0.95 * LIMIT)
    above = oscillation(1.05 * LIMIT, stability="stability warn")
    assert below < 0.5 * STATIC    # (velocity Verlet distorts the amplitude near the limit)
    assert above > 10 * STATIC


def test_a_timestep_beyond_the_limit_is_refused():
    msg = error_of(WALL.format(z0=R, dt=1.05 * LIMIT, stability="") + "run 0\n")
    assert msg is not None and "fix wall exadem/wall/plane: timestep" in msg
    assert f"beyond the stability limit {LIMIT:.6g}" in msg, msg


def test_pair_style_refuses_it_too():
    """Two spheres in contact: m_eff = m/2, kt = 3e4 > kn/3.5 makes the tangential mode
    the stiffest: limit 2 / sqrt(3.5 kt / m_eff)."""
    script = f"""
units lj
atom_style sphere
comm_modify vel yes
region box block 0 4 0 4 0 4
create_box 1 box
create_atoms 1 single 1 1 1
create_atoms 1 single 1.9 1 1
set atom * diameter 1.0 density 1.0
pair_style exadem/sphere
pair_coeff * * kn 1e5 kt 3e4 mu 0.5 restitution 0.8
fix 1 all nve/sphere
timestep 0.005
run 0
"""
    limit = 2.0 / math.sqrt(3.5 * 3e4 / (math.pi / 12))
    msg = error_of(script)
    assert msg is not None and f"pair exadem/sphere: timestep 0.005 is beyond the stability limit {limit:.6g}" in msg, msg
    assert error_of(script.replace("pair_style exadem/sphere", "pair_style exadem/sphere stability warn")) is None


def test_insisting_runs_with_a_warning(tmp_path):
    log = run_lmp(WALL.format(z0=R, dt=1.05 * LIMIT, stability="stability warn") + "run 0\n", tmp_path)
    assert "WARNING: fix wall exadem/wall/plane: timestep" in log and "running anyway" in log, log


@pytest.mark.parametrize("n", [20, 100])
def test_the_stated_accuracy(tmp_path, n):
    """At dt = t_c/n the init report states the bound (pi/n)^2/2 on the restitution and
    contact-time error (validation/impacts measures about a third of it)."""
    tc = math.pi / math.sqrt(KN / MASS)
    log = run_lmp(WALL.format(z0=R, dt=tc / n, stability="") + "run 0\n", tmp_path)
    bound = 50.0 * (math.pi / n) ** 2
    assert f"timestep = t_c/{n}: restitution and contact time within {bound:.2g}%" in log, log


def test_bad_stability_keyword_is_named():
    msg = error_of(WALL.format(z0=R, dt=1e-3, stability="stability maybe"))
    assert msg is not None and "keyword 'stability' expects check or warn, got 'maybe'" in msg, msg


# A cube resting flat on a wall, tilted by 1e-6 rad: its four corner contacts act at once
# and it rocks on them.
CUBE = """
units lj
atom_style polyhedron
atom_modify map array
boundary p p f
comm_modify vel yes
region box block -3 3 -3 3 -1 5
create_box 1 box
exadem/shape 1 cube 1.0 radius 0.05 density 1.0
create_atoms 1 single 0 0 {z0}
exadem/orient all quat 1 5e-7 0 0
pair_style exadem/polyhedron
pair_coeff * * kn 1e4 kt 2e3 mu 0.5 damp 0
fix 1 all nve/polyhedron
fix g all gravity 1.0 vector 0 0 -1
fix wall all exadem/wall/plane point 0 0 0 normal 0 0 1 kn 1e4 kt 2e3 mu 0.5 damp 0
timestep {dt}
"""


def face_limit(tmp_path):
    """The stability limit the wall states for a face lying flat (asked at a timestep
    beyond it), and the single contact's."""
    log = run_lmp(CUBE.format(z0=0.55, dt=0.012) + "run 0\n", tmp_path)
    import re
    face = re.search(r"fix wall exadem/wall/plane: timestep 0.012 is beyond the stability limit (\S+) of a face "
                     r"lying flat on the wall \(4 corner contacts at once, its stiffest mode (\S+) kn/m\)", log)
    assert face, log
    assert "collision time of a face lying flat on the wall" in log and "4 corner contacts" in log
    # two cubes' faces: the corners of either over the other, 8 contacts at once
    assert "pair exadem/polyhedron: shortest collision time of a face lying flat" in log
    assert "(types 1 1, 8 contacts at once)" in log, log
    return float(face.group(1)), float(face.group(2))


def rocking(dt, steps=4000):
    """The largest angular speed of the resting cube over the run: below 1e-4 rad/s while
    the rocking keeps its start's size, growing to about 1 (corners lifting off, the cube
    chattering on the wall) when it is unstable."""
    lmp = new_lammps()
    commands(lmp, CUBE.format(z0=0.55 - 1.324 / 4e4, dt=dt))
    worst = 0.0
    for _ in range(steps // 20):
        lmp.command("run 20 pre no post no")
        w = lmp.extract_atom("omega")[0]
        worst = max(worst, math.sqrt(w[0] ** 2 + w[1] ** 2 + w[2] ** 2))
        if not worst < 1e3:
            break
    lmp.close()
    return worst


def test_a_face_lying_flat_is_stable_where_the_wall_says(tmp_path):
    """The corners of a face touching at once, their normal and tangential springs, rock
    the body faster than one contact oscillates: the wall warns (a run may never lay a
    face flat: no error) at the limit of that stiffest mode, and the integration holds
    just below it and turns unstable just above it (measured: 5e-5 rad/s at 0.98 of the
    limit, 0.1 to 1.8 at 1.02), both far below the one contact's limit."""
    limit, stiffest = face_limit(tmp_path)
    mass = 1.324085543677524    # (the rounded cube of edge 1, radius 0.05: exadem.shapes)
    assert 4.0 < stiffest < 8.0, stiffest    # beyond the 4 corners' translation alone
    single = 2.0 / math.sqrt(1e4 / mass)
    assert limit < 0.5 * single
    assert rocking(0.97 * limit) < 1e-3
    assert rocking(1.03 * limit) > 0.1
