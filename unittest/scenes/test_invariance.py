# PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
# Copyright (2026) the PKG-EXADEM developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
"""Invariances of pair exadem/sphere: 1 vs 2 MPI ranks, newton on/off, restart vs
continuous run (contact history included), against a run that loses the history;
with the plain law, with cohesion and rolling resistance, and with Hertz-Mindlin."""
import numpy as np
import pytest

from conftest import max_diff, read_dump, run_lmp

PAIRS = {
    "plain": """
pair_style      exadem/sphere
pair_coeff      1 1 kn 2e4 kt 6e3 mu 0.5 restitution 0.8
pair_coeff      1 2 kn 3e4 kt 8e3 mu 0.3 damp 0.1
pair_coeff      2 2 kn 4e4 kt 1e4 mu 0.8 gamman 20
""",
    # cohesion on two of the three type pairs, rolling resistance on two
    "cohesion+rolling": """
pair_style      exadem/sphere
pair_coeff      1 1 kn 2e4 kt 6e3 mu 0.5 restitution 0.8 cohesion 30 0.05 rolling 500 0.2
pair_coeff      1 2 kn 3e4 kt 8e3 mu 0.3 damp 0.1 cohesion 20 0.08
pair_coeff      2 2 kn 4e4 kt 1e4 mu 0.8 gamman 20 rolling 800 0.1
""",
    # Hertz-Mindlin: mixed materials, both tangential conventions, cohesion and rolling
    "hertz": """
pair_style      exadem/sphere
pair_coeff      1 1 hertz E 5e5 nu 0.3 mu 0.5 restitution 0.8 cohesion 30 0.05
pair_coeff      1 2 hertz E 5e5 1e6 nu 0.3 0.25 mu 0.3 damp 0.1
pair_coeff      2 2 hertz E 1e6 nu 0.25 mu 0.8 restitution 0.5 tangential incremental rolling 800 0.1
""",
    # ExaDEM's own law on two type pairs, the package's on the third; cohesion, rolling
    "exadem_law": """
pair_style      exadem/sphere
pair_coeff      1 1 kn 2e4 kt 6e3 mu 0.5 damp 0.3 exadem_law cohesion 30 0.05
pair_coeff      1 2 kn 3e4 kt 8e3 mu 0.3 damp 0.1
pair_coeff      2 2 kn 4e4 kt 1e4 mu 0.8 damp 0.2 exadem_law rolling 800 0.1
""",
}

# what a continued run sets again
CONTINUED = "units lj\natom_style sphere\natom_modify map array\ncomm_modify vel yes\n"
RUN = """
neighbor        0.15 bin
neigh_modify    every 1 delay 0 check yes
fix             1 all nve/sphere
timestep        2e-4
"""

# A dense granular gas in a periodic box: frequent oblique contacts lasting tens of
# steps, so tangential springs are loaded whenever the run is split.
SCENE = """
units           lj
atom_style      sphere
atom_modify     map array
boundary        p p p
newton          {newton}
comm_modify     vel yes
comm_style      {comm_style}
region          box block 0 12 0 12 0 12
create_box      2 box
lattice         sc 0.84
create_atoms    1 box
set             type 1 type/fraction 2 0.3 4127
set             type 1 diameter 1.0 density 1.0
set             type 2 diameter 0.9 density 2.0
velocity        all create 2.0 8271 loop geom
{pair}""" + RUN + """
thermo          100
{balance}
"""

DUMP = "dump d all custom {every} {name} id xu yu zu vx vy vz omegax omegay omegaz\n" \
       "dump_modify d sort id format float %.16e\n"


def scene(pair, newton="off", comm_style="brick", balance=""):
    return SCENE.format(pair=PAIRS[pair], newton=newton, comm_style=comm_style, balance=balance)


def trajectories(tmp_path, name, pair, nprocs=1, **options):
    work = tmp_path / name
    work.mkdir()
    script = scene(pair, **options) + DUMP.format(every=600, name="final.dump") + "run 600\n"
    run_lmp(script, work, nprocs)
    return read_dump(work / "final.dump")


class Reference:
    def __init__(self, pair, state):
        self.pair, self.state = pair, state


@pytest.fixture(scope="module", params=list(PAIRS))
def serial(request, tmp_path_factory):
    pair = request.param
    return Reference(pair, trajectories(tmp_path_factory.mktemp("serial"), "serial", pair))


def test_two_ranks_match_one(serial, tmp_path):
    two = trajectories(tmp_path, "two", serial.pair, nprocs=2)
    assert max_diff(serial.state, two) < 1e-8


def test_newton_on_matches_off(serial, tmp_path):
    on = trajectories(tmp_path, "newton_on", serial.pair, newton="on")
    assert max_diff(serial.state, on) < 1e-8


def test_tiled_rcb_two_ranks_match_one(serial, tmp_path):
    rcb = trajectories(tmp_path, "rcb", serial.pair, nprocs=2, comm_style="tiled",
                       balance="fix lb all balance 100 1.0 rcb")
    assert max_diff(serial.state, rcb) < 1e-8


def test_restart_continues_like_unsplit_run(serial, tmp_path):
    """300 steps, write_restart, a new LAMMPS reads it and runs 300 more: same as 600
    steps in one go. The same split through write_data (which keeps no contact
    history) must differ, or the test would not see the history at all."""
    work = tmp_path / "split"
    work.mkdir()
    first = scene(serial.pair) + "run 300\nwrite_restart state.restart\nwrite_data state.data nocoeff\n"
    run_lmp(first, work, nprocs=2)

    second = CONTINUED + "read_restart state.restart\n" + RUN + DUMP.format(every=300, name="final.dump") + "run 300\n"
    run_lmp(second, work, nprocs=2)
    restarted = read_dump(work / "final.dump")
    assert max_diff(serial.state, restarted) < 1e-8

    nohist = work / "nohist"
    nohist.mkdir()
    (nohist / "state.data").write_bytes((work / "state.data").read_bytes())
    third = CONTINUED + "read_data state.data\n" + PAIRS[serial.pair] + RUN + DUMP.format(every=300, name="final.dump") + "run 300\n"
    run_lmp(third, nohist, nprocs=2)
    lost = read_dump(nohist / "final.dump")
    assert max_diff(serial.state, lost) > 1e-6


@pytest.mark.parametrize("split", ["run 300\nrun 300\n", "run 300\nrun 300 pre no\n",
                                   "run 300\nwrite_restart mid.restart\nrun 300\n"])
def test_split_runs_match_one_run(serial, tmp_path, split):
    """Forces at the setup of a continued run are those of the unsplit run."""
    work = tmp_path / "runs"
    work.mkdir()
    script = scene(serial.pair) + DUMP.format(every=600, name="final.dump") + split
    run_lmp(script, work, nprocs=1)
    assert max_diff(serial.state, read_dump(work / "final.dump")) < 1e-8


def test_restart_read_by_a_second_instance_of_the_same_process(tmp_path, monkeypatch):
    """The Python API: a second LAMMPS in the process reads the restart and sees the
    contact history the first one wrote (setup forces equal the first one's replay)."""
    from conftest import atoms_array, commands, new_lammps
    monkeypatch.chdir(tmp_path)
    first = new_lammps()
    commands(first, scene("cohesion+rolling") + "run 300\nwrite_restart state.restart\nrun 0\n")
    f_first = atoms_array(first, "f")
    first.close()
    second = new_lammps()
    commands(second, CONTINUED + "read_restart state.restart\n" + RUN + "run 0\n")
    f_second = atoms_array(second, "f")
    second.close()
    assert np.abs(f_first - f_second).max() < 1e-9 * np.abs(f_first).max()


def test_cohesion_and_rolling_are_active_in_the_scene(tmp_path):
    """The invariances above see cohesion and rolling only if they act: the two
    coefficient sets must give different trajectories."""
    plain = trajectories(tmp_path, "plain", "plain")
    sticky = trajectories(tmp_path, "sticky", "cohesion+rolling")
    assert max_diff(plain, sticky) > 1e-3
