# PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
# Copyright (2026) the PKG-EXADEM developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
"""fix exadem/wall/plane/kk, exadem/wall/cylinder/kk and exadem/wall/mesh/kk against the
plain fixes: the same trajectories, wall energy, load (force and torque on the wall) and
virial, on 1 and 2 OpenMP threads and on 2 MPI ranks; restart files read across plain
and /kk runs, the wall history included; the mesh's per-triangle loads; errors.
Everything runs under -sf kk (pair, walls, gravity, integrator all /kk) unless a test
says otherwise."""
import atexit
import pathlib
import re
import shutil
import sys
import tempfile

import numpy as np
import pytest

from conftest import REPO, commands, lmp_error, max_diff, read_dump, run_lmp
from test_kokkos import kokkos_args

sys.path.insert(0, str(REPO / "python"))
from exadem import stl    # noqa: E402

pytestmark = pytest.mark.kokkos


def lattice(inside, lo, hi, spacing=1.08):
    """create_atoms lines for the points of a simple cubic lattice inside a region: the
    atom IDs do not depend on the number of ranks (create_atoms region numbers them
    rank by rank)."""
    axes = [np.arange(a, b + 1e-9, spacing) for a, b in zip(lo, hi)]
    points = [(x, y, z) for z in axes[2] for y in axes[1] for x in axes[0] if inside(x, y, z)]
    return "".join(f"create_atoms    1 single {x:.6f} {y:.6f} {z:.6f} units box\n" for x, y, z in points)


# initial velocities by atom ID (velocity create scales by a sum whose last digits
# depend on the ranks)
VELOCITY = """variable        vx atom sin(7.1*id)
variable        vy atom cos(3.3*id)
variable        vz atom sin(5.7*id+1)
velocity        all set v_vx v_vy v_vz
"""

LAW = "kn 1e4 kt 3e3 mu 0.5 damp 0.2 rolling 100 0.1 cohesion 2 0.05"

# A closed drum spun up from rest by a variable, sticky spheres with rolling resistance
# tumbling in it: every term of the wall contact (mantle, caps, moving surface,
# cohesion, rolling, onset and end of contacts) acts.
DRUM = f"""
units           lj
atom_style      sphere
atom_modify     map array
comm_modify     vel yes
boundary        f f f
region          box block -0.2 10.2 -0.2 10.2 -0.5 6.5 units box
create_box      1 box
{lattice(lambda x, y, z: (x - 5) ** 2 + (y - 5) ** 2 <= 3.8 ** 2, (1.2, 1.2, 0.6), (8.8, 8.8, 5.4))}set             type 1 diameter 1.0 density 1.0
{VELOCITY}pair_style      exadem/sphere
pair_coeff      1 1 {LAW}
fix             g all gravity 3.0 vector 0 -1 0
variable        spin equal 2.0*step*dt/(1.0+step*dt)
fix             w all exadem/wall/cylinder axis z center 5 5 0 radius 4.9 omega v_spin caps 0 6 {LAW}
fix_modify      w energy yes virial yes
fix             1 all nve/sphere
timestep        1e-3
"""

# A floor rising and slowing (velocity from a variable) under a tilted plane.
PLANES = f"""
units           lj
atom_style      sphere
atom_modify     map array
comm_modify     vel yes
boundary        p p f
region          box block 0 8 0 8 -1 10 units box
create_box      1 box
{lattice(lambda x, y, z: True, (0.5, 0.5, 1.0), (7.4, 7.4, 5.0))}set             type 1 diameter 1.0 density 1.0
{VELOCITY}pair_style      exadem/sphere
pair_coeff      1 1 {LAW}
fix             g all gravity 1.0 vector 0 0 -1
variable        lift equal 0.3*exp(-step*dt)
fix             w all exadem/wall/plane point 0 0 0.2 normal 0 0 1 velocity 0 0 v_lift {LAW}
fix             top all exadem/wall/plane point 0 0 8 normal 0.3 0 -1 {LAW}
fix_modify      w energy yes virial yes
fix             1 all nve/sphere
timestep        1e-3
"""

# The drum as an STL mesh of 72 facets with its end caps (each a fan of 72 triangles
# about its center), turning as the analytic drum does.
MESH_DIR = pathlib.Path(tempfile.mkdtemp(prefix="exadem-kk-mesh-"))
atexit.register(shutil.rmtree, MESH_DIR, True)
MESH_FILE = MESH_DIR / "drum.stl"
stl.write(MESH_FILE, stl.drum(4.9, 6.0, facets=72, axis="z", center=(5.0, 5.0, 3.0)))
MESH_DRUM = DRUM.replace(
    "fix             w all exadem/wall/cylinder axis z center 5 5 0 radius 4.9 omega v_spin caps 0 6",
    f"fix             w all exadem/wall/mesh file {MESH_FILE} rotate axis 0 0 1 point 5 5 0 omega v_spin")
assert MESH_DRUM != DRUM

# The planes with Hertz-Mindlin walls and pairs (mixed materials on the walls).
HERTZ_LAW = "hertz E 2e5 nu 0.3 mu 0.5 damp 0.2 rolling 100 0.1 cohesion 2 0.05"
HERTZ_PLANES = PLANES.replace(f"pair_coeff      1 1 {LAW}", f"pair_coeff      1 1 {HERTZ_LAW}") \
    .replace(LAW, HERTZ_LAW.replace("E 2e5 nu 0.3", "E 2e5 1e6 nu 0.3 0.2"))
assert HERTZ_PLANES.count("hertz") == 3

# The drum with ExaDEM's own law on the pairs and the wall.
EXADEM_DRUM = DRUM.replace(LAW, LAW + " exadem_law")
assert EXADEM_DRUM.count("exadem_law") == 2

SCENES = {"drum": DRUM, "planes": PLANES, "mesh_drum": MESH_DRUM, "hertz_planes": HERTZ_PLANES,
          "exadem_law_drum": EXADEM_DRUM}
STYLE = {"drum": "cylinder", "planes": "plane", "mesh_drum": "mesh", "hertz_planes": "plane",
         "exadem_law_drum": "cylinder"}

THERMO = """
compute         sa all stress/atom NULL fix
compute         ssum all reduce sum c_sa[1] c_sa[2] c_sa[3]
thermo_style    custom step pe press f_w f_w[1] f_w[2] f_w[3] f_w[4] f_w[5] f_w[6] c_ssum[1] c_ssum[3]
thermo_modify   format float %.15e
thermo          200
"""

DUMP = "dump d all custom {every} final.dump id xu yu zu vx vy vz omegax omegay omegaz\n" \
       "dump_modify d sort id format float %.16e\n"


def thermo_rows(log):
    num = r"\s+([-+]?\d[-+.\deE]*)"
    rows = re.findall(r"^\s*(\d+)" + 11 * num + r"\s*$", log, re.M)
    return np.array([[float(v) for v in r] for r in rows])


def run_scene(work, script, nprocs=1, extra=()):
    work.mkdir(parents=True, exist_ok=True)
    log = run_lmp(script, work, nprocs, extra)
    return read_dump(work / "final.dump"), log


def full_run(name, steps=1000):
    return SCENES[name] + THERMO + DUMP.format(every=steps) + f"run {steps}\n"


@pytest.fixture(scope="module", params=list(SCENES))
def plain(request, tmp_path_factory):
    name = request.param
    state, log = run_scene(tmp_path_factory.mktemp("plain"), full_run(name))
    return name, state, thermo_rows(log)


def assert_thermo_matches(reference, rows):
    assert reference.shape == rows.shape and reference.shape[0] >= 5
    scale = np.abs(reference[:, 1:]).max(axis=0)
    assert (scale[2:9] > 0.0).all()    # the wall's energy and load are in play
    assert (np.abs(rows[:, 1:] - reference[:, 1:]).max(axis=0) <= 1e-8 * scale).all()


@pytest.mark.parametrize("threads", [1, 2])
def test_kokkos_walls_match_plain(plain, tmp_path, threads):
    name, reference, ref_thermo = plain
    state, log = run_scene(tmp_path / "kk", full_run(name), extra=kokkos_args(threads))
    assert f"fix w exadem/wall/{STYLE[name]}/kk:" in log    # its collision time report
    assert max_diff(reference, state) < 1e-8
    assert_thermo_matches(ref_thermo, thermo_rows(log))


def test_kokkos_walls_two_ranks_match_plain(plain, tmp_path):
    """Atoms cross between the ranks, carrying their wall history."""
    name, reference, ref_thermo = plain
    state, log = run_scene(tmp_path / "kk2", full_run(name), nprocs=2, extra=kokkos_args(1))
    assert max_diff(reference, state) < 1e-8
    assert_thermo_matches(ref_thermo, thermo_rows(log))


def test_kokkos_walls_tiled_rcb_two_ranks_match_plain(plain, tmp_path):
    """comm_style tiled (with newton off: see test_errors), recursive-bisection
    balancing every 100 steps."""
    name, reference, _ = plain
    script = full_run(name).replace("comm_modify     vel yes\n",
                                    "comm_modify     vel yes\nnewton          off\ncomm_style      tiled\n")
    script = script.replace("fix             1 all nve/sphere\n",
                            "fix             1 all nve/sphere\nfix             lb all balance 100 1.0 rcb\n")
    assert "comm_style      tiled" in script and "balance 100" in script
    state, _ = run_scene(tmp_path / "rcb", script, nprocs=2, extra=kokkos_args(1))
    assert max_diff(reference, state) < 1e-8


def test_plain_wall_under_kokkos_matches_plain(plain, tmp_path):
    """A plain wall fix (suffix off around it) among /kk styles runs on the host copy of
    the Kokkos atoms, with the same result."""
    name, reference, _ = plain
    script = full_run(name)
    script = re.sub(r"^(fix\s+(w|top)\s.*)$", r"suffix off\n\1\nsuffix on", script, flags=re.M)
    state, log = run_scene(tmp_path / "mixed", script, extra=kokkos_args(2))
    assert re.search(r"fix w exadem/wall/\w+:", log)    # the plain fix's report
    assert max_diff(reference, state) < 1e-8


def after_atoms(name):
    """What a scene sets after its atoms: what a continued run gives again."""
    return "pair_style" + SCENES[name].split("pair_style", 1)[1]


CONTINUED = "units lj\natom_style {atom_style}\natom_modify map array\ncomm_modify vel yes\n"


@pytest.mark.parametrize("first,second", [("plain", "kk"), ("kk", "plain"), ("kk", "kk")])
def test_restart_read_across_plain_and_kokkos_walls(plain, tmp_path, first, second):
    """500 steps by one, write_restart, 500 more by the other: as 1000 steps of the plain
    styles, the walls' per-atom history and the floor's position included. A file written
    under -sf kk is continued by the plain styles in a LAMMPS started with -k on (the
    atom style it names is the Kokkos one)."""
    name, reference, _ = plain
    work = tmp_path / "split"
    work.mkdir()
    run_lmp(SCENES[name] + "run 500\nwrite_restart state.restart\n", work, 1,
            () if first == "plain" else kokkos_args(2))
    # the commands after read_restart: what the scene sets after create_atoms
    tail = after_atoms(name)
    atom_style, extra = "sphere", ()
    if second == "kk":
        extra = kokkos_args(2)
    elif first == "kk":
        atom_style, extra = "sphere/kk", ("-k", "on", "t", "1")
        tail = "run_style verlet/kk\n" + tail
    script = CONTINUED.format(atom_style=atom_style) + "read_restart state.restart\n" + tail \
        + DUMP.format(every=500) + "run 500\n"
    state, log = run_scene(work, script, extra=extra)
    assert (f"exadem/wall/{STYLE[name]}/kk:" in log) == (second == "kk")
    assert max_diff(reference, state) < 1e-8


def test_drum_history_matters(plain, tmp_path):
    """The restart test sees the wall history only if losing it changes the run: the
    same split through write_data (which keeps none) must differ."""
    name, reference, _ = plain
    work = tmp_path / "nohist"
    work.mkdir()
    run_lmp(SCENES[name] + "run 500\nwrite_data state.data nocoeff\n", work, 1, kokkos_args(1))
    tail = after_atoms(name)
    script = CONTINUED.format(atom_style="sphere") + "read_data state.data\n" + tail \
        + DUMP.format(every=500) + "run 500\n"
    state, _ = run_scene(work, script, extra=kokkos_args(1))
    assert max_diff(reference, state) > 1e-6


def test_mesh_triangle_loads_match_plain():
    """The mesh's per-triangle loads (its global array), summed on the host from the
    device's contacts when asked for: those of the plain fix, and they add up to the
    wall's force."""
    from lammps import lammps
    ntri = len(stl.read(MESH_FILE))
    loads = {}
    for name, extra in (("plain", ()), ("kk", kokkos_args(2))):
        lmp = lammps(cmdargs=["-nocite", "-log", "none", "-screen", "none", *extra])
        commands(lmp, MESH_DRUM + "run 600\n")
        per = np.array([[lmp.extract_fix("w", 0, 2, t, k) for k in range(3)] for t in range(ntri)])
        total = np.array([lmp.extract_fix("w", 0, 1, k) for k in range(3)])
        lmp.close()
        loads[name] = per, total
    per, total = loads["plain"]
    assert np.count_nonzero(np.abs(per).sum(axis=1)) > 10
    assert np.allclose(per.sum(axis=0), total, rtol=1e-12, atol=1e-12 * np.abs(per).max())
    assert np.abs(loads["kk"][0] - per).max() <= 1e-8 * np.abs(per).max()
    assert np.abs(loads["kk"][1] - total).max() <= 1e-8 * np.abs(total).max()


def test_mesh_kokkos_dump_writes_the_loads(tmp_path):
    """dump exadem/mesh/vtk of a /kk mesh: the loads of its cells sum to the wall's force."""
    work = tmp_path / "dump"
    work.mkdir()
    log = run_lmp(MESH_DRUM + "dump m all exadem/mesh/vtk 300 mesh.pvd fix w\nrun 600\n"
                  'print "total $(f_w[1]:%.16e) $(f_w[2]:%.16e) $(f_w[3]:%.16e)"\n', work, 1, kokkos_args(1))
    total = np.array([float(v) for v in re.findall(r"^total (.*)$", log, re.M)[-1].split()])
    series = (work / "mesh.pvd").read_text()
    assert series.count("<DataSet") == 3 and "mesh_600.vtp" in series
    text = (work / "mesh_600.vtp").read_text()
    body = text.split('Name="force"')[1].split(">", 1)[1].split("</DataArray>")[0]
    force = np.array(body.split(), dtype=float).reshape(-1, 3)
    assert np.count_nonzero(np.abs(force).sum(axis=1)) > 10
    assert np.allclose(force.sum(axis=0), total, rtol=1e-7, atol=1e-9 * np.abs(force).max())


def test_mesh_kokkos_errors(tmp_path):
    """A ball that reaches more triangles than a work item holds is named; the plain
    style takes the same scene."""
    fine = tmp_path / "fine.stl"
    stl.write(fine, stl.plane((6.0, 6.0), (48, 48), origin=(-3.0, -3.0, 0.0)))
    scene = f"""units lj
atom_style sphere
comm_modify vel yes
boundary p p f
region box block -3 3 -3 3 -1 5 units box
create_box 1 box
create_atoms 1 single 0.1 0.1 1.45 units box
set type 1 diameter 3.0 density 1.0
pair_style exadem/sphere
pair_coeff 1 1 kn 1e4 kt 3e3 mu 0.5 damp 0.2
fix w all exadem/wall/mesh file {fine} kn 1e4 kt 3e3 mu 0.5 damp 0.2
fix 1 all nve/sphere
run 2
"""
    (tmp_path / "crowded").mkdir()
    text = lmp_error(scene, tmp_path / "crowded", extra=kokkos_args(1))
    assert "fix w exadem/wall/mesh/kk: atom 1 reaches more than 128 triangles at once" in text
    assert "use the plain style" in text
    work = tmp_path / "plain"
    work.mkdir()
    assert "ERROR" not in run_lmp(scene, work, 1)
