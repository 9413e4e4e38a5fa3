/* -*- c++ -*- ----------------------------------------------------------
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
   layout in restart files. One correction: the write_restart command
   moves atoms between ranks and rebuilds the ghosts before the history is
   written, so the history must not be copied again from the (now stale)
   neighbor lists then; the copy taken at the end of the run is current.
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(EXADEM/HISTORY,FixExaDEMContactHistory);
// clang-format on
#else

#ifndef LMP_FIX_EXADEM_CONTACT_HISTORY_H
#define LMP_FIX_EXADEM_CONTACT_HISTORY_H

#include "fix_neigh_history.h"

#include <vector>

namespace LAMMPS_NS {

class FixExaDEMContactHistory : public FixNeighHistory {
 public:
  FixExaDEMContactHistory(class LAMMPS *, int, char **);
  void pre_exchange() override;
  void post_neighbor() override;
  void write_restart(FILE *) override;
  void unpack_restart(int, int) override;
  double memory_usage() override;

  // The history of neighbor jj of atom i, nullptr if the pair has none (for
  // code off the force loop: the /kk fix keeps it elsewhere).
  virtual const double *contact_values(int i, int jj) const;

  // The pool: slot s holds dnum values at slot_values(s), and the next slot of
  // its pair (-1: the last). open_slot() returns a zeroed, unchained slot and
  // may move the pool (take slot_values again after it).
  double *slot_values(int slot) { return pool.data() + (size_t) slot * dnum; }
  int &next_slot(int slot) { return chain[slot]; }
  int open_slot();
  void close_slot(int slot) { free_slots.push_back(slot); }

  // The flags of all listed pairs are one array in list order, pair_flags
  // (firstflag[i] points into it). With flat_pairs set by the pair style, the
  // pairs are also laid out for one loop over pairs, without a per-atom loop:
  // runs of consecutive pairs whose neighbors are consecutive in the list's pages
  // (PairRun: pairs first..end-1, their atoms j at jlist[0..], bits stripped; the
  // first pair's atom i is ilist[ii]), and per pair the step in ilist from the
  // previous pair's atom i (pair_step: 0 within an atom's neighbors).
  struct PairRun {
    int first, end, ii;
    const int *jlist;
  };
  bool flat_pairs = false;
  std::vector<int> pair_flags;
  std::vector<PairRun> pair_runs;
  std::vector<unsigned char> pair_step;

 protected:
  std::vector<double> pool;
  std::vector<int> chain;
  std::vector<int> free_slots;

  // The largest exchange data of an atom, for maxpartner partners: never shrinking,
  // with room to spare. LAMMPS's Kokkos communication (comm_kokkos.cpp of this
  // version) enlarges its send buffer by half whenever a fix's size rises, however
  // little, so a size that follows the partner count up and down grows it without bound.
  void update_exchange_size();
};

}    // namespace LAMMPS_NS

#endif
#endif
