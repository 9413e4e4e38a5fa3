# PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
# Copyright (2026) the PKG-EXADEM developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
"""The package in two LAMMPS releases (this build and EXADEM_OTHER_BUILD, which
scripts/test.sh sets for the pass on LAMMPS 4 Feb 2025): the same inputs give the same
trajectories (the examples, shortened; a sphere gas on 1 and 2 ranks; LAMMPS's fix pour),
a restart file of the older release continues on the newer one as the unsplit run, and
the older release refuses the newer one's restart file with a clear error. Deselected
without a second build."""
import shutil

import pytest

from conftest import (LAMMPS_RELEASE, LMP, OTHER_LMP, OTHER_RELEASE, REPO, lmp_error, max_diff,
                      read_dump, run_lmp)
from test_invariance import CONTINUED, DUMP, RUN, scene

pytestmark = pytest.mark.two_releases

OLDER, NEWER = sorted([(LAMMPS_RELEASE, LMP), (OTHER_RELEASE, OTHER_LMP)])
OLDER_LMP, NEWER_LMP = OLDER[1], NEWER[1]

# The examples, shortened: (folder, input, lmp variables, replaced lines). Their dumps
# are left out and the final state written in full precision.
SHAPES = str(REPO / "examples" / "shapes")
EXAMPLES = {
    # octahedra settling, then 200 steps of turning (every feature pair, drum and caps)
    "drum": ("drum", "in.drum", ("settle", "1000", "steps", "200", "shapes", SHAPES), ()),
    # beads in the drum as an STL mesh
    "drum_spheres_mesh": ("drum_spheres", "in.drum", ("settle", "2000", "steps", "1000",
                                                     "wall", "mesh"), ()),
    # octahedra filling an STL hopper, then discharging
    "hopper_octahedra": ("hopper", "in.hopper", ("fill", "3000", "steps", "500",
                                                  "particles", "octahedra"), ()),
    # fix exadem/insert of octahedra and spheres into a drum
    "pour": ("pour", "in.pour", ("steps", "500", "shapes", SHAPES),
             (("run             12000", "run 3000"),)),
    # a binary mixture down a chute
    "chute": ("chute", "in.chute", (), (("run             30000", "run 2000"),
                                        ("write_restart   chute.restart", ""))),
}
FINAL = "write_dump all custom final.dump id x y z vx vy vz " \
        "modify sort id format float %.16e\n"
STATE = ("x", "y", "z", "vx", "vy", "vz")


def example_run(tmp_path, name, release, lmp):
    folder, script, variables, replaced = EXAMPLES[name]
    work = tmp_path / release
    shutil.copytree(REPO / "examples" / folder, work)
    text = (work / script).read_text()
    for old, new in replaced:
        assert old in text
        text = text.replace(old, new)
    text = "\n".join(l for l in text.splitlines() if not l.startswith("dump ")) + "\n" + FINAL
    extra = [a for k, v in zip(variables[::2], variables[1::2]) for a in ("-var", k, v)]
    run_lmp(text, work, extra=extra, lmp=lmp)
    return read_dump(work / "final.dump")


@pytest.mark.parametrize("name", list(EXAMPLES))
def test_example_the_same_on_both_releases(tmp_path, name):
    older = example_run(tmp_path, name, "older", OLDER_LMP)
    newer = example_run(tmp_path, name, "newer", NEWER_LMP)
    assert len(older["id"]) > 100 and abs(older["vz"]).max() > 1e-3    # a moving scene
    assert max_diff(older, newer, keys=STATE) < 1e-10


def gas_run(tmp_path, name, lmp, nprocs):
    work = tmp_path / name
    work.mkdir()
    script = scene("cohesion+rolling") + DUMP.format(every=600, name="final.dump") + "run 600\n"
    run_lmp(script, work, nprocs, lmp=lmp)
    return read_dump(work / "final.dump")


# LAMMPS's fix pour filling a box onto the package's plane wall (LAMMPS 4 Feb 2025's own
# fix wall/gran hooke/history gives other tangential forces than 29 Sep 2021 and 4 Jul
# 2026 do: its classic tangential model, corrected after that release)
POUR = """
units           lj
atom_style      sphere
boundary        p p fm
newton          off
comm_modify     vel yes
region          box block -10 10 -10 10 -0.5 16 units box
create_box      1 box
neighbor        0.2 bin
neigh_modify    delay 0
pair_style      exadem/sphere
pair_coeff      * * kn 2000 kt 571 mu 0.5 gamman 50 rolling 100 0.1
timestep        0.001
fix             1 all nve/sphere
fix             2 all gravity 1.0 spherical 0.0 -180.0
fix             floor all exadem/wall/plane point 0 0 0 normal 0 0 1 kn 2000 kt 571 mu 0.5 gamman 50
region          slab block -9 9 -9 9 10 15 units box
fix             ins all pour 500 1 300719 vol 0.13 50 region slab
run             3000
write_dump      all custom final.dump id x y z vx vy vz omegax omegay omegaz modify sort id format float %.16e
"""


def test_poured_spheres_the_same_on_both_releases(tmp_path):
    finals = []
    for name, lmp in (("older", OLDER_LMP), ("newer", NEWER_LMP)):
        work = tmp_path / name
        work.mkdir()
        run_lmp(POUR, work, lmp=lmp)
        finals.append(read_dump(work / "final.dump"))
    assert len(finals[0]["id"]) > 300    # poured
    assert max_diff(*finals, keys=STATE + ("omegax", "omegay", "omegaz")) < 1e-10


@pytest.mark.parametrize("nprocs", [1, 2])
def test_sphere_gas_the_same_on_both_releases(tmp_path, nprocs):
    """The dense sticky, rolling sphere gas of test_invariance: 600 steps on either release,
    equal to round-off (the sums of LAMMPS's own nve/sphere did not change)."""
    older = gas_run(tmp_path, "older", OLDER_LMP, nprocs)
    newer = gas_run(tmp_path, "newer", NEWER_LMP, nprocs)
    assert max_diff(older, newer) < 1e-10


def test_older_release_restart_continues_on_the_newer(tmp_path):
    """300 steps and write_restart on the older release, 300 more on the newer: the
    older release's unsplit run, contact history included (the same split through
    write_data, which keeps no history, differs)."""
    unsplit = gas_run(tmp_path, "unsplit", OLDER_LMP, 2)
    work = tmp_path / "split"
    work.mkdir()
    run_lmp(scene("cohesion+rolling") + "run 300\nwrite_restart state.restart\n"
            "write_data state.data nocoeff\n", work, 2, lmp=OLDER_LMP)
    second = CONTINUED + "read_restart state.restart\n" + RUN + \
        DUMP.format(every=300, name="final.dump") + "run 300\n"
    log = run_lmp(second, work, 2, lmp=NEWER_LMP)
    assert "restart file = " in log    # the versions of the file and of the reader
    assert max_diff(unsplit, read_dump(work / "final.dump")) < 1e-10


def test_newer_release_restart_refused_by_the_older(tmp_path):
    """LAMMPS has no forward compatibility of restart files: the older release stops
    with its own error, which names the format revision, and logs both versions."""
    work = tmp_path / "refused"
    work.mkdir()
    run_lmp(scene("cohesion+rolling") + "run 50\nwrite_restart state.restart\n", work,
            lmp=NEWER_LMP)
    error = lmp_error(CONTINUED + "read_restart state.restart\n" + RUN + "run 10\n", work,
                      lmp=OLDER_LMP)
    assert "Restart file format revision incompatible with current LAMMPS version" in error
    log = (work / "log.lammps").read_text()
    assert "restart file = " in log and "LAMMPS = " in log
