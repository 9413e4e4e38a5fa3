/* ----------------------------------------------------------------------
   PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
   Copyright (2026) the PKG-EXADEM developers.

   This software is distributed under the GNU General Public License,
   version 2, the licence of LAMMPS. See the LICENSE file in the top-level
   PKG-EXADEM directory.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   PKG-EXADEM: common part of the exadem wall fixes
------------------------------------------------------------------------- */

#include "fix_exadem_wall.h"

#include "exadem_checks.h"
#include "exadem_hertz_law.h"
#include "exadem_wall_contact.h"
#include "exadem_wall_surfaces.h"
// EXADEM_SPHERES_ONLY: the package built without its polyhedron code (EXADEM_POLYHEDRA
// off); avec stays null and the polyhedron branches below are left out.
#ifndef EXADEM_SPHERES_ONLY
#include "atom_vec_polyhedron.h"
#include "fix_exadem_shapes.h"
#endif

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "math_extra.h"
#include "memory.h"
#include "neighbor.h"
#include "update.h"

#include <algorithm>
#include <cmath>
#include <vector>

using namespace LAMMPS_NS;
using namespace FixConst;
using ExaDEM::Vec3;

FixExaDEMWall::FixExaDEMWall(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), nhist(ExaDEM::WALL_HISTORY), nkeys(1), energy(0.0), reduced(0),
    avec(nullptr), energy_all(0.0), registered(false), first_contact(nullptr), shapes(nullptr)
{
  where = fmt::format("fix {} {}", id, style);
  if (!polyhedron_atoms(atom)) ExaDEM::require_sphere_atoms(lmp, where);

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
  nhist = (law.kr > 0.0 ? ExaDEM::WALL_HISTORY_ROLLING : ExaDEM::WALL_HISTORY) + extra_history();
  if (nhist > MOST_HISTORY) error->all(FLERR, "{}: {} history values per contact", where, nhist);
  pool.set_width(nhist);
  nkeys = nsurfaces();
  maxexchange = 1 + nkeys * (1 + nhist);
  grow_arrays(atom->nmax);
  atom->add_callback(Atom::GROW);
  atom->add_callback(Atom::RESTART);
  registered = true;
  for (int i = 0; i < atom->nmax; i++) set_arrays(i);
}

FixExaDEMWall::~FixExaDEMWall()
{
  if (registered) {
    atom->delete_callback(id, Atom::GROW);
    atom->delete_callback(id, Atom::RESTART);
  }
  memory->destroy(first_contact);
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
  int most = 1;
#ifndef EXADEM_SPHERES_ONLY
  avec = polyhedron_atoms(atom);
  shapes = avec ? FixExaDEMShapes::of(lmp, true) : nullptr;
  if (shapes)
    for (const ExaDEM::Shape &sh : shapes->all()) most = MAX(most, keyed_features(sh));
#endif
  if (shapes && law.kr > 0.0)
    error->all(FLERR, "{}: rolling resistance is for spheres; polyhedra resist rolling by their shape",
               where);
  if (nsurfaces() * most > nkeys) set_keys(nsurfaces() * most);
  report_collision_time();
}

// the wall's collision time with the lightest particle of the group (m_eff = m); for
// Hertz-Mindlin with its smallest ball (a sphere's radius, a polyhedron's Minkowski
// radius) at the fastest atom's speed
void FixExaDEMWall::report_collision_time()
{
  double mine[3] = {INFINITY, INFINITY, 0.0}, least[3];    // mass, radius, - speed
  for (int i = 0; i < atom->nlocal; i++)
    if (atom->mask[i] & groupbit) {
      const double *v = atom->v[i];
      mine[0] = MIN(mine[0], atom->rmass[i]);
      mine[1] = MIN(mine[1], atom->radius[i]);
      mine[2] = MIN(mine[2], -std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]));
    }
#ifndef EXADEM_SPHERES_ONLY
  if (shapes)
    for (const ExaDEM::Shape &sh : shapes->all()) mine[1] = MIN(mine[1], sh.radius);
#endif
  MPI_Allreduce(mine, least, 3, MPI_DOUBLE, MPI_MIN, world);
  if (!std::isfinite(least[0])) return;
  double tc, stable;
  std::string detail;
  if (law.law == ExaDEM::LAW_HERTZ) {
    const double v = -least[2];
    if (!(v > 0.0)) {
      if (comm->me == 0)
        utils::logmesg(lmp, "{}: the Hertz-Mindlin collision time depends on the impact velocity, "
                       "and the atoms are at rest\n", where);
      return;
    }
    tc = ExaDEM::hertz_collision_time(law, least[1], least[0], v);
    stable = ExaDEM::hertz_stable_timestep(law, least[1], least[0],
                                           ExaDEM::hertz_max_overlap(law, least[1], least[0], v));
    detail = fmt::format(" (Hertz-Mindlin at the fastest atom's speed {:.6g})", v);
  } else {
    tc = ExaDEM::collision_time(law, least[0]);
    if (!std::isfinite(tc)) tc = M_PI * std::sqrt(least[0] / law.kn);    // beyond critical damping
    stable = ExaDEM::stable_timestep(law, least[0]);
  }
  ExaDEM::report_time_scale(lmp, where, "collision time with the wall", "t_c", detail, tc,
                            "contacts are poorly resolved");
  // a polyhedron lying flat on the wall touches it at the k corners of a face
  // (and rocks on them: the stiffest mode of the springs at its corners)
  int k = 1;
  double stiffest = 1.0;
#ifndef EXADEM_SPHERES_ONLY
  if (shapes && law.law != ExaDEM::LAW_HERTZ)
    for (const ExaDEM::Shape &sh : shapes->all()) {
      k = MAX(k, sh.largest_face());
      stiffest = MAX(stiffest, sh.flat_face_factor(law.kt / law.kn));
    }
#endif
  if (k > 1) {
    const ExaDEM::ContactParams pk = ExaDEM::parallel_contacts(law, k);
    double tk = ExaDEM::collision_time(pk, least[0]);
    if (!std::isfinite(tk)) tk = M_PI * std::sqrt(least[0] / pk.kn);
    ExaDEM::report_time_scale(lmp, where, "collision time of a face lying flat on the wall", "t_c",
                              fmt::format(" ({} corner contacts at once)", k), tk,
                              "flat landings are poorly resolved");
    const ExaDEM::ContactParams rocking = ExaDEM::stiffest_mode(pk, stiffest * law.kn);
    ExaDEM::warn_unstable_face(lmp, where, fmt::format("a face lying flat on the wall ({} corner "
                               "contacts at once, its stiffest mode {:.3g} kn/m)", k, stiffest),
                               ExaDEM::stable_timestep(rocking, least[0]));
  }
  ExaDEM::check_stable_timestep(lmp, where, "the contacts with the wall", stable, stability_warn);
}

void FixExaDEMWall::set_keys(int n)
{
  nkeys = n;
  maxexchange = 1 + nkeys * (1 + nhist);
}

int FixExaDEMWall::parse_law_keyword(int narg, char **arg, int iarg)
{
  const int used = ExaDEM::parse_stability_keyword(lmp, where, narg, arg, iarg, stability_warn);
  return used ? used : ExaDEM::parse_contact_keyword(lmp, where, narg, arg, iarg, spec);
}

void FixExaDEMWall::finish_law()
{
  law = ExaDEM::finish_contact_keywords(lmp, where, spec);
  allocate_history();
}

Vec3 FixExaDEMWall::parse_vec3(int narg, char **arg, int iarg)
{
  if (iarg + 3 >= narg) error->all(FLERR, "{}: keyword '{}' expects 3 values", where, arg[iarg]);
  return {ExaDEM::finite_number(lmp, where, arg[iarg], arg[iarg + 1]),
          ExaDEM::finite_number(lmp, where, arg[iarg], arg[iarg + 2]),
          ExaDEM::finite_number(lmp, where, arg[iarg], arg[iarg + 3])};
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
  const tagint who = atom_behind();
  tagint all = 0;
  MPI_Allreduce(&who, &all, 1, MPI_LMP_TAGINT, MPI_MAX, world);
  if (all) error->all(FLERR, "{}: atom {} is behind the wall", where, all);
}

template <class Surface> tagint FixExaDEMWall::atom_behind(const Surface &wall) const
{
  tagint who = 0;
  Vec3 n;
  std::vector<Vec3> balls;
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(atom->mask[i] & groupbit)) continue;
    const double r = contact_balls(i, balls);
    for (const Vec3 &c : balls)
      for (int s = 0; s < nsurfaces(); s++)
        if (!(wall.overlap(c, r, s, false, n) <= r)) who = MAX(who, atom->tag[i]);
  }
  return who;
}

/* ---------------------------------------------------------------------- */

void FixExaDEMWall::post_force(int vflag)
{
  v_init(vflag);
  energy = 0.0;
  for (double &w : wall_load) w = 0.0;
  reduced = 0;
  move_to(update->ntimestep);
  // A setup evaluation (the first of a run continued by 'run' or read_restart)
  // replays the last step from the history: its velocities are not half a step back.
  evaluate_contacts(!update->setupflag);
}

void FixExaDEMWall::min_post_force(int vflag)
{
  post_force(vflag);
}

template <class Surface> void FixExaDEMWall::contact_loop(const Surface &wall, bool update_history)
{
  const Vec3 ref = reference_point();
  const int nsurf = nsurfaces();
  const int *mask = atom->mask;
  double **x = atom->x;
  const double *radius = atom->radius;
  const double *none = fresh;    // the history of a contact not kept (zeros)
  const double in_reach = ExaDEM::interaction_overlap(law);    // interacting beyond this overlap

  // The atoms that may interact, listed as the pair styles' neighbors are: at
  // each neighbor build (atoms are renumbered then, and move by less than half
  // the skin from where they stood until the next), again when the wall has moved
  // by half the skin since the listing, and at a run's setup. The margin, 1.5
  // skins, covers an atom's motion since the listing (up to a skin when it came
  // between builds) and the wall's.
  const int nlocal = atom->nlocal;
  const Vec3 shift = surface_offset() - near_offset;
  const double skin = neighbor->skin;
  if (update->setupflag || neighbor->ncalls != near_build || nlocal != near_atoms ||
      dot(shift, shift) > 0.25 * skin * skin) {
    list_near_atoms(wall, in_reach, 1.5 * skin);
    near_build = neighbor->ncalls;
    near_atoms = nlocal;
    near_offset = surface_offset();
  }

  const int nnear = (int) near.size();
  if (avec) {    // polyhedra: each body by one share, the shares settled in order
    if (shares.empty()) shares.resize(1);
    for_each_near(nnear, [&](int k, WallShare &share) {
      const int i = near[k];
      if (mask[i] & groupbit) polyhedron_contacts(wall, i, update_history, ref, share);
    });
    for (WallShare &share : shares) settle(share);
    return;
  }
  for (int k = 0; k < nnear; k++) {    // a sphere touches with its own ball
    const int i = near[k];
    if (!(mask[i] & groupbit)) continue;    // (a dynamic group changes between builds)
    const int first = first_contact[i];
    const Vec3 xi = {x[i][0], x[i][1], x[i][2]};
    for (int s = 0; s < nsurf; s++) {
      if (first < 0 && ExaDEM::surface_beyond(wall, xi, radius[i], s, in_reach)) continue;
      Vec3 n;
      const double dn = wall.overlap(xi, radius[i], s, false, n);
      const int slot = first < 0 ? -1 : pool.find(first, s);
      if (ExaDEM::wall_in_play(law, dn, slot < 0 ? none : pool.values(slot)))
        contact_at(wall, i, s, xi, radius[i], dn, n, update_history, ref);
    }
  }
}

void FixExaDEMWall::for_each_near(int n, const std::function<void(int, WallShare &)> &body)
{
  for (int k = 0; k < n; k++) body(k, shares[0]);
}

// A share's contacts that ended leave their chains, those that began take slots;
// its sums join the fix's.
void FixExaDEMWall::settle(WallShare &share)
{
  for (size_t c = 0; c < share.closed.size(); c += 2) pool.close(first_contact[share.closed[c]], share.closed[c + 1]);
  for (size_t c = 0; c < share.opened.size(); c += 2) {
    const int slot = pool.open(first_contact[share.opened[c]], share.opened[c + 1]);
    std::copy_n(&share.opened_values[c / 2 * nhist], nhist, pool.values(slot));
  }
  share.closed.clear();
  share.opened.clear();
  share.opened_values.clear();
  energy += share.energy;
  for (int k = 0; k < 6; k++) wall_load[k] += share.load[k];
  if (vflag_global)
    for (int k = 0; k < 6; k++) virial[k] += share.virial[k];
  share.energy = 0.0;
  for (int k = 0; k < 6; k++) share.load[k] = share.virial[k] = 0.0;
}

// polyhedron i with the balls at its vertices
template <class Surface>
void FixExaDEMWall::polyhedron_contacts(const Surface &wall, int i, bool update_history, const Vec3 &ref,
                                        WallShare &share)
{
  std::vector<Vec3> &balls = share.balls;
  const double r = contact_balls(i, balls);
  if (law.damping_per_pair) {
    polyhedron_shared_contacts(wall, i, balls, r, update_history, ref, share);
    return;
  }
  const int nsurf = nsurfaces();
  const int first = first_contact[i];
  for (int b = 0; b < (int) balls.size(); b++)
    for (int s = 0; s < nsurf; s++) {
      Vec3 n;
      const double dn = wall.overlap(balls[b], r, s, false, n);
      const int slot = first < 0 ? -1 : pool.find(first, b * nsurf + s);
      if (ExaDEM::wall_in_play(law, dn, slot < 0 ? share.fresh : pool.values(slot)))
        contact_at(wall, i, b * nsurf + s, balls[b], r, dn, n, update_history, ref, 0.0, &share);
    }
}

// damping per_pair: a body's contacts with one surface share its mass, m / n for the
// n balls in overlap now or at the last step (those that ended then settle with the
// share they were damped with), so that together they damp as one contact would
template <class Surface>
void FixExaDEMWall::polyhedron_shared_contacts(const Surface &wall, int i,
                                               const std::vector<Vec3> &balls, double r,
                                               bool update_history, const Vec3 &ref, WallShare &share)
{
  const int nsurf = nsurfaces();
  const int first = first_contact[i];
  for (int s = 0; s < nsurf; s++) {
    int in_overlap = 0, flagged = 0;
    Vec3 n;
    for (int b = 0; b < (int) balls.size(); b++) {
      in_overlap += wall.overlap(balls[b], r, s, false, n) > 0.0;
      const int slot = first < 0 ? -1 : pool.find(first, b * nsurf + s);
      flagged += slot >= 0 && pool.values(slot)[ExaDEM::WALL_FLAG] != 0.0;
    }
    const double mass = ExaDEM::contact_mass(law, atom->rmass[i], MAX(in_overlap, flagged));
    for (int b = 0; b < (int) balls.size(); b++) {
      const double dn = wall.overlap(balls[b], r, s, false, n);
      const int slot = first < 0 ? -1 : pool.find(first, b * nsurf + s);
      if (ExaDEM::wall_in_play(law, dn, slot < 0 ? share.fresh : pool.values(slot)))
        contact_at(wall, i, b * nsurf + s, balls[b], r, dn, n, update_history, ref, mass, &share);
    }
  }
}

// The atoms with a contact kept or with their bounding sphere, grown by margin,
// within reach of a surface. Found by passes without branches (most atoms are
// away from the wall, which is not predictable): one over the atoms per
// surface, then one that lists them.
template <class Surface>
void FixExaDEMWall::list_near_atoms(const Surface &wall, double in_reach, double margin)
{
  const int nlocal = atom->nlocal;
  near.resize(nlocal);
  away.assign(nlocal, 1);
  bounds.resize(nlocal);
  for (int i = 0; i < nlocal; i++)
    bounds[i] = (avec ? polyhedron_bound(i) : atom->radius[i]) + margin;
  const double *xflat = nlocal ? atom->x[0] : nullptr;
  const double *bound = bounds.data();
  unsigned char *far = away.data();
  for (int s = 0; s < nsurfaces(); s++)
    for (int i = 0; i < nlocal; i++) {
      const Vec3 xi = {xflat[3 * i], xflat[3 * i + 1], xflat[3 * i + 2]};
      far[i] &= ExaDEM::surface_beyond(wall, xi, bound[i], s, in_reach);
    }
  int nnear = 0;
  for (int i = 0; i < nlocal; i++) {
    near[nnear] = i;
    nnear += (first_contact[i] >= 0) | !far[i];
  }
  near.resize(nnear);
}

// Atom i's contact key (its ball at ball, surface key % nsurfaces()) in play: out
// of line, so the loop over the atoms (most of them apart from the wall) stays
// small. A contact whose flag (h[5]) is down after the step keeps no history.
// Only atom i's force, torque and history are written here: with a share, the
// slots and sums wait for settle(), so that threads may take atoms of their own.
template <class Surface>
EXADEM_NOINLINE Vec3 FixExaDEMWall::contact_at(const Surface &wall, int i, int key, const Vec3 &ball,
                                               double r, double dn, const Vec3 &n,
                                               bool update_history, const Vec3 &ref, double mass,
                                               WallShare *share)
{
  int slot = pool.find(first_contact[i], key);
  double *scratch = share ? share->fresh : fresh;
  double *h = slot < 0 ? scratch : pool.values(slot);
  const Vec3 xi = {atom->x[i][0], atom->x[i][1], atom->x[i][2]};
  const Vec3 vi = {atom->v[i][0], atom->v[i][1], atom->v[i][2]};
  const Vec3 wi = {atom->omega[i][0], atom->omega[i][1], atom->omega[i][2]};
  ExaDEM::WallContactForce out;
  if (mass == 0.0) mass = atom->rmass[i];
  if (law.law != ExaDEM::LAW_HOOKE)
    ExaDEM::wall_contact<true>(law, wall, key % nsurfaces(), ball, r, dn, n, xi, vi, wi, mass,
                               update->dt, update_history, law.kr > 0.0, avec != nullptr, h, out);
  else
    ExaDEM::wall_contact<false>(law, wall, key % nsurfaces(), ball, r, dn, n, xi, vi, wi, mass,
                                update->dt, update_history, law.kr > 0.0, avec != nullptr, h, out);
  if (slot < 0 && h[ExaDEM::WALL_FLAG] != 0.0) {    // a contact began
    if (share) {
      share->opened.push_back(i);
      share->opened.push_back(key);
      share->opened_values.insert(share->opened_values.end(), h, h + nhist);
    } else {
      slot = pool.open(first_contact[i], key);
      for (int k = 0; k < nhist; k++) pool.values(slot)[k] = h[k];
    }
  } else if (slot >= 0 && h[ExaDEM::WALL_FLAG] == 0.0) {
    if (share) {
      share->closed.push_back(i);
      share->closed.push_back(slot);
    } else {
      pool.close(first_contact[i], slot);
    }
  }
  for (int k = 0; k < nhist; k++) scratch[k] = 0.0;
  double **f = atom->f, **torque = atom->torque;
  f[i][0] += out.force.x;
  f[i][1] += out.force.y;
  f[i][2] += out.force.z;
  torque[i][0] += out.torque.x;
  torque[i][1] += out.torque.y;
  torque[i][2] += out.torque.z;
  double vir[6];
  if (!share) {
    energy += out.energy;
    ExaDEM::wall_load_and_virial(out, xi, ref, wall_load, vir);
    if (evflag) v_tally(i, vir);
    return out.force;
  }
  share->energy += out.energy;
  ExaDEM::wall_load_and_virial(out, xi, ref, share->load, vir);
  if (evflag && vflag_global)
    for (int k = 0; k < 6; k++) share->virial[k] += vir[k];
  if (evflag && vflag_atom)
    for (int k = 0; k < 6; k++) vatom[i][k] += vir[k];
  return out.force;
}

template void FixExaDEMWall::contact_loop(const ExaDEM::PlaneSurface &, bool);
template void FixExaDEMWall::contact_loop(const ExaDEM::CylinderSurface &, bool);
template tagint FixExaDEMWall::atom_behind(const ExaDEM::PlaneSurface &) const;
template tagint FixExaDEMWall::atom_behind(const ExaDEM::CylinderSurface &) const;
template Vec3 FixExaDEMWall::contact_at(const ExaDEM::MeshFeatureSurface &, int, int, const Vec3 &,
                                        double, double, const Vec3 &, bool, const Vec3 &, double,
                                        WallShare *);

int FixExaDEMWall::keyed_features(const ExaDEM::Shape &sh) const
{
#ifdef EXADEM_SPHERES_ONLY
  return 1;
#else
  return sh.nvertices();
#endif
}

const ExaDEM::Shape *FixExaDEMWall::shape_of(int i) const
{
#ifdef EXADEM_SPHERES_ONLY
  return nullptr;
#else
  return shapes ? shapes->shape_of_type(atom->type[i]) : nullptr;
#endif
}

// The radius of the sphere about polyhedron i's center that holds its rounded body.
double FixExaDEMWall::polyhedron_bound(int i) const
{
#ifdef EXADEM_SPHERES_ONLY
  return atom->radius[i];    // (not reached: no polyhedra)
#else
  return avec->scale[i] * shapes->shape_of_type(atom->type[i])->bounding_radius;
#endif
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
#ifdef EXADEM_SPHERES_ONLY
  return 0.0;    // (not reached: no polyhedra)
#else
  const ExaDEM::Shape *sh = shapes->shape_of_type(atom->type[i]);
  const double scale = avec->scale[i];
  double rot[3][3];
  MathExtra::quat_to_mat(avec->quat[i], rot);
  for (const Vec3 &vertex : sh->vertices) {
    const Vec3 v = scale * vertex;
    balls.push_back(xi + Vec3{rot[0][0] * v.x + rot[0][1] * v.y + rot[0][2] * v.z,
                              rot[1][0] * v.x + rot[1][1] * v.y + rot[1][2] * v.z,
                              rot[2][0] * v.x + rot[2][1] * v.y + rot[2][2] * v.z});
  }
  return scale * sh->radius;
#endif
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
   the history: per atom, the first of its contacts' slots in the pool. Moved
   and stored as: the count of contacts, then for each its key and values.
------------------------------------------------------------------------- */

double FixExaDEMWall::memory_usage()
{
  // first contacts, the pool, contact_loop's scratch arrays, and the shares' (one per
  // thread of the polyhedron loop)
  double bytes = (double) atom->nmax * sizeof(int) + pool.memory_usage() +
      (double) near.capacity() * sizeof(int) + (double) away.capacity() +
      (double) bounds.capacity() * sizeof(double);
  for (const WallShare &s : shares)
    bytes += sizeof(WallShare) + (double) s.balls.capacity() * sizeof(ExaDEM::Vec3) +
        (double) (s.opened.capacity() + s.closed.capacity()) * sizeof(int) +
        (double) s.opened_values.capacity() * sizeof(double);
  return bytes;
}

void FixExaDEMWall::grow_arrays(int nmax)
{
  memory->grow(first_contact, nmax, "exadem/wall:first_contact");
  for (int i = nfirst; i < nmax; i++) first_contact[i] = -1;
  nfirst = nmax;
}

// delflag: atom j is gone (migrated or deleted) and i moves to its place; else j
// is overwritten by a copy of i (a sort, which moves every atom once)
void FixExaDEMWall::copy_arrays(int i, int j, int delflag)
{
  if (delflag) {
    if (i != j) pool.release(first_contact[j]);
    first_contact[j] = first_contact[i];
    if (i != j) first_contact[i] = -1;
    else pool.release(first_contact[j]);
  } else {
    first_contact[j] = first_contact[i];
  }
}

void FixExaDEMWall::set_arrays(int i)
{
  first_contact[i] = -1;    // (a new atom: the slot's old value belongs to no one)
}

const double *FixExaDEMWall::stored_contact(int i, int key) const
{
  const int s = pool.find(first_contact[i], key);
  return s < 0 ? nullptr : pool.values(s);
}

double *FixExaDEMWall::new_contact(int i, int key)
{
  return pool.values(pool.open(first_contact[i], key));
}

void FixExaDEMWall::clear_contacts(int i)
{
  first_contact[i] = -1;
}

double *FixExaDEMWall::contact_values(int i, int key)
{
  const int s = pool.find(first_contact[i], key);
  return s < 0 ? nullptr : pool.values(s);
}

void FixExaDEMWall::contact_keys(int i, std::vector<int> &keys) const
{
  keys.clear();
  for (int s = first_contact[i]; s >= 0; s = pool.next(s)) keys.push_back(pool.key(s));
}

void FixExaDEMWall::drop_contact(int i, int key)
{
  const int s = pool.find(first_contact[i], key);
  if (s >= 0) pool.close(first_contact[i], s);
}

int FixExaDEMWall::pack_exchange(int i, double *buf)
{
  int m = 1, n = 0;
  for (int key = 0; key < nkeys; key++) {
    const double *h = stored_contact(i, key);
    if (!h) continue;
    buf[m++] = key;
    for (int k = 0; k < nhist; k++) buf[m++] = h[k];
    n++;
  }
  buf[0] = n;
  return m;
}

int FixExaDEMWall::unpack_exchange(int nlocal, double *buf)
{
  clear_contacts(nlocal);
  const int n = static_cast<int>(buf[0]);
  int m = 1;
  for (int c = 0; c < n; c++) {
    double *h = new_contact(nlocal, static_cast<int>(buf[m++]));
    for (int k = 0; k < nhist; k++) h[k] = buf[m++];
  }
  return m;
}

// the count of values first (other fixes skip by it), the values per contact,
// then those of pack_exchange()
int FixExaDEMWall::pack_restart(int i, double *buf)
{
  buf[1] = nhist;
  const int m = 2 + pack_exchange(i, buf + 2);
  buf[0] = m;
  return m;
}

void FixExaDEMWall::unpack_restart(int nlocal, int nth)
{
  double **extra = atom->extra;
  int m = 0;
  for (int i = 0; i < nth; i++) m += static_cast<int>(extra[nlocal][m]);
  const double *buf = &extra[nlocal][m];
  if (static_cast<int>(buf[1]) != nhist)
    ExaDEM::error_one(lmp, FLERR, "{}: restart: {} values per wall contact, not {} (rolling "
                      "resistance on or off)", where, static_cast<int>(buf[1]), nhist);
  // the record must be as long as its count says, its keys those of a surface and
  // a vertex, its values finite: else the file is damaged
  const double count = buf[2];
  const int n = static_cast<int>(count);
  const tagint tag = atom->tag[nlocal];
  if (!(count >= 0.0 && count <= MOST_VERTEX_SLOTS) || n != count ||
      static_cast<int>(buf[0]) != 3 + n * (1 + nhist))
    ExaDEM::error_one(lmp, FLERR, "{}: restart: the wall contacts of atom {} are damaged (count {}, "
                      "record of {} values)", where, tag, count, buf[0]);
  for (int c = 0; c < n; c++) {
    const double *record = buf + 3 + c * (1 + nhist);
    const double key = record[0];
    if (!(key >= 0.0 && key < (double) nsurfaces() * MOST_VERTEX_SLOTS) || key != (int) key)
      ExaDEM::error_one(lmp, FLERR, "{}: restart: atom {} has a wall contact of key {}: the file is "
                        "damaged", where, tag, key);
    for (int k = 1; k <= nhist; k++)
      if (!std::isfinite(record[k]))
        ExaDEM::error_one(lmp, FLERR, "{}: restart: atom {} has a wall contact history value {}: "
                          "the file is damaged", where, tag, record[k]);
    // keys of vertices beyond those of spheres: the shapes are known at the next init
    if (key >= nkeys) set_keys((int) key - (int) key % nsurfaces() + nsurfaces());
  }
  unpack_exchange(nlocal, const_cast<double *>(buf + 2));
}

int FixExaDEMWall::size_restart(int i)
{
  int n = 0;
  for (int key = 0; key < nkeys; key++) n += stored_contact(i, key) != nullptr;
  return 3 + n * (1 + nhist);
}

int FixExaDEMWall::maxsize_restart()
{
  int most = 3;
  for (int i = 0; i < atom->nlocal; i++) most = MAX(most, size_restart(i));
  return most;
}
