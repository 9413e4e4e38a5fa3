# PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
# Copyright (2026) the PKG-EXADEM developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
"""Polyhedra under -k on -sf kk: atom_style polyhedron/kk, pair exadem/polyhedron/kk on 1
and 2 host threads, and the /kk walls on polyhedra (the plain fixes on the host), against
the plain styles: the same trajectories, to round-off, with newton off and on, on 2 MPI
ranks of 2 threads each, and across restart files written by one and read by the other;
the errors raised inside the threaded loop. Runs the lmp binary."""
import pytest

from conftest import lmp_error, max_diff, read_dump, run_lmp
from test_kokkos import kokkos_args

pytestmark = pytest.mark.kokkos

# Octahedra and cubes, with cohesion between unlike ones, fall into a closed drum that
# spins up and tumbles them against its mantle and caps and a plane across its bottom:
# every feature kind, onsets and ends of contacts, the walls' polyhedron contacts.
SCENE = """
units           lj
atom_style      polyhedron
atom_modify     map array
boundary        f f f
newton          {newton}
comm_modify     vel yes
region          box block -3.2 3.2 -1.6 1.6 -3.2 3.2
create_box      2 box
exadem/shape    1 octahedron 0.5 radius 0.04 density 1.0
exadem/shape    2 cube 0.35 radius 0.04 density 1.0
lattice         sc 2.37
region          fill cylinder y 0 0 2.2 -1.1 1.1 units box
create_atoms    1 region fill
set             type 1 type/fraction 2 0.4 8128
exadem/orient   all random 20261224
variable        vx atom sin(7.1*id)
variable        vy atom cos(3.3*id)
variable        vz atom sin(5.7*id+1)
velocity        all set v_vx v_vy v_vz
pair_style      exadem/polyhedron
pair_coeff      * * kn 2e4 kt 6e3 mu 0.5 restitution 0.5
pair_coeff      1 2 kn 2e4 kt 6e3 mu 0.5 restitution 0.5 cohesion 20 0.02
neighbor        0.12 bin
neigh_modify    every 1 delay 0
"""
RUN = """
fix             move all nve/polyhedron
fix             g all gravity 10.0 vector 0 0 -1
variable        spin equal ramp(0,2)
fix             drum all exadem/wall/cylinder axis y center 0 0 0 radius 2.8 omega v_spin &
                caps -1.5 1.5 kn 2e4 kt 6e3 mu 0.6 restitution 0.5
fix             floor all exadem/wall/plane point 0 0 -2.4 normal 0 0 1 kn 2e4 kt 6e3 mu 0.6 restitution 0.5
compute         fc all exadem/feature/counts
thermo_style    custom step ke c_fc[1] c_fc[2] c_fc[3] c_fc[4] f_drum[5] c_fc[6]
thermo_modify   norm no format float %.15g
thermo          100
timestep        4e-4
"""
DUMP = "dump d all custom {n} final.dump id xu yu zu vx vy vz omegax omegay omegaz\n" \
       "dump_modify d sort id format float %.16e\n"
STEPS = 1200


def state(tmp_path, name, nprocs=1, extra=(), newton="off", script=None):
    work = tmp_path / name
    work.mkdir()
    text = script or SCENE.format(newton=newton) + RUN + DUMP.format(n=STEPS) + f"run {STEPS}\n"
    log = run_lmp(text, work, nprocs, extra)
    return read_dump(work / "final.dump"), log


def last_thermo(log):
    return [l.split() for l in log.splitlines() if l.strip().startswith(str(STEPS) + " ")][-1]


def test_scene_touches(tmp_path):
    """The scene is a test only if its bodies touch each other and the walls: vertex-edge,
    vertex-face and edge-edge contacts by the end, the drum's torque not zero."""
    _, log = state(tmp_path, "plain")
    last = last_thermo(log)
    counts = [float(v) for v in last[2:6]]
    assert min(counts[1:]) > 10, counts
    assert abs(float(last[6])) > 1.0
    assert 0.0 < float(last[7]) < 1.0    # the deepest overlap, of the rounding


@pytest.mark.parametrize("newton", ["off", "on"])
def test_threads_follow_the_plain_styles(tmp_path, newton):
    """1 and 2 threads: the plain run to round-off, grown by the chaos of the tumbling
    bodies. Measured (newton off), the largest difference of position or velocity at
    steps 1000, 1200, 1600, 2000 on 2 threads: 1e-12, 2e-11, 6e-9, 7e-7 (the plain style
    on 2 MPI ranks against 1: 2e-11, 2e-9, 4e-7, 4e-4). 1 thread sums in the plain order,
    but the plain and the /kk styles are compiled apart, and the feature loops' AVX2
    clones may fuse multiply-adds differently in each: 7e-10 at step 1200 (5e-9 when
    every feature pair is tested at every step, feature_margin 0). A lost share of a
    force, a history slot mislaid between threads or a stale candidate list parts them
    at once."""
    plain, plain_log = state(tmp_path, "plain", newton=newton)
    one, log = state(tmp_path, "one", extra=kokkos_args(1), newton=newton)
    assert "pair exadem/polyhedron/kk:" in log and "fix drum exadem/wall/cylinder/kk:" in log
    assert max_diff(plain, one) < 1e-8
    two, two_log = state(tmp_path, "two", extra=kokkos_args(2), newton=newton)
    assert max_diff(plain, two) < 1e-8
    # the threads' counts summed and their deepest overlaps the largest of them
    deepest = [float(last_thermo(l)[7]) for l in (plain_log, log, two_log)]
    assert max(deepest) - min(deepest) < 1e-6 * deepest[0], deepest


def test_two_ranks_of_two_threads(tmp_path):
    """2 MPI ranks of 2 threads each (ghost bodies, their histories moved with the atoms):
    the 1-rank plain run to round-off (measured: 1.6e-9 at step 1200, as the plain style
    on 2 ranks)."""
    plain, plain_log = state(tmp_path, "plain")
    both, log = state(tmp_path, "both", nprocs=2, extra=kokkos_args(2))
    assert max_diff(plain, both) < 1e-7
    deepest = [float(last_thermo(l)[7]) for l in (plain_log, log)]    # (the ranks' largest)
    assert abs(deepest[1] - deepest[0]) < 1e-5 * deepest[0], deepest


def first_half(half):
    """RUN for the first HALF steps of the run (ramp() spans a run: the spin is split)."""
    return RUN.replace("ramp(0,2)", f"ramp(0,{2.0 * half / STEPS})")


def second_half(half):
    return RUN.replace("ramp(0,2)", f"{2.0 * half / STEPS}+ramp(0,{2.0 - 2.0 * half / STEPS})")


CONTINUED = """
read_restart    half.restart
exadem/shape    1 octahedron 0.5 radius 0.04
exadem/shape    2 cube 0.35 radius 0.04
comm_modify     vel yes
neighbor        0.12 bin
neigh_modify    every 1 delay 0
"""


@pytest.mark.parametrize("first,second", [("plain", "kk"), ("kk", "plain")])
def test_restart_read_across_plain_and_kokkos(tmp_path, first, second):
    """600 steps by one, write_restart, 600 more by the other (2 threads): the continuous
    plain run to round-off, the feature contacts' history and the walls' included."""
    args = {"plain": (), "kk": kokkos_args(2)}
    plain, _ = state(tmp_path, "continuous")
    work = tmp_path / "split"
    work.mkdir()
    half = STEPS // 2
    run_lmp(SCENE.format(newton="off") + first_half(half) + f"run {half}\nwrite_restart half.restart\n", work, 1,
            args[first])
    run_lmp(CONTINUED + second_half(half)
            + DUMP.format(n=STEPS - half) + f"run {STEPS - half}\n", work, 1, args[second])
    split = read_dump(work / "final.dump")
    assert max_diff(plain, split) < 1e-8


def test_restart_loses_nothing_check(tmp_path):
    """The restart test sees the history only if losing it changes the run: continued
    from a data file of the same state (positions, orientations, velocities, angular
    momenta, no contact history), the run parts from the continuous one by far more than
    the tolerance."""
    plain, _ = state(tmp_path, "continuous")
    work = tmp_path / "forgot"
    work.mkdir()
    half = STEPS // 2
    run_lmp(SCENE.format(newton="off") + first_half(half) + f"run {half}\nwrite_data half.data nocoeff\n", work,
            1, kokkos_args(2))
    head, tail = SCENE.split("create_box")
    tail = tail[tail.index("pair_style"):]
    shapes = "".join(l + "\n" for l in SCENE.splitlines() if l.startswith("exadem/shape"))
    run_lmp(head.format(newton="off").replace("region          box block -3.2 3.2 -1.6 1.6 -3.2 3.2\n", "")
            + "read_data       half.data\n" + shapes.replace(" density 1.0", "") + tail + second_half(half)
            + DUMP.format(n=STEPS - half) + f"run {STEPS - half}\n", work, 1, kokkos_args(2))
    assert max_diff(plain, read_dump(work / "final.dump")) > 1e-6


def test_threaded_loop_errors(tmp_path):
    """An error met by a thread inside the loop stops the run with the plain style's
    message, on 2 threads as on one: two bodies at one place."""
    text = SCENE.format(newton="off").replace(
        "create_atoms    1 region fill\n",
        "create_atoms    1 region fill\ncreate_atoms    1 single 0 0 0 units box\n"
        "create_atoms    1 single 0 0 0 units box\n") + RUN + "run 1\n"
    line = lmp_error(text, tmp_path, extra=kokkos_args(2))
    assert "pair exadem/polyhedron: atoms" in line and "at the same or a NaN position" in line, line


@pytest.mark.parametrize("plain,kk", [("pair_style      exadem/polyhedron", "pair_style exadem/polyhedron/kk"),
                                      ("atom_style      polyhedron", "atom_style polyhedron/kk"),
                                      ("fix             move all nve/polyhedron", "fix nve/polyhedron/kk")])
def test_kokkos_style_without_kokkos(tmp_path, plain, kk):
    text = (SCENE.format(newton="off") + RUN + "run 0\n").replace(plain, plain + "/kk")
    line = lmp_error(text, tmp_path)
    assert f"{kk} needs the KOKKOS package enabled (command-line -k on)" in line, line


POUR = """
units           lj
atom_style      polyhedron
atom_modify     map array
boundary        f f f
comm_modify     vel yes
region          box block -3 3 -1.2 1.2 -3 3
create_box      2 box
exadem/shape    1 octahedron 0.5 radius 0.04 density 1.0
exadem/shape    2 sphere radius 0.25 density 1.0
pair_style      exadem/polyhedron
pair_coeff      * * kn 2e4 kt 6e3 mu 0.5 restitution 0.5
neighbor        0.12 bin
neigh_modify    every 1 delay 0
region          feed block -2 2 -1 1 0 2.5
fix             feed all exadem/insert 100 40 region feed volume_fraction 0.2 total 120 &
                types 1 0.6 2 0.4 scale uniform 0.9 1.1 orient random 7 velocity 0 0 -1 seed 20261224
fix             move all nve/polyhedron
fix             g all gravity 10.0 vector 0 0 -1
fix             drum all exadem/wall/cylinder axis y center 0 0 0 radius 2.8 omega 0 &
                caps -1.1 1.1 kn 2e4 kt 6e3 mu 0.6 restitution 0.5
timestep        4e-4
dump            d all custom 700 final.dump id type xu yu zu vx vy vz omegax omegay omegaz
dump_modify     d sort id format float %.16e
run             700
"""


def test_filling_under_kokkos(tmp_path):
    """fix exadem/insert adds polyhedra and spheres among the /kk styles (the new atoms'
    arrays and orientations on the host, marked for the Kokkos views): the plain run's
    atoms, placed alike, and their trajectories to round-off on 2 threads."""
    plain, _ = state(tmp_path, "plain", script=POUR)
    kk, _ = state(tmp_path, "kk", extra=kokkos_args(2), script=POUR)
    assert len(plain["id"]) > 30 and len(kk["id"]) == len(plain["id"])
    assert (plain["type"] == kk["type"]).all() and set(plain["type"]) == {1, 2}
    assert max_diff(plain, kk) < 1e-8
