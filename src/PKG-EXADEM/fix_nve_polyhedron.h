/* -*- c++ -*- ----------------------------------------------------------
   PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
   Copyright (2026) the PKG-EXADEM developers.

   This software is distributed under the GNU General Public License,
   version 2, the licence of LAMMPS. See the LICENSE file in the top-level
   PKG-EXADEM directory.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   PKG-EXADEM: fix nve/polyhedron

   Velocity Verlet for rigid bodies of atom_style polyhedron: translation as
   fix nve, rotation by the NO_SQUISH splitting (Miller et al., J. Chem. Phys.
   116, 8649, 2002) of the free rotor in the body (principal) frame, with unit
   quaternions and the angular momentum kicked by the torque. Second order,
   symplectic, time reversible. The angular velocity follows the momentum.
   A spherical top (three equal principal moments: cubes, octahedra, spheres)
   turns about its fixed angular velocity, which is exact in one rotation; a
   body without angular momentum keeps its orientation.
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(nve/polyhedron,FixNVEPolyhedron);
// clang-format on
#else

#ifndef LMP_FIX_NVE_POLYHEDRON_H
#define LMP_FIX_NVE_POLYHEDRON_H

#include "fix.h"

#include <vector>

namespace LAMMPS_NS {

class FixNVEPolyhedron : public Fix {
 public:
  FixNVEPolyhedron(class LAMMPS *, int, char **);
  int setmask() override;
  void init() override;
  void initial_integrate(int) override;
  void final_integrate() override;
  void reset_dt() override;

 protected:
  double dtv, dtf;
  class PolyhedronAtoms *avec;
  class FixExaDEMShapes *shapes;
  // per type: the shape's principal moments per mass, and whether they are equal
  std::vector<double> moments_per_mass;
  std::vector<char> spherical_top;
  void principal_moments(int i, double *moments) const;
  void update_omega();
  // one atom's share of the steps (each writes atom i's data only)
  void initial_step(int i);
  void final_step(int i);
  void omega_of(int i);
};

}    // namespace LAMMPS_NS

#endif
#endif
