/* -*- c++ -*- ----------------------------------------------------------
   PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
   Copyright (2026) the PKG-EXADEM developers.

   This software is distributed under the GNU General Public License,
   version 2, the licence of LAMMPS. See the LICENSE file in the top-level
   PKG-EXADEM directory.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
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

#include "exadem_wall_surfaces.h"
#include "fix_exadem_wall.h"

namespace LAMMPS_NS {

class FixExaDEMWallPlane : public FixExaDEMWall {
 public:
  FixExaDEMWallPlane(class LAMMPS *, int, char **);
  void init() override;
  void write_restart(FILE *) override;
  void restart(char *) override;

 protected:
  // the plane as it stands now (after move_to)
  ExaDEM::PlaneSurface surface() const;
  ExaDEM::Vec3 reference_point() const override { return point; }
  void move_to(bigint) override;
  ExaDEM::Vec3 surface_offset() const override { return point; }
  void evaluate_contacts(bool update_history) override { contact_loop(surface(), update_history); }
  tagint atom_behind() const override { return FixExaDEMWall::atom_behind(surface()); }
  bool overlaps(const std::vector<ExaDEM::Vec3> &balls, double r) const override
  {
    return balls_overlap(surface(), balls, r);
  }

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
