# PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
# Copyright (2026) the PKG-EXADEM developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
"""Restart files whose package sections are damaged: the pair styles' coefficient tables,
the shape registry, the plane wall's and the insertion fix's records, the per-atom wall
contacts. Each section carries a layout tag and sizes; a damaged value stops read_restart
with an error naming the section, never a crash or a run on garbage. Files written before
the tags existed (the same bytes without them) still read, and continue the same run."""
import math
import pathlib
import re
import struct

import pytest

from conftest import lmp_error, run_lmp

LAW = "kn 1e4 kt 2e3 mu 0.5 damp 0.3"
WALL = f"fix w all exadem/wall/plane point 0 0 0 normal 0 0 1 {LAW}"
INSERT = "fix i all exadem/insert 100 2 region feed seed 5 diameter 0.5 total 4"

# a sphere resting on a plane (so it has a wall contact: created at its resting overlap
# m g / kn), at x = 1.5: on rank 1 of 2
SPHERE_SCENE = f"""
units lj
atom_style sphere
atom_modify map array
boundary p p f
comm_modify vel yes
processors * 1 1
region box block -3 3 -3 3 -1 5
create_box 1 box
create_atoms 1 single 1.5 0 0.4999476
set atom * diameter 1.0 density 1.0
region feed block -2 2 -2 2 2 4
pair_style exadem/sphere
pair_coeff 1 1 {LAW}
fix 1 all nve/sphere
fix g all gravity 1.0 vector 0 0 -1
{WALL}
{INSERT}
timestep 1e-3
"""
SPHERE_CONTINUE = f"""
read_restart state.restart
region feed block -2 2 -2 2 2 4
fix 1 all nve/sphere
fix g all gravity 1.0 vector 0 0 -1
{WALL}
{INSERT}
"""

CUBE_SCENE = f"""
units lj
atom_style polyhedron
atom_modify map array
comm_modify vel yes
region box block -3 3 -3 3 -3 3
create_box 1 box
exadem/shape 1 cube 1 radius 0.1
create_atoms 1 single 0 0 0
pair_style exadem/polyhedron max_contacts 8
pair_coeff * * {LAW}
fix 1 all nve/polyhedron
timestep 1e-3
"""
CUBE_CONTINUE = "read_restart state.restart\nfix 1 all nve/polyhedron\n"

NAN = struct.pack("<d", math.nan)


@pytest.fixture(scope="module")
def sphere_restart(tmp_path_factory):
    d = tmp_path_factory.mktemp("sphere_restart")
    run_lmp(SPHERE_SCENE + "run 200\nwrite_restart state.restart\n", d)
    return (d / "state.restart").read_bytes()


@pytest.fixture(scope="module")
def cube_restart(tmp_path_factory):
    d = tmp_path_factory.mktemp("cube_restart")
    run_lmp(CUBE_SCENE + "run 0\nwrite_restart state.restart\n", d)
    return (d / "state.restart").read_bytes()


def at(data, marker):
    """The offset of the one occurrence of marker."""
    k = data.find(marker)
    assert k >= 0 and data.find(marker, k + 1) < 0, f"marker {marker!r} found {data.count(marker)} times"
    return k


def patched(data, offset, new):
    return data[:offset] + new + data[offset + len(new):]


def wall_record(data):
    """The offset of the sphere's per-atom wall record: count of values, values per
    contact, contacts (1), then the key and the contact's history."""
    found = [k for n in range(1, 40) for k in [data.find(struct.pack("<3d", 4 + n, n, 1.0))] if k >= 0]
    assert len(found) == 1, found
    return found[0]


def pair_table(data):
    return at(data, struct.pack("<i", 0x45584443))


def sphere_cases():
    i4, d8 = (lambda v: struct.pack("<i", v)), (lambda v: struct.pack("<d", v))
    return [
        ("pair types", lambda b: patched(b, pair_table(b) + 4, i4(7)),
         "pair exadem/sphere: the restart file's coefficient table is for 7 atom types"),
        ("pair record size", lambda b: patched(b, pair_table(b) + 8, i4(3)),
         "of 3-byte records"),
        ("pair history size", lambda b: patched(b, pair_table(b) + 12, i4(999999)),
         "contact history size 999999 is not in [0, 4096]"),
        ("pair flag", lambda b: patched(b, pair_table(b) + 16, i4(7)),
         "coefficients of types 1 1 are damaged (flag 7)"),
        ("pair kn", lambda b: patched(b, pair_table(b) + 20, NAN),
         "coefficients of types 1 1 are damaged: a value is not a finite number"),
        ("pair kn negative", lambda b: patched(b, pair_table(b) + 20, d8(-1.0)),
         "coefficients of types 1 1 are damaged: kn -1 is not > 0"),
        # (the record's law and tangential flag, after its 80 bytes of the linear law and
        # E*, G*: ContactParams' offsets 96 and 100)
        ("pair law", lambda b: patched(b, pair_table(b) + 20 + 96, i4(7)),
         "coefficients of types 1 1 are damaged: law 7 is unknown"),
        ("pair tangential flag", lambda b: patched(b, pair_table(b) + 20 + 100, i4(5)),
         "coefficients of types 1 1 are damaged: tangential flag 5 is neither 0 nor 1"),
        ("plane", lambda b: patched(b, at(b, d8(20261222.0)) + 8, NAN),
         "fix w exadem/wall/plane: the restart file's record of this wall is damaged (value 1 is nan)"),
        ("insert tag", lambda b: patched(b, at(b, d8(20261218.0)), d8(5.0)),
         "fix i exadem/insert: the restart file's record of this fix is not one of exadem/insert"),
        ("insert value", lambda b: patched(b, at(b, d8(20261218.0)) + 8, d8(-1.0)),
         "fix i exadem/insert: the restart file's record of this fix is damaged (value 1 is -1)"),
        ("wall count", lambda b: patched(b, wall_record(b) + 16, d8(5.0)),
         "fix w exadem/wall/plane: restart: the wall contacts of atom 1 are damaged (count 5"),
        ("wall key", lambda b: patched(b, wall_record(b) + 24, d8(1e12)),
         "fix w exadem/wall/plane: restart: atom 1 has a wall contact of key 1000000000000"),
        ("wall history", lambda b: patched(b, wall_record(b) + 32, NAN),
         "fix w exadem/wall/plane: restart: atom 1 has a wall contact history value nan"),
    ]


# every case on 1 rank; on 2, a collective check and those of the rank owning the atom
SPHERE_RUNS = [(c, 1) for c in sphere_cases()] + \
    [(c, 2) for c in sphere_cases() if c[0] in ("pair kn", "plane", "wall count", "wall history")]


@pytest.mark.parametrize("case, nprocs", SPHERE_RUNS, ids=[f"{c[0]}-{n}" for c, n in SPHERE_RUNS])
def test_damaged_sphere_sections_are_refused(sphere_restart, case, nprocs, tmp_path):
    _, damage, expected = case
    (tmp_path / "state.restart").write_bytes(damage(sphere_restart))
    msg = lmp_error(SPHERE_CONTINUE + "run 10\n", tmp_path, nprocs=nprocs)
    assert expected in msg, msg


SHAPES_HEADER = b"exadem/shapes restart 2 "


def cube_cases():
    i4 = lambda v: struct.pack("<i", v)
    def length(b):
        k = at(b, SHAPES_HEADER) + len(SHAPES_HEADER)
        return patched(b, k, b"9")
    def density(b):
        k = at(b, SHAPES_HEADER)
        line = b"\n0 1\n"    # type 1: shape 0, density 1
        j = b.find(line, k)
        return patched(b, j, b"\n0 0\n")
    def shape_index(b):
        k = at(b, SHAPES_HEADER)
        j = b.find(b"\n0 1\n", k)
        return patched(b, j, b"\n5 1\n")
    return [
        ("max_contacts", lambda b: patched(b, at(b, i4(0x45584451)) + 4, i4(0)),
         "pair_style exadem/polyhedron: the restart file's max_contacts 0 (in [1, 256]) or "
         "feature rule 0 (0 or 1) is out of range"),
        ("feature rule", lambda b: patched(b, at(b, i4(0x45584451)) + 8, i4(7)),
         "max_contacts 8 (in [1, 256]) or feature rule 7 (0 or 1) is out of range"),
        ("shapes length", length, "exadem shapes from the restart file: the record is damaged (its length"),
        ("shapes density", density, "the record is damaged (type 1: shape 0, density 0)"),
        ("shapes index", shape_index, "the record is damaged (type 1 has shape 5 of 1)"),
    ]


@pytest.mark.parametrize("name, damage, expected", cube_cases(), ids=[c[0] for c in cube_cases()])
def test_damaged_polyhedron_sections_are_refused(cube_restart, name, damage, expected, tmp_path):
    (tmp_path / "state.restart").write_bytes(damage(cube_restart))
    msg = lmp_error(CUBE_CONTINUE + "run 0\n", tmp_path)
    assert expected in msg, msg


def without_tags(data):
    """The file as the layouts before the tags wrote it: the pair table without its tag,
    type count and record size, its records of 9 values (without the damping flag); the
    plane's record without its tag (its size 8 less)."""
    k = pair_table(data)
    _, ntypes, size, nhistory = struct.unpack("<4i", data[k:k + 16])
    records, at_record = [], k + 16
    for _ in range(ntypes * (ntypes + 1) // 2):
        records.append(data[at_record:at_record + 4 + 72])
        at_record += 4 + size
    data = data[:k] + struct.pack("<i", nhistory) + b"".join(records) + data[at_record:]
    p = at(data, struct.pack("<d", 20261222.0))
    assert struct.unpack("<i", data[p - 4:p])[0] == 88
    return data[:p - 4] + struct.pack("<i", 80) + data[p + 8:]


def final_state(workdir):
    text = (pathlib.Path(workdir) / "end.dump").read_text().split("ITEM: ATOMS")[-1].split("\n", 1)[1]
    return sorted(tuple(map(float, l.split())) for l in text.strip().splitlines())


def test_files_before_the_tags_continue_the_same_run(sphere_restart, tmp_path):
    dump = ("dump d all custom 100 end.dump id x y z vx vy vz omegax omegay omegaz\n"
            "dump_modify d format float %.17g\nrun 500\n")
    new, old = tmp_path / "new", tmp_path / "old"
    new.mkdir(), old.mkdir()
    (new / "state.restart").write_bytes(sphere_restart)
    (old / "state.restart").write_bytes(without_tags(sphere_restart))
    run_lmp(SPHERE_CONTINUE + dump, new)
    run_lmp(SPHERE_CONTINUE + dump, old)
    a, b = final_state(new), final_state(old)
    assert len(a) >= 3 and a == b


def test_shape_registry_before_its_header_reads(cube_restart, tmp_path):
    k = at(cube_restart, SHAPES_HEADER)
    end = cube_restart.index(b"\n", k) + 1
    size = struct.unpack("<i", cube_restart[k - 4:k])[0]
    old = cube_restart[:k - 4] + struct.pack("<i", size - (end - k)) + cube_restart[end:]
    (tmp_path / "state.restart").write_bytes(old)
    log = run_lmp(CUBE_CONTINUE + "variable m equal mass[1]\nprint \"mass ${m}\"\nrun 0\n", tmp_path)
    # a unit cube rounded by 0.1 at density 1 (Steiner): 1 + 6 r + 3 pi r^2 + 4/3 pi r^3
    r = 0.1
    expected = 1 + 6 * r + 3 * math.pi * r**2 + 4 / 3 * math.pi * r**3
    mass = float(re.search(r"^mass (\S+)$", log, re.M).group(1))
    assert mass == pytest.approx(expected, rel=1e-12), log[-1500:]


# Restart files written by the layouts before the tags and the polyhedra's contact
# geometry (the package at commit 0d0b36e, from the inputs data/in.*_before_tags), and by
# the layout that kept that geometry (commit adc11c2, data/in.cubes_geometry_slots), with
# what those versions computed from them: the setup forces of the cubes, the state of the
# spheres after 500 more steps. The present code must read them and agree.
DATA = pathlib.Path(__file__).parent / "data"


def dump_rows(text):
    """The atom rows of each snapshot of a dump (sorted by id)."""
    return [block.split("\n", 1)[1].split() for block in text.split("ITEM: ATOMS")[1:]]


def test_a_sphere_restart_before_the_tags_continues_as_that_version(tmp_path):
    (tmp_path / "spheres_before_tags.restart").write_bytes((DATA / "spheres_before_tags.restart").read_bytes())
    law = "kn 1e4 kt 2e3 mu 0.5 damp 0.3 rolling 10 0.1"
    run_lmp(f"""
read_restart spheres_before_tags.restart
region feed block -2 2 -2 2 2 4
fix 1 all nve/sphere
fix g all gravity 1.0 vector 0 0 -1
fix w all exadem/wall/plane point 0 0 0 normal 0 0 1 {law}
fix i all exadem/insert 100 2 region feed seed 5 diameter 0.5 total 4
dump d all custom 250 state.dump id x y z vx vy vz omegax omegay omegaz fx fy fz
dump_modify d format float %.17g sort id
run 500
""", tmp_path)
    assert dump_rows((tmp_path / "state.dump").read_text()) == \
        dump_rows((DATA / "spheres_continued.dump").read_text())


def continue_cubes(restart, tmp_path):
    """The cubes read from a restart file of data/: their setup forces and torques (rows of
    a dump), and the log of 2000 more steps."""
    (tmp_path / restart).write_bytes((DATA / restart).read_bytes())
    log = run_lmp(f"""
read_restart {restart}
fix 1 all nve/polyhedron
fix g all gravity 1.0 vector 0 0 -1
fix w all exadem/wall/plane point 0 0 0 normal 0 0 1 kn 1e4 kt 2.8e3 mu 0.5 restitution 0.5
dump d all custom 1 forces.dump id fx fy fz tqx tqy tqz
dump_modify d format float %.17g sort id
run 0
undump d
run 2000
""", tmp_path)
    return dump_rows((tmp_path / "forces.dump").read_text())[0], log


def test_a_polyhedron_restart_before_the_contact_geometry_reads(tmp_path):
    """The feature contacts of 6 values (key and record, the present layout): the setup
    replays the same forces, and the run goes on."""
    ours, log = continue_cubes("cubes_before_tags.restart", tmp_path)
    reference = dump_rows((DATA / "cubes_setup_forces.dump").read_text())[0]
    assert len(ours) == len(reference) == 18 * 7
    assert max(abs(float(a) - float(b)) for a, b in zip(ours, reference)) < 1e-12
    assert "Loop time" in log and "nan" not in log.split("Loop time")[-2].lower()


def test_a_polyhedron_restart_with_the_contact_geometry_reads(tmp_path):
    """Feature contacts of 16 values (key, record and the contact's geometry: the package
    at commit adc11c2, from data/in.cubes_geometry_slots) are converted to key and record:
    the setup replays the forces that version replayed, and the run goes on."""
    ours, log = continue_cubes("cubes_geometry_slots.restart", tmp_path)
    reference = dump_rows((DATA / "cubes_geometry_slots_setup_forces.dump").read_text())[0]
    assert len(ours) == len(reference) == 18 * 7
    assert max(abs(float(a) - float(b)) for a, b in zip(ours, reference)) < 1e-12
    assert "Loop time" in log and "nan" not in log.split("Loop time")[-2].lower()
