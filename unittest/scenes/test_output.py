# PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
# Copyright (2026) the PKG-EXADEM developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
"""Pair data for LAMMPS's output commands: compute pair/local, thermo pe, data files."""
import numpy as np

from conftest import commands, new_lammps

TWO = """
units lj
atom_style sphere
atom_modify map array
boundary f f f
comm_modify vel yes
region box block -3 3 -3 3 -3 3
create_box 2 box
create_atoms 1 single -0.49 0 0
create_atoms 2 single 0.49 0 0
set atom * diameter 1.0 density 1.0
pair_style exadem/sphere
pair_coeff 1 1 kn 1e5 kt 3e4 mu 0.5 restitution 0.9
pair_coeff 1 2 kn 2e5 kt 5e4 mu 0.4 gamman 30
pair_coeff 2 2 kn 1e5 kt 3e4 mu 0.5 damp 0.3
fix 1 all nve/sphere
timestep 1e-5
"""


def test_pair_local_and_energy_of_a_static_overlap():
    """Two spheres at rest overlapping by 0.02: fn = kn dn, energy kn dn^2 / 2."""
    lmp = new_lammps()
    commands(lmp, TWO + """
compute pl all pair/local dist eng force p1 p5
compute pe all pe
thermo_style custom step pe
run 0
""")
    dist = lmp.numpy.extract_compute("pl", 2, 2)
    assert dist.shape[0] == 1
    d, eng, force, fn, dn = dist[0]
    assert abs(d - 0.98) < 1e-12 and abs(dn - 0.02) < 1e-12
    assert abs(fn - 2e5 * 0.02) < 1e-9 and abs(force - fn) < 1e-9
    assert abs(eng - 0.5 * 2e5 * 0.02**2) < 1e-9
    assert abs(lmp.get_thermo("pe") - eng / 2) < 1e-9    # thermo pe is per atom (2 atoms)
    lmp.close()


def test_coefficients_written_and_read_back(tmp_path, monkeypatch):
    """write_data ... pair ij and write_coeff carry the coefficients in pair_coeff
    syntax (a granular pair style exists only once the box does, so a data file's
    PairIJ section is for reading back through pair_coeff lines); a new run that
    includes the write_coeff file sees the same forces."""
    monkeypatch.chdir(tmp_path)    # write_coeff writes through a relative temporary file
    data, coeff = tmp_path / "two.data", tmp_path / "two.coeff"
    plain = tmp_path / "plain.data"
    a = new_lammps()
    commands(a, TWO + f"run 0\nwrite_data {data} pair ij\nwrite_data {plain} nocoeff\n"
             f"write_coeff {coeff.name}\n")
    fa = a.numpy.extract_atom("f").copy()
    a.close()
    line = "1 2 kn 200000 kt 50000 mu 0.40000000000000002 gamman 30"
    assert "PairIJ Coeffs" in data.read_text() and line in data.read_text()
    assert "pair_coeff " + line in coeff.read_text()
    c = new_lammps()
    commands(c, f"""
units lj
atom_style sphere
atom_modify map array
comm_modify vel yes
read_data {plain}
pair_style exadem/sphere
include {coeff}
fix 1 all nve/sphere
timestep 1e-5
run 0
""")
    fc = c.numpy.extract_atom("f").copy()
    c.close()
    assert np.array_equal(fa, fc)


CONTACT_SCENE = """
units           lj
atom_style      sphere
atom_modify     map array
boundary        p p p
newton          {newton}
comm_modify     vel yes
region          box block 0 8 0 8 0 8
create_box      2 box
lattice         sc 0.84
create_atoms    1 box
set             type 1 type/fraction 2 0.3 4127
set             type 1 diameter 1.0 density 1.0
set             type 2 diameter 0.9 density 2.0
velocity        all create 2.0 8271 loop geom
pair_style      exadem/sphere
pair_coeff      1 1 kn 2e4 kt 6e3 mu 0.5 restitution 0.8 cohesion 30 0.05
pair_coeff      1 2 kn 3e4 kt 8e3 mu 0.3 damp 0.1
pair_coeff      2 2 kn 4e4 kt 1e4 mu 0.8 gamman 20 cohesion 10 0.1
neighbor        0.15 bin
fix             1 all nve/sphere
timestep        2e-4
compute         c all exadem/contacts
"""


def contact_rows(lmp):
    return lmp.numpy.extract_compute("c", 2, 2).copy()


def test_contacts_add_up_to_the_pair_forces_and_torques():
    """The contact network of compute exadem/contacts, summed per atom (fn n + ft on
    the first atom, its opposite on the second), gives the forces and torques the
    pair style applied at the last step: no other force acts."""
    lmp = new_lammps()
    commands(lmp, CONTACT_SCENE.format(newton="off") + "run 300\n")
    rows = contact_rows(lmp)
    # the local atoms (LAMMPS 2025's numpy view of an array can hold the ghosts too)
    nlocal = lmp.extract_global("nlocal")
    x = lmp.numpy.extract_atom("x")[:nlocal].copy()
    f = lmp.numpy.extract_atom("f")[:nlocal].copy()
    torque = lmp.numpy.extract_atom("torque")[:nlocal].copy()
    ids = lmp.numpy.extract_atom("id")[:nlocal].copy()
    lmp.close()
    index = {int(t): k for k, t in enumerate(ids)}
    fsum, tsum = np.zeros_like(f), np.zeros_like(torque)
    kinds = {"overlap": 0, "cohesive gap": 0}
    for row in rows:
        i, j = index[int(row[0])], index[int(row[1])]
        dn, fn, ft, point, n = row[2], row[3], row[4:7], row[7:10], row[10:13]
        kinds["overlap" if dn > 0 else "cohesive gap"] += 1
        force = fn * n + ft
        fsum[i] += force
        fsum[j] -= force
        d = x[i] - x[j]
        xj = x[i] - (d - 8.0 * np.round(d / 8.0))    # the image of j in contact with i
        tsum[i] += np.cross(point - x[i], ft)
        tsum[j] -= np.cross(point - xj, ft)
        assert abs(np.linalg.norm(n) - 1) < 1e-12
    assert kinds["overlap"] > 50 and kinds["cohesive gap"] > 5, kinds
    scale = np.abs(f).max()
    assert np.abs(fsum - f).max() < 1e-10 * scale
    assert np.abs(tsum - torque).max() < 1e-10 * np.abs(torque).max()


def test_contact_count_on_two_ranks(tmp_path):
    """Each contact once over the ranks, with newton off (pairs with ghosts are listed
    on both ranks) and on."""
    from conftest import run_lmp
    counts = {}
    for name, nprocs, newton in (("one", 1, "off"), ("two", 2, "off"), ("two_on", 2, "on")):
        work = tmp_path / name
        work.mkdir()
        run_lmp(CONTACT_SCENE.format(newton=newton) +
                "dump d all local 300 contacts.dump c_c[1] c_c[2] c_c[3] c_c[4]\nrun 300\n", work, nprocs)
        lines = (work / "contacts.dump").read_text().splitlines()
        start = max(k for k, l in enumerate(lines) if l.startswith("ITEM: ENTRIES"))
        counts[name] = sorted((min(int(float(a)), int(float(b))), max(int(float(a)), int(float(b))),
                               round(float(fn), 6))
                              for a, b, _, fn in (l.split() for l in lines[start + 1:]))
    assert len(counts["one"]) > 50
    assert counts["two"] == counts["one"] and counts["two_on"] == counts["one"]
