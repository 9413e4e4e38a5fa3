/* -*- c++ -*- ----------------------------------------------------------
   PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
   Copyright (2026) the PKG-EXADEM developers.

   This software is distributed under the GNU General Public License,
   version 2, the licence of LAMMPS. See the LICENSE file in the top-level
   PKG-EXADEM directory.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   PKG-EXADEM: pair_style exadem/sphere

   Spheres (atom_style sphere) interacting through the ExaDEM contact law
   (exadem_contact_law.h): Hooke normal spring with viscous damping, tangential
   spring with Coulomb cap, optional linear cohesion and rolling resistance.
   Coefficients per type pair. Contact history is kept by fix neigh/history,
   so it follows neighbor rebuilds, migration between ranks and restart files.
------------------------------------------------------------------------- */

#ifdef PAIR_CLASS
// clang-format off
PairStyle(exadem/sphere,PairExaDEMSphere);
// clang-format on
#else

#ifndef LMP_PAIR_EXADEM_SPHERE_H
#define LMP_PAIR_EXADEM_SPHERE_H

#include "exadem_flat_pairs.h"
#include "exadem_lammps_compat.h"
#include "exadem_sphere_pipeline.h"
#include "pair_exadem.h"

#include <vector>

namespace LAMMPS_NS {

class PairExaDEMSphere : public PairExaDEM {
 public:
  PairExaDEMSphere(class LAMMPS *);
  ~PairExaDEMSphere() override;
  void compute(int, int) override;
  void settings(int, char **) override;
  double single(int, int, int, int, double, double, double, double &) override;
  void transfer_history(double *, double * EXADEM_TRANSFER_HISTORY_TYPES) override;

  // The interacting pairs with both atoms in the group, each once over all ranks,
  // as the last step evaluated them; rows of CONTACT_COLUMNS values (see the
  // page of compute exadem/contacts, doc/src/compute_exadem_contacts.rst) go to
  // rows when given. Returns the count.
  static constexpr int CONTACT_COLUMNS = 13;
  virtual int contacts(int groupbit, double **rows) const;

 protected:
  // contacts() over a neighbor list given by its arrays (the plain list's, or a host
  // copy of a Kokkos list) and the history fix's host rows
  int contacts_from(int inum, const int *ilist, const int *numneigh, int *const *firstneigh,
                    int groupbit, double **rows) const;

  ExaDEM::FlatPairLayout layout;    // the listed pairs, flat
  bigint layout_build = -1;         // the neighbor list build it was made at
  std::vector<ExaDEM::SphereCandidate> candidates;    // neighbor pairs that may be in contact

  template <bool OTHER_LAWS> void eval_with();
  // At each neighbor build of a scene with Hertz-Mindlin pairs: warns (once per run) when
  // the deepest overlap makes a contact stiffer than the timestep's stability allows.
  void check_hertz_overlaps();
  // This rank's Hertz-Mindlin contact nearest its stability limit: returns dt over the
  // limit at its overlap (0 without one), found its overlap and its atoms' IDs.
  virtual double deepest_hertz_contact(double found[3]);
  template <bool COHESION, bool ROLLING, bool OTHER_LAWS> void eval();
  void check_atom_style() override;
  int history_size() const override;
  bool loops_over_flat_pairs() const override { return true; }
};

}    // namespace LAMMPS_NS

#endif
#endif
