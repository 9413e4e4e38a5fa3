# PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
# Copyright (2026) the PKG-EXADEM developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
"""The restitution of a sphero-polyhedron's impact against the linear spring-dashpot's closed
form, as a face, an edge or a corner comes down (n = 4, 2, 1 contacts for a cube; 3, 2, 1
for an octahedron) onto a plane wall or onto a frozen slab, without friction, so that the
body only translates. With the default (damping per_contact, as ExaDEM) the n contacts
are n parallel spring-dashpots, each damped with the whole mass: together a damping ratio
of Z sqrt(n), and the rebound is the restitution of that ratio. With damping per_pair each
takes the mass m/n and the body rebounds at the restitution asked for. dt = t_c/50 of the
n contacts, as in the sphere impacts."""
import math

import pytest

from conftest import commands, new_lammps, report

A, R, KN, E = 1.0, 0.1, 1e4, 0.5


def damping_ratio(e):
    l = math.log(e)
    return -l / math.sqrt(math.pi**2 + l * l)


def restitution(z):
    return math.exp(-math.pi * z / math.sqrt(1 - z * z))


def quat_turning(a, b):
    """The unit quaternion that turns unit vector a onto unit vector b."""
    ax = (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])
    s = math.sqrt(sum(c * c for c in ax))
    angle = math.acos(max(-1.0, min(1.0, sum(x * y for x, y in zip(a, b)))))
    return (math.cos(angle / 2),) + tuple(math.sin(angle / 2) * c / s for c in ax)


DOWN = (0.0, 0.0, -1.0)
INV3 = 1 / math.sqrt(3)
# shape, orientation, contacts in the impact
IMPACTS = [
    ("cube", "face", (1.0, 0.0, 0.0, 0.0), 4),
    ("cube", "edge", (math.cos(math.pi / 8), math.sin(math.pi / 8), 0.0, 0.0), 2),
    ("cube", "corner", quat_turning((-INV3, -INV3, -INV3), DOWN), 1),
    ("octahedron", "face", quat_turning((-INV3, -INV3, -INV3), DOWN), 3),
    ("octahedron", "edge", (math.cos(math.pi / 8), math.sin(math.pi / 8), 0.0, 0.0), 2),
    ("octahedron", "vertex", (1.0, 0.0, 0.0, 0.0), 1),
]


def rebound(shape, quat, n, damping, target, v=1.0, steps_per_tc=50):
    """Speed after / before of the body dropped at speed v, and its largest spin after."""
    law = f"kn {KN} kt 0 mu 0 restitution {E} damping {damping}"
    lmp = new_lammps()
    commands(lmp, f"""
units lj
atom_style polyhedron
atom_modify map array
boundary p p f
comm_modify vel yes
region box block -4 4 -4 4 -2 6
create_box 2 box
exadem/shape 1 {shape} {A} radius {R} density 1.0
exadem/shape 2 box 6 6 1 radius {R} density 1.0
create_atoms 1 single 0.3 0.2 2.0
group body type 1
exadem/orient body quat {quat[0]!r} {quat[1]!r} {quat[2]!r} {quat[3]!r}
velocity body set 0 0 {-v}
pair_style exadem/polyhedron
pair_coeff * * {law}
neighbor 0.2 bin
fix 1 body nve/polyhedron
""")
    if target == "wall":
        lmp.command(f"fix w body exadem/wall/plane point 0 0 0 normal 0 0 1 {law}")
    else:
        # the slab's top face at z = 0: its core 1 thick, rounded by R
        commands(lmp, f"create_atoms 2 single 0 0 {-0.5 - R}\ngroup slab type 2\nfix frz slab freeze")
    body = lambda: list(lmp.numpy.extract_atom("id")[:lmp.extract_global("nlocal")]).index(1)
    mass = lmp.numpy.extract_atom("rmass")[body()]
    tc = math.pi / math.sqrt(n * KN / mass)
    dt = tc / steps_per_tc
    lmp.command(f"timestep {dt!r}")
    lmp.command(f"run {int(round(2.0 / v / dt))}")
    vel = lmp.numpy.extract_atom("v")[body()].copy()
    spin = abs(lmp.numpy.extract_atom("omega")[body()]).max()
    lmp.close()
    return vel[2] / v, spin


@pytest.mark.parametrize("target", ["wall", "slab"])
@pytest.mark.parametrize("shape, name, quat, n", IMPACTS, ids=[f"{s}-{k}" for s, k, _, _ in IMPACTS])
def test_rebound_per_contact_and_per_pair(shape, name, quat, n, target):
    z = damping_ratio(E)
    expected_contact = restitution(z * math.sqrt(n))
    e_contact, spin_contact = rebound(shape, quat, n, "per_contact", target)
    e_pair, spin_pair = rebound(shape, quat, n, "per_pair", target)
    report(f"{shape} {name} down on a {target} (n = {n}), restitution {E}: per_contact "
           f"{e_contact:.4f} (n parallel dashpots: {expected_contact:.4f}), per_pair {e_pair:.4f}")
    assert max(spin_contact, spin_pair) < 1e-6    # the impact goes through the mass center
    assert abs(e_contact / expected_contact - 1) < 0.02
    assert abs(e_pair / E - 1) < 0.02



@pytest.mark.parametrize("shape, name, quat, n", IMPACTS, ids=[f"{s}-{k}" for s, k, _, _ in IMPACTS])
def test_the_pair_and_the_wall_take_the_same_step(shape, name, quat, n):
    """A body on a frozen slab (pair style) and on a plane wall (wall fix): the same law,
    onset weighting and settlement, so the same rebound to round-off."""
    for damping in ("per_contact", "per_pair"):
        e_wall, _ = rebound(shape, quat, n, damping, "wall")
        e_slab, _ = rebound(shape, quat, n, damping, "slab")
        assert abs(e_slab / e_wall - 1) < 1e-3, (damping, e_wall, e_slab)


def test_the_restitution_converges_at_second_order():
    """A cube's corner on the slab: the error of the rebound falls by about 4 when dt is
    halved, as for spheres (the onset and the end of a contact both corrected). (Coarser
    steps scatter about that trend with where the onset and the end fall within a step.)"""
    errors = [abs(rebound("cube", IMPACTS[2][2], 1, "per_contact", "slab", steps_per_tc=k)[0] - E)
              for k in (40, 80, 160)]
    report(f"cube corner on the slab, restitution error at t_c/40, /80, /160: "
           + ", ".join(f"{e:.2e}" for e in errors))
    assert errors[0] / errors[1] > 3 and errors[1] / errors[2] > 3, errors


def test_an_oblique_impact_keeps_the_angular_momentum():
    """Two free cubes, turned at random, meet off-center with friction and damping: the
    contact forces act at one point for both bodies, and so does the settlement at the end
    of a contact (at its feature pair's point now), so the total angular momentum (orbital
    and spin, about the origin) is kept to round-off: measured 7.9e-14 relative here (2.4e-6
    when the settlement used the lever arms of the last step, whose ends part by one
    drift; arms on the wrong bodies give 1e-2)."""
    import numpy as np
    lmp = new_lammps()
    commands(lmp, f"""
units lj
atom_style polyhedron
atom_modify map array
boundary f f f
comm_modify vel yes
region box block -6 6 -6 6 -6 6
create_box 1 box
exadem/shape 1 cube {A} radius {R} density 1.0
create_atoms 1 single -1.2 0.35 0.2
create_atoms 1 single 1.2 -0.1 -0.25
exadem/orient all random 11
velocity all set 0 0 0
set atom 1 vx 1.0 vy 0.1
set atom 2 vx -1.0 vz 0.2
pair_style exadem/polyhedron
pair_coeff * * kn {KN} kt {KN * 2 / 7} mu 0.5 restitution 0.5
neighbor 0.3 bin
fix 1 all nve/polyhedron
""")
    mass = lmp.numpy.extract_atom("rmass")[0]
    lmp.command(f"timestep {math.pi / math.sqrt(KN / mass) / 50!r}")

    def angular_momentum():
        x = lmp.numpy.extract_atom("x")[:2]
        v = lmp.numpy.extract_atom("v")[:2]
        m = lmp.numpy.extract_atom("rmass")[:2]
        spin = lmp.numpy.extract_atom("angmom")[:2]
        return (m[:, None] * np.cross(x, v)).sum(axis=0) + spin.sum(axis=0)

    lmp.command("run 0")
    before = angular_momentum()
    lmp.command("run 4000")
    after = angular_momentum()
    spin = abs(lmp.numpy.extract_atom("omega")[:2]).max()
    vx = lmp.numpy.extract_atom("v")[:2, 0].copy()
    lmp.close()
    assert spin > 1e-2 and vx[0] < 0.9    # they met, off-center, and turned
    assert abs(after - before).max() < 1e-11 * max(1.0, abs(before).max()), (before, after)
