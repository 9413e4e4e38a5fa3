/* -*- c++ -*- ----------------------------------------------------------
   PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
   Copyright (2026) the PKG-EXADEM developers.

   This software is distributed under the GNU General Public License,
   version 2, the licence of LAMMPS. See the LICENSE file in the top-level
   PKG-EXADEM directory.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   PKG-EXADEM: compute exadem/feature/counts

   Global vector of 4: the feature contacts pair exadem/polyhedron evaluated at
   the last step, by kind: vertex-vertex, vertex-edge, vertex-face, edge-edge
   (summed over the ranks, each contact once).
------------------------------------------------------------------------- */

#ifdef COMPUTE_CLASS
// clang-format off
ComputeStyle(exadem/feature/counts,ComputeExaDEMFeatureCounts);
// clang-format on
#else

#ifndef LMP_COMPUTE_EXADEM_FEATURE_COUNTS_H
#define LMP_COMPUTE_EXADEM_FEATURE_COUNTS_H

#include "compute.h"

namespace LAMMPS_NS {

class ComputeExaDEMFeatureCounts : public Compute {
 public:
  ComputeExaDEMFeatureCounts(class LAMMPS *, int, char **);
  ~ComputeExaDEMFeatureCounts() override;
  void init() override;
  void compute_vector() override;

 private:
  class PairExaDEMPolyhedron *pair;
};

}    // namespace LAMMPS_NS

#endif
#endif
