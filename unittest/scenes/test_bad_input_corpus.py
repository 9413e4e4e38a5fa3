# PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
# Copyright (2026) the PKG-EXADEM developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
"""A corpus of bad inputs, one per line of a table, by category: each runs through the lmp
binary with the screen and the log in files (as on a batch queue) and must stop with an
error that names the command and the argument or value at fault, in the output and in the
log. The cases marked for 2 ranks run again under mpirun -np 2, among them errors that one
rank alone finds (the rank that owns the atom at fault). Restart files with damaged
package sections are in test_bad_restart.py."""
import pytest

from conftest import LAMMPS_RANGE_ERROR, LAMMPS_RELEASE, NUMBERS_CHECKED_BY_LAMMPS, lmp_error

LAW = "kn 1e4 kt 2e3 mu 0.5 damp 0.3"

SPHERES = f"""
units lj
atom_style sphere
atom_modify map array
boundary p p f
comm_modify vel yes
processors * 1 1
region box block -3 3 -3 3 -1 5
create_box 1 box
create_atoms 1 single -1.5 0 0.6
set atom * diameter 1.0 density 1.0
fix 1 all nve/sphere
timestep 1e-3
"""
SPHERE_PAIR = SPHERES + f"pair_style exadem/sphere\npair_coeff 1 1 {LAW}\n"

POLY = """
units lj
atom_style polyhedron
atom_modify map array
comm_modify vel yes
processors * 1 1
region box block -3 3 -3 3 -3 3
create_box 1 box
"""
CUBES = POLY + "exadem/shape 1 cube 1 radius 0.1\ncreate_atoms 1 single -1.5 0 0\n"
CUBE_PAIR = CUBES + f"pair_style exadem/polyhedron\npair_coeff * * {LAW}\nfix 1 all nve/polyhedron\n"

# category: pair_style and pair_coeff of the sphere law
PAIR_SPHERE = [
    ("pair_style exadem/sphere foo", "pair_style exadem/sphere: unknown argument 'foo'"),
    ("pair_style exadem/sphere stability maybe", "keyword 'stability' expects check or warn, got 'maybe'"),
    ("pair_style exadem/sphere\npair_coeff 1 1", "pair_coeff 1 1: missing keyword kn"),
    ("pair_style exadem/sphere\npair_coeff 1 1 kt 1 mu 0.5 damp 0.3", "pair_coeff 1 1: missing keyword kn"),
    ("pair_style exadem/sphere\npair_coeff 1 1 kn 1e4 mu 0.5 damp 0.3", "pair_coeff 1 1: missing keyword kt"),
    ("pair_style exadem/sphere\npair_coeff 1 1 kn 1e4 kt 1 damp 0.3", "pair_coeff 1 1: missing keyword mu"),
    ("pair_style exadem/sphere\npair_coeff 1 1 kn 1e4 kt 2e3 mu 0.5", "missing keyword damp, restitution or gamman"),
    ("pair_style exadem/sphere\npair_coeff 1 1 kn -1 kt 1 mu 0.5 damp 0.3", "kn must be > 0, got -1"),
    ("pair_style exadem/sphere\npair_coeff 1 1 kn 0 kt 1 mu 0.5 damp 0.3", "kn must be > 0, got 0"),
    ("pair_style exadem/sphere\npair_coeff 1 1 kn 1e4 kt -1 mu 0.5 damp 0.3", "kt must be >= 0, got -1"),
    ("pair_style exadem/sphere\npair_coeff 1 1 kn 1e4 kt 1 mu -0.1 damp 0.3", "mu must be >= 0, got -0.1"),
    ("pair_style exadem/sphere\npair_coeff 1 1 kn 1e4 kt 1 mu 0.5 damp 1.5", "damp (damping ratio) must be in [0, 1], got 1.5"),
    ("pair_style exadem/sphere\npair_coeff 1 1 kn 1e4 kt 1 mu 0.5 restitution 0", "restitution must be in (0, 1], got 0"),
    ("pair_style exadem/sphere\npair_coeff 1 1 kn 1e4 kt 1 mu 0.5 restitution 1.2", "restitution must be in (0, 1], got 1.2"),
    ("pair_style exadem/sphere\npair_coeff 1 1 kn 1e4 kt 1 mu 0.5 gamman -1", "gamman must be >= 0, got -1"),
    ("pair_style exadem/sphere\npair_coeff 1 1 kn 1e4 kt 1 mu 0.5 damp 0.3 restitution 0.5",
     "'restitution' given after 'damp'"),
    ("pair_style exadem/sphere\npair_coeff 1 1 kn nan kt 1 mu 0.5 damp 0.3", "kn nan is not a finite number"),
    ("pair_style exadem/sphere\npair_coeff 1 1 kn inf kt 1 mu 0.5 damp 0.3", "kn inf is not a finite number"),
    ("pair_style exadem/sphere\npair_coeff 1 1 kn abc kt 1 mu 0.5 damp 0.3", "kn expects a number, got 'abc'"),
    ("pair_style exadem/sphere\npair_coeff 1 1 kn 1e4x kt 1 mu 0.5 damp 0.3", "kn expects a number, got '1e4x'"),
    ("pair_style exadem/sphere\npair_coeff 1 1 kt 1 mu 0.5 damp 0.3 kn", "keyword 'kn' expects a value"),
    ("pair_style exadem/sphere\npair_coeff 1 1 kn 1e4 kt 1 mu 0.5 damp 0.3 foo 1", "unknown keyword 'foo'"),
    (f"pair_style exadem/sphere\npair_coeff 1 1 {LAW} cohesion -1 0.1", "cohesion force FC must be >= 0, got -1"),
    (f"pair_style exadem/sphere\npair_coeff 1 1 {LAW} cohesion 1 0", "cohesion distance DNCUT must be > 0, got 0"),
    (f"pair_style exadem/sphere\npair_coeff 1 1 {LAW} cohesion 1", "keyword 'cohesion' expects 2 values"),
    (f"pair_style exadem/sphere\npair_coeff 1 1 {LAW} cohesion 1 1e6\nrun 0",
     "pair_coeff 1 1: cohesion distance DNCUT 1000000 is larger than the box (6)"),
    (f"pair_style exadem/sphere\npair_coeff 1 1 {LAW} damping per_atom",
     "keyword 'damping' expects per_contact or per_pair, got 'per_atom'"),
    (f"pair_style exadem/sphere\npair_coeff 1 1 {LAW} damping per_pair damping per_pair", "keyword 'damping' given twice"),
    (f"pair_style exadem/sphere\npair_coeff 1 1 {LAW} rolling -1 0.1", "rolling stiffness KR must be >= 0, got -1"),
    (f"pair_style exadem/sphere\npair_coeff 1 1 {LAW} rolling 1 -0.1", "rolling friction MUR must be >= 0, got -0.1"),
    ("timestep 0.5\npair_style exadem/sphere\npair_coeff 1 1 kn 1e4 kt 2e3 mu 0.5 damp 0.3\nrun 0",
     "timestep 0.5 is beyond the stability limit"),
]

# category: combinations that cannot work together
COMBINATIONS = [
    ("comm_modify vel no\npair_style exadem/sphere\npair_coeff 1 1 " + LAW + "\nrun 0",
     "requires ghost velocities: use comm_modify vel yes"),
    ("compute c all exadem/feature/counts\npair_style exadem/sphere\npair_coeff 1 1 " + LAW + "\nrun 0",
     "compute c exadem/feature/counts requires pair_style exadem/polyhedron"),
    ("compute c all exadem/contacts extra", "compute c exadem/contacts takes no arguments, got 'extra'"),
    ("pair_style exadem/polyhedron", "pair exadem/polyhedron: requires atom_style polyhedron, not sphere"),
    ("exadem/shape 1 cube 1 radius 0.1", "exadem/shape: requires atom_style polyhedron, not sphere"),
    ("exadem/orient all random 5", "exadem/orient: requires atom_style polyhedron, not sphere"),
    ("fix n all nve/polyhedron", "fix n nve/polyhedron requires atom_style polyhedron, not sphere"),
    ("dump v all exadem/vtk 10 out.pvd\nrun 0", "dump v exadem/vtk requires atom_style polyhedron"),
    ("fix i all exadem/insert 10 5 region box seed 1", "atom_style sphere needs 'diameter D ...'"),
]

# category: walls
WALLS = [
    (f"fix w all exadem/wall/plane normal 0 0 1 {LAW}", "fix w exadem/wall/plane: missing keyword point"),
    (f"fix w all exadem/wall/plane point 0 0 0 {LAW}", "fix w exadem/wall/plane: missing keyword normal"),
    (f"fix w all exadem/wall/plane point 0 0 0 normal 0 0 1 foo 1 {LAW}", "unknown keyword 'foo'"),
    (f"fix w all exadem/wall/plane point 0 0 0 normal 0 0 1 velocity 0 1 {LAW}", "fix w exadem/wall/plane: velocity expects a number, got 'kn'"),
    (f"fix w all exadem/wall/plane point 0 0 0 normal 0 0 1 velocity 0 0 v_nope {LAW}\nrun 0",
     "fix w exadem/wall/plane: velocity variable nope does not exist"),
    (f"variable a atom x\nfix w all exadem/wall/plane point 0 0 0 normal 0 0 1 velocity 0 0 v_a {LAW}\nrun 0",
     "fix w exadem/wall/plane: velocity variable a is not equal-style"),
    ("fix w all exadem/wall/plane point 0 0 0 normal 0 0 1 kt 1 mu 0.5 damp 0.3", "missing keyword kn"),
    ("fix w all exadem/wall/plane point 0 0 0 normal 0 0 1 kn -5 kt 1 mu 0.5 damp 0.3", "kn must be > 0, got -5"),
    (f"fix w all exadem/wall/plane point 0 0 0 normal 0 0 1 {LAW} stability maybe", "expects check or warn"),
    (f"fix w all exadem/wall/plane point 0 0 2 normal 0 0 1 {LAW}\nrun 0", "fix w exadem/wall/plane: atom 1 is behind the wall"),
    (f"fix d all exadem/wall/cylinder center 0 0 0 radius 2.9 {LAW}", "fix d exadem/wall/cylinder: missing keyword axis"),
    (f"fix d all exadem/wall/cylinder axis z radius 2.9 {LAW}", "fix d exadem/wall/cylinder: missing keyword center"),
    (f"fix d all exadem/wall/cylinder axis z center 0 0 0 {LAW}", "fix d exadem/wall/cylinder: missing keyword radius"),
    (f"fix d all exadem/wall/cylinder axis z center 0 0 0 radius -1 {LAW}", "radius must be > 0, got -1"),
    (f"fix d all exadem/wall/cylinder axis z center 0 0 0 radius 2.9 caps 3 1 {LAW}", "caps LO HI must have LO < HI, got 3 1"),
    (f"fix d all exadem/wall/cylinder axis z center 0 0 0 radius 0.1 outside caps 0 1 {LAW}", "caps require inside"),
    (f"fix d all exadem/wall/cylinder axis z center 0 0 0 radius 2.9 omega v_nope {LAW}\nrun 0",
     "fix d exadem/wall/cylinder: omega variable nope does not exist"),
    (f"fix d all exadem/wall/cylinder axis w center 0 0 0 radius 2.9 {LAW}", "axis expects a number, got 'w'"),
    (f"fix d all exadem/wall/cylinder axis z center 0 0 0 radius 2.9 bogus {LAW}", "unknown keyword 'bogus'"),
    (f"fix d all exadem/wall/cylinder axis z center 0 0 0 radius 1 {LAW}\nrun 0",
     "fix d exadem/wall/cylinder: atom 1 is behind the wall"),
]

# category: fix exadem/insert
INSERT = "region feed block -2 2 -2 2 1 4\nfix i all exadem/insert"
INSERTION = [
    (f"{INSERT} 10 5 seed 1 diameter 0.5", "fix i exadem/insert: missing keyword region"),
    (f"{INSERT} 10 5 region feed diameter 0.5", "fix i exadem/insert: missing keyword seed"),
    (f"{INSERT} 10 5 region nope seed 1 diameter 0.5", "fix i exadem/insert: region nope does not exist"),
    (f"{INSERT} 0 5 region feed seed 1 diameter 0.5", "N (steps between insertions) must be >= 1, got 0"),
    (f"{INSERT} 10 0 region feed seed 1 diameter 0.5", "M (particles per insertion) must be >= 1, got 0"),
    (f"{INSERT} ten 5 region feed seed 1 diameter 0.5", "fix i exadem/insert: N expects a whole number, got 'ten'"),
    (f"{INSERT} 10 99999999999 region feed seed 1 diameter 0.5", "M 99999999999 is too large"),
    (f"{INSERT} 10 5 region feed seed -1 diameter 0.5", "seed must be > 0, got -1"),
    (f"{INSERT} 10 5 region feed seed 1 rate 5 volume_fraction 0.2 diameter 0.5", "give one of rate or volume_fraction, once"),
    (f"{INSERT} 10 5 region feed seed 1 volume_fraction 1.2 diameter 0.5", "volume_fraction must be < 1, got 1.2"),
    (f"{INSERT} 10 5 region feed seed 1 rate -3 diameter 0.5", "rate (particles per time unit) must be a finite number > 0, got -3"),
    (f"{INSERT} 10 5 region feed seed 1 total 0 diameter 0.5", "total must be >= 1, got 0"),
    (f"{INSERT} 10 5 region feed seed 1 types 3 1 diameter 0.5", "type 3 does not exist (types are 1 to 1)"),
    (f"{INSERT} 10 5 region feed seed 1 types 1 0.5 diameter 0.5", "the number fractions of 'types' sum to 0.5, expected 1"),
    (f"{INSERT} 10 5 region feed seed 1 scale uniform 2 1 diameter 0.5", "scale uniform SMIN SMAX needs SMIN <= SMAX, got 2 1"),
    (f"{INSERT} 10 5 region feed seed 1 scale gaussian 1 0.5 diameter 0.5", "scale gaussian MEAN SD needs 0 <= SD < MEAN/3"),
    (f"{INSERT} 10 5 region feed seed 1 scale lognormal 1 0.5 diameter 0.5", "scale expects 'uniform SMIN SMAX' or 'gaussian MEAN SD', got 'lognormal'"),
    (f"{INSERT} 10 5 region feed seed 1 velocity 0 0 nan diameter 0.5", "velocity nan is not a finite number"),
    (f"{INSERT} 10 5 region feed seed 1 attempts 0 diameter 0.5", "attempts must be >= 1, got 0"),
    (f"{INSERT} 10 5 region feed seed 1 diameter 0.5 diameter 0.6", "keyword 'diameter' given twice"),
    (f"{INSERT} 10 5 region feed seed 1 diameter -0.5", "diameter must be a finite number > 0, got -0.5"),
    (f"{INSERT} 10 5 region feed seed 1 diameter 0.5 density 1e999", "density 1e999 is not a finite number"),
    (f"{INSERT} 10 5 region feed seed 1 diameter 0.5 sparkle 2", "fix i exadem/insert: unknown keyword 'sparkle'"),
    (f"{INSERT} 10 5 region feed seed 1 diameter 0.5 orient spin 3", "orient expects 'random SEED', got 'spin'"),
    (f"{INSERT} 10 5 region feed seed 1 diameter 5.0", "region feed cannot hold a particle of type 1"),
    ("region far block 10 12 10 12 10 12\nfix i all exadem/insert 10 5 region far seed 1 diameter 0.5\n"
     f"pair_style exadem/sphere\npair_coeff 1 1 {LAW}\nrun 0", "region far does not reach into the box"),
]

# category: shapes and orientation under atom_style polyhedron (before any shape exists)
SHAPES = [
    ("exadem/shape 1", "exadem/shape: expected TYPES and a shape"),
    ("exadem/shape 1 blob 1 radius 0.1", "exadem/shape: unknown shape 'blob'"),
    ("exadem/shape 1 cube 1", "exadem/shape: a cube needs its Minkowski radius: radius R"),
    ("exadem/shape 1 cube 1 radius -0.1", "exadem/shape: radius must be >= 0, got -0.1"),
    ("exadem/shape 1 cube -1 radius 0.1", "must be > 0, got -1"),
    ("exadem/shape 1 cube 1 radius 0.1 glitter", "exadem/shape: unknown keyword 'glitter'"),
    ("exadem/shape 1 sphere radius 0", "exadem/shape: a sphere needs radius > 0"),
    ("exadem/shape 1 file /nonexistent/shape.shp", "/nonexistent/shape.shp"),
    ("exadem/shape 1 file", "exadem/shape: 'file' expects a file name"),
    ("exadem/shape 1 cube 1 radius 0.1 density -2", "density must be > 0, got -2"),
    ("exadem/shape 1 cube 1 radius 0.1 scale 0", "scale must be > 0, got 0"),
    ("exadem/shape 1 cube 1 radius 0.1\nexadem/orient all", "exadem/orient: expected GROUP"),
    ("exadem/shape 1 cube 1 radius 0.1\nexadem/orient nogroup random 5", "exadem/orient: no group 'nogroup'"),
    ("exadem/shape 1 cube 1 radius 0.1\nexadem/orient all random 0", "exadem/orient: the seed must be > 0, got 0"),
    ("exadem/shape 1 cube 1 radius 0.1\nexadem/orient all random x1", "random SEED expects a whole number, got 'x1'"),
    ("exadem/shape 1 cube 1 radius 0.1\nexadem/orient all quat 1 0 0", "exadem/orient: 'quat' expects W X Y Z"),
    ("exadem/shape 1 cube 1 radius 0.1\nexadem/orient all spin", "exadem/orient: unknown keyword 'spin'"),
    ("exadem/shape 1 cube 1 radius 0.1\nexadem/orient all quat nan 0 0 0", "quat nan is not a finite number"),
    ("atom_style polyhedron extra", "atom_style polyhedron takes no arguments, got 'extra'"),
    ("exadem/shape 1 cube 1 radius 0.1\ndump v all exadem/vtk 10 out.vtk", "dump v exadem/vtk: the file must end in .pvd, got 'out.vtk'"),
    ("exadem/shape 1 cube 1 radius 0.1\ndump v all exadem/vtk 10 out.pvd colour 3", "dump v exadem/vtk: unknown keyword 'colour'"),
    ("exadem/shape 1 cube 1 radius 0.1\ndump v all exadem/vtk 10 out.pvd resolution 1.5",
     "dump v exadem/vtk: resolution expects a whole number, got '1.5'"),
    ("exadem/shape 1 cube 1 radius 0.1\ndump v all exadem/vtk 10 /nonexistent/out.pvd\nrun 0",
     "dump v exadem/vtk: cannot write /nonexistent/out"),
    ("exadem/shape 1 cube 1 radius 0\ncreate_atoms 1 single 0 0 0\npair_style exadem/polyhedron\n"
     f"pair_coeff * * {LAW}\nrun 0", "the shape of type 1 has Minkowski radius 0"),
]

# category: the polyhedron pair style and its neighbours, with a cube present
POLYHEDRA = [
    ("pair_style exadem/polyhedron max_contacts 0", "max_contacts must be in [1, 256]"),
    ("pair_style exadem/polyhedron max_contacts 100000", "max_contacts must be in [1, 256]"),
    ("pair_style exadem/polyhedron max_contacts 4x", "max_contacts expects a whole number, got '4x'"),
    ("pair_style exadem/polyhedron feature_margin -1", "feature_margin must be >= 0"),
    ("pair_style exadem/polyhedron feature_margin nan", "feature_margin nan is not a finite number"),
    ("pair_style exadem/polyhedron sharp", "pair_style exadem/polyhedron: unknown argument 'sharp'"),
    (f"pair_style exadem/polyhedron\npair_coeff * * {LAW} rolling 1 0.1\nrun 0",
     "rolling resistance (types 1 1) is for spheres"),
    (f"pair_style exadem/sphere\npair_coeff * * {LAW}\nrun 0", "for atom_style polyhedron use pair_style exadem/polyhedron"),
    (f"pair_style exadem/polyhedron\npair_coeff * * {LAW}\n"
     f"fix w all exadem/wall/plane point 0 0 -2 normal 0 0 1 {LAW} rolling 1 0.1\nrun 0",
     "rolling resistance is for spheres"),
    (f"pair_style exadem/polyhedron\npair_coeff * * {LAW}\n"
     f"fix d all exadem/wall/cylinder axis z center 0 0 0 radius 0.2 outside {LAW}\nrun 0",
     "outside (a post) is for spheres; polyhedra need inside"),
    ("fix n all nve/polyhedron extra", "fix n nve/polyhedron takes no arguments, got 'extra'"),
    ("compute c all exadem/feature/counts more", "compute c exadem/feature/counts takes no arguments, got 'more'"),
    (f"pair_style exadem/polyhedron\npair_coeff * * {LAW}\ncompute c all exadem/contacts\nrun 0",
     "compute c exadem/contacts requires pair_style exadem/sphere"),
]

# category: types without what they need
TYPES = [
    (POLY.replace("create_box 1 box", "create_box 2 box") + "exadem/shape 1 cube 1 radius 0.1\n"
     "create_atoms 2 single 0 0 0\npair_style exadem/polyhedron\npair_coeff * * " + LAW + "\nrun 0",
     "atom type 2 has no shape"),
    (POLY.replace("create_box 1 box", "create_box 2 box") + "exadem/shape 1 cube 1 radius 0.1\n"
     "region feed block -2 2 -2 2 -2 2\nfix i all exadem/insert 10 5 region feed seed 1 types 2 1\n"
     "pair_style exadem/polyhedron\npair_coeff * * " + LAW + "\nrun 0", "type 2 has no shape"),
    (SPHERES.replace("create_box 1 box", "create_box 2 box") + f"pair_style exadem/sphere\npair_coeff 1 1 {LAW}\nrun 0",
     "missing pair_coeff for atom types 1 2"),
    (POLY + "exadem/shape 1 cube 1 radius 0.1\nregion feed block -2 2 -2 2 -2 2\n"
     "fix i all exadem/insert 10 5 region feed seed 1 diameter 0.5", "diameter is for atom_style sphere"),
]

CASES = ([("pair_sphere", SPHERES + c, e) for c, e in PAIR_SPHERE] +
         [("combination", SPHERES + c, e) for c, e in COMBINATIONS] +
         [("wall", SPHERE_PAIR + c, e) for c, e in WALLS] +
         [("insert", SPHERE_PAIR + c, e) for c, e in INSERTION] +
         [("shape", (POLY + c) if not c.startswith("atom_style") else
           POLY.replace("atom_style polyhedron", c), e) for c, e in SHAPES] +
         [("polyhedra", CUBES + c, e) for c, e in POLYHEDRA] +
         [("types", c, e) for c, e in TYPES])


def case_id(case):
    return f"{case[0]}:{case[2][:40]}"


@pytest.mark.parametrize("case", CASES, ids=[case_id(c) for c in CASES])
def test_a_bad_input_stops_with_its_cause(case, tmp_path):
    _, text, expected = case
    msg = lmp_error(text, tmp_path)
    assert expected in msg, msg


# on 2 ranks: errors all ranks find, and errors of the rank owning the atom at fault (the
# atoms sit at x > 0, in rank 1's half of the box)
TWO_RANKS = [
    (SPHERES + "pair_style exadem/sphere\npair_coeff 1 1 kn 1e999 kt 1 mu 0.5 damp 0.3", "kn 1e999 is not a finite number"),
    (SPHERE_PAIR + f"fix w all exadem/wall/plane point 0 0 2 normal 0 0 1 {LAW}\nrun 0", "atom 1 is behind the wall"),
    (SPHERE_PAIR + f"{INSERT} 10 5 region nope seed 1 diameter 0.5", "region nope does not exist"),
    (SPHERE_PAIR + f"{INSERT} 10 5 region feed seed 1 diameter 5.0", "cannot hold a particle of type 1"),
    (SPHERES + f"pair_style exadem/sphere\npair_coeff 1 1 {LAW} cohesion 1 1e6\nrun 0", "is larger than the box"),
    (CUBES + "pair_style exadem/polyhedron max_contacts 0", "max_contacts must be in [1, 256]"),
    (SPHERES.replace("create_atoms 1 single -1.5 0 0.6", "create_atoms 1 single 1.5 0 2\ncreate_atoms 1 single 1.5 0 2")
     + f"pair_style exadem/sphere\npair_coeff 1 1 {LAW}\nrun 1", "atoms 1 and 2 at the same or a NaN position"),
    (POLY + "exadem/shape 1 cube 1 radius 0.1\ncreate_atoms 1 single 1.5 0 0\ncreate_atoms 1 single 1.5 0 0\n"
     f"pair_style exadem/polyhedron\npair_coeff * * {LAW}\nrun 1", "atoms 1 and 2 at the same or a NaN position"),
    # LAMMPS's own error of one rank, visible too (the lmp driver flushes and writes it);
    # every rank checks set's values in the set command of LAMMPS after 4 Feb 2025
    (SPHERES.replace("create_atoms 1 single -1.5 0 0.6", "create_atoms 1 single 1.5 0 0.6") +
     "set atom 1 diameter -1\n", "ERROR on proc 1: Invalid diameter in set command"
     if LAMMPS_RELEASE <= 20250204 else "Invalid diameter value diameter in set command"),
]


@pytest.mark.parametrize("text, expected", TWO_RANKS, ids=[e[:40] for _, e in TWO_RANKS])
def test_a_bad_input_stops_with_its_cause_on_two_ranks(text, expected, tmp_path):
    msg = lmp_error(text, tmp_path, nprocs=2)
    assert expected in msg, msg


DATA_HEAD = ("LAMMPS data file\n\n2 atoms\n1 atom types\n\n-3 3 xlo xhi\n-3 3 ylo yhi\n-3 3 zlo zhi\n\n"
             "Atoms # polyhedron\n\n1 1 1.0 -1.5 0 0 1 0 0 0 1\n")


@pytest.mark.parametrize("line, expected", [
    ("2 1 1.0 1.5 0 0 0 0 0 0 1", "atom 2 has a zero quaternion"),
    ("2 1 1.0 1.5 0 0 1e999 0 0 0 1", "atom 2 has a quaternion inf 0 0 0 that is not finite"),
    ("2 1 0.0 1.5 0 0 1 0 0 0 1", "atom 2 has mass 0"),
    ("2 1 1.0 1.5 0 0 nan 0 0 0 1", "Expected floating point parameter instead of 'nan'"),
    ("2 1 1.0 1.5 0 0 1 0 0 0 1e999", "atom 2 has scale inf"),
])
@pytest.mark.parametrize("nprocs", [1, 2])
def test_a_bad_data_file_line_is_named(line, expected, nprocs, tmp_path):
    """The atom at x = 1.5 belongs to rank 1 on 2 ranks: the message comes from there."""
    (tmp_path / "in.data").write_text(DATA_HEAD + line + "\n")
    msg = lmp_error("units lj\natom_style polyhedron\nprocessors * 1 1\nread_data in.data\n", tmp_path,
                    nprocs=nprocs)
    if NUMBERS_CHECKED_BY_LAMMPS and "1e999" in line:
        expected = LAMMPS_RANGE_ERROR
    assert expected in msg, msg
    if nprocs == 2:
        assert msg.startswith("ERROR on proc 1"), msg
