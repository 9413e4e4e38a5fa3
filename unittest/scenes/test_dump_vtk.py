# PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
# Copyright (2026) the PKG-EXADEM developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
"""dump exadem/vtk: the files parse as VTK XML, each particle is drawn with the
polygon count of its rounded shape, the moved faces sit where the quaternion puts
them; the same snapshot on 1 and 2 MPI ranks; the .pvd series."""
import math
import xml.etree.ElementTree as ET

import numpy as np

from conftest import rotation, read_dump, run_lmp

A, R = 0.6, 0.08
SCENE = """
units           lj
atom_style      polyhedron
atom_modify     map array
boundary        p p p
region          box block 0 6 0 6 0 6
create_box      2 box
lattice         sc 0.2962962962962963
create_atoms    1 box
set             type 1 type/fraction 2 0.5 4021
exadem/shape    1 cube {a} radius {r} density 1.0
exadem/shape    2 octahedron 0.7 radius 0.05 density 1.0
exadem/orient   all random 991
velocity        all create 2.0 4112 loop geom
variable        lx atom 0.05*sin(7*id)
variable        ly atom 0.05*cos(3*id)
set             group all angmom v_lx v_ly 0.02
compute         q all property/atom qw qi qj qk
fix             1 all nve/polyhedron
timestep        2e-3
dump            v all exadem/vtk 300 drum.pvd resolution 2
dump            d all custom 300 atoms.dump id type x y z c_q[1] c_q[2] c_q[3] c_q[4]
dump_modify     d sort id format float %.16e
run             600
""".format(a=A, r=R)


def parse_vtp(path):
    piece = ET.parse(path).getroot().find("PolyData/Piece")
    arrays = {}
    for da in piece.iter("DataArray"):
        kind = float if da.get("type").startswith("Float") else int
        arrays[da.get("Name") or "points"] = np.array([kind(t) for t in da.text.split()])
    points = arrays["points"].reshape(-1, 3)
    assert len(points) == int(piece.get("NumberOfPoints"))
    offsets = arrays["offsets"]
    assert len(offsets) == int(piece.get("NumberOfPolys"))
    starts = np.concatenate([[0], offsets[:-1]])
    polys = [arrays["connectivity"][s:e] for s, e in zip(starts, offsets)]
    by_id = {}
    for k, pid in enumerate(arrays["id"]):
        by_id.setdefault(int(pid), []).append(points[polys[k]])
    return by_id, arrays


def test_dump_parses_and_places_the_faces(tmp_path):
    one = tmp_path / "one"
    one.mkdir()
    run_lmp(SCENE, one, 1)
    series = ET.parse(one / "drum.pvd").getroot()
    files = [d.get("file") for d in series.iter("DataSet")]
    times = [float(d.get("timestep")) for d in series.iter("DataSet")]
    assert files == ["drum_0.vtp", "drum_300.vtp", "drum_600.vtp"]
    assert np.allclose(times, [0.0, 0.6, 1.2])

    by_id, arrays = parse_vtp(one / "drum_600.vtp")
    atoms = read_dump(one / "atoms.dump")
    assert len(by_id) == len(atoms["id"]) == 64
    for k, pid in enumerate(atoms["id"].astype(int)):
        polys = by_id[pid]
        if atoms["type"][k] == 1:
            # 6 faces, 12 edges x 2 strips, 8 vertices x 3 arcs x 2 (quarter turns)
            assert len(polys) == 6 + 24 + 48
            x = np.array([atoms["x"][k], atoms["y"][k], atoms["z"][k]])
            rot = rotation([atoms[f"c_q[{c}]"][k] for c in (1, 2, 3, 4)])
            for face in polys[:6]:
                body = (face - x) @ rot    # R^T (p - x)
                # a face moved out by r: one coordinate at a/2 + r, the others at +-a/2
                out = np.abs(body).max(axis=1)
                assert np.allclose(out, A / 2 + R, atol=1e-6)
                assert np.allclose(np.sort(np.abs(body), axis=1)[:, :2], A / 2, atol=1e-6)
        else:
            # 8 faces, 12 edges x 2, 6 vertices x 4 arcs x 2 (70.5 degree turns)
            assert len(polys) == 8 + 24 + 48
    assert set(arrays["type"]) == {1, 2}

    two = tmp_path / "two"
    two.mkdir()
    run_lmp(SCENE, two, 2)
    by_id2, _ = parse_vtp(two / "drum_600.vtp")
    assert by_id2.keys() == by_id.keys()
    for pid, polys in by_id.items():
        for a, b in zip(polys, by_id2[pid]):
            assert np.abs(a - b).max() < 1e-6


def test_continued_series_keeps_earlier_snapshots(tmp_path):
    work = tmp_path / "cont"
    work.mkdir()
    run_lmp(SCENE + "write_restart state.restart\n", work, 1)
    run_lmp("read_restart state.restart\nfix 1 all nve/polyhedron\n"
            "dump v all exadem/vtk 300 drum.pvd\nrun 600\n", work, 1)
    files = [d.get("file") for d in ET.parse(work / "drum.pvd").getroot().iter("DataSet")]
    assert files == ["drum_0.vtp", "drum_300.vtp", "drum_600.vtp", "drum_900.vtp", "drum_1200.vtp"]
