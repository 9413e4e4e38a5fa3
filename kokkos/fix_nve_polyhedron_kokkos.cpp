/* ----------------------------------------------------------------------
   PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
   Copyright (2026) the PKG-EXADEM developers.

   This software is distributed under the GNU General Public License,
   version 2, the licence of LAMMPS. See the LICENSE file in the top-level
   PKG-EXADEM directory.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   PKG-EXADEM: fix nve/polyhedron/kk
------------------------------------------------------------------------- */

#include "fix_nve_polyhedron_kokkos.h"

#include "exadem_kokkos.h"

#include "atom.h"
#include "kokkos_type.h"

using namespace LAMMPS_NS;

FixNVEPolyhedronKokkos::FixNVEPolyhedronKokkos(LAMMPS *lmp, int narg, char **arg) :
    FixNVEPolyhedron(require_kokkos(lmp, "fix nve/polyhedron/kk"), narg, arg)
{
}

void FixNVEPolyhedronKokkos::initial_integrate(int)
{
  const int *mask = atom->mask;
  Kokkos::parallel_for(Kokkos::RangePolicy<LMPHostType>(0, atom->nlocal), [&](const int i) {
    if (mask[i] & groupbit) initial_step(i);
  });
}

void FixNVEPolyhedronKokkos::final_integrate()
{
  const int *mask = atom->mask;
  Kokkos::parallel_for(Kokkos::RangePolicy<LMPHostType>(0, atom->nlocal), [&](const int i) {
    if (mask[i] & groupbit) final_step(i);
  });
}
