/* -*- c++ -*- ----------------------------------------------------------
   PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
   Copyright (2026) the PKG-EXADEM developers.

   This software is distributed under the GNU General Public License,
   version 2, the licence of LAMMPS. See the LICENSE file in the top-level
   PKG-EXADEM directory.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   PKG-EXADEM: pair_style exadem/polyhedron/kk (/kk/host)

   pair_style exadem/polyhedron with its pairs evaluated by the host's Kokkos
   threads (-k on t N): the same settings, coefficients, feature tests, law,
   history and restart data; the listed atoms are shared among the threads
   (pair_exadem_polyhedron_pairs.h for each). Each thread sums its forces and
   torques apart, and keeps the history slots its contacts open or free for
   after the loop, when they are taken from the pool in the thread order; the
   candidate lists are shared (exadem_candidate_cache.h). Trajectories so equal
   the plain style's to round-off (the order of the sums differs). Both names
   run on the host: no part of it runs on a GPU yet.
------------------------------------------------------------------------- */

#ifdef PAIR_CLASS
// clang-format off
PairStyle(exadem/polyhedron/kk,PairExaDEMPolyhedronKokkos);
PairStyle(exadem/polyhedron/kk/host,PairExaDEMPolyhedronKokkos);
// clang-format on
#else

#ifndef LMP_PAIR_EXADEM_POLYHEDRON_KOKKOS_H
#define LMP_PAIR_EXADEM_POLYHEDRON_KOKKOS_H

#include "pair_exadem_polyhedron.h"

#include <mutex>
#include <vector>

namespace LAMMPS_NS {

class PairExaDEMPolyhedronKokkos : public PairExaDEMPolyhedron {
 public:
  PairExaDEMPolyhedronKokkos(class LAMMPS *);
  ~PairExaDEMPolyhedronKokkos() override;
  void init_style() override;
  double memory_usage() override;

  // What one thread keeps of a step for after the loop (public: the loop's
  // lambda reaches it).
  struct ThreadSink;

 protected:
  void evaluate_pairs() override;
  void account_motion() override;

 private:
  std::vector<ThreadSink> sinks;    // one per thread, kept from step to step
  std::mutex tallying;              // (ev_tally's sums, on the steps that ask for them)
  void settle_threads();
};

}    // namespace LAMMPS_NS

#endif
#endif
