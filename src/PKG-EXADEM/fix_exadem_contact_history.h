/* -*- c++ -*- ----------------------------------------------------------
   PKG-EXADEM: fix EXADEM/HISTORY (internal, created by the exadem pair styles)

   LAMMPS's neighbor history (fix NEIGH_HISTORY) with one correction: the
   write_restart command moves atoms between ranks and rebuilds the ghosts
   before the history is written, so the history must not be copied again from
   the (now stale) neighbor lists then; the copy taken at the end of the run is
   current. Restart files written during a run ('restart N') still copy it.
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(EXADEM/HISTORY,FixExaDEMContactHistory);
// clang-format on
#else

#ifndef LMP_FIX_EXADEM_CONTACT_HISTORY_H
#define LMP_FIX_EXADEM_CONTACT_HISTORY_H

#include "fix_neigh_history.h"

namespace LAMMPS_NS {

class FixExaDEMContactHistory : public FixNeighHistory {
 public:
  FixExaDEMContactHistory(class LAMMPS *, int, char **);
  void write_restart(FILE *) override;
};

}    // namespace LAMMPS_NS

#endif
#endif
