/* -*- c++ -*- ----------------------------------------------------------
   PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
   Copyright (2026) the PKG-EXADEM developers.

   This software is distributed under the GNU General Public License,
   version 2, the licence of LAMMPS. See the LICENSE file in the top-level
   PKG-EXADEM directory.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   PKG-EXADEM: a half neighbor list's pairs laid out for one loop over pairs.

   Pair q is the q-th listed pair in list order (atom ilist[0]'s neighbors,
   then ilist[1]'s, ...), the order of the contact history fix's pair_flags.
   Runs of consecutive pairs whose neighbors are consecutive in the list's
   pages (Run: pairs first..end-1, their atoms j at jlist[0..]; the first
   pair's atom i is ilist[ii]), and per pair the step in ilist from the
   previous pair's atom i (step: 0 within an atom's neighbors, one byte; a
   new run starts where it would exceed 255). A loop over pairs then has no
   per-atom loop, whose short and varying trip count the branch predictor
   misses.
------------------------------------------------------------------------- */

#ifndef LMP_EXADEM_FLAT_PAIRS_H
#define LMP_EXADEM_FLAT_PAIRS_H

#include <climits>
#include <cstddef>
#include <vector>

namespace ExaDEM {

struct FlatPairLayout {
  struct Run {
    int first, end, ii;
    const int *jlist;
  };
  std::vector<Run> runs;
  std::vector<unsigned char> step;

  // From a neighbor list whose entries carry no bits (the history fix strips them).
  void build(int inum, const int *ilist, const int *numneigh, int *const *firstneigh)
  {
    size_t npairs = 0;
    for (int ii = 0; ii < inum; ii++) npairs += numneigh[ilist[ii]];
    // (room to spare, so that the arrays follow the pair count without doubling)
    if (step.capacity() < npairs) step.reserve(npairs + npairs / 8);
    step.assign(npairs, 0);
    runs.clear();
    int offset = 0;
    const int *run_next = nullptr;    // where the current run's next neighbors would be
    int ii_last = 0;                  // the atom of the run's last pair
    for (int ii = 0; ii < inum; ii++) {
      const int i = ilist[ii];
      const int *jlist = firstneigh[i];
      const int jnum = numneigh[i];
      if (jnum == 0) continue;
      if (jlist != run_next || ii - ii_last > UCHAR_MAX)
        runs.push_back({offset, offset, ii, jlist});
      else
        step[offset] = (unsigned char) (ii - ii_last);
      runs.back().end = offset + jnum;
      run_next = jlist + jnum;
      ii_last = ii;
      offset += jnum;
    }
  }

  size_t pairs() const { return step.size(); }

  double memory_usage() const
  {
    return (double) step.capacity() + (double) runs.capacity() * sizeof(Run);
  }
};

}    // namespace ExaDEM

#endif
