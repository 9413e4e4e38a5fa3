/* ----------------------------------------------------------------------
   PKG-EXADEM: fix exadem/wall/plane
------------------------------------------------------------------------- */

#include "fix_exadem_wall_plane.h"

#include "exadem_coeffs.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "memory.h"
#include "update.h"

#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
using namespace FixConst;
using ExaDEM::Vec3;

static constexpr int NHIST = 6;    // spring (3), drift velocity, dashpot force, contact flag

FixExaDEMWallPlane::FixExaDEMWallPlane(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), history(nullptr), energy(0.0), energy_all(0.0), reduced(0)
{
  const std::string where = fmt::format("fix {} exadem/wall/plane", id);
  if (!atom->radius_flag || !atom->rmass_flag || !atom->omega_flag || !atom->torque_flag)
    error->all(FLERR, "{}: atom_style {} lacks radius/rmass/omega/torque", where,
               atom->atom_style);

  bool has_point = false, has_normal = false;
  origin = normal = wall_velocity = {0.0, 0.0, 0.0};
  ExaDEM::ContactSpec spec;
  auto vec3 = [&](int iarg) -> Vec3 {
    if (iarg + 3 >= narg) error->all(FLERR, "{}: keyword '{}' expects 3 values", where, arg[iarg]);
    return {utils::numeric(FLERR, arg[iarg + 1], false, lmp),
            utils::numeric(FLERR, arg[iarg + 2], false, lmp),
            utils::numeric(FLERR, arg[iarg + 3], false, lmp)};
  };
  int iarg = 3;
  while (iarg < narg) {
    if (strcmp(arg[iarg], "point") == 0) {
      origin = vec3(iarg);
      has_point = true;
      iarg += 4;
    } else if (strcmp(arg[iarg], "normal") == 0) {
      normal = vec3(iarg);
      has_normal = true;
      iarg += 4;
    } else if (strcmp(arg[iarg], "velocity") == 0) {
      wall_velocity = vec3(iarg);
      iarg += 4;
    } else {
      const int used = ExaDEM::parse_contact_keyword(lmp, where, narg, arg, iarg, spec);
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
  law = ExaDEM::finish_contact_keywords(lmp, where, spec);
  time_origin = update->ntimestep;

  scalar_flag = 1;
  vector_flag = 1;
  size_vector = 6;
  global_freq = 1;
  extscalar = 1;
  extvector = 1;
  energy_global_flag = 1;
  virial_global_flag = virial_peratom_flag = 1;
  restart_global = 1;
  restart_peratom = 1;
  create_attribute = 1;
  maxexchange = NHIST;
  for (double &w : wall_load) w = 0.0;
  for (double &w : wall_load_all) w = 0.0;

  grow_arrays(atom->nmax);
  atom->add_callback(Atom::GROW);
  atom->add_callback(Atom::RESTART);
  for (int i = 0; i < atom->nmax; i++) set_arrays(i);
}

FixExaDEMWallPlane::~FixExaDEMWallPlane()
{
  atom->delete_callback(id, Atom::GROW);
  atom->delete_callback(id, Atom::RESTART);
  memory->destroy(history);
}

int FixExaDEMWallPlane::setmask()
{
  return POST_FORCE | MIN_POST_FORCE;
}

void FixExaDEMWallPlane::setup(int vflag)
{
  check_start_side();
  post_force(vflag);
}

void FixExaDEMWallPlane::min_setup(int vflag)
{
  post_force(vflag);
}

Vec3 FixExaDEMWallPlane::point_at(bigint step) const
{
  return origin + ((double) (step - time_origin) * update->dt) * wall_velocity;
}

/* ----------------------------------------------------------------------
   a particle whose center is behind the plane has crossed it (or started
   there): the wall cannot push it back, so the run stops
------------------------------------------------------------------------- */

void FixExaDEMWallPlane::check_start_side()
{
  const Vec3 p = point_at(update->ntimestep);
  double worst = 0.0;
  tagint who = 0;
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(atom->mask[i] & groupbit)) continue;
    const double d = dot(Vec3{atom->x[i][0], atom->x[i][1], atom->x[i][2]} - p, normal);
    if (d < worst || d != d) {
      worst = d;
      who = atom->tag[i];
    }
  }
  tagint all = 0;
  MPI_Allreduce(&who, &all, 1, MPI_LMP_TAGINT, MPI_MAX, world);
  if (all) error->all(FLERR, "fix {} exadem/wall/plane: atom {} is behind the wall", id, all);
}

/* ---------------------------------------------------------------------- */

void FixExaDEMWallPlane::post_force(int vflag)
{
  v_init(vflag);
  energy = 0.0;
  for (double &w : wall_load) w = 0.0;
  reduced = 0;

  const bool update_history = !update->setupflag;
  const double dt = update->dt;
  const Vec3 p_now = point_at(update->ntimestep);
  const Vec3 p_prev = p_now - dt * wall_velocity;

  double **x = atom->x, **v = atom->v, **f = atom->f;
  double **omega = atom->omega, **torque = atom->torque;
  const double *radius = atom->radius, *rmass = atom->rmass;
  const int *mask = atom->mask;

  for (int i = 0; i < atom->nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    double *h = history[i];
    const Vec3 xi = {x[i][0], x[i][1], x[i][2]};
    const Vec3 dv = Vec3{v[i][0], v[i][1], v[i][2]} - wall_velocity;
    const double d = dot(xi - p_now, normal);
    const double dn = radius[i] - d;
    const double m = rmass[i];    // the wall has infinite mass

    Vec3 force = {0.0, 0.0, 0.0}, tq = {0.0, 0.0, 0.0};
    if (dn <= 0.0) {
      if (h[5] == 0.0) continue;
      double fc = h[4];    // setup: the settlement the last step applied
      if (update_history) {
        // positions one step back: x - v dt, the plane p - v_wall dt
        const double dn_prev =
            radius[i] - dot(xi - dt * Vec3{v[i][0], v[i][1], v[i][2]} - p_prev, normal);
        const bool ended = dn_prev > 0.0;
        fc = ended ? ExaDEM::separation_force(law, dn_prev, dn, dot(dv, normal), m, dt) : 0.0;
        h[0] = h[1] = h[2] = h[3] = 0.0;
        h[4] = fc;
        h[5] = ended ? 1.0 : 0.0;    // kept one step, for a continued run's setup to replay
      }
      force = fc * normal;
    } else {
      double dn_prev = dn;
      if (dn * dn < dot(dv, dv) * dt * dt)
        dn_prev = radius[i] - dot(xi - dt * Vec3{v[i][0], v[i][1], v[i][2]} - p_prev, normal);
      const double arm = radius[i] - 0.5 * dn;    // center to contact point, along -normal
      const Vec3 wi = {omega[i][0], omega[i][1], omega[i][2]};
      const Vec3 vrel = dv - arm * cross(wi, normal);
      // a contact without history (overlapping from the start) has no last velocity
      const double vn_half_last = h[5] != 0.0 ? h[3] : dot(vrel, normal);
      ExaDEM::ContactForce c = ExaDEM::contact_force(law, normal, dn, dn_prev, vrel, vn_half_last,
                                                     m, dt, {h[0], h[1], h[2]});
      if (update_history) {
        h[0] = c.ft.x;
        h[1] = c.ft.y;
        h[2] = c.ft.z;
        h[3] = c.vn_half;
        h[4] = c.fn - law.kn * dn;    // the dashpot's part
        h[5] = 1.0;
      } else if (h[5] != 0.0) {
        // setup: the contact as the last step left it (its velocities are not
        // half a step back)
        c.fn = law.kn * dn + h[4];
        c.ft = {h[0], h[1], h[2]};
        c.force = c.fn * normal + c.ft;
      }
      force = c.force;
      tq = -arm * cross(normal, c.ft);
      energy += ExaDEM::elastic_energy(law, dn, c.ft);
    }

    f[i][0] += force.x;
    f[i][1] += force.y;
    f[i][2] += force.z;
    torque[i][0] += tq.x;
    torque[i][1] += tq.y;
    torque[i][2] += tq.z;
    // the load on the wall, its torque about the present plane point
    const Vec3 contact = xi - (radius[i] - 0.5 * std::fmax(dn, 0.0)) * normal;
    const Vec3 wt = cross(contact - p_now, -force);
    wall_load[0] -= force.x;
    wall_load[1] -= force.y;
    wall_load[2] -= force.z;
    wall_load[3] += wt.x;
    wall_load[4] += wt.y;
    wall_load[5] += wt.z;
    if (evflag) {
      const Vec3 del = d * normal;    // from the plane to the center
      double vir[6] = {force.x * del.x, force.y * del.y, force.z * del.z,
                       force.x * del.y, force.x * del.z, force.y * del.z};
      v_tally(i, vir);
    }
  }
}

/* ---------------------------------------------------------------------- */

double FixExaDEMWallPlane::compute_scalar()
{
  if (!reduced) {
    MPI_Allreduce(&energy, &energy_all, 1, MPI_DOUBLE, MPI_SUM, world);
    MPI_Allreduce(wall_load, wall_load_all, 6, MPI_DOUBLE, MPI_SUM, world);
    reduced = 1;
  }
  return energy_all;
}

double FixExaDEMWallPlane::compute_vector(int n)
{
  compute_scalar();
  return wall_load_all[n];
}

/* ----------------------------------------------------------------------
   restart: where the plane is now (the fix is given again after read_restart
   and continues from there), and the history per atom
------------------------------------------------------------------------- */

void FixExaDEMWallPlane::write_restart(FILE *fp)
{
  if (comm->me != 0) return;
  const Vec3 p = point_at(update->ntimestep);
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

double FixExaDEMWallPlane::memory_usage()
{
  return (double) atom->nmax * NHIST * sizeof(double);
}

void FixExaDEMWallPlane::grow_arrays(int nmax)
{
  memory->grow(history, nmax, NHIST, "exadem/wall/plane:history");
}

void FixExaDEMWallPlane::copy_arrays(int i, int j, int)
{
  for (int k = 0; k < NHIST; k++) history[j][k] = history[i][k];
}

void FixExaDEMWallPlane::set_arrays(int i)
{
  for (int k = 0; k < NHIST; k++) history[i][k] = 0.0;
}

int FixExaDEMWallPlane::pack_exchange(int i, double *buf)
{
  for (int k = 0; k < NHIST; k++) buf[k] = history[i][k];
  return NHIST;
}

int FixExaDEMWallPlane::unpack_exchange(int nlocal, double *buf)
{
  for (int k = 0; k < NHIST; k++) history[nlocal][k] = buf[k];
  return NHIST;
}

int FixExaDEMWallPlane::pack_restart(int i, double *buf)
{
  buf[0] = NHIST + 1;
  for (int k = 0; k < NHIST; k++) buf[1 + k] = history[i][k];
  return NHIST + 1;
}

void FixExaDEMWallPlane::unpack_restart(int nlocal, int nth)
{
  double **extra = atom->extra;
  int m = 0;
  for (int i = 0; i < nth; i++) m += static_cast<int>(extra[nlocal][m]);
  m++;
  for (int k = 0; k < NHIST; k++) history[nlocal][k] = extra[nlocal][m++];
}

int FixExaDEMWallPlane::size_restart(int)
{
  return NHIST + 1;
}

int FixExaDEMWallPlane::maxsize_restart()
{
  return NHIST + 1;
}
