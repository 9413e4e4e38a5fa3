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

AtomVecPolyhedron::AtomVecPolyhedron(LAMMPS *lmp) : AtomVec(lmp), quat(nullptr), scale(nullptr)
{
  mass_type = PER_ATOM;
  molecular = Atom::ATOMIC;
  atom->radius_flag = atom->rmass_flag = atom->omega_flag = atom->angmom_flag = 1;
  atom->torque_flag = 1;

  // The orientation and the scale are not LAMMPS's own per-atom arrays (in this
  // version): register them, reusing the entries a previous polyhedron style left.
  ExaDEM::register_peratom(atom, "quat", &quat, 4);
  ExaDEM::register_peratom(atom, "scale", &scale, 0);

  // ghosts carry the orientation every step (contacts depend on it)
  using ExaDEM::set_fields;
  set_fields(fields_grow, "radius rmass omega angmom torque quat scale");
  set_fields(fields_copy, "radius rmass omega angmom quat scale");
  set_fields(fields_comm, "quat");
  set_fields(fields_comm_vel, "quat omega angmom");
  set_fields(fields_reverse, "torque");
  set_fields(fields_border, "radius rmass quat scale");
  set_fields(fields_border_vel, "radius rmass quat scale omega angmom");
  set_fields(fields_exchange, "radius rmass omega angmom quat scale");
  set_fields(fields_restart, "radius rmass omega angmom quat scale");
  set_fields(fields_create, "radius rmass omega angmom quat scale");
  set_fields(fields_data_atom, "id type rmass x quat scale");
  set_fields(fields_data_vel, "id v angmom");
}

void AtomVecPolyhedron::process_args(int narg, char **arg)
{
  if (narg > 0) error->all(FLERR, "atom_style polyhedron takes no arguments, got '{}'", arg[0]);
  setup_fields();
}

/* ----------------------------------------------------------------------
   every atom's type must have a shape; the bounding radius follows it (after
   read_data or read_restart, and when a type's shape was changed)
------------------------------------------------------------------------- */

void AtomVecPolyhedron::init()
{
  AtomVec::init();
  FixExaDEMShapes *shapes = FixExaDEMShapes::of(lmp, true);
  int missing = 0;
  for (int i = 0; i < atom->nlocal; i++) {
    const ExaDEM::Shape *s = shapes->shape_of_type(atom->type[i]);
    if (!s)
      missing = atom->type[i];
    else
      radius[i] = scale[i] * s->bounding_radius;
  }
  int any = 0;
  MPI_Allreduce(&missing, &any, 1, MPI_INT, MPI_MAX, world);
  if (any)
    error->all(FLERR, "atom_style polyhedron: atom type {} has no shape; give it one with "
               "exadem/shape", any);
}

void AtomVecPolyhedron::grow_pointers()
{
  radius = atom->radius;
  rmass = atom->rmass;
  omega = atom->omega;
  angmom = atom->angmom;
}

/* ----------------------------------------------------------------------
   a new atom: unit orientation, at rest, mass and radius from its type's shape
   when it has one
------------------------------------------------------------------------- */

void AtomVecPolyhedron::create_atom_post(int ilocal)
{
  quat[ilocal][0] = 1.0;
  quat[ilocal][1] = quat[ilocal][2] = quat[ilocal][3] = 0.0;
  radius[ilocal] = 0.5;
  rmass[ilocal] = 1.0;
  scale[ilocal] = 1.0;
  FixExaDEMShapes *shapes = FixExaDEMShapes::of(lmp, false);
  if (shapes) shapes->set_atom(ilocal, shapes->density_of_type(atom->type[ilocal]));
}

// a data file's orientation, normalized; its mass and scale must be positive
void AtomVecPolyhedron::data_atom_post(int ilocal)
{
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
  radius[ilocal] = 0.5;    // set from the shape at init
  omega[ilocal][0] = omega[ilocal][1] = omega[ilocal][2] = 0.0;
}

/* ----------------------------------------------------------------------
   compute property/atom: qw qi qj qk (orientation), shape (index in the
   order shapes were defined, from 1), scale
------------------------------------------------------------------------- */

int AtomVecPolyhedron::property_atom(ExaDEM::PropertyName name)
{
  static const char *names[] = {"qw", "qi", "qj", "qk", "shape", "scale"};
  for (int k = 0; k < 6; k++)
    if (std::string(name) == names[k]) return k;
  return -1;
}

void AtomVecPolyhedron::pack_property_atom(int index, double *buf, int nvalues, int groupbit)
{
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
