# PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
# Copyright (2026) the PKG-EXADEM developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
"""Hertz-Mindlin coefficient sets (pair_coeff ... hertz E .. nu ..) through LAMMPS against
the analytic Hertz impact (Johnson 1985): contact time 2.9433 dn_max / v with dn_max =
(15 m* v^2 / (16 E* sqrt(R*)))^(2/5), the restitution asked at any impact velocity,
mixed materials, a wall's own material and a resting sphere's overlap; the bad input."""
import math

import numpy as np
import pytest

from conftest import commands, error_of, new_lammps, report

R = 0.005        # sphere radius (m)
RHO = 2500.0     # density (kg/m^3)
MASS = RHO * 4.0 / 3.0 * math.pi * R**3
E, NU = 1.0e8, 0.3
# t_c = 2.9432752 dn_max / v, 2.9432752 = (4/5) B(2/5, 1/2)
HERTZ_TC = 0.8 * math.gamma(0.4) * math.gamma(0.5) / math.gamma(0.9)


def estar(e1, nu1, e2, nu2):
    return 1.0 / ((1 - nu1**2) / e1 + (1 - nu2**2) / e2)


# the box every sphere scene here starts from (SI units, one atom type)
SI_BOX = """units si
atom_style sphere
atom_modify map array
boundary f f f
comm_modify vel yes
region box block -0.03 0.03 -0.03 0.03 -0.03 0.03
create_box 1 box"""


def analytic(meff, reff, es, v):
    """Largest overlap and duration of the undamped Hertz impact (independent of the code)."""
    dn_max = (15.0 * meff * v * v / (16.0 * es * math.sqrt(reff))) ** 0.4
    return dn_max, HERTZ_TC * dn_max / v


def impact(coeff, v, steps_per_tc=200, wall=None, radius2=R):
    """Head-on impact at relative normal velocity v: two spheres (radii R and radius2,
    pair_coeff 1 1 COEFF), or one sphere onto a plane wall (WALL: its law keywords).
    Returns contact time, largest overlap and restitution."""
    meff = MASS / 2 if wall is None else MASS
    if wall is None and radius2 != R:
        m2 = RHO * 4.0 / 3.0 * math.pi * radius2**3
        meff = MASS * m2 / (MASS + m2)
    reff = R if wall else R * radius2 / (R + radius2)
    # an estimate of t_c sets the timestep (the stiffer material of the call)
    _, tc = analytic(meff, reff, estar(E, NU, E, NU) / 2, v)
    dt = tc / steps_per_tc
    gap = 20.37 * v * dt    # onset between two steps
    lmp = new_lammps()
    if wall is None:
        atoms = f"""create_atoms 1 single {-R - gap / 2} 0 0
        create_atoms 1 single {radius2 + gap / 2} 0 0
        set atom 1 diameter {2 * R} density {RHO}
        set atom 2 diameter {2 * radius2} density {RHO}
        set atom 1 vx {v / 2}
        set atom 2 vx {-v / 2}
        pair_style exadem/sphere
        pair_coeff 1 1 {coeff}"""
    else:
        atoms = f"""create_atoms 1 single {-0.02 + R + gap} 0 0
        set atom 1 diameter {2 * R} density {RHO}
        set atom 1 vx {-v}
        pair_style exadem/sphere
        pair_coeff 1 1 {coeff}
        fix w all exadem/wall/plane point -0.02 0 0 normal 1 0 0 {wall}"""
    commands(lmp, f"""
        {SI_BOX}
        {atoms}
        neighbor 0.001 bin
        neigh_modify every 1 delay 0 check no
        fix 1 all nve/sphere
        timestep {dt}
        run 0
    """)

    def gap_now():
        x = lmp.numpy.extract_atom("x")
        if wall is None:
            return float(np.linalg.norm(x[1] - x[0]) - R - radius2)
        return float(x[0][0] + 0.02 - R)

    def velocity():
        vel = lmp.numpy.extract_atom("v")
        return float(vel[0][0] - vel[1][0]) if wall is None else float(-vel[0][0])

    g_prev, t, t_in, t_out, deepest = gap, 0.0, None, None, 0.0
    for _ in range(20 * steps_per_tc):
        lmp.command("run 1 pre no post no")
        t += dt
        g = gap_now()
        deepest = max(deepest, -g)
        if t_in is None and g < 0.0:
            t_in = t - dt * g / (g - g_prev)
        if t_in is not None and g >= 0.0:
            t_out = t - dt * g / (g - g_prev)
            break
        g_prev = g
    lmp.command("run 1 pre no post no")
    e = -velocity() / v
    lmp.close()
    assert t_out is not None, "the contact did not end"
    return dict(tc=t_out - t_in, dn_max=deepest, e=e, meff=meff, reff=reff)


@pytest.mark.parametrize("v", [1.0, 0.05])
def test_elastic_hertz_impact_matches_the_analytic_solution(v):
    res = impact(f"hertz E {E} nu {NU} mu 0.5 restitution 1", v)
    dn_max, tc = analytic(res["meff"], res["reff"], estar(E, NU, E, NU), v)
    report(f"Hertz impact v={v}, dt=t_c/200: contact time {res['tc'] / tc - 1:+.3%}, "
           f"largest overlap {res['dn_max'] / dn_max - 1:+.3%}, restitution {res['e']:.5f}")
    assert abs(res["tc"] / tc - 1) < 0.01
    assert abs(res["dn_max"] / dn_max - 1) < 0.01
    assert abs(res["e"] - 1) < 0.01


@pytest.mark.parametrize("e", [0.9, 0.5, 0.2])
def test_hertz_restitution_is_the_one_asked_at_any_velocity(e):
    for v in (2.0, 0.02):
        res = impact(f"hertz E {E} nu {NU} mu 0.5 restitution {e}", v)
        report(f"Hertz impact e={e} v={v}: restitution {res['e'] / e - 1:+.3%}")
        assert abs(res["e"] / e - 1) < 0.01


def test_mixed_materials_and_unequal_spheres():
    """pair_coeff with two materials (type I's, type J's) and spheres of radii R and 2R:
    E* of the two materials, R* and m* of the pair."""
    e2, nu2 = 4.0e8, 0.2
    res = impact(f"hertz E {E} {e2} nu {NU} {nu2} mu 0.5 restitution 1", 0.5, radius2=2 * R)
    dn_max, tc = analytic(res["meff"], res["reff"], estar(E, NU, e2, nu2), 0.5)
    assert abs(res["tc"] / tc - 1) < 0.01
    assert abs(res["dn_max"] / dn_max - 1) < 0.01


def test_wall_of_its_own_material():
    """A sphere on a plane wall: R* the sphere's radius, m* its mass, E* of the sphere's
    material and the wall's (the second values)."""
    ew, nuw = 2.0e9, 0.25
    res = impact(f"hertz E {E} nu {NU} mu 0.5 restitution 1", 0.3,
                 wall=f"hertz E {E} {ew} nu {NU} {nuw} mu 0.5 restitution 1")
    dn_max, tc = analytic(MASS, R, estar(E, NU, ew, nuw), 0.3)
    assert abs(res["tc"] / tc - 1) < 0.01
    assert abs(res["dn_max"] / dn_max - 1) < 0.01
    res = impact(f"hertz E {E} nu {NU} mu 0.5 restitution 1", 0.3,
                 wall=f"hertz E {E} {ew} nu {NU} {nuw} mu 0.5 restitution 0.6")
    assert abs(res["e"] / 0.6 - 1) < 0.01


def test_resting_sphere_sinks_to_the_hertz_overlap():
    """A sphere settled on a Hertz floor under gravity: 4/3 E* sqrt(R) dn^(3/2) = m g."""
    lmp = new_lammps()
    commands(lmp, f"""
        {SI_BOX}
        create_atoms 1 single 0 0 {R + 1e-5}
        set atom 1 diameter {2 * R} density {RHO}
        pair_style exadem/sphere
        pair_coeff 1 1 hertz E {E} nu {NU} mu 0.5 restitution 0.3
        fix w all exadem/wall/plane point 0 0 0 normal 0 0 1 hertz E {E} nu {NU} mu 0.5 restitution 0.3
        fix g all gravity 9.81 vector 0 0 -1
        fix 1 all nve/sphere
        timestep 2e-6
        run 40000
    """)
    z = float(lmp.numpy.extract_atom("x")[0][2])
    vz = float(lmp.numpy.extract_atom("v")[0][2])
    lmp.close()
    dn = R - z
    expected = (MASS * 9.81 / (4.0 / 3.0 * estar(E, NU, E, NU) * math.sqrt(R))) ** (2.0 / 3.0)
    report(f"resting sphere on a Hertz floor: overlap {dn:.6e}, (3 m g / (4 E* sqrt R))^(2/3) = "
           f"{expected:.6e}")
    assert abs(vz) < 1e-4
    assert abs(dn / expected - 1) < 1e-3


SPHERE = """
units si
atom_style sphere
region box block -1 1 -1 1 -1 1
create_box 2 box
pair_style exadem/sphere
"""


@pytest.mark.parametrize("coeff, expected", [
    ("hertz E 0 nu 0.3 mu 0.5 restitution 0.5", "E (Young's modulus) must be > 0, got 0"),
    ("hertz E -1e9 nu 0.3 mu 0.5 restitution 0.5", "E (Young's modulus) must be > 0, got -1e9"),
    ("hertz E 1e9 nu 0.6 mu 0.5 restitution 0.5", "nu (Poisson's ratio) must be in (-1, 0.5], got 0.6"),
    ("hertz E 1e9 nu -1 mu 0.5 restitution 0.5", "nu (Poisson's ratio) must be in (-1, 0.5], got -1"),
    ("hertz E 1e9 1e10 nu 0.3 0.7 mu 0.5 restitution 0.5", "nu (Poisson's ratio) must be in (-1, 0.5], got 0.7"),
    ("hertz E 1e9 nu 0.3 kn 1e5 mu 0.5 restitution 0.5", "keyword 'kn' is the linear law's"),
    ("kn 1e5 kt 1e4 E 1e9 mu 0.5 restitution 0.5", "keyword 'E' is Hertz-Mindlin's: add the keyword 'hertz'"),
    ("kn 1e5 kt 1e4 nu 0.3 mu 0.5 restitution 0.5", "keyword 'nu' is Hertz-Mindlin's"),
    ("hertz E 1e9 nu 0.3 mu 0.5 gamman 5", "takes restitution or damp, not gamman"),
    ("hertz nu 0.3 mu 0.5 restitution 0.5", "missing keyword E"),
    ("hertz E 1e9 mu 0.5 restitution 0.5", "missing keyword nu"),
    ("hertz E 1e9 nu 0.3 mu 0.5", "missing keyword restitution or damp"),
    ("hertz E 1e9 nu 0.3 mu 0.5 restitution 0.5 tangential sideways", "expects displacement or incremental, got 'sideways'"),
    ("hertz E 1e9 nu 0.3 mu 0.5 restitution 0.5 hertz", "keyword 'hertz' given twice"),
    ("hertz E nan nu 0.3 mu 0.5 restitution 0.5", "not a finite number"),
])
def test_bad_hertz_coefficients_are_named(coeff, expected):
    msg = error_of(SPHERE + f"pair_coeff 1 1 {coeff}\n")
    assert msg is not None and f"pair_coeff 1 1: " in msg, msg
    assert expected[:60] in msg, msg


def test_impact_velocity_keyword():
    assert "impact_velocity must be > 0, got -1" in error_of(SPHERE.replace(
        "pair_style exadem/sphere", "pair_style exadem/sphere impact_velocity -1"))


def test_cube_on_a_hertz_wall_rests_on_its_four_corners():
    """A cube (edge 1, Minkowski radius 0.1) face down on a plane wall under gravity: each
    of its four lower vertices' balls carries m g / 4 with R* = 0.1, 4/3 E* sqrt(R*)
    dn^(3/2) = m g / 4."""
    radius, edge, g, es = 0.1, 1.0, 1.0, 1e4
    e = 2.0 * es * (1 - 0.3**2)
    lmp = new_lammps()
    commands(lmp, f"""
        units lj
        atom_style polyhedron
        atom_modify map array
        boundary p p f
        comm_modify vel yes
        region box block -3 3 -3 3 -1 4
        create_box 1 box
        create_atoms 1 single 0 0 {edge / 2 + radius + 0.002}
        exadem/shape 1 cube {edge} radius {radius} density 1.0
        exadem/orient all quat 1 0 0 0
        pair_style exadem/polyhedron
        pair_coeff * * kn 1e4 kt 3e3 mu 0.5 damp 0.5
        fix w all exadem/wall/plane point 0 0 0 normal 0 0 1 hertz E {e} nu 0.3 mu 0.5 damp 0.5
        fix g all gravity {g} vector 0 0 -1
        fix 1 all nve/polyhedron
        timestep 2e-3
        run 20000
    """)
    z = float(lmp.numpy.extract_atom("x")[0][2])
    mass = float(lmp.numpy.extract_atom("rmass")[0])
    lmp.close()
    dn = edge / 2 + radius - z
    expected = (mass * g / 4 / (4.0 / 3.0 * es * math.sqrt(radius))) ** (2.0 / 3.0)
    report(f"cube on a Hertz wall: overlap {dn:.6e}, (3 m g / (16 E* sqrt r))^(2/3) = {expected:.6e}")
    assert abs(dn / expected - 1) < 1e-3


CUBE_ON_SLAB = """
units lj
atom_style polyhedron
atom_modify map array
boundary p p f
comm_modify vel yes
region box block -4 4 -4 4 -2 6
create_box 2 box
create_atoms 2 single 0 0 0
create_atoms 1 single 0 0 {z}
exadem/shape 1 cube 1.0 radius 0.1 density 1.0
exadem/shape 2 box 6 6 1 radius 0.1 density 1.0
exadem/orient all quat 1 0 0 0
group slab type 2
group cube type 1
exadem/orient cube quat {q}
velocity cube set 0 0 {vz}
pair_style exadem/polyhedron
pair_coeff * * hertz E {e} nu 0.3 mu 0.5 {damping}
neighbor 0.2 bin
fix frz slab freeze
fix 1 cube nve/polyhedron
timestep {dt}
"""


def test_cube_corner_on_a_slab_is_a_hertz_impact():
    """A cube (Minkowski radius 0.1) falling corner down, its body diagonal vertical, onto
    a frozen slab: one vertex-face contact through its center, R* the vertex's ball
    radius 0.1, m* the cube's mass: Hertz's contact time and largest overlap."""
    es, r, v = 1e4, 0.1, 0.5
    e = 2.0 * es * (1 - 0.3**2)
    # the rotation taking the diagonal (1, 1, 1)/sqrt(3) onto -z
    angle = math.acos(-1.0 / math.sqrt(3.0))
    axis = np.array([-1.0, 1.0, 0.0]) / math.sqrt(2.0)
    q = [math.cos(angle / 2)] + list(math.sin(angle / 2) * axis)
    corner = math.sqrt(3.0) / 2 + r    # center to the bottom ball's surface
    top = 0.5 + r
    gap = 1e-3
    lmp = new_lammps()
    commands(lmp, CUBE_ON_SLAB.format(z=top + corner + gap, q=" ".join(map(repr, q)), vz=-v, e=e,
                                      damping="restitution 1", dt=2e-4))
    mass = float(lmp.numpy.extract_atom("rmass")[1])
    dn_max, tc = analytic(mass, r, es, v)
    lmp.command(f"timestep {tc / 400}")
    t, t_in, t_out, deepest, g_prev = 0.0, None, None, 0.0, gap
    for _ in range(20000):
        lmp.command("run 1 pre no post no")
        t += tc / 400
        g = float(lmp.numpy.extract_atom("x")[1][2]) - top - corner
        deepest = max(deepest, -g)
        if t_in is None and g < 0.0:
            t_in = t - (tc / 400) * g / (g - g_prev)
        if t_in is not None and g >= 0.0:
            t_out = t - (tc / 400) * g / (g - g_prev)
            break
        g_prev = g
    w = lmp.numpy.extract_atom("omega")[1].copy()
    lmp.close()
    report(f"cube corner on a Hertz slab: contact time {(t_out - t_in) / tc - 1:+.3%}, largest "
           f"overlap {deepest / dn_max - 1:+.3%}")
    assert abs((t_out - t_in) / tc - 1) < 0.01
    assert abs(deepest / dn_max - 1) < 0.01
    assert np.abs(w).max() < 1e-6    # through the center: no spin


def test_cube_face_on_a_slab_rests_on_four_vertex_face_contacts():
    """Face down on the slab: four vertex-face contacts of R* 0.1 carry m g."""
    es, r, g = 1e4, 0.1, 1.0
    lmp = new_lammps()
    commands(lmp, CUBE_ON_SLAB.format(z=0.5 + r + 0.5 + r + 0.002, q="1 0 0 0", vz=0,
                                      e=2.0 * es * (1 - 0.3**2), damping="damp 0.5", dt=2e-3))
    lmp.command(f"fix g cube gravity {g} vector 0 0 -1")
    lmp.command("run 20000")
    z = float(lmp.numpy.extract_atom("x")[1][2])
    mass = float(lmp.numpy.extract_atom("rmass")[1])
    lmp.close()
    dn = (0.5 + r) * 2 - z
    expected = (mass * g / 4 / (4.0 / 3.0 * es * math.sqrt(r))) ** (2.0 / 3.0)
    assert abs(dn / expected - 1) < 1e-3


def test_hertz_coefficients_survive_a_data_file(tmp_path):
    """write_data writes Hertz-Mindlin sets in pair_coeff syntax (one material with the
    pair's E* and G*): a run from the data file's coefficients is the run from the
    original pair_coeff lines."""
    from conftest import read_dump, run_lmp, max_diff
    coeffs = """pair_style exadem/sphere
pair_coeff 1 1 hertz E 5e5 nu 0.3 mu 0.5 restitution 0.8
pair_coeff 1 2 tangential incremental hertz E 5e5 2e6 nu 0.3 0.2 mu 0.3 damp 0.1
pair_coeff 2 2 hertz E 2e6 nu 0.2 mu 0.8 restitution 0.5 rolling 800 0.1
"""
    first = f"""units lj
atom_style sphere
atom_modify map array
boundary p p p
comm_modify vel yes
region box block 0 8 0 8 0 8
create_box 2 box
lattice sc 0.84
create_atoms 1 box
set type 1 type/fraction 2 0.4 4127
set type 1 diameter 1.0 density 1.0
set type 2 diameter 0.9 density 2.0
velocity all create 2.0 8271 loop geom
{coeffs}fix 1 all nve/sphere
timestep 2e-4
run 100
write_data with.data pair ij
write_data without.data nocoeff
write_data like.data
"""
    run_lmp(first, tmp_path)
    rest = """fix 1 all nve/sphere
timestep 2e-4
dump d all custom 200 {name} id xu yu zu vx vy vz omegax omegay omegaz
dump_modify d sort id format float %.16e
run 200
"""
    head = "units lj\natom_style sphere\natom_modify map array\ncomm_modify vel yes\n"
    # (a granular pair style needs the box before its pair_style command, so the data
    # file's coefficients are given as pair_coeff commands, as a user copies them)
    data = (tmp_path / "with.data").read_text()
    section = data.split("PairIJ Coeffs", 1)[1].split("\n", 1)[1].strip().split("\n\n", 1)[0]
    lines = [l for l in section.splitlines() if l.strip() and not l.startswith("#")]
    assert len(lines) == 3 and "tangential incremental" in lines[1], section
    from_file = "pair_style exadem/sphere\n" + "".join(f"pair_coeff {l}\n" for l in lines)
    # write_data's default (pair ii): the like pairs' sets, as read_data reads them
    like = (tmp_path / "like.data").read_text().split("Pair Coeffs", 1)[1].split("\n", 1)[1]
    like = [l for l in like.strip().split("\n\n", 1)[0].splitlines() if l.strip()]
    assert like == [lines[0].replace("1 1 ", "1 ", 1), lines[2].replace("2 2 ", "2 ", 1)], like
    run_lmp(head + "read_data without.data\n" + from_file + rest.format(name="from_file.dump"), tmp_path)
    run_lmp(head + "read_data without.data\n" + coeffs + rest.format(name="from_lines.dump"), tmp_path)
    diff = max_diff(read_dump(tmp_path / "from_file.dump"), read_dump(tmp_path / "from_lines.dump"))
    assert diff < 1e-9


KOKKOS_ARGS = ("-k", "on", "t", "2", "-sf", "kk", "-pk", "kokkos", "neigh", "half")


@pytest.mark.parametrize("nprocs", [1, 2])
@pytest.mark.parametrize("style", ["plain", pytest.param("kk", marks=pytest.mark.kokkos)])
def test_a_deeper_overlap_than_the_timestep_allows_is_warned(tmp_path, style, nprocs):
    """The report's impact velocity is the user's guess; a contact found deeper at a
    neighbor build than the timestep's stability allows is named (once per run), by the
    plain and the /kk style (which searches where its atoms are); on 2 ranks one of which
    has no atom (z < 0), the search being collective."""
    from conftest import run_lmp
    extra = KOKKOS_ARGS if style == "kk" else ()
    # atom 2 touches atom 1 shallowly, before the pair tested, 1 and 3, in the list
    box = SI_BOX.replace("region box", "processors 1 1 2\nregion box") if nprocs == 2 else SI_BOX
    script = f"""{box}
create_atoms 1 single 0 0 0
create_atoms 1 single 0 {-(2 * R - 1e-5)!r} 0
create_atoms 1 single DISTANCE 0 0
set atom * diameter {2 * R} density {RHO}
pair_style exadem/sphere impact_velocity 0.001
pair_coeff 1 1 hertz E 1e10 nu {NU} mu 0.5 restitution 0.5
fix 1 all nve/sphere
timestep 2e-5
run 0
run 0
"""
    log = run_lmp(script.replace("DISTANCE", repr(2 * R - 2e-3)), tmp_path, nprocs, extra=extra)
    label = "exadem/sphere/kk" if style == "kk" else "exadem/sphere"
    warning = f"WARNING: pair {label}: atoms 1 and 3 overlap by 0.002: a Hertz-Mindlin contact"
    assert log.count(warning) == 2, log[-3000:]    # once in each run
    (tmp_path / "shallow").mkdir()
    log = run_lmp(script.replace("DISTANCE", repr(2 * R - 1e-6)), tmp_path / "shallow", nprocs,
                  extra=extra)
    assert "Hertz-Mindlin contact this deep" not in log
