/* -*- c++ -*- ----------------------------------------------------------
   PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
   Copyright (2026) the PKG-EXADEM developers.

   This software is distributed under the GNU General Public License,
   version 2, the licence of LAMMPS. See the LICENSE file in the top-level
   PKG-EXADEM directory.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   PKG-EXADEM: command exadem/shape (shapes of atom types)

   exadem/shape TYPES (file FILE [name NAME] | sphere | tetrahedron A | cube A |
                 octahedron A | dodecahedron A | icosahedron A | box LX LY LZ)
                [radius R] [scale S] [rename NEW] [recompute] [density RHO]
------------------------------------------------------------------------- */

#ifdef COMMAND_CLASS
// clang-format off
CommandStyle(exadem/shape,ExaDEMShapeCommand);
// clang-format on
#else

#ifndef LMP_EXADEM_SHAPE_COMMAND_H
#define LMP_EXADEM_SHAPE_COMMAND_H

#include "command.h"

namespace LAMMPS_NS {

class ExaDEMShapeCommand : public Command {
 public:
  ExaDEMShapeCommand(class LAMMPS *lmp) : Command(lmp) {}
  void command(int, char **) override;
};

}    // namespace LAMMPS_NS

#endif
#endif
