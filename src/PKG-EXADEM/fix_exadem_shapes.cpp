/* ----------------------------------------------------------------------
   PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
   Copyright (2026) the PKG-EXADEM developers.

   This software is distributed under the GNU General Public License,
   version 2, the licence of LAMMPS. See the LICENSE file in the top-level
   PKG-EXADEM directory.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   PKG-EXADEM: fix EXADEM/SHAPES
------------------------------------------------------------------------- */

#include "fix_exadem_shapes.h"

#include "atom_vec_polyhedron.h"
#include "exadem_shape_io.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "modify.h"

#include <cstring>
#include <cmath>
#include <cstdlib>
#include <sstream>

using namespace LAMMPS_NS;

static const char *REGISTRY_ID = "EXADEM_SHAPES";

FixExaDEMShapes::FixExaDEMShapes(LAMMPS *lmp, int narg, char **arg) : Fix(lmp, narg, arg)
{
  restart_global = 1;
  grow_types();
}

FixExaDEMShapes *FixExaDEMShapes::of(LAMMPS *lmp, bool create)
{
  int ifix = lmp->modify->find_fix(REGISTRY_ID);
  if (ifix < 0) {
    if (!create) return nullptr;
    lmp->modify->add_fix(fmt::format("{} all EXADEM/SHAPES", REGISTRY_ID));
    ifix = lmp->modify->find_fix(REGISTRY_ID);
  }
  return dynamic_cast<FixExaDEMShapes *>(lmp->modify->fix[ifix]);
}

void FixExaDEMShapes::grow_types()
{
  type_shape.resize(atom->ntypes + 1, -1);
  type_density.resize(atom->ntypes + 1, 1.0);
}

void FixExaDEMShapes::assign(int ilo, int ihi, const ExaDEM::Shape &s, double density)
{
  grow_types();
  shapes.push_back(s);
  for (int t = ilo; t <= ihi; t++) {
    type_shape[t] = (int) shapes.size() - 1;
    type_density[t] = density;
  }
}

const ExaDEM::Shape *FixExaDEMShapes::shape_of_type(int t) const
{
  const int k = shape_index(t);
  return k < 0 ? nullptr : &shapes[k];
}

double FixExaDEMShapes::atom_scale(int i) const
{
  auto *avec = polyhedron_atoms(atom);
  return avec && avec->scale ? avec->scale[i] : 1.0;
}

void FixExaDEMShapes::set_atom(int i, double density) const
{
  const ExaDEM::Shape *s = shape_of_type(atom->type[i]);
  if (!s) return;
  const double scale = atom_scale(i);
  atom->rmass[i] = density * s->volume * scale * scale * scale;
  atom->radius[i] = scale * s->bounding_radius;
}

/* ----------------------------------------------------------------------
   restart: a header line with the text's length, the type map and the shapes
   as .shp text (finished shapes, so written with preCompDone y: they read back
   exactly, unchanged). Files from before the header start with the type count.
------------------------------------------------------------------------- */

static const char SHAPES_HEADER[] = "exadem/shapes restart 2 ";

void FixExaDEMShapes::write_restart(FILE *fp)
{
  std::ostringstream text;
  text << type_shape.size() << "\n";
  for (size_t t = 0; t < type_shape.size(); t++) {
    char buf[64];
    snprintf(buf, sizeof(buf), "%d %.17g\n", type_shape[t], type_density[t]);
    text << buf;
  }
  std::vector<ExaDEM::Shape> finished = shapes;
  for (ExaDEM::Shape &s : finished) s.precomputed = true;
  if (!finished.empty()) text << ExaDEM::format_shp(finished);
  const std::string body = text.str();
  const std::string str = fmt::format("{}{}\n{}", SHAPES_HEADER, body.size(), body);
  if (comm->me == 0) {
    int size = (int) str.size() + 1;
    fwrite(&size, sizeof(int), 1, fp);
    fwrite(str.c_str(), sizeof(char), size, fp);
  }
}

void FixExaDEMShapes::restart(char *buf)
{
  const std::string damaged = "exadem shapes from the restart file: the record is damaged";
  const char *text = buf;
  const size_t prefix = sizeof(SHAPES_HEADER) - 1;
  if (strncmp(buf, SHAPES_HEADER, prefix) == 0) {
    // the text must end where the header says: stops a damaged record from being
    // read beyond its end
    char *end = nullptr;
    const long long length = strtoll(buf + prefix, &end, 10);
    if (end == buf + prefix || *end != '\n' || length < 0 || length > (1LL << 40) ||
        memchr(end + 1, '\0', (size_t) length + 1) != end + 1 + length)
      error->all(FLERR, "{} (its length does not match its header)", damaged);
    text = end + 1;
  }
  std::istringstream in(text);
  long long ntypes = -1;
  in >> ntypes;
  if (!in || ntypes < 0 || ntypes > atom->ntypes + 1)
    error->all(FLERR, "{} (type count {} for {} atom types)", damaged, ntypes, atom->ntypes);
  type_shape.assign(ntypes, -1);
  type_density.assign(ntypes, 1.0);
  for (long long t = 0; t < ntypes; t++) {
    in >> type_shape[t] >> type_density[t];
    if (!in || !std::isfinite(type_density[t]) || !(type_density[t] > 0.0) || type_shape[t] < -1)
      error->all(FLERR, "{} (type {}: shape {}, density {})", damaged, t, type_shape[t],
                 type_density[t]);
  }
  std::string rest((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  shapes.clear();
  if (rest.find('<') != std::string::npos) {
    std::string err;
    if (!ExaDEM::parse_shp(rest, "restart file", shapes, err))
      error->all(FLERR, "exadem shapes from the restart file: {}", err);
    for (ExaDEM::Shape &s : shapes) {
      err = ExaDEM::finish_shape(s);
      if (!err.empty()) error->all(FLERR, "exadem shape {} from the restart file: {}", s.name, err);
    }
  }
  for (long long t = 0; t < ntypes; t++)
    if (type_shape[t] >= (int) shapes.size())
      error->all(FLERR, "{} (type {} has shape {} of {})", damaged, t, type_shape[t], shapes.size());
  grow_types();
}
