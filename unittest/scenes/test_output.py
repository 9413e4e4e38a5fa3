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
