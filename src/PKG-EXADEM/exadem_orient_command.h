/* -*- c++ -*- ----------------------------------------------------------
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

namespace LAMMPS_NS {

class ExaDEMOrientCommand : public Command {
 public:
  ExaDEMOrientCommand(class LAMMPS *lmp) : Command(lmp) {}
  void command(int, char **) override;
};

}    // namespace LAMMPS_NS

#endif
#endif
