/* -*- c++ -*- ----------------------------------------------------------
   PKG-EXADEM: fix exadem/wall/plane

   An infinite plane, fixed or translating at constant velocity, in contact
   with spheres through the package's contact law (fix_exadem_wall.h).
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(exadem/wall/plane,FixExaDEMWallPlane);
// clang-format on
#else

#ifndef LMP_FIX_EXADEM_WALL_PLANE_H
#define LMP_FIX_EXADEM_WALL_PLANE_H

#include "fix_exadem_wall.h"

namespace LAMMPS_NS {

class FixExaDEMWallPlane : public FixExaDEMWall {
 public:
  FixExaDEMWallPlane(class LAMMPS *, int, char **);
  void write_restart(FILE *) override;
  void restart(char *) override;

 protected:
  double overlap(const ExaDEM::Vec3 &, double, bigint, ExaDEM::Vec3 &) const override;
  ExaDEM::Vec3 surface_velocity(const ExaDEM::Vec3 &, bigint) const override;
  ExaDEM::Vec3 reference_point(bigint) const override;

 private:
  ExaDEM::Vec3 origin, normal, wall_velocity;    // the plane passes origin at time_origin
  bigint time_origin;
};

}    // namespace LAMMPS_NS

#endif
#endif
