/* ----------------------------------------------------------------------
   PKG-EXADEM: fix exadem/wall/plane
------------------------------------------------------------------------- */

#include "fix_exadem_wall_plane.h"

#include "comm.h"
#include "error.h"
#include "update.h"

#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
using ExaDEM::Vec3;

FixExaDEMWallPlane::FixExaDEMWallPlane(LAMMPS *lmp, int narg, char **arg) :
    FixExaDEMWall(lmp, narg, arg)
{
  bool has_point = false, has_normal = false;
  origin = normal = wall_velocity = {0.0, 0.0, 0.0};
  int iarg = 3;
  while (iarg < narg) {
    if (strcmp(arg[iarg], "point") == 0) {
      origin = parse_vec3(narg, arg, iarg);
      has_point = true;
      iarg += 4;
    } else if (strcmp(arg[iarg], "normal") == 0) {
      normal = parse_vec3(narg, arg, iarg);
      has_normal = true;
      iarg += 4;
    } else if (strcmp(arg[iarg], "velocity") == 0) {
      wall_velocity = parse_vec3(narg, arg, iarg);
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
  const double len = std::sqrt(dot(normal, normal));
  if (!(len > 0.0))
    error->all(FLERR, "{}: normal {} {} {} has zero length", where, normal.x, normal.y, normal.z);
  normal = (1.0 / len) * normal;
  time_origin = update->ntimestep;
  restart_global = 1;
  finish_law();
}

Vec3 FixExaDEMWallPlane::reference_point(bigint step) const
{
  return origin + ((double) (step - time_origin) * update->dt) * wall_velocity;
}

double FixExaDEMWallPlane::overlap(const Vec3 &x, double r, bigint step, Vec3 &n) const
{
  n = normal;
  return r - dot(x - reference_point(step), normal);
}

Vec3 FixExaDEMWallPlane::surface_velocity(const Vec3 &, bigint) const
{
  return wall_velocity;
}

/* ----------------------------------------------------------------------
   restart: where the plane is now (the fix is given again after read_restart
   and continues from there)
------------------------------------------------------------------------- */

void FixExaDEMWallPlane::write_restart(FILE *fp)
{
  if (comm->me != 0) return;
  const Vec3 p = reference_point(update->ntimestep);
  double list[4] = {p.x, p.y, p.z, (double) update->ntimestep};
  int size = 4 * sizeof(double);
  fwrite(&size, sizeof(int), 1, fp);
  fwrite(list, sizeof(double), 4, fp);
}

void FixExaDEMWallPlane::restart(char *buf)
{
  const double *list = (const double *) buf;
  origin = {list[0], list[1], list[2]};
  time_origin = (bigint) list[3];
}
