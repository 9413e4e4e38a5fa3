/* ----------------------------------------------------------------------
   PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
   Copyright (2026) the PKG-EXADEM developers.

   This software is distributed under the GNU General Public License,
   version 2, the licence of LAMMPS. See the LICENSE file in the top-level
   PKG-EXADEM directory.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   PKG-EXADEM: command exadem/shape
------------------------------------------------------------------------- */

#include "exadem_shape_command.h"

#include "atom_vec_polyhedron.h"
#include "exadem_checks.h"

#include "exadem_shape_io.h"
#include "fix_exadem_shapes.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"

#include <cstring>

using namespace LAMMPS_NS;
using ExaDEM::Shape;

static const char *SOURCES = "file, sphere, tetrahedron, cube, octahedron, dodecahedron, icosahedron or box";

void ExaDEMShapeCommand::command(int narg, char **arg)
{
  if (!domain->box_exist) error->all(FLERR, "exadem/shape: define the box (and atom types) first");
  if (!polyhedron_atoms(atom))
    error->all(FLERR, "exadem/shape: requires atom_style polyhedron, not {}", atom->atom_style);
  if (narg < 2) error->all(FLERR, "exadem/shape: expected TYPES and a shape ({})", SOURCES);
  int ilo, ihi;
  utils::bounds(FLERR, arg[0], 1, atom->ntypes, ilo, ihi, error);

  auto value = [&](int iarg, const char *what) {
    if (iarg >= narg) error->all(FLERR, "exadem/shape: '{}' expects {}", arg[iarg - 1], what);
    return ExaDEM::finite_number(lmp, "exadem/shape", arg[iarg - 1], arg[iarg]);
  };
  auto positive = [&](int iarg, const char *key) {
    const double v = value(iarg, "a value");
    if (!(v > 0.0)) error->all(FLERR, "exadem/shape: {} must be > 0, got {}", key, arg[iarg]);
    return v;
  };

  // the shape
  Shape s;
  bool from_file = false, has_radius = false;
  std::string file;
  int iarg = 1;
  const std::string source = arg[1];
  if (source == "file") {
    if (narg < 3) error->all(FLERR, "exadem/shape: 'file' expects a file name");
    file = arg[2];
    from_file = true;
    iarg = 3;
  } else if (source == "sphere") {
    s = ExaDEM::sphere_shape(0.0);
    iarg = 2;
  } else if (source == "box") {
    s = ExaDEM::box_shape(positive(2, "LX"), positive(3, "LY"), positive(4, "LZ"), 0.0);
    iarg = 5;
  } else if (ExaDEM::regular_solid(source, 1.0, 0.0, s)) {
    ExaDEM::regular_solid(source, positive(2, "the edge length A"), 0.0, s);
    iarg = 3;
  } else {
    error->all(FLERR, "exadem/shape: unknown shape '{}'; expected {}", source, SOURCES);
  }

  // options
  std::string name, rename;
  double radius = 0.0, scale = 1.0, density = 1.0;
  bool recompute = false, has_density = false;
  while (iarg < narg) {
    const std::string key = arg[iarg];
    if (key == "name" && from_file) {
      if (iarg + 1 >= narg) error->all(FLERR, "exadem/shape: 'name' expects a shape name");
      name = arg[iarg + 1];
      iarg += 2;
    } else if (key == "radius") {
      radius = value(iarg + 1, "a value");
      if (!(radius >= 0.0)) error->all(FLERR, "exadem/shape: radius must be >= 0, got {}", arg[iarg + 1]);
      has_radius = true;
      iarg += 2;
    } else if (key == "scale") {
      scale = positive(iarg + 1, "scale");
      iarg += 2;
    } else if (key == "rename") {
      if (iarg + 1 >= narg) error->all(FLERR, "exadem/shape: 'rename' expects a name");
      rename = arg[iarg + 1];
      iarg += 2;
    } else if (key == "recompute") {
      recompute = true;
      iarg += 1;
    } else if (key == "density") {
      density = positive(iarg + 1, "density");
      has_density = true;
      iarg += 2;
    } else {
      error->all(FLERR, "exadem/shape: unknown keyword '{}'; expected {}radius, scale, rename, "
                 "recompute or density", key, from_file ? "name, " : "");
    }
  }

  if (from_file) {
    std::vector<Shape> shapes;
    std::string err;
    if (!ExaDEM::read_shp(file, shapes, err)) error->all(FLERR, "exadem/shape: {}", err);
    const Shape *pick = nullptr;
    std::string names;
    for (const Shape &one : shapes) {
      names += (names.empty() ? "" : " ") + one.name;
      if (!pick && (name.empty() || one.name == name)) pick = &one;
    }
    if (name.empty() && shapes.size() > 1)
      error->all(FLERR, "exadem/shape: {} holds {} shapes; choose one with 'name': {}", file,
                 shapes.size(), names);
    if (!pick) error->all(FLERR, "exadem/shape: no shape '{}' in {} (it has: {})", name, file, names);
    s = *pick;
    if (has_radius) s.radius = radius;
  } else {
    if (!has_radius) error->all(FLERR, "exadem/shape: a {} needs its Minkowski radius: radius R", source);
    s.radius = radius;
    if (source == "sphere" && !(radius > 0.0))
      error->all(FLERR, "exadem/shape: a sphere needs radius > 0");
  }
  if (recompute) s.precomputed = false;

  // scaled: lengths, and the given mass properties with them
  for (ExaDEM::Vec3 &v : s.vertices) v = scale * v;
  s.radius *= scale;
  s.volume *= scale * scale * scale;
  s.inertia_per_mass = (scale * scale) * s.inertia_per_mass;
  s.obb.center = scale * s.obb.center;
  s.obb.extent = scale * s.obb.extent;
  s.position = scale * s.position;
  if (!rename.empty()) s.name = rename;

  // (the checks of convexity and the exact mass properties cost about nv x nf)
  if (s.nvertices() > 1000 && comm->me == 0)
    error->warning(FLERR, "exadem/shape: shape '{}' has {} vertices and {} faces: checking and "
                   "preparing it takes seconds (about 30 s at 10,000 vertices)", s.name,
                   s.nvertices(), s.nfaces());
  const std::string err = ExaDEM::finish_shape(s);
  if (!err.empty())
    error->all(FLERR, "exadem/shape: shape '{}'{}: {}", s.name, from_file ? " of " + file : "", err);
  if (!(s.volume > 0.0)) error->all(FLERR, "exadem/shape: shape '{}' has volume {}", s.name, s.volume);

  FixExaDEMShapes *registry = FixExaDEMShapes::of(lmp, true);
  registry->assign(ilo, ihi, s, density);
  for (int i = 0; i < atom->nlocal; i++) {
    const int t = atom->type[i];
    if (t < ilo || t > ihi) continue;
    if (has_density)
      registry->set_atom(i, density);
    else
      atom->radius[i] = registry->atom_scale(i) * s.bounding_radius;
  }
  if (comm->me == 0)
    utils::logmesg(lmp, "exadem/shape: types {}: '{}' ({} vertices, {} edges, {} faces, Minkowski "
                   "radius {:.6g}), volume {:.6g}, I/m {:.6g} {:.6g} {:.6g}, bounding radius {:.6g}{}\n",
                   arg[0], s.name, s.nvertices(), s.nedges(), s.nfaces(), s.radius, s.volume,
                   s.inertia_per_mass.x, s.inertia_per_mass.y, s.inertia_per_mass.z,
                   s.bounding_radius, s.precomputed ? " (mass properties as given)" : "");
}
