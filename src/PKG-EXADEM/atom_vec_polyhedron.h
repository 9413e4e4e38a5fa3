/* -*- c++ -*- ----------------------------------------------------------
   PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
   Copyright (2026) the PKG-EXADEM developers.

   This software is distributed under the GNU General Public License,
   version 2, the licence of LAMMPS. See the LICENSE file in the top-level
   PKG-EXADEM directory.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   PKG-EXADEM: atom_style polyhedron

   Rigid sphero-polyhedra (and spheres, one-vertex shapes): per atom the mass,
   the orientation quaternion (body to space, w x y z), angular momentum,
   angular velocity and torque, and the radius of the bounding sphere, which
   the neighbor lists use. The shape follows from the atom type (exadem/shape);
   the inertia from the shape and the mass. Each atom has a scale: its body is
   the type's shape with every length multiplied by it.

   Data file: Atoms  id type mass x y z qw qx qy qz scale
              Velocities  id vx vy vz lx ly lz (angular momentum)
------------------------------------------------------------------------- */

#ifdef ATOM_CLASS
// clang-format off
AtomStyle(polyhedron,AtomVecPolyhedron);
// clang-format on
#else

#ifndef LMP_ATOM_VEC_POLYHEDRON_H
#define LMP_ATOM_VEC_POLYHEDRON_H

#include "atom.h"
#include "atom_vec.h"

#include "exadem_lammps_compat.h"

namespace LAMMPS_NS {

// What atom_style polyhedron adds to LAMMPS's atoms, and its rules for them:
// shared by the plain style and polyhedron/kk, which derive from different AtomVec
// classes. The styles that read orientations find it with polyhedron_atoms().
class PolyhedronAtoms {
 public:
  double **quat = nullptr;    // per atom: orientation, body to space (w x y z)
  double *scale = nullptr;    // per atom: lengths of the type's shape times this

 protected:
  ~PolyhedronAtoms() = default;    // (owned and deleted as the atom style it is part of)
  // the AtomVec field lists (ghosts carry the orientation every step: contacts
  // depend on it)
  template <class Fields>
  static void set_fields(Fields &grow, Fields &copy, Fields &comm, Fields &comm_vel,
                         Fields &reverse, Fields &border, Fields &border_vel, Fields &exchange,
                         Fields &restart, Fields &create, Fields &data_atom, Fields &data_vel)
  {
    using ExaDEM::set_fields;
    set_fields(grow, "radius rmass omega angmom torque quat scale");
    set_fields(copy, "radius rmass omega angmom quat scale");
    set_fields(comm, "quat");
    set_fields(comm_vel, "quat omega angmom");
    set_fields(reverse, "torque");
    set_fields(border, "radius rmass quat scale");
    set_fields(border_vel, "radius rmass quat scale omega angmom");
    set_fields(exchange, "radius rmass omega angmom quat scale");
    set_fields(restart, "radius rmass omega angmom quat scale");
    set_fields(create, "radius rmass omega angmom quat scale");
    set_fields(data_atom, "id type rmass x quat scale");
    set_fields(data_vel, "id v angmom");
  }
  void declare_arrays(class Atom *atom);
  void check_shapes(class LAMMPS *lmp);    // (init) and the bounding radii
  void new_atom(class LAMMPS *lmp, int i);
  void check_data_atom(class LAMMPS *lmp, int i);
  static int property_index(ExaDEM::PropertyName name);
  void pack_property(class LAMMPS *lmp, int index, double *buf, int nvalues, int groupbit);
};

// The polyhedron data of the atoms (atom_style polyhedron, polyhedron/kk or either
// in a hybrid style), or null. (Inline: the walls and the sphere pair style ask it in
// a build without the polyhedron code too.)
inline PolyhedronAtoms *polyhedron_atoms(Atom *atom)
{
  for (const char *style : {"polyhedron", "polyhedron/kk"})
    if (AtomVec *avec = atom->style_match(style)) return dynamic_cast<PolyhedronAtoms *>(avec);
  return nullptr;
}

class AtomVecPolyhedron : public AtomVec, public PolyhedronAtoms {
 public:
  AtomVecPolyhedron(class LAMMPS *);
  void process_args(int, char **) override;
  void init() override;

  void create_atom_post(int i) override { new_atom(lmp, i); }
  void data_atom_post(int i) override { check_data_atom(lmp, i); }
  int property_atom(ExaDEM::PropertyName name) override { return property_index(name); }
  void pack_property_atom(int index, double *buf, int nvalues, int groupbit) override
  {
    pack_property(lmp, index, buf, nvalues, groupbit);
  }
};

}    // namespace LAMMPS_NS

#endif
#endif
