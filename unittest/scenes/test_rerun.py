# PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
# Copyright (2026) the PKG-EXADEM developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
"""rerun of a dump with the contact-history styles: each snapshot is evaluated as a fresh
start from it would evaluate it (run 0 after read_dump of that snapshot), with no history
and no candidate feature list left from the snapshot before; spheres and polyhedra with
walls, on 1 and 2 MPI ranks. Runs the lmp binary."""
import numpy as np
import pytest

from conftest import read_dump, run_lmp
from test_invariance import scene as sphere_scene
from test_kokkos_polyhedra import SCENE as POLYHEDRON_SCENE

# The polyhedra's fixes: a dump has no orientations for rerun or read_dump to read, so
# the bodies move without turning (fix nve: their orientations stay those set up, in
# the run and in its reruns alike); gravity, a turning drum with caps (turning at a
# fixed rate: the same motion at every snapshot), a plane across its bottom.
POLYHEDRON_RUN = """
fix             move all nve
fix             g all gravity 10.0 vector 0 0 -1
fix             drum all exadem/wall/cylinder axis y center 0 0 0 radius 2.8 omega 1.5 &
                caps -1.5 1.5 kn 2e4 kt 6e3 mu 0.6 restitution 0.5
fix             floor all exadem/wall/plane point 0 0 -2.4 normal 0 0 1 kn 2e4 kt 6e3 mu 0.6 restitution 0.5
timestep        4e-4
"""
EVERY, STEPS = 200, 1200
SNAPSHOTS = range(EVERY, STEPS + 1, EVERY)
FORCES = "id fx fy fz tqx tqy tqz"
FORMAT = "dump_modify {name} sort id format float %.16e\n"


def setups():
    """(scene, steps) per kind of body: the scene's input up to its run."""
    return {"spheres": sphere_scene("plain"),
            "polyhedra": POLYHEDRON_SCENE.format(newton="off") + POLYHEDRON_RUN}


def frames(path):
    """Every frame of a text dump, by timestep, each sorted by id."""
    lines = path.read_text().splitlines()
    out = {}
    for k, line in enumerate(lines):
        if line.startswith("ITEM: TIMESTEP"):
            step = int(lines[k + 1])
            n = int(lines[k + 3])
            cols = lines[k + 8].split()[2:]
            data = np.array([[float(v) for v in l.split()] for l in lines[k + 9:k + 9 + n]])
            data = data[np.argsort(data[:, cols.index("id")])]
            out[step] = {c: data[:, m] for m, c in enumerate(cols)}
    return out


@pytest.fixture(scope="module", params=["spheres", "polyhedra"])
def trajectory(request, tmp_path_factory):
    """The run whose snapshots are evaluated again: positions and velocities every EVERY
    steps (the rerun's input), the forces and torques it had there."""
    kind = request.param
    work = tmp_path_factory.mktemp(kind)
    text = setups()[kind] + (f"dump s all custom {EVERY} snaps.dump id x y z vx vy vz\n" + FORMAT.format(name="s") +
                             f"dump f all custom {EVERY} forces.dump {FORCES}\n" + FORMAT.format(name="f") +
                             f"run {STEPS}\n")
    run_lmp(text, work)
    return kind, work


def fresh_start(kind, snaps, step, own):
    """The forces of snapshot `step` of the dump `snaps` in a new LAMMPS (run in the
    folder `own`): the scene set up again, the snapshot's positions and velocities read
    in, run 0."""
    own.mkdir()
    text = setups()[kind] + (f"read_dump {snaps} {step} x y z vx vy vz box yes\n" +
                             f"dump f all custom 1 forces.dump {FORCES}\n" + FORMAT.format(name="f") +
                             "run 0\n")
    run_lmp(text, own)
    return frames(own / "forces.dump")[step]


def largest(a, b, keys=("fx", "fy", "fz", "tqx", "tqy", "tqz")):
    return max(float(np.max(np.abs(a[k] - b[k]))) for k in keys)


@pytest.mark.parametrize("nprocs", [1, 2])
def test_rerun_evaluates_each_snapshot_afresh(trajectory, tmp_path, nprocs):
    """rerun of the run's snapshots on 1 and 2 ranks: at each, the forces and torques of a
    fresh start from that snapshot (no history: the springs begin again), to round-off
    (the pairs are summed in another order). They must differ from the run's own forces,
    which had the tangential springs loaded, or the test would not see the history."""
    kind, work = trajectory
    text = setups()[kind] + (f"dump f all custom {EVERY} forces.dump {FORCES}\n" + FORMAT.format(name="f") +
                             f"rerun {work / 'snaps.dump'} first {EVERY} dump x y z vx vy vz box yes\n")
    run_lmp(text, tmp_path, nprocs)
    rerun = frames(tmp_path / "forces.dump")
    assert sorted(rerun) == list(SNAPSHOTS)
    run = frames(work / "forces.dump")
    for step in (SNAPSHOTS[0], SNAPSHOTS[-1]):
        fresh = fresh_start(kind, work / "snaps.dump", step, tmp_path / f"fresh{step}")
        scale = max(float(np.max(np.abs(fresh[k]))) for k in ("fx", "fy", "fz"))
        assert scale > 0.0
        assert largest(rerun[step], fresh) < 1e-9 * scale, (step, largest(rerun[step], fresh), scale)
        # the history made a difference to the run's own forces
        assert largest(run[step], fresh) > 1e-4 * scale, (step, largest(run[step], fresh), scale)
    # every snapshot in between is a fresh start too: its forces differ from the run's
    for step in SNAPSHOTS:
        assert largest(run[step], rerun[step]) > 1e-4 * scale, step
