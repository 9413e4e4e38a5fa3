# PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
# Copyright (2026) the PKG-EXADEM developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
"""The numerical extremes: stiffness from 1e2 to 1e12 (timestep from the t_c rule), a
mass ratio of 1e4 between neighbors, damping near 0 and near critical, mu = 0 and 10, a
drum above Froude 1, deep overlaps, near-zero relative velocity. Each run must stay
finite with its energy bounded by what it started with (or conserved where nothing
dissipates), and end where the physics puts it."""
import math

import numpy as np
import pytest

from conftest import commands, new_lammps, report, run_lmp

R = 0.5
MASS = 4.0 / 3.0 * math.pi * R**3    # density 1


def collision_time(kn, meff, damp=0.0):
    return math.pi / math.sqrt(kn / meff * (1.0 - damp * damp))


def energy(lmp):
    """Kinetic (translation and rotation) plus the contacts' elastic energy (thermo pe,
    not normalized)."""
    n = lmp.extract_global("nlocal")
    v, w = lmp.numpy.extract_atom("v")[:n], lmp.numpy.extract_atom("omega")[:n]
    m, r = lmp.numpy.extract_atom("rmass")[:n], lmp.numpy.extract_atom("radius")[:n]
    kinetic = 0.5 * m * (np.sum(v * v, axis=1) + 0.4 * r * r * np.sum(w * w, axis=1))
    return float(np.sum(kinetic)) + lmp.get_thermo("pe")


def finite_state(lmp):
    n = lmp.extract_global("nlocal")
    return all(np.isfinite(lmp.numpy.extract_atom(name)[:n]).all()
               for name in ("x", "v", "omega", "f", "torque"))


# A periodic block of spheres on a lattice 1% closer than their diameter, each moved
# at random by up to 5% of it: every neighbor pair starts compressed, unevenly, so the
# springs release their energy at once.
PACKET = """
units lj
atom_style sphere
atom_modify map array
boundary p p p
comm_modify vel yes
region box block 0 {L} 0 {L} 0 {L} units box
create_box 2 box
lattice sc {spacing}
create_atoms 1 box
set type 1 diameter 1.0 density 1.0
set type 1 type/fraction 2 0.5 2931
set type 2 diameter 1.0 density {heavy}
displace_atoms all random 0.05 0.05 0.05 4711 units box
pair_style exadem/sphere
pair_coeff * * kn {kn} kt {kt} mu {mu} damp {damp}
neighbor 0.2 bin
fix 1 all nve/sphere
timestep {dt}
thermo_style custom step ke pe
thermo_modify norm no
run 0
"""


def packet(kn, damp=0.3, heavy=1.0, mu=0.5, cells=4):
    spacing = 0.99
    lmp = new_lammps()
    # t_c/20 of the lightest pair (both density 1), undamped: the rule the package states
    dt = collision_time(kn, MASS / 2) / 20
    commands(lmp, PACKET.format(L=cells * spacing, spacing=spacing ** -3, heavy=heavy, kn=kn,
                                kt=2.0 / 7.0 * kn, mu=mu, damp=damp, dt=dt))
    return lmp, dt


def run_packet(lmp, steps, every=50):
    energies = [energy(lmp)]
    for _ in range(steps // every):
        lmp.command(f"run {every} pre no post no")
        assert finite_state(lmp)
        energies.append(energy(lmp))
    return np.array(energies)


@pytest.mark.parametrize("kn", [1e2, 1e6, 1e12])
def test_stiffness_from_1e2_to_1e12(kn):
    """The same packet at any stiffness (the timestep following t_c): its dynamics in
    units of t_c are the same, so its energy falls by the same fraction."""
    lmp, _ = packet(kn)
    e = run_packet(lmp, 1000)
    lmp.close()
    report(f"packet kn {kn:.0e}: energy {e[0]:.4g} -> {e[-1]:.4g} ({e[-1] / e[0]:.4f}) in 50 t_c")
    # damped: it only falls (velocity Verlet's own O((w dt)^2) wobble aside)
    assert e[0] > 0 and (np.diff(e) <= 1e-3 * e[0]).all() and e.max() <= (1 + 1e-3) * e[0]
    assert 0.0 < e[-1] / e[0] < 0.5


def test_stiffness_scales_out():
    fractions = []
    for kn in (1e2, 1e12):
        lmp, _ = packet(kn)
        e = run_packet(lmp, 1000)
        lmp.close()
        fractions.append(e[-1] / e[0])
    assert abs(fractions[0] - fractions[1]) < 1e-6 * fractions[0]


def test_mass_ratio_1e4_between_neighbors():
    """Half the spheres 1e4 times heavier, the timestep from the lightest pair: the
    light ones rattle between heavy ones without gaining energy."""
    lmp, _ = packet(1e4, heavy=1e4)
    e = run_packet(lmp, 2000)
    v = lmp.numpy.extract_atom("v")[: lmp.extract_global("nlocal")]
    lmp.close()
    assert (np.diff(e) <= 1e-3 * e[0]).all() and e.max() <= (1 + 1e-3) * e[0]
    assert np.abs(v).max() < math.sqrt(2.0 * e[0] / MASS)    # no sphere faster than all the energy allows


@pytest.mark.parametrize("damp", [1e-6, 0.999])
def test_damping_near_zero_and_near_critical(damp):
    """Without friction (mu 0) only the dashpot dissipates."""
    lmp, _ = packet(1e4, damp=damp, mu=0.0)
    e = run_packet(lmp, 2000)
    lmp.close()
    if damp < 0.01:
        # nothing dissipates: velocity Verlet keeps the energy within its O((w dt)^2)
        assert np.abs(e / e[0] - 1.0).max() < 0.02
    else:
        assert (np.diff(e) <= 1e-3 * e[0]).all() and e[-1] < 0.05 * e[0]


WALL = """
units lj
atom_style sphere
atom_modify map array
boundary p p f
comm_modify vel yes
region box block -20 20 -3 3 -1 10 units box
create_box 1 box
create_atoms 1 single 0 0 {z0} units box
set atom * diameter 1.0 density 1.0
velocity all set {vx} 0 {vz}
fix 1 all nve/sphere
fix w all exadem/wall/plane point 0 0 0 normal 0 0 1 kn 1e5 kt {kt} mu {mu} damp 0.2
timestep {dt}
thermo_style custom step ke pe
thermo_modify norm no
run 0
"""


@pytest.mark.parametrize("mu", [0.0, 10.0])
def test_friction_zero_and_ten(mu):
    """An oblique impact: without friction the sphere keeps its tangential velocity and
    does not spin; with mu = 10 the contact sticks and the sphere leaves turning, with
    no more energy than it came with."""
    kn = 1e5
    dt = collision_time(kn, MASS) / 50
    lmp = new_lammps()
    commands(lmp, WALL.format(z0=R + 0.01, vx=1.0, vz=-1.0, kt=2.0 / 7.0 * kn, mu=mu, dt=dt))
    e0 = energy(lmp)
    lmp.command("run 2000 pre no post no")
    v = lmp.numpy.extract_atom("v")[0].copy()
    w = lmp.numpy.extract_atom("omega")[0].copy()
    e1 = energy(lmp)
    lmp.close()
    assert v[2] > 0    # rebounded
    assert e1 <= e0 * (1 + 1e-12)
    if mu == 0.0:
        assert abs(v[0] - 1.0) < 1e-12 and np.abs(w).max() < 1e-12
    else:
        assert abs(w[1]) > 0.5 and abs(v[0]) < 1.0


def test_drum_above_froude_one_centrifuges():
    """omega^2 R / g = 4: the spheres are carried up and pressed on the mantle, turning
    with the drum at distance R - r from its axis (rolling resistance on the mantle: a
    sphere free to roll would stay at the bottom, rolling in place)."""
    radius, g = 3.0, 1.0
    omega = math.sqrt(4.0 * g / radius)
    kn = 1e4
    dt = collision_time(kn, MASS, 0.3) / 25
    lmp = new_lammps()
    commands(lmp, f"""
units lj
atom_style sphere
atom_modify map array
boundary f f p
comm_modify vel yes
region box block -3.2 3.2 -3.2 3.2 0 1.2 units box
create_box 1 box
create_atoms 1 single -1.0 -2.4 0.6 units box
create_atoms 1 single 0.0 -2.45 0.6 units box
create_atoms 1 single 1.0 -2.4 0.6 units box
set atom * diameter 1.0 density 1.0
pair_style exadem/sphere
pair_coeff * * kn {kn} kt {2 / 7 * kn} mu 0.5 damp 0.3
fix g all gravity {g} vector 0 -1 0
fix d all exadem/wall/cylinder axis z center 0 0 0 radius {radius} omega {omega} kn {kn} kt {2 / 7 * kn} mu 0.8 damp 0.3 rolling {0.1 * kn} 0.5
fix 1 all nve/sphere
timestep {dt}
thermo_style custom step ke pe
thermo_modify norm no
run {int(60.0 / dt)}
""")
    x = lmp.numpy.extract_atom("x")[:3].copy()
    v = lmp.numpy.extract_atom("v")[:3].copy()
    assert finite_state(lmp)
    lmp.close()
    rho = np.hypot(x[:, 0], x[:, 1])
    # angular velocity about the axis of each sphere's center
    turn = (x[:, 0] * v[:, 1] - x[:, 1] * v[:, 0]) / rho**2
    report(f"drum at Froude 4: distance from the axis {rho}, turning {turn / omega} x omega")
    assert np.abs(rho - (radius - R)).max() < 0.01
    assert np.abs(turn / omega - 1.0).max() < 0.02


def two_spheres(distance, dt, extra="", steps=0):
    """Two unit spheres on the x axis, distance apart (center to center), kn 1e4."""
    lmp = new_lammps()
    commands(lmp, f"""
units lj
atom_style sphere
atom_modify map array
boundary p p p
comm_modify vel yes
region box block -5 5 -5 5 -5 5 units box
create_box 1 box
create_atoms 1 single 0 0 0 units box
create_atoms 1 single {distance} 0 0 units box
set atom * diameter 1.0 density 1.0
{extra}
pair_style exadem/sphere
pair_coeff * * kn 1e4 kt {2 / 7 * 1e4} mu 0.5 damp 0.2
fix 1 all nve/sphere
timestep {dt}
thermo_style custom step ke pe
run {steps}
""")
    return lmp


def test_deep_overlap_separates_within_the_energy_bound():
    """Two spheres created half a radius into each other fly apart no faster than the
    spring's stored energy allows."""
    kn, dn = 1e4, 0.5 * R
    meff = MASS / 2
    lmp = two_spheres(2 * R - dn, collision_time(kn, meff) / 20, steps=500)
    v = lmp.numpy.extract_atom("v")[:2].copy()
    x = lmp.numpy.extract_atom("x")[:2].copy()
    assert finite_state(lmp)
    lmp.close()
    vrel = abs(v[1, 0] - v[0, 0])
    bound = math.sqrt(kn * dn * dn / meff)    # all of kn dn^2 / 2 into m_eff vrel^2 / 2
    assert x[1, 0] - x[0, 0] > 2 * R    # apart
    assert 0.3 * bound < vrel < bound


def test_near_zero_relative_velocity():
    """Touching spheres sliding past each other at 1e-12: finite forces, no spurious
    motion (the spring of a 1e-9 overlap pushes them apart at a speed of order w0 1e-9)."""
    lmp = two_spheres(2 * R - 1e-9, collision_time(1e4, MASS / 2) / 50, steps=200,
                      extra="velocity all set 0 0 0\nset atom 2 vy 1e-12")
    assert finite_state(lmp)
    v = lmp.numpy.extract_atom("v")[:2].copy()
    lmp.close()
    assert np.abs(v).max() < 1e-6


def tiny_cube(z_above, law, dt, quat=(1, 0, 0, 0), v=0.0, gravity=0.0, radius=1e-4):
    """A unit cube of Minkowski radius 1e-4 over a frozen slab of the same radius
    (test_polyhedron_contacts' scene), its lowest point z_above over the slab's surface."""
    from test_polyhedron_contacts import cube_on_floor
    reach = math.sqrt(3) / 2 if quat != (1, 0, 0, 0) else 0.5    # corner down, or face
    return cube_on_floor(0.5 + 2 * radius + reach + z_above, law, dt, quat=quat, v=(0, 0, -v),
                         gravity=(gravity, 0, 0, -1) if gravity else None, radius=radius)


def body_energy(lmp):
    """Kinetic energy of the cube (atom 2): translation and rotation (omega . L / 2)."""
    m = lmp.numpy.extract_atom("rmass")[1]
    v = lmp.numpy.extract_atom("v")[1]
    w, L = lmp.numpy.extract_atom("omega")[1], lmp.numpy.extract_atom("angmom")[1]
    return 0.5 * m * float(v @ v) + 0.5 * float(w @ L)


def test_tiny_minkowski_radius_rests_with_the_analytic_overlap():
    """A cube of radius 1e-4 on its face: the 4 corners carry m g, overlap m g / (4 kn)
    (a quarter of the radius), no rotation."""
    kn, g = 1e4, 1.0
    mass = 1.0 + 6e-4 + 3 * math.pi * 1e-8 + 4 / 3 * math.pi * 1e-12    # the rounded volume
    overlap = mass * g / (4 * kn)
    dt = math.pi * math.sqrt(mass / kn) / 50
    lmp = tiny_cube(0.0, f"kn {kn} kt {kn * 2 / 7} mu 0.5 damp 0.5", dt, gravity=g)
    lmp.command("run 20000")
    x = lmp.numpy.extract_atom("x")[1].copy()
    q = lmp.numpy.extract_compute("q", 1, 2)[1].copy()
    assert finite_state(lmp)
    lmp.close()
    sunk = (0.5 + 2e-4 + 0.5) - x[2]
    assert abs(sunk / overlap - 1) < 1e-4
    assert abs(abs(q[0]) - 1) < 1e-12


def test_tiny_minkowski_radius_elastic_corner_impact():
    """Dropped on a corner at a speed whose peak overlap is a fifth of the radius,
    without damping or friction: the energy of the impact is kept."""
    from test_polyhedron_contacts import CORNER
    kn, v = 1e6, 0.02
    dt = math.pi * math.sqrt(1.0 / kn) / 60
    lmp = tiny_cube(1e-4, f"kn {kn} kt 0 mu 0 damp 0", dt, quat=CORNER, v=v)
    lmp.command("run 0")
    e0 = body_energy(lmp)
    lmp.command(f"run {int(2e-2 / v / dt)}")
    e1 = body_energy(lmp)
    vz = lmp.numpy.extract_atom("v")[1][2]
    assert finite_state(lmp)
    lmp.close()
    assert vz > 0    # rebounded
    assert abs(e1 / e0 - 1) < 2e-3


DEEP_CUBES = """units lj
atom_style polyhedron
atom_modify map array
region box block -5 5 -5 5 -5 5
create_box 1 box
exadem/shape 1 cube 1 radius 0.1
create_atoms 1 single 0 0 0
create_atoms 1 single 0.05 0.03 {z}
comm_modify vel yes
pair_style exadem/polyhedron
pair_coeff * * kn 1e4 kt 2857 mu 0.5 damp 0.1
fix 1 all nve/polyhedron
compute ke all ke
thermo_style custom step c_ke
thermo_modify format float %.12g
timestep 0.0005
thermo 1000
run 3000
"""


@pytest.mark.parametrize("z", [0.9, 0.7])
def test_polyhedra_in_each_other_warn_and_stay_finite(tmp_path, z):
    """Two unit cubes of rounding 0.1 created with their cores in each other (centres
    z apart, closer than their inner balls of radius 0.5): the feature tests see only the
    rounded surfaces, so the contact is ill-defined; the run says so, and it stays finite
    with the kinetic energy below the elastic energy the overlap could hold."""
    log = run_lmp(DEEP_CUBES.format(z=z), tmp_path)
    assert "closer than the balls inside their cores" in log, log[-2000:]
    ke = [float(l.split()[1]) for l in log.splitlines() if l.split()[:1] in (["1000"], ["2000"], ["3000"])]
    assert len(ke) == 3 and all(np.isfinite(ke))
    dn = 1.2 - z                       # overlap of the rounded faces, on the axis
    bound = 8 * 1e4 * dn * dn / 2      # 8 corner contacts of a face on a face, each kn dn^2/2
    report(f"cubes with cores {1.0 - z:.1f} in each other: kinetic energy {max(ke):.4g}, "
           f"bound {bound:.4g}")
    assert max(ke) < bound


def test_polyhedra_in_contact_do_not_warn(tmp_path):
    log = run_lmp(DEEP_CUBES.format(z=1.15), tmp_path)
    assert "closer than the balls inside their cores" not in log
