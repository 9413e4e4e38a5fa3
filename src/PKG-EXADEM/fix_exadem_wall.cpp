/* ----------------------------------------------------------------------
   PKG-EXADEM: common part of the exadem wall fixes
------------------------------------------------------------------------- */

#include "fix_exadem_wall.h"

#include "atom_vec_polyhedron.h"
#include "fix_exadem_shapes.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "math_extra.h"
#include "memory.h"
#include "update.h"

#include <cmath>
#include <vector>

using namespace LAMMPS_NS;
using namespace FixConst;
using ExaDEM::Vec3;

// values of one contact's history
static constexpr int HIST_BASE = 6;       // spring (3), drift velocity, dashpot force, contact flag
static constexpr int HIST_ROLLING = 9;    // and the rolling moment (3)

FixExaDEMWall::FixExaDEMWall(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), history(nullptr), nhist(HIST_BASE), nvalues(HIST_BASE), energy(0.0),
    energy_all(0.0), reduced(0), avec(nullptr), shapes(nullptr)
{
  where = fmt::format("fix {} {}", id, style);
  if (!atom->style_match("polyhedron")) ExaDEM::require_sphere_atoms(lmp, where);

  scalar_flag = 1;
  vector_flag = 1;
  size_vector = 6;
  global_freq = 1;
  extscalar = 1;
  extvector = 1;
  energy_global_flag = 1;
  virial_global_flag = virial_peratom_flag = 1;
  restart_peratom = 1;
  create_attribute = 1;
  for (int k = 0; k < 6; k++) wall_load[k] = wall_load_all[k] = 0.0;
}

// After the subclass has read its arguments (an error before leaves nothing registered).
void FixExaDEMWall::allocate_history()
{
  nhist = law.kr > 0.0 ? HIST_ROLLING : HIST_BASE;
  nvalues = nsurfaces() * nhist;
  maxexchange = nvalues;
  grow_arrays(atom->nmax);
  atom->add_callback(Atom::GROW);
  atom->add_callback(Atom::RESTART);
  for (int i = 0; i < atom->nmax; i++) set_arrays(i);
}

FixExaDEMWall::~FixExaDEMWall()
{
  if (!history) return;
  atom->delete_callback(id, Atom::GROW);
  atom->delete_callback(id, Atom::RESTART);
  memory->destroy(history);
}

int FixExaDEMWall::setmask()
{
  return POST_FORCE | MIN_POST_FORCE;
}

/* ----------------------------------------------------------------------
   polyhedra touch the wall with the balls at their vertices: one contact (and
   history) per vertex and surface, the history wide enough for the shape with
   the most vertices
------------------------------------------------------------------------- */

void FixExaDEMWall::init()
{
  avec = dynamic_cast<AtomVecPolyhedron *>(atom->style_match("polyhedron"));
  shapes = avec ? FixExaDEMShapes::of(lmp, true) : nullptr;
  int most = 1;
  if (shapes)
    for (const ExaDEM::Shape &sh : shapes->all()) most = MAX(most, sh.nvertices());
  if (shapes && law.kr > 0.0)
    error->all(FLERR, "{}: rolling resistance is for spheres; polyhedra resist rolling by their shape",
               where);
  if (nsurfaces() * most * nhist > nvalues) resize_history(nsurfaces() * most * nhist);
  report_collision_time();
}

// the wall's collision time with the lightest particle of the group (m_eff = m)
void FixExaDEMWall::report_collision_time()
{
  double mine = INFINITY, least = INFINITY;
  for (int i = 0; i < atom->nlocal; i++)
    if (atom->mask[i] & groupbit) mine = MIN(mine, atom->rmass[i]);
  MPI_Allreduce(&mine, &least, 1, MPI_DOUBLE, MPI_MIN, world);
  if (!std::isfinite(least)) return;
  double tc = ExaDEM::collision_time(law, least);
  if (!std::isfinite(tc)) tc = M_PI * std::sqrt(least / law.kn);    // beyond critical damping
  ExaDEM::report_time_scale(lmp, where, "collision time with the wall", "t_c", "", tc,
                            "contacts are poorly resolved");
}

// a new width, each atom's leading values kept (vertex-major layout)
void FixExaDEMWall::resize_history(int width)
{
  double **grown = nullptr;
  memory->create(grown, MAX(atom->nmax, 1), width, "exadem/wall:history");
  for (int i = 0; i < atom->nmax; i++)
    for (int k = 0; k < width; k++) grown[i][k] = k < nvalues ? history[i][k] : 0.0;
  memory->destroy(history);
  history = grown;
  nvalues = width;
  maxexchange = nvalues;
}

int FixExaDEMWall::parse_law_keyword(int narg, char **arg, int iarg)
{
  return ExaDEM::parse_contact_keyword(lmp, where, narg, arg, iarg, spec);
}

void FixExaDEMWall::finish_law()
{
  law = ExaDEM::finish_contact_keywords(lmp, where, spec);
  allocate_history();
}

Vec3 FixExaDEMWall::parse_vec3(int narg, char **arg, int iarg)
{
  if (iarg + 3 >= narg) error->all(FLERR, "{}: keyword '{}' expects 3 values", where, arg[iarg]);
  return {utils::numeric(FLERR, arg[iarg + 1], false, lmp),
          utils::numeric(FLERR, arg[iarg + 2], false, lmp),
          utils::numeric(FLERR, arg[iarg + 3], false, lmp)};
}

void FixExaDEMWall::setup(int vflag)
{
  check_start_side();
  post_force(vflag);
}

void FixExaDEMWall::min_setup(int vflag)
{
  post_force(vflag);
}

/* ----------------------------------------------------------------------
   a particle whose center is on the far side of the surface has crossed it (or
   started there): the wall cannot push it back, so the run stops
------------------------------------------------------------------------- */

void FixExaDEMWall::check_start_side()
{
  move_to(update->ntimestep);
  tagint who = 0;
  Vec3 n;
  std::vector<Vec3> balls;
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(atom->mask[i] & groupbit)) continue;
    const double r = contact_balls(i, balls);
    for (const Vec3 &c : balls)
      for (int s = 0; s < nsurfaces(); s++)
        if (!(overlap(c, r, update->ntimestep, s, n) <= r)) who = MAX(who, atom->tag[i]);
  }
  tagint all = 0;
  MPI_Allreduce(&who, &all, 1, MPI_LMP_TAGINT, MPI_MAX, world);
  if (all) error->all(FLERR, "{}: atom {} is behind the wall", where, all);
}

/* ---------------------------------------------------------------------- */

void FixExaDEMWall::post_force(int vflag)
{
  v_init(vflag);
  energy = 0.0;
  for (double &w : wall_load) w = 0.0;
  reduced = 0;

  // A setup evaluation (the first of a run continued by 'run' or read_restart)
  // replays the last step from the history: its velocities are not half a step back.
  const bool update_history = !update->setupflag;
  move_to(update->ntimestep);
  const Vec3 ref = reference_point(update->ntimestep);
  const int *mask = atom->mask;
  const int nsurf = nsurfaces();
  double **x = atom->x;
  const double *radius = atom->radius;
  std::vector<Vec3> balls;
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    if (!avec) {    // a sphere: its own ball
      const Vec3 xi = {x[i][0], x[i][1], x[i][2]};
      for (int s = 0; s < nsurf; s++)
        surface_contact(i, xi, radius[i], history[i] + s * nhist, s, update_history, ref);
      continue;
    }
    const double r = contact_balls(i, balls);
    for (int b = 0; b < (int) balls.size(); b++)
      for (int s = 0; s < nsurf; s++)
        surface_contact(i, balls[b], r, history[i] + (b * nsurf + s) * nhist, s, update_history, ref);
  }
}

// The balls atom i touches walls with: a sphere itself, a polyhedron those at its
// vertices (in space); returns their radius.
double FixExaDEMWall::contact_balls(int i, std::vector<Vec3> &balls) const
{
  const Vec3 xi = {atom->x[i][0], atom->x[i][1], atom->x[i][2]};
  balls.clear();
  if (!avec) {
    balls.push_back(xi);
    return atom->radius[i];
  }
  const ExaDEM::Shape *sh = shapes->shape_of_type(atom->type[i]);
  double rot[3][3];
  MathExtra::quat_to_mat(avec->quat[i], rot);
  for (const Vec3 &v : sh->vertices)
    balls.push_back(xi + Vec3{rot[0][0] * v.x + rot[0][1] * v.y + rot[0][2] * v.z,
                              rot[1][0] * v.x + rot[1][1] * v.y + rot[1][2] * v.z,
                              rot[2][0] * v.x + rot[2][1] * v.y + rot[2][2] * v.z});
  return sh->radius;
}

/* ----------------------------------------------------------------------
   atom i and surface s: the law, with infinite mass and radius on the wall's side
------------------------------------------------------------------------- */

void FixExaDEMWall::surface_contact(int i, const Vec3 &ball, double r, double *h, int s,
                                    bool update_history, const Vec3 &ref)
{
  const bigint step = update->ntimestep;
  Vec3 n;
  const double dn = overlap(ball, r, step, s, n);
  const bool in_reach = dn > ExaDEM::interaction_overlap(law);
  if (!in_reach && h[5] == 0.0) return;    // (most atoms, most steps)

  const double dt = update->dt;
  const Vec3 xi = {atom->x[i][0], atom->x[i][1], atom->x[i][2]};
  const Vec3 wi = {atom->omega[i][0], atom->omega[i][1], atom->omega[i][2]};
  // the ball's center moves with the body (a sphere's is its center)
  Vec3 vi = {atom->v[i][0], atom->v[i][1], atom->v[i][2]};
  if (avec) vi = vi + cross(wi, ball - xi);

  const double m = atom->rmass[i];    // the wall has infinite mass
  const double arm = r - 0.5 * std::fmax(dn, 0.0);    // ball center to contact point, along -n
  const Vec3 contact = ball - arm * n;
  const Vec3 dv = vi - surface_velocity(contact, step);

  Vec3 force, tq = {0.0, 0.0, 0.0};
  Vec3 couple = {0.0, 0.0, 0.0};    // the rolling moment on the atom
  if (dn <= 0.0) {
    // apart: the cohesive attraction if within reach, and the settlement of an
    // overlap that ended during the last drift
    double fc = h[4];    // setup: the settlement the last step applied
    if (update_history) {
      // one step back: the sphere at x - v dt, the wall as it was
      Vec3 n_prev;
      const double dn_prev = overlap(ball - dt * vi, r, step - 1, s, n_prev);
      const bool ended = dn_prev > 0.0;
      fc = ended ? ExaDEM::separation_force(law, dn_prev, dn, dot(dv, n), m, dt) : 0.0;
      for (int k = 0; k < nhist; k++) h[k] = 0.0;
      h[4] = fc;
      // kept one step after a separation, for a continued run's setup to replay it
      h[5] = (ended || in_reach) ? 1.0 : 0.0;
    }
    force = (ExaDEM::static_normal_force(law, dn) + fc) * n;
    if (in_reach) energy += ExaDEM::elastic_energy(law, dn, {0.0, 0.0, 0.0});
  } else {
    double dn_prev = dn;
    if (dn * dn < dot(dv, dv) * dt * dt) {
      Vec3 n_prev;
      dn_prev = overlap(ball - dt * vi, r, step - 1, s, n_prev);
    }
    const Vec3 vrel = dv - arm * cross(wi, n);
    const bool touched = h[5] != 0.0;
    // a contact without history (overlapping from the start) has no last velocity
    const double vn_half_last = touched ? h[3] : dot(vrel, n);
    ExaDEM::ContactForce c =
        ExaDEM::contact_force(law, n, dn, dn_prev, vrel, vn_half_last, m, dt, {h[0], h[1], h[2]});
    const bool replay = !update_history && touched;
    if (update_history) {
      h[0] = c.ft.x;
      h[1] = c.ft.y;
      h[2] = c.ft.z;
      h[3] = c.vn_half;
      h[4] = c.fn - ExaDEM::static_normal_force(law, dn);    // the dashpot's part
      h[5] = 1.0;
    } else if (replay) {
      c.fn = ExaDEM::static_normal_force(law, dn) + h[4];    // setup: as the last step left it
      c.ft = {h[0], h[1], h[2]};
      c.force = c.fn * n + c.ft;
    }
    force = c.force;
    tq = cross(contact - xi, c.ft);    // (fn n passes through a sphere's center)
    if (avec) tq = cross(contact - xi, c.force);
    energy += ExaDEM::elastic_energy(law, dn, c.ft);
    if (nhist == HIST_ROLLING) {
      couple = {h[6], h[7], h[8]};
      if (!replay) couple = ExaDEM::rolling_moment(law, n, wi - wall_omega(), c.fn, r, dt, couple);
      if (update_history) {
        h[6] = couple.x;
        h[7] = couple.y;
        h[8] = couple.z;
      }
      tq = tq + couple;
      energy += ExaDEM::rolling_energy(law, couple);
    }
  }

  double **f = atom->f, **torque = atom->torque;
  f[i][0] += force.x;
  f[i][1] += force.y;
  f[i][2] += force.z;
  torque[i][0] += tq.x;
  torque[i][1] += tq.y;
  torque[i][2] += tq.z;
  if (dn <= 0.0 && avec) tq = cross(contact - xi, force);
  const Vec3 wt = cross(contact - ref, -force) - couple;    // on the wall
  wall_load[0] -= force.x;
  wall_load[1] -= force.y;
  wall_load[2] -= force.z;
  wall_load[3] += wt.x;
  wall_load[4] += wt.y;
  wall_load[5] += wt.z;
  if (evflag) {
    const Vec3 del = xi - contact;
    double vir[6] = {force.x * del.x, force.y * del.y, force.z * del.z,
                     force.x * del.y, force.x * del.z, force.y * del.z};
    v_tally(i, vir);
  }
}

/* ---------------------------------------------------------------------- */

double FixExaDEMWall::compute_scalar()
{
  if (!reduced) {
    MPI_Allreduce(&energy, &energy_all, 1, MPI_DOUBLE, MPI_SUM, world);
    MPI_Allreduce(wall_load, wall_load_all, 6, MPI_DOUBLE, MPI_SUM, world);
    reduced = 1;
  }
  return energy_all;
}

double FixExaDEMWall::compute_vector(int n)
{
  compute_scalar();
  return wall_load_all[n];
}

/* ----------------------------------------------------------------------
   per-atom history
------------------------------------------------------------------------- */

double FixExaDEMWall::memory_usage()
{
  return (double) atom->nmax * nvalues * sizeof(double);
}

void FixExaDEMWall::grow_arrays(int nmax)
{
  memory->grow(history, nmax, nvalues, "exadem/wall:history");
}

void FixExaDEMWall::copy_arrays(int i, int j, int)
{
  for (int k = 0; k < nvalues; k++) history[j][k] = history[i][k];
}

void FixExaDEMWall::set_arrays(int i)
{
  for (int k = 0; k < nvalues; k++) history[i][k] = 0.0;
}

int FixExaDEMWall::pack_exchange(int i, double *buf)
{
  for (int k = 0; k < nvalues; k++) buf[k] = history[i][k];
  return nvalues;
}

int FixExaDEMWall::unpack_exchange(int nlocal, double *buf)
{
  for (int k = 0; k < nvalues; k++) history[nlocal][k] = buf[k];
  return nvalues;
}

int FixExaDEMWall::pack_restart(int i, double *buf)
{
  buf[0] = nvalues + 1;    // the count first: other fixes skip by it
  for (int k = 0; k < nvalues; k++) buf[1 + k] = history[i][k];
  return nvalues + 1;
}

void FixExaDEMWall::unpack_restart(int nlocal, int nth)
{
  double **extra = atom->extra;
  int m = 0;
  for (int i = 0; i < nth; i++) m += static_cast<int>(extra[nlocal][m]);
  const int stored = static_cast<int>(extra[nlocal][m]) - 1;
  // as many values per vertex as this wall keeps (surfaces, rolling), for any number
  // of vertices (the shapes are known only at the next init)
  if (stored % (nsurfaces() * nhist) != 0)
    error->one(FLERR, "{}: the restart file's wall history has {} values per atom, not a multiple"
               " of this wall's {} (other surfaces or rolling)", where, stored, nsurfaces() * nhist);
  if (stored > nvalues) resize_history(stored);
  m++;
  for (int k = 0; k < stored; k++) history[nlocal][k] = extra[nlocal][m++];
}

int FixExaDEMWall::size_restart(int)
{
  return nvalues + 1;
}

int FixExaDEMWall::maxsize_restart()
{
  return nvalues + 1;
}
