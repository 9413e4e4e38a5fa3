/* -*- c++ -*- ----------------------------------------------------------
   PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
   Copyright (2026) the PKG-EXADEM developers.

   This software is distributed under the GNU General Public License,
   version 2, the licence of LAMMPS. See the LICENSE file in the top-level
   PKG-EXADEM directory.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   PKG-EXADEM: compute exadem/contacts

   Local data, one row per interacting pair of pair_style exadem/sphere (in
   contact, or apart within the cohesion distance) whose atoms are both in the
   group: the contact network and its forces as the last step evaluated them.
------------------------------------------------------------------------- */

#ifdef COMPUTE_CLASS
// clang-format off
ComputeStyle(exadem/contacts,ComputeExaDEMContacts);
// clang-format on
#else

#ifndef LMP_COMPUTE_EXADEM_CONTACTS_H
#define LMP_COMPUTE_EXADEM_CONTACTS_H

#include "compute.h"

namespace LAMMPS_NS {

class ComputeExaDEMContacts : public Compute {
 public:
  ComputeExaDEMContacts(class LAMMPS *, int, char **);
  ~ComputeExaDEMContacts() override;
  void init() override;
  void compute_local() override;
  double memory_usage() override;

 private:
  class PairExaDEMSphere *pair;
  int nmax;
};

}    // namespace LAMMPS_NS

#endif
#endif
