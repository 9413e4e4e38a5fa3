/* -*- c++ -*- ----------------------------------------------------------
   PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
   Copyright (2026) the PKG-EXADEM developers.

   This software is distributed under the GNU General Public License,
   version 2, the licence of LAMMPS. See the LICENSE file in the top-level
   PKG-EXADEM directory.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   PKG-EXADEM: fix nve/polyhedron/kk (/kk/host)

   fix nve/polyhedron with its atoms shared among the host's Kokkos threads
   (-k on t N): each atom's step is the plain fix's, so trajectories are the
   plain fix's exactly. It runs on the host, where the orientations are
   (atom_style polyhedron/kk).
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(nve/polyhedron/kk,FixNVEPolyhedronKokkos);
FixStyle(nve/polyhedron/kk/host,FixNVEPolyhedronKokkos);
// clang-format on
#else

#ifndef LMP_FIX_NVE_POLYHEDRON_KOKKOS_H
#define LMP_FIX_NVE_POLYHEDRON_KOKKOS_H

#include "fix_nve_polyhedron.h"

namespace LAMMPS_NS {

class FixNVEPolyhedronKokkos : public FixNVEPolyhedron {
 public:
  FixNVEPolyhedronKokkos(class LAMMPS *, int, char **);
  void initial_integrate(int) override;
  void final_integrate() override;
};

}    // namespace LAMMPS_NS

#endif
#endif
