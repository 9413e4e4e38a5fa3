/* -*- c++ -*- ----------------------------------------------------------
   PKG-EXADEM: fix exadem/wall/plane

   An infinite plane, fixed or translating (constant velocity or equal-style
   variables), in contact with spheres through the package's contact law
   (fix_exadem_wall.h).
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
  void init() override;
  void write_restart(FILE *) override;
  void restart(char *) override;

 protected:
  double overlap(const ExaDEM::Vec3 &, double, bigint, int, ExaDEM::Vec3 &) const override;
  ExaDEM::Vec3 surface_velocity(const ExaDEM::Vec3 &, bigint) const override;
  ExaDEM::Vec3 reference_point(bigint) const override;
  void move_to(bigint) override;

 private:
  ExaDEM::Vec3 point, normal;    // the plane passes point at timestep point_step
  bigint point_step;
  ExaDEM::Vec3 velocity;         // of the plane during the drift that ends at point_step
  ExaDEM::Vec3 next_velocity;    // the velocity given at point_step
  bool started;
  std::string velocity_var[3];   // equal-style variable names, empty for constants
  int velocity_ivar[3];

  ExaDEM::Vec3 velocity_now();
};

}    // namespace LAMMPS_NS

#endif
#endif
