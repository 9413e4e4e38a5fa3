/* -*- c++ -*- ----------------------------------------------------------
   PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
   Copyright (2026) the PKG-EXADEM developers.

   This software is distributed under the GNU General Public License,
   version 2, the licence of LAMMPS. See the LICENSE file in the top-level
   PKG-EXADEM directory.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   PKG-EXADEM: fix exadem/wall/cylinder

   An infinite circular cylinder, possibly spinning about its axis (a rotating
   drum), in contact with spheres inside or outside it through the package's
   contact law (fix_exadem_wall.h). The surface velocity omega x r enters the
   tangential force.
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(exadem/wall/cylinder,FixExaDEMWallCylinder);
// clang-format on
#else

#ifndef LMP_FIX_EXADEM_WALL_CYLINDER_H
#define LMP_FIX_EXADEM_WALL_CYLINDER_H

#include "exadem_wall_surfaces.h"
#include "fix_exadem_wall.h"

#include <string>

namespace LAMMPS_NS {

class FixExaDEMWallCylinder : public FixExaDEMWall {
 public:
  FixExaDEMWallCylinder(class LAMMPS *, int, char **);
  void init() override;

 protected:
  int nsurfaces() const override { return has_caps ? 3 : 1; }
  ExaDEM::CylinderSurface surface() const;
  ExaDEM::Vec3 reference_point() const override { return center; }
  void move_to(bigint) override;
  void evaluate_contacts(bool update_history) override { contact_loop(surface(), update_history); }
  tagint atom_behind() const override { return FixExaDEMWall::atom_behind(surface()); }
  bool overlaps(const std::vector<ExaDEM::Vec3> &balls, double r) const override
  {
    return balls_overlap(surface(), balls, r);
  }

 private:
  ExaDEM::Vec3 axis, center;    // unit axis through center
  double radius, omega;         // spin about axis (right-handed)
  std::string omega_var;        // equal-style variable giving omega, empty for a constant
  int omega_ivar = -1;
  bool inside;                  // particles inside the cylinder (a drum)
  bool has_caps;                // flat end plates, rotating with the mantle (surfaces 1, 2)
  double cap_lo, cap_hi;        // their positions along the axis, from center
};

}    // namespace LAMMPS_NS

#endif
#endif
