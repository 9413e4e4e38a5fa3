/* -*- c++ -*- ----------------------------------------------------------
   PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
   Copyright (2026) the PKG-EXADEM developers.

   This software is distributed under the GNU General Public License,
   version 2, the licence of LAMMPS. See the LICENSE file in the top-level
   PKG-EXADEM directory.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   PKG-EXADEM: command exadem/orient (orientations of atom_style polyhedron)

   exadem/orient GROUP (random SEED | quat W X Y Z)
------------------------------------------------------------------------- */

#ifdef COMMAND_CLASS
// clang-format off
CommandStyle(exadem/orient,ExaDEMOrientCommand);
// clang-format on
#else

#ifndef LMP_EXADEM_ORIENT_COMMAND_H
#define LMP_EXADEM_ORIENT_COMMAND_H

#include "command.h"

#include <cmath>

namespace ExaDEM {

// The rotation (quaternion w x y z) of three uniform numbers in [0, 1): uniform on the
// rotations (Shoemake 1992)
inline void uniform_rotation(double u1, double u2, double u3, double *q)
{
  const double a = std::sqrt(1.0 - u1), b = std::sqrt(u1);
  q[0] = b * std::cos(2.0 * M_PI * u3);
  q[1] = a * std::sin(2.0 * M_PI * u2);
  q[2] = a * std::cos(2.0 * M_PI * u2);
  q[3] = b * std::sin(2.0 * M_PI * u3);
}

}    // namespace ExaDEM

namespace LAMMPS_NS {

class ExaDEMOrientCommand : public Command {
 public:
  ExaDEMOrientCommand(class LAMMPS *lmp) : Command(lmp) {}
  void command(int, char **) override;
};

}    // namespace LAMMPS_NS

#endif
#endif
