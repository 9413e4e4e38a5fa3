/* -*- c++ -*- ----------------------------------------------------------
   PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
   Copyright (2026) the PKG-EXADEM developers.

   This software is distributed under the GNU General Public License,
   version 2, the licence of LAMMPS. See the LICENSE file in the top-level
   PKG-EXADEM directory.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   PKG-EXADEM: what the Kokkos styles share
------------------------------------------------------------------------- */

#ifndef LMP_EXADEM_KOKKOS_H
#define LMP_EXADEM_KOKKOS_H

#include "error.h"
#include "lammps.h"

#include <string>

namespace LAMMPS_NS {

// For a /kk style's constructor, to call before the plain style's: an error if
// LAMMPS runs without Kokkos (the style would reach for Kokkos data that is not there).
inline LAMMPS *require_kokkos(LAMMPS *lmp, const std::string &what)
{
  if (!lmp->kokkos) lmp->error->all(FLERR, "{} needs the KOKKOS package enabled (command-line -k on)", what);
  return lmp;
}

}    // namespace LAMMPS_NS

#endif
