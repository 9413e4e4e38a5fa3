/* ----------------------------------------------------------------------
   PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
   Copyright (2026) the PKG-EXADEM developers.

   This software is distributed under the GNU General Public License,
   version 2, the licence of LAMMPS. See the LICENSE file in the top-level
   PKG-EXADEM directory.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   PKG-EXADEM: fix exadem/wall/plane
------------------------------------------------------------------------- */

#include "fix_exadem_wall_plane.h"

#include "exadem_checks.h"

#include "comm.h"
#include "error.h"
#include "input.h"
#include "update.h"
#include "variable.h"

#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
using ExaDEM::Vec3;

FixExaDEMWallPlane::FixExaDEMWallPlane(LAMMPS *lmp, int narg, char **arg) :
    FixExaDEMWall(lmp, narg, arg)
{
  bool has_point = false, has_normal = false;
  point = normal = velocity = {0.0, 0.0, 0.0};
  for (int k = 0; k < 3; k++) velocity_ivar[k] = -1;
  int iarg = 3;
  while (iarg < narg) {
    if (strcmp(arg[iarg], "point") == 0) {
      point = parse_vec3(narg, arg, iarg);
      has_point = true;
      iarg += 4;
    } else if (strcmp(arg[iarg], "normal") == 0) {
      normal = parse_vec3(narg, arg, iarg);
      has_normal = true;
      iarg += 4;
    } else if (strcmp(arg[iarg], "velocity") == 0) {
      // each component a number or v_name (an equal-style variable, evaluated each step)
      if (iarg + 3 >= narg) error->all(FLERR, "{}: keyword 'velocity' expects 3 values", where);
      double c[3];
      for (int k = 0; k < 3; k++) {
        const char *word = arg[iarg + 1 + k];
        c[k] = 0.0;
        if (strncmp(word, "v_", 2) == 0)
          velocity_var[k] = word + 2;
        else
          c[k] = ExaDEM::finite_number(lmp, where, "velocity", word);
      }
      velocity = {c[0], c[1], c[2]};
      iarg += 4;
    } else {
      const int used = parse_law_keyword(narg, arg, iarg);
      if (used == 0)
        error->all(FLERR, "{}: unknown keyword '{}'; expected point, normal, velocity or a "
                   "contact-law keyword", where, arg[iarg]);
      iarg += used;
    }
  }
  if (!has_point) error->all(FLERR, "{}: missing keyword point", where);
  if (!has_normal) error->all(FLERR, "{}: missing keyword normal", where);
  normal = ExaDEM::unit_direction(lmp, where, "normal", normal);
  point_step = update->ntimestep;
  next_velocity = velocity;
  started = false;
  restart_global = 1;
  finish_law();
}

void FixExaDEMWallPlane::init()
{
  FixExaDEMWall::init();
  for (int k = 0; k < 3; k++) {
    if (velocity_var[k].empty()) continue;
    velocity_ivar[k] = input->variable->find(velocity_var[k].c_str());
    if (velocity_ivar[k] < 0)
      error->all(FLERR, "{}: velocity variable {} does not exist", where, velocity_var[k]);
    if (!input->variable->equalstyle(velocity_ivar[k]))
      error->all(FLERR, "{}: velocity variable {} is not equal-style", where, velocity_var[k]);
  }
}

// The velocity given for the present time (variables evaluated now).
Vec3 FixExaDEMWallPlane::velocity_now()
{
  double c[3] = {velocity.x, velocity.y, velocity.z};
  for (int k = 0; k < 3; k++)
    if (velocity_ivar[k] >= 0) c[k] = ExaDEM::finite_variable(lmp, where, velocity_ivar[k], velocity_var[k]);
  return {c[0], c[1], c[2]};
}

// A drift moves the plane with the mean of its velocities at the drift's start and
// end (exact for a velocity linear in time); the particles meet it with that
// velocity during the step.
void FixExaDEMWallPlane::move_to(bigint step)
{
  if (!started) {
    velocity = next_velocity = velocity_now();
    started = true;
  }
  if (step == point_step) return;
  const Vec3 v_end = velocity_now();
  velocity = 0.5 * (next_velocity + v_end);
  point = point + ((double) (step - point_step) * update->dt) * velocity;
  point_step = step;
  next_velocity = v_end;
}

ExaDEM::PlaneSurface FixExaDEMWallPlane::surface() const
{
  return {point, normal, velocity, update->dt};
}

/* ----------------------------------------------------------------------
   restart: where the plane is now (the fix is given again after read_restart
   and continues from there)
------------------------------------------------------------------------- */

// a layout tag first (files from before it hold the 10 values alone)
static constexpr double PLANE_RESTART_TAG = 20261222.0;

void FixExaDEMWallPlane::write_restart(FILE *fp)
{
  if (comm->me != 0) return;
  double list[11] = {PLANE_RESTART_TAG, point.x, point.y, point.z, (double) point_step,
                     velocity.x, velocity.y, velocity.z, next_velocity.x, next_velocity.y,
                     next_velocity.z};
  int size = 11 * sizeof(double);
  fwrite(&size, sizeof(int), 1, fp);
  fwrite(list, sizeof(double), 11, fp);
}

void FixExaDEMWallPlane::restart(char *buf)
{
  const double *list = (const double *) buf;
  if (list[0] == PLANE_RESTART_TAG) list++;
  for (int k = 0; k < 10; k++)
    if (!std::isfinite(list[k]))
      error->all(FLERR, "{}: the restart file's record of this wall is damaged (value {} is {})",
                 where, k + 1, list[k]);
  point = {list[0], list[1], list[2]};
  point_step = (bigint) list[3];
  velocity = {list[4], list[5], list[6]};
  next_velocity = {list[7], list[8], list[9]};
  started = true;
}
