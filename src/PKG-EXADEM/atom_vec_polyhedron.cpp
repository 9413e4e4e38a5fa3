/* ----------------------------------------------------------------------
   PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
   Copyright (2026) the PKG-EXADEM developers.

   This software is distributed under the GNU General Public License,
   version 2, the licence of LAMMPS. See the LICENSE file in the top-level
   PKG-EXADEM directory.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   PKG-EXADEM: atom_style polyhedron
------------------------------------------------------------------------- */

#include "atom_vec_polyhedron.h"

#include "exadem_checks.h"
#include "exadem_lammps_compat.h"
#include "fix_exadem_shapes.h"

#include "atom.h"
#include "error.h"

#include <algorithm>
#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;

// The orientation and the scale are not LAMMPS's own per-atom arrays (in this
// version): registered, reusing the entries a previous polyhedron style left.
void PolyhedronAtoms::declare_arrays(Atom *atom)
{
  atom->radius_flag = atom->rmass_flag = atom->omega_flag = atom->angmom_flag = 1;
  atom->torque_flag = 1;
  ExaDEM::register_peratom(atom, "quat", &quat, 4);
  ExaDEM::register_peratom(atom, "scale", &scale, 0);
}

AtomVecPolyhedron::AtomVecPolyhedron(LAMMPS *lmp) : AtomVec(lmp)
{
  mass_type = PER_ATOM;
  molecular = Atom::ATOMIC;
  declare_arrays(atom);
  PolyhedronAtoms::set_fields(fields_grow, fields_copy, fields_comm, fields_comm_vel, fields_reverse,
                              fields_border, fields_border_vel, fields_exchange, fields_restart,
                              fields_create, fields_data_atom, fields_data_vel);
}

void AtomVecPolyhedron::process_args(int narg, char **arg)
{
  if (narg > 0) error->all(FLERR, "atom_style polyhedron takes no arguments, got '{}'", arg[0]);
  setup_fields();
}

void AtomVecPolyhedron::init()
{
  AtomVec::init();
  check_shapes(lmp);
}

/* ----------------------------------------------------------------------
   every atom's type must have a shape; the bounding radius follows it (after
   read_data or read_restart, and when a type's shape was changed)
------------------------------------------------------------------------- */

void PolyhedronAtoms::check_shapes(LAMMPS *lmp)
{
  Atom *atom = lmp->atom;
  FixExaDEMShapes *shapes = FixExaDEMShapes::of(lmp, true);
  int missing = 0;
  for (int i = 0; i < atom->nlocal; i++) {
    const ExaDEM::Shape *s = shapes->shape_of_type(atom->type[i]);
    if (!s)
      missing = atom->type[i];
    else
      atom->radius[i] = scale[i] * s->bounding_radius;
  }
  int any = 0;
  MPI_Allreduce(&missing, &any, 1, MPI_INT, MPI_MAX, lmp->world);
  if (any)
    lmp->error->all(FLERR, "atom_style polyhedron: atom type {} has no shape; give it one with "
                    "exadem/shape", any);
}

/* ----------------------------------------------------------------------
   a new atom: unit orientation, at rest, mass and radius from its type's shape
   when it has one
------------------------------------------------------------------------- */

void PolyhedronAtoms::new_atom(LAMMPS *lmp, int ilocal)
{
  quat[ilocal][0] = 1.0;
  quat[ilocal][1] = quat[ilocal][2] = quat[ilocal][3] = 0.0;
  lmp->atom->radius[ilocal] = 0.5;
  lmp->atom->rmass[ilocal] = 1.0;
  scale[ilocal] = 1.0;
  FixExaDEMShapes *shapes = FixExaDEMShapes::of(lmp, false);
  if (shapes) shapes->set_atom(ilocal, shapes->density_of_type(lmp->atom->type[ilocal]));
}

// a data file's orientation, normalized; its mass and scale must be positive
void PolyhedronAtoms::check_data_atom(LAMMPS *lmp, int ilocal)
{
  Atom *atom = lmp->atom;
  const double *rmass = atom->rmass;
  if (!(rmass[ilocal] > 0.0) || !std::isfinite(rmass[ilocal]))
    ExaDEM::error_one(lmp, FLERR, "read_data Atoms for atom_style polyhedron: atom {} has mass {} "
                      "(expected a finite number > 0)", atom->tag[ilocal], rmass[ilocal]);
  if (!(scale[ilocal] > 0.0) || !std::isfinite(scale[ilocal]))
    ExaDEM::error_one(lmp, FLERR, "read_data Atoms for atom_style polyhedron: atom {} has scale {} "
                      "(expected a finite number > 0)", atom->tag[ilocal], scale[ilocal]);
  double *q = quat[ilocal];
  // (divided by the largest component first: the squares can neither overflow nor underflow)
  const double big = std::max({std::fabs(q[0]), std::fabs(q[1]), std::fabs(q[2]), std::fabs(q[3])});
  if (!std::isfinite(big))
    ExaDEM::error_one(lmp, FLERR, "read_data Atoms for atom_style polyhedron: atom {} has a "
                      "quaternion {} {} {} {} that is not finite", atom->tag[ilocal], q[0], q[1],
                      q[2], q[3]);
  if (big > 0.0)
    for (int k = 0; k < 4; k++) q[k] /= big;
  const double len = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  if (!(len > 0.0))
    ExaDEM::error_one(lmp, FLERR, "read_data Atoms for atom_style polyhedron: atom {} has a zero "
                      "quaternion", atom->tag[ilocal]);
  for (int k = 0; k < 4; k++) q[k] /= len;
  atom->radius[ilocal] = 0.5;    // set from the shape at init
  atom->omega[ilocal][0] = atom->omega[ilocal][1] = atom->omega[ilocal][2] = 0.0;
}

/* ----------------------------------------------------------------------
   compute property/atom: qw qi qj qk (orientation), shape (index in the
   order shapes were defined, from 1), scale
------------------------------------------------------------------------- */

int PolyhedronAtoms::property_index(ExaDEM::PropertyName name)
{
  static const char *names[] = {"qw", "qi", "qj", "qk", "shape", "scale"};
  for (int k = 0; k < 6; k++)
    if (std::string(name) == names[k]) return k;
  return -1;
}

void PolyhedronAtoms::pack_property(LAMMPS *lmp, int index, double *buf, int nvalues, int groupbit)
{
  Atom *atom = lmp->atom;
  const int *mask = atom->mask;
  FixExaDEMShapes *shapes = FixExaDEMShapes::of(lmp, false);
  for (int i = 0, n = 0; i < atom->nlocal; i++, n += nvalues) {
    if (!(mask[i] & groupbit))
      buf[n] = 0.0;
    else if (index < 4)
      buf[n] = quat[i][index];
    else if (index == 5)
      buf[n] = scale[i];
    else
      buf[n] = shapes ? shapes->shape_index(atom->type[i]) + 1 : 0;
  }
}
