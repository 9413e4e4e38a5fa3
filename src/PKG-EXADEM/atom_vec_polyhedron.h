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

#include "atom_vec.h"

#include "exadem_lammps_compat.h"

namespace LAMMPS_NS {

class AtomVecPolyhedron : public AtomVec {
 public:
  AtomVecPolyhedron(class LAMMPS *);
  void process_args(int, char **) override;
  void init() override;

  void grow_pointers() override;
  void create_atom_post(int) override;
  void data_atom_post(int) override;
  int property_atom(ExaDEM::PropertyName) override;
  void pack_property_atom(int, double *, int, int) override;

  double **quat;    // per atom: orientation, body to space (w x y z)
  double *scale;    // per atom: lengths of the type's shape times this

 private:
  double *radius, *rmass;
  double **omega, **angmom;
};

}    // namespace LAMMPS_NS

#endif
#endif
