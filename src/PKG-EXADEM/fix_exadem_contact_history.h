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
  void pre_exchange() override;
  void write_restart(FILE *) override;

 protected:
  // The largest exchange data of an atom, for maxpartner partners: never shrinking,
  // with room to spare. LAMMPS's Kokkos communication (comm_kokkos.cpp of this
  // version) enlarges its send buffer by half whenever a fix's size rises, however
  // little, so a size that follows the partner count up and down grows it without bound.
  void update_exchange_size();
};

}    // namespace LAMMPS_NS

#endif
#endif
