/* -*- c++ -*- ----------------------------------------------------------
   PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
   Copyright (2026) the PKG-EXADEM developers.

   This software is distributed under the GNU General Public License,
   version 2, the licence of LAMMPS. See the LICENSE file in the top-level
   PKG-EXADEM directory.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   PKG-EXADEM: fix exadem/wall/cylinder/kk (/kk/device, /kk/host)

   fix exadem/wall/cylinder with its contact loop on Kokkos
   (fix_exadem_wall_kokkos.h): the same arguments, physics and restart data.
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(exadem/wall/cylinder/kk,FixExaDEMWallCylinderKokkos<LMPDeviceType>);
FixStyle(exadem/wall/cylinder/kk/device,FixExaDEMWallCylinderKokkos<LMPDeviceType>);
FixStyle(exadem/wall/cylinder/kk/host,FixExaDEMWallCylinderKokkos<LMPHostType>);
// clang-format on
#else

#ifndef LMP_FIX_EXADEM_WALL_CYLINDER_KOKKOS_H
#define LMP_FIX_EXADEM_WALL_CYLINDER_KOKKOS_H

#include "fix_exadem_wall_cylinder.h"
#include "fix_exadem_wall_kokkos.h"

namespace LAMMPS_NS {

template <class DeviceType>
class FixExaDEMWallCylinderKokkos : public FixExaDEMWallSurfaceKokkos<DeviceType, FixExaDEMWallCylinder> {
 public:
  using FixExaDEMWallSurfaceKokkos<DeviceType, FixExaDEMWallCylinder>::FixExaDEMWallSurfaceKokkos;
};

}    // namespace LAMMPS_NS

#endif
#endif
