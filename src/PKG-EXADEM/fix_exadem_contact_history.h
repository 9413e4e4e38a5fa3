/* -*- c++ -*- ----------------------------------------------------------
   PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
   Copyright (2026) the PKG-EXADEM developers.

   This software is distributed under the GNU General Public License,
   version 2, the licence of LAMMPS. See the LICENSE file in the top-level
   PKG-EXADEM directory.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   PKG-EXADEM: fix EXADEM/HISTORY (internal, created by the exadem pair styles)

   LAMMPS's neighbor history (fix NEIGH_HISTORY) with the values stored per
   contact instead of per neighbor pair: firstflag[i][jj] is 0 for a pair
   without history, else 1 + the first of its slots in a pool of dnum values
   per slot; a pair's slots are chained (next_slot), one per contact (a sphere
   pair has one, a polyhedron pair one per feature contact). Most neighbor
   pairs do not touch (six in seven in a dense flow), so the pool is much
   smaller than values for every pair, and a step reads only the contacts'.
   The pool is rebuilt, in neighbor-list order, at each neighbor list build;
   a contact that begins takes a free slot (open_slot), one that ends gives it
   back.

   The per-atom partner lists (migration, restart files) are LAMMPS's, with
   one entry per slot (a partner may appear more than once); so is their
   layout in restart files, that of LAMMPS 29 Sep 2021 in every build (the
   partners' IDs as numbers: later LAMMPS stores their bits), so that builds
   against either release read each other's files. One correction: the write_restart command
   moves atoms between ranks and rebuilds the ghosts before the history is
   written, so the history must not be copied again from the (now stale)
   neighbor lists then; the copy taken at the end of the run is current.

   Memory: the lists exist from the copy out of the pool to the copy back
   (pre_exchange to post_neighbor), in arrays of their exact size. On one
   rank, where no atom leaves for another, a contact is listed once, at the
   atom i of its pair (the other atom finds it through the atom map), by its
   slot in the pool, which stays: a contact costs 8 more bytes at a neighbor
   list build. On several ranks the lists hold the values, at both atoms, and
   during a run the pool is given back in between, so the peak holds the pool
   or the lists, not both. A restart file has the values at both atoms.
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(EXADEM/HISTORY,FixExaDEMContactHistory);
// clang-format on
#else

#ifndef LMP_FIX_EXADEM_CONTACT_HISTORY_H
#define LMP_FIX_EXADEM_CONTACT_HISTORY_H

#include "exadem_slot_pool.h"
#include "fix_neigh_history.h"

#include <vector>

namespace LAMMPS_NS {

class FixExaDEMContactHistory : public FixNeighHistory {
 public:
  FixExaDEMContactHistory(class LAMMPS *, int, char **);
  void pre_exchange() override;
  void post_neighbor() override;
  void post_run() override;
  int pack_exchange(int, double *) override;
  void write_restart(FILE *) override;
  int pack_restart(int, double *) override;
  void unpack_restart(int, int) override;
  double memory_usage() override;

  // The history of neighbor jj of atom i, nullptr if the pair has none (for
  // code off the force loop: the /kk fix keeps it elsewhere).
  virtual const double *contact_values(int i, int jj) const;

  // The pool: slot s holds dnum values at slot_values(s), and the next slot of
  // its pair (-1: the last). open_slot() returns a zeroed, unchained slot and
  // may move the pool (take slot_values again after it).
  double *slot_values(int slot) { return pool.values(slot); }
  int &next_slot(int slot) { return pool.link(slot); }
  int open_slot() { return pool.open_unlinked(); }
  void close_slot(int slot) { pool.free_unlinked(slot); }

  // The flags of all listed pairs are one array in list order, pair_flags
  // (firstflag[i] points into it), so that a loop over the pairs of the list
  // laid out flat (ExaDEM::FlatPairLayout) reads pair q's flag at pair_flags[q].
  // flat_pairs, set by the pair style, asks the /kk fix for the flat arrays of
  // its host loop.
  bool flat_pairs = false;
  std::vector<int> pair_flags;

 protected:
  ExaDEM::SlotPool pool;    // (chains linked here: the keys are among the values)

  // The storage of the partner lists copied out of the pool (partner[i] and
  // valuepartner[i] point into it; atoms arriving from other ranks take LAMMPS's
  // pages), and whether each contact is listed at one atom only (then by its slot,
  // entry_slot(i, m), not its values).
  std::vector<tagint> partner_ids;
  std::vector<int> partner_slots;
  std::vector<double> partner_values;
  bool listed_once = false;
  int &entry_slot(int i, int m) { return partner_slots[(partner[i] - partner_ids.data()) + m]; }
  void store_partners(bool once);    // the pool into the lists
  void list_at_both();               // lists made once: each contact at both atoms
  void release_partners();
  bool one_rank_mapped() const;
  void mirror(const double *values, double *mirrored, int i, int j);
  void note_longest_list(int n);
  // the lists for a restart file written during a run (the pool stays in use)
  virtual void store_for_restart() { store_partners(false); }

  // The largest exchange data of an atom, for maxpartner partners: never shrinking,
  // with room to spare. LAMMPS's Kokkos communication (comm_kokkos.cpp of this
  // version) enlarges its send buffer by half whenever a fix's size rises, however
  // little, so a size that follows the partner count up and down grows it without bound.
  void update_exchange_size();
};

}    // namespace LAMMPS_NS

#endif
#endif
