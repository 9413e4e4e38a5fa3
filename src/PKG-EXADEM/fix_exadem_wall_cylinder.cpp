/* ----------------------------------------------------------------------
   PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
   Copyright (2026) the PKG-EXADEM developers.

   This software is distributed under the GNU General Public License,
   version 2, the licence of LAMMPS. See the LICENSE file in the top-level
   PKG-EXADEM directory.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   PKG-EXADEM: fix exadem/wall/cylinder
------------------------------------------------------------------------- */

#include "fix_exadem_wall_cylinder.h"

#include "atom_vec_polyhedron.h"
#include "exadem_checks.h"

#include "atom.h"
#include "error.h"
#include "input.h"
#include "update.h"
#include "variable.h"

#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
using ExaDEM::Vec3;

FixExaDEMWallCylinder::FixExaDEMWallCylinder(LAMMPS *lmp, int narg, char **arg) :
    FixExaDEMWall(lmp, narg, arg), radius(0.0), omega(0.0), inside(true), has_caps(false),
    cap_lo(0.0), cap_hi(0.0)
{
  bool has_axis = false, has_center = false, has_radius = false;
  axis = center = {0.0, 0.0, 0.0};
  int iarg = 3;
  while (iarg < narg) {
    if (strcmp(arg[iarg], "axis") == 0) {
      if (iarg + 1 >= narg) error->all(FLERR, "{}: keyword 'axis' expects x, y, z or 3 values", where);
      if (strcmp(arg[iarg + 1], "x") == 0 || strcmp(arg[iarg + 1], "y") == 0 ||
          strcmp(arg[iarg + 1], "z") == 0) {
        axis = {arg[iarg + 1][0] == 'x' ? 1.0 : 0.0, arg[iarg + 1][0] == 'y' ? 1.0 : 0.0,
                arg[iarg + 1][0] == 'z' ? 1.0 : 0.0};
        iarg += 2;
      } else {
        axis = parse_vec3(narg, arg, iarg);
        iarg += 4;
      }
      has_axis = true;
    } else if (strcmp(arg[iarg], "center") == 0) {
      center = parse_vec3(narg, arg, iarg);
      has_center = true;
      iarg += 4;
    } else if (strcmp(arg[iarg], "radius") == 0) {
      if (iarg + 1 >= narg) error->all(FLERR, "{}: keyword 'radius' expects a value", where);
      radius = ExaDEM::finite_number(lmp, where, "radius", arg[iarg + 1]);
      if (!(radius > 0.0)) error->all(FLERR, "{}: radius must be > 0, got {}", where, arg[iarg + 1]);
      has_radius = true;
      iarg += 2;
    } else if (strcmp(arg[iarg], "omega") == 0) {
      if (iarg + 1 >= narg) error->all(FLERR, "{}: keyword 'omega' expects a value", where);
      if (utils::strmatch(arg[iarg + 1], "^v_"))
        omega_var = arg[iarg + 1] + 2;
      else
        omega = ExaDEM::finite_number(lmp, where, "omega", arg[iarg + 1]);
      iarg += 2;
    } else if (strcmp(arg[iarg], "caps") == 0) {
      if (iarg + 2 >= narg) error->all(FLERR, "{}: keyword 'caps' expects 2 values (LO HI)", where);
      cap_lo = ExaDEM::finite_number(lmp, where, "caps LO", arg[iarg + 1]);
      cap_hi = ExaDEM::finite_number(lmp, where, "caps HI", arg[iarg + 2]);
      if (!(cap_lo < cap_hi))
        error->all(FLERR, "{}: caps LO HI must have LO < HI, got {} {}", where, arg[iarg + 1],
                   arg[iarg + 2]);
      has_caps = true;
      iarg += 3;
    } else if (strcmp(arg[iarg], "inside") == 0 || strcmp(arg[iarg], "outside") == 0) {
      inside = arg[iarg][0] == 'i';
      iarg += 1;
    } else {
      const int used = parse_law_keyword(narg, arg, iarg);
      if (used == 0)
        error->all(FLERR, "{}: unknown keyword '{}'; expected axis, center, radius, omega, caps, "
                   "inside, outside or a law keyword", where, arg[iarg]);
      iarg += used;
    }
  }
  if (!has_axis) error->all(FLERR, "{}: missing keyword axis", where);
  if (!has_center) error->all(FLERR, "{}: missing keyword center", where);
  if (!has_radius) error->all(FLERR, "{}: missing keyword radius", where);
  if (has_caps && !inside) error->all(FLERR, "{}: caps require inside (a closed drum)", where);
  axis = ExaDEM::unit_direction(lmp, where, "axis", axis);
  finish_law();
}

void FixExaDEMWallCylinder::init()
{
  FixExaDEMWall::init();
  // a convex post can touch a polyhedron inside an edge or face, not only at its vertices
  if (!inside && polyhedron_atoms(atom))
    error->all(FLERR, "{}: outside (a post) is for spheres; polyhedra need inside (a drum)", where);
  omega_ivar = -1;
  if (omega_var.empty()) return;
  omega_ivar = input->variable->find(omega_var.c_str());
  if (omega_ivar < 0) error->all(FLERR, "{}: omega variable {} does not exist", where, omega_var);
  if (!input->variable->equalstyle(omega_ivar))
    error->all(FLERR, "{}: omega variable {} is not equal-style", where, omega_var);
}

// a spin given by a variable: its value at the step of the force evaluation (the
// surface is axisymmetric, so only the speed matters, not the angle turned)
void FixExaDEMWallCylinder::move_to(bigint)
{
  if (omega_ivar >= 0) omega = ExaDEM::finite_variable(lmp, where, omega_ivar, omega_var);
}

ExaDEM::CylinderSurface FixExaDEMWallCylinder::surface() const
{
  return {axis, center, radius, omega, inside, cap_lo, cap_hi};
}
