# PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
# Copyright (2026) the PKG-EXADEM developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
"""Bad and extreme input: non-finite or overflowing numbers, keywords given twice, shapes
with repeated vertices or edges, pair_style options that must not outlive their line,
variables that turn non-finite during a run. Each case must stop with an error naming the
command, the argument and the value, also with the output going to a file."""
import pytest

from conftest import LAMMPS_RANGE_ERROR, NUMBERS_CHECKED_BY_LAMMPS, error_of, lmp_error, run_lmp


SPHERES = """
units lj
atom_style sphere
atom_modify map array
boundary p p f
comm_modify vel yes
region box block -3 3 -3 3 -1 5
create_box 1 box
create_atoms 1 single 0 0 0.6
set atom * diameter 1.0 density 1.0
fix 1 all nve/sphere
timestep 1e-3
"""
LAW = "kn 1e4 kt 2e3 mu 0.5 damp 0.3"


@pytest.mark.parametrize("coeffs, expected", [
    ("kn 1e999 kt 2e3 mu 0.5 damp 0.3", "kn 1e999 is not a finite number"),
    ("kn 1e4 kt 1e999 mu 0.5 damp 0.3", "kt 1e999 is not a finite number"),
    ("kn 1e4 kt 2e3 mu 1e999 damp 0.3", "mu 1e999 is not a finite number"),
    ("kn 1e4 kt 2e3 mu 0.5 gamman 1e999", "gamman 1e999 is not a finite number"),
    (LAW + " cohesion 1e999 0.1", "cohesion 1e999 is not a finite number"),
    (LAW + " cohesion 1 1e999", "cohesion 1e999 is not a finite number"),
    (LAW + " rolling 1e999 0.1", "rolling 1e999 is not a finite number"),
    (LAW + " rolling 1 1e999", "rolling 1e999 is not a finite number"),
    ("kn 1e4 kt 2e3 mu 0.5 damp 0.3 kn 5e4", "keyword 'kn' given twice"),
    ("kn 1e4 kt 2e3 kt 2e3 mu 0.5 damp 0.3", "keyword 'kt' given twice"),
    ("kn 1e4 kt 2e3 mu 0.5 mu 0.2 damp 0.3", "keyword 'mu' given twice"),
    ("kn 1e4 kt 2e3 mu 0.5 damp 0.3 damp 0.4", "keyword 'damp' given twice"),
    (LAW + " cohesion 1 0.1 cohesion 2 0.1", "keyword 'cohesion' given twice"),
    (LAW + " rolling 1 0.1 rolling 2 0.1", "keyword 'rolling' given twice"),
])
def test_pair_coeff_numbers_finite_and_keywords_once(coeffs, expected):
    msg = error_of(SPHERES + f"pair_style exadem/sphere\npair_coeff 1 1 {coeffs}\n")
    assert msg is not None and expected in msg and "pair_coeff 1 1" in msg, msg


@pytest.mark.parametrize("wall, expected", [
    (f"exadem/wall/plane point 0 0 0 normal 0 0 1e200 {LAW}", None),
    (f"exadem/wall/plane point 0 0 0 normal 1e-200 0 1e-200 {LAW}", None),
    (f"exadem/wall/plane point 0 0 0 normal 0 0 1e999 {LAW}", "normal 1e999 is not a finite number"),
    (f"exadem/wall/plane point 0 0 0 normal 0 0 0 {LAW}", "normal 0 0 0 must be a finite vector of nonzero length"),
    (f"exadem/wall/plane point 0 0 1e999 normal 0 0 1 {LAW}", "point 1e999 is not a finite number"),
    (f"exadem/wall/plane point 0 0 0 normal 0 0 1 velocity 0 0 1e999 {LAW}", "velocity 1e999 is not a finite number"),
    (f"exadem/wall/plane point 0 0 0 normal 0 0 1 {LAW} kn 2e4", "keyword 'kn' given twice"),
    (f"exadem/wall/plane point 0 0 0 normal 0 0 1 kn 1e999 kt 1 mu 0.5 damp 0.3", "kn 1e999 is not a finite number"),
    (f"exadem/wall/cylinder axis 0 0 1e200 center 0 0 0 radius 2.9 {LAW}", None),
    (f"exadem/wall/cylinder axis 0 0 1e999 center 0 0 0 radius 2.9 {LAW}", "axis 1e999 is not a finite number"),
    (f"exadem/wall/cylinder axis 0 0 0 center 0 0 0 radius 2.9 {LAW}", "axis 0 0 0 must be a finite vector"),
    (f"exadem/wall/cylinder axis z center 0 0 0 radius 1e999 {LAW}", "radius 1e999 is not a finite number"),
    (f"exadem/wall/cylinder axis z center 0 0 1e999 radius 2.9 {LAW}", "center 1e999 is not a finite number"),
    (f"exadem/wall/cylinder axis z center 0 0 0 radius 2.9 omega 1e999 {LAW}", "omega 1e999 is not a finite number"),
    (f"exadem/wall/cylinder axis z center 0 0 0 radius 2.9 caps -1e999 3 {LAW}", "caps LO -1e999 is not a finite number"),
])
def test_wall_numbers_finite_and_directions_scaled(wall, expected):
    """Directions of any finite length are made unit without overflow (a normal 0 0 1e200
    used to overflow to zero and let the spheres hover)."""
    text = SPHERES + f"pair_style exadem/sphere\npair_coeff 1 1 {LAW}\nfix w all {wall}\n"
    msg = error_of(text + "run 0\n")
    if expected is None:
        assert msg is None, msg
        return
    assert msg is not None and expected in msg and "fix w exadem/wall" in msg, msg


def test_a_huge_normal_holds_the_sphere(lmp):
    """normal 0 0 1e200: the sphere rests on the plane (at 0.5 minus m g / kn)."""
    from conftest import commands
    commands(lmp, SPHERES + f"""
pair_style exadem/sphere
pair_coeff 1 1 {LAW}
fix w all exadem/wall/plane point 0 0 0 normal 0 0 1e200 {LAW}
fix g all gravity 1.0 vector 0 0 -1
run 20000
""")
    z = lmp.numpy.extract_atom("x")[0][2]
    m = 3.141592653589793 / 6
    assert abs((0.5 - z) / (m / 1e4) - 1) < 1e-3


@pytest.mark.parametrize("variable, keyword", [
    ("variable v equal 'step*0 + (step > 5) * 1e308 * 10'", "velocity 0 0 v_v"),
    ("variable v equal '(step > 5) * (1e308 * 10 - 1e308 * 10)'", "velocity v_v 0 0"),
])
def test_plane_velocity_variable_checked_each_step(variable, keyword):
    msg = error_of(SPHERES + f"""
pair_style exadem/sphere
pair_coeff 1 1 {LAW}
{variable}
fix w all exadem/wall/plane point 0 0 0 normal 0 0 1 {keyword} {LAW}
run 20
""")
    assert msg is not None and "fix w exadem/wall/plane: variable v is" in msg and "at step" in msg, msg


def test_drum_omega_variable_checked_each_step():
    msg = error_of(SPHERES + f"""
pair_style exadem/sphere
pair_coeff 1 1 {LAW}
variable w equal '(step > 10) * 1e308 * 10'
fix d all exadem/wall/cylinder axis z center 0 0 0 radius 2.9 omega v_w {LAW}
run 20
""")
    assert msg is not None and "fix d exadem/wall/cylinder: variable w is inf at step 11" in msg, msg


def test_errors_visible_when_output_goes_to_a_file(tmp_path):
    """An input error with the screen and the log going to files: the message is in both."""
    msg = lmp_error(SPHERES + "pair_style exadem/sphere\npair_coeff 1 1 kn 1e999 kt 1 mu 0.5 damp 0.3\n",
                    tmp_path)
    assert "kn 1e999 is not a finite number" in msg, msg


POLY = """
units lj
atom_style polyhedron
atom_modify map array
region box block -3 3 -3 3 -3 3
create_box 1 box
"""

CUBE = """<
name Cube
radius 0.1
nv 8
-0.5 -0.5 -0.5
0.5 -0.5 -0.5
0.5 0.5 -0.5
-0.5 0.5 -0.5
-0.5 -0.5 0.5
0.5 -0.5 0.5
0.5 0.5 0.5
-0.5 0.5 0.5
ne 12
0 1
1 2
2 3
3 0
4 5
5 6
6 7
7 4
0 4
1 5
2 6
3 7
nf 6
4 0 1 2 3
4 4 5 6 7
4 0 1 5 4
4 1 2 6 5
4 2 3 7 6
4 3 0 4 7
>
"""


def shape_error(tmp_path, text):
    path = tmp_path / "bad.shp"
    path.write_text(text)
    return lmp_error(POLY + f"exadem/shape 1 file {path}\n", tmp_path)


def test_the_good_cube_reads(tmp_path):
    (tmp_path / "cube.shp").write_text(CUBE)
    assert error_of(POLY + f"exadem/shape 1 file {tmp_path / 'cube.shp'}\n") is None


@pytest.mark.parametrize("edit, expected", [
    (lambda t: t.replace("nv 8\n", "nv 9\n").replace("-0.5 0.5 0.5\nne", "-0.5 0.5 0.5\n0.5 0.5 0.5\nne"),
     "vertices 6 and 8 are the same point"),
    (lambda t: t.replace("ne 12\n", "ne 13\n").replace("3 7\nnf", "3 7\n7 3\nnf"),
     "edges 11 and 12 both join vertices 7 and 3"),
    (lambda t: t.replace("ne 12\n", "ne 13\n").replace("3 7\nnf", "3 7\n0 1\nnf"),
     "edges 0 and 12 both join vertices 0 and 1"),
    (lambda t: t.replace("0.5 0.5 0.5\n-0.5 0.5 0.5\nne", "0.5 0.5 nan\n-0.5 0.5 0.5\nne"),
     "vertex 6 is not finite"),
    (lambda t: t.replace("radius 0.1", "radius 1e999"), "field 'radius': '1e999' is not a number"),
    (lambda t: t.replace("radius 0.1", "radius 0.1\npreCompDone y\nvolume inf\nI/m 0.2 0.2 0.2"),
     "must be finite and > 0"),
    (lambda t: t.replace("radius 0.1", "radius 0.1\npreCompDone y\nvolume 1.5\nI/m 0 0 0"),
     "I/m (preCompDone y) must be three finite numbers > 0"),
    (lambda t: t.replace("radius 0.1", "radius 0.1\npreCompDone y\nvolume 1.5\nI/m 0.2 -0.2 0.2"),
     "I/m (preCompDone y) must be three finite numbers > 0"),
    (lambda t: t.replace("radius 0.1", "radius 0.1\npreCompDone y\nvolume 1.5\nI/m 0.2 nan 0.2"),
     "I/m (preCompDone y) must be three finite numbers > 0"),
])
def test_shape_files_each_vertex_and_edge_once_and_finite(tmp_path, edit, expected):
    msg = shape_error(tmp_path, edit(CUBE))
    assert msg is not None and expected in msg and "bad.shp" in msg, msg


@pytest.mark.parametrize("quat, expected", [
    ("1e200 1e200 0 0", None),
    ("1e-200 0 1e-200 0", None),
    ("1e999 0 0 0", "quat 1e999 is not a finite number"),
    ("0 0 0 0", "the quaternion is zero"),
])
def test_orient_quaternion_scaled_safely(quat, expected, lmp):
    from conftest import commands
    text = POLY + "exadem/shape 1 cube 1 radius 0.1\ncreate_atoms 1 single 0 0 0\n"
    if expected is None:
        commands(lmp, text + f"exadem/orient all quat {quat}\ncompute q all property/atom qw qi qj qk\nrun 0\n")
        q = lmp.numpy.extract_compute("q", 1, 2)[0]
        # two equal components: each 1/sqrt(2)
        assert sorted(abs(c) for c in q) == pytest.approx([0, 0, 0.5**0.5, 0.5**0.5], abs=1e-15)
        return
    msg = error_of(text + f"exadem/orient all quat {quat}\n")
    assert msg is not None and expected in msg and "exadem/orient" in msg, msg


def test_pair_style_options_reset(tmp_path):
    """pair_style exadem/polyhedron max_contacts 1, then a plain pair_style line: the
    default of 16 is back (a cube on a face has 4 contacts)."""
    log = run_lmp(POLY.replace("-3 3 -3 3 -3 3", "-3 3 -3 3 -1 4") + """
comm_modify vel yes
exadem/shape 1 cube 1 radius 0.1
create_atoms 1 single 0 0 0.65
pair_style exadem/polyhedron max_contacts 1
pair_style exadem/polyhedron
pair_coeff * * kn 1e4 kt 2e3 mu 0.5 damp 0.3
fix w all exadem/wall/plane point 0 0 0 normal 0 0 1 kn 1e4 kt 2e3 mu 0.5 damp 0.3
create_atoms 1 single 0 0 1.9
fix 1 all nve/polyhedron
fix g all gravity 1.0 vector 0 0 -1
timestep 1e-3
run 2000
""", tmp_path)
    assert "Loop time" in log


def prism_shp(n, radius=0.05):
    """A regular n-gon prism of circumradius 1 and height 1 in .shp text."""
    import math
    vs = [(math.cos(2 * math.pi * k / n), math.sin(2 * math.pi * k / n), z) for z in (-0.5, 0.5)
          for k in range(n)]
    edges = [(k, (k + 1) % n) for k in range(n)] + [(n + k, n + (k + 1) % n) for k in range(n)] + \
        [(k, n + k) for k in range(n)]
    faces = [list(range(n)), list(range(n, 2 * n))] + [[k, (k + 1) % n, n + (k + 1) % n, n + k] for k in range(n)]
    lines = ["<", f"name Prism{n}", f"radius {radius}", f"nv {len(vs)}"]
    lines += [f"{x!r} {y!r} {z!r}" for x, y, z in vs]
    lines += [f"ne {len(edges)}"] + [f"{a} {b}" for a, b in edges]
    lines += [f"nf {len(faces)}"] + [f"{len(f)} " + " ".join(map(str, f)) for f in faces] + [">"]
    return "\n".join(lines) + "\n"


def test_shapes_beyond_4095_features_warn_of_their_cost(tmp_path):
    """Shapes of up to 4095 vertices, edges and faces keep candidate lists (two words a
    candidate beyond 64); beyond, their pairs are tested in full at every step."""
    def log_of(n):
        (tmp_path / "prism.shp").write_text(prism_shp(n))
        return run_lmp(POLY + f"""
comm_modify vel yes
exadem/shape 1 file {tmp_path / 'prism.shp'}
create_atoms 1 single 0 0 0
pair_style exadem/polyhedron
pair_coeff * * kn 1e4 kt 2e3 mu 0.5 damp 0.3
run 0
""", tmp_path)
    assert "more than" not in log_of(40)    # 80 vertices, 120 edges, 42 faces: listed
    log = log_of(1400)
    assert "has 2800 vertices, 4200 edges and 1402 faces, more than 4095" in log, log[-2000:]


def test_binary_garbage_in_a_shape_file_gives_a_readable_error(tmp_path):
    path = tmp_path / "garbage.shp"
    path.write_bytes(b"<\nname Cube\n\x89PNG\x01\xff 1 2\n>\n")
    msg = lmp_error(POLY + f"exadem/shape 1 file {path}\n", tmp_path)
    assert "garbage.shp" in msg and "\\x89" in msg, msg
    assert all(32 <= ord(c) < 127 for c in msg), msg
    # the Python API raises the LAMMPS error, not a UnicodeDecodeError
    err = error_of(POLY + f"exadem/shape 1 file {path}\n")
    assert err is not None and err.startswith("ERROR: exadem/shape"), err


@pytest.mark.parametrize("resolution, expected", [
    ("0", "resolution must be in 1..32"), ("33", "resolution must be in 1..32"),
    ("100000", "resolution must be in 1..32"), ("2147483647", "resolution must be in 1..32"),
])
def test_dump_resolution_bounded(resolution, expected, tmp_path):
    msg = lmp_error(POLY + f"exadem/shape 1 cube 1 radius 0.1\n"
                    f"dump v all exadem/vtk 10 out.pvd resolution {resolution}\n", tmp_path)
    assert expected in msg and f"got {resolution}" in msg, msg


def test_bodies_created_in_each_other_warn_at_setup(tmp_path):
    """Two octahedra 0.05 apart: the warning comes with run 0, before any step."""
    log = run_lmp(POLY + """
comm_modify vel yes
exadem/shape 1 octahedron 1 radius 0.1
create_atoms 1 single 0 0 0
create_atoms 1 single 0.05 0 0
pair_style exadem/polyhedron
pair_coeff * * kn 1e4 kt 2e3 mu 0.5 damp 0.3
run 0
""", tmp_path)
    assert "closer than the balls inside their cores" in log, log[-2000:]


@pytest.mark.parametrize("option, expected", [
    ("density 1e999", "density 1e999 is not a finite number"),
    ("radius 1e999", "radius 1e999 is not a finite number"),
    ("scale 1e999", "scale 1e999 is not a finite number"),
])
def test_shape_command_numbers_finite(option, expected):
    msg = error_of(POLY + f"exadem/shape 1 cube 1 radius 0.1 {option}\n".replace("radius 0.1 radius", "radius"))
    assert msg is not None and expected in msg and "exadem/shape" in msg, msg


def data_file(tmp_path, atoms_line, style="polyhedron"):
    head = ("LAMMPS data file\n\n1 atoms\n1 atom types\n\n-3 3 xlo xhi\n-3 3 ylo yhi\n-3 3 zlo zhi\n\n"
            f"Atoms # {style}\n\n{atoms_line}\n")
    (tmp_path / "in.data").write_text(head)
    return tmp_path / "in.data"


@pytest.mark.parametrize("line, expected", [
    ("1 1 1.0 0 0 0 1e999 0 0 0 1", "quaternion inf 0 0 0 that is not finite"),
    ("1 1 1.0 0 0 0 0 0 0 0 1", "has a zero quaternion"),
    ("1 1 -1.0 0 0 0 1 0 0 0 1", "has mass -1"),
    ("1 1 1.0 0 0 0 1 0 0 0 -2", "has scale -2"),
])
def test_polyhedron_data_file_values_checked(tmp_path, line, expected):
    path = data_file(tmp_path, line)
    msg = lmp_error(f"units lj\natom_style polyhedron\nread_data {path}\n", tmp_path)
    if NUMBERS_CHECKED_BY_LAMMPS and "1e999" in line:
        assert LAMMPS_RANGE_ERROR in msg, msg
        return
    assert expected in msg and "read_data Atoms for atom_style polyhedron: atom 1" in msg, msg


def test_polyhedron_data_file_huge_quaternion_normalized(tmp_path):
    path = data_file(tmp_path, "1 1 1.0 0 0 0 1e200 1e200 0 0 1")
    log = run_lmp(f"units lj\natom_style polyhedron\nread_data {path}\nexadem/shape 1 cube 1 radius 0.1\n"
                  "compute q all property/atom qw qi\ndump d all custom 1 q.dump id c_q[1] c_q[2]\n"
                  "dump_modify d format float %.17g\n"
                  "run 0\n", tmp_path)
    last = (tmp_path / "q.dump").read_text().split("ITEM: ATOMS")[-1].split()
    assert abs(float(last[-2]) - 0.5**0.5) < 1e-15 and abs(float(last[-1]) - 0.5**0.5) < 1e-15


@pytest.mark.parametrize("diameter", ["-1.0", "0.0"])
def test_sphere_of_bad_diameter_in_a_data_file(tmp_path, diameter):
    path = data_file(tmp_path, f"1 1 {diameter} 1.0 0 0 0", style="sphere")
    msg = lmp_error(f"units lj\natom_style sphere\ncomm_modify vel yes\nread_data {path}\n"
                    f"pair_style exadem/sphere\npair_coeff * * {LAW}\nrun 0\n", tmp_path)
    assert "atom 1 has a radius or a mass that is not a finite number > 0" in msg, msg
